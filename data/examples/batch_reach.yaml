# A template of `motid optimize` for data/examples/batch_synthetic.yaml: a built-in serial arm
# moves from rest at q = 0 to the joint angles ${q1}, ${q2} [rad] (joints 1 and 2) at t = 1 s,
# with |tau| <= ${tau_limit} N m and a small effort cost. motid batch fills in the $${...} values
# from each trial's substitutions.
model: ${model}
trajectory: {degree: 4, num_bases: 14, spacing: 0.1, start: clamped, end: clamped,
             free_end_position: true}
grid: {step: ${grid_step}}
terms:
  - {name: goal1, quantity: joint_position, joint: joint1, target: ${q1}, time: 1.0, weight: 1000}
  - {name: goal2, quantity: joint_position, joint: joint2, target: ${q2}, time: 1.0, weight: 1000}
  - {name: tau, quantity: joint_torque, joints: [joint1, joint2, joint3], limit: ${tau_limit},
     weight: 0.04}
  - {name: effort, quantity: joint_torque, joints: [joint1, joint2, joint3], weight: 0.001}
solver: {target_tolerance: 0.001, progress_every: 50, threads: 1, final: {max_iterations: 300}}
