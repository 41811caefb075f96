#!/bin/bash
# Runs the convergence study's eight sweeps (3,720 cases; about 15 minutes
# on two cores) and prints the table docs/performance.md shows.
#   scenarios/studies/convergence/run_study.sh [ROWSIM [OUT]]
# ROWSIM defaults to build/rowsim, OUT to out/convergence (a new folder).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
rowsim=${1:-build/rowsim}
out=${2:-out/convergence}
mkdir -p "$out"
for study in line_marker_0.5 line_marker_1.0 line_marker_1.5 soybean_0.5 soybean_1.0 soybean_1.5 \
             step frequency_response; do
  # Exit status 1: some cases missed the base scenario's expectations, as
  # coarse settings may; their metrics are written all the same.
  status=0
  "$rowsim" sweep "$here/$study.yaml" --out "$out/$study" --jobs "$(nproc)" --max-cases 2640 \
    --quiet || status=$?
  if [ "$status" -gt 1 ]; then exit "$status"; fi
done
python3 "$here/convergence_table.py" "$out"
