# a NaN bound would always hold
name: nan_bound
expect:
  tractor_rms_mm: {max: .nan}
