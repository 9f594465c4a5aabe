#pragma once
/// \file
/// Solvers by name.

#include <memory>
#include <string>
#include <vector>

#include "mrmp/params.hpp"
#include "mrmp/solvers/solver.hpp"

namespace mrmp {

/// Names of the registered solvers, in registration order.
std::vector<std::string> solverNames();

/// One-line description of solver `name`.
std::string solverDescription(const std::string& name);

/// A new solver `name` with `params`. Throws InputError for an unknown name or parameter.
std::unique_ptr<Solver> makeSolver(const std::string& name, const ParamList& params = {});

}  // namespace mrmp
