// Dynamic relaxation with kinetic damping (analysis/static_relaxation.h) on small linear
// systems with known solutions: convergence with the solver's Gerschgorin masses, recovery
// from masses too small for stability, and early stop when the residual cannot vanish.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/LU>

#include "analysis/static_relaxation.h"

namespace femdem {
namespace {

// K u = f with K = [[2, -1], [-1, 2]] (f_int = K u): the relaxation reaches the target from
// u = 0, with the Gerschgorin masses m_i = sum_j |K_ij| = 3 of the solver.
TEST(StaticRelaxation, KineticDampingSolvesALinearSystem) {
  Eigen::Matrix2d K;
  K << 2.0, -1.0, -1.0, 2.0;
  const Eigen::Vector2d f(1.0, 2.0);
  const Eigen::Vector2d exact = K.inverse() * f;
  const KineticDamping::Residual residual = [&](const Eigen::VectorXd& u, Eigen::VectorXd& r) {
    r = f - K * u;
    return r.norm() / f.norm();
  };
  const KineticDamping::AddStep add = [](const Eigen::VectorXd& dv, Eigen::VectorXd& u) { u += dv; };
  Eigen::VectorXd u = Eigen::VectorXd::Zero(2);
  const KineticDamping::Outcome o = KineticDamping::relax(residual, add, Eigen::Vector2d(3.0, 3.0), u, 1e-10, 1000);
  ASSERT_TRUE(o.reached);
  EXPECT_FALSE(o.stagnated);
  EXPECT_EQ(o.mass_doublings, 0);  // stable with the Gerschgorin masses
  // ||u - exact|| <= ||K^-1|| ||r|| = ||r|| / lambda_min(K) = ||r|| (lambda_min = 1).
  EXPECT_LE((u - exact).norm(), 1e-10 * f.norm());
}

// Too small masses (lambda_max(M^-1 K) = 3 / 0.5 = 6 > 4): the iteration blows up, the masses
// are doubled until stable, and the target is still reached.
TEST(StaticRelaxation, UnstableMassesAreDoubled) {
  Eigen::Matrix2d K;
  K << 2.0, -1.0, -1.0, 2.0;
  const Eigen::Vector2d f(1.0, 0.0);
  const KineticDamping::Residual residual = [&](const Eigen::VectorXd& u, Eigen::VectorXd& r) {
    r = f - K * u;
    return r.norm() / f.norm();
  };
  const KineticDamping::AddStep add = [](const Eigen::VectorXd& dv, Eigen::VectorXd& u) { u += dv; };
  Eigen::VectorXd u = Eigen::VectorXd::Zero(2);
  const KineticDamping::Outcome o = KineticDamping::relax(residual, add, Eigen::Vector2d(0.5, 0.5), u, 1e-10, 5000);
  EXPECT_TRUE(o.reached);
  EXPECT_GE(o.mass_doublings, 1);
}

// A residual that cannot vanish (a constant unbalanced force: a mechanism) stops early as
// stagnated instead of running to the iteration limit.
TEST(StaticRelaxation, AConstantUnbalancedForceStagnates) {
  const KineticDamping::Residual residual = [](const Eigen::VectorXd&, Eigen::VectorXd& r) {
    r = Eigen::VectorXd::Constant(1, 1.0);
    return 1.0;
  };
  const KineticDamping::AddStep add = [](const Eigen::VectorXd& dv, Eigen::VectorXd& u) { u += dv; };
  Eigen::VectorXd u = Eigen::VectorXd::Zero(1);
  const KineticDamping::Outcome o = KineticDamping::relax(residual, add, Eigen::VectorXd::Ones(1), u, 1e-3, 100000);
  EXPECT_FALSE(o.reached);
  EXPECT_TRUE(o.stagnated);
  EXPECT_LE(o.iterations, 2 * KineticDamping::kStagnationWindow);
}

}  // namespace
}  // namespace femdem
