# Table 6.1: the crank's 11 speeds (rpm -> Hz) at dead bands of 10 and
# 20 mm, 22 runs; the aggregate gives the Bode plot (figure 6.30) and the
# -3 dB bandwidth. Run: rowsim sweep scenarios/indoor/frequency_response.yaml -j 2
name: frequency_response
base: crank_base.yaml
grid:
  controller.deadband_mm: [10, 20]
  rig.frequency_hz: [0.025, 0.033, 0.040, 0.050, 0.060, 0.080, 0.100, 0.170, 0.200, 0.250, 0.330]
