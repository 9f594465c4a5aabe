#pragma once
// Shared by the experiments tests: a scratch folder with tiny generated maps and scenarios, and
// running the built CLI in the background.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "mrmp/envs/map_generator.hpp"
#include "mrmp/envs/movingai.hpp"
#include "test_support.hpp"

namespace mrmp::testing {

namespace fs = std::filesystem;

/// A fresh folder under the system temp dir, removed when destroyed.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& tag) {
    path_ = fs::temp_directory_path() / ("mrmp_exp_" + tag + "_" + std::to_string(::getpid()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~ScratchDir() { fs::remove_all(path_); }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const fs::path& path() const { return path_; }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

/// Writes map `name`.map and scenarios <name>-random-<id>.scen (ids 1..scenarios) into `dir`.
inline GridMap writeMap(const fs::path& dir, const std::string& name, const MapGenParams& params,
                        int scenarios, int agents) {
  GridMap map = generateMap(params);
  map.setName(name);
  saveMovingAiMap(map, (dir / (name + ".map")).string());
  for (int id = 1; id <= scenarios; ++id) {
    Scenario s = generateScenario(map, name + ".map", agents, std::uint64_t(id));
    s.file = (dir / (name + "-random-" + std::to_string(id) + ".scen")).string();
    saveMovingAiScenario(s, s.file);
  }
  return map;
}

/// The whole file.
inline std::string slurp(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// Writes `text` to `file`.
inline void spit(const std::string& file, const std::string& text) {
  std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
}

/// Number of '\n' in `file` (0 when missing).
inline int countLines(const std::string& file) {
  const std::string text = slurp(file);
  return int(std::count(text.begin(), text.end(), '\n'));
}

/// Starts `mrmp args...` with stdout and stderr to `log`; returns its pid.
inline pid_t startCli(const std::vector<std::string>& args, const std::string& log) {
  const std::string cli = cliPath().string();
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(cli.c_str()));
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(cli.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

/// Waits for `pid`; its exit code, or -signal when it died of a signal.
inline int waitCli(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

/// Runs `mrmp args...` to completion; its exit code.
inline int runCli(const std::vector<std::string>& args, const std::string& log) {
  return waitCli(startCli(args, log));
}

}  // namespace mrmp::testing
