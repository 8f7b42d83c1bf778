#pragma once
// knotspan's version, x.y.z. Its one source is CMake's project(knotspan VERSION ...): the CLI's --version,
// the installed CMake package, Python's knotspan.__version__ and every trajectory.json take it from here.
namespace knotspan {

/// "x.y.z", the version of CMake's project().
const char* version();

}  // namespace knotspan
