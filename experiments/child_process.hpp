#pragma once
/// \file
/// A function run in a forked child process, its text output sent back through a pipe.

#include <sys/types.h>

#include <chrono>
#include <functional>
#include <string>

namespace mrmp {

/// How a ChildProcess ended.
struct ChildExit {
  bool exited = false;       ///< returned normally (exit code in `code`)
  int code = 0;              ///< exit code when `exited`
  int signal = 0;            ///< the signal that ended it otherwise
  bool killed = false;       ///< ended by kill() (our SIGKILL)
  double peak_rss_mb = 0.0;  ///< its peak resident set size (from wait4)
  double wall_s = 0.0;       ///< from fork to reaping
  std::string output;        ///< everything it wrote to the pipe
};

/// One child process. The child ignores SIGINT and SIGTERM (its parent decides when it stops),
/// dies with its parent (PR_SET_PDEATHSIG), runs `work`, writes its result to the pipe and
/// leaves with _exit(0), running no destructor or atexit handler of the parent.
/// The parent must be single-threaded when forking.
class ChildProcess {
 public:
  /// The clock of elapsed().
  using Clock = std::chrono::steady_clock;

  /// Forks and runs `work` in the child. Throws InputError when fork or pipe fails.
  explicit ChildProcess(const std::function<std::string()>& work);
  /// Kills (SIGKILL) and reaps the child if it still runs.
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  /// The read end of the pipe (for poll), -1 once it reached end of file.
  int fd() const noexcept { return fd_; }
  /// The child's process id.
  pid_t pid() const noexcept { return pid_; }
  /// Seconds since the fork.
  double elapsed() const;
  /// Reads what is available and reaps the child once its pipe closed; never blocks for long.
  /// Returns true once the child has been reaped (see result()).
  bool pump();
  /// Sends SIGKILL (recorded in the result as killed).
  void kill();
  /// How it ended; valid once pump() returned true.
  const ChildExit& result() const noexcept { return exit_; }

 private:
  // Appends what the pipe holds now to the output; closes it at end of file.
  void drain();
  pid_t pid_ = -1;
  int fd_ = -1;
  bool reaped_ = false;
  Clock::time_point start_;
  ChildExit exit_;
};

/// Lowers this process's soft address-space limit (RLIMIT_AS) to `bytes` while in scope and
/// restores it on destruction, so a child can still report after hitting the limit. The limit
/// bounds the whole address space, mappings inherited from a parent included; memory malloc
/// already holds (free heap inherited through fork) stays usable without growing it.
class AddressSpaceLimit {
 public:
  /// Applies the limit (a no-op when `bytes` is 0).
  explicit AddressSpaceLimit(std::size_t bytes);
  /// Restores the previous limit (see release()).
  ~AddressSpaceLimit();
  AddressSpaceLimit(const AddressSpaceLimit&) = delete;
  AddressSpaceLimit& operator=(const AddressSpaceLimit&) = delete;
  /// Restores the previous limit now.
  void release();

 private:
  bool active_ = false;
  unsigned long long previous_ = 0;
};

}  // namespace mrmp
