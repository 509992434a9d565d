// Triangulation of single blocks: Minimal (ear clipping), MaxSize and TargetTriangles, on
// rectangles, non-convex L and U shapes, a polygon with a T-junction vertex and an acute corner.
#include <gtest/gtest.h>

#include <cmath>

#include "core/input_error.h"
#include "mesh/mesh.h"
#include "mesh_checks.h"
#include "running_bond_wall.h"

namespace femdem {
namespace {

using testing::add_block;
using testing::empty_model;
using testing::max_size;
using testing::rectangle;
using testing::target_triangles;

constexpr double kDeg = 3.14159265358979323846 / 180.0;

const Polygon kL{Vec2(0, 0), Vec2(2, 0), Vec2(2, 1), Vec2(1, 1), Vec2(1, 2), Vec2(0, 2)};
const Polygon kU{Vec2(0, 0), Vec2(3, 0), Vec2(3, 2), Vec2(2, 2), Vec2(2, 1), Vec2(1, 1), Vec2(1, 2), Vec2(0, 2)};
// Brick with a collinear vertex in the middle of its top edge (running-bond T-junction).
const Polygon kTBrick{Vec2(0, 0), Vec2(0.22, 0), Vec2(0.22, 0.06), Vec2(0.11, 0.06), Vec2(0, 0.06)};
// Right triangle with a 30 degree corner at the origin.
const Polygon kTriangle30{Vec2(0, 0), Vec2(1, 0), Vec2(1, std::tan(30 * kDeg))};
// Slightly trapezoidal voussoir-like quadrilateral.
const Polygon kVoussoir{Vec2(0, 0), Vec2(0.3, 0.05), Vec2(0.28, 0.5), Vec2(0.02, 0.45)};

Mesh mesh_one(const Polygon& p, MeshControl c = {}) {
  Model m = empty_model();
  add_block(m, "b", p, c);
  Mesh mesh = build_mesh(m);
  testing::expect_valid_block_meshes(m, mesh);
  return mesh;
}

TEST(BlockMesh, MinimalRectangleIsTwoTrianglesOnTheVertices) {
  const Polygon r = rectangle(0, 0, 1, 0.5);
  const Mesh mesh = mesh_one(r);
  ASSERT_EQ(mesh.num_triangles(), 2);
  ASSERT_EQ(mesh.num_nodes(), 4);
  const BlockMesh& bm = mesh.blocks[0];
  ASSERT_EQ(bm.boundary_edges.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(mesh.nodes[k], r[k]) << "Minimal keeps the vertex numbering";
    EXPECT_EQ(bm.boundary_edges[k][0], k);
    EXPECT_EQ(bm.boundary_edges[k][1], (k + 1) % 4);
    EXPECT_EQ(bm.boundary_edge_source[k], k);
  }
  EXPECT_TRUE(mesh.interfaces.empty());
}

TEST(BlockMesh, MinimalNonConvexAndCollinearPolygonsGiveNMinusTwoTriangles) {
  for (const Polygon* p : {&kL, &kU, &kTBrick, &kTriangle30, &kVoussoir}) {
    const Mesh mesh = mesh_one(*p);
    EXPECT_EQ(mesh.num_triangles(), static_cast<int>(p->size()) - 2);
    EXPECT_EQ(mesh.num_nodes(), static_cast<int>(p->size()));
  }
}

TEST(BlockMesh, MaxSizeBoundsEveryEdgeAndKeepsGoodShape) {
  // Measured minimum angles of this Lepp-Delaunay refinement on these shapes and sizes range
  // from 24.1 to 42.5 degrees (no theorem gives a bound); 22 degrees is asserted, and for the
  // 30-degree triangle the bound is 20 degrees (its corner caps what any mesh can reach).
  struct Case {
    const Polygon* poly;
    double h, min_angle_deg;
  };
  const Case cases[] = {{&kL, 0.3, 22}, {&kL, 0.07, 22}, {&kU, 0.23, 22}, {&kU, 0.09, 22},
                        {&kTBrick, 0.025, 22}, {&kTBrick, 0.007, 22}, {&kVoussoir, 0.04, 22},
                        {&kTriangle30, 0.05, 20}};
  for (const Case& c : cases) {
    const Mesh mesh = mesh_one(*c.poly, max_size(c.h));
    // Boundary pieces L/m are computed from interpolated points: round-off ~ eps L.
    EXPECT_LE(max_triangle_edge(mesh), c.h * (1 + 1e-12)) << "h = " << c.h;
    EXPECT_GT(min_triangle_angle(mesh), c.min_angle_deg * kDeg) << "h = " << c.h;
    // Every polygon edge of length L is cut into ceil(L / h) equal pieces.
    std::size_t pieces = 0;
    for (std::size_t k = 0; k < c.poly->size(); ++k)
      pieces += static_cast<std::size_t>(std::ceil(((*c.poly)[(k + 1) % c.poly->size()] - (*c.poly)[k]).norm() / c.h));
    EXPECT_EQ(mesh.blocks[0].boundary_edges.size(), pieces) << "h = " << c.h;
  }
}

TEST(BlockMesh, MaxSizeOfBrickHasExpectedBoundarySubdivision) {
  // 0.22 / 0.025 = 8.8 -> 9 pieces of 0.02444 m; 0.06 / 0.025 = 2.4 -> 3 pieces of 0.02 m.
  const Mesh mesh = mesh_one(rectangle(0, 0, 0.22, 0.06), max_size(0.025));
  const BlockMesh& bm = mesh.blocks[0];
  ASSERT_EQ(bm.boundary_edges.size(), 24u);
  const int expected_source[24] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 2, 2, 2, 2, 2, 2, 2, 2, 2, 3, 3, 3};
  for (int k = 0; k < 24; ++k) {
    EXPECT_EQ(bm.boundary_edge_source[k], expected_source[k]);
    const double len = (mesh.nodes[bm.boundary_edges[k][1]] - mesh.nodes[bm.boundary_edges[k][0]]).norm();
    EXPECT_NEAR(len, expected_source[k] % 2 == 0 ? 0.22 / 9 : 0.02, 1e-15);  // round-off of 0.22 k / 9
  }
  // Boundary nodes come first, counter-clockwise from vertex 0.
  EXPECT_EQ(mesh.nodes[0], Vec2(0, 0));
  EXPECT_EQ(mesh.nodes[9], Vec2(0.22, 0));
  EXPECT_EQ(mesh.nodes[12], Vec2(0.22, 0.06));
}

TEST(BlockMesh, TargetTrianglesReachesTheCount) {
  for (int n : {3, 17, 100, 400}) {
    for (const Polygon* p : {&kL, &kU, &kTBrick, &kVoussoir}) {
      const Mesh mesh = mesh_one(*p, target_triangles(n));
      EXPECT_GE(mesh.num_triangles(), n);
      // The first h of the sequence giving >= n triangles: at most (1/0.9)^2 = 1.23 times n
      // plus the boundary granularity, measured below 2 n for these shapes.
      EXPECT_LE(mesh.num_triangles(), 2 * n + 10);
      if (mesh.num_triangles() > static_cast<int>(p->size()) - 2) {
        // Refined meshes are MaxSize meshes: measured minimum angle >= 24 degrees here.
        EXPECT_GT(min_triangle_angle(mesh), 22 * kDeg) << "n = " << n;
      }
    }
  }
  // A target below the ear-clipping count leaves the Minimal mesh.
  EXPECT_EQ(mesh_one(kU, target_triangles(2)).num_triangles(), 6);
}

TEST(BlockMesh, OutputIsDeterministic) {
  const Mesh a = mesh_one(kU, max_size(0.13));
  const Mesh b = mesh_one(kU, max_size(0.13));
  ASSERT_EQ(a.num_nodes(), b.num_nodes());
  ASSERT_EQ(a.num_triangles(), b.num_triangles());
  for (int i = 0; i < a.num_nodes(); ++i) EXPECT_EQ(a.nodes[i], b.nodes[i]);
  for (int t = 0; t < a.num_triangles(); ++t) EXPECT_EQ(a.triangles[t], b.triangles[t]);
}

TEST(BlockMesh, MinHeightIsTwiceAreaOverLongestEdge) {
  const Mesh mesh = mesh_one(rectangle(0, 0, 0.22, 0.06));
  const double diag = std::hypot(0.22, 0.06);
  const std::vector<double> h = triangle_min_heights(mesh);
  ASSERT_EQ(h.size(), 2u);
  for (double v : h) EXPECT_NEAR(v, 0.22 * 0.06 / diag, 1e-16);  // round-off of a few flops
  EXPECT_NEAR(min_triangle_height(mesh), 0.22 * 0.06 / diag, 1e-16);
}

TEST(BlockMesh, NonPositiveMaxSizeIsAnInputError) {
  Model m = empty_model();
  add_block(m, "b", rectangle(0, 0, 1, 1), max_size(0.0));
  try {
    build_mesh(m);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.json_path(), "/blocks/0/mesh");
  }
}

}  // namespace
}  // namespace femdem
