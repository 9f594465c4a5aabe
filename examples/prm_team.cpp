// A team of URDF robots on PRM roadmaps in a mesh workspace, solved by CBS and CBSw/P.
//
// Usage: prm_team [PROBLEM.yaml]   (default: examples/problems/warehouse.yaml)
//
// The problem file names the workspace (warehouse.obj), the robots (discs, a car and a wedge
// given by URDF files) and the roadmap to build for each robot type (a seeded PRM over SE(2)).
// Loading it builds the roadmaps and the conflict tables; each solver then plans on them, and
// every plan is checked against the robots' geometry, swept motions included.

#include <iomanip>
#include <iostream>

#include "mrmp/envs/problem.hpp"
#include "mrmp/error.hpp"
#include "mrmp/validate.hpp"
#include "mrmp/solvers/solver_registry.hpp"

int main(int argc, char** argv) {
  const std::string file = argc > 1 ? argv[1] : MRMP_EXAMPLES_DIR "/problems/warehouse.yaml";
  try {
    const mrmp::Problem problem = mrmp::loadProblemFile(file);
    const mrmp::Representation& rep = problem.representation;
    std::cout << problem.name << ": " << problem.instance.size() << " robots of "
              << problem.setting->types.size() << " types, roadmaps and conflict tables built in "
              << std::fixed << std::setprecision(2) << rep.roadmap_s + rep.conflict_table_s
              << " s\n";
    for (mrmp::AgentId a = 0; a < problem.instance.size(); ++a) {
      std::cout << "  " << problem.instance.agents[a].name << ": " << problem.bodies[a]->name()
                << ", roadmap of " << problem.instance.roadmap(a).numVertices() << " vertices\n";
    }
    int failures = 0;
    for (const char* name : {"cbs", "cbswp"}) {
      auto solver = mrmp::makeSolver(name);
      const mrmp::Termination termination = mrmp::Termination::after(30);
      const mrmp::SolveResult r =
          solver->solve({problem.instance, *problem.conflicts, termination, nullptr});
      std::cout << std::setw(6) << name << ": " << mrmp::toString(r.status);
      if (r.solved()) {
        mrmp::ValidationOptions vo;
        vo.edge_check = problem.edge_check;
        const auto v = mrmp::validateSolution(problem.instance, r.solution, *problem.geometry, vo);
        std::cout << ", sum of costs " << mrmp::sumOfCosts(r.solution) << " timesteps, makespan "
                  << mrmp::makespan(r.solution) << ", " << r.stats.hl_expanded
                  << " nodes expanded, " << std::setprecision(4) << r.stats.runtime_s << " s, "
                  << (v.valid ? "valid" : "INVALID: " + v.violation);
        failures += v.valid ? 0 : 1;
      } else {
        ++failures;
      }
      std::cout << "\n";
    }
    return failures == 0 ? 0 : 1;
  } catch (const mrmp::InputError& e) {
    std::cerr << "prm_team: " << e.what() << "\n";
    return 2;
  }
}
