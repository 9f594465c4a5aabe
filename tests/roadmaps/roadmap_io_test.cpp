#include "mrmp/roadmaps/roadmap_io.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "mrmp/error.hpp"
#include "mrmp/grid_map.hpp"
#include "mrmp/roadmaps/hybrid_grid_roadmap.hpp"
#include "mrmp/roadmaps/prm_roadmap.hpp"
#include "test_support.hpp"

namespace mrmp {
namespace {

namespace fs = std::filesystem;

// A fresh file path for the running test, under the build tree.
std::string tempPath(const std::string& suffix) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(MRMP_BINARY_DIR) / "roadmaps_io_test_tmp";
  fs::create_directories(dir);
  const fs::path p = dir / (std::string(info->test_suite_name()) + "." + info->name() + suffix);
  fs::remove(p);
  return p.string();
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

void expectIdentical(const Roadmap& a, const Roadmap& b) {
  ASSERT_EQ(a.space(), b.space());
  ASSERT_EQ(a.dimension(), b.dimension());
  ASSERT_EQ(a.numVertices(), b.numVertices());
  ASSERT_EQ(a.numEdges(), b.numEdges());
  EXPECT_EQ(a.unitDurations(), b.unitDurations());
  EXPECT_EQ(a.maxDuration(), b.maxDuration());
  for (VertexId v = 0; v < a.numVertices(); ++v) {
    ASSERT_EQ(std::memcmp(a.config(v), b.config(v), sizeof(double) * a.dimension()), 0) << v;
  }
  for (EdgeId e = 0; e < a.numEdges(); ++e) {
    ASSERT_EQ(a.source(e), b.source(e));
    ASSERT_EQ(a.target(e), b.target(e));
    ASSERT_EQ(a.duration(e), b.duration(e));
  }
  ASSERT_EQ(a.lattice().has_value(), b.lattice().has_value());
  if (a.lattice()) {
    EXPECT_EQ(a.lattice()->width, b.lattice()->width);
    EXPECT_EQ(a.lattice()->height, b.lattice()->height);
    EXPECT_EQ(a.lattice()->origin_x, b.lattice()->origin_x);
    EXPECT_EQ(a.lattice()->origin_y, b.lattice()->origin_y);
    EXPECT_EQ(a.lattice()->spacing, b.lattice()->spacing);
    for (VertexId v = 0; v < a.numVertices(); ++v) {
      ASSERT_EQ(a.latticeX(v), b.latticeX(v));
      ASSERT_EQ(a.latticeY(v), b.latticeY(v));
    }
  }
}

// Saving `g` to `path` with `save` and reading it back with `load` gives the same roadmap, and
// saving that again gives the same bytes. Returns the roadmap read back.
Roadmap roundTrip(const Roadmap& g, const std::string& path,
                  void (*save)(const Roadmap&, const std::string&),
                  Roadmap (*load)(const std::string&)) {
  save(g, path);
  Roadmap back = load(path);
  expectIdentical(g, back);
  save(back, path + "2");
  EXPECT_EQ(readFile(path), readFile(path + "2"));
  return back;
}

Roadmap se2Prm() {
  const StateValidity valid = [](const double* c) { return std::hypot(c[0] - 5, c[1] - 5) > 1.5; };
  const MotionValidity motion = [](const double*, const double*) { return true; };
  PrmParams p;
  p.vertices = 120;
  p.seed = 77;
  EdgeTiming timing;
  timing.speed = 0.4;
  timing.angular_speed = 0.3;
  return buildPrmRoadmap(ConfigSpace::SE2, {0.0, 10.0, 0.0, 10.0}, valid, motion, p, timing);
}

HybridGridRoadmap hybridRoadmap() {
  GridMap map(9, 6);
  map.setBlocked(2, 1);
  map.setBlocked(2, 2);
  map.setBlocked(6, 3);
  map.setBlocked(0, 5);
  HybridGridParams hp;
  hp.resolution = 3;
  return buildHybridGridRoadmap(map, hp);
}

TEST(RoadmapIo, PrmRoundTripIsExact) {
  const Roadmap g = se2Prm();
  ASSERT_FALSE(g.unitDurations());
  ASSERT_GT(g.maxDuration(), 2);
  const Roadmap h = roundTrip(g, tempPath(".roadmap"), saveRoadmap, loadRoadmap);
  EXPECT_FALSE(h.lattice().has_value());
}

TEST(RoadmapIo, LatticeRoundTripKeepsLatticeLookups) {
  const HybridGridRoadmap hybrid = hybridRoadmap();
  const Roadmap& g = *hybrid.roadmap;
  const std::string path = tempPath(".roadmap");
  saveRoadmap(g, path);
  const Roadmap h = loadRoadmap(path);
  expectIdentical(g, h);
  ASSERT_TRUE(h.lattice().has_value());
  EXPECT_TRUE(h.unitDurations());
  for (int iy = -1; iy <= g.lattice()->height; ++iy) {
    for (int ix = -1; ix <= g.lattice()->width; ++ix) {
      ASSERT_EQ(h.latticeVertex(ix, iy), g.latticeVertex(ix, iy)) << ix << "," << iy;
    }
  }
  EXPECT_EQ(h.latticeVertex(3, 0), g.latticeVertex(3, 0));
  EXPECT_NE(h.latticeVertex(0, 0), kNoVertex);
}

TEST(RoadmapIo, EmptyAndHandWrittenRoadmapsLoad) {
  const std::string path = tempPath(".roadmap");
  saveRoadmap(Roadmap(), path);
  EXPECT_EQ(loadRoadmap(path).numVertices(), 0u);

  writeFile(path,
            "mrmp-roadmap 1\r\nspace R2 2\r\nvertices 3\r\nedges 2\r\nlattice none\r\n"
            "v 0 0\r\nv 1.5 -2e-3\r\nv 0.1 0.2\r\ne 1 0 4\r\ne 1 2 1\r\n\r\n");
  const Roadmap g = loadRoadmap(path);
  ASSERT_EQ(g.numVertices(), 3u);
  EXPECT_EQ(g.numEdges(), 4u);
  EXPECT_EQ(g.config(1)[1], -2e-3);
  EXPECT_EQ(g.duration(g.findEdge(0, 1)), 4);
  EXPECT_EQ(g.duration(g.findEdge(2, 1)), 1);
}

// A malformed file: its text, the line its error names and a part of the message.
struct Malformed {
  const char* name;
  std::string text;
  int line;
  const char* message;
};

// Every case, written to a file of its own (named after the case, then `suffix`) and read with
// `load(path)`, throws a ParseError naming that file, the case's line and its message.
template <class Load>
void expectParseErrors(const std::vector<Malformed>& cases, const std::string& suffix, Load load) {
  for (const Malformed& c : cases) {
    const std::string path = tempPath(std::string(".") + c.name + suffix);
    writeFile(path, c.text);
    try {
      load(path);
      ADD_FAILURE() << c.name << ": expected ParseError";
    } catch (const ParseError& e) {
      EXPECT_EQ(e.line(), c.line) << c.name << ": " << e.what();
      EXPECT_EQ(e.file(), path);
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos)
          << c.name << ": " << e.what();
    }
  }
}

const std::string kHead = "mrmp-roadmap 1\nspace R2 2\n";
const std::string kTwo = kHead + "vertices 2\nedges 1\nlattice none\nv 0 0\nv 1 1\n";

TEST(RoadmapIo, MalformedFilesNameTheLine) {
  const std::vector<Malformed> cases = {
      {"header", "hello 1\n", 1, "not an mrmp roadmap"},
      {"version", "mrmp-roadmap 2\n", 1, "version"},
      {"space", "mrmp-roadmap 1\nspace R3 2\n", 2, "unknown configuration space"},
      {"dimension", "mrmp-roadmap 1\nspace SE2 2\n", 2, "does not match"},
      {"count", kHead + "vertices -1\n", 3, "out of range"},
      {"count word", kHead + "vertices many\n", 3, "bad vertex count"},
      {"missing edges", kHead + "vertices 1\nlattice none\n", 4, "edges <count>"},
      {"lattice", kHead + "vertices 0\nedges 0\nlattice 3 3 0 0\n", 5, "lattice"},
      {"spacing", kHead + "vertices 0\nedges 0\nlattice 3 3 0 0 0\n", 5, "spacing"},
      {"number", kHead + "vertices 1\nedges 0\nlattice none\nv 1.0 abc\n", 6, "bad coordinate"},
      {"trailing junk", kHead + "vertices 1\nedges 0\nlattice none\nv 1.0 2x\n", 6, "bad"},
      {"not finite", kHead + "vertices 1\nedges 0\nlattice none\nv 1.0 nan\n", 6, "finite"},
      {"fields", kHead + "vertices 1\nedges 0\nlattice none\nv 1 2 3\n", 6, "v <x> <y>"},
      {"truncated vertices", kHead + "vertices 3\nedges 0\nlattice none\nv 0 0\nv 1 1\n", 8,
       "unexpected end of file"},
      {"unknown vertex", kTwo + "e 0 2 1\n", 8, "out of range"},
      {"truncated edges", kTwo, 8, "unexpected end of file"},
      {"self-loop", kTwo + "e 1 1 1\n", 8, "self-loop"},
      {"zero duration", kTwo + "e 0 1 0\n", 8, "duration"},
      {"long duration", kTwo + "e 0 1 70000\n", 8, "duration"},
      {"duplicate", kHead + "vertices 2\nedges 2\nlattice none\nv 0 0\nv 1 1\ne 0 1 1\ne 1 0 2\n",
       9, "duplicate edge"},
      {"extra", kTwo + "e 0 1 1\nv 2 2\n", 9, "unexpected content"},
      {"lattice order", kHead + "vertices 2\nedges 0\nlattice 3 3 0 0 1\nv 1 0 1 0\nv 0 0 0 0\n", 7,
       "row-major"},
      {"lattice range", kHead + "vertices 1\nedges 0\nlattice 3 3 0 0 1\nv 1 0 3 0\n", 6,
       "lattice column"},
  };
  expectParseErrors(cases, "", [](const std::string& path) { loadRoadmap(path); });
}

TEST(RoadmapIo, MissingOrEmptyFileIsLineZero) {
  const std::string path = tempPath(".roadmap");
  try {
    loadRoadmap(path);
    FAIL() << "expected ParseError";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), 0);
  }
  writeFile(path, "");
  try {
    loadRoadmap(path);
    FAIL() << "expected ParseError";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), 0);
    EXPECT_NE(std::string(e.what()).find("empty"), std::string::npos);
  }
}

