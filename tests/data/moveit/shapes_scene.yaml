# A planning scene written to the moveit_msgs/PlanningScene definition (ROS 2 Humble): every shape kind, object
# and shape poses, an unnormalised quaternion, a fixed frame and a virtual joint. Expected values are in
# tests/scene/test_moveit_scene.cpp.
name: shapes
robot_model_name: ur5e
robot_state:
  joint_state:
    header: {stamp: {sec: 0, nanosec: 0}, frame_id: world}
    name: [shoulder_pan_joint]
    position: [0.0]
  multi_dof_joint_state:
    header: {frame_id: world}
    joint_names: [virtual_joint]
    transforms:
    - translation: {x: 0.1, y: 0.2, z: 0.3}
      rotation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  attached_collision_objects: []
  is_diff: false
fixed_frame_transforms:
- header: {frame_id: world}
  child_frame_id: shelf
  transform:
    translation: {x: 0.0, y: 0.0, z: 1.0}
    rotation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
allowed_collision_matrix:
  entry_names: [a, b]
  entry_values:
  - enabled: [false, true]
  - enabled: [true, false]
link_padding: [{link_name: wrist_3_link, padding: 0.0}]
world:
  collision_objects:
  - header: {frame_id: world}
    # a quarter turn about z, written unnormalised: x, y, z, w = 0, 0, 2, 2
    pose:
      position: {x: 1.0, y: 0.0, z: 0.0}
      orientation: {x: 0.0, y: 0.0, z: 2.0, w: 2.0}
    id: table
    primitives:
    - type: 1
      dimensions: [2.0, 1.0, 0.1]
    - type: 3
      dimensions: [0.4, 0.1]
    - type: 2
      dimensions: [0.2]
    primitive_poses:
    - position: {x: 0.5, y: 0.0, z: 0.0}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
    # a quarter turn about x: the cylinder's axis (its z) along the object's -y
    - position: {x: 0.0, y: 0.0, z: 0.5}
      orientation: {x: 0.7071067811865476, y: 0.0, z: 0.0, w: 0.7071067811865476}
    - position: {x: 0.0, y: 1.0, z: 0.0}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
    operation: b'\x00'
  - header: {frame_id: shelf}
    id: tetra
    meshes:
    - vertices:
      - {x: 0.0, y: 0.0, z: 0.0}
      - {x: 0.1, y: 0.0, z: 0.0}
      - {x: 0.0, y: 0.1, z: 0.0}
      - {x: 0.0, y: 0.0, z: 0.1}
      triangles:
      - vertex_indices: [0, 2, 1]
      - vertex_indices: [0, 1, 3]
      - vertex_indices: [0, 3, 2]
      - vertex_indices: [1, 2, 3]
    mesh_poses:
    - position: {x: 0.0, y: 0.0, z: 0.0}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
    operation: 0
  octomap:
    header: {frame_id: world}
    octomap: {binary: true, id: OcTree, resolution: 0.05, data: []}
is_diff: false
