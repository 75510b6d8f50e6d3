// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Benchmark of CGAL::enhance_features() in SHARPEN and CAD modes on a box with rounded edges (the
// blurred CAD part of the tests, bench::rounded_box(): half sides 1, 0.7, 0.5, fillet radius 3 steps,
// analytic normals), after detection, lines and the augmented cloud, against one iteration of
// CGAL::bilateral_smooth_point_set() (k = 18, sharpness angle 25 degrees: CGAL's edge-aware smoothing)
// on the same cloud, in the same process. Also measures what enhancement is for: the RMS distance to the
// sharp box of the fillet points, before and after.
//
//   bench_enhance_features [--n N[,N...]] [--threads T]
//
// Lines (comments start with '#'):
//   function, N, threads, seconds, us_per_point, peak_rss_MiB
//   enhancement, N, mode, enhanced_points, unknowns, rms_before_rho, rms_after_rho
//   ratio_enhance_over_bilateral, N, mode, value
// `seconds` is one run (the solver dominates; it is deterministic). peak_rss_MiB as in bench_memory.h.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/bilateral_smooth_point_set.h>
#include <CGAL/detect_ridge_valley_points.h>
#include <CGAL/extract_ridge_valley_lines.h>
#include <CGAL/Ridge_valley_3/augment_point_set.h>
#include <CGAL/enhance_features.h>
#include <CGAL/Random.h>
#include <CGAL/Real_timer.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#include <tbb/task_arena.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "bench_memory.h"
#include "bench_surfaces.h"

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef Kernel::Vector_3 Vector;
typedef CGAL::Point_set_3<Point> Point_set;
typedef CGAL::Parallel_if_available_tag Concurrency_tag;
namespace RV = CGAL::Ridge_valley_3;

