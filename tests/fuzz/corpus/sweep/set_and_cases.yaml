name: cases
base: crank_base.yaml
set: {rig.cycles: 3}
cases:
  - {rig.frequency_hz: 0.05}
  - {controller.deadband_mm: 20, rig.frequency_hz: 0.1}
