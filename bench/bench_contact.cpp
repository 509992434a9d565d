// Contact search and forces for walls of n blocks: running bond of 1 x 0.5 m bricks (4 nodes,
// 2 triangles each), every brick enlarged by 0.1 mm about its centre so that all neighbouring
// faces overlap and their contacts are active. Sizes ~200, ~2 000 and ~20 000 blocks.
//   BM_BroadPhaseGrid        boxes + uniform-grid pairs (the n log n path)
//   BM_BroadPhaseBruteForce  the n^2 reference, for the two smaller walls
//   BM_NarrowPhase           two-pass node-to-segment detection over all candidate pairs
//   BM_ContactForces         the manager's full evaluation (narrow phase + elements + assembly
//                            into f_int); BM_ContactForcesAndTangent also the Jet tangent triplets
// Each reports blocks, candidate pairs and active contacts; SetComplexityN fits the scaling.
#include <benchmark/benchmark.h>

#include <vector>

#include "geometry/polygon.h"
#include "mechanics/contact_boundary.h"
#include "mechanics/contact_broad_phase.h"
#include "mechanics/contact_manager.h"
#include "mechanics/contact_narrow_phase.h"
#include "mesh/mesh.h"

namespace {

using femdem::Vec2;

// Running-bond wall of `rows` courses and `cols` bricks per course (half bricks at the ends of
// odd courses), each brick inflated by `grow` [m] on every side.
femdem::Mesh brick_wall(int cols, int rows, double grow = 1e-4) {
  femdem::Mesh m;
  const double w = 1.0, h = 0.5;
  for (int j = 0; j < rows; ++j) {
    std::vector<double> xs{0.0};
    if (j % 2) xs.push_back(0.5 * w);
    const double shift = (j % 2) ? 0.5 * w : 0.0;
    for (int i = 1; shift + i * w < cols * w - 1e-9; ++i) xs.push_back(shift + i * w);
    xs.push_back(cols * w);
    for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
      const femdem::Polygon p = {Vec2(xs[i] - grow, j * h - grow), Vec2(xs[i + 1] + grow, j * h - grow),
                                 Vec2(xs[i + 1] + grow, (j + 1) * h + grow), Vec2(xs[i] - grow, (j + 1) * h + grow)};
      femdem::BlockMesh bm;
      const int block = m.num_blocks();
      bm.first_node = m.num_nodes();
      bm.num_nodes = 4;
      bm.first_triangle = m.num_triangles();
      bm.num_triangles = 2;
      for (const Vec2& v : p) {
        m.nodes.push_back(v);
        m.node_block.push_back(block);
      }
      m.triangles.push_back({bm.first_node, bm.first_node + 1, bm.first_node + 2});
      m.triangles.push_back({bm.first_node, bm.first_node + 2, bm.first_node + 3});
      m.triangle_block.insert(m.triangle_block.end(), 2, block);
      for (int k = 0; k < 4; ++k) {
        bm.boundary_edges.push_back({bm.first_node + k, bm.first_node + (k + 1) % 4});
        bm.boundary_edge_source.push_back(k);
      }
      m.blocks.push_back(bm);
    }
  }
  return m;
}

// range(0) = bricks per course; courses = range(0) / 2 (so n ~ range(0)^2 / 2 blocks).
femdem::Mesh wall_for(const benchmark::State& state) {
  const int cols = static_cast<int>(state.range(0));
  return brick_wall(cols, cols / 2);
}

femdem::InterfaceProperties mortar() {
  femdem::InterfaceProperties p;
  p.pn = 8.2e10;  // Table 1 (Eindhoven wall), N/m^3
  p.pt = 3.6e10;
  p.mu = 0.75;
  return p;
}

void BM_BroadPhaseGrid(benchmark::State& state) {
  const femdem::Mesh m = wall_for(state);
  const femdem::ContactBoundary cb = femdem::ContactBoundary::build(m);
  std::size_t pairs = 0;
  for (auto _ : state) {
    const std::vector<femdem::Aabb> boxes = femdem::block_bounding_boxes(cb, m.nodes, 0.025);
    pairs = femdem::grid_candidate_pairs(boxes).size();
    benchmark::DoNotOptimize(pairs);
  }
  state.counters["blocks"] = m.num_blocks();
  state.counters["pairs"] = static_cast<double>(pairs);
  state.SetComplexityN(m.num_blocks());
}

