#!/usr/bin/env python3
"""The field error budget (docs/error-budget.md): the implement's
mean-square error in the field split by source, on the line-marker groove
(--target groove, the default) or on soybean rows (--target soybean).

Every source is switched on alone, left out of all the others, and all are
on together, 10 seeds a speed at 0.5 / 1.0 / 1.5 m/s; "none" has every
source off (the groove: the clean V; soybean: flat soil, a regular row of
identical plants, a noiseless sensor and a valve without hysteresis), the
loop's own error. Prints the Markdown tables of docs/error-budget.md.

    python3 scenarios/validation/error_budget.py build/rowsim [--target groove|soybean] [--seeds 10] [-j 2]
"""
import argparse
import concurrent.futures
import json
import pathlib
import statistics
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[2]
SPEEDS = ["0.5", "1.0", "1.5"]
# Each target's scenario (by speed) and its sources with the keys that switch each off.
TARGETS = {
    "groove": ("line_marker", {
        "shift": ["field.groove_shift_mm=0"],
        "crumble": ["field.groove_crumble_mm=0"],
        "fill": ["field.groove_fill_mm=0"],
    }),
    "soybean": ("soybean", {
        "soil roughness": ["field.roughness_rms_mm=0"],
        "plant scatter": ["field.plant_scatter_across_mm=0", "field.plant_scatter_along_mm=0"],
        "plant variety": ["field.plant_size_variation=0", "field.plant_stage_spread=0"],
        "range noise": ["sensor.range_noise_mm=0"],
        "valve hysteresis": ["hydraulics.spool_hysteresis_v=0"],
    }),
}
SCENARIO, SOURCES = TARGETS["groove"]


def configurations():
    off_all = [k for keys in SOURCES.values() for k in keys]
    yield "none", off_all
    for name, keys in SOURCES.items():
        yield f"{name} alone", [k for k in off_all if k not in keys]
    for name, keys in SOURCES.items():
        yield f"all but {name}", keys
    yield "all", []


def run(rowsim, speed, seed, sets, folder):
    out = folder / f"{speed}_{seed}_{abs(hash(tuple(sets)))}"
    cmd = [rowsim, "run", str(ROOT / f"scenarios/field/{SCENARIO}_{speed}.yaml"), "--seed",
           str(seed), "--quiet", "--no-report", "--threads", "1", "--out", str(out)]
    for s in sets:
        cmd += ["--set", s]
    # Exit 1: the run finished but missed its scenario's `expect` bounds.
    if subprocess.run(cmd, stdout=subprocess.DEVNULL).returncode not in (0, 1):
        raise RuntimeError("failed: " + " ".join(cmd))
    return json.loads((out / "summary.json").read_text())["metrics"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("rowsim")
    parser.add_argument("--target", choices=sorted(TARGETS), default="groove")
    parser.add_argument("--seeds", type=int, default=10)
    parser.add_argument("-j", type=int, default=2)
    args = parser.parse_args()
    global SCENARIO, SOURCES
    SCENARIO, SOURCES = TARGETS[args.target]
    table = {}
    with tempfile.TemporaryDirectory(prefix="rowsim_budget_") as tmp, \
            concurrent.futures.ThreadPoolExecutor(args.j) as pool:
        jobs = {}
        for name, sets in configurations():
            for speed in SPEEDS:
                for seed in range(1, args.seeds + 1):
                    jobs[(name, speed, seed)] = pool.submit(run, args.rowsim, speed, seed, sets,
                                                            pathlib.Path(tmp))
        for (name, speed, seed), job in jobs.items():
            table.setdefault((name, speed), []).append(job.result())

    def mean(name, speed, metric, square=False):
        values = [m[metric] ** 2 if square else m[metric] for m in table[(name, speed)]]
        return statistics.mean(values)

    print(f"Implement RMS^2 [mm^2], mean over seeds 1-{args.seeds} (implement RMS [mm]); "
          "detection RMS [mm]\n")
    print("| sources | " + " | ".join(f"{s} m/s: RMS^2 (RMS); detection" for s in SPEEDS) + " |")
    print("| --- | " + " | ".join("---" for _ in SPEEDS) + " |")
    for name, _ in configurations():
        cells = []
        for speed in SPEEDS:
            ms = mean(name, speed, "implement_rms_mm", square=True)
            cells.append(f"{ms:.0f} ({ms ** 0.5:.1f}); {mean(name, speed, 'detection_rms_mm'):.1f}")
        print(f"| {name} | " + " | ".join(cells) + " |")

    print("\nShare of the implement's mean square [mm^2] by source: added alone to none, "
          "and lost when left out of all\n")
    print("| source | " + " | ".join(f"{s} m/s alone / last in" for s in SPEEDS) + " |")
    print("| --- | " + " | ".join("---" for _ in SPEEDS) + " |")
    for source in SOURCES:
        cells = []
        for speed in SPEEDS:
            none = mean("none", speed, "implement_rms_mm", square=True)
            alone = mean(f"{source} alone", speed, "implement_rms_mm", square=True) - none
            last = (mean("all", speed, "implement_rms_mm", square=True) -
                    mean(f"all but {source}", speed, "implement_rms_mm", square=True))
            cells.append(f"{alone:+.0f} / {last:+.0f}")
        print(f"| {source} | " + " | ".join(cells) + " |")
    cells = []
    for speed in SPEEDS:
        cells.append(f"{mean('none', speed, 'implement_rms_mm', square=True):.0f}")
    print("| the loop itself (none) | " + " | ".join(cells) + " |")
    # How far a row's mean moves by chance: the seeds' spread of RMS^2.
    cells = []
    for speed in SPEEDS:
        values = [m["implement_rms_mm"] ** 2 for m in table[("all", speed)]]
        cells.append(f"{statistics.stdev(values) / len(values) ** 0.5:.0f}")
    print("| standard error of a mean over the seeds (all) | " + " | ".join(cells) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
