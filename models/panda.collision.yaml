# knotspan side file for panda.urdf: what URDF cannot hold. Written for knotspan (no third-party file copied).
# Acceleration limits: Franka's published joint-space limits ("Robot and interface specifications" of the Franka
# Control Interface documentation): 15, 7.5, 10, 12.5, 15, 20, 20 rad/s^2.
# Jerk limits: the Panda's joint jerk limits of libfranka's rate limiting (include/franka/rate_limiting.h,
# kMaxJointJerk, before the FR3 values replaced them): 7500, 3750, 5000, 6250, 7500, 10000, 10000 rad/s^3. The
# robot aborts a motion whose 1 kHz command stream breaks them (or the acceleration or velocity limits).
# Torque-rate limits: libfranka's kMaxTorqueRate, 1000 N m/s on every joint.
# TCP: the flange (panda_link8 origin, like the UR's tool0). Franka publishes a Cartesian translational limit of
# 1.7 m/s; we use 1.0 m/s like the UR arms (the paper's value), which is conservative and keeps a 6-joint and a
# 7-joint plan in the same scene comparable.
# Collision model: our own capsules around the kinematic skeleton, sized from the Panda's published outline
# (link housings about 0.11-0.13 m across): numbers below are in each URDF link's frame (DH frame i, see
# panda.urdf), metres. With all joints at 0, the frames are: link1 at (0, 0, 0.333) (identity), link2 there with
# y = -Z, z = Y; link3 at (0, 0, 0.649) (identity); link4 at (0.0825, 0, 0.649) with y = Z, z = -Y; link5 at
# (0, 0, 1.033) (identity); link6 there with y = Z, z = -Y; link7 at (0.088, 0, 1.033) with y = -Y, z = -Z.
# The hand is modelled closed (fingers together); fingers are not joints. Conservative rather than tight: at
# q6 near 0 (hand folded against the forearm, at the joint's lower limit) the wrist and forearm capsules touch.
srdf: panda.srdf
base_link: panda_link0
tip_link: panda_hand_tcp
tcp:
  link: panda_link8
  point: [0, 0, 0]
  speed_limit: 1.0            # m/s
acceleration_limits:          # rad/s^2, Franka's published joint limits
  panda_joint1: 15.0
  panda_joint2: 7.5
  panda_joint3: 10.0
  panda_joint4: 12.5
  panda_joint5: 15.0
  panda_joint6: 20.0
  panda_joint7: 20.0
jerk_limits:                  # rad/s^3, libfranka's rate limiting for the Panda
  panda_joint1: 7500.0
  panda_joint2: 3750.0
  panda_joint3: 5000.0
  panda_joint4: 6250.0
  panda_joint5: 7500.0
  panda_joint6: 10000.0
  panda_joint7: 10000.0
torque_rate_limits:           # N m/s, libfranka's rate limiting
  default: 1000.0
capsules:
  # column above the base up to the joint-2 housing (world z 0.143 .. 0.313 at q = 0)
  - {name: link1,    link: panda_link1, p1: [0, 0, -0.19],  p2: [0, 0, -0.02],     radius: 0.07}
  # upper arm, lower half: from joint 2 up the arm (link2 -y is the arm direction)
  - {name: link2,    link: panda_link2, p1: [0, 0, 0],      p2: [0, -0.2, 0],      radius: 0.065}
  # upper arm, upper half, up to joint 3 / the elbow
  - {name: link3,    link: panda_link3, p1: [0, 0, -0.12],  p2: [0, 0, 0],         radius: 0.065}
  # elbow housing: along the joint-4 axis
  - {name: elbow,    link: panda_link4, p1: [0, 0, -0.055], p2: [0, 0, 0.055],     radius: 0.065}
  # from the elbow to the forearm tube (joint 5 lies at (-0.0825, 0.384, 0) in link4)
  - {name: link4,    link: panda_link4, p1: [0, 0, 0],      p2: [-0.0825, 0.114, 0], radius: 0.06}
  # forearm tube along the joint-5 axis, ending below the wrist
  - {name: forearm,  link: panda_link5, p1: [0, 0, -0.27],  p2: [0, 0, -0.07],     radius: 0.055}
  # wrist block from joint 6 to joint 7
  - {name: wrist,    link: panda_link6, p1: [0, 0, 0],      p2: [0.088, 0, 0],     radius: 0.06}
  # joint-7 housing down to the flange
  - {name: link7,    link: panda_link7, p1: [0, 0, 0],      p2: [0, 0, 0.075],     radius: 0.05}
  # Franka Hand body: about 0.2 m wide along the hand's y, 0.07 deep
  - {name: hand,     link: panda_hand,  p1: [0, -0.07, 0.035], p2: [0, 0.07, 0.035], radius: 0.035}
  # closed fingers, tips near the nominal hand TCP (0.1034 along the hand z)
  - {name: fingers,  link: panda_hand,  p1: [0, 0, 0.07],   p2: [0, 0, 0.09],      radius: 0.025}
spheres:
  # self_only: checked against the robot's own capsules, never against the scene (it sits on the mount).
  - {name: base, link: panda_link0, center: [0, 0, 0.06], radius: 0.1, self_only: true}
