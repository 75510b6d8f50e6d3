// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RIDGE_VALLEY_3_INTERNAL_MLS_SURFACE_H
#define CGAL_RIDGE_VALLEY_3_INTERNAL_MLS_SURFACE_H

#include <CGAL/Ridge_valley_3/internal/Jet.h>

#include <cmath>
#include <vector>

namespace CGAL {
namespace Ridge_valley_3 {
namespace internal {

/// A neighbourhood in local units: positions relative to the query point, divided by the
/// Gaussian width h, and unit normals oriented like the query point's normal.
struct Local_neighborhood
{
  std::vector<double> q;  // 3 per point
  std::vector<double> n;  // 3 per point
  std::size_t size() const { return q.size() / 3; }
  void clear() { q.clear(); n.clear(); }
  void add(const double* position, const double* normal)
  {
    q.insert(q.end(), position, position + 3);
    n.insert(n.end(), normal, normal + 3);
  }
};

/// theta(x) = exp(-|x - q|^2) with its gradient and Hessian (h = 1 in local units)
inline Jet gaussian_weight(const double* r)
{
  Jet t;
  const double s = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
  t.v = std::exp(-s);
  for (int i = 0; i < 3; ++i) t.d[i] = -2. * t.v * r[i];
  t.h[0] = t.v * (4. * r[0] * r[0] - 2.);
  t.h[1] = t.v * (4. * r[1] * r[1] - 2.);
  t.h[2] = t.v * (4. * r[2] * r[2] - 2.);
  t.h[3] = t.v * 4. * r[0] * r[1];
  t.h[4] = t.v * 4. * r[0] * r[2];
  t.h[5] = t.v * 4. * r[1] * r[2];
  return t;
}

/*
  The implicit MLS function of equation (1) (Amenta-Kil extremal surface, as used by Yang & Qian):
    n(x) = sum_i theta_i(x) n_i / |sum_i theta_i(x) n_i|
    e(y, n) = sum_i ((y - q_i).n)^2 theta(|y - q_i|)
    g(x) = n(x)^T de(y, n(x))/dy at y = x = sum_i theta_i (2 a_i - 2 a_i^3),  a_i = (x - q_i).n(x)
  evaluated with its exact gradient and Hessian at `x` (local units). Returns false when the
  weighted normals cancel out (no defined normal field).
*/
inline bool evaluate_mls_function(const Local_neighborhood& nb, const double* x, Jet& g)
{
  const std::size_t count = nb.size();
  Jet m[3];
  for (std::size_t i = 0; i < count; ++i) {
    const double r[3] = {x[0] - nb.q[3 * i], x[1] - nb.q[3 * i + 1], x[2] - nb.q[3 * i + 2]};
    const Jet theta = gaussian_weight(r);
    for (int c = 0; c < 3; ++c) m[c].add_scaled(theta, nb.n[3 * i + c]);
  }
  const Jet mm = m[0] * m[0] + m[1] * m[1] + m[2] * m[2];
  if (!(mm.v > 1e-24)) return false;
  const double inv = 1. / std::sqrt(mm.v);
  const Jet inv_norm = compose(mm, inv, -0.5 * inv * inv * inv, 0.75 * inv * inv * inv * inv * inv);
  const Jet n[3] = {m[0] * inv_norm, m[1] * inv_norm, m[2] * inv_norm};

  // d2(r.n)/dx_a dx_b = dn_a/dx_b + dn_b/dx_a + sum_c r_c d2n_c/dx_a dx_b: first two terms once
  const double jsym[6] = {2. * n[0].d[0], 2. * n[1].d[1], 2. * n[2].d[2],
                          n[0].d[1] + n[1].d[0], n[0].d[2] + n[2].d[0], n[1].d[2] + n[2].d[1]};
  g = Jet();
  for (std::size_t i = 0; i < count; ++i) {
    const double r[3] = {x[0] - nb.q[3 * i], x[1] - nb.q[3 * i + 1], x[2] - nb.q[3 * i + 2]};
    Jet a;
    a.v = r[0] * n[0].v + r[1] * n[1].v + r[2] * n[2].v;
    for (int b = 0; b < 3; ++b)
      a.d[b] = n[b].v + r[0] * n[0].d[b] + r[1] * n[1].d[b] + r[2] * n[2].d[b];
    for (int k = 0; k < 6; ++k)
      a.h[k] = jsym[k] + r[0] * n[0].h[k] + r[1] * n[1].h[k] + r[2] * n[2].h[k];
    const Jet phi = compose(a, 2. * a.v - 2. * a.v * a.v * a.v, 2. - 6. * a.v * a.v, -12. * a.v);
    g += gaussian_weight(r) * phi;
  }
  return true;
}

/// Curvatures of the level set of g through the evaluation point, in local units.
struct Level_set_curvature
{
  double mean = 0., gaussian = 0., k_max = 0., k_min = 0.;
  double normal[3] = {0., 0., 0.};
  double max_direction[3] = {0., 0., 0.};
  double min_direction[3] = {0., 0., 0.};
};

inline void cross(const double* a, const double* b, double* c)
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

inline double dot3(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/// unit vectors t1, t2 completing unit `n` to a right-handed orthonormal frame (t1, t2, n)
inline void tangent_basis(const double* n, double* t1, double* t2)
{
  const double helper[3] = {std::abs(n[0]) < 0.6 ? 1. : 0., std::abs(n[0]) < 0.6 ? 0. : 1., 0.};
  cross(helper, n, t1);
  const double l = std::sqrt(dot3(t1, t1));
  for (int i = 0; i < 3; ++i) t1[i] /= l;
  cross(n, t1, t2);
}

/*
  Mean curvature by equation (2) with the factor 1/2 (sphere of radius R -> 1/R), Gaussian
  curvature from the bordered Hessian, principal curvatures and directions from the shape
  operator restricted to the tangent plane. Signs refer to the side of `reference_normal`:
  a surface curving away from that normal (a convex bump under outward normals) is positive.
  Returns false when the gradient vanishes or a value is not finite.
*/
inline bool level_set_curvature(const Jet& g, const double* reference_normal, Level_set_curvature& out)
{
  const double* G = g.d;
  const double G2 = dot3(G, G);
  if (!(G2 > 1e-30) || !std::isfinite(G2)) return false;
  const double Gn = std::sqrt(G2);
  const double sign = dot3(G, reference_normal) < 0. ? -1. : 1.;
  double H[3][3];
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) H[a][b] = g.hessian(a, b);

  double N[3] = {sign * G[0] / Gn, sign * G[1] / Gn, sign * G[2] / Gn};
  double HG[3] = {0., 0., 0.};
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) HG[a] += H[a][b] * G[b];
  const double trace = H[0][0] + H[1][1] + H[2][2];
  out.mean = sign * (G2 * trace - dot3(G, HG)) / (2. * G2 * Gn);

