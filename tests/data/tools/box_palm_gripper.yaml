# TEST DATA (not a model of a real product): a parallel gripper whose palm is a box, for the tests of box
# collision shapes (tests/robot/test_tool.cpp, tests/sim/test_box_tool_sim.cpp, tests/gradients). The outline
# is made up: a 90 x 70 x 50 mm palm turned 0.3 rad about the flange axis, two capsule fingers and a small
# box pad on the left finger (rolled, so the box axes are not the tool frame's).
name: box_palm_gripper
pose: {xyz: [0, 0, 0], rpy: [0, 0, 0]}     # tool frame = flange frame
tcp: [0, 0, 0.150]                         # m, in the tool frame
mass: 0.8                                  # kg
center_of_mass: [0, 0, 0.050]              # m, in the tool frame
inertia: {ixx: 0.0012, iyy: 0.0012, izz: 0.0006}   # kg m^2, about the centre of mass
boxes:                                     # centre and rpy (URDF's convention) in the tool frame, half extents (m)
  - {name: palm, center: [0, 0, 0.050], rpy: [0, 0, 0.3], half_extents: [0.045, 0.035, 0.025]}
  - {name: pad_left, center: [0, 0.030, 0.140], rpy: [0.4, 0, 0], half_extents: [0.010, 0.004, 0.012]}
capsules:                                  # segment p1-p2 in the tool frame (m) swept by a radius
  - {name: finger_left,  p1: [0, 0.0425, 0.085],  p2: [0, 0.0425, 0.140],  radius: 0.010}
  - {name: finger_right, p1: [0, -0.0425, 0.085], p2: [0, -0.0425, 0.140], radius: 0.010}
