# A cage of knotspan's own design for a small arm: the robot stands on the floor of a 0.84 m x 0.84 m enclosure
# with three walls, an open front with two posts and a crossbar, two roof bars and a box on the floor, for goals
# a few millimetres from walls, posts and bars. World frame: floor at z = 0, x towards the open front.
# Units: metres. Used by ur3e (cage_tasks_ur3e.yaml). Format: see scenes/README.md.
name: cage
robot:
  base:
    position: [0, 0, 0]
    rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
obstacles:
  - {name: floor,      type: box,     center: [0, 0, -0.02],     half_extents: [0.6, 0.6, 0.02]}
  - {name: wall_back,  type: box,     center: [-0.43, 0, 0.35],  half_extents: [0.01, 0.44, 0.35]}
  - {name: wall_left,  type: box,     center: [0, 0.43, 0.35],   half_extents: [0.44, 0.01, 0.35]}
  - {name: wall_right, type: box,     center: [0, -0.43, 0.35],  half_extents: [0.44, 0.01, 0.35]}
  - {name: post_left,  type: capsule, p1: [0.42, 0.22, 0],   p2: [0.42, 0.22, 0.7],   radius: 0.02}
  - {name: post_right, type: capsule, p1: [0.42, -0.22, 0],  p2: [0.42, -0.22, 0.7],  radius: 0.02}
  - {name: crossbar,   type: capsule, p1: [0.42, -0.42, 0.35], p2: [0.42, 0.42, 0.35], radius: 0.02}
  - {name: roof_bar_1, type: capsule, p1: [-0.42, 0.2, 0.7],  p2: [0.42, 0.2, 0.7],    radius: 0.015}
  - {name: roof_bar_2, type: capsule, p1: [-0.42, -0.2, 0.7], p2: [0.42, -0.2, 0.7],   radius: 0.015}
  - {name: floor_box,  type: box,     center: [0.25, 0.22, 0.06], half_extents: [0.06, 0.06, 0.06]}
