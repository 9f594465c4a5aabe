#include "mrmp/envs/map_generator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <queue>
#include <random>
#include <utility>
#include <vector>

#include "mrmp/error.hpp"

namespace mrmp {
namespace {

constexpr int kMaxSide = 4096;

/// The diagonal cost of the MovingAI tools (sqrt(2) cut after nine decimals). With it, the
/// optimal_length values of the benchmark's .scen files are reproduced digit for digit.
constexpr double kMovingAiSqrt2 = 1.414213562;

/// Seeded draws built on the raw output of std::mt19937_64, whose sequence the standard fixes;
/// the standard distributions are avoided because their algorithms are implementation-defined.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  /// Uniform in [0, n), n > 0, by rejection (no modulo bias).
  std::uint64_t below(std::uint64_t n) {
    const std::uint64_t threshold = (0 - n) % n;  // 2^64 mod n
    std::uint64_t r = engine_();
    while (r < threshold) r = engine_();
    return r % n;
  }

  /// Uniform index in [0, n), n > 0.
  std::size_t index(std::size_t n) { return std::size_t(below(std::uint64_t(n))); }

  /// Fisher-Yates shuffle.
  template <typename T>
  void shuffle(std::vector<T>& v) {
    for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[index(i)]);
  }

 private:
  std::mt19937_64 engine_;
};

/// Disjoint sets over 0..n-1.
class UnionFind {
 public:
  explicit UnionFind(std::size_t n) : parent_(n) {
    std::iota(parent_.begin(), parent_.end(), std::size_t(0));
  }
  std::size_t find(std::size_t a) {
    while (parent_[a] != a) a = parent_[a] = parent_[parent_[a]];
    return a;
  }
  /// Joins the sets of a and b; false if they were already one set.
  bool unite(std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if (a == b) return false;
    parent_[b] = a;
    return true;
  }

 private:
  std::vector<std::size_t> parent_;
};

constexpr int kDx[4] = {1, -1, 0, 0};
constexpr int kDy[4] = {0, 0, 1, -1};

/// Checks whether blocking a cell keeps the passable cells of a map connected.
class CutChecker {
 public:
  explicit CutChecker(const GridMap& map)
      : map_(map),
        mark_(std::size_t(map.width()) * map.height(), 0),
        owner_(std::size_t(map.width()) * map.height(), 0) {}

  /// Whether blocking passable cell (x, y) leaves the other passable cells connected, assuming
  /// they are connected now.
  bool canBlock(int x, int y) {
    int nx[4], ny[4];
    int count = 0;
    for (int d = 0; d < 4; ++d) {
      if (map_.passable(x + kDx[d], y + kDy[d])) {
        nx[count] = x + kDx[d];
        ny[count] = y + kDy[d];
        ++count;
      }
    }
    return count <= 1 || connectedWithout(x, y, nx, ny, count);
  }

 private:
  /// Whether the `count` passable neighbours (nx, ny) of (x, y) stay joined once (x, y) is
  /// blocked. A breadth-first search grows from each neighbour in turn and searches that touch
  /// merge; the answer is known when all have merged (joined) or one group runs out of cells (cut
  /// off), which costs about the size of the smaller side instead of the whole map.
  bool connectedWithout(int x, int y, const int* nx, const int* ny, int count) {
    if (++stamp_ == 0) {
      std::fill(mark_.begin(), mark_.end(), 0);
      stamp_ = 1;
    }
    const int w = map_.width();
    int parent[4] = {0, 1, 2, 3};
    const auto root = [&parent](int i) {
      while (parent[i] != i) i = parent[i];
      return i;
    };
    std::size_t head[4] = {};
    for (int i = 0; i < count; ++i) {
      const int c = ny[i] * w + nx[i];
      queue_[i].assign(1, c);
      mark_[std::size_t(c)] = stamp_;
      owner_[std::size_t(c)] = std::uint8_t(i);
    }
    int groups = count;
    while (true) {
      for (int i = 0; i < count; ++i) {
        if (head[i] == queue_[i].size()) continue;
        const int c = queue_[i][head[i]++];
        for (int d = 0; d < 4; ++d) {
          const int ax = c % w + kDx[d], ay = c / w + kDy[d];
          if (!map_.passable(ax, ay) || (ax == x && ay == y)) continue;
          const std::size_t a = std::size_t(ay) * w + ax;
          if (mark_[a] != stamp_) {
            mark_[a] = stamp_;
            owner_[a] = std::uint8_t(i);
            queue_[i].push_back(int(a));
          } else if (root(owner_[a]) != root(i)) {
            parent[root(owner_[a])] = root(i);
            if (--groups == 1) return true;
          }
        }
      }
      for (int r = 0; r < count; ++r) {
        if (root(r) != r) continue;
        bool exhausted = true;
        for (int i = 0; i < count; ++i) {
          if (root(i) == r && head[i] < queue_[i].size()) exhausted = false;
        }
        if (exhausted) return false;
      }
    }
  }

