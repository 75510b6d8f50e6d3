// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A CAD mesh blurred by a Gaussian, as ground truth for irregular samples: a smooth surface, its exact
// normals and its crest lines. Independent of the package (CGAL's kd-tree and the mesh only), so that
// the truth never depends on the code under test.
//
// The blurred surface is the level set 1/2 of the solid's indicator function convolved with the 3D
// Gaussian of standard deviation sigma, Phi(x) = int_V G(y - x) dy (a closed, consistently oriented
// mesh bounds V). Phi is smooth, so the level set is a smooth surface: a plane stays a plane, a sharp
// edge becomes a rounding of width about 2 sigma whose curvature across is a single bell (no overshoot,
// no flat spot: measured on the 2D corner), a curved face moves inward by about sigma^2 times its mean
// curvature, a tessellated curved face keeps shallow crests along its facets' edges, and parts thinner
// than about 1.35 sigma vanish. (Smoothing maps applied to the mesh's points, such as the weighted
// centroid of their neighbourhood, keep a crease at every edge, only less sharp; the weighted mean of
// the faces' planes rounds an edge by a bulge with a valley beside it.)
// Both Phi and its gradient are surface integrals, computed by quadrature on nodes y_j of the mesh
// (every face cut into congruent sub-triangles of edge at most sigma / 2, of area A_j and face normal n_j):
//   grad Phi(x) = -sum_j G(y_j - x) n_j A_j                     (divergence theorem on grad G),
//   Phi(x) = sum_j E(a . (y_j - x)) g2(y_j - x) (a . n_j) A_j    (the same on the field a E g2),
// with a the coordinate axis closest to the local normal, E the cumulative 1D normal distribution minus
// 1/2 along a and g2 the 2D Gaussian across a: the second sum runs over the nodes of the box of
// half-width 5 sigma around the axis line through x, over the whole mesh (far crossings add +-1/2).
// A sample of the mesh is moved to the level set by Newton steps along grad Phi, whose direction is
// (minus) the exact normal there. The crest line of a sharp edge is the curvature maximum of the level
// set's cross-section in the plane orthogonal to the edge nearest to the edge, within 2 sigma of it
// (Gaussian_blur::crest_across).

#ifndef RV3_SAMPLES_BLURRED_SURFACE_H
#define RV3_SAMPLES_BLURRED_SURFACE_H

#include <rv3_samples/blurred_mesh_sample.h>
#include <rv3_samples/scan_lines.h>

#include <CGAL/Random.h>
#include <CGAL/for_each.h>
#include <CGAL/tags.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <numeric>
#include <vector>

namespace rv3_samples {

/// a point on the mesh: its position and the face it lies on
struct Surface_point
{
  Vec3 p{{0., 0., 0.}};
  std::size_t face = 0;
};

/// `n` points drawn uniformly at random by area over the faces of `mesh` (CGAL::Random(seed))
inline std::vector<Surface_point> area_uniform_sample(const Reference_mesh& mesh, std::size_t n, unsigned int seed)
{
  const std::size_t F = mesh.number_of_faces();
  std::vector<double> cumulative(F);
  double total = 0.;
  for (std::size_t f = 0; f < F; ++f) cumulative[f] = (total += mesh.face_area(f));
  CGAL::Random rnd(seed);
  std::vector<Surface_point> out(n);
  for (Surface_point& s : out) {
    const double t = rnd.get_double(0., total);
    s.face = std::size_t(std::upper_bound(cumulative.begin(), cumulative.end(), t) - cumulative.begin());
    if (s.face >= F) s.face = F - 1;
    double a = rnd.get_double(), b = rnd.get_double();
    if (a + b > 1.) { a = 1. - a; b = 1. - b; }
    const auto& tri = mesh.faces()[s.face];
    const Vec3 p0 = mesh.vertex(tri[0]), p1 = mesh.vertex(tri[1]), p2 = mesh.vertex(tri[2]);
    for (int c = 0; c < 3; ++c) s.p[c] = p0[c] + a * (p1[c] - p0[c]) + b * (p2[c] - p0[c]);
  }
  return out;
}

/// the mean distance of a point of `p` to its 6 nearest others (the package's definition of rho)
inline double mean_spacing(const std::vector<Vec3>& p)
{
  std::vector<blurred_mesh_internal::Point> pts;
  for (const Vec3& v : p) pts.push_back(blurred_mesh_internal::to_point(v));
  const blurred_mesh_internal::Index_tree tree(pts);
  std::vector<double> dist;
  double sum = 0.;
  for (const auto& q : pts) {
    tree.k_nearest(q, 7, dist);
    for (double d : dist) sum += d;  // the point itself adds 0
  }
  return sum / (6. * double(pts.size()));
}

/// The blurred surface of a mesh (see the header comment).
class Gaussian_blur
{
  typedef blurred_mesh_internal::Point Point;
  const Reference_mesh& m_mesh;
  double m_sigma;
  std::vector<Point> m_nodes;          // quadrature nodes
  std::vector<double> m_weights;       // their areas
  std::vector<std::size_t> m_node_face;
  double m_lo[3], m_hi[3];             // bounding box of the nodes
  std::unique_ptr<blurred_mesh_internal::Index_tree> m_tree;

