// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RIDGE_VALLEY_3_INTERNAL_ENHANCEMENT_REGIONS_H
#define CGAL_RIDGE_VALLEY_3_INTERNAL_ENHANCEMENT_REGIONS_H

// Enhancement, step 1: the feature-line nodes, the working items (cloud points plus the nodes that
// are not already points of the cloud), the affiliation of every item to its nearest node and the
// enhance / maintain regions of Fig. 3 of the paper.

#include <CGAL/Ridge_valley_3/internal/Search/Neighbor_query.h>

#include <CGAL/for_each.h>
#include <CGAL/Iterator_range.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace Ridge_valley_3 {
namespace internal {

constexpr std::size_t enh_none = (std::numeric_limits<std::size_t>::max)();

/// one node of a feature line, recentred, in double
struct Enh_node
{
  Dpoint p;
  Dvector t, n, b;            // frame: x = tangent, z = normal, y = n x t (the "left" side)
  double s = 0.;              // arc length
  int type = 1;               // +1 ridge, -1 valley
  std::size_t line = 0;
  std::size_t prev = enh_none, next = enh_none;  // neighbouring nodes on the line (global indices)
  std::size_t item = enh_none;                   // the working item that carries this node
  double enhance_radius = 0., maintain_radius = 0., amplitude = 0.;
};

enum class Enh_region : unsigned char { OUTSIDE, MAINTAIN, ENHANCE };

/// what is known about one working item (a cloud point, or a node that is not in the cloud)
struct Enh_item
{
  std::size_t node = enh_none;    // affiliated node (nearest point of the polylines), or enh_none if too far
  double distance = std::numeric_limits<double>::infinity();  // distance to the polylines
  bool cap = false;               // nearest polyline point is an open end (the item lies beyond the line)
  bool is_node = false;           // the item carries a node
  Enh_region region = Enh_region::OUTSIDE;
  int side = 0;                   // -1 / +1: side of the line in the frame of `node`; 0 for nodes
};

/// distance from q to segment [a, b] and the parameter in [0, 1] of the nearest point
inline double enh_segment_distance(const Dpoint& q, const Dpoint& a, const Dpoint& b, double& u)
{
  const Dvector ab = b - a;
  const double l2 = ab.squared_length();
  u = l2 > 0. ? ((q - a) * ab) / l2 : 0.;
  u = (std::max)(0., (std::min)(1., u));
  return std::sqrt(CGAL::squared_distance(q, a + u * ab));
}

/*
  The working set: the N cloud points first, then one item per distinct node position that is not
  a cloud point (a node that coincides with a cloud point, as after augment_point_set(), is carried
  by that point and ends on the restored line). `pts` / `nrm` hold the positions and normals.
*/
struct Enh_items
{
  std::vector<Dpoint> pts;
  std::vector<Dvector> nrm;
  std::vector<Enh_item> info;
  std::size_t cloud_size = 0;
};

/// sets `node.item` for every node; appends the virtual node items; tolerance `tol` for coincidence.
/// The items take over the cloud's points and normals (moved in: one copy of the cloud, not two,
/// through the solve).
inline void enh_build_items(std::vector<Dpoint> cloud_pts, std::vector<Dvector> cloud_nrm,
                            std::vector<Enh_node>& nodes, const Neighbor_query& node_query, double tol,
                            Enh_items& items)
{
  const std::size_t N = cloud_pts.size();
  items.cloud_size = N;
  items.pts = std::move(cloud_pts);
  items.nrm = std::move(cloud_nrm);
  // room for the node items appended below: growing by them would double the arrays' capacity
  items.pts.reserve(N + nodes.size());
  items.nrm.reserve(N + nodes.size());
  items.info.reserve(N + nodes.size());
  items.info.assign(N, Enh_item());
  // cloud points that coincide with a node carry it (first point wins)
  std::vector<std::size_t> nn;
  for (std::size_t i = 0; i < N; ++i) {
    node_query.k_nearest(items.pts[i], (std::min<std::size_t>)(8, nodes.size()), nn);
    for (std::size_t k : nn)
      if (nodes[k].item == enh_none && CGAL::squared_distance(items.pts[i], nodes[k].p) <= tol * tol) {
        nodes[k].item = i;
        items.info[i].is_node = true;
      }
  }
  // the other nodes become items of their own, one per distinct position (shared junctions)
  std::map<std::tuple<double, double, double>, std::size_t> seen;
  for (Enh_node& nd : nodes) {
    if (nd.item != enh_none) continue;
    const std::tuple<double, double, double> key(nd.p.x(), nd.p.y(), nd.p.z());
    auto it = seen.find(key);
    if (it != seen.end()) { nd.item = it->second; continue; }
    nd.item = items.pts.size();
    seen[key] = nd.item;
    items.pts.push_back(nd.p);
    items.nrm.push_back(nd.n);
    Enh_item info;
    info.is_node = true;
    items.info.push_back(info);
  }
}

/*
  Affiliation: every item within `limit` of the polylines gets the nearest polyline point; the
  affiliated node is the nearer end of the nearest segment. Nodes are affiliated to themselves.
*/
template <typename ConcurrencyTag>
void enh_affiliate(const std::vector<Enh_node>& nodes, const Neighbor_query& node_query, double limit,
                   Enh_items& items)
{
  const std::size_t M = nodes.size();
  std::vector<std::size_t> first_node(items.pts.size(), enh_none);
  for (std::size_t k = 0; k < M; ++k)
    if (first_node[nodes[k].item] == enh_none) first_node[nodes[k].item] = k;
  CGAL::for_each<ConcurrencyTag>(
    CGAL::make_counting_range<std::size_t>(0, items.pts.size()), [&](std::size_t i) -> bool {
      Enh_item& it = items.info[i];
      if (it.is_node) {
        it.node = first_node[i];
        it.distance = 0.;
        return true;
      }
      thread_local std::vector<std::size_t> nn;
      const Dpoint& q = items.pts[i];
      node_query.k_nearest(q, (std::min<std::size_t>)(6, M), nn);
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t c : nn) {
        for (std::size_t o : {nodes[c].prev, nodes[c].next}) {
          if (o == enh_none) {
            // open end: the distance to the end node itself, beyond the line
            const double d = std::sqrt(CGAL::squared_distance(q, nodes[c].p));
            const Dvector out = nodes[c].prev == enh_none ? -nodes[c].t : nodes[c].t;
            if (d < best) {
              best = d;
              it.node = c;
              it.cap = (q - nodes[c].p) * out > 0.;
            }
            continue;
          }
          double u = 0.;
          const double d = enh_segment_distance(q, nodes[c].p, nodes[o].p, u);
          if (d < best) {
            best = d;
            it.node = u <= 0.5 ? c : o;
            it.cap = false;
          }
        }
      }
      if (best <= limit) it.distance = best;
      else { it.node = enh_none; it.cap = false; }
      return true;
    });
}

