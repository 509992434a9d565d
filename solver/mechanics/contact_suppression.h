// Which contacts an intact bonded joint covers. While a joint segment (Mesh::interfaces entry)
// is intact, the joint element carries the interaction between its two edges, and contact
// between exactly those nodes and edges must be skipped; once the segment breaks, contact takes
// over. This class is a ContactSuppression predicate (contact_manager.h) built from the mesh's
// interface segments; the assembler flips segments to broken as the joint states evolve.
//
// Covered combinations, for a segment between edge a = (a0, a1) of block A and edge b of B: a
// slave end node of edge a whose edge parameter (0 for a0, 1 for a1) lies within the matched
// portion [sa0, sa1], against master edge b; and symmetrically the end nodes of b within
// [sb1, sb0] against edge a. Nodes beyond the matched portion (a long edge over two blocks in
// running bond) stay free to contact other edges.
// A covered end node that sits on an end vertex v of its master edge (reference geometry) is
// also covered against the master's other edge at v: at a kink of the master boundary (the
// bridge's spandrel bricks cut along the arch's extrados, whose voussoir midpoint vertex lies
// on such a kink) the node's projection passes from one edge to the other under sub-micrometre
// motions. Without this the node would alternate between the joint alone (covered edge) and
// the joint plus a penalty contact on the neighbouring edge whose tributary length comes from
// the slave edge the joint already carries: a jump of the residual by p_n g w (about 20 kPa x
// 0.23 m on the bridge) that made Newton cycle without converging at E = 64 GPa.
#pragma once
#include <cstdint>
#include <vector>

namespace femdem {

struct Mesh;

class JointContactSuppression {
 public:
  // All segments start intact when `bonded[k]` is true (size = mesh.interfaces.size()); an
  // empty vector means every segment is bonded.
  JointContactSuppression(const Mesh& mesh, const std::vector<bool>& bonded = {});

  void set_intact(int segment, bool intact);
  bool intact(int segment) const { return intact_[segment] != 0; }
  // Undamaged: intact, bonded, and no point damaged or slipped (the owner keeps this in step
  // with the committed joint histories, and marks dry joints). Segments start undamaged when
  // intact; a segment that is not intact is never undamaged.
  void set_undamaged(int segment, bool undamaged);
  bool undamaged(int segment) const { return undamaged_[segment] != 0; }
  // Changes whenever a segment's intact or undamaged state changes.
  std::uint64_t generation() const { return generation_; }

  // The ContactSuppression predicate.
  bool operator()(int slave_node, int master_block, int master_local_edge) const;
  // Covered by an intact AND undamaged segment: the narrow phase may skip the node
  // (ContactManager::set_suppression, contact_node_schedule.h rule (a)).
  bool skippable(int slave_node, int master_block, int master_local_edge) const;

 private:
  // Covered (slave node, global master edge) combinations as a table per slave node: entries
  // entry_begin_[n] .. entry_begin_[n + 1] list the edges a joint can cover for node n (a few
  // at most) with the number of intact segments covering each. A lookup scans that short list.
  struct Entry {
    int edge;
    int intact_count;
    int undamaged_count;  // intact and undamaged segments covering it
  };
  std::vector<int> edge_begin_;                      // per block: first global boundary edge
  std::vector<int> entry_begin_;                     // per node: first entry
  std::vector<Entry> entries_;
  std::vector<std::vector<int>> segment_entries_;    // entries covered by each segment
  std::vector<char> intact_;
  std::vector<char> undamaged_;  // per segment; only ever set while intact
  std::uint64_t generation_ = 0;
  const Entry* find(int slave_node, int master_block, int master_local_edge) const;
};

}  // namespace femdem
