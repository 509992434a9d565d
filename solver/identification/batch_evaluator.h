// Evaluates batches of parameter vectors for the GA: in parallel, with a cache keyed by the
// exact bit pattern of each vector, and with failures replaced by a penalty value.
//
// Failure policy (docs/identification.md, "Failed evaluations"): an evaluation fails when the
// objective returns false, returns a NaN or infinite value, or throws. A failed point gets the
// value `penalty` (default kDefaultPenalty), is counted, and is cached like any other point so
// it is not re-run; the run always goes on. The first failure message is kept for the report.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <unordered_map>
#include <vector>

#include "identification/thread_pool.h"

namespace femdem::identification {

// An objective to minimise: writes f(x) to *value and returns true, or returns false (or
// throws) when x cannot be evaluated (e.g. the simulation found no equilibrium). It is called
// concurrently from several threads and must not modify shared state.
using Objective = std::function<bool(const std::vector<double>& x, double* value)>;

// Adapts a plain scalar function (NaN or inf results count as failures).
Objective make_objective(std::function<double(const std::vector<double>&)> f);

// Larger than any value the package's objectives take (log-objectives lie within about
// [-40, 10]; chi^2 costs of sane fits far below 1e10), so failed points rank last. With rank
// fitness scaling only the order matters; the value shows up in the history's best column only
// if every individual failed.
constexpr double kDefaultPenalty = 1e10;

struct EvaluationStats {
  std::int64_t evaluations = 0;  // objective calls (distinct points)
  std::int64_t cache_hits = 0;   // points answered from the cache (elites, duplicate children)
  std::int64_t failures = 0;     // objective calls that failed
  std::string first_failure;     // message of the first failure ("" if none)
};

class BatchEvaluator {
 public:
  // threads: as for ThreadPool (0 = all hardware threads).
  BatchEvaluator(Objective objective, int threads, double penalty = kDefaultPenalty);

  // values[i] = objective(points[i]) (or the penalty; failed[i] = 1 then). Distinct uncached
  // points are evaluated in parallel; the cache is updated on the calling thread in index order,
  // so results and statistics do not depend on the thread count.
  void evaluate(const std::vector<std::vector<double>>& points, std::vector<double>* values,
                std::vector<char>* failed);

  const EvaluationStats& stats() const { return stats_; }
  int threads() const { return pool_.size(); }
  double penalty() const { return penalty_; }

 private:
  // The bit pattern of a point with its hash, computed once per point and batch.
  struct Key {
    std::vector<std::uint64_t> bits;
    std::size_t hash = 0;
    bool operator==(const Key& o) const { return bits == o.bits; }
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const { return k.hash; }
  };
  struct Entry {
    double value = 0.0;
    bool failed = false;
  };
  static Key key_of(const std::vector<double>& x);

  Objective objective_;
  ThreadPool pool_;
  double penalty_;
  std::unordered_map<Key, Entry, KeyHash> cache_;
  EvaluationStats stats_;
};

}  // namespace femdem::identification
