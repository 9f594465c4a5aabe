// Reading GraphML roadmaps (loadGraphMl) and roadmap files of either format (loadRoadmapFile).
// The XML reader below covers what GraphML files use: elements, attributes, text, entities,
// CDATA, comments, processing instructions and a DOCTYPE; namespaces are matched by local name.

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include "mrmp/error.hpp"
#include "mrmp/roadmaps/roadmap_io.hpp"

namespace mrmp {
namespace {

/// One XML token: a start tag (with its attributes), an end tag, or text.
struct XmlToken {
  enum class Kind { Start, End, Text, Eof };
  Kind kind = Kind::Eof;
  std::string name;  ///< local name (prefix removed) of a tag
  std::vector<std::pair<std::string, std::string>> attributes;
  std::string text;  ///< of a text token, entities decoded
  int line = 0;      ///< where the token starts

  const std::string* attribute(std::string_view key) const {
    for (const auto& [k, v] : attributes) {
      if (k == key) return &v;
    }
    return nullptr;
  }
};

std::string localName(std::string_view name) {
  const std::size_t colon = name.rfind(':');
  return std::string(colon == std::string_view::npos ? name : name.substr(colon + 1));
}

/// Splits a document into tokens; a self-closing tag gives a start and an end token.
class XmlReader {
 public:
  XmlReader(std::string path, std::string text) : path_(std::move(path)), s_(std::move(text)) {}

  XmlToken next() {
    if (pending_end_) {
      pending_end_ = false;
      XmlToken t;
      t.kind = XmlToken::Kind::End;
      t.name = pending_name_;
      t.line = line_;
      return t;
    }
    for (;;) {
      if (i_ >= s_.size()) return XmlToken{XmlToken::Kind::Eof, "", {}, "", line_};
      if (s_[i_] != '<') return text();
      const int line = line_;
      if (startsWith("<!--")) {
        skipPast("-->", line, "comment");
      } else if (startsWith("<?")) {
        skipPast("?>", line, "processing instruction");
      } else if (startsWith("<![CDATA[")) {
        advance(9);
        const std::size_t end = s_.find("]]>", i_);
        if (end == std::string::npos) fail(line, "unterminated CDATA section");
        XmlToken t{XmlToken::Kind::Text, "", {}, s_.substr(i_, end - i_), line};
        advance(end + 3 - i_);
        return t;
      } else if (startsWith("<!")) {
        skipDoctype(line);
      } else {
        return tag();
      }
    }
  }

  [[noreturn]] void fail(int line, const std::string& what) const {
    throw ParseError(path_, line, what);
  }

 private:
  bool startsWith(std::string_view p) const {
    return std::string_view(s_).substr(i_, p.size()) == p;
  }

  void advance(std::size_t n) {
    const std::size_t end = std::min(s_.size(), i_ + n);
    line_ +=
        int(std::count(s_.begin() + std::ptrdiff_t(i_), s_.begin() + std::ptrdiff_t(end), '\n'));
    i_ = end;
  }

  void skipPast(std::string_view end, int line, const char* what) {
    const std::size_t at = s_.find(end, i_);
    if (at == std::string::npos) fail(line, std::string("unterminated ") + what);
    advance(at + end.size() - i_);
  }

  void skipDoctype(int line) {
    int depth = 0;
    for (; i_ < s_.size(); advance(1)) {
      if (s_[i_] == '[') ++depth;
      if (s_[i_] == ']') --depth;
      if (s_[i_] == '>' && depth <= 0) {
        advance(1);
        return;
      }
    }
    fail(line, "unterminated <!DOCTYPE");
  }

  static bool space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

  void skipSpaces() {
    while (i_ < s_.size() && space(s_[i_])) advance(1);
  }

