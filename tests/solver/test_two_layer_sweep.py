#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""A two-layer sweep by continuation in delta eta, against the same sweep with every scenario from rest.

On the synthetic straight strait (tests/straight_strait.py, 200 m mesh), delta eta 0.1, 0.12 and 0.35 m:
- each scenario of the default sweep (each from its neighbour's state) is the state reached from rest;
- the 0.02 m step to 0.12 m takes fewer pseudo-time steps than the march from rest (measured 16 against 40);
- no scenario's final march takes more steps than the one from rest (a neighbour's march is held to the steps
  of the last march from rest, then the scenario is marched from rest);
- a neighbour's march that cannot converge within them (a first step of 1 ms) falls back to the march from rest,
  which then gives the same steps and state as the sweep from rest;
- the march from rest in stages of h_min (the default) reaches the state of the march in one stage
  (-swe_ptc_h_start 0), in five marches whose steps newton_iterations counts.
A sweep in the lower layer's density too (--rho-lower 1028,1027: solved in increasing order), 0.1 and 0.35 m:
- its scenarios are named by both, carry their density, and are the states reached from rest, the 1028 ones
  also those of the sweep at the default density (1028);
- each scenario at 1028 starts from the state at 1027 at its delta eta, in fewer steps than from rest
  (measured 12 against 39 at 0.1 m);
- a delta eta is then ambiguous: examples/two_layer_sections.py refuses it naming the scenarios, and takes a name;
- bad densities are refused before anything is written: with one layer, below the upper layer's 1012, given
  twice (-swe_rho_lower), several for an event.
