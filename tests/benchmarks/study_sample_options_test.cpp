// benchmarks/study_sample's options: bad numbers and parameter lists are one-line errors with
// exit code 2, before any study data is read (so the test needs none).

#include <gtest/gtest.h>

#include <string>

#include "program_test.hpp"

namespace {

class StudySampleOptionsTest : public mrmp::testing::ProgramTest {
 protected:
  StudySampleOptionsTest() : ProgramTest("study_sample") {}
  /// Runs `study_sample <args>` with folders that do not exist; returns the exit code.
  int run(const std::string& args) {
    const std::string none = (dir_ / "none").string();
    return runProgram(MRMP_STUDY_SAMPLE,
                      "--reference '" + none + "' --movingai '" + none + "' " + args);
  }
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
