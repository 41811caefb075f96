#!/usr/bin/env bash
# The cluster test (label cluster): a reduced frequency sweep run through
# Slurm and run locally must give the same results, byte for byte, but for
# the wall-clock timings; a case whose task left no result is reported by
# case with the others kept, and --resubmit-failed reruns it alone; a small
# tune through Slurm finds the very candidates a local one does.
# Needs a Slurm cluster (.ci/slurm-up starts one on this machine); without
# one it is skipped (exit 77).
#   slurm_sweep_test.sh ROWSIM SOURCE_DIR WORK_DIR
set -euo pipefail
rowsim=$1
source_dir=$2
work=$3
sweep=$source_dir/tests/scenario/reduced_frequency_response.yaml  # four crank frequencies
if [[ -z "${SLURM_CONF:-}" && -f /tmp/rowsim-slurm/slurm.conf ]]; then
  export SLURM_CONF=/tmp/rowsim-slurm/slurm.conf
fi
if ! command -v sbatch >/dev/null || ! sinfo --noheader --format=%t 2>/dev/null | grep -q .; then
  echo "no Slurm cluster answers (start one with .ci/slurm-up): skipped"
  exit 77
fi

rm -rf "$work"
mkdir -p "$work"
cd "$work"
now() { date +%s.%N; }

t0=$(now)
"$rowsim" sweep "$sweep" -j 2 --out local --quiet
t1=$(now)
"$rowsim" sweep "$sweep" --engine slurm --wait --quiet --out slurm
t2=$(now)
python3 - "$t0" "$t1" "$t2" <<'PY'
import sys
t0, t1, t2 = map(float, sys.argv[1:])
print(f"local -j 2: {t1 - t0:.1f} s; through Slurm (--wait): {t2 - t1:.1f} s; "
      f"Slurm's overhead {t2 - t1 - (t1 - t0):.1f} s over 4 cases")
PY

# Same results: sweep.csv and sweep.json without the timing metrics, and
# every case's files (summary.json without its timings).
compare() {
  python3 - "$1" "$2" <<'PY'
import csv, json, pathlib, sys
a, b = map(pathlib.Path, sys.argv[1:])
# Wall-clock figures (the run's time, the controller link's round trips)
# and the threads a run used, which change its time alone.
TIMING = {"wall_time_s", "real_time_factor", "round_trip_max_us", "round_trip_mean_us", "threads"}
def rows(p):
    with open(p, newline="") as f:
        return [{k: v for k, v in r.items() if k not in TIMING} for r in csv.DictReader(f)]
def strip(j):
    if isinstance(j, dict):
        return {k: strip(v) for k, v in j.items() if k not in TIMING}
    if isinstance(j, list):
        return [strip(v) for v in j]
    return j
problems = []
if rows(a / "sweep.csv") != rows(b / "sweep.csv"):
    problems.append("sweep.csv differs")
if strip(json.loads((a / "sweep.json").read_text())) != strip(json.loads((b / "sweep.json").read_text())):
    problems.append("sweep.json differs")
cases = sorted(p.name for p in (a / "cases").iterdir() if p.is_dir())
if cases != sorted(p.name for p in (b / "cases").iterdir() if p.is_dir()):
    problems.append("different case folders")
for case in cases:
    for f in sorted((a / "cases" / case).iterdir()):
        g = b / "cases" / case / f.name
        if not g.exists():
            problems.append(f"{g} missing")
        elif f.name == "summary.json":
            if strip(json.loads(f.read_text())) != strip(json.loads(g.read_text())):
                problems.append(f"{g} differs")
        elif f.name != ".rowsim-output.json" and f.read_bytes() != g.read_bytes():
            problems.append(f"{g} differs")
if problems:
    sys.exit("\n".join(problems))
print(f"{b}: the same results as {a} ({len(cases)} cases)")
PY
}
compare local slurm

