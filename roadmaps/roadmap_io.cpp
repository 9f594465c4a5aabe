#include "mrmp/roadmaps/roadmap_io.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <unordered_set>
#include <vector>

#include "mrmp/error.hpp"

namespace mrmp {
namespace {

constexpr std::string_view kMagic = "mrmp-roadmap";
constexpr std::string_view kVersion = "1";

// ---- writing ----

void appendDouble(std::string& out, double value) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof(buf), value);
  out.append(buf, res.ptr);
}

void appendInt(std::string& out, std::int64_t value) {
  char buf[24];
  const auto res = std::to_chars(buf, buf + sizeof(buf), value);
  out.append(buf, res.ptr);
}

// Buffered text output to a file; every failure is an InputError naming the file.
class Writer {
 public:
  explicit Writer(const std::string& path) : path_(path), file_(path, std::ios::binary) {
    if (!file_) throw InputError("cannot open " + path + " for writing");
    buffer_.reserve(kFlushBytes + 256);
  }

  std::string& buffer() { return buffer_; }

  void maybeFlush() {
    if (buffer_.size() >= kFlushBytes) flush();
  }

  void close() {
    flush();
    file_.close();
    if (!file_) throw InputError("error while writing " + path_);
  }

 private:
  static constexpr std::size_t kFlushBytes = 1 << 20;

  void flush() {
    file_.write(buffer_.data(), std::streamsize(buffer_.size()));
    buffer_.clear();
    if (!file_) throw InputError("error while writing " + path_);
  }

  std::string path_;
  std::ofstream file_;
  std::string buffer_;
};

const char* spaceName(ConfigSpace space) { return space == ConfigSpace::SE2 ? "SE2" : "R2"; }

void checkFinite(const Roadmap& roadmap) {
  for (VertexId v = 0; v < roadmap.numVertices(); ++v) {
    for (int i = 0; i < roadmap.dimension(); ++i) {
      if (!std::isfinite(roadmap.config(v)[i])) {
        throw InputError("vertex " + std::to_string(v) + " has a non-finite coordinate");
      }
    }
  }
}

// ---- reading ----

// Line-by-line tokenizer; errors are ParseErrors at the current line.
class Reader {
 public:
  explicit Reader(const std::string& path) : path_(path), file_(path, std::ios::binary) {
    if (!file_) throw ParseError(path, 0, "cannot open file");
  }

  // Reads the next line into tokens; false at the end of the file.
  bool next() {
    if (!std::getline(file_, line_text_)) {
      if (file_.bad()) throw ParseError(path_, 0, "read error");
      return false;
    }
    ++line_;
    if (!line_text_.empty() && line_text_.back() == '\r') line_text_.pop_back();
    tokens_.clear();
    const std::string_view s(line_text_);
    std::size_t i = 0;
    while (i < s.size()) {
      while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
      const std::size_t start = i;
      while (i < s.size() && s[i] != ' ' && s[i] != '\t') ++i;
      if (i > start) tokens_.push_back(s.substr(start, i - start));
    }
    return true;
  }

  // Reads the next line, failing at end of file with "expected <what>".
  void expectLine(const std::string& what) {
    if (!next()) throw ParseError(path_, line_ + 1, "unexpected end of file, expected " + what);
  }

  // Fails unless the line is `keyword` followed by `count` fields.
  void expectRecord(std::string_view keyword, std::size_t count, const std::string& usage) {
    if (tokens_.empty() || tokens_[0] != keyword || tokens_.size() != count + 1) {
      fail("expected '" + usage + "'");
    }
  }

  const std::vector<std::string_view>& tokens() const { return tokens_; }
  int line() const { return line_; }

  [[noreturn]] void fail(const std::string& what) const { throw ParseError(path_, line_, what); }

  std::int64_t integer(std::size_t i, std::int64_t lo, std::int64_t hi, const char* what) const {
    const std::string_view t = tokens_[i];
    std::int64_t value = 0;
    const auto res = std::from_chars(t.data(), t.data() + t.size(), value);
    if (res.ec != std::errc() || res.ptr != t.data() + t.size()) {
      fail(std::string("bad ") + what + " '" + std::string(t) + "'");
    }
    if (value < lo || value > hi) {
      fail(std::string(what) + " " + std::string(t) + " out of range [" + std::to_string(lo) +
           ", " + std::to_string(hi) + "]");
    }
    return value;
  }

