#pragma once
/// \file
/// Termination conditions passed into every solve.

#include <pthread.h>
#include <time.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <limits>

namespace mrmp {

/// Why a search has to stop.
enum class StopReason : std::uint8_t { None, Deadline, NodeLimit, Interrupted };

/// Bounds a solve: a deadline, a node limit and an external stop flag (e.g. set by a signal
/// handler). Checked in both the high-level and low-level loops.
///
/// The deadline is on the wall clock (setTimeLimit) or on the CPU time of the thread that sets
/// it (setCpuTimeLimit): a benchmark on a shared machine then gives each instance the same
/// amount of computation whatever else runs. A CPU-time deadline counts only the CPU time of the
/// thread that set it (from any thread that checks it), which must outlive the solve.
class Termination {
 public:
  using Clock = std::chrono::steady_clock;

  /// No limits.
  Termination() = default;

  /// Stop `seconds` from now (<= 0 or infinite: no deadline).
  static Termination after(double seconds) {
    Termination t;
    t.setTimeLimit(seconds);
    return t;
  }

  /// Sets the deadline `seconds` from now (<= 0 or infinite: none).
  void setTimeLimit(double seconds) {
    cpu_deadline_ = false;
    if (seconds > 0 && seconds < 1e9) {
      deadline_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                     std::chrono::duration<double>(seconds));
      has_deadline_ = true;
    } else {
      has_deadline_ = false;
    }
  }
  /// Sets the deadline `seconds` of the calling thread's CPU time from now (<= 0 or infinite:
  /// none). Replaces a wall-clock deadline.
  void setCpuTimeLimit(double seconds) {
    if (seconds > 0 && seconds < 1e9) {
      pthread_getcpuclockid(pthread_self(), &cpu_clock_);
      cpu_deadline_s_ = cpuSeconds(cpu_clock_) + seconds;
      cpu_deadline_ = true;
      has_deadline_ = true;
    } else {
      cpu_deadline_ = false;
      has_deadline_ = false;
    }
  }
  /// Whether the deadline (if any) is on the CPU time of the thread that set it.
  bool cpuDeadline() const noexcept { return cpu_deadline_; }
  /// The CPU time the calling thread has used, in seconds.
  static double threadCpuSeconds() noexcept { return cpuSeconds(CLOCK_THREAD_CPUTIME_ID); }
  /// Limits the number of high-level nodes expanded (0: none).
  void setNodeLimit(std::uint64_t nodes) {
    node_limit_ = nodes == 0 ? std::numeric_limits<std::uint64_t>::max() : nodes;
  }
  /// Stops as soon as `*flag` becomes true. The flag must outlive the solve.
  void setStopFlag(const std::atomic<bool>* flag) { stop_ = flag; }

  /// Whether the deadline passed or the stop flag is set (reads the clock).
  StopReason check() const noexcept {
    if (stop_ && stop_->load(std::memory_order_relaxed)) return StopReason::Interrupted;
    if (has_deadline_) {
      if (cpu_deadline_ ? cpuSeconds(cpu_clock_) >= cpu_deadline_s_ : Clock::now() >= deadline_) {
        return StopReason::Deadline;
      }
    }
    return StopReason::None;
  }
  /// Like check(), plus the node limit for `expanded` high-level nodes.
  StopReason check(std::uint64_t expanded) const noexcept {
    if (expanded >= node_limit_) return StopReason::NodeLimit;
    return check();
  }
  /// The node limit (max uint64 when none).
  std::uint64_t nodeLimit() const noexcept { return node_limit_; }

 private:
  static double cpuSeconds(clockid_t clock) noexcept {
    timespec t{};
    clock_gettime(clock, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
  }

  Clock::time_point deadline_{};
  clockid_t cpu_clock_ = CLOCK_THREAD_CPUTIME_ID;
  double cpu_deadline_s_ = 0;
  bool has_deadline_ = false;
  bool cpu_deadline_ = false;
  std::uint64_t node_limit_ = std::numeric_limits<std::uint64_t>::max();
  const std::atomic<bool>* stop_ = nullptr;
};

}  // namespace mrmp
