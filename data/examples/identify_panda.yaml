# motid identify on the Franka Emika Panda run of Gaz et al. (RA-L 2019) kept in
# ../shared/data/ident/panda_gaz2019_GPL3 (GPL-3.0 reference data: read in place, never copied).
#   build/apps/motid/motid identify data/examples/identify_panda.yaml --out out/identify_panda
project_root: ../..          # relative to this file; the paths below are relative to it
model: data/models/panda_mdh.urdf
data:
  layout: stacked            # one number per line, 7 per sample
  time: ../shared/data/ident/panda_gaz2019_GPL3/exciting_traj_time.txt        # irregular, ~1 kHz
  q: ../shared/data/ident/panda_gaz2019_GPL3/exciting_traj_positions.txt      # rad
  qd: ../shared/data/ident/panda_gaz2019_GPL3/exciting_traj_velocity.txt      # rad/s (measured)
  tau: ../shared/data/ident/panda_gaz2019_GPL3/exciting_traj_torques.txt      # N m (link side)
processing:
  resample_hz: 1000          # the log's times are irregular (0.7 to 8.8 ms)
  time_range: [0.5, 20.5]    # the Fourier part, without the velocity ramps
  lowpass_hz: 10             # the excitation (5 harmonics of 0.075 Hz) is below 0.4 Hz
  filter_order: 4
  trim: 50
  decimate: 10               # 100 Hz (above twice the cutoff)
parameters:
  friction: [viscous, coulomb, offset]   # the paper's linear model fv qd + fc sign(qd) + fo
  rotor_inertia: false
  coulomb_velocity: 0.01
method: ols                  # the paper's classical identification (CLS)
validation_fraction: 0.25    # the last 5 s are held out
prior_weight: 1.0e-6
