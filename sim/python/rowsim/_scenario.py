"""Scenarios: loaded from YAML, the built-in default, with keys overridden.

A Scenario is immutable: with_() returns a new one. Keys are the dotted
names of `rowsim keys` (docs/scenarios.md); a bad key or value raises
rowsim.InputError with the message the command prints for `--set`.
"""

import json
import numbers
import os

from . import _rowsim


def _value_text(key, value):
    """A Python value as `--set key=value` would write it."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if value is None:
        return "null"
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        return repr(float(value))  # the shortest text that reads back as the same double
    if isinstance(value, (str, os.PathLike)):
        return os.fspath(value)
    raise TypeError("%s: a scenario value is a number, a bool, a text or None, got %s"
                    % (key, type(value).__name__))


def _flatten(tree, prefix=""):
    flat = {}
    for name, value in tree.items():
        if isinstance(value, dict) and name != "expect":
            flat.update(_flatten(value, prefix + name + "."))
        else:
            flat[prefix + name] = value
    return flat


class Scenario:
    """One scenario: every key with its value (defaults filled in)."""

    def __init__(self, impl):
        self._impl = impl

    @classmethod
    def load(cls, path, set=None):
        """The scenario file at `path` (YAML), with `set` ({key: value}) applied
        as `rowsim run --set` applies it."""
        return cls(_rowsim.Scenario.load(os.fspath(path))).with_(set)

    @classmethod
    def default(cls):
        """The built-in default: soybean rows at 1.0 m/s, the scenario `rowsim run`
        runs without a file."""
        return cls(_rowsim.Scenario.default())

    def with_(self, overrides=None, **keys):
        """A copy with keys overridden: with_({"tractor.speed_m_s": 1.5}), or with
        keyword arguments whose '__' stands for the dot (tractor__speed_m_s=1.5)."""
        items = dict(overrides or {})
        for name, value in keys.items():
            items[name.replace("__", ".")] = value
        assignments = ["%s=%s" % (key, _value_text(key, value)) for key, value in items.items()]
        return Scenario(self._impl.apply(assignments))

    @property
    def name(self):
        return self._impl.name

    @property
    def source(self):
        """The file it was loaded from, or None for the built-in default."""
        return self._impl.source

    def to_dict(self):
        """Every key and its value, nested by section, as summary.json's `scenario`."""
        return json.loads(self._impl.to_json())

    def __getitem__(self, key):
        flat = _flatten(self.to_dict())
        if key not in flat:
            raise KeyError(key)
        return flat[key]

    def keys(self):
        """The schema (as `rowsim keys`): one dict a key, with its unit, range,
        choices, meaning and this scenario's value."""
        flat = _flatten(self.to_dict())
        table = _rowsim.key_table()
        for row in table:
            row["value"] = flat.get(row["key"])
        return table

    def __repr__(self):
        return "rowsim.Scenario(%r, source=%r)" % (self.name, self.source)


def keys():
    """The schema of every scenario key, with the built-in default's values."""
    return Scenario.default().keys()
