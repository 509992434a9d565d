// The vault study's bookkeeping without running a vault: Table 5 in its readings (errata E01,
// E02), the out_i rules of Figure 10 (errata E15), Eq. 4, the GA's units (errata E03, E06).
#include <gtest/gtest.h>

#include <cmath>

#include "core/input_error.h"
#include "identification/batch_evaluator.h"
#include "identification/objectives.h"
#include "vault/vault_conditions.h"
#include "vault/vault_identification.h"

namespace femdem::vault {
namespace {

TEST(VaultTable5, ReadingsDifferOnlyInRowsFourToSix) {
  const auto printed = table5_conditions(Table5Reading::AsPrinted);
  const auto text = table5_conditions(Table5Reading::Text);
  const auto adopted = table5_conditions(Table5Reading::Adopted);
  ASSERT_EQ(printed.size(), 6u);  // Section 4.1: six conditions
  // As printed (Table 5): fulfil 0, 0, 1, 1, 0, 0.
  const int printed_fulfil[6] = {0, 0, 1, 1, 0, 0};
  const int text_fulfil[6] = {0, 0, 1, 0, 1, 1};     // E01 swapped, E02 "must be unstable"
  const int adopted_fulfil[6] = {0, 0, 1, 0, 1, 0};  // E01 swapped, E02 as printed
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(printed[i].index, i + 1);
    EXPECT_EQ(printed[i].fulfil, printed_fulfil[i]) << "row " << i + 1;
    EXPECT_EQ(text[i].fulfil, text_fulfil[i]) << "row " << i + 1;
    EXPECT_EQ(adopted[i].fulfil, adopted_fulfil[i]) << "row " << i + 1;
    EXPECT_EQ(text[i].sf, printed[i].sf);
    EXPECT_EQ(text[i].he, printed[i].he);
    EXPECT_EQ(text[i].type, printed[i].type);
  }
  EXPECT_EQ(printed[1].type, 1);  // rows 2-3: crushing conditions
  EXPECT_EQ(printed[2].type, 1);
  EXPECT_DOUBLE_EQ(printed[5].he, 12.06);
}

VaultCondition cond(int type, int fulfil) { return {1, 1.0, 1.0, type, fulfil}; }

TEST(VaultOut, AdoptedRulesPenaliseOnlyViolations) {
  const VaultRunSettings s;  // 10 J, 10 MPa, 1e-11 (Section 4.1, Table 4)
  // Stability: required stable.
  EXPECT_EQ(condition_out(cond(0, 0), 9.99, 0.0, s), 0.0);
  EXPECT_DOUBLE_EQ(condition_out(cond(0, 0), 5e5, 0.0, s), 5e5 * 1e-11);
  // Required unstable.
  EXPECT_EQ(condition_out(cond(0, 1), 10.0, 0.0, s), 0.0);
  EXPECT_DOUBLE_EQ(condition_out(cond(0, 1), 4.0, 0.0, s), 6.0 * 1e-11);
  // Crushing: required cracked / intact.
  EXPECT_EQ(condition_out(cond(1, 1), 0.0, 10e6, s), 0.0);
  EXPECT_DOUBLE_EQ(condition_out(cond(1, 1), 0.0, 7e6, s), 3e6 * 1e-11);
  EXPECT_EQ(condition_out(cond(1, 0), 0.0, 9e6, s), 0.0);
  EXPECT_DOUBLE_EQ(condition_out(cond(1, 0), 0.0, 12e6, s), 2e6 * 1e-11);
  // Kinetic energy does not enter a crushing condition, stress not a stability one.
  EXPECT_EQ(condition_out(cond(1, 0), 1e9, 9e6, s), 0.0);
  EXPECT_EQ(condition_out(cond(0, 0), 1.0, 1e9, s), 0.0);
}

TEST(VaultOut, LiteralRulesAreThePrintedOnes) {
  VaultRunSettings s;
  s.out_rule = OutRule::Literal;
  // "If there is no stability, out is set to E_c multiplied by 1e-11", whatever fulfil says.
  EXPECT_DOUBLE_EQ(condition_out(cond(0, 1), 50.0, 0.0, s), 50.0 * 1e-11);
  EXPECT_EQ(condition_out(cond(0, 1), 5.0, 0.0, s), 0.0);
  // "If the failure condition is met, out is set to 0, ... if it is not, sigma_u - sigma_mx".
  EXPECT_EQ(condition_out(cond(1, 0), 0.0, 12e6, s), 0.0);
  EXPECT_DOUBLE_EQ(condition_out(cond(1, 0), 0.0, 4e6, s), 6e6 * 1e-11);
}

TEST(VaultOut, NormalizedScalingIsDimensionless) {
  VaultRunSettings s;  // E_lim = 10 J, sigma_u = 10 MPa (Section 4.1, Table 4)
  s.out_scaling = OutScale::Normalized;
  EXPECT_EQ(energy_out_scale(s), 1.0 / 10.0);  // [1/J]
  EXPECT_EQ(stress_out_scale(s), 1.0 / 10e6);  // [1/Pa]
  // Met rows stay 0, whatever the scaling.
  EXPECT_EQ(condition_out(cond(0, 0), 9.99, 0.0, s), 0.0);
  EXPECT_EQ(condition_out(cond(1, 1), 0.0, 10e6, s), 0.0);
  // Required stable, found unstable: E_c / E_lim.
  EXPECT_DOUBLE_EQ(condition_out(cond(0, 0), 25.0, 0.0, s), 2.5);
  // Required unstable, found stable: (E_lim - E_c) / E_lim.
  EXPECT_DOUBLE_EQ(condition_out(cond(0, 1), 4.0, 0.0, s), 0.6);
  // Crushing: |sigma_u - sigma_mx| / sigma_u, both directions.
  EXPECT_DOUBLE_EQ(condition_out(cond(1, 1), 0.0, 7e6, s), 0.3);
  EXPECT_DOUBLE_EQ(condition_out(cond(1, 0), 0.0, 12e6, s), 0.2);
  // The point of the reading: a shortfall of 10 % of either limit weighs the same (with the
  // paper's 1e-11 the stress one, 1e6 Pa, is 1e6 times the energy one, 1 J).
  const double energy_short = condition_out(cond(0, 1), 9.0, 0.0, s);
  const double stress_short = condition_out(cond(1, 1), 0.0, 9e6, s);
  EXPECT_NEAR(energy_short, stress_short, 1e-15);  // 0.1 each, up to round-off of 9/10 and 1e6/1e7
  EXPECT_NEAR(energy_short, 0.1, 1e-15);
  VaultRunSettings paper;
  EXPECT_DOUBLE_EQ(condition_out(cond(1, 1), 0.0, 9e6, paper) / condition_out(cond(0, 1), 9.0, 0.0, paper), 1e6);
  // The scales follow the limits the run uses, not the paper's numbers.
  s.sigma_u = 20e6;
  s.stable_energy = 5.0;
  EXPECT_DOUBLE_EQ(condition_out(cond(1, 1), 0.0, 15e6, s), 0.25);
  EXPECT_DOUBLE_EQ(condition_out(cond(0, 1), 4.0, 0.0, s), 0.2);
  // The literal rules take the same factors.
  s.out_rule = OutRule::Literal;
  EXPECT_DOUBLE_EQ(condition_out(cond(0, 1), 50.0, 0.0, s), 10.0);
  EXPECT_DOUBLE_EQ(condition_out(cond(1, 0), 0.0, 5e6, s), 0.75);
}

TEST(VaultObjective, Eq4IsTheLogOfTheSumPlusEpsilon) {
  std::vector<ConditionOutcome> o(6);
  EXPECT_DOUBLE_EQ(vault_objective(o), std::log(1e-16));  // all met: ln(1e-16) = -36.84
  o[2].out = 3e-5;
  o[4].out = 1e-6;
  EXPECT_DOUBLE_EQ(vault_objective(o), std::log(3e-5 + 1e-6 + 1e-16));
}

TEST(VaultRunSettings, SafetyFactorAndCollapseEnergyAreChecked) {
  VaultRunSettings s;
  EXPECT_EQ(run_settings_problem(s), "");  // the defaults: 0.5, 100 J >= 10 J
  s.safety_factor = 1.0;                   // the stability limit itself is allowed (model.h)
  EXPECT_EQ(run_settings_problem(s), "");
  s.safety_factor = 2.0;  // beyond the central-difference stability limit
  EXPECT_NE(run_settings_problem(s).find("safety_factor"), std::string::npos);
  const VaultCondition row1 = table5_conditions(Table5Reading::Adopted)[0];
  EXPECT_THROW(evaluate_condition(row1, table6_optimum(), s), InputError);  // before any run
  s.safety_factor = 0.0;
  EXPECT_NE(run_settings_problem(s), "");
  s = VaultRunSettings{};
  s.collapse_energy = 5.0;  // below stable_energy = 10 J: exit at 5 J but "stable"
  EXPECT_NE(run_settings_problem(s).find("collapse_energy"), std::string::npos);
  EXPECT_THROW(evaluate_condition(row1, table6_optimum(), s), InputError);
  s.collapse_energy = 0.0;  // off
  EXPECT_EQ(run_settings_problem(s), "");
  s.collapse_energy = s.stable_energy;
  EXPECT_EQ(run_settings_problem(s), "");
}

TEST(VaultObjective, AFailedEvaluationIsNotAValueAndGetsTheEnginePenalty) {
  ConditionOutcome ok, failed;
  ok.out = 1e-3;
  failed.evaluation_failed = true;
  failed.out = 0.0;  // whatever out says, a failed run has no penalty of its own
  EXPECT_TRUE(std::isnan(vault_objective({ok, failed})));
  EXPECT_DOUBLE_EQ(vault_objective({ok}), std::log(1e-3 + 1e-16));
  // The GA's adapter counts a NaN objective as a failed evaluation (batch_evaluator.h), which
  // the evaluator replaces by its penalty.
  const identification::Objective f =
      identification::make_objective([&](const std::vector<double>&) { return vault_objective({ok, failed}); });
  double value = 0.0;
  EXPECT_FALSE(f({1.0}, &value));
  identification::BatchEvaluator eval(f, 1);
  std::vector<double> values;
  std::vector<char> failures;
  eval.evaluate({{1.0}}, &values, &failures);
  ASSERT_EQ(values.size(), 1u);
  EXPECT_EQ(values[0], identification::kDefaultPenalty);
  EXPECT_EQ(failures[0], 1);
  EXPECT_EQ(eval.stats().failures, 1);
}

TEST(VaultGaUnits, Table6BoxAndConversionToSi) {
  const identification::Bounds b = table6_bounds();
  ASSERT_EQ(b.size(), kVaultParameters);
  // Table 6 Min./Max. as printed.
  EXPECT_EQ(b.lower, (std::vector<double>{11.93, 1.19, 0.0, 1.0, 1.0, 1.0}));
  EXPECT_EQ(b.upper, (std::vector<double>{596.3, 59.7, 2.5, 1e4, 1e4, 20.0}));
  // The optimum row in GA units -> SI: penalties GN/m -> N/m^3 (E03), c MPa -> Pa (E06).
  const std::vector<double> opt = {54.68, 39.45, 0.43, 11.57, 9.75, 1.36};
  const VaultParameters p = parameters_from_ga(opt);
  const VaultParameters t6 = table6_optimum();
  EXPECT_DOUBLE_EQ(p.pn, t6.pn);
  EXPECT_DOUBLE_EQ(p.pt, t6.pt);
  EXPECT_DOUBLE_EQ(p.pf, t6.pf);
  EXPECT_DOUBLE_EQ(p.c, 11.57e6);
  EXPECT_DOUBLE_EQ(p.Gf, 1.36);
  EXPECT_DOUBLE_EQ(parameters_from_ga(opt, true).pn, 54.68e6);  // E03 other reading: MN/m
  const std::vector<double> back = parameters_to_ga(p);
  for (int k = 0; k < kVaultParameters; ++k) EXPECT_NEAR(back[k], opt[k], 1e-12 * opt[k]);  // round-off of x1e9
}

}  // namespace
}  // namespace femdem::vault

