// ParallelNumericDiffCostFunction: the Jacobian equals Ceres' own numeric differentiation bit
// for bit, for 1 and 2 threads; its model runs overlap; refinement and covariance are
// bit-identical for 1 and 2 threads.
#include <gtest/gtest.h>

#include <ceres/dynamic_numeric_diff_cost_function.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <thread>
#include <vector>

#include "identification/parallel_numeric_diff.h"
#include "identification/refinement.h"
#include "identification/uncertainty.h"

namespace femdem::identification {
namespace {

constexpr int kParams = 4;
constexpr int kResiduals = 12;

// A smooth nonlinear model, r_i = a exp(-b t_i) + c sin(d t_i) - y_i: every column differs, and
// Ridders' tableau runs several extrapolations before it stops.
bool model_residuals(const double* z, double* r) {
  for (int i = 0; i < kResiduals; ++i) {
    const double t = 0.25 * i;
    r[i] = z[0] * std::exp(-z[1] * t) + z[2] * std::sin(z[3] * t) - (1.0 + 0.1 * i);
  }
  return true;
}

struct CeresFunctor {  // the same residuals, in the form ceres::DynamicNumericDiffCostFunction takes
  bool operator()(double const* const* z, double* r) const { return model_residuals(z[0], r); }
};

template <ceres::NumericDiffMethodType kMethod>
ceres::DynamicNumericDiffCostFunction<CeresFunctor, kMethod> ceres_reference(const ceres::NumericDiffOptions& o) {
  ceres::DynamicNumericDiffCostFunction<CeresFunctor, kMethod> f(new CeresFunctor, ceres::TAKE_OWNERSHIP, o);
  f.AddParameterBlock(kParams);
  f.SetNumResiduals(kResiduals);
  return f;
}

struct Evaluation {
  std::vector<double> r = std::vector<double>(kResiduals);
  std::vector<double> jac = std::vector<double>(kResiduals * kParams);
  bool ok = false;
};

Evaluation evaluate(const ceres::CostFunction& f, std::vector<double> z) {
  Evaluation e;
  const double* parameters[] = {z.data()};
  double* jacobians[] = {e.jac.data()};
  e.ok = f.Evaluate(parameters, e.r.data(), jacobians);
  return e;
}

bool bit_identical(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

void expect_same_as_ceres(DiffMethod method, const ceres::CostFunction& reference) {
  ceres::NumericDiffOptions o;
  o.relative_step_size = 1e-4;
  // z_2 = 0 takes the minimum-step branch h = sqrt(eps) (Ridders: the initial-step floor 1e-2).
  const std::vector<double> z = {1.3, 0.7, 0.0, 2.1};
  const Evaluation want = evaluate(reference, z);
  ASSERT_TRUE(want.ok);
  for (int threads : {1, 2}) {
    const ParallelNumericDiffCostFunction f(model_residuals, kParams, kResiduals, method, o, threads);
    const Evaluation got = evaluate(f, z);
    ASSERT_TRUE(got.ok);
    EXPECT_TRUE(bit_identical(got.r, want.r)) << to_string(method) << ", " << threads << " thread(s)";
    EXPECT_TRUE(bit_identical(got.jac, want.jac)) << to_string(method) << ", " << threads << " thread(s)";
  }
}

TEST(ParallelNumericDiff, CentralJacobianIsCeresOwnBitForBit) {
  ceres::NumericDiffOptions o;
  o.relative_step_size = 1e-4;
  expect_same_as_ceres(DiffMethod::Central, ceres_reference<ceres::CENTRAL>(o));
}

TEST(ParallelNumericDiff, ForwardJacobianIsCeresOwnBitForBit) {
  ceres::NumericDiffOptions o;
  o.relative_step_size = 1e-4;
  expect_same_as_ceres(DiffMethod::Forward, ceres_reference<ceres::FORWARD>(o));
}

TEST(ParallelNumericDiff, RiddersJacobianIsCeresOwnBitForBit) {
  ceres::NumericDiffOptions o;
  o.relative_step_size = 1e-4;
  expect_same_as_ceres(DiffMethod::Ridders, ceres_reference<ceres::RIDDERS>(o));
}

TEST(ParallelNumericDiff, ResidualsOnlyMakeOneModelRun) {
  std::atomic<int> calls{0};
  const ParallelNumericDiffCostFunction f(
      [&](const double* z, double* r) {
        ++calls;
        return model_residuals(z, r);
      },
      kParams, kResiduals, DiffMethod::Central, ceres::NumericDiffOptions{}, 2);
  std::vector<double> z = {1.0, 1.0, 1.0, 1.0}, r(kResiduals);
  const double* parameters[] = {z.data()};
  ASSERT_TRUE(f.Evaluate(parameters, r.data(), nullptr));
  EXPECT_EQ(calls.load(), 1);
  calls = 0;
  evaluate(f, z);
  EXPECT_EQ(calls.load(), 2 * kParams + 1);  // r(z) and z +- h e_j
}

TEST(ParallelNumericDiff, AFailedRunAnywhereFailsTheEvaluation) {
  // The model fails only at z_1 > 1: the point z + h e_1 of the central difference at z_1 = 1.
  const ParallelNumericDiffCostFunction f(
      [](const double* z, double* r) { return z[1] <= 1.0 && model_residuals(z, r); }, kParams, kResiduals,
      DiffMethod::Central, ceres::NumericDiffOptions{}, 2);
  EXPECT_FALSE(evaluate(f, {1.0, 1.0, 1.0, 1.0}).ok);
  EXPECT_TRUE(evaluate(f, {1.0, 0.5, 1.0, 1.0}).ok);
}

TEST(ParallelNumericDiff, ModelRunsOfOneJacobianOverlapWithTwoThreads) {
  // Each run waits (up to 10 s, only so that a broken pool cannot hang the test) until another
  // run is in progress at the same time; with one thread this could never happen.
  std::atomic<int> running{0};
  std::atomic<int> max_running{0};
  const ParallelNumericDiffCostFunction f(
      [&](const double* z, double* r) {
        const int now = ++running;
        int seen = max_running.load();
        while (now > seen && !max_running.compare_exchange_weak(seen, now)) {
        }
        const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
        while (max_running.load() < 2 && std::chrono::steady_clock::now() < until) std::this_thread::yield();
        --running;
        return model_residuals(z, r);
      },
      kParams, kResiduals, DiffMethod::Central, ceres::NumericDiffOptions{}, 2);
  EXPECT_TRUE(evaluate(f, {1.0, 1.0, 1.0, 1.0}).ok);
  EXPECT_EQ(max_running.load(), 2);
}

// Exponential decay y = A exp(-k t) + B with noise-like offsets, as a least-squares problem.
LeastSquaresProblem decay_problem() {
  LeastSquaresProblem p;
  p.residuals = [](const std::vector<double>& x, std::vector<double>* r) {
    r->resize(15);
    for (int i = 0; i < 15; ++i) {
      const double t = 0.2 * i;
      const double y = 2.0 * std::exp(-1.5 * t) + 0.3 + 0.01 * std::sin(7.0 * i);
      (*r)[i] = (x[0] * std::exp(-x[1] * t) + x[2] - y) / 0.01;
    }
    return true;
  };
  p.num_residuals = 15;
  p.bounds = Bounds{{0.1, 0.1, -1.0}, {10.0, 10.0, 1.0}};
  p.scale = {2.0, 1.5, 0.5};
  return p;
}

TEST(ParallelNumericDiff, RefinementAndCovarianceAreBitIdenticalForOneAndTwoThreads) {
  const LeastSquaresProblem p = decay_problem();
  for (DiffMethod method : {DiffMethod::Central, DiffMethod::Forward, DiffMethod::Ridders}) {
    RefinementResult refined[2];
    UncertaintyResult uncertainty[2];
    for (int k = 0; k < 2; ++k) {
      RefinementOptions ro;
      ro.diff.method = method;
      ro.diff.threads = k + 1;
      refined[k] = refine_least_squares(p, {1.2, 2.5, 0.0}, ro);
      UncertaintyOptions uo;
      uo.diff = ro.diff;
      uncertainty[k] = estimate_uncertainty(p, refined[k].x, uo);
    }
    ASSERT_TRUE(refined[0].usable) << refined[0].message;
    EXPECT_TRUE(bit_identical(refined[0].x, refined[1].x)) << to_string(method);
    EXPECT_EQ(refined[0].final_cost, refined[1].final_cost) << to_string(method);
    EXPECT_EQ(refined[0].iterations, refined[1].iterations) << to_string(method);
    ASSERT_TRUE(uncertainty[0].computed && uncertainty[1].computed) << uncertainty[0].message;
    const Eigen::MatrixXd& c0 = uncertainty[0].covariance;
    const Eigen::MatrixXd& c1 = uncertainty[1].covariance;
    EXPECT_TRUE(bit_identical(std::vector<double>(c0.data(), c0.data() + c0.size()),
                              std::vector<double>(c1.data(), c1.data() + c1.size())))
        << to_string(method);
  }
}

}  // namespace
}  // namespace femdem::identification
