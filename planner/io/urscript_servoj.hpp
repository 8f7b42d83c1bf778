#pragma once
// A URScript program of servoj targets, the form a UR e-Series controller follows a joint trajectory in
// (`knotspan export --format urscript`), and the reader of such programs for `verify --csv`.
//
// servoj(q, a, v, t, lookahead_time, gain) moves the joints towards the target q over t seconds and blocks for
// t; a and v are not used. The controller runs at 500 Hz (t = 0.002 s); lookahead_time in [0.03, 0.2] s
// smooths the path and gain in [100, 2000] is the proportional gain of the following (URScript Programming
// Language manual, e-Series, "servoj"). The program first moves to the start state with a slow movej, which
// is the approach and not part of the motion.
#include <string>
#include <vector>

#include "planner/spline/joint_trajectory.hpp"
#include "planner/spline/sampled_trajectory.hpp"

namespace knotspan {

struct ServojOptions {
  double rate_hz = 500.0;         // 1 / t: e-Series controllers run at 500 Hz, CB3 at 125 Hz
  double lookahead_time_s = 0.1;  // [0.03, 0.2] (URScript's default 0.1)
  double gain = 300.0;            // [100, 2000] (URScript's default 300)
};
// InputError naming the option (`field_prefix` + "rate", ...) outside the ranges above; the rate within
// (0, 10000] Hz like a CSV's.
void check_servoj_options(const ServojOptions& o, const std::string& field_prefix = "");

// The UR arms' joint count: a program moves exactly these.
inline constexpr int kUrJoints = 6;

// The program for `trajectory`, whose joints `joints` names in the robot's order (base to wrist 3): target k
// (k = 1 .. ceil(T rate)) is q(min(k / rate, T)), so the last targets hold the goal. A first comment line
// `# joints: ...` records the order; `title` goes into a comment too. InputError unless there are 6 joints.
std::string urscript_servoj_text(const JointTrajectory& trajectory, const std::vector<std::string>& joints,
                                 const ServojOptions& options, const std::string& title);

// Reads such a program for a robot with `joints`: its `# joints:` line must list them in order; the movej
// target is the state at t = 0 and each servoj target is reached t seconds after the previous one (times
// k t). Any statement other than the def, the movej, servoj calls and the call of the program is refused,
// naming the line: the reader takes the programs knotspan writes and those of the same form, not URScript at
// large. Velocities and accelerations are estimated from the positions as for a CSV without them.
SampledTrajectory read_urscript_servoj(const std::string& path, const std::vector<std::string>& joints);

}  // namespace knotspan
