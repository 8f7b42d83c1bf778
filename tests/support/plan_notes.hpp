#pragma once
// What the tests read from a plan's notes.
#include <string>

#include "planner/solve/plan.hpp"

namespace knotspan::test {

// Whether one of the plan's notes holds both phrases.
inline bool noted(const Plan& p, const std::string& a, const std::string& b) {
  for (const std::string& n : p.notes)
    if (n.find(a) != std::string::npos && n.find(b) != std::string::npos) return true;
  return false;
}

}  // namespace knotspan::test