  std::string decode(std::string_view raw, int line) const {
    if (raw.find('&') == std::string_view::npos) return std::string(raw);
    std::string out;
    out.reserve(raw.size());
    for (std::size_t k = 0; k < raw.size(); ++k) {
      if (raw[k] != '&') {
        out += raw[k];
        continue;
      }
      const std::size_t semi = raw.find(';', k);
      if (semi == std::string_view::npos) fail(line, "'&' without ';' (write &amp;)");
      const std::string_view name = raw.substr(k + 1, semi - k - 1);
      static const std::map<std::string_view, char> kNamed = {
          {"amp", '&'}, {"lt", '<'}, {"gt", '>'}, {"quot", '"'}, {"apos", '\''}};
      if (const auto it = kNamed.find(name); it != kNamed.end()) {
        out += it->second;
      } else if (name.size() > 1 && name[0] == '#') {
        const bool hex = name[1] == 'x' || name[1] == 'X';
        const std::string_view digits = name.substr(hex ? 2 : 1);
        unsigned code = 0;
        const auto r =
            std::from_chars(digits.data(), digits.data() + digits.size(), code, hex ? 16 : 10);
        if (r.ec != std::errc() || r.ptr != digits.data() + digits.size() || code == 0 ||
            code > 0x7f) {
          // Only ASCII matters for the numbers and names a roadmap holds.
          out += '?';
        } else {
          out += char(code);
        }
      } else {
        fail(line, "unknown entity &" + std::string(name) + ";");
      }
      k = semi;
    }
    return out;
  }

  XmlToken text() {
    const int line = line_;
    const std::size_t end = std::min(s_.find('<', i_), s_.size());
    XmlToken t{XmlToken::Kind::Text,
               "",
               {},
               decode(std::string_view(s_).substr(i_, end - i_), line),
               line};
    advance(end - i_);
    return t;
  }

  std::string name(int line) {
    const std::size_t start = i_;
    while (i_ < s_.size() && !space(s_[i_]) && s_[i_] != '>' && s_[i_] != '/' && s_[i_] != '=') {
      advance(1);
    }
    if (i_ == start) fail(line, "expected a name in a tag");
    return s_.substr(start, i_ - start);
  }

  XmlToken tag() {
    XmlToken t;
    t.line = line_;
    advance(1);  // '<'
    const bool end = i_ < s_.size() && s_[i_] == '/';
    if (end) advance(1);
    const std::string raw = name(t.line);
    t.name = localName(raw);
    t.kind = end ? XmlToken::Kind::End : XmlToken::Kind::Start;
    for (;;) {
      skipSpaces();
      if (i_ >= s_.size()) fail(t.line, "unterminated tag <" + raw);
      if (s_[i_] == '>') {
        advance(1);
        return t;
      }
      if (!end && startsWith("/>")) {
        advance(2);
        pending_end_ = true;
        pending_name_ = t.name;
        return t;
      }
      if (end) fail(t.line, "unexpected content in </" + raw + ">");
      const std::string key = localName(name(t.line));
      skipSpaces();
      if (i_ >= s_.size() || s_[i_] != '=') fail(line_, "expected '=' after attribute " + key);
      advance(1);
      skipSpaces();
      if (i_ >= s_.size() || (s_[i_] != '"' && s_[i_] != '\'')) {
        fail(line_, "attribute " + key + ": expected a quoted value");
      }
      const char quote = s_[i_];
      advance(1);
      const std::size_t close = s_.find(quote, i_);
      if (close == std::string::npos) fail(t.line, "attribute " + key + ": unterminated value");
      t.attributes.emplace_back(key, decode(std::string_view(s_).substr(i_, close - i_), line_));
      advance(close + 1 - i_);
    }
  }

  std::string path_;
  std::string s_;
  std::size_t i_ = 0;
  int line_ = 1;
  bool pending_end_ = false;
  std::string pending_name_;
};

/// `text` as a finite double; a ParseError at `line` naming what(), built only on error.
template <class What>
double realValue(const std::string& path, const std::string& text, int line, const What& what) {
  double out = 0;
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, out);
  if (text.empty() || r.ec != std::errc() || r.ptr != end || !std::isfinite(out)) {
    throw ParseError(path, line, std::string(what()) + ": '" + text + "' is not a finite number");
  }
  return out;
}

/// `text` as an integer in [lo, hi]; a ParseError at `line` naming what() otherwise.
template <class What>
std::int64_t intValue(const std::string& path, const std::string& text, int line, const What& what,
                      std::int64_t lo, std::int64_t hi) {
  std::int64_t out = 0;
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, out);
  if (text.empty() || r.ec != std::errc() || r.ptr != end) {
    throw ParseError(path, line, std::string(what()) + ": '" + text + "' is not an integer");
  }
  if (out < lo || out > hi) {
    throw ParseError(path, line,
                     std::string(what()) + " " + text + " out of range [" + std::to_string(lo) +
                         ", " + std::to_string(hi) + "]");
  }
  return out;
}

