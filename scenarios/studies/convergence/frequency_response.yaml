# Convergence study (docs/performance.md): table 6.1's 11 crank speeds at
# dead bands of 10 and 20 mm, at four physics rates and three solver
# iterations, 10 seeds each (2640 cases: run with --max-cases 2640).
name: convergence_frequency_response
base: ../../indoor/crank_base.yaml
grid:
  controller.deadband_mm: [10, 20]
  rig.frequency_hz: [0.025, 0.033, 0.040, 0.050, 0.060, 0.080, 0.100, 0.170, 0.200, 0.250, 0.330]
  sim.physics_rate_hz: [250, 500, 1000, 2000]
  sim.solver_iterations: [5, 10, 20]
  sim.seed: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
