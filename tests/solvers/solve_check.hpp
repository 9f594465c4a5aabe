#pragma once
// Running a registry solver on a test problem, and checking its plan with the validator.

#include <gtest/gtest.h>

#include <string>

#include "mrmp/envs/problem.hpp"
#include "mrmp/solvers/solver_registry.hpp"
#include "mrmp/validate.hpp"

namespace mrmp::testing {

/// The registry solver `solver` with `params` on `p`, within `seconds`.
inline SolveResult solveWith(const std::string& solver, const Problem& p, double seconds,
                             const ParamList& params = {}) {
  auto s = makeSolver(solver, params);
  Termination term = Termination::after(seconds);
  return s->solve(SolveInput{p.instance, *p.conflicts, term, nullptr});
}

/// Expects the independent validator to accept r's solution of p.
inline void expectValid(const Problem& p, const SolveResult& r) {
  const ValidationResult v = validateSolution(p.instance, r.solution, *p.geometry);
  EXPECT_TRUE(v.valid) << v.violation;
}

}  // namespace mrmp::testing