/// A fixed name for realValue and intValue.
struct Named {
  const char* name;
  const char* operator()() const { return name; }
};

/// A declared <key>: what a <data key="..."> holds.
struct KeySpec {
  std::string name;    ///< attr.name (the id when absent)
  std::string domain;  ///< for= (node, edge, graph, all)
  std::optional<std::string> default_value;
  bool known = false;  ///< one of the names a roadmap reads
};

/// The node fields a roadmap reads, by attr.name.
const char* const kNodeFields[] = {"x", "y", "yaw", "ix", "iy"};
constexpr int kNodeFieldCount = 5;

/// A node, its values parsed as they are read (large roadmaps have millions).
struct NodeData {
  std::string id;
  int line = 0;
  double coord[3] = {0, 0, 0};       ///< x, y, yaw
  std::int64_t lattice[2] = {0, 0};  ///< ix, iy
  int field_line[kNodeFieldCount] = {0, 0, 0, 0, 0};
  unsigned set = 0;  ///< bit i: field kNodeFields[i] given
};

struct EdgeData {
  std::string source, target;
  int line = 0;
  std::int64_t duration = 1;
  bool has_duration = false;
};

/// Reads the GraphML element tree into keys, graph data, nodes and edges.
class GraphMlParser {
 public:
  GraphMlParser(const std::string& path, std::string text)
      : path_(path), xml_(path, std::move(text)) {}

  void parse() {
    XmlToken t = element();
    if (t.kind != XmlToken::Kind::Start || t.name != "graphml") {
      xml_.fail(t.line, "not a GraphML file (expected the root element <graphml>)");
    }
    bool graph_seen = false;
    for (XmlToken c = element(); c.kind != XmlToken::Kind::End; c = element()) {
      if (c.name == "key") {
        key(c);
      } else if (c.name == "graph") {
        if (graph_seen) xml_.fail(c.line, "a second <graph>: one roadmap per file");
        graph_seen = true;
        graph(c);
      } else {
        skip(c);
      }
    }
    if (!graph_seen) xml_.fail(0, "no <graph> element");
  }

  /// Sets field `i` of `n` from `text` (a ParseError at `line` when it is not a number).
  void setNodeField(NodeData& n, int i, const std::string& text, int line) const {
    const auto what = [&] { return "node \"" + n.id + "\" " + kNodeFields[i]; };
    if (i < 3) {
      n.coord[i] = realValue(path_, text, line, what);
    } else {
      n.lattice[i - 3] =
          intValue(path_, text, line, what, 0, std::numeric_limits<std::int32_t>::max());
    }
    n.field_line[i] = line;
    n.set |= 1u << i;
  }

  std::map<std::string, std::pair<std::string, int>> graph_values;
  std::vector<NodeData> nodes;
  std::vector<EdgeData> edges;
  std::map<std::string, std::string> node_defaults, edge_defaults;  // attr.name -> value

 private:
  /// The next start or end tag, skipping whitespace between elements.
  XmlToken element() {
    for (;;) {
      XmlToken t = xml_.next();
      if (t.kind == XmlToken::Kind::Eof) xml_.fail(t.line, "unexpected end of file");
      if (t.kind != XmlToken::Kind::Text) return t;
      if (t.text.find_first_not_of(" \t\r\n") != std::string::npos) {
        xml_.fail(t.line, "unexpected text '" + t.text.substr(0, 20) + "'");
      }
    }
  }

