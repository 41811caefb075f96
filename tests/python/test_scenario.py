"""rowsim.Scenario: loading, overrides, the schema, and errors as the command gives them."""

import pytest

import rowsim
from conftest import REPOSITORY


def test_the_default_is_the_commands_default():
    s = rowsim.Scenario.default()
    assert s.source is None
    assert s["tractor.speed_m_s"] == 1.0
    assert s["field.target"] == "row"


def test_load_applies_set_as_the_command_does():
    path = REPOSITORY / "scenarios" / "field" / "line_marker_1.5.yaml"
    s = rowsim.Scenario.load(path, set={"tractor.speed_m_s": 0.5, "sim.seed": 7})
    assert s.source == str(path)
    assert s.name == "line_marker_1.5"
    assert s["tractor.speed_m_s"] == 0.5
    assert s["sim.seed"] == 7
    assert s["field.target"] == "groove"


def test_with_returns_a_copy_and_reads_keyword_keys():
    base = rowsim.Scenario.default()
    faster = base.with_(tractor__speed_m_s=1.5, controller__deadband_mm=5)
    assert faster["tractor.speed_m_s"] == 1.5
    assert faster["controller.deadband_mm"] == 5
    assert base["tractor.speed_m_s"] == 1.0  # unchanged
    # a float goes through its shortest text: the same double as --set 0.1
    assert base.with_({"tractor.speed_m_s": 0.1})["tractor.speed_m_s"] == 0.1


def test_keys_is_the_schema_with_units_ranges_and_values():
    table = {row["key"]: row for row in rowsim.keys()}
    speed = table["tractor.speed_m_s"]
    assert speed["unit"] == "m/s"
    assert (speed["min"], speed["max"]) == (0.1, 3.5)
    assert speed["value"] == 1.0
    assert table["field.target"]["choices"] == ["groove", "row"]
    assert len(table) > 100


@pytest.mark.parametrize("key, value", [("tractor.speed_m_s", 99), ("tractor.nope", 1),
                                        ("field.target", "maize")])
def test_a_bad_key_or_value_is_the_commands_message(rowsim_command, key, value):
    with pytest.raises(rowsim.InputError) as raised:
        rowsim.Scenario.default().with_({key: value})
    code, _, stderr = rowsim_command("run", "--quiet", "--set", "%s=%s" % (key, value))
    assert code == 2
    assert stderr.strip() == "rowsim: " + str(raised.value)


def test_a_missing_file_names_it():
    with pytest.raises(rowsim.InputError, match="/no/such.yaml: no such file"):
        rowsim.Scenario.load("/no/such.yaml")


def test_a_value_of_no_scenario_type_is_a_type_error():
    with pytest.raises(TypeError, match="tractor.speed_m_s"):
        rowsim.Scenario.default().with_({"tractor.speed_m_s": [1.0]})
