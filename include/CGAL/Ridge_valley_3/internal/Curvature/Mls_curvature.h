// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RIDGE_VALLEY_3_INTERNAL_MLS_CURVATURE_H
#define CGAL_RIDGE_VALLEY_3_INTERNAL_MLS_CURVATURE_H

#include <CGAL/Ridge_valley_3/internal/Curvature/Mls_surface.h>
#include <CGAL/Ridge_valley_3/internal/Input/Point_cloud.h>
#include <CGAL/Ridge_valley_3/internal/Progress.h>
#include <CGAL/Ridge_valley_3/internal/Curvature/Slope_fit.h>
#include <CGAL/Ridge_valley_3/parameters.h>
#include <CGAL/Ridge_valley_3/Feature_types.h>

#include <CGAL/for_each.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Ridge_valley_3 {

namespace internal {

/// Curvature of one point, in the units of the input coordinates.
struct Point_curvature
{
  Level_set_curvature c;
  Fit_status status = Fit_status::DEGENERATE;
};

/// what the detection keeps of a point's curvature once its finest scale is done: the mean
/// curvature and the fit's outcome (16 bytes instead of the 112 of a Point_curvature)
struct Mean_curvature_record
{
  double mean = 0.;
  Fit_status status = Fit_status::DEGENERATE;
};

struct Mls_settings
{
  double radius = 0.;          // neighbourhood radius r
  double width = 0.;           // Gaussian width h of theta(d) = exp(-d^2 / h^2)
  Curvature_estimator estimator = Curvature_estimator::SLOPE_FIT;
  // where fewer lie within r, the nearest ones are taken: the implicit MLS function needs a few, the
  // cubic of the slope fit 9 coefficients from 2 equations per neighbour (12: some normals are unusable)
  std::size_t min_neighbors() const { return estimator == Curvature_estimator::SLOPE_FIT ? 12 : 6; }
};

/// a fit that failed: curvatures 0, status DEGENERATE (a default Point_curvature)
inline Point_curvature degenerate_fit() { return Point_curvature(); }

/// the curvatures `c` of a fit in local units (lengths divided by h), back in the units of the input
inline Point_curvature curvature_in_units(Level_set_curvature c, double h)
{
  c.mean /= h;
  c.k_max /= h;
  c.k_min /= h;
  c.gaussian /= h * h;
  Point_curvature out;
  out.c = c;
  out.status = Fit_status::SUCCESS;
  return out;
}

/// the slope fit of internal/Curvature/Slope_fit.h at point `i`, in the units of the input
inline Point_curvature slope_fit_curvature_at(const Point_cloud& cloud, std::size_t i, const Mls_settings& s,
                                              std::vector<std::size_t>& idx, Slope_fit_buffers& buffers)
{
  Point_curvature out;
  const Dpoint& p = cloud.points[i];
  const double span = cloud.query->neighborhood(p, s.radius, s.min_neighbors(), idx);
  const double h = (std::max)(s.width, span * s.width / s.radius);
  if (idx.size() < 3) { out.status = Fit_status::TOO_FEW_NEIGHBORS; return out; }
  if (!cloud.normal_unknown.empty() && cloud.normal_unknown[i]) { out.status = Fit_status::DEGENERATE; return out; }
  Level_set_curvature c;
  return slope_fit_curvature(cloud.points, cloud.normals, p, cloud.normals[i], idx, h, buffers, c)
           ? curvature_in_units(c, h) : degenerate_fit();
}

/// curvature at point `i` of the cloud by the implicit MLS surface of equations (1)-(2)
inline Point_curvature implicit_mls_curvature_at(const Point_cloud& cloud, std::size_t i, const Mls_settings& s,
                                                 std::vector<std::size_t>& idx, Local_neighborhood& nb)
{
  Point_curvature out;
  const Dpoint& p = cloud.points[i];
  const Dvector& np = cloud.normals[i];
  const double span = cloud.query->neighborhood(p, s.radius, s.min_neighbors(), idx);
  // a neighbourhood widened for sparse data widens the Gaussian with it
  const double h = (std::max)(s.width, span * s.width / s.radius);
  // filled in place (no push_back), the extent on the way
  const std::size_t m = idx.size();
  nb.q.resize(3 * m);
  nb.n.resize(3 * m);
  double extent = 0.;
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t j = idx[k];
    const Dpoint& pj = cloud.points[j];
    const Dvector& nj = cloud.normals[j];
    const double sign = (nj * np) < 0. ? -1. : 1.;  // tolerate unoriented neighbours
    double* q = &nb.q[3 * k];
    double* n = &nb.n[3 * k];
    for (int c = 0; c < 3; ++c) {
      q[c] = (pj[c] - p[c]) / h;
      n[c] = sign * nj[c];
      extent = (std::max)(extent, std::abs(q[c]));
    }
  }
  if (nb.size() < 3) { out.status = Fit_status::TOO_FEW_NEIGHBORS; return out; }
  if (!cloud.normal_unknown.empty() && cloud.normal_unknown[i]) { out.status = Fit_status::DEGENERATE; return out; }
  if (!(extent > 1e-9)) { out.status = Fit_status::DEGENERATE; return out; }  // all points coincide
  const double origin[3] = {0., 0., 0.};
  const double reference[3] = {np.x(), np.y(), np.z()};
  Jet g;
  Level_set_curvature c;
  return evaluate_mls_function(nb, origin, g) && level_set_curvature(g, reference, c) ? curvature_in_units(c, h)
                                                                                     : degenerate_fit();
}

/// scratch buffers of one thread for either estimator
struct Curvature_buffers
{
  std::vector<std::size_t> idx;
  Local_neighborhood nb;
  Slope_fit_buffers slopes;
};

/// curvature at point `i` of the cloud by the estimator of the settings
inline Point_curvature mls_curvature_at(const Point_cloud& cloud, std::size_t i, const Mls_settings& s,
                                       Curvature_buffers& buffers)
{
  if (s.estimator == Curvature_estimator::IMPLICIT_MLS)
    return implicit_mls_curvature_at(cloud, i, s, buffers.idx, buffers.nb);
  return slope_fit_curvature_at(cloud, i, s, buffers.idx, buffers.slopes);
}

/// curvature of every point; returns false if the callback interrupted the computation.
template <typename ConcurrencyTag>
bool compute_mls_curvatures(const Point_cloud& cloud, const Mls_settings& s,
                            std::vector<Point_curvature>& out, Progress& progress)
{
  out.assign(cloud.size(), Point_curvature());
  CGAL::for_each<ConcurrencyTag>(CGAL::make_counting_range<std::size_t>(0, cloud.size()),
                                 [&](std::size_t i) -> bool {
                                   thread_local Curvature_buffers buffers;
                                   out[i] = mls_curvature_at(cloud, i, s, buffers);
                                   return progress.step();
                                 });
  return !progress.interrupted();
}

} // namespace internal
} // namespace Ridge_valley_3
} // namespace CGAL

#endif // CGAL_RIDGE_VALLEY_3_INTERNAL_MLS_CURVATURE_H
