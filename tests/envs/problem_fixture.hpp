#pragma once
// Shared by the problem tests (problem_test.cpp, problem_file_test.cpp): a scratch folder per
// test for the files a test writes, and solving a problem and checking the plan's geometry.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "mrmp/envs/problem.hpp"
#include "mrmp/solvers/solver_registry.hpp"
#include "mrmp/termination.hpp"
#include "mrmp/validate.hpp"

namespace mrmp::testing {

/// A test with a fresh folder of its own under the system temp dir (named after the suite, the
/// process and the test), removed after the test.
class ScratchFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("mrmp_" + std::string(info->test_suite_name()) + "_" + std::to_string(::getpid()) +
            "_" + info->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  /// Writes `text` to the file `name` of the folder; its path.
  std::string write(const std::string& name, const std::string& text) {
    const std::string p = (dir_ / name).string();
    std::ofstream(p) << text;
    return p;
  }

  std::filesystem::path dir_;
};

/// Solves `problem` with `solver` within 30 s and checks the plan with the validator, motions
/// checked as `edge_check` says.
inline void expectSolvedAndValid(const Problem& problem, const std::string& solver,
                                 EdgeCheck edge_check) {
  auto s = makeSolver(solver);
  const Termination term = Termination::after(30);
  const SolveResult r = s->solve({problem.instance, *problem.conflicts, term, nullptr});
  ASSERT_TRUE(r.solved()) << toString(r.status);
  ValidationOptions vo;
  vo.edge_check = edge_check;
  const ValidationResult v = validateSolution(problem.instance, r.solution, *problem.geometry, vo);
  EXPECT_TRUE(v.valid) << v.violation;
}

}  // namespace mrmp::testing
