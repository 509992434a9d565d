// Safety factor by bisection (vault_sf_search.h).
#include "vault/vault_sf_search.h"

#include <chrono>

namespace femdem::vault {

const char* to_string(FailureCriterion c) { return c == FailureCriterion::Stability ? "stability" : "crushing"; }

SfSearchResult failure_safety_factor(double he, FailureCriterion criterion, const VaultParameters& params,
                                     const VaultRunSettings& settings, const SfSearchSettings& search) {
  const auto start = std::chrono::steady_clock::now();
  SfSearchResult r;
  // A condition that requires failure: observed_fulfil = 1 means failed by this criterion.
  const int type = criterion == FailureCriterion::Stability ? 0 : 1;
  auto fails = [&](double sf) {
    ++r.runs;
    return evaluate_condition(VaultCondition{0, sf, he, type, 1}, params, settings).observed_fulfil == 1;
  };
  double lo = 0.0, hi = search.sf_max;
  if (fails(lo)) {
    r.bracketed = true;
    hi = lo;
  } else if (!fails(hi)) {
    lo = hi;  // censored: no failure up to sf_max
  } else {
    r.bracketed = true;
    while (hi - lo > search.tolerance) {
      const double mid = 0.5 * (lo + hi);
      (fails(mid) ? hi : lo) = mid;
    }
  }
  r.lo = lo;
  r.hi = hi;
  r.sf = 0.5 * (lo + hi);
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace femdem::vault
