#include "mrmp/envs/plan_formats.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "mrmp/envs/problem.hpp"
#include "mrmp/error.hpp"
#include "mrmp/validate.hpp"
#include "mrmp/solvers/solver_registry.hpp"
#include "test_support.hpp"

namespace mrmp {
namespace {

namespace fs = std::filesystem;

/// A fresh folder for the running test, removed with it.
class PlanFormats : public ::testing::Test {
 public:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("mrmp_plan_formats_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name), std::ios::binary) << text;
    return path(name);
  }
  static std::string slurp(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }

  fs::path dir_;
};

std::string data(const std::string& name) { return (testing::dataDir() / name).string(); }

Problem openProblem(int agents, int r) {
  GridSettings settings;
  settings.resolution = r;
  return loadMovingAiProblem(data("open-4x4.map"), data("open-4x4.scen"), agents, settings);
}

Solution solve(const Problem& p) {
  Termination termination;
  termination.setTimeLimit(30);
  const SolveResult result = makeSolver("cbs")->solve({p.instance, *p.conflicts, termination});
  EXPECT_TRUE(result.solved());
  return result.solution;
}

Solution trimmed(Solution s) {
  for (Path& p : s) trimTrailingWaits(p);
  return s;
}

/// Agent 0 of open-4x4.scen from (0,0) to (3,3): along row 0, then down column 3.
Path rowThenColumn(const Problem& p) {
  Path path;
  const int cells[][2] = {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 1}, {3, 2}, {3, 3}};
  Timestep t = 0;
  for (const auto& c : cells) path.push_back({p.setting->grid->cellVertex(c[0], c[1]), t++});
  return path;
}

TEST_F(PlanFormats, RoundTripsASolvedPlanAtResolutionsOneAndTwo) {
  for (const int r : {1, 2}) {
    SCOPED_TRACE("r=" + std::to_string(r));
    const Problem p = openProblem(4, r);
    const Solution s = solve(p);
    savePathsPlan(p.instance, s, path("paths.txt"));
    PlanFileContext context{data("open-4x4.map"), "cbs", 1.5, r};
    saveVisualizerPlan(p.instance, s, context, path("vis.txt"));
    EXPECT_EQ(detectPlanFormat(path("paths.txt")), PlanFormat::Paths);
    EXPECT_EQ(detectPlanFormat(path("vis.txt")), PlanFormat::Visualizer);
    const Solution a = loadPlanFile(p.instance, path("paths.txt"), std::nullopt, context);
    const Solution b = loadPlanFile(p.instance, path("vis.txt"), std::nullopt, context);
    EXPECT_EQ(trimmed(a), trimmed(s));
    EXPECT_EQ(trimmed(b), trimmed(s));
    EXPECT_TRUE(validateSolution(p.instance, a, *p.geometry).valid);
    EXPECT_TRUE(validateSolution(p.instance, b, *p.geometry).valid);
    EXPECT_EQ(slurp(path("vis.txt")).find("resolution=") != std::string::npos, r > 1);
  }
}

TEST_F(PlanFormats, WritesTheFormatsOfCbsh2RtcAndTheVisualizer) {
  const Problem p = openProblem(1, 1);
  const Solution s = {rowThenColumn(p)};
  savePathsPlan(p.instance, s, path("paths.txt"));
  // Rows are y, columns x, each position followed by "->".
  EXPECT_EQ(slurp(path("paths.txt")),
            "Agent 0: (0,0)->(0,1)->(0,2)->(0,3)->(1,3)->(2,3)->(3,3)->\n");
  saveVisualizerPlan(p.instance, s, {"/some/folder/open-4x4.map", "cbs", 2.0, 1}, path("vis.txt"));
  EXPECT_EQ(slurp(path("vis.txt")),
            "agents=1\nmap_file=open-4x4.map\nsolver=cbs\nsolved=1\nsoc=6\nmakespan=6\n"
            "comp_time=2.000\nstarts=(0,0),\ngoals=(3,3),\nsolution=\n0:(0,0),\n1:(1,0),\n"
            "2:(2,0),\n3:(3,0),\n4:(3,1),\n5:(3,2),\n6:(3,3),\n");
  // At r = 2 the positions are lattice points: cell (x, y) is point (2x, 2y).
  const Problem p2 = openProblem(1, 2);
  const VertexId v = p2.setting->grid->cellVertex(1, 2);
  savePathsPlan(p2.instance, {{{p2.instance.agents[0].start, 0}}}, path("r2.txt"));
  EXPECT_EQ(slurp(path("r2.txt")), "Agent 0: (0,0)->\n");
  EXPECT_EQ(p2.setting->grid->roadmap->latticeX(v), 2);
  EXPECT_EQ(p2.setting->grid->roadmap->latticeY(v), 4);
}

TEST_F(PlanFormats, ReadsTheOtherToolsFilesAsTheyWriteThem) {
  const Problem p = openProblem(2, 1);
  // CBSH2-RTC without a space after the colon; mapf-visualizer's own demo files have no header
  // and may carry orientations.
  const Solution a = loadPathsPlan(
      p.instance, write("a.txt", "Agent 1:(0,3)->(1,3)->\r\n\nAgent 0: (0,0) -> (0,1)\n"));
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0].size(), 2u);
  EXPECT_EQ(a[1][1].vertex, p.setting->grid->cellVertex(3, 1));
  const Solution b = loadVisualizerPlan(
      p.instance, write("b.txt", "0:(0,0,X_PLUS),(3,0,Y_MINUS),\n1:(1,0),(3,1)\n"));
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b[0][1].vertex, p.setting->grid->cellVertex(1, 0));
  EXPECT_EQ(b[1][1].time, 1);
}

