# 11 x 11 x 9 = 1089 cases: more than the default limit of 1000
name: too_many_cases
base: ../../../scenarios/indoor/step_base.yaml
grid:
  rig.step_mm: [10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110]
  controller.deadband_mm: [0, 5, 10, 15, 20, 25, 30, 35, 40, 45, 50]
  controller.moving_average: [1, 2, 3, 4, 5, 6, 7, 8, 9]