TEST(RoadmapIo, UnwritablePathsAreInputErrors) {
  const std::string path = tempPath("") + "/no/such/dir/out.roadmap";
  EXPECT_THROW(saveRoadmap(se2Prm(), path), InputError);
  EXPECT_THROW(exportGraphMl(se2Prm(), path), InputError);
}

// Minimal XML well-formedness: balanced, properly nested tags with quoted attributes.
bool wellFormedXml(const std::string& xml, std::string& root) {
  std::vector<std::string> stack;
  std::size_t i = 0;
  bool seen_root = false;
  while ((i = xml.find('<', i)) != std::string::npos) {
    const std::size_t end = xml.find('>', i);
    if (end == std::string::npos) return false;
    const std::string tag = xml.substr(i + 1, end - i - 1);
    i = end + 1;
    if (tag.empty()) return false;
    if (std::count(tag.begin(), tag.end(), '"') % 2 != 0) return false;
    if (tag[0] == '?') {
      if (seen_root || tag.back() != '?') return false;
      continue;
    }
    if (tag[0] == '/') {
      if (stack.empty() || stack.back() != tag.substr(1)) return false;
      stack.pop_back();
      continue;
    }
    const std::string name = tag.substr(0, tag.find_first_of(" /"));
    if (stack.empty()) {
      if (seen_root) return false;
      seen_root = true;
      root = name;
    }
    if (tag.back() != '/') stack.push_back(name);
  }
  return seen_root && stack.empty();
}

