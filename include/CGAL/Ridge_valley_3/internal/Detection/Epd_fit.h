// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RIDGE_VALLEY_3_INTERNAL_EPD_FIT_H
#define CGAL_RIDGE_VALLEY_3_INTERNAL_EPD_FIT_H

#include <CGAL/Ridge_valley_3/internal/Curvature/Height_quadric.h>
#include <CGAL/Ridge_valley_3/internal/Curvature/Mls_curvature.h>
#include <CGAL/Ridge_valley_3/internal/Detection/Epd_crease.h>
#include <CGAL/Ridge_valley_3/internal/Detection/Neighbor_screening.h>
#include <CGAL/Ridge_valley_3/internal/Input/Point_cloud.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Ridge_valley_3 {
namespace internal {

/*
  Settings of the EPD test. The acceptance rules after the paper's "d < tau" make sure that a
  fitted extremum is a curvature peak resolved at the scale r and not an artefact; the values were
  chosen on analytic surfaces with jittered and noisy samples (test_detect_ridge_valley_points.cpp)
  and are documented in <CGAL/detect_ridge_valley_points.h>.
*/
struct Epd_settings
{
  double radius = 0.;        // neighbourhood radius r of the fits
  double spacing = 1.;       // rho: unit of the local coordinates
  double threshold = 0.;     // tau: a point is a feature point when its EPD is below tau
  double link_length = 0.;   // region-growing link of the screening
  bool screening = true;     // Fig. 4 screening on/off

