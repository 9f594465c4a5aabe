#pragma once
// Internals shared by the problem builders (envs/problem_*.cpp).

#include <string>
#include <vector>

#include "mrmp/envs/problem.hpp"

namespace mrmp::detail {

/// ParseError naming the spec's file and `line`, or InputError for a spec not read from a file.
[[noreturn]] void specError(const ProblemSpec& spec, int line, const std::string& what);

/// "file:line: " of an agent read from a file, else "".
std::string agentWhere(const AgentSpec& agent);

/// InputError "file:line: robot NAME: what".
[[noreturn]] void robotError(const AgentSpec& agent, const std::string& what);

/// The lattice vertex at configuration `c` of a lattice setting, or kNoVertex when `c` is not
/// a lattice point of `roadmap`.
VertexId latticeVertexOf(const ProblemSetting& setting, const Roadmap& roadmap,
                         const std::vector<double>& c);

/// Builds the body and roadmap of each robot type of a prm/prmstar/lattice setting whose
/// workspace is built; `members[t]` are the spec's agents of type t.
void buildRobotTypes(ProblemSetting& setting, const std::vector<std::vector<std::size_t>>& members,
                     const BuildOptions& options);

}  // namespace mrmp::detail