  const GridMap& map_;
  std::vector<std::uint32_t> mark_;  ///< == stamp_: reached by the current search
  std::vector<std::uint8_t> owner_;  ///< which neighbour's search reached the cell
  std::uint32_t stamp_ = 0;
  std::vector<int> queue_[4];
};

GridMap randomMap(const MapGenParams& p, Rng& rng) {
  GridMap map(p.width, p.height);
  const long long cells = (long long)p.width * p.height;
  const long long target =
      std::min(std::llround(p.obstacles_pct / 100.0 * double(cells)), cells - 1);
  std::vector<int> pending(static_cast<std::size_t>(cells));
  std::iota(pending.begin(), pending.end(), 0);
  rng.shuffle(pending);
  CutChecker checker(map);
  long long blocked = 0;
  // Every pass blocks at least one cell (a connected set of two or more cells always has a
  // cell whose removal keeps it connected), so the loop ends with exactly `target` obstacles.
  while (blocked < target) {
    std::vector<int> rejected;
    for (std::size_t i = 0; i < pending.size(); ++i) {
      if (blocked == target) break;
      const int x = pending[i] % p.width, y = pending[i] / p.width;
      if (checker.canBlock(x, y)) {
        map.setBlocked(x, y);
        ++blocked;
      } else {
        rejected.push_back(pending[i]);
      }
    }
    pending = std::move(rejected);
  }
  return map;
}

/// The layout shared by room and maze maps: walls one cell thick on every line x or y that is a
/// multiple of `pitch`, leaving blocks of (pitch - 1)^2 cells, cut short by the far map edges.
struct BlockLayout {
  int pitch = 0;
  int cols = 0;  ///< blocks across
  int rows = 0;  ///< blocks down

  BlockLayout(int width, int height, int inner)
      : pitch(inner + 1),
        cols((width - 1 + inner) / (inner + 1)),
        rows((height - 1 + inner) / (inner + 1)) {}

  /// First cell of block index `i` along an axis.
  int first(int i) const { return i * pitch + 1; }
  /// Cells of block `i` along an axis of `length` cells.
  int span(int i, int length) const { return std::min(pitch - 1, length - first(i)); }
  /// Block id of (col, row).
  std::size_t id(int col, int row) const { return std::size_t(row) * cols + col; }

  /// Blocks every wall line of `map`.
  void drawWalls(GridMap& map) const {
    for (int y = 0; y < map.height(); ++y) {
      for (int x = 0; x < map.width(); ++x) {
        if (x % pitch == 0 || y % pitch == 0) map.setBlocked(x, y);
      }
    }
  }
};

/// A wall between two neighbouring blocks: the one at (col, row) and the next one to the right
/// (`right`) or below.
struct BlockEdge {
  int col;
  int row;
  bool right;
};

