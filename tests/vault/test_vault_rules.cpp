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
