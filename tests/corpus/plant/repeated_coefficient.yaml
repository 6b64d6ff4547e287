# expect: [0-9]+: plant\.a1: the key appears twice
plant: {a0: 0, a1: 121076, a1: 5, a2: 476.7, b0: 3007}
