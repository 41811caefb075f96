# The step rig for the figure 6.5 grid (see step_grid.yaml).
name: step
description: "Rig step response"
sim:
  type: rig
  trace_rate_hz: 1000
rig:
  motion: step
  step_mm: 60
  step_time_s: 1.0
  duration_s: 6.0
