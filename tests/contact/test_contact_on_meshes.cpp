// Contact on meshes made by the mesher (build_mesh): a running-bond wall whose courses are
// pushed into each other. Checks the boundary loops of real meshes (Minimal and MaxSize), the
// exact transmission of a uniform joint penetration across T-junctions, and the suppression of
// contacts by the mesher's interface segments while they are intact.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "../mesh/running_bond_wall.h"
#include "contact_test_meshes.h"
#include "mechanics/contact_boundary.h"
#include "mechanics/contact_manager.h"
#include "mechanics/contact_suppression.h"
#include "mesh/mesh.h"

namespace femdem {
namespace {

constexpr double kDelta = 1e-6;  // [m] penetration of every bed joint

// 3 courses of 4 bricks 0.22 x 0.06 m (wall width 0.88 m); course c is moved down by c delta.
struct PressedWall {
  Model model;
  Mesh mesh;
  Eigen::VectorXd u;
};
PressedWall pressed_wall(MeshControl control) {
  PressedWall w;
  w.model = testing::running_bond_wall(3, 4, 0.22, 0.06, control);
  w.mesh = build_mesh(w.model);
  w.u = Eigen::VectorXd::Zero(2 * w.mesh.num_nodes());
  for (int i = 0; i < w.mesh.num_nodes(); ++i) {
    const int course = static_cast<int>(std::lround(w.model.blocks[w.mesh.node_block[i]].polygon[0].y() / 0.06));
    w.u(2 * i + 1) = -course * kDelta;
  }
  return w;
}

// Vertical force on the top course (-f_int summed over its nodes).
double top_course_force(const PressedWall& w, const Eigen::VectorXd& f_int) {
  double fy = 0.0;
  for (int i = 0; i < w.mesh.num_nodes(); ++i)
    if (w.model.blocks[w.mesh.node_block[i]].group == "course2") fy -= f_int(2 * i + 1);
  return fy;
}

using testing::max_size;

TEST(ContactOnMeshes, BoundaryLoopsOfMesherOutput) {
  for (const MeshControl& control : {MeshControl{}, max_size(0.03)}) {
    const PressedWall w = pressed_wall(control);
    const ContactBoundary cb = ContactBoundary::build(w.mesh);
    for (int b = 0; b < w.mesh.num_blocks(); ++b) {
      double tributary = 0.0, perimeter = 0.0;
      for (int i = cb.block_node_begin[b]; i < cb.block_node_begin[b + 1]; ++i) tributary += cb.nodes[i].tributary;
      for (int e = cb.block_edge_begin[b]; e < cb.block_edge_begin[b + 1]; ++e) perimeter += cb.edges[e].reference_length;
      const Polygon& p = w.model.blocks[b].polygon;
      const double expected = 2.0 * ((p[1].x() - p[0].x()) + (p[2].y() - p[1].y()));
      EXPECT_NEAR(perimeter, expected, 1e-12);  // round-off of the node coordinates
      EXPECT_NEAR(tributary, perimeter, 1e-12);  // half of every edge at each end
    }
  }
}

TEST(ContactOnMeshes, BedJointsTransmitTheUniformPressureExactly) {
  for (const MeshControl& control : {MeshControl{}, max_size(0.05), max_size(0.03)}) {
    const PressedWall w = pressed_wall(control);
    ContactManager cm = ContactManager::for_model(w.model, w.mesh);
    Eigen::VectorXd f = Eigen::VectorXd::Zero(w.u.size());
    cm.add_internal_force(w.u, f, nullptr);
    // pn delta over the wall width and the (default 1 m) thickness; round-off only.
    const double expected = w.model.interfaces[0].pn * kDelta * 0.88 * 1.0;
    EXPECT_NEAR(top_course_force(w, f), expected, 1e-9 * expected);
    // Head joints are untouched (gap 0): every active contact is across a bed joint.
    for (const ContactRecord& r : cm.contacts()) EXPECT_NEAR(r.gap, -kDelta, 1e-12);
  }
}

TEST(ContactOnMeshes, IntactJointSegmentsSuppressTheirContacts) {
  const PressedWall w = pressed_wall(max_size(0.05));
  ASSERT_FALSE(w.mesh.interfaces.empty());
  ContactManager cm = ContactManager::for_model(w.model, w.mesh);
  const test::JointFilters joints(w.mesh);
  cm.set_suppression(joints.covered);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(w.u.size());
  cm.add_internal_force(w.u, f, nullptr);
  EXPECT_TRUE(cm.contacts().empty());  // every joint intact: the joint elements carry the wall
  EXPECT_EQ(f.norm(), 0.0);
  // Break the segments between the top course's first block and the block below it.
  int broken = -1;
  for (std::size_t k = 0; k < w.mesh.interfaces.size(); ++k) {
    const InterfaceSegment& s = w.mesh.interfaces[k];
    if (w.model.blocks[s.block_b].name == "c2b0" && w.model.blocks[s.block_a].name == "c1b0") {
      joints.suppression->set_intact(static_cast<int>(k), false);
      broken = s.block_b;
    }
  }
  ASSERT_GE(broken, 0);
  cm.add_internal_force(w.u, f, nullptr);
  ASSERT_FALSE(cm.contacts().empty());
  for (const ContactRecord& r : cm.contacts()) {
    const int slave_block = w.mesh.node_block[r.slave_node];
    const std::string a = w.model.blocks[slave_block].name, b = w.model.blocks[r.master_block].name;
    EXPECT_TRUE((a == "c2b0" && b == "c1b0") || (a == "c1b0" && b == "c2b0")) << a << " on " << b;
  }
  // Breaking everything restores the full bed-joint force.
  for (std::size_t k = 0; k < w.mesh.interfaces.size(); ++k) joints.suppression->set_intact(static_cast<int>(k), false);
  f.setZero();
  cm.add_internal_force(w.u, f, nullptr);
  const double expected = w.model.interfaces[0].pn * kDelta * 0.88;
  EXPECT_NEAR(top_course_force(w, f), expected, 1e-9 * expected);
}

}  // namespace
}  // namespace femdem
