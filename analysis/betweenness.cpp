#include "mrmp/analysis/betweenness.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>

namespace mrmp {
namespace {

// The roadmap's adjacency as flat arrays the search loops index directly.
struct Csr {
  std::vector<std::uint32_t> offsets;
  std::vector<std::uint32_t> targets;
  std::vector<std::uint32_t> weights;  // empty: unweighted

  explicit Csr(const Roadmap& rm) {
    const std::size_t n = rm.numVertices();
    offsets.resize(n + 1);
    targets.resize(rm.numEdges());
    for (std::size_t v = 0; v <= n; ++v) {
      offsets[v] = v < n ? rm.edgesBegin(VertexId(v)) : std::uint32_t(rm.numEdges());
    }
    for (std::size_t e = 0; e < targets.size(); ++e) targets[e] = rm.target(EdgeId(e));
    if (!rm.unitDurations()) {
      weights.resize(rm.numEdges());
      for (std::size_t e = 0; e < weights.size(); ++e) weights[e] = rm.duration(EdgeId(e));
    }
  }
};

// Shortest-path counts grow exponentially with distance (a 1000 x 1000 open lattice has about
// 1e600 shortest paths corner to corner), beyond the range of any floating type. A search first
// runs with plain doubles; if a count reaches 2^kBlockBits it is redone with extended counts,
// val * 2^(kBlockBits * block) with val a double below 2^kBlockBits and block a small integer
// per vertex. A count's predecessors share its block in the common case, so sums need no scaling
// then.
constexpr int kBlockBits = 512;
constexpr double kBlockSize = 1.3407807929942597e154;  // 2^512

// 2^(kBlockBits * diff): the weight of a term from another block (0 below 2^-1024).
inline double blockScale(std::int32_t diff) {
  return diff == 0 ? 1.0 : diff < -2 ? 0.0 : std::ldexp(1.0, kBlockBits * diff);
}

// One thread's searches: per-vertex buffers reused for every source, and the thread's partial
// sum of dependencies. `val_` holds a vertex's shortest-path count during the forward search,
// then coef = (1 + dependency) / count during the backward pass (a vertex's count is not needed
// once its own dependency is known). With `linear`, each path from the source s to t adds
// d(s, v) / d(s, t) instead of 1 to the vertices v on it (Geisberger et al.'s linear scaling).
class Worker {
 public:
  Worker(const Csr& g, std::size_t n, bool linear)
      : g_(g), linear_(linear), val_(n), order_(n), acc_(n, 0.0) {
    if (g.weights.empty()) {
      dist32_.assign(n, kUnseen32);
    } else {
      dist64_.assign(n, kUnseen64);
    }
  }

  // Adds every vertex's dependency on source s to acc().
  void addSource(std::uint32_t s) {
    // Neighbouring sources tend to need the same kind of counts: start with the last kind.
    if (!extended_ && run<false>(s)) return;
    if (block_.empty()) block_.assign(val_.size(), 0);
    extended_ = true;
    run<true>(s);
  }

  const std::vector<double>& acc() const noexcept { return acc_; }

 private:
  static constexpr std::int32_t kUnseen32 = std::numeric_limits<std::int32_t>::max();
  static constexpr std::int64_t kUnseen64 = std::numeric_limits<std::int64_t>::max() / 4;
  // Vertices this far ahead in the queue (or behind, in the backward pass) are prefetched: on
  // roadmaps larger than the caches this saves a quarter of the time.
  static constexpr std::size_t kPrefetch = 16;

  // Ask for the cache lines a visit of v reads first: its adjacency, its count and `state`
  // (its distance in the forward pass, its sum in the backward pass).
  void prefetchVisit(std::uint32_t v, const void* state) const {
#if defined(__GNUC__)
    __builtin_prefetch(g_.targets.data() + g_.offsets[v]);
    __builtin_prefetch(state);
    __builtin_prefetch(val_.data() + v);
#else
    (void)v;
    (void)state;
#endif
  }

