// Hand-built meshes for the contact tests: polygonal blocks with their boundary loops, the joint
// segments bonding two of their edges and the joint filters the contact module consults (the
// mesher is not used, so these tests pin down the contact module alone).
#pragma once
#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include "core/types.h"
#include "geometry/polygon.h"
#include "mechanics/contact_node_schedule.h"
#include "mechanics/contact_suppression.h"
#include "mesh/mesh.h"

namespace femdem::test {

// Appends a block bounded by the counter-clockwise polygon p (its vertices become the block's
// nodes; triangles by ear clipping). Returns the block index.
inline int add_polygon_block(Mesh& m, const Polygon& p) {
  BlockMesh bm;
  bm.first_node = m.num_nodes();
  bm.num_nodes = static_cast<int>(p.size());
  bm.first_triangle = m.num_triangles();
  const int block = m.num_blocks();
  for (const Vec2& v : p) {
    m.nodes.push_back(v);
    m.node_block.push_back(block);
  }
  for (const std::array<int, 3>& t : ear_clip(p)) {
    m.triangles.push_back({bm.first_node + t[0], bm.first_node + t[1], bm.first_node + t[2]});
    m.triangle_block.push_back(block);
  }
  bm.num_triangles = m.num_triangles() - bm.first_triangle;
  bm.material = 0;
  const int n = static_cast<int>(p.size());
  for (int k = 0; k < n; ++k) {
    bm.boundary_edges.push_back({bm.first_node + k, bm.first_node + (k + 1) % n});
    bm.boundary_edge_source.push_back(k);
  }
  m.blocks.push_back(bm);
  return block;
}

// Counter-clockwise rectangle [x0, x1] x [y0, y1] with nx boundary segments along each
// horizontal side and ny along each vertical side (corners first at (x0, y0)).
inline Polygon rectangle(double x0, double y0, double x1, double y1, int nx = 1, int ny = 1) {
  Polygon p;
  for (int i = 0; i < nx; ++i) p.emplace_back(x0 + (x1 - x0) * i / nx, y0);
  for (int j = 0; j < ny; ++j) p.emplace_back(x1, y0 + (y1 - y0) * j / ny);
  for (int i = 0; i < nx; ++i) p.emplace_back(x1 - (x1 - x0) * i / nx, y1);
  for (int j = 0; j < ny; ++j) p.emplace_back(x0, y1 - (y1 - y0) * j / ny);
  return p;
}

inline int add_rectangle(Mesh& m, double x0, double y0, double x1, double y1, int nx = 1, int ny = 1) {
  return add_polygon_block(m, rectangle(x0, y0, x1, y1, nx, ny));
}

// The joint segment bonding boundary edge edge_a of block_a to boundary edge edge_b of block_b
// (block_a < block_b), the two edges facing each other: point 0 of edge a meets point 1 of edge
// b. The segment covers [0, sa1] of edge a and the whole of edge b (mesh.h: sb from 1 to 0);
// its length is that portion of edge a.
inline InterfaceSegment bonded_segment(const Mesh& m, int block_a, int edge_a, int block_b, int edge_b,
                                       double sa1 = 1.0) {
  InterfaceSegment seg;
  seg.block_a = block_a;
  seg.block_b = block_b;
  seg.edge_a = edge_a;
  seg.edge_b = edge_b;
  seg.a0 = m.blocks[block_a].boundary_edges[edge_a][0];
  seg.a1 = m.blocks[block_a].boundary_edges[edge_a][1];
  seg.b0 = m.blocks[block_b].boundary_edges[edge_b][0];
  seg.b1 = m.blocks[block_b].boundary_edges[edge_b][1];
  seg.sa0 = 0.0;
  seg.sa1 = sa1;
  seg.sb0 = 1.0;
  seg.sb1 = 0.0;
  seg.length = sa1 * (m.nodes[seg.a1] - m.nodes[seg.a0]).norm();
  return seg;
}

// The joints of a mesh (every segment intact and undamaged at first) as the contact module
// consults them: `covered`, a node's contact with a master edge is the joint's business;
// `skippable`, the node schedule may certify the node away (contact_suppression.h).
struct JointFilters {
  explicit JointFilters(const Mesh& m)
      : suppression(std::make_shared<JointContactSuppression>(m)),
        covered([j = suppression](int s, int b, int e) { return (*j)(s, b, e); }),
        skippable([j = suppression](int s, int b, int e) { return j->skippable(s, b, e); }) {}
  std::shared_ptr<JointContactSuppression> suppression;  // set_intact / set_undamaged change the joints
  MasterEdgeFilter covered, skippable;
};

// Rigid motion x -> R(angle) x + shift of a point.
inline Vec2 rigid(const Vec2& p, double angle, const Vec2& shift) {
  const double c = std::cos(angle), s = std::sin(angle);
  return Vec2(c * p.x() - s * p.y(), s * p.x() + c * p.y()) + shift;
}

}  // namespace femdem::test