std::size_t countOf(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t i = text.find(what); i != std::string::npos; i = text.find(what, i + 1)) ++n;
  return n;
}

void checkGraphMl(const Roadmap& g, const std::string& path) {
  exportGraphMl(g, path);
  const std::string xml = readFile(path);
  std::string root;
  ASSERT_TRUE(wellFormedXml(xml, root));
  EXPECT_EQ(root, "graphml");
  EXPECT_NE(xml.find("edgedefault=\"undirected\""), std::string::npos);
  EXPECT_EQ(countOf(xml, "<node "), g.numVertices());
  EXPECT_EQ(countOf(xml, "<edge "), g.numEdges() / 2);
  EXPECT_EQ(countOf(xml, "<data key=\"yaw\">"),
            g.space() == ConfigSpace::SE2 ? g.numVertices() : 0);
  EXPECT_EQ(countOf(xml, "<data key=\"duration\">"), g.numEdges() / 2);
  // Each undirected edge exactly once.
  std::set<std::pair<long, long>> edges;
  for (std::size_t i = xml.find("<edge "); i != std::string::npos; i = xml.find("<edge ", i + 1)) {
    long u = -1, v = -1;
    ASSERT_EQ(std::sscanf(xml.c_str() + i, "<edge source=\"n%ld\" target=\"n%ld\"", &u, &v), 2);
    ASSERT_NE(g.findEdge(VertexId(u), VertexId(v)), kNoEdge);
    EXPECT_TRUE(edges.emplace(std::min(u, v), std::max(u, v)).second) << u << " " << v;
  }
  EXPECT_EQ(edges.size(), g.numEdges() / 2);
}

