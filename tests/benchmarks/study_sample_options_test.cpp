// benchmarks/study_sample's options: bad numbers and parameter lists are one-line errors with
// exit code 2, before any study data is read (so the test needs none).

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace {

namespace fs = std::filesystem;

class StudySampleOptionsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("mrmp_study_sample_" + std::to_string(::getpid()) + "_" + info->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Runs `study_sample <args>` with folders that do not exist; returns the exit code.
  int run(const std::string& args) {
    const std::string command = std::string("'") + MRMP_STUDY_SAMPLE + "' --reference '" +
                                (dir_ / "none").string() + "' --movingai '" +
                                (dir_ / "none").string() + "' " + args + " >'" + path("stdout") +
                                "' 2>'" + path("stderr") + "'";
    const int status = std::system(command.c_str());
    if (status == -1 || !WIFEXITED(status)) return -1;
    return WEXITSTATUS(status);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string err() const {
    std::ifstream in(path("stderr"), std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  // Whether the last run's stderr is exactly one line holding `text`.
  ::testing::AssertionResult oneLineError(const std::string& text) const {
    const std::string e = err();
    if (e.find(text) == std::string::npos || e.find('\n') != e.size() - 1) {
      return ::testing::AssertionFailure() << "stderr: " << e;
    }
    return ::testing::AssertionSuccess();
  }

  fs::path dir_;
};

TEST_F(StudySampleOptionsTest, BadNumbersAreOneLineErrors) {
  const std::string repeat = "--repeat: expected a whole number in [1, 1000] (got '";
  for (const char* v : {"abc", "2.5", "0", "-1", "1e99", "nan", "3x"}) {
    SCOPED_TRACE(v);
    EXPECT_EQ(run(std::string("--repeat ") + v), 2);
    EXPECT_TRUE(oneLineError(repeat + v + "')"));
  }
  const std::string limit = "--time-limit: expected a number in [0.001, 1e+07] (got '";
  for (const char* v : {"abc", "nan", "inf", "-1", "0", "1e99", ""}) {
    SCOPED_TRACE(v);
    EXPECT_EQ(run(std::string("--time-limit '") + v + "'"), 2);
    EXPECT_TRUE(oneLineError(limit + v + "')"));
  }
}

TEST_F(StudySampleOptionsTest, BadParameterListIsAOneLineError) {
  EXPECT_EQ(run("--params low_level=sipp,bogus"), 2);
  EXPECT_TRUE(oneLineError("--params: expected KEY=VALUE, got 'bogus'"));
  EXPECT_EQ(run("--params =1"), 2);
  EXPECT_TRUE(oneLineError("--params: expected KEY=VALUE, got '=1'"));
}

TEST_F(StudySampleOptionsTest, MissingReferenceFolderIsAnError) {
  // Good options, but no study data where they point: an error, not an empty success.
  EXPECT_NE(run("--repeat 2 --time-limit 1"), 0);
  EXPECT_FALSE(err().empty());
}

}  // namespace
