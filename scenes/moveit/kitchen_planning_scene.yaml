# kitchen as a moveit_msgs/PlanningScene, written by scripts/scene-to-moveit.py from scenes/kitchen.yaml
name: kitchen
robot_state:
  multi_dof_joint_state:
    header: {frame_id: world}
    joint_names: [virtual_joint]
    transforms:
    - translation: {x: -0.5, y: -0.3, z: 0.35}
      rotation: {x: 0.0, y: 0.0, z: 1.0, w: 0.0}
  attached_collision_objects: []
  is_diff: false
world:
  collision_objects:
  - header: {frame_id: world}
    pose:
      position: {x: 0.427, y: -1.0847, z: 1.1974}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
    id: cupboard_side_neg_y
    primitives:
    - type: 1
      dimensions: [0.72058, 0.12, 0.72484]
    primitive_poses:
    - position: {x: 0.0, y: 0.0, z: 0.0}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
    operation: 0
  - header: {frame_id: world}
    pose:
      position: {x: 0.427, y: 0.48791, z: 1.1974}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
    id: cupboard_side_pos_y
    primitives:
    - type: 1
      dimensions: [0.72058, 0.12, 0.72484]
    primitive_poses:
    - position: {x: 0.0, y: 0.0, z: 0.0}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
    operation: 0
  - header: {frame_id: world}
    pose:
      position: {x: 0.427, y: -0.29838, z: 1.5298}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
    id: cupboard_top
    primitives:
    - type: 1
      dimensions: [0.72058, 1.69258, 0.06]
    primitive_poses:
    - position: {x: 0.0, y: 0.0, z: 0.0}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
    operation: 0
  - header: {frame_id: world}
    pose:
      position: {x: 0.427, y: -0.29838, z: 1.2074}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
    id: cupboard_shelf
    primitives:
    - type: 1
      dimensions: [0.72058, 1.69258, 0.06]
    primitive_poses:
    - position: {x: 0.0, y: 0.0, z: 0.0}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
    operation: 0
  - header: {frame_id: world}
    pose:
      position: {x: 0.427, y: -0.29838, z: 0.86498}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
    id: cupboard_bottom
    primitives:
    - type: 1
      dimensions: [0.72058, 1.69258, 0.06]
    primitive_poses:
    - position: {x: 0.0, y: 0.0, z: 0.0}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
    operation: 0
  - header: {frame_id: world}
    pose:
      position: {x: 0.72729, y: -0.29838, z: 1.2074}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
    id: cupboard_back
    primitives:
    - type: 1
      dimensions: [0.12, 1.69258, 0.72484]
    primitive_poses:
    - position: {x: 0.0, y: 0.0, z: 0.0}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
    operation: 0
  - header: {frame_id: world}
    pose:
      position: {x: -0.20911, y: 0.86968, z: 1.2009}
      orientation: {x: -0.0, y: -0.0, z: -0.9238660020929781, w: 0.38271609605128626}
    id: cupboard_door_l
    primitives:
    - type: 1
      dimensions: [0.065046, 0.84512, 0.72484]
    primitive_poses:
    - position: {x: 0.0, y: 0.0, z: 0.0}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
    operation: 0
  - header: {frame_id: world}
    pose:
      position: {x: -0.20549, y: -1.4701, z: 1.2009}
      orientation: {x: 0.0, y: 0.0, z: 0.9238660020929781, w: 0.38271609605128626}
    id: cupboard_door_r
    primitives:
    - type: 1
      dimensions: [0.075296, 0.84514, 0.72488]
    primitive_poses:
    - position: {x: 0.0, y: 0.0, z: 0.0}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
    operation: 0
  - header: {frame_id: world}
    pose:
      position: {x: -0.47232, y: -0.77127, z: -0.48346}
      orientation: {x: 0.0, y: -0.7071067811865475, z: 0.0, w: 0.7071067811865476}
    id: dishwasher_door
    primitives:
    - type: 1
      dimensions: [0.04747, 0.82756, 0.83104]
    primitive_poses:
    - position: {x: 0.0, y: 0.0, z: 0.0}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
    operation: 0
  - header: {frame_id: world}
    pose:
      position: {x: 0.35698, y: 0.425, z: -0.066059}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
    id: counter_body
    primitives:
    - type: 1
      dimensions: [0.82756, 1.685, 0.87472]
    primitive_poses:
    - position: {x: 0.0, y: 0.0, z: 0.0}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
    operation: 0
  - header: {frame_id: world}
    pose:
      position: {x: 0.35698, y: -1.1546, z: -0.066059}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
    id: dishwasher_side_neg_y
    primitives:
    - type: 1
      dimensions: [0.82756, 0.06, 0.87472]
    primitive_poses:
    - position: {x: 0.0, y: 0.0, z: 0.0}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
    operation: 0
  - header: {frame_id: world}
    pose:
      position: {x: 0.35698, y: -0.80106, z: 0.31136}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
    id: dishwasher_top
    primitives:
    - type: 1
      dimensions: [0.82756, 0.76712, 0.12]
    primitive_poses:
    - position: {x: 0.0, y: 0.0, z: 0.0}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
    operation: 0
  - header: {frame_id: world}
    pose:
      position: {x: 0.35698, y: -0.80106, z: -0.055}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
    id: dishwasher_rack
    primitives:
    - type: 1
      dimensions: [0.82756, 0.76712, 0.05]
    primitive_poses:
    - position: {x: 0.0, y: 0.0, z: 0.0}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
    operation: 0
  - header: {frame_id: world}
    pose:
      position: {x: 0.35698, y: -0.80106, z: -0.47336}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
    id: dishwasher_bottom
    primitives:
    - type: 1
      dimensions: [0.82756, 0.76712, 0.06]
    primitive_poses:
    - position: {x: 0.0, y: 0.0, z: 0.0}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
    operation: 0
is_diff: false
