// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A CAD mesh blurred by a Gaussian over its surface, as ground truth for irregular samples: the
// blurred surface, its exact normals and its crest lines. Independent of the package (CGAL's kd-tree
// and the mesh only), so that the truth never depends on the code under test.
//
// The blurred surface is the image of the mesh under the map
//   B(x) = int_S y G(x - y) dA(y) / int_S G(x - y) dA(y),   G(d) = exp(-|d|^2 / (2 sigma^2)),
// restricted to the faces whose normal is within 120 degrees of the face of x (opposite sides of a thin
// part must not merge). The integral is a quadrature: every face cut into congruent sub-triangles of
// edge at most sigma / 4, each weighted by its area at its centroid (G varies by a few percent over
// one). B leaves a plane's points on the plane and rounds a sharp edge over about 2 sigma; its
// differential is dB = C / sigma^2 with C the G-weighted covariance of the y, so the normal of the
// blurred surface at B(x) is dB t1 x dB t2 for the face's tangents t1, t2: exact up to the quadrature.
// The crest line of a blurred sharp edge is the image of the edge (B keeps the symmetry plane of the
// two faces; near corners and other edges that holds approximately).

#ifndef RV3_TOOL_BLURRED_SURFACE_H
#define RV3_TOOL_BLURRED_SURFACE_H

#include <rv3_tool/blurred_mesh_sample.h>

#include <CGAL/Random.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace rv3_tool {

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

/// The Gaussian blur B of a mesh surface (see the header comment).
class Gaussian_blur
{
  typedef blurred_mesh_internal::Point Point;
  const Reference_mesh& m_mesh;
  double m_sigma;
  std::vector<Point> m_nodes;          // quadrature nodes
  std::vector<double> m_weights;       // their areas
  std::vector<std::size_t> m_node_face;
  std::unique_ptr<blurred_mesh_internal::Index_tree> m_tree;

public:
  Gaussian_blur(const Reference_mesh& mesh, double sigma) : m_mesh(mesh), m_sigma(sigma)
  {
    const double max_edge = sigma / 4.;
    for (std::size_t f = 0; f < mesh.number_of_faces(); ++f) {
      const auto& tri = mesh.faces()[f];
      const Vec3 a = mesh.vertex(tri[0]), b = mesh.vertex(tri[1]), c = mesh.vertex(tri[2]);
      auto length = [](const Vec3& u, const Vec3& v) {
        return std::sqrt((u[0] - v[0]) * (u[0] - v[0]) + (u[1] - v[1]) * (u[1] - v[1]) + (u[2] - v[2]) * (u[2] - v[2]));
      };
      const double longest = (std::max)((std::max)(length(a, b), length(b, c)), length(c, a));
      const int k = (std::max)(1, int(std::ceil(longest / max_edge)));  // k^2 sub-triangles
      const double w = mesh.face_area(f) / double(k * k);
      // sub-triangles of the barycentric grid: (i, j) upward with centroid (i + 1/3, j + 1/3) / k, and
      // (i, j) downward with centroid (i + 2/3, j + 2/3) / k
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
    m_tree.reset(new blurred_mesh_internal::Index_tree(m_nodes));
  }

  double sigma() const { return m_sigma; }

  /// B(x) for x on face `face`, and the unit normal of the blurred surface there (oriented like the face)
  void map(const Vec3& x, std::size_t face, Vec3& image, Vec3& normal) const
  {
    thread_local std::vector<std::size_t> found;
    const Point q = blurred_mesh_internal::to_point(x);
    m_tree->in_radius(q, 4. * m_sigma, found);
    const Vec3 nf = m_mesh.face_normal(face);
    double W = 0., m[3] = {0., 0., 0.}, S[3][3] = {{0., 0., 0.}, {0., 0., 0.}, {0., 0., 0.}};
    for (std::size_t j : found) {
      const Vec3 nj = m_mesh.face_normal(m_node_face[j]);
      if (nj[0] * nf[0] + nj[1] * nf[1] + nj[2] * nf[2] < -0.5) continue;
      const double d2 = CGAL::squared_distance(q, m_nodes[j]);
      const double w = m_weights[j] * std::exp(-d2 / (2. * m_sigma * m_sigma));
      const double y[3] = {m_nodes[j].x() - x[0], m_nodes[j].y() - x[1], m_nodes[j].z() - x[2]};  // relative: precision
      W += w;
      for (int a = 0; a < 3; ++a) {
        m[a] += w * y[a];
        for (int b = 0; b < 3; ++b) S[a][b] += w * y[a] * y[b];
      }
    }
    if (!(W > 0.)) { image = x; normal = nf; return; }
    double mean[3], C[3][3];
    for (int a = 0; a < 3; ++a) mean[a] = m[a] / W;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) C[a][b] = S[a][b] / W - mean[a] * mean[b];
    for (int a = 0; a < 3; ++a) image[a] = x[a] + mean[a];
    // tangents of the face, their images under dB = C / sigma^2 (the factor does not change the normal)
    double t1[3] = {std::abs(nf[0]) < 0.6 ? 0. : nf[2], std::abs(nf[0]) < 0.6 ? -nf[2] : 0., std::abs(nf[0]) < 0.6 ? nf[1] : -nf[0]};
    const double l1 = std::sqrt(t1[0] * t1[0] + t1[1] * t1[1] + t1[2] * t1[2]);
    for (double& c : t1) c /= l1;
    const double t2[3] = {nf[1] * t1[2] - nf[2] * t1[1], nf[2] * t1[0] - nf[0] * t1[2], nf[0] * t1[1] - nf[1] * t1[0]};
    double u[3] = {0., 0., 0.}, v[3] = {0., 0., 0.};
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) { u[a] += C[a][b] * t1[b]; v[a] += C[a][b] * t2[b]; }
    double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    const double ln = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    const double sign = n[0] * nf[0] + n[1] * nf[1] + n[2] * nf[2] < 0. ? -1. : 1.;
    for (int a = 0; a < 3; ++a) normal[a] = ln > 0. ? sign * n[a] / ln : nf[a];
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
  The images under `blur` of the sharp edges of the mesh, one polyline per sharp edge, sampled every
  `step` along the edge (each sample mapped on the first face of its edge: on the edge both faces give
  the same image). Edges are not chained here: the scoring needs samples, not topology.
*/
inline std::vector<Crest_line> blurred_crest_lines(const Reference_mesh& mesh, const Gaussian_blur& blur, double step)
{
  std::vector<Crest_line> out;
  for (const Sharp_edge& e : mesh.sharp_edges()) {
    Crest_line line;
    line.ridge = e.convex;
    line.chain = e.chain;
    const double len = std::sqrt((e.pb[0] - e.pa[0]) * (e.pb[0] - e.pa[0]) + (e.pb[1] - e.pa[1]) * (e.pb[1] - e.pa[1]) +
                                 (e.pb[2] - e.pa[2]) * (e.pb[2] - e.pa[2]));
    const int m = (std::max)(1, int(std::ceil(len / step)));
    for (int i = 0; i <= m; ++i) {
      const double t = double(i) / m;
      Vec3 x, image, normal;
      for (int c = 0; c < 3; ++c) x[c] = (1. - t) * e.pa[c] + t * e.pb[c];
      blur.map(x, e.f0, image, normal);
      line.points.push_back(image);
    }
    out.push_back(line);
  }
  return out;
}

} // namespace rv3_tool

#endif // RV3_TOOL_BLURRED_SURFACE_H
