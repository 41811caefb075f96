# row at 1.5 m/s, about 20 m, as in the thesis's field trials (6.2.2.2).
# The driver's weave is set to the tractor RMS the thesis measured in this
# run (table 6.4); the implement's tracking follows from the model.
name: soybean_1.5
description: "Soybean rows, 1.5 m/s (thesis table 6.4: tractor 47.8 mm RMS; implement withheld)"
sim:
  seed: 1
field:
  target: row
tractor:
  speed_m_s: 1.5
  run_length_m: 20
driver:
  weave_rms_mm: 47.8
expect:
  implement_to_tractor_rms_ratio: {max: 0.6}
  tractor_rms_mm: {min: 35.8, max: 59.8}   # 47.8 mm +-25 % for one seed (validate holds the 10-seed mean to +-15 %)
