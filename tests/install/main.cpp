// Loads (or generates) a MovingAI map and scenario, solves it with CBS and CBSw/P at r = 2 and
// validates both plans: what a library user's first experiment does.
//
// Usage: consumer [MAP SCEN]

#include <iostream>
#include <memory>

#include <mrmp/envs/problem.hpp>
#include <mrmp/envs/map_generator.hpp>
#include <mrmp/error.hpp>
#include <mrmp/solvers/solver_registry.hpp>
#include <mrmp/validate.hpp>

int main(int argc, char** argv) {
  try {
    mrmp::GridMap map;
    mrmp::Scenario scen;
    const int agents = 6;
    if (argc == 3) {
      map = mrmp::loadMovingAiMap(argv[1]);
      scen = mrmp::loadMovingAiScenario(argv[2]);
    } else {
      mrmp::MapGenParams params;
      params.kind = mrmp::MapKind::Random;
      params.width = params.height = 16;
      params.obstacles_pct = 10;
      params.seed = 7;
      map = mrmp::generateMap(params);
      scen = mrmp::generateScenario(map, map.name() + ".map", agents, 7);
    }
    mrmp::GridSettings settings;
    settings.resolution = 2;
    auto setting = mrmp::buildGridSetting(map, settings);
    const mrmp::Problem problem = mrmp::buildGridProblem(setting, scen, agents);
    for (const char* name : {"cbs", "cbswp"}) {
      auto solver = mrmp::makeSolver(name);
      const mrmp::Termination termination = mrmp::Termination::after(30);
      const mrmp::SolveResult result =
          solver->solve({problem.instance, *problem.conflicts, termination, nullptr});
      if (!result.solved()) {
        std::cerr << name << ": " << mrmp::toString(result.status) << "\n";
        return 1;
      }
      const auto verdict = mrmp::validateSolution(problem.instance, result.solution,
                                                  *problem.geometry);
      if (!verdict.valid) {
        std::cerr << name << ": invalid plan: " << verdict.violation << "\n";
        return 1;
      }
      std::cout << name << " soc " << mrmp::sumOfCosts(result.solution) << " valid\n";
    }
    return 0;
  } catch (const mrmp::InputError& e) {
    std::cerr << "consumer: " << e.what() << "\n";
    return 2;
  }
}
