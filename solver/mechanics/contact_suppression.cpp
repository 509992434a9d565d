// Contacts covered by intact bonded joints (see contact_suppression.h).
#include "mechanics/contact_suppression.h"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <utility>

#include "mesh/mesh.h"

namespace femdem {

namespace {
// Edge-parameter tolerance for "the end node lies within the matched portion" (the mesher's
// segment ends are exact up to round-off relative to the edge length).
constexpr double kParamTol = 1e-6;

bool within(double s, double lo, double hi) {
  return s >= std::min(lo, hi) - kParamTol && s <= std::max(lo, hi) + kParamTol;
}
}  // namespace

JointContactSuppression::JointContactSuppression(const Mesh& mesh, const std::vector<bool>& bonded) {
  const int nb = mesh.num_blocks();
  edge_begin_.assign(nb + 1, 0);
  for (int b = 0; b < nb; ++b)
    edge_begin_[b + 1] = edge_begin_[b] + static_cast<int>(mesh.blocks[b].boundary_edges.size());
  const std::size_t ns = mesh.interfaces.size();
  if (!bonded.empty() && bonded.size() != ns)
    throw std::invalid_argument("JointContactSuppression: one bonded flag per interface segment expected");

  // The (node, edge) combinations of every segment, then one table entry per distinct one.
  std::vector<std::vector<std::pair<int, int>>> covers(ns);
  // Covers node against local edge `edge` of `block`, and against the block's other edge at an
  // end vertex of that edge on which the node sits in the reference geometry (see the header).
  const auto cover = [&](std::size_t k, int node, int block, int edge) {
    const std::vector<std::array<int, 2>>& loop = mesh.blocks[block].boundary_edges;
    const std::array<int, 2>& e = loop[edge];
    covers[k].emplace_back(node, edge_begin_[block] + edge);
    const double tol = kParamTol * (mesh.nodes[e[1]] - mesh.nodes[e[0]]).norm();
    for (int end = 0; end < 2; ++end) {
      if (!((mesh.nodes[node] - mesh.nodes[e[end]]).norm() <= tol)) continue;
      for (std::size_t j = 0; j < loop.size(); ++j)
        if (static_cast<int>(j) != edge && loop[j][1 - end] == e[end])
          covers[k].emplace_back(node, edge_begin_[block] + static_cast<int>(j));
    }
  };
  for (std::size_t k = 0; k < ns; ++k) {
    const InterfaceSegment& s = mesh.interfaces[k];
    if (within(0.0, s.sa0, s.sa1)) cover(k, s.a0, s.block_b, s.edge_b);
    if (within(1.0, s.sa0, s.sa1)) cover(k, s.a1, s.block_b, s.edge_b);
    if (within(0.0, s.sb0, s.sb1)) cover(k, s.b0, s.block_a, s.edge_a);
    if (within(1.0, s.sb0, s.sb1)) cover(k, s.b1, s.block_a, s.edge_a);
  }
  std::vector<std::vector<int>> edges_of_node(mesh.num_nodes());
  for (const auto& c : covers)
    for (const auto& [node, edge] : c) {
      std::vector<int>& list = edges_of_node[node];
      if (std::find(list.begin(), list.end(), edge) == list.end()) list.push_back(edge);
    }
  entry_begin_.assign(mesh.num_nodes() + 1, 0);
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    entry_begin_[n + 1] = entry_begin_[n] + static_cast<int>(edges_of_node[n].size());
    for (int e : edges_of_node[n]) entries_.push_back({e, 0, 0});
  }
  segment_entries_.resize(ns);
  for (std::size_t k = 0; k < ns; ++k)
    for (const auto& [node, edge] : covers[k])
      for (int i = entry_begin_[node]; i < entry_begin_[node + 1]; ++i)
        if (entries_[i].edge == edge) segment_entries_[k].push_back(i);

  intact_.assign(ns, 0);
  undamaged_.assign(ns, 0);
  for (std::size_t k = 0; k < ns; ++k)
    if (bonded.empty() || bonded[k]) {
      set_intact(static_cast<int>(k), true);
      set_undamaged(static_cast<int>(k), true);
    }
}

void JointContactSuppression::set_intact(int segment, bool intact) {
  if ((intact_[segment] != 0) == intact) return;
  if (!intact) set_undamaged(segment, false);
  intact_[segment] = intact ? 1 : 0;
  ++generation_;
  for (int i : segment_entries_[segment]) entries_[i].intact_count += intact ? 1 : -1;
}

void JointContactSuppression::set_undamaged(int segment, bool undamaged) {
  undamaged = undamaged && intact_[segment] != 0;
  if ((undamaged_[segment] != 0) == undamaged) return;
  undamaged_[segment] = undamaged ? 1 : 0;
  ++generation_;
  for (int i : segment_entries_[segment]) entries_[i].undamaged_count += undamaged ? 1 : -1;
}

const JointContactSuppression::Entry* JointContactSuppression::find(int slave_node, int master_block,
                                                                    int master_local_edge) const {
  const int edge = edge_begin_[master_block] + master_local_edge;
  for (int i = entry_begin_[slave_node]; i < entry_begin_[slave_node + 1]; ++i)
    if (entries_[i].edge == edge) return &entries_[i];
  return nullptr;
}

bool JointContactSuppression::operator()(int slave_node, int master_block, int master_local_edge) const {
  const Entry* e = find(slave_node, master_block, master_local_edge);
  return e != nullptr && e->intact_count > 0;
}

bool JointContactSuppression::skippable(int slave_node, int master_block, int master_local_edge) const {
  const Entry* e = find(slave_node, master_block, master_local_edge);
  return e != nullptr && e->undamaged_count > 0;
}

}  // namespace femdem
