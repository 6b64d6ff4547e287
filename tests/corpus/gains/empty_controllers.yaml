# expect: [0-9]+: controllers: holds no gains for the fuzzy controller
controllers: {}
