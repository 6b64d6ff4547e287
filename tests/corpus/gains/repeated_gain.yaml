# expect: [0-9]+: controllers\.fuzzy\.k: the key appears twice
controllers:
  fuzzy: {surface: {c0: 900, c1: 60}, k: 0.1, k: 0.2, input_scale: 2, output_scale: 0.5, spread_alpha: 1}
