// Touch anchor of the contact manager (docs/mechanics.md, Section 5, History): a contact that
// closes in an increment sticks from the point where its relative path entered the master
// segment's contact zone (gap <= 0 over the segment), the path taken linear from the
// committed positions (the reference configuration before the first commit):
//  - closing while the faces move: stick force pt times the slip since the touch, mu N far
//    into slip, after an ordinary increment and in the very first one;
//  - a node beside a convex master corner, with its committed projection off the segment,
//    is anchored at the segment's end (not off the segment, which gave a spurious mu N).
#include <gtest/gtest.h>

#include <cmath>

#include "contact_test_forces.h"
#include "contact_test_meshes.h"
#include "mechanics/contact_manager.h"

namespace femdem {
namespace {

using namespace test::dry_contact;  // the interface, manager and force helpers

// Lower block [0, 1] x [0, 0.5] and upper block [0, 1] x [0.5 + lift, 1 + lift].
Mesh stacked_pair(double lift) {
  Mesh m;
  test::add_rectangle(m, 0, 0, 1, 0.5);
  test::add_rectangle(m, 0, 0.5 + lift, 1, 1 + lift);
  return m;
}

// The upper block at gap 2 delta (committed) comes down to a penetration of delta while moving
// by dx: it touched after 2/3 of the increment and its elastic slip is dx / 3. In stick the
// friction force is pt dx / 3 per unit area; far into slip it is the full Coulomb force mu N,
// and the increment's friction work is mu N times the plastic part of dx / 3.
void expect_anchored_where_touched(ContactManager& cm, const Mesh& m, const Eigen::VectorXd& u, double dx) {
  const double N = kPressure * kThickness;  // normal force on the 1 m face [N]
  const Eigen::VectorXd f = node_forces(cm, u);
  EXPECT_EQ(cm.contacts().size(), 4u);
  const double elastic = dx / 3.0;
  const double expected =
      std::abs(elastic) <= kSlipLimit ? kLaw.pt * elastic * kThickness : kLaw.mu * N * (dx > 0 ? 1.0 : -1.0);
  // Round-off: gaps and slips of ~1e-5 m from coordinates of ~1 m.
  EXPECT_NEAR(-block_resultant(m, 1, f).x(), expected, 1e-9 * N) << "dx = " << dx;
  EXPECT_NEAR(block_resultant(m, 1, f).y(), N, 1e-9 * N);
  const double plastic = std::max(0.0, std::abs(elastic) - kSlipLimit);
  EXPECT_NEAR(cm.energies().dissipated, kLaw.mu * N * plastic, 1e-9 * kLaw.mu * N * kSlipLimit) << "dx = " << dx;
}

// Anchoring at the current projection (the earlier rule) gives zero in this increment: a lost
// friction impulse for every landing.
TEST(ContactTouchAnchor, AClosingContactIsAnchoredWhereItTouched) {
  for (const double dx : {0.6 * kSlipLimit, -0.6 * kSlipLimit, 6.0 * kSlipLimit}) {
    const Mesh m = stacked_pair(0.0);
    ContactManager cm = make_manager(m);
    Eigen::VectorXd u = Eigen::VectorXd::Zero(2 * m.num_nodes());
    translate_block(m, 1, Vec2(0.0, 2.0 * kDelta), u);  // open: gap 2 delta
    node_forces(cm, u);
    cm.commit();
    EXPECT_TRUE(cm.contacts().empty());
    translate_block(m, 1, Vec2(dx, -kDelta), u);  // penetration delta, moved by dx
    expect_anchored_where_touched(cm, m, u, dx);
  }
}

// The same increment as the very first evaluation of the manager, from the reference geometry
// (gap 2 delta): before anything is committed, the committed configuration is the reference
// (u = 0). This is the first load step of a static run (one step by default) and the first
// explicit step from a displaced initial state.
TEST(ContactTouchAnchor, TheFirstIncrementStartsFromTheReference) {
  for (const double dx : {0.6 * kSlipLimit, -0.6 * kSlipLimit, 6.0 * kSlipLimit}) {
    const Mesh m = stacked_pair(2.0 * kDelta);
    ContactManager cm = make_manager(m);
    Eigen::VectorXd u = Eigen::VectorXd::Zero(2 * m.num_nodes());
    translate_block(m, 1, Vec2(dx, -3.0 * kDelta), u);
    expect_anchored_where_touched(cm, m, u, dx);
  }
}

// The upper block's bottom-right corner S starts beside the lower block's convex top-right
// corner (1, 0.5), a = 2e-3 m to its right (beyond the corner tolerance, 1e-3 of the edge:
// no contact there), and moves onto the lower block's top edge, ending b = 2e-5 m inside it at
// a penetration delta. Its committed projection on that edge lies off the segment (xi_c = -a),
// with a negative line gap (case 1, S level with the face: g_c = -delta) or a positive one
// (case 2, S above the face: g_c = +delta, the gap changing sign off the segment). Either way S
// entered the segment's contact zone at its end: its elastic slip is b, the stick traction
// pt b (0.4 mu p). An anchor off the segment (at xi_c, or at the gap's sign change) gives a
// slip of ~a and the full mu p.
TEST(ContactTouchAnchor, ANodeBesideAConvexCornerIsAnchoredAtTheSegmentsEnd) {
  const double a = 2e-3, b = 2e-5;  // [m]
  ASSERT_LT(kLaw.pt * b, kLaw.mu * kPressure);  // stick
  for (const double g_c : {-kDelta, kDelta}) {
    Mesh m;
    test::add_rectangle(m, 0, 0, 1, 0.5);
    test::add_rectangle(m, 0.5, 0.5 + g_c, 1.0 + a, 1.0);
    const int corner = m.blocks[1].first_node + 1;  // (1 + a, 0.5 + g_c)
    ContactManager cm = make_manager(m);
    Eigen::VectorXd u = Eigen::VectorXd::Zero(2 * m.num_nodes());
    node_forces(cm, u);
    cm.commit();
    for (const ContactRecord& r : cm.contacts())
      EXPECT_FALSE(r.slave_node == corner && r.master_block == 0) << "g_c = " << g_c << ": S beside the corner";
    translate_block(m, 1, Vec2(-a - b, -kDelta - g_c), u);
    node_forces(cm, u);
    const ContactRecord* s = nullptr;
    for (const ContactRecord& r : cm.contacts())
      if (r.slave_node == corner && r.master_block == 0) s = &r;
    ASSERT_NE(s, nullptr) << "g_c = " << g_c;
    // The top edge runs from (1, 0.5) to (0, 0.5): S is at xi = b, pressed in by delta.
    EXPECT_NEAR(s->xi, b, 1e-12) << "g_c = " << g_c;  // round-off on coordinates of ~1 m
    EXPECT_NEAR(s->gap, -kDelta, 1e-12) << "g_c = " << g_c;
    EXPECT_FALSE(s->slipping) << "g_c = " << g_c;
    // Moving in -x along a face that runs in -x is a positive slip. Round-off: slips of 2e-5 m
    // from coordinates of ~1 m (1e-16 / 2e-5 ~ 1e-11 relative).
    EXPECT_NEAR(s->shear_traction, kLaw.pt * b, 1e-9 * kLaw.mu * kPressure) << "g_c = " << g_c;
    EXPECT_NEAR(s->xi_anchor, 0.0, 1e-12) << "g_c = " << g_c;
  }
}

}  // namespace
}  // namespace femdem
