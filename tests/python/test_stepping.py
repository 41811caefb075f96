"""rowsim.Simulation: a run stepped face by face from Python."""

import pytest

import rowsim


def test_stepping_with_rowguides_answers_is_rowguides_run(short):
    built_in = rowsim.run(short, seed=5)
    reference = rowsim.ReferenceController()
    reference.configure(built_in.summary["controller"]["config"])
    sim = rowsim.Simulation(short, seed=5)
    scan = sim.reset()
    faces, done = 0, False
    while not done:
        scan, done = sim.step_face(reference.step(scan))
        faces += 1
    assert scan is None
    assert faces == len(built_in.faces)
    metrics = sim.result()
    for name in ("implement_rms_mm", "tractor_rms_mm", "detection_rms_mm"):
        assert metrics[name] == built_in.metrics[name], name
    assert sim.state()["done"]


def test_state_moves_with_the_commands(short):
    sim = rowsim.Simulation(short, seed=1)
    sim.reset()
    start = sim.state()
    for _ in range(30):  # full voltage left for about 2 s
        scan, done = sim.step_face(rowsim.Command(8.0))
    now = sim.state()
    assert now["t_s"] > start["t_s"] + 2.0
    # the tractor starts from rest toward 1.0 m/s
    assert now["distance_m"] > start["distance_m"] + 0.5
    # the sensor rides behind the tractor: its world x moves as the travel does (1e-3 m: the
    # implement's yaw shifts it by far less)
    assert (now["implement_x_m"] - start["implement_x_m"]) == pytest.approx(
        now["distance_m"] - start["distance_m"], abs=1e-3)
    assert now["slide_m"] > start["slide_m"] + 0.05  # the slide went left (+y)
    assert now["voltage_v"] == 8.0
    assert now["faces"] == 30


def test_reset_starts_afresh(short):
    sim = rowsim.Simulation(short, seed=1)
    first = sim.reset()
    sim.step_face(0.0)
    again = sim.reset()
    assert (again.face, again.t_s) == (first.face, first.t_s)
    assert (again.range_m == first.range_m).all()


def test_misuse_is_an_error_that_says_so(short):
    sim = rowsim.Simulation(short, seed=1)
    with pytest.raises(ValueError, match="before reset"):
        sim.step_face(0.0)
    with pytest.raises(ValueError, match="reset"):
        sim.state()
    sim.reset()
    with pytest.raises(ValueError, match="non-finite"):
        sim.step_face(float("nan"))
    with pytest.raises(TypeError, match="rowsim.Command"):
        sim.step_face("left")
    del sim  # abandoning a run in progress ends its thread


def test_a_bad_scenario_fails_at_construction():
    with pytest.raises(rowsim.InputError, match="seed"):
        rowsim.Simulation(rowsim.Scenario.default(), seed="many")
