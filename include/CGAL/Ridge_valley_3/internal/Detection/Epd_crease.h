// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RIDGE_VALLEY_3_INTERNAL_EPD_CREASE_H
#define CGAL_RIDGE_VALLEY_3_INTERNAL_EPD_CREASE_H

#include <CGAL/Ridge_valley_3/internal/Input/Point_cloud.h>

#include <Eigen/Dense>

#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Ridge_valley_3 {
namespace internal {

/*
  The EPD test at a sharp edge. Its fits work in the tangent plane of a point's normal and model the
  surface as a quadric; beside a sharp edge the plane sees the other face foreshortened, and the
  quadric does not follow the crease. On CGAL's fandisk (20000 random samples of the unblurred mesh,
  its face normals), of the 2389 points within rho of a sharp edge, 1378 fail the plain border rule
  and 383 the plain bending rule. Both rules get a second look where the neighbourhood folds:
  - the border rule measures the reach unfolded (smallest_reach(), each offset stretched to its
    length in space), on clean clouds only: with 0.2 rho of noise on a scan-line cloud the unfolded
    rule lets through points on the flanks of a rounded box's fillets (1324 feature points for 1036,
    14 lines for its 12, test_extract_ridge_valley_lines);
  - the bending rule also takes the residuals of a height fit that may crease (crease_residual_variance()).
*/

/// a neighbour's normal leans more than 60 degrees from the point's: the border rule unfolds (below,
/// the plain projection still reaches r / 2 beside a 90-degree edge)
constexpr double unfold_cosine = 0.5;
/// more than 45 degrees (the two faces of a 90-degree edge seen from its bisector): the bending rule tries a crease
constexpr double crease_cosine = 0.7071;

/// Whether some neighbour's normal leans from `ez` by more than acos(`cosine`).
inline bool folded_neighborhood(const Point_cloud& cloud, const std::vector<std::size_t>& neighbors, const Dvector& ez,
                                double cosine)
{
  for (std::size_t j : neighbors)
    if (std::abs(cloud.normals[j] * ez) < cosine) return true;
  return false;
}

/*
  Whether the normals fold at x = x_c as a crease of slope c says: the mean normals of the neighbours
  within rho of x_c on either side, and within rho of the point's own line y = 0, lie at least atan|c|
  apart (half the fold 2 atan|c| of the crease). A fold at the rim of a coarse neighbourhood (a
  flat face reaching a 1-rho fillet at 3 rho) otherwise fits a crease beside the point: a false line
  on each face of a rounded box (test_extract_ridge_valley_lines). `design` holds the neighbours'
  height_quadric_monomials() in rho (x in column 3, y in 4), in the order of `neighbors`.
*/
template <typename Design>
bool normals_fold_at(const Point_cloud& cloud, const Design& design, const std::vector<std::size_t>& neighbors,
                     const Dvector& ez, double xc, double c)
{
  Dvector side[2] = {Dvector(0., 0., 0.), Dvector(0., 0., 0.)};
  for (Eigen::Index k = 0; k < design.rows(); ++k) {
    const double x = design(k, 3) - xc;
    if (std::abs(x) > 1. || std::abs(design(k, 4)) > 1.) continue;
    const Dvector& nj = cloud.normals[neighbors[std::size_t(k)]];
    side[x < 0. ? 0 : 1] = side[x < 0. ? 0 : 1] + ((nj * ez) < 0. ? -nj : nj);
  }
  const double l0 = side[0].squared_length(), l1 = side[1].squared_length();
  if (!(l0 > 0.) || !(l1 > 0.)) return false;
  return (side[0] * side[1]) / std::sqrt(l0 * l1) <= 1. / std::sqrt(1. + c * c);  // cos(atan c)
}

/*
  The residual variance of the height fit once it may also bend sharply near x_max: the quadric of
  the EPD fit plus a term c |x - x_c|, x_c at x_max or up to rho / 2 aside, by least squares; the
  least variance of those whose crease is sharp (|c| >= min_crease_slope) and where the normals fold
  (normals_fold_at()); a negative value when there is none. The bending test compares |a0| with the
  standard error that the residuals give, meant as the position noise; at a sharp edge the quadric
  does not follow the crease and its residuals are the model's error, not noise (90 % of the points
  of fandisk's edges that fail it have a bending_t below 9, against a bound of 10). On the faces of a
  blurred CAD mesh (exact normals, clean) a crease of any slope lets 300 points pass whose bending is
  round-off, hence the slope bound.
*/
constexpr double min_crease_slope = 0.1;  // the two sides 11 degrees apart (2 atan 0.1)
/// and the crease must explain most of what the quadric leaves: two overlapping scans 0.5 rho apart
/// (test_detect_ridge_valley_points) end in a step that a crease of any fit lets through as a false line
constexpr double max_crease_residual_share = 0.25;

template <typename Design, typename Rhs>
double crease_residual_variance(const Point_cloud& cloud, const Design& quadric, const Rhs& heights,
                                const std::vector<std::size_t>& neighbors, const Dvector& ez, double xm)
{
  const Eigen::Index n = quadric.rows();
  if (n <= 7) return -1.;
  Eigen::Matrix<double, Eigen::Dynamic, 7> design(n, 7);
  design.leftCols(6) = quadric;
  // the quadric's block of the normal equations is the same for every x_c: only the crease column changes
  Eigen::Matrix<double, 7, 7> normal;
  normal.topLeftCorner<6, 6>() = quadric.transpose() * quadric;
  Eigen::Matrix<double, 7, 1> right;
  right.head<6>() = quadric.transpose() * heights;
  double best = -1.;
  for (double offset : {0., -0.25, 0.25, -0.5, 0.5}) {
    const double xc = xm + offset;
    for (Eigen::Index k = 0; k < n; ++k) design(k, 6) = std::abs(quadric(k, 3) - xc);
    normal.topRightCorner<6, 1>() = quadric.transpose() * design.col(6);
    normal.bottomLeftCorner<1, 6>() = normal.topRightCorner<6, 1>().transpose();
    normal(6, 6) = design.col(6).squaredNorm();
    right(6) = design.col(6).dot(heights);
    const Eigen::LLT<Eigen::Matrix<double, 7, 7> > llt(normal);
    if (llt.info() != Eigen::Success) continue;
    // a degenerate system (the crease term a combination of the others): a vanishing pivot
    const Eigen::Matrix<double, 7, 1> pivots = Eigen::Matrix<double, 7, 7>(llt.matrixL()).diagonal().cwiseAbs2();
    if (!(pivots.minCoeff() > 1e-12 * pivots.maxCoeff())) continue;
    const Eigen::Matrix<double, 7, 1> c = llt.solve(right);
    if (!c.allFinite() || !(std::abs(c(6)) >= min_crease_slope)) continue;
    if (!normals_fold_at(cloud, quadric, neighbors, ez, xc, c(6))) continue;
    const double variance = (design * c - heights).squaredNorm() / double(n - 7);
    if (best < 0. || variance < best) best = variance;
  }
  return best;
}

} // namespace internal
} // namespace Ridge_valley_3
} // namespace CGAL

#endif // CGAL_RIDGE_VALLEY_3_INTERNAL_EPD_CREASE_H
