#include "mrmp/envs/movingai.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <unordered_map>
#include <utility>

#include "mrmp/error.hpp"

namespace mrmp {
namespace {

/// Reads every line of `path`, without the line terminators (`\n` or `\r\n`).
/// Throws ParseError with line 0 when the file cannot be opened or is empty.
std::vector<std::string> readLines(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path, 0, "cannot open file");
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(std::move(line));
  }
  if (in.bad()) throw ParseError(path, 0, "read error");
  if (lines.empty()) throw ParseError(path, 0, "empty file");
  return lines;
}

/// Splits `line` on runs of spaces and tabs.
std::vector<std::string> splitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t begin = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > begin) fields.push_back(line.substr(begin, i - begin));
  }
  return fields;
}

/// Whether `line` holds nothing but spaces and tabs.
bool isBlank(const std::string& line) { return splitFields(line).empty(); }

/// Parses the whole of `text` as a base-10 int (from_chars: locale independent).
bool parseInt(const std::string& text, int& value) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc() && ptr == end;
}

/// Parses the whole of `text` as a finite double.
bool parseDouble(const std::string& text, double& value) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc() && ptr == end && std::isfinite(value);
}

/// Checks that line `index` (0-based) of `lines` is `<key> <positive int>` and returns the int.
int parseDimension(const std::string& path, const std::vector<std::string>& lines,
                   std::size_t index, const std::string& key) {
  const int line_no = int(index) + 1;
  if (index >= lines.size()) {
    throw ParseError(path, line_no, "file ends before the '" + key + " N' header line");
  }
  const auto fields = splitFields(lines[index]);
  if (fields.empty() || fields[0] != key) {
    throw ParseError(path, line_no, "expected '" + key + " N', found '" + lines[index] + "'");
  }
  int value = 0;
  if (fields.size() != 2 || !parseInt(fields[1], value)) {
    throw ParseError(path, line_no,
                     "'" + key + "' needs one integer, found '" + lines[index] + "'");
  }
  if (value <= 0) {
    throw ParseError(path, line_no, "'" + key + "' must be positive, found " + fields[1]);
  }
  return value;
}

/// Checks that line `index` (0-based) of `lines` is exactly `expected` (up to blanks around).
void expectHeaderLine(const std::string& path, const std::vector<std::string>& lines,
                      std::size_t index, const std::vector<std::string>& expected,
                      const std::string& text) {
  const int line_no = int(index) + 1;
  if (index >= lines.size()) {
    throw ParseError(path, line_no, "file ends before the '" + text + "' header line");
  }
  if (splitFields(lines[index]) != expected) {
    throw ParseError(path, line_no, "expected '" + text + "', found '" + lines[index] + "'");
  }
}

/// What a .map character stands for.
enum class CellChar { Passable, Blocked, Unknown };

/// Classifies a .map character: `.`, `G`, `S` passable; `@`, `O`, `T`, `W` blocked.
CellChar classify(char c) {
  switch (c) {
    case '.':
    case 'G':
    case 'S':
      return CellChar::Passable;
    case '@':
    case 'O':
    case 'T':
    case 'W':
      return CellChar::Blocked;
    default:
      return CellChar::Unknown;
  }
}

/// A printable description of a character for error messages.
std::string describeChar(char c) {
  const auto u = static_cast<unsigned char>(c);
  if (u >= 0x20 && u < 0x7f) return std::string("'") + c + "'";
  char buf[16];
  std::snprintf(buf, sizeof buf, "byte 0x%02x", unsigned(u));
  return buf;
}

/// "(x, y)".
std::string cellText(int x, int y) {
  return "(" + std::to_string(x) + ", " + std::to_string(y) + ")";
}

