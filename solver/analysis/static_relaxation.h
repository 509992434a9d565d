// Dynamic relaxation with kinetic damping: the static solver's fallback when plain Newton
// fails at a load step (static_solver.h), so converging steps are unchanged.
//
// The incremental static problem of a step is r(u) = 0 with the interface histories of the last
// equilibrium held fixed (a backward-Euler step of the path-dependent laws): the same function
// Newton works on. On frictional joints it is piecewise linear (open / stick / slip), and
// Newton with line search can cycle between branches with no progress (docs/mechanics.md
// Section 7). Dynamic relaxation follows instead the pseudo-dynamics
//     M v' = r(u),   u' = v
// from the step's start, with fictitious masses and kinetic damping, to a loose residual;
// Newton then finishes to the solver's tolerance from there (Underwood 1983, "Dynamic
// relaxation", in Belytschko & Hughes (eds.), Computational Methods for Transient Analysis,
// ch. 5; Barnes 1999, Int. J. Space Structures 14:89-104; Cundall 1976 for the kinetic
// damping of discontinuum models).
//   Central differences with unit pseudo-time step:
//     v_{k+1/2} = v_{k-1/2} + M^-1 r(u_k),   u_{k+1} = u_k + v_{k+1/2}.
//   Masses (Gerschgorin): m_i = sum_j |K_ij| of the reduced tangent at the step's start, so
//   that lambda_max(M^-1 K) <= 1, a factor 4 inside the stability limit lambda_max <= 4 of a
//   unit step (Underwood 1983): the margin covers stiffness the start tangent lacks (an open
//   point closing). A residual growing past kBlowUp times its start doubles the masses and
//   restarts from the best iterate.
//   Kinetic damping: when the kinetic energy sum m v^2 / 2 falls, its peak has passed (the
//   iterate is near a minimum of the energy along the motion); the velocities are zeroed and
//   the motion restarts from there with a half step v = M^-1 r / 2.
// Deterministic (no randomness, fixed operation order).
#pragma once
#include <functional>

#include <Eigen/Core>

namespace femdem {

class KineticDamping {
 public:
  // The reduced residual r (free dofs) at full displacement u; returns ||r|| relative to the
  // solver's reference force (static_solver.h).
  using Residual = std::function<double(const Eigen::VectorXd& u, Eigen::VectorXd& r)>;
  // u += T dv: a reduced increment added to the full displacement.
  using AddStep = std::function<void(const Eigen::VectorXd& dv, Eigen::VectorXd& u)>;

  struct Outcome {
    bool reached = false;        // relative residual <= target
    int iterations = 0;          // residual evaluations
    int resets = 0;              // kinetic-energy peaks
    int mass_doublings = 0;
    double relative_residual = 0.0;  // of the returned u (the best iterate if not reached)
    bool stagnated = false;      // stopped early: no progress (e.g. a mechanism keeps moving)
  };

  static constexpr double kBlowUp = 1e3;
  // Stagnation: the best residual has not halved over the last kStagnationWindow iterations.
  // Without equilibrium (a mechanism) the residual levels off at the unbalanced force (the dry
  // block overturning: 2e-3 of its weight) while the motion goes on; stopping there keeps a
  // failing step's cost bounded (the dry wall's relaxations reach each target in < 1000).
  static constexpr int kStagnationWindow = 2000;
  static constexpr double kStagnationFactor = 0.5;

  // From u (overwritten with the last iterate, or the best one if the target is not
  // reached within max_iterations). mass: m_i > 0 per free dof.
  static Outcome relax(const Residual& residual, const AddStep& add_step, Eigen::VectorXd mass, Eigen::VectorXd& u,
                       double target, int max_iterations);
};

}  // namespace femdem
