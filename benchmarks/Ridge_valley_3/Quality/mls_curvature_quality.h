// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Quality benchmark (--quality): error of the mean curvature of CGAL::estimate_mls_curvature() against
// the analytic value on a sphere (R = 1, H = 1), a torus (R = 1, r = 0.4, H in [0.42, 1.61]) and the
// height field of the performance run (interior points only: a neighbourhood cut by the border is
// one-sided), at several densities, with the analytic normals and with estimated normals.
// Default parameters throughout, unless --radius-factor F sets neighbor_radius = F * average spacing
// (the Gaussian width follows: radius / 3). Included by bench_estimate_mls_curvature.cpp (one executable keeps
// the build short). One line per case:
//   quality, surface, N, normals, radius, mean_abs_err_H, max_abs_err_H, mean_abs_H, normal_err_deg,
//           flipped_fraction, non_success
// (normal_err_deg: mean angle between the output MLS normal and the analytic normal, orientation ignored;
//  flipped_fraction: share of points whose output normal points against the analytic one, i.e. whose
//  curvature signs are reversed)

#ifndef RIDGE_VALLEY_3_BENCH_MLS_CURVATURE_QUALITY_H
#define RIDGE_VALLEY_3_BENCH_MLS_CURVATURE_QUALITY_H

#include <cmath>

template <typename NamedParameters>
void quality_case(const char* surface, Cloud& cloud, bool given_normals, double radius_factor,
                  const NamedParameters& np)
{
  const std::size_t N = cloud.size();
  const double rho = package_average_spacing<CGAL::Parallel_if_available_tag>(cloud);
  const double radius = (radius_factor > 0. ? radius_factor : 3.) * rho;

  std::vector<Curvature> curvatures(N);
  std::vector<Fit_status> status(N, Fit_status::DEGENERATE);
  const auto np_status = RV_np::combine(np, RV_np::fit_status_map(CGAL::make_property_map(status)));
  if (radius_factor > 0.)
    CGAL::estimate_mls_curvature<CGAL::Parallel_if_available_tag>(
      cloud.indices, CGAL::make_property_map(curvatures), RV_np::combine(np_status, RV_np::neighbor_radius(radius)));
  else
    CGAL::estimate_mls_curvature<CGAL::Parallel_if_available_tag>(cloud.indices, CGAL::make_property_map(curvatures),
                                                                  np_status);

  // evaluated points: all of a closed surface; those farther than `radius` from the border otherwise
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  for (const Point& p : cloud.points)
    for (int c = 0; c < 2; ++c) { lo[c] = (std::min)(lo[c], p[c]); hi[c] = (std::max)(hi[c], p[c]); }
  const bool open = std::string(surface) == "height_field";

  double sum_err = 0., max_err = 0., sum_abs = 0., sum_angle = 0.;
  std::size_t count = 0, failures = 0, flipped = 0;
  for (std::size_t i = 0; i < N; ++i) {
    const Point& p = cloud.points[i];
    if (open && (p.x() < lo[0] + radius || p.x() > hi[0] - radius ||
                 p.y() < lo[1] + radius || p.y() > hi[1] - radius))
      continue;
    if (status[i] != Fit_status::SUCCESS) ++failures;
    const double err = std::abs(curvatures[i].mean_curvature - cloud.H[i]);
    sum_err += err;
    max_err = (std::max)(max_err, err);
    sum_abs += std::abs(cloud.H[i]);
    // the output normal against the analytic one: orientation, and angle between the lines
    const double dot = curvatures[i].normal * cloud.normals[i];
    if (dot < 0.) ++flipped;
    sum_angle += std::acos((std::min)(1., std::abs(dot))) * 180. / 3.14159265358979323846;
    ++count;
  }
  std::printf("quality, %s, %zu, %s, %.4g, %.3e, %.3e, %.4g, %.3f, %.4f, %zu\n", surface, N,
              given_normals ? "given" : "estimated", radius, sum_err / double(count), max_err,
              sum_abs / double(count), sum_angle / double(count), double(flipped) / double(count), failures);
  std::fflush(stdout);
}

inline int run_quality(const Options& o)
{
  std::printf("# quality, surface, N, normals, radius, mean_abs_err_H, max_abs_err_H, mean_abs_H, normal_err_deg, "
              "flipped_fraction, non_success\n");
  for (const char* surface : {"sphere", "torus", "height_field"})
    for (std::size_t N : o.sizes) {
      CGAL::Random rnd(o.seed);
      Cloud cloud = make_cloud(bench::make_surface(surface, N, rnd), false, rnd);
      const auto point_map = CGAL::make_property_map(cloud.points);
      quality_case(surface, cloud, true, o.radius_factor,
                   RV_np::point_map(point_map).normal_map(CGAL::make_property_map(cloud.normals)));
      quality_case(surface, cloud, false, o.radius_factor, RV_np::point_map(point_map));
    }
  return EXIT_SUCCESS;
}

#endif // RIDGE_VALLEY_3_BENCH_MLS_CURVATURE_QUALITY_H
