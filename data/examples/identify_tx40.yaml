# motid identify on the Staubli TX40 excitation run of ../shared/data/ident/staubli_tx40_figaroh
# (Apache-2.0; see its README for units and conversions). Read in place, never copied.
#   build/apps/motid/motid identify data/examples/identify_tx40.yaml --out out/identify_tx40
project_root: ../..          # relative to this file; the paths below are relative to it
model: ../shared/data/ident/staubli_tx40_figaroh/tx40_mdh_modified.urdf
# The URDF's link_6 has mass 0.2 kg with a zero inertia tensor, which the URDF reader rejects;
# the identification needs only its kinematics.
urdf_inertials: ignore
data:
  layout: tables             # one column per joint, header Joint_1..Joint_6, no time column
  rate: 5000                 # Hz (ts = 0.0002 s in TX40_config.yaml)
  q: ../shared/data/ident/staubli_tx40_figaroh/pos_read_data.csv      # motor angles [rad]
  tau: ../shared/data/ident/staubli_tx40_figaroh/curr_data.csv        # motor torques [N m]
transmission:                # q_motor = R q, tau = R^T tau_motor
  motor_terms: true          # friction and rotor inertia of motor 6, which drives joints 5 and 6
  gear_ratios: [32, 32, 45, -48, 45, 32]
  couplings: [[6, 5, 32]]    # the wrist: motor 6 also turns with joint 5
  position_offsets: [0, -1.5707963267948966, 1.5707963267948966, 0, 0, 0]
processing:
  time_range: [0, 7.5]       # the excitation; the robot rests after 7.6 s
  lowpass_hz: 100            # 4th-order zero-phase Butterworth, as in FIGAROH
  filter_order: 4
  trim: 20                   # samples dropped at each end
  decimate: 20               # 250 Hz after filtering (above twice the cutoff)
parameters:
  friction: [viscous, coulomb, offset]
  rotor_inertia: true
  coulomb_velocity: 0.01     # rad/s, smooth sign tanh(qd / 0.01)
method: wls
validation_fraction: 0.2     # the last 1.5 s of the motion are held out
prior_weight: 1.0e-6
