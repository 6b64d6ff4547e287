# Gains of every controller kind for the export tests (tests/cli/test_export_*.cpp): numbers away
# from round values, and a spread alpha != 1, so that every constant of the exported text matters.
controllers:
  classic:
    surface: {c0: 12345.678, c1: 201.5}
    k: 0.23
    epsilon: 0.11
    disturbance_bound: 2100
  boundary:
    surface: {c0: 9876.5, c1: 180.25}
    k: 0.17
    epsilon: 0.09
    disturbance_bound: 1900
    phi: 4.5
  fuzzy:
    surface: {c0: 12345.678, c1: 201.5}
    k: 0.05
    input_scale: 0.37
    output_scale: 0.52
    spread_alpha: 1.3
  super_twisting:
    surface: {c0: 11000, c1: 210}
    k1: 0.31
    k2: 22.5
  pid:
    kp: 1450
    ki: 29000
    kd: 1.5
  integral:
    surface: {c0: 11500, c1: 205}
    ci: 230000
    k: 0.21
    epsilon: 0.12
    disturbance_bound: 2050
    phi: 4.5
