{base: step_base.yaml, grid: {rig.step_mm: [60, 100]}},
