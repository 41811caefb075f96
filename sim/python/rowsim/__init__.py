"""rowsim from Python: scenarios, runs, controllers written in Python, runs
stepped face by face, sweeps and the thesis's validation.

The package is a binding of the libraries the `rowsim` command links: a run
here gives the same results, bit for bit, as `rowsim run` with the same
scenario and seed. docs/python.md describes the API; docs/notebooks/tour.ipynb
is a tour.

Units are SI (m, s, V, rad) unless a name says otherwise (`_mm`); lateral
positions are world y, positive left of travel.
"""

from ._rowsim import ControllerError, InputError, Scan, __version__
from ._scenario import Scenario, keys
from ._results import Result, Table, run, Simulation
from .controllers import Command, ReferenceController
from .studies import sweep, validate

__all__ = ["__version__", "Command", "ControllerError", "InputError", "ReferenceController",
           "Result", "Scan", "Scenario", "Simulation", "Table", "keys", "run", "sweep",
           "validate"]
