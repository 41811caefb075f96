# a key given twice in one case
name: duplicate_case_key
base: ../../../scenarios/indoor/step_base.yaml
cases:
  - {rig.step_mm: 60}
  - {rig.step_mm: 100, rig.step_mm: 140}
