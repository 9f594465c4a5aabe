#pragma once
// Helpers shared by the tests: where the bundled data and the study's MovingAI files are.

#include <cstdlib>
#include <filesystem>
#include <string>

namespace mrmp::testing {

/// The repository's tests/data folder.
inline std::filesystem::path dataDir() {
  return std::filesystem::path(MRMP_SOURCE_DIR) / "tests" / "data";
}

/// The built CLI.
inline std::filesystem::path cliPath() { return std::filesystem::path(MRMP_BINARY_DIR) / "mrmp"; }

/// The MovingAI benchmark folder (with maps/ and scen-random/): $MRMP_MOVINGAI_DIR, else
/// ../shared/benchmarks/movingai next to the repository. Empty when neither exists.
inline std::filesystem::path movingAiDir() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("MRMP_MOVINGAI_DIR"); env && *env) {
    if (fs::is_directory(fs::path(env) / "maps")) return fs::path(env);
  }
  const fs::path shared =
      fs::path(MRMP_SOURCE_DIR).parent_path() / "shared" / "benchmarks" / "movingai";
  if (fs::is_directory(shared / "maps")) return shared;
  return {};
}

/// The study's reference folder (paper-table2.csv...): $MRMP_REFERENCE_DIR, else
/// ../shared/reference. Empty when neither exists.
inline std::filesystem::path referenceDir() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("MRMP_REFERENCE_DIR"); env && *env) {
    if (fs::is_directory(env)) return fs::path(env);
  }
  const fs::path shared = fs::path(MRMP_SOURCE_DIR).parent_path() / "shared" / "reference";
  if (fs::is_directory(shared)) return shared;
  return {};
}

}  // namespace mrmp::testing

/// Skips the current test when the MovingAI files are not at hand.
#define MRMP_REQUIRE_MOVINGAI(dir)                                                        \
  const auto dir = ::mrmp::testing::movingAiDir();                                        \
  if (dir.empty()) {                                                                      \
    GTEST_SKIP() << "MovingAI benchmark files not found (set MRMP_MOVINGAI_DIR or place " \
                    "them at ../shared/benchmarks/movingai)";                             \
  }

/// Skips the current test when the study's reference files are not at hand.
#define MRMP_REQUIRE_REFERENCE(dir)                                                          \
  const auto dir = ::mrmp::testing::referenceDir();                                          \
  if (dir.empty()) {                                                                         \
    GTEST_SKIP() << "study reference files not found (set MRMP_REFERENCE_DIR or place them " \
                    "at ../shared/reference)";                                               \
  }