TEST(RoadmapIo, GraphMlIsWellFormedWithEachEdgeOnce) {
  checkGraphMl(se2Prm(), tempPath(".se2.graphml"));
  checkGraphMl(*hybridRoadmap().roadmap, tempPath(".lattice.graphml"));
}

}  // namespace
}  // namespace mrmp

namespace mrmp {
namespace {

TEST(RoadmapIo, GraphMlRoundTripIsExact) {
  // An SE2 PRM with multi-timestep edges, and a lattice roadmap with its lattice lookups.
  const Roadmap prm = se2Prm();
  const Roadmap prm_back = roundTrip(prm, tempPath(".se2.graphml"), exportGraphMl, loadGraphMl);
  EXPECT_FALSE(prm_back.lattice().has_value());

  const HybridGridRoadmap hybrid = hybridRoadmap();
  const std::string b = tempPath(".lattice.graphml");
  exportGraphMl(*hybrid.roadmap, b);
  const Roadmap grid = loadRoadmapFile(b);
  expectIdentical(*hybrid.roadmap, grid);
  ASSERT_TRUE(grid.lattice().has_value());
  for (int iy = 0; iy < grid.lattice()->height; ++iy) {
    for (int ix = 0; ix < grid.lattice()->width; ++ix) {
      ASSERT_EQ(grid.latticeVertex(ix, iy), hybrid.roadmap->latticeVertex(ix, iy));
    }
  }
  // The text format and GraphML give the same roadmap.
  const std::string c = tempPath(".roadmap");
  saveRoadmap(grid, c);
  expectIdentical(loadRoadmapFile(c), grid);
  EXPECT_EQ(loadGraphMl(b).numEdges(), hybrid.roadmap->numEdges());
}

TEST(RoadmapIo, GraphMlOfOtherToolsLoads) {
  // networkx-style key ids, attribute order, comments, CDATA, entities, a default duration and
  // data this reader does not know (labels, yFiles graphics) are all fine.
  const std::string path = tempPath(".graphml");
  writeFile(path,
            "\xEF\xBB\xBF<?xml version='1.0' encoding='utf-8'?>\n"
            "<!-- written by hand -->\n"
            "<graphml xmlns=\"http://graphml.graphdrawing.org/xmlns\" "
            "xmlns:y=\"http://www.yworks.com/xml/graphml\">\n"
            "<key attr.type=\"double\" attr.name=\"x\" for=\"node\" id=\"d0\"/>\n"
            "<key attr.type=\"double\" attr.name=\"y\" for=\"node\" id=\"d1\"/>\n"
            "<key attr.type=\"string\" attr.name=\"label\" for=\"node\" id=\"d2\"/>\n"
            "<key id=\"d3\" for=\"edge\" attr.name=\"duration\" attr.type=\"int\">"
            "<default>3</default></key>\n"
            "<key id=\"g\" for=\"node\" yfiles.type=\"nodegraphics\"/>\n"
            "<graph edgedefault='undirected'>\n"
            "  <node id=\"a\"><data key=\"d0\">0.5</data><data key=\"d1\"><![CDATA[1.25]]></data>"
            "<data key=\"d2\">A &amp; B</data><data key=\"g\"><y:ShapeNode/></data></node>\n"
            "  <node id=\"b\"><data key=\"d1\"> 2 </data><data key=\"d0\">-1e-3</data></node>\n"
            "  <node id=\"c\"><data key=\"d0\">4</data><data key=\"d1\">4</data></node>\n"
            "  <edge source=\"a\" target=\"b\"/>\n"
            "  <edge source=\"c\" target=\"b\"><data key=\"d3\">1</data></edge>\n"
            "</graph>\n</graphml>\n");
  const Roadmap g = loadRoadmapFile(path);
  ASSERT_EQ(g.numVertices(), 3u);
  EXPECT_EQ(g.space(), ConfigSpace::R2);
  EXPECT_EQ(g.config(0)[1], 1.25);
  EXPECT_EQ(g.config(1)[0], -1e-3);
  EXPECT_EQ(g.duration(g.findEdge(0, 1)), 3);
  EXPECT_EQ(g.duration(g.findEdge(2, 1)), 1);
  EXPECT_EQ(g.findEdge(0, 2), kNoEdge);
}

TEST(RoadmapIo, MalformedGraphMlNamesTheLine) {
  const std::string head =
      "<?xml version=\"1.0\"?>\n<graphml>\n"
      "<key id=\"x\" for=\"node\" attr.name=\"x\"/><key id=\"y\" for=\"node\" attr.name=\"y\"/>\n"
      "<key id=\"duration\" for=\"edge\" attr.name=\"duration\"/>\n"
      "<graph edgedefault=\"undirected\">\n";  // line 5
  const std::string two =
      head +
      "<node id=\"n0\"><data key=\"x\">0</data><data key=\"y\">0</data></node>\n"
      "<node id=\"n1\"><data key=\"x\">1</data><data key=\"y\">0</data></node>\n";
  const std::string tail = "</graph>\n</graphml>\n";
  const std::vector<Malformed> cases = {
      {"root", "<graph/>\n", 1, "expected the root element <graphml>"},
      {"directed", "<graphml>\n<graph edgedefault=\"directed\">\n", 2, "undirected"},
      {"no graph", "<graphml>\n</graphml>\n", 0, "no <graph>"},
      {"unterminated", head + "<node id=\"n0\"\n", 6, "unterminated tag"},
      {"eof", two, 8, "unexpected end of file"},
      {"no x", head + "<node id=\"n0\"><data key=\"y\">0</data></node>\n" + tail, 6,
       "node \"n0\" has no x"},
      {"bad x",
       head + "<node id=\"n0\">\n<data key=\"x\">1O</data><data key=\"y\">0</data></node>\n" + tail,
       7, "'1O' is not a finite number"},
      {"nan",
       head + "<node id=\"n0\"><data key=\"x\">nan</data><data key=\"y\">0</data></node>\n" + tail,
       6, "not a finite number"},
      {"undeclared", head + "<node id=\"n0\"><data key=\"z\">0</data></node>\n" + tail, 6,
       "names no declared <key>"},
      {"duplicate node", two + "<node id=\"n1\"/>\n" + tail, 8, "a second node with id \"n1\""},
      {"unknown node", two + "<edge source=\"n0\" target=\"n9\"/>\n" + tail, 8,
       "unknown node \"n9\""},
      {"self-loop", two + "<edge source=\"n1\" target=\"n1\"/>\n" + tail, 8, "self-loop"},
      {"duplicate edge",
       two + "<edge source=\"n0\" target=\"n1\"/>\n<edge source=\"n1\" target=\"n0\"/>\n" + tail, 9,
       "a second edge"},
      {"duration",
       two + "<edge source=\"n0\" target=\"n1\"><data key=\"duration\">0</data></edge>\n" + tail, 8,
       "edge duration 0 out of range"},
      {"directed edge", two + "<edge source=\"n0\" target=\"n1\" directed=\"true\"/>\n" + tail, 8,
       "directed edge"},
      {"entity", two + "<edge source=\"n0&bad;\" target=\"n1\"/>\n" + tail, 8, "unknown entity"},
      {"nested", head + "<node id=\"n0\"><graph/></node>\n" + tail, 6, "nested"},
  };
  expectParseErrors(cases, ".graphml", [](const std::string& path) { loadGraphMl(path); });
}

}  // namespace
}  // namespace mrmp
