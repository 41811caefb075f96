# groove at 0.5 m/s, about 20 m, as in the thesis's field trials (6.2.2.2).
# The driver's weave is set to the tractor RMS the thesis measured in this
# run (table 6.3); the implement's tracking follows from the model.
name: line_marker_0.5
description: "Line-marker V-groove, 0.5 m/s (thesis table 6.3: tractor 43.3 mm, implement 13.1 mm RMS)"
sim:
  seed: 1
field:
  target: groove
tractor:
  speed_m_s: 0.5
  run_length_m: 20
driver:
  weave_rms_mm: 43.3
expect:
  implement_rms_mm: {max: 16.4}   # table 6.3: 13.1 mm, +25 %
  implement_max_mm: {max: 37}      # the thesis's largest implement error at any speed
  tractor_rms_mm: {min: 32.5, max: 54.1}   # 43.3 mm +-25 % for one seed (validate holds the 10-seed mean to +-15 %)
