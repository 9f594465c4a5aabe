// How to add a solver: a new class implementing mrmp::Solver.
//
// "Nearest first" is prioritized planning with a fixed order - agents closer to their goals plan
// first - built from the library's pieces: the shared space-time A*, distance tables, and
// reservations of higher-priority paths through the conflict model. To make it available to the
// CLI and the experiment runner, put the class in solvers/ and add one line to the table in
// solvers/solver_registry.cpp.

#include <algorithm>
#include <iostream>
#include <numeric>

#include "mrmp/envs/map_generator.hpp"
#include "mrmp/envs/problem.hpp"
#include "mrmp/validate.hpp"
#include "mrmp/solvers/reservation.hpp"
#include "mrmp/solvers/solver.hpp"
#include "mrmp/solvers/space_time_astar.hpp"

namespace {

class NearestFirstSolver : public mrmp::Solver {
 public:
  std::string name() const override { return "nearest-first"; }
  mrmp::ParamList params() const override { return {}; }

  mrmp::SolveResult solve(const mrmp::SolveInput& in) override {
    const auto t0 = std::chrono::steady_clock::now();
    const mrmp::Instance& inst = in.instance;
    mrmp::SolveResult result;
    std::vector<mrmp::DistanceTable> h;
    for (const mrmp::Agent& a : inst.agents) h.emplace_back(*a.roadmap, a.goal);
    std::vector<mrmp::AgentId> order(inst.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](mrmp::AgentId a, mrmp::AgentId b) {
      return h[a][inst.agents[a].start] < h[b][inst.agents[b].start];
    });
    mrmp::SpaceTimeAStar astar;
    mrmp::ConstraintTable table;
    std::vector<mrmp::Reservation> reservations;
    result.solution.resize(inst.size());
    result.status = mrmp::SolveStatus::Solved;
    for (std::size_t i = 0; i < order.size(); ++i) {
      const mrmp::AgentId a = order[i];
      table.reset(inst.agents[a].goal);
      for (std::size_t j = 0; j < i; ++j) {
        reservations.clear();
        mrmp::reservationsFor(in.conflicts, a, order[j], inst.roadmap(order[j]),
                              result.solution[order[j]], reservations);
        mrmp::addReservations(reservations, table);
      }
      mrmp::LowLevelResult r =
          astar.search(inst.roadmap(a), inst.agents[a].start, h[a], table, in.termination);
      ++result.stats.ll_searches;
      result.stats.ll_expanded += r.expanded;
      if (r.status != mrmp::LowLevelStatus::Found) {
        result.status = r.status == mrmp::LowLevelStatus::Stopped ? mrmp::SolveStatus::Timeout
                                                                  : mrmp::SolveStatus::Infeasible;
        result.solution.clear();
        break;
      }
      result.solution[a] = std::move(r.path);
    }
    result.stats.runtime_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return result;
  }
};

}  // namespace

int main() {
  mrmp::MapGenParams params;
  params.kind = mrmp::MapKind::Room;
  params.width = params.height = 17;
  params.room_size = 3;
  params.seed = 2;
  const mrmp::GridMap map = mrmp::generateMap(params);
  const mrmp::Scenario scen = mrmp::generateScenario(map, map.name() + ".map", 10, 5);
  mrmp::GridSettings settings;
  settings.resolution = 2;
  const mrmp::Problem problem =
      mrmp::buildGridProblem(mrmp::buildGridSetting(map, settings), scen, 10);

  NearestFirstSolver solver;
  const mrmp::Termination termination = mrmp::Termination::after(10);
  const mrmp::SolveResult r = solver.solve({problem.instance, *problem.conflicts, termination});
  std::cout << solver.name() << " on " << map.name()
            << " (r = 2, 10 agents): " << mrmp::toString(r.status);
  if (!r.solved()) {
    std::cout << "\n";
    return 0;  // prioritized planning is incomplete: a failed order is a legitimate outcome
  }
  const auto v = mrmp::validateSolution(problem.instance, r.solution, *problem.geometry);
  std::cout << ", sum of costs " << double(mrmp::sumOfCosts(r.solution)) / 2 << " cells, "
            << (v.valid ? "valid" : "INVALID: " + v.violation) << "\n";
  return v.valid ? 0 : 1;
}
