// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Detection quality benchmark (bench_detection_quality): test cases with their true ridge and valley
// lines, and the scoring shared by every method. No CGAL algorithm here, only plain geometry, so the
// truth and the scores never depend on the code under test.

#ifndef RIDGE_VALLEY_3_DETECTION_QUALITY_H
#define RIDGE_VALLEY_3_DETECTION_QUALITY_H

#include "bench_surfaces.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

namespace quality {

enum { VALLEY = -1, ANY_TYPE = 0, RIDGE = 1 };

typedef std::array<double, 3> P3;

/// A true feature line: a polyline and its type (RIDGE or VALLEY).
struct Line
{
  std::vector<P3> pts;
  int type = RIDGE;
  int chain = -1;  // of a mesh case: the chain of sharp edges between corners it belongs to
};

/// A detected point: position and type (RIDGE, VALLEY, or ANY_TYPE for a type-blind method).
struct Detection
{
  P3 p;
  int type = ANY_TYPE;
  int line = -1;  // for the samples of the true lines: index of their line
};

/// One test case: the clean samples (analytic normals), the true lines and the scoring settings.
struct Case
{
  std::string name;
  std::vector<bench::Sample> samples;
  int nx = 0, ny = 0;             // > 0: samples form an (nx + 1) x (ny + 1) parameter grid (height field)
  std::vector<Line> lines;
  bool open = false;              // height field: a band of `band` along the border of [x0, x1] x [y0, y1] is not scored
  double x0 = 0., x1 = 0., y0 = 0., y1 = 0.;
  double rho = 0.;                // average spacing of the clean samples (mean distance to the 6 nearest)
  double band = 0.;
  bool from_mesh = false;         // a mesh case (mesh_cases.h) rather than an analytic surface
  double blur = 0.;               // a mesh case: the blur, in rho (0: the sharp mesh, its face normals)
  // a mesh case: the weaker creases of the mesh (dihedral angle between 4 and 30 degrees, mostly the
  // facets of its tessellated curved faces, which the blur keeps as shallow crests): a detection within
  // `ignore_radius` of one and farther than rho from every true line is neither right nor wrong; also
  // the points of sharp edges whose crest vanished with a thin part in the blur (one-point lines)
  std::vector<Line> ignore;
  double ignore_radius = 0.;
  // a mesh case: the corners of its sharp-edge graph, where the blurred crests bend away from the
  // edges' bisectors and meet in a rounded cap: truth and detections within corner_radius are not scored
  std::vector<P3> corners;
  double corner_radius = 0.;
  // holes cut into the samples (cloud_defects.h): centres and radius; the truth within 3 rho of a hole
  // is not asked for, the detections there are scored
  std::vector<P3> holes;
  double hole_radius = 0.;
  std::vector<Detection> truth;   // the lines sampled every rho/4, border band removed (for recall)
};

inline double dist2(const P3& a, const P3& b)
{
  const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return dx * dx + dy * dy + dz * dz;
}

inline double segment_distance(const P3& q, const P3& a, const P3& b)
{
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double l2 = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
  double t = l2 > 0. ? ((q[0] - a[0]) * u[0] + (q[1] - a[1]) * u[1] + (q[2] - a[2]) * u[2]) / l2 : 0.;
  t = (std::max)(0., (std::min)(1., t));
  const P3 c = {a[0] + t * u[0], a[1] + t * u[1], a[2] + t * u[2]};
  return std::sqrt(dist2(q, c));
}

inline double line_distance(const P3& q, const Line& l)
{
  double d = l.pts.size() == 1 ? std::sqrt(dist2(q, l.pts[0])) : std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < l.pts.size(); ++k) d = (std::min)(d, segment_distance(q, l.pts[k], l.pts[k + 1]));
  return d;
}

inline bool near_corner(const Case& c, const P3& p)
{
  for (const P3& q : c.corners)
    if (dist2(p, q) <= c.corner_radius * c.corner_radius) return true;
  return false;
}

/// outside the scored region: in the border band of an open case, or near a corner of a mesh case
inline bool in_band(const Case& c, const P3& p)
{
  return (c.open && (p[0] < c.x0 + c.band || p[0] > c.x1 - c.band || p[1] < c.y0 + c.band || p[1] > c.y1 - c.band)) ||
         near_corner(c, p);
}

/// within `margin` of a hole's rim?
inline bool near_hole(const Case& c, const P3& p, double margin)
{
  const double r = c.hole_radius + margin;
  for (const P3& h : c.holes)
    if (dist2(p, h) <= r * r) return true;
  return false;
}

