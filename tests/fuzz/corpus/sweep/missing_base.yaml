description: x
base: missing.yaml
grid: {rig.step_mm: []}
