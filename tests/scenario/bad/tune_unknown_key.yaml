# A tune file with a key rowsim does not know.
scenarios: [../../../scenarios/field/soybean_1.5.yaml]
parameters:
  controller.deadband_mm: {kind: real, min: 0, max: 30}
objective: {implement_rms_mm: 1.0}
budget: 10
iterations: 5
