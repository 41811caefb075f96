# Which moving average, dead band and gain keep the implement closest to
# the soybean row at the thesis's three speeds? The thesis chose N = 3
# faces and a 10 mm dead band by hand (the base scenarios' values, with
# 0.06 V/mm); this searches them, every candidate on the same three seeds
# of field and driver per speed, and checks the best on five fresh seeds.
# Run: rowsim tune scenarios/tune/soybean_controller.yaml -j 2
# (docs/tuning.md has its result).
name: soybean_controller
scenarios:
  - ../field/soybean_0.5.yaml
  - ../field/soybean_1.0.yaml
  - ../field/soybean_1.5.yaml
parameters:
  controller.moving_average: {kind: integer, min: 1, max: 7}
  controller.deadband_mm: {kind: real, min: 0, max: 30}
  controller.gain_v_per_mm: {kind: real, min: 0.02, max: 0.3}
# The row's RMS offset, and a quarter of its largest (a plant the tines hit).
objective: {implement_rms_mm: 1.0, implement_max_mm: 0.25}
# A valve pinned at its limit most of the time is a controller at the edge
# of stability: at most a fifth of the run at each speed.
constraints:
  valve_saturated_fraction: {max: 0.2}
seeds: 3
holdout_seeds: 5
budget: 1260      # 140 candidates of 9 runs: 20 per moving-average length
method: sbplx
