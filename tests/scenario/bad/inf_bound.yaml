# an infinite bound
name: inf_bound
expect:
  tractor_rms_mm: {min: -.inf}
