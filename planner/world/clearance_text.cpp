#include "planner/world/clearance_text.hpp"

#include <cstdio>

#include "planner/world/clearance.hpp"

namespace knotspan {

std::string clearance_text(const RobotModel& robot, const Scene& scene, const double* q) {
  const ClearanceReport c = clearance(robot, scene, q);
  const int e = c.min_external_index;
  char nearest[320] = "nearest obstacle: none in the scene";
  if (robot.external_shapes.empty())
    std::snprintf(nearest, sizeof nearest,
                  "nearest obstacle: no shape is checked against the scene (all self_only)");
  else if (e >= 0 && c.external[e].obstacle >= 0)
    std::snprintf(nearest, sizeof nearest, "nearest obstacle %.1f mm (%s to %s)", c.min_external * 1e3,
                  robot.shapes[robot.external_shapes[e]].name.c_str(),
                  scene.obstacles[c.external[e].obstacle].name.c_str());
  char self[320] = "self: no enabled pair";
  if (c.self.pair >= 0) {
    const auto& [a, b] = robot.self_pairs[c.self.pair];
    std::snprintf(self, sizeof self, "self %.1f mm (%s and %s)", c.self.distance * 1e3,
                  robot.shapes[a].name.c_str(), robot.shapes[b].name.c_str());
  }
  return std::string(nearest) + "; " + self;
}

}  // namespace knotspan
