# A metric the field run does not report.
scenarios: [../../../scenarios/field/soybean_1.5.yaml]
parameters:
  controller.deadband_mm: {kind: real, min: 0, max: 30}
objective: {gain_db: -1.0}
budget: 10
