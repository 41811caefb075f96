# A tune small enough for CI: the dead band and the moving average at
# 1.5 m/s over a 5 m run, two seeds, six candidates in the search.
name: tiny_tune
scenarios: [../../scenarios/field/soybean_1.5.yaml]
set: {tractor.run_length_m: 5}
parameters:
  controller.moving_average: {kind: integer, min: 2, max: 3}
  controller.deadband_mm: {kind: real, min: 0, max: 30}
objective: {implement_rms_mm: 1.0}
constraints:
  valve_saturated_fraction: {max: 0.5}
seeds: 2
holdout_seeds: 2
budget: 12
