# Test data: the shipped UR5e side file with jerk and torque-rate limits added (test values; UR publishes neither),
# so that the gradient tests see jerk and torque-rate rows on the kitchen tasks.
srdf: ../../../models/ur5e.srdf
base_link: base_link
tip_link: tool0
tcp:
  link: tool0
  point: [0, 0, 0]
  speed_limit: 1.0            # m/s
acceleration_limits:          # rad/s^2
  default: 13.96
jerk_limits:                  # rad/s^3 (test value)
  default: 300.0
  wrist_3_joint: 600.0
torque_rate_limits:           # N m/s (test value)
  default: 400.0
capsules:
  - {name: shoulder,      link: shoulder_link,  p1: [0, 0, 0],                  p2: [0, -0.15, 0],                          radius: 0.09}
  - {name: upper_arm,     link: upper_arm_link, p1: [-0.42, 0, 0.1375],         p2: [0, 0, 0.1375],                         radius: 0.06}
  - {name: elbow,         link: forearm_link,   p1: [0, 0, 0.02],               p2: [0, 0, 0.18],                           radius: 0.065}
  - {name: forearm,       link: forearm_link,   p1: [-0.373156, 0, 0.00850418], p2: [0.000440611, 0.000121443, 0.00850418], radius: 0.05}
  - {name: wrist_1_axial, link: wrist_1_link,   p1: [0, 0, 0],                  p2: [0, 0, -0.155],                         radius: 0.0425}
  - {name: wrist_1_cross, link: wrist_1_link,   p1: [0, 0.03, 0],               p2: [0, -0.1, 0],                           radius: 0.0425}
  - {name: wrist_3,       link: wrist_3_link,   p1: [0, 0, -0.14],              p2: [0, 0, -0.01],                          radius: 0.038}
spheres:
  # self_only: checked against the robot's own capsules, never against the scene (it sits on the mount).
  - {name: base, link: base_link_inertia, center: [0, 0, 0.0325], radius: 0.09, self_only: true}
