// Fuzz target: problem files (loadProblemFile), parsed and built. The input is written next to a
// copy of tests/corpus/problem/assets (a map, a URDF), which the seeds name as `assets/...`.
//
// Builds are bounded by a small budget (500 roadmap vertices, 5,000 edges) and a 5 s deadline: a
// problem within the budget that is not built by then is a finding. Inputs naming more than 8
// robots, absolute paths or paths into /dev, /proc or /sys are skipped: the harness keeps the
// loader inside its own folder.

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>

#include "mrmp/envs/problem.hpp"
#include "fuzz_support.hpp"

namespace {

/// Whether any scalar below `n` is a path the harness keeps the loader away from.
bool namesOutsideFile(const YAML::Node& n, int depth) {
  if (depth > 64) return false;  // the loader rejects such nesting
  if (n.IsScalar()) {
    const std::string& s = n.Scalar();
    return !s.empty() &&
           (s[0] == '/' || s.find("/dev") != std::string::npos ||
            s.find("/proc") != std::string::npos || s.find("/sys") != std::string::npos);
  }
  for (const auto& child : n) {
    if (n.IsMap()
            ? namesOutsideFile(child.first, depth + 1) || namesOutsideFile(child.second, depth + 1)
            : namesOutsideFile(child, depth + 1)) {
      return true;
    }
  }
  return false;
}

/// Whether the harness skips the input (see the file comment).
bool skipped(const std::string& text) {
  try {
    const YAML::Node doc = YAML::Load(text);
    if (!doc.IsMap()) return false;
    if (namesOutsideFile(doc, 0)) return true;
    const YAML::Node robots = doc["robots"];
    return robots && robots.IsSequence() && robots.size() > 8;
  } catch (const YAML::Exception&) {
    return false;  // the loader reports it
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mrmp;
  static const bool assets =
      (fuzz::copyAssets(MRMP_SOURCE_DIR "/tests/corpus/problem/assets", "assets"), true);
  (void)assets;
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (skipped(text)) return 0;
  const std::string path = fuzz::writeInput("problem.yaml", data, size);
  const Termination deadline = Termination::after(5);
  BuildOptions options;
  options.budget = BuildBudget::forVertices(500);
  options.termination = &deadline;
  Problem p;
  // Errors may name another file of the folder (a malformed map or URDF the problem points to).
  try {
    if (!fuzz::loads([&] { p = loadProblemFile(path, options); }, fuzz::workDir().string())) {
      return 0;
    }
  } catch (const Interrupted& e) {
    fuzz::fail(std::string("a problem within the budget took over 5 s to build: ") + e.what());
  }

  fuzz::check(p.instance.size() > 0, "at least one robot");
  fuzz::check(p.bodies.size() == p.instance.size(), "one body per robot");
  fuzz::check(p.conflicts && p.geometry, "a conflict model and a geometric model");
  const std::size_t types = p.setting->types.size();
  fuzz::check(types >= 1 && types <= p.instance.size(), "robot types");
  fuzz::check(p.representation.kind != RoadmapKind::Grid, "a roadmap kind of problem files");
  for (std::size_t a = 0; a < p.instance.size(); ++a) {
    const Agent& agent = p.instance.agents[a];
    fuzz::check(agent.roadmap && agent.start < agent.roadmap->numVertices() &&
                    agent.goal < agent.roadmap->numVertices(),
                "starts and goals are roadmap vertices");
    fuzz::check(p.bodies[a] != nullptr, "bodies");
  }
  return 0;
}