/// Clears the cells at offsets [from, from + length) along the wall of `e`.
void openWall(GridMap& map, const BlockLayout& layout, const BlockEdge& e, int from, int length) {
  for (int k = from; k < from + length; ++k) {
    if (e.right) {
      map.setBlocked((e.col + 1) * layout.pitch, layout.first(e.row) + k, false);
    } else {
      map.setBlocked(layout.first(e.col) + k, (e.row + 1) * layout.pitch, false);
    }
  }
}

/// Cells along the wall of `e` that face both blocks.
int wallLength(const GridMap& map, const BlockLayout& layout, const BlockEdge& e) {
  return e.right ? layout.span(e.row, map.height()) : layout.span(e.col, map.width());
}

GridMap roomMap(const MapGenParams& p, Rng& rng) {
  GridMap map(p.width, p.height);
  const BlockLayout layout(p.width, p.height, p.room_size);
  layout.drawWalls(map);
  std::vector<BlockEdge> edges;
  for (int row = 0; row < layout.rows; ++row) {
    for (int col = 0; col < layout.cols; ++col) {
      if (col + 1 < layout.cols) edges.push_back({col, row, true});
      if (row + 1 < layout.rows) edges.push_back({col, row, false});
    }
  }
  rng.shuffle(edges);
  UnionFind rooms(layout.id(0, layout.rows));
  for (const BlockEdge& e : edges) {
    const std::size_t a = layout.id(e.col, e.row);
    const std::size_t b = e.right ? layout.id(e.col + 1, e.row) : layout.id(e.col, e.row + 1);
    const bool tree_edge = rooms.unite(a, b);
    if (!tree_edge && rng.below(4) != 0) continue;
    openWall(map, layout, e, int(rng.index(std::size_t(wallLength(map, layout, e)))), 1);
  }
  return map;
}

GridMap mazeMap(const MapGenParams& p, Rng& rng) {
  GridMap map(p.width, p.height);
  const BlockLayout layout(p.width, p.height, p.corridor_width);
  layout.drawWalls(map);
  std::vector<char> visited(layout.id(0, layout.rows), 0);
  std::vector<std::pair<int, int>> stack;
  const std::size_t start = rng.index(visited.size());
  stack.emplace_back(int(start % layout.cols), int(start / layout.cols));
  visited[start] = 1;
  while (!stack.empty()) {
    const auto [col, row] = stack.back();
    BlockEdge options[4];
    std::pair<int, int> next[4];
    int count = 0;
    for (int d = 0; d < 4; ++d) {
      const int c = col + kDx[d], r = row + kDy[d];
      if (c < 0 || r < 0 || c >= layout.cols || r >= layout.rows || visited[layout.id(c, r)]) {
        continue;
      }
      options[count] = kDx[d] != 0 ? BlockEdge{std::min(col, c), row, true}
                                   : BlockEdge{col, std::min(row, r), false};
      next[count++] = {c, r};
    }
    if (count == 0) {
      stack.pop_back();
      continue;
    }
    const std::size_t pick = rng.index(std::size_t(count));
    openWall(map, layout, options[pick], 0, wallLength(map, layout, options[pick]));
    visited[layout.id(next[pick].first, next[pick].second)] = 1;
    stack.push_back(next[pick]);
  }
  return map;
}

/// "20" for 20.0, "12.5" for 12.5.
std::string formatNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

/// 4-connected component labels of the passable cells (-1 for blocked) and component sizes.
std::vector<int> componentLabels(const GridMap& map, std::vector<std::size_t>& sizes) {
  const int w = map.width(), h = map.height();
  std::vector<int> label(std::size_t(w) * h, -1);
  std::vector<int> stack;
  sizes.clear();
  for (int start = 0; start < w * h; ++start) {
    if (label[std::size_t(start)] != -1 || map.blocked(start % w, start / w)) continue;
    const int comp = int(sizes.size());
    sizes.push_back(0);
    label[std::size_t(start)] = comp;
    stack.assign(1, start);
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      ++sizes.back();
      for (int d = 0; d < 4; ++d) {
        const int ax = c % w + kDx[d], ay = c / w + kDy[d];
        if (!map.passable(ax, ay) || label[std::size_t(ay) * w + ax] != -1) continue;
        label[std::size_t(ay) * w + ax] = comp;
        stack.push_back(ay * w + ax);
      }
    }
  }
  return label;
}

}  // namespace

