name: bad
sim:
  seed: [1