/// Parses one non-blank .scen line (1-based `line_no`) into an entry.
ScenarioEntry parseScenarioLine(const std::string& path, int line_no, const std::string& line) {
  const auto f = splitFields(line);
  if (f.size() != 9) {
    throw ParseError(path, line_no,
                     "expected 9 fields (bucket map width height start_x start_y goal_x goal_y "
                     "optimal_length), found " +
                         std::to_string(f.size()));
  }
  ScenarioEntry e;
  e.line = line_no;
  e.map = f[1];
  const std::pair<const char*, int*> ints[] = {{"bucket", &e.bucket},     {"width", &e.map_width},
                                               {"height", &e.map_height}, {"start_x", &e.start_x},
                                               {"start_y", &e.start_y},   {"goal_x", &e.goal_x},
                                               {"goal_y", &e.goal_y}};
  const std::size_t columns[] = {0, 2, 3, 4, 5, 6, 7};
  for (std::size_t i = 0; i < 7; ++i) {
    const std::string& text = f[columns[i]];
    if (!parseInt(text, *ints[i].second)) {
      throw ParseError(path, line_no,
                       std::string(ints[i].first) + " must be an integer, found '" + text + "'");
    }
    if (*ints[i].second < 0) {
      throw ParseError(path, line_no,
                       std::string(ints[i].first) + " must not be negative, found " + text);
    }
  }
  if (e.map_width == 0 || e.map_height == 0) {
    throw ParseError(path, line_no, "map width and height must be positive");
  }
  if (!parseDouble(f[8], e.optimal_length) || e.optimal_length < 0.0) {
    throw ParseError(path, line_no,
                     "optimal_length must be a non-negative number, found '" + f[8] + "'");
  }
  return e;
}

}  // namespace

GridMap loadMovingAiMap(const std::string& path) {
  const auto lines = readLines(path);
  expectHeaderLine(path, lines, 0, {"type", "octile"}, "type octile");
  const int height = parseDimension(path, lines, 1, "height");
  const int width = parseDimension(path, lines, 2, "width");
  expectHeaderLine(path, lines, 3, {"map"}, "map");

  constexpr std::size_t kHeader = 4;
  const std::size_t rows_present = lines.size() - kHeader;
  if (rows_present < std::size_t(height)) {
    // Blank lines where rows should be are reported as rows of the wrong length below, so only
    // a file that really stops early is reported here.
    throw ParseError(path, int(lines.size()) + 1,
                     "file ends after " + std::to_string(rows_present) + " of " +
                         std::to_string(height) + " map rows");
  }
  // Rows are checked before the grid is allocated, so the declared size cannot exceed the file.
  for (int y = 0; y < height; ++y) {
    const std::string& row = lines[kHeader + y];
    const int line_no = int(kHeader) + y + 1;
    if (row.size() != std::size_t(width)) {
      throw ParseError(path, line_no,
                       "map row " + std::to_string(y) + " has " + std::to_string(row.size()) +
                           " characters, expected " + std::to_string(width));
    }
    for (int x = 0; x < width; ++x) {
      if (classify(row[std::size_t(x)]) == CellChar::Unknown) {
        throw ParseError(path, line_no,
                         "unknown map character " + describeChar(row[std::size_t(x)]) +
                             " at column " + std::to_string(x));
      }
    }
  }
  for (std::size_t i = kHeader + height; i < lines.size(); ++i) {
    if (!isBlank(lines[i])) {
      throw ParseError(path, int(i) + 1,
                       "unexpected text after the " + std::to_string(height) + " map rows");
    }
  }

  GridMap map(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      if (classify(lines[kHeader + y][std::size_t(x)]) == CellChar::Blocked) map.setBlocked(x, y);
    }
  }
  map.setName(std::filesystem::path(path).stem().string());
  return map;
}

void saveMovingAiMap(const GridMap& map, const std::string& path) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError("cannot write map file " + path);
  out << "type octile\nheight " << map.height() << "\nwidth " << map.width() << "\nmap\n";
  std::string row(std::size_t(map.width()), '.');
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) row[std::size_t(x)] = map.blocked(x, y) ? '@' : '.';
    out << row << '\n';
  }
  out.flush();
  if (!out) throw InputError("error while writing map file " + path);
}

Scenario loadMovingAiScenario(const std::string& path) {
  const auto lines = readLines(path);
  const auto version = splitFields(lines[0]);
  if (version.size() != 2 || version[0] != "version" ||
      (version[1] != "1" && version[1] != "1.0")) {
    throw ParseError(path, 1, "expected 'version 1', found '" + lines[0] + "'");
  }
  Scenario scenario;
  scenario.file = path;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    if (isBlank(lines[i])) continue;
    scenario.entries.push_back(parseScenarioLine(path, int(i) + 1, lines[i]));
  }
  return scenario;
}