  /// Skips the element `start` opened (its children included).
  void skip(const XmlToken& start) {
    int depth = 1;
    while (depth > 0) {
      const XmlToken t = xml_.next();
      if (t.kind == XmlToken::Kind::Eof) xml_.fail(start.line, "<" + start.name + "> not closed");
      if (t.kind == XmlToken::Kind::Start) ++depth;
      if (t.kind == XmlToken::Kind::End) --depth;
    }
  }

  std::string required(const XmlToken& t, const char* attribute) {
    const std::string* v = t.attribute(attribute);
    if (v == nullptr) xml_.fail(t.line, "<" + t.name + "> without " + attribute + "=");
    return *v;
  }

  /// The text inside the element `start` opened.
  std::string textOf(const XmlToken& start) {
    std::string text;
    for (XmlToken t = xml_.next();; t = xml_.next()) {
      if (t.kind == XmlToken::Kind::Eof) xml_.fail(start.line, "<" + start.name + "> not closed");
      if (t.kind == XmlToken::Kind::End) break;
      if (t.kind == XmlToken::Kind::Start) {
        xml_.fail(t.line, "<" + t.name + "> inside <" + start.name + ">: expected a value");
      }
      text += t.text;
    }
    const std::size_t b = text.find_first_not_of(" \t\r\n");
    if (b == std::string::npos) return {};
    return text.substr(b, text.find_last_not_of(" \t\r\n") - b + 1);
  }

  void key(const XmlToken& t) {
    const std::string id = required(t, "id");
    KeySpec k;
    k.name = t.attribute("attr.name") ? *t.attribute("attr.name") : id;
    k.domain = t.attribute("for") ? *t.attribute("for") : "all";
    for (XmlToken c = element(); c.kind != XmlToken::Kind::End; c = element()) {
      if (c.name == "default") {
        k.default_value = textOf(c);
      } else {
        skip(c);
      }
    }
    if (k.default_value && (k.domain == "node" || k.domain == "all")) {
      node_defaults[k.name] = *k.default_value;
    }
    if (k.default_value && (k.domain == "edge" || k.domain == "all")) {
      edge_defaults[k.name] = *k.default_value;
    }
    k.known = known(k.name);
    keys_[id] = std::move(k);
  }

  /// A <data> child: the key's attr.name and the value, or nothing for data a roadmap ignores.
  std::optional<std::pair<const std::string*, std::string>> data(const XmlToken& t) {
    const std::string* id = t.attribute("key");
    if (id == nullptr) xml_.fail(t.line, "<data> without key=");
    const auto k = keys_.find(*id);
    if (k == keys_.end()) xml_.fail(t.line, "<data key=\"" + *id + "\"> names no declared <key>");
    if (!k->second.known) {
      skip(t);  // other tools' data (labels, styles): not part of a roadmap
      return std::nullopt;
    }
    return std::make_pair(&k->second.name, textOf(t));
  }

  static bool known(const std::string& name) {
    static const std::unordered_set<std::string> kKnown = {"x",
                                                           "y",
                                                           "yaw",
                                                           "ix",
                                                           "iy",
                                                           "duration",
                                                           "space",
                                                           "lattice_width",
                                                           "lattice_height",
                                                           "lattice_origin_x",
                                                           "lattice_origin_y",
                                                           "lattice_spacing"};
    return kKnown.count(name) != 0;
  }

  void graph(const XmlToken& t) {
    const std::string* def = t.attribute("edgedefault");
    if (def == nullptr || *def != "undirected") {
      xml_.fail(t.line,
                "<graph> must have edgedefault=\"undirected\" (roadmap edges go both ways)");
    }
    for (XmlToken c = element(); c.kind != XmlToken::Kind::End; c = element()) {
      if (c.name == "data") {
        if (auto d = data(c)) graph_values[*d->first] = {d->second, c.line};
      } else if (c.name == "node") {
        NodeData n;
        n.id = required(c, "id");
        n.line = c.line;
        children(c, [&](const std::string& name, const std::string& text, int line) {
          for (int i = 0; i < kNodeFieldCount; ++i) {
            if (name == kNodeFields[i]) setNodeField(n, i, text, line);
          }
        });
        nodes.push_back(std::move(n));
      } else if (c.name == "edge") {
        if (const std::string* d = c.attribute("directed"); d && *d == "true") {
          xml_.fail(c.line, "a directed edge: roadmap edges go both ways");
        }
        EdgeData e;
        e.source = required(c, "source");
        e.target = required(c, "target");
        e.line = c.line;
        children(c, [&](const std::string& name, const std::string& text, int line) {
          if (name != "duration") return;
          e.duration = intValue(path_, text, line, Named{"edge duration"}, 1, 65535);
          e.has_duration = true;
        });
        edges.push_back(std::move(e));
      } else {
        skip(c);
      }
    }
  }