  std::size_t min_points = 10;     // screened neighbours needed (6 unknowns + 4 of redundancy)
  double max_condition = height_quadric_max_condition;  // sigma_max / sigma_min of the design matrix (coordinates / rho)
  double min_reach = 0.5;          // the neighbourhood reaches 0.5 r in every tangent direction: not near a border
  std::size_t min_side_points = 3; // neighbours on each side of x_max, beyond rho / 2
  double min_contrast = 0.1;       // |b0| r^2 >= 0.1 |f(x_max)|: |c| drops by 10 % at distance r
  double min_curvature_t = 3.;     // |b0| >= 3 standard errors (curvature-fit residuals)
  double min_bending_t = 10.;      // |a0| >= 10 standard errors (height-fit residuals)
  double min_curvature = 0.01;     // |f(x_max)| r >= 0.01: a curvature radius above 100 r is flat
  double noise = 0.;               // estimated noise of the input positions (unit of the coordinates), 0: clean
  double min_noise_bending_t = 3.; // |a0| >= 3 standard errors of a0 under that noise (when noise > 0)
  bool require_peak = true;        // the extremum must be a peak of |c| (false: the paper's test d < tau alone)
};

/// the paper's criterion alone (Detection_criterion::PAPER): every fit that can be solved gives an
/// EPD, and d < tau decides; no border, contrast, significance, flatness nor bracketing rule
inline void use_paper_criterion(Epd_settings& s)
{
  s.min_reach = 0.;
  s.min_side_points = 0;
  s.min_contrast = 0.;
  s.min_curvature_t = 0.;
  s.min_bending_t = 0.;
  s.min_curvature = 0.;
  s.noise = 0.;
  s.require_peak = false;
}

/// Outcome of the EPD test at one point, in the recentred frame of the cloud.
struct Epd_point
{
  // UNDERSAMPLED: not tested, the point's region is sampled too sparsely for the scale (Density_levels.h)
  enum Status { DEGENERATE, BORDER, NO_PEAK, NOT_SIGNIFICANT, PEAK, UNDERSAMPLED };
  Status status = DEGENERATE;
  double epd = std::numeric_limits<double>::infinity();  // |x_max| in the unit of the coordinates
  double strength = 0.;  // |f(x_max)|
  double k_max = 0.;     // the source point's own MLS k_max, signed along its normal
  double width = 0.;     // full width at half maximum of the fitted profile f, 2 sqrt(|f(x_max) / (2 b0)|) rho
  int type = 0;          // +1 ridge (positive peak), -1 valley (negative trough)
  std::size_t used = 0;  // number of screened neighbours
  // diagnostics of the acceptance rules
  double contrast = 0., curvature_t = 0., bending_t = 0., reach = 0., noise_bending_t = 0., side_drop = 0.;
  // of a PEAK: the standard error of its extremum across the line, from the curvature fit's residuals
  double location_se = std::numeric_limits<double>::infinity();
  Dpoint position = CGAL::ORIGIN;
  Dvector normal = CGAL::NULL_VECTOR, tangent = CGAL::NULL_VECTOR;
  Dvector side_normals[2] = {CGAL::NULL_VECTOR, CGAL::NULL_VECTOR};  // twofold normal (section 3)
};

struct Epd_buffers
{
  std::vector<std::size_t> neighbors;
  Screening_buffers screening;
  Eigen::Matrix<double, Eigen::Dynamic, 6> design;  // per neighbour its height_quadric_monomials(): x in column 3, y in 4
  Eigen::Matrix<double, Eigen::Dynamic, 2> rhs;  // column 0: curvature, column 1: height
};

inline Dvector to_dvector(const double* v) { return Dvector(v[0], v[1], v[2]); }

/*
  How far the neighbourhood reaches in its least covered tangent direction: the smallest, over 16
  directions u of the plane (ex, ey), of the largest projection (q - p) . u of a neighbour q, divided by
  the neighbourhood's radius r. A full disk reaches about 0.9 r in every direction; at a distance d < r
  from an open border of the cloud or the rim of a hole it reaches d towards it. With the smallest reach
  at 0.5 r, m random neighbours leave a direction short by chance with a probability of about 8 x 0.8^m
  (3 % for 25, about the size of a 3 rho neighbourhood; 0.1 % for 40). Why not the angle of the largest gap
  between neighbours around p: the neighbours closer to p than d fill it (a point 0.3 r from a border
  showed gaps of 0.8 rad); nor the offset of the neighbourhood's centroid: on random samples its
  fluctuation alone (about r / (2 sqrt(m)) per axis) exceeded a tenth of r at half the points.
  `unfold`: each offset stretched to its length in space, for a neighbourhood that folds over a sharp
  edge, whose other face the tangent plane of a point beside it sees foreshortened (Epd_crease.h).
*/
inline double smallest_reach(const Point_cloud& cloud, const Dpoint& p, const Dvector& ex, const Dvector& ey,
                             const std::vector<std::size_t>& neighbors, double radius, bool unfold)
{
  constexpr int directions = 16;
  double reach[directions], cosine[directions], sine[directions];
  for (int k = 0; k < directions; ++k) {  // once per point, not per neighbour
    const double a = 2. * CGAL_PI * k / directions;
    cosine[k] = std::cos(a);
    sine[k] = std::sin(a);
    reach[k] = 0.;
  }
  for (std::size_t j : neighbors) {
    const Dvector d = cloud.points[j] - p;
    double x = d * ex, y = d * ey;
    // unfolded, a fold reaches as far as a plane; in a plane nothing changes
    const double planar = std::sqrt(x * x + y * y);
    if (unfold && planar > 0.) {
      const double stretch = std::sqrt(d.squared_length()) / planar;
      x *= stretch;
      y *= stretch;
    }
    for (int k = 0; k < directions; ++k) reach[k] = (std::max)(reach[k], x * cosine[k] + y * sine[k]);
  }
  return *std::min_element(reach, reach + directions) / radius;
}

/*
  How much the data drop on the weaker side of a fitted peak, as a share of what the fitted
  profile f(x) = b0 x^2 + b3 x + b5 predicts. The neighbours are split across the line into the
  near ones (|x - x_max| <= rho / 2) and the two sides beyond; on each side the drop is the mean
  signed curvature c'_j of the near neighbours less that of the side's (c'_j: the neighbour's
  curvature less the fit's terms along the line, b1 y^2 + b2 xy + b4 y), the prediction the same
  difference of f; the result is the smaller of the two ratios. A peak gives about 1 on both
  sides. The shoulder of a plateau gives about 0 on its flat side: where a feature's curvature is
  nearly constant across many rho (a fillet of radius 10 rho), a neighbourhood that reaches the
  fillet's border on one side only fits a parabola whose maximum falls inside, and accepting it
  doubled the line 4 rho either side of the fillet's centre (121 fragments for the 12 fillets of a
  rounded box at 10^5 points). Measured there: 0.10 median on those shoulders, 0.97 at the scale of
  spacing 4 rho that sees the fillet whole.
*/
template <typename Buffers, typename Coefficients>
double side_drop(const Buffers& buf, const Coefficients& b, double xm, double fm)
{
  const double sign = fm > 0. ? 1. : -1.;
  double observed[3] = {0., 0., 0.}, predicted[3] = {0., 0., 0.};  // below, near, above
  std::size_t count[3] = {0, 0, 0};
  for (Eigen::Index k = 0; k < buf.design.rows(); ++k) {
    const double x = buf.design(k, 3), y = buf.design(k, 4);
    const double along = b(1) * y * y + b(2) * x * y + b(4) * y;
    const int part = x < xm - 0.5 ? 0 : x > xm + 0.5 ? 2 : 1;
    observed[part] += sign * (buf.rhs(k, 0) - along);
    predicted[part] += sign * (b(0) * x * x + b(3) * x + b(5));
    ++count[part];
  }
  for (int part = 0; part < 3; ++part)
    if (count[part] == 0) return 0.;
    else {
      observed[part] /= double(count[part]);
      predicted[part] /= double(count[part]);
    }
  double share = std::numeric_limits<double>::infinity();
  for (int part = 0; part < 3; part += 2) {
    const double expected = predicted[1] - predicted[part];
    if (!(expected > 0.)) return 0.;
    share = (std::min)(share, (observed[1] - observed[part]) / expected);
  }
  return share;
}

/*
  EPD test of section 3 at point i, given the MLS curvatures of every point:
  local frame (origin p, z = MLS normal, x = direction of the principal curvature of largest
  magnitude, y = z x x), neighbourhood within r screened as in Fig. 4, least-squares fits of
  c ~ b0 x^2 + b1 y^2 + b2 xy + b3 x + b4 y + b5 (neighbours' mean curvature) and of the height
  z ~ a0 x^2 + ... + a5 (neighbours' positions), both in coordinates divided by rho and solved with
  one solve of the shared normal equations (Height_quadric.h); x_max = -b3 / (2 b0).
*/
inline Epd_point epd_at(const Point_cloud& cloud, const std::vector<Point_curvature>& curv, std::size_t i,
                        const Epd_settings& s, Epd_buffers& buf)
{
  Epd_point out;
  const Point_curvature& pc = curv[i];
  if (pc.status != Fit_status::SUCCESS || !(pc.c.mean != 0.)) return out;

  const Dpoint& p = cloud.points[i];
  const Dvector ez = to_dvector(pc.c.normal);
  Dvector ex = to_dvector(pc.c.max_direction);
  ex = ex - (ex * ez) * ez;
  const double lx = std::sqrt(ex.squared_length());
  if (!(lx > 0.5)) return out;  // the directions are unit tangents: anything else is a broken frame
  ex = ex / lx;
  const Dvector ey = CGAL::cross_product(ez, ex);

  const Dvector& ni = cloud.normals[i];
  auto signed_curvature = [&](std::size_t j) -> double {
    if (curv[j].status != Fit_status::SUCCESS) return 0.;
    return (cloud.normals[j] * ni) < 0. ? -curv[j].c.mean : curv[j].c.mean;
  };

  const double span = cloud.query->neighborhood(p, s.radius, s.min_points, buf.neighbors);
  // a one-sided neighbourhood (open border of the cloud) biases the curvature and the fits
  const bool unfold = !(s.noise > 0.) && folded_neighborhood(cloud, buf.neighbors, ez, unfold_cosine);
  out.reach = smallest_reach(cloud, p, ex, ey, buf.neighbors, span, unfold);
  if (!(out.reach >= s.min_reach)) { out.status = Epd_point::BORDER; return out; }
  if (s.screening) {
    screen_neighbors(cloud, i, signed_curvature, s.link_length, buf.neighbors, buf.screening);
  } else {
    // without screening, still ignore neighbours whose curvature could not be computed
    std::size_t kept = 0;
    for (std::size_t j : buf.neighbors)
      if (j == i || curv[j].status == Fit_status::SUCCESS) buf.neighbors[kept++] = j;
    buf.neighbors.resize(kept);
  }
  const std::size_t n = buf.neighbors.size();
  out.used = n;
  if (n < s.min_points) return out;

  const double inv_rho = 1. / s.spacing;
  buf.design.resize(Eigen::Index(n), 6);
  buf.rhs.resize(Eigen::Index(n), 2);
  Height_quadric_system<2> system;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t j = buf.neighbors[k];
    const Dvector d = (cloud.points[j] - p) * inv_rho;
    const Height_quadric_monomials m = height_quadric_monomials(d * ex, d * ey);
    const Height_quadric_system<2>::Values values(signed_curvature(j), d * ez);
    buf.design.row(Eigen::Index(k)) = m.transpose();
    buf.rhs.row(Eigen::Index(k)) = values;
    system.add(m, values);
  }
  if (!buf.design.allFinite() || !buf.rhs.allFinite()) return out;
  Eigen::Matrix<double, 6, 2> coef;
  Eigen::Matrix<double, 6, 6> inverse;
  if (!system.solve(coef, &inverse, s.max_condition)) return out;
  const Eigen::Matrix<double, 6, 1> b = coef.col(0), a = coef.col(1);

