# row at 0.5 m/s, about 20 m, as in the thesis's field trials (6.2.2.2).
# The driver's weave is set to the tractor RMS the thesis measured in this
# run (table 6.4); the implement's tracking follows from the model.
name: soybean_0.5
description: "Soybean rows, 0.5 m/s (thesis table 6.4: tractor 59.7 mm RMS; implement withheld)"
sim:
  seed: 1
field:
  target: row
tractor:
  speed_m_s: 0.5
  run_length_m: 20
driver:
  weave_rms_mm: 59.7
expect:
  # The implement's soybean figures are rowsim's prediction (withheld from
  # the digest): the bound is relative to the tractor's weave, not tuned.
  implement_to_tractor_rms_ratio: {max: 0.6}
  tractor_rms_mm: {min: 44.8, max: 74.6}   # 59.7 mm +-25 % for one seed (validate holds the 10-seed mean to +-15 %)
