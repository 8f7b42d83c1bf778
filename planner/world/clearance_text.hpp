#pragma once
// A configuration's clearances in words, for `info` and reports: "nearest obstacle 12.3 mm (elbow to
// counter); self 50.8 mm (elbow and base)". Says so where there is nothing to measure (no obstacle, no shape
// checked against the scene, no enabled self pair) instead of naming a shape or obstacle that does not exist.
#include <string>

#include "planner/robot/robot_model.hpp"
#include "planner/scene/scene.hpp"

namespace knotspan {

std::string clearance_text(const RobotModel& robot, const Scene& scene, const double* q);

}  // namespace knotspan
