# expect: [0-9]+: controllers: missing key
gains: {}
