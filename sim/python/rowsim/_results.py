"""Runs and what they give: rowsim.run, rowsim.Simulation, Result, Table."""

import os
import pathlib

import numpy as np

from . import _rowsim
from ._scenario import Scenario


class Table(np.ndarray):
    """A run's table as a NumPy structured array: one field a column, named,
    ordered and in the units of the run's CSV file of the same name
    (docs/metrics.md). to_pandas() gives it as a DataFrame."""

    def to_pandas(self):
        import pandas
        return pandas.DataFrame({name: np.asarray(self[name]) for name in self.dtype.names})

    def columns(self):
        """{column: 1-D array}, the table as a dict of columns."""
        return {name: np.asarray(self[name]) for name in self.dtype.names}


def _table(columns):
    names = list(columns)
    length = len(columns[names[0]]) if names else 0
    array = np.empty(length, dtype=[(name, columns[name].dtype) for name in names])
    for name in names:
        array[name] = columns[name]
    return array.view(Table)


class Result:
    """One finished run.

    summary  -- what summary.json holds, as a dict
    metrics  -- summary["metrics"]: the same names and values (docs/metrics.md)
    passed   -- whether the scenario's expectations held
    trace, faces, stations, psd -- Tables (stations and psd are None where the
                run has none: a rig run, a field run under one Welch segment)
    folder   -- the output folder (a pathlib.Path) when run with out=, else None
    """

    def __init__(self, raw):
        self.summary = raw["summary"]
        self.metrics = self.summary["metrics"]
        tables = raw["tables"]
        self.trace = _table(tables["trace"])
        self.faces = _table(tables["faces"])
        self.stations = _table(tables["stations"]) if "stations" in tables else None
        self.psd = _table(tables["psd"]) if "psd" in tables else None
        self.folder = pathlib.Path(raw["folder"]) if raw["folder"] is not None else None

    @property
    def passed(self):
        return self.summary["expectations"]["passed"]

    def __repr__(self):
        return "rowsim.Result(%r, seed %d, implement_rms_mm=%.4g)" % (
            self.summary["scenario"]["name"], self.summary["seed"],
            self.metrics.get("implement_rms_mm", float("nan")))


def _split_controller(controller):
    """(a Python controller object, a --controller text): one of them or neither."""
    if controller is None:
        return None, None
    if isinstance(controller, (str, os.PathLike)):
        return None, os.fspath(controller)
    return controller, None


def run(scenario=None, seed=None, controller=None, out=None, render=False, report=True,
        threads=None, quiet=True):
    """Runs `scenario` (default: Scenario.default()) to its end.

    seed       -- master seed (as `rowsim run --seed`); None: the scenario's sim.seed
    controller -- None (the scenario's), a Python object with step(scan) (see
                  rowsim.controllers), or a --controller text: LIB.so, isolate:LIB.so,
                  exec:COMMAND, connect:HOST:PORT
    out        -- None: nothing touches the disk; a folder: the folder `rowsim run
                  --out` writes, by the same rules (it must not exist, or be a run
                  folder rowsim wrote; complete or absent, never half written)
    render     -- also render video.mp4 and PNG stills into `out`
    report     -- with out: the plots and report.html
    threads    -- 1 or 2 (default as the command: 2 where two CPUs are free); the
                  results are the same either way
    quiet      -- False: the command's progress line on the terminal

    The GIL is released while the simulation runs; Ctrl-C raises
    KeyboardInterrupt within milliseconds. An exception in a Python controller
    raises ControllerError (the face and time in its message, the exception as
    its __cause__); a bad key or value, InputError.
    """
    scenario = scenario if scenario is not None else Scenario.default()
    python_controller, spec = _split_controller(controller)
    raw = _rowsim.run(scenario._impl, None if seed is None else str(seed), python_controller, spec,
                      None if out is None else os.fspath(out), render, report, threads, quiet)
    return Result(raw)


class Simulation:
    """A run stepped from outside, one mirror face at a time:

        sim = rowsim.Simulation(scenario, seed=1)
        scan = sim.reset()
        done = False
        while not done:
            scan, done = sim.step_face(my_policy(scan))
        print(sim.result()["implement_rms_mm"])

    reset() starts the run and returns the first face's Scan; step_face(command)
    answers that face (a Command, a (voltage_v, target_y_m, target_found) tuple
    or a voltage) and returns (the next Scan, False), or (None, True) once the
    run has ended. The call order is Gymnasium's reset/step, without depending
    on it. Answering each face as rowguide would gives rowguide's run bit for bit.
    """

    def __init__(self, scenario=None, seed=None, threads=1):
        scenario = scenario if scenario is not None else Scenario.default()
        self._run = _rowsim.SteppedRun(scenario._impl, None if seed is None else str(seed),
                                       threads)

    def reset(self):
        return self._run.reset()

    def step_face(self, command):
        return self._run.step_face(command)

    def state(self):
        """Where things stand now (world y, m, + left): t_s, distance_m,
        tractor_y_m, tractor_nominal_y_m, implement_x_m and implement_y_m (the
        sensor, world x and y), target_y_m
        (the row at the sensor), slide_m, voltage_v, faces, done."""
        return self._run.state()

    def result(self):
        """The metrics so far (complete once the run has ended), as summary.json's."""
        return self._run.metrics()

    def tables(self):
        """{"trace": Table, "faces": Table, ...} of the run so far."""
        return {name: _table(columns) for name, columns in self._run.tables().items()}
