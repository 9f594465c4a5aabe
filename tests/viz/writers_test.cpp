// The SVG picture and the HTML animation: what they contain, that the page needs nothing else,
// and that the plan data stays compact.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sstream>

#include "mrmp/viz/html_animation.hpp"
#include "mrmp/viz/scene_builder.hpp"
#include "mrmp/viz/svg_scene.hpp"
#include "test_support.hpp"

namespace mrmp::viz {
namespace {

Path walk(std::initializer_list<VertexId> vertices) {
  Path p;
  Timestep t = 0;
  for (VertexId v : vertices) p.push_back({v, t++});
  return p;
}

// Two agents walking through each other in the corridor: one conflict over [2, 3].
Scene collidingScene() {
  static const Problem p =
      loadMovingAiProblem((testing::dataDir() / "corridor-1x6.map").string(),
                          (testing::dataDir() / "swap.scen").string(), 2, GridSettings{});
  static const Solution plan = {walk({0, 1, 2, 3, 4, 5}), walk({5, 4, 3, 2, 1, 0})};
  SceneInput in = sceneInput(p);
  in.solution = &plan;
  return buildScene(in);
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto i = text.find(what); i != std::string::npos; i = text.find(what, i + 1)) ++n;
  return n;
}

std::string svgAt(const Scene& s, double t) {
  std::ostringstream out;
  SvgOptions o;
  o.time = t;
  writeSvg(out, s, o);
  return out.str();
}

std::string html(const Scene& s) {
  std::ostringstream out;
  writeHtmlAnimation(out, s);
  return out.str();
}

nlohmann::json pageData(const std::string& page) {
  const std::string open = "<script type=\"application/json\" id=\"mrmp-data\">";
  const auto begin = page.find(open);
  EXPECT_NE(begin, std::string::npos);
  const auto end = page.find("</script>", begin);
  return nlohmann::json::parse(page.substr(begin + open.size(), end - begin - open.size()));
}

TEST(WriteSvg, AgentsAtTheTimeWithTheirConflict) {
  const Scene s = collidingScene();
  const std::string during = svgAt(s, 2.5);
  EXPECT_EQ(count(during, "<g class=\"agent\""), 2u);
  EXPECT_EQ(count(during, "<title>agent 1</title>"), 1u);
  EXPECT_NE(during.find("transform=\"translate(3 0.5)\""), std::string::npos) << during;
  EXPECT_EQ(count(during, "class=\"conflict\""), 1u);
  EXPECT_NE(during.find("agent 0 and agent 1 collide between times 2 and 3 at (3, 0.5)"),
            std::string::npos);
  EXPECT_EQ(count(svgAt(s, 0.0), "class=\"conflict\""), 0u);
  EXPECT_EQ(count(svgAt(s, 5.0), "class=\"conflict\""), 0u);
  EXPECT_NE(during.find("id=\"obstacles\""), std::string::npos);
  EXPECT_EQ(during.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u);
}

TEST(WriteSvg, ARoadmapPictureHasNoAgents) {
  const Problem p =
      loadMovingAiProblem((testing::dataDir() / "open-4x4.map").string(),
                          (testing::dataDir() / "open-4x4.scen").string(), 4, GridSettings{});
  const std::string svg = svgAt(buildScene(sceneInput(*p.setting)), 0.0);
  EXPECT_EQ(count(svg, "class=\"agent\""), 0u);
  EXPECT_NE(svg.find("16 vertices, 24 edges"), std::string::npos) << svg;
  EXPECT_NE(svg.find("h0"), std::string::npos);  // vertex dots
}

TEST(WriteHtmlAnimation, SelfContainedPageWithThePlanAsData) {
  const Scene s = collidingScene();
  const std::string page = html(s);
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  // Nothing to fetch: no external scripts, styles, images or links.
  for (const char* ref : {"src=", "href=", "url(", "@import", "https:"}) {
    EXPECT_EQ(page.find(ref), std::string::npos) << ref;
  }
  EXPECT_EQ(count(page, "http:"), count(page, "http://www.w3.org/2000/svg")) << page;
  EXPECT_NE(page.find("window.mrmp = {"), std::string::npos);  // the player is inline
  EXPECT_NE(page.find("1 conflict"), std::string::npos);
  const nlohmann::json d = pageData(page);
  EXPECT_EQ(d["horizon"], 5);
  ASSERT_EQ(d["agents"].size(), 2u);
  EXPECT_EQ(d["agents"][1]["k"].size(), 6u);
  EXPECT_EQ(d["agents"][1]["d"], nlohmann::json::array({1, 1, 1, 1, 1}));
  EXPECT_EQ(d["cfg"].size(), 12u);
  EXPECT_FALSE(d.contains("yaw"));  // a grid: no rotations
  ASSERT_EQ(d["conflicts"].size(), 1u);
  EXPECT_EQ(d["conflicts"][0], nlohmann::json::parse("[0, 1, 2, 3, 3, 0.5, 1]"));
  EXPECT_EQ(d["frame"], nlohmann::json::parse("[0, 0, 6, 1, 0]"));
}

TEST(WriteHtmlAnimation, NamesCannotEndTheDataBlock) {
  Scene s = collidingScene();
  s.title = "a </script><script>alert(1)</script> & <b>";
  s.agents[0].name = "x\"</script>\n";
  const std::string page = html(s);
  const nlohmann::json d = pageData(page);
  EXPECT_EQ(d["title"], s.title);
  EXPECT_EQ(d["agents"][0]["name"], "x\"</script>\n");
  EXPECT_EQ(count(page, "alert(1)</script>"), 0u);
}

TEST(WriteHtmlAnimation, PlanDataStaysCompact) {
  // 100 agents, 500 keyframes each, on a shared table of 20,000 configurations.
  Scene s;
  s.frame = Frame{0, 0, 256, 256, false};
  s.footprints.push_back({"square", {{-0.125, -0.125}, {0.125, -0.125}, {0.125, 0.125}}, 0.18});
  s.roadmaps.push_back({});
  for (int i = 0; i < 20000; ++i) s.configs.push_back({0.25 * (i % 512), 0.25 * (i / 512), 0});
  for (int a = 0; a < 100; ++a) {
    AgentTrack t;
    t.name = "agent " + std::to_string(a);
    for (int k = 0; k < 500; ++k) t.keys.push_back({std::uint32_t((a * 197 + k) % 20000), k});
    s.agents.push_back(t);
  }
  s.horizon = 499;
  const std::size_t bytes = html(s).size();
  EXPECT_LT(bytes, 100 * 500 * 10 + 20000 * 14 + 60000) << bytes;
}

}  // namespace
}  // namespace mrmp::viz
