#pragma once
// What third-party parsers print, caught so that it becomes part of knotspan's one-line error (or is dropped
// when the parse succeeds) instead of lines of its own on the terminal.
#include <functional>
#include <string>

namespace knotspan {

// While alive, urdfdom's messages (console_bridge's log) are collected here instead of printed. One at a time
// in the process (console_bridge keeps one global handler): a second one waits.
class UrdfdomMessages {
 public:
  UrdfdomMessages();
  ~UrdfdomMessages();
  UrdfdomMessages(const UrdfdomMessages&) = delete;
  UrdfdomMessages& operator=(const UrdfdomMessages&) = delete;
  // The errors and warnings so far, "; "-separated ("" if none).
  std::string text() const;
};

// Runs `f` with the process's stderr (file descriptor 2) sent into a buffer and returns what was written to
// it: for libraries that print with fprintf or std::cerr and have no hook (OctoMap). Calls are serialised
// (the descriptor is the process's); what another thread writes to stderr meanwhile ends up in the returned
// text too. `f`'s exceptions propagate after stderr is restored.
std::string capture_stderr(const std::function<void()>& f);

}  // namespace knotspan
