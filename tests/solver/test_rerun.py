#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""swe-solve twice on the same input: every dataset of the two scenario files bit-identical.

(1 against 2 MPI ranks is test_mpi, to the solver's tolerance.) Run: test_rerun.py SWE_SOLVE
"""
import os
import subprocess
import sys
import tempfile

solve = os.path.abspath(sys.argv[1])
try:
    import h5py
    import numpy as np
except ImportError:
    print("FAIL Debian's python3-h5py and python3-numpy are needed")
    sys.exit(1)

with tempfile.TemporaryDirectory() as tmp:
    files = [os.path.join(tmp, f"run{k}.h5") for k in range(2)]
    for f in files:
        r = subprocess.run([solve, "--resolution", "150", "--delta-eta", "0.35,-0.1", "--out", f], capture_output=True, text=True, timeout=300)
        if r.returncode != 0:
            print(f"FAIL swe-solve: exit {r.returncode}: {r.stderr.strip()[:300]}")
            sys.exit(1)
    datasets = []
    with h5py.File(files[0], "r") as a:
        a.visititems(lambda name, obj: datasets.append(name) if isinstance(obj, h5py.Dataset) else None)
    differ = []
    with h5py.File(files[0], "r") as a, h5py.File(files[1], "r") as b:
        for name in datasets:
            x, y = a[name][...], b[name][...]
            if x.shape != y.shape or x.tobytes() != y.tobytes():
                differ.append(name)
        fields = sum(1 for n in datasets if n.startswith("scenarios/") and n.endswith("/u"))
    ok = not differ and fields == 2 and len(datasets) > 20
    print(("ok   " if ok else "FAIL ") + f"two runs of the same sweep: {len(datasets)} datasets ({fields} scenarios), {len(differ)} differ {differ[:5]}")
    sys.exit(0 if ok else 1)