  // One source. Plain counts (Extended false): returns false, having done nothing, if a count
  // gets too large. Extended counts: always succeeds; notes whether extension was needed.
  template <bool Extended>
  bool run(std::uint32_t s) {
    if (g_.weights.empty()) {
      Bfs search(*this);
      return runWith<Extended>(s, search, dist32_.data(), kUnseen32,
                               [](std::uint32_t) { return 1; });
    }
    Dijkstra search(*this);
    const std::uint32_t* wt = g_.weights.data();
    return runWith<Extended>(s, search, dist64_.data(), kUnseen64,
                             [wt](std::uint32_t e) { return wt[e]; });
  }

  // run() with the search that suits the roadmap: its distances `dist` (reset to `unseen` for
  // the next source) and edge lengths `length(e)`.
  template <bool Extended, class Search, class Dist, class Length>
  bool runWith(std::uint32_t s, Search& search, Dist* dist, Dist unseen, Length length) {
    bool big = false;
    const std::size_t reached = forward<Extended>(s, big, search);
    if (!Extended && big) return reset(reached, dist, unseen), false;
    backward<Extended>(reached, dist, length);
    reset(reached, dist, unseen);
    if (Extended) extended_ = big;
    return true;
  }

  // Stores the count `sum` of v, from predecessors in blocks lo..hi (extended counts), and
  // tells whether it reached kBlockSize. `is_pred(e, u)` tells which neighbours precede v.
  template <bool Extended, class IsPred>
  bool storeCount(std::uint32_t v, double sum, std::int32_t lo, std::int32_t hi, IsPred is_pred) {
    if (!Extended) {
      val_[v] = sum;
      return sum >= kBlockSize;
    }
    if (lo < hi) {  // predecessors in different blocks: weigh each by its block
      const std::uint32_t* off = g_.offsets.data();
      const std::uint32_t* tgt = g_.targets.data();
      sum = 0.0;
      for (std::uint32_t e = off[v], end = off[v + 1]; e < end; ++e) {
        const std::uint32_t u = tgt[e];
        if (is_pred(e, u)) sum += val_[u] * blockScale(block_[u] - hi);
      }
    }
    const bool big = sum >= kBlockSize;
    if (big) {
      sum /= kBlockSize;
      ++hi;
    }
    val_[v] = sum;
    block_[v] = hi;
    return big || hi > 0;
  }

  // The forward pass from s, the same for both searches: vertices are settled in distance order
  // (search.next), and a vertex's count is pulled from its settled neighbours on shortest paths
  // while its edges are scanned (search.scan discovers or relaxes the others). Returns the
  // number of vertices reached (in order_, by distance, for the backward pass); sets `big` if a
  // count reached kBlockSize (plain: then stops early) or needed a block (extended).
  template <bool Extended, class Search>
  std::size_t forward(std::uint32_t s, bool& big, Search& search) {
    const std::uint32_t* off = g_.offsets.data();
    const std::uint32_t* tgt = g_.targets.data();
    const double* val = val_.data();
    const std::int32_t* block = block_.data();
    search.start(s);
    std::uint32_t v;
    while (search.next(v)) {
      double sum = v == s ? 1.0 : 0.0;
      std::int32_t lo = std::numeric_limits<std::int32_t>::max(), hi = 0;
      for (std::uint32_t e = off[v], end = off[v + 1]; e < end; ++e) {
        const std::uint32_t u = tgt[e];
        if (search.scan(e, u)) {
          sum += val[u];
          if (Extended) {
            lo = std::min(lo, block[u]);
            hi = std::max(hi, block[u]);
          }
        }
      }
      const bool is_big = storeCount<Extended>(v, sum, lo, hi, search.precedes());
      if (is_big) {
        big = true;
        if (!Extended) return search.stop();
      }
    }
    return search.reached();
  }

  // An entry of Dijkstra's heap: a vertex and a distance it was reached at.
  struct HeapEntry {
    std::int64_t d;
    std::uint32_t v;
  };

