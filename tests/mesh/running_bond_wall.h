// Test and benchmark models built directly as Model structs (no JSON): rectangles, a running-bond
// wall, polygons of given shapes, the mesh controls of their blocks. Shared by tests/mesh,
// tests/contact and bench/bench_mesh.cpp.
#pragma once
#include <string>

#include "model/model.h"

namespace femdem::testing {

inline Polygon rectangle(double x0, double y0, double x1, double y1) {
  return {Vec2(x0, y0), Vec2(x1, y0), Vec2(x1, y1), Vec2(x0, y1)};
}

// Mesh control MaxSize: triangles with no edge longer than h [m] (mesh.h, build_mesh).
inline MeshControl max_size(double h) {
  MeshControl c;
  c.kind = MeshControl::Kind::MaxSize;
  c.max_size = h;
  return c;
}

// Mesh control TargetTriangles: refined until the block has at least n triangles.
inline MeshControl target_triangles(int n) {
  MeshControl c;
  c.kind = MeshControl::Kind::TargetTriangles;
  c.target_triangles = n;
  return c;
}

// A model with one material and one (dry) interface, and no blocks yet.
inline Model empty_model() {
  Model m;
  m.materials.push_back({"brick", 10e9, 0.2, 2000.0, 0.0, 0.0});
  InterfaceProperties dry;
  dry.name = "dry";
  dry.pn = dry.pt = 1e12;
  dry.mu = 0.6;
  m.interfaces.push_back(dry);
  m.default_interface = 0;
  return m;
}

inline void add_block(Model& m, const std::string& name, Polygon poly, MeshControl mesh = {},
                      const std::string& group = "") {
  Block b;
  b.name = name;
  b.group = group;
  b.polygon = std::move(poly);
  b.material = 0;
  b.mesh = mesh;
  m.blocks.push_back(std::move(b));
}

// Running-bond wall of `courses` courses of bricks `length` x `height`: even courses (from the
// bottom, course 0) hold `bricks` full bricks, odd courses bricks - 1 full bricks between two
// half bricks. All x coordinates are integer multiples of length / 2 computed the same way, so
// T-junction points coincide exactly. Blocks are named "c<course>b<index>", group "course<k>".
inline Model running_bond_wall(int courses, int bricks, double length = 0.22, double height = 0.06,
                               MeshControl mesh = {}) {
  Model m = empty_model();
  const double half = 0.5 * length;
  for (int c = 0; c < courses; ++c) {
    const double y0 = c * height, y1 = (c + 1) * height;
    // Joint positions in units of half bricks.
    std::vector<int> cuts;
    if (c % 2 == 0) {
      for (int k = 0; k <= bricks; ++k) cuts.push_back(2 * k);
    } else {
      cuts.push_back(0);
      for (int k = 0; k < bricks; ++k) cuts.push_back(2 * k + 1);
      cuts.push_back(2 * bricks);
    }
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k)
      add_block(m, "c" + std::to_string(c) + "b" + std::to_string(k),
                rectangle(cuts[k] * half, y0, cuts[k + 1] * half, y1), mesh, "course" + std::to_string(c));
  }
  return m;
}

}  // namespace femdem::testing
