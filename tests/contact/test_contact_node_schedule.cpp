// Node schedule of the contact narrow phase (contact_node_schedule.h): the scheduled detection
// must find exactly the contacts of the full two-pass detection (minus those covered by intact
// joints) for every motion within the schedule's bound, on mesher walls and on hand-built
// blocks; a joint handed over or damaged re-includes its nodes at once; a node beside a
// reflex corner of its master is never skipped; a block moving faster than the bound is
// caught by the manager's rebuild.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "../mesh/running_bond_wall.h"
#include "contact_test_forces.h"
#include "contact_test_meshes.h"
#include "mechanics/contact_boundary.h"
#include "mechanics/contact_manager.h"
#include "mechanics/contact_node_schedule.h"
#include "mechanics/contact_suppression.h"
#include "mesh/mesh.h"

namespace femdem {
namespace {

// The reference: every node of every pair tested (detect_pair_contacts), covered ones dropped.
std::vector<NodeEdgeContact> full_detection(const ContactBoundary& cb, const std::vector<Vec2>& x,
                                            const std::vector<BlockPair>& pairs, const ContactDetectionOptions& opt,
                                            const MasterEdgeFilter& covered) {
  const std::vector<Aabb> boxes = narrow_phase_boxes(cb, x, opt);
  std::vector<NodeEdgeContact> all, out;
  for (const BlockPair& p : pairs) {
    all.clear();
    detect_pair_contacts(cb, x, p, boxes, opt, all);
    for (const NodeEdgeContact& c : all)
      if (!covered || !covered(cb.nodes[c.slave].node, c.master_block, c.master_edge - cb.block_edge_begin[c.master_block]))
        out.push_back(c);
  }
  return out;
}

std::vector<NodeEdgeContact> scheduled_detection(const ContactBoundary& cb, const std::vector<Vec2>& x,
                                                 NodeSchedule& schedule, const ContactDetectionOptions& opt,
                                                 const MasterEdgeFilter& covered, const MasterEdgeFilter& skippable) {
  validate_certificates(cb, skippable, schedule);  // the joint states may have changed
  const std::vector<Aabb> boxes = narrow_phase_boxes(cb, x, opt);
  const std::vector<EdgeFrame> frames = boundary_edge_frames(cb, x);
  std::vector<NodeEdgeContact> out;
  for (int c = 0; c + 1 < static_cast<int>(schedule.pair_begin.size()); ++c)
    detect_scheduled_contacts(cb, x, frames, boxes, schedule, c, opt, covered, out);
  return out;
}

// Same contacts, same order, bit for bit.
void expect_same(const std::vector<NodeEdgeContact>& a, const std::vector<NodeEdgeContact>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].slave, b[i].slave);
    EXPECT_EQ(a[i].master_edge, b[i].master_edge);
    EXPECT_EQ(a[i].xi, b[i].xi);
    EXPECT_EQ(a[i].gap, b[i].gap);
    EXPECT_EQ(a[i].tributary, b[i].tributary);
  }
}

// Candidate pairs as the manager finds them: boxes inflated by the margin + activation distance.
std::vector<BlockPair> candidates(const ContactBoundary& cb, const std::vector<Vec2>& x, double margin,
                                  const ContactDetectionOptions& opt) {
  return grid_candidate_pairs(block_bounding_boxes(cb, x, margin + opt.activation_distance));
}

// Every node moved by a random vector of length <= radius (seeded: deterministic).
std::vector<Vec2> jiggled(const std::vector<Vec2>& x, double radius, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> r(0.0, radius), angle(0.0, 2.0 * M_PI);
  std::vector<Vec2> y = x;
  for (Vec2& p : y) {
    const double a = angle(rng), l = r(rng);
    p += l * Vec2(std::cos(a), std::sin(a));
  }
  return y;
}

struct Wall {
  Model model;
  Mesh mesh;
  ContactBoundary cb;
};
std::unique_ptr<Wall> wall(double max_size) {
  auto w = std::make_unique<Wall>();
  const MeshControl control = max_size > 0.0 ? testing::max_size(max_size) : MeshControl{};
  w->model = testing::running_bond_wall(4, 5, 0.22, 0.06, control);
  w->mesh = build_mesh(w->model);
  w->cb = ContactBoundary::build(w->mesh);
  return w;
}

constexpr double kMargin = 0.01;  // [m] search margin: the schedule holds for motions <= 5 mm