void BM_BroadPhaseBruteForce(benchmark::State& state) {
  const femdem::Mesh m = wall_for(state);
  const femdem::ContactBoundary cb = femdem::ContactBoundary::build(m);
  std::size_t pairs = 0;
  for (auto _ : state) {
    const std::vector<femdem::Aabb> boxes = femdem::block_bounding_boxes(cb, m.nodes, 0.025);
    pairs = femdem::brute_force_candidate_pairs(boxes).size();
    benchmark::DoNotOptimize(pairs);
  }
  state.counters["blocks"] = m.num_blocks();
  state.counters["pairs"] = static_cast<double>(pairs);
  state.SetComplexityN(m.num_blocks());
}

void BM_NarrowPhase(benchmark::State& state) {
  const femdem::Mesh m = wall_for(state);
  const femdem::ContactBoundary cb = femdem::ContactBoundary::build(m);
  const femdem::ContactDetectionOptions options;
  const std::vector<femdem::BlockPair> pairs =
      femdem::grid_candidate_pairs(femdem::block_bounding_boxes(cb, m.nodes, 0.025));
  std::vector<femdem::NodeEdgeContact> found;
  for (auto _ : state) {
    found.clear();
    const std::vector<femdem::Aabb> boxes = femdem::narrow_phase_boxes(cb, m.nodes, options);
    const std::vector<femdem::EdgeFrame> frames = femdem::boundary_edge_frames(cb, m.nodes);
    for (const femdem::BlockPair& p : pairs) femdem::detect_pair_contacts(cb, m.nodes, frames, p, boxes, options, found);
    benchmark::DoNotOptimize(found.data());
  }
  state.counters["blocks"] = m.num_blocks();
  state.counters["contacts"] = static_cast<double>(found.size());
  state.SetComplexityN(m.num_blocks());
}

void contact_forces(benchmark::State& state, bool tangent) {
  const femdem::Mesh m = wall_for(state);
  femdem::ContactManager cm(m, 0.1, femdem::ContactSettings{}, {mortar()}, [](int, int) { return 0; });
  const Eigen::VectorXd u = Eigen::VectorXd::Zero(2 * m.num_nodes());
  Eigen::VectorXd f(u.size());
  std::vector<Eigen::Triplet<double>> K;
  cm.update_candidates(u);
  for (auto _ : state) {
    f.setZero();
    K.clear();
    cm.add_internal_force(u, f, tangent ? &K : nullptr);
    benchmark::DoNotOptimize(f.data());
  }
  state.counters["blocks"] = m.num_blocks();
  state.counters["pairs"] = static_cast<double>(cm.candidate_pairs().size());
  state.counters["contacts"] = static_cast<double>(cm.num_penetrating());
  state.SetComplexityN(m.num_blocks());
}

void BM_ContactForces(benchmark::State& state) { contact_forces(state, false); }
void BM_ContactForcesAndTangent(benchmark::State& state) { contact_forces(state, true); }

// 20 x 10 = 205 blocks, 64 x 32 = 2 064, 200 x 100 = 20 050.
BENCHMARK(BM_BroadPhaseGrid)->Arg(20)->Arg(64)->Arg(200)->Unit(benchmark::kMicrosecond)->Complexity(benchmark::oN);
BENCHMARK(BM_BroadPhaseBruteForce)->Arg(20)->Arg(64)->Unit(benchmark::kMicrosecond)->Complexity(benchmark::oNSquared);
BENCHMARK(BM_NarrowPhase)->Arg(20)->Arg(64)->Arg(200)->Unit(benchmark::kMicrosecond)->Complexity(benchmark::oN);
BENCHMARK(BM_ContactForces)->Arg(20)->Arg(64)->Arg(200)->Unit(benchmark::kMicrosecond)->Complexity(benchmark::oN);
BENCHMARK(BM_ContactForcesAndTangent)->Arg(20)->Arg(64)->Arg(200)->Unit(benchmark::kMicrosecond)->Complexity(benchmark::oN);

}  // namespace

BENCHMARK_MAIN();
