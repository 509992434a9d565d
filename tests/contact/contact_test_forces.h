// Set-up and force helpers for the contact-manager tests: the dry interface they press blocks
// on (its law, plate thickness, overlap, pressure and Coulomb slip limit), a manager with that
// interface between every pair of blocks, nodal contact forces at a displacement, their
// resultant on one block, and a rigid translation of one block.
#pragma once
#include <Eigen/Core>

#include "core/types.h"
#include "mechanics/contact_element.h"
#include "mechanics/contact_manager.h"
#include "mesh/mesh.h"

namespace femdem::test::dry_contact {

// Dry stone-on-stone contact: penalties pn = pt = 1e10 N/m^3, Coulomb mu = 0.5, on a plate of
// thickness 0.2 m whose faces overlap by delta = 0.1 mm.
inline InterfaceProperties dry_interface() {
  InterfaceProperties p;
  p.pn = 1.0e10;  // [N/m^3]
  p.pt = 1.0e10;  // [N/m^3]
  p.mu = 0.5;
  return p;
}
inline const InterfaceLaw kLaw = contact_law(dry_interface());
inline constexpr double kThickness = 0.2;                        // [m]
inline constexpr double kDelta = 1e-4;                           // [m] overlap (penetration)
inline const double kPressure = kLaw.pn * kDelta;                // [Pa]
inline const double kSlipLimit = kLaw.mu * kPressure / kLaw.pt;  // elastic slip at the Coulomb limit [m]

// A manager with the dry interface between every pair of blocks of m.
inline ContactManager make_manager(const Mesh& m, ContactSettings settings = {}) {
  return ContactManager(m, kThickness, settings, {dry_interface()}, [](int, int) { return 0; });
}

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

}  // namespace femdem::test::dry_contact
