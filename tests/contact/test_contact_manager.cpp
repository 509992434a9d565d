// Contact manager, verification against closed-form results: uniform pressure between flat
// faces, stick/slip of a sliding block at the Coulomb limit with its friction work, continuity of
// the tangential force across master edges, history (commit / rollback / opening), suppression
// by intact joints, the neighbour-map option and the assembled tangent.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "contact_test_forces.h"
#include "contact_test_meshes.h"
#include "mechanics/contact_manager.h"
#include "mechanics/contact_suppression.h"

namespace femdem {
namespace {

using namespace test::dry_contact;  // the interface, manager and force helpers

// Lower block [0, 1] x [0, 0.5] and upper block [0, 1] x [0.5 - delta, 1], faces split into
// n_lower and n_upper segments. The mesh is optionally turned rigidly by `angle`.
Mesh pressed_pair(int n_lower, int n_upper, double angle = 0.0) {
  Mesh m;
  test::add_rectangle(m, 0, 0, 1, 0.5, n_lower, 1);
  test::add_rectangle(m, 0, 0.5 - kDelta, 1, 1, n_upper, 1);
  for (Vec2& p : m.nodes) p = test::rigid(p, angle, Vec2(3.0, -1.0));
  return m;
}

TEST(ContactManager, MatchingFlatFacesCarryExactlyTheUniformPressure) {
  for (double angle : {0.0, 0.4}) {
    const int n = 4;
    const Mesh m = pressed_pair(n, n, angle);
    ContactManager cm = make_manager(m);
    const Eigen::VectorXd f = node_forces(cm, Eigen::VectorXd::Zero(2 * m.num_nodes()));
    const Vec2 up = test::rigid(Vec2(0, 1), angle, Vec2::Zero());
    // Consistent nodal forces of the uniform pressure pn * delta on a face of n segments of
    // length h: p h t at interior nodes, p h t / 2 at the corners; zero elsewhere.
    const double h = 1.0 / n;
    for (int i = 0; i < m.num_nodes(); ++i) {
      const Vec2 fi(f(2 * i), f(2 * i + 1));
      const Vec2 local = test::rigid(m.nodes[i] - Vec2(3.0, -1.0), -angle, Vec2::Zero());
      const bool lower = m.node_block[i] == 0;
      const bool on_face = std::abs(local.y() - (lower ? 0.5 : 0.5 - kDelta)) < 1e-12;
      const bool corner = std::abs(local.x()) < 1e-12 || std::abs(local.x() - 1.0) < 1e-12;
      const double expected = on_face ? kPressure * h * kThickness * (corner ? 0.5 : 1.0) : 0.0;
      // Exact up to round-off (gaps from coordinates of size ~3 m: ~1e-16 * 3 / 1e-4).
      EXPECT_NEAR(fi.dot(up), lower ? -expected : expected, 1e-10 * kPressure * h * kThickness) << "node " << i;
      EXPECT_NEAR(fi.dot(Vec2(up.y(), -up.x())), 0.0, 1e-10 * kPressure * h * kThickness) << "node " << i;
    }
    EXPECT_EQ(cm.num_penetrating(), 2 * (n + 1));  // each pass: the n + 1 nodes of one face
  }
}

TEST(ContactManager, NonMatchingFlatFacesCarryTheExactResultant) {
  const Mesh m = pressed_pair(5, 3);
  ContactManager cm = make_manager(m);
  const Eigen::VectorXd f = node_forces(cm, Eigen::VectorXd::Zero(2 * m.num_nodes()));
  const Vec2 r = block_resultant(m, 1, f);
  const double N = kPressure * 1.0 * kThickness;
  EXPECT_NEAR(r.y(), N, 1e-10 * N);  // round-off
  EXPECT_NEAR(r.x(), 0.0, 1e-10 * N);
  EXPECT_NEAR((block_resultant(m, 0, f) + r).norm(), 0.0, 1e-10 * N);  // action = reaction
  // The pressure's centre is the face's midpoint x = 0.5 (symmetric tributaries).
  double moment = 0.0;
  for (int i = m.blocks[1].first_node; i < m.blocks[1].first_node + m.blocks[1].num_nodes; ++i)
    moment += (m.nodes[i].x() - 3.5) * f(2 * i + 1);  // pressed_pair shifts x by 3
  EXPECT_NEAR(moment, 0.0, 1e-10 * N);
  // Penalty energy: p^2 / (2 pn) per unit area, on area 1 m x t.
  EXPECT_NEAR(cm.energies().elastic, 0.5 * kLaw.pn * kDelta * kDelta * kThickness, 1e-10 * N * kDelta);
}

TEST(ContactManager, SlidingBlockSticksThenSlipsAtTheCoulombLimit) {
  const Mesh m = pressed_pair(2, 2);
  ContactManager cm = make_manager(m);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(2 * m.num_nodes());
  const double N = kPressure * kThickness;  // normal force on the 1 m face [N]
  node_forces(cm, u);
  cm.commit();  // contact starts at rest: anchors at the initial projections
  const int steps = 40;
  const double ds = 4.0 * kSlipLimit / steps;
  double dissipated = 0.0, s_prev = 0.0;
  for (int k = 1; k <= steps; ++k) {
    const double s = k * ds;
    translate_block(m, 1, Vec2(s, 0.0), u);
    const Eigen::VectorXd f = node_forces(cm, u);
    cm.commit();
    const double F = -block_resultant(m, 1, f).x();  // friction resists the motion
    // Elastic-perfectly-plastic: pt s per unit area until mu p, then mu p (mu N in total).
    const double expected = std::min(kLaw.pt * s, kLaw.mu * kPressure) * kThickness;
    EXPECT_NEAR(F, expected, 1e-9 * N) << "step " << k;
    EXPECT_NEAR(block_resultant(m, 1, f).y(), N, 1e-9 * N);
    // Friction work: mu N times the plastic slip (exact per step: constant traction while slipping).
    if (s > kSlipLimit) dissipated += kLaw.mu * N * (s - std::max(s_prev, kSlipLimit));
    s_prev = s;
    EXPECT_NEAR(cm.energies().dissipated, dissipated, 1e-9 * kLaw.mu * N * kSlipLimit) << "step " << k;
  }
  // Unloading from the plateau is elastic (slope pt) from the moved anchors.
  const double back = 0.5 * kSlipLimit;
  translate_block(m, 1, Vec2(steps * ds - back, 0.0), u);
  const Eigen::VectorXd f = node_forces(cm, u);
  EXPECT_NEAR(-block_resultant(m, 1, f).x(), (kLaw.mu * kPressure - kLaw.pt * back) * kThickness, 1e-9 * N);
}

TEST(ContactManager, TangentialForceIsContinuousAcrossMasterEdges) {
  // Lower face split at x = 1 into edges (2,.5)-(1,.5) and (1,.5)-(0,.5); the upper block's
  // bottom-right corner starts 2e-5 m left of the vertex and slides across it, in stick, then
  // into slip, then back.
  Mesh m;
  test::add_rectangle(m, 0, 0, 2, 0.5, 2, 1);
  test::add_rectangle(m, 0.5, 0.5 - kDelta, 1.0 - 2e-5, 1.0);
  const int corner = m.blocks[1].first_node + 1;  // (1 - 2e-5, 0.5 - delta)
  ContactManager cm = make_manager(m);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(2 * m.num_nodes());
  node_forces(cm, u);
  cm.commit();
  auto corner_contact = [&]() -> const ContactRecord& {
    for (const ContactRecord& r : cm.contacts())
      if (r.slave_node == corner) return r;
    ADD_FAILURE() << "corner contact missing";
    return cm.contacts().front();
  };
  std::vector<int> edges;
  double s = 0.0;
  const double ds = 4e-6;  // 10 steps reach 4e-5 < kSlipLimit = 5e-5: all stick
  for (int k = 1; k <= 16; ++k) {
    s = k * ds;
    translate_block(m, 1, Vec2(s, 0.0), u);
    node_forces(cm, u);
    cm.commit();
    const ContactRecord& r = corner_contact();
    edges.push_back(r.master_edge);
    // The master face runs in -x (counter-clockwise top edge), so sliding in +x is a negative slip.
    const double expected = -std::min(kLaw.pt * s, kLaw.mu * kPressure);
    // Traction from positions of size ~1 m: round-off ~1e-16 m relative to slips of ~1e-5 m.
    EXPECT_NEAR(r.shear_traction, expected, 1e-8 * kLaw.mu * kPressure) << "step " << k;
  }
  // The corner crossed from the left edge (global id 4) to the right one (3) at step 5.
  EXPECT_EQ(edges.front(), 4);
  EXPECT_EQ(edges.back(), 3);
  // Back by 3e-5: elastic unloading from the anchor that was carried across the vertex.
  translate_block(m, 1, Vec2(s - 3e-5, 0.0), u);
  node_forces(cm, u);
  EXPECT_NEAR(corner_contact().shear_traction, -(kLaw.mu * kPressure - kLaw.pt * 3e-5), 1e-8 * kLaw.mu * kPressure);
  // Further back, onto the first edge again, into reverse slip.
  translate_block(m, 1, Vec2(s - 1.5e-4, 0.0), u);
  node_forces(cm, u);
  EXPECT_EQ(corner_contact().master_edge, 4);
  EXPECT_NEAR(corner_contact().shear_traction, kLaw.mu * kPressure, 1e-8 * kLaw.mu * kPressure);
}

TEST(ContactManager, RollbackKeepsTheCommittedHistory) {
  const Mesh m = pressed_pair(1, 1);
  ContactManager cm = make_manager(m);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(2 * m.num_nodes());
  translate_block(m, 1, Vec2(0.5 * kSlipLimit, 0.0), u);
  node_forces(cm, Eigen::VectorXd::Zero(u.size()));
  cm.commit();
  const Eigen::VectorXd f1 = node_forces(cm, u);
  cm.commit();
  Eigen::VectorXd u2 = u;
  translate_block(m, 1, Vec2(5.0 * kSlipLimit, 0.0), u2);  // a trial far into slip
  node_forces(cm, u2);
  cm.rollback();
  EXPECT_LT((node_forces(cm, u) - f1).norm(), 1e-12 * f1.norm());
  node_forces(cm, u2);
  cm.commit();  // now the slip is accepted: going back to u unloads from the moved anchors
  EXPECT_GT((node_forces(cm, u) - f1).norm(), 0.1 * f1.norm());
}

TEST(ContactManager, OpeningDropsTheContactAndClosingStartsAfresh) {
  const Mesh m = pressed_pair(1, 1);
  ContactManager cm = make_manager(m);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(2 * m.num_nodes());
  node_forces(cm, u);
  cm.commit();
  translate_block(m, 1, Vec2(0.5 * kSlipLimit, 0.0), u);
  EXPECT_GT(node_forces(cm, u).norm(), 0.0);
  cm.commit();
  EXPECT_EQ(cm.contacts().size(), 4u);
  translate_block(m, 1, Vec2(0.5 * kSlipLimit, 2.0 * kDelta), u);  // lifted off
  EXPECT_EQ(node_forces(cm, u).norm(), 0.0);
  EXPECT_TRUE(cm.contacts().empty());
  cm.commit();
  translate_block(m, 1, Vec2(0.5 * kSlipLimit, 0.0), u);  // straight back down
  const Eigen::VectorXd f = node_forces(cm, u);
  // The old anchors are gone: the new contacts touched where they are (no tangential force).
  EXPECT_NEAR(block_resultant(m, 1, f).x(), 0.0, 1e-12 * kPressure * kThickness);
  EXPECT_EQ(cm.contacts().size(), 4u);
}

TEST(ContactManager, IntactJointsSuppressTheirContacts) {
  Mesh m = pressed_pair(1, 1);
  // The joint segment between the lower top edge (edge 2: (1,.5)-(0,.5), nodes 2-3) and the
  // upper bottom edge (edge 0: (0,.5-d)-(1,.5-d), nodes 4-5); point 0 of edge a faces point 1 of
  // edge b.
  m.interfaces.push_back(test::bonded_segment(m, 0, 2, 1, 0));
  const test::JointFilters joints(m);
  ContactManager cm = make_manager(m);
  cm.set_suppression(joints.covered);
  const Eigen::VectorXd u = Eigen::VectorXd::Zero(2 * m.num_nodes());
  EXPECT_EQ(node_forces(cm, u).norm(), 0.0);
  EXPECT_TRUE(cm.contacts().empty());
  joints.suppression->set_intact(0, false);  // the joint broke: contact takes over
  const Eigen::VectorXd f = node_forces(cm, u);
  EXPECT_EQ(cm.contacts().size(), 4u);
  EXPECT_NEAR(block_resultant(m, 1, f).y(), kPressure * kThickness, 1e-9 * kPressure * kThickness);
}

// A joint's end node on a kink of its master's boundary (the bridge's voussoir midpoint node
// under a cut spandrel brick): the master (block 0) has a reflex vertex at (1, 1) between its
// bonded top edge 3, (1,1)-(0,1), and edge 2, (2,1.1)-(1,1); the slave (block 1) is bonded
// along (0,1)-(1,1). Moved right and down, the slave's corner node projects on edge 2. While the
// joint is intact it carries that node (contact_suppression.h): no contact on edge 2, whose
// tributary length would come from the bonded slave edge; once broken, contact takes over.
TEST(ContactManager, IntactJointCoversItsEndNodeOnTheMastersNextEdgeAtAKink) {
  Mesh m;
  test::add_polygon_block(m, Polygon{{0, 0}, {2, 0}, {2, 1.1}, {1, 1}, {0, 1}});  // nodes 0-4
  test::add_rectangle(m, 0, 1, 1, 2);                                             // nodes 5-8
  m.interfaces.push_back(test::bonded_segment(m, 0, 3, 1, 0));  // master edge 3 (nodes 3, 4), slave edge 0 (5, 6)
  const test::JointFilters joints(m);
  EXPECT_TRUE(joints.covered(6, 0, 3));   // the bonded edge, as before
  EXPECT_TRUE(joints.covered(6, 0, 2));   // the master's other edge at the kink
  EXPECT_FALSE(joints.covered(6, 0, 1));  // not at that vertex
  EXPECT_TRUE(joints.covered(3, 1, 1));   // the master's end node likewise on the slave's side edge
  ContactManager cm = make_manager(m);
  cm.set_suppression(joints.covered);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(2 * m.num_nodes());
  translate_block(m, 1, Vec2(0.01, -kDelta), u);  // node 6 at (1.01, 1 - kDelta): below edge 2
  EXPECT_EQ(node_forces(cm, u).norm(), 0.0);
  EXPECT_TRUE(cm.contacts().empty());
  joints.suppression->set_intact(0, false);
  node_forces(cm, u);
  bool on_edge_2 = false;
  for (const ContactRecord& r : cm.contacts())
    on_edge_2 |= r.slave_node == 6 && r.master_block == 0 && r.master_edge == 2 && r.gap < 0.0;
  EXPECT_TRUE(on_edge_2);
}

TEST(ContactManager, NeighbourMapIgnoresBlocksThatWereApart) {
  // Ground, a block on it, and a block hovering 1 m above the ground that is then dropped into it.
  Mesh m;
  test::add_rectangle(m, 0, 0, 3, 0.5);
  test::add_rectangle(m, 0, 0.5, 1, 1.0);
  test::add_rectangle(m, 2, 1.5, 3, 2.0);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(2 * m.num_nodes());
  translate_block(m, 2, Vec2(0.0, -1.0 - kDelta), u);
  ContactSettings grid, map;
  map.search = ContactSettings::Search::InitialNeighbours;
  ContactManager by_grid = make_manager(m, grid), by_map = make_manager(m, map);
  node_forces(by_grid, u);
  node_forces(by_map, u);
  EXPECT_EQ(by_grid.candidate_pairs(), (std::vector<BlockPair>{{0, 1}, {0, 2}}));
  EXPECT_EQ(by_map.candidate_pairs(), (std::vector<BlockPair>{{0, 1}}));
  // The dropped block's two bottom corners on the ground, and the ground's corner flush with
  // its bottom-right corner against its bottom face.
  EXPECT_EQ(by_grid.num_penetrating(), 3);
  EXPECT_EQ(by_map.num_penetrating(), 0);
}

TEST(ContactManager, AssembledTangentMatchesFiniteDifferences) {
  const Mesh m = pressed_pair(3, 2, 0.3);
  ContactManager cm = make_manager(m);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(2 * m.num_nodes());
  const Vec2 slide = test::rigid(Vec2(0.3 * kSlipLimit, -0.2 * kDelta), 0.3, Vec2::Zero());
  translate_block(m, 1, slide, u);
  node_forces(cm, Eigen::VectorXd::Zero(u.size()));
  cm.commit();  // anchors at the undisplaced positions: the slide is a stick state
  Eigen::VectorXd f0 = Eigen::VectorXd::Zero(u.size());
  std::vector<Eigen::Triplet<double>> trip;
  cm.add_internal_force(u, f0, &trip);
  Eigen::SparseMatrix<double> K(u.size(), u.size());
  K.setFromTriplets(trip.begin(), trip.end());
  const Eigen::MatrixXd Kd(K);
  const double h = 1e-9;  // [m], well inside the stick range (slips ~1e-5 m)
  Eigen::MatrixXd Kfd(u.size(), u.size());
  for (int j = 0; j < u.size(); ++j) {
    Eigen::VectorXd up = u, um = u, fp = Eigen::VectorXd::Zero(u.size()), fm = fp;
    up(j) += h;
    um(j) -= h;
    cm.add_internal_force(up, fp, nullptr);
    cm.add_internal_force(um, fm, nullptr);
    Kfd.col(j) = (fp - fm) / (2.0 * h);
  }
  // Central differences: round-off |f| eps / h ~ 1e-7 relative to the penalty stiffness.
  EXPECT_LT((Kd - Kfd).cwiseAbs().maxCoeff(), 1e-6 * Kd.cwiseAbs().maxCoeff());
}

TEST(ContactManager, StiffnessBoundForTheStableStep) {
  const Mesh m = pressed_pair(2, 1);  // lower block: corners have tributary (0.5 + 0.5) / 2
  const ContactManager cm = make_manager(m);
  const std::vector<double> k = cm.nodal_stiffness_bound();
  EXPECT_DOUBLE_EQ(k[0], kLaw.pn * 0.5 * kThickness);  // corner (0,0): half of 0.5 + half of 0.5
  EXPECT_DOUBLE_EQ(k[1], kLaw.pn * 0.5 * kThickness);  // mid-bottom: half of 0.5 + 0.5
  // Upper corners: (1 + 0.5 + delta) / 2 (the upper block is 0.5 + delta high).
  EXPECT_DOUBLE_EQ(cm.max_nodal_stiffness(), kLaw.pn * 0.5 * (1.5 + kDelta) * kThickness);
}

}  // namespace
}  // namespace femdem