// How far node i of the wall is pressed when every course goes `depth` into the one below
// (course k, of height 0.06 m, down by k depth).
double course_drop(const Wall& w, int i, double depth) {
  return depth * std::round(w.model.blocks[w.mesh.node_block[i]].polygon[0].y() / 0.06);
}

// A wall with its joints, the manager's candidate pairs (default detection options) and the node
// schedule built with the skip rule for motions up to half the margin.
struct ScheduledWall {
  explicit ScheduledWall(double max_size)
      : w(wall(max_size)), joints(w->mesh), pairs(candidates(w->cb, w->mesh.nodes, kMargin, opt)) {
    build_node_schedule(w->cb, w->mesh.nodes, pairs, 0.5 * kMargin, opt, joints.skippable, schedule);
  }
  // The scheduled and the full detection at positions x, the covered contacts dropped.
  std::vector<NodeEdgeContact> scheduled(const std::vector<Vec2>& x) {
    return scheduled_detection(w->cb, x, schedule, opt, joints.covered, joints.skippable);
  }
  std::vector<NodeEdgeContact> full(const std::vector<Vec2>& x) const {
    return full_detection(w->cb, x, pairs, opt, joints.covered);
  }
  std::unique_ptr<Wall> w;
  ContactDetectionOptions opt;
  test::JointFilters joints;
  std::vector<BlockPair> pairs;
  NodeSchedule schedule;
};

TEST(ContactNodeSchedule, ExactWithoutTheSkipRuleForEveryMotionWithinTheBound) {
  for (double max_size : {0.0, 0.03}) {
    const auto w = wall(max_size);
    ContactDetectionOptions opt;
    opt.activation_distance = 2e-3;  // [m] so that many nodes are near but not in contact
    const test::JointFilters joints(w->mesh);
    const MasterEdgeFilter& covered = joints.covered;
    const std::vector<BlockPair> pairs = candidates(w->cb, w->mesh.nodes, kMargin, opt);
    std::mt19937_64 rng(7);
    for (const MasterEdgeFilter& filter : {MasterEdgeFilter{}, covered}) {
      NodeSchedule schedule;
      build_node_schedule(w->cb, w->mesh.nodes, pairs, 0.5 * kMargin, opt, MasterEdgeFilter{}, schedule);
      EXPECT_GT(schedule.num_dropped, 0);  // the out-of-box and outside verdicts do cut
      EXPECT_EQ(schedule.num_certified, 0);
      for (int trial = 0; trial < 40; ++trial) {
        // Up to the full bound: blocks overlap by millimetres, corners cross.
        const std::vector<Vec2> x = jiggled(w->mesh.nodes, 0.5 * kMargin, rng);
        expect_same(scheduled_detection(w->cb, x, schedule, opt, filter, {}),
                    full_detection(w->cb, x, pairs, opt, filter));
      }
    }
  }
}

// A field of rotated squares with gaps of the order of the motion bound, every block then
// translated by (almost) the full bound in a random direction: nodes just outside a master's
// reach at the schedule's build close in on it. The schedule must still be exact.
TEST(ContactNodeSchedule, ExactForBlocksClosingInByTheFullBound) {
  const double m = 0.5 * kMargin;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> gap(0.0, 3.0 * m), turn(-0.3, 0.3), unit(0.0, 1.0);
  ContactDetectionOptions opt;
  opt.activation_distance = 0.2 * m;
  int found_total = 0;
  for (int layout = 0; layout < 20; ++layout) {
    Mesh mesh;
    const double size = 0.1;  // [m]
    for (int i = 0; i < 5; ++i)
      for (int j = 0; j < 5; ++j) {
        const Vec2 centre((size + gap(rng)) * i, (size + gap(rng)) * j);
        Polygon p = test::rectangle(-0.5 * size, -0.5 * size, 0.5 * size, 0.5 * size, 1 + (i + j) % 3, 1);
        const double angle = turn(rng);
        for (Vec2& v : p) v = test::rigid(v, angle, centre);
        test::add_polygon_block(mesh, p);
      }
    const ContactBoundary cb = ContactBoundary::build(mesh);
    const std::vector<BlockPair> pairs = candidates(cb, mesh.nodes, kMargin, opt);
    NodeSchedule schedule;
    build_node_schedule(cb, mesh.nodes, pairs, m, opt, MasterEdgeFilter{}, schedule);
    for (int trial = 0; trial < 10; ++trial) {
      std::vector<Vec2> x = mesh.nodes;
      for (int b = 0; b < mesh.num_blocks(); ++b) {
        const double a = 2.0 * M_PI * unit(rng);
        const Vec2 shift = 0.999 * m * Vec2(std::cos(a), std::sin(a));
        for (int n = mesh.blocks[b].first_node; n < mesh.blocks[b].first_node + mesh.blocks[b].num_nodes; ++n)
          x[n] += shift;
      }
      const std::vector<NodeEdgeContact> full = full_detection(cb, x, pairs, opt, {});
      expect_same(scheduled_detection(cb, x, schedule, opt, {}, {}), full);
      found_total += static_cast<int>(full.size());
    }
  }
  EXPECT_GT(found_total, 0);
}

