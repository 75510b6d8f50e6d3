// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RIDGE_VALLEY_3_INTERNAL_ENHANCEMENT_TARGETS_H
#define CGAL_RIDGE_VALLEY_3_INTERNAL_ENHANCEMENT_TARGETS_H

// Enhancement, step 3: the expected positions and normals of equation (7) in the three modes of
// section 4 of the paper.
//  - conformal: each node is expected at v + s delta n (s = +1 on ridges, -1 on valleys), the
//    other points keep their input normal as expected normal;
//  - sharp feature recovery: the left and right mean planes of each node (mean position and mean
//    normal of the points of each side in a slice across the line, at distances [R_e / 2, R_m] from
//    it); the node is expected on the planes' intersection line (automatic amplitude) or at
//    v + s delta n (user amplitude); expected normals blend the side plane normal (on the line) into
//    the input normal (at the enhance radius) linearly with the distance to the line;
//  - CAD restoration: the mean planes are fitted from the points 3 rho to 5 rho from the line only;
//    every point is expected on its side's plane, with the plane normal, the node on the
//    intersection line.
// In the z-only parameterization, an expected position off the point's z axis is replaced by the
// point of that axis on the target plane (or nearest to the intersection line), since the point can
// only move along z.

#include <CGAL/Ridge_valley_3/parameters.h>
#include <CGAL/Ridge_valley_3/internal/Enhancement/Enhancement_regions.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Ridge_valley_3 {
namespace internal {

struct Enh_settings
{
  Enhancement_mode mode = Enhancement_mode::CONFORMAL;
  bool automatic_amplitude = false;
  bool free_3d = false;
  bool rotation = true;
  double lambda = 0.5;
  double rho = 1.;
  double anchor = 1e-3;          // relative weight of the position rows of points without target
  double band_min = 0., band_max = 0.;  // plane fitting band for CAD (3 rho, 5 rho)
  double slice = 0.;             // half width of the slice across the line for the planes
  std::size_t neighbors = 8;
};

struct Enh_plane
{
  Dpoint c = CGAL::ORIGIN;
  Dvector m = CGAL::NULL_VECTOR;
  bool valid = false;
};

/// per node: side planes (index 0: side -1, index 1: side +1)
struct Enh_node_planes
{
  Enh_plane side[2];
};

/// per item: expected position (weight w_pos relative to lambda), expected normal, rows wanted
struct Enh_target
{
  Dpoint p = CGAL::ORIGIN;
  double w_pos = 0.;
  Dvector n = CGAL::NULL_VECTOR;
  bool normal_rows = true;
  double reach = std::numeric_limits<double>::infinity();  // the largest move the solve may give the item
};

/// side mean planes of every node, from the points of its line in a slice across it; points whose
/// normal faces away from the node's (the back of a thin part within the band) belong to neither side
inline void enh_side_planes(const std::vector<Enh_node>& nodes, const Enh_items& items, const Neighbor_query& query,
                            const Enh_settings& s, std::vector<Enh_node_planes>& planes)
{
  planes.assign(nodes.size(), Enh_node_planes());
  if (s.mode == Enhancement_mode::CONFORMAL) return;
  std::vector<std::size_t> nn;
  for (std::size_t a = 0; a < nodes.size(); ++a) {
    const Enh_node& nd = nodes[a];
    double lo = s.band_min, hi = s.band_max;
    if (s.mode == Enhancement_mode::SHARPEN) { lo = 0.5 * nd.enhance_radius; hi = nd.maintain_radius; }
    if (!(hi > lo)) continue;
    query.in_radius(nd.p, std::sqrt(hi * hi + s.slice * s.slice), nn);
    Dvector sum_p[2] = {CGAL::NULL_VECTOR, CGAL::NULL_VECTOR}, sum_n[2] = {CGAL::NULL_VECTOR, CGAL::NULL_VECTOR};
    std::size_t count[2] = {0, 0};
    for (std::size_t i : nn) {
      if (i >= items.cloud_size) continue;
      const Enh_item& it = items.info[i];
      if (it.is_node || it.cap || it.node == enh_none || nodes[it.node].line != nd.line) continue;
      if (it.distance < lo || it.distance > hi) continue;
      if (!(items.nrm[i] * nd.n > 0.)) continue;
      const Dvector d = items.pts[i] - nd.p;
      if (std::abs(d * nd.t) > s.slice) continue;
      const int k = d * nd.b >= 0. ? 1 : 0;
      sum_p[k] = sum_p[k] + (items.pts[i] - CGAL::ORIGIN);
      sum_n[k] = sum_n[k] + items.nrm[i];
      ++count[k];
    }
    for (int k = 0; k < 2; ++k) {
      const double l = std::sqrt(sum_n[k].squared_length());
      if (count[k] < 3 || !(l > 0.)) continue;
      planes[a].side[k].c = CGAL::ORIGIN + sum_p[k] / double(count[k]);
      planes[a].side[k].m = sum_n[k] / l;
      planes[a].side[k].valid = true;
    }
  }
  // a node without a plane on one side borrows it from the nearest node of its line that has one,
  // within its maintain radius (farther along the line, the plane describes another part of the surface)
  for (int k = 0; k < 2; ++k) {
    std::vector<Enh_plane> copy(nodes.size());
    for (std::size_t a = 0; a < nodes.size(); ++a) copy[a] = planes[a].side[k];
    for (std::size_t a = 0; a < nodes.size(); ++a) {
      if (copy[a].valid) continue;
      const double reach2 = nodes[a].maintain_radius * nodes[a].maintain_radius;
      std::size_t steps[2] = {nodes[a].prev, nodes[a].next};
      for (int guard = 0; guard < 64 && !planes[a].side[k].valid; ++guard)
        for (int d = 0; d < 2; ++d) {
          if (steps[d] == enh_none || steps[d] == a) continue;
          if (CGAL::squared_distance(nodes[steps[d]].p, nodes[a].p) > reach2) { steps[d] = enh_none; continue; }
          if (copy[steps[d]].valid && !planes[a].side[k].valid) planes[a].side[k] = copy[steps[d]];
          steps[d] = d == 0 ? nodes[steps[d]].prev : nodes[steps[d]].next;
        }
    }
  }
}

/// the point of the axis p + t z on plane (c, m), or the orthogonal projection if the axis is nearly parallel
inline Dpoint enh_onto_plane(const Dpoint& p, const Dvector& z, const Enh_plane& pl, bool free_3d)
{
  const double dist = pl.m * (p - pl.c);
  const double mz = pl.m * z;
  if (free_3d || std::abs(mz) < 0.25) return p - dist * pl.m;
  return p - (dist / mz) * z;
}

/// the target of a node on the intersection line of its planes; false if the planes are nearly parallel
inline bool enh_onto_edge(const Dpoint& v, const Dvector& z, const Enh_node_planes& pl, bool free_3d, Dpoint& out)
{
  const Enh_plane& L = pl.side[0];
  const Enh_plane& R = pl.side[1];
  const Dvector u = CGAL::cross_product(L.m, R.m);
  if (u.squared_length() < 0.05 * 0.05) return false;
  if (!free_3d) {
    // t minimising the squared distances of v + t z to both planes
    const double aL = L.m * z, aR = R.m * z;
    const double den = aL * aL + aR * aR;
    if (!(den > 1e-12)) return false;
    const double t = -(aL * (L.m * (v - L.c)) + aR * (R.m * (v - R.c))) / den;
    out = v + t * z;
    return true;
  }
  Eigen::Matrix3d A;
  A << L.m.x(), L.m.y(), L.m.z(), R.m.x(), R.m.y(), R.m.z(), u.x(), u.y(), u.z();
  const Eigen::Vector3d b(L.m * (L.c - CGAL::ORIGIN), R.m * (R.c - CGAL::ORIGIN), u * (v - CGAL::ORIGIN));
  const Eigen::Vector3d x = A.fullPivLu().solve(b);
  out = Dpoint(x(0), x(1), x(2));
  return std::isfinite(x(0)) && std::isfinite(x(1)) && std::isfinite(x(2));
}

/// The farthest a point of the rounded edge of node `nd` may lie from the corner of its two side planes.
/// The planes are fitted from points at least `inner` from the line (the rounding lies inside), and an
/// edge of turning angle phi (between the plane normals) rounded within `inner` of the corner is at most
/// inner tan(phi / 4) from it (a circular fillet tangent at `inner`: radius inner / tan(phi / 2)); twice
/// that allows for a rounding that is not circular and a node beside the bisector. A target farther than
/// this is not the corner of a rounded edge: two edges closer than the fitting band (a step, whose planes
/// are nearly parallel and meet far away), or a curved side. Infinity without two planes.
inline double enh_corner_reach(const Enh_node& nd, const Enh_node_planes& pl, const Enh_settings& s)
{
  if (!(pl.side[0].valid && pl.side[1].valid)) return std::numeric_limits<double>::infinity();
  const double inner = s.mode == Enhancement_mode::SHARPEN ? 0.5 * nd.enhance_radius : s.band_min;
  const double c = (std::max)(-1., (std::min)(1., pl.side[0].m * pl.side[1].m));
  return 2. * inner * std::tan(0.25 * std::acos(c));
}

/// the expected position of a node in the modes that move it onto its planes (CAD, SHARPEN with automatic
/// amplitude): on the planes' intersection line, or, with one plane (or two nearly parallel) in CAD, on
/// the first plane; `consistent` false if the two planes do not meet as a rounded edge there (the move
/// exceeds `reach`, enh_corner_reach()), the node then stays
inline Dpoint enh_node_on_planes(const Enh_node& nd, const Enh_node_planes& pl, const Enh_settings& s, double reach,
                                 bool& consistent)
{
  consistent = true;
  const Dpoint& p = nd.p;
  Dpoint q = p;
  if (!(pl.side[0].valid && pl.side[1].valid && enh_onto_edge(p, nd.n, pl, s.free_3d, q))) {
    if (s.mode != Enhancement_mode::CAD || !(pl.side[0].valid || pl.side[1].valid)) return p;
    q = enh_onto_plane(p, nd.n, pl.side[0].valid ? pl.side[0] : pl.side[1], s.free_3d);
  }
  if (CGAL::squared_distance(p, q) > CGAL::square(reach)) {
    consistent = false;
    return p;
  }
  return q;
}

/// expected positions and normals of every item of the enhance region, one target per such item in
/// the order of the items (the other items have none); node amplitudes achieved by the targets.
/// Around a node whose planes do not meet as a rounded edge (enh_node_on_planes()), the points keep
/// their positions and normals as in the maintain region: a fit that sees two edges, or a curved
/// side, has no corner to restore.
inline void enh_targets(std::vector<Enh_node>& nodes, const Enh_items& items, const std::vector<Enh_node_planes>& planes,
                        const Enh_settings& s, std::vector<Enh_target>& targets)
{
  const bool onto_planes =
    s.mode == Enhancement_mode::CAD || (s.mode == Enhancement_mode::SHARPEN && s.automatic_amplitude);
  // per node, in the modes that move it onto its planes: its target, whether the planes meet as a
  // rounded edge, and the largest move of its points
  std::vector<Dpoint> node_target(nodes.size());
  std::vector<char> consistent(nodes.size(), 1);
  std::vector<double> reach(nodes.size(), std::numeric_limits<double>::infinity());
  if (onto_planes)
    for (std::size_t a = 0; a < nodes.size(); ++a) {
      reach[a] = enh_corner_reach(nodes[a], planes[a], s);
      bool ok = true;
      node_target[a] = enh_node_on_planes(nodes[a], planes[a], s, reach[a], ok);
      consistent[a] = ok ? 1 : 0;
    }
  std::size_t enhanced = 0;
  for (const Enh_item& it : items.info) enhanced += it.region == Enh_region::ENHANCE;
  targets.assign(enhanced, Enh_target());
  std::size_t e = 0;
  for (std::size_t i = 0; i < items.pts.size(); ++i) {
    const Enh_item& it = items.info[i];
    if (it.region != Enh_region::ENHANCE) continue;
    Enh_node& nd = nodes[it.node];
    const Enh_node_planes& pl = planes[it.node];
    Enh_target& tg = targets[e++];
    const Dvector z = nd.n;
    const Dpoint& p = items.pts[i];
    tg.reach = reach[it.node];
    if (it.is_node) {
      tg.w_pos = 1.;
      tg.n = items.nrm[i];
      tg.normal_rows = s.mode == Enhancement_mode::CONFORMAL;
      if (onto_planes) {
        tg.p = consistent[it.node] ? node_target[it.node] : p;
        nd.amplitude = std::sqrt(CGAL::squared_distance(p, tg.p));
      } else {
        tg.p = p + double(nd.type) * nd.amplitude * z;
      }
      continue;
    }
    const Enh_plane& own = pl.side[it.side > 0 ? 1 : 0];
    const bool use_plane = own.valid && consistent[it.node];
    tg.p = p;
    tg.w_pos = s.anchor;
    tg.n = items.nrm[i];
    if (s.mode == Enhancement_mode::SHARPEN && use_plane) {
      const double w = nd.enhance_radius > 0. ? (std::max)(0., (std::min)(1., 1. - it.distance / nd.enhance_radius)) : 0.;
      const Dvector m = (own.m * items.nrm[i] >= 0. ? 1. : -1.) * own.m;
      const Dvector b = w * m + (1. - w) * items.nrm[i];
      const double l = std::sqrt(b.squared_length());
      if (l > 1e-12) tg.n = b / l;
    } else if (s.mode == Enhancement_mode::CAD && use_plane) {
      tg.p = enh_onto_plane(p, z, own, s.free_3d);
      tg.w_pos = 1.;
      tg.n = (own.m * items.nrm[i] >= 0. ? 1. : -1.) * own.m;
    }
  }
}

} // namespace internal
} // namespace Ridge_valley_3
} // namespace CGAL

#endif // CGAL_RIDGE_VALLEY_3_INTERNAL_ENHANCEMENT_TARGETS_H
