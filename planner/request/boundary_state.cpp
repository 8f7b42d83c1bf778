#include "planner/request/boundary_state.hpp"

#include <cmath>
#include <sstream>

#include "planner/util/errors.hpp"
#include "planner/util/number_text.hpp"

namespace knotspan {

BoundaryState BoundaryState::at_rest(const JointVector& q) {
  BoundaryState s;
  s.q = q;
  s.qd = JointVector::Zero(q.size());
  s.qdd = JointVector::Zero(q.size());
  return s;
}

void check_state(const RobotModel& robot, const BoundaryState& s, const std::string& file,
                 const std::string& what) {
  for (int i = 0; i < robot.dof(); ++i) {
    const JointLimits& l = robot.bodies[i].limits;
    const std::string& j = robot.bodies[i].joint_name;
    auto bad = [&](const char* part, double v, const std::string& why) {
      std::ostringstream os;
      os << part << " of " << j << " = " << v << " " << why;
      throw_input_error(file, what, os.str());
    };
    if (!std::isfinite(s.q[i])) bad("position", s.q[i], "is not finite");
    if (!std::isfinite(s.qd[i])) bad("velocity", s.qd[i], "is not finite");
    if (!std::isfinite(s.qdd[i])) bad("acceleration", s.qdd[i], "is not finite");
    if (s.q[i] < l.lower || s.q[i] > l.upper)
      bad("position", s.q[i], "is outside [" + number_text(l.lower) + ", " + number_text(l.upper) + "]");
    if (std::abs(s.qd[i]) > l.velocity)
      bad("velocity", s.qd[i], "exceeds the limit " + number_text(l.velocity));
    if (std::abs(s.qdd[i]) > l.acceleration)
      bad("acceleration", s.qdd[i], "exceeds the limit " + number_text(l.acceleration));
  }
}

}  // namespace knotspan
