# expect: [0-9]+: plant: missing key \(is .plnt. a typo\?\)
plnt: {a0: 0, a1: 121076, a2: 476.7, b0: 3007}
fit: {fit_percent: 99}
