#pragma once
// Builds the MJCF of a robot standing in a scene from the planner's own inputs: the URDF is imported by
// MuJoCo itself (no second hand-written robot), then edited:
//   - the robot's root body is wrapped in `robot/base_mount`, carrying scene.base_pose;
//   - every imported URDF geom is visual only (contype = conaffinity = 0, group 1);
//   - an attached tool becomes a body `<tool name>` on its mount link (pose, mass, visual shapes);
//   - each RobotModel collision shape becomes a zero-density geom `robot/<shape>` (group 3) on its link body;
//   - each obstacle becomes a world geom `scene/<obstacle>` (group 0) with its exact pose and size;
//   - a visual-only floor under the scene, lights, a fixed camera `overview` framing robot and scene;
//   - a site `tcp` at the robot's TCP point; one motor per joint (gear 1, ctrlrange = +-effort limit).
// Collision filtering mirrors the planner: robot-scene contacts come from contype/conaffinity bits (only the
// robot's external shapes carry them), robot self contacts only from explicit <pair>s for robot.self_pairs,
// and scene geoms never collide with each other.
//
// Contact margins (MuJoCo takes the larger of a pair's two geom margins; gap = margin, so a contact makes
// force only at distance < 0): the near-miss margin SimOptions::contact_margin_m goes only where MuJoCo 2.2's
// distance is exact, a sphere or capsule against a sphere, capsule or box (its closed-form routines). Every
// other pair - anything against a cylinder or mesh (libccd's MPR on margin-inflated shapes, whose depth is
// taken along the line between the centres) and box-box (its own routine) - reports contacts up to ~40 % of
// the margin before the shapes touch (measured: tests/sim/test_contact_margins.cpp), so it gets margin 0 and
// MuJoCo reports it only once the shapes really intersect. Robot geoms carry margin 0, scene boxes, spheres
// and capsules the margin, cylinders and meshes 0; a self pair gets the margin unless it is box-box. What stays
// inexact: a robot box against a scene box (margin from the scene box); the verifier re-measures every
// penetrating contact exactly (sim/contact_check.hpp).
//
// MuJoCo's XML writer keeps 6 significant digits, so every body, joint and inertial number of the imported
// tree is rewritten at full precision from the model MuJoCo compiled from the URDF: the sim's dynamics then
// equal the URDF's to round-off, and the written file reproduces them when loaded on its own.
#include <string>

#include "planner/world/world.hpp"
#include "sim/sim_options.hpp"

namespace knotspan {

inline constexpr const char* kRobotGeomPrefix = "robot/";
inline constexpr const char* kSceneGeomPrefix = "scene/";
inline constexpr const char* kOverviewCamera = "overview";
inline constexpr const char* kTcpSite = "tcp";
inline constexpr const char* kBaseMountBody = "robot/base_mount";
inline constexpr const char* kPayloadBody = "robot/payload";  // the declared payload, welded at the TCP
// Geom groups, for toggling visibility when rendering.
inline constexpr int kSceneGeomGroup = 0;
inline constexpr int kRobotVisualGroup = 1;
inline constexpr int kRobotCollisionGroup = 3;

/// Whether MuJoCo 2.2 measures the distance of two geom types (mjtGeom) exactly: sphere or capsule against
/// sphere, capsule or box. Such pairs get the near-miss margin; all others margin 0.
bool mujoco_distance_is_exact(int mj_type1, int mj_type2);

// The robot stands on the world's base pose (the scene's). Throws SimError when MuJoCo cannot import the URDF
// or a link named by a collision shape has no body in it.
std::string build_mjcf(const World& world, const SimOptions& options);

}  // namespace knotspan
