#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""An orkoz event and its risk: the forcing and the current through the event, and the risk of the
traffic entering at several times during it against the mean state.

Reads the event's scenario file (swe-solve --event) and traffic-risk summaries of that event
(traffic-risk --scenario-name event_NAME --time T), plus the summary of the mean state (--mean).
Writes STEM_forcing.png (delta eta, wind, flux, north-going share against time), STEM_maps.png
(current maps before, at the height of and after the reversal), STEM_risk.png (expected
accidents of the traffic entering at each time, with intervals where the method gives them,
against the mean state), STEM.md and STEM.csv (the table, and the expected accidents of all the
traffic entering during the event against the same hours in the mean state).
Accidents per year are rates: what a year of the state the ships met would give. The traffic
entering during [t_a, t_b] meets integral(rate dt) / one year of them (trapezoid over the entry
times)."""
import argparse
import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bogaz_files as bf  # noqa: E402
import plot_currents  # noqa: E402

TOOL = "orkoz_event"
YEAR_S = 365.25 * 86400


def total(s):
    """Expected accidents per year (all types) of a summary and its interval (None if none)."""
    acc, ci = bf.accidents(s["totals"])
    return acc, (None if ci[0] != ci[0] else ci)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scenario", help="the event's scenario file (swe-solve --event)")
    ap.add_argument("summaries", nargs="+", help="traffic-risk JSON summaries of traffic entering during the event")
    ap.add_argument("--mean", required=True, help="traffic-risk JSON summary of the mean state (the reference)")
    ap.add_argument("--event-name", default=None, help="the transient scenario's name (default: the file's only one)")
    ap.add_argument("--out", default="orkoz_event", help="output stem (default orkoz_event)")
    args = ap.parse_args()
    np, _, plt = bf.modules(TOOL)
    ev = bf.read_event(TOOL, args.scenario, args.event_name)
    mean = bf.read_summary(TOOL, args.mean)
    runs = [bf.read_summary(TOOL, p) for p in args.summaries]
    for p, s in zip(args.summaries, runs):
        if s.get("scenario_kind") != "transient" or s.get("scenario_name") != ev["name"] or s.get("entry_time_s") is None:
            bf.fail(TOOL, f"{p} is not a risk result of event {ev['name']} (scenario_name, scenario_kind, entry_time_s)")
        if [r["name"] for r in s["regions"]] != [r["name"] for r in mean["regions"]]:
            bf.fail(TOOL, f"{p} and {args.mean} do not have the same regions")
        if s.get("transits_per_year") != mean.get("transits_per_year"):
            bf.fail(TOOL, f"{p} and {args.mean} have different traffic (transits_per_year)")
        if bf.categories(s["totals"]) != bf.categories(mean["totals"]):
            bf.fail(TOOL, f"{p} and {args.mean} have different categories of accidents_per_year")
    cats = bf.categories(mean["totals"])
    runs.sort(key=lambda s: s["entry_time_s"])
    te = np.array([s["entry_time_s"] for s in runs], dtype=float)
    if len(set(te)) != len(te):
        bf.fail(TOOL, "two summaries have the same entry time")
    t_h = ev["time_s"] / 3600.0
    names = ev["region_names"] or [r["name"] for r in mean["regions"]]

    # --- the forcing and the flow through the event
    fig, axes = plt.subplots(3, 1, figsize=(13, 10), sharex=True, layout="constrained")
    a = axes[0]
    a.plot(t_h, ev["delta_eta_m"], color="C0", marker=".")
    a.axhline(0, color="0.6", lw=0.8)
    a.set_ylabel("Δη, Black Sea − Marmara (m)", color="C0")
    b = a.twinx()
    b.plot(t_h, ev["wind_speed_ms"], color="C3", ls="--")
    b.set_ylabel("wind speed (m/s)", color="C3")
    wdir = f" (wind from {np.nanmedian(ev['wind_from_deg']):.0f}°)" if np.isfinite(ev["wind_from_deg"]).any() else ""
    a.set_title(f"event {ev['name']}: forcing{wdir} and response; grey lines: traffic entry times")
    if "station_flux_m3s" in ev:
        fl = ev["station_flux_m3s"]
        axes[1].plot(t_h, fl[:, 0], label="southern station")
        axes[1].plot(t_h, fl[:, fl.shape[1] // 2], label="middle station")
        axes[1].plot(t_h, fl[:, -1], label="northern station")
        axes[1].axhline(0, color="0.6", lw=0.8)
        axes[1].legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.08, 1))
    axes[1].set_ylabel("volume flux (m³/s, + southward)")
    if "region_north_going_share" in ev:
        sh = 100 * ev["region_north_going_share"]
        for r in range(sh.shape[1]):
            axes[2].plot(t_h, sh[:, r], label=names[r] if r < len(names) else f"region {r}")
        axes[2].legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.08, 1.05))
    axes[2].set_ylabel("north-going share of the water (%)")
    axes[2].set_xlabel("time since the event's start (h)")
    for ax in axes:
        for t in te:
            ax.axvline(t / 3600, color="0.75", lw=0.8, zorder=0)
        ax.grid(alpha=0.3)
    bf.save(fig, args.out + "_forcing.png")

    # --- maps: before, at the height of the reversal (largest north-going share), after it
    if "region_north_going_share" in ev:
        kpeak = int(np.argmax(ev["region_north_going_share"].mean(axis=1)))
    else:
        kpeak = int(np.argmin(ev["delta_eta_m"]))
    picks = sorted({0, kpeak, len(t_h) - 1})
    maps = [bf.read_scenario(TOOL, args.scenario, name=ev["name"], time=float(ev["time_s"][k])) for k in picks]
    vmax = max(float(np.hypot(sc["u"], sc["v"]).max()) for _, sc in maps)
    fig, axes = plt.subplots(1, len(maps), figsize=(4.6 * len(maps) + 1, 9), squeeze=False, layout="constrained")
    for ax, (mesh, sc) in zip(axes[0], maps):
        tpc = plot_currents.draw(ax, np, mesh, sc, plot_currents.describe(np, sc, narrow=True), vmax, colorbar=False)
    fig.colorbar(tpc, ax=list(axes[0]), shrink=0.5, label="surface current speed (m/s)")
    fig.suptitle(f"event {ev['name']}: before, at the height of and after the reversal")
    bf.save(fig, args.out + "_maps.png")

    # --- risk of the traffic entering at each time against the mean state
    acc = [total(s) for s in runs]
    m_acc, m_ci = total(mean)
    # first row: the whole strait and the regions; second row: each category over the entry time
    fig = plt.figure(figsize=(15, 12), layout="constrained")
    top, bottom = fig.subfigures(2, 1, height_ratios=[1.4, 1])
    axes = top.subplots(1, 2)
    cat_axes = list(bottom.subplots(1, len(cats), squeeze=False)[0]) if cats else []
    y = np.array([x for x, _ in acc])
    have_ci = all(ci is not None for _, ci in acc)
    if have_ci:
        lo = y - np.array([ci[0] for _, ci in acc])
        hi = np.array([ci[1] for _, ci in acc]) - y
        axes[0].errorbar(te / 3600, y, yerr=[lo, hi], marker="o", capsize=4, label="traffic entering then (95 % interval)")
    else:
        axes[0].plot(te / 3600, y, marker="o", label="traffic entering then (discretised method: no sampling interval)")
    axes[0].axhline(m_acc, color="k", ls="--", label="mean state")
    if m_ci is not None:
        axes[0].axhspan(m_ci[0], m_ci[1], color="k", alpha=0.1)
    axes[0].set_xlabel("entry time since the event's start (h)")
    axes[0].set_ylabel("expected accidents per year (IWRAP-style, all types)")
    axes[0].set_title("the whole strait")
    # the ships sailed that ram or ground: small beside the bends' failure-to-turn term, but the
    # figure the current moves most
    lam = np.array([float(s["totals"]["grounding"] or 0) for s in runs])
    tw = axes[0].twinx()
    tw.plot(te / 3600, lam, color="C3", marker="s", ls=":", label="ramming/grounding Λ of the ships sailed (right axis)")
    tw.axhline(float(mean["totals"]["grounding"] or 0), color="C3", ls="--", lw=0.8)
    tw.set_ylabel("ramming/grounding Λ (ships per year)", color="C3")
    h1, l1 = axes[0].get_legend_handles_labels()
    h2, l2 = tw.get_legend_handles_labels()
    axes[0].legend(h1 + h2, l1 + l2, fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.12))
    axes[0].grid(alpha=0.3)
    reg_acc = np.array([[bf.accidents(r)[0] for r in s["regions"]] for s in runs])
    reg_mean = np.array([bf.accidents(r)[0] for r in mean["regions"]])
    ratio = np.where(reg_mean > 0, reg_acc / np.where(reg_mean > 0, reg_mean, 1), np.nan)
    im = axes[1].imshow(ratio.T, aspect="auto", cmap="RdBu_r", vmin=0, vmax=2, origin="lower")
    axes[1].set_xticks(range(len(te)), [f"{t / 3600:.1f}" for t in te])
    axes[1].set_yticks(range(len(names)), names, fontsize=7)
    axes[1].set_xlabel("entry time (h)")
    axes[1].set_title("expected accidents per region, ratio to the mean state")
    top.colorbar(im, ax=axes[1], label="ratio (1 = as in the mean state)")
    for a, k in zip(cat_axes, cats):
        v = np.array([float(s["totals"]["accidents_per_year"][k] or 0) for s in runs])
        ivs = [(s["totals"].get("accidents_interval") or {}).get(k) or [None, None] for s in runs]
        if all(c[0] is not None and c[1] is not None for c in ivs):
            a.errorbar(te / 3600, v, yerr=[np.clip(v - np.array([c[0] for c in ivs]), 0, None),
                                          np.clip(np.array([c[1] for c in ivs]) - v, 0, None)], marker="o", capsize=3, color="C0")
        else:
            a.plot(te / 3600, v, marker="o", color="C0")
        a.axhline(float(mean["totals"]["accidents_per_year"][k] or 0), color="k", ls="--", lw=0.8)
        a.set_title(bf.category_label(k), fontsize=9)
        a.set_xlabel("entry time (h)", fontsize=8)
        a.grid(alpha=0.3)
        a.tick_params(labelsize=7)
    if cat_axes:
        cat_axes[0].set_ylabel("accidents per year (dashed: mean state)", fontsize=8)
        bottom.suptitle("the whole strait by category, against the entry time", fontsize=10)
    bf.save(fig, args.out + "_risk.png")

    # --- table and the traffic entering during the event
    rows = []
    for s, (x, ci) in zip(runs, acc):
        t = s["totals"]
        gci = t.get("grounding_interval") or [None, None]
        rows.append({"entry_time_s": s["entry_time_s"], "delta_eta_m": s["delta_eta_m"],
                     "accidents_per_year": x, "accidents_lo": "" if ci is None else ci[0], "accidents_hi": "" if ci is None else ci[1],
                     "ratio_to_mean": x / m_acc if m_acc > 0 else float("nan"),
                     "collision_xi": t["collision"], "grounding_lambda": t["grounding"],
                     "grounding_lo": "" if gci[0] is None else gci[0], "grounding_hi": "" if gci[1] is None else gci[1],
                     **{k: t["accidents_per_year"][k] for k in cats}})
    tmp = args.out + ".csv.tmp"
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    os.replace(tmp, args.out + ".csv")
    span = te[-1] - te[0]
    during = float(np.trapz(y, te)) / YEAR_S if len(te) > 1 else float("nan")
    same = m_acc * span / YEAR_S
    lines = [f"# Orkoz event `{ev['name']}`: risk of the traffic entering during it", "",
             f"Scenario file {os.path.basename(args.scenario)}: {len(t_h)} levels from {t_h[0]:.1f} h to {t_h[-1]:.1f} h; "
             f"Δη from {ev['delta_eta_m'].max():+.2f} m down to {ev['delta_eta_m'].min():+.2f} m"
             + (f", wind up to {np.nanmax(ev['wind_speed_ms']):.0f} m/s. " if np.isfinite(ev["wind_speed_ms"]).any() else ". ") +
             f"Mean state: {os.path.basename(args.mean)} (Δη {mean['delta_eta_m']:+.2f} m). "
             f"Method {runs[0]['method']}, autopilot {runs[0]['autopilot']}, Q = {mean['transits_per_year']:.0f} transits/year.", "",
             "| entry (h) | Δη at entry (m) | accidents/yr, all types | ratio to mean | " + " | ".join(bf.category_label(k) for k in cats)
             + " | ξ (1/yr²) | Λ (1/yr) |",
             "|---|---|---|---|" + "---|" * len(cats) + "---|---|"]
    for r in rows:
        ci = "" if r["accidents_lo"] == "" else f" [{r['accidents_lo']:.3g}, {r['accidents_hi']:.3g}]"
        gci = "" if r["grounding_lo"] == "" else f" [{r['grounding_lo']:.3g}, {r['grounding_hi']:.3g}]"
        lines.append(f"| {r['entry_time_s'] / 3600:.1f} | {r['delta_eta_m']:+.2f} | {r['accidents_per_year']:.3g}{ci} | {r['ratio_to_mean']:.3f} | "
                     + "".join(f"{float(r[k] or 0):.3g} | " for k in cats) +
                     f"{r['collision_xi']:.3g} | {r['grounding_lambda']:.3g}{gci} |")
    lines.append(f"| mean state | {mean['delta_eta_m']:+.2f} | {m_acc:.3g}" + ("" if m_ci is None else f" [{m_ci[0]:.3g}, {m_ci[1]:.3g}]") + " | 1 | "
                 + " | ".join(f"{float(mean['totals']['accidents_per_year'][k] or 0):.3g}" for k in cats)
                 + f" | {mean['totals']['collision']:.3g} | {mean['totals']['grounding']:.3g} |")
    lines += ["", f"Traffic entering from {te[0] / 3600:.1f} h to {te[-1] / 3600:.1f} h ({span / 3600:.1f} h, about "
              f"{mean['transits_per_year'] * span / YEAR_S:.0f} transits): {during:.3g} expected accidents, against {same:.3g} in the same "
              f"hours of the mean state (ratio {during / same if same > 0 else float('nan'):.3f}; trapezoid over the entry times).", "",
              f"![forcing]({os.path.basename(args.out)}_forcing.png)", f"![maps]({os.path.basename(args.out)}_maps.png)",
              f"![risk]({os.path.basename(args.out)}_risk.png)"]
    tmp = args.out + ".md.tmp"
    with open(tmp, "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(tmp, args.out + ".md")
    print(f"{TOOL}: wrote {args.out}.md, {args.out}.csv, {args.out}_forcing.png, {args.out}_maps.png, {args.out}_risk.png")


if __name__ == "__main__":
    main()
