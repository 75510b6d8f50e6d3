// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Three calls on one cloud, estimate_mls_curvature(), detect_ridge_valley_points() and
// enhance_features() (CAD mode, on the detected lines), each preparing the cloud itself and all three
// sharing one Ridge_valley_3::prepare_cloud(), against CGAL::jet_estimate_normals() (k = 18) on the same
// cloud in the same process.
//
//   bench_prepared_cloud [--n N] [--threads T] [--normals given|estimated|both] [--seed S]
//                        [--cloud uniform|scans|clustered]
//
// The cloud: the rounded box 2 x 1.5 x 1, fillet radius 0.1, N points at random by area
// (rv3_samples::random_rounded_box(); --cloud: anisotropic and clustered variants, see rounded_box()),
// with its analytic normals ("given") or without them, the package
// then estimating them in each call of the curvature and the detection ("estimated"; the enhancement
// always reads the analytic normals). Output, one line per measurement:
//   step, normals, N, threads, seconds
// then per normals mode the totals, the ratio of the total to one jet_estimate_normals() pass, and
// whether the two runs wrote the same numbers (they must: a prepared cloud changes no result).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/estimate_mls_curvature.h>
#include <CGAL/detect_ridge_valley_points.h>
#include <CGAL/extract_ridge_valley_lines.h>
#include <CGAL/enhance_features.h>
#include <CGAL/Ridge_valley_3/Prepared_cloud.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/property_map.h>
#include <CGAL/Real_timer.h>
#include <CGAL/tags.h>

#include <rv3_samples/random_rounded_box.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef Kernel::Vector_3 Vector;
namespace RV = CGAL::Ridge_valley_3;
namespace RV_np = CGAL::Ridge_valley_3::parameters;
typedef CGAL::Parallel_if_available_tag Tag;

struct Cloud
{
  std::vector<Point> points;
  std::vector<Vector> normals;
  std::vector<std::size_t> index;
};

/*
  The rounded box as `kind`: "uniform" (random by area), "scans" (scan lines 2.5 rho_even apart, dense
  along each: an anisotropic cloud) or "clustered" (half the points at random by area, the other half in
  a disc of radius 0.2 at the centre of the top face: a region about 130 times denser than the rest).
*/
Cloud rounded_box(std::size_t n, unsigned int seed, const std::string& kind)
{
  const double A[3] = {1., 0.75, 0.5}, R = 0.1;
  double rho_even = 0.;
  rv3_samples::Rounded_box_sample s = kind == "scans" ? rv3_samples::scan_line_rounded_box(A, R, n, 2.5, seed, rho_even)
                                      : rv3_samples::random_rounded_box(A, R, kind == "clustered" ? n / 2 : n, seed);
  CGAL::Random random(seed + 1);
  while (kind == "clustered" && s.points.size() < n) {
    const double x = random.get_double(-0.2, 0.2), y = random.get_double(-0.2, 0.2);
    if (x * x + y * y > 0.04) continue;
    s.points.push_back({{x, y, A[2] + R}});
    s.normals.push_back({{0., 0., 1.}});
  }
  Cloud c;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    c.points.push_back(Point(s.points[i][0], s.points[i][1], s.points[i][2]));
    c.normals.push_back(Vector(s.normals[i][0], s.normals[i][1], s.normals[i][2]));
    c.index.push_back(i);
  }
  return c;
}

/// the numbers the three calls write, and the time of each step
struct Run
{
  std::vector<double> values;
  std::vector<std::pair<std::string, double> > seconds;
  double total() const
  {
    double t = 0.;
    for (const auto& s : seconds) t += s.second;
    return t;
  }
};

