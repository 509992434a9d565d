// Node schedule of the contact narrow phase: the three verdicts taken at a broad-phase rebuild
// and the per-evaluation detection over the scheduled nodes (see contact_node_schedule.h).
#include "mechanics/contact_node_schedule.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mechanics/contact_boundary.h"

namespace femdem {

namespace {

// The motion bound is inflated by this relative amount, far above the round-off of the
// positions, distances and normals compared with it (every bound below is then strict).
constexpr double kMotionSlack = 1e-6;
// Rotation bound of an edge too short for asin(2 m / L): larger than any change of a cosine
// sum, so such an edge is neither robustly admissible nor robustly inadmissible.
constexpr double kNoRotationBound = 10.0;

// Bound on the rotation [rad] of an edge of length L whose two ends each move by at most m:
// its direction vector changes by at most 2 m.
double rotation_bound(double length, double m) {
  return 2.0 * m < length ? std::asin(2.0 * m / length) * (1.0 + kMotionSlack) : kNoRotationBound;
}

enum class Verdict { Drop, Certified, Test };

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Verdicts 2 and 3 of contact_node_schedule.h for boundary node `slave` against `master`.
// On Certified, the covered edges of `master` are appended to `certified`.
Verdict classify(const ContactBoundary& cb, const std::vector<Vec2>& x, const std::vector<EdgeFrame>& frames,
                 int slave, int master, double m, double longest, const ContactDetectionOptions& options,
                 const MasterEdgeFilter& skippable, std::vector<int>& certified) {
  const ContactBoundary::Node& sn = cb.nodes[slave];
  const Vec2& p = x[sn.node];
  const int begin = cb.block_edge_begin[master], end = cb.block_edge_begin[master + 1];

  // Distance to B's boundary and the side, as in the narrow phase's outside test.
  int nearest = -1;
  double nearest_dist = std::numeric_limits<double>::infinity(), nearest_xi = 0.0;
  for (int e = begin; e < end; ++e) {
    const EdgeFrame& f = frames[e];
    const double xi = (p - f.a).dot(f.d) / (f.length * f.length);
    const double dist = (p - (f.a + std::clamp(xi, 0.0, 1.0) * f.d)).norm();
    if (dist < nearest_dist) {
      nearest = e;
      nearest_dist = dist;
      nearest_xi = xi;
    }
  }
  if (nearest < 0) return Verdict::Drop;  // a block without edges has no contacts
  if (outside_from_closest_feature(cb, frames, p, nearest, nearest_xi) &&
      nearest_dist - 2.0 * m > options.activation_distance + options.corner_tolerance * (longest + 2.0 * m))
    return Verdict::Drop;

  if (!skippable) return Verdict::Test;
  const Vec2 n_s = frames[sn.edge_in].n + frames[sn.edge_out].n;
  const double theta_s = rotation_bound(frames[sn.edge_in].length, m) + rotation_bound(frames[sn.edge_out].length, m);
  if (!(n_s.norm() > theta_s)) return Verdict::Test;  // the needle-tip fallback could switch on

  // The covered edges S (by intact, undamaged joints), and the nearest robustly admissible one.
  double best_covered = std::numeric_limits<double>::infinity();
  const std::size_t first_certified = certified.size();
  for (int e = begin; e < end; ++e) {
    if (!skippable(sn.node, master, e - begin)) continue;
    certified.push_back(e);
    const EdgeFrame& f = frames[e];
    const bool robustly_admissible = f.n.dot(n_s) + 2.0 * rotation_bound(f.length, m) + theta_s < 0.0;
    if (!robustly_admissible) continue;
    const double xi = (p - f.a).dot(f.d) / (f.length * f.length);
    best_covered = std::min(best_covered, (p - (f.a + std::clamp(xi, 0.0, 1.0) * f.d)).norm());
  }
  auto reject = [&]() {
    certified.resize(first_certified);
    return Verdict::Test;
  };
  if (!std::isfinite(best_covered)) return reject();
  auto in_s = [&](int e) {
    return std::find(certified.begin() + static_cast<std::ptrdiff_t>(first_certified), certified.end(), e) !=
           certified.end();
  };
  auto robustly_inadmissible = [&](int e) {
    return frames[e].n.dot(n_s) >= 2.0 * rotation_bound(frames[e].length, m) + theta_s;
  };
  // Vertex from edge `first` to edge `second` (first.next == second) robustly convex: the sine
  // of the turn exceeds the two edges' rotation bounds.
  auto robustly_convex = [&](int first, int second) {
    const EdgeFrame &a = frames[first], &b = frames[second];
    return cross(a.d, b.d) / (a.length * b.length) > rotation_bound(a.length, m) + rotation_bound(b.length, m);
  };
  for (int e = begin; e < end; ++e) {
    const int prev = cb.edges[e].prev, next = cb.edges[e].next;
    if (in_s(e)) {
      // The reflex-vertex rule can move the contact to an admissible neighbour across a reflex
      // vertex only.
      if (!in_s(prev) && !robustly_inadmissible(prev) && !robustly_convex(prev, e)) return reject();
      if (!in_s(next) && !robustly_inadmissible(next) && !robustly_convex(e, next)) return reject();
      continue;
    }
    if (robustly_inadmissible(e)) continue;
    // Corner exemption (rule (a) of contact_node_schedule.h): the side of B beyond a convex end
    // of a bonded face.
    if ((in_s(prev) && robustly_convex(prev, e)) || (in_s(next) && robustly_convex(e, next))) continue;
    const EdgeFrame& f = frames[e];
    const double xi = (p - f.a).dot(f.d) / (f.length * f.length);
    const double dist = (p - (f.a + std::clamp(xi, 0.0, 1.0) * f.d)).norm();
    if (!(dist > best_covered + 4.0 * m)) return reject();
  }
  return Verdict::Certified;
}

}  // namespace

void build_node_schedule(const ContactBoundary& cb, const std::vector<Vec2>& x, const std::vector<BlockPair>& pairs,
                         double motion, const ContactDetectionOptions& options, const MasterEdgeFilter& skippable,
                         NodeSchedule& schedule) {
  schedule.pair_begin.assign(1, 0);
  schedule.nodes.clear();
  schedule.certified_edges.clear();
  schedule.num_dropped = schedule.num_certified = 0;
  const double m = motion * (1.0 + kMotionSlack);
  const std::vector<EdgeFrame> frames = boundary_edge_frames(cb, x);
  const std::vector<Aabb> boxes = narrow_phase_boxes(cb, x, options);
  std::vector<double> longest(cb.num_blocks(), 0.0);
  for (int b = 0; b < cb.num_blocks(); ++b)
    for (int e = cb.block_edge_begin[b]; e < cb.block_edge_begin[b + 1]; ++e)
      longest[b] = std::max(longest[b], frames[e].length);

  for (const BlockPair& pair : pairs) {
    const int blocks[2] = {pair.first, pair.second};
    for (int pass = 0; pass < 2; ++pass) {
      const int slave_block = blocks[pass], master = blocks[1 - pass];
      // Verdict 1: the master's narrow-phase box can grow by m + 2 m x corner tolerance, the
      // node move by m.
      const double grow = 2.0 * m * (1.0 + options.corner_tolerance);
      const Aabb& b = boxes[master];
      const Aabb reach{b.xmin - grow, b.ymin - grow, b.xmax + grow, b.ymax + grow};
      for (int s = cb.block_node_begin[slave_block]; s < cb.block_node_begin[slave_block + 1]; ++s) {
        const Vec2& p = x[cb.nodes[s].node];
        if (p.x() < reach.xmin || p.x() > reach.xmax || p.y() < reach.ymin || p.y() > reach.ymax) {
          ++schedule.num_dropped;
          continue;
        }
        ScheduledNode entry;
        entry.slave = s;
        entry.master_block = master;
        entry.cert_begin = static_cast<int>(schedule.certified_edges.size());
        const Verdict v = classify(cb, x, frames, s, master, m, longest[master], options, skippable,
                                   schedule.certified_edges);
        if (v == Verdict::Drop) {
          ++schedule.num_dropped;
          continue;
        }
        if (v == Verdict::Certified) ++schedule.num_certified;
        entry.cert_end = static_cast<int>(schedule.certified_edges.size());
        schedule.nodes.push_back(entry);
      }
    }
    schedule.pair_begin.push_back(static_cast<int>(schedule.nodes.size()));
  }
  validate_certificates(cb, skippable, schedule);
}

void validate_certificates(const ContactBoundary& cb, const MasterEdgeFilter& skippable, NodeSchedule& schedule) {
  schedule.certificate_holds.assign(schedule.nodes.size(), 0);
  if (!skippable) return;
  for (std::size_t k = 0; k < schedule.nodes.size(); ++k) {
    const ScheduledNode& sn = schedule.nodes[k];
    if (sn.cert_end == sn.cert_begin) continue;
    const int node = cb.nodes[sn.slave].node, edge_begin = cb.block_edge_begin[sn.master_block];
    bool holds = true;
    for (int i = sn.cert_begin; i < sn.cert_end && holds; ++i)
      holds = skippable(node, sn.master_block, schedule.certified_edges[i] - edge_begin);
    schedule.certificate_holds[k] = holds ? 1 : 0;
  }
}

void detect_scheduled_contacts(const ContactBoundary& cb, const std::vector<Vec2>& x,
                               const std::vector<EdgeFrame>& frames, const std::vector<Aabb>& boxes,
                               const NodeSchedule& schedule, int pair_index, const ContactDetectionOptions& options,
                               const MasterEdgeFilter& covered, std::vector<NodeEdgeContact>& out) {
  for (int k = schedule.pair_begin[pair_index]; k < schedule.pair_begin[pair_index + 1]; ++k) {
    const ScheduledNode& sn = schedule.nodes[k];
    const int node = cb.nodes[sn.slave].node;
    const int edge_begin = cb.block_edge_begin[sn.master_block];
    if (schedule.certificate_holds[k]) continue;  // rule (a): the joints carry this interaction
    NodeEdgeContact c;
    if (!detect_node_contact(cb, x, frames, sn.slave, sn.master_block, boxes[sn.master_block], options, &c)) continue;
    if (covered && covered(node, sn.master_block, c.master_edge - edge_begin)) continue;
    out.push_back(c);
  }
}

}  // namespace femdem
