#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Benchmark of the two-layer sweep by continuation in delta eta: swe-solve on the Bosphorus at 80 m, the
# two-layer column, delta eta 0, 0.1, 0.2, 0.3, 0.325 and 0.35 m, once by continuation (the default: each
# scenario from its neighbour's state) and once with every scenario from rest (-swe_sweep_from_rest), then
# the single-layer sweep of the same values. Prints each scenario's pseudo-time steps and seconds (the
# tool's own figures), the totals and the largest flux difference between the two two-layer sweeps; exits 1
# when continuation is not faster or its fluxes differ from those reached from rest by more than 1 m^3/s.
set -u
solve=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
deta=0,0.1,0.2,0.3,0.325,0.35
run() {
  "$solve" --resolution 80 --delta-eta "$deta" --out "$tmp/$1.h5" "${@:2}" > "$tmp/$1.log" 2>&1 || { cat "$tmp/$1.log"; exit 1; }
}
run continuation --column two-layer
run rest --column two-layer -swe_sweep_from_rest
run single
/usr/bin/python3 - "$tmp" <<'PY'
import re, sys
tmp = sys.argv[1]
pat = re.compile(r"delta eta\s+([+-][0-9.]+) m: Newton\s+(\d+), residual \S+, peak\s+[0-9.]+ m/s, flux\s+(-?\d+) m\^3/s,\s+([0-9.]+) s")
runs = {}
for name in ("continuation", "rest", "single"):
    rows = pat.findall(open(f"{tmp}/{name}.log").read())
    if len(rows) != 6:
        print(f"FAIL bench_two_layer_sweep: {len(rows)} scenario lines in the {name} sweep's log, not 6")
        sys.exit(1)
    runs[name] = [(float(d), int(n), int(q), float(t)) for d, n, q, t in rows]
print("delta eta   continuation (steps, s)   from rest (steps, s)   single layer (Newton, s)")
for c, r, s in zip(runs["continuation"], runs["rest"], runs["single"]):
    print(f"{c[0]:+9.3f}   {c[1]:6d} {c[3]:8.1f}            {r[1]:6d} {r[3]:8.1f}         {s[1]:6d} {s[3]:8.1f}")
tot = {k: (sum(x[1] for x in v), sum(x[3] for x in v)) for k, v in runs.items()}
print(f"total       {tot['continuation'][0]:6d} {tot['continuation'][1]:8.1f}            {tot['rest'][0]:6d} {tot['rest'][1]:8.1f}"
      f"         {tot['single'][0]:6d} {tot['single'][1]:8.1f}")
dq = max(abs(c[2] - r[2]) for c, r in zip(runs["continuation"], runs["rest"]))
speed = tot["rest"][1] / tot["continuation"][1]
print(f"continuation / from rest: {speed:.2f}x faster; two-layer continuation / single layer: "
      f"{tot['continuation'][1] / tot['single'][1]:.1f}x; largest flux difference {dq} m^3/s")
sys.exit(0 if speed > 1 and dq <= 1 else 1)
PY
