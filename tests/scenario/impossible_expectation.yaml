# A scenario whose expectation cannot hold: the run must end with exit 1.
name: impossible_expectation
tractor:
  run_length_m: 3
expect:
  implement_rms_mm: {max: 0.001}
