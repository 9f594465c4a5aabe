#include "mrmp/robots/urdf_robot.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <utility>

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include "mrmp/error.hpp"
#include "mrmp/geometry/mesh_loader.hpp"
#include "mrmp/printable.hpp"

namespace mrmp {
namespace {

namespace fs = std::filesystem;

constexpr char kPackageScheme[] = "package://";
constexpr char kFileScheme[] = "file://";

std::string linkLabel(const std::string& name) { return "link '" + name + "'"; }

bool startsWith(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

// --- urdfdom's log -------------------------------------------------------------------------

// Receives console_bridge messages while a parse runs, so that urdfdom's reasons for rejecting
// or dropping an element end up in the ParseError instead of on stderr. It is installed while at
// least one parse runs (in any thread) and collects the messages of the threads that are parsing;
// messages of other threads go to the handler it replaced. It lives as long as the program, so
// console_bridge never holds a dangling handler.
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char* filename,
           int line) override {
    if (sink_ != nullptr) {
      sink_->push_back(text);
      if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) *errors_ = true;
    } else if (previous_ != nullptr) {
      previous_->log(text, level, filename, line);
    }
  }

  static CapturingHandler& instance() {
    static auto* handler = new CapturingHandler;  // never destroyed: see above
    return *handler;
  }

  std::mutex mutex;
  int users = 0;
  console_bridge::OutputHandler* previous_ = nullptr;
  static thread_local std::vector<std::string>* sink_;
  static thread_local bool* errors_;
};

thread_local std::vector<std::string>* CapturingHandler::sink_ = nullptr;
thread_local bool* CapturingHandler::errors_ = nullptr;

// Captures what urdfdom logs on this thread during its lifetime; restores console_bridge's
// handler when the last capture in the process ends.
class UrdfdomLog {
 public:
  UrdfdomLog() {
    CapturingHandler& h = CapturingHandler::instance();
    std::lock_guard<std::mutex> lock(h.mutex);
    if (h.users++ == 0) {
      h.previous_ = console_bridge::getOutputHandler();
      console_bridge::useOutputHandler(&h);
    }
    CapturingHandler::sink_ = &messages_;
    CapturingHandler::errors_ = &errors_;
  }
  ~UrdfdomLog() {
    CapturingHandler& h = CapturingHandler::instance();
    std::lock_guard<std::mutex> lock(h.mutex);
    CapturingHandler::sink_ = nullptr;
    CapturingHandler::errors_ = nullptr;
    // Put the replaced handler back, unless someone installed another one meanwhile.
    if (--h.users == 0 && console_bridge::getOutputHandler() == &h) {
      console_bridge::restorePreviousOutputHandler();
    }
  }
  UrdfdomLog(const UrdfdomLog&) = delete;
  UrdfdomLog& operator=(const UrdfdomLog&) = delete;

  // Whether an error was logged.
  bool errors() const noexcept { return errors_; }
  // The messages on one line: whitespace runs (urdfdom's messages span lines) become one space,
  // messages are separated by "; ".
  std::string oneLine() const {
    std::string out;
    for (const std::string& m : messages_) {
      std::string folded;
      for (char c : m) {
        const bool space = std::isspace(static_cast<unsigned char>(c)) != 0;
        if (space && (folded.empty() || folded.back() == ' ')) continue;
        folded += space ? ' ' : c;
      }
      while (!folded.empty() && folded.back() == ' ') folded.pop_back();
      if (folded.empty()) continue;
      out += (out.empty() ? "" : "; ") + folded;
    }
    return out;
  }

 private:
  std::vector<std::string> messages_;
  bool errors_ = false;
};

// --- strict numbers ------------------------------------------------------------------------

// `text` as exactly `count` whitespace-separated finite numbers (a leading '+' is allowed);
// the reason when it is not.
std::vector<double> parseNumbers(const std::string& text, std::size_t count, std::string& why) {
  std::vector<double> out;
  std::size_t i = 0;
  while (true) {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    if (i == text.size()) break;
    std::size_t end = i;
    while (end < text.size() && !std::isspace(static_cast<unsigned char>(text[end]))) ++end;
    std::string_view token(text.data() + i, end - i);
    const std::string original(token);
    if (token.front() == '+') token.remove_prefix(1);
    double x = 0;
    const auto [stop, ec] = std::from_chars(token.data(), token.data() + token.size(), x);
    if (stop != token.data() + token.size() ||
        (ec != std::errc() && ec != std::errc::result_out_of_range)) {
      why = "'" + original + "' is not a number";
      return {};
    }
    if (ec == std::errc::result_out_of_range) x = std::strtod(std::string(token).c_str(), nullptr);
    if (!std::isfinite(x)) {
      why = "'" + original + "' is not finite";
      return {};
    }
    out.push_back(x);
    i = end;
  }
  if (out.size() != count) {
    why = "expected " + std::to_string(count) + (count == 1 ? " number" : " numbers") + ", got " +
          std::to_string(out.size());
    return {};
  }
  return out;
}

