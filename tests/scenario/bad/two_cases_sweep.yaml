# two cases, for a --max-cases 1 that refuses them
name: two_cases
base: ../../../scenarios/indoor/step_base.yaml
grid:
  rig.step_mm: [60, 100]