/// the three calls on a copy of `cloud`; with `shared`, after prepare_cloud() and with its result
template <typename NP>
Run three_calls(Cloud cloud, const NP& input_np, bool shared)
{
  Run run;
  CGAL::Real_timer timer;
  auto step = [&](const char* name) {
    run.seconds.push_back(std::make_pair(std::string(name), timer.time()));
    timer.reset();
  };
  timer.start();
  RV::Prepared_cloud prepared;
  if (shared) {
    prepared = RV::prepare_cloud<Tag>(cloud.index, input_np);
    step("prepare_cloud");
  }
  auto with_prepared = [&](const auto& np, const auto& call) {
    if (shared) call(RV_np::combine(np, RV_np::prepared_cloud(prepared)));
    else call(np);
  };
  std::vector<RV::Mls_curvature<Kernel> > curvature(cloud.points.size());
  with_prepared(input_np, [&](const auto& np) {
    CGAL::estimate_mls_curvature<Tag>(cloud.index, CGAL::make_property_map(curvature), np);
  });
  step("estimate_mls_curvature");
  std::vector<RV::Feature_point<Kernel> > features;
  with_prepared(input_np, [&](const auto& np) {
    CGAL::detect_ridge_valley_points<Tag>(cloud.index, std::back_inserter(features), np);
  });
  step("detect_ridge_valley_points");
  std::vector<RV::Feature_line<Kernel> > lines;
  CGAL::extract_ridge_valley_lines(features, std::back_inserter(lines));
  timer.reset();
  with_prepared(RV_np::point_map(CGAL::make_property_map(cloud.points))
                  .normal_map(CGAL::make_property_map(cloud.normals))
                  .enhancement_mode(RV::Enhancement_mode::CAD),
                [&](const auto& np) { CGAL::enhance_features<Tag>(cloud.index, lines, np); });
  step("enhance_features");
  for (const auto& c : curvature) run.values.push_back(c.mean_curvature);
  for (const auto& f : features) run.values.push_back(f.position.x());
  for (const Point& p : cloud.points) run.values.push_back(p.z());
  return run;
}

double jet_normals_seconds(Cloud cloud)
{
  CGAL::Real_timer timer;
  timer.start();
  CGAL::jet_estimate_normals<Tag>(cloud.index, 18,
                                  CGAL::parameters::point_map(CGAL::make_property_map(cloud.points))
                                    .normal_map(CGAL::make_property_map(cloud.normals)));
  return timer.time();
}

template <typename NP>
void compare(const Cloud& cloud, const NP& input_np, const char* normals, unsigned int threads, double jet)
{
  const Run alone = three_calls(cloud, input_np, false);
  const Run shared = three_calls(cloud, input_np, true);
  const std::size_t n = cloud.points.size();
  for (const Run* r : {&alone, &shared})
    for (const auto& s : r->seconds)
      std::printf("%s, %s, %zu, %u, %.3f\n", s.first.c_str(), normals, n, threads, s.second);
  std::printf("total_each_call_prepares, %s, %zu, %u, %.3f\n", normals, n, threads, alone.total());
  std::printf("total_prepared_once, %s, %zu, %u, %.3f\n", normals, n, threads, shared.total());
  std::printf("ratio_prepared_once_over_each_call, %s, %zu, %u, %.3f\n", normals, n, threads, shared.total() / alone.total());
  std::printf("ratio_total_over_jet_normals, %s, %zu, %u, %.3f (each call), %.3f (prepared once)\n", normals, n, threads,
              alone.total() / jet, shared.total() / jet);
  std::printf("same_results, %s, %zu, %u, %s\n", normals, n, threads, alone.values == shared.values ? "yes" : "NO");
}

int main(int argc, char** argv)
{
  std::size_t n = 1000000;
  unsigned int threads = 2, seed = 1;
  std::string normals = "both", kind = "uniform";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--n") n = std::size_t(std::atof(v.c_str()));
    else if (a == "--threads") threads = unsigned(std::atoi(v.c_str()));
    else if (a == "--normals") normals = v;
    else if (a == "--seed") seed = unsigned(std::atoi(v.c_str()));
    else if (a == "--cloud") kind = v;
    else { std::fprintf(stderr, "unknown option %s\n", a.c_str()); return 2; }
  }
#ifdef CGAL_LINKED_WITH_TBB
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
#else
  threads = 1;
#endif
  const Cloud cloud = rounded_box(n, seed, kind);
  const double jet = jet_normals_seconds(cloud);
  std::printf("# %s cloud; step, normals, N, threads, seconds\n", kind.c_str());
  std::printf("jet_estimate_normals, -, %zu, %u, %.3f\n", cloud.points.size(), threads, jet);
  const auto points = RV_np::point_map(CGAL::make_property_map(cloud.points));
  if (normals != "estimated") compare(cloud, points.normal_map(CGAL::make_property_map(cloud.normals)), "given", threads, jet);
  if (normals != "given") compare(cloud, points, "estimated", threads, jet);
  return 0;
}
