#include "sim/sim_options.hpp"

#include <cmath>
#include <sstream>

#include "planner/util/errors.hpp"

namespace knotspan {

void check_sim_options(const SimOptions& o, bool as_flags) {
  if (!(o.timestep_s >= kMinTimestep_s && o.timestep_s <= kMaxTimestep_s)) {
    std::ostringstream os;
    os << "must be in [" << kMinTimestep_s << ", " << kMaxTimestep_s << "] s (got " << o.timestep_s << ")";
    throw_input_error("", as_flags ? "--timestep" : "timestep_s", os.str());
  }
  if (!(o.contact_margin_m >= 0.0) || !std::isfinite(o.contact_margin_m))
    throw_input_error("", "contact_margin_m", "must be a finite number >= 0");
  if (o.offscreen_width < 1) throw_input_error("", "offscreen_width", "must be positive");
  if (o.offscreen_height < 1) throw_input_error("", "offscreen_height", "must be positive");
}

}  // namespace knotspan
