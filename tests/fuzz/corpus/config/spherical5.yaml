# The motion optimization of the CMTM paper, Sec. V (Figs. 3-4):
#   motid optimize data/examples/spherical5.yaml --out out/spherical5
# A serial arm of 5 spherical joints (rotation-vector coordinates, links 0.2 m, no gravity) moves
# its end effector from [0 0 1] (at rest) through [0 1 0] at t = 1 s to [1 0 0] (at rest) at
# t = 2 s, with |tau_1k| < 0.1 N m, |tau_jk| < 20 N m (j = 2..5) and at least 0.1 m between the
# origins of non-adjacent links. The first joint can hardly move the arm (its inertia about the
# base is about 4 kg m^2), so the arm has to turn itself by moving its other joints with almost no
# angular momentum; the torque limit of joint 1 is therefore reached by continuation, from 200
# times the limit down to the limit, on a 20 ms grid, and the result polished on the 1 ms grid.
model: spherical5

trajectory:
  degree: 4
  num_bases: 24          # 0.1 s apart over 2 s
  spacing: 0.1
  start: clamped         # q = start_position, qd = qdd = 0
  end: clamped           # q = end_position, qd = qdd = 0
  free_end_position: true
  # The first guess: the whole arm turned by joint 1 (a rotation vector per spherical joint).
  initial_guess:
    - {time: 0.0, q: [0, 0, 0,  0, 0, 0,  0, 0, 0,  0, 0, 0,  0, 0, 0]}
    - {time: 1.0, q: [-1.5707963267948966, 0, 0,  0, 0, 0,  0, 0, 0,  0, 0, 0,  0, 0, 0]}
    - {time: 2.0, q: [0, 1.5707963267948966, 0,  0, 0, 0,  0, 0, 0,  0, 0, 0,  0, 0, 0]}

grid:
  step: 0.001            # the 1 ms sampling of the paper: costs, constraints and the summary
  coarse_step: 0.02      # the continuation steps

terms:
  - {name: start, quantity: point_position, link: tip, target: [0, 0, 1], time: 0.0, weight: 1000}
  - {name: via, quantity: point_position, link: tip, target: [0, 1, 0], time: 1.0, weight: 1000}
  - {name: end, quantity: point_position, link: tip, target: [1, 0, 0], time: 2.0, weight: 1000}
  # Bounds are penalties rho * weight * violation^2; the weights 1/limit^2 make them relative.
  - name: tau_joint1
    quantity: joint_torque
    joints: [joint1]
    limit: 0.1
    weight: 100
    continuation: [200, 50, 20, 10, 5, 3, 2, 1.5, 1]
  - name: tau
    quantity: joint_torque
    joints: [joint2, joint3, joint4, joint5]
    limit: 20
    weight: 0.0025
  # A small effort cost keeps the solution smooth (integral of tau^2 over the motion).
  - {name: effort_joint1, quantity: joint_torque, joints: [joint1], weight: 0.1}
  - name: effort
    quantity: joint_torque
    joints: [joint2, joint3, joint4, joint5]
    weight: 2.5e-6
  - name: distance
    quantity: point_distance
    links: [link1, link2, link3, link4, link5, tip]
    skip_adjacent: true    # adjacent origins are always 0.2 m apart
    lower: 0.1
    weight: 100

solver:
  lbfgs_rank: 40
  initial_penalty: 100
  penalty_growth: 10
  target_tolerance: 0.001    # [m]
  penalty_margin: 0.0005     # bounds tightened by this inside the penalty (N m and m)
  progress_every: 100
  continuation_steps:
    max_iterations: 1500
    max_penalty_stages: 4
  final:
    max_iterations: 500
    initial_penalty: 1000
    max_penalty_stages: 3

output:
  snapshots: 11
  end_effector: tip
  torque_plot_joints: [joint1]
