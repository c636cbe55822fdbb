#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Benchmark on the Delta-eta = 0.35 m scenario of swe-solve, both on this machine's 2 cores (2 MPI
# ranks; serial when no mpiexec is given): the default Bosphorus risk study with every casualty
# category (both directions, every region, default bins, the failure runs), target <= 60 s; and
# Monte Carlo with 50,000 transits (25,000 per direction, 500,000 region runs, a tenth of them
# branching failure runs), target <= 300 s.
set -u
solve=$1
risk=$2
mpiexec=${3:-}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
run=()
if [ -n "$mpiexec" ]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  run=("$mpiexec" --oversubscribe -n 2)
fi
"$solve" --delta-eta 0.35 --out "$tmp/s.h5" > "$tmp/solve.log" 2>&1 || { cat "$tmp/solve.log"; exit 1; }
"${run[@]}" "$risk" --scenario "$tmp/s.h5" --delta-eta 0.35 --out "$tmp/d.h5" --json > "$tmp/d.json" || exit 1
"${run[@]}" "$risk" --scenario "$tmp/s.h5" --delta-eta 0.35 --method montecarlo --samples 25000 --out "$tmp/m.h5" --json > "$tmp/m.json" || exit 1
/usr/bin/python3 - "$tmp/d.json" "$tmp/m.json" "${#run[@]}" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
m = json.load(open(sys.argv[2]))
ranks = 2 if int(sys.argv[3]) else 1
print(f"bench_traffic_risk: {ranks} rank(s)")
print(f"bench_traffic_risk: discretised default study: {d['runs']} runs and {d['failure_runs']} failure runs in {d['seconds']:.1f} s "
      f"(target <= 60 s)")
print(f"bench_traffic_risk: Monte Carlo, 50,000 transits (25,000 per direction): {m['runs']} runs and {m['failure_runs']} failure runs "
      f"in {m['seconds']:.1f} s (target <= 300 s)")
t = m["totals"]
print(f"bench_traffic_risk: Monte Carlo totals: accidents {t['accidents_total']:.4g} per year "
      f"[{t['accidents_total_interval'][0]:.4g}, {t['accidents_total_interval'][1]:.4g}], collision {t['collision']:.3g} "
      f"[{t['collision_interval'][0]:.3g}, {t['collision_interval'][1]:.3g}], grounding {t['grounding']:.3g} per year")
for k, v in t["accidents_per_year"].items():
    ci = t["accidents_interval"][k]
    print(f"bench_traffic_risk: Monte Carlo {k}: {v:.4g} [{ci[0]:.4g}, {ci[1]:.4g}] per year "
          f"(discretised {d['totals']['accidents_per_year'][k]:.4g})")
sys.exit(0 if d["seconds"] <= 60 and m["seconds"] <= 300 else 1)
PY