enum class Sign { Any, NonZero, Positive };

// Checks attribute `name` of `element`: present (unless optional), `count` finite numbers of
// the required sign.
void checkNumbers(const TiXmlElement& element, const char* name, std::size_t count, Sign sign,
                  bool optional, const std::string& source, const std::string& label) {
  const char* value = element.Attribute(name);
  const std::string where = label + ": <" + element.Value() + "> " + name;
  if (!value) {
    if (optional) return;
    throw ParseError(source, element.Row(), where + " is missing");
  }
  std::string why;
  const std::vector<double> numbers = parseNumbers(value, count, why);
  if (numbers.empty()) {
    throw ParseError(source, element.Row(), where + "=\"" + value + "\": " + why);
  }
  for (double x : numbers) {
    if ((sign == Sign::Positive && !(x > 0)) || (sign == Sign::NonZero && x == 0)) {
      throw ParseError(source, element.Row(),
                       where + "=\"" + value + "\": " +
                           (sign == Sign::Positive ? "must be positive" : "must be non-zero"));
    }
  }
}

// Checks what urdfdom reads from one <collision> element, strictly: it rejects malformed
// numbers only by logging and dropping every collision element of the link.
void checkCollision(const TiXmlElement& collision, const std::string& source,
                    const std::string& label) {
  if (const TiXmlElement* origin = collision.FirstChildElement("origin")) {
    checkNumbers(*origin, "xyz", 3, Sign::Any, true, source, label);
    checkNumbers(*origin, "rpy", 3, Sign::Any, true, source, label);
  }
  const TiXmlElement* geometry = collision.FirstChildElement("geometry");
  if (!geometry) {
    throw ParseError(source, collision.Row(), label + ": <collision> without <geometry>");
  }
  const TiXmlElement* shape = geometry->FirstChildElement();
  if (!shape) throw ParseError(source, geometry->Row(), label + ": empty <geometry>");
  const std::string kind = shape->Value();
  if (kind == "box") {
    checkNumbers(*shape, "size", 3, Sign::Positive, false, source, label);
  } else if (kind == "sphere") {
    checkNumbers(*shape, "radius", 1, Sign::Positive, false, source, label);
  } else if (kind == "cylinder") {
    checkNumbers(*shape, "radius", 1, Sign::Positive, false, source, label);
    checkNumbers(*shape, "length", 1, Sign::Positive, false, source, label);
  } else if (kind == "mesh") {
    const char* filename = shape->Attribute("filename");
    if (!filename || !*filename) {
      throw ParseError(source, shape->Row(), label + ": <mesh> filename is missing");
    }
    checkNumbers(*shape, "scale", 3, Sign::NonZero, true, source, label);
  } else {
    throw ParseError(source, shape->Row(),
                     label + ": unsupported collision geometry <" + kind + ">");
  }
}

// Checks the XML and each <collision> element's geometry, records the line of each <collision>
// element by link name, drops the <visual> elements (their geometry is not needed and is not
// checked) and returns the remaining text for urdfdom.
std::string prepareXml(const std::string& xml, const std::string& source,
                       std::map<std::string, std::vector<int>>& collision_lines) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error()) {
    throw ParseError(source, doc.ErrorRow(), std::string("malformed URDF: ") + doc.ErrorDesc());
  }
  TiXmlElement* robot = doc.FirstChildElement("robot");
  if (!robot) throw ParseError(source, 0, "malformed URDF: no <robot> element");
  for (TiXmlElement* link = robot->FirstChildElement("link"); link;
       link = link->NextSiblingElement("link")) {
    const char* name = link->Attribute("name");
    const std::string label = linkLabel(name ? name : "");
    std::vector<int>& lines = collision_lines[name ? name : ""];
    for (const TiXmlElement* collision = link->FirstChildElement("collision"); collision;
         collision = collision->NextSiblingElement("collision")) {
      lines.push_back(collision->Row());
      checkCollision(*collision, source, label);
    }
    while (TiXmlElement* visual = link->FirstChildElement("visual")) link->RemoveChild(visual);
  }
  TiXmlPrinter printer;
  doc.Accept(&printer);
  return printer.CStr();
}

Eigen::Isometry3d toIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z));
  t.rotate(Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
               .normalized());
  return t;
}

