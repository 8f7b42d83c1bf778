#pragma once
// The time by which a call's work must end. plan() and replan() set one from their time limit and hand it,
// by value, to every stage below them (attempts, path search, solves, QPs, finite differences, re-solves,
// the verdict), so that each stops by the same clock instead of recomputing what is left of its own share.
//
// Two ends: work (searching, solving, repairing) stops at the deadline; judging what the work found (the
// verdict on a plan, which a solve stopped by the deadline still needs) may go on for a grace period after
// it, max(kMinGrace_s, kGraceShare x the time limit). So a call with limit T returns a judged plan, or says
// that it ran out of time, by about T + max(0.25 s, 0.05 T) and the one step in progress at the deadline
// (a QP's factorisation, a few samples of an evaluation): within the promised 10 % or 0.5 s.
//
// A deadline may also be brought forward by a flag another thread sets (a cancellation, Ctrl-C in Python):
// from then on both ends have passed, so every stage, the verdict included, stops at its next check.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <limits>

namespace knotspan {

class Deadline {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr double kMinGrace_s = 0.25;
  static constexpr double kGraceShare = 0.05;
  // Beyond this a time limit is none (the clock's ticks would overflow): 30 years.
  static constexpr double kNever_s = 1e9;

  Deadline() = default;  // none: never passes

  // `seconds` from now (zero or less: passed already), with its grace from there; NaN and anything from
  // kNever_s on are none.
  static Deadline after(double seconds) {
    Deadline d;
    if (!(seconds < kNever_s)) return d;
    d.end_ = Clock::now() + ticks(std::max(seconds, -kNever_s));
    d.judge_end_ = d.end_ + ticks(std::max(kMinGrace_s, kGraceShare * seconds));
    return d;
  }
  // The same deadline, passed (both ends) as soon as *cancel is true; a null cancel changes nothing. It
  // replaces any flag this one had.
  Deadline cancelled_by(const std::atomic<bool>* cancel) const {
    Deadline d = *this;
    if (cancel) d.cancel_ = cancel;
    return d;
  }

  // Never passes (no time and no flag).
  bool none() const { return end_ == Clock::time_point::max() && !cancel_; }
  // Work must stop.
  bool passed() const { return cancelled() || time_up(); }
  // The time itself has come (whatever the flag says).
  bool time_up() const { return end_ != Clock::time_point::max() && Clock::now() >= end_; }
  // Judging must stop too.
  bool grace_passed() const {
    return cancelled() || (judge_end_ != Clock::time_point::max() && Clock::now() >= judge_end_);
  }
  // Seconds of work left (0 once passed, infinity for none).
  double remaining_s() const { return left_s(end_); }
  // Seconds until judging must stop too (0 once passed, infinity for none).
  double grace_remaining_s() const { return left_s(judge_end_); }
  // Both ends the earlier of the two; this one's flag, else the other's.
  Deadline earlier(const Deadline& other) const {
    Deadline d;
    d.end_ = std::min(end_, other.end_);
    d.judge_end_ = std::min(judge_end_, other.judge_end_);
    d.cancel_ = cancel_ ? cancel_ : other.cancel_;
    return d;
  }

 private:
  static Clock::duration ticks(double seconds) {
    return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  }
  bool cancelled() const { return cancel_ && cancel_->load(std::memory_order_relaxed); }
  double left_s(Clock::time_point end) const {
    if (cancelled()) return 0.0;
    if (end == Clock::time_point::max()) return std::numeric_limits<double>::infinity();
    return std::max(0.0, std::chrono::duration<double>(end - Clock::now()).count());
  }
  Clock::time_point end_ = Clock::time_point::max();
  Clock::time_point judge_end_ = Clock::time_point::max();
  const std::atomic<bool>* cancel_ = nullptr;
};

}  // namespace knotspan
