"""Ctrl-C (SIGINT) during a run: KeyboardInterrupt, promptly, and no half-written folder."""

import os
import signal
import threading
import time

import pytest

import rowsim


def test_sigint_from_a_controller_raises_keyboard_interrupt(short, tmp_path):
    class InterruptedAtFace20:
        def step(self, scan):
            if scan.face == 20:
                signal.raise_signal(signal.SIGINT)
            return 0.0
    with pytest.raises(KeyboardInterrupt):
        rowsim.run(short, seed=1, controller=InterruptedAtFace20(), out=tmp_path / "run")
    assert os.listdir(tmp_path) == []


LONG_RUN = {"field.length_m": 210, "tractor.run_length_m": 200}  # about 4 s here


def test_sigint_while_the_simulation_steps_is_honoured_within_milliseconds(tmp_path):
    long_run = rowsim.Scenario.default().with_(LONG_RUN)
    stepping = threading.Event()

    class Signals:
        def step(self, scan):
            stepping.set()
            return 0.0

    def interrupt():
        stepping.wait(30)
        time.sleep(0.3)  # well inside the run: the physics holds no GIL now
        interrupt.sent = time.monotonic()
        signal.raise_signal(signal.SIGINT)
    thread = threading.Thread(target=interrupt)
    thread.start()
    with pytest.raises(KeyboardInterrupt):
        rowsim.run(long_run, seed=1, controller=Signals(), out=tmp_path / "run")
    waited_s = time.monotonic() - interrupt.sent
    thread.join()
    # A check every 128 steps (0.128 s simulated, a few ms here); 1 s of slack
    # for a loaded machine.
    assert waited_s < 1.0
    assert os.listdir(tmp_path) == []


def test_sigint_while_a_stepped_run_is_waited_for():
    sim = rowsim.Simulation(rowsim.Scenario.default().with_(LONG_RUN), seed=1)
    sim.reset()
    timer = threading.Timer(0.2, signal.raise_signal, args=(signal.SIGINT,))
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        while True:
            sim.step_face(0.0)
    timer.join()
    sim.reset()  # the run can start again
