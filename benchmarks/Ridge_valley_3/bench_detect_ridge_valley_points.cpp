// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Benchmark of CGAL::detect_ridge_valley_points() (normals given, default parameters) and of
// CGAL::extract_ridge_valley_lines() on its output, against CGAL::jet_estimate_normals() (k = 18) on the
// same generated cloud, in the same process.
//
//   bench_detect_ridge_valley_points [--n N[,N...]] [--tags seq,par] [--repeat R] [--threads T]
//                                    [--surface sine_ridge|height_field|sphere|torus] [--seed S]
//
// Default surface: the paper's z = 2 sin(x) (1 + y/10) over [0, 2 pi] x [0, pi], jittered grid (jitter 0.1
// of a step), analytic normals (bench::sine_ridge()).
//
// Performance lines (one per measurement, then one ratio line per N and thread count):
//   function, N, threads, seconds, us_per_point, peak_rss_MiB
//   ratio_detect_over_jet, N, threads, value
//   feature_points, N, threads, count, ridges, valleys
//   feature_lines, N, threads, count, ridges, valleys, nodes
// Lines starting with '#' are comments. `seconds` is the minimum over --repeat runs; us_per_point is per input
// point for all three functions (also for extract_ridge_valley_lines(), whose input is the feature points).
// extract_ridge_valley_lines() has no ConcurrencyTag: its threads column is 1, it is run on the output of the
// detection of the same block, with its defaults (link lengths from the spacing of the scale that found each
// feature point). rho = 7/6 * compute_average_spacing(k = 6) (the package's definition: mean distance to the
// 6 nearest *other* points) is printed for reference.
// peak_rss_MiB: getrusage(RUSAGE_SELF).ru_maxrss, reset before each measurement through /proc/self/clear_refs
// after malloc_trim() (as in bench_estimate_mls_curvature.cpp); a comment says so if the reset fails, then
// run one N per process (run_detect_benchmarks.sh does so in any case).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/detect_ridge_valley_points.h>
#include <CGAL/extract_ridge_valley_lines.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/compute_average_spacing.h>
#include <CGAL/property_map.h>
#include <CGAL/Random.h>
#include <CGAL/Real_timer.h>
#include <CGAL/tags.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#include <tbb/task_arena.h>
#endif

#include <sys/resource.h>
#include <unistd.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "bench_memory.h"
#include "bench_surfaces.h"

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef Kernel::Vector_3 Vector;
typedef CGAL::Ridge_valley_3::Feature_point<Kernel> Feature_point;
typedef CGAL::Ridge_valley_3::Feature_line<Kernel> Feature_line;
typedef CGAL::Ridge_valley_3::Feature_type Feature_type;
namespace RV_np = CGAL::Ridge_valley_3::parameters;

// ---------------------------------------------------------------------------------------------
// Memory (same method as bench_estimate_mls_curvature.cpp)

using bench::cpu_seconds;
using bench::current_rss_mib;
using bench::peak_rss_mib;
using bench::start_memory_measurement;

// ---------------------------------------------------------------------------------------------
// Input

struct Cloud
{
  std::vector<std::size_t> indices;
  std::vector<Point> points;
  std::vector<Vector> normals;  // analytic
  std::size_t size() const { return points.size(); }
};

static Cloud make_cloud(const std::vector<bench::Sample>& samples)
{
  Cloud c;
  c.indices.resize(samples.size());
  c.points.reserve(samples.size());
  c.normals.reserve(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const bench::Sample& s = samples[i];
    c.indices[i] = i;
    c.points.emplace_back(s.p[0], s.p[1], s.p[2]);
    c.normals.emplace_back(s.n[0], s.n[1], s.n[2]);
  }
  return c;
}

// ---------------------------------------------------------------------------------------------
// Options

struct Options
{
  std::vector<std::size_t> sizes;
  bool sequential = true, parallel = true;
  int repeat = 1;
  int threads = 0;  // 0: TBB's default
  std::string surface = "sine_ridge";
  unsigned int seed = 42;
};

static std::size_t parse_size(const std::string& s)
{
  double v = std::atof(s.c_str());
  const char last = s.empty() ? ' ' : s.back();
  if (last == 'k' || last == 'K') v *= 1e3;
  if (last == 'm' || last == 'M') v *= 1e6;
  return std::size_t(v + 0.5);
}

static bool parse_options(int argc, char** argv, Options& o)
{
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--n" && has_value) {
      for (const std::string& s : bench::split_list(argv[++i])) o.sizes.push_back(parse_size(s));
    } else if (a == "--tags" && has_value) {
      const std::string t = argv[++i];
      o.sequential = t.find("seq") != std::string::npos;
      o.parallel = t.find("par") != std::string::npos;
    } else if (a == "--repeat" && has_value) {
      o.repeat = (std::max)(1, std::atoi(argv[++i]));
    } else if (a == "--threads" && has_value) {
      o.threads = std::atoi(argv[++i]);
    } else if (a == "--surface" && has_value) {
      o.surface = argv[++i];
    } else if (a == "--seed" && has_value) {
      o.seed = unsigned(std::atoi(argv[++i]));
    } else {
      std::fprintf(stderr, "unknown or incomplete option %s (see the comment at the top of the source)\n", a.c_str());
      return false;
    }
  }
  if (o.sizes.empty()) o.sizes = {10000, 100000, 1000000};
  return true;
}

// ---------------------------------------------------------------------------------------------
// Performance

template <typename Tag>
int thread_count()
{
#ifdef CGAL_LINKED_WITH_TBB
  if (std::is_same<Tag, CGAL::Parallel_tag>::value)
    return tbb::this_task_arena::max_concurrency();
#endif
  return 1;
}

