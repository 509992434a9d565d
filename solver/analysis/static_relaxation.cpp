// Dynamic relaxation with kinetic damping (static_relaxation.h).
#include "analysis/static_relaxation.h"

#include <cmath>

namespace femdem {

KineticDamping::Outcome KineticDamping::relax(const Residual& residual, const AddStep& add_step, Eigen::VectorXd mass,
                                              Eigen::VectorXd& u, double target, int max_iterations) {
  Outcome out;
  Eigen::VectorXd r, v, u_best = u;
  double rel = residual(u, r);
  ++out.iterations;
  const double start = rel;
  double best = rel;
  v = 0.5 * r.cwiseQuotient(mass);  // half step from rest
  double kinetic_before = 0.0;
  double best_at_check = best;
  while (rel > target && out.iterations < max_iterations) {
    if (out.iterations % kStagnationWindow == 0) {
      if (best > kStagnationFactor * best_at_check) {
        out.stagnated = true;
        break;
      }
      best_at_check = best;
    }
    add_step(v, u);
    rel = residual(u, r);
    ++out.iterations;
    if (!std::isfinite(rel) || rel > kBlowUp * start) {
      // Unstable: the masses were too small for the stiffness met. Double them, restart.
      mass *= 2.0;
      ++out.mass_doublings;
      u = u_best;
      rel = residual(u, r);
      ++out.iterations;
      v = 0.5 * r.cwiseQuotient(mass);
      kinetic_before = 0.0;
      continue;
    }
    if (rel < best) {
      best = rel;
      u_best = u;
    }
    v += r.cwiseQuotient(mass);
    const double kinetic = 0.5 * v.dot(mass.cwiseProduct(v));
    if (kinetic < kinetic_before) {
      // Past the kinetic-energy peak: stop and restart from rest with a half step.
      v = 0.5 * r.cwiseQuotient(mass);
      kinetic_before = 0.0;
      ++out.resets;
    } else {
      kinetic_before = kinetic;
    }
  }
  out.reached = rel <= target;
  if (!out.reached) {
    u = u_best;
    rel = best;
  }
  out.relative_residual = rel;
  return out;
}

}  // namespace femdem