namespace femdem {
namespace {

TEST(ContactManager, BroadPhaseIsRebuiltOnlyAfterMovingHalfTheMargin) {
  Mesh m;
  test::add_rectangle(m, 0, 0, 1, 0.5);
  test::add_rectangle(m, 0, 0.5 - kDelta, 1, 1);
  ContactManagerOptions options;
  options.search_margin = 0.02;  // [m]
  ContactManager cm(m, kThickness, ContactSettings{}, {dry_interface()}, [](int, int) { return 0; }, options);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(2 * m.num_nodes());
  node_forces(cm, u);
  EXPECT_EQ(cm.num_broad_phase_rebuilds(), 1);
  translate_block(m, 1, Vec2(0.009, 0.0), u);  // < margin / 2
  node_forces(cm, u);
  EXPECT_EQ(cm.num_broad_phase_rebuilds(), 1);
  translate_block(m, 1, Vec2(0.011, 0.0), u);  // > margin / 2 from the first build
  node_forces(cm, u);
  EXPECT_EQ(cm.num_broad_phase_rebuilds(), 2);
  // Lifting the upper block by 0.1 m triggers a rebuild; its box and the lower one, inflated
  // by 0.02 m each, are then 0.06 m apart: the pair is dropped.
  translate_block(m, 1, Vec2(0.0, 0.1), u);
  node_forces(cm, u);
  EXPECT_TRUE(cm.candidate_pairs().empty());
  EXPECT_TRUE(cm.contacts().empty());
}

TEST(ContactManager, BuiltFromAModel) {
  Model model;
  model.plane = PlaneKind::PlaneStrain;
  model.thickness = 0.3;  // ignored in plane strain: 1 m
  InterfaceProperties mortar = dry_interface();
  mortar.name = "mortar";
  mortar.bonded = true;  // the contact law ignores the bond (the joint element carries it)
  mortar.c = 1e5;
  mortar.ft = 1e5;
  mortar.pf = 1e10;
  mortar.Gf = 10.0;
  model.interfaces = {mortar};
  model.default_interface = 0;
  model.blocks.resize(2);
  const Mesh m = pressed_pair(1, 1);
  ContactManager cm = ContactManager::for_model(model, m);
  const Eigen::VectorXd f = node_forces(cm, Eigen::VectorXd::Zero(2 * m.num_nodes()));
  EXPECT_NEAR(block_resultant(m, 1, f).y(), kPressure * 1.0, 1e-9 * kPressure);  // thickness 1 m
  // No interface between the pair: no contact at all.
  model.default_interface = -1;
  ContactManager none = ContactManager::for_model(model, m);
  EXPECT_EQ(node_forces(none, Eigen::VectorXd::Zero(2 * m.num_nodes())).norm(), 0.0);
  EXPECT_TRUE(none.candidate_pairs().empty());
}

}  // namespace
}  // namespace femdem

