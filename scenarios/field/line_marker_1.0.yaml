# groove at 1.0 m/s, about 20 m, as in the thesis's field trials (6.2.2.2).
# The driver's weave is set to the tractor RMS the thesis measured in this
# run (table 6.3); the implement's tracking follows from the model.
name: line_marker_1.0
description: "Line-marker V-groove, 1.0 m/s (thesis table 6.3: tractor 50.8 mm, implement 14.5 mm RMS)"
sim:
  seed: 1
field:
  target: groove
tractor:
  speed_m_s: 1.0
  run_length_m: 20
driver:
  weave_rms_mm: 50.8
expect:
  implement_rms_mm: {max: 18.1}   # table 6.3: 14.5 mm, +25 %
  implement_max_mm: {max: 37}
  tractor_rms_mm: {min: 38.1, max: 63.5}   # 50.8 mm +-25 % for one seed (validate holds the 10-seed mean to +-15 %)