# A task that left no result (cancelled, killed, past its time limit).
rm -rf slurm/cases/002 slurm/cases/.002.result.json
set +e
"$rowsim" sweep --collect slurm --quiet 2>collect.err
code=$?
set -e
[[ $code -eq 2 ]] || { echo "collect with a case missing: exit $code, expected 2"; exit 1; }
grep -q "case 2 (frequency_hz=0.2) failed" collect.err || { cat collect.err; exit 1; }
python3 - <<'PY'
import csv
rows = list(csv.DictReader(open("slurm/sweep.csv")))
assert [r["exit_code"] for r in rows] == ["0", "0", "-1", "0"], rows
assert rows[2]["gain_db"] == "" and rows[1]["gain_db"] != "", rows
print("collect: case 2 reported without a result, the other three kept")
PY
"$rowsim" sweep --resubmit-failed slurm --wait --quiet >resubmit.out
grep -q "resubmitting case 2 (frequency_hz=0.2)" resubmit.out || { cat resubmit.out; exit 1; }
[[ $(grep -c "^resubmitting" resubmit.out) -eq 1 ]] || { cat resubmit.out; exit 1; }
compare local slurm

# `cp -a Z U2; rowsim sweep --resubmit-failed U2` wrote into Z's cases: the
# copy's plan now reruns the copy's missing case in the copy alone.
cp -a slurm copied
rm -rf copied/cases/001 copied/cases/.001.result.json
before=$(find slurm -type f -printf '%p %T@\n' | sort | md5sum)
"$rowsim" sweep --resubmit-failed copied --wait --quiet >resubmit_copy.out
[[ -f copied/cases/001/summary.json ]] || { cat resubmit_copy.out; echo "the copy's case 1 was not rerun"; exit 1; }
after=$(find slurm -type f -printf '%p %T@\n' | sort | md5sum)
[[ "$before" == "$after" ]] || { echo "resubmitting a copy wrote into the original"; exit 1; }
compare local copied
echo "resubmit of a copied folder: ran in the copy, the original untouched"

# A user's file in an unfinished Slurm sweep's cases/ is never deleted by a
# later --out there, and the collecting job does not adopt it.
"$rowsim" sweep "$sweep" --engine slurm --quiet --out unfinished >/dev/null
echo n > unfinished/cases/notes.txt
set +e
"$rowsim" run --set tractor.run_length_m=4 --quiet --no-report --out unfinished 2>replace.err
code=$?
set -e
[[ $code -eq 2 ]] || { echo "replacing an open sweep holding a user's file: exit $code"; exit 1; }
grep -q "cases/notes.txt" replace.err || { cat replace.err; exit 1; }
for _ in $(seq 300); do [[ -f unfinished/sweep.json ]] && break; sleep 1; done
[[ -f unfinished/sweep.json ]] || { echo "the collecting job wrote no sweep.json"; exit 1; }
sleep 2  # the collecting job seals the folder after writing sweep.json
grep -q "notes.txt" unfinished/cluster/rowsim-collect-*.out || { cat unfinished/cluster/*; exit 1; }
grep -q '"sweep.csv"' unfinished/.rowsim-output.json || { echo "collect left its own sweep.csv out of the marker"; exit 1; }
if grep -c "is not rowsim's" unfinished/cluster/rowsim-collect-*.out | grep -qv '^1$'; then
  echo "collect named more than the user's file:"; cat unfinished/cluster/rowsim-collect-*.out; exit 1
fi
if grep -q "notes.txt" unfinished/.rowsim-output.json; then
  echo "collect adopted the user's notes.txt"; exit 1
fi
set +e
"$rowsim" run --set tractor.run_length_m=4 --quiet --no-report --out unfinished 2>replace.err
code=$?
set -e
[[ $code -eq 2 && "$(cat unfinished/cases/notes.txt)" == n ]] || { cat replace.err; exit 1; }
echo "a user's file in an open sweep: kept, named, not adopted"

# rowsim tune on Slurm: one job array per candidate, the same tune.csv.
"$rowsim" tune "$source_dir/tests/scenario/tiny_tune.yaml" -j 2 --out tune_local --quiet
t3=$(now)
"$rowsim" tune "$source_dir/tests/scenario/tiny_tune.yaml" --engine slurm --out tune_slurm --quiet
t4=$(now)
cmp tune_local/tune.csv tune_slurm/tune.csv
cmp tune_local/best.yaml tune_slurm/best.yaml
python3 - "$t3" "$t4" <<'PY'
import sys
t3, t4 = map(float, sys.argv[1:])
print(f"tune through Slurm: {t4 - t3:.1f} s, the same tune.csv and best.yaml as locally")
PY
