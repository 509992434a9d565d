// Built-in analytic forward models for `femdem identify` (problem file: "model": {"analytic": ...}).
// They make the identification engine testable end to end without a FemDem run; they are not
// substitutes for one. Parameters point into the model object itself (e.g. "/rate").
//
//   kind                 keys (numbers unless noted)            outputs
//   rastrigin, ackley,   x: array                               [f(x)] (benchmark_functions.h)
//   rosenbrock, sphere
//   exponential_decay    amplitude, rate, offset, t: array       y_i = amplitude exp(-rate t_i) + offset
//   polynomial           coefficients: array, t: array           y_i = sum_j coefficients_j t_i^j
//   self_weight_column   E, rho, length, y: array;               axial displacement of a bar fixed at y = 0,
//                        optional g (9.81), area (1),            loaded by its weight and a top force F:
//                        top_force (0)                           u(y) = -[rho g (L y - y^2/2) / E + F y / (E A)]
// The column (Timoshenko & Goodier, "Theory of Elasticity", 3rd ed., Art. 98, one-dimensional
// form) reproduces the bridge's rho/E valley (errata E12): with F = 0 the data fix rho/E only,
// with F != 0 they fix E and rho separately.
#pragma once
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "identification/forward_model.h"

namespace femdem::identification {

// Checks the analytic model object (`model` at `pointer` in problem file `file`) and returns its
// forward model. Throws femdem::InputError for an unknown kind, a missing or wrong key.
std::unique_ptr<ForwardModel> make_analytic_forward_model(const nlohmann::json& model,
                                                          const std::vector<std::string>& parameter_pointers,
                                                          const std::string& file, const std::string& pointer);

}  // namespace femdem::identification
