# a key given nested and dotted
name: nested_and_dotted
sim: {seed: 1}
sim.seed: 2
