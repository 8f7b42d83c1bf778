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

// The robot stands on the world's base pose (the scene's). Throws SimError when MuJoCo cannot import the URDF
// or a link named by a collision shape has no body in it.
std::string build_mjcf(const World& world, const SimOptions& options);

}  // namespace knotspan
