// Force helpers for the contact-manager tests: nodal contact forces at a displacement, their
// resultant on one block, and a rigid translation of one block.
#pragma once
#include <Eigen/Core>

#include "core/types.h"
#include "mechanics/contact_manager.h"
#include "mesh/mesh.h"

namespace femdem::test {

// Forces on the nodes (-f_int) at displacement u.
inline Eigen::VectorXd node_forces(ContactManager& cm, const Eigen::VectorXd& u) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(u.size());
  cm.add_internal_force(u, f, nullptr);
  return -f;
}

inline Vec2 block_resultant(const Mesh& m, int block, const Eigen::VectorXd& f) {
  Vec2 r = Vec2::Zero();
  for (int i = m.blocks[block].first_node; i < m.blocks[block].first_node + m.blocks[block].num_nodes; ++i)
    r += Vec2(f(2 * i), f(2 * i + 1));
  return r;
}

inline void translate_block(const Mesh& m, int block, const Vec2& d, Eigen::VectorXd& u) {
  for (int i = m.blocks[block].first_node; i < m.blocks[block].first_node + m.blocks[block].num_nodes; ++i)
    u.segment<2>(2 * i) = d;
}

}  // namespace femdem::test
