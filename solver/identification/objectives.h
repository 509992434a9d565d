// Objective functions of the identification (what the GA minimises), as functions of the forward
// model's outputs. Any callable of this type is a valid (plug-in) objective.
//
//   paper_eq1         f_v = ln( sum_i |d_ex_i - d_i| + eps )        paper Eq. 1 and the f_v below it
//   authors_l2_log10  f_v = log10( ||d_ex - d||_2 + eps )            the authors' funcost.m (errata E11)
//   log_sum_outputs   f_v = ln( sum_i out_i + eps )                  paper Eq. 4 (vault: out_i >= 0 per condition)
//   first_output      f_v = out_0                                    the model computes its own objective
//   half_chi_square   f_v = 1/2 sum_i ((d_i - d_ex_i) / sigma_i)^2    the least-squares cost of the refinement
// with eps = 1e-16 (paper, below Eq. 1). A perfect fit gives ln(1e-16) = -36.84 (base 10: -16),
// the value the paper's vault run aims at ("fitness limit" log_epsilon in the problem file).
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "identification/batch_evaluator.h"
#include "identification/forward_model.h"

namespace femdem::identification {

constexpr double kObjectiveEpsilon = 1e-16;  // the paper's epsilon, Section 3.2

using OutputObjective = std::function<double(const std::vector<double>& outputs)>;

enum class ObjectiveKind { PaperEq1, AuthorsL2Log10, LogSumOutputs, FirstOutput, HalfChiSquare };
const char* to_string(ObjectiveKind k);

double paper_eq1(const std::vector<double>& measured, const std::vector<double>& simulated);
double authors_l2_log10(const std::vector<double>& measured, const std::vector<double>& simulated);
double log_sum_outputs(const std::vector<double>& outputs);
double half_chi_square(const std::vector<double>& measured, const std::vector<double>& simulated,
                       const std::vector<double>& sigma);

// Whether the kind compares outputs with measurements (and so needs them).
bool needs_measurements(ObjectiveKind k);

// The value of the objective for a perfect fit (misfit 0): ln(eps), log10(eps), ln(eps), -inf, 0.
double zero_misfit_value(ObjectiveKind k);

// The objective of `kind` as a function of the outputs; measured and sigma are used by the kinds
// that need them (sizes are checked on each call: a mismatch throws std::runtime_error, which the
// GA counts as a failed evaluation).
OutputObjective make_output_objective(ObjectiveKind kind, std::vector<double> measured = {},
                                      std::vector<double> sigma = {});

// The GA's objective: run the model, then apply f to its outputs. A failed run fails the evaluation.
Objective make_model_objective(std::shared_ptr<const ForwardModel> model, OutputObjective f);

}  // namespace femdem::identification
