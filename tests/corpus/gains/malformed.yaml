# expect: [0-9]+: malformed YAML
controllers:
  fuzzy: {surface: {c0: 900