// The folder of package `name`; empty when it cannot be found.
fs::path findPackage(const std::string& name, const fs::path& base_dir,
                     const UrdfOptions& options) {
  std::error_code ec;
  for (const std::string& root : options.package_paths) {
    const fs::path candidate = fs::path(root) / name;
    if (fs::is_directory(candidate, ec)) return candidate;
  }
  fs::path dir = fs::absolute(base_dir.empty() ? fs::path(".") : base_dir, ec).lexically_normal();
  if (dir.filename().empty()) dir = dir.parent_path();  // a trailing separator
  while (!dir.empty()) {
    if (dir.filename() == name) return dir;
    if (fs::is_directory(dir / name, ec)) return dir / name;
    if (dir == dir.parent_path()) break;
    dir = dir.parent_path();
  }
  return {};
}

// Where a URDF mesh filename points. Throws std::invalid_argument with the reason when the
// name cannot be resolved.
fs::path resolveMesh(const std::string& filename, const fs::path& base_dir,
                     const UrdfOptions& options) {
  if (startsWith(filename, kPackageScheme)) {
    const std::string rest = filename.substr(sizeof(kPackageScheme) - 1);
    const std::size_t slash = rest.find('/');
    const std::string package = rest.substr(0, slash);
    if (package.empty() || slash == std::string::npos || slash + 1 == rest.size()) {
      throw std::invalid_argument("malformed package URI '" + filename + "'");
    }
    const fs::path root = findPackage(package, base_dir, options);
    if (root.empty()) {
      throw std::invalid_argument("package '" + package + "' of mesh '" + filename +
                                  "' not found in the package paths, the URDF's folder or its "
                                  "parents");
    }
    return root / rest.substr(slash + 1);
  }
  fs::path path;
  if (startsWith(filename, kFileScheme)) {
    path = filename.substr(sizeof(kFileScheme) - 1);
  } else if (filename.find("://") != std::string::npos) {
    throw std::invalid_argument("unsupported mesh URI '" + filename + "'");
  } else {
    path = filename;
  }
  return path.is_absolute() ? path : base_dir / path;
}

// State of one parse: where meshes come from and the meshes loaded so far.
struct Context {
  const std::string& source;
  fs::path base_dir;
  const UrdfOptions& options;
  const std::map<std::string, std::vector<int>>& collision_lines;
  std::map<std::string, std::shared_ptr<const TriangleMesh>> meshes;
};

std::shared_ptr<const TriangleMesh> meshFor(Context& ctx, const std::string& filename,
                                            const std::string& label, int line) {
  fs::path path;
  try {
    path = resolveMesh(filename, ctx.base_dir, ctx.options);
  } catch (const std::invalid_argument& e) {
    throw ParseError(ctx.source, line, label + ": " + e.what());
  }
  const std::string key = path.lexically_normal().string();
  if (auto it = ctx.meshes.find(key); it != ctx.meshes.end()) return it->second;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    throw ParseError(ctx.source, line, label + ": mesh file not found: " + key);
  }
  try {
    auto mesh = loadMesh(key);
    ctx.meshes.emplace(key, mesh);
    return mesh;
  } catch (const ParseError& e) {
    throw ParseError(ctx.source, line, label + ": cannot load mesh: " + e.what());
  }
}

Shape makeShape(Context& ctx, const urdf::Geometry& geometry, const Eigen::Isometry3d& origin,
                const std::string& label, int line) {
  try {
    switch (geometry.type) {
      case urdf::Geometry::BOX: {
        const auto& box = static_cast<const urdf::Box&>(geometry);
        return Shape::box(box.dim.x, box.dim.y, box.dim.z, origin);
      }
      case urdf::Geometry::CYLINDER: {
        const auto& cylinder = static_cast<const urdf::Cylinder&>(geometry);
        return Shape::cylinder(cylinder.radius, cylinder.length, origin);
      }
      case urdf::Geometry::SPHERE:
        return Shape::sphere(static_cast<const urdf::Sphere&>(geometry).radius, origin);
      case urdf::Geometry::MESH: {
        const auto& mesh = static_cast<const urdf::Mesh&>(geometry);
        const Eigen::Vector3d scale(mesh.scale.x, mesh.scale.y, mesh.scale.z);
        if (!scale.allFinite() || (scale.array() == 0.0).any()) {
          throw ParseError(ctx.source, line, label + ": mesh scale must be finite and non-zero");
        }
        return Shape::meshShape(meshFor(ctx, mesh.filename, label, line), scale, origin);
      }
      default:
        break;
    }
  } catch (const std::invalid_argument& e) {
    throw ParseError(ctx.source, line, label + ": " + e.what());
  }
  throw ParseError(ctx.source, line, label + ": unsupported collision geometry");
}

