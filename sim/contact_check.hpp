#pragma once
// The exact distance behind a contact MuJoCo reports. MuJoCo 2.2 measures some pairs of shapes only
// approximately: a capsule against a cylinder or a mesh goes through libccd's MPR on shapes inflated by the
// contact margin, whose depth is taken along the line between the shapes' centres rather than the least
// separating direction, and box-box has its own routine; both report contacts before the shapes touch (see
// docs/verification.md, "Contacts"). The verifier therefore re-measures every contact MuJoCo reports as
// penetrating on the planner's own shapes (planner/geometry/distance.hpp: exact for capsules, spheres, boxes,
// cylinders, the mesh's real triangles rather than MuJoCo's convex hull, and an occupancy map's boxes).
#include <mujoco/mujoco.h>

#include "planner/robot/kinematics.hpp"
#include "sim/sim_model.hpp"

namespace knotspan {

/// A contact whose exact distance is above this is not a contact (m): far above the exact distances'
/// round-off (~1e-12 m) and far below anything a plan's clearance or MuJoCo's approximations are made of.
inline constexpr double kExactContactTolerance_m = 1e-6;

/// The exact signed distance (m, < 0 penetrating) between the two planner shapes that MuJoCo contact `con`
/// is between, with the robot's shapes placed by the planner's FK `fs` of MuJoCo's joint angles. NaN for a
/// contact of a geom that stands for no planner shape (the model never has one: SimModel::build refuses it).
double exact_contact_distance(const SimModel& sim, const FrameState& fs, const mjContact& con);

}  // namespace knotspan
