// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Benchmark of CGAL::estimate_mls_curvature() against CGAL::jet_estimate_normals() (k = 18) on the same
// generated cloud, and (--quality) accuracy of the mean curvature against analytic truth.
//
//   bench_estimate_mls_curvature [--n N[,N...]] [--tags seq,par] [--repeat R] [--threads T]
//                                [--surface height_field|sphere|torus] [--shuffle] [--seed S] [--dump FILE]
//                                [--only mls|jet] [--radius-factor F]
//   bench_estimate_mls_curvature --quality [--n N[,N...]] [--seed S] [--radius-factor F]
//
// Performance lines (one per measurement, then one ratio line per N and thread count):
//   function, N, k_or_radius, threads, seconds, us_per_point, peak_rss_MiB
//   ratio_mls_over_jet, N, threads, value
// Lines starting with '#' are comments. `seconds` is the minimum over --repeat runs. estimate_mls_curvature()
// takes a radius, not k: its k_or_radius column is the default radius 3 * average spacing (rho, the mean distance
// of a point to its 6 nearest other points, as the function computes it).
// peak_rss_MiB is getrusage(RUSAGE_SELF).ru_maxrss. Before each measurement, freed heap is returned to the system
// (malloc_trim) and the kernel's peak counter is reset through /proc/self/clear_refs (Linux >= 4.0), so the value
// is the process peak during that measurement, the input cloud and the output storage included (a comment line
// gives the resident size before the call and the peak above it). If the reset fails, a comment says so and the
// value is monotone over the process: then run one N per process (run_benchmarks.sh does so in any case).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/estimate_mls_curvature.h>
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
typedef CGAL::Ridge_valley_3::Mls_curvature<Kernel> Curvature;
typedef CGAL::Ridge_valley_3::Fit_status Fit_status;
namespace RV_np = CGAL::Ridge_valley_3::parameters;

// ---------------------------------------------------------------------------------------------
// Memory

using bench::cpu_seconds;
using bench::current_rss_mib;
using bench::peak_rss_mib;
using bench::start_memory_measurement;

// ---------------------------------------------------------------------------------------------
// Input: the range is a vector of indices, point and normal maps read plain vectors (as a
// CGAL::Point_set_3 would), so the clouds given to both functions are the same.

struct Cloud
{
  std::vector<std::size_t> indices;
  std::vector<Point> points;
  std::vector<Vector> normals;  // analytic
  std::vector<double> H;        // analytic mean curvature
  std::size_t size() const { return points.size(); }
};

static Cloud make_cloud(const std::vector<bench::Sample>& samples, bool shuffle, CGAL::Random& rnd)
{
  std::vector<std::size_t> order(samples.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  if (shuffle)
    for (std::size_t i = order.size(); i > 1; --i)
      std::swap(order[i - 1], order[std::size_t(rnd.get_int(0, int(i)))]);
  Cloud c;
  c.indices.resize(samples.size());
  c.points.reserve(samples.size());
  c.normals.reserve(samples.size());
  c.H.reserve(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const bench::Sample& s = samples[order[i]];
    c.indices[i] = i;
    c.points.emplace_back(s.p[0], s.p[1], s.p[2]);
    c.normals.emplace_back(s.n[0], s.n[1], s.n[2]);
    c.H.push_back(s.H);
  }
  return c;
}

// ---------------------------------------------------------------------------------------------
// Options

struct Options
{
  std::vector<std::size_t> sizes;
  bool sequential = true, parallel = true;
  bool run_mls = true, run_jet = true;  // --only mls|jet, e.g. to profile one function
  int repeat = 1;
  int threads = 0;  // 0: TBB's default
  std::string surface = "height_field";
  bool shuffle = false;
  bool quality = false;
  unsigned int seed = 42;
  std::string dump;
  double radius_factor = 0.;  // --radius-factor F: neighbor_radius = F * average spacing (0: the default, 3)
};

static std::size_t parse_size(const std::string& s)
{
  // accepts 10000, 10k, 1M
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
    } else if (a == "--only" && has_value) {
      const std::string f = argv[++i];
      o.run_mls = f == "mls";
      o.run_jet = f == "jet";
    } else if (a == "--repeat" && has_value) {
      o.repeat = (std::max)(1, std::atoi(argv[++i]));
    } else if (a == "--threads" && has_value) {
      o.threads = std::atoi(argv[++i]);
    } else if (a == "--surface" && has_value) {
      o.surface = argv[++i];
    } else if (a == "--seed" && has_value) {
      o.seed = unsigned(std::atoi(argv[++i]));
    } else if (a == "--dump" && has_value) {
      o.dump = argv[++i];
    } else if (a == "--radius-factor" && has_value) {
      o.radius_factor = std::atof(argv[++i]);
    } else if (a == "--shuffle") {
      o.shuffle = true;
    } else if (a == "--quality") {
      o.quality = true;
    } else {
      std::fprintf(stderr, "unknown or incomplete option %s (see the comment at the top of the source)\n", a.c_str());
      return false;
    }
  }
  if (o.sizes.empty()) {
    if (o.quality) o.sizes = {2000, 8000, 32000, 128000};
    else o.sizes = {10000, 100000, 1000000};
  }
  return true;
}

/*
  The average spacing rho of estimate_mls_curvature(): the mean distance to the 6 nearest *other* points.
  CGAL::compute_average_spacing(k = 6) sums the same 6 distances but divides by k + 1 = 7 (the query point
  itself is counted, at distance 0), so it gives 6/7 of rho.
*/
template <typename Tag>
double package_average_spacing(const Cloud& cloud)
{
  return 7. / 6. * CGAL::compute_average_spacing<Tag>(
                     cloud.indices, 6, CGAL::parameters::point_map(CGAL::make_property_map(cloud.points)));
}

