#!/usr/bin/env python3
"""Print the step loop's convergence study as Markdown (docs/performance.md).

    convergence_table.py OUT [--partial]

OUT holds one folder per study (run_study.sh's sweeps), each with the
sweep.csv that `rowsim sweep` writes. Every study sweeps the physics rate
(sim.physics_rate_hz) and the solver iterations (sim.solver_iterations), a
"setting", over ten seeds (sim.seed); step and frequency_response sweep more
keys (rig.step_mm; controller.deadband_mm and rig.frequency_hz).

The criterion is the issue's: put "the metrics' change against the finest
setting next to their seed spread; choose the default as the cheapest setting
whose metrics stay within the seed spread of the finest". So, per study,
metric and point (the same values of the other swept keys):

  change  the mean over seeds of the paired difference, setting minus finest
          (2000 Hz, 20 iterations), same seed and same other keys, so the
          seed-to-seed scatter cancels and only the setting's effect is left;
  spread  the sample standard deviation over the seeds at the finest setting,
          the scatter a result has anyway;
  within  |change| <= max(spread, resolution), where the resolution is the
          precision the metric is compared at (RESOLUTION below; 0 for the
          field metrics). The rig's metrics barely depend on the seed (their
          spread is tens of microseconds), so without it no setting but the
          finest itself could pass.

A table row is a metric at one step size (step) or one dead band
(frequency_response: the row shows the largest |change| over the frequencies,
and is within only if every frequency is within its own spread). The cost is
the mean wall_time_s and real_time_factor per setting, shown as a guide; the
cheapest setting is the one with the lowest physics rate, then the fewest
solver iterations: a run costs its steps times the cost of a step, and an
iteration only adds to a step, whereas wall times measured while a study
shares its machine are noisier than the differences between settings.

Empty or NaN values (e.g. settling_time_s of a step that never settles) drop
out of the pairs. Cases that failed to run (exit code 2 or more: no metrics)
are skipped; exit code 1 only says a scenario expectation failed, the metrics
are valid, so those cases are kept. Both are counted in the report.
"""
import csv
import math
import statistics
import sys
from pathlib import Path

STUDIES = ["line_marker_0.5", "line_marker_1.0", "line_marker_1.5",
           "soybean_0.5", "soybean_1.0", "soybean_1.5", "step", "frequency_response"]
FIELD = ["tractor_rms_mm", "implement_rms_mm", "implement_max_mm",
         "implement_to_tractor_rms_ratio", "detection_found_fraction"]
METRICS = {"step": ["settling_time_s", "cylinder_speed_mm_s", "controller_delay_s",
                    "dead_time_s", "residual_error_mm"],
           "frequency_response": ["gain_db", "phase_lag_deg"]}
RATE, ITER, SEED = "sim.physics_rate_hz", "sim.solver_iterations", "sim.seed"
# A tenth of the last digit the thesis gives each rig figure in: dead time
# (0.07 s) and settling times to 0.01 s or coarser, so 1 ms; cylinder speeds
# to 1 mm/s, so 0.1 mm/s; gain and phase read off figure 6.30 to about 0.1 dB
# and 1 degree, so 0.01 dB and 0.1 degree; residual errors against a 10 mm
# dead band, 0.1 mm.
RESOLUTION = {"settling_time_s": 0.001, "dead_time_s": 0.001, "controller_delay_s": 0.001,
              "cylinder_speed_mm_s": 0.1, "residual_error_mm": 0.1,
              "gain_db": 0.01, "phase_lag_deg": 0.1}
COLLAPSED = {"rig.frequency_hz"}  # keys summarised within a row (largest |change|)
REFERENCE = (1000.0, 20.0)        # the wall-time reference setting


def number(text):
    try:
        x = float(text)
    except (TypeError, ValueError):
        return None
    return x if math.isfinite(x) else None


