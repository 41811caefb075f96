#!/usr/bin/env bash
# Golden outputs: three short runs whose files are committed under
# tests/golden/<name>/ (trace.csv, faces.csv, stations.csv where the run has
# stations, and metrics.json: summary.json's metrics without the wall-clock
# ones), so that any change of behaviour shows in review as a diff.
#
#   tests/golden/golden.sh check ROWSIM NAME   compare one run with its files (ctest: golden.NAME)
#   tests/golden/golden.sh regenerate ROWSIM   write every run's files anew (after a change
#                                              that is meant to change behaviour; say why in
#                                              the commit)
#
# The numbers are the doubles printed with %.9g, as rowsim writes them; the
# runs use one thread (two give the same bytes) and a 25 Hz trace.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)

names=(step_60mm groove_1.0 soybean_0.5)

# The arguments of each run after `rowsim run`.
arguments() {
  local common=(--seed 1 --threads 1 --quiet --no-report --set sim.trace_rate_hz=25)
  case "$1" in
    step_60mm) echo "$root/scenarios/indoor/step_60mm.yaml ${common[*]}" ;;
    groove_1.0) echo "$root/scenarios/field/line_marker_1.0.yaml ${common[*]} --set tractor.run_length_m=4" ;;
    soybean_0.5) echo "$root/scenarios/field/soybean_0.5.yaml ${common[*]} --set tractor.run_length_m=3" ;;
    *) echo "golden.sh: no golden run named '$1' (${names[*]})" >&2; return 2 ;;
  esac
}

# Runs NAME into folder OUT and writes its metrics.json there.
run() {
  local rowsim=$1 name=$2 out=$3 args
  args=$(arguments "$name")
  # shellcheck disable=SC2086 # the arguments are words without spaces
  "$rowsim" run $args --out "$out"
  python3 - "$out/summary.json" "$out/metrics.json" <<'PY'
import json, sys
metrics = json.load(open(sys.argv[1]))["metrics"]
for wall_clock in ("wall_time_s", "real_time_factor"):
    metrics.pop(wall_clock, None)
with open(sys.argv[2], "w") as out:
    json.dump(metrics, out, indent=1, sort_keys=True)
    out.write("\n")
PY
}

files() { (cd "$1" && ls trace.csv faces.csv metrics.json stations.csv 2>/dev/null); }

case "${1:-}" in
  check)
    rowsim=$2 name=$3
    scratch=$(mktemp -d)
    trap 'rm -rf "$scratch"' EXIT
    run "$rowsim" "$name" "$scratch/run"
    status=0
    for file in $(files "$here/$name"); do
      if ! cmp -s "$here/$name/$file" "$scratch/run/$file"; then
        echo "golden.$name: $file differs from tests/golden/$name/$file (first lines of the diff):"
        diff -u "$here/$name/$file" "$scratch/run/$file" | head -20 || true
        status=1
      fi
    done
    [[ $status -eq 0 ]] && echo "golden.$name: $(files "$here/$name" | tr '\n' ' ')the same, byte for byte"
    [[ $status -eq 0 ]] || echo "If the change is meant: tests/golden/golden.sh regenerate build/rowsim, and say why in the commit."
    exit $status
    ;;
  regenerate)
    rowsim=$2
    for name in "${names[@]}"; do
      scratch=$(mktemp -d)
      run "$rowsim" "$name" "$scratch/run"
      mkdir -p "$here/$name"
      # Only the files a golden run has: anything else in the folder stays.
      rm -f "$here/$name"/{trace.csv,faces.csv,metrics.json,stations.csv}
      for file in $(files "$scratch/run"); do cp "$scratch/run/$file" "$here/$name/"; done
      rm -rf "$scratch"
      echo "tests/golden/$name: $(files "$here/$name" | tr '\n' ' ')"
    done
    ;;
  *)
    sed -n '2,16p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
    exit 2
    ;;
esac
