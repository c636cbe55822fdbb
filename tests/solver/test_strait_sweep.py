#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""swe-solve's default sweep is the strait's own: strait.json's delta_eta_sweep_m when no --delta-eta is
given (a given --delta-eta wins; a folder without the key gets the built-in list), and a bad list is
refused naming the key, before any output is touched. On the synthetic straight strait at 400 m.
Run: test_strait_sweep.py SWE_SOLVE"""
import json
import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import bogaz_test as bt  # noqa: E402
import straight_strait as ss  # noqa: E402

(solve,) = bt.arguments(1)
h5py, np = bt.h5py_numpy()
# swe-solve's built-in sweep (sweep.c), printed by --help
BUILT_IN = ["deta_-0.200", "deta_-0.050", "deta_+0.000", "deta_+0.100", "deta_+0.200", "deta_+0.300", "deta_+0.350",
            "deta_+0.500", "deta_+0.600", "deta_+0.770"]


def names(path):
    with h5py.File(path, "r") as f:
        return sorted(f["scenarios"].keys(), key=lambda n: float(n[5:]))


def set_sweep(folder, value):
    path = os.path.join(folder, "strait.json")
    with open(path) as fp:
        s = json.load(fp)
    if value is None:
        s.pop("delta_eta_sweep_m", None)
    else:
        s["delta_eta_sweep_m"] = value
    with open(path, "w") as fp:
        json.dump(s, fp)


with tempfile.TemporaryDirectory() as tmp:
    strait = ss.build(os.path.join(tmp, "straight"))
    run = [solve, "--geometry", strait, "--resolution", "400"]

    set_sweep(strait, [0.2, -0.05, 0.1])
    out = os.path.join(tmp, "own.h5")
    bt.run_ok(run + ["--out", out], "swe-solve with the strait's sweep")
    got = names(out)
    bt.expect(got == ["deta_-0.050", "deta_+0.100", "deta_+0.200"], f"no --delta-eta: the strait's delta_eta_sweep_m is solved: {got}")

    out = os.path.join(tmp, "given.h5")
    bt.run_ok(run + ["--delta-eta", "0.3", "--out", out], "swe-solve with --delta-eta")
    got = names(out)
    bt.expect(got == ["deta_+0.300"], f"--delta-eta wins over the strait's sweep: {got}")

    # refused before anything is written: an existing output stays as it was
    keep = os.path.join(tmp, "keep.h5")
    with open(keep, "wb") as fp:
        fp.write(b"sentinel")
    for value, message in [("0.1", "'delta_eta_sweep_m' must be a non-empty array of numbers"),
                           ([], "'delta_eta_sweep_m' must be a non-empty array of numbers"),
                           ([0.1, 2.5], "'delta_eta_sweep_m' entry 1 must be a number in [-2.0, 2.0] m"),
                           ([0.1, "0.2"], "'delta_eta_sweep_m' entry 1 must be a number")]:
        set_sweep(strait, value)
        r = bt.run(run + ["--out", keep])
        problems = bt.refusal(r, message)
        with open(keep, "rb") as fp:
            kept = fp.read() == b"sentinel"
        bt.expect(not problems and kept, f"delta_eta_sweep_m {value!r}: refused naming it, output untouched: {problems} {bt.status(r)}")

    # without the key: the built-in list, the one --help states
    set_sweep(strait, None)
    out = os.path.join(tmp, "built-in.h5")
    bt.run_ok(run + ["--out", out], "swe-solve without the strait's sweep")
    got = names(out)
    bt.expect(got == BUILT_IN, f"a folder without delta_eta_sweep_m: the built-in sweep is solved: {got}")
    r = bt.run([solve, "--help"])
    listed = ",".join(f"{float(n[5:]):g}" for n in BUILT_IN)
    bt.expect(listed in r.stdout + r.stderr and "delta_eta_sweep_m" in r.stdout + r.stderr,
              f"--help names the strait's key and the built-in list {listed}")

bt.finish("swe-solve strait sweep")
