#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""mpiexec -n 2 traffic-risk gives the serial results: every figure of the summary and every
dataset of the HDF5 result equal bit for bit, for the discretised method and for Latin
hypercube sampling with the same seed (the runs are split over the ranks).
Run: test_tool_ranks.py TRAFFIC_RISK WRITE_SCENARIO MPIEXEC
"""
import json
import os
import subprocess
import sys
import tempfile

tool, writer, mpiexec = sys.argv[1], sys.argv[2], sys.argv[3]
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
failures, count = [], 0


def expect(cond, what):
    global count
    count += 1
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        failures.append(what)


try:
    import h5py
    import numpy as np
except ImportError:
    print("FAIL Debian's python3-h5py and python3-numpy are needed")
    sys.exit(1)

with tempfile.TemporaryDirectory() as tmp:
    scen = os.path.join(tmp, "scen.h5")
    subprocess.run([writer, scen], check=True, capture_output=True, timeout=300, env=env)
    for method, extra in (("discrete", ["--bins", "2,3,3,2"]), ("lhs", ["--samples", "40", "--seed", "11"])):
        res = {}
        for n in (1, 2):
            out = os.path.join(tmp, f"{method}{n}.h5")
            r = subprocess.run([mpiexec, "--oversubscribe", "-n", str(n), tool, "--scenario", scen, "--method", method, "--out", out, "--json"] + extra,
                               capture_output=True, text=True, timeout=900, env=env)
            expect(r.returncode == 0, f"{method} on {n} rank(s): exit {r.returncode} {r.stderr.strip()[:200]}")
            if r.returncode != 0:
                break
            s = json.loads(r.stdout)
            s.pop("seconds")
            with h5py.File(out, "r") as f:
                data = {k: f["risk"][k][...] for k in f["risk"] if isinstance(f["risk"][k], h5py.Dataset)}
            res[n] = (s, data)
        if len(res) == 2:
            (s1, d1), (s2, d2) = res[1], res[2]
            expect(s1 == s2 and s1["runs"] > 0, f"{method}: the JSON summaries of 1 and 2 ranks are identical ({s1['runs']} runs)")
            same = sorted(d1) == sorted(d2) and all(np.array_equal(d1[k], d2[k], equal_nan=True) for k in d1)
            expect(same, f"{method}: the {len(d1)} datasets of the HDF5 results are bit-identical on 1 and 2 ranks")

print(f"traffic-risk on 1 and 2 ranks: {count - len(failures)} of {count} checks pass")
sys.exit(1 if failures else 0)