#include "Quality/mls_curvature_quality.h"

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

static void dump_curvatures(const std::string& file, std::size_t N, int threads, const std::vector<Curvature>& c)
{
  FILE* f = std::fopen(file.c_str(), "a");
  if (!f) { std::fprintf(stderr, "cannot write %s\n", file.c_str()); return; }
  std::fprintf(f, "# N %zu threads %d: mean gaussian k_max k_min max_direction min_direction normal\n", N, threads);
  for (const Curvature& x : c) {
    std::fprintf(f, "%.17g %.17g %.17g %.17g", x.mean_curvature, x.gaussian_curvature, x.k_max, x.k_min);
    for (const Vector* v : {&x.max_direction, &x.min_direction, &x.normal})
      std::fprintf(f, " %.17g %.17g %.17g", v->x(), v->y(), v->z());
    std::fprintf(f, "\n");
  }
  std::fclose(f);
}

struct Timing
{
  double seconds = std::numeric_limits<double>::infinity();  // wall clock, best run
  double cpu = 0.;                                            // CPU seconds of that run, all threads
};

/// times `call` `repeat` times with CGAL::Real_timer and keeps the fastest run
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

/// prints the measurement line and, as a comment, the CPU time (wall > CPU / threads means the machine
/// was shared) and what was resident before the call (input and output storage)
static void print_line(const char* function, std::size_t N, double k_or_radius, int threads, const Timing& t,
                       double resident_before)
{
  const double peak = peak_rss_mib();
  std::printf("%s, %zu, %.6g, %d, %.6f, %.4f, %.1f\n", function, N, k_or_radius, threads, t.seconds,
              1e6 * t.seconds / double(N), peak);
  std::printf("#   cpu %.3f s", t.cpu);
  if (bench::peak_reset_works())
    std::printf(", resident before the call %.1f MiB, peak above it %.1f MiB", resident_before,
                (std::max)(0., peak - resident_before));
  std::printf("\n");
  std::fflush(stdout);
}

template <typename Tag>
void run_performance(Cloud& cloud, double radius, const Options& o)
{
  const std::size_t N = cloud.size();
  const int threads = thread_count<Tag>();
  const auto point_map = CGAL::make_property_map(cloud.points);
  const auto normal_map = CGAL::make_property_map(cloud.normals);
  Timing mls, jet;

  if (o.run_mls) {
    // (a) MLS curvature with the analytic normals, default parameters
    std::vector<Curvature> curvatures(N);  // the caller's output storage, allocated outside the timing
    const double before = start_memory_measurement();
    mls = time_min(o.repeat, [&] {
      if (o.radius_factor > 0.)
        CGAL::estimate_mls_curvature<Tag>(cloud.indices, CGAL::make_property_map(curvatures),
                                          RV_np::point_map(point_map).normal_map(normal_map).neighbor_radius(radius));
      else  // default parameters: the radius is found inside, as a user would leave it
        CGAL::estimate_mls_curvature<Tag>(cloud.indices, CGAL::make_property_map(curvatures),
                                          RV_np::point_map(point_map).normal_map(normal_map));
    });
    print_line("estimate_mls_curvature", N, radius, threads, mls, before);
    if (!o.dump.empty()) dump_curvatures(o.dump, N, threads, curvatures);
  }

  if (o.run_jet) {
    // (b) jet normals, k = 18, on the same points
    std::vector<Vector> jet_normals(N);
    const double before = start_memory_measurement();
    jet = time_min(o.repeat, [&] {
      CGAL::jet_estimate_normals<Tag>(cloud.indices, 18,
                                      CGAL::parameters::point_map(point_map)
                                        .normal_map(CGAL::make_property_map(jet_normals)));
    });
    print_line("jet_estimate_normals", N, 18, threads, jet, before);
  }

  if (o.run_mls && o.run_jet) {
    std::printf("ratio_mls_over_jet, %zu, %d, %.3f\n", N, threads, mls.seconds / jet.seconds);
    std::fflush(stdout);
  }
}

static int run_performance_all(const Options& o)
{
  double load[3] = {0., 0., 0.};
  if (getloadavg(load, 3) < 1) load[0] = -1.;
  std::printf("# surface %s%s, seed %u, repeat %d (seconds = min), load average at start %.2f\n",
              o.surface.c_str(), o.shuffle ? " (shuffled)" : "", o.seed, o.repeat, load[0]);
  std::printf("# function, N, k_or_radius, threads, seconds, us_per_point, peak_rss_MiB\n");
  for (std::size_t N : o.sizes) {
    CGAL::Random rnd(o.seed);
    Cloud cloud = make_cloud(bench::make_surface(o.surface, N, rnd), o.shuffle, rnd);
    // the default radius of estimate_mls_curvature() is 3 rho (k_or_radius column)
    const double rho = package_average_spacing<CGAL::Parallel_if_available_tag>(cloud);
    std::printf("# N %zu: average spacing %.6g, input resident %.1f MiB\n", cloud.size(), rho, current_rss_mib());
    const double radius = (o.radius_factor > 0. ? o.radius_factor : 3.) * rho;
    if (o.sequential) run_performance<CGAL::Sequential_tag>(cloud, radius, o);
#ifdef CGAL_LINKED_WITH_TBB
    if (o.parallel) run_performance<CGAL::Parallel_tag>(cloud, radius, o);
#else
    if (o.parallel) std::printf("# Parallel_tag skipped: not linked with TBB\n");
#endif
  }
  return EXIT_SUCCESS;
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
  return o.quality ? run_quality(o) : run_performance_all(o);
}