double octileDistance(const GridMap& map, int sx, int sy, int gx, int gy) {
  if (map.blocked(sx, sy) || map.blocked(gx, gy)) return -1.0;
  // Costs are kept as counts of straight and diagonal moves, so a length is always computed as
  // a + b * kMovingAiSqrt2, whatever the order in which the search found the moves.
  const int w = map.width();
  struct Cost {
    int straight = -1;  ///< -1: not reached yet
    int diagonal = 0;
    double length = 0.0;
  };
  std::vector<Cost> best(std::size_t(w) * map.height());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  best[std::size_t(sy) * w + sx] = {0, 0, 0.0};
  open.emplace(0.0, sy * w + sx);
  const int goal = gy * w + gx;
  while (!open.empty()) {
    const auto [length, c] = open.top();
    open.pop();
    const Cost cost = best[std::size_t(c)];
    if (length != cost.length) continue;
    if (c == goal) return length;
    const int x = c % w, y = c / w;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if ((dx == 0 && dy == 0) || !map.passable(x + dx, y + dy)) continue;
        const bool diag = dx != 0 && dy != 0;
        if (diag && (map.blocked(x + dx, y) || map.blocked(x, y + dy))) continue;
        Cost next{cost.straight + (diag ? 0 : 1), cost.diagonal + (diag ? 1 : 0), 0.0};
        next.length = next.straight + next.diagonal * kMovingAiSqrt2;
        Cost& old = best[std::size_t(y + dy) * w + (x + dx)];
        if (old.straight >= 0 && old.length <= next.length) continue;
        old = next;
        open.emplace(next.length, (y + dy) * w + (x + dx));
      }
    }
  }
  return -1.0;
}

MapKind parseMapKind(const std::string& text) {
  if (text == "empty") return MapKind::Empty;
  if (text == "random") return MapKind::Random;
  if (text == "room") return MapKind::Room;
  if (text == "maze") return MapKind::Maze;
  throw InputError("unknown map kind '" + text + "' (expected empty, random, room or maze)");
}

std::string mapKindName(MapKind kind) {
  switch (kind) {
    case MapKind::Empty:
      return "empty";
    case MapKind::Random:
      return "random";
    case MapKind::Room:
      return "room";
    case MapKind::Maze:
      return "maze";
  }
  return "unknown";
}

GridMap generateMap(const MapGenParams& p) {
  const auto inRange = [](int v, int lo, int hi) { return v >= lo && v <= hi; };
  if (!inRange(p.width, 2, kMaxSide) || !inRange(p.height, 2, kMaxSide)) {
    throw InputError("map size " + std::to_string(p.width) + "x" + std::to_string(p.height) +
                     " is outside [2, " + std::to_string(kMaxSide) + "] per side");
  }
  const std::string size = std::to_string(p.width) + "-" + std::to_string(p.height);
  Rng rng(p.seed);
  GridMap map;
  std::string name;
  switch (p.kind) {
    case MapKind::Empty:
      map = GridMap(p.width, p.height);
      name = "empty-" + size;
      break;
    case MapKind::Random:
      if (!(p.obstacles_pct >= 0.0 && p.obstacles_pct <= 90.0)) {
        throw InputError("obstacle percentage " + formatNumber(p.obstacles_pct) +
                         " is outside [0, 90]");
      }
      map = randomMap(p, rng);
      name = "random-" + size + "-" + formatNumber(p.obstacles_pct);
      break;
    case MapKind::Room:
      if (!inRange(p.room_size, 1, kMaxSide)) {
        throw InputError("room size " + std::to_string(p.room_size) + " is outside [1, " +
                         std::to_string(kMaxSide) + "]");
      }
      map = roomMap(p, rng);
      name = "room-" + size + "-" + std::to_string(p.room_size);
      break;
    case MapKind::Maze:
      if (!inRange(p.corridor_width, 1, kMaxSide)) {
        throw InputError("corridor width " + std::to_string(p.corridor_width) + " is outside [1, " +
                         std::to_string(kMaxSide) + "]");
      }
      map = mazeMap(p, rng);
      name = "maze-" + size + "-" + std::to_string(p.corridor_width);
      break;
  }
  map.setName(std::move(name));
  return map;
}

