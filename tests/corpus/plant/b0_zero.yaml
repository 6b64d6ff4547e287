# expect: [0-9]+: plant\.b0: must not be 0
plant: {a0: 0, a1: 121076, a2: 476.7, b0: 0}
