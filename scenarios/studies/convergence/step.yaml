# Convergence study (docs/performance.md): the three steps of table 6.2
# (N = 3, D = 10 mm) at four physics rates and three solver iterations,
# 10 seeds each (360 cases).
name: convergence_step
base: ../../indoor/step_60mm.yaml
grid:
  rig.step_mm: [60, 100, 140]
  sim.physics_rate_hz: [250, 500, 1000, 2000]
  sim.solver_iterations: [5, 10, 20]
  sim.seed: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
