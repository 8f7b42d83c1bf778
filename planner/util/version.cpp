#include "planner/util/version.hpp"

// Defined for this file only (planner/CMakeLists.txt), so a new version recompiles one file.
#ifndef KNOTSPAN_VERSION
#error "KNOTSPAN_VERSION must come from CMake's project(knotspan VERSION ...)"
#endif

namespace knotspan {

const char* version() {
  return KNOTSPAN_VERSION;
}

}  // namespace knotspan