  /// Hands every <data> child of `parent` to `take(name, text, line)`.
  template <class Take>
  void children(const XmlToken& parent, const Take& take) {
    for (XmlToken c = element(); c.kind != XmlToken::Kind::End; c = element()) {
      if (c.name == "data") {
        if (auto d = data(c)) take(*d->first, d->second, c.line);
      } else if (c.name == "graph") {
        xml_.fail(c.line, "a graph nested in <" + parent.name + ">: not a roadmap");
      } else {
        skip(c);
      }
    }
  }

  std::string path_;
  XmlReader xml_;
  std::unordered_map<std::string, KeySpec> keys_;
};

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw ParseError(path, 0, "cannot open file");
  const std::streamoff size = in.tellg();
  std::string text(size > 0 ? std::size_t(size) : 0, '\0');
  in.seekg(0);
  if (size > 0 && !in.read(text.data(), size)) throw ParseError(path, 0, "read error");
  return text;
}

}  // namespace

Roadmap loadGraphMl(const std::string& path) {
  std::string text = readAll(path);
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);  // a UTF-8 byte order mark
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    throw ParseError(path, 0, "empty file");
  }
  GraphMlParser g(path, std::move(text));
  g.parse();

  // The space: SE2 when the graph says so, or (without "space") when nodes carry a yaw.
  ConfigSpace space = ConfigSpace::R2;
  if (const auto s = g.graph_values.find("space"); s != g.graph_values.end()) {
    if (s->second.first == "SE2") {
      space = ConfigSpace::SE2;
    } else if (s->second.first != "R2") {
      throw ParseError(path, s->second.second,
                       "space '" + s->second.first + "' (expected R2 or SE2)");
    }
  } else {
    for (const NodeData& n : g.nodes) {
      if ((n.set & 4u) || g.node_defaults.count("yaw")) space = ConfigSpace::SE2;
    }
  }
  RoadmapBuilder builder(space);

  // A lattice: all five graph values, or none.
  const char* const kLattice[] = {"lattice_width", "lattice_height", "lattice_origin_x",
                                  "lattice_origin_y", "lattice_spacing"};
  int lattice_values = 0;
  for (const char* k : kLattice) lattice_values += int(g.graph_values.count(k));
  const bool lattice = lattice_values == 5;
  if (lattice_values != 0 && !lattice) {
    throw ParseError(path, g.graph_values.begin()->second.second,
                     "a lattice needs all of lattice_width, lattice_height, lattice_origin_x, "
                     "lattice_origin_y and lattice_spacing");
  }
  LatticeInfo info;
  if (lattice) {
    const auto& v = g.graph_values;
    const std::int64_t kMax = std::numeric_limits<std::int32_t>::max();
    info.width = int(intValue(path, v.at("lattice_width").first, v.at("lattice_width").second,
                              Named{"lattice_width"}, 1, kMax));
    info.height = int(intValue(path, v.at("lattice_height").first, v.at("lattice_height").second,
                               Named{"lattice_height"}, 1, kMax));
    info.origin_x = realValue(path, v.at("lattice_origin_x").first, v.at("lattice_origin_x").second,
                              Named{"lattice_origin_x"});
    info.origin_y = realValue(path, v.at("lattice_origin_y").first, v.at("lattice_origin_y").second,
                              Named{"lattice_origin_y"});
    info.spacing = realValue(path, v.at("lattice_spacing").first, v.at("lattice_spacing").second,
                             Named{"lattice_spacing"});
    if (!(info.spacing > 0)) {
      throw ParseError(path, v.at("lattice_spacing").second, "lattice_spacing must be positive");
    }
    builder.setLattice(info);
  }

  if (g.nodes.size() >= std::size_t(std::numeric_limits<VertexId>::max())) {
    throw ParseError(path, 0, "too many nodes for a roadmap");
  }
  std::unordered_map<std::string, VertexId> index;
  index.reserve(g.nodes.size());
  const int dim = configDimension(space);
  std::int64_t last_x = -1, last_y = -1;
  for (NodeData& n : g.nodes) {
    if (!index.emplace(n.id, VertexId(index.size())).second) {
      throw ParseError(path, n.line, "a second node with id \"" + n.id + "\"");
    }
    for (int f = 0; f < kNodeFieldCount; ++f) {
      const bool wanted = f < dim || (lattice && f >= 3);
      if (!wanted || (n.set & (1u << f))) continue;
      const auto d = g.node_defaults.find(kNodeFields[f]);
      if (d == g.node_defaults.end()) {
        throw ParseError(path, n.line, "node \"" + n.id + "\" has no " + kNodeFields[f]);
      }
      g.setNodeField(n, f, d->second, n.line);
    }
    if (!lattice) {
      builder.addVertex(n.coord);
      continue;
    }
    const std::int64_t ix = n.lattice[0], iy = n.lattice[1];
    if (ix >= info.width) {
      throw ParseError(path, n.field_line[3],
                       "node \"" + n.id + "\" ix " + std::to_string(ix) + " out of range [0, " +
                           std::to_string(info.width - 1) + "]");
    }
    if (iy >= info.height) {
      throw ParseError(path, n.field_line[4],
                       "node \"" + n.id + "\" iy " + std::to_string(iy) + " out of range [0, " +
                           std::to_string(info.height - 1) + "]");
    }
    if (iy < last_y || (iy == last_y && ix <= last_x)) {
      throw ParseError(path, n.line,
                       "lattice nodes must come in row-major order (iy, then ix) without repeats");
    }
    last_x = ix;
    last_y = iy;
    builder.addLatticeVertex(std::int32_t(ix), std::int32_t(iy), n.coord);
  }

  std::unordered_set<std::uint64_t> seen;
  seen.reserve(g.edges.size());
  for (const EdgeData& e : g.edges) {
    const auto endpoint = [&](const std::string& id) {
      const auto it = index.find(id);
      if (it == index.end())
        throw ParseError(path, e.line, "edge to an unknown node \"" + id + "\"");
      return it->second;
    };
    const VertexId u = endpoint(e.source);
    const VertexId v = endpoint(e.target);
    if (u == v) throw ParseError(path, e.line, "self-loop at node \"" + e.source + "\"");
    std::int64_t duration = e.duration;
    if (!e.has_duration) {
      if (const auto def = g.edge_defaults.find("duration"); def != g.edge_defaults.end()) {
        duration = intValue(path, def->second, e.line, Named{"edge duration"}, 1, 65535);
      }
    }
    const std::uint64_t key = (std::uint64_t(std::min(u, v)) << 32) | std::max(u, v);
    if (!seen.insert(key).second) {
      throw ParseError(path, e.line,
                       "a second edge between \"" + e.source + "\" and \"" + e.target + "\"");
    }
    builder.addEdge(u, v, Timestep(duration));
  }
  try {
    return std::move(builder).build();
  } catch (const std::exception& ex) {
    throw ParseError(path, 0, ex.what());
  }
}

Roadmap loadRoadmapFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path, 0, "cannot open file");
  char c = 0;
  while (in.get(c) && (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\xEF' ||
                       c == '\xBB' || c == '\xBF')) {
    // whitespace and a UTF-8 byte order mark before the first character
  }
  if (!in) throw ParseError(path, 0, "empty file");
  in.close();
  return c == '<' ? loadGraphMl(path) : loadRoadmap(path);
}

}  // namespace mrmp
