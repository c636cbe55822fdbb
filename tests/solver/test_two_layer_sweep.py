#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""A two-layer sweep by continuation in delta eta, against the same sweep with every scenario from rest.

On the synthetic straight strait (tests/straight_strait.py, 200 m mesh), delta eta 0.1, 0.12 and 0.35 m:
- each scenario of the default sweep (each from its neighbour's state) is the state reached from rest;
- the 0.02 m step to 0.12 m takes fewer pseudo-time steps than the march from rest (measured 16 against 23);
- no scenario's final march takes more steps than the one from rest (a neighbour's march is held to the steps
  of the last march from rest, then the scenario is marched from rest);
- a neighbour's march that cannot converge within them (a first step of 1 ms) falls back to the march from rest,
  which then gives the same steps and state as the sweep from rest.
Run: test_two_layer_sweep.py SWE_SOLVE
"""
import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import bogaz_test as bt  # noqa: E402
import straight_strait as ss  # noqa: E402

(solve,) = bt.arguments(1)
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
                states[s] = ({d: g[d][:] for d in FIELDS}, int(g.attrs["newton_iterations"]))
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
    slow, log = sweep(tmp, "fallback", "0.1,0.12", "-swe_ptc_dt0_warm", "0.001", "-info", ":sys")
    bt.expect("marching from rest" in log, "a neighbour's march that cannot converge falls back to rest, and says so (-info)")
    if "deta_+0.120" in slow and "deta_+0.120" in rest:
        same(slow["deta_+0.120"][0], rest["deta_+0.120"][0], "0.12 m after the fallback, against rest")
        bt.expect(slow["deta_+0.120"][1] == rest["deta_+0.120"][1],
                  f"0.12 m after the fallback: {slow['deta_+0.120'][1]} steps, rest's march took {rest['deta_+0.120'][1]}")

bt.finish("two-layer sweep by continuation")
