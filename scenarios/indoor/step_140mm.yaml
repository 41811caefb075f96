# Indoor step response (thesis 6.2.2.1, table 6.2): the sliding plate
# hides the first V-model and uncovers a second one 140 mm to the left.
# Moving average 3, dead band 10 mm, as in table 6.2.
name: step_140mm
description: "Rig step of 140 mm, N = 3, D = 10 mm (table 6.2: settling 1.4 s, 100 mm/s)"
sim:
  type: rig
  trace_rate_hz: 1000
rig:
  motion: step
  step_mm: 140
  step_time_s: 1.0
  duration_s: 5.0
controller:
  moving_average: 3
  deadband_mm: 10
expect:
  settling_time_s: {min: 1.1, max: 1.7}   # table 6.2: 1.4 s +-0.3
  cylinder_speed_mm_s: {min: 75.0, max: 125.0}   # table 6.2: 100 mm/s +-25 %
  controller_delay_s: {min: 0.17, max: 0.27}   # figure 6.6: 0.22 s +-0.05
