#pragma once
// The kinds of robot controller a plan is executed under (sim/executor.hpp runs them). Each keeps the
// planner's nominal model, whatever plant it drives: a real controller knows its model, not the robot.
//   torque    knotspan's own: torque feed-forward (RNEA of the plan) + inertia-shaped PD at the physics rate
//             (1 kHz), with integral action when integral_hz > 0 (as real servos have, against a payload's
//             unmodelled gravity).
//   position  a UR-style position servo: joint position targets at position_rate_hz (500 Hz, servoj), which
//             the joint loop interpolates between the last two received (so it follows the plan one target
//             period late, and tracking is judged against that late plan); the loop's feed-forward is the
//             model's RNEA of the targets' own finite differences and its feedback a decentralised PD, each
//             joint's gains scaled by its own diagonal inertia M_ii(q) of the model (w = bandwidth,
//             critically damped), with integral action when integral_hz > 0 (a drive holds its position
//             under a load), clipped at the torque limits. Its delay is the command path's: the targets
//             arrive late (which does not move the path) and the drive reads its own encoder at once.
//   franka    a Franka-style 1 kHz joint command stream (the plan at 1 kHz) into the torque loop above, with
//             the robot's rate limiting: the first command whose finite-difference velocity, acceleration or
//             jerk (command_stream.hpp), or whose commanded torque's rate, breaks the robot's limits aborts
//             the motion there (a "reflex", as libfranka reports it).
#include <string>

namespace knotspan {

enum class ControllerKind { kTorque, kPosition, kFranka };

const char* controller_name(ControllerKind k);  ///< "torque", "position", "franka"
/// InputError naming `field` for another name.
ControllerKind parse_controller(const std::string& name, const std::string& field);

}  // namespace knotspan