// Motions of the size an undamaged joint allows (elastic: traction / penalty, micrometres) and
// far beyond it: with every joint intact and undamaged, the skipped nodes hide no contact.
TEST(ContactNodeSchedule, SkippedNodesOfUndamagedJointsHideNoContact) {
  for (double max_size : {0.0, 0.03}) {
    ScheduledWall s(max_size);
    EXPECT_GT(s.schedule.num_certified, 0);
    std::mt19937_64 rng(11);
    for (double radius : {1e-6, 1e-4, 1e-3}) {
      for (int trial = 0; trial < 40; ++trial) {
        const std::vector<Vec2> x = jiggled(s.w->mesh.nodes, radius, rng);
        expect_same(s.scheduled(x), s.full(x));
      }
    }
  }
}

// The rule must not outlive the joint: a segment handed over to contact (not intact) or
// damaged (no longer skippable) re-includes its nodes without a schedule rebuild, and the
// contacts across its face, real once it is handed over, are found.
TEST(ContactNodeSchedule, AJointHandedOverOrDamagedReincludesItsNodesAtOnce) {
  ScheduledWall s(0.0);
  // Every course pressed 1 um into the one below: all bed joints penetrate.
  std::vector<Vec2> x = s.w->mesh.nodes;
  for (int i = 0; i < s.w->mesh.num_nodes(); ++i) x[i].y() -= course_drop(*s.w, i, 1e-6);
  EXPECT_TRUE(s.scheduled(x).empty());
  // Damage half of the segments (still intact: contacts dropped), hand the other half over.
  const int ns = static_cast<int>(s.w->mesh.interfaces.size());
  for (int k = 0; k < ns; ++k) {
    if (k % 2 == 0) s.joints.suppression->set_undamaged(k, false);
    else s.joints.suppression->set_intact(k, false);
  }
  const std::vector<NodeEdgeContact> found = s.scheduled(x);
  EXPECT_FALSE(found.empty());
  expect_same(found, s.full(x));
}

// Master B is L-shaped; slave A sits on B's step, bonded to it, its left side 3 mm from B's
// vertical face beyond the step's reflex corner. A's bottom-left node is covered against the
// step only, and B's vertical face is within reach: it must not be skipped. A then moves by
// less than the bound, 4 mm left and 2 mm up (the joint opens): that node's closest admissible
// edge is now the vertical face, which it penetrates, a real contact the full detection finds.
TEST(ContactNodeSchedule, ANodeBesideAReflexCornerIsNeverSkipped) {
  Mesh m;
  test::add_polygon_block(m, {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});  // B: nodes 0..5
  test::add_rectangle(m, 1.003, 1, 2, 1.5);                                      // A: nodes 6..9
  // B's edge 2 ((2,1)-(1,1), nodes 2-3) on [0, 0.997] bonded to A's edge 0 (nodes 6-7).
  m.interfaces.push_back(test::bonded_segment(m, 0, 2, 1, 0, 0.997));
  const ContactBoundary cb = ContactBoundary::build(m);
  const test::JointFilters joints(m);
  const MasterEdgeFilter &covered = joints.covered, &skippable = joints.skippable;
  ASSERT_TRUE(covered(6, 0, 2));
  ASSERT_FALSE(covered(6, 0, 3));
  ContactDetectionOptions opt;
  const std::vector<BlockPair> pairs = {{0, 1}};
  const double motion = 0.5 * kMargin;
  NodeSchedule schedule;
  build_node_schedule(cb, m.nodes, pairs, motion, opt, skippable, schedule);
  bool corner_scheduled = false;
  for (const ScheduledNode& s : schedule.nodes) {
    if (cb.nodes[s.slave].node == 6 && s.master_block == 0) {
      corner_scheduled = true;
      EXPECT_EQ(s.cert_begin, s.cert_end);  // no certificate: always tested
    }
    if (cb.nodes[s.slave].node == 7 && s.master_block == 0) {
      EXPECT_LT(s.cert_begin, s.cert_end);  // on B's convex corner: skipped while bonded
    }
  }
  EXPECT_TRUE(corner_scheduled);
  std::vector<Vec2> x = m.nodes;
  const Vec2 shift(-0.004, 0.002);
  ASSERT_LT(shift.norm(), motion);
  for (int i = 6; i < 10; ++i) x[i] += shift;
  const std::vector<NodeEdgeContact> found = scheduled_detection(cb, x, schedule, opt, covered, skippable);
  expect_same(found, full_detection(cb, x, pairs, opt, covered));
  bool corner_contact = false;
  for (const NodeEdgeContact& c : found)
    corner_contact = corner_contact || (cb.nodes[c.slave].node == 6 && c.master_edge == cb.block_edge_begin[0] + 3);
  EXPECT_TRUE(corner_contact);  // A's bottom-left node against B's vertical face
}

