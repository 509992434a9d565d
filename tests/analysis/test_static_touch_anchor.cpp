// A contact that closes in the first load step of a static run (one step by default,
// model.h) sticks from where it touched, measured from the reference configuration
// (docs/mechanics.md, Section 5, touch anchor). A slider 1e-8 m above a base (no joint: the
// gap exceeds the interface tolerance, 1e-9 of the model size) is pressed in by
// kPenetration while moved by U along the base, both prescribed on all its nodes, the base
// held on all of its own: both blocks stay unstrained and the force between them is the
// contact force alone. The relative path is linear over the step; the gap closes at
// lambda = g0 / (g0 + penetration) of it, so the elastic slip is U (1 - lambda) and the
// friction force is pt U (1 - lambda) per unit area in stick, i.e. F / N = pt U (1 - lambda) /
// (pn penetration), and mu in slip. Anchoring at the current projection gives F = 0.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/simulation.h"
#include "model_builders.h"

namespace femdem {
namespace {

using test::json;

constexpr double kMu = 0.5, kPn = 1e10, kPt = 1e10;  // [-], [N/m^3], [N/m^3]
constexpr double kGap = 1e-8, kPenetration = 1e-6;   // [m]

// Force of the base on the slider after a one-step static run moving the slider by (ux, down).
Vec2 friction_after_one_step(double ux) {
  json m = test::base_model("slider pressed across a gap while moved", 1e9, 0.2, 2500, 0.0);
  m["blocks"] = json::array({test::block("base", test::rectangle(-1.0, -0.5, 3.0, 0.0)),
                             test::block("slider", test::rectangle(0.0, kGap, 0.5, 0.25))});
  m["interfaces"] = json::array({{{"name", "dry"}, {"pn", kPn}, {"pt", kPt}, {"mu", kMu}}});
  m["joints"] = {{"default", "dry"}};
  m["boundary_conditions"] = json::array(
      {{{"type", "fixed"}, {"where", {{"blocks", {"base"}}}}},
       {{"type", "displacement"}, {"where", {{"blocks", {"slider"}}}}, {"ux", ux}, {"uy", -(kGap + kPenetration)}}});
  Simulation sim(test::read(m));
  EXPECT_EQ(sim.model.analysis.statics.load_steps, 1);
  EXPECT_TRUE(sim.mesh.interfaces.empty());  // contact alone
  const RunResult r = run(sim, nullptr);
  EXPECT_TRUE(r.success) << r.message;
  EXPECT_EQ(r.steps, 1);
  // The force at the converged state, from the committed history (in stick the committed anchor
  // is the touch anchor; in slip the return-mapped one, at the same traction).
  Eigen::VectorXd f;
  sim.assembler.internal_force(r.u, nullptr, f, nullptr);
  Vec2 force = Vec2::Zero();
  const BlockMesh& slider = sim.mesh.blocks[1];
  for (int n = slider.first_node; n < slider.first_node + slider.num_nodes; ++n) force -= f.segment<2>(2 * n);
  return force;
}

TEST(StaticTouchAnchor, AContactClosingInTheFirstLoadStepSticksFromWhereItTouched) {
  const double lambda = kGap / (kGap + kPenetration);
  const double slip_limit = kMu * kPn * kPenetration / kPt;  // 5e-7 m
  // Stick: U (1 - lambda) = 1.98e-7 m < 5e-7 m.
  const double U = 2e-7;
  ASSERT_LT(U * (1.0 - lambda), slip_limit);
  const Vec2 stick = friction_after_one_step(U);
  ASSERT_GT(stick.y(), 0.0);
  // Round-off: gaps of 1e-6 m and slips of 2e-7 m formed from coordinates of ~1 m
  // (1e-16 / 2e-7 ~ 5e-10 relative).
  EXPECT_NEAR(-stick.x() / stick.y(), kPt * U * (1.0 - lambda) / (kPn * kPenetration), 1e-8);
  // Slip: ten times further, U (1 - lambda) = 1.98e-6 m > 5e-7 m: the full Coulomb force.
  const Vec2 slip = friction_after_one_step(10.0 * U);
  ASSERT_GT(slip.y(), 0.0);
  EXPECT_NEAR(-slip.x() / slip.y(), kMu, 1e-8);
}

}  // namespace
}  // namespace femdem
