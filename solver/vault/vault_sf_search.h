// The safety factor of the buried vault at a given embankment (paper Section 4.3, Figures 12
// and 13): the smallest multiplier SF of the Eq. 3 soil loads at which a condition run
// (vault_conditions.h) fails, by bisection (errata A08: down to 0.01, Table 5's resolution).
//
//   failure(SF) = the run is unstable (E_c >= 10 J)      for the stability criterion,
//                 sigma_mx >= sigma_u                   for the crushing criterion.
// Bisection keeps [lo, hi] with failure(lo) false and failure(hi) true, starting from
// lo = 0 (self-weight only) and hi = sf_max; it assumes one failure threshold in between
// (failure grows with the load). When failure(sf_max) is false the result is censored
// (sf = sf_max, bracketed = false); when failure(0) is true, sf = 0.
#pragma once
#include "vault/vault_conditions.h"

namespace femdem::vault {

enum class FailureCriterion { Stability, Crushing };
const char* to_string(FailureCriterion c);

struct SfSearchSettings {
  double sf_max = 10.0;     // upper end of the search [-]
  double tolerance = 0.01;  // width of the final bracket [-] (errata A08)
};

struct SfSearchResult {
  double sf = 0.0;          // midpoint of the final bracket [lo, hi]
  double lo = 0.0, hi = 0.0;
  bool bracketed = false;   // a failure was found at or below sf_max
  int runs = 0;
  double wall_seconds = 0.0;
};

// settings.vault.crown_force (Figure 13) is applied as given, not scaled by SF (errata A10).
SfSearchResult failure_safety_factor(double he, FailureCriterion criterion, const VaultParameters& params,
                                     const VaultRunSettings& settings, const SfSearchSettings& search);

}  // namespace femdem::vault