  // Unweighted: BFS with order_ as its queue; a vertex is settled when it is dequeued (its
  // neighbours one level closer are all final then).
  class Bfs {
   public:
    explicit Bfs(Worker& w) : w_(w), dist_(w.dist32_.data()), order_(w.order_.data()) {}
    void start(std::uint32_t s) {
      order_[0] = s;
      dist_[s] = 0;
      head_ = 0;
      tail_ = 1;
    }
    bool next(std::uint32_t& v) {
      if (head_ >= tail_) return false;
      if (head_ + kPrefetch < tail_) {
        const std::uint32_t ahead = order_[head_ + kPrefetch];
        w_.prefetchVisit(ahead, dist_ + ahead);
      }
      v = order_[head_++];
      closer_ = dist_[v] - 1;
      return true;
    }
    // Edge e of the vertex being settled leads to u: queues u if unseen; whether u precedes it.
    bool scan(std::uint32_t, std::uint32_t u) {
      const std::int32_t du = dist_[u];
      if (du == kUnseen32) {
        dist_[u] = closer_ + 2;
        order_[tail_++] = u;
        return false;
      }
      return du == closer_;
    }
    // Tells which neighbours (e, u) precede the vertex being settled (a copy: the search's own
    // state stays in registers).
    auto precedes() const {
      return [dist = dist_, closer = closer_](std::uint32_t, std::uint32_t u) {
        return dist[u] == closer;
      };
    }
    std::size_t reached() const { return tail_; }
    // Stops early: every vertex with a distance is in order_.
    std::size_t stop() const { return tail_; }

   private:
    Worker& w_;
    std::int32_t* dist_;
    std::uint32_t* order_;
    std::size_t head_ = 0, tail_ = 0;
    std::int32_t closer_ = 0;  // the distance of the predecessors of the vertex being settled
  };

  // Weighted: Dijkstra with a binary heap (lazy deletion); a vertex is settled when it leaves the
  // heap (unsettled neighbours are at least as far away then).
  class Dijkstra {
   public:
    explicit Dijkstra(Worker& w)
        : heap_(w.heap_),
          dist_(w.dist64_.data()),
          wt_(w.g_.weights.data()),
          order_(w.order_.data()) {}
    void start(std::uint32_t s) {
      heap_.clear();
      heap_.push_back({0, s});
      dist_[s] = 0;
      tail_ = 0;
    }
    bool next(std::uint32_t& v) {
      while (!heap_.empty()) {
        std::pop_heap(heap_.begin(), heap_.end(), later);
        const HeapEntry top = heap_.back();
        heap_.pop_back();
        if (top.d > dist_[top.v]) continue;
        v = top.v;
        order_[tail_++] = v;
        dv_ = top.d;
        return true;
      }
      return false;
    }
    // Edge e of the vertex being settled leads to u: relaxes u; whether u precedes it.
    bool scan(std::uint32_t e, std::uint32_t u) {
      const std::int64_t via = dv_ + wt_[e];
      if (via < dist_[u]) {
        dist_[u] = via;
        heap_.push_back({via, u});
        std::push_heap(heap_.begin(), heap_.end(), later);
        return false;
      }
      return dist_[u] + wt_[e] == dv_;
    }
    // Tells which neighbours (e, u) precede the vertex being settled.
    auto precedes() const {
      return [dist = dist_, wt = wt_, dv = dv_](std::uint32_t e, std::uint32_t u) {
        return dist[u] + wt[e] == dv;
      };
    }
    std::size_t reached() const { return tail_; }
    // Stops early: settled vertices are in order_; the others reached have a distance to reset
    // too.
    std::size_t stop() {
      for (const HeapEntry& h : heap_) dist_[h.v] = kUnseen64;
      return tail_;
    }

   private:
    static bool later(const HeapEntry& a, const HeapEntry& b) { return a.d > b.d; }
    std::vector<HeapEntry>& heap_;
    std::int64_t* dist_;
    const std::uint32_t* wt_;
    std::uint32_t* order_;
    std::size_t tail_ = 0;
    std::int64_t dv_ = 0;  // the distance of the vertex being settled
  };

