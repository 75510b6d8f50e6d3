// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RIDGE_VALLEY_3_INTERNAL_SLOPE_FIT_H
#define CGAL_RIDGE_VALLEY_3_INTERNAL_SLOPE_FIT_H

#include <CGAL/Ridge_valley_3/internal/Curvature/Mls_surface.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <cmath>
#include <vector>

namespace CGAL {
namespace Ridge_valley_3 {
namespace internal {

/*
  The default curvature estimator: a weighted least-squares fit of a cubic height function
    f(u, v) = a1 u + a2 v + a3 u^2 + a4 uv + a5 v^2 + a6 u^3 + a7 u^2 v + a8 u v^2 + a9 v^3
  over the tangent plane of the query point's normal, to the slopes that the neighbours' normals give:
  a neighbour at (u, v, z) with normal (m_u, m_v, m_w) asks grad f(u, v) = -(m_u, m_v) / m_w.
  Why slopes and not heights: the residual of a least-squares fit does not depend on how the samples
  are spread when the model holds, so irregular (random, scan-line) samples cost no bias, unlike the
  weighted centroid of the implicit MLS surface of equation (1); and curvature is the first derivative
  of the normal field but the second of the positions, so position noise enters the slopes only through
  the place where each normal is read (0.2 rho of noise on a torus: H error 0.10 instead of 0.77 for a
  height fit of the same degree). Cubic, not quadric: on random samples the odd moments of the
  neighbourhood do not vanish, and a quadric fit then turns the third derivatives of the surface into
  curvature error (0.0068 against 0.0044 on the torus of the quality benchmark).
  Measured with `bench_estimate_mls_curvature --quality` (benchmarks/Ridge_valley_3/README.md).
*/
struct Slope_fit_buffers
{
  std::vector<double> q;  // 3 local coordinates (u, v, z) per usable neighbour, divided by h
  std::vector<double> s;  // 2 slopes per usable neighbour
  std::vector<double> w;  // weight per usable neighbour
};

/// neighbours whose normal leans more than acos(min_normal_cosine) from the query's give no usable slope
constexpr double min_normal_cosine = 0.2;
/// a fit whose normal equations are worse conditioned than this (Eigen's estimate) is not trusted
constexpr double min_reciprocal_condition = 1e-9;

/// shape operator of z = f(u, v) at the origin from the first and second derivatives, as curvatures
/// in the frame (t1, t2, n); positive where the surface bends away from +n (convex under outward normals)
inline void height_function_curvature(double fu, double fv, double fuu, double fuv, double fvv,
                                      const double* t1, const double* t2, const double* n,
                                      Level_set_curvature& out)
{
  const double w2 = 1. + fu * fu + fv * fv, w = std::sqrt(w2);
  // first fundamental form I = [[E, F], [F, G]], second II = [[L, M], [M, N]] / w; S = -I^-1 II
  const double E = 1. + fu * fu, F = fu * fv, G = 1. + fv * fv;
  const double det = E * G - F * F;  // = w2
  const double L = fuu / w, M = fuv / w, N = fvv / w;
  const double s11 = -(G * L - F * M) / det, s12 = -(G * M - F * N) / det;
  const double s21 = -(E * M - F * L) / det, s22 = -(E * N - F * M) / det;
  const double half_trace = 0.5 * (s11 + s22);
  const double gaussian = s11 * s22 - s12 * s21;
  // real eigenvalues (S is self-adjoint for the metric I): guard the rounding of the discriminant
  const double radius = std::sqrt((std::max)(0., half_trace * half_trace - gaussian));
  const double k_large = half_trace + radius, k_small = half_trace - radius;
  // eigenvector of k in (u, v): (s12, k - s11) or (k - s22, s21), whichever is longer
  auto direction = [&](double k, double* d3) {
    double a = s12, b = k - s11;
    const double c = k - s22, e = s21;
    if (c * c + e * e > a * a + b * b) { a = c; b = e; }
    if (a * a + b * b < 1e-300) { a = 1.; b = 0.; }  // umbilic: any direction
    const double h = fu * a + fv * b;
    double len2 = 0.;
    for (int i = 0; i < 3; ++i) { d3[i] = a * t1[i] + b * t2[i] + h * n[i]; len2 += d3[i] * d3[i]; }
    const double l = std::sqrt(len2);
    for (int i = 0; i < 3; ++i) d3[i] /= l;
  };
  double d_large[3], d_small[3];
  direction(k_large, d_large);
  // the other direction: orthogonal to the first within the fitted tangent plane
  for (int i = 0; i < 3; ++i) out.normal[i] = (n[i] - fu * t1[i] - fv * t2[i]) / w;
  cross(out.normal, d_large, d_small);
  const bool large_first = std::abs(k_large) >= std::abs(k_small);
  out.mean = half_trace;
  out.gaussian = gaussian;
  out.k_max = large_first ? k_large : k_small;
  out.k_min = large_first ? k_small : k_large;
  for (int i = 0; i < 3; ++i) {
    out.max_direction[i] = large_first ? d_large[i] : d_small[i];
    out.min_direction[i] = large_first ? d_small[i] : d_large[i];
  }
}

/// the monomial derivatives of the cubic: d/du and d/dv of (u, v, u^2, uv, v^2, u^3, u^2 v, u v^2, v^3)
inline void cubic_gradient_rows(double u, double v, double* du, double* dv)
{
  du[0] = 1.; du[1] = 0.; du[2] = 2. * u; du[3] = v;  du[4] = 0.;
  du[5] = 3. * u * u; du[6] = 2. * u * v; du[7] = v * v; du[8] = 0.;
  dv[0] = 0.; dv[1] = 1.; dv[2] = 0.; dv[3] = u;  dv[4] = 2. * v;
  dv[5] = 0.; dv[6] = u * u; dv[7] = 2. * u * v; dv[8] = 3. * v * v;
}

/*
  Fits the slopes of `b` (local units) with the cubic, or the quadric (first 5 coefficients) when the
  cubic is ill-conditioned; returns the number of coefficients used (0: no trusted fit).
*/
inline int fit_slopes(const Slope_fit_buffers& b, double* a)
{
  typedef Eigen::Matrix<double, 9, 9> M9;
  typedef Eigen::Matrix<double, 9, 1> V9;
  M9 A = M9::Zero();
  V9 r = V9::Zero();
  double du[9], dv[9];
  const std::size_t m = b.w.size();
  for (std::size_t k = 0; k < m; ++k) {
    cubic_gradient_rows(b.q[3 * k], b.q[3 * k + 1], du, dv);
    const double w = b.w[k], su = b.s[2 * k], sv = b.s[2 * k + 1];
    for (int i = 0; i < 9; ++i) {
      const double wu = w * du[i], wv = w * dv[i];
      r(i) += wu * su + wv * sv;
      for (int j = i; j < 9; ++j) A(i, j) += wu * du[j] + wv * dv[j];
    }
  }
  for (int size : {9, 5}) {
    const Eigen::MatrixXd S = A.topLeftCorner(size, size).selfadjointView<Eigen::Upper>();
    Eigen::LDLT<Eigen::MatrixXd> ldlt(S);
    if (ldlt.info() != Eigen::Success || !(ldlt.rcond() > min_reciprocal_condition)) continue;
    const Eigen::VectorXd x = ldlt.solve(r.head(size));
    if (!x.allFinite()) continue;
    for (int i = 0; i < 9; ++i) a[i] = i < size ? x(i) : 0.;
    return size;
  }
  return 0;
}

/*
  Curvature at `p` (normal `np`) from the neighbours `idx` (indices into `points` / `normals`),
  with the Gaussian weight exp(-d^2 / h^2). Returns false when fewer than 9 neighbours give a
  usable slope or no fit is trusted.
*/
template <typename Points, typename Normals>
bool slope_fit_curvature(const Points& points, const Normals& normals, const Dpoint& p, const Dvector& np,
                         const std::vector<std::size_t>& idx, double h, Slope_fit_buffers& b,
                         Level_set_curvature& out)
{
  const double n[3] = {np.x(), np.y(), np.z()};
  double t1[3], t2[3];
  tangent_basis(n, t1, t2);
  b.q.clear(); b.s.clear(); b.w.clear();
  for (std::size_t j : idx) {
    const Dvector& mj = normals[j];
    double m[3] = {mj.x(), mj.y(), mj.z()};
    double mw = dot3(m, n);
    if (mw < 0.) { for (double& c : m) c = -c; mw = -mw; }  // tolerate unoriented neighbours
    if (mw < min_normal_cosine) continue;
    const double d[3] = {(points[j].x() - p.x()) / h, (points[j].y() - p.y()) / h, (points[j].z() - p.z()) / h};
    b.q.push_back(dot3(d, t1));
    b.q.push_back(dot3(d, t2));
    b.q.push_back(dot3(d, n));
    b.s.push_back(-dot3(m, t1) / mw);
    b.s.push_back(-dot3(m, t2) / mw);
    b.w.push_back(std::exp(-dot3(d, d)));
  }
  if (b.w.size() < 9) return false;
  double a[9];
  if (fit_slopes(b, a) == 0) return false;
  height_function_curvature(a[0], a[1], 2. * a[2], a[3], 2. * a[4], t1, t2, n, out);
  return std::isfinite(out.mean) && std::isfinite(out.gaussian);
}

} // namespace internal
} // namespace Ridge_valley_3
} // namespace CGAL

#endif // CGAL_RIDGE_VALLEY_3_INTERNAL_SLOPE_FIT_H
