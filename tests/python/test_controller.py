"""A controller written in Python, in rowsim's own process."""

import math
import os
import sys

import numpy as np
import pytest

import rowsim
from conftest import REPOSITORY


def test_the_reference_controller_is_the_built_in_bit_for_bit(short):
    built_in = rowsim.run(short, seed=4)
    python = rowsim.run(short, seed=4, controller=rowsim.ReferenceController())
    assert python.summary["controller"]["transport"] == "python"
    assert python.summary["controller"]["class"] == "python:rowsim.controllers.ReferenceController"
    for table in ("trace", "faces", "stations"):
        a, b = getattr(built_in, table), getattr(python, table)
        for name in a.dtype.names:
            assert np.array_equal(a[name], b[name], equal_nan=True), (table, name)
    assert python.metrics["implement_rms_mm"] == built_in.metrics["implement_rms_mm"]


def test_the_reference_client_module_is_the_one_in_controller_clients():
    reference = sys.modules.get("rowguide_reference") or __import__("rowguide_reference")
    assert os.path.samefile(os.path.dirname(reference.__file__),
                            REPOSITORY / "controller" / "clients" / "python")


class Recorder:
    """Records what it is given; commands a fixed voltage."""

    def __init__(self):
        self.calls = []

    def configure(self, config):
        self.calls.append(("configure", config))

    def reset(self):
        self.calls.append(("reset",))

    def step(self, scan):
        self.calls.append(("step", scan))
        return rowsim.Command(0.0, 0.0, False)


def test_configure_reset_then_one_step_a_face(short):
    recorder = Recorder()
    result = rowsim.run(short, seed=1, controller=recorder)
    assert recorder.calls[0][0] == "configure"
    assert "deadband_mm=10" in recorder.calls[0][1]
    assert recorder.calls[1] == ("reset",)
    scans = [call[1] for call in recorder.calls[2:]]
    assert len(scans) == len(result.faces)
    scan = scans[5]
    # what rg_scan carries, in SI
    assert scan.face == result.faces["face"][5]
    assert scan.t_s == result.faces["t_s"][5]
    assert len(scan) == result.faces["samples"][5] == len(scan.range_m)
    assert scan.valid.dtype == np.bool_ and int(scan.valid.sum()) == result.faces["valid"][5]
    assert np.all(np.diff(scan.sample_t_s) > 0) and scan.sample_t_s[-1] <= scan.t_s
    assert np.all(np.abs(scan.angle_rad) < 0.6)
    assert scan.samples[0] == (scan.sample_t_s[0], scan.angle_rad[0], scan.range_m[0],
                               int(scan.valid[0]))


@pytest.mark.parametrize("answer", [0.0, (0.0,), (0.0, 0.01, True), [1.5, 0.0, False],
                                    rowsim.Command(-2.0, -0.01, True)])
def test_a_command_is_a_command_a_tuple_or_a_voltage(short, answer):
    class Fixed:
        def step(self, scan):
            return answer
    result = rowsim.run(short, seed=1, controller=Fixed())
    voltage = answer if isinstance(answer, float) else (
        answer.voltage_v if isinstance(answer, rowsim.Command) else answer[0])
    assert np.all(result.faces["voltage_v"] == voltage)


def test_an_exception_ends_the_run_naming_the_face_and_time(short, tmp_path):
    class Failing:
        def step(self, scan):
            if scan.face == 20:
                raise ZeroDivisionError("the controller's own bug")
            return 0.0
    with pytest.raises(rowsim.ControllerError) as raised:
        rowsim.run(short, seed=1, controller=Failing(), out=tmp_path / "run")
    message = str(raised.value)
    assert message.startswith("controller 'python:test_controller.") and "Failing'" in message
    assert "at face" in message and "(t = " in message
    assert "ZeroDivisionError: the controller's own bug" in message
    assert isinstance(raised.value.__cause__, ZeroDivisionError)
    assert raised.value.__cause__.__traceback__ is not None
    assert not (tmp_path / "run").exists()  # no half-written folder
    assert os.listdir(tmp_path) == []


@pytest.mark.parametrize("answer, what", [((math.nan, 0.0, False), "voltage_v"),
                                          ((1.0, math.inf, True), "target_y_m")])
def test_a_non_finite_command_is_refused(short, answer, what):
    class NotANumber:
        def step(self, scan):
            return answer
    with pytest.raises(rowsim.ControllerError, match="non-finite " + what):
        rowsim.run(short, seed=1, controller=NotANumber())


def test_an_answer_of_the_wrong_kind_is_refused(short):
    class Wrong:
        def step(self, scan):
            return "3 V"
    with pytest.raises(rowsim.ControllerError, match="must return a rowsim.Command"):
        rowsim.run(short, seed=1, controller=Wrong())


def test_an_exception_in_configure_is_a_controller_error(short):
    class Refuses:
        def configure(self, config):
            raise ValueError("not my kind of config")

        def step(self, scan):
            return 0.0
    with pytest.raises(rowsim.ControllerError, match="in configure.*not my kind") as raised:
        rowsim.run(short, seed=1, controller=Refuses())
    assert isinstance(raised.value.__cause__, ValueError)


def test_an_object_without_step_is_a_type_error(short):
    with pytest.raises(TypeError, match="step"):
        rowsim.run(short, controller=object())


def test_a_controller_text_is_the_commands_controller_option(short):
    client = REPOSITORY / "controller" / "clients" / "python" / "rowguide_client.py"
    over_exec = rowsim.run(short, seed=4, controller="exec:%s %s" % (sys.executable, client))
    assert over_exec.summary["controller"]["transport"] == "exec"
    assert over_exec.metrics["implement_rms_mm"] == rowsim.run(short, seed=4).metrics[
        "implement_rms_mm"]