  static double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
  // the sums stop at 5 sigma: a node entering them changes Phi by at most e^-12.5 of its share (~1e-8),
  // well below the tolerance of the Newton steps on Phi - 1/2 (1e-6, a position error of ~3e-6 sigma)
  static constexpr double cutoff = 5.;
  static constexpr double tolerance = 1e-6;

public:
  Gaussian_blur(const Reference_mesh& mesh, double sigma) : m_mesh(mesh), m_sigma(sigma)
  {
    const double max_edge = sigma / 2.;
    for (std::size_t f = 0; f < mesh.number_of_faces(); ++f) {
      const auto& tri = mesh.faces()[f];
      const Vec3 a = mesh.vertex(tri[0]), b = mesh.vertex(tri[1]), c = mesh.vertex(tri[2]);
      auto length = [](const Vec3& u, const Vec3& v) {
        return std::sqrt((u[0] - v[0]) * (u[0] - v[0]) + (u[1] - v[1]) * (u[1] - v[1]) + (u[2] - v[2]) * (u[2] - v[2]));
      };
      const double longest = (std::max)((std::max)(length(a, b), length(b, c)), length(c, a));
      const int k = (std::max)(1, int(std::ceil(longest / max_edge)));  // k^2 sub-triangles
      const double w = mesh.face_area(f) / double(k * k);
      // the sub-triangles of the barycentric grid, by their centroids: upward (i + 1/3, j + 1/3) / k,
      // downward (i + 2/3, j + 2/3) / k
      for (int i = 0; i < k; ++i)
        for (int j = 0; i + j < k; ++j)
          for (int down = 0; down < 2; ++down) {
            if (down && i + j + 2 > k) continue;
            const double s = (i + (down ? 2. : 1.) / 3.) / k, t = (j + (down ? 2. : 1.) / 3.) / k;
            m_nodes.push_back(Point(a[0] + s * (b[0] - a[0]) + t * (c[0] - a[0]), a[1] + s * (b[1] - a[1]) + t * (c[1] - a[1]),
                                    a[2] + s * (b[2] - a[2]) + t * (c[2] - a[2])));
            m_weights.push_back(w);
            m_node_face.push_back(f);
          }
    }
    for (int a = 0; a < 3; ++a) { m_lo[a] = std::numeric_limits<double>::infinity(); m_hi[a] = -m_lo[a]; }
    for (const Point& p : m_nodes)
      for (int a = 0; a < 3; ++a) { m_lo[a] = (std::min)(m_lo[a], p[a]); m_hi[a] = (std::max)(m_hi[a], p[a]); }
    m_tree.reset(new blurred_mesh_internal::Index_tree(m_nodes));
  }

  double sigma() const { return m_sigma; }

  /// grad Phi at `x` (local: the nodes within 5 sigma)
  Vec3 gradient(const Vec3& x) const
  {
    thread_local std::vector<std::size_t> found;
    m_tree->in_radius(blurred_mesh_internal::to_point(x), cutoff * m_sigma, found);
    const double norm = 1. / std::pow(2. * CGAL_PI * m_sigma * m_sigma, 1.5);
    Vec3 g{{0., 0., 0.}};
    for (std::size_t j : found) {
      const double r2 = CGAL::squared_distance(blurred_mesh_internal::to_point(x), m_nodes[j]);
      const double w = m_weights[j] * norm * std::exp(-0.5 * r2 / (m_sigma * m_sigma));
      const Vec3 n = m_mesh.face_normal(m_node_face[j]);
      for (int a = 0; a < 3; ++a) g[a] -= w * n[a];
    }
    return g;
  }

