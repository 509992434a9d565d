// The model and spec of the forward-model tests (test_femdem_forward_model.cpp,
// test_forward_model_snapshot.cpp): a 1 x 2 m stone block under self-weight whose E and rho the
// identification patches, with two control points on its top.
#pragma once
#include <string>

#include "identification/forward_model.h"
#include "model_builders.h"

namespace femdem::test {

// The block on the ground (fixed at y = 0) or, unsupported, free to fall; gravity g [m/s^2].
inline json block_under_self_weight(bool supported, double g = 9.81) {
  json m = base_model("block under self-weight", 32e9, 0.15, 2500, g);
  m["blocks"] = json::array({block("b", rectangle(0, 0, 1, 2), {{"max_size", 0.5}})});
  if (supported) m["boundary_conditions"] = json::array({{{"type", "fixed"}, {"where", {{"y", 0.0}}}}});
  m["output"]["control_points"] = json::array({{{"name", "top_left"}, {"point", {0.0, 2.0}}},
                                               {{"name", "top_right"}, {"point", {1.0, 2.0}}}});
  return m;
}

// The forward model of `model` whose parameters are (E, rho) of its material 0; `options` stands
// for the problem file's "model" object.
inline identification::ForwardModelSpec forward_model_spec(const json& model, const json& options) {
  identification::ForwardModelSpec spec;
  spec.model = model;
  spec.model_file = "block.json";
  spec.parameter_pointers = {"/materials/0/E", "/materials/0/rho"};
  spec.options = options;
  spec.problem_file = "problem.json";
  return spec;
}

}  // namespace femdem::test