// Verlet bound of the manager: a block that jumps farther than half the margin in one
// evaluation triggers a rebuild, and its contacts are found as by a fresh manager.
TEST(ContactNodeSchedule, AFastMovingBlockIsStillDetected) {
  Mesh m;
  test::add_rectangle(m, 0, 0, 1, 0.5);
  test::add_rectangle(m, 0, 0.8, 1, 1.3);  // 0.3 m above: out of every box
  const InterfaceProperties p = test::dry_contact::dry_interface();
  ContactManagerOptions options;
  options.search_margin = 0.02;  // [m]
  ContactManager cm(m, 1.0, ContactSettings{}, {p}, [](int, int) { return 0; }, options);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(2 * m.num_nodes()), f = u;
  cm.add_internal_force(u, f, nullptr);
  EXPECT_TRUE(cm.contacts().empty());
  EXPECT_TRUE(cm.node_schedule().nodes.empty());
  for (int i = 4; i < 8; ++i) u(2 * i + 1) = -0.3 - 1e-4;  // in one step, 1e-4 m into the lower block
  cm.add_internal_force(u, f, nullptr);
  EXPECT_EQ(cm.num_broad_phase_rebuilds(), 2);
  ContactManager fresh(m, 1.0, ContactSettings{}, {p}, [](int, int) { return 0; }, options);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(u.size());
  fresh.add_internal_force(u, g, nullptr);
  ASSERT_EQ(cm.contacts().size(), fresh.contacts().size());
  EXPECT_FALSE(cm.contacts().empty());
  EXPECT_EQ(f, g);
}

}  // namespace
}  // namespace femdem

namespace femdem {
namespace {

// The manager re-validates the certificates only when the joints' generation counter moves:
// a joint handed over between two evaluations (no rebuild) must still re-include its nodes.
TEST(ContactNodeSchedule, TheManagerRevalidatesCertificatesWhenTheJointsChange) {
  const auto w = wall(0.0);
  ContactManager cm = ContactManager::for_model(w->model, w->mesh);
  const test::JointFilters joints(w->mesh);
  cm.set_suppression(joints.covered, joints.skippable, [j = joints.suppression]() { return j->generation(); });
  Eigen::VectorXd u = Eigen::VectorXd::Zero(2 * w->mesh.num_nodes()), f = u;
  for (int i = 0; i < w->mesh.num_nodes(); ++i) u(2 * i + 1) = -course_drop(*w, i, 1e-6);
  cm.add_internal_force(u, f, nullptr);
  EXPECT_TRUE(cm.contacts().empty());
  EXPECT_GT(cm.node_schedule().num_certified, 0);
  for (int k = 0; k < static_cast<int>(w->mesh.interfaces.size()); ++k) joints.suppression->set_intact(k, false);
  cm.add_internal_force(u, f, nullptr);
  EXPECT_EQ(cm.num_broad_phase_rebuilds(), 1);
  // Every joint handed over: the same contacts and forces as a manager without joints.
  ContactManager fresh = ContactManager::for_model(w->model, w->mesh);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(u.size());
  fresh.add_internal_force(u, g, nullptr);
  EXPECT_FALSE(cm.contacts().empty());
  EXPECT_EQ(cm.contacts().size(), fresh.contacts().size());
  EXPECT_EQ(f, g);
}

}  // namespace
}  // namespace femdem
