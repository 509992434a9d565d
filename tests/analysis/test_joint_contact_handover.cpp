// The handover of a sliding dry joint to the node-to-segment contact (analysis/assembler.cpp,
// docs/mechanics.md Section 3): the slider of tests/analysis/test_friction_dynamics.cpp is
// driven rigidly along its 0.5 m base at a fixed penetration, 6 mm per increment, past the 10 %
// (0.05 m) at which the joint gives way to contact. Coulomb sliding requires the tangential
// force to be mu times the normal one in every increment, in particular in the first increment
// carried by contact (the contacts there touched at the start of the increment, Section 5,
// touch anchor; anchoring them at their current projection gave no friction in that increment).
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/simulation.h"
#include "model_builders.h"

namespace femdem {
namespace {

using test::json;

TEST(JointContactHandover, SlidingStaysAtTheCoulombLimitAcrossTheHandover) {
  constexpr double kMu = 0.5, kPenetration = 1e-6;  // [m]
  json m = test::base_model("slider driven across the handover", 1e9, 0.2, 2500, 0.0);
  m["blocks"] = json::array({test::block("base", test::rectangle(-1.0, -0.5, 3.0, 0.0)),
                             test::block("slider", test::rectangle(0.0, 0.0, 0.5, 0.25))});
  m["interfaces"] = json::array({{{"name", "dry"}, {"pn", 1e10}, {"pt", 1e10}, {"mu", kMu}}});
  m["joints"] = {{"default", "dry"}};
  m["boundary_conditions"] = json::array({{{"type", "fixed"}, {"where", {{"y", -0.5}}}}});
  Simulation sim(test::read(m));
  const BlockMesh& slider = sim.mesh.blocks[1];
  Eigen::VectorXd u = Eigen::VectorXd::Zero(2 * sim.mesh.num_nodes()), f;
  int first_contact_increment = -1;
  for (int k = 0; k <= 20; ++k) {  // slip 0 ... 0.12 m
    for (int n = slider.first_node; n < slider.first_node + slider.num_nodes; ++n)
      u.segment<2>(2 * n) = Vec2(0.006 * k, -kPenetration);
    sim.assembler.internal_force(u, nullptr, f, nullptr);
    // Force of the interface on the slider (the slider's triangles are unstrained: rigid motion).
    Vec2 r = Vec2::Zero();
    for (int n = slider.first_node; n < slider.first_node + slider.num_nodes; ++n) r -= f.segment<2>(2 * n);
    const bool by_contact = sim.assembler.num_active_contacts() > 0;
    if (by_contact && first_contact_increment < 0) first_contact_increment = k;
    ASSERT_GT(r.y(), 0.0) << "increment " << k;
    // Increment 0 is the start (no slip, no friction); afterwards every increment slides 6 mm,
    // far beyond the elastic slip mu p / pt = 5e-7 m. Round-off: forces ~1e3 N from gaps of
    // 1e-6 m formed from coordinates of ~1 m (1e-16 / 1e-6 = 1e-10 relative).
    if (k > 0) {
      EXPECT_NEAR(r.x(), -kMu * r.y(), 1e-9 * r.y()) << "increment " << k << (by_contact ? " (contact)" : " (joint)");
    }
    sim.assembler.commit();
  }
  // The joint slid 0.054 m > 0.05 m at increment 9; its commit handed over to contact.
  EXPECT_EQ(first_contact_increment, 10);
}

}  // namespace
}  // namespace femdem
