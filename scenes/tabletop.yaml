# A table-top scene of knotspan's own design: the robot stands on a table with a crate, a bottle, a ball, a small
# block and a back panel, for pick-and-place style goals a few millimetres above the table and beside the objects.
# World frame: table top at z = 0, x away from the robot. Units: metres. Format: see scenes/README.md.
# Used by panda (tabletop_tasks_panda.yaml) and ur5e (tabletop_tasks_ur5e.yaml).
name: tabletop
robot:
  base:
    position: [0, 0, 0]
    rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
obstacles:
  - {name: table,      type: box,     center: [0.35, 0, -0.025], half_extents: [0.65, 0.7, 0.025]}
  - {name: back_panel, type: box,     center: [0.95, 0, 0.3],    half_extents: [0.02, 0.7, 0.3]}
  - {name: crate,      type: box,     center: [0.45, 0.32, 0.1], half_extents: [0.1, 0.1, 0.1]}
  - {name: block,      type: box,     center: [0.3, -0.45, 0.05], half_extents: [0.05, 0.05, 0.05],
     rotation: {quaternion: [0.9238795, 0, 0, 0.3826834]}}
  - {name: bottle,     type: capsule, p1: [0.45, -0.3, 0.04], p2: [0.45, -0.3, 0.22], radius: 0.04}
  - {name: ball,       type: sphere,  center: [0.62, 0.0, 0.07], radius: 0.07}
