# Indoor step response (thesis 6.2.2.1, table 6.2): the sliding plate
# hides the first V-model and uncovers a second one 60 mm to the left.
# Moving average 3, dead band 10 mm, as in table 6.2.
name: step_60mm
description: "Rig step of 60 mm, N = 3, D = 10 mm (table 6.2: settling 1.0 s, 60 mm/s)"
sim:
  type: rig
  trace_rate_hz: 1000
rig:
  motion: step
  step_mm: 60
  step_time_s: 1.0
  duration_s: 5.0
controller:
  moving_average: 3
  deadband_mm: 10
expect:
  settling_time_s: {min: 0.7, max: 1.3}   # table 6.2: 1.0 s +-0.3
  cylinder_speed_mm_s: {min: 45.0, max: 75.0}   # table 6.2: 60 mm/s +-25 %
  controller_delay_s: {min: 0.17, max: 0.27}   # figure 6.6: 0.22 s +-0.05
