// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RIDGE_VALLEY_3_INTERNAL_MLS_SURFACE_H
#define CGAL_RIDGE_VALLEY_3_INTERNAL_MLS_SURFACE_H

#include <CGAL/Ridge_valley_3/internal/Input/Jet.h>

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
  std::vector<double> weight, moment_weight;  // scratch of evaluate_mls_function(): theta_i, 3 weights per point
  std::size_t size() const { return q.size() / 3; }
  void clear() { q.clear(); n.clear(); }
  void add(const double* position, const double* normal)
  {
    for (int c = 0; c < 3; ++c) { q.push_back(position[c]); n.push_back(normal[c]); }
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
  Weighted moments sum_i u_i, sum_i u_i r_i, sum_i u_i r_i r_i^T (Jet's Hessian order) of the
  r_i = x - q_i, for the weights u_i = u[3 i + t]. One weight at a time: the 10 sums stay in
  registers (all 30 of three weights at once spill to memory and were twice as slow).
*/
inline void weighted_moments(const std::vector<double>& q, const double* x, const std::vector<double>& u,
                             int t, double& m0, double* m1, double* m2)
{
  // scalar sums written out: GCC -O2 does not unroll small loops over local arrays, which then
  // live in memory
  double s0 = 0., sx = 0., sy = 0., sz = 0., sxx = 0., syy = 0., szz = 0., sxy = 0., sxz = 0., syz = 0.;
  const std::size_t count = q.size() / 3;
  const double* qi = q.data();
  const double* ui = u.data() + t;
  for (std::size_t i = 0; i < count; ++i, qi += 3, ui += 3) {
    const double rx = x[0] - qi[0], ry = x[1] - qi[1], rz = x[2] - qi[2];
    const double w = *ui;
    s0 += w;
    sx += w * rx;
    sy += w * ry;
    sz += w * rz;
    sxx += w * (rx * rx);
    syy += w * (ry * ry);
    szz += w * (rz * rz);
    sxy += w * (rx * ry);
    sxz += w * (rx * rz);
    syz += w * (ry * rz);
  }
  m0 = s0;
  m1[0] = sx; m1[1] = sy; m1[2] = sz;
  m2[0] = sxx; m2[1] = syy; m2[2] = szz; m2[3] = sxy; m2[4] = sxz; m2[5] = syz;
}

/*
  The implicit MLS function of equation (1) (Amenta-Kil extremal surface, as used by Yang & Qian):
    n(x) = sum_i theta_i(x) n_i / |sum_i theta_i(x) n_i|
    e(y, n) = sum_i ((y - q_i).n)^2 theta(|y - q_i|)
    g(x) = n(x)^T de(y, n(x))/dy at y = x = sum_i theta_i (2 a_i - 2 a_i^3),  a_i = (x - q_i).n(x)
  evaluated with its exact gradient and Hessian at `x` (local units). Returns false when the
  weighted normals cancel out (no defined normal field).
*/
inline bool evaluate_mls_function(Local_neighborhood& nb, const double* x, Jet& g)
{
  // The jets theta_i = exp(-|r|^2) (r = x - q_i) have d = -2 theta r and h = theta (4 r r^T - 2 I):
  // both sums are written with theta_i factored out, which needs one exp per point and no jet
  // products in the loops (the jet algebra of gaussian_weight(), compose() and operator*()
  // expanded by hand; same value up to rounding).
  const std::size_t count = nb.size();
  nb.weight.resize(count);
  nb.moment_weight.resize(3 * count);
  // m_c = sum_i theta_i n_ic: S0 = sum theta n, S1 = sum theta n r^T, S2 = sum theta n (r r^T)
  for (std::size_t i = 0; i < count; ++i) {
    const double r[3] = {x[0] - nb.q[3 * i], x[1] - nb.q[3 * i + 1], x[2] - nb.q[3 * i + 2]};
    const double w = std::exp(-(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]));
    nb.weight[i] = w;
    for (int c = 0; c < 3; ++c) nb.moment_weight[3 * i + c] = w * nb.n[3 * i + c];
  }
  double S0[3], S1[3][3], S2[3][6];
  for (int c = 0; c < 3; ++c) weighted_moments(nb.q, x, nb.moment_weight, c, S0[c], S1[c], S2[c]);
  Jet m[3];
  for (int c = 0; c < 3; ++c) {
    m[c].v = S0[c];
    for (int b = 0; b < 3; ++b) m[c].d[b] = -2. * S1[c][b];
    for (int k = 0; k < 6; ++k) m[c].h[k] = 4. * S2[c][k] - (k < 3 ? 2. * S0[c] : 0.);
  }
  const Jet mm = m[0] * m[0] + m[1] * m[1] + m[2] * m[2];
  if (!(mm.v > 1e-24)) return false;
  const double inv = 1. / std::sqrt(mm.v);
  const Jet inv_norm = compose(mm, inv, -0.5 * inv * inv * inv, 0.75 * inv * inv * inv * inv * inv);
  const Jet n[3] = {m[0] * inv_norm, m[1] * inv_norm, m[2] * inv_norm};

  // d2(r.n)/dx_a dx_b = dn_a/dx_b + dn_b/dx_a + sum_c r_c d2n_c/dx_a dx_b: first two terms once
  const double jsym[6] = {2. * n[0].d[0], 2. * n[1].d[1], 2. * n[2].d[2],
                          n[0].d[1] + n[1].d[0], n[0].d[2] + n[2].d[0], n[1].d[2] + n[2].d[1]};
  /*
    g = sum_i theta_i phi(a_i), phi(a) = 2a - 2a^3, as the jet product theta_i * phi(a_i):
      v = sum theta phi
      d = sum theta (phi' a_d - 2 phi r)
      h = sum theta (phi (4 r r^T - 2 I) + phi' a_h + phi'' a_d a_d^T - 2 phi' (r a_d^T + a_d r^T))
    with a_d = N + J r (N_b = n_b, J_bc = dn_c/dx_b) and a_h = jsym + sum_c r_c H_c (H_c = d2n_c)
    linear in r, every sum is a combination of the moments sum u, sum u r, sum u r r^T for the
    weights u = theta phi, theta phi', theta phi'': the loop accumulates 30 moments per point (a
    third of the flops of the term-by-term expansion); the combination follows it.
  */
  for (std::size_t i = 0; i < count; ++i) {
    const double r[3] = {x[0] - nb.q[3 * i], x[1] - nb.q[3 * i + 1], x[2] - nb.q[3 * i + 2]};
    const double av = r[0] * n[0].v + r[1] * n[1].v + r[2] * n[2].v;
    const double w = nb.weight[i];
    double* u = &nb.moment_weight[3 * i];
    u[0] = w * (2. * av - 2. * av * av * av);
    u[1] = w * (2. - 6. * av * av);
    u[2] = w * (-12. * av);
  }
  double M0[3], M1[3][3], M2[3][6];  // [u][...], r r^T in Jet's Hessian order
  for (int t = 0; t < 3; ++t) weighted_moments(nb.q, x, nb.moment_weight, t, M0[t], M1[t], M2[t]);
  static const int sym[3][3] = {{0, 3, 4}, {3, 1, 5}, {4, 5, 2}};
  static const int ia[6] = {0, 1, 2, 0, 0, 1}, ib[6] = {0, 1, 2, 1, 2, 2};
  double N[3], J[3][3];
  for (int b = 0; b < 3; ++b) {
    N[b] = n[b].v;
    for (int c = 0; c < 3; ++c) J[b][c] = n[c].d[b];
  }
  double JM1[3], JM2[3];                // J (sum phi' theta r), J (sum phi'' theta r)
  double MJ[3][3], JMJ[3][3];           // (sum phi' theta r r^T) J^T, J (sum phi'' theta r r^T) J^T
  for (int p = 0; p < 3; ++p) {
    JM1[p] = JM2[p] = 0.;
    for (int c = 0; c < 3; ++c) { JM1[p] += J[p][c] * M1[1][c]; JM2[p] += J[p][c] * M1[2][c]; }
  }
  double M2J[3][3];                     // (sum phi'' theta r r^T) J^T
  for (int p = 0; p < 3; ++p)
    for (int q = 0; q < 3; ++q) {
      MJ[p][q] = M2J[p][q] = 0.;
      for (int c = 0; c < 3; ++c) {
        MJ[p][q] += M2[1][sym[p][c]] * J[q][c];
        M2J[p][q] += M2[2][sym[p][c]] * J[q][c];
      }
    }
  for (int p = 0; p < 3; ++p)
    for (int q = 0; q < 3; ++q) {
      JMJ[p][q] = 0.;
      for (int c = 0; c < 3; ++c) JMJ[p][q] += J[p][c] * M2J[c][q];
    }
  g = Jet();
  g.v = M0[0];
  for (int b = 0; b < 3; ++b) g.d[b] = N[b] * M0[1] + JM1[b] - 2. * M1[0][b];
  for (int k = 0; k < 6; ++k) {
    const int p = ia[k], q = ib[k];
    double ah = jsym[k] * M0[1];
    for (int c = 0; c < 3; ++c) ah += n[c].h[k] * M1[1][c];
    const double adad = N[p] * N[q] * M0[2] + N[p] * JM2[q] + JM2[p] * N[q] + JMJ[p][q];
    const double rad = M1[1][p] * N[q] + MJ[p][q] + M1[1][q] * N[p] + MJ[q][p];
    g.h[k] = 4. * M2[0][k] - (k < 3 ? 2. * M0[0] : 0.) + ah + adad - 2. * rad;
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
