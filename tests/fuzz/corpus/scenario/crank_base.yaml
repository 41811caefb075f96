# Indoor frequency response (thesis 6.2.2.1, table 6.1): a cardboard V-model
# moved sideways by a crank, full amplitude 150 mm (+-75 mm); the slide
# follows it. One start-up cycle, then three analysed cycles.
name: crank
description: "Rig crank, +-75 mm"
sim:
  type: rig
  trace_rate_hz: 200
rig:
  motion: crank
  crank_amplitude_mm: 75
  frequency_hz: 0.1
  settle_cycles: 1
  cycles: 3
controller:
  moving_average: 3
  deadband_mm: 10