namespace femdem {
namespace {

// A 4 x 3 running-bond wall of 1 x 0.5 m bricks, each with 2 segments per long side, jiggled by
// random rigid motions of up to 0.5 mm and 0.05 degrees so that contacts of every kind occur.
Mesh jiggled_wall(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Mesh m;
  for (int j = 0; j < 3; ++j) {
    const double shift = (j % 2) ? 0.5 : 0.0;
    for (int i = 0; i < 4; ++i) {
      const Polygon p = test::rectangle(shift + i, 0.5 * j, shift + i + 1.0, 0.5 * (j + 1), 2, 1);
      const Vec2 c(shift + i + 0.5, 0.5 * j + 0.25);
      const double angle = 1e-3 * u(rng);
      const Vec2 move(5e-4 * u(rng), 5e-4 * u(rng));
      Polygon q;
      for (const Vec2& v : p) q.push_back(test::rigid(v - c, angle, c + move));
      test::add_polygon_block(m, q);
    }
  }
  return m;
}

TEST(ContactManager, AssembledForcesAreBalancedObjectiveAndDeterministic) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const Mesh m = jiggled_wall(seed);
    ContactManager cm = make_manager(m);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(2 * m.num_nodes());
    const Eigen::VectorXd f = node_forces(cm, zero);
    ASSERT_GT(cm.num_penetrating(), 20);
    // Every element is balanced, so the whole system is: zero resultant and moment.
    Vec2 sum = Vec2::Zero();
    double moment = 0.0, scale = 0.0;
    for (int i = 0; i < m.num_nodes(); ++i) {
      const Vec2 fi(f(2 * i), f(2 * i + 1));
      sum += fi;
      moment += m.nodes[i].x() * fi.y() - m.nodes[i].y() * fi.x();
      scale = std::max(scale, fi.norm());
    }
    EXPECT_LT(sum.norm(), 1e-9 * scale);       // round-off of ~100 contact forces
    EXPECT_LT(std::abs(moment), 1e-8 * scale);  // lever arms up to 5 m
    // The same evaluation again gives bit-identical forces.
    EXPECT_EQ(node_forces(cm, zero), f);
    // Rigid rotation of the whole wall: the same contacts and tractions, rotated forces.
    const double angle = 0.7;
    Eigen::VectorXd u(2 * m.num_nodes());
    for (int i = 0; i < m.num_nodes(); ++i) u.segment<2>(2 * i) = test::rigid(m.nodes[i], angle, Vec2(2, 1)) - m.nodes[i];
    ContactManager turned = make_manager(m);
    const Eigen::VectorXd g = node_forces(turned, u);
    ASSERT_EQ(turned.contacts().size(), cm.contacts().size());
    for (std::size_t k = 0; k < cm.contacts().size(); ++k) {
      EXPECT_EQ(turned.contacts()[k].slave_node, cm.contacts()[k].slave_node);
      EXPECT_EQ(turned.contacts()[k].master_edge, cm.contacts()[k].master_edge);
      // Gaps of ~1e-4 m from coordinates of ~5 m: round-off ~1e-15 m, i.e. 1e-11 relative.
      EXPECT_NEAR(turned.contacts()[k].normal_traction, cm.contacts()[k].normal_traction, 1e-9 * kPressure * 10);
    }
    for (int i = 0; i < m.num_nodes(); ++i) {
      const Vec2 rotated = test::rigid(Vec2(f(2 * i), f(2 * i + 1)), angle, Vec2::Zero());
      EXPECT_LT((Vec2(g(2 * i), g(2 * i + 1)) - rotated).norm(), 1e-8 * scale);
    }
  }
}

}  // namespace
}  // namespace femdem