/*
  Adaptive regions (Fig. 8(e), 12): the radius r of each node is the largest distance from it of its
  affiliated cloud points (within `limit`), taken on each side of the line and the smaller side kept
  (a close line on one side bounds the cells there); a node without affiliated points (nodes denser
  than the points) takes the largest r of its neighbours. Amplitude r / 5 (with the sign of `sign`),
  enhance radius r / 3, maintain radius r.
*/
inline void enh_adaptive_radii(std::vector<Enh_node>& nodes, const Enh_items& items, double limit, double sign)
{
  std::vector<double> r[2] = {std::vector<double>(nodes.size(), 0.), std::vector<double>(nodes.size(), 0.)};
  for (std::size_t i = 0; i < items.cloud_size; ++i) {
    const Enh_item& it = items.info[i];
    if (it.node == enh_none || it.is_node || it.distance > limit) continue;
    const Dvector d = items.pts[i] - nodes[it.node].p;
    double& v = r[d * nodes[it.node].b >= 0. ? 1 : 0][it.node];
    v = (std::max)(v, std::sqrt(d.squared_length()));
  }
  std::vector<double> own(nodes.size(), 0.);
  for (std::size_t k = 0; k < nodes.size(); ++k)
    own[k] = r[0][k] > 0. && r[1][k] > 0. ? (std::min)(r[0][k], r[1][k]) : (std::max)(r[0][k], r[1][k]);
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    double v = own[k];
    if (!(v > 0.))
      for (std::size_t o : {nodes[k].prev, nodes[k].next})
        if (o != enh_none) v = (std::max)(v, own[o]);
    nodes[k].amplitude = sign * v / 5.;
    nodes[k].enhance_radius = v / 3.;
    nodes[k].maintain_radius = v;
  }
}

/// regions from the distance to the line and the radii of the affiliated node, and the side
inline void enh_assign_regions(const std::vector<Enh_node>& nodes, Enh_items& items)
{
  for (std::size_t i = 0; i < items.pts.size(); ++i) {
    Enh_item& it = items.info[i];
    it.region = Enh_region::OUTSIDE;
    it.side = 0;
    if (it.node == enh_none) continue;
    const Enh_node& nd = nodes[it.node];
    if (it.is_node) {
      if (nd.enhance_radius > 0.) it.region = Enh_region::ENHANCE;
      continue;
    }
    if (it.distance < nd.enhance_radius) it.region = Enh_region::ENHANCE;
    else if (it.distance < nd.maintain_radius) it.region = Enh_region::MAINTAIN;
    it.side = (items.pts[i] - nd.p) * nd.b >= 0. ? 1 : -1;
  }
}

} // namespace internal
} // namespace Ridge_valley_3
} // namespace CGAL

#endif // CGAL_RIDGE_VALLEY_3_INTERNAL_ENHANCEMENT_REGIONS_H
