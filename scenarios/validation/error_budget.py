#!/usr/bin/env python3
"""The field error budget (docs/error-budget.md): the implement's
mean-square error in the field split by source, on the line-marker groove
(--target groove, the default) or on soybean rows (--target soybean).

Every source is switched on alone, left out of all the others, and all are
on together, 10 seeds a speed at 0.5 / 1.0 / 1.5 m/s; "none" has every
source off (the groove: the clean V; soybean: flat soil, a regular row of
identical plants, a noiseless sensor and a valve without hysteresis), the
loop's own error. Prints the Markdown tables of docs/error-budget.md.

With --unevenness, the field's swells instead (field.unevenness, ISO 8608
classes A-D against none, on the target's default field): what each class
adds to the implement's mean square, seed by seed against the same seed
without swells (the same driver's weave), and its standard error over the
seeds.

    python3 scenarios/validation/error_budget.py build/rowsim [--target groove|soybean] [--unevenness] [--seeds 10] [-j 2]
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
UNEVENNESS_CLASSES = ["none", "A", "B", "C", "D"]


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
    done = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if done.returncode not in (0, 1):
        raise RuntimeError("failed: " + " ".join(cmd) + "\n" + done.stderr)
    return json.loads((out / "summary.json").read_text())["metrics"]


def run_all(rowsim, configs, seeds, jobs):
    """{(name, speed): [metrics of seeds 1..seeds]} for configs [(name, sets)]."""
    table = {}
    with tempfile.TemporaryDirectory(prefix="rowsim_budget_") as tmp, \
            concurrent.futures.ThreadPoolExecutor(jobs) as pool:
        futures = {}
        for name, sets in configs:
            for speed in SPEEDS:
                for seed in range(1, seeds + 1):
                    futures[(name, speed, seed)] = pool.submit(run, rowsim, speed, seed, sets,
                                                               pathlib.Path(tmp))
        for (name, speed, seed), job in futures.items():
            table.setdefault((name, speed), []).append(job.result())
    return table


def unevenness_budget(args):
    configs = [(c, [f"field.unevenness={c}"]) for c in UNEVENNESS_CLASSES]
    table = run_all(args.rowsim, configs, args.seeds, args.j)
    print(f"Added to the implement's mean square [mm^2] by the field's swells, {args.target}: "
          f"mean over seeds 1-{args.seeds} of each seed's RMS^2 less the same seed's without "
          "swells, +- its standard error; detection RMS [mm]\n")
    print("| field.unevenness | " + " | ".join(f"{s} m/s: added RMS^2; detection" for s in SPEEDS)
          + " |")
    print("| --- | " + " | ".join("---" for _ in SPEEDS) + " |")
    for c in UNEVENNESS_CLASSES:
        cells = []
        for speed in SPEEDS:
            base = [m["implement_rms_mm"] ** 2 for m in table[("none", speed)]]
            this = [m["implement_rms_mm"] ** 2 for m in table[(c, speed)]]
            detection = statistics.mean(m["detection_rms_mm"] for m in table[(c, speed)])
            if c == "none":
                cells.append(f"{statistics.mean(base):.0f} (without swells); "
                             f"{detection:.1f}")
                continue
            added = [a - b for a, b in zip(this, base)]
            error = statistics.stdev(added) / len(added) ** 0.5
            cells.append(f"{statistics.mean(added):+.0f} +- {error:.0f}; {detection:.1f}")
        print(f"| {c} | " + " | ".join(cells) + " |")
    return 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("rowsim")
    parser.add_argument("--target", choices=sorted(TARGETS), default="groove")
    parser.add_argument("--unevenness", action="store_true",
                        help="the field's swells by ISO 8608 class instead of the sources")
    parser.add_argument("--seeds", type=int, default=10)
    parser.add_argument("-j", type=int, default=2)
    args = parser.parse_args()
    global SCENARIO, SOURCES
    SCENARIO, SOURCES = TARGETS[args.target]
    if args.unevenness:
        return unevenness_budget(args)
    table = run_all(args.rowsim, list(configurations()), args.seeds, args.j)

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
