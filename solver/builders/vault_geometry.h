// Geometry of the buried ogival vault of Bravo & Perez-Aparicio (2023), Section 4 and Figure 9:
// a pointed (ogival) arch of n quadrilateral blocks, thickness growing from t_c at the crown to
// t_b at the springings, with a V-shaped "thin angular opening" at the crown. The paper gives
// the base width 15 m, height 8 m, t_c 0.5 m, t_b 1 m, a 20 degree opening and 16 blocks, but
// not how the ogive is drawn (errata A04, A05); every reading below is an option
// (docs/structures.md, "Buried ogival vault").
//
// Construction (right half; the left half is its mirror image):
//  * Intrados: a circular arc through the springing (a_i, 0) and the apex (0, h_i) whose centre
//    (-c, y_c) lies on the line y = y_c (y_c = 0: centres on the springing line, the classic
//    ogive whose arcs rise vertically from the springings). c >= 0 is required (a pointed or,
//    for c = 0, semicircular arch).
//  * Joints: radial from the arc's centre at equal angles between the springing and the apex.
//  * Extrados, LinearAngle law: on each joint, at distance t(phi) from the intrados, t varying
//    linearly with the joint angle from t_b at the springing to t_c at the apex; the crown
//    extrados point is (0, h_i + t_c). OgiveExtrados law: the extrados is a second ogive
//    (centre on y = y_c) through the springing extrados point and (0, h_i + t_c), cut by the
//    joint lines.
//  * Dimensions: Intrados reading: a_i = span/2, h_i = rise. Extrados reading: the extrados
//    springing at span/2 (for y_c = 0) and the extrados apex at `rise`: a_i = span/2 - t_b,
//    h_i = rise - t_c.
//  * Crown opening: the two crown blocks' crown faces are planes through one point, each at
//    opening/2 from the vertical, forming a V: Extrados = V open towards the extrados (the
//    blocks touch at the intrados apex), Intrados = open towards the intrados (they touch at
//    the extrados apex), None = one vertical crown joint.
// Blocks have straight (chord) faces between joints.
#pragma once
#include "builders/structure.h"

namespace femdem::builders {

struct VaultGeometryOptions {
  double span = 15.0;            // base width [m]
  double rise = 8.0;             // height [m]
  double crown_thickness = 0.5;  // t_c [m]
  double base_thickness = 1.0;   // t_b [m]
  int blocks = 16;               // even: blocks / 2 per half
  enum class Dimensions { Intrados, Extrados };
  Dimensions dimensions = Dimensions::Extrados;
  enum class ThicknessLaw { LinearAngle, OgiveExtrados };
  ThicknessLaw thickness_law = ThicknessLaw::LinearAngle;
  double centre_height = 0.0;    // y_c [m]: height of the ogive centres above the springing line
  enum class Opening { Extrados, Intrados, None };
  Opening opening = Opening::Extrados;
  double opening_angle_deg = 20.0;  // full angle of the V [degrees]
  enum class Mesh { Minimal, MaxSize };
  Mesh mesh = Mesh::MaxSize;
  double mesh_size = 0.3;        // [m]
};

struct VaultGeometry {
  // Blocks "block01" (left springing) .. "block16" (right springing), group "vault", tags
  // "extrados_left", "extrados_right", "intrados", "support" (springing faces), "crown_face".
  // Control points: crown_left, crown_right (top vertex of each crown block), haunch_left,
  // haunch_right (intrados at the middle joint of each half).
  StructureGeometry structure;
  double intrados_half_span = 0, intrados_apex = 0;  // a_i, h_i [m]
  double intrados_centre_offset = 0, intrados_radius = 0;  // c, r: centre (-c, y_c) of the right arc
  double extrados_half_span = 0, extrados_apex = 0;  // x of the right springing's extrados point, crown top [m]
  Vec2 crown_hinge = Vec2::Zero();  // the point where the two crown blocks touch (None: intrados apex)
  std::vector<Vec2> crown_tops;     // top vertex of the left and right crown blocks
};

// Throws std::invalid_argument naming the inconsistent dimension.
VaultGeometry build_vault_geometry(const VaultGeometryOptions& options);

}  // namespace femdem::builders
