#include "planner/util/captured_output.hpp"

#include <console_bridge/console.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <mutex>

namespace knotspan {

namespace {

std::mutex& urdfdom_mutex() {
  static std::mutex m;
  return m;
}

class Collector : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_WARN) return;  // urdfdom's debug and info chatter
    if (!text_.empty()) text_ += "; ";
    text_ += text;
  }
  std::string text_;
};

Collector* active = nullptr;  // guarded by urdfdom_mutex, held for a UrdfdomMessages' lifetime

}  // namespace

UrdfdomMessages::UrdfdomMessages() {
  urdfdom_mutex().lock();
  active = new Collector;
  console_bridge::useOutputHandler(active);
}

UrdfdomMessages::~UrdfdomMessages() {
  console_bridge::restorePreviousOutputHandler();
  delete active;
  active = nullptr;
  urdfdom_mutex().unlock();
}

std::string UrdfdomMessages::text() const {
  return active->text_;
}

std::string capture_stderr(const std::function<void()>& f) {
  static std::mutex m;
  std::lock_guard<std::mutex> lock(m);
  std::fflush(stderr);
  std::cerr.flush();
  FILE* sink = std::tmpfile();
  const int saved = sink ? dup(STDERR_FILENO) : -1;
  if (saved < 0 || dup2(fileno(sink), STDERR_FILENO) < 0) {
    // Nothing to capture into: run as it is, the library's lines then reach the terminal.
    if (sink) std::fclose(sink);
    if (saved >= 0) close(saved);
    f();
    return "";
  }
  auto restore = [&] {
    std::fflush(stderr);
    std::cerr.flush();
    dup2(saved, STDERR_FILENO);
    close(saved);
  };
  try {
    f();
  } catch (...) {
    restore();
    std::fclose(sink);
    throw;
  }
  restore();
  std::string text;
  std::rewind(sink);
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, sink)) > 0;) text.append(buf, n);
  std::fclose(sink);
  return text;
}

}  // namespace knotspan
