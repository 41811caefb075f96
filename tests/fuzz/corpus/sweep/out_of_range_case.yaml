base: step_base.yaml
grid:
  rig.step_mm: [60, 1000]
cases:
  - {controller.moving_average: 10}
