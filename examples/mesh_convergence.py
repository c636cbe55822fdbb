#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Mesh-convergence study of a strait's steady scenarios: swe-solve at a sequence of resolutions with a
constant ratio, then per quantity (the flux, the peak speed, every region's peak and mean speed) the
observed order, the Richardson limit, each level's error against it and the grid convergence index.

Each level is one `swe-solve --resolution R --delta-eta LIST` sweep (run under `nice`, one at a time;
a level whose scenario file is already in --work is read again, not rerun, unless --rerun). The
quantities are the scenario file's own diagnostics (solver/FORMAT.md): the flux is the station table
`station_flux_m3s` at the middle station (the flux swe-solve prints; every station carries the same
flux at a converged steady state), the peak speed the largest of `region_peak_speed_ms` (the largest
speed over the P2 nodes), and each region's `region_peak_speed_ms` and `region_mean_speed_ms`.

Analysis (Roache 1998, Celik et al. 2008, J. Fluids Eng. 130, 078001), on the three finest levels
h1 < h2 = r h1 < h3 = r^2 h1 with values f1, f2, f3:
  e21 = f2 - f1, e32 = f3 - f2; monotone when e21 e32 > 0, oscillatory when e21 e32 < 0;
  observed order p = ln(e32 / e21) / ln r;
  Richardson limit f_inf = f1 + (f1 - f2) / (r^p - 1); error model f(h) = f_inf + C h^p, C = (f1 - f_inf) / h1^p;
  GCI_fine = Fs |e21 / f1| / (r^p - 1) with Fs = 1.25, reported where the order is credible
  (ORDER_RANGE below). With a fourth level the asymptotic range is checked: the next coarser triplet
  h2, h3, h4 must be monotone too, with an order within a factor ASYMPTOTIC_FACTOR of p; a quantity
  whose finest triplet alone gives an order is "not-asymptotic" (Roache: Richardson extrapolation
  holds only in the asymptotic range), and its limit is not claimed. Since its levels change
  monotonically, its change from the default to the finest level is a lower bound of its error.
  An oscillatory quantity, a not-converging one (p < 0: the changes grow with
  refinement), one with an order outside that range or a not-asymptotic one gets no model:
  its error at the default is bounded by the spread of the three finest levels instead (reported as
  such). A quantity whose three finest levels agree within CONVERGED_REL is converged (p undefined,
  error below that).

Outputs: PREFIX.json (format bogaz-mesh-convergence, version 2, which added the status
"not-asymptotic": the levels with nodes, unknowns, wall
time and peak memory; per delta eta and quantity the values, order, limit, C, errors and GCI),
PREFIX.csv, PREFIX.md (markdown tables) and PREFIX.png (each quantity's change from one level to the
next finer, relative to its finest value, against h, log axes: a converging quantity's changes fall
with slope p). --result FILE also writes the JSON there (swe-solve reads it from the geometry folder as
mesh-convergence.json and writes the error at a scenario's resolution into the scenario file: the
flux's and peak speed's as attributes, every region's peak and mean speed as region datasets). Each
regional quantity region_peak_speed[i] / region_mean_speed[i] records in "where" the region's name
from the scenario file; swe-solve refuses a study whose regions are not the mesh's by count and name.

Run with Debian's python3 (h5py, numpy, matplotlib):
  /usr/bin/python3 examples/mesh_convergence.py --swe-solve build/solver/swe-solve --work out/convergence \\
      --out out/mesh-convergence --result data/bosphorus/mesh-convergence.json
"""
import argparse
import json
import math
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bogaz_files as bf  # noqa: E402

TOOL = "mesh_convergence"
FORMAT, VERSION = "bogaz-mesh-convergence", 2
SAFETY_FACTOR = 1.25          # Roache's Fs for a three-grid study
ORDER_RANGE = (0.3, 4.0)      # credible observed orders: P2 velocity is at most third order; below 0.3, r^p - 1 < 0.11 multiplies the last change by more than 9
ASYMPTOTIC_FACTOR = 2.0       # the coarser triplet's order within [p / 2, 2 p] of the finest's: in the asymptotic range
CONVERGED_REL = 1e-5          # three finest levels within this (relative): converged, no order to observe
TARGET_REL = 0.02            # the target: every figure within 2 % of its limit
DEFAULT_RESOLUTIONS = "80,56.57,40,28.28,20,14.14,10"
DEFAULT_DELTA_ETA = "0.35,0.77,-0.20"
DEFAULT_RESOLUTION = 40.0     # BOGAZ_MESH_DEFAULT_RESOLUTION (mesh/bogaz_mesh.h)


def parse_list(name, text):
    try:
        vals = [float(t) for t in text.split(",") if t.strip()]
    except ValueError:
        bf.fail(TOOL, f"{name} '{text}': expected comma-separated numbers")
    if not vals:
        bf.fail(TOOL, f"{name} needs at least one value")
    return vals


def run_level(args, res, deta, path):
    """One swe-solve sweep at resolution res (m) into path; returns wall seconds and peak RSS (bytes)."""
    log = path[:-3] + ".log"
    cmd = ["nice", "-n", str(args.nice), args.swe_solve, "--geometry", args.geometry, "--resolution", f"{res:g}",
           "--delta-eta", ",".join(f"{d:g}" for d in deta), "--out", path]
    print(f"{TOOL}: {' '.join(cmd)}", flush=True)
    t0 = time.monotonic()
    with open(log, "w") as fp:
        p = subprocess.Popen(cmd, stdout=fp, stderr=subprocess.STDOUT)
        _, status, ru = os.wait4(p.pid, 0)  # this child's own resource use (nice execs swe-solve in place)
        p.returncode = os.waitstatus_to_exitcode(status)
    wall = time.monotonic() - t0
    if p.returncode != 0:
        bf.fail(TOOL, f"swe-solve at {res:g} m failed (exit {p.returncode}); see {log}")
    meta = {"resolution_m": res, "wall_s": wall, "cpu_s": ru.ru_utime + ru.ru_stime, "max_rss_bytes": ru.ru_maxrss * 1024,
            "load_average_1min": os.getloadavg()[0], "command": cmd[3:]}
    with open(path[:-3] + ".run.json", "w") as fp:
        json.dump(meta, fp, indent=1)
    return meta


def read_level(np, h5py, path, deta):
    """Nodes, unknowns, per-scenario seconds and the quantities of each delta eta of one level's file."""
    out = {}
    with bf.open_scenario(TOOL, path) as f:
        nodes = int(f["mesh/nodes"].shape[0])
        tris = int(f["mesh/triangles"].shape[0])
        groups = f["scenarios"]
        for d in deta:
            found = [g for g in groups if abs(float(groups[g].attrs["delta_eta_m"]) - d) < 1e-6]
            if not found:
                bf.fail(TOOL, f"{path} has no scenario at delta eta {d:+.3f} m")
            g = groups[found[0]]
            flux = g["station_flux_m3s"][...]
            stations = [bf.text(s) for s in g["station_flux_m3s"].attrs["station_names"]]
            peak = g["region_peak_speed_ms"][...]
            mean = g["region_mean_speed_ms"][...]
            regions = [bf.text(s) for s in g["region_peak_speed_ms"].attrs["region_names"]]
            mid = len(flux) // 2
            q = {"flux": (float(flux[mid]), "m3/s", f"station {stations[mid]}"),
                 "peak_speed": (float(peak.max()), "m/s", "whole strait")}
            for k, r in enumerate(regions):
                q[f"region_peak_speed[{k}]"] = (float(peak[k]), "m/s", r)
                q[f"region_mean_speed[{k}]"] = (float(mean[k]), "m/s", r)
            out[d] = {"quantities": q, "seconds": float(g.attrs["seconds"]), "unknowns": int(g.attrs["unknowns"]),
                      "station_flux_spread": float((flux.max() - flux.min()) / abs(flux[mid])) if flux[mid] else None}
    return nodes, tris, out


def analyse(hs, fs, r, h_default):
    """Order, limit, error model and GCI of one quantity from its values fs at resolutions hs
    (ascending h; the first three are the finest)."""
    h1, f1, f2, f3 = hs[0], fs[0], fs[1], fs[2]
    e21, e32 = f2 - f1, f3 - f2
    res = {"status": None, "p": None, "resolution_for_target_m": None, "limit": None, "C": None, "gci_fine": None, "rel_error": None,
           "rel_error_default": None, "rel_error_default_model": None, "spread_finest": None}
    scale = max(abs(f1), 1e-300)
    spread = (max(fs[:3]) - min(fs[:3])) / scale
    res["spread_finest"] = spread
    idef = min(range(len(hs)), key=lambda i: abs(hs[i] - h_default))
    have_default = abs(hs[idef] - h_default) < 1e-6 * h_default
    if spread < CONVERGED_REL:
        res["status"] = "converged"
        res["rel_error_default"] = abs(fs[idef] - f1) / scale if have_default else None
        return res
    if e21 * e32 < 0:
        res["status"] = "oscillatory"
    elif e21 == 0 or e32 == 0:
        res["status"] = "oscillatory"  # a level repeats its neighbour: no order can be observed
    if res["status"] == "oscillatory":
        # no limit: the default's difference to the finest level and the finest spread are what is known
        res["rel_error_default"] = abs(fs[idef] - f1) / scale if have_default else None
        return res
    p = math.log(e32 / e21) / math.log(r)
    res["p"] = p
    if not (ORDER_RANGE[0] <= p <= ORDER_RANGE[1]):
        # p < 0: the changes grow as the mesh is refined, the levels are not converging
        res["status"] = "not-converging" if p < 0 else "order-not-credible"
        res["rel_error_default"] = abs(fs[idef] - f1) / scale if have_default else None
        return res
    # the coarser triplet's order, when there is one: whether the levels are in the asymptotic range
    if len(fs) >= 4:
        a, b = fs[2] - fs[1], fs[3] - fs[2]
        res["p_coarser"] = math.log(b / a) / math.log(r) if a * b > 0 else None
        pc = res["p_coarser"]
        if pc is None or not (p / ASYMPTOTIC_FACTOR <= pc <= ASYMPTOTIC_FACTOR * p):
            res["status"] = "not-asymptotic"
            # monotone levels: the limit lies beyond the finest, so the change to it bounds the error below
            res["rel_error_lower_bound"] = [abs(f - f1) / scale for f in fs]
            res["rel_error_default"] = abs(fs[idef] - f1) / scale if have_default else None
            return res
    res["status"] = "monotone"
    limit = f1 + (f1 - f2) / (r ** p - 1)
    C = (f1 - limit) / h1 ** p
    res["limit"], res["C"] = limit, C
    res["gci_fine"] = SAFETY_FACTOR * abs(e21 / f1) / (r ** p - 1)
    res["rel_error"] = [abs(f - limit) / abs(limit) for f in fs]
    if have_default:
        res["rel_error_default"] = res["rel_error"][idef]
    res["rel_error_default_model"] = abs(C) * h_default ** p / abs(limit)
    # the resolution at which the model's error is TARGET_REL (an extrapolation below the finest level)
    res["resolution_for_target_m"] = (TARGET_REL * abs(limit) / abs(C)) ** (1 / p) if C != 0 else None
    return res


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--swe-solve", default="build/solver/swe-solve", help="the swe-solve executable (default %(default)s)")
    ap.add_argument("--geometry", default="data/bosphorus", help="strait folder (default %(default)s)")
    ap.add_argument("--resolutions", default=DEFAULT_RESOLUTIONS,
                    help="resolutions, m, comma-separated, with a constant ratio (default %(default)s)")
    ap.add_argument("--delta-eta", default=DEFAULT_DELTA_ETA, help="delta eta values, m (default %(default)s)")
    ap.add_argument("--default-resolution", type=float, default=DEFAULT_RESOLUTION,
                    help="the resolution whose error is reported, m (default %(default)s)")
    ap.add_argument("--work", default="out/convergence", help="folder of the levels' scenario files and logs (default %(default)s)")
    ap.add_argument("--out", default="out/mesh-convergence", help="prefix of the .json/.csv/.md/.png outputs (default %(default)s)")
    ap.add_argument("--result", help="also write the JSON here (e.g. data/bosphorus/mesh-convergence.json)")
    ap.add_argument("--nice", type=int, default=10, help="nice level of the swe-solve runs (default %(default)s)")
    ap.add_argument("--rerun", action="store_true", help="rerun levels whose scenario file exists")
    args = ap.parse_args()
    np, h5py, plt = bf.modules(TOOL)

    hs = sorted(parse_list("--resolutions", args.resolutions))
    deta = parse_list("--delta-eta", args.delta_eta)
    if len(hs) < 3:
        bf.fail(TOOL, "--resolutions needs at least three levels")
    if any(h <= 0 for h in hs):
        bf.fail(TOOL, "--resolutions must be positive")
    ratios = [hs[i + 1] / hs[i] for i in range(len(hs) - 1)]
    r = ratios[0]
    if r < 1.1 or any(abs(q - r) > 1e-3 * r for q in ratios):
        bf.fail(TOOL, f"--resolutions must have a constant ratio above 1.1 (ratios {', '.join(f'{q:.4f}' for q in ratios)})")
    os.makedirs(args.work, exist_ok=True)

    # run the levels coarse to fine (the finest is the costliest: a failure there keeps the others)
    levels = {}
    for h in sorted(hs, reverse=True):
        path = os.path.join(args.work, f"level_{h:g}m.h5")
        meta_path = path[:-3] + ".run.json"
        if args.rerun or not (os.path.exists(path) and os.path.exists(meta_path)):
            meta = run_level(args, h, deta, path)
        else:
            with open(meta_path) as fp:
                meta = json.load(fp)
            print(f"{TOOL}: {path}: read again (--rerun to solve it anew)", flush=True)
        nodes, tris, per = read_level(np, h5py, path, deta)
        levels[h] = {"resolution_m": h, "nodes": nodes, "triangles": tris, "unknowns": per[deta[0]]["unknowns"],
                     "wall_s": meta["wall_s"], "cpu_s": meta.get("cpu_s"), "max_rss_gb": meta["max_rss_bytes"] / 1e9,
                     "load_average_1min": meta.get("load_average_1min"),
                     "scenario_seconds": {f"{d:+.3f}": per[d]["seconds"] for d in deta},
                     "station_flux_spread": {f"{d:+.3f}": per[d]["station_flux_spread"] for d in deta}, "per": per}

    result = {"format": FORMAT, "format_version": VERSION, "geometry": args.geometry,
              "generated_by": "examples/mesh_convergence.py",
              "method": "Richardson extrapolation on the three finest levels (Roache 1998; Celik et al. 2008); "
                        "f(h) = limit + C h^p, relative error |C| h^p / |limit|",
              "refinement_ratio": r, "safety_factor": SAFETY_FACTOR, "credible_order_range": list(ORDER_RANGE),
              "converged_rel": CONVERGED_REL, "target_rel": TARGET_REL, "default_resolution_m": args.default_resolution,
              "fit_resolutions_m": hs[:3],
              "levels": [{k: v for k, v in levels[h].items() if k != "per"} for h in hs], "delta_eta": []}
    rows = []
    for d in deta:
        qs = levels[hs[0]]["per"][d]["quantities"]
        entry = {"delta_eta_m": d, "quantities": []}
        for key, (_, units, where) in qs.items():
            fs = [levels[h]["per"][d]["quantities"][key][0] for h in hs]
            a = analyse(hs, fs, r, args.default_resolution)
            q = {"name": key, "units": units, "where": where, "values": fs}
            q.update(a)
            entry["quantities"].append(q)
            rows.append((d, q))
        result["delta_eta"].append(entry)

    text = json.dumps(result, indent=1, ensure_ascii=False, allow_nan=False) + "\n"
    bf.write_text(args.out + ".json", text)
    if args.result:
        bf.write_text(args.result, text)

    # CSV: one row per delta eta, quantity and level
    fmt = lambda v: "" if v is None else f"{v:.8g}"  # noqa: E731
    csv = ["delta_eta_m,quantity,where,units,resolution_m,nodes,value,rel_error_vs_limit,status,p,limit,C,gci_fine"]
    for d, q in rows:
        for i, h in enumerate(hs):
            csv.append(f"{d:+.3f},{q['name']},\"{q['where']}\",{q['units']},{h:g},{levels[h]['nodes']},{q['values'][i]:.8g},"
                       f"{fmt(q['rel_error'][i] if q['rel_error'] else None)},{q['status']},{fmt(q['p'])},{fmt(q['limit'])},"
                       f"{fmt(q['C'])},{fmt(q['gci_fine'])}")
    bf.write_text(args.out + ".csv", "\n".join(csv) + "\n")

    # markdown
    pct = lambda v: "" if v is None else f"{100 * v:.2f} %"  # noqa: E731
    num = lambda v, f="{:.3f}": "" if v is None else f.format(v)  # noqa: E731
    md = [f"# Mesh convergence ({args.geometry}), ratio {r:.4f}, fit on {', '.join(f'{h:g}' for h in hs[:3])} m\n",
          "| resolution (m) | nodes | unknowns | wall (s) | CPU (s) | memory (GB) |", "|---|---|---|---|---|---|"]
    for h in hs:
        L = levels[h]
        md.append(f"| {h:g} | {L['nodes']:,} | {L['unknowns']:,} | {L['wall_s']:.1f} | {num(L['cpu_s'], '{:.1f}')} | {L['max_rss_gb']:.2f} |")
    for d in deta:
        md += ["", f"## delta eta {d:+.2f} m", "",
               "| quantity | where | " + " | ".join(f"{h:g} m" for h in hs) + " | status | p | limit | GCI fine | error at "
               f"{args.default_resolution:g} m | h for {100 * TARGET_REL:g} % (m) |", "|---|---|" + "---|" * len(hs) + "---|---|---|---|---|---|"]
        for dd, q in rows:
            if dd != d:
                continue
            f = "{:.0f}" if q["units"] == "m3/s" else "{:.4f}"
            err = pct(q["rel_error_default"])
            if q["status"] == "not-asymptotic" and err:
                err = "≥ " + err + " (vs finest)"
            elif q["status"] != "monotone" and err:
                err += " (vs finest)"
            md.append(f"| {q['name']} | {q['where']} | " + " | ".join(f.format(v) for v in q["values"]) +
                      f" | {q['status']} | {num(q['p'], '{:.2f}')} | {num(q['limit'], f)} | {pct(q['gci_fine'])} | {err} |"
                      f" {num(q['resolution_for_target_m'], '{:.1f}')} |")
    bf.write_text(args.out + ".md", "\n".join(md) + "\n")

    # figure: each quantity's change from a level to the next finer, relative to its finest value
    fig, axes = plt.subplots(1, len(deta), figsize=(5.2 * len(deta), 4.6), squeeze=False)
    for ax, d in zip(axes[0], deta):
        for dd, q in rows:
            if dd != d or q["name"] == "peak_speed" or q["name"].startswith("region_peak"):
                continue  # the peaks: a node's value, oscillating from mesh to mesh
            main_q = q["name"] == "flux"
            fs = q["values"]
            ch = [abs(fs[i + 1] - fs[i]) / max(abs(fs[0]), 1e-300) for i in range(len(fs) - 1)]
            ax.loglog(hs[1:], [max(c, 1e-8) for c in ch], "o-" if main_q else ".-", lw=2 if main_q else 0.6,
                      alpha=1 if main_q else 0.5, label="flux" if main_q else None)
        for slope, ls in ((1, "-."), (2, "--")):
            ax.loglog(hs[1:], [0.004 * (h / hs[1]) ** slope for h in hs[1:]], color="gray", ls=ls, lw=0.8, label=f"order {slope}")
        ax.axvline(args.default_resolution, color="k", ls=":", lw=0.8, label="default")
        ax.set_xlabel("coarser level's resolution h (m)")
        ax.set_ylabel("|f(h) - f(h / r)| / |f(finest)|")
        ax.set_title(f"delta eta {d:+.2f} m (thin: regions' mean speed)", fontsize=9)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out + ".png.tmp", dpi=120, format="png")
    os.replace(args.out + ".png.tmp", args.out + ".png")
    print(f"{TOOL}: wrote {args.out}.json, .csv, .md, .png" + (f" and {args.result}" if args.result else ""))


if __name__ == "__main__":
    main()
