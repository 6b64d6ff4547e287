# The paper's case: the planar three-leg parallel robot moves its end point C from (250, 250) mm
# to (300, 300) mm while a bounded disturbance acts on every leg; each leg is the paper's AC servo
# (a third-order plant) closed by its own controller at 1 kHz.
#
# Units: lengths in mm (as in the paper; keys say so), everything else SI: s, rad, V.
# Every key is required except `truth` (default: the reduced plant), `plant`, `controller_model`,
# the `simulation` keys (their defaults: 1 ms, 10 V, 10 rad, no initial error, no delay) and the
# mechanism: `geometry` is the planar_3rrr robot's (also `mechanism: {kind: planar_3rrr, legs:
# [...]}`; scenarios/one-axis.yaml shows the `axes` kind).
name: paper

geometry:
  # Bases A1, A2, A3; links A_i B_i (proximal) and B_i C (distal); elbow +1 puts B_i
  # counter-clockwise of the line A_i C, -1 clockwise.
  legs:
    - {base_mm: [0, 250], proximal_mm: 244, distal_mm: 244, elbow: 1}
    - {base_mm: [433, 0], proximal_mm: 244, distal_mm: 244, elbow: 1}
    - {base_mm: [433, 500], proximal_mm: 244, distal_mm: 244, elbow: 1}

motion:
  start_mm: [250, 250]
  end_mm: [300, 300]
  # The paper says "within 10 minutes", which reads like a slip for 10 s (see paper-600s.yaml).
  duration_s: 10
  rest_before_s: 0.5
  rest_after_s: 1.0
  time_scaling: minimum_jerk      # or minimum_snap (jerk also zero at both ends)

motor:                            # the paper's servo; k_v and k_e are our assumptions
  k_pre: 88                       # speed-loop gain
  k_i: 2.2                        # current feedback gain
  k_a: 6                          # power amplifier gain
  k_tp: 3.41                      # torque constant, N m / A
  l_p: 0.03837                    # winding inductance, H
  r_p: 5.09                       # winding resistance, ohm
  j_motor: 0.39                   # shaft inertia, kg m^2
  gear_ratio: 40
  j_load: 0.1                     # load inertia on the slow side, kg m^2
  k_v: 1.0                        # velocity feedback, V/(rad/s) (not given in the paper)
  k_e: 3.41                       # back-EMF, V/(rad/s) (= k_tp in SI; not given in the paper)

# The robot being simulated (the truth), apart from what the controllers believe:
#   reduced    the third-order plant below on every leg (exact), legs independent
#   motor      every leg's full-order servo (current loop, back-EMF, friction, voltage limit)
#   mechanism  the three legs as one rigid mechanism on the end point C (2 degrees of freedom),
#              the motors' electrical dynamics per leg
# Friction is on the motor side; the masses are assumptions (the paper gives none).
# Only `kind` is required. Left out, friction is none (0, 0), voltage_limit_v is .inf (no
# limit), the masses are the ones below (0.5, 0.5, 1.0 kg) and the encoder is the one below
# (131072 counts per revolution, 1e-6 rad of noise).
truth:
  kind: mechanism
  friction: {viscous: 0.01, coulomb: 0.1, coulomb_smoothing: 0.001}   # N m s/rad, N m, rad/s
  voltage_limit_v: .inf           # the amplifier's output limit, V
  mechanism: {proximal_mass_kg: 0.5, distal_mass_kg: 0.5, end_effector_mass_kg: 1.0}
  encoder: {counts_per_rev: 131072, noise_rad: 1.0e-6}   # per motor revolution; noise at the joint

# Optional: a plant that replaces the reduced plant of the motor (as `identify` writes it).
# plant: {a0: 0, a1: 121076, a2: 476.674, b0: 3007.48}
# Optional: what the controllers believe, when it differs from the plant (robustness studies).
# controller_model: {a0: 0, a1: 121076, a2: 476.674, b0: 3007.48}

# The equivalent disturbance d(t) of eq. (2), rad/s^3 (1 V of command is worth b0 ~ 3007 rad/s^3):
# its bound D is the sum of the amplitudes, 2000 rad/s^3.
disturbance:
  - {type: sinusoid, amplitude: 1000, frequency_hz: 1.0, phase_rad: 0}
  - {type: step, amplitude: 600, time_s: 1.0}
  - {type: band_limited_random, amplitude: 400, max_frequency_hz: 10, seed: 2024, components: 32}

simulation:
  sample_time_s: 0.001            # control period; the plant is discretised exactly for it
  u_max_v: 10                     # actuator limit |u| <= u_max (.inf for none)
  divergence_limit_rad: 10        # |e| beyond this ends the run as divergent
  # initial_error: [0.001, 0, 0]  # e, e', e'' at t = 0 on every leg

# Hand-picked gains that track stably (`fuzzysmc tune` finds better ones). S = e'' + c1 e' + c0 e;
# c0 = 10000, c1 = 200 put the sliding dynamics' double root at -100 rad/s.
controllers:
  classic:                        # eq. (4): u = u_eq - k S - (epsilon + D/b0) sgn(S)
    surface: {c0: 10000, c1: 200}
    k: 0.2
    epsilon: 0.1
    disturbance_bound: 2000
  boundary:                       # sgn(S) replaced by sat(S / phi)
    surface: {c0: 10000, c1: 200}
    k: 0.2
    epsilon: 0.1
    disturbance_bound: 2000
    phi: 5
  fuzzy:                          # eq. (6): u = u_eq - k S + output_scale flc(input_scale S)
    surface: {c0: 10000, c1: 200}
    k: 0
    input_scale: 0.6
    output_scale: 0.4
    spread_alpha: 1.0
  super_twisting:                 # u = u_eq - k1 |S|^(1/2) sgn(S) + v,  v' = -k2 sgn(S)
    surface: {c0: 10000, c1: 200}
    k1: 0.3
    k2: 20
  pid:                            # u = -(kp e + ki int e + kd e')
    kp: 1500
    ki: 30000
    kd: 0
