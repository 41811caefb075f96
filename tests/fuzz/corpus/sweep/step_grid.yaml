# Figure 6.5: moving average N = 1, 3, 5 x dead band D = 10, 15, 20, 25 mm,
# at the three step distances of table 6.2 (36 runs): dead time, settling
# time and error for each N-D pair.
name: step_grid
base: step_base.yaml
grid:
  rig.step_mm: [60, 100, 140]
  controller.moving_average: [1, 3, 5]
  controller.deadband_mm: [10, 15, 20, 25]
