# row at 1.0 m/s, about 20 m, as in the thesis's field trials (6.2.2.2).
# The driver's weave is set to the tractor RMS the thesis measured in this
# run (table 6.4); the implement's tracking follows from the model.
name: soybean_1.0
description: "Soybean rows, 1.0 m/s (thesis table 6.4: tractor 43.7 mm RMS; implement withheld)"
sim:
  seed: 1
field:
  target: row
tractor:
  speed_m_s: 1.0
  run_length_m: 20
driver:
  weave_rms_mm: 43.7
expect:
  implement_to_tractor_rms_ratio: {max: 0.6}
  tractor_rms_mm: {min: 32.8, max: 54.6}   # 43.7 mm +-25 % for one seed (validate holds the 10-seed mean to +-15 %)
# --set
tractor.speed_m_s=1.5
controller.deadband_mm=15
sim.seed=18000000000000000000
