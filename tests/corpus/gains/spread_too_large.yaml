# expect: [0-9]+: controllers\.fuzzy\.spread_alpha: 1000 makes neighbouring term centres coincide
controllers:
  fuzzy: {surface: {c0: 900, c1: 60}, k: 0.1, input_scale: 2, output_scale: 0.5, spread_alpha: 1000}
