# a negative seed
name: negative_seed
sim:
  seed: -1