def fmt(x, sign=False):
    """x to 3 significant figures, without an exponent for ordinary sizes."""
    if x is None:
        return "—"
    if x == 0:
        return "0"
    if 1e-4 <= abs(x) < 1e6:
        decimals = max(0, 2 - math.floor(math.log10(abs(x))))
        return f"{x:{'+' if sign else ''}.{decimals}f}"
    return f"{x:{'+' if sign else ''}.2e}"


def label(setting):
    return f"{setting[0]:g}/{setting[1]:g}"


def mean(values):
    values = [v for v in values if v is not None]
    return statistics.fmean(values) if values else None


def table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    return "\n".join(lines + ["| " + " | ".join(r) + " |" for r in rows])


def analyse(study, rows):
    """The study's table rows, per-setting cost and notes."""
    columns = list(rows[0]) if rows else []
    for key in (RATE, ITER, SEED):
        if key not in columns:
            sys.exit(f"convergence_table.py: {study}/sweep.csv has no column {key}")
    wanted = METRICS.get(study, FIELD)
    metrics = [m for m in wanted if m in columns]
    keys = [c for c in columns if "." in c and c not in (RATE, ITER, SEED)]
    row_keys = [k for k in keys if k not in COLLAPSED]
    notes = [f"{len(rows)} cases"]
    if len(metrics) < len(wanted):
        notes.append("no column " + ", ".join(sorted(set(wanted) - set(metrics))))

    values = {m: {} for m in metrics}  # metric -> (setting, group) -> point -> seed -> value
    cost = {}                          # setting -> [(wall, rtf)]
    failed, expectations, empty = 0, {}, {m: {} for m in metrics}
    for r in rows:
        code = number(r["exit_code"])
        setting = (number(r[RATE]), number(r[ITER]))
        if code is None or code > 1:
            failed += 1
            continue
        if code == 1:
            expectations[setting] = expectations.get(setting, 0) + 1
        group = tuple(r[k] for k in row_keys)
        point = tuple(r[k] for k in keys)
        cost.setdefault(setting, []).append((number(r.get("wall_time_s")),
                                             number(r.get("real_time_factor"))))
        for m in metrics:
            v = number(r[m])
            if v is None:
                empty[m][setting] = empty[m].get(setting, 0) + 1
            else:
                values[m].setdefault((setting, group), {}).setdefault(point, {})[r[SEED]] = v

    settings = sorted(cost)
    if not settings:
        return [], {}, [], notes + ["no case ran"]
    finest = max(settings)
    if finest != (max(s[0] for s in settings), max(s[1] for s in settings)):
        sys.exit(f"convergence_table.py: {study}: no cases at the finest setting")
    if failed:
        notes.append(f"{failed} failed to run (skipped)")
    if expectations:
        notes.append(f"{sum(expectations.values())} failed an expectation (kept: "
                     + ", ".join(f"{label(s)}: {n}" for s, n in sorted(expectations.items()))
                     + ")")
    for m in metrics:
        if empty[m]:
            notes.append(f"{m} empty/NaN in {sum(empty[m].values())} ("
                         + ", ".join(f"{label(s)}: {n}" for s, n in sorted(empty[m].items()))
                         + ")")

    groups = sorted({g for m in metrics for (_, g) in values[m]},
                    key=lambda g: [number(v) for v in g])
    entries = []
    for m in metrics:
        for g in groups:
            ref = values[m].get((finest, g), {})
            spread = {p: statistics.stdev(s.values()) if len(s) > 1 else None
                      for p, s in ref.items()}
            name = m + "".join(f", {k.split('.')[-1]} {v}" for k, v in zip(row_keys, g))
            if len(ref) == 1:
                (p, seeds), = ref.items()
                first = f"{fmt(mean(seeds.values()))} ± {fmt(spread[p])}"
            else:
                known = [s for s in spread.values() if s is not None]
                first = f"± {fmt(min(known))}–{fmt(max(known))}" if known else "—"
            cells = {}
            for s in settings:
                changes = {}
                for p, seeds in values[m].get((s, g), {}).items():
                    diffs = [v - ref[p][seed] for seed, v in seeds.items() if seed in ref.get(p, {})]
                    if diffs:
                        changes[p] = statistics.fmean(diffs)
                if not changes:
                    cells[s] = (None, False)
                    continue
                worst = max(changes, key=lambda p: abs(changes[p]))
                floor = RESOLUTION.get(m, 0.0)
                within = all(spread[p] is not None and abs(c) <= max(spread[p], floor)
                             for p, c in changes.items())
                cells[s] = (changes[worst], within)
            entries.append((name, first, cells))
    per_setting = {s: (mean(w for w, _ in c), mean(f for _, f in c)) for s, c in cost.items()}
    return entries, per_setting, settings, notes


