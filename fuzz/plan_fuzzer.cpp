// Fuzz target: plan files (loadPlan) for a fixed two-agent instance on tests/data/open-4x4.map,
// then the validator on every plan that loads, as `mrmp validate --plan` runs them. A plan that
// loads must hold exactly the file's steps (those at a vertex), ids and times unchanged.

#include <cstdint>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "mrmp/envs/plan_io.hpp"
#include "mrmp/envs/problem.hpp"
#include "fuzz_support.hpp"
#include "mrmp/validate.hpp"

namespace {

const mrmp::Problem& problem() {
  static const auto p = std::make_unique<mrmp::Problem>(mrmp::loadMovingAiProblem(
      MRMP_SOURCE_DIR "/tests/data/open-4x4.map", MRMP_SOURCE_DIR "/tests/data/open-4x4.scen", 2,
      mrmp::GridSettings{}));
  return *p;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mrmp;
  const Instance& instance = problem().instance;
  const std::string path = fuzz::writeInput("plan.json", data, size);
  Solution plan;
  if (!fuzz::loads([&] { plan = loadPlan(instance, path); }, path)) return 0;

  fuzz::check(plan.size() == instance.size(), "one path per agent");
  const auto doc = nlohmann::json::parse(data, data + size);
  for (std::size_t a = 0; a < plan.size(); ++a) {
    std::size_t k = 0;
    for (const auto& step : doc["agents"][a]["steps"]) {
      if (step["v"].get<long long>() == -1) continue;
      fuzz::check(k < plan[a].size(), "every step at a vertex is in the plan");
      fuzz::check(step["v"].get<long long>() == (long long)plan[a][k].vertex &&
                      step["t"].get<long long>() == (long long)plan[a][k].time,
                  "ids and times as in the file");
      ++k;
    }
    fuzz::check(k == plan[a].size(), "no steps beyond the file's");
    for (const PathStep& s : plan[a]) {
      fuzz::check(s.vertex < instance.roadmap(AgentId(a)).numVertices(), "roadmap vertex ids");
      fuzz::check(s.time >= 0, "non-negative times");
    }
  }
  validateSolution(instance, plan, *problem().geometry);
  return 0;
}
