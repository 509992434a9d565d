// A converged static state is accepted only if it is physical (analysis/state_admissibility.h):
// no inverted triangle (det F > 0) and no node moved farther than the model's size.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "analysis/simulation.h"
#include "analysis/state_admissibility.h"
#include "model_builders.h"

namespace femdem {
namespace {

using test::json;

// Two 1 m x 1 m blocks side by side (bounding-box diagonal sqrt(5) = 2.236 m), fixed base block.
std::unique_ptr<Simulation> two_blocks() {
  json m = test::base_model("two blocks", 1e9, 0.2, 2000.0);
  m["blocks"] = json::array({test::block("left", test::rectangle(0.0, 0.0, 1.0, 1.0)),
                             test::block("right", test::rectangle(1.0, 0.0, 2.0, 1.0))});
  m["interfaces"] = json::array({{{"name", "dry"}, {"pn", 1e10}, {"pt", 1e10}, {"mu", 0.5}}});
  m["joints"] = {{"default", "dry"}};
  return std::make_unique<Simulation>(test::read(m));
}

TEST(StateAdmissibility, ReferenceAndRigidMotionsWithinTheModelSizeAreAdmissible) {
  const std::unique_ptr<Simulation> sim_ptr = two_blocks();
  const Simulation& sim = *sim_ptr;
  Eigen::VectorXd u = Eigen::VectorXd::Zero(2 * sim.mesh.num_nodes());
  EXPECT_EQ(inadmissible_state_reason(sim.mesh, u), "");
  for (int n = 0; n < sim.mesh.num_nodes(); ++n) u.segment<2>(2 * n) = Vec2(1.5, -0.7);  // |u| = 1.66 m < 2.236 m
  EXPECT_EQ(inadmissible_state_reason(sim.mesh, u), "");
}

TEST(StateAdmissibility, AnInvertedTriangleIsRejected) {
  const std::unique_ptr<Simulation> sim_ptr = two_blocks();
  const Simulation& sim = *sim_ptr;
  Eigen::VectorXd u = Eigen::VectorXd::Zero(2 * sim.mesh.num_nodes());
  // Mirror the first block about its vertical centre line x = 0.5: every triangle of it is
  // reflected (det F = -1) while no node moves more than 1 m.
  const BlockMesh& b = sim.mesh.blocks[0];
  for (int n = b.first_node; n < b.first_node + b.num_nodes; ++n) u[2 * n] = 1.0 - 2.0 * sim.mesh.nodes[n].x();
  const std::string why = inadmissible_state_reason(sim.mesh, u);
  EXPECT_NE(why.find("inverted"), std::string::npos) << why;
  EXPECT_NE(why.find("block 0"), std::string::npos) << why;
}

TEST(StateAdmissibility, ANodeMovedFartherThanTheModelSizeIsRejected) {
  const std::unique_ptr<Simulation> sim_ptr = two_blocks();
  const Simulation& sim = *sim_ptr;
  Eigen::VectorXd u = Eigen::VectorXd::Zero(2 * sim.mesh.num_nodes());
  const BlockMesh& b = sim.mesh.blocks[1];
  for (int n = b.first_node; n < b.first_node + b.num_nodes; ++n) u[2 * n + 1] = 2.3;  // > 2.236 m, rigid
  const std::string why = inadmissible_state_reason(sim.mesh, u);
  EXPECT_NE(why.find("more than the model's size 2.24 m"), std::string::npos) << why;
  for (int n = b.first_node; n < b.first_node + b.num_nodes; ++n) u[2 * n + 1] = 2.2;  // just inside
  EXPECT_EQ(inadmissible_state_reason(sim.mesh, u), "");
}

}  // namespace
}  // namespace femdem
