#pragma once
// knotspan.Plan: a planned (or loaded) trajectory with the planner's verdict, and its trajectory.json text.
#include <string>

#include "planner/io/trajectory_io.hpp"
#include "planner/solve/plan.hpp"

namespace knotspan::python {

struct PlanResult {
  Plan plan;                 // plan.trajectory is the trajectory; verdict fields as planned or as recorded
  TrajectoryRecord record;   // joint names, boundary states, method, model provenance (trajectory unused)
  bool has_verdict = false;  // false: loaded from a trajectory.json without the planner's fields
};

// The trajectory.json text (the CLI's writer, through a private temporary folder).
std::string to_json(const PlanResult& r);
// Parses trajectory.json text with the CLI's reader; throws InputError naming "<json>" and the field.
PlanResult from_json(const std::string& text);

}  // namespace knotspan::python