  /// Phi at `x`, with the axis `axis` (0, 1, 2) of the integration; best taken along the normal
  double value(const Vec3& x, int axis) const
  {
    thread_local std::vector<std::size_t> found;
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    double lo[3], hi[3];
    lo[axis] = m_lo[axis] - 1.; hi[axis] = m_hi[axis] + 1.;
    lo[u] = x[u] - cutoff * m_sigma; hi[u] = x[u] + cutoff * m_sigma;
    lo[v] = x[v] - cutoff * m_sigma; hi[v] = x[v] + cutoff * m_sigma;
    m_tree->in_box(Point(lo[0], lo[1], lo[2]), Point(hi[0], hi[1], hi[2]), found);
    const double s2 = m_sigma * m_sigma, norm2 = 1. / (2. * CGAL_PI * s2);
    double phi = 0.;
    for (std::size_t j : found) {
      const Vec3 n = m_mesh.face_normal(m_node_face[j]);
      if (n[axis] == 0.) continue;
      const double r[3] = {m_nodes[j].x() - x[0], m_nodes[j].y() - x[1], m_nodes[j].z() - x[2]};
      const double g2 = norm2 * std::exp(-0.5 * (r[u] * r[u] + r[v] * r[v]) / s2);
      const double E = 0.5 * std::erf(r[axis] / (m_sigma * std::sqrt(2.)));
      phi += E * g2 * n[axis] * m_weights[j];
    }
    // the field a (E + 1/2) g2 has the same flux through a closed surface as a E g2: Phi = 1 deep inside
    return phi;
  }

  static int axis_of(const Vec3& n)
  {
    int a = 0;
    for (int k = 1; k < 3; ++k) if (std::abs(n[k]) > std::abs(n[a])) a = k;
    return a;
  }

  /// the point of the blurred surface reached from `x` by Newton steps along grad Phi, and the unit
  /// outward normal there; false if the steps do not converge (the part vanished in the blur)
  bool project(const Vec3& x, Vec3& image, Vec3& normal) const
  {
    image = x;
    for (int it = 0; it < 30; ++it) {
      const Vec3 g = gradient(image);
      const double g2 = dot(g, g);
      if (!(g2 > 0.)) return false;
      const double excess = value(image, axis_of(g)) - 0.5;
      double step = excess / g2;
      const double limit = m_sigma / std::sqrt(g2);  // at most sigma per step
      if (std::abs(step) > limit) step = step > 0. ? limit : -limit;
      for (int a = 0; a < 3; ++a) image[a] -= step * g[a];
      if (std::abs(excess) < tolerance) {
        const double l = std::sqrt(g2);
        for (int a = 0; a < 3; ++a) normal[a] = -g[a] / l;
        return true;
      }
    }
    return false;
  }

  /// the point of the level set on the line through `x` along unit `direction` near x: Newton steps
  /// (at most sigma each), or, when they do not converge, the sign change of Phi - 1/2 nearest to x
  /// within 6 sigma (samples every sigma / 2) refined by bisection
  bool level_along(const Vec3& x, const Vec3& direction, Vec3& image) const
  {
    const int axis = axis_of(direction);
    auto point = [&](double t) { return Vec3{{x[0] + t * direction[0], x[1] + t * direction[1], x[2] + t * direction[2]}}; };
    auto excess = [&](double t) { return value(point(t), axis) - 0.5; };
    double t = 0.;
    for (int it = 0; it < 12; ++it) {
      const Vec3 q = point(t);
      const double e = value(q, axis) - 0.5;
      if (std::abs(e) < tolerance) { image = q; return true; }
      const double slope = dot(gradient(q), direction);
      if (!(std::abs(slope) > 1e-12)) break;
      double step = e / slope;
      if (std::abs(step) > m_sigma) step = step > 0. ? m_sigma : -m_sigma;
      t -= step;
    }
    // bracket: the sign change nearest to x, then bisection
    const double h = 0.5 * m_sigma;
    const double e0 = excess(0.);
    double a = 0., ea = e0, b = 0., last[2] = {e0, e0};
    bool found = false;
    for (int k = 1; k <= 12 && !found; ++k)
      for (int side = 0; side < 2 && !found; ++side) {
        const double outer = (side ? 1. : -1.) * k * h, eo = excess(outer);
        if ((last[side] < 0.) != (eo < 0.)) { a = outer - (side ? h : -h); ea = last[side]; b = outer; found = true; }
        last[side] = eo;
      }
    if (!found) return false;
    for (int it = 0; it < 60; ++it) {
      const double m = 0.5 * (a + b), em = excess(m);
      if (std::abs(em) < tolerance) { image = point(m); return true; }
      if ((em < 0.) == (ea < 0.)) { a = m; ea = em; } else { b = m; }
    }
    image = point(0.5 * (a + b));
    return true;
  }

