name: [a, b]
? {x: 1}
: 2
expect: {implement_rms_mm: {mean: 3}}
# --set
=1
sim.seed=-1
driver.mode={replay: 1}
