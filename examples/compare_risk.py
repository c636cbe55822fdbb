#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Compare traffic-risk results: a Markdown and CSV table of two or more summaries, regional risk against delta eta, ranking changes,
and every category of accidents_per_year (whatever the summaries carry) against delta eta."""
import argparse
import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bogaz_files as bf  # noqa: E402

TOOL = "compare_risk"


def num(x):
    return float("nan") if x is None else float(x)


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("summaries", nargs="+", help="traffic-risk JSON summaries (risk.json), two or more")
    ap.add_argument("--out", default="risk_comparison", help="output stem: STEM.md, STEM.csv, STEM.png (default risk_comparison)")
    args = ap.parse_args()
    if len(args.summaries) < 2:
        bf.fail(TOOL, "give two or more summaries to compare")
    runs = sorted((bf.read_summary(TOOL, p) for p in args.summaries), key=lambda s: s["delta_eta_m"])
    detas = [s["delta_eta_m"] for s in runs]
    if len(set(f"{d:+.2f}" for d in detas)) != len(detas):
        bf.fail(TOOL, "two summaries have the same delta eta (to 0.01 m): compare results of different delta eta")
    names = [r["name"] for r in runs[0]["regions"]]
    cats = bf.categories(runs[0]["totals"])
    for s in runs[1:]:
        if [r["name"] for r in s["regions"]] != names:
            bf.fail(TOOL, "the summaries do not have the same regions")
        if bf.categories(s["totals"]) != cats:
            bf.fail(TOOL, "the summaries do not have the same categories of accidents_per_year "
                    f"({', '.join(bf.categories(s['totals']))} against {', '.join(cats)})")
    rows = []
    for i, name in enumerate(names):
        row = {"region": name}
        for s in runs:
            r = s["regions"][i]
            d = f"{s['delta_eta_m']:+.2f}"
            row[f"collision {d}"] = num(r["collision"])
            row[f"grounding {d}"] = num(r["grounding"])
            row[f"accidents {d}"], ci = bf.accidents(r)
            row[f"collision {d} lo"], row[f"collision {d} hi"] = (num(x) for x in (r.get("collision_interval") or [None, None]))
            row[f"grounding {d} lo"], row[f"grounding {d} hi"] = (num(x) for x in (r.get("grounding_interval") or [None, None]))
            row[f"accidents {d} lo"], row[f"accidents {d} hi"] = ci
            for k in cats:
                row[f"{k} {d}"] = num(r["accidents_per_year"][k])
                row[f"{k} {d} lo"], row[f"{k} {d} hi"] = (num(x) for x in ((r.get("accidents_interval") or {}).get(k) or [None, None]))
        rows.append(row)
    cols = list(rows[0].keys())
    tmp = args.out + ".csv.tmp"
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=cols)
        w.writeheader()
        w.writerows(rows)
    os.replace(tmp, args.out + ".csv")
    # rankings by expected accidents per year
    ranks = {}
    for s in runs:
        acc = [bf.accidents(r)[0] for r in s["regions"]]
        order = sorted(range(len(acc)), key=lambda k: -acc[k])
        ranks[s["delta_eta_m"]] = {k: order.index(k) + 1 for k in range(len(acc))}
    lines = ["| region | " + " | ".join(f"Δη {d:+.2f} m: accidents/yr (rank)" for d in detas) + " |",
             "|---|" + "---|" * len(detas)]
    for i, name in enumerate(names):
        cells = [f"{rows[i][f'accidents {d:+.2f}']:.3g} ({ranks[d][i]})" for d in detas]
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    tot = [sum(rows[i][f"accidents {d:+.2f}"] for i in range(len(names))) for d in detas]
    lines.append("| **total** | " + " | ".join(f"**{t:.3g}**" for t in tot) + " |")
    lines.append("")
    lines.append("Whole strait by category (expected accidents per year):")
    lines.append("")
    lines.append("| category | " + " | ".join(f"Δη {d:+.2f} m" for d in detas) + " |")
    lines.append("|---|" + "---|" * len(detas))
    for k in cats:
        lines.append(f"| {bf.category_label(k)} | " + " | ".join(f"{num(s['totals']['accidents_per_year'][k]):.3g}" for s in runs) + " |")
    lines.append("")
    lines.append("Collision ξ (1/yr²) and ramming/grounding Λ (1/yr) per region:")
    lines.append("")
    lines.append("| region | " + " | ".join(f"ξ {d:+.2f} | Λ {d:+.2f}" for d in detas) + " |")
    lines.append("|---|" + "---|---|" * len(detas))
    for i, name in enumerate(names):
        lines.append(f"| {name} | " + " | ".join(f"{rows[i][f'collision {d:+.2f}']:.3g} | {rows[i][f'grounding {d:+.2f}']:.3g}" for d in detas) + " |")
    tmp = args.out + ".md.tmp"
    with open(tmp, "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(tmp, args.out + ".md")
    # figure: collision, grounding and accidents per region against delta eta, with the 95 %
    # intervals where the method gives them (Monte Carlo, LHS; the discretised method has none)
    np, _, plt = bf.modules(TOOL)
    nrow = 1 + (len(cats) + 2) // 3
    fig, grid = plt.subplots(nrow, 3, figsize=(18, 4.2 + 4.2 * nrow), squeeze=False)
    axes = grid[0]
    cat_axes = list(grid[1:].flat)
    any_ci = False
    span = (max(detas) - min(detas)) or 1.0
    for i, name in enumerate(names):
        x = np.array(detas) + (i - (len(names) - 1) / 2) * 0.004 * span  # side by side where intervals overlap
        for a, key in zip(list(axes) + cat_axes, ("collision", "grounding", "accidents", *cats)):
            y = np.array([rows[i][f"{key} {d:+.2f}"] for d in detas])
            lo = np.array([rows[i][f"{key} {d:+.2f} lo"] for d in detas])
            hi = np.array([rows[i][f"{key} {d:+.2f} hi"] for d in detas])
            if np.all(np.isfinite(lo)) and np.all(np.isfinite(hi)):
                any_ci = True
                a.errorbar(x, y, yerr=[np.clip(y - lo, 0, y), np.maximum(hi - y, 0)], marker="o", ms=4, capsize=3, color=f"C{i % 10}", label=name)
            else:
                a.plot(x, y, marker="o", ms=4, color=f"C{i % 10}", label=name)
    axes[0].set_ylabel("collision ξ = Q_N Q_S P(overlap) (1/year²)")
    axes[1].set_ylabel("ramming/grounding Λ (ships per year)")
    axes[2].set_ylabel("expected accidents per year (IWRAP-style, all types)")
    for a, k in zip(cat_axes, cats):
        a.set_ylabel(f"{bf.category_label(k)} (accidents per year)")
    for a in cat_axes[len(cats):]:
        a.set_visible(False)
    for a in list(axes) + cat_axes[:len(cats)]:
        a.set_xlabel("sea-level difference Δη, Black Sea − Marmara (m)")
        a.axvline(0, color="0.6", lw=0.8)
        a.grid(alpha=0.3)
    handles, labels = axes[2].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=5, fontsize=8)
    fig.tight_layout(rect=(0, 0.06, 1, 0.97))
    fig.suptitle("risk per region against Δη, all categories and by category (negative Δη: orkoz, north-going flow); "
                 + ("bars: 95 % intervals" if any_ci else "discretised method: no sampling intervals"))
    bf.save(fig, args.out + ".png")
    print(f"{TOOL}: wrote {args.out}.md, {args.out}.csv, {args.out}.png")


if __name__ == "__main__":
    main()
