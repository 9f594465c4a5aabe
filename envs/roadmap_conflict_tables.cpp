// Building the conflict tables of one pair of robot types: the rows of the first type shared
// among threads, the candidate pairs of each row from the broadphase, every hit stored in both
// orders as compressed sorted rows.

#include "mrmp/envs/roadmap_conflict_tables.hpp"

#include <atomic>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <utility>

#include "mrmp/envs/roadmap_conflict_pairs.hpp"
#include "mrmp/error.hpp"

namespace mrmp::detail {
namespace {

// Rows handed to a thread at a time, between two termination checks.
constexpr std::uint32_t kRowBlock = 8;

// A conflict between place i of one type and place j of the other.
using Hit = std::pair<std::uint32_t, std::uint32_t>;

// Calls row(i, hits) for every row i < rows on up to `threads` threads, each appending to a list
// of its own; returns the lists. The first exception of any thread (Interrupted included) stops
// the others and is rethrown.
template <class F>
std::vector<std::vector<Hit>> parallelRows(std::uint32_t rows, unsigned threads,
                                           const Termination* termination, const F& row) {
  threads = std::max(1u, std::min(threads, rows / kRowBlock + 1));
  std::vector<std::vector<Hit>> hits(threads);
  std::atomic<std::uint32_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex mutex;
  std::exception_ptr error;
  auto work = [&](unsigned t) {
    try {
      while (!failed.load(std::memory_order_relaxed)) {
        const std::uint32_t begin = next.fetch_add(kRowBlock);
        if (begin >= rows) return;
        throwIfStopped(termination, kConflictTablesStep);
        const std::uint32_t end = std::min(rows, begin + kRowBlock);
        for (std::uint32_t i = begin; i < end; ++i) row(i, hits[t]);
      }
    } catch (...) {
      const std::lock_guard<std::mutex> lock(mutex);
      if (!error) error = std::current_exception();
      failed = true;
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) {
    try {
      pool.emplace_back(work, t);
    } catch (const std::system_error&) {
      break;  // no more threads to be had: the others share the rows
    }
  }
  work(0);
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  return hits;
}

// Rows of both orders from the hits (for one type with itself: `same`, rows only).
void addHits(const std::vector<std::vector<Hit>>& hits, bool same,
             std::vector<std::vector<std::uint32_t>>& rows,
             std::vector<std::vector<std::uint32_t>>& cols) {
  for (const auto& list : hits) {
    for (const auto& [i, j] : list) {
      rows[i].push_back(j);
      (same ? rows[j] : cols[j]).push_back(i);
    }
  }
}

void toRows(std::vector<std::vector<std::uint32_t>>& rows, std::vector<std::uint32_t>& offsets,
            std::vector<std::uint32_t>& hits) {
  offsets.assign(rows.size() + 1, 0);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    std::sort(rows[i].begin(), rows[i].end());
    rows[i].erase(std::unique(rows[i].begin(), rows[i].end()), rows[i].end());
    offsets[i + 1] = offsets[i] + std::uint32_t(rows[i].size());
  }
  hits.clear();
  hits.reserve(offsets.back());
  for (auto& r : rows) hits.insert(hits.end(), r.begin(), r.end());
}

}  // namespace

void buildConflictTables(const RoadmapPlaces& a, const RoadmapPlaces& b, EdgeCheck edge_check,
                         unsigned threads, const Termination* termination, ConflictTable& ab,
                         ConflictTable& ba) {
  const TypePair pair(a, b, edge_check);
  std::vector<std::vector<std::uint32_t>> rows(a.num_states), cols(pair.same ? 0 : b.num_states);
  {
    const DiscGrid grid(a.state_disc, b.state_disc);
    const auto hits = parallelRows(a.num_states, threads, termination,
                                   [&](std::uint32_t i, std::vector<Hit>& out) {
                                     grid.forOverlapping(a.state_disc[i], [&](std::uint32_t j) {
                                       if (pair.same && j < i)
                                         return;  // symmetric: each unordered pair once
                                       if (statesCollide(pair, i, j)) out.emplace_back(i, j);
                                     });
                                   });
    addHits(hits, pair.same, rows, cols);
  }
  toRows(rows, ab.state_offsets, ab.state_hits);
  if (!pair.same) toRows(cols, ba.state_offsets, ba.state_hits);
  rows.assign(a.num_motions, {});
  cols.assign(pair.same ? 0 : b.num_motions, {});
  {
    const DiscGrid grid(a.motion_disc, b.motion_disc);
    const auto hits = parallelRows(a.num_motions, threads, termination,
                                   [&](std::uint32_t i, std::vector<Hit>& out) {
                                     grid.forOverlapping(a.motion_disc[i], [&](std::uint32_t j) {
                                       if (pair.same && j < i) return;
                                       if (motionsCollide(pair, i, j, ab)) out.emplace_back(i, j);
                                     });
                                   });
    addHits(hits, pair.same, rows, cols);
  }
  toRows(rows, ab.motion_offsets, ab.motion_hits);
  if (!pair.same) toRows(cols, ba.motion_offsets, ba.motion_hits);
}

}  // namespace mrmp::detail
