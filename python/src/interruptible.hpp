#pragma once
// Long C++ work that Ctrl-C interrupts. Python runs its signal handlers only on the main thread, between
// bytecodes, so work that holds the calling thread (and not even the GIL) leaves a Ctrl-C pending until it
// returns (71 s for a plan at K = 2000). Here the work runs on a thread of its own; the calling thread,
// without the GIL, wakes every kSignalPoll to take the GIL and let Python run its handlers
// (PyErr_CheckSignals). When one raises (KeyboardInterrupt, or whatever a handler raises), `cancel` is set,
// the work stops at its next check (the planner reads it through its deadline, planner/util/deadline.hpp),
// and the handler's exception is raised here once the work has returned. Called from another Python thread,
// PyErr_CheckSignals does nothing and the work simply runs to its end.
#include <pybind11/pybind11.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

namespace knotspan::python {

// 20 ms: well inside the 0.2 s a Ctrl-C may take, and a GIL round trip 50 times a second costs nothing.
inline constexpr std::chrono::milliseconds kSignalPoll{20};

// Runs work() (which must not touch Python objects) with the GIL held on entry; returns its result or
// rethrows its exception, or raises the exception a signal handler raised meanwhile.
template <class Work>
auto interruptible(std::atomic<bool>& cancel, Work work) -> decltype(work()) {
  using Result = decltype(work());
  std::optional<Result> result;
  std::exception_ptr failure;
  std::mutex m;
  std::condition_variable done_cv;
  bool done = false;
  std::thread worker([&] {
    try {
      result.emplace(work());
    } catch (...) {
      failure = std::current_exception();
    }
    const std::lock_guard<std::mutex> lock(m);
    done = true;
    done_cv.notify_one();
  });
  bool interrupted = false;
  for (;;) {
    bool finished;
    {
      pybind11::gil_scoped_release release;
      std::unique_lock<std::mutex> lock(m);
      finished = done_cv.wait_for(lock, kSignalPoll, [&] { return done; });
    }
    if (finished) break;
    if (!interrupted && PyErr_CheckSignals() != 0) {  // a handler raised: its exception is set
      interrupted = true;
      cancel = true;
    }
  }
  {
    pybind11::gil_scoped_release release;
    worker.join();
  }
  if (interrupted) throw pybind11::error_already_set();
  if (failure) std::rethrow_exception(failure);
  return std::move(*result);
}

}  // namespace knotspan::python
