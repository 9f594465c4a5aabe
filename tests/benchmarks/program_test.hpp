#pragma once
// A fixture for tests that run one of the benchmark programs: a temporary folder per test, the
// program's exit code, stdout and stderr.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace mrmp::testing {

class ProgramTest : public ::testing::Test {
 protected:
  /// `prefix` names the temporary folder ("mrmp_<prefix>_<pid>_<test>").
  explicit ProgramTest(std::string prefix) : prefix_(std::move(prefix)) {}

  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("mrmp_" + prefix_ + "_" + std::to_string(::getpid()) + "_" + info->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  /// Runs `'program' args` with stdout and stderr to files of the folder; returns the exit code
  /// (-1 when it did not exit normally).
  int runProgram(const std::string& program, const std::string& args) {
    const std::string command =
        "'" + program + "' " + args + " >'" + path("stdout") + "' 2>'" + path("stderr") + "'";
    const int status = std::system(command.c_str());
    if (status == -1 || !WIFEXITED(status)) return -1;
    return WEXITSTATUS(status);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  static std::string slurp(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  std::string out() const { return slurp(path("stdout")); }
  std::string err() const { return slurp(path("stderr")); }
  /// Whether the last run's stderr is exactly one line holding `text`.
  ::testing::AssertionResult oneLineError(const std::string& text) const {
    const std::string e = err();
    if (e.find(text) == std::string::npos || e.find('\n') != e.size() - 1) {
      return ::testing::AssertionFailure() << "stderr: " << e;
    }
    return ::testing::AssertionSuccess();
  }

  std::filesystem::path dir_;

 private:
  std::string prefix_;
};

}  // namespace mrmp::testing
