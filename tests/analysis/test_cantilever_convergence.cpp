// Verification: mesh refinement of a cantilever built from one block. Constant-strain
// triangles converge in displacement at second order, so halving h divides the error of the
// tip deflection by ~4. The limit is compared with Timoshenko beam theory,
//   delta = P L^3 / (3 E I) + P L / (kappa G A),   kappa = 5/6,
// which the 2D solution matches up to the clamped-end effect (a few per cent for L/H = 8).
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/simulation.h"
#include "model_builders.h"
#include "common/verification_record.h"

namespace femdem {
namespace {

using test::json;

double tip_deflection(double h) {
  const double L = 4.0, H = 0.5;
  json m = test::base_model("cantilever", 30e9, 0.25, 2500, 0.0);
  m["blocks"] = json::array({test::block("beam", test::rectangle(0, 0, L, H), {{"max_size", h}})});
  m["blocks"][0]["edge_tags"] = {{"tip", {1}}};
  m["boundary_conditions"] = json::array({{{"type", "fixed"}, {"where", {{"x", 0.0}}}}});
  // Total tip shear P = 1e5 N spread uniformly over the tip (traction P / H per unit length).
  m["loads"] = json::array({{{"type", "edge"}, {"edges", {{"tag", "tip"}}}, {"direction", "y"}, {"value", -1e5 / H}}});
  m["output"]["control_points"] = json::array({{{"name", "tip"}, {"point", {L, 0.5 * H}}}});
  Simulation sim(test::read(m));
  const RunResult r = run(sim, nullptr);
  EXPECT_TRUE(r.success) << r.message;
  return r.control_displacements[0].y();
}

TEST(CantileverConvergence, TipDeflectionConvergesAtSecondOrder) {
  const double d1 = tip_deflection(0.25), d2 = tip_deflection(0.125), d3 = tip_deflection(0.0625);
  const double order = std::log2((d2 - d1) / (d3 - d2));
  // Second order expected; the meshes are refined but not exactly nested, so allow 1.6-2.4.
  EXPECT_GT(order, 1.6) << d1 << " " << d2 << " " << d3;
  EXPECT_LT(order, 2.4) << d1 << " " << d2 << " " << d3;

  const double E = 30e9, nu = 0.25, L = 4.0, H = 0.5, P = 1e5;
  const double I = H * H * H / 12.0, A = H, G = E / (2 * (1 + nu));
  const double timoshenko = -(P * L * L * L / (3 * E * I) + P * L / (5.0 / 6.0 * G * A));
  const double extrapolated = d3 + (d3 - d2) / (std::pow(2.0, order) - 1.0);  // Richardson
  test::record_accuracy("cantilever.convergence_order", std::abs(order - 2.0), 0.4,
                        "CST displacement error O(h^2); measured order minus 2");
  test::record_accuracy("cantilever.extrapolated_tip_deflection",
                        std::abs(extrapolated / timoshenko - 1.0), 0.03,
                        "Timoshenko beam, kappa = 5/6 (clamped-end effect a few %)");
  EXPECT_NEAR(extrapolated, timoshenko, 0.03 * std::abs(timoshenko));  // clamped-end effect
}

}  // namespace
}  // namespace femdem
