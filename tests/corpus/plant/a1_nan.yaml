# expect: [0-9]+: plant\.a1: expected a finite number
plant: {a0: 0, a1: .nan, a2: 476.7, b0: 3007}
