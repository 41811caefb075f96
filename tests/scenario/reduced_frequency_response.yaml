# A reduced table 6.1 sweep for CI: four frequencies at dead band 10 mm,
# one start-up and two analysed cycles.
name: reduced_frequency_response
base: ../../scenarios/indoor/crank_base.yaml
set:
  rig.cycles: 2
grid:
  rig.frequency_hz: [0.05, 0.1, 0.2, 0.33]
