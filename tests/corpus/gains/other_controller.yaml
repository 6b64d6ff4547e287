# expect: [0-9]+: controllers: holds no gains for the fuzzy controller
controllers:
  pid: {kp: 1, ki: 0, kd: 0}
