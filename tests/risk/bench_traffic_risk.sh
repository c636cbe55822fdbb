#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Benchmark: the default Bosphorus risk study (both directions, every region, default bins) on the
# Delta-eta = 0.35 m scenario of swe-solve, target <= 60 s; and Monte Carlo with 2,000 transits
# per direction, for the runs per second of the sampled method.
set -u
solve=$1
risk=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$solve" --delta-eta 0.35 --out "$tmp/s.h5" > "$tmp/solve.log" 2>&1 || { cat "$tmp/solve.log"; exit 1; }
"$risk" --scenario "$tmp/s.h5" --delta-eta 0.35 --out "$tmp/d.h5" --json > "$tmp/d.json" || exit 1
"$risk" --scenario "$tmp/s.h5" --delta-eta 0.35 --method montecarlo --samples 2000 --out "$tmp/m.h5" --json > "$tmp/m.json" || exit 1
/usr/bin/python3 - "$tmp/d.json" "$tmp/m.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
m = json.load(open(sys.argv[2]))
print(f"bench_traffic_risk: discretised default study: {d['runs']} runs in {d['seconds']:.1f} s "
      f"({d['runs'] / d['seconds']:.0f} runs/s; target <= 60 s)")
print(f"bench_traffic_risk: Monte Carlo, 2,000 transits per direction: {m['runs']} runs in {m['seconds']:.1f} s "
      f"({m['runs'] / m['seconds']:.0f} runs/s)")
sys.exit(0 if d["seconds"] <= 60 else 1)
PY