  double real(std::size_t i, const char* what) const {
    const std::string_view t = tokens_[i];
    double value = 0.0;
    const auto res = std::from_chars(t.data(), t.data() + t.size(), value);
    if (res.ec != std::errc() || res.ptr != t.data() + t.size() || !std::isfinite(value)) {
      fail(std::string("bad ") + what + " '" + std::string(t) + "' (expected a finite number)");
    }
    return value;
  }

 private:
  std::string path_;
  std::ifstream file_;
  std::string line_text_;
  std::vector<std::string_view> tokens_;
  int line_ = 0;
};

}  // namespace

void saveRoadmap(const Roadmap& roadmap, const std::string& path) {
  checkFinite(roadmap);
  Writer w(path);
  std::string& out = w.buffer();
  const int dim = roadmap.dimension();
  const auto& lattice = roadmap.lattice();
  out += std::string(kMagic) + " " + std::string(kVersion) + "\n";
  out += std::string("space ") + spaceName(roadmap.space()) + " " + std::to_string(dim) + "\n";
  out += "vertices " + std::to_string(roadmap.numVertices()) + "\n";
  out += "edges " + std::to_string(roadmap.numEdges() / 2) + "\n";
  if (lattice) {
    out += "lattice " + std::to_string(lattice->width) + " " + std::to_string(lattice->height);
    for (double value : {lattice->origin_x, lattice->origin_y, lattice->spacing}) {
      out += ' ';
      appendDouble(out, value);
    }
    out += '\n';
  } else {
    out += "lattice none\n";
  }
  for (VertexId v = 0; v < roadmap.numVertices(); ++v) {
    out += 'v';
    for (int i = 0; i < dim; ++i) {
      out += ' ';
      appendDouble(out, roadmap.config(v)[i]);
    }
    if (lattice) {
      out += ' ';
      appendInt(out, roadmap.latticeX(v));
      out += ' ';
      appendInt(out, roadmap.latticeY(v));
    }
    out += '\n';
    w.maybeFlush();
  }
  for (EdgeId e = 0; e < roadmap.numEdges(); ++e) {
    if (roadmap.source(e) > roadmap.target(e)) continue;
    out += "e ";
    appendInt(out, roadmap.source(e));
    out += ' ';
    appendInt(out, roadmap.target(e));
    out += ' ';
    appendInt(out, roadmap.duration(e));
    out += '\n';
    w.maybeFlush();
  }
  w.close();
}

