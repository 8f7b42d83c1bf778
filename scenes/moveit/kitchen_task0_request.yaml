# Kitchen task 0 (start0 to goal0 of scenes/kitchen_tasks.yaml) as a moveit_msgs/MotionPlanRequest, as
# `ros2 topic echo` prints one (fields knotspan does not read left at MoveIt's defaults). Plan it with
#   knotspan plan --scene scenes/moveit/kitchen_planning_scene.yaml --tasks scenes/moveit/kitchen_task0_request.yaml
workspace_parameters:
  header: {stamp: {sec: 0, nanosec: 0}, frame_id: world}
  min_corner: {x: -1.0, y: -1.0, z: -1.0}
  max_corner: {x: 1.0, y: 1.0, z: 1.0}
start_state:
  joint_state:
    header: {stamp: {sec: 0, nanosec: 0}, frame_id: world}
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [1.94822, 0.473555, -0.0255247, -0.448375, 0.370356, -3.12883]
    velocity: []
    effort: []
  multi_dof_joint_state: {header: {frame_id: ''}, joint_names: [], transforms: [], twist: [], wrench: []}
  attached_collision_objects: []
  is_diff: false
goal_constraints:
- name: ''
  joint_constraints:
  - {joint_name: shoulder_pan_joint, position: 2.5825, tolerance_above: 0.0001, tolerance_below: 0.0001, weight: 1.0}
  - {joint_name: shoulder_lift_joint, position: 0.07, tolerance_above: 0.0001, tolerance_below: 0.0001, weight: 1.0}
  - {joint_name: elbow_joint, position: -0.3892, tolerance_above: 0.0001, tolerance_below: 0.0001, weight: 1.0}
  - {joint_name: wrist_1_joint, position: 0.3196, tolerance_above: 0.0001, tolerance_below: 0.0001, weight: 1.0}
  - {joint_name: wrist_2_joint, position: 0.9927, tolerance_above: 0.0001, tolerance_below: 0.0001, weight: 1.0}
  - {joint_name: wrist_3_joint, position: -3.17328, tolerance_above: 0.0001, tolerance_below: 0.0001, weight: 1.0}
  position_constraints: []
  orientation_constraints: []
  visibility_constraints: []
path_constraints: {name: '', joint_constraints: [], position_constraints: [], orientation_constraints: [], visibility_constraints: []}
trajectory_constraints: {constraints: []}
reference_trajectories: []
pipeline_id: ompl
planner_id: RRTConnectkConfigDefault
group_name: ur_manipulator
num_planning_attempts: 1
allowed_planning_time: 5.0
max_velocity_scaling_factor: 1.0
max_acceleration_scaling_factor: 1.0
cartesian_speed_end_effector_link: ''
max_cartesian_speed: 0.0
