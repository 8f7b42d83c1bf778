# The MotionBenchMaker kitchen with all doors open, as the 14 oriented boxes used by the paper (world frame, metres).
# Format: see scenes/README.md. Door rotations are proper rotations (the published ones were not).
name: kitchen
robot:
  # Pose of the URDF root (base_link) in the world: the arm faces the cupboard and counter (paper Fig. 2).
  base:
    position: [-0.5, -0.3, 0.35]
    rotation: [[-1, 0, 0], [0, -1, 0], [0, 0, 1]]
obstacles:
  - name: cupboard_side_neg_y
    # cupboard side -y
    type: box
    center: [0.427, -1.0847, 1.1974]
    half_extents: [0.36029, 0.06, 0.36242]
    rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
  - name: cupboard_side_pos_y
    # cupboard side +y
    type: box
    center: [0.427, 0.48791, 1.1974]
    half_extents: [0.36029, 0.06, 0.36242]
    rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
  - name: cupboard_top
    # cupboard top
    type: box
    center: [0.427, -0.29838, 1.5298]
    half_extents: [0.36029, 0.84629, 0.03]
    rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
  - name: cupboard_shelf
    # cupboard shelf
    type: box
    center: [0.427, -0.29838, 1.2074]
    half_extents: [0.36029, 0.84629, 0.03]
    rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
  - name: cupboard_bottom
    # cupboard bottom
    type: box
    center: [0.427, -0.29838, 0.86498]
    half_extents: [0.36029, 0.84629, 0.03]
    rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
  - name: cupboard_back
    # cupboard back
    type: box
    center: [0.72729, -0.29838, 1.2074]
    half_extents: [0.06, 0.84629, 0.36242]
    rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
  - name: cupboard_door_l
    # cupboard door l (open ~-135 deg)
    type: box
    center: [-0.20911, 0.86968, 1.2009]
    half_extents: [0.032523, 0.42256, 0.36242]
    rotation: [[-0.70706, 0.70716, 0], [-0.70716, -0.70706, 0], [0, 0, 1]]
  - name: cupboard_door_r
    # cupboard door r (open ~+135 deg)
    type: box
    center: [-0.20549, -1.4701, 1.2009]
    half_extents: [0.037648, 0.42257, 0.36244]
    rotation: [[-0.70706, -0.70716, 0], [0.70716, -0.70706, 0], [0, 0, 1]]
  - name: dishwasher_door
    # dishwasher door (open -90 deg, horizontal)
    type: box
    center: [-0.47232, -0.77127, -0.48346]
    half_extents: [0.023735, 0.41378, 0.41552]
    rotation: [[0, 0, -1], [0, 1, 0], [1, 0, 0]]
  - name: counter_body
    # counter body (solid, sink ignored)
    type: box
    center: [0.35698, 0.425, -0.066059]
    half_extents: [0.41378, 0.8425, 0.43736]
    rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
  - name: dishwasher_side_neg_y
    # dishwasher side -y
    type: box
    center: [0.35698, -1.1546, -0.066059]
    half_extents: [0.41378, 0.03, 0.43736]
    rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
  - name: dishwasher_top
    # dishwasher top
    type: box
    center: [0.35698, -0.80106, 0.31136]
    half_extents: [0.41378, 0.38356, 0.06]
    rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
  - name: dishwasher_rack
    # dishwasher rack
    type: box
    center: [0.35698, -0.80106, -0.055]
    half_extents: [0.41378, 0.38356, 0.025]
    rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
  - name: dishwasher_bottom
    # dishwasher bottom
    type: box
    center: [0.35698, -0.80106, -0.47336]
    half_extents: [0.41378, 0.38356, 0.03]
    rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