Roadmap loadRoadmap(const std::string& path) {
  Reader r(path);
  if (!r.next()) throw ParseError(path, 0, "empty file");
  const auto& t = r.tokens();
  if (t.empty() || t[0] != kMagic) {
    r.fail("not an mrmp roadmap file (expected the header 'mrmp-roadmap 1')");
  }
  if (t.size() != 2 || t[1] != kVersion) {
    r.fail("unsupported roadmap file version (expected 'mrmp-roadmap 1')");
  }

  r.expectLine("'space <R2|SE2> <dimension>'");
  r.expectRecord("space", 2, "space <R2|SE2> <dimension>");
  ConfigSpace space;
  if (t[1] == "R2") {
    space = ConfigSpace::R2;
  } else if (t[1] == "SE2") {
    space = ConfigSpace::SE2;
  } else {
    r.fail("unknown configuration space '" + std::string(t[1]) + "' (expected R2 or SE2)");
  }
  const int dim = configDimension(space);
  if (r.integer(2, 0, 1000, "dimension") != dim) {
    r.fail("dimension " + std::string(t[2]) + " does not match space " + std::string(t[1]));
  }

  r.expectLine("'vertices <count>'");
  r.expectRecord("vertices", 1, "vertices <count>");
  const auto n = std::size_t(
      r.integer(1, 0, std::int64_t(std::numeric_limits<VertexId>::max()) - 1, "vertex count"));
  r.expectLine("'edges <count>'");
  r.expectRecord("edges", 1, "edges <count>");
  const auto m = std::size_t(
      r.integer(1, 0, std::int64_t(std::numeric_limits<EdgeId>::max() / 2), "edge count"));

  r.expectLine("'lattice none' or 'lattice <width> <height> <origin_x> <origin_y> <spacing>'");
  RoadmapBuilder builder(space);
  bool has_lattice = false;
  LatticeInfo info;
  if (t.size() == 2 && t[0] == "lattice" && t[1] == "none") {
    has_lattice = false;
  } else {
    r.expectRecord("lattice", 5, "lattice <width> <height> <origin_x> <origin_y> <spacing>");
    has_lattice = true;
    info.width = int(r.integer(1, 1, std::numeric_limits<std::int32_t>::max(), "lattice width"));
    info.height = int(r.integer(2, 1, std::numeric_limits<std::int32_t>::max(), "lattice height"));
    info.origin_x = r.real(3, "lattice origin x");
    info.origin_y = r.real(4, "lattice origin y");
    info.spacing = r.real(5, "lattice spacing");
    if (!(info.spacing > 0.0)) r.fail("lattice spacing must be positive");
    builder.setLattice(info);
  }
  constexpr std::size_t kMaxReserve = std::size_t(1) << 20;
  builder.reserve(std::min(n, kMaxReserve), std::min(m, kMaxReserve));

  const std::size_t vertex_fields = std::size_t(dim) + (has_lattice ? 2 : 0);
  const std::string vertex_usage =
      std::string("v <x> <y>") + (dim == 3 ? " <yaw>" : "") + (has_lattice ? " <ix> <iy>" : "");
  double config[3];
  std::int64_t last_x = -1, last_y = -1;
  for (std::size_t v = 0; v < n; ++v) {
    r.expectLine("vertex " + std::to_string(v) + " of " + std::to_string(n));
    r.expectRecord("v", vertex_fields, vertex_usage);
    for (int i = 0; i < dim; ++i) config[i] = r.real(std::size_t(i) + 1, "coordinate");
    if (!has_lattice) {
      builder.addVertex(config);
      continue;
    }
    const std::int64_t ix = r.integer(std::size_t(dim) + 1, 0, info.width - 1, "lattice column");
    const std::int64_t iy = r.integer(std::size_t(dim) + 2, 0, info.height - 1, "lattice row");
    if (iy < last_y || (iy == last_y && ix <= last_x)) {
      r.fail("lattice vertices must come in row-major order without repeats");
    }
    last_x = ix;
    last_y = iy;
    builder.addLatticeVertex(std::int32_t(ix), std::int32_t(iy), config);
  }

  std::unordered_set<std::uint64_t> seen;
  seen.reserve(std::min(m, kMaxReserve));
  const auto max_vertex = std::int64_t(n) - 1;
  for (std::size_t k = 0; k < m; ++k) {
    r.expectLine("edge " + std::to_string(k) + " of " + std::to_string(m));
    r.expectRecord("e", 3, "e <u> <v> <duration>");
    if (n == 0) r.fail("edge in a roadmap without vertices");
    const auto u = VertexId(r.integer(1, 0, max_vertex, "vertex"));
    const auto v = VertexId(r.integer(2, 0, max_vertex, "vertex"));
    const auto d = Timestep(r.integer(3, 1, 65535, "duration"));
    if (u == v) r.fail("self-loop at vertex " + std::to_string(u) + " (waits are implicit)");
    const std::uint64_t key = (std::uint64_t(std::min(u, v)) << 32) | std::max(u, v);
    if (!seen.insert(key).second) {
      r.fail("duplicate edge " + std::to_string(u) + " " + std::to_string(v));
    }
    builder.addEdge(u, v, d);
  }
  while (r.next()) {
    if (!r.tokens().empty()) r.fail("unexpected content after the last edge");
  }
  try {
    return std::move(builder).build();
  } catch (const std::exception& e) {
    throw ParseError(path, 0, e.what());
  }
}

