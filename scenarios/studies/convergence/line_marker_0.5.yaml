# Convergence study (docs/performance.md): line_marker_0.5 at four physics rates and
# three solver iterations, 10 seeds each (120 cases).
name: convergence_line_marker_0.5
base: ../../field/line_marker_0.5.yaml
grid:
  sim.physics_rate_hz: [250, 500, 1000, 2000]
  sim.solver_iterations: [5, 10, 20]
  sim.seed: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
