// Node schedule of the contact narrow phase: which slave nodes of each candidate block pair need
// the full node-to-segment test (contact_narrow_phase.h) until the next broad-phase rebuild.
//
// The broad phase is rebuilt only when a boundary node has moved more than half the search
// margin since the last rebuild (contact_manager.h). Between rebuilds every boundary node is
// therefore within m = margin / 2 of its position at the rebuild, and three verdicts taken at
// the rebuild stay true for the whole period, so the node is not tested at every evaluation:
//
//  1. Out of the box. The narrow-phase box of master B (bounding box of its nodes inflated by
//     r = activation distance + corner tolerance x longest edge of B) moves by at most m and
//     its longest edge grows by at most 2 m. A slave node farther than
//     2 m + r_rebuild + 2 m x corner tolerance from B's rebuild box (per coordinate) stays out
//     of B's current box: the full test rejects it at its first line.
//  2. Robustly outside. A slave node outside B at distance d from B's boundary (nearest
//     feature, vertex pseudo-normal sign as in the narrow phase) stays outside at distance
//     >= d - 2 m: the node and the boundary each move by at most m, and along the straight
//     path between the two configurations the node never meets the boundary, so its winding
//     number (zero) cannot change. When d - 2 m is at least the activation distance plus the
//     corner tolerance times the largest possible edge of B (rebuild longest + 2 m), the
//     narrow phase's outside test rejects the node at every evaluation of the period.
//  3. Covered by intact, undamaged joints (rule (a)). The full test reports the closest
//     ADMISSIBLE master edge (or, at a reflex vertex, its neighbour), and the manager drops it
//     when an intact joint covers it. With S the edges of B that joints which are intact AND
//     undamaged (no damage, no plastic slip: the `skippable` filter) cover for this node, the
//     node is not tested when, at the rebuild,
//       * some e in S is robustly admissible: n_e . n_s < -(2 theta_e + theta_in + theta_out),
//         where theta_k = asin(2 m / L_k) bounds the rotation of edge k (length L_k) when its
//         ends move by at most m (cos is 1-Lipschitz in the angle, and n_s = n_in + n_out);
//       * every other edge f of B is robustly inadmissible
//         (n_f . n_s >= 2 theta_f + theta_in + theta_out), or robustly farther than e
//         (dist_f > dist_e + 4 m: point-to-segment distances move by at most 2 m each), or
//         the side of B beyond a robustly convex end of an edge of S (sine of the turn above
//         the two edges' rotation bounds): the CORNER EXEMPTION, below;
//       * every neighbour of an edge of S outside S is robustly inadmissible or across a
//         robustly convex vertex (the reflex-vertex rule switches only across reflex ones);
//       * |n_s| > theta_in + theta_out (no needle-tip fallback during the period).
//     Without the corner exemption the final edge is then certainly in S, and the skipped test
//     could only have found a contact the manager drops: the schedule is exact. The exemption
//     is the one physical assumption: a node on a bonded face next to a convex corner of B
//     could be matched to B's side only by sinking into the corner deeper than its distance
//     to it (a joint in compression) or by moving around it (slip, which damages the joint).
//     Such a contact would count the joint's own interaction a second time, across a face at
//     an angle to the bonded one (zero facing factor for a square corner: no tributary). It is
//     skipped only while the joint is undamaged; the first committed damage or plastic slip of
//     any point of a covering joint ends the certificate (the stored edges S are checked
//     against `skippable` at every evaluation), and the node is tested in full again.
// Verdicts 1 and 2 remove the node from the pair's list; verdict 3 keeps it with its
// certificate. The schedule keeps the boundary-node order of the full two-pass detection, so
// apart from the corner exemption the contacts found, and the forces summed from them, are
// bit-identical to testing every node.
#pragma once
#include <functional>
#include <vector>

#include "core/types.h"
#include "mechanics/contact_broad_phase.h"
#include "mechanics/contact_narrow_phase.h"

namespace femdem {

struct ContactBoundary;

// True when the contact of mesh node `slave_node` against local boundary edge
// `master_local_edge` of `master_block` is carried by a joint (the joint filters below).
using MasterEdgeFilter = std::function<bool(int slave_node, int master_block, int master_local_edge)>;

struct ScheduledNode {
  int slave = -1;         // boundary node index (ContactBoundary::nodes)
  int master_block = -1;
  int cert_begin = 0, cert_end = 0;  // covered edges of the certificate (empty: always tested)
};

struct NodeSchedule {
  std::vector<int> pair_begin;             // per candidate pair: first entry; size pairs + 1
  std::vector<ScheduledNode> nodes;        // pass 1 then pass 2 of each pair, node order kept
  std::vector<int> certified_edges;        // global edge ids of the certificates
  std::vector<char> certificate_holds;     // per entry: certificate valid now (validate_certificates)
  int num_dropped = 0;                     // nodes dropped by verdicts 1 and 2 (statistics)
  int num_certified = 0;                   // nodes with a certificate (verdict 3)
};

// Builds the schedule of `pairs` at the rebuild positions x, valid while every boundary node
// stays within `motion` [m] of x. skippable: combinations covered by intact, undamaged joints
// (may be empty: no certificates, and the schedule is exact).
void build_node_schedule(const ContactBoundary& boundary, const std::vector<Vec2>& x,
                         const std::vector<BlockPair>& pairs, double motion, const ContactDetectionOptions& options,
                         const MasterEdgeFilter& skippable, NodeSchedule& schedule);

// Sets certificate_holds: every edge of the entry's certificate still skippable. Call after
// build_node_schedule and whenever the joint states may have changed.
void validate_certificates(const ContactBoundary& boundary, const MasterEdgeFilter& skippable, NodeSchedule& schedule);

// The contacts of candidate pair `pair_index` at the current positions x, as
// detect_pair_contacts followed by dropping the covered ones would give them, in the same
// order: scheduled nodes whose certificate holds (certificate_holds, as last validated) are
// skipped; the others get the full test, and a covered result is dropped.
void detect_scheduled_contacts(const ContactBoundary& boundary, const std::vector<Vec2>& x,
                               const std::vector<EdgeFrame>& frames, const std::vector<Aabb>& boxes,
                               const NodeSchedule& schedule, int pair_index, const ContactDetectionOptions& options,
                               const MasterEdgeFilter& covered, std::vector<NodeEdgeContact>& out);

}  // namespace femdem