  // standard errors of b0 and a0 from the residuals: se^2 = sigma^2 [(A^T A)^-1]_00
  const Eigen::Matrix<double, Eigen::Dynamic, 2> residual = buf.design * coef - buf.rhs;
  const double dof = double(n) - 6.;
  const double v00 = inverse(0, 0);
  const double se_b0 = std::sqrt(residual.col(0).squaredNorm() / dof * v00);
  const double se_a0 = std::sqrt(residual.col(1).squaredNorm() / dof * v00);
  const double inf = std::numeric_limits<double>::infinity();
  // |value| in standard errors (infinite for an exact nonzero fit)
  auto in_errors = [inf](double value, double se) { return se > 0. ? std::abs(value) / se : (value != 0. ? inf : 0.); };
  out.curvature_t = in_errors(b(0), se_b0);
  out.bending_t = in_errors(a(0), se_a0);
  // after the smoothing of a noisy cloud the residuals are correlated and understate the noise:
  // the bending must also stand out against the estimated noise of the raw positions
  const double se_noise = s.noise * inv_rho * std::sqrt(v00);
  out.noise_bending_t = se_noise > 0. ? std::abs(a(0)) / se_noise : inf;

  // curvature profile across the feature: f(x) = b0 x^2 + b3 x + b5 (x in units of rho)
  const double scale = s.radius * inv_rho;  // r in units of rho
  const double b0 = b(0), b3 = b(3), b5 = b(5);
  if (!(b0 != 0.)) return out;
  const double xm = -b3 / (2. * b0);
  const double fm = b5 - b3 * b3 / (4. * b0);  // f(x_max)
  if (!std::isfinite(xm) || !std::isfinite(fm) || !(fm != 0.)) return out;
  out.contrast = std::abs(b0) * scale * scale / std::abs(fm);
  if (s.require_peak && !(b0 * fm < 0.)) { out.status = Epd_point::NO_PEAK; return out; }  // a minimum of |c|

