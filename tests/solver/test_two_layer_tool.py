#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""swe-solve with the two-layer column, on the synthetic straight strait (tests/straight_strait.py).

A sweep of two delta eta: both scenarios carry the lower layer as the format says, each layer's flux is
the same through every station (a steady state conserves each layer), the upper layer flows south, the interface
lies between bed and surface; an event with two layers writes its levels at the output times, starting from the
steady state and nearing the next one; and the memory check counts
two layers' unknowns. Run: test_two_layer_tool.py SWE_SOLVE
"""
import os
import re
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import bogaz_test as bt  # noqa: E402
import straight_strait as ss  # noqa: E402

(solve,) = bt.arguments(1)
h5py, np = bt.h5py_numpy()

LOWER = ["u_lower", "v_lower", "u_lower_edge", "v_lower_edge", "interface"]
# How near the event's upper flux comes to the steady state's 3 h after its ramp ends (measured 2.41 % above it; 2.3 %
# from the start a march from rest in one stage reached, 3e-8 apart, and 2.4 % before the critical thickness was
# smoothed: the exchange adjusts over about a day)
EVENT_APPROACH = 0.05
# The event runs on to 26 h, past where its Newton solves stalled (25.5 h, at the open-south end where both layers
# left near critical, before the critical thickness was smoothed there: README "Two-layer events"); then its upper
# flux is within this of the steady state (measured 0.67 % above it; 0.63 % from the one-stage march's start)
EVENT_END_S = 93600.0
EVENT_SETTLED = 0.02
SECTIONS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "examples", "two_layer_sections.py")
# the sections' layers fill the column to the surface's level (|eta| <= 0.35 m here), and their flux from 2,000 samples of
# the linearly interpolated vertex values nears the solver's residual-consistent one (measured 1.6-2.0 % above it on this
# 200 m mesh, five triangles across; within 1.1 % on the Bosphorus at 80 m)
SECTION_COLUMN_M = 0.5
SECTION_FLUX = 0.04

with tempfile.TemporaryDirectory() as tmp:
    strait = ss.build(os.path.join(tmp, "straight"))
    out = os.path.join(tmp, "two.h5")
    r = bt.run([solve, "--geometry", strait, "--resolution", "200", "--column", "two-layer", "--delta-eta", "0.1,0.35", "--out", out],
               timeout=600)
    bt.expect(r.returncode == 0, f"two-layer sweep: {bt.status(r)}")
    bt.expect("two layers: densities" in r.stdout and "Jarosz" in r.stdout, f"the run names its two-layer parameters:\n{r.stdout[-800:]}")
    steady = {}
    if r.returncode == 0:
        with h5py.File(out, "r") as f:
            names = sorted(f["scenarios"])
            bt.expect(names == ["deta_+0.100", "deta_+0.350"], f"scenarios {names}")
            for name in names:
                g = f["scenarios"][name]
                bt.expect(bt.text(g.attrs.get("water_column", b"")) == "two-layer", f"{name}: water_column {g.attrs.get('water_column')}")
                missing = [d for d in LOWER + ["station_flux_lower_m3s"] if d not in g]
                bt.expect(not missing, f"{name}: lower-layer datasets missing {missing}")
                if missing:
                    continue
                up, lo = g["station_flux_m3s"][:], g["station_flux_lower_m3s"][:]
                steady[name] = up
                st = [bt.text(s) for s in g["station_flux_lower_m3s"].attrs["station_names"]]
                bt.expect(st == ss.STATION_NAMES, f"{name}: lower-layer flux stations {st}")
                bt.expect(up.min() > 1000, f"{name}: the upper layer flows south through every station: {up}")
                spread_up = np.ptp(up) / np.abs(up).max()
                spread_lo = np.ptp(lo) / np.abs(up).max()
                bt.expect(spread_up < 1e-8, f"{name}: upper-layer flux differs between stations by {spread_up:.2e} of it: {up}")
                bt.expect(spread_lo < 1e-5, f"{name}: lower-layer flux differs between stations by {spread_lo:.2e} of the upper's: {lo}")
                zeta, depth = g["interface"][:], f["mesh"]["depth"][:]
                bt.expect(np.all(zeta >= -depth - 1e-12) and np.all(zeta <= g["eta"][:] + 1e-12),
                          f"{name}: interface outside [bed, surface]: {zeta.min():.3f} .. {zeta.max():.3f}")
                bt.expect(g.attrs["rho_lower_kg_m3"] == 1028.0, f"{name}: rho_lower_kg_m3 {g.attrs['rho_lower_kg_m3']}")

        # examples/two_layer_sections.py on the 0.35 m scenario: the layers fill each section's column, and its
        # sampled fluxes (vertex values, linearly interpolated) agree with the solver's station fluxes
        table = os.path.join(tmp, "sections.md")
        r = bt.run([sys.executable, SECTIONS, out, "--geometry", strait, "--delta-eta", "0.35", "--out", table])
        bt.expect(r.returncode == 0 and os.path.exists(table), f"two_layer_sections.py: {bt.status(r)}")
        if r.returncode == 0:
            rows = [ln.split("|")[1:-1] for ln in open(table, encoding="utf-8") if ln.startswith("| ") and not ln.startswith("| station")]
            bt.expect([c[0].strip() for c in rows] == ss.STATION_NAMES, f"two_layer_sections.py: stations {[c[0] for c in rows]}")
            for c in rows:
                depth, h1, h2 = (float(c[k]) for k in (1, 3, 4))
                q1, qf = (float(x.replace(",", "")) for x in c[7].split(", "))
                bt.expect(abs(h1 + h2 - depth) < SECTION_COLUMN_M, f"{c[0].strip()}: H1 {h1} + H2 {h2} against the depth {depth}")
                bt.expect(abs(q1 - qf) < SECTION_FLUX * abs(qf), f"{c[0].strip()}: sampled upper flux {q1} against the file's {qf}")


    # an event with two layers: delta eta from 0.1 to 0.35 m in an hour, then held to 26 h; levels every 30 min
    ev = os.path.join(tmp, "ramp.txt")
    with open(ev, "w") as fp:
        fp.write(f"name ramp\ntime_step_s 600\noutput_every_s 1800\n0 0.1 0 0\n3600 0.35 0 0\n{EVENT_END_S:g} 0.35 0 0\n")
    evout = os.path.join(tmp, "ev.h5")
    r = bt.run([solve, "--geometry", strait, "--resolution", "200", "--column", "two-layer", "--event", ev, "--out", evout], timeout=900)
    bt.expect(r.returncode == 0, f"two-layer event: {bt.status(r, 400)}")
    if r.returncode == 0 and steady:
        with h5py.File(evout, "r") as f:
            g = f["scenarios"]["event_ramp"]
            levels = sorted(k for k in g if re.fullmatch(r"t\d{6}", k))
            times = [float(g[k].attrs["time_s"]) for k in levels]
            bt.expect(times == [1800.0 * k for k in range(int(EVENT_END_S / 1800) + 1)],
                      f"two-layer event: levels at the output times (adaptive steps): {times}")
            depth = f["mesh"]["depth"][:]
            for k in levels:
                lv = g[k]
                missing = [d for d in LOWER + ["station_flux_lower_m3s"] if d not in lv]
                bt.expect(not missing, f"event level {k}: lower-layer datasets missing {missing}")
                if missing:
                    continue
                zeta = lv["interface"][:]
                bt.expect(np.all(zeta >= -depth - 1e-12) and np.all(zeta <= lv["eta"][:] + 1e-12),
                          f"event level {k}: interface outside [bed, surface]: {zeta.min():.3f} .. {zeta.max():.3f}")
            first, last = g[levels[0]]["station_flux_m3s"][:], g[levels[min(8, len(levels) - 1)]]["station_flux_m3s"][:]
            d0 = np.abs(first - steady["deta_+0.100"]).max() / steady["deta_+0.100"].max()
            bt.expect(d0 < 1e-6, f"two-layer event: starts from the steady state at 0.1 m (flux off by {d0:.1e}): {first}")
            d1 = np.abs(last - steady["deta_+0.350"]).max() / steady["deta_+0.350"].max()
            bt.expect(d1 < EVENT_APPROACH, f"two-layer event: 3 h after the ramp the upper flux is within {EVENT_APPROACH:.0%} of the "
                      f"steady state at 0.35 m (off by {d1:.2%}): {last.round(0)} against {steady['deta_+0.350'].round(0)}")
            end = g[levels[-1]]["station_flux_m3s"][:]
            d2 = np.abs(end - steady["deta_+0.350"]).max() / steady["deta_+0.350"].max()
            bt.expect(d2 < EVENT_SETTLED, f"two-layer event: at {EVENT_END_S / 3600:g} h the upper flux is within {EVENT_SETTLED:.0%} of the "
                      f"steady state at 0.35 m (off by {d2:.2%}): {end.round(0)}")
        # the sections of an event's level: its two-layer parameters are the event group's
        r = bt.run([sys.executable, SECTIONS, evout, "--geometry", strait, "--scenario-name", "event_ramp", "--time", "14400"])
        rows = [ln for ln in r.stdout.splitlines() if ln.startswith("| ") and not ln.startswith("| station")]
        bt.expect(r.returncode == 0 and "t = 14400 s" in r.stdout and len(rows) == len(ss.STATION_NAMES),
                  f"two_layer_sections.py on the event at 4 h: {bt.status(r)}")

    # the memory check counts two layers: the refusal at 5 m names twice the single layer's unknowns
    counts = []
    for column in ("upper-layer", "two-layer"):
        r = bt.run([solve, "--resolution", "5", "--column", column, "--out", os.path.join(tmp, "big.h5")], timeout=120)
        m = re.search(r"about \d+ nodes, (\d+) unknowns", r.stdout + r.stderr)
        bt.expect(r.returncode != 0 and m, f"--resolution 5 --column {column}: refused naming its unknowns: {bt.status(r)}")
        counts.append(int(m.group(1)) if m else 0)
    bt.expect(counts[1] == 2 * counts[0] and counts[0] > 0, f"unknowns named at 5 m, one and two layers: {counts}")

bt.finish("swe-solve two-layer")
