// The corpus of good and bad inputs (tests/corpus/<format>/, see tests/corpus/README.md): every
// file is read by its format's loader, and the outcome must be the one its folder's EXPECT
// manifest names: success, a ParseError or an InputError, with a one-line message that names
// the file (and the line, where the manifest gives one) and contains the manifest's text.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <ostream>
#include <set>
#include <sstream>
#include <string>
#include <typeinfo>
#include <vector>

#include "mrmp/envs/movingai.hpp"
#include "mrmp/envs/plan_io.hpp"
#include "mrmp/envs/problem.hpp"
#include "mrmp/envs/problem_file.hpp"
#include "mrmp/experiments/report_data.hpp"
#include "mrmp/error.hpp"
#include "mrmp/robots/urdf_robot.hpp"
#include "test_support.hpp"

namespace mrmp {
namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = fs::path(MRMP_SOURCE_DIR) / "tests" / "corpus";

/// The corpus folders, each read by one loader.
const std::vector<std::string> kFormats = {"map", "scen", "problem", "urdf", "plan", "results"};

/// One line of a manifest: `file kind line text`.
struct Entry {
  std::string format;
  std::string file;
  std::string kind;  ///< ok, parse_error or input_error
  int line = -1;     ///< -1: not checked; 0: the whole file (no line in the message)
  std::string text;  ///< the message must contain it (empty: not checked)
  int manifest_line = 0;
  std::string problem;  ///< why the manifest line is malformed, if it is
};

/// Names the entry in gtest's messages.
void PrintTo(const Entry& e, std::ostream* os) { *os << e.format << "/" << e.file; }

std::vector<Entry> readManifest(const std::string& format) {
  std::vector<Entry> out;
  std::ifstream in(kCorpus / format / "EXPECT");
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    Entry e;
    e.format = format;
    e.manifest_line = n;
    std::string at;
    fields >> e.file >> e.kind >> at;
    std::getline(fields >> std::ws, e.text);
    if (e.text == "-") e.text.clear();
    if (e.kind != "ok" && e.kind != "parse_error" && e.kind != "input_error") {
      e.problem = "kind must be ok, parse_error or input_error";
    } else if (e.kind != "ok" && at.empty()) {
      e.problem = "an error needs a line (or -) and a message text";
    } else if (!at.empty() && at != "-") {
      try {
        e.line = std::stoi(at);
      } catch (const std::exception&) {
        e.problem = "the line must be a number or -";
      }
    }
    out.push_back(std::move(e));
  }
  return out;
}

std::vector<Entry> allEntries() {
  std::vector<Entry> out;
  for (const std::string& format : kFormats) {
    const auto entries = readManifest(format);
    out.insert(out.end(), entries.begin(), entries.end());
  }
  return out;
}

/// The map the scenarios are checked against.
const std::shared_ptr<const ProblemSetting>& scenarioSetting() {
  static const auto s = buildGridSetting(
      loadMovingAiMap((kCorpus / "scen" / "map" / "room-8x8.map").string()), GridSettings{});
  return s;
}

/// The instance the plans are read for: the first two agents of tests/data/open-4x4.scen.
const Problem& planProblem() {
  static const auto p = std::make_unique<Problem>(
      loadMovingAiProblem((testing::dataDir() / "open-4x4.map").string(),
                          (testing::dataDir() / "open-4x4.scen").string(), 2, GridSettings{}));
  return *p;
}

/// Reads `path` as `format` does (the scenario against the corpus map, every agent).
void load(const std::string& format, const std::string& path) {
  if (format == "map") {
    loadMovingAiMap(path);
  } else if (format == "scen") {
    const Scenario scen = loadMovingAiScenario(path);
    buildGridProblem(scenarioSetting(), scen, int(scen.entries.size()));
  } else if (format == "problem") {
    loadProblemFile(path);
  } else if (format == "urdf") {
    loadUrdf(path);
  } else if (format == "plan") {
    loadPlan(planProblem().instance, path);
  } else if (format == "results") {
    loadReportData(path);
  } else {
    FAIL() << "no loader for " << format;
  }
}

/// The outcome of loading: its kind and message.
struct Outcome {
  std::string kind;
  std::string message;
};

Outcome outcome(const std::string& format, const std::string& path) {
  try {
    load(format, path);
    return {"ok", ""};
  } catch (const ParseError& e) {
    return {"parse_error", e.what()};
  } catch (const InputError& e) {
    return {"input_error", e.what()};
  } catch (const std::exception& e) {
    return {std::string("another exception (") + typeid(e).name() + ")", e.what()};
  }
}

class Corpus : public ::testing::TestWithParam<Entry> {};

TEST_P(Corpus, LoadsAsTheManifestSays) {
  const Entry& e = GetParam();
  SCOPED_TRACE("tests/corpus/" + e.format + "/EXPECT:" + std::to_string(e.manifest_line));
  ASSERT_TRUE(e.problem.empty()) << "malformed manifest line: " << e.problem;
  const std::string path = (kCorpus / e.format / e.file).string();
  ASSERT_TRUE(fs::is_regular_file(path)) << "no corpus file " << path;

  const Outcome got = outcome(e.format, path);
  ASSERT_EQ(got.kind, e.kind) << got.message;
  if (e.kind == "ok") return;
  EXPECT_EQ(got.message.find('\n'), std::string::npos) << "not one line: " << got.message;
  EXPECT_NE(got.message.find(path), std::string::npos) << "does not name the file: " << got.message;
  if (e.line > 0) {
    const std::string at = path + ":" + std::to_string(e.line) + ": ";
    EXPECT_EQ(got.message.rfind(at, 0), 0u) << "does not start with " << at << ": " << got.message;
  } else if (e.line == 0) {
    EXPECT_EQ(got.message.rfind(path + ": ", 0), 0u)
        << "does not start with the file (and no line): " << got.message;
  }
  EXPECT_NE(got.message.find(e.text), std::string::npos)
      << "does not contain '" << e.text << "': " << got.message;
}

std::string testName(const ::testing::TestParamInfo<Entry>& info) {
  std::string name = info.param.format + "_" + info.param.file;
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name + "_" + std::to_string(info.index);
}

INSTANTIATE_TEST_SUITE_P(Manifest, Corpus, ::testing::ValuesIn(allEntries()), testName);

// Every corpus file has exactly one manifest line and every manifest line a file.
TEST(CorpusManifest, NamesEveryFileOnce) {
  for (const std::string& format : kFormats) {
    SCOPED_TRACE(format);
    const fs::path dir = kCorpus / format;
    ASSERT_TRUE(fs::is_regular_file(dir / "EXPECT"));
    std::set<std::string> files;
    for (const auto& f : fs::directory_iterator(dir)) {
      if (f.is_regular_file() && f.path().filename() != "EXPECT") {
        files.insert(f.path().filename().string());
      }
    }
    std::map<std::string, int> listed;
    for (const Entry& e : readManifest(format)) ++listed[e.file];
    for (const std::string& f : files) EXPECT_EQ(listed[f], 1) << f;
    for (const auto& [f, count] : listed) EXPECT_TRUE(files.count(f)) << "listed, missing: " << f;
  }
}

}  // namespace
}  // namespace mrmp
