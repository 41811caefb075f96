"""rowsim.run: the command's results bit for bit, in memory or in the command's folder."""

import json
import os

import numpy as np
import pytest

import rowsim
from conftest import REPOSITORY, comparable


def test_version_is_what_summary_json_records(short):
    assert rowsim.run(short).summary["rowsim_version"] == rowsim.__version__


def csv_text(table, formats):
    """A Table as the command writes its CSV (%.9g; integers and flags as such)."""
    names = table.dtype.names
    lines = [",".join(names)]
    for row in table:
        lines.append(",".join(formats.get(n, "%.9g") % (int(row[n]) if n in formats else row[n])
                              for n in names))
    return "\n".join(lines) + "\n"


FACE_FORMATS = {"face": "%d", "samples": "%d", "valid": "%d", "found": "%d", "in_run": "%d"}


@pytest.mark.parametrize("scenario, seed", [("field/soybean_0.5.yaml", 3),
                                            ("field/line_marker_1.0.yaml", 2)])
def test_results_are_the_commands_bit_for_bit(rowsim_command, tmp_path, scenario, seed):
    path = REPOSITORY / "scenarios" / scenario
    sets = {"tractor.run_length_m": 12}
    code, _, stderr = rowsim_command("run", str(path), "--seed", str(seed), "--quiet",
                                     "--no-report", "--set", "tractor.run_length_m=12",
                                     "--out", str(tmp_path / "command"))
    assert code == 0, stderr
    command = tmp_path / "command"
    result = rowsim.run(rowsim.Scenario.load(path, set=sets), seed=seed)
    expected = json.loads((command / "summary.json").read_text())
    assert comparable(result.summary) == comparable(expected)
    # the tables hold the doubles the files print with 9 digits
    assert csv_text(result.trace, {}) == (command / "trace.csv").read_text()
    assert csv_text(result.faces, FACE_FORMATS) == (command / "faces.csv").read_text()
    assert csv_text(result.stations, {}) == (command / "stations.csv").read_text()
    assert csv_text(result.psd, {}) == (command / "psd.csv").read_text()

    # with out=, the same folder, file for file
    written = rowsim.run(rowsim.Scenario.load(path, set=sets), seed=seed, out=tmp_path / "python",
                         report=False)
    assert written.folder == tmp_path / "python"
    assert sorted(os.listdir(written.folder)) == sorted(os.listdir(command))
    for name in ("trace.csv", "faces.csv", "stations.csv", "psd.csv"):
        assert (written.folder / name).read_bytes() == (command / name).read_bytes(), name


def test_without_out_nothing_touches_the_disk(short, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    result = rowsim.run(short, seed=1)
    assert result.folder is None
    assert os.listdir(tmp_path) == []


def test_out_follows_the_output_folder_rules(short, tmp_path):
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "notes.txt").write_text("not rowsim's")
    with pytest.raises(rowsim.InputError, match="mine"):
        rowsim.run(short, out=mine, report=False)
    assert os.listdir(mine) == ["notes.txt"]
    # a run folder rowsim wrote is replaced, as by the command
    first = rowsim.run(short, seed=1, out=tmp_path / "run", report=False)
    again = rowsim.run(short, seed=2, out=tmp_path / "run", report=False)
    assert again.summary["seed"] == 2
    assert json.loads((first.folder / "summary.json").read_text())["seed"] == 2


def test_tables_are_structured_arrays_and_frames(short):
    result = rowsim.run(short, seed=1)
    assert result.trace.dtype.names[:3] == ("t_s", "distance_m", "tractor_y_m")
    assert result.faces["found"].dtype == np.bool_
    frame = result.faces.to_pandas()
    assert list(frame.columns) == list(result.faces.dtype.names)
    assert len(frame) == len(result.faces)
    assert set(result.trace.columns()) == set(result.trace.dtype.names)
    # the metrics are summary.json's
    assert result.metrics is result.summary["metrics"]
    assert result.metrics["implement_rms_mm"] > 0


def test_render_needs_a_folder(short):
    with pytest.raises(rowsim.InputError, match="out="):
        rowsim.run(short, render=True)


def test_a_rig_run_has_no_stations():
    rig = rowsim.Scenario.load(REPOSITORY / "scenarios" / "indoor" / "step_60mm.yaml")
    result = rowsim.run(rig, seed=1)
    assert result.stations is None
    assert len(result.trace) > 0
