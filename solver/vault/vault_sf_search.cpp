// Safety factor by bisection (vault_sf_search.h).
#include "vault/vault_sf_search.h"

#include <chrono>
#include <stdexcept>
#include <string>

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
    const ConditionOutcome o = evaluate_condition(VaultCondition{0, sf, he, type, 1}, params, settings);
    // A diverged run says nothing about failure: the search cannot go on (not counted as failed).
    if (o.evaluation_failed)
      throw std::runtime_error("vault sf: the run at SF = " + std::to_string(sf) + ", h_e = " + std::to_string(he) +
                               " m diverged (evaluation failed; try a smaller --safety-factor or --time-step)");
    return o.observed_fulfil == 1;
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
