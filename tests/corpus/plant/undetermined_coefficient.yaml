# expect: [0-9]+: standard_errors\.a1: the fit did not determine this coefficient
plant: {a0: 0, a1: 121076, a2: 476.7, b0: 3007}
standard_errors: {a0: 0, a1: .inf, a2: 3, b0: 4}
