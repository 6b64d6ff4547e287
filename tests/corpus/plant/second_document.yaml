# expect: [0-9]+: a second YAML document
plant: {a0: 0, a1: 121076, a2: 476.7, b0: 3007}
---
plant: {}
