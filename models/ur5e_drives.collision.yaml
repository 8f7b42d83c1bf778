# knotspan side file for ur5e.urdf with the joints' drives: ur5e.collision.yaml (the paper's model) plus
# joint_dynamics, for plant studies (verify --plant, scripts/bench-reality.py). Use it with
# --robot models/ur5e.urdf --side models/ur5e_drives.collision.yaml.
# Capsules are segments (p1, p2 in the named URDF link's frame, metres) swept by a radius.
# Numbers: the paper's UR5e collision model and limits (joint acceleration 13.96 rad/s^2, TCP speed 1.0 m/s).
srdf: ur5e.srdf
base_link: base_link
tip_link: tool0
tcp:
  link: tool0
  point: [0, 0, 0]
  speed_limit: 1.0            # m/s
acceleration_limits:          # rad/s^2, per joint name; 'default' applies to joints not listed
  default: 13.96
# Universal Robots publishes no rotor inertia or friction. 0.1 kg m^2 is the armature of MuJoCo Menagerie's
# universal_robots_ur5e model (google-deepmind/mujoco_menagerie, BSD-3; marked there as not carefully tuned):
# an estimate of the gearmotors' reflected inertia, without which the twin's wrists weigh 1e-4 kg m^2.
joint_dynamics:
  source: "estimate: MuJoCo Menagerie's universal_robots_ur5e armature (untuned); UR publishes none"
  armature: {default: 0.1}    # kg m^2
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