struct Bad {
  const char* name;
  std::string text;
  int line;
  const char* message;
};

void expectErrors(const Instance& instance, const std::vector<Bad>& cases, PlanFormat format,
                  const PlanFileContext& context, const PlanFormats& t) {
  for (const Bad& c : cases) {
    const std::string file = t.write(std::string(c.name) + ".txt", c.text);
    try {
      loadPlanFile(instance, file, format, context);
      ADD_FAILURE() << c.name << ": no error";
    } catch (const ParseError& e) {
      EXPECT_EQ(e.file(), file) << c.name;
      EXPECT_EQ(e.line(), c.line) << c.name << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos)
          << c.name << ": " << e.what();
    }
  }
}

TEST_F(PlanFormats, MalformedPathsFilesNameTheLine) {
  const Problem p = openProblem(2, 1);
  const std::string one = "Agent 1: (0,3)->\n";
  expectErrors(p.instance,
               {
                   {"word", "Agnt 0: (0,0)->\n", 1, "expected 'Agent <id>:"},
                   {"colon", one + "Agent 0 (0,0)->\n", 2, "':' after 'Agent 0'"},
                   {"id", "Agent 2: (0,0)->\n", 1, "agent 2 is not one of the instance's 2"},
                   {"twice", one + "Agent 0: (0,0)->\nAgent 1: (0,3)->\n", 3,
                    "second line for agent 1 (the first is line 1)"},
                   {"missing", one, 0, "no line for agent 0"},
                   {"negative", one + "Agent 0: (0,-1)->\n", 2, "expected column"},
                   {"arrow", one + "Agent 0: (0,0)(0,1)\n", 2, "expected '->'"},
                   {"off", one + "Agent 0: (0,0)->(4,0)->\n", 2, "(4,0) is off the grid (4 rows"},
                   {"empty", one + "Agent 0:\n", 2, "agent 0 has no positions"},
                   {"huge", one + "Agent 0: (0,12345678901)->\n", 2, "too large"},
               },
               PlanFormat::Paths, {}, *this);
}