struct Timing
{
  double seconds = std::numeric_limits<double>::infinity();  // wall clock, best run
  double cpu = 0.;                                            // CPU seconds of that run, all threads
};

template <typename Call>
Timing time_min(int repeat, const Call& call)
{
  Timing best;
  for (int r = 0; r < repeat; ++r) {
    const double cpu0 = cpu_seconds();
    CGAL::Real_timer timer;
    timer.start();
    call();
    timer.stop();
    if (timer.time() < best.seconds) { best.seconds = timer.time(); best.cpu = cpu_seconds() - cpu0; }
  }
  return best;
}

static void print_line(const char* function, std::size_t N, int threads, const Timing& t, double resident_before)
{
  const double peak = peak_rss_mib();
  std::printf("%s, %zu, %d, %.6f, %.4f, %.1f\n", function, N, threads, t.seconds, 1e6 * t.seconds / double(N), peak);
  std::printf("#   cpu %.3f s, resident before the call %.1f MiB", t.cpu, resident_before);
  if (bench::peak_reset_works()) std::printf(", peak above it %.1f MiB", (std::max)(0., peak - resident_before));
  std::printf("\n");
  std::fflush(stdout);
}

template <typename Tag>
void run_performance(Cloud& cloud, const Options& o)
{
  const std::size_t N = cloud.size();
  const int threads = thread_count<Tag>();
  const auto point_map = CGAL::make_property_map(cloud.points);
  const auto normal_map = CGAL::make_property_map(cloud.normals);

  // (a) detection with the analytic normals, default parameters
  std::vector<Feature_point> features;
  double before = start_memory_measurement();
  const Timing detect = time_min(o.repeat, [&] {
    features.clear();
    CGAL::detect_ridge_valley_points<Tag>(cloud.indices, std::back_inserter(features),
                                          RV_np::point_map(point_map).normal_map(normal_map));
  });
  print_line("detect_ridge_valley_points", N, threads, detect, before);
  std::size_t ridges = 0;
  for (const Feature_point& f : features) ridges += f.type == Feature_type::RIDGE;
  std::printf("feature_points, %zu, %d, %zu, %zu, %zu\n", N, threads, features.size(), ridges,
              features.size() - ridges);

  // (b) lines from these feature points (link lengths from the spacing each feature point records)
  std::vector<Feature_line> lines;
  before = start_memory_measurement();
  const Timing extract = time_min(o.repeat, [&] {
    lines.clear();
    CGAL::extract_ridge_valley_lines(features, std::back_inserter(lines));
  });
  print_line("extract_ridge_valley_lines", N, 1, extract, before);
  std::size_t line_ridges = 0, nodes = 0;
  for (const Feature_line& l : lines) {
    line_ridges += l.type == Feature_type::RIDGE;
    nodes += l.nodes.size();
  }
  std::printf("feature_lines, %zu, %d, %zu, %zu, %zu, %zu\n", N, threads, lines.size(), line_ridges,
              lines.size() - line_ridges, nodes);
  features.clear(); features.shrink_to_fit();
  lines.clear(); lines.shrink_to_fit();

  // (c) jet normals, k = 18, on the same points
  std::vector<Vector> jet_normals(N);
  before = start_memory_measurement();
  const Timing jet = time_min(o.repeat, [&] {
    CGAL::jet_estimate_normals<Tag>(cloud.indices, 18,
                                    CGAL::parameters::point_map(point_map)
                                      .normal_map(CGAL::make_property_map(jet_normals)));
  });
  print_line("jet_estimate_normals", N, threads, jet, before);

  std::printf("ratio_detect_over_jet, %zu, %d, %.3f\n", N, threads, detect.seconds / jet.seconds);
  std::printf("ratio_detect_plus_lines_over_jet, %zu, %d, %.3f\n", N, threads,
              (detect.seconds + extract.seconds) / jet.seconds);
  std::fflush(stdout);
}

int main(int argc, char** argv)
{
  Options o;
  if (!parse_options(argc, argv, o)) return EXIT_FAILURE;
#ifdef CGAL_LINKED_WITH_TBB
  std::unique_ptr<tbb::global_control> limit;
  if (o.threads > 0)
    limit.reset(new tbb::global_control(tbb::global_control::max_allowed_parallelism, std::size_t(o.threads)));
#endif
  double load[3] = {0., 0., 0.};
  if (getloadavg(load, 3) < 1) load[0] = -1.;
  std::printf("# surface %s, seed %u, repeat %d (seconds = min), load average at start %.2f\n", o.surface.c_str(),
              o.seed, o.repeat, load[0]);
  std::printf("# function, N, threads, seconds, us_per_point, peak_rss_MiB\n");
  for (std::size_t N : o.sizes) {
    CGAL::Random rnd(o.seed);
    Cloud cloud = make_cloud(bench::make_surface(o.surface, N, rnd));
    const double rho = 7. / 6. * CGAL::compute_average_spacing<CGAL::Parallel_if_available_tag>(
                                   cloud.indices, 6, CGAL::parameters::point_map(CGAL::make_property_map(cloud.points)));
    std::printf("# N %zu: average spacing %.6g, input resident %.1f MiB\n", cloud.size(), rho, current_rss_mib());
    if (o.sequential) run_performance<CGAL::Sequential_tag>(cloud, o);
#ifdef CGAL_LINKED_WITH_TBB
    if (o.parallel) run_performance<CGAL::Parallel_tag>(cloud, o);
#else
    if (o.parallel) std::printf("# Parallel_tag skipped: not linked with TBB\n");
#endif
  }
  return EXIT_SUCCESS;
}
