// StopFlag: a request to stop, polled by the long loops of a planning call
// (grounding, symmetry detection, the perimeter's growth, the searches), so
// that a time limit, a signal or a caller ends the call within milliseconds
// whatever phase it is in (shortening and polishing are skipped once it is
// set, and get only the time that remains).
//
// Cost model: requested() is one relaxed atomic load, and, when a deadline is
// set, one read of the steady clock (a few tens of nanoseconds: poll it every
// few hundred iterations of an inner loop, as the callers do). flagged()
// skips the clock, for a loop that reads the clock itself. request() is lock-free and async-signal-safe (a SIGINT handler may
// call it). The first reason given is kept. No thread is involved: the
// deadline is noticed by the polls.
#pragma once

#include <atomic>
#include <chrono>

namespace atomplan {

enum class StopReason : int { kNone = 0, kTime, kMemory, kSignal, kCaller };

class StopFlag {
 public:
  using Clock = std::chrono::steady_clock;

  // const: noticing a passed deadline from a const poll records it.
  void request(StopReason why) const noexcept {
    int none = 0;
    v_.compare_exchange_strong(none, static_cast<int>(why));
  }
  // A stop with kTime once `seconds` from now have passed. A limit longer
  // than the clock can count (a year and more, infinity) is no limit; NaN or
  // a negative number stops at once.
  void set_deadline(double seconds) {
    constexpr double kYear = 365.0 * 24 * 3600;
    if (seconds >= kYear) {
      has_deadline_ = false;
      return;
    }
    if (!(seconds > 0)) seconds = 0;
    deadline_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
    has_deadline_ = true;
  }
  // Also stop when `other` stops, for its reason: a call's own flag (its
  // deadline, its memory) follows the caller's cancel flag. `other` must
  // outlive this flag's polls.
  void follow(const StopFlag* other) { other_ = other; }
  bool requested() const noexcept {
    if (flagged()) return true;
    if (has_deadline_ && Clock::now() > deadline_) {
      request(StopReason::kTime);
      return true;
    }
    if (other_ != nullptr && other_->requested()) {
      request(other_->reason());
      return true;
    }
    return false;
  }
  bool flagged() const noexcept {
    if (v_.load(std::memory_order_relaxed) != 0) return true;
    if (other_ != nullptr && other_->flagged()) {
      request(other_->reason());
      return true;
    }
    return false;
  }
  StopReason reason() const noexcept { return static_cast<StopReason>(v_.load(std::memory_order_relaxed)); }

 private:
  mutable std::atomic<int> v_{0};
  const StopFlag* other_ = nullptr;
  bool has_deadline_ = false;
  Clock::time_point deadline_{};
  static_assert(std::atomic<int>::is_always_lock_free);
};

// True when `flag` is given and a stop was requested (or its deadline passed).
inline bool stop_requested(const StopFlag* flag) noexcept { return flag != nullptr && flag->requested(); }

}  // namespace atomplan