Run: test_two_layer_sweep.py SWE_SOLVE
"""
import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import bogaz_test as bt  # noqa: E402
import straight_strait as ss  # noqa: E402

(solve,) = bt.arguments(1)
SECTIONS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "examples", "two_layer_sections.py")
h5py, np = bt.h5py_numpy()

FIELDS = ["u", "v", "eta", "u_lower", "v_lower", "interface"]
# both marches stop at Newton's tolerance (1e-10 of the residual at rest): measured here up to 2.7e-9 of a field's
# largest value (the lower layer's v at 0.12 m), on the Bosphorus at 80 m up to 1.4e-7; another steady state of the
# straight strait differed by 0.06 % in flux
SAME_STATE = 1e-6
DETA = "0.1,0.12,0.35"


def sweep(tmp, name, deta, *extra):
    out = os.path.join(tmp, name + ".h5")
    r = bt.run([solve, "--geometry", strait, "--resolution", "200", "--column", "two-layer", "--delta-eta", deta, "--out", out, *extra],
               timeout=300)
    bt.expect(r.returncode == 0, f"{name} sweep: {bt.status(r)}")
    states = {}
    if r.returncode == 0:
        with h5py.File(out, "r") as f:
            for s, g in f["scenarios"].items():
                states[s] = ({d: g[d][:] for d in FIELDS}, int(g.attrs["newton_iterations"]), float(g.attrs["rho_lower_kg_m3"]),
                             bt.text(g.attrs.get("steady_start", "")), int(g.attrs.get("newton_iterations_total", -1)))
    return states, r.stdout


def same(a, b, what):
    for d in FIELDS:
        scale = max(np.abs(b[d]).max(), 1e-30)
        err = np.abs(a[d] - b[d]).max() / scale
        bt.expect(err <= SAME_STATE, f"{what}: {d} differs by {err:.2e} of its largest value (allowed {SAME_STATE:g})")


with tempfile.TemporaryDirectory() as tmp:
    strait = ss.build(os.path.join(tmp, "straight"))
    warm, _ = sweep(tmp, "neighbour", DETA)
    rest, _ = sweep(tmp, "rest", DETA, "-swe_sweep_from_rest")
    bt.expect(sorted(warm) == sorted(rest) == ["deta_+0.100", "deta_+0.120", "deta_+0.350"], f"scenarios {sorted(warm)}, {sorted(rest)}")
    for name in sorted(set(warm) & set(rest)):
        same(warm[name][0], rest[name][0], f"{name}, neighbour's start against rest")
        bt.expect(warm[name][1] <= rest[name][1], f"{name}: {warm[name][1]} steps from the neighbour, at most the {rest[name][1]} from rest")
    if "deta_+0.120" in warm and "deta_+0.120" in rest:
        bt.expect(warm["deta_+0.120"][1] < rest["deta_+0.120"][1],
                  f"0.12 m from the state at 0.1 m: {warm['deta_+0.120'][1]} steps, fewer than the {rest['deta_+0.120'][1]} from rest")
    # where each final march started, and every step the scenario took (the abandoned march's included)
    starts = {"deta_+0.100": "rest", "deta_+0.120": "continuation from delta eta +0.100 m"}
    for name, want in starts.items():
        if name in warm:
            bt.expect(warm[name][3] == want, f"{name}: steady_start '{warm[name][3]}', expected '{want}'")
    for name in sorted(set(warm) & set(rest)):
        bt.expect(rest[name][3] == "rest", f"{name} of the sweep from rest: steady_start '{rest[name][3]}'")
        bt.expect(warm[name][4] >= warm[name][1] and rest[name][4] == rest[name][1],
                  f"{name}: newton_iterations_total {warm[name][4]} (final {warm[name][1]}), from rest {rest[name][4]} ({rest[name][1]})")
    if "deta_+0.350" in warm and warm["deta_+0.350"][3] == "rest":  # the march from 0.12 m abandoned (measured: 23 + 42 steps)
        bt.expect(warm["deta_+0.350"][4] > warm["deta_+0.350"][1],
                  f"0.35 m marched from rest after an abandoned march: total {warm['deta_+0.350'][4]}, final {warm['deta_+0.350'][1]}")
    slow, log = sweep(tmp, "fallback", "0.1,0.12", "-swe_ptc_dt0_warm", "0.001", "-info", ":sys")
    bt.expect("marching from rest" in log, "a neighbour's march that cannot converge falls back to rest, and says so (-info)")
    if "deta_+0.120" in slow and "deta_+0.120" in rest:
        same(slow["deta_+0.120"][0], rest["deta_+0.120"][0], "0.12 m after the fallback, against rest")
        bt.expect(slow["deta_+0.120"][1] == rest["deta_+0.120"][1],
                  f"0.12 m after the fallback: {slow['deta_+0.120'][1]} steps, rest's march took {rest['deta_+0.120'][1]}")

    # the march from rest in stages of h_min (the default: 2, 1.41, 1 and 0.71 m, then the model's 0.5 m) against one stage
    # (-swe_ptc_h_start 0): the same state, every stage's steps counted (on this strait the stages take more steps,
    # measured 39 against 23 at 0.1 m; on the Bosphorus fewer, README "Two-layer currents")
    one, olog = sweep(tmp, "one-stage", "0.1", "-swe_ptc_h_start", "0", "-info", ":snes")
    staged, slog = sweep(tmp, "staged", "0.1", "-info", ":snes")
    marches = {}
    for name, log in (("one stage", olog), ("stages", slog)):
        marches[name] = [int(w.split("after ")[1].split()[0]) for w in log.splitlines() if "two-layer steady solve: converged after" in w]
    bt.expect(len(marches["one stage"]) == 1 and len(marches["stages"]) == 5,
              f"marches from rest: {marches['one stage']} in one stage, {marches['stages']} in stages (want 1 and 5, -info)")
    if "deta_+0.100" in one and "deta_+0.100" in staged:
        same(staged["deta_+0.100"][0], one["deta_+0.100"][0], "0.1 m in stages against one stage")
        bt.expect(staged["deta_+0.100"][1] == sum(marches["stages"]) and one["deta_+0.100"][1] == sum(marches["one stage"]),
                  f"newton_iterations {staged['deta_+0.100'][1]} and {one['deta_+0.100'][1]}: every stage's steps {marches}")

    # the sweep in the lower layer's density
    RHO = "1028,1027"
    DENS = sorted(f"deta_{d}_rho_lower_{r}" for r in ("1027.00", "1028.00") for d in ("+0.100", "+0.350"))
    dwarm, _ = sweep(tmp, "densities", "0.1,0.35", "--rho-lower", RHO)
    drest, _ = sweep(tmp, "densities-rest", "0.1,0.35", "--rho-lower", RHO, "-swe_sweep_from_rest")
    bt.expect(sorted(dwarm) == sorted(drest) == DENS, f"density sweep's scenarios {sorted(dwarm)}, {sorted(drest)}")
    for name in sorted(set(dwarm) & set(drest)):
        bt.expect(dwarm[name][2] == float(name[-7:]), f"{name}: rho_lower_kg_m3 {dwarm[name][2]}")
        same(dwarm[name][0], drest[name][0], f"{name}, continued against rest")
    for d in ("+0.100", "+0.350"):
        name = f"deta_{d}_rho_lower_1028.00"
        if name in dwarm and f"deta_{d}" in rest:
            same(dwarm[name][0], rest[f"deta_{d}"][0], f"{name} against the sweep at the default density")
    for later in ("deta_+0.100_rho_lower_1028.00", "deta_+0.350_rho_lower_1028.00"):
        if later in dwarm:
            bt.expect(dwarm[later][3] == "continuation from lower-layer density 1027.00 kg/m^3", f"{later}: steady_start '{dwarm[later][3]}'")
        if later in dwarm and later in drest:
            bt.expect(dwarm[later][1] < drest[later][1],
                      f"{later} from the state at 1027: {dwarm[later][1]} steps, fewer than the {drest[later][1]} from rest")
    dfile = os.path.join(tmp, "densities.h5")
    if os.path.exists(dfile):
        table = os.path.join(tmp, "sections.md")
        problems = bt.refusal(bt.run([sys.executable, SECTIONS, dfile, "--geometry", strait, "--delta-eta", "0.35", "--out", table]),
                              "choose one by name")
        bt.expect(not problems and not os.path.exists(table), f"two_layer_sections.py --delta-eta 0.35 of a density sweep: {problems}")
        r = bt.run([sys.executable, SECTIONS, dfile, "--geometry", strait, "--scenario-name", "deta_+0.350_rho_lower_1027.00", "--out", table])
        bt.expect(r.returncode == 0 and os.path.exists(table), f"two_layer_sections.py --scenario-name: {bt.status(r)}")

    event = os.path.join(tmp, "event.csv")
    with open(event, "w") as f:
        f.write("name ramp\ntime_step_s 600\noutput_every_s 600\n0 0.1\n600 0.1\n")
    out = os.path.join(tmp, "bad.h5")
    for extra, message in ((["--column", "upper-layer", "--rho-lower", "1027"], "two-layer column"),
                           (["--column", "two-layer", "--rho-lower", "1000,1027"], "lower-layer density 1000"),
                           (["--column", "two-layer", "--rho-lower", "1027", "-swe_rho_lower", "1028"], "give one"),
                           (["--column", "two-layer", "--rho-lower", "1027,1028", "--event", event], "one lower-layer density")):
        r = bt.run([solve, "--geometry", strait, "--resolution", "200", "--delta-eta", "0.1", "--out", out, *extra], timeout=120)
        problems = bt.refusal(r, message)
        bt.expect(not problems and not os.path.exists(out), f"swe-solve {' '.join(extra)}: {problems}, output written: {os.path.exists(out)}")

bt.finish("two-layer sweep by continuation")
