#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Run every fuzz target of a -Dfuzz=true build for a fixed time from the committed seeds.
# Usage: run.sh BUILD_DIR SECONDS. Prints one line per target; exits 1 if any target crashed.
# A crash leaves its input in BUILD_DIR/fuzz-findings/: turn it into a regression test.
set -u
build=$1
secs=${2:-20}
here=$(cd "$(dirname "$0")" && pwd)
find="$build/fuzz-findings"
mkdir -p "$find"
# allocator_may_return_null: a corrupt HDF5 header can ask libhdf5 for terabytes; in a normal
# build malloc then returns NULL and HDF5 reports an error, which is the behaviour to test
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=0:allocator_may_return_null=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
fail=0
pass=0
for t in fuzz_geojson fuzz_options fuzz_mesh_h5 fuzz_traffic fuzz_event; do
  exe="$build/tests/fuzz/$t"
  work=$(mktemp -d)
  cp -r "$here/corpus/$t/." "$work/"
  if "$exe" -max_total_time="$secs" -timeout=20 -rss_limit_mb=4096 -artifact_prefix="$find/$t-" "$work" > "$find/$t.log" 2>&1; then
    echo "fuzz: $t ok ($(grep -c '' "$find/$t.log") log lines, $(ls "$work" | wc -l) corpus files after ${secs}s)"
    pass=$((pass + 1))
  else
    echo "fuzz: $t FAILED: see $find/$t.log"
    tail -n 30 "$find/$t.log"
    fail=$((fail + 1))
  fi
  rm -rf "$work"
done
echo "fuzz: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
