#include "planner/formats/file_formats.hpp"

namespace knotspan::formats {

using namespace schema;

namespace {
// A rigid part's inertia about its centre of mass, as tool files and scenes write it.
NodePtr inertia() {
  static const NodePtr n =
      map({required("ixx", number()), required("iyy", number()), required("izz", number()),
           optional("ixy", number()), optional("ixz", number()), optional("iyz", number())});
  return n;
}
// A payload at the TCP (planner/robot/payload.hpp).
NodePtr payload() {
  static const NodePtr n =
      map({required("mass", number(), "kg"),
           optional("center_of_mass", vec3("[x, y, z] (m, TCP frame)"), "default: the TCP"),
           optional("inertia", inertia(), "kg m^2 about the centre of mass, TCP axes; default 0")});
  return n;
}
}  // namespace

const NodePtr& scene() {
  static const NodePtr path = scalar("path (relative to the scene file)");
  static const NodePtr robot = map({
      optional("urdf", path, "the robot this scene is for"),
      optional("side", path, "its side file (default <urdf stem>.collision.yaml); needs urdf"),
      optional("srdf", path, "its SRDF (default: named by the side file); needs urdf"),
      optional("tool", path, "the tool the robot carries here (fits any arm)"),
      optional("payload", payload(), "what the robot carries at its TCP here (after the tool)"),
      optional("base",
               map({required("position", vec3("[x, y, z] (m)")),
                    optional("rotation", rotation(), "maps base vectors to the world; default identity")}),
               "pose of the URDF root link in the world"),
  });
  static const NodePtr obstacle = tagged(
      "type", {required("name", text(), "unique in the scene"), required("type", text())},
      {{"box",
        map({required("center", vec3("[x, y, z] (m)")), required("half_extents", vec3("[hx, hy, hz] (m)")),
             optional("rotation", rotation(), "default identity")})},
       {"sphere", map({required("center", vec3("[x, y, z] (m)")), required("radius", number(), "m")})},
       {"capsule", map({required("p1", vec3("[x, y, z] (m)")), required("p2", vec3("[x, y, z] (m)")),
                        required("radius", number(), "m")})},
       {"cylinder",
        map({required("center", vec3("[x, y, z] (m)")), required("radius", number(), "m"),
             required("length", number(), "m"), optional("axis", vec3(), "exactly one of axis, rotation"),
             optional("rotation", rotation(), "its third column is the axis")})},
       {"mesh", map({required("file", path, ".stl, .obj or .dae"),
                     optional("scale", one_of({number(), vec3("[sx, sy, sz]")}), "default 1"),
                     optional("center", vec3("[x, y, z] (m)"), "default 0"),
                     optional("rotation", rotation(), "world = rotation * (scale * v) + center")})},
       {"occupancy", map({required("file", path, "OctoMap .bt, or a point cloud .ply / .pcd"),
                          optional("voxel_size", number(), "m; point clouds only"),
                          optional("position", vec3("[x, y, z] (m)"), "the map frame's pose, default 0"),
                          optional("rotation", rotation(), "default identity")})}},
      "obstacle");
  static const NodePtr root = map({
      optional("name", text(), "default: the file's stem"),
      optional("robot", robot),
      required("obstacles", list(obstacle), "every obstacle has a unique name"),
  });
  return root;
}

const NodePtr& side_file() {
  static const NodePtr self_only = boolean();
  static const NodePtr capsule = map(
      {required("name", text(), "unique among the robot's shapes"), required("link", text(), "a URDF link"),
       required("p1", vec3("[x, y, z] (m, link frame)")), required("p2", vec3("[x, y, z] (m, link frame)")),
       required("radius", number(), "m"),
       optional("self_only", self_only, "checked against the robot only, never the scene (default false)")});
  static const NodePtr sphere = map({required("name", text()), required("link", text()),
                                     required("center", vec3("[x, y, z] (m, link frame)")),
                                     required("radius", number(), "m"), optional("self_only", self_only)});
  static const NodePtr box =
      map({required("name", text()), required("link", text()),
           required("center", vec3("[x, y, z] (m, link frame)")),
           optional("rpy", vec3("[roll, pitch, yaw] (rad)"), "URDF's convention; default 0"),
           required("half_extents", vec3("[hx, hy, hz] (m)")), optional("self_only", self_only)});
  static const NodePtr root = map({
      optional("srdf", scalar("path (relative to the side file)"), "self-collision pairs to skip"),
      optional("base_link", text(), "default: the URDF's root link"),
      required("tip_link", text(), "the end of the serial chain"),
      required("tcp", map({required("link", text()),
                           optional("point", vec3("[x, y, z] (m, link frame)"), "default 0"),
                           required("speed_limit", number(), "m/s")})),
      required("acceleration_limits", dict(number(), "joint name or 'default'"), "rad/s^2"),
      optional("jerk_limits", dict(number(), "joint name or 'default'"),
               "rad/s^3; absent: no jerk limit (none planned)"),
      optional("torque_rate_limits", dict(number(), "joint name or 'default'"),
               "N m/s; absent: no torque-rate limit (none planned)"),
      optional("joint_dynamics",
               map({required("source", text(), "where the numbers come from, or that they are estimates"),
                    optional("armature", dict(number(), "joint name or 'default'"), "kg m^2, reflected rotor inertia"),
                    optional("viscous_friction", dict(number(), "joint name or 'default'"), "N m s/rad"),
                    optional("coulomb_friction", dict(number(), "joint name or 'default'"),
                             "N m; planned as headroom below the effort limit")}),
               "what the joints add to the links' torque, in planning and in MuJoCo; absent: the URDF's "
               "<dynamics>, else none"),
      optional("capsules", list(capsule)),
      optional("spheres", list(sphere)),
      optional("boxes", list(box)),
      optional("tool", scalar("path (relative to the side file)"), "a tool file the robot carries"),
  });
  return root;
}

const NodePtr& tool() {
  static const NodePtr capsule =
      map({required("name", text(), "unique in the tool"), required("p1", vec3("[x, y, z] (m, tool frame)")),
           required("p2", vec3("[x, y, z] (m, tool frame)")), required("radius", number(), "m")});
  static const NodePtr sphere =
      map({required("name", text()), required("center", vec3("[x, y, z] (m, tool frame)")),
           required("radius", number(), "m")});
  static const NodePtr box =
      map({required("name", text()), required("center", vec3("[x, y, z] (m, tool frame)")),
           optional("rpy", vec3("[roll, pitch, yaw] (rad)")),
           required("half_extents", vec3("[hx, hy, hz] (m)"))});
  static const NodePtr root = map({
      required("name", text(), "the tool's link name"),
      optional("link", text(), "the link it is mounted on (default: the robot's TCP link)"),
      optional(
          "pose",
          map({optional("xyz", vec3("[x, y, z] (m)")), optional("rpy", vec3("[roll, pitch, yaw] (rad)"))}),
          "the tool frame in the mount link's frame"),
      required("tcp", vec3("[x, y, z] (m, tool frame)"), "the new TCP"),
      optional("mass", number(), "kg"),
      optional("center_of_mass", vec3("[x, y, z] (m, tool frame)"), "required with a mass"),
      optional("inertia", inertia(), "kg m^2 about the centre of mass"),
      optional("capsules", list(capsule)),
      optional("spheres", list(sphere)),
      optional("boxes", list(box)),
  });
  return root;
}

namespace {
// A boundary state in a task file: a bare list (q at rest) or {q, qd, qdd}.
NodePtr task_state() {
  static const NodePtr n =
      one_of({list(number(), "[q1, q2, ...] (rad, at rest)"),
              map({required("q", list(number()), "rad"), optional("qd", list(number()), "rad/s, default 0"),
                   optional("qdd", list(number()), "rad/s^2, default 0")})});
  return n;
}
}  // namespace

const NodePtr& task_file() {
  static const NodePtr endpoint =
      one_of({scalar("name of a state"), task_state()->alternatives[0], task_state()->alternatives[1]});
  static const NodePtr task = map({optional("name", text(), "default task<index>; unique"),
                                   required("start", endpoint), required("goal", endpoint)});
  static const NodePtr root = map({
      optional("robot", text(), "the URDF <robot name> the tasks are for"),
      required("joints", list(text()), "the order of every value below: each of the robot's joints once"),
      optional("states", dict(task_state(), "state name"), "named states"),
      required("tasks", list(task)),
  });
  return root;
}

const NodePtr& trajectory() {
  static const NodePtr state =
      map({required("q", list(number()), "rad"), required("qd", list(number()), "rad/s"),
           required("qdd", list(number()), "rad/s^2")});
  static const NodePtr file =
      map({required("path", text()), required("hash", text(), "FNV-1a 64 of the file")});
  static const NodePtr file_or_none = one_of({file, null_value()});
  static const NodePtr number_or_null = one_of({number(), null_value()});
  static const NodePtr kkt = map({required("holds", boolean()), required("stationarity", number_or_null),
                                  required("stationarity_tol", number()), required("complementarity", number_or_null),
                                  required("complementarity_tol", number()), required("primal", number_or_null),
                                  required("primal_tol", number()), required("active_rows", number()),
                                  required("bound_active", list(text()))});
  static const NodePtr root = map({
      optional("format", text(), kTrajectoryFormat),
      optional("knotspan_version", text(), "x.y.z of the knotspan that wrote the file; older files lack it"),
      required("degree", number(), "p"),
      required("num_control_points", number(), "K"),
      required("knots", list(number()), "clamped uniform"),
      required("duration_s", number(), "T"),
      required("joint_names", list(text())),
      required("control_points", dict(list(number()), "joint name"), "K values per joint"),
      optional("boundary", map({required("start", state), required("goal", state)}),
               "the boundary states planned for; must agree with the spline's ends"),
      optional("method", text()),
      optional("robot",
               one_of({scalar("URDF path (older files)"),
                       map({required("urdf", file), required("side", file), optional("srdf", file_or_none),
                            optional("tool", file_or_none)})}),
               "the robot files planned with"),
      optional("scene", one_of({scalar("scene path (older files)"), file})),
      optional("payload",
               one_of({map({required("mass_kg", number()), required("center_of_mass_m", list(number()), "TCP frame"),
                            required("inertia_kgm2", list(number()), "ixx, iyy, izz, ixy, ixz, iyz")}),
                       null_value()}),
               "the payload planned for; null or absent (older files): none"),
      optional("robust", one_of({text(), null_value()}),
               "the --robust spec the torque rows held for (docs/method.md); null or absent: the nominal plant"),
      optional("task", text()),
      optional("solver", map({optional("name", text()), optional("status", text()),
                              optional("n_eval", number()), optional("attempts", number()),
                              optional("compute_s", number()), optional("constraint_s", number()),
                              optional("gradient_s", number()), optional("solver_s", number())})),
      optional("worst_margins", dict(number(), "constraint family")),
      optional("success", boolean()),
      optional("success_loose", boolean()),
      optional("success_paper", boolean(), "success_loose's name in older files; not read"),
      optional("notes", list(text())),
      optional("status", text(), "OPTIMAL, FEASIBLE, LIMIT_VIOLATED, TIME_LIMIT, CANCELLED or NON_FINITE (docs/status.md)"),
      optional("kkt", one_of({kkt, null_value()}), "the KKT certificate of a successful plan; null: not checked"),
      optional("duration_lower_bound",
               map({required("lower_s", number(), "T_lb"), required("binding", text()),
                    required("joint_s", list(number())), required("tcp_s", number())})),
      optional("duration_ratio", number_or_null, "T / T_lb; null without a bound"),
      optional("restoration_used", boolean(), "the IPOPT restoration ran"),
  });
  return root;
}

const NodePtr& ros_joint_trajectory() {
  static const NodePtr seconds = map({required("sec", number(), "s, an integer"),
                                      required("nanosec", number(), "ns, an integer in [0, 1e9)")});
  static const NodePtr values = list(number());
  static const NodePtr point = map({
      required("positions", values, "rad, in joint_names' order"),
      optional("velocities", values, "rad/s: [] or one per joint, in every point or in none"),
      optional("accelerations", values, "rad/s^2: [] or one per joint, in every point or in none"),
      optional("effort", values, "not read"),
      required("time_from_start", seconds, "strictly increasing"),
  });
  static const NodePtr root = map({
      optional("header", map({optional("stamp", seconds, "not read"), optional("frame_id", text(), "not read")})),
      required("joint_names", list(text()), "each of the robot's joints once, in any order"),
      required("points", list(point), "at least 2"),
  });
  return root;
}

namespace {
// geometry_msgs as ros2 topic echo prints them.
NodePtr xyz() {
  static const NodePtr n = map({required("x", number()), required("y", number()), required("z", number())});
  return n;
}
NodePtr quaternion() {
  static const NodePtr n = map({required("x", number()), required("y", number()), required("z", number()),
                                required("w", number(), "MoveIt's order: x, y, z, w; normalised on reading")});
  return n;
}
NodePtr pose() {
  static const NodePtr n = map({required("position", xyz(), "m"), required("orientation", quaternion())});
  return n;
}
NodePtr header() {
  static const NodePtr n =
      map({optional("stamp", map({required("sec", number()), required("nanosec", number())}), "not read"),
           optional("seq", number(), "ROS 1; not read"), optional("frame_id", text(), "the frame of the poses")});
  return n;
}
NodePtr collision_object() {
  static const NodePtr primitive =
      map({required("type", number(), "1 box, 2 sphere, 3 cylinder (4 cone and 5 prism are refused)"),
           required("dimensions", list(number()), "box [x, y, z] full sizes; sphere [radius]; cylinder [height, radius] (m)"),
           optional("polygon", map({optional("points", list(xyz()))}), "prisms only; not read")});
  static const NodePtr mesh =
      map({required("triangles", list(map({required("vertex_indices", list(number()), "3 indices")}))),
           required("vertices", list(xyz()), "m, in the mesh pose's frame")});
  static const NodePtr plane = map({required("coef", list(number()), "[a, b, c, d]")});
  static const NodePtr n = map({
      optional("header", header(), "frame_id: the planning frame, or a child of it in fixed_frame_transforms"),
      optional("pose", pose(), "the object's pose in its frame (absent in ROS 1: identity)"),
      required("id", text(), "unique in the scene; names the obstacles (id, or id/k for its k-th shape)"),
      optional("type", map({optional("key", text()), optional("db", text())}), "not read"),
      optional("primitives", list(primitive)),
      optional("primitive_poses", list(pose()), "one per primitive, relative to the object's pose"),
      optional("meshes", list(mesh), "closed, consistently wound"),
      optional("mesh_poses", list(pose()), "one per mesh"),
      optional("planes", list(plane), "refused: an infinite plane is not an obstacle knotspan checks"),
      optional("plane_poses", list(pose())),
      optional("subframe_names", list(text()), "not read"),
      optional("subframe_poses", list(pose()), "not read"),
      optional("operation", scalar("0 (or b'\\x00') ADD"), "only ADD: a scene, not a diff"),
  });
  return n;
}
}  // namespace

const NodePtr& moveit_planning_scene() {
  static const NodePtr transform = map({required("translation", xyz(), "m"), required("rotation", quaternion())});
  static const NodePtr joint_state =
      map({optional("header", header()), required("name", list(text())), optional("position", list(number())),
           optional("velocity", list(number())), optional("effort", list(number()))});
  static const NodePtr multi_dof =
      map({optional("header", header(), "frame_id: the planning frame"),
           required("joint_names", list(text()), "at most one: the virtual joint placing the robot's root"),
           required("transforms", list(transform), "the root link's pose in the planning frame"),
           optional("twist", list(map({required("linear", xyz()), required("angular", xyz())})), "not read"),
           optional("wrench", list(map({required("force", xyz()), required("torque", xyz())})), "not read")});
  static const NodePtr attached = map({required("link_name", text()), required("object", collision_object()),
                                       optional("touch_links", list(text())),
                                       optional("detach_posture", ros_joint_trajectory()),
                                       optional("weight", number())});
  static const NodePtr robot_state =
      map({optional("joint_state", joint_state, "not read (a task's start comes from the task)"),
           optional("multi_dof_joint_state", multi_dof, "where the robot's root stands"),
           optional("attached_collision_objects", list(attached),
                    "refused unless empty: a tool file carries what the robot holds"),
           optional("is_diff", boolean(), "must be false")});
  static const NodePtr fixed_transform =
      map({optional("header", header(), "frame_id: the planning frame"), required("child_frame_id", text()),
           required("transform", transform, "the child frame in the planning frame")});
  static const NodePtr acm = map({optional("entry_names", list(text())),
                                  optional("entry_values", list(map({required("enabled", list(boolean()))}))),
                                  optional("default_entry_names", list(text())),
                                  optional("default_entry_values", list(boolean()))});
  static const NodePtr octomap =
      map({optional("header", header()), optional("origin", pose()),
           optional("octomap", map({optional("header", header()), optional("binary", boolean()),
                                    optional("id", text()), optional("resolution", number()),
                                    optional("data", list(number()))}))});
  static const NodePtr root = map({
      optional("name", text(), "default: the file's stem"),
      optional("robot_state", robot_state),
      optional("robot_model_name", text(), "not read (the robot comes from --robot or the default)"),
      optional("fixed_frame_transforms", list(fixed_transform), "frames objects may be given in"),
      optional("allowed_collision_matrix", acm, "not read: the robot's SRDF says which pairs to skip"),
      optional("link_padding", list(map({required("link_name", text()), required("padding", number())})),
               "not read: --safety-margin pads every shape"),
      optional("link_scale", list(map({required("link_name", text()), required("scale", number())})), "not read"),
      optional("object_colors",
               list(map({required("id", text()),
                         required("color", map({required("r", number()), required("g", number()),
                                                required("b", number()), required("a", number())}))})),
               "not read"),
      required("world",
               map({optional("collision_objects", list(collision_object()), "the obstacles"),
                    optional("octomap", octomap, "refused unless its data is empty: give the map as an occupancy "
                                                 "obstacle of a knotspan scene (.bt)")})),
      optional("is_diff", boolean(), "must be false: a whole scene"),
  });
  return root;
}

const NodePtr& moveit_motion_plan_request() {
  static const NodePtr pose_stamped = map({optional("header", header()), required("pose", pose())});
  static const NodePtr joint_constraint =
      map({required("joint_name", text(), "a joint of the robot"), required("position", number(), "rad"),
           optional("tolerance_above", number(), "rad, >= 0; the plan reaches the position exactly"),
           optional("tolerance_below", number(), "rad, >= 0"), optional("weight", number(), "not read")});
  static const NodePtr bounding_volume =
      map({optional("primitives", list(map({required("type", number()), required("dimensions", list(number())),
                                            optional("polygon", map({optional("points", list(xyz()))}))}))),
           optional("primitive_poses", list(pose())),
           optional("meshes", list(map({required("triangles", list(map({required("vertex_indices", list(number()))}))),
                                        required("vertices", list(xyz()))}))),
           optional("mesh_poses", list(pose()))});
  static const NodePtr position_constraint =
      map({optional("header", header()), required("link_name", text()), optional("target_point_offset", xyz()),
           optional("constraint_region", bounding_volume), optional("weight", number())});
  static const NodePtr orientation_constraint =
      map({optional("header", header()), required("orientation", quaternion()), required("link_name", text()),
           optional("absolute_x_axis_tolerance", number()), optional("absolute_y_axis_tolerance", number()),
           optional("absolute_z_axis_tolerance", number()), optional("parameterization", number()),
           optional("weight", number())});
  static const NodePtr visibility_constraint =
      map({optional("target_radius", number()), optional("target_pose", pose_stamped),
           optional("cone_sides", number()), optional("sensor_pose", pose_stamped),
           optional("max_view_angle", number()), optional("max_range_angle", number()),
           optional("sensor_view_direction", number()), optional("weight", number())});
  static const NodePtr constraints =
      map({optional("name", text(), "not read"),
           optional("joint_constraints", list(joint_constraint), "one per joint of the robot: the goal"),
           optional("position_constraints", list(position_constraint), "refused: give the goal as joints"),
           optional("orientation_constraints", list(orientation_constraint), "refused: give the goal as joints"),
           optional("visibility_constraints", list(visibility_constraint), "refused")});
  static const NodePtr joint_state =
      map({optional("header", header()), required("name", list(text()), "every joint of the robot once"),
           required("position", list(number()), "rad, in name's order"),
           optional("velocity", list(number()), "rad/s: [] (at rest) or one per name"),
           optional("effort", list(number()), "not read")});
  static const NodePtr start_state =
      map({optional("joint_state", joint_state, "the start; the task starts at rest unless velocities are given"),
           optional("multi_dof_joint_state",
                    map({optional("header", header()), optional("joint_names", list(text())),
                         optional("transforms", list(map({required("translation", xyz()), required("rotation", quaternion())}))),
                         optional("twist", list(map({required("linear", xyz()), required("angular", xyz())}))),
                         optional("wrench", list(map({required("force", xyz()), required("torque", xyz())})))}),
                    "refused unless empty: the scene places the robot"),
           optional("attached_collision_objects", list(map({required("link_name", text()),
                                                            required("object", collision_object()),
                                                            optional("touch_links", list(text())),
                                                            optional("detach_posture", ros_joint_trajectory()),
                                                            optional("weight", number())})),
                    "refused unless empty: give a tool file"),
           optional("is_diff", boolean(), "must be false: the start is this state, not the robot's current one")});
  static const NodePtr root = map({
      optional("workspace_parameters",
               map({optional("header", header()), optional("min_corner", xyz()), optional("max_corner", xyz())}),
               "not read: the scene bounds the motion"),
      required("start_state", start_state),
      required("goal_constraints", list(constraints), "exactly one (MoveIt's list is alternatives)"),
      optional("path_constraints", constraints, "refused unless empty"),
      optional("trajectory_constraints", map({optional("constraints", list(constraints))}), "refused unless empty"),
      optional("reference_trajectories", list(map({optional("joint_trajectory", list(ros_joint_trajectory())),
                                                   optional("cartesian_trajectory", list(map({})))})),
               "refused unless empty"),
      optional("pipeline_id", text(), "not read"),
      optional("planner_id", text(), "not read"),
      optional("group_name", text(), "not read: the robot's chain is planned"),
      optional("num_planning_attempts", number(), "not read"),
      optional("allowed_planning_time", number(), "not read: --time-limit"),
      optional("max_velocity_scaling_factor", number(), "0 or 1 (0: MoveIt's default); other values refused"),
      optional("max_acceleration_scaling_factor", number(), "0 or 1; other values refused"),
      optional("cartesian_speed_end_effector_link", text(), "not read"),
      optional("max_cartesian_speed", number(), "0 (none) only: the side file's TCP speed limit applies"),
  });
  return root;
}

const NodePtr& plant_set() {
  static const NodePtr value = one_of({number(), list(number(), "[lo, hi]")}, "a number or [lo, hi]");
  static const NodePtr root = map({
      optional("payload", value, "kg actually carried at the TCP (replaces the declared payload)"),
      optional("com", number(), "m: each coordinate of the payload's centre of mass within +-com (TCP frame)"),
      optional("inertia", number(), "fraction: every link's mass and inertia scaled by 1 + u, |u| <= inertia"),
      optional("viscous", value, "N m s/rad on every joint"),
      optional("coulomb", value, "N m dry friction on every joint"),
      optional("armature", value, "kg m^2 rotor inertia added on every joint"),
      optional("delay", value, "ms the controller's state is late"),
      optional("noise", number(), "rad, standard deviation of the encoders' noise"),
  });
  return root;
}

const NodePtr& bench_configuration() {
  static const NodePtr strings = list(text());
  static const NodePtr root = map({
      required("robot", map({required("urdf", text()), required("side", text()), required("srdf", text()),
                             optional("tool", text()),
                             optional("payload", list(number()), "mass, centre of mass, inertia (payload.hpp)")})),
      required("scene", text()),
      required("tasks_file", text()),
      required("methods", strings),
      required("solvers", strings),
      required("tasks", list(number())),
      required("runs", number()),
      required("seed", number()),
      required("guess", text()),
      required("verify", boolean()),
      required("problem",
               map({required("degree", number()), required("num_control", number()),
                    required("samples_per_span", number()), required("safety_margin_m", number()),
                    required("solver_limit_scale", number()), required("solver_clearance_margin_m", number()),
                    required("distance", text()),
                    optional("robust", one_of({text(), null_value()}),
                             "the --robust spec (docs/method.md); null or absent: the nominal plant")})),
      required("plan", map({required("restarts", number()), required("attempt_threads", number()),
                            required("coarse_control", number()), required("restoration", text()),
                            required("time_limit_s", number()), required("max_evaluations", number()),
                            required("solve_time_limit_s", number()), required("ftol_rel", number()),
                            required("xtol_rel", number()), required("constraint_tol", number()),
                            required("min_duration_s", number()), required("max_duration_s", number()),
                            required("bound_control_points", boolean()),
                            required("skip_position_rows", boolean()), required("plain", boolean())})),
      required("shard", map({required("index", number()), required("count", number())})),
  });
  return root;
}

const std::vector<XmlElement>& srdf_elements() {
  static const std::vector<XmlElement> e = {
      {"disable_collisions", {"link1", "link2", "reason"}, "a link pair never checked for self-collision"},
      {"group", {}, "not read"},
      {"group_state", {}, "not read"},
      {"end_effector", {}, "not read"},
      {"virtual_joint", {}, "not read"},
      {"passive_joint", {}, "not read"},
      {"link_sphere_approximation", {}, "not read"},
      {"disable_default_collisions", {}, "not read (knotspan checks every pair not disabled by name)"},
      {"enable_collisions", {}, "not read"},
  };
  return e;
}

const std::vector<FileFormat>& all() {
  static const std::vector<FileFormat> f = {
      {"scene", "obstacles and where the robot stands (scenes/*.yaml)", scene(), "scenes/kitchen.yaml"},
      {"side file",
       "what a URDF cannot hold: collision shapes, TCP, acceleration and jerk limits (models/*.collision.yaml)",
       side_file(), "models/ur5e.collision.yaml"},
      {"tool", "a tool or payload on the flange (models/tools/*.yaml)", tool(),
       "models/tools/gripper_2f85.yaml"},
      {"task file", "named states and start/goal pairs (scenes/*_tasks*.yaml)", task_file(),
       "scenes/kitchen_tasks.yaml"},
      {"trajectory.json", "a plan: the spline, its boundary states and provenance", trajectory(), ""},
      {"bench configuration.json", "what a bench folder ran (read back by bench --merge)",
       bench_configuration(), ""},
      {"ROS 2 JointTrajectory", "trajectory_msgs/JointTrajectory as ros2 topic echo prints it (verify --csv)",
       ros_joint_trajectory(), ""},
      {"plant set", "how the simulated robot differs from the model (verify --plant)", plant_set(),
       "models/plants/ur5e_kitchen.yaml"},
      {"MoveIt planning scene",
       "moveit_msgs/PlanningScene as ros2 topic echo prints it, read as a scene (--scene; told apart by `world`)",
       moveit_planning_scene(), "scenes/moveit/kitchen_planning_scene.yaml"},
      {"MoveIt motion plan request",
       "moveit_msgs/MotionPlanRequest YAML, read as one task (--tasks; told apart by `goal_constraints`)",
       moveit_motion_plan_request(), "scenes/moveit/kitchen_task0_request.yaml"},
  };
  return f;
}

}  // namespace knotspan::formats
