#include "sim/sim_error.hpp"

#include <mujoco/mujoco.h>

#include <mutex>

namespace knotspan {
namespace {

thread_local std::vector<std::string> pending_warnings;

void on_mujoco_error(const char* message) {
  throw SimError(std::string("MuJoCo error: ") + message);
}

void on_mujoco_warning(const char* message) {
  // A runaway simulation warns every step; the first few say all there is to say.
  if (pending_warnings.size() < 32) pending_warnings.emplace_back(message);
}

}  // namespace

void install_mujoco_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = on_mujoco_error;
    mju_user_warning = on_mujoco_warning;
  });
}

std::vector<std::string> take_mujoco_warnings() {
  std::vector<std::string> out;
  out.swap(pending_warnings);
  return out;
}

}  // namespace knotspan