void addLinkShapes(Context& ctx, const urdf::Link& link, const Eigen::Isometry3d& pose,
                   std::vector<Shape>& shapes) {
  std::vector<urdf::CollisionSharedPtr> collisions = link.collision_array;
  if (collisions.empty() && link.collision) collisions.push_back(link.collision);
  const std::string label = linkLabel(link.name);
  const auto lines = ctx.collision_lines.find(link.name);
  for (std::size_t k = 0; k < collisions.size(); ++k) {
    const int line =
        lines != ctx.collision_lines.end() && k < lines->second.size() ? lines->second[k] : 0;
    if (!collisions[k] || !collisions[k]->geometry) {
      throw ParseError(ctx.source, line, label + ": <collision> without geometry");
    }
    shapes.push_back(makeShape(ctx, *collisions[k]->geometry,
                               pose * toIsometry(collisions[k]->origin), label, line));
  }
}

// Checks that urdfdom kept every <collision> element the text declares: it drops all of a link's
// elements when it cannot parse one of them, and says so only in its log (`reasons`).
void checkKept(const urdf::ModelInterface& model,
               const std::map<std::string, std::vector<int>>& collision_lines,
               const std::string& source, const std::string& reasons) {
  for (const auto& [name, lines] : collision_lines) {
    if (lines.empty()) continue;
    const urdf::LinkConstSharedPtr link = model.getLink(name);
    std::size_t kept = 0;
    if (link) kept = std::max(link->collision_array.size(), link->collision ? std::size_t{1} : 0);
    if (kept != lines.size()) {
      throw ParseError(source, lines.front(),
                       linkLabel(name) + ": urdfdom kept " + std::to_string(kept) + " of its " +
                           std::to_string(lines.size()) + " <collision> elements" +
                           (reasons.empty() ? std::string() : ": " + reasons));
    }
  }
}

}  // namespace

RobotModel loadUrdf(const std::string& path, const UrdfOptions& options) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw ParseError(path, 0, "no such file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path, 0, "cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  return parseUrdf(text.str(), path, fs::path(path).parent_path().string(), options);
}

namespace {

// parseUrdf, with messages that may span lines.
RobotModel parseUrdfText(const std::string& xml, const std::string& source_name,
                         const std::string& base_dir, const UrdfOptions& options) {
  std::map<std::string, std::vector<int>> collision_lines;
  const std::string prepared = prepareXml(xml, source_name, collision_lines);
  urdf::ModelInterfaceSharedPtr model;
  std::string reasons;
  bool logged_errors = false;
  {
    UrdfdomLog log;
    try {
      model = urdf::parseURDF(prepared);
    } catch (const std::exception& e) {
      throw ParseError(source_name, 0, std::string("malformed URDF: ") + e.what());
    }
    reasons = log.oneLine();
    logged_errors = log.errors();
  }
  if (!model || !model->getRoot()) {
    throw ParseError(
        source_name, 0,
        "malformed URDF: rejected by urdfdom" + (reasons.empty() ? std::string() : ": " + reasons));
  }
  checkKept(*model, collision_lines, source_name, reasons);
  if (logged_errors) {
    // urdfdom returned a model but said something was wrong: part of it may be missing.
    throw ParseError(source_name, 0, "malformed URDF: urdfdom reported errors: " + reasons);
  }

  Context ctx{source_name, fs::path(base_dir), options, collision_lines, {}};
  RobotModel result;
  result.name = model->getName();
  // Depth-first from the root; each link's pose composes the joint origins along its chain.
  std::vector<std::pair<urdf::LinkConstSharedPtr, Eigen::Isometry3d>> stack;
  stack.emplace_back(model->getRoot(), Eigen::Isometry3d::Identity());
  while (!stack.empty()) {
    const auto [link, pose] = stack.back();
    stack.pop_back();
    addLinkShapes(ctx, *link, pose, result.shapes);
    for (auto joint = link->child_joints.rbegin(); joint != link->child_joints.rend(); ++joint) {
      const urdf::LinkConstSharedPtr child = model->getLink((*joint)->child_link_name);
      if (!child) continue;
      stack.emplace_back(child, pose * toIsometry((*joint)->parent_to_joint_origin_transform));
    }
  }
  if (result.shapes.empty()) {
    throw ParseError(source_name, 0, "robot '" + result.name + "' has no collision geometry");
  }
  return result;
}

}  // namespace

RobotModel parseUrdf(const std::string& xml, const std::string& source_name,
                     const std::string& base_dir, const UrdfOptions& options) {
  try {
    return parseUrdfText(xml, source_name, base_dir, options);
  } catch (const ParseError& e) {
    // Messages quote link and robot names, attribute values and TinyXML's and urdfdom's words as
    // written, and those may hold line breaks: a message is one line.
    const std::string what = e.what();
    const std::string prefix =
        e.file() + (e.line() > 0 ? ":" + std::to_string(e.line()) : std::string()) + ": ";
    if (what.rfind(prefix, 0) != 0) throw;
    const std::string detail = what.substr(prefix.size());
    if (printable(detail) == detail) throw;
    throw ParseError(e.file(), e.line(), printable(detail));
  }
}

}  // namespace mrmp
