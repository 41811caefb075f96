# a seed beyond 2^64 - 1
name: huge_seed
sim:
  seed: 99999999999999999999
