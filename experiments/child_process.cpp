#include "mrmp/experiments/child_process.hpp"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>

#include "mrmp/error.hpp"

namespace mrmp {
namespace {

void writeAll(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    done += std::size_t(n);
  }
}

[[noreturn]] void runChild(int fd, pid_t parent, const std::function<std::string()>& work) {
  ::signal(SIGINT, SIG_IGN);
  ::signal(SIGTERM, SIG_IGN);
  ::signal(SIGPIPE, SIG_DFL);
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(3);  // the parent died before prctl took effect
  int code = 0;
  try {
    writeAll(fd, work());
  } catch (...) {
    code = 4;
  }
  ::_exit(code);
}

}  // namespace

ChildProcess::ChildProcess(const std::function<std::string()>& work) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    throw InputError(std::string("cannot create a pipe: ") + std::strerror(errno));
  }
  const pid_t parent = ::getpid();
  start_ = Clock::now();
  pid_ = ::fork();
  if (pid_ < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw InputError(std::string("cannot fork: ") + std::strerror(errno));
  }
  if (pid_ == 0) {
    ::close(fds[0]);
    runChild(fds[1], parent, work);
  }
  ::close(fds[1]);
  fd_ = fds[0];
  ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) | O_NONBLOCK);
}

ChildProcess::~ChildProcess() {
  if (fd_ >= 0) ::close(fd_);
  if (!reaped_ && pid_ > 0) {
    ::kill(pid_, SIGKILL);
    while (::waitpid(pid_, nullptr, 0) < 0 && errno == EINTR) {
    }
  }
}

double ChildProcess::elapsed() const {
  return std::chrono::duration<double>(Clock::now() - start_).count();
}

void ChildProcess::drain() {
  char buf[4096];
  while (fd_ >= 0) {
    const ssize_t n = ::read(fd_, buf, sizeof buf);
    if (n > 0) {
      exit_.output.append(buf, std::size_t(n));
    } else if (n == 0) {
      ::close(fd_);
      fd_ = -1;
    } else if (errno == EINTR) {
      continue;
    } else {
      break;  // EAGAIN: nothing more for now
    }
  }
}

bool ChildProcess::pump() {
  if (reaped_) return true;
  drain();
  int status = 0;
  rusage usage{};
  // The pipe reaches end of file when the child exits, so once it has, waiting is brief.
  const pid_t done = ::wait4(pid_, &status, fd_ < 0 ? 0 : WNOHANG, &usage);
  if (done != pid_) return false;
  reaped_ = true;
  // The child may have written its result and exited since the read above: what it wrote is
  // still in the pipe (its write end is closed now, so this ends at end of file).
  drain();
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
  exit_.exited = WIFEXITED(status);
  exit_.code = exit_.exited ? WEXITSTATUS(status) : 0;
  exit_.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  exit_.peak_rss_mb = double(usage.ru_maxrss) / 1024.0;  // Linux: KiB
  exit_.wall_s = elapsed();
  return true;
}

void ChildProcess::kill() {
  if (reaped_ || pid_ <= 0) return;
  ::kill(pid_, SIGKILL);
  exit_.killed = true;
}

AddressSpaceLimit::AddressSpaceLimit(std::size_t bytes) {
  if (bytes == 0) return;
  rlimit lim{};
  if (::getrlimit(RLIMIT_AS, &lim) != 0) return;
  previous_ = lim.rlim_cur;
  lim.rlim_cur = rlim_t(bytes);
  if (lim.rlim_max != RLIM_INFINITY && lim.rlim_cur > lim.rlim_max) lim.rlim_cur = lim.rlim_max;
  active_ = ::setrlimit(RLIMIT_AS, &lim) == 0;
}

AddressSpaceLimit::~AddressSpaceLimit() { release(); }

void AddressSpaceLimit::release() {
  if (!active_) return;
  rlimit lim{};
  if (::getrlimit(RLIMIT_AS, &lim) == 0) {
    lim.rlim_cur = rlim_t(previous_);
    ::setrlimit(RLIMIT_AS, &lim);
  }
  active_ = false;
}

}  // namespace mrmp