void exportGraphMl(const Roadmap& roadmap, const std::string& path) {
  checkFinite(roadmap);
  Writer w(path);
  std::string& out = w.buffer();
  const bool se2 = roadmap.space() == ConfigSpace::SE2;
  const bool lattice = roadmap.lattice().has_value();
  out +=
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<graphml xmlns=\"http://graphml.graphdrawing.org/xmlns\" "
      "xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
      "xsi:schemaLocation=\"http://graphml.graphdrawing.org/xmlns "
      "http://graphml.graphdrawing.org/xmlns/1.0/graphml.xsd\">\n"
      "  <key id=\"x\" for=\"node\" attr.name=\"x\" attr.type=\"double\"/>\n"
      "  <key id=\"y\" for=\"node\" attr.name=\"y\" attr.type=\"double\"/>\n";
  if (se2) out += "  <key id=\"yaw\" for=\"node\" attr.name=\"yaw\" attr.type=\"double\"/>\n";
  if (lattice) {
    out +=
        "  <key id=\"ix\" for=\"node\" attr.name=\"ix\" attr.type=\"int\"/>\n"
        "  <key id=\"iy\" for=\"node\" attr.name=\"iy\" attr.type=\"int\"/>\n";
  }
  out +=
      "  <key id=\"duration\" for=\"edge\" attr.name=\"duration\" attr.type=\"int\"/>\n"
      "  <key id=\"space\" for=\"graph\" attr.name=\"space\" attr.type=\"string\"/>\n";
  if (lattice) {
    for (const char* k : {"lattice_width", "lattice_height"}) {
      out += std::string("  <key id=\"") + k + "\" for=\"graph\" attr.name=\"" + k +
             "\" attr.type=\"int\"/>\n";
    }
    for (const char* k : {"lattice_origin_x", "lattice_origin_y", "lattice_spacing"}) {
      out += std::string("  <key id=\"") + k + "\" for=\"graph\" attr.name=\"" + k +
             "\" attr.type=\"double\"/>\n";
    }
  }
  out += "  <graph id=\"roadmap\" edgedefault=\"undirected\">\n";
  auto data = [&out](const char* key, auto value) {
    out += "<data key=\"";
    out += key;
    out += "\">";
    if constexpr (std::is_floating_point_v<decltype(value)>) {
      appendDouble(out, value);
    } else {
      appendInt(out, value);
    }
    out += "</data>";
  };
  // The graph's own data: its space and lattice, so that loadGraphMl rebuilds the same roadmap.
  out += "    ";
  out += std::string("<data key=\"space\">") + spaceName(roadmap.space()) + "</data>";
  if (lattice) {
    const LatticeInfo& info = *roadmap.lattice();
    data("lattice_width", std::int64_t(info.width));
    data("lattice_height", std::int64_t(info.height));
    data("lattice_origin_x", info.origin_x);
    data("lattice_origin_y", info.origin_y);
    data("lattice_spacing", info.spacing);
  }
  out += "\n";
  for (VertexId v = 0; v < roadmap.numVertices(); ++v) {
    out += "    <node id=\"n";
    appendInt(out, v);
    out += "\">";
    data("x", roadmap.config(v)[0]);
    data("y", roadmap.config(v)[1]);
    if (se2) data("yaw", roadmap.config(v)[2]);
    if (lattice) {
      data("ix", std::int64_t(roadmap.latticeX(v)));
      data("iy", std::int64_t(roadmap.latticeY(v)));
    }
    out += "</node>\n";
    w.maybeFlush();
  }
  for (EdgeId e = 0; e < roadmap.numEdges(); ++e) {
    if (roadmap.source(e) > roadmap.target(e)) continue;
    out += "    <edge source=\"n";
    appendInt(out, roadmap.source(e));
    out += "\" target=\"n";
    appendInt(out, roadmap.target(e));
    out += "\">";
    data("duration", std::int64_t(roadmap.duration(e)));
    out += "</edge>\n";
    w.maybeFlush();
  }
  out += "  </graph>\n</graphml>\n";
  w.close();
}

}  // namespace mrmp