  // at a sharp crease, the bending against the residuals of a fit that follows it (Epd_crease.h)
  if (!(out.bending_t >= s.min_bending_t) && s.min_bending_t > 0. &&
      folded_neighborhood(cloud, buf.neighbors, ez, crease_cosine)) {
    const double variance = crease_residual_variance(cloud, buf.design, buf.rhs.col(1), buf.neighbors, ez, xm);
    if (variance >= 0. && variance <= max_crease_residual_share * residual.col(1).squaredNorm() / dof) {
      const double se = std::sqrt(variance * v00);
      out.bending_t = (std::max)(out.bending_t, in_errors(a(0), se));
    }
  }
  // b0 ~ 0: the profile is too flat at the scale r, or its bending is lost in the noise
  out.status = Epd_point::NOT_SIGNIFICANT;
  if (!(out.contrast >= s.min_contrast) || !(out.curvature_t >= s.min_curvature_t) ||
      !(out.bending_t >= s.min_bending_t) || !(out.noise_bending_t >= s.min_noise_bending_t) ||
      !(std::abs(fm) * s.radius >= s.min_curvature))
    return out;
  // the extremum must be bracketed by data across the feature, not extrapolated
  std::size_t below = 0, above = 0;
  for (Eigen::Index k = 0; k < Eigen::Index(n); ++k) {
    const double x = buf.design(k, 3);
    if (x < xm - 0.5) ++below;
    else if (x > xm + 0.5) ++above;
  }
  if (below < s.min_side_points || above < s.min_side_points) return out;
  out.side_drop = side_drop(buf, b, xm, fm);  // used by the choice among scales (Detection_scales.h)

