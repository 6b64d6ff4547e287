# expect: [0-9]+: plant\.b0: expected a finite number
plant: {a0: 0, a1: 121076, a2: 476.7, b0: big}
