#pragma once
// Internals of the sweep-file parser (sweep_config.cpp, sweep_problems.cpp): checked values from
// YAML nodes, every error naming the file, line and key.

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "mrmp/error.hpp"
#include "mrmp/experiments/sweep_config.hpp"
#include "mrmp/number_text.hpp"

namespace mrmp::detail {

namespace fs = std::filesystem;

/// Turns YAML nodes into checked values; every error names the file, line and key.
class SweepReader {
 public:
  SweepReader(std::string source, fs::path base_dir, const VariableLookup& variables,
              std::set<std::string>& used)
      : source_(std::move(source)), base_(std::move(base_dir)), vars_(variables), used_(used) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& key,
                         const std::string& message) const {
    const int line = node.Mark().line >= 0 ? node.Mark().line + 1 : 0;
    throw ParseError(source_, line, key + ": " + message);
  }

  /// The sweep file.
  const std::string& source() const noexcept { return source_; }

  /// A ParseError at `line` of the sweep file.
  [[noreturn]] void failAt(int line, const std::string& key, const std::string& message) const {
    throw ParseError(source_, line, key + ": " + message);
  }

  std::string text(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) fail(node, key, "expected a string");
    return node.Scalar();
  }

  long long integer(const YAML::Node& node, const std::string& key, long long lo,
                    long long hi) const {
    const std::string s = text(node, key);
    long long v = 0;
    std::size_t used = 0;
    try {
      v = std::stoll(s, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != s.size()) fail(node, key, "expected an integer, got '" + s + "'");
    if (v < lo || v > hi) {
      fail(node, key,
           "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + s);
    }
    return v;
  }

  double number(const YAML::Node& node, const std::string& key) const {
    const std::string s = text(node, key);
    const std::optional<double> v = wholeNumber(s);
    if (!v || !std::isfinite(*v)) fail(node, key, "expected a number, got '" + s + "'");
    return *v;
  }

  std::vector<YAML::Node> list(const YAML::Node& node, const std::string& key) const {
    if (!node.IsSequence() || node.size() == 0) fail(node, key, "expected a non-empty list");
    return std::vector<YAML::Node>(node.begin(), node.end());
  }

  /// The (key, value) pairs of a map node, checked against `allowed`.
  std::vector<std::pair<std::string, YAML::Node>> entries(
      const YAML::Node& node, const std::string& key,
      const std::vector<std::string>& allowed) const {
    if (!node.IsMap()) fail(node, key, "expected a map");
    std::vector<std::pair<std::string, YAML::Node>> out;
    for (const auto& kv : node) {
      const std::string name = text(kv.first, key);
      const std::string full = key.empty() ? name : key + "." + name;
      if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
        std::string known;
        for (const auto& a : allowed) known += (known.empty() ? "" : ", ") + a;
        fail(kv.first, full, "unknown key (known: " + known + ")");
      }
      for (const auto& seen : out) {
        if (seen.first == name) fail(kv.first, full, "given twice");
      }
      out.emplace_back(name, kv.second);
    }
    return out;
  }

  /// A path with ${NAME} / ${NAME:-default} expanded, resolved against the sweep file's folder.
  fs::path path(const YAML::Node& node, const std::string& key) const {
    const std::string raw = text(node, key);
    std::string out;
    for (std::size_t i = 0; i < raw.size(); ++i) {
      if (raw.compare(i, 2, "${") != 0) {
        out += raw[i];
        continue;
      }
      const std::size_t close = raw.find('}', i);
      if (close == std::string::npos) fail(node, key, "unterminated '${' in '" + raw + "'");
      const std::string body = raw.substr(i + 2, close - i - 2);
      const std::size_t dash = body.find(":-");
      const std::string name = body.substr(0, dash);
      const bool ok = !name.empty() && !std::isdigit(static_cast<unsigned char>(name[0])) &&
                      std::all_of(name.begin(), name.end(), [](char c) {
                        return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
                      });
      if (!ok) fail(node, key, "bad variable name '${" + body + "}'");
      used_.insert(name);
      const std::optional<std::string> value = vars_(name);
      if (value && !value->empty()) {
        out += *value;
      } else if (dash != std::string::npos) {
        out += body.substr(dash + 2);
      } else {
        fail(node, key, "variable ${" + name + "} is not defined");
      }
      i = close;
    }
    if (out.empty()) fail(node, key, "empty path");
    const fs::path p(out);
    return (p.is_absolute() ? p : base_ / p).lexically_normal();
  }

 private:
  std::string source_;
  fs::path base_;
  const VariableLookup& vars_;
  std::set<std::string>& used_;
};

/// Reads `problems:` (problem files and generator blocks) into `config.problems`.
void readProblems(const SweepReader& r, const YAML::Node& node, SweepConfig& config);

/// Reads `roadmaps:`: grid entries into `config.resolutions`, the others into `config.roadmaps`.
void readRoadmaps(const SweepReader& r, const YAML::Node& node, SweepConfig& config);

/// Checks every roadmap of `config.roadmaps` against every problem (lattices need R2 problems)
/// and that each kind has something to run on. `root` is the file's top-level node.
void checkProblemRoadmaps(const SweepReader& r, const YAML::Node& root, const SweepConfig& config);

}  // namespace mrmp::detail
