"""Studies from Python: a sweep of cases and seeds, and the thesis's
validation table, each as a pandas DataFrame.

A sweep's every case runs in a process of its own (forked from this one),
as the command's engine runs them: a case that crashes costs its row, not
the study.
"""

import itertools
import multiprocessing
import multiprocessing.connection
import os
import pathlib
import shutil
import signal
import subprocess
import tempfile

from . import _paths
from ._results import run


def _grid_cases(grid):
    if not grid:
        return [{}]
    keys = list(grid)
    for key in keys:
        if isinstance(grid[key], (str, bytes)) or not hasattr(grid[key], "__iter__"):
            raise TypeError("grid[%r]: expected a list of values" % key)
    return [dict(zip(keys, values)) for values in itertools.product(*(grid[k] for k in keys))]


def _case_child(connection, scenario, seed, controller):
    try:
        result = run(scenario, seed=seed, controller=controller, threads=1)
        connection.send(("ok", result.summary["seed"], result.metrics))
    except BaseException as error:  # the row says what ended the case
        connection.send(("error", None, "%s: %s" % (type(error).__name__, error)))
    finally:
        connection.close()


def _exit_text(exitcode):
    if exitcode is not None and exitcode < 0:
        return "the case's process ended by signal %d (%s)" % (
            -exitcode, signal.Signals(-exitcode).name)
    return "the case's process exited with %s before its result" % exitcode


def sweep(base, grid=None, cases=None, seeds=None, jobs=2, controller=None):
    """Runs every case of `base` (a Scenario) at every seed; a DataFrame, one
    row a case and seed: `case` (its number), `seed`, one column a swept key,
    one a metric (summary.json's names), and `error` (None, or what ended the
    case without a result).

    grid  -- {key: [values]}: every combination (the last key varies fastest)
    cases -- [{key: value}, ...]: explicit cases; with a grid, each case is
             crossed with the grid's combinations
    seeds -- [seed, ...]; None: each case's own sim.seed
    jobs  -- cases run at once
    Every case's scenario is built before any runs: a bad key or value raises
    InputError at once.
    """
    import pandas

    if jobs < 1:
        raise ValueError("jobs: expected 1 or more, got %r" % jobs)
    combinations = [dict(case, **point) for case in (cases or [{}]) for point in _grid_cases(grid)]
    scenarios = [base.with_(combination) for combination in combinations]
    planned = [(index, seed) for index in range(len(combinations)) for seed in (seeds or [None])]

    context = multiprocessing.get_context("fork")
    rows = {}
    running = {}  # connection -> (process, index, seed)
    pending = list(reversed(planned))

    def finish(connection):
        process, index, seed = running.pop(connection)
        try:
            status, effective_seed, value = connection.recv()
        except (EOFError, OSError):
            process.join()
            status, effective_seed, value = "error", None, _exit_text(process.exitcode)
        process.join()
        connection.close()
        row = {"case": index, "seed": effective_seed if effective_seed is not None else seed}
        row.update(combinations[index])
        if status == "ok":
            row.update(value)
            row["error"] = None
        else:
            row["error"] = value
        rows[(index, seed)] = row

    try:
        while pending or running:
            while pending and len(running) < jobs:
                index, seed = pending.pop()
                receiver, sender = context.Pipe(duplex=False)
                process = context.Process(target=_case_child,
                                          args=(sender, scenarios[index], seed, controller))
                process.start()
                sender.close()
                running[receiver] = (process, index, seed)
            for connection in multiprocessing.connection.wait(list(running)):
                finish(connection)
    except BaseException:
        for process, _, _ in running.values():
            process.terminate()
        for process, _, _ in running.values():
            process.join()
        raise
    return pandas.DataFrame([rows[key] for key in planned])


def _rowsim_executable():
    for candidate in (os.environ.get("ROWSIM_EXECUTABLE"), _paths.ROWSIM_EXECUTABLE,
                      shutil.which("rowsim")):
        if candidate and os.access(candidate, os.X_OK):
            return candidate
    raise FileNotFoundError("the rowsim command is neither at %s nor on PATH; set "
                            "ROWSIM_EXECUTABLE" % _paths.ROWSIM_EXECUTABLE)


def validate(seeds=10, jobs=2, set=None, beyond=True, out=None):
    """`rowsim validate`: the thesis's experiments, `seeds` seeds each; its
    table as a DataFrame (id, experiment, quantity, thesis, rowsim, band,
    verdict). `set` ({key: value}) overrides keys in every run (an
    experiment's own keys win); `beyond` False skips the runs beyond the
    thesis; `out` keeps validate's folder (validation.md, plots, runs) there,
    by the output-folder rules; None writes it to a temporary folder and
    removes it. Raises RuntimeError when validate could not run."""
    import json

    import pandas

    from ._scenario import _value_text

    temporary = None
    if out is None:
        temporary = tempfile.mkdtemp(prefix="rowsim-validate-")
        folder = pathlib.Path(temporary) / "validate"
    else:
        folder = pathlib.Path(out)
    command = [_rowsim_executable(), "validate", "--seeds", str(seeds), "-j", str(jobs), "--out",
               str(folder), "--quiet"]
    for key, value in (set or {}).items():
        command += ["--set", "%s=%s" % (key, _value_text(key, value))]
    if not beyond:
        command.append("--no-beyond")
    try:
        finished = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                  text=True)
        # 0: every row as expected; 1: a row failed that known_deviations.txt does not list
        if finished.returncode not in (0, 1) or not (folder / "validation.json").exists():
            raise RuntimeError("rowsim validate exited %d: %s" % (finished.returncode,
                                                                  finished.stderr.strip()))
        table = json.loads((folder / "validation.json").read_text())
    finally:
        if temporary is not None:
            shutil.rmtree(temporary, ignore_errors=True)
    frame = pandas.DataFrame(table["rows"])
    frame.attrs.update({"passed": table["passed"], "seeds": table["seeds"],
                        "rowsim_version": table["rowsim_version"]})
    return frame