namespace {

const double half_sides[3] = {1., 0.7, 0.5};

/// distance from p to the surface of the sharp box [-(A + R), A + R] (the box before rounding)
double distance_to_sharp_box(const Point& p, double R)
{
  double outside = 0., inside = 1e300;
  const double c[3] = {p.x(), p.y(), p.z()};
  bool in = true;
  for (int k = 0; k < 3; ++k) {
    const double e = std::abs(c[k]) - (half_sides[k] + R);
    if (e > 0.) { outside += e * e; in = false; }
    inside = (std::min)(inside, -e);
  }
  return in ? inside : std::sqrt(outside);
}

/// RMS distance to the sharp box over the points of `s` listed in `band`
double rms_to_sharp_box(const Point_set& s, const std::vector<Point_set::Index>& band, double R)
{
  double sum = 0.;
  for (Point_set::Index i : band) sum += std::pow(distance_to_sharp_box(s.point(i), R), 2);
  return band.empty() ? 0. : std::sqrt(sum / double(band.size()));
}

struct Measure
{
  double seconds = 0., peak = 0.;
};

template <typename F>
Measure measure(const char* name, std::size_t n, int threads, F&& f)
{
  const double before = bench::start_memory_measurement();
  CGAL::Real_timer timer;
  timer.start();
  f();
  timer.stop();
  Measure m;
  m.seconds = timer.time();
  m.peak = (std::max)(0., bench::peak_rss_mib() - before);
  std::printf("%s, %zu, %d, %.4f, %.3f, %.1f\n", name, n, threads, m.seconds, 1e6 * m.seconds / double(n), m.peak);
  std::fflush(stdout);
  return m;
}

void run(std::size_t n_target, int threads)
{
  // step from the area: 8 (A0 A1 + A1 A2 + A2 A0) for the faces, plus the fillets
  const double area = 8. * (half_sides[0] * half_sides[1] + half_sides[1] * half_sides[2] + half_sides[2] * half_sides[0]);
  double step = std::sqrt(area / double(n_target));
  const double R = 3. * step;
  CGAL::Random rnd(7);
  const std::vector<bench::Sample> samples = bench::rounded_box(half_sides, R, step, 0.1, rnd);
  Point_set points;
  points.add_normal_map();
  for (const bench::Sample& s : samples) points.insert(Point(s.p[0], s.p[1], s.p[2]), Vector(s.n[0], s.n[1], s.n[2]));
  const std::size_t n = points.size();
  std::printf("# N %zu (target %zu): step %.5g, fillet radius %.5g\n", n, n_target, step, R);

  std::vector<RV::Feature_point<Kernel> > features;
  measure("detect_ridge_valley_points", n, threads, [&] {
    CGAL::detect_ridge_valley_points<Concurrency_tag>(points, std::back_inserter(features), points.parameters());
  });
  std::vector<RV::Feature_line<Kernel> > lines;
  measure("extract_ridge_valley_lines", n, 1, [&] { CGAL::extract_ridge_valley_lines(features, std::back_inserter(lines)); });
  RV::augment_point_set(points, lines);
  std::printf("# %zu feature points, %zu lines (the box has 12 edges)\n", features.size(), lines.size());

  // the fillet points (off the sharp box by more than a hundredth of a step): what must move
  std::vector<Point_set::Index> band;
  for (Point_set::Index i : points)
    if (distance_to_sharp_box(points.point(i), R) > 0.01 * step) band.push_back(i);

  Measure bilateral;
  {
    std::vector<std::pair<Point, Vector> > pwn;
    for (Point_set::Index i : points) pwn.emplace_back(points.point(i), points.normal(i));
    bilateral = measure("bilateral_smooth_point_set", n, threads, [&] {
      CGAL::bilateral_smooth_point_set<Concurrency_tag>(
        pwn, 18,
        CGAL::parameters::point_map(CGAL::First_of_pair_property_map<std::pair<Point, Vector> >())
          .normal_map(CGAL::Second_of_pair_property_map<std::pair<Point, Vector> >())
          .sharpness_angle(25.));
    });
    Point_set smoothed;  // the same indices as `points`: the band applies
    for (const auto& pn : pwn) smoothed.insert(pn.first);
    std::printf("bilateral, %zu, rms_before_rho %.4f, rms_after_rho %.4f\n", n, rms_to_sharp_box(points, band, R) / step,
                rms_to_sharp_box(smoothed, band, R) / step);
  }
  for (const RV::Enhancement_mode mode : {RV::Enhancement_mode::SHARPEN, RV::Enhancement_mode::CAD}) {
    const char* name = mode == RV::Enhancement_mode::SHARPEN ? "sharpen" : "cad";
    Point_set copy = points;
    RV::Enhancement_result<Kernel> result;
    const Measure m = measure(mode == RV::Enhancement_mode::SHARPEN ? "enhance_features_sharpen" : "enhance_features_cad", n,
                              threads, [&] {
      result = CGAL::enhance_features<Concurrency_tag>(
        copy, lines, RV::parameters::combine(copy.parameters(), RV::parameters::enhancement_mode(mode)));
    });
    std::printf("enhancement, %zu, %s, %zu, %zu, %.4f, %.4f\n", n, name, result.enhanced_points, result.unknowns,
                rms_to_sharp_box(points, band, R) / step, rms_to_sharp_box(copy, band, R) / step);
    std::printf("ratio_enhance_over_bilateral, %zu, %s, %.3f\n", n, name, m.seconds / bilateral.seconds);
    if (!result.success()) std::printf("# %s failed: %s\n", name, result.message.c_str());
  }
}

} // namespace

int main(int argc, char** argv)
{
  std::vector<std::size_t> sizes;
  int threads = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--n" && i + 1 < argc) {
      std::stringstream ss(argv[++i]);
      std::string item;
      while (std::getline(ss, item, ',')) sizes.push_back(std::size_t(std::atof(item.c_str())));
    } else if (a == "--threads" && i + 1 < argc) {
      threads = std::atoi(argv[++i]);
    } else {
      std::fprintf(stderr, "usage: bench_enhance_features [--n N[,N...]] [--threads T]\n");
      return EXIT_FAILURE;
    }
  }
  if (sizes.empty()) sizes = {100000};
#ifdef CGAL_LINKED_WITH_TBB
  std::unique_ptr<tbb::global_control> control;
  if (threads > 0) control = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, threads);
  const int used = threads > 0 ? threads : int(tbb::this_task_arena::max_concurrency());
#else
  const int used = 1;
#endif
  std::printf("# function, N, threads, seconds, us_per_point, peak_rss_MiB\n");
  for (std::size_t n : sizes) run(n, used);
  return EXIT_SUCCESS;
}
