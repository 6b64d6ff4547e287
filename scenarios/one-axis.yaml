# One servo axis: the paper's AC servo alone (a turntable, one joint), moving 0.2 rad in 2 s in
# joint space while the paper's sinusoidal disturbance acts. The truth is the full-order motor
# (current loop, back-EMF, friction); the controllers are designed on the motor's reduced plant.
#
# What an `axes` scenario holds: `mechanism: {kind: axes, count: N}` (N independent axes), a
# motion per axis (`start`, `end`: one value per axis, rad), and the servo of every axis (`motor`,
# or a `plant` as `identify --out` writes it). No end point: the metrics are each axis's own.
name: one-axis

mechanism: {kind: axes, count: 1}

motion:
  start: [0]                      # rad, one per axis
  end: [0.2]
  duration_s: 2
  rest_before_s: 0.2
  rest_after_s: 0.5
  time_scaling: minimum_jerk

motor:                            # the paper's servo (see paper.yaml)
  k_pre: 88
  k_i: 2.2
  k_a: 6
  k_tp: 3.41
  l_p: 0.03837
  r_p: 5.09
  j_motor: 0.39
  gear_ratio: 40
  j_load: 0.1
  k_v: 1.0
  k_e: 3.41

truth:
  kind: motor
  friction: {viscous: 0.01, coulomb: 0.1, coulomb_smoothing: 0.001}

disturbance:
  - {type: sinusoid, amplitude: 1000, frequency_hz: 1.0, phase_rad: 0}

simulation:
  u_max_v: 10                     # sample_time_s 0.001 and divergence_limit_rad 10 by default
