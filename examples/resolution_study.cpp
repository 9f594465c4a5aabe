// A resolution study: one MovingAI map at r = 1, 2, 4, CBS and CBSw/P, a small table.
//
// Usage: resolution_study [MAP SCEN AGENTS]
//
// Without arguments it generates a 20x20 random map with 10% obstacles and a scenario (the same
// files for every run). Roadmaps are built once per resolution and shared by both solvers.

#include <iomanip>
#include <iostream>

#include "mrmp/envs/map_generator.hpp"
#include "mrmp/envs/problem.hpp"
#include "mrmp/error.hpp"
#include "mrmp/validate.hpp"
#include "mrmp/solvers/solver_registry.hpp"

int main(int argc, char** argv) {
  try {
    mrmp::GridMap map;
    mrmp::Scenario scen;
    int agents = 8;
    if (argc == 4) {
      map = mrmp::loadMovingAiMap(argv[1]);
      scen = mrmp::loadMovingAiScenario(argv[2]);
      agents = std::stoi(argv[3]);
    } else {
      mrmp::MapGenParams params;
      params.kind = mrmp::MapKind::Random;
      params.width = params.height = 20;
      params.obstacles_pct = 10;
      params.seed = 3;
      map = mrmp::generateMap(params);
      scen = mrmp::generateScenario(map, map.name() + ".map", agents, 3);
    }
    std::cout << map.name() << ", " << agents << " agents\n"
              << "  r  vertices  solver   status     soc (cells)   time (s)  nodes\n";
    for (int r : {1, 2, 4}) {
      mrmp::GridSettings settings;
      settings.resolution = r;
      auto setting = mrmp::buildGridSetting(map, settings);
      const mrmp::Problem problem = mrmp::buildGridProblem(setting, scen, agents);
      mrmp::DistanceCache distances;  // shared by both solvers
      for (const char* name : {"cbs", "cbswp"}) {
        auto solver = mrmp::makeSolver(name);
        const mrmp::Termination termination = mrmp::Termination::after(20);
        const mrmp::SolveResult res =
            solver->solve({problem.instance, *problem.conflicts, termination, &distances});
        std::cout << std::setw(3) << r << std::setw(10) << setting->grid->roadmap->numVertices()
                  << "  " << std::left << std::setw(7) << name << "  " << std::setw(9)
                  << mrmp::toString(res.status) << std::right;
        if (res.solved()) {
          const auto v = mrmp::validateSolution(problem.instance, res.solution, *problem.geometry);
          if (!v.valid) {
            std::cout << "\ninvalid plan: " << v.violation << "\n";
            return 1;
          }
          std::cout << std::setw(12) << std::fixed << std::setprecision(1)
                    << double(mrmp::sumOfCosts(res.solution)) / r;
        } else {
          std::cout << std::setw(12) << "-";
        }
        std::cout << std::setw(12) << std::setprecision(4) << res.stats.runtime_s << std::setw(7)
                  << res.stats.hl_expanded << "\n";
      }
    }
    return 0;
  } catch (const mrmp::InputError& e) {
    std::cerr << "resolution_study: " << e.what() << "\n";
    return 2;
  }
}
