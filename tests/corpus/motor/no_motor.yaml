# expect: [0-9]+: motor: missing key \(is .motr. a typo\?\)
motr:
  k_pre: 88
