# expect: [0-9]+: plant: expected a mapping
plant: [0, 121076, 476.7, 3007]
