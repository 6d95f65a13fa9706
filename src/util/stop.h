// StopFlag: a request to stop, polled by every long loop of a planning call
// (grounding, symmetry detection, the perimeter's growth, the searches,
// shortening and polishing), so that a time limit, a signal or a caller ends
// the call within milliseconds whatever phase it is in.
//
// Cost model: requested() is one relaxed atomic load, cheap enough for inner
// loops. request() is lock-free and async-signal-safe (a SIGINT handler may
// call it). The first reason given is kept.
//
// Deadline: a watchdog thread that requests a stop with kTime when its time
// is up, unless it is destroyed first (destruction wakes and joins it).
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

namespace atomplan {

enum class StopReason : int { kNone = 0, kTime, kMemory, kSignal, kCaller };

class StopFlag {
 public:
  void request(StopReason why) noexcept {
    int none = 0;
    v_.compare_exchange_strong(none, static_cast<int>(why));
  }
  bool requested() const noexcept { return v_.load(std::memory_order_relaxed) != 0; }
  StopReason reason() const noexcept { return static_cast<StopReason>(v_.load(std::memory_order_relaxed)); }
  void reset() noexcept { v_.store(0); }

 private:
  std::atomic<int> v_{0};
  static_assert(std::atomic<int>::is_always_lock_free);
};

// True when `flag` is given and a stop was requested.
inline bool stop_requested(const StopFlag* flag) noexcept { return flag != nullptr && flag->requested(); }

class Deadline {
 public:
  Deadline(StopFlag& flag, double seconds) {
    const auto end = std::chrono::steady_clock::now() +
                     std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(seconds));
    thread_ = std::thread([this, &flag, end] {
      std::unique_lock lock(mutex_);
      if (!cv_.wait_until(lock, end, [this] { return done_; })) flag.request(StopReason::kTime);
    });
  }
  ~Deadline() {
    {
      std::lock_guard lock(mutex_);
      done_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }
  Deadline(const Deadline&) = delete;
  Deadline& operator=(const Deadline&) = delete;

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  bool done_ = false;
  std::thread thread_;
};

}  // namespace atomplan
