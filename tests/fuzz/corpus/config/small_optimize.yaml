model: serial2
trajectory: {num_bases: 14, spacing: 0.1}
grid: {step: 0.01, coarse_step: 0.05}
terms:
  - {quantity: joint_position, joint: joint1, target: 0.6, time: 0.5}
  - {quantity: joint_torque, joints: [joint1], limit: 1, continuation: [2, 1]}
solver: {threads: 1, final: {max_iterations: 3}}
output: {snapshots: 3}
