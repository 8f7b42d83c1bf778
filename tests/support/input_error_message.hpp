#pragma once
// The message of the InputError that `f` throws, or "(no InputError)", for tests that assert on the words.
#include <functional>
#include <string>

#include "planner/util/errors.hpp"

namespace knotspan::test {

inline std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

}  // namespace knotspan::test
