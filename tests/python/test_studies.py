"""rowsim.sweep and rowsim.validate: studies as DataFrames."""

import os
import resource
import signal

import pytest

import rowsim


def test_a_sweep_is_one_row_a_case_and_seed(short):
    frame = rowsim.sweep(short, grid={"tractor.speed_m_s": [0.5, 1.0],
                                      "controller.deadband_mm": [5, 10]},
                         seeds=[1, 2], jobs=2)
    assert len(frame) == 8
    assert list(frame[["case", "seed"]].itertuples(index=False, name=None))[:3] == [
        (0, 1), (0, 2), (1, 1)]
    assert list(frame["tractor.speed_m_s"])[::2] == [0.5, 0.5, 1.0, 1.0]
    assert list(frame["controller.deadband_mm"])[::2] == [5, 10, 5, 10]
    assert frame["error"].isna().all()
    # each row is that case's run
    one = rowsim.run(short.with_({"tractor.speed_m_s": 1.0, "controller.deadband_mm": 5}), seed=2)
    row = frame[(frame["case"] == 2) & (frame["seed"] == 2)].iloc[0]
    assert row["implement_rms_mm"] == one.metrics["implement_rms_mm"]


def test_cases_cross_the_grid(short):
    frame = rowsim.sweep(short, cases=[{"controller.moving_average": 1},
                                       {"controller.moving_average": 5}],
                         grid={"tractor.speed_m_s": [0.5, 1.5]}, jobs=2)
    assert len(frame) == 4
    assert list(frame["controller.moving_average"]) == [1, 1, 5, 5]
    assert frame["seed"].tolist() == [short["sim.seed"]] * 4


class CrashesWithDeadband7:
    """Crashes its process in a run whose controller dead band is 7 mm (the
    case's key reaches it in its configuration)."""

    def configure(self, config):
        self.crash = "deadband_mm=7;" in config

    def step(self, scan):
        if self.crash:
            resource.setrlimit(resource.RLIMIT_CORE, (0, 0))  # no core file in the source tree
            os.kill(os.getpid(), signal.SIGSEGV)
        return 0.0


def test_a_case_that_crashes_costs_its_row(short):
    frame = rowsim.sweep(short, cases=[{"controller.deadband_mm": 10},
                                       {"controller.deadband_mm": 7}],
                         seeds=[1, 2], jobs=2, controller=CrashesWithDeadband7())
    assert frame["error"].isna().tolist() == [True, True, False, False]
    assert frame["error"][2:].str.contains("SIGSEGV").all()
    assert frame["implement_rms_mm"][:2].notna().all()


def test_a_bad_case_is_refused_before_any_runs(short):
    with pytest.raises(rowsim.InputError, match="tractor.speed_m_s"):
        rowsim.sweep(short, grid={"tractor.speed_m_s": [1.0, 99.0]})


def test_validate_gives_the_table():
    table = rowsim.validate(seeds=1, jobs=2, beyond=False)
    assert {"id", "experiment", "quantity", "thesis", "rowsim", "band", "verdict"} <= set(
        table.columns)
    assert "step_60mm.controller_delay" in set(table["id"])
    assert len(table) > 40
    assert set(table["verdict"]) <= {"pass", "FAIL", "report"}
    assert table.attrs["seeds"] == 1