  out.status = Epd_point::PEAK;
  out.epd = std::abs(xm) * s.spacing;
  {  // first-order propagation of the covariance of (b0, b3) to x_max = -b3 / (2 b0)
    const double g0 = b3 / (2. * b0 * b0), g3 = -1. / (2. * b0);
    const double variance = residual.col(0).squaredNorm() / dof *
                            (g0 * g0 * inverse(0, 0) + 2. * g0 * g3 * inverse(0, 3) + g3 * g3 * inverse(3, 3));
    out.location_se = variance > 0. ? std::sqrt(variance) * s.spacing : 0.;
  }
  out.strength = std::abs(fm);
  out.type = fm > 0. ? 1 : -1;
  // the source's own MLS k_max (the source lies within tau of the extremum), not a quadric fit of the
  // neighbours' k_max evaluated at the extremum: on the noisy scan-line rounded box (0.2 rho) such a fit
  // gave 0.53-0.69 / R along the fillets of radius R, the source's value 0.78-0.83 / R; on the clean
  // boxes neither is the nearer throughout (the fit 0.89-1.22 / R, the source's 1.05-1.21 / R); and the
  // half-maximum width of f
  out.k_max = pc.c.k_max;
  out.width = 2. * std::sqrt(std::abs(fm / (2. * b0))) * s.spacing;

  // the extremum (x_max, 0) lifted onto the height quadric, with the quadric's normal there
  const double zm = a(0) * xm * xm + a(3) * xm + a(5);
  out.position = p + s.spacing * (xm * ex + zm * ez);
  const double gx = 2. * a(0) * xm + a(3), gy = a(2) * xm + a(4);
  Dvector nrm = ez - gx * ex - gy * ey;
  nrm = nrm / std::sqrt(nrm.squared_length());
  out.normal = nrm;
  Dvector t = to_dvector(pc.c.min_direction);
  t = t - (t * nrm) * nrm;
  const double lt = std::sqrt(t.squared_length());
  out.tangent = lt > 0. ? t / lt : CGAL::cross_product(nrm, ex);

  // twofold normal: mean normal of the screened neighbours on each side of the line, farther than
  // rho / 2 from it across (side 0: (q - position) . (normal x tangent) < 0)
  const Dvector across = CGAL::cross_product(out.normal, out.tangent);
  Dvector sum[2] = {CGAL::NULL_VECTOR, CGAL::NULL_VECTOR};
  for (std::size_t j : buf.neighbors) {
    const double u = (cloud.points[j] - out.position) * across;
    if (std::abs(u) <= 0.5 * s.spacing) continue;
    const Dvector& nj = cloud.normals[j];
    sum[u < 0. ? 0 : 1] = sum[u < 0. ? 0 : 1] + ((nj * ni) < 0. ? -nj : nj);
  }
  for (int k = 0; k < 2; ++k) {
    const double l = std::sqrt(sum[k].squared_length());
    out.side_normals[k] = l > 0. ? sum[k] / l : out.normal;
  }
  return out;
}

} // namespace internal
} // namespace Ridge_valley_3
} // namespace CGAL

#endif // CGAL_RIDGE_VALLEY_3_INTERNAL_EPD_FIT_H