namespace femdem::vault {
namespace {

// A W x H rectangle [0, W] x [0, H] meshed in nx x ny cells of two triangles (one block).
Mesh rectangle_mesh(double W, double H, int nx, int ny) {
  Mesh m;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      m.nodes.emplace_back(W * i / nx, H * j / ny);
      m.node_block.push_back(0);
    }
  auto id = [nx](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      m.triangle_block.push_back(0);
      m.triangle_block.push_back(0);
    }
  m.blocks.resize(1);
  return m;
}

// Constant-strain-triangle stress of the nodal displacements u(x) in plane strain (Hooke's law
// with the Lame constants of E, nu): the test's own CST, independent of the assembler.
std::vector<std::array<double, 3>> cst_stress(const Mesh& m, double E, double nu, Vec2 (*u)(const Vec2&),
                                              std::vector<double>* szz) {
  const double lambda = E * nu / ((1 + nu) * (1 - 2 * nu)), G = E / (2 * (1 + nu));
  std::vector<std::array<double, 3>> s;
  for (const auto& t : m.triangles) {
    const Vec2 &a = m.nodes[t[0]], &b = m.nodes[t[1]], &c = m.nodes[t[2]];
    const double A2 = (b - a).x() * (c - a).y() - (c - a).x() * (b - a).y();
    // Shape-function gradients of the linear triangle: dN_k/dx = y_ij / 2A, dN_k/dy = x_ji / 2A.
    const std::array<Vec2, 3> x = {a, b, c};
    double exx = 0, eyy = 0, gxy = 0;
    for (int k = 0; k < 3; ++k) {
      const Vec2& p = x[(k + 1) % 3];
      const Vec2& q = x[(k + 2) % 3];
      const double dNx = (p.y() - q.y()) / A2, dNy = (q.x() - p.x()) / A2;
      const Vec2 uk = u(x[k]);
      exx += dNx * uk.x();
      eyy += dNy * uk.y();
      gxy += dNy * uk.x() + dNx * uk.y();
    }
    s.push_back({lambda * (exx + eyy) + 2 * G * exx, lambda * (exx + eyy) + 2 * G * eyy, G * gxy});
    szz->push_back(lambda * (exx + eyy));
  }
  return s;
}

constexpr double kKappa = 1e-4;  // [1/m^2] amplitude of the bilinear field below
// u_x = -kappa x y: eps_xx = -kappa y (compression growing with y), gamma_xy = -kappa x.
Vec2 bilinear_field(const Vec2& p) { return Vec2(-kKappa * p.x() * p.y(), 0.0); }

TEST(VaultStressAverage, BlockAverageIsTheExactMeanStressOnAnyMeshWhileTheTriangleMaximumGrows) {
  // The bilinear field is linear along every edge of the rectangle, so the CST's area-averaged
  // strain (1/A) oint sym(u_h (x) n) ds equals the exact mean strain on every mesh: at the
  // centroid (W/2, H/2), eps_xx = -kappa H/2, gamma_xy = -kappa W/2 (divergence theorem; the
  // field is the classic patch of Timoshenko & Goodier's mean-stress argument). The largest
  // compression of the exact field sits at the corner (W, H), which the triangle maximum
  // approaches as the mesh is refined.
  const double W = 2.0, H = 1.0, E = 30e9, nu = 0.2;
  const double lambda = E * nu / ((1 + nu) * (1 - 2 * nu)), G = E / (2 * (1 + nu));
  const double exx = -kKappa * H / 2, gxy = -kKappa * W / 2;
  const std::array<double, 3> mean = {(lambda + 2 * G) * exx, lambda * exx, G * gxy};
  const double exact_mean = block_stress_measure(StressMeasure::MaxCompressive, mean, lambda * exx);
  const std::array<double, 3> corner = {-(lambda + 2 * G) * kKappa * H, -lambda * kKappa * H, -G * kKappa * W};
  const double exact_peak = block_stress_measure(StressMeasure::MaxCompressive, corner, -lambda * kKappa * H);
  double previous_max = 0.0;
  for (int n : {1, 2, 4, 8, 16}) {
    const Mesh m = rectangle_mesh(W, H, 2 * n, n);
    std::vector<double> szz;
    const auto s = cst_stress(m, E, nu, bilinear_field, &szz);
    const LargestStress block = largest_stress(m, s, szz, StressMeasure::MaxCompressive, StressAverage::Block);
    const LargestStress tri = largest_stress(m, s, szz, StressMeasure::MaxCompressive, StressAverage::Triangle);
    EXPECT_NEAR(block.value, exact_mean, 1e-12 * exact_mean) << n;  // round-off of the area sums
    EXPECT_EQ(block.index, 0);
    EXPECT_NEAR(block.at.x(), W / 2, 1e-12);                         // block centroid, round-off
    EXPECT_NEAR(block.at.y(), H / 2, 1e-12);
    EXPECT_GT(tri.value, previous_max) << n;                          // mesh-dependent, grows ...
    EXPECT_LT(tri.value, exact_peak) << n;                            // ... towards the corner value
    previous_max = tri.value;
  }
  EXPECT_GT(previous_max, 1.5 * exact_mean);  // the regularised measure is far from the peak
  // Two blocks: the maximum is taken over the blocks' means (block 1 holds the larger stress).
  Mesh two = rectangle_mesh(W, H, 2, 1);
  two.blocks.resize(2);
  two.triangle_block = {0, 0, 1, 1};
  const std::vector<std::array<double, 3>> s2 = {{-1e6, 0, 0}, {-3e6, 0, 0}, {-4e6, 0, 0}, {-4e6, 0, 0}};
  const LargestStress b2 = largest_stress(two, s2, {}, StressMeasure::MaxCompressive, StressAverage::Block);
  EXPECT_EQ(b2.index, 1);
  EXPECT_DOUBLE_EQ(b2.value, 4e6);
  const std::vector<std::array<double, 3>> s1 = {{-1e6, 0, 0}, {-3e6, 0, 0}, {-0.5e6, 0, 0}, {-0.5e6, 0, 0}};
  EXPECT_DOUBLE_EQ(largest_stress(two, s1, {}, StressMeasure::MaxCompressive, StressAverage::Block).value,
                   2e6);  // equal areas: (1 + 3) / 2 MPa
}

}  // namespace
}  // namespace femdem::vault
