# expect: [0-9]+: motor\.k_i: missing key
motor:                            # the paper's servo; k_v and k_e are our assumptions
  k_pre: 88                       # speed-loop gain
  # k_i removed                        # current feedback gain
  k_a: 6                          # power amplifier gain
  k_tp: 3.41                      # torque constant, N m / A
  l_p: 0.03837                    # winding inductance, H
  r_p: 5.09                       # winding resistance, ohm
  j_motor: 0.39                   # shaft inertia, kg m^2
  gear_ratio: 40
  j_load: 0.1                     # load inertia on the slow side, kg m^2
  k_v: 1.0                        # velocity feedback, V/(rad/s) (not given in the paper)
  k_e: 3.41                       # back-EMF, V/(rad/s) (= k_tp in SI; not given in the paper)
