#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The same seed gives the same risk figures, bit for bit, on 1 and 2 MPI ranks.
set -u
exe=$1
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
one=$(mpiexec --oversubscribe -n 1 "$exe" -dump) || { echo "1 rank failed"; exit 1; }
two=$(mpiexec --oversubscribe -n 2 "$exe" -dump) || { echo "2 ranks failed"; exit 1; }
if [ "$one" != "$two" ]; then
  echo "results differ between 1 and 2 ranks:"
  diff <(echo "$one") <(echo "$two") | head -20
  exit 1
fi
echo "1 and 2 ranks: identical ($(echo "$one" | wc -l) result lines, discrete, Monte Carlo and LHS)"
