# Seven moving-average lengths need seven candidates after the base: 8 x 2 runs.
scenarios: [../../../scenarios/field/soybean_1.5.yaml]
parameters:
  controller.moving_average: {kind: integer, min: 1, max: 7}
objective: {implement_rms_mm: 1.0}
seeds: 2
budget: 10
