#!/usr/bin/env python3
"""Soybean detection against the row's line and against the plant under the
beam (docs/error-budget.md, "Soybean detection by speed"): does reading the
error against the plant where it is judged, as a video still shows it,
make it grow with speed as the thesis's did (17 -> 29 mm)?

Each seed's rows are planted by this script (slots every 0.1 m, 5 % empty,
scattered 20 mm along and 10 mm across, the field's defaults) and given to
rowsim as field.plants_csv, so every stem is known. For each soybean
scenario (0.5 / 1.0 / 1.5 m/s) it prints the mean over the seeds of four
detection RMS [mm]: per face against the line (rowsim's detection_rms_mm)
and against the target row's plant nearest the beam where it crossed the
detection; at the 0.2 m stations, the last detection against the line
(detection_station_rms_mm) and against the plant nearest the sensor then.

    python3 scenarios/validation/soybean_detection_by_plant.py [--build build] [--seeds 10]
"""
import argparse
import math
import pathlib
import sys
import tempfile

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[2]


def plant_rows(seed):
    """(x, y) of every plant of three rows 0.6 m apart [m, world], and of the target row."""
    rng = np.random.default_rng(1000 + seed)
    every, target = [], []
    for row_y in (-0.6, 0.0, 0.6):
        x = np.arange(-2.0, 33.0, 0.1)
        x = x[rng.random(x.size) > 0.05]
        x = x + rng.normal(0.0, 0.02, x.size)
        y = row_y + rng.normal(0.0, 0.01, x.size)
        every += list(zip(x, y))
        if row_y == 0.0:
            target = sorted(zip(x, y))
    return every, np.array(target)


def nearest_plant_y(target, x):
    i = np.clip(np.searchsorted(target[:, 0], x), 1, len(target) - 1)
    left, right = target[i - 1], target[i]
    return np.where(np.abs(x - left[:, 0]) < np.abs(right[:, 0] - x), left[:, 1], right[:, 1])


def rms_mm(errors_m):
    return 1e3 * math.sqrt(float(np.mean(np.square(errors_m))))


def one_run(rowsim, speed, seed, folder):
    every, target = plant_rows(seed)
    csv = folder / f"plants_{seed}.csv"
    csv.write_text("x_m,y_m\n" + "".join(f"{x:.5f},{y:.5f}\n" for x, y in every))
    scenario = rowsim.Scenario.load(ROOT / f"scenarios/field/soybean_{speed}.yaml",
                                    set={"field.plants_csv": str(csv)})
    # The sensor's world x against the tractor's travel: a constant.
    stepped = rowsim.Simulation(scenario, seed=seed)
    stepped.reset()
    state = stepped.state()
    sensor_x_less_travel_m = state["implement_x_m"] - state["distance_m"]
    result = rowsim.run(scenario, seed=seed)
    trace, faces, stations = result.trace, result.faces, result.stations
    value = {k["key"]: k["value"] for k in scenario.keys()}
    mirror_rad_s = 2 * math.pi * value["sensor.mirror_rpm"] / 60
    face_s = 2 * math.pi / value["sensor.mirror_faces"] / mirror_rad_s
    height_m = value["sensor.mount_height_mm"] * 1e-3

    def sensor_x(t):
        return np.interp(t, trace["t_s"], trace["distance_m"]) + sensor_x_less_travel_m

    found = (faces["in_run"] == 1) & (faces["found"] == 1)
    detected = faces["detected_y_m"][found]
    # The beam crossed the detection at the face's middle plus its angle's share.
    crossed_s = faces["t_s"][found] - face_s / 2 + np.arctan2(detected, height_m) / (2 * mirror_rad_s)
    sensor_y = np.interp(crossed_s, trace["t_s"], trace["implement_y_m"])
    line_y = np.interp(crossed_s, trace["t_s"], trace["target_y_m"])
    per_face_line = detected - (line_y - sensor_y)
    per_face_plant = detected - (nearest_plant_y(target, sensor_x(crossed_s)) - sensor_y)

    station_s = np.interp(stations["distance_m"], trace["distance_m"], trace["t_s"])
    at_line, at_plant = [], []
    last, k = None, -1
    for t, offset in zip(station_s, stations["implement_offset_m"]):
        while k + 1 < len(faces) and faces["t_s"][k + 1] <= t:
            k += 1
            if faces["found"][k]:
                last = faces["detected_y_m"][k]
        if last is None:
            continue
        at_line.append(last + offset)
        plant_from_line = nearest_plant_y(target, np.array([sensor_x(t)]))[0] - np.interp(
            t, trace["t_s"], trace["target_y_m"])
        at_plant.append(last - (plant_from_line - offset))
    return [rms_mm(per_face_line), rms_mm(per_face_plant), rms_mm(at_line), rms_mm(at_plant)]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=str(ROOT / "build"))
    parser.add_argument("--seeds", type=int, default=10)
    args = parser.parse_args()
    sys.path.insert(0, str(pathlib.Path(args.build) / "python"))
    import rowsim
    print(f"Soybean detection RMS [mm], mean over seeds 1-{args.seeds}\n")
    print("| speed | per face, against the line | per face, against the plant under the beam | "
          "at the stations, against the line | at the stations, against the plant under the "
          "sensor |")
    print("| --- | --- | --- | --- | --- |")
    with tempfile.TemporaryDirectory(prefix="rowsim_detection_") as tmp:
        for speed in ("0.5", "1.0", "1.5"):
            runs = [one_run(rowsim, speed, seed, pathlib.Path(tmp))
                    for seed in range(1, args.seeds + 1)]
            means = [sum(r[i] for r in runs) / len(runs) for i in range(4)]
            print(f"| {speed} m/s | " + " | ".join(f"{m:.1f}" for m in means) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
