"""What a controller written in Python answers, and rowguide's Python
reference (controller/clients/python) behind the in-process door.

A controller for rowsim.run(controller=...) is any object with
step(scan) -> command, and optionally configure(config) (the rowguide.h
configuration string the scenario gives every controller, called once
before the first face) and reset() (called after configure). `scan` is a
rowsim.Scan: face, t_s (its hand-over time [s]), and NumPy arrays
sample_t_s [s], angle_rad [rad, 0 straight down, + toward +y], range_m [m]
and valid [bool]; scan.samples gives the same as (t_s, angle_rad, range_m,
valid) tuples. The command is a Command, a (voltage_v, target_y_m,
target_found) tuple, or a voltage alone.
"""

import importlib
import os
import sys

from . import _paths


class Command:
    """One face's answer, as rg_command carries it."""

    __slots__ = ("voltage_v", "target_y_m", "target_found")

    def __init__(self, voltage_v, target_y_m=0.0, target_found=False):
        self.voltage_v = voltage_v        # valve voltage [V], > 0 drives the implement left (+y)
        self.target_y_m = target_y_m      # detected target rel. to the sensor [m, +left]; 0 if none
        self.target_found = target_found  # a plausible target was detected in this face

    def __repr__(self):
        return "Command(voltage_v=%r, target_y_m=%r, target_found=%r)" % (
            self.voltage_v, self.target_y_m, self.target_found)


def _reference_module():
    folder = os.environ.get("ROWSIM_PYTHON_CLIENTS", _paths.PYTHON_CLIENTS)
    if folder not in sys.path:
        sys.path.append(folder)
    return importlib.import_module("rowguide_reference")


class ReferenceController:
    """rowguide's algorithm in pure Python (controller/clients/python/
    rowguide_reference.py, unchanged), configured as the scenario configures
    the built-in rowguide: it gives the built-in's results bit for bit."""

    def __init__(self):
        self._reference = _reference_module()
        self._controller = None

    def configure(self, config):
        self._controller = self._reference.Controller(self._reference.parse_config(config))

    def step(self, scan):
        return self._controller.step(scan.samples)