  template <bool Extended, class Dist, class Length>
  void backward(std::size_t reached, const Dist* dist, Length length) {
    if (linear_) {
      backwardAs<Extended, true>(reached, dist, length);
    } else {
      backwardAs<Extended, false>(reached, dist, length);
    }
  }

  // Dependencies in reverse distance order, each pulled from the successors x of w (neighbours
  // one edge further from the source): delta(w) = count(w) * sum of (1 + delta(x)) / count(x).
  // Linear scaling: e(w) = count(w) * sum of (1 / d(x) + e(x)) / count(x), and w gets
  // d(w) * e(w). order_[0] is the source: its own dependency is not counted.
  template <bool Extended, bool Linear, class Dist, class Length>
  void backwardAs(std::size_t reached, const Dist* dist, Length length) {
    const std::uint32_t* off = g_.offsets.data();
    const std::uint32_t* tgt = g_.targets.data();
    const std::uint32_t* order = order_.data();
    const std::int32_t* block = block_.data();
    double* val = val_.data();
    double* acc = acc_.data();
    for (std::size_t i = reached; i-- > 1;) {
      if (i > kPrefetch) {
        const std::uint32_t behind = order[i - kPrefetch];
        prefetchVisit(behind, acc + behind);
      }
      const std::uint32_t w = order[i];
      const Dist dw = dist[w];
      double sum = 0.0;
      bool other_block = false;
      for (std::uint32_t e = off[w], end = off[w + 1]; e < end; ++e) {
        const std::uint32_t x = tgt[e];
        if (dist[x] == dw + length(e)) {
          sum += val[x];
          if (Extended) other_block |= block[x] != block[w];
        }
      }
      if (Extended && other_block) {  // successors in higher blocks
        sum = 0.0;
        for (std::uint32_t e = off[w], end = off[w + 1]; e < end; ++e) {
          const std::uint32_t x = tgt[e];
          if (dist[x] == dw + length(e)) sum += val[x] * blockScale(block[w] - block[x]);
        }
      }
      const double delta = val[w] * sum;
      if (Linear) {
        const double d = double(dw);
        acc[w] += d * delta;
        val[w] = (1.0 / d + delta) / val[w];
      } else {
        acc[w] += delta;
        val[w] = (1.0 + delta) / val[w];
      }
    }
  }

  template <class Dist>
  void reset(std::size_t reached, Dist* dist, Dist unseen) {
    for (std::size_t i = 0; i < reached; ++i) dist[order_[i]] = unseen;
  }