  // K = -det([[H, G], [G^T, 0]]) / |G|^4 = G^T adj(H) G / |G|^4 (independent of the orientation)
  double adj[3][3];
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      const int a1 = (b + 1) % 3, a2 = (b + 2) % 3, b1 = (a + 1) % 3, b2 = (a + 2) % 3;
      adj[a][b] = H[a1][b1] * H[a2][b2] - H[a1][b2] * H[a2][b1];
    }
  double GadjG = 0.;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) GadjG += G[a] * adj[a][b] * G[b];
  out.gaussian = GadjG / (G2 * G2);

  // shape operator in the tangent basis
  double t1[3], t2[3];
  tangent_basis(N, t1, t2);
  double Ht1[3] = {0., 0., 0.}, Ht2[3] = {0., 0., 0.};
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) { Ht1[a] += H[a][b] * t1[b]; Ht2[a] += H[a][b] * t2[b]; }
  const double s = sign / Gn;
  const double s11 = s * dot3(t1, Ht1), s22 = s * dot3(t2, Ht2), s12 = s * dot3(t1, Ht2);
  const double half_sum = 0.5 * (s11 + s22);
  const double radius = std::sqrt(0.25 * (s11 - s22) * (s11 - s22) + s12 * s12);
  const double angle = 0.5 * std::atan2(2. * s12, s11 - s22);  // direction of the larger eigenvalue
  const double c = std::cos(angle), sn = std::sin(angle);
  double d_large[3], d_small[3];
  for (int i = 0; i < 3; ++i) {
    d_large[i] = c * t1[i] + sn * t2[i];
    d_small[i] = -sn * t1[i] + c * t2[i];
  }
  const double k_large = half_sum + radius, k_small = half_sum - radius;
  const bool large_first = std::abs(k_large) >= std::abs(k_small);
  out.k_max = large_first ? k_large : k_small;
  out.k_min = large_first ? k_small : k_large;
  for (int i = 0; i < 3; ++i) {
    out.normal[i] = N[i];
    out.max_direction[i] = large_first ? d_large[i] : d_small[i];
    out.min_direction[i] = large_first ? d_small[i] : d_large[i];
  }
  return std::isfinite(out.mean) && std::isfinite(out.gaussian) && std::isfinite(radius);
}

} // namespace internal
} // namespace Ridge_valley_3
} // namespace CGAL

#endif // CGAL_RIDGE_VALLEY_3_INTERNAL_MLS_SURFACE_H