/// Samples the true lines every rho/4 (recall reference), dropping the border band and the holes' surround.
inline void prepare_truth(Case& c)
{
  c.truth.clear();
  const double step = c.rho / 4.;
  for (std::size_t li = 0; li < c.lines.size(); ++li)
    for (std::size_t k = 0, n = c.lines[li].pts.size(); k + 1 < n; ++k) {
      const Line& l = c.lines[li];
      const double len = std::sqrt(dist2(l.pts[k], l.pts[k + 1]));
      const int m = (std::max)(1, int(std::ceil(len / step)));
      for (int i = 0; i < m || (i == m && k + 2 == l.pts.size()); ++i) {
        const double t = double(i) / m;
        Detection d;
        for (int a = 0; a < 3; ++a) d.p[std::size_t(a)] = (1. - t) * l.pts[k][std::size_t(a)] + t * l.pts[k + 1][std::size_t(a)];
        d.type = l.type;
        d.line = int(li);
        if (!in_band(c, d.p) && !near_hole(c, d.p, 3. * c.rho)) c.truth.push_back(d);
      }
    }
}

/// Bins points by cells of size h, for "is there a point within h" queries.
class Grid_hash
{
public:
  Grid_hash(const std::vector<Detection>& pts, double h) : pts_(pts), h_(h)
  {
    for (std::size_t i = 0; i < pts.size(); ++i) cells_[key(cell(pts[i].p, 0), cell(pts[i].p, 1), cell(pts[i].p, 2))].push_back(i);
  }
  /// is there a point of type `type` (any type if ANY_TYPE, or if the point's type is ANY_TYPE) within h of q?
  bool any_within(const P3& q, int type) const
  {
    const long cx = cell(q, 0), cy = cell(q, 1), cz = cell(q, 2);
    for (long i = cx - 1; i <= cx + 1; ++i)
      for (long j = cy - 1; j <= cy + 1; ++j)
        for (long k = cz - 1; k <= cz + 1; ++k) {
          const auto it = cells_.find(key(i, j, k));
          if (it == cells_.end()) continue;
          for (std::size_t idx : it->second) {
            const Detection& d = pts_[idx];
            if (type != ANY_TYPE && d.type != ANY_TYPE && d.type != type) continue;
            if (dist2(d.p, q) <= h_ * h_) return true;
          }
        }
    return false;
  }

private:
  long cell(const P3& p, int a) const { return long(std::floor(p[std::size_t(a)] / h_)); }
  static std::uint64_t key(long i, long j, long k)
  {
    return (std::uint64_t(i + (1L << 20)) << 42) ^ (std::uint64_t(j + (1L << 20)) << 21) ^ std::uint64_t(k + (1L << 20));
  }
  const std::vector<Detection>& pts_;
  double h_;
  std::unordered_map<std::uint64_t, std::vector<std::size_t> > cells_;
};

struct Score
{
  std::size_t detected = 0;  // all detected points
  std::size_t scored = 0;    // outside the border band
  double precision = 0., recall = 0., f1 = 0., mean_distance = 0.;  // mean distance in rho
};

/*
  precision: fraction of the scored detections within rho of a true line of their type (of any line if
  the detection or `typed` is type-blind); recall: fraction of the true-line samples (every rho/4, outside
  the band) with a detection of their type within rho; mean distance: mean over the scored detections
  of the distance to the nearest true line of any type, in rho.
*/
/// is `p` within the ignore radius of a weak crease of `c` (see Case::ignore)?
inline bool near_ignored(const Case& c, const P3& p)
{
  for (const Line& l : c.ignore)
    if (line_distance(p, l) <= c.ignore_radius) return true;
  return false;
}

/// score() of the detections and the truth samples within a region (`inside(p)`) only
template <typename Inside>
Score score_in(const Case& c, const std::vector<Detection>& det, bool typed, Inside inside)
{
  Score s;
  s.detected = det.size();
  std::vector<Detection> kept;
  std::size_t good = 0;
  double sum = 0.;
  for (const Detection& d : det) {
    if (in_band(c, d.p) || !inside(d.p)) continue;
    double nearest = std::numeric_limits<double>::infinity(), nearest_typed = nearest;
    for (const Line& l : c.lines) {
      const double e = line_distance(d.p, l);
      nearest = (std::min)(nearest, e);
      if (!typed || d.type == ANY_TYPE || d.type == l.type) nearest_typed = (std::min)(nearest_typed, e);
    }
    if (nearest_typed > c.rho && near_ignored(c, d.p)) continue;
    kept.push_back(d);
    if (!typed) kept.back().type = ANY_TYPE;
    sum += nearest;
    if (nearest_typed <= c.rho) ++good;
  }
  s.scored = kept.size();
  s.precision = kept.empty() ? 0. : double(good) / double(kept.size());
  s.mean_distance = kept.empty() ? 0. : sum / double(kept.size()) / c.rho;
  const Grid_hash hash(kept, c.rho);
  std::size_t covered = 0, asked = 0;
  for (const Detection& t : c.truth) {
    if (!inside(t.p)) continue;
    ++asked;
    if (hash.any_within(t.p, typed ? t.type : ANY_TYPE)) ++covered;
  }
  s.recall = asked == 0 ? 0. : double(covered) / double(asked);
  s.f1 = s.precision + s.recall > 0. ? 2. * s.precision * s.recall / (s.precision + s.recall) : 0.;
  return s;
}

