// Runs the built `mrmp topology` and checks its output, files and errors.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"

namespace mrmp {
namespace {

using TopologyCli = testing::CliTest;

std::string data(const std::string& name) {
  return "'" + (testing::dataDir() / name).string() + "'";
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST_F(TopologyCli, JsonOfAnOpenMap) {
  ASSERT_EQ(run("topology --map " + data("open-4x4.map") + " --json"), 0) << err();
  const auto j = nlohmann::json::parse(out());
  EXPECT_EQ(j["class"], "open");
  EXPECT_EQ(j["vertices"], 16);
  EXPECT_EQ(j["edges"], 24);
  EXPECT_EQ(j["roadmap"], "grid");
  EXPECT_EQ(j["resolution"], 1);
  EXPECT_TRUE(j["exact"].get<bool>());
  EXPECT_GT(j["bc_variance"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(j["free_fraction"].get<double>(), 1.0);
  for (const char* key :
       {"bc_norm_variance", "bc_cv", "roughness", "high_share", "high_chains", "high_peaks",
        "low_regions", "largest_low_region_cells", "large_low_regions", "evidence"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_TRUE(err().empty()) << err();
}

TEST_F(TopologyCli, TextNamesTheClassAndTheEvidence) {
  ASSERT_EQ(run("generate map --kind room --width 32 --height 32 --room-size 7 --seed 2 --out '" +
                path("room.map") + "'"),
            0)
      << err();
  ASSERT_EQ(run("topology --map '" + path("room.map") + "'"), 0) << err();
  const std::string text = out();
  EXPECT_NE(text.find("class          narrow\n"), std::string::npos) << text;
  EXPECT_NE(text.find("high BC"), std::string::npos) << text;
  EXPECT_NE(text.find("low BC"), std::string::npos) << text;
  EXPECT_NE(text.find("-> narrow"), std::string::npos) << text;
  ASSERT_EQ(run("topology --map '" + path("room.map") + "' --json"), 0) << err();
  EXPECT_EQ(nlohmann::json::parse(out())["class"], "narrow");
}

TEST_F(TopologyCli, ValuesAreRawBetweennessAtWorkspaceCoordinates) {
  // A corridor of 6 cells is a path: vertex i lies between i * (5 - i) pairs.
  ASSERT_EQ(run("topology --map " + data("corridor-1x6.map") + " --values '" + path("v.csv") + "'"),
            0)
      << err();
  const std::vector<std::string> rows = lines(slurp(path("v.csv")));
  ASSERT_EQ(rows.size(), 7u);
  EXPECT_EQ(rows[0], "x,y,bc");
  const char* expected[] = {"0.5,0.5,0", "1.5,0.5,4", "2.5,0.5,6",
                            "3.5,0.5,6", "4.5,0.5,4", "5.5,0.5,0"};
  for (int i = 0; i < 6; ++i) EXPECT_EQ(rows[i + 1], expected[i]);
  // At r = 2 the lattice points sit at quarter cells.
  ASSERT_EQ(
      run("topology --map " + data("open-4x4.map") + " -r 2 --values '" + path("v2.csv") + "'"), 0)
      << err();
  const std::vector<std::string> rows2 = lines(slurp(path("v2.csv")));
  EXPECT_EQ(rows2.size(), 1u + 49u);
  EXPECT_EQ(rows2[1].rfind("0.5,0.5,", 0), 0u) << rows2[1];
  EXPECT_EQ(rows2[2].rfind("1,0.5,", 0), 0u) << rows2[2];
}

TEST_F(TopologyCli, HeatmapAtAnyResolution) {
  for (int r : {1, 3}) {
    const std::string file = path("h" + std::to_string(r) + ".svg");
    ASSERT_EQ(run("topology --map " + data("blocked.map") + " -r " + std::to_string(r) +
                  " --image '" + file + "'"),
              0)
        << err();
    const std::string svg = slurp(file);
    EXPECT_EQ(svg.rfind("<svg ", 0), 0u) << svg.substr(0, 80);
    EXPECT_NE(svg.find("</svg>"), std::string::npos);
    EXPECT_NE(svg.find("fill=\"#000000\""), std::string::npos) << "obstacles black";
    EXPECT_NE(svg.find("viewBox=\"0 0 5 5\""), std::string::npos) << svg.substr(0, 300);
  }
}

TEST_F(TopologyCli, HeatmapTitleEscapesTheMapName) {
  const std::string map = path("a&b<c>.map");
  {
    std::ofstream out(map);
    out << slurp((testing::dataDir() / "blocked.map").string());
  }
  const std::string file = path("named.svg");
  ASSERT_EQ(run("topology --map '" + map + "' --image '" + file + "'"), 0) << err();
  const std::string svg = slurp(file);
  EXPECT_NE(svg.find("<title>a&amp;b&lt;c&gt;: betweenness"), std::string::npos)
      << svg.substr(0, 400);
  EXPECT_EQ(svg.find("a&b"), std::string::npos);
}

TEST_F(TopologyCli, ProblemFileUsesTheFirstRobotTypesRoadmap) {
  const std::string problem =
      "'" + std::string(MRMP_SOURCE_DIR) + "/examples/problems/open-lattice.yaml'";
  ASSERT_EQ(run("topology --problem " + problem + " --json --image '" + path("p.svg") + "'"), 0)
      << err();
  const auto j = nlohmann::json::parse(out());
  EXPECT_EQ(j["roadmap"], "lattice");
  EXPECT_EQ(j["vertices"], 121);
  EXPECT_EQ(j["class"], "open");
  EXPECT_TRUE(j["free_fraction"].is_null());
  EXPECT_NE(slurp(path("p.svg")).find("<path fill="), std::string::npos);
}

TEST_F(TopologyCli, SamplesAreDeterministicPerSeed) {
  const std::string base = "topology --map " + data("open-4x4.map") + " --json --samples 5";
  ASSERT_EQ(run(base + " --seed 3"), 0) << err();
  const auto a = nlohmann::json::parse(out());
  EXPECT_FALSE(a["exact"].get<bool>());
  EXPECT_EQ(a["sources"], 5);
  ASSERT_EQ(run(base + " --seed 3"), 0) << err();
  const auto b = nlohmann::json::parse(out());
  EXPECT_EQ(a["bc_variance"], b["bc_variance"]);
  ASSERT_EQ(run(base + " --seed 4 --threads 1"), 0) << err();
  EXPECT_NE(nlohmann::json::parse(out())["bc_variance"], a["bc_variance"]);
  ASSERT_EQ(run("topology --map " + data("open-4x4.map") + " --json --samples 99"), 0) << err();
  EXPECT_TRUE(nlohmann::json::parse(out())["exact"].get<bool>());
}

TEST_F(TopologyCli, BadInputIsOneLineAndExitCode2) {
  // `mrmp <args>` fails with exit code 2 and one line on stderr containing `what`.
  auto expectBadInput = [this](const std::string& args, const std::string& what) {
    const int code = run(args);
    const std::string e = err();
    EXPECT_EQ(code, 2) << args << ": " << e;
    EXPECT_EQ(std::count(e.begin(), e.end(), '\n'), 1) << e;
    EXPECT_NE(e.find(what), std::string::npos) << e;
  };
  const std::string map = " --map " + data("open-4x4.map");
  expectBadInput("topology" + map + " --samples 0", "--samples");
  expectBadInput("topology" + map + " --samples -4", "--samples");
  expectBadInput("topology" + map + " --threads 0", "--threads");
  expectBadInput("topology" + map + " -r 0", "--resolution");
  expectBadInput("topology --map '" + path("missing.map") + "'", "missing.map");
  expectBadInput("topology", "give --map FILE or --problem FILE");
  expectBadInput("topology" + map + " --problem " + data("open-4x4.map"), "one of them");
  const std::string problem =
      "'" + std::string(MRMP_SOURCE_DIR) + "/examples/problems/open-lattice.yaml'";
  expectBadInput("topology --problem " + problem + " -r 2", "--resolution is for --map");
  expectBadInput("topology --map " + data("bad-header.map"), "bad-header.map:3");
  expectBadInput("topology" + map + " --values '" + path("no/such/dir/v.csv") + "'",
                 "v.csv: cannot write");
  expectBadInput("topology" + map + " --image '" + path("no/such/dir/h.svg") + "'",
                 "h.svg: cannot write");
  expectBadInput("topology --problem " + data("open-4x4.map"), "open-4x4.map");
  expectBadInput("topology" + map + " --image '" + path("h.png") + "'", "FILE.svg");
}

}  // namespace
}  // namespace mrmp
