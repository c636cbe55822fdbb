#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Write the short Markdown report of `make demo`: mesh, current scenarios, risk by region and delta eta, the annual risk
over the delta eta climatology, the model against the casualty record, the orkoz event, figures."""
import argparse
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bogaz_files as bf  # noqa: E402

TOOL = "demo_report"
DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data")


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("folder", help="the demo's output folder (STRAIT-scenarios.h5, risk_*.json, figures)")
    ap.add_argument("--geometry", default=os.path.join(DATA, "bosphorus"),
                    help="the strait folder of the demo (default data/bosphorus); its name is the files' prefix")
    ap.add_argument("--mean-delta-eta", type=float, default=0.35,
                    help="delta eta of the mean-state figures, m (default 0.35)")
    ap.add_argument("--low-delta-eta", type=float, default=-0.20,
                    help="delta eta of the low-state current figure, m (default -0.20)")
    args = ap.parse_args()
    np, _, _ = bf.modules(TOOL)
    d = args.folder
    if not os.path.isdir(d):
        bf.fail(TOOL, f"{d} is not a folder (the demo's output folder)")
    geom = os.path.normpath(args.geometry)
    strait = os.path.basename(geom)
    try:
        with open(os.path.join(geom, "strait.json"), encoding="utf-8") as f:
            name = json.load(f).get("name", strait)
    except (OSError, ValueError) as e:
        bf.fail(TOOL, f"--geometry {args.geometry}: cannot read its strait.json ({e})")
    scen = os.path.join(d, f"{strait}-scenarios.h5")
    if not os.path.exists(scen):
        bf.fail(TOOL, f"{scen} does not exist: run the sweep first (make demo)")
    mean, low = f"{args.mean_delta_eta:+.2f}", f"{args.low_delta_eta:+.2f}"
    bf.read_scenario(TOOL, scen, args.mean_delta_eta)  # a readable scenario file with the mean state, or a clear error
    lines = [f"# bogaz demo: the {name.split(' (')[0]}", ""]
    with bf.open_scenario(TOOL, scen) as f:
        m = f["mesh"]
        lines += [f"Mesh: {len(m['nodes'])} nodes, {len(m['triangles'])} triangles ({bf.text(m.attrs['crs'])}); "
                  "depth from the analytic depth model (not surveyed bathymetry).", "",
                  "## Current scenarios (swe-solve)", "",
                  "| Δη (m) | Newton iterations | flux (m³/s, + southward) | peak speed (m/s) | north-going share of the water (%) |",
                  "|---|---|---|---|---|"]
        for de, g in bf.scenario_list(TOOL, scen):
            s = f["scenarios"][g]
            u, v = s["u"][...], s["v"][...]
            flux = np.median(s["station_flux_m3s"][...])
            share = s["region_north_going_share"][...]
            lines.append(f"| {de:+.2f} | {int(s.attrs['newton_iterations'])} | {flux:,.0f} | {np.hypot(u, v).max():.2f} | {100 * share.mean():.0f} |")
    # orkoz: the Bosphorus's name of its reversed surface current (the strait with an orkoz event file)
    has_orkoz = os.path.exists(os.path.join(geom, "orkoz-event.txt"))
    low_label = ("orkoz current" if has_orkoz else "reversed current") if args.low_delta_eta < 0 else "current"
    lines += ["", f"![current at {mean} m](currents_{mean}.png)", f"![{low_label} at {low.replace('-', '−')} m](currents_{low}.png)", "",
              "## Risk by region (traffic-risk)", ""]
    md = os.path.join(d, "risk_comparison.md")
    if os.path.exists(md):
        with open(md) as f:
            lines += [f.read().strip(), ""]
    lines += ["![risk against Δη](risk_comparison.png)", f"![risk map at {mean} m](risk_{mean}.png)", ""]
    for stem, title, fig in (("annual_risk", "Annual risk over the Δη climatology (annual_risk.py)", "annual_risk.png"),
                             ("record_comparison", "The model against the record (compare_record.py)", None)):
        md = os.path.join(d, stem + ".md")
        if os.path.exists(md):
            with open(md) as f:
                lines += [f"## {title}", "", f.read().strip(), ""]
            if fig and os.path.exists(os.path.join(d, fig)):
                lines += [f"![risk against Δη by category over the climatology]({fig})", ""]
        elif stem == "record_comparison" and not os.path.exists(os.path.join(geom, "casualties.json")):
            lines += [f"## {title}", "", f"Skipped: the strait folder ({args.geometry}) has no casualty record "
                      "(casualties.json).", ""]
    ev = os.path.join(d, "orkoz_event.md")
    if os.path.exists(ev):
        with open(ev) as f:
            text = f.read().strip().split("\n", 1)[1]  # the example's own title gives way to a section
        lines += ["## A transient orkoz event (swe-solve --event, traffic-risk --time)", "",
                  f"The event of `{args.geometry}/orkoz-event.txt` on an 80 m mesh; the row \"mean state\" is the traffic "
                  "entering at 0 h, in the event's three calm hours: the mean state on that mesh.", text.strip(), ""]
    lines += [
              "The ship runs use the LOS-PID autopilot (the default) with the pilot errors ε and τ; the study's "
              "manoeuvre decider is selectable (`--autopilot study`; see vessel/README.md for its lane keeping "
              "and speed). Expected accidents are IWRAP-style candidates × IALA causation factors."]
    out = os.path.join(d, "REPORT.md")
    with open(out + ".tmp", "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(out + ".tmp", out)
    print(f"{TOOL}: wrote {out}")


if __name__ == "__main__":
    main()