inline Score score(const Case& c, const std::vector<Detection>& det, bool typed)
{
  return score_in(c, det, typed, [](const P3&) { return true; });
}

/// Recall of each true line separately (same rule as score(), typed).
inline std::vector<double> recall_per_line(const Case& c, const std::vector<Detection>& det)
{
  std::vector<Detection> kept;
  for (const Detection& d : det)
    if (!in_band(c, d.p)) kept.push_back(d);
  const Grid_hash hash(kept, c.rho);
  std::vector<double> covered(c.lines.size(), 0.), total(c.lines.size(), 0.);
  for (const Detection& t : c.truth) {
    total[std::size_t(t.line)] += 1.;
    if (hash.any_within(t.p, t.type)) covered[std::size_t(t.line)] += 1.;
  }
  for (std::size_t i = 0; i < covered.size(); ++i) covered[i] = total[i] > 0. ? covered[i] / total[i] : 0.;
  return covered;
}

/// Scores of polylines against the true lines: the polylines sampled every rho/4 are scored as detections
/// (precision, recall, F1 as in score()); each polyline is assigned to the chain of the true line nearest
/// to most of its samples (within rho); fragments are the polylines beyond the first of each chain.
struct Line_score
{
  Score s;
  std::size_t lines = 0, chains = 0, matched_chains = 0, fragments = 0, unmatched = 0;
};

inline Line_score score_lines(const Case& c, const std::vector<Line>& polylines)
{
  Line_score out;
  out.lines = polylines.size();
  std::vector<Detection> det;
  std::map<int, std::size_t> per_chain;
  for (const Line& l : c.lines) per_chain[l.chain] = 0;
  out.chains = per_chain.size();
  for (const Line& pl : polylines) {
    Case one;
    one.lines = {pl};
    one.rho = c.rho;
    prepare_truth(one);  // the polyline's samples every rho/4
    std::map<int, std::size_t> votes;
    for (Detection d : one.truth) {
      det.push_back(d);
      double best = c.rho;
      int chain = -2;
      for (const Line& l : c.lines) {
        if (l.type != pl.type) continue;
        const double e = line_distance(d.p, l);
        if (e <= best) { best = e; chain = l.chain; }
      }
      ++votes[chain];
    }
    int chain = -2;
    std::size_t most = 0;
    for (const auto& v : votes) if (v.second > most) { most = v.second; chain = v.first; }
    if (chain == -2) ++out.unmatched;
    else ++per_chain[chain];
  }
  for (const auto& pc : per_chain) {
    out.matched_chains += pc.second > 0;
    out.fragments += pc.second > 1 ? pc.second - 1 : 0;
  }
  out.s = score(c, det, true);
  return out;
}

/// One result line: a method (with a threshold, or "-") on one case at one noise level.
struct Row
{
  std::string surface, noise, method, threshold;
  Score s;
  double seconds = 0.;
  std::string note;  // e.g. the absolute threshold value
};

inline void print_header()
{
  std::printf("# quality, surface, noise, method, threshold, detected, scored, precision, recall, f1, mean_dist_rho, seconds, note\n");
}

inline void print_row(const Row& r)
{
  std::printf("quality, %s, %s, %s, %s, %zu, %zu, %.4f, %.4f, %.4f, %.3f, %.2f, %s\n", r.surface.c_str(), r.noise.c_str(),
              r.method.c_str(), r.threshold.c_str(), r.s.detected, r.s.scored, r.s.precision, r.s.recall, r.s.f1,
              r.s.mean_distance, r.seconds, r.note.c_str());
  std::fflush(stdout);
}

/// Value at quantile q (0..1) of `v` (copied, partially sorted).
inline double quantile(std::vector<double> v, double q)
{
  if (v.empty()) return 0.;
  const std::size_t k = std::min(v.size() - 1, std::size_t(q * double(v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
  return v[k];
}

/// The noisy or clean cloud a method sees: positions (moved along the analytic normal) and the analytic
/// normals of the clean surface at the source points.
struct Cloud
{
  std::vector<bench::Sample> samples;
  std::string noise;  // "clean" or "0.2rho"
};

} // namespace quality

#endif // RIDGE_VALLEY_3_DETECTION_QUALITY_H
