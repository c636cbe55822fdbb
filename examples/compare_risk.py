#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Compare traffic-risk results: a Markdown and CSV table of two or more summaries, regional risk against delta eta, ranking changes."""
import argparse
import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bogaz_files as bf  # noqa: E402

TOOL = "compare_risk"
KINDS = ["head_on", "overtaking", "failure_to_turn", "powered_grounding"]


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
    names = [r["name"] for r in runs[0]["regions"]]
    for s in runs[1:]:
        if [r["name"] for r in s["regions"]] != names:
            bf.fail(TOOL, "the summaries do not have the same regions")
    detas = [s["delta_eta_m"] for s in runs]
    rows = []
    for i, name in enumerate(names):
        row = {"region": name}
        for s in runs:
            r = s["regions"][i]
            d = f"{s['delta_eta_m']:+.2f}"
            row[f"collision {d}"] = num(r["collision"])
            row[f"grounding {d}"] = num(r["grounding"])
            row[f"accidents {d}"] = sum(num(r["accidents_per_year"][k]) for k in KINDS)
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
        acc = [sum(num(r["accidents_per_year"][k]) for k in KINDS) for r in s["regions"]]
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
    # figure: accidents per region against delta eta, with intervals where the method gives them
    np, _, plt = bf.modules(TOOL)
    fig, axes = plt.subplots(1, 2, figsize=(13, 6))
    for i, name in enumerate(names):
        axes[0].plot(detas, [rows[i][f"grounding {d:+.2f}"] for d in detas], marker="o", label=name)
        axes[1].plot(detas, [rows[i][f"accidents {d:+.2f}"] for d in detas], marker="o", label=name)
    axes[0].set_ylabel("ramming/grounding Λ (ships per year)")
    axes[1].set_ylabel("expected accidents per year (IWRAP-style, all types)")
    for a in axes:
        a.set_xlabel("sea-level difference Δη, Black Sea − Marmara (m)")
        a.axvline(0, color="0.6", lw=0.8)
        a.grid(alpha=0.3)
    axes[1].legend(fontsize=7, loc="best")
    fig.suptitle("Bosphorus risk per region against Δη (negative Δη: orkoz, north-going flow)")
    fig.tight_layout()
    bf.save(fig, args.out + ".png")
    print(f"{TOOL}: wrote {args.out}.md, {args.out}.csv, {args.out}.png")


if __name__ == "__main__":
    main()
