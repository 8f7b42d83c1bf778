#include "sim/controller.hpp"

#include "planner/util/errors.hpp"

namespace knotspan {

const char* controller_name(ControllerKind k) {
  switch (k) {
    case ControllerKind::kTorque: return "torque";
    case ControllerKind::kPosition: return "position";
    case ControllerKind::kFranka: return "franka";
  }
  return "?";
}

ControllerKind parse_controller(const std::string& name, const std::string& field) {
  for (ControllerKind k : {ControllerKind::kTorque, ControllerKind::kPosition, ControllerKind::kFranka})
    if (name == controller_name(k)) return k;
  throw_input_error("", field, "unknown controller '" + name + "' (torque, position or franka)");
}

}  // namespace knotspan