TEST_F(PlanFormats, MalformedVisualizerFilesNameTheLine) {
  const Problem p = openProblem(2, 1);
  const std::string steps = "0:(0,0),(3,0),\n1:(1,0),(3,1),\n";
  const PlanFileContext context{"maps/open-4x4.map", "", 0, 1};
  expectErrors(p.instance,
               {
                   {"agents", "agents=3\n" + steps, 1, "agents=3, the instance has 2 agents"},
                   {"solved", "agents=2\nsolved=0\n" + steps, 2, "solved=0"},
                   {"map", "map_file=room-8x8.map\n" + steps, 1, "names another map"},
                   {"resolution", "resolution=2\n" + steps, 1, "resolution=2"},
                   {"starts", "starts=(0,0),(3,1),\n" + steps, 1,
                    "starts=: agent 1 is at (3,1), the instance's start is (3,0)"},
                   {"goals", "goals=(3,3),\n" + steps, 1, "goals= lists 1 positions"},
                   {"order", "solution=\n1:(0,0),(3,0),\n", 2, "timestep 1 where 0"},
                   {"few", "0:(0,0),\n", 1, "timestep 0 has 1 positions, the instance has 2"},
                   {"many", "0:(0,0),(3,0),(1,1),\n", 1, "more positions"},
                   {"off", "0:(0,0),(3,4),\n", 1, "agent 1: (3,4) is off the grid"},
                   {"junk", steps + "hello\n", 3, "expected '<timestep>:(x,y)"},
                   {"none", "agents=2\nsolution=\n", 0, "no timestep lines"},
               },
               PlanFormat::Visualizer, context, *this);
}

TEST_F(PlanFormats, BlockedCellsAreNotVertices) {
  write("wall.map", "type octile\nheight 3\nwidth 3\nmap\n...\n.@.\n...\n");
  write("wall.scen", "version 1\n0\twall.map\t3\t3\t0\t0\t2\t2\t2.8\n");
  const Problem p = loadMovingAiProblem(path("wall.map"), path("wall.scen"), 1, GridSettings{});
  expectErrors(p.instance, {{"blocked", "Agent 0: (0,0)->(1,1)->\n", 1, "not a roadmap vertex"}},
               PlanFormat::Paths, {}, *this);
}

TEST_F(PlanFormats, DetectsTheFormatOrNamesTheLine) {
  EXPECT_EQ(detectPlanFormat(write("j", "\n  {\"agents\": []}")), PlanFormat::Json);
  EXPECT_EQ(detectPlanFormat(write("p", "Agent 0: (0,0)->\n")), PlanFormat::Paths);
  EXPECT_EQ(detectPlanFormat(write("v", "agents=2\n")), PlanFormat::Visualizer);
  EXPECT_EQ(detectPlanFormat(write("w", "0:(1,1),\n")), PlanFormat::Visualizer);
  try {
    detectPlanFormat(write("x", "\nhello world\n"));
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(std::string(e.what()).find("unknown plan format"), std::string::npos);
  }
  EXPECT_THROW(detectPlanFormat(write("e", "\n\n")), ParseError);
  EXPECT_THROW(detectPlanFormat(path("missing")), ParseError);
  EXPECT_EQ(parsePlanFormat("visualizer"), PlanFormat::Visualizer);
  EXPECT_THROW(parsePlanFormat("yaml"), InputError);
}

TEST_F(PlanFormats, RoadmapsThatAreNotGridsAreRefused) {
  RoadmapBuilder b(ConfigSpace::R2);
  const double c0[] = {0, 0}, c1[] = {1, 0};
  b.addVertex(c0);
  b.addVertex(c1);
  b.addEdge(0, 1, 2);
  Instance instance;
  instance.agents.push_back({std::make_shared<const Roadmap>(std::move(b).build()), 0, 1, ""});
  const Solution s = {{{0, 0}, {1, 2}}};
  EXPECT_THROW(savePathsPlan(instance, s, path("p.txt")), InputError);
  EXPECT_THROW(saveVisualizerPlan(instance, s, {}, path("v.txt")), InputError);
  try {
    loadPathsPlan(instance, write("p.txt", "Agent 0: (0,0)->\n"));
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("grid roadmaps"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mrmp
