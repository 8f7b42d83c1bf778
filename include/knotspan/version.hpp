#pragma once
// knotspan's public header for its version: knotspan::version() is "x.y.z", the installed CMake package's
// version (find_package(knotspan x.y)).
#include "planner/util/version.hpp"