  /*
    The crest of the level set across an edge: in the plane through `x` spanned by unit `along_normal`
    (the edge's bisector) and unit `across` (orthogonal to the edge), the level set is the curve of the
    points reached from x + t across along `along_normal`; its curvature d(theta)/ds, theta the angle of
    the normal in that plane, is sampled every sigma / 4 for |t| <= 3 sigma, and the maximum of its
    magnitude nearest to x refined by a parabola through the three samples around it. Where the curve
    ends within 3 sigma (a thin part next to the edge vanished in the blur), the samples up to its end
    are used, if they reach 1.5 sigma on both sides. Returns false if the curve is broken nearer to x,
    or if the crest lies farther than 2 sigma from x.
  */
  bool crest_across(const Vec3& x, const Vec3& along_normal, const Vec3& across, Vec3& crest) const
  {
    const int m = 12, reach = 6;  // samples t = (k - m) sigma / 4, k = 0 .. 2m; at least k = m -+ reach
    std::vector<Vec3> q(2 * m + 1);
    std::vector<double> theta(2 * m + 1);
    auto sample = [&](int k) {
      const double t = (k - m) * m_sigma / 4.;
      const Vec3 start{{x[0] + t * across[0], x[1] + t * across[1], x[2] + t * across[2]}};
      if (!level_along(start, along_normal, q[std::size_t(k)])) return false;
      const Vec3 g = gradient(q[std::size_t(k)]);
      theta[std::size_t(k)] = std::atan2(-dot(g, across), -dot(g, along_normal));
      return true;
    };
    if (!sample(m)) return false;
    int lo = m, hi = m;
    while (lo > 0 && sample(lo - 1)) --lo;
    while (hi < 2 * m && sample(hi + 1)) ++hi;
    if (m - lo < reach || hi - m < reach) return false;
    // curvature between consecutive samples k, k + 1 (lo <= k < hi), at their midpoints
    std::vector<double> kappa(std::size_t(hi - lo));
    for (int k = lo; k < hi; ++k) {
      const Vec3& a = q[std::size_t(k)];
      const Vec3& b = q[std::size_t(k + 1)];
      const double ds = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
      if (!(ds > 0.)) return false;
      kappa[std::size_t(k - lo)] = std::abs(theta[std::size_t(k + 1)] - theta[std::size_t(k)]) / ds;
    }
    // the crest of this edge is the local maximum of the curvature nearest to the edge: where another
    // feature lies within 3 sigma (a narrow step, the next edge of a thin face), the largest maximum
    // can be that feature's, and taking it makes the line jump between the two crests from sample to
    // sample. Maxima below `floor` are numerical ripples of a flat stretch.
    const double floor = 0.05 / m_sigma;
    const double centre = double(m - lo) - 0.5;  // the index of the midpoint at t = 0
    std::size_t best = 0;
    for (std::size_t k = 1; k + 1 < kappa.size(); ++k) {
      if (!(kappa[k] >= kappa[k - 1] && kappa[k] > kappa[k + 1] && kappa[k] > floor)) continue;
      if (best == 0 || std::abs(double(k) - centre) < std::abs(double(best) - centre)) best = k;
    }
    if (best == 0) return false;
    const double y0 = kappa[best - 1], y1 = kappa[best], y2 = kappa[best + 1];
    const double den = y0 - 2. * y1 + y2;
    const double shift = den < 0. ? (std::max)(-0.5, (std::min)(0.5, 0.5 * (y0 - y2) / den)) : 0.;
    // the midpoint of samples lo + best and lo + best + 1 is at t = (lo + best + 0.5 - m) sigma / 4
    const double t = (double(lo) + double(best) + 0.5 + shift - m) * m_sigma / 4.;
    const Vec3 start{{x[0] + t * across[0], x[1] + t * across[1], x[2] + t * across[2]}};
    if (!level_along(start, along_normal, crest)) return false;
    // the blurred crest of an isolated edge lies 0.77 sigma from it at 90 degrees (the level 1/2 of
    // the product of two Gaussian integrals on the bisector) and within 2 sigma down to a wedge of
    // about 40 degrees: a crest farther away belongs to another feature (this edge's own vanished in
    // the blur, as around a hole narrower than the blur)
    const double dx = crest[0] - x[0], dy = crest[1] - x[1], dz = crest[2] - x[2];
    return dx * dx + dy * dy + dz * dz <= 4. * m_sigma * m_sigma;
  }
};

/// A crest line of the blurred surface: the image of a chain of sharp edges, sampled finely.
struct Crest_line
{
  std::vector<Vec3> points;
  bool ridge = true;      // convex edge (a ridge under outward normals) or concave (a valley)
  std::size_t chain = 0;  // the chain of sharp edges between corners (Sharp_edge::chain)
};

/*
  The crest lines of the blurred surface along the sharp edges of the mesh, one polyline per sharp
  edge, sampled every `step` along the edge: for each sample, the crest of the blurred surface in the
  plane orthogonal to the edge (Gaussian_blur::crest_across, around the edge's bisector: the mean of its
  two face normals). Edges are not chained here: the scoring needs samples, not topology. The edge
  points without a crest (thin parts vanished in the blur) go to `failed_samples`.
*/
inline std::vector<Crest_line> blurred_crest_lines(const Reference_mesh& mesh, const Gaussian_blur& blur, double step,
                                                   std::vector<Vec3>* failed_samples = nullptr)
{
  const std::vector<Sharp_edge>& edges = mesh.sharp_edges();
  std::vector<Crest_line> lines(edges.size());
  std::vector<std::vector<Vec3> > failures(edges.size());
  CGAL::for_each<CGAL::Parallel_if_available_tag>(CGAL::make_counting_range<std::size_t>(0, edges.size()), [&](std::size_t i) {
    const Sharp_edge& e = edges[i];
    Crest_line& line = lines[i];
    line.ridge = e.convex;
    line.chain = e.chain;
    const Vec3 n0 = mesh.face_normal(e.f0), n1 = mesh.face_normal(e.f1);
    Vec3 bisector{{n0[0] + n1[0], n0[1] + n1[1], n0[2] + n1[2]}};
    const double lb = std::sqrt(bisector[0] * bisector[0] + bisector[1] * bisector[1] + bisector[2] * bisector[2]);
    if (!(lb > 1e-9)) return true;  // a fin folded flat: no bisector
    for (double& c : bisector) c /= lb;
    const Vec3 d{{e.pb[0] - e.pa[0], e.pb[1] - e.pa[1], e.pb[2] - e.pa[2]}};
    Vec3 across{{d[1] * bisector[2] - d[2] * bisector[1], d[2] * bisector[0] - d[0] * bisector[2], d[0] * bisector[1] - d[1] * bisector[0]}};
    const double la = std::sqrt(across[0] * across[0] + across[1] * across[1] + across[2] * across[2]);
    if (!(la > 0.)) return true;
    for (double& c : across) c /= la;
    const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    const int m = (std::max)(1, int(std::ceil(len / step)));
    for (int k = 0; k <= m; ++k) {
      const double t = double(k) / m;
      Vec3 x, image;
      for (int c = 0; c < 3; ++c) x[c] = (1. - t) * e.pa[c] + t * e.pb[c];
      if (blur.crest_across(x, bisector, across, image)) line.points.push_back(image);
      else failures[i].push_back(x);
    }
    return true;
  });
  if (failed_samples)
    for (const std::vector<Vec3>& f : failures) failed_samples->insert(failed_samples->end(), f.begin(), f.end());
  std::vector<Crest_line> out;
  for (Crest_line& l : lines)
    if (l.points.size() >= 2) out.push_back(std::move(l));
  return out;
}

/// An area-uniform random sample of a mesh moved onto its blurred surface (random_blurred_sample()).
struct Random_blurred_sample
{
  std::vector<Vec3> points;          ///< on the blurred surface
  std::vector<Vec3> normals;         ///< its exact unit outward normals there
  std::vector<Vec3> face_normals;    ///< normal of the mesh face each sample was drawn on
  std::vector<Vec3> origins;         ///< where each sample was drawn on the mesh, before the projection
  double spacing = 0.;               ///< rho of the sample before blurring (mean_spacing())
  std::size_t left_out = 0;          ///< samples that did not reach the blurred surface
  std::unique_ptr<Gaussian_blur> blur;  ///< the blurred surface (it refers to the mesh)
};

/*
  `n` area-uniform random points of `mesh` (area_uniform_sample(), CGAL::Random(seed)), each moved to the
  blurred surface of Gaussian_blur(mesh, sigma = `blur_in_spacings` rho) by Gaussian_blur::project(), with
  the exact normal there; rho is the spacing of the sample before blurring. The samples of parts thinner
  than about 1.35 sigma have no blurred surface to go to: they are left out and counted. The result
  refers to `mesh`, which must outlive it.
*/
/// moves the samples `on_mesh` onto the blurred surface of Gaussian_blur(mesh, `sigma`), filling `out`
/// (out.spacing is left to the caller; `sigma` 0: they stay on the mesh, out.blur stays empty)
inline void project_on_blurred_surface(const Reference_mesh& mesh, const std::vector<Surface_point>& on_mesh,
                                       double sigma, Random_blurred_sample& out)
{
  const std::size_t n = on_mesh.size();
  if (!(sigma > 0.)) {  // no blur: the samples stay on the mesh, with its face normals
    for (const Surface_point& s : on_mesh) {
      out.points.push_back(s.p);
      out.normals.push_back(mesh.face_normal(s.face));
      out.face_normals.push_back(mesh.face_normal(s.face));
      out.origins.push_back(s.p);
    }
    return;
  }
  out.blur.reset(new Gaussian_blur(mesh, sigma));
  std::vector<Vec3> images(n), normals(n);
  std::vector<char> reached(n, 0);
  const Gaussian_blur& gb = *out.blur;
  CGAL::for_each<CGAL::Parallel_if_available_tag>(CGAL::make_counting_range<std::size_t>(0, n), [&](std::size_t i) {
    reached[i] = gb.project(on_mesh[i].p, images[i], normals[i]) ? 1 : 0;
    return true;
  });
  for (std::size_t i = 0; i < n; ++i) {
    if (!reached[i]) { ++out.left_out; continue; }
    out.points.push_back(images[i]);
    out.normals.push_back(normals[i]);
    out.face_normals.push_back(mesh.face_normal(on_mesh[i].face));
    out.origins.push_back(on_mesh[i].p);
  }
}

inline Random_blurred_sample random_blurred_sample(const Reference_mesh& mesh, std::size_t n, double blur_in_spacings,
                                                   unsigned int seed)
{
  const std::vector<Surface_point> on_mesh = area_uniform_sample(mesh, n, seed);
  std::vector<Vec3> positions;
  for (const Surface_point& s : on_mesh) positions.push_back(s.p);
  Random_blurred_sample out;
  out.spacing = mean_spacing(positions);
  project_on_blurred_surface(mesh, on_mesh, blur_in_spacings * out.spacing, out);
  return out;
}

/*
  A scan-line cloud of about `n` points of the blurred mesh (scan_lines.h): planes along
  oblique_scan_direction(), `gap_in_spacings` rho apart, with rho = sqrt(area / n) the spacing of n
  points spread evenly (out.spacing); the blur is `blur_in_spacings` of that rho. The points along a
  line are rho / gap_in_spacings apart on average, drawn from a dense area-uniform sample of the mesh
  (the planes keep those within half of that); only the kept ones are projected.
*/
inline Random_blurred_sample scan_line_blurred_sample(const Reference_mesh& mesh, std::size_t n, double gap_in_spacings,
                                                      double blur_in_spacings, unsigned int seed)
{
  const Scan_line_plan plan = plan_scan_lines(mesh.area(), n, gap_in_spacings);
  Random_blurred_sample out;
  out.spacing = plan.rho_even;
  const std::vector<Surface_point> dense = area_uniform_sample(mesh, plan.dense_points, seed);
  std::vector<Vec3> positions;
  for (const Surface_point& s : dense) positions.push_back(s.p);
  std::vector<Surface_point> kept;
  for (std::size_t i : scan_line_indices(positions, oblique_scan_direction(), plan.gap, plan.width)) kept.push_back(dense[i]);
  project_on_blurred_surface(mesh, kept, blur_in_spacings * out.spacing, out);
  return out;
}

} // namespace rv3_samples

#endif // RV3_SAMPLES_BLURRED_SURFACE_H
