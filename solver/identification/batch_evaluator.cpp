// BatchEvaluator: cache lookup and de-duplication on the caller (one hash and one lookup per
// point), objective calls on the pool.
#include "identification/batch_evaluator.h"

#include <cmath>
#include <cstring>
#include <exception>
#include <utility>

namespace femdem::identification {

Objective make_objective(std::function<double(const std::vector<double>&)> f) {
  return [f = std::move(f)](const std::vector<double>& x, double* value) {
    *value = f(x);
    return std::isfinite(*value);
  };
}

BatchEvaluator::BatchEvaluator(Objective objective, int threads, double penalty)
    : objective_(std::move(objective)), pool_(threads), penalty_(penalty) {}

BatchEvaluator::Key BatchEvaluator::key_of(const std::vector<double>& x) {
  Key k;
  k.bits.resize(x.size());
  std::memcpy(k.bits.data(), x.data(), x.size() * sizeof(double));
  // FNV-1a over the 64-bit words, each mixed by the SplitMix64 finaliser (Steele et al. 2014).
  std::uint64_t h = 1469598103934665603ull;
  for (std::uint64_t w : k.bits) {
    w ^= w >> 30;
    w *= 0xbf58476d1ce4e5b9ull;
    w ^= w >> 27;
    w *= 0x94d049bb133111ebull;
    w ^= w >> 31;
    h = (h ^ w) * 1099511628211ull;
  }
  k.hash = static_cast<std::size_t>(h);
  return k;
}

void BatchEvaluator::evaluate(const std::vector<std::vector<double>>& points, std::vector<double>* values,
                              std::vector<char>* failed) {
  const std::size_t n = points.size();
  values->assign(n, 0.0);
  failed->assign(n, 0);

  // 1. One cache lookup per point: a point not seen before gets its (not yet filled) cache entry
  //    now, so a duplicate later in the batch finds it; `todo` lists those new points in order
  //    of first appearance. Elements of an unordered_map keep their address when it rehashes
  //    (its iterators do not), so each point keeps a pointer to its element.
  using Element = decltype(cache_)::value_type;
  std::vector<const Entry*> entry_of(n, nullptr);
  std::vector<int> todo;          // indices into points
  std::vector<Element*> pending;  // their new elements
  for (std::size_t i = 0; i < n; ++i) {
    const auto [it, inserted] = cache_.try_emplace(key_of(points[i]));
    entry_of[i] = &it->second;
    if (inserted) {
      todo.push_back(static_cast<int>(i));
      pending.push_back(&*it);
    }
  }

  // 2. Evaluate them in parallel; each task writes only its own slot.
  std::vector<double> result(todo.size(), 0.0);
  std::vector<char> ok(todo.size(), 0);
  std::vector<std::string> message(todo.size());
  try {
    pool_.parallel_for(static_cast<int>(todo.size()), [&](int t) {
      try {
        double v = 0.0;
        const bool good = objective_(points[static_cast<std::size_t>(todo[t])], &v);
        if (good && std::isfinite(v)) {
          result[t] = v;
          ok[t] = 1;
        } else {
          message[t] = good ? "objective value is not finite" : "objective reported failure";
        }
      } catch (const std::exception& e) {
        message[t] = std::string("exception: ") + e.what();
      } catch (...) {
        message[t] = "unknown exception";
      }
    });
  } catch (...) {  // the pool itself failed (e.g. out of memory): forget the unfilled entries
    for (Element* e : pending) {
      const Key key = e->first;  // erase(key) must not be given a reference into the element
      cache_.erase(key);
    }
    throw;
  }

  // 3. Fill the new entries in index order, then answer every point from its entry.
  for (std::size_t t = 0; t < todo.size(); ++t) {
    Entry& e = pending[t]->second;
    e.failed = !ok[t];
    e.value = ok[t] ? result[t] : penalty_;
    if (e.failed) {
      ++stats_.failures;
      if (stats_.first_failure.empty()) stats_.first_failure = message[t];
    }
  }
  stats_.evaluations += static_cast<std::int64_t>(todo.size());
  stats_.cache_hits += static_cast<std::int64_t>(n - todo.size());
  for (std::size_t i = 0; i < n; ++i) {
    (*values)[i] = entry_of[i]->value;
    (*failed)[i] = entry_of[i]->failed ? 1 : 0;
  }
}

}  // namespace femdem::identification
