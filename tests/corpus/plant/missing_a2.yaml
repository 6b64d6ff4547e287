# expect: [0-9]+: plant\.a2: missing key
plant: {a0: 0, a1: 121076, b0: 3007}