def main(argv):
    args = [a for a in argv if a != "--partial"]
    partial = len(args) < len(argv)
    if len(args) != 1 or args[0].startswith("-"):
        sys.exit("usage: convergence_table.py OUT [--partial]")
    out = Path(args[0])
    if not out.is_dir():
        sys.exit(f"convergence_table.py: no folder {out}")

    results, missing = {}, []
    for study in STUDIES:
        csv_file = out / study / "sweep.csv"
        if not csv_file.is_file():
            if not partial:
                sys.exit(f"convergence_table.py: no {csv_file} (pass --partial to skip it)")
            missing.append(study)
            continue
        with open(csv_file, newline="") as f:
            results[study] = analyse(study, list(csv.DictReader(f)))
    if not results:
        sys.exit(f"convergence_table.py: no study's sweep.csv under {out}")

    settings = sorted({s for _, _, ss, _ in results.values() for s in ss})
    finest = max(settings)
    cols = [label(s) for s in settings]
    print("## Step-loop convergence\n")
    print(f"Columns: physics rate (Hz) / solver iterations. Each cell: the mean paired change of the metric against the finest setting "
          f"({label(finest)}) over the seeds; "
          f"✓ when |change| ≤ the seed spread (sample standard deviation at the finest) "
          f"or, for the rig's metrics, the resolution they are compared at (1 ms, 0.1 mm/s, "
          f"0.1 mm, 0.01 dB, 0.1°), "
          f"which the finest column gives as mean ± spread. Frequency-response rows show "
          f"the largest change over the frequencies and are ✓ only if every frequency is "
          f"within its own spread.\n")
    if missing:
        print(f"Partial: no results yet for {', '.join(missing)}.\n")

    within = {s: [0, 0] for s in settings}
    for study, (entries, cost, _, notes) in results.items():
        rows = []
        for name, first, cells in entries:
            row = [name]
            for s in settings:
                change, ok = cells.get(s, (None, False))
                if s == finest:
                    row.append(first)
                else:
                    row.append("—" if change is None else f"{fmt(change, True)} {'✓' if ok else '✗'}")
                within[s][0] += s == finest or ok
                within[s][1] += 1
            rows.append(row)
        print(f"### {study}\n")
        print(table(["metric"] + cols, rows))
        print("\n" + "; ".join(notes) + ".\n")

    print("### Cost (mean wall_time_s, mean real-time factor)\n")
    def cost_cell(wall, rtf):
        return f"{fmt(wall)} s, {fmt(rtf)}×" if wall is not None else "—"
    print(table(["study"] + cols, [[study] + [cost_cell(*r[1].get(s, (None, None))) for s in settings]
                                   for study, r in results.items()]))
    total = {s: sum(r[1][s][0] or 0 for r in results.values() if s in r[1]) for s in settings}
    ref = REFERENCE if REFERENCE in total else finest
    print("\n### Summary\n")
    print(table(["setting", "within spread", f"wall time vs {label(ref)}"],
                [[label(s), f"{within[s][0]}/{within[s][1]}",
                  f"{fmt(total[s] / total[ref]) if total[ref] else '—'}×"] for s in settings]))
    passing = [s for s in sorted(settings) if within[s][0] == within[s][1]]
    print(f"\nCheapest setting (lowest rate, then fewest iterations) with every entry within "
          f"the seed spread (or resolution) of the finest: "
          f"**{label(passing[0])}**"
          + (" — on partial results." if missing else "."))


if __name__ == "__main__":
    main(sys.argv[1:])
