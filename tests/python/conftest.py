"""Fixtures of the Python package's tests (run by ctest, label `python`, with
PYTHONPATH at build/python and ROWSIM_EXECUTABLE the command of the same build)."""

import json
import os
import pathlib
import subprocess

import pytest

import rowsim

REPOSITORY = pathlib.Path(__file__).resolve().parents[2]

# A short field run: 10 m of soybean at 1.0 m/s (about 14 s simulated, 0.4 s here).
SHORT = {"tractor.run_length_m": 10}


@pytest.fixture
def short():
    return rowsim.Scenario.default().with_(SHORT)


@pytest.fixture
def rowsim_command():
    """Runs the rowsim command of this build; (exit code, stdout, stderr)."""
    executable = os.environ.get("ROWSIM_EXECUTABLE", str(REPOSITORY / "build" / "rowsim"))

    def call(*arguments, cwd=None):
        done = subprocess.run([executable, *arguments], stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, text=True, cwd=cwd)
        return done.returncode, done.stdout, done.stderr
    return call


def comparable(summary):
    """summary.json without what depends on the wall clock or the threads."""
    summary = json.loads(json.dumps(summary))
    for key in ("wall_time_s", "real_time_factor"):
        summary["metrics"].pop(key, None)
    summary["controller"].pop("timing", None)
    summary.pop("threads", None)
    summary.pop("malloc_tunables", None)
    return summary