void saveMovingAiScenario(const Scenario& scenario, const std::string& path) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError("cannot write scenario file " + path);
  out << "version 1\n";
  for (const ScenarioEntry& e : scenario.entries) {
    char length[64];
    std::snprintf(length, sizeof length, "%.8f", e.optimal_length);
    out << e.bucket << '\t' << e.map << '\t' << e.map_width << '\t' << e.map_height << '\t'
        << e.start_x << '\t' << e.start_y << '\t' << e.goal_x << '\t' << e.goal_y << '\t' << length
        << '\n';
  }
  out.flush();
  if (!out) throw InputError("error while writing scenario file " + path);
}

std::string scenarioMapName(const std::string& column) {
  // Both separators: a scenario written on Windows may name "maps\x.map".
  const std::size_t slash = column.find_last_of("/\\");
  std::string name = slash == std::string::npos ? column : column.substr(slash + 1);
  const std::size_t dot = name.rfind('.');
  if (dot != std::string::npos && dot > 0) name.erase(dot);
  return name;
}

void checkScenarioMap(const Scenario& scenario, const std::string& map_name, std::size_t entries) {
  if (map_name.empty()) return;
  const std::size_t n = std::min(entries, scenario.entries.size());
  for (std::size_t i = 0; i < n; ++i) {
    const ScenarioEntry& e = scenario.entries[i];
    if (e.map.empty() || scenarioMapName(e.map) == map_name) continue;
    throw ParseError(scenario.file, e.line,
                     "map name '" + e.map + "' does not match the map '" + map_name +
                         "' (compared by file name)");
  }
}

std::vector<ScenarioEntry> scenarioAgents(const Scenario& scenario, const GridMap& map,
                                          int agents) {
  const int available = int(scenario.entries.size());
  if (agents < 1 || agents > available) {
    throw ParseError(scenario.file, 0,
                     "asks for " + std::to_string(agents) + " agents but the file has " +
                         std::to_string(available));
  }
  if (!scenario.file.empty()) checkScenarioMap(scenario, map.name(), std::size_t(agents));
  std::vector<ScenarioEntry> result(scenario.entries.begin(), scenario.entries.begin() + agents);
  std::unordered_map<long long, int> start_owner;
  std::unordered_map<long long, int> goal_owner;
  const auto key = [&map](int x, int y) { return (long long)y * map.width() + x; };
  const auto checkCell = [&](const ScenarioEntry& e, int agent, int x, int y, const char* what) {
    if (!map.inside(x, y)) {
      throw ParseError(scenario.file, e.line,
                       std::string(what) + " " + cellText(x, y) + " of agent " +
                           std::to_string(agent) + " is outside the " +
                           std::to_string(map.width()) + "x" + std::to_string(map.height()) +
                           " map");
    }
    if (map.blocked(x, y)) {
      throw ParseError(scenario.file, e.line,
                       std::string(what) + " " + cellText(x, y) + " of agent " +
                           std::to_string(agent) + " is on a blocked cell");
    }
  };
  const auto checkUnique = [&](std::unordered_map<long long, int>& owner, const ScenarioEntry& e,
                               int agent, int x, int y, const char* what) {
    const auto [it, inserted] = owner.emplace(key(x, y), agent);
    if (!inserted) {
      const ScenarioEntry& other = result[std::size_t(it->second)];
      throw ParseError(scenario.file, e.line,
                       "agent " + std::to_string(agent) + " has the same " + what + " " +
                           cellText(x, y) + " as agent " + std::to_string(it->second) + " (line " +
                           std::to_string(other.line) + ")");
    }
  };
  for (int i = 0; i < agents; ++i) {
    const ScenarioEntry& e = result[std::size_t(i)];
    if (e.map_width != map.width() || e.map_height != map.height()) {
      throw ParseError(scenario.file, e.line,
                       "scenario map size " + std::to_string(e.map_width) + "x" +
                           std::to_string(e.map_height) + " does not match the " +
                           std::to_string(map.width()) + "x" + std::to_string(map.height()) +
                           " map" + (map.name().empty() ? "" : " '" + map.name() + "'"));
    }
    checkCell(e, i, e.start_x, e.start_y, "start");
    checkCell(e, i, e.goal_x, e.goal_y, "goal");
    checkUnique(start_owner, e, i, e.start_x, e.start_y, "start");
    checkUnique(goal_owner, e, i, e.goal_x, e.goal_y, "goal");
  }
  return result;
}

}  // namespace mrmp