  const Csr& g_;
  bool linear_;
  std::vector<std::int32_t> dist32_;  // unweighted
  std::vector<std::int64_t> dist64_;  // weighted
  std::vector<double> val_;
  std::vector<std::int32_t> block_;  // extended counts only (allocated when first needed)
  std::vector<std::uint32_t> order_;
  std::vector<HeapEntry> heap_;
  std::vector<double> acc_;
  bool extended_ = false;  // the last source needed extended counts
};

// A uniform integer in [0, bound) from the raw generator output (rejection sampling, so the
// draw is the same with every standard library).
std::uint64_t uniformBelow(std::mt19937_64& rng, std::uint64_t bound) {
  const std::uint64_t limit =
      std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % bound;
  std::uint64_t x;
  do {
    x = rng();
  } while (x >= limit);
  return x % bound;
}

// `k` distinct vertices of 0..n-1 (a partial Fisher-Yates shuffle), in increasing order.
std::vector<VertexId> drawPivots(std::size_t n, std::size_t k, std::uint64_t seed) {
  std::vector<VertexId> all(n);
  std::iota(all.begin(), all.end(), VertexId(0));
  std::mt19937_64 rng(seed);
  for (std::size_t i = 0; i < k; ++i) {
    const std::size_t j = i + std::size_t(uniformBelow(rng, n - i));
    std::swap(all[i], all[j]);
  }
  all.resize(k);
  std::sort(all.begin(), all.end());
  return all;
}

std::vector<double> averageRanks(const std::vector<double>& x) {
  std::vector<std::size_t> idx(x.size());
  std::iota(idx.begin(), idx.end(), std::size_t(0));
  std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
  std::vector<double> rank(x.size());
  for (std::size_t i = 0; i < idx.size();) {
    std::size_t j = i;
    while (j + 1 < idx.size() && x[idx[j + 1]] == x[idx[i]]) ++j;
    const double r = 0.5 * double(i + j);
    for (std::size_t m = i; m <= j; ++m) rank[idx[m]] = r;
    i = j + 1;
  }
  return rank;
}

}  // namespace

double betweennessPairs(std::size_t n) { return n < 3 ? 0.0 : 0.5 * double(n - 1) * double(n - 2); }

std::vector<double> dependencySums(const Roadmap& roadmap, const std::vector<VertexId>& sources,
                                   unsigned threads, bool linear) {
  const std::size_t n = roadmap.numVertices();
  for (VertexId s : sources) {
    if (s >= n) throw std::invalid_argument("dependencySums: source is not a vertex");
  }
  std::vector<double> sums(n, 0.0);
  if (n == 0 || sources.empty()) return sums;
  threads = unsigned(std::clamp<std::size_t>(threads, 1, sources.size()));
  const Csr g(roadmap);
  std::vector<Worker> workers;
  workers.reserve(threads);
  for (unsigned t = 0; t < threads; ++t) workers.emplace_back(g, n, linear);
  std::vector<std::exception_ptr> errors(threads);
  // Thread t takes sources t, t + threads, ...: the same split, hence the same sums, every run.
  auto work = [&](unsigned t) {
    try {
      for (std::size_t i = t; i < sources.size(); i += threads) workers[t].addSource(sources[i]);
    } catch (...) {
      errors[t] = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work, t);
  work(0);
  for (auto& th : pool) th.join();
  for (const auto& e : errors) {
    if (e) std::rethrow_exception(e);
  }
  for (const Worker& w : workers) {
    for (std::size_t v = 0; v < n; ++v) sums[v] += w.acc()[v];
  }
  return sums;
}

BetweennessResult betweenness(const Roadmap& roadmap, const BetweennessParams& params) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t n = roadmap.numVertices();
  BetweennessResult result;
  result.weighted = !roadmap.unitDurations();
  std::vector<VertexId> sources;
  if (params.samples == 0 || params.samples >= n) {
    sources.resize(n);
    std::iota(sources.begin(), sources.end(), VertexId(0));
  } else {
    sources = drawPivots(n, params.samples, params.seed);
  }
  result.exact = sources.size() == n;
  result.sources = sources.size();
  result.threads = unsigned(
      std::clamp<std::size_t>(params.threads, 1, std::max<std::size_t>(1, sources.size())));
  const bool linear = !result.exact && params.scaling == SampleScaling::Linear;
  result.raw = dependencySums(roadmap, sources, result.threads, linear);
  // A sample stands for n / k times as many sources. Plain sums count each unordered pair from
  // both ends; linear scaling splits a pair's paths between its two ends.
  const double scale =
      sources.empty() ? 0.0 : (linear ? 1.0 : 0.5) * double(n) / double(sources.size());
  const double pairs = betweennessPairs(n);
  result.normalised.resize(n);
  for (std::size_t v = 0; v < n; ++v) {
    result.raw[v] *= scale;
    result.normalised[v] = pairs > 0 ? result.raw[v] / pairs : 0.0;
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

double spearmanCorrelation(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) {
    throw std::invalid_argument("spearmanCorrelation: samples of different lengths");
  }
  if (a.size() < 2) return 0.0;
  const std::vector<double> ra = averageRanks(a), rb = averageRanks(b);
  const double mean = 0.5 * double(a.size() - 1);
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double da = ra[i] - mean, db = rb[i] - mean;
    sab += da * db;
    saa += da * da;
    sbb += db * db;
  }
  if (saa == 0 || sbb == 0) return 0.0;
  return sab / std::sqrt(saa * sbb);
}

}  // namespace mrmp
