# a grid key given twice: yaml-cpp would keep both
name: duplicate_grid_key
base: ../../../scenarios/indoor/step_base.yaml
grid:
  controller.deadband_mm: [10, 20]
  controller.deadband_mm: [15]
