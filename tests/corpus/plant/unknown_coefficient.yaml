# expect: [0-9]+: plant\.a3: unknown key
plant: {a0: 0, a1: 121076, a2: 476.7, a3: 1, b0: 3007}
