# groove at 1.5 m/s, about 20 m, as in the thesis's field trials (6.2.2.2).
# The driver's weave is set to the tractor RMS the thesis measured in this
# run (table 6.3); the implement's tracking follows from the model.
name: line_marker_1.5
description: "Line-marker V-groove, 1.5 m/s (thesis table 6.3: tractor 66.7 mm, implement 19.4 mm RMS)"
sim:
  seed: 1
field:
  target: groove
tractor:
  speed_m_s: 1.5
  run_length_m: 20
driver:
  weave_rms_mm: 66.7
expect:
  implement_rms_mm: {max: 24.3}   # table 6.3: 19.4 mm, +25 %
  implement_max_mm: {max: 37}
  tractor_rms_mm: {min: 50.0, max: 83.4}   # 66.7 mm +-25 % for one seed (validate holds the 10-seed mean to +-15 %)