Scenario generateScenario(const GridMap& map, const std::string& map_file_name, int agents,
                          std::uint64_t seed) {
  if (agents < 1) {
    throw InputError("a scenario needs at least one agent, got " + std::to_string(agents));
  }
  const int w = map.width();
  std::vector<std::size_t> sizes;
  const std::vector<int> label = componentLabels(map, sizes);
  // A region of s >= 2 cells holds up to s agents (the goals a derangement of the starts);
  // a lone cell holds none.
  std::vector<int> eligible;
  std::vector<std::vector<int>> pools(sizes.size());
  std::vector<int> pool_pos(label.size(), -1);
  for (std::size_t c = 0; c < label.size(); ++c) {
    if (label[c] < 0 || sizes[std::size_t(label[c])] < 2) continue;
    eligible.push_back(int(c));
    auto& pool = pools[std::size_t(label[c])];
    pool_pos[c] = int(pool.size());
    pool.push_back(int(c));
  }
  if (std::size_t(agents) > eligible.size()) {
    throw InputError("cannot place " + std::to_string(agents) + " agents on map '" + map_file_name +
                     "': it has " + std::to_string(eligible.size()) +
                     " free cells in connected regions of two or more cells");
  }
  Rng rng(seed);
  rng.shuffle(eligible);
  std::vector<int> starts(eligible.begin(), eligible.begin() + agents);
  std::vector<int> goals(std::size_t(agents), -1);
  const auto takeFromPool = [&](std::vector<int>& pool, std::size_t i) {
    const int cell = pool[i];
    pool[i] = pool.back();
    pool_pos[std::size_t(pool[i])] = int(i);
    pool.pop_back();
    pool_pos[std::size_t(cell)] = -1;
    return cell;
  };
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const int start = starts[i];
    auto& pool = pools[std::size_t(label[std::size_t(start)])];
    std::size_t choices = pool.size();
    if (const int at = pool_pos[std::size_t(start)]; at >= 0) {
      // Move the agent's own start to the back of the pool so it is never drawn.
      std::swap(pool[std::size_t(at)], pool.back());
      pool_pos[std::size_t(pool[std::size_t(at)])] = at;
      pool_pos[std::size_t(start)] = int(pool.size()) - 1;
      --choices;
    }
    if (choices > 0) {
      goals[i] = takeFromPool(pool, rng.index(choices));
      continue;
    }
    // Only the agent's own start is left in its region: swap goals with the latest agent of the
    // region, who takes this start as its goal (its own start is different).
    std::size_t j = i - 1;
    while (label[std::size_t(starts[j])] != label[std::size_t(start)]) --j;
    goals[i] = goals[j];
    goals[j] = takeFromPool(pool, pool.size() - 1);
  }
  Scenario scenario;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    ScenarioEntry e;
    e.map = map_file_name;
    e.map_width = w;
    e.map_height = map.height();
    e.start_x = starts[i] % w;
    e.start_y = starts[i] / w;
    e.goal_x = goals[i] % w;
    e.goal_y = goals[i] / w;
    e.optimal_length = octileDistance(map, e.start_x, e.start_y, e.goal_x, e.goal_y);
    e.bucket = int(std::floor(e.optimal_length / 4.0));
    e.line = int(i) + 2;
    scenario.entries.push_back(std::move(e));
  }
  return scenario;
}

}  // namespace mrmp
