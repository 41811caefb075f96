# A searched range beyond the key's own (dead band 0 to 100 mm).
scenarios: [../../../scenarios/field/soybean_1.5.yaml]
parameters:
  controller.deadband_mm: {kind: real, min: 0, max: 200}
objective: {implement_rms_mm: 1.0}
budget: 10
