// Tests of CGAL::detect_ridge_valley_points() against analytic ground truth:
//  (1) the paper's surface z = 2 sin x (1 + y/10) (Fig. 5): position, type and coverage of the
//      two feature lines, and point count versus a curvature-threshold baseline;
//  (2) two close parallel ridges (Fig. 4 / Fig. 8): screening on versus off;
//  (3) plane, sphere, cylinder: no feature point;
//  (4) Gaussian noise of 0.2 rho, estimated normals: precision;
//  (5) kernels, Sequential_tag versus Parallel_tag, named parameters, callbacks, degenerate input.
// Ground truth comes from the surface equations only, never from the package.
//
// Sampling: surfaces are sampled uniformly on the surface, with a seeded uniform jitter of 10 % of
// the step (run with the default r = 3 rho) or 30 % (run with r = 6 rho). At the default Gaussian
// width h = rho, the MLS curvature of a 30 %-jittered cylinder has a relative noise of about 15 %
// (4 % at 10 % jitter), more than the 10 % curvature variation across r that the sine ridge shows at
// this density, so that combination cannot be decided at r = 3 rho (documented in the function).
// Set RV3_DUMP_DIR=<dir> to write the clouds and their feature points as CSV files for pictures.

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Random.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/detect_ridge_valley_points.h>
#include <CGAL/extract_ridge_valley_lines.h>
#include <CGAL/estimate_mls_curvature.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <iterator>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <random>
#include <set>
#include <vector>

#include "test_utils.h"  // CHECK: a check that survives Release builds

#include <rv3_samples/random_rounded_box.h>

#include "mesh_cases.h"  // benchmarks/Ridge_valley_3/Quality: the blurred CAD mesh case and its scores

namespace RV = CGAL::Ridge_valley_3;
namespace RV_np = CGAL::Ridge_valley_3::parameters;
typedef CGAL::Simple_cartesian<double> Sc;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
typedef CGAL::Exact_predicates_exact_constructions_kernel Epeck;


const double PI = 3.14159265358979323846;

// ------------------------------------------------------------------------------------------------
// Samples and ground truth

struct Sample { double p[3]; double n[3]; };

// A straight feature line segment a + t u, t in [0, len] (|u| = 1), and its type.
struct True_line
{
  double a[3], u[3], len;
  RV::Feature_type type;

  double distance(const double* q) const
  {
    double d[3] = {q[0] - a[0], q[1] - a[1], q[2] - a[2]};
    double t = d[0] * u[0] + d[1] * u[1] + d[2] * u[2];
    t = (std::max)(0., (std::min)(len, t));
    double s = 0.;
    for (int c = 0; c < 3; ++c) { const double e = q[c] - (a[c] + t * u[c]); s += e * e; }
    return std::sqrt(s);
  }
  void point(double t, double* q) const { for (int c = 0; c < 3; ++c) q[c] = a[c] + t * u[c]; }
};

double gaussian(CGAL::Random& rnd)  // Box-Muller
{
  const double u1 = rnd.get_double(1e-12, 1.), u2 = rnd.get_double(0., 1.);
  return std::sqrt(-2. * std::log(u1)) * std::cos(2. * PI * u2);
}

void set_unit(double* n, double x, double y, double z)
{
  const double l = std::sqrt(x * x + y * y + z * z);
  n[0] = x / l; n[1] = y / l; n[2] = z / l;
}

// Height field z = f(x, y) on [x0, x1] x [y0, y1], jittered grid of spacing s (uniform jitter of
// +-jitter s on each axis, seeded), with the analytic upward normal (-f_x, -f_y, 1).
template <typename F, typename Fx, typename Fy>
std::vector<Sample> sample_height_field(F f, Fx fx, Fy fy, double x0, double x1, double y0, double y1,
                                        double s, double jitter, unsigned int seed)
{
  CGAL::Random rnd(seed);
  std::vector<Sample> out;
  const int nx = int(std::floor((x1 - x0) / s + 0.5)), ny = int(std::floor((y1 - y0) / s + 0.5));
  for (int i = 0; i <= nx; ++i)
    for (int j = 0; j <= ny; ++j) {
      double x = x0 + i * s + rnd.get_double(-jitter, jitter) * s;
      double y = y0 + j * s + rnd.get_double(-jitter, jitter) * s;
      x = (std::max)(x0, (std::min)(x1, x));
      y = (std::max)(y0, (std::min)(y1, y));
      Sample smp;
      smp.p[0] = x; smp.p[1] = y; smp.p[2] = f(x, y);
      set_unit(smp.n, -fx(x, y), -fy(x, y), 1.);
      out.push_back(smp);
    }
  return out;
}

// The paper's surface of Fig. 5: z = 2 sin x (1 + y/10) on [0, 2 pi] x [0, pi]; ridge at x = pi/2
// (z = 2 (1 + y/10)), valley at x = 3 pi/2. Both lines are straight in 3D.
// Sampled uniformly on the surface (as in the paper), then jittered: columns are equally spaced in
// arc length along x (at the middle height factor 1 + pi/20; the flanks are steep, slope up to 2.6,
// so a grid uniform in x would be 2.5 times sparser across them than along y), rows every s in y;
// each sample moves by a uniform +-jitter s in both parameters. Normals are analytic.
std::vector<Sample> sine_surface(double s, double jitter, unsigned int seed)
{
  CGAL::Random rnd(seed);
  const double amp = 2. * (1. + PI / 20.);
  const int table = 20000;  // cumulative arc length of x -> (x, amp sin x), trapezoidal rule
  std::vector<double> arc(table + 1, 0.);
  for (int k = 1; k <= table; ++k) {
    const double x0 = 2. * PI * (k - 1) / table, x1 = 2. * PI * k / table;
    const double g0 = std::sqrt(1. + amp * amp * std::cos(x0) * std::cos(x0));
    const double g1 = std::sqrt(1. + amp * amp * std::cos(x1) * std::cos(x1));
    arc[k] = arc[k - 1] + 0.5 * (g0 + g1) * (x1 - x0);
  }
  auto x_of_arc = [&](double l) {
    l = (std::max)(0., (std::min)(arc[table], l));
    const std::size_t k = std::size_t(std::lower_bound(arc.begin(), arc.end(), l) - arc.begin());
    if (k == 0) return 0.;
    const double f = (l - arc[k - 1]) / (arc[k] - arc[k - 1]);
    return 2. * PI * (double(k - 1) + f) / table;
  };
  const int nx = int(std::floor(arc[table] / s + 0.5)), ny = int(std::floor(PI / s + 0.5));
  const double sx = arc[table] / nx, sy = PI / ny;
  std::vector<Sample> out;
  for (int i = 0; i <= nx; ++i)
    for (int j = 0; j <= ny; ++j) {
      const double x = x_of_arc((i + rnd.get_double(-jitter, jitter)) * sx);
      const double y = (std::max)(0., (std::min)(PI, (j + rnd.get_double(-jitter, jitter)) * sy));
      const double a = 1. + y / 10.;
      Sample smp;
      smp.p[0] = x; smp.p[1] = y; smp.p[2] = 2. * std::sin(x) * a;
      set_unit(smp.n, -2. * std::cos(x) * a, -0.2 * std::sin(x), 1.);
      out.push_back(smp);
    }
  return out;
}

std::vector<True_line> sine_surface_lines()
{
  const double l = std::sqrt(1. + 0.04);
  const True_line ridge = {{PI / 2., 0., 2.}, {0., 1. / l, 0.2 / l}, PI * l, RV::Feature_type::RIDGE};
  const True_line valley = {{3. * PI / 2., 0., -2.}, {0., 1. / l, -0.2 / l}, PI * l, RV::Feature_type::VALLEY};
  return {ridge, valley};
}

// rho as the package defines it (test_utils.h)
double spacing_of(const std::vector<Sample>& samples)
{
  std::vector<Sc::Point_3> pts;
  for (const Sample& s : samples) pts.push_back(Sc::Point_3(s.p[0], s.p[1], s.p[2]));
  return test::reference_spacing(pts);
}

// ------------------------------------------------------------------------------------------------
// Running the function

// A feature point in double, for comparisons across kernels.
struct Fp
{
  double p[3], n[3], t[3], side[2][3];
  RV::Feature_type type;
  double strength, epd, spacing;
  std::size_t source;
  bool operator==(const Fp& o) const
  {
    for (int c = 0; c < 3; ++c)
      if (p[c] != o.p[c] || n[c] != o.n[c] || t[c] != o.t[c] || side[0][c] != o.side[0][c] ||
          side[1][c] != o.side[1][c])
        return false;
    return type == o.type && strength == o.strength && epd == o.epd && spacing == o.spacing && source == o.source;
  }
};

struct Run
{
  std::vector<Fp> features;
  std::vector<double> epd;   // per input point
  std::vector<double> mean;  // MLS mean curvature per input point (curvature_map)
  std::vector<std::vector<Fp> > lines;  // the nodes of the feature lines (extract_ridge_valley_lines(), defaults)
};

template <typename Kernel>
Fp to_fp(const RV::Feature_point<Kernel>& f)
{
  Fp o;
  o.p[0] = CGAL::to_double(f.position.x()); o.p[1] = CGAL::to_double(f.position.y()); o.p[2] = CGAL::to_double(f.position.z());
  o.n[0] = CGAL::to_double(f.normal.x()); o.n[1] = CGAL::to_double(f.normal.y()); o.n[2] = CGAL::to_double(f.normal.z());
  o.t[0] = CGAL::to_double(f.tangent.x()); o.t[1] = CGAL::to_double(f.tangent.y()); o.t[2] = CGAL::to_double(f.tangent.z());
  for (int k = 0; k < 2; ++k) {
    o.side[k][0] = CGAL::to_double(f.side_normals[k].x());
    o.side[k][1] = CGAL::to_double(f.side_normals[k].y());
    o.side[k][2] = CGAL::to_double(f.side_normals[k].z());
  }
  o.type = f.type;
  o.strength = CGAL::to_double(f.strength);
  o.epd = CGAL::to_double(f.epd);
  o.spacing = CGAL::to_double(f.spacing);
  o.source = f.source_index;
  return o;
}

template <typename Kernel, typename Concurrency = CGAL::Sequential_tag,
          typename ExtraNP = RV_np::Default_named_parameters>
Run run(const std::vector<Sample>& samples, bool with_normals, const ExtraNP& extra = RV_np::default_values())
{
  typedef typename Kernel::Point_3 Point;
  typedef typename Kernel::Vector_3 Vector;
  CGAL::Point_set_3<Point> ps;
  if (with_normals) ps.add_normal_map();
  for (const Sample& s : samples) {
    const Point p(s.p[0], s.p[1], s.p[2]);
    if (with_normals) ps.insert(p, Vector(s.n[0], s.n[1], s.n[2])); else ps.insert(p);
  }
  auto epd = ps.template add_property_map<typename Kernel::FT>("epd", -1.).first;
  auto curv = ps.template add_property_map<RV::Mls_curvature<Kernel> >("curvature").first;
  std::vector<RV::Feature_point<Kernel> > found;
  CGAL::detect_ridge_valley_points<Concurrency>(
    ps, std::back_inserter(found),
    RV_np::combine(RV_np::combine(ps.parameters(), extra), RV_np::epd_map(epd).curvature_map(curv)));
  Run r;
  for (const auto& f : found) r.features.push_back(to_fp(f));
  std::vector<RV::Feature_line<Kernel> > lines;
  CGAL::extract_ridge_valley_lines(found, std::back_inserter(lines));
  for (const auto& l : lines) {
    r.lines.emplace_back();
    for (const auto& nd : l.nodes) {
      Fp x;
      x.p[0] = CGAL::to_double(nd.position.x()); x.p[1] = CGAL::to_double(nd.position.y()); x.p[2] = CGAL::to_double(nd.position.z());
      r.lines.back().push_back(x);
    }
  }
  for (auto i : ps) {
    r.epd.push_back(CGAL::to_double(epd[i]));
    r.mean.push_back(CGAL::to_double(curv[i].mean_curvature));
  }
  return r;
}

// ------------------------------------------------------------------------------------------------
// Measures against the true lines

// Fraction of the true lines' length (sampled every rho/4, a border band of `band` cut at both ends)
// lying within `tol` of a point of `pts` of the line's type.
double coverage(const True_line& line, const std::vector<const double*>& pts, double tol, double band, double step)
{
  int covered = 0, total = 0;
  for (double t = band; t <= line.len - band + 1e-12; t += step) {
    double q[3];
    line.point(t, q);
    ++total;
    for (const double* p : pts) {
      const double d2 = (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]);
      if (d2 <= tol * tol) { ++covered; break; }
    }
  }
  return total > 0 ? double(covered) / double(total) : 0.;
}

std::vector<const double*> positions_of_type(const std::vector<Fp>& f, RV::Feature_type type)
{
  std::vector<const double*> out;
  for (const Fp& x : f)
    if (x.type == type) out.push_back(x.p);
  return out;
}

// The lesser coverage of the sine surface's ridge (lines[0]) by its ridge points and of its valley
// (lines[1]) by its valley points.
double ridge_valley_coverage(const std::vector<True_line>& lines, const std::vector<Fp>& f, double tol, double band,
                             double step)
{
  return (std::min)(coverage(lines[0], positions_of_type(f, RV::Feature_type::RIDGE), tol, band, step),
                    coverage(lines[1], positions_of_type(f, RV::Feature_type::VALLEY), tol, band, step));
}

// Fraction of feature points within `tol` of a true line of their own type.
double precision(const std::vector<Fp>& f, const std::vector<True_line>& lines, double tol)
{
  if (f.empty()) return 0.;
  std::size_t good = 0;
  for (const Fp& x : f)
    for (const True_line& l : lines)
      if (l.type == x.type && l.distance(x.p) <= tol) { ++good; break; }
  return double(good) / double(f.size());
}

double max_distance(const std::vector<Fp>& f, const std::vector<True_line>& lines, double* mean_out = nullptr)
{
  double worst = 0., sum = 0.;
  for (const Fp& x : f) {
    double best = std::numeric_limits<double>::infinity();
    for (const True_line& l : lines)
      if (l.type == x.type) best = (std::min)(best, l.distance(x.p));
    worst = (std::max)(worst, best);
    sum += best;
  }
  if (mean_out) *mean_out = f.empty() ? 0. : sum / double(f.size());
  return worst;
}

// Optional dump for pictures: RV3_DUMP_DIR=/some/dir writes <name>.csv (x,y,z,kind,value) there.
void dump(const std::string& name, const std::vector<Sample>& samples, const Run& r)
{
  const char* dir = std::getenv("RV3_DUMP_DIR");
  if (!dir) return;
  std::ofstream out(std::string(dir) + "/" + name + ".csv");
  out.precision(10);
  for (std::size_t i = 0; i < samples.size(); ++i)
    out << samples[i].p[0] << ',' << samples[i].p[1] << ',' << samples[i].p[2] << ",0," << r.epd[i] << ','
        << r.mean[i] << '\n';
  for (const Fp& f : r.features)
    out << f.p[0] << ',' << f.p[1] << ',' << f.p[2] << ',' << (f.type == RV::Feature_type::RIDGE ? 1 : 2) << ','
        << f.epd << ',' << f.strength << '\n';
}

// ------------------------------------------------------------------------------------------------
// (1) The paper's surface (Fig. 5)

// The sine surface sampled every 0.04 along both parameters (291 x 80 samples, rho ~ 0.045; the
// feature is about 0.6 wide at half-peak curvature, 13 rho). `jitter`: sampling jitter in sampling
// steps; `radius_factor`: neighbor_radius in rho (0: the default 3 rho).
bool test_sine_surface(double jitter, double radius_factor, const std::string& label)
{
  const std::vector<Sample> samples = sine_surface(0.04, jitter, 1);
  const double rho = spacing_of(samples);
  const double r = radius_factor > 0. ? radius_factor * rho : 3. * rho;
  const std::vector<True_line> lines = sine_surface_lines();
  const Run run_result = radius_factor > 0. ? run<Sc>(samples, true, RV_np::neighbor_radius(r)) : run<Sc>(samples, true);
  const std::vector<Fp>& f = run_result.features;
  dump(label, samples, run_result);

  // Every feature point within rho of the true line of its type (section 3: "the potential feature
  // points found are distributed in the rho neighborhood of the real ones"): no tolerance beyond the paper's.
  double mean_err = 0.;
  const double worst = max_distance(f, lines, &mean_err);
  std::size_t n_ridge = 0, n_valley = 0;
  for (const Fp& x : f) (x.type == RV::Feature_type::RIDGE ? n_ridge : n_valley)++;
  // Coverage: a point of the true line (sampled every rho/4) is covered by a feature point of its
  // type within rho. A band of r is cut at both ends of the lines, where the neighbourhoods are
  // one-sided and the function declines to decide (border rule); the full-length value is printed.
  const double step = rho / 4.;
  const std::vector<const double*> ridge_pts = positions_of_type(f, RV::Feature_type::RIDGE);
  const std::vector<const double*> valley_pts = positions_of_type(f, RV::Feature_type::VALLEY);
  const double cov_r = coverage(lines[0], ridge_pts, rho, r, step), cov_v = coverage(lines[1], valley_pts, rho, r, step);
  const double full_r = coverage(lines[0], ridge_pts, rho, 0., step), full_v = coverage(lines[1], valley_pts, rho, 0., step);
  std::cout << "  " << label << ": N = " << samples.size() << ", rho = " << rho << ", r = " << r / rho
            << " rho, features " << f.size() << " (" << n_ridge << " ridge, " << n_valley << " valley), max distance "
            << worst / rho << " rho, mean " << mean_err / rho << " rho; coverage without border band: ridge "
            << cov_r << " valley " << cov_v << " (full length " << full_r << ", " << full_v << ")" << std::endl;
  CHECK(!f.empty());
  CHECK(worst < rho);
  CHECK(cov_r >= 0.95 && cov_v >= 0.95);
  // epd_map agrees with the output; features are sorted by source
  for (std::size_t k = 0; k < f.size(); ++k) {
    CHECK(run_result.epd[f[k].source] == f[k].epd && f[k].epd < rho);
    CHECK(k == 0 || f[k - 1].source < f[k].source);
  }
  // the heat map is small near the lines and large (or infinite) far from them
  std::size_t far = 0, far_small = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const double d = (std::min)(std::abs(samples[i].p[0] - PI / 2.), std::abs(samples[i].p[0] - 3. * PI / 2.));
    if (d > 4. * rho) { ++far; if (run_result.epd[i] < rho) ++far_small; }
  }
  CHECK(far_small == 0);

  // Baseline: threshold |mean curvature| (the same MLS curvature, from curvature_map); a point is a
  // ridge (valley) candidate when c >= T (c <= -T). T is the largest threshold whose candidates, at
  // their own positions, reach the same coverage as EPD on both lines.
  const double target = (std::min)(cov_r, cov_v);
  std::vector<double> thresholds;
  for (double c : run_result.mean) thresholds.push_back(std::abs(c));
  std::sort(thresholds.begin(), thresholds.end());
  auto baseline = [&](double T, double& cr, double& cv) {
    std::vector<const double*> ridge, valley;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (run_result.mean[i] >= T) ridge.push_back(samples[i].p);
      if (run_result.mean[i] <= -T) valley.push_back(samples[i].p);
    }
    cr = coverage(lines[0], ridge, rho, r, step);
    cv = coverage(lines[1], valley, rho, r, step);
    return ridge.size() + valley.size();
  };
  std::size_t lo = 0, hi = thresholds.size() - 1;  // coverage is non-increasing in T
  while (lo < hi) {
    const std::size_t mid = (lo + hi + 1) / 2;
    double cr, cv;
    baseline(thresholds[mid], cr, cv);
    if ((std::min)(cr, cv) >= target) lo = mid; else hi = mid - 1;
  }
  double bcr, bcv;
  const std::size_t n_baseline = baseline(thresholds[lo], bcr, bcv);
  std::cout << "  " << label << " baseline: T = " << thresholds[lo] << ", " << n_baseline << " points (coverage "
            << bcr << ", " << bcv << ") versus EPD " << f.size() << std::endl;
  CHECK((std::min)(bcr, bcv) >= target);
  // "far fewer": EPD keeps the points within rho of a line (about 2 per row of samples), the
  // threshold a band as wide as the strongest part of the line needs (the curvature grows with y).
  CHECK(double(f.size()) < 0.5 * double(n_baseline));
  return true;
}

// The paper's criterion alone (Detection_criterion::PAPER: one scale, r = 3 rho, tau = rho, screening,
// the implicit MLS curvature of equation (1), no acceptance rule, no noise handling) on the paper's
// surface of Fig. 5 (step 0.04, jitter 0.1, analytic normals). What section 3 promises, against the
// analytic lines: the lines are found whole (coverage within rho >= 0.95 on both, the border band of r
// left out, as for the default); and the EPD map of Fig. 5(d) is the distance to the curvature extremum
// across the line: defined at every sound fit (at >= 90 % of the points outside the border band; the
// default keeps it only at the accepted peaks), and within rho / 2 of the true distance across for
// >= 90 % of the points within 2 rho of a line. Then the default must place its points better than the
// paper's test alone (precision within rho), which is what its acceptance rules are for.
bool test_paper_criterion()
{
  const std::vector<Sample> samples = sine_surface(0.04, 0.1, 1);
  const double rho = spacing_of(samples), r = 3. * rho;
  const std::vector<True_line> lines = sine_surface_lines();
  const Run paper = run<Sc>(samples, true, RV_np::detection_criterion(RV::Detection_criterion::PAPER));
  const Run defaults = run<Sc>(samples, true);
  const double cov = ridge_valley_coverage(lines, paper.features, rho, r, rho / 4.);
  std::size_t inside = 0, defined = 0, near = 0, near_right = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const double x = samples[i].p[0], y = samples[i].p[1];
    if (x < r || x > 2. * PI - r || y < r || y > PI - r) continue;
    ++inside;
    const double e = paper.epd[i];
    if (std::isfinite(e) && e < 1e300) ++defined;
    const double across = (std::min)(std::abs(x - PI / 2.), std::abs(x - 3. * PI / 2.));
    if (across > 2. * rho) continue;
    ++near;
    if (std::abs(e - across) <= 0.5 * rho) ++near_right;
  }
  const double p_paper = precision(paper.features, lines, rho), p_default = precision(defaults.features, lines, rho);
  std::cout << "  paper's criterion: " << paper.features.size() << " feature points, coverage " << cov << ", precision "
            << p_paper << " (default " << p_default << ", " << defaults.features.size() << " points); EPD defined at "
            << defined << " of " << inside << " points, within rho/2 of the distance across at " << near_right << " of "
            << near << " points within 2 rho of a line" << std::endl;
  CHECK(cov >= 0.95);
  CHECK(double(defined) >= 0.9 * double(inside));
  CHECK(double(near_right) >= 0.9 * double(near));
  CHECK(p_default > p_paper);
  return true;
}

// The same surface four times denser (step 0.02: 92k points, rho ~ 0.0225). At r = 3 rho the curvature
// drop across the neighbourhood is four times smaller than at step 0.04 and sinks below the curvature
// noise, so the paper's single scale finds (almost) nothing; the coarser scales must recover the
// lines as well as the step-0.04 cloud gives them: every point within 2 rho (= the step-0.04 rho, the
// spacing of the scale that resolves this surface) of the right line, 95 % coverage at that distance.
bool test_sine_surface_dense()
{
  const std::vector<Sample> samples = sine_surface(0.02, 0.1, 5);
  const double rho = spacing_of(samples);
  const double tol = 2. * rho, band = 6. * rho, step = rho / 2.;
  const std::vector<True_line> lines = sine_surface_lines();
  auto score = [&](const std::vector<Fp>& f, double& worst, double& cov) {
    worst = max_distance(f, lines);
    cov = ridge_valley_coverage(lines, f, tol, band, step);
  };
  const Run multi = run<Sc>(samples, true);
  const Run single = run<Sc>(samples, true, RV_np::number_of_scales(1));
  double worst_m, cov_m, worst_s, cov_s;
  score(multi.features, worst_m, cov_m);
  score(single.features, worst_s, cov_s);
  std::size_t coarse = 0;
  for (const Fp& f : multi.features) if (f.spacing > 1.5 * rho) ++coarse;
  std::cout << "  dense sine (N = " << samples.size() << ", rho = " << rho << "): scales: " << multi.features.size()
            << " points (" << coarse << " from coarser scales), worst " << worst_m / rho << " rho, coverage " << cov_m
            << "; one scale: " << single.features.size() << " points, coverage " << cov_s << std::endl;
  CHECK(worst_m < tol);
  CHECK(cov_m >= 0.95);
  CHECK(cov_s < 0.2);  // the defect the scales repair (measured: 1 point)
  return true;
}

// ------------------------------------------------------------------------------------------------
// (2) Two close parallel ridges (Fig. 4, Fig. 8)

// Two raised-cosine bumps z = a (1 - cos(2 pi x / w)) / 2 on [0, 2w] (ridges at w/2 and 3w/2, a
// valley between them at w), flat beyond, sampled on a jittered grid of step s. The fit radius is
// 1.1 w, so that every neighbourhood of a ridge point holds the valley and the other ridge, as in
// Fig. 4 ("a large search radius").
bool test_close_ridges()
{
  const double s = 0.025, w = 16. * s, a = 0.03, k = 2. * PI / w;
  const double r = 1.1 * w;
  auto height = [&](double x) { return (x > 0. && x < 2. * w) ? 0.5 * a * (1. - std::cos(k * x)) : 0.; };
  auto slope = [&](double x) { return (x > 0. && x < 2. * w) ? 0.5 * a * k * std::sin(k * x) : 0.; };
  const double x0 = -r, x1 = 2. * w + r, y0 = 0., y1 = 6. * w;  // the lines are checked on [r, 6w - r]
  const std::vector<Sample> samples = sample_height_field(
    [&](double x, double) { return height(x); }, [&](double x, double) { return slope(x); },
    [](double, double) { return 0.; }, x0, x1, y0, y1, s, 0.1, 11);
  const double rho = spacing_of(samples);
  const double l = y1 - y0;
  const True_line ridge1 = {{0.5 * w, y0, a}, {0., 1., 0.}, l, RV::Feature_type::RIDGE};
  const True_line ridge2 = {{1.5 * w, y0, a}, {0., 1., 0.}, l, RV::Feature_type::RIDGE};
  const std::vector<True_line> ridges = {ridge1, ridge2};

  auto measure = [&](bool screening, const char* name, double& c1, double& c2, double& prec, std::size_t& count) {
    const Run run_result = run<Sc>(samples, true, RV_np::neighbor_radius(r).neighbor_screening(screening));
    dump(std::string("two_ridges_") + name, samples, run_result);
    std::vector<Fp> ridge_points;
    for (const Fp& x : run_result.features)
      if (x.type == RV::Feature_type::RIDGE) ridge_points.push_back(x);
    const std::vector<const double*> pts = positions_of_type(ridge_points, RV::Feature_type::RIDGE);
    c1 = coverage(ridge1, pts, rho, r, rho / 4.);  // border band of r at the ends of the lines
    c2 = coverage(ridge2, pts, rho, r, rho / 4.);
    prec = precision(ridge_points, ridges, rho);
    count = ridge_points.size();
    double mean = 0.;
    const double worst = max_distance(ridge_points, ridges, &mean);
    std::cout << "  two ridges, screening " << name << ": rho = " << rho << ", r = " << r / rho << " rho, "
              << count << " ridge points, coverage " << c1 << " / " << c2 << ", precision " << prec
              << ", max distance " << worst / rho << " rho" << std::endl;
  };
  double on1, on2, on_prec, off1, off2, off_prec;
  std::size_t on_count, off_count;
  measure(true, "on", on1, on2, on_prec, on_count);
  measure(false, "off", off1, off2, off_prec, off_count);
  // with screening, each ridge is found on its own, as on an isolated bump
  CHECK(on1 >= 0.95 && on2 >= 0.95 && on_prec == 1.);
  // without screening, the quadric fitted across both ridges and the valley misplaces the ridge
  // points (Fig. 8(c)): most of them lie farther than rho from both ridges (measured precision 0.19;
  // the ridges themselves are still covered, 1.00 / 0.96, by the few points that fall on them)
  CHECK(off_prec < 0.5);
  return true;
}

// Two Gaussian ridges 3 sigma apart, z = a (g(x - d/2) + g(x + d/2)), g(u) = exp(-u^2 / (2 sigma^2)),
// sigma = 3 s, d = 9 s, with Gaussian noise of 0.2 rho on every coordinate and no normals (estimated).
// Five lines 4.5 rho apart (the two crests, the valley between them, a valley at each outer foot):
// the next scale's r = 14 rho spans them all and cannot tell whether the finest scale sees noise
// (scale_agreement() 0.10), but the finest scale's points form lines (line_coherence() 0.998).
// Truth: the extrema of the profile's curvature f'' / (1 + f'^2)^(3/2), found on a 1e-5 grid.
bool test_noisy_close_ridges()
{
  const double s = 0.01, sigma = 3. * s, d = 9. * s, a = 0.03, W = 0.25, L = 1.25;
  auto profile = [&](double x, double* f1, double* f2) {
    double f = 0.;
    *f1 = *f2 = 0.;
    for (int k = -1; k <= 1; k += 2) {
      const double u = x - 0.5 * k * d, g = a * std::exp(-u * u / (2. * sigma * sigma));
      f += g;
      *f1 -= g * u / (sigma * sigma);
      *f2 += g * (u * u / (sigma * sigma) - 1.) / (sigma * sigma);
    }
    return f;
  };
  auto kappa = [&](double x) { double f1, f2; profile(x, &f1, &f2); return f2 / std::pow(1. + f1 * f1, 1.5); };
  std::vector<True_line> lines;
  const double h = 1e-5;
  for (double x = -W + h; x <= W - h; x += h) {
    const double k0 = kappa(x - h), k1 = kappa(x), k2 = kappa(x + h);
    if (std::abs(k1) < 1. || !((k1 > k0 && k1 >= k2) || (k1 < k0 && k1 <= k2))) continue;  // |k| < 1: the flat feet
    double f1, f2;
    lines.push_back({{x, 0., profile(x, &f1, &f2)}, {0., 1., 0.}, L,
                     k1 < 0. ? RV::Feature_type::RIDGE : RV::Feature_type::VALLEY});
  }
  std::vector<Sample> samples = sample_height_field(
    [&](double x, double) { double f1, f2; return profile(x, &f1, &f2); },
    [&](double x, double) { double f1, f2; profile(x, &f1, &f2); return f1; }, [](double, double) { return 0.; },
    -W, W, 0., L, s, 0.1, 5);
  const double rho = spacing_of(samples);
  CGAL::Random rnd(7);
  for (Sample& smp : samples)
    for (int c = 0; c < 3; ++c) smp.p[c] += 0.2 * rho * gaussian(rnd);
  const Run run_result = run<Sc>(samples, false, RV_np::average_spacing(rho));
  dump("noisy_two_ridges", samples, run_result);
  const std::vector<Fp>& f = run_result.features;
  const double prec = precision(f, lines, rho);
  double worst_cov = 1.;
  for (const True_line& line : lines) {  // border band 7 rho: the widened radius of the noisy finest scale
    const double c = coverage(line, positions_of_type(f, line.type), rho, 7. * rho, rho / 4.);
    std::cout << "    line x = " << line.a[0] << ": coverage " << c << std::endl;
    worst_cov = (std::min)(worst_cov, c);
  }
  std::cout << "  noisy close ridges (0.2 rho, estimated normals): " << lines.size() << " true lines, " << f.size()
            << " feature points, precision " << prec << ", least coverage of a line " << worst_cov << std::endl;
  // the quality benchmark's same surface (twice as long) scores F1 0.958-0.974 over three seeds;
  // 0.9 is the issue's noisy goal (grid seeds 5-8: least coverage 0.91-0.95, precision 0.98-0.99).
  // With the finest scale left out: precision 0.05, coverage 0-0.03.
  CHECK(lines.size() == 5);
  CHECK(prec >= 0.9);
  CHECK(worst_cov >= 0.9);
  return true;
}

// Issue 16: stray points far from the cloud change nothing. The sine surface (23k points, about 6
// units wide) with one point 10^3 diagonals above it, then with three points 10^6 diagonals away in
// three directions: the feature points' precision and coverage within 0.02 of the clean cloud's, and
// none of them near a stray point. A plain mean of the spacings let one point 10^4 away raise rho
// 14 times (not one feature point stayed within 0.04 of its line); the spacing leaves out points
// whose own spacing exceeds 10 medians (trimmed_mean_spacing()).
bool test_far_outliers()
{
  const std::vector<Sample> clean = sine_surface(0.04, 0.1, 1);
  const double rho = spacing_of(clean);
  const std::vector<True_line> lines = sine_surface_lines();
  double lo[3], hi[3];
  for (int c = 0; c < 3; ++c) { lo[c] = hi[c] = clean[0].p[c]; }
  for (const Sample& smp : clean)
    for (int c = 0; c < 3; ++c) { lo[c] = (std::min)(lo[c], smp.p[c]); hi[c] = (std::max)(hi[c], smp.p[c]); }
  const double diag = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                                (hi[2] - lo[2]) * (hi[2] - lo[2]));
  auto stray = [&](double x, double y, double z) { Sample smp = {{x, y, z}, {0., 0., 1.}}; return smp; };
  std::vector<Sample> one = clean, three = clean;
  one.push_back(stray(PI, PI / 2., 1e3 * diag));
  three.push_back(stray(1e6 * diag, 0., 0.));
  three.push_back(stray(0., -1e6 * diag, 0.));
  three.push_back(stray(0., 0., -1e6 * diag));
  for (bool with_normals : {true, false}) {
    double prec[3], cov[3];
    bool inside = true;
    const std::vector<Sample>* clouds[3] = {&clean, &one, &three};
    for (int k = 0; k < 3; ++k) {
      // average_spacing left to the default: it is what the stray points would spoil
      const std::vector<Fp> f = run<Sc>(*clouds[k], with_normals).features;
      prec[k] = precision(f, lines, rho);
      cov[k] = ridge_valley_coverage(lines, f, rho, 3. * rho, rho / 4.);
      for (const Fp& x : f)
        for (int c = 0; c < 3; ++c) inside = inside && x.p[c] >= lo[c] - rho && x.p[c] <= hi[c] + rho;
    }
    std::cout << "  far stray points, " << (with_normals ? "normals given" : "normals estimated")
              << ": precision / coverage clean " << prec[0] << " / " << cov[0] << ", one point 10^3 diagonals away "
              << prec[1] << " / " << cov[1] << ", three points 10^6 diagonals away " << prec[2] << " / " << cov[2]
              << std::endl;
    for (int k = 1; k < 3; ++k) {
      CHECK(std::abs(prec[k] - prec[0]) <= 0.02);
      CHECK(std::abs(cov[k] - cov[0]) <= 0.02);
    }
    CHECK(inside);
  }
  return true;
}

/*
  Uniform outliers (issue 16): 1 % and 5 % of the points of the sine surface, uniform in its bounding
  box, with random normals. Truth from the clean samples alone: an outlier farther than 3 rho from
  every clean sample lies at least 2.5 rho from the surface (the samples are at most rho / 2 from
  any surface point). Asserted: no clean sample is reported stray (Fit_status::STRAY_POINT) and at
  least 95 % of the far outliers are (the rule of internal/Input/Stray_points.h finds those beyond 1-1.5
  rho, except where several outliers lie close together); no feature point comes from an outlier;
  with 1 % of outliers, precision and coverage within 0.02 of the clean cloud's (issue 16's bound).
  With 5 % the nearer outliers (within about 1.5 rho, on no fit's scale distinguishable from a
  surface bump) cost the clean cloud's detection some precision: printed, not bounded here (the
  quality benchmark's sine+outliers0.05 row).
*/
bool test_uniform_outliers()
{
  const std::vector<Sample> clean = sine_surface(0.04, 0.1, 1);
  const double rho = spacing_of(clean);
  const std::vector<True_line> lines = sine_surface_lines();
  double lo[3], hi[3];
  for (int c = 0; c < 3; ++c) { lo[c] = hi[c] = clean[0].p[c]; }
  for (const Sample& smp : clean)
    for (int c = 0; c < 3; ++c) { lo[c] = (std::min)(lo[c], smp.p[c]); hi[c] = (std::max)(hi[c], smp.p[c]); }
  double prec0[2], cov0[2];
  for (int with_normals = 0; with_normals < 2; ++with_normals) {
    const std::vector<Fp> f = run<Sc>(clean, with_normals == 1).features;
    prec0[with_normals] = precision(f, lines, rho);
    cov0[with_normals] = ridge_valley_coverage(lines, f, rho, 3. * rho, rho / 4.);
  }
  for (double fraction : {0.01, 0.05}) {
    std::mt19937 gen(11);
    std::uniform_real_distribution<double> u(0., 1.);
    std::normal_distribution<double> g(0., 1.);
    std::vector<Sample> cloud = clean;
    const std::size_t count = std::size_t(fraction * double(clean.size()));
    std::vector<char> far(clean.size(), 0);
    for (std::size_t k = 0; k < count; ++k) {
      Sample smp;
      double l = 0.;
      for (int c = 0; c < 3; ++c) { smp.p[c] = lo[c] + u(gen) * (hi[c] - lo[c]); smp.n[c] = g(gen); l += smp.n[c] * smp.n[c]; }
      for (int c = 0; c < 3; ++c) smp.n[c] /= std::sqrt(l);
      double d2 = std::numeric_limits<double>::infinity();
      for (const Sample& q : clean) {
        const double dx = q.p[0] - smp.p[0], dy = q.p[1] - smp.p[1], dz = q.p[2] - smp.p[2];
        d2 = (std::min)(d2, dx * dx + dy * dy + dz * dz);
      }
      far.push_back(d2 > 9. * rho * rho);
      cloud.push_back(smp);
    }
    // the stray flags, through estimate_mls_curvature()'s fit_status_map
    std::vector<Sc::Point_3> pts;
    for (const Sample& smp : cloud) pts.push_back(Sc::Point_3(smp.p[0], smp.p[1], smp.p[2]));
    std::vector<RV::Fit_status> status(pts.size(), RV::Fit_status::SUCCESS);
    std::vector<std::size_t> index(pts.size());
    for (std::size_t i = 0; i < index.size(); ++i) index[i] = i;
    CGAL::estimate_mls_curvature<CGAL::Sequential_tag>(
      index, CGAL::Constant_property_map<std::size_t, RV::Mls_curvature<Sc> >(),
      RV_np::point_map(CGAL::make_property_map(pts)).fit_status_map(CGAL::make_property_map(status)));
    // and through detect_ridge_valley_points()'s: the same stray points
    std::vector<RV::Fit_status> detect_status(pts.size(), RV::Fit_status::SUCCESS);
    std::vector<RV::Feature_point<Sc> > ignored;
    CGAL::detect_ridge_valley_points<CGAL::Sequential_tag>(
      index, std::back_inserter(ignored),
      RV_np::point_map(CGAL::make_property_map(pts)).fit_status_map(CGAL::make_property_map(detect_status)));
    std::size_t clean_stray = 0, far_count = 0, far_stray = 0, flags_differ = 0;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      const bool stray = status[i] == RV::Fit_status::STRAY_POINT;
      if (i < clean.size()) clean_stray += stray;
      if (far[i]) { ++far_count; far_stray += stray; }
      flags_differ += stray != (detect_status[i] == RV::Fit_status::STRAY_POINT);
    }
    std::cout << "  uniform outliers " << 100. * fraction << " %: " << count << " points, " << far_count
              << " farther than 3 rho from the surface, " << far_stray << " of them stray; clean samples stray: "
              << clean_stray << "; stray flags of the detection that differ: " << flags_differ << std::endl;
    CHECK(clean_stray == 0);
    CHECK(flags_differ == 0);
    CHECK(double(far_stray) >= 0.95 * double(far_count));
    for (int with_normals = 0; with_normals < 2; ++with_normals) {
      const std::vector<Fp> f = run<Sc>(cloud, with_normals == 1).features;
      std::size_t from_outlier = 0;
      for (const Fp& x : f) from_outlier += x.source >= clean.size();
      const double prec = precision(f, lines, rho), cov = ridge_valley_coverage(lines, f, rho, 3. * rho, rho / 4.);
      std::cout << "    " << (with_normals ? "normals given" : "normals estimated") << ": precision / coverage "
                << prec << " / " << cov << " (without outliers " << prec0[with_normals] << " / " << cov0[with_normals]
                << "), feature points from outliers " << from_outlier << std::endl;
      CHECK(from_outlier == 0 || fraction > 0.01);
      if (fraction <= 0.01) {
        CHECK(std::abs(prec - prec0[with_normals]) <= 0.02);
        CHECK(std::abs(cov - cov0[with_normals]) <= 0.02);
      }
    }
  }
  return true;
}

/*
  Holes (issue 16 item 2): the sine surface with 8 holes of radius 5 rho, two on each line and four
  between them. Asserted: no feature point within 2 rho of a hole's rim unless within rho of a true
  line (a rim is no feature); the lines' coverage outside 3 rho of the holes within 0.02 of the
  cloud without holes, and the precision too. Given and estimated normals.
*/
bool test_holes()
{
  const std::vector<Sample> full = sine_surface(0.04, 0.1, 1);
  const double rho = spacing_of(full);
  const std::vector<True_line> lines = sine_surface_lines();
  const double radius = 5. * rho;
  const double centres[8][2] = {{PI / 2., 1.}, {PI / 2., 4.}, {3. * PI / 2., 2.}, {3. * PI / 2., 5.},
                                {0.5, 3.}, {PI, 1.5}, {PI, 4.5}, {5.7, 3.}};
  auto to_hole = [&](const double* p) {  // horizontal distance to the nearest hole's rim (< 0: inside)
    double d = std::numeric_limits<double>::infinity();
    for (const auto& c : centres) d = (std::min)(d, std::hypot(p[0] - c[0], p[1] - c[1]) - radius);
    return d;
  };
  std::vector<Sample> holed;
  for (const Sample& smp : full)
    if (to_hole(smp.p) > 0.) holed.push_back(smp);
  // the coverage of both lines, their samples within 3 rho of a hole (and the 3 rho ends) left out
  auto covered = [&](const std::vector<Fp>& f) {
    int hit = 0, total = 0;
    for (const True_line& line : lines)
      for (double t = 3. * rho; t <= line.len - 3. * rho; t += rho / 4.) {
        double q[3];
        line.point(t, q);
        if (to_hole(q) < 3. * rho) continue;
        ++total;
        for (const Fp& x : f)
          if (x.type == line.type && std::hypot(std::hypot(x.p[0] - q[0], x.p[1] - q[1]), x.p[2] - q[2]) <= rho) { ++hit; break; }
      }
    return total > 0 ? double(hit) / double(total) : 0.;
  };
  for (bool with_normals : {true, false}) {
    const std::vector<Fp> f0 = run<Sc>(full, with_normals).features, f1 = run<Sc>(holed, with_normals).features;
    std::size_t at_rim = 0;
    for (const Fp& x : f1) {
      const double to_line = (std::min)(lines[0].distance(x.p), lines[1].distance(x.p));
      at_rim += to_hole(x.p) < 2. * rho && to_line > rho;
    }
    const double c0 = covered(f0), c1 = covered(f1), p0 = precision(f0, lines, rho), p1 = precision(f1, lines, rho);
    std::cout << "  8 holes of 5 rho (" << full.size() - holed.size() << " points removed), "
              << (with_normals ? "normals given" : "normals estimated") << ": feature points along the rims " << at_rim
              << ", coverage outside 3 rho of the holes " << c1 << " (without holes " << c0 << "), precision " << p1
              << " (" << p0 << ")" << std::endl;
    CHECK(at_rim == 0);
    CHECK(std::abs(c1 - c0) <= 0.02);
    CHECK(std::abs(p1 - p0) <= 0.02);
  }
  return true;
}

// The rounded box of the line tests (rv3_samples/random_rounded_box.h): box [-A, A] grown by R. Its true
// lines are the fillets' crests; feature points and truth within 2 R of a corner are not scored (the
// crests end on the corner's sphere).
struct Scored_box
{
  double R = 0.1, A[3] = {1. - 0.1, 0.75 - 0.1, 0.5 - 0.1};
  std::vector<True_line> crests;  // along axis c at the signs (su, sv) of the two others

  Scored_box()
  {
    const double h = R / std::sqrt(2.);
    for (int c = 0; c < 3; ++c)
      for (double su : {-1., 1.})
        for (double sv : {-1., 1.}) {
          True_line l;
          const int u = (c + 1) % 3, v = (c + 2) % 3;
          l.a[c] = -A[c]; l.a[u] = su * (A[u] + h); l.a[v] = sv * (A[v] + h);
          l.u[c] = 1.; l.u[u] = l.u[v] = 0.;
          l.len = 2. * A[c];
          l.type = RV::Feature_type::RIDGE;
          crests.push_back(l);
        }
  }
  std::vector<Sample> samples(std::size_t n, unsigned int seed) const
  {
    const rv3_samples::Rounded_box_sample box = rv3_samples::random_rounded_box(A, R, n, seed);
    std::vector<Sample> out(box.points.size());
    for (std::size_t i = 0; i < out.size(); ++i)
      for (int c = 0; c < 3; ++c) { out[i].p[c] = box.points[i][std::size_t(c)]; out[i].n[c] = box.normals[i][std::size_t(c)]; }
    return out;
  }
  bool near_corner(const double* q) const
  {
    for (int c = 0; c < 3; ++c)
      if (std::abs(q[c]) < A[c] - 2. * R) return false;
    return true;
  }
  // coverage of the crests (sampled every tol / 4, where `asked(q)`) and precision of the feature
  // points (where `scored(p)`), at tolerance `tol`
  template <typename Asked, typename Scored>
  void score(const std::vector<Fp>& f, double tol, Asked asked, Scored scored, double& coverage, double& prec) const
  {
    int hit = 0, total = 0;
    for (const True_line& line : crests)
      for (double t = 0.; t <= line.len; t += tol / 4.) {
        double q[3];
        line.point(t, q);
        if (near_corner(q) || !asked(q)) continue;
        ++total;
        for (const Fp& x : f)
          if (std::hypot(std::hypot(x.p[0] - q[0], x.p[1] - q[1]), x.p[2] - q[2]) <= tol) { ++hit; break; }
      }
    std::vector<Fp> kept;
    for (const Fp& x : f)
      if (!near_corner(x.p) && scored(x.p)) kept.push_back(x);
    coverage = total > 0 ? double(hit) / double(total) : 0.;
    prec = precision(kept, crests, tol);
  }
};

// A density step (issue 16): the rounded box at 20 000 area-uniform random points with the half
// x < 0 thinned 4-fold; the same samples are kept there as in the uniformly thinned reference. Each
// half must score as the uniform cloud of its density: the sparse half as the thinned cloud alone
// (tolerance its rho), the dense half as the full cloud (its rho); the truth within 3 sparse rho of
// the step is not asked for. Bound 0.03 on coverage and precision, the issue's (measured here and
// on the quality benchmark's random_box_20000+density4, seeds 1 / 2: benchmarks/Ridge_valley_3/README.md
// "Scan defects").
bool test_density_step(unsigned int seed)
{
  const Scored_box box;
  const std::vector<Sample> full = box.samples(20000, seed);
  std::vector<Sample> stepped, thinned;
  CGAL::Random rnd(seed + 1);
  for (const Sample& smp : full) {
    const bool keep = rnd.get_double() < 0.25;  // one draw per sample: the same sparse half in both clouds
    if (keep) thinned.push_back(smp);
    if (keep || smp.p[0] >= 0.) stepped.push_back(smp);
  }
  const double rho = spacing_of(full), sparse_rho = spacing_of(thinned);
  auto score = [&](const std::vector<Fp>& f, bool sparse, double tol, double& coverage, double& prec) {
    box.score(f, tol, [&](const double* q) { return (q[0] < 0.) == sparse && std::abs(q[0]) >= 3. * sparse_rho; },
              [&](const double* p) { return (p[0] < 0.) == sparse; }, coverage, prec);
  };
  for (bool with_normals : {true, false}) {
    const std::vector<Fp> fs = run<Sc>(stepped, with_normals).features, ft = run<Sc>(thinned, with_normals).features,
                          ff = run<Sc>(full, with_normals).features;
    double cs, ps, ct, pt, cd, pd, cf, pf;
    score(fs, true, sparse_rho, cs, ps);
    score(ft, true, sparse_rho, ct, pt);
    score(fs, false, rho, cd, pd);
    score(ff, false, rho, cf, pf);
    std::cout << "  rounded box, density step 4x (" << stepped.size() << " points, seed " << seed << "), "
              << (with_normals ? "normals given" : "normals estimated") << ": sparse half coverage " << cs << " precision "
              << ps << " (thinned cloud alone " << ct << ", " << pt << "), dense half " << cd << ", " << pd
              << " (full cloud " << cf << ", " << pf << ")" << std::endl;
    CHECK(cs >= ct - 0.03 && ps >= pt - 0.03);
    CHECK(cd >= cf - 0.03 && pd >= pf - 0.03);
  }
  return true;
}

// The density step on a noisy surface: the sine surface (jittered grid, 23k points) with Gaussian
// noise of 0.2 rho per coordinate, the half x < pi (its ridge) thinned 4x, normals estimated. The
// sparse half scored against the thinned cloud alone (the same noisy samples), the dense half (the
// valley) against the full cloud, each at its own spacing: coverage and precision within 0.03, the
// issue's bound, as means over 8 draws of the noise and of the thinning (seeds 1-8). Each half has
// about 100 scored feature points: one draw's precision varies by about 0.02 (binomial standard
// error), the difference of two draws by 0.03, the mean of 8 differences by 0.01. A sparse region of
// a few thousand points must meet the coarser scales that a cloud of its density alone meets
// (affordable_scales(), lengths_by_level()): at its finest scale alone, the noise bumps that their
// persistence test removes stay (sparse-half precision 0.82 / 0.78 at seeds 1 / 2 against 0.93 /
// 0.96 alone).
struct Density_step_scores
{
  double sparse_cov = 0., sparse_prec = 0., thinned_cov = 0., thinned_prec = 0.;
  double dense_cov = 0., dense_prec = 0., full_cov = 0., full_prec = 0.;
};

Density_step_scores noisy_density_step_scores(unsigned int seed)
{
  const std::vector<Sample> clean = sine_surface(0.04, 0.1, seed);
  const double rho = spacing_of(clean);
  CGAL::Random rnd(seed + 40);
  std::vector<Sample> full, stepped, thinned;
  for (Sample smp : clean) {
    for (int c = 0; c < 3; ++c) smp.p[c] += 0.2 * rho * gaussian(rnd);
    const bool keep = rnd.get_double() < 0.25;  // one draw per sample: the same sparse half in both clouds
    full.push_back(smp);
    if (keep) thinned.push_back(smp);
    if (keep || smp.p[0] >= PI) stepped.push_back(smp);
  }
  const double sparse_rho = spacing_of(thinned);
  const std::vector<True_line> lines = sine_surface_lines();
  auto score = [&](const std::vector<Fp>& all, bool sparse, double& cov, double& prec) {
    std::vector<Fp> half;
    for (const Fp& x : all) if ((x.p[0] < PI) == sparse) half.push_back(x);
    const double tol = sparse ? sparse_rho : rho;
    const True_line& line = lines[sparse ? 0 : 1];
    cov = coverage(line, positions_of_type(half, line.type), tol, 7. * tol, tol / 4.);  // band: the widened radius
    prec = precision(half, lines, tol);
  };
  const std::vector<Fp> fs = run<Sc>(stepped, false).features, ft = run<Sc>(thinned, false).features,
                        ff = run<Sc>(full, false).features;
  Density_step_scores s;
  score(fs, true, s.sparse_cov, s.sparse_prec);
  score(ft, true, s.thinned_cov, s.thinned_prec);
  score(fs, false, s.dense_cov, s.dense_prec);
  score(ff, false, s.full_cov, s.full_prec);
  return s;
}

void print_density_step(const std::string& what, const Density_step_scores& s)
{
  std::cout << "  noisy sine, density step 4x, normals estimated, " << what << ": sparse half coverage " << s.sparse_cov
            << " precision " << s.sparse_prec << " (thinned cloud alone " << s.thinned_cov << ", " << s.thinned_prec
            << "), dense half " << s.dense_cov << ", " << s.dense_prec << " (full cloud " << s.full_cov << ", "
            << s.full_prec << ")" << std::endl;
}

bool test_noisy_density_step()
{
  const unsigned int draws = 8;
  Density_step_scores mean;
  for (unsigned int seed = 1; seed <= draws; ++seed) {
    const Density_step_scores s = noisy_density_step_scores(seed);
    print_density_step("seed " + std::to_string(seed), s);
    mean.sparse_cov += s.sparse_cov / draws;
    mean.sparse_prec += s.sparse_prec / draws;
    mean.thinned_cov += s.thinned_cov / draws;
    mean.thinned_prec += s.thinned_prec / draws;
    mean.dense_cov += s.dense_cov / draws;
    mean.dense_prec += s.dense_prec / draws;
    mean.full_cov += s.full_cov / draws;
    mean.full_prec += s.full_prec / draws;
  }
  print_density_step("mean of " + std::to_string(draws) + " draws", mean);
  CHECK(mean.sparse_cov >= mean.thinned_cov - 0.03 && mean.sparse_prec >= mean.thinned_prec - 0.03);
  CHECK(mean.dense_cov >= mean.full_cov - 0.03 && mean.dense_prec >= mean.full_prec - 0.03);
  return true;
}

// A region scanned twice (issue 16): the half x >= 0 of the rounded box (20 000 random points)
// doubled, each copy moved in its tangent plane by up to rho / 2 and then by `offset` rho along
// (1, 1, 1) / sqrt(3), one rigid misregistration of the second scan. Estimated normals (a second
// scan comes with its own; the exact normals of one layer given to both do not fit the doubled layer:
// 0.93 against 0.97 on the quality benchmark, a known limit). Coverage and precision within 0.03 of
// the single scan, the issue's bound, at the single scan's rho; no false line along the overlap
// (a feature line with half of its nodes or more farther than 3 rho from every crest).
bool test_overlapping_scans(double offset)
{
  const Scored_box box;
  const std::vector<Sample> single = box.samples(20000, 1);
  const double rho = spacing_of(single), shift = offset * rho / std::sqrt(3.);
  CGAL::Random rnd(7);
  std::vector<Sample> twice(single);
  for (const Sample& smp : single) {
    if (smp.p[0] < 0.) continue;
    Sample copy = smp;
    const Sc::Vector_3 n(smp.n[0], smp.n[1], smp.n[2]);
    Sc::Vector_3 t1 = CGAL::cross_product(n, std::abs(smp.n[0]) < 0.6 ? Sc::Vector_3(1., 0., 0.) : Sc::Vector_3(0., 1., 0.));
    t1 = t1 / std::sqrt(t1.squared_length());
    const Sc::Vector_3 t2 = CGAL::cross_product(n, t1);
    const Sc::Vector_3 move = rnd.get_double(-0.5, 0.5) * rho * t1 + rnd.get_double(-0.5, 0.5) * rho * t2;
    for (int c = 0; c < 3; ++c) copy.p[c] += move[c] + shift;
    twice.push_back(copy);
  }
  const Run r2 = run<Sc>(twice, false);
  const std::vector<Fp> f1 = run<Sc>(single, false).features, &f2 = r2.features;
  auto all = [](const double*) { return true; };
  double c1, p1, c2, p2;
  box.score(f1, rho, all, all, c1, p1);
  box.score(f2, rho, all, all, c2, p2);
  auto to_crests = [&](const Fp& x) {
    double d = std::numeric_limits<double>::infinity();
    for (const True_line& l : box.crests) d = (std::min)(d, l.distance(x.p));
    return d;
  };
  std::size_t far = 0, false_lines = 0;  // a false line: half of its nodes or more farther than 3 rho
  for (const Fp& x : f2) far += !box.near_corner(x.p) && to_crests(x) > 3. * rho;
  for (const std::vector<Fp>& line : r2.lines) {
    std::size_t off = 0;
    for (const Fp& x : line) off += to_crests(x) > 3. * rho;
    false_lines += 2 * off >= line.size();
  }
  std::cout << "  rounded box, half scanned twice " << offset << " rho apart (" << twice.size()
            << " points), normals estimated: coverage " << c2 << " precision " << p2 << " (single scan " << c1 << ", "
            << p1 << "), feature points farther than 3 rho from the crests " << far << ", " << r2.lines.size()
            << " lines, " << false_lines << " of them off the crests" << std::endl;
  CHECK(c2 >= c1 - 0.03 && p2 >= p1 - 0.03);
  CHECK(false_lines == 0);
  return true;
}

/*
  Holes in a mesh of CGAL's data set (issue 16 item 2): elephant.off and elephant-with-holes.off,
  which is the same closed mesh with 1095 of its 5558 faces removed (18 % of the area, 1353 rim
  edges; half of the remaining surface lies within 2 rho of a rim). One area-uniform draw of 20 000
  points on the closed mesh; the holed cloud keeps the samples on the faces the holed mesh has.
  Normals estimated (a mesh's face normals would make every edge of its tessellation a crease). The
  truth is the closed cloud's detection. A freeform shape's weak crests depend on the draw of the
  samples, so the control is a second draw on the closed mesh (no hole): what a new scan of the same
  surface changes. A feature point lies along a rim if it is within 2 rho of a rim edge, its tangent
  within 30 degrees of that edge, and farther than rho from every closed-cloud feature point.
  Asserted: no feature line lies along a rim (half of its nodes or more); the holed cloud's share of
  feature points along a rim no larger than the control's (the holes add no rim features beyond what
  resampling does); outside 3 rho of the rims the holed and closed clouds agree (a point of the same
  type within rho, both ways) at least as well as the two draws do.
*/
typedef std::array<double, 3> Xyz;

struct Triangle_soup
{
  std::vector<Xyz> points;
  std::vector<std::vector<std::size_t> > faces;
  Xyz corner(std::size_t f, int k) const { return points[faces[f][std::size_t(k)]]; }
  std::array<double, 9> key(std::size_t f) const  // the face by its corners' coordinates, in order
  {
    std::array<Xyz, 3> c{{corner(f, 0), corner(f, 1), corner(f, 2)}};
    std::sort(c.begin(), c.end());
    return {{c[0][0], c[0][1], c[0][2], c[1][0], c[1][1], c[1][2], c[2][0], c[2][1], c[2][2]}};
  }
};

/// reads a triangle mesh of CGAL's data set from RV3_CGAL_DATA_DIR (scripts/fetch_cgal_data.sh)
bool read_cgal_mesh(const std::string& name, Triangle_soup& m)
{
  const std::string file = std::string(RV3_CGAL_DATA_DIR) + "/" + name;
  std::vector<Sc::Point_3> points;
  if (!CGAL::IO::read_OFF(file, points, m.faces) || points.empty()) {
    std::cerr << "  " << file << " is missing or unreadable: run scripts/fetch_cgal_data.sh or set "
              << "RIDGE_VALLEY_3_CGAL_DATA_DIR" << std::endl;
    return false;
  }
  for (const Sc::Point_3& p : points) m.points.push_back(Xyz{{p.x(), p.y(), p.z()}});
  for (const auto& f : m.faces)
    if (f.size() != 3) { std::cerr << "  " << file << ": not a triangle mesh" << std::endl; return false; }
  return true;
}

/// the edges of `m` that bound one face only, as segments (the corners' coordinates)
std::vector<std::pair<Xyz, Xyz> > border_edges(const Triangle_soup& m)
{
  std::map<std::pair<Xyz, Xyz>, int> count;
  for (std::size_t f = 0; f < m.faces.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      Xyz a = m.corner(f, k), b = m.corner(f, (k + 1) % 3);
      if (b < a) std::swap(a, b);
      ++count[std::make_pair(a, b)];
    }
  std::vector<std::pair<Xyz, Xyz> > out;
  for (const auto& e : count)
    if (e.second == 1) out.push_back(e.first);
  return out;
}

double distance_to_segment(const double* q, const Xyz& a, const Xyz& b)
{
  double ab[3], aq[3], ab2 = 0., t = 0.;
  for (int c = 0; c < 3; ++c) { ab[c] = b[c] - a[c]; aq[c] = q[c] - a[c]; ab2 += ab[c] * ab[c]; t += ab[c] * aq[c]; }
  t = ab2 > 0. ? (std::max)(0., (std::min)(1., t / ab2)) : 0.;
  double d2 = 0.;
  for (int c = 0; c < 3; ++c) d2 += (aq[c] - t * ab[c]) * (aq[c] - t * ab[c]);
  return std::sqrt(d2);
}

/// `n` points uniform at random by area on `m`, each with its face
std::vector<std::pair<Sample, std::size_t> > area_uniform_samples(const Triangle_soup& m, std::size_t n, unsigned int seed)
{
  std::vector<double> cumulative;
  double total = 0.;
  for (std::size_t f = 0; f < m.faces.size(); ++f) {
    const Xyz a = m.corner(f, 0), b = m.corner(f, 1), c = m.corner(f, 2);
    const Sc::Vector_3 cr = CGAL::cross_product(Sc::Vector_3(b[0] - a[0], b[1] - a[1], b[2] - a[2]),
                                                Sc::Vector_3(c[0] - a[0], c[1] - a[1], c[2] - a[2]));
    cumulative.push_back(total += 0.5 * std::sqrt(cr.squared_length()));
  }
  CGAL::Random rnd(seed);
  std::vector<std::pair<Sample, std::size_t> > out(n);
  for (auto& s : out) {
    s.second = (std::min)(std::size_t(std::upper_bound(cumulative.begin(), cumulative.end(), rnd.get_double(0., total)) -
                                      cumulative.begin()), m.faces.size() - 1);
    double u = rnd.get_double(), v = rnd.get_double();
    if (u + v > 1.) { u = 1. - u; v = 1. - v; }
    const Xyz a = m.corner(s.second, 0), b = m.corner(s.second, 1), c = m.corner(s.second, 2);
    for (int k = 0; k < 3; ++k) { s.first.p[k] = a[k] + u * (b[k] - a[k]) + v * (c[k] - a[k]); s.first.n[k] = 0.; }
  }
  return out;
}

bool test_mesh_holes()
{
  Triangle_soup closed, holed;
  if (!read_cgal_mesh("elephant.off", closed) || !read_cgal_mesh("elephant-with-holes.off", holed)) return false;
  std::set<std::array<double, 9> > kept_faces;
  for (std::size_t f = 0; f < holed.faces.size(); ++f) kept_faces.insert(holed.key(f));
  const std::vector<std::pair<Xyz, Xyz> > rims = border_edges(holed);
  std::vector<Sample> full, cut, other;
  std::vector<bool> on_holed;  // per sample of `full`
  for (const auto& s : area_uniform_samples(closed, 20000, 1)) {
    full.push_back(s.first);
    on_holed.push_back(kept_faces.count(closed.key(s.second)) > 0);
    if (on_holed.back()) cut.push_back(s.first);
  }
  std::vector<bool> other_on_holed;
  for (const auto& s : area_uniform_samples(closed, 20000, 2)) {
    other.push_back(s.first);
    other_on_holed.push_back(kept_faces.count(closed.key(s.second)) > 0);
  }
  const double rho = spacing_of(full);
  // the distance to the nearest rim edge and the cosine of the angle between `t` and that edge
  auto to_rim = [&](const double* q, const double* t, double& cosine) {
    double d = std::numeric_limits<double>::infinity();
    for (const auto& e : rims) {
      const double de = distance_to_segment(q, e.first, e.second);
      if (de >= d) continue;
      d = de;
      double u[3], uu = 0., ut = 0., tt = 0.;
      for (int c = 0; c < 3; ++c) { u[c] = e.second[c] - e.first[c]; uu += u[c] * u[c]; ut += u[c] * t[c]; tt += t[c] * t[c]; }
      cosine = uu > 0. && tt > 0. ? std::abs(ut) / std::sqrt(uu * tt) : 0.;
    }
    return d;
  };
  auto has_within = [&](const std::vector<Fp>& set, const double* p, double r, int type) {  // type < 0: any
    for (const Fp& y : set)
      if ((type < 0 || int(y.type) == type) && std::hypot(std::hypot(p[0] - y.p[0], p[1] - y.p[1]), p[2] - y.p[2]) <= r)
        return true;
    return false;
  };
  const Run r0 = run<Sc>(full, false), r1 = run<Sc>(cut, false);
  dump("elephant_closed", full, r0);
  dump("elephant_holed", cut, r1);
  const std::vector<Fp>& f0 = r0.features, &f1 = r1.features, f2 = run<Sc>(other, false).features;
  const double cos30 = std::cos(PI / 6.);
  // along a rim: within 2 rho of it, the tangent within 30 degrees of it, no closed feature within rho
  auto along_rim = [&](const double* p, const double* t) {
    double cosine = 0.;
    return to_rim(p, t, cosine) < 2. * rho && cosine >= cos30 && !has_within(f0, p, rho, -1);
  };
  std::size_t points_along = 0, lines_along = 0;
  for (const Fp& x : f1) points_along += along_rim(x.p, x.t);
  std::size_t control_along = 0, control_count = 0;  // the second draw's, on the faces the holed mesh kept
  for (const Fp& x : f2)
    if (other_on_holed[x.source]) { ++control_count; control_along += along_rim(x.p, x.t); }
  const double share_along = f1.empty() ? 1. : double(points_along) / double(f1.size()),
               control_share = control_count ? double(control_along) / double(control_count) : 0.;
  for (const std::vector<Fp>& l : r1.lines) {
    std::size_t along = 0;
    for (std::size_t i = 0; i < l.size(); ++i) {  // the node's tangent from its neighbours in the line
      const Fp& a = l[i == 0 ? 0 : i - 1], &b = l[(std::min)(i + 1, l.size() - 1)];
      const double t[3] = {b.p[0] - a.p[0], b.p[1] - a.p[1], b.p[2] - a.p[2]};
      along += along_rim(l[i].p, t);
    }
    lines_along += l.size() >= 3 && 2 * along >= l.size();
  }
  // away from the rims: the holed cloud's feature points against the closed cloud's, and (the
  // control) those of an independent sample of the closed mesh against the first
  auto agreement = [&](const std::vector<Fp>& a, const std::vector<Fp>& b, bool away_only) {
    std::size_t total = 0, found = 0;
    double cosine = 0.;
    for (const Fp& x : a) {
      if (away_only && to_rim(x.p, x.t, cosine) <= 3. * rho) continue;
      ++total;
      found += has_within(b, x.p, rho, int(x.type));
    }
    return total ? double(found) / double(total) : 0.;
  };
  std::vector<Fp> f0_on_holed;  // the closed cloud's feature points on the faces the holed mesh kept
  for (const Fp& x : f0) if (on_holed[x.source]) f0_on_holed.push_back(x);
  const double recall = agreement(f0_on_holed, f1, true), precision = agreement(f1, f0, true);
  const double control = (std::min)(agreement(f0, f2, false), agreement(f2, f0, false));
  std::cout << "  elephant with holes (" << full.size() - cut.size() << " of " << full.size() << " points removed, "
            << rims.size() << " rim edges, rho " << rho << "), normals estimated: " << f0.size() << " feature points closed, "
            << f1.size() << " holed, " << r1.lines.size() << " lines; along a rim (2 rho, 30 degrees, not on the closed cloud): "
            << points_along << " points (" << share_along << "; second draw " << control_share << "), " << lines_along << " lines; outside 3 rho of the rims " << recall
            << " of the closed points found again, " << precision << " of the holed ones on the closed cloud (another sample "
            << "of the closed mesh: " << control << ")" << std::endl;
  CHECK(lines_along == 0);
  CHECK(share_along <= control_share);
  CHECK(recall >= control && precision >= control);
  return true;
}

// ------------------------------------------------------------------------------------------------
// (3) Constant curvature: no feature point

// Unit sphere: Fibonacci points moved by a uniform +-jitter spacing in two tangent directions.
std::vector<Sample> sphere(std::size_t n, double jitter, unsigned int seed)
{
  CGAL::Random rnd(seed);
  const double golden = PI * (3. - std::sqrt(5.)), spacing = std::sqrt(4. * PI / double(n));
  std::vector<Sample> out;
  for (std::size_t i = 0; i < n; ++i) {
    const double z = 1. - 2. * (double(i) + 0.5) / double(n), rr = std::sqrt(1. - z * z);
    Sc::Vector_3 v(rr * std::cos(golden * double(i)), rr * std::sin(golden * double(i)), z);
    Sc::Vector_3 t1 = CGAL::cross_product(v, Sc::Vector_3(0.3, 0.5, 0.7));
    t1 = t1 / std::sqrt(t1.squared_length());
    const Sc::Vector_3 t2 = CGAL::cross_product(v, t1);
    v = v + rnd.get_double(-jitter, jitter) * spacing * t1 + rnd.get_double(-jitter, jitter) * spacing * t2;
    v = v / std::sqrt(v.squared_length());
    Sample smp;
    for (int c = 0; c < 3; ++c) smp.p[c] = smp.n[c] = v[c];
    out.push_back(smp);
  }
  return out;
}

// Cylinder of radius 1 and height 3 (open borders at z = 0 and 3), jittered grid of step s.
std::vector<Sample> cylinder(double s, double jitter, unsigned int seed)
{
  CGAL::Random rnd(seed);
  const int na = int(2. * PI / s), nz = int(3. / s);
  std::vector<Sample> out;
  for (int i = 0; i < na; ++i)
    for (int j = 0; j <= nz; ++j) {
      const double t = (i + rnd.get_double(-jitter, jitter)) * 2. * PI / na;
      const double z = (std::max)(0., (std::min)(3., (j + rnd.get_double(-jitter, jitter)) * s));
      Sample smp;
      smp.p[0] = std::cos(t); smp.p[1] = std::sin(t); smp.p[2] = z;
      smp.n[0] = std::cos(t); smp.n[1] = std::sin(t); smp.n[2] = 0.;
      out.push_back(smp);
    }
  return out;
}

// A sphere sampled uniformly at random (20k points, as a mesh sampler or merged scans give): the MLS
// curvature at h = rho then has bumps of up to +-50 % that the single scale takes for ridges (measured:
// 265 false feature points, 1.3 %). Mild bumps do not persist at the doubled scale; the strongest
// (profile contrast >= 1, which creases also have) remain: measured 19. Asserted: at most 0.2 % of the
// points and at most a tenth of the single scale's count (a known limit of the finest scale on
// random samples, see Detection_scales.h).
bool test_random_sphere()
{
  CGAL::Random rnd(11);
  std::vector<Sample> samples;
  while (samples.size() < 20000) {
    const double x = rnd.get_double(-1., 1.), y = rnd.get_double(-1., 1.), z = rnd.get_double(-1., 1.);
    const double l = std::sqrt(x * x + y * y + z * z);
    if (l > 1. || l < 0.1) continue;  // uniform in the ball, then projected: uniform on the sphere
    Sample smp;
    set_unit(smp.n, x, y, z);
    for (int c = 0; c < 3; ++c) smp.p[c] = smp.n[c];
    samples.push_back(smp);
  }
  const std::size_t multi = run<Sc>(samples, true).features.size();
  const std::size_t single = run<Sc>(samples, true, RV_np::number_of_scales(1)).features.size();
  std::cout << "  random sphere (20000 points): " << multi << " feature points (one scale: " << single << ")" << std::endl;
  CHECK(double(multi) <= 0.002 * double(samples.size()) && 10 * multi <= single);
  return true;
}

bool test_constant_curvature()
{
  // the same jitter and neighbourhood settings as the two runs of the sine surface, then the sine's
  // noise test (Gaussian noise of 0.2 rho on every coordinate, default parameters: the detection
  // smooths and widens its scale; a featureless noisy cloud also runs the settling of no feature point)
  const double settings[3][3] = {{0.1, 0., 0.}, {0.3, 6., 0.}, {0.1, 0., 0.2}};  // {jitter, radius factor (0: default), noise}
  for (const auto& setting : settings) {
    const double jitter = setting[0], factor = setting[1], noise = setting[2];
    const std::vector<Sample> plane = sample_height_field(
      [](double x, double y) { return 0.3 * x - 0.2 * y; }, [](double, double) { return 0.3; },
      [](double, double) { return -0.2; }, 0., 2., 0., 2., 0.04, jitter, 21);
    std::vector<Sample> surfaces[3] = {plane, sphere(8000, jitter, 22), cylinder(0.04, jitter, 23)};
    const char* names[3] = {"plane", "sphere", "cylinder"};
    for (int k = 0; k < 3; ++k) {
      const double rho = spacing_of(surfaces[k]);
      CGAL::Random rnd(41 + k);
      for (Sample& smp : surfaces[k])
        for (int c = 0; c < 3 && noise > 0.; ++c) smp.p[c] += noise * rho * gaussian(rnd);
      const Run run_result = factor > 0. ? run<Sc>(surfaces[k], true, RV_np::neighbor_radius(factor * rho))
                                         : run<Sc>(surfaces[k], true, RV_np::average_spacing(rho));
      if (noise > 0.) dump(std::string("noisy_") + names[k], surfaces[k], run_result);
      std::size_t finite = 0;
      for (double e : run_result.epd) finite += std::isfinite(e) ? 1 : 0;
      std::cout << "  " << names[k] << " (jitter " << jitter << ", noise " << noise << " rho, r = "
                << (factor > 0. ? std::to_string(factor) : std::string(noise > 0. ? "adaptive" : "3")) << " rho): " << surfaces[k].size() << " points, "
                << run_result.features.size() << " feature points, " << finite << " finite EPD values" << std::endl;
      // noisy: at most the rate of the random sphere's sampling irregularity (below, 0.2 % of the points).
      // The noisy cylinder gave 27 false ridge points (0.23 %) near its open ends until its finest scale,
      // which sees noise only, was left out by the scale agreement rule (Detection_scales.h).
      if (noise == 0.) CHECK(run_result.features.empty());
      else CHECK(double(run_result.features.size()) <= 0.002 * double(surfaces[k].size()));
    }
  }
  return true;
}

// ------------------------------------------------------------------------------------------------
// (4) Noise

bool test_noise()
{
  // Gaussian noise of standard deviation 0.2 rho on each coordinate of the (jitter 0.1) sine
  // surface; no normals: estimated within normal_radius = 6 rho. rho is the clean spacing.
  const std::vector<Sample> clean = sine_surface(0.04, 0.1, 1);
  const double rho = spacing_of(clean);
  CGAL::Random rnd(31);
  std::vector<Sample> noisy = clean;
  for (Sample& smp : noisy)
    for (int c = 0; c < 3; ++c) smp.p[c] += 0.2 * rho * gaussian(rnd);
  const std::vector<True_line> lines = sine_surface_lines();
  // k = 0: the defaults (the detection estimates the noise, smooths and widens its finest scale);
  // k = 1: a wide fit set by hand (r = 9 rho, h = 3 rho, normals within 6 rho), as the paper does
  const double factors[2] = {0., 9.};
  double prec[2], cov[2];
  for (int k = 0; k < 2; ++k) {
    const double r = (k == 0 ? 7. : factors[k]) * rho;  // border band of the coverage: the widest radius used
    const Run run_result = k == 0 ? run<Sc>(noisy, false, RV_np::average_spacing(rho))
                                  : run<Sc>(noisy, false, RV_np::normal_radius(6. * rho).neighbor_radius(r).average_spacing(rho));
    dump(k == 0 ? "noise_default" : "noise_r9", noisy, run_result);
    const std::vector<Fp>& f = run_result.features;
    prec[k] = precision(f, lines, rho);
    cov[k] = ridge_valley_coverage(lines, f, rho, r, rho / 4.);
    double mean = 0.;
    max_distance(f, lines, &mean);
    std::cout << "  noise 0.2 rho, " << (k == 0 ? "default parameters" : "normal radius 6 rho, r = 9 rho") << ": " << f.size()
              << " feature points, precision " << prec[k] << " (within rho of the right line), coverage " << cov[k]
              << ", mean distance " << mean / rho << " rho" << std::endl;
  }
  // Both must find the lines with few strays: 0.9 is the issue's precision goal under noise (its F1
  // goal, 0.92, is that of the quality benchmark's four surfaces and three seeds: 0.90-1.00 there).
  // Without the noise handling the defaults reached F1 0.68 on the benchmark's sine (the MLS
  // curvature of a 0.2 rho noise at h = rho exceeds the ridge's own curvature).
  CHECK(prec[0] >= 0.9);
  CHECK(cov[0] >= 0.9);
  CHECK(prec[1] >= 0.9);
  CHECK(cov[1] >= 0.9);

  // The same noise on a four times denser sampling (92k points), defaults: the lines are now broad
  // compared to rho, the finest scale sees noise only and must leave the lines to the coarser ones
  // (the scale agreement rule of Detection_scales.h; without it: 473 feature points, precision 0.45,
  // coverage 0.50). The same goals, within the dense rho. At 186k points
  // (step 0.014) the lines come from scale 1 and lie within 1.5 rho (precision 0.98, coverage 0.92)
  // but only 0.83 / 0.59 within rho: the clean-scale location serves the finest scale only. Between
  // the two (step 0.028, 47k points) the goal is not met: precision 0.83, coverage 0.97 (the known
  // limit of the manual's "Noisy and Irregular Data", after pool_with_next_scale()).
  const std::vector<Sample> dense_clean = sine_surface(0.02, 0.1, 2);
  const double dense_rho = spacing_of(dense_clean);
  std::vector<Sample> dense = dense_clean;
  for (Sample& smp : dense)
    for (int c = 0; c < 3; ++c) smp.p[c] += 0.2 * dense_rho * gaussian(rnd);
  const Run dense_run = run<Sc>(dense, false, RV_np::average_spacing(dense_rho));
  const std::vector<Fp>& df = dense_run.features;
  // border band: the r of scale 2 (4 times the widened 7 rho), the coarsest that could find them
  const double band = 28. * dense_rho;
  const double dense_prec = precision(df, lines, dense_rho);
  const double dense_cov = ridge_valley_coverage(lines, df, dense_rho, band, dense_rho / 4.);
  std::cout << "  noise 0.2 rho, " << dense.size() << " points, default parameters: " << df.size()
            << " feature points, precision " << dense_prec << ", coverage " << dense_cov << std::endl;
  CHECK(dense_prec >= 0.9);
  CHECK(dense_cov >= 0.9);
  return true;
}

// ------------------------------------------------------------------------------------------------
// (5) Kernels, concurrency, attributes, parameters, bad input

bool same(const Run& a, const Run& b)
{
  if (!(a.features.size() == b.features.size() && a.epd.size() == b.epd.size())) return false;
  for (std::size_t i = 0; i < a.features.size(); ++i)
    if (!(a.features[i] == b.features[i])) return false;
  for (std::size_t i = 0; i < a.epd.size(); ++i)
    if (!(a.epd[i] == b.epd[i] || (std::isinf(a.epd[i]) && std::isinf(b.epd[i])))) return false;
  return true;
}

// Issue 6: geo-referenced offsets and unit changes. The cloud moved by t = (1e6, -2e6, 5e5) and
// scaled by s in {1, 1e-3, 1e3} must give the same feature points, moved and scaled: the package
// recentres on the bounding box and measures every length in rho. Coordinates near 1e6 keep about
// 1e-10 absolute precision, i.e. 2e-6 rho at s = 1e-3, so a fit right at an acceptance threshold may
// flip: asserted are 98 % of the points matched within 1e-3 rho (same type) and counts within 2 %.
bool test_offset_and_scale()
{
  const std::vector<Sample> base = sine_surface(0.1, 0.1, 3);
  const Run ref = run<Sc>(base, true);
  const double rho = spacing_of(base);
  const double t[3] = {1e6, -2e6, 5e5};
  for (double scale : {1., 1e-3, 1e3}) {
    std::vector<Sample> moved = base;
    for (Sample& smp : moved)
      for (int c = 0; c < 3; ++c) smp.p[c] = scale * smp.p[c] + t[c];
    const Run out = run<Sc>(moved, true);
    std::size_t matched = 0;
    for (const Fp& f : ref.features) {
      for (const Fp& g : out.features) {
        double d2 = 0.;
        for (int c = 0; c < 3; ++c) d2 += std::pow((g.p[c] - t[c]) / scale - f.p[c], 2);
        if (g.type == f.type && d2 <= 1e-6 * rho * rho) { ++matched; break; }
      }
    }
    const double n_ref = double(ref.features.size()), n_out = double(out.features.size());
    std::cout << "  offset 1e6, scale " << scale << ": " << out.features.size() << " feature points (reference "
              << ref.features.size() << "), " << matched << " matched within 1e-3 rho" << std::endl;
    CHECK(!ref.features.empty());
    CHECK(double(matched) >= 0.98 * n_ref && std::abs(n_out - n_ref) <= 0.02 * n_ref);
  }
  return true;
}

// Issue 6: coincident points count once (Neighbor_query). 80000 copies of one point of the sine
// surface (a scanner's repeated return; CGAL's kd-tree overflowed the stack on them before) leave the
// feature points of the other points as they were (same source, type, position within 1e-6 rho: the
// kd-tree over distinct positions orders the neighbour sums differently), and the copies, of a point
// far from the lines, are no feature points. Given and estimated normals.
bool test_coincident_points()
{
  for (const bool with_normals : {true, false}) {
    const std::vector<Sample> samples = sine_surface(0.08, 0.1, 5);
    const double rho = spacing_of(samples);
    std::size_t copied = 0;  // the sample nearest to (pi, pi/2): on the inflection line, 1.57 from both lines
    for (std::size_t i = 0; i < samples.size(); ++i)
      if (std::hypot(samples[i].p[0] - PI, samples[i].p[1] - PI / 2) < std::hypot(samples[copied].p[0] - PI, samples[copied].p[1] - PI / 2))
        copied = i;
    std::vector<Sample> with_copies = samples;
    with_copies.insert(with_copies.end(), 80000, samples[copied]);
    const Run a = run<Sc>(samples, with_normals);
    const Run b = run<Sc>(with_copies, with_normals);
    std::size_t matched = 0, on_copies = 0;
    for (const Fp& g : b.features)
      if (g.source >= samples.size()) ++on_copies;
    for (const Fp& f : a.features)
      for (const Fp& g : b.features) {
        double d2 = 0.;
        for (int c = 0; c < 3; ++c) d2 += (f.p[c] - g.p[c]) * (f.p[c] - g.p[c]);
        if (g.source == f.source && g.type == f.type && d2 <= 1e-12 * rho * rho) { ++matched; break; }
      }
    std::cout << "  80000 copies of one point (" << (with_normals ? "given" : "estimated") << " normals): "
              << a.features.size() << " / " << b.features.size() << " feature points, " << matched
              << " matched, " << on_copies << " on the copies" << std::endl;
    CHECK(!a.features.empty());
    CHECK(matched == a.features.size() && b.features.size() == a.features.size() && on_copies == 0);
  }
  return true;
}

bool test_kernels_and_concurrency()
{
  // a small cloud (step 0.1: 3.7k points) for Epeck; every kernel goes through the same double
  // computation, so the results must be identical, not just close
  const std::vector<Sample> small = sine_surface(0.1, 0.1, 3);
  const Run sc = run<Sc>(small, true);
  const Run epick = run<Epick>(small, true);
  const Run epeck = run<Epeck>(small, true);
  CHECK(!sc.features.empty());
  CHECK(same(sc, epick));
  std::cout << "  Simple_cartesian<double>: " << sc.features.size() << " feature points: OK" << std::endl;
  std::cout << "  Epick: identical: OK" << std::endl;
  // Epeck's FT has no infinity: points without a peak get the largest double
  for (std::size_t i = 0; i < sc.epd.size(); ++i)
    CHECK(std::isinf(sc.epd[i]) ? epeck.epd[i] == (std::numeric_limits<double>::max)() : epeck.epd[i] == sc.epd[i]);
  Run epeck_inf = epeck;
  for (double& e : epeck_inf.epd)
    if (e == (std::numeric_limits<double>::max)()) e = std::numeric_limits<double>::infinity();
  CHECK(same(sc, epeck_inf));
  std::cout << "  Epeck: identical: OK" << std::endl;

#ifdef CGAL_LINKED_WITH_TBB
  const std::vector<Sample> big = sine_surface(0.04, 0.1, 1);
  CHECK(same(run<Sc, CGAL::Sequential_tag>(big, true), run<Sc, CGAL::Parallel_tag>(big, true)));
  // estimated normals too (jet fitting and orientation run in the same call)
  CHECK(same(run<Sc, CGAL::Sequential_tag>(small, false), run<Sc, CGAL::Parallel_tag>(small, false)));
  std::cout << "  Sequential_tag and Parallel_tag: identical: OK" << std::endl;
#endif
  return true;
}

// Issue 6: the order of the input points does not matter (beyond floating-point tolerance), and
// repeated runs are identical. The sine cloud, once with given and once with estimated normals, is
// permuted; every feature point must reappear (same type, position within 1e-6 rho, source mapped by
// the permutation) and every EPD value must agree within 1e-6 rho. The tolerance covers the order of
// floating-point sums over neighbours (kd-tree order), far below the rho/10 accuracy of the positions.
bool test_input_order()
{
  for (const bool with_normals : {true, false}) {
    const std::vector<Sample> samples = sine_surface(with_normals ? 0.04 : 0.08, 0.1, 5);
    const double rho = spacing_of(samples);
    std::vector<std::size_t> perm(samples.size());
    for (std::size_t i = 0; i < perm.size(); ++i) perm[i] = i;
    std::mt19937 gen(12345);
    std::shuffle(perm.begin(), perm.end(), gen);
    std::vector<Sample> shuffled(samples.size());
    for (std::size_t i = 0; i < perm.size(); ++i) shuffled[perm[i]] = samples[i];  // sample i moves to perm[i]

    const Run a = run<Sc>(samples, with_normals);
    CHECK(same(a, run<Sc>(samples, with_normals)));  // repeated runs: identical
    const Run b = run<Sc>(shuffled, with_normals);
    std::size_t matched = 0;
    for (const Fp& f : a.features) {
      for (const Fp& g : b.features) {
        double d2 = 0.;
        for (int c = 0; c < 3; ++c) d2 += (f.p[c] - g.p[c]) * (f.p[c] - g.p[c]);
        if (g.source == perm[f.source] && g.type == f.type && d2 <= 1e-12 * rho * rho) { ++matched; break; }
      }
    }
    double worst_epd = 0.;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const double x = a.epd[i], y = b.epd[perm[i]];
      if (std::isinf(x) || std::isinf(y)) { CHECK(std::isinf(x) && std::isinf(y)); continue; }
      worst_epd = (std::max)(worst_epd, std::abs(x - y));
    }
    std::cout << "  input order (" << (with_normals ? "given" : "estimated") << " normals, " << samples.size()
              << " points): " << a.features.size() << " / " << b.features.size() << " feature points, " << matched
              << " matched, largest EPD difference " << worst_epd / rho << " rho" << std::endl;
    CHECK(!a.features.empty());
    CHECK(matched == a.features.size() && a.features.size() == b.features.size());
    CHECK(worst_epd <= 1e-6 * rho);
  }
  return true;
}

// The attributes of each feature point against the analytic surface.
bool test_attributes()
{
  const std::vector<Sample> samples = sine_surface(0.04, 0.1, 1);
  const double rho = spacing_of(samples);
  const Run run_result = run<Sc>(samples, true);
  double worst_normal = 0., worst_tangent = 0., worst_strength = 0., mean_strength = 0.;
  for (const Fp& f : run_result.features) {
    const double sign = f.type == RV::Feature_type::RIDGE ? 1. : -1.;
    const double y = f.p[1], a = 2. * (1. + y / 10.);
    // at x = pi/2 (3 pi/2): z = +-a, grad z = (0, +-0.2), upward normal (0, -+0.2, 1), line direction (0, 1, +-0.2)
    double n[3], t[3];
    set_unit(n, 0., -sign * 0.2, 1.);
    set_unit(t, 0., 1., sign * 0.2);
    const double ln = std::sqrt(f.n[0] * f.n[0] + f.n[1] * f.n[1] + f.n[2] * f.n[2]);
    const double lt = std::sqrt(f.t[0] * f.t[0] + f.t[1] * f.t[1] + f.t[2] * f.t[2]);
    CHECK(std::abs(ln - 1.) < 1e-12 && std::abs(lt - 1.) < 1e-12);
    CHECK(std::abs(f.n[0] * f.t[0] + f.n[1] * f.t[1] + f.n[2] * f.t[2]) < 1e-12);
    const double cn = (std::min)(1., f.n[0] * n[0] + f.n[1] * n[1] + f.n[2] * n[2]);
    const double ct = (std::min)(1., std::abs(f.t[0] * t[0] + f.t[1] * t[1] + f.t[2] * t[2]));
    worst_normal = (std::max)(worst_normal, std::acos(cn) * 180. / PI);
    // twofold normal: across = normal x tangent; on a ridge the side normals lean away from the
    // line (side 1 towards +across), on a valley towards it
    const double across[3] = {f.n[1] * f.t[2] - f.n[2] * f.t[1], f.n[2] * f.t[0] - f.n[0] * f.t[2],
                              f.n[0] * f.t[1] - f.n[1] * f.t[0]};
    const double lean0 = f.side[0][0] * across[0] + f.side[0][1] * across[1] + f.side[0][2] * across[2];
    const double lean1 = f.side[1][0] * across[0] + f.side[1][1] * across[1] + f.side[1][2] * across[2];
    CHECK(sign * lean1 > 0. && sign * lean0 < 0.);
    worst_tangent = (std::max)(worst_tangent, std::acos(ct) * 180. / PI);
    // true mean curvature on the line: a / (2 sqrt(1.04)) (f_x = f_xy = f_yy = 0, f_y = +-0.2, f_xx = -+a)
    const double h = a / (2. * std::sqrt(1.04));
    const double e = std::abs(f.strength - h) / h;
    worst_strength = (std::max)(worst_strength, e);
    mean_strength += e / double(run_result.features.size());
  }
  std::cout << "  attributes (sine, jitter 0.1, r = 3 rho): worst normal angle " << worst_normal
            << " deg, worst tangent angle " << worst_tangent << " deg, strength error mean " << mean_strength
            << " worst " << worst_strength << std::endl;
  CHECK(!run_result.features.empty());
  // Normals come from the height quadric fitted over r = 3 rho, tangents from the MLS principal
  // directions, which the 4 % curvature noise of this sampling (jitter 0.1) tilts by a few degrees:
  // 5 and 10 degrees. The strength is the fitted peak of that noisy MLS curvature: 5 % on average,
  // 20 % at worst (about 5 standard deviations of the curvature noise at the ridge).
  CHECK(worst_normal < 5. && worst_tangent < 10.);
  CHECK(mean_strength < 0.05 && worst_strength < 0.2);
  (void)rho;
  return true;
}

// A writable map that counts its writes.
struct Counting_map
{
  typedef Sc::Point_3 key_type;
  typedef double value_type;
  typedef double reference;
  typedef boost::writable_property_map_tag category;
  std::size_t* count;
  friend void put(const Counting_map& m, const key_type&, double) { ++*m.count; }
  friend void put(const Counting_map& m, const std::pair<Sc::Point_3, Sc::Vector_3>&, double) { ++*m.count; }
};

struct Counting_status_map
{
  typedef Sc::Point_3 key_type;
  typedef RV::Fit_status value_type;
  typedef RV::Fit_status reference;
  typedef boost::writable_property_map_tag category;
  std::size_t* count;
  friend void put(const Counting_status_map& m, const key_type&, RV::Fit_status) { ++*m.count; }
};

// Output maps keyed by the elements of a std::vector, written by position (the function passes
// references to the range's elements).
typedef std::pair<Sc::Point_3, Sc::Vector_3> PN;
template <typename Value>
struct By_address_map
{
  typedef PN key_type;
  typedef Value value_type;
  typedef Value reference;
  typedef boost::writable_property_map_tag category;
  const PN* base;
  std::vector<Value>* out;
  friend void put(const By_address_map& m, const PN& k, const Value& v) { (*m.out)[std::size_t(&k - m.base)] = v; }
};

bool test_parameters_and_bad_input()
{
  typedef Sc::Point_3 Point;
  const std::vector<Sample> samples = sine_surface(0.1, 0.1, 3);
  const double rho = spacing_of(samples);
  const Run all = run<Sc>(samples, true);

  // a smaller epd_threshold keeps exactly the feature points whose EPD is below it
  const Run strict = run<Sc>(samples, true, RV_np::epd_threshold(0.5 * rho));
  std::size_t expected = 0;
  for (const Fp& f : all.features) expected += f.epd < 0.5 * rho ? 1 : 0;
  CHECK(strict.features.size() == expected && expected > 0 && expected < all.features.size());
  for (const Fp& f : strict.features) CHECK(f.epd < 0.5 * rho);

  // every parameter, package names first or CGAL names first: same result as the Point_set_3 run
  {
    std::vector<PN> pn;
    for (const Sample& smp : samples)
      pn.push_back(PN(Sc::Point_3(smp.p[0], smp.p[1], smp.p[2]), Sc::Vector_3(smp.n[0], smp.n[1], smp.n[2])));
    std::vector<double> epd1(pn.size()), epd2(pn.size());
    std::vector<RV::Mls_curvature<Sc> > curv1(pn.size()), curv2(pn.size());
    std::size_t calls = 0;
    const std::function<bool(double)> cb = [&](double) { ++calls; return true; };
    std::vector<RV::Feature_point<Sc> > out1, out2;
    CGAL::detect_ridge_valley_points<CGAL::Sequential_tag>(
      pn, std::back_inserter(out1),
      RV_np::epd_threshold(rho).neighbor_screening(true).number_of_scales(0).average_spacing(rho).gaussian_width(rho)
        .normal_radius(3. * rho).epd_map(By_address_map<double>{pn.data(), &epd1})
        .curvature_map(By_address_map<RV::Mls_curvature<Sc> >{pn.data(), &curv1})
        .point_map(CGAL::First_of_pair_property_map<PN>()).normal_map(CGAL::Second_of_pair_property_map<PN>())
        .neighbor_radius(3. * rho).callback(cb).geom_traits(Sc()));
    CGAL::detect_ridge_valley_points<CGAL::Sequential_tag>(
      pn, std::back_inserter(out2),
      RV_np::point_map(CGAL::First_of_pair_property_map<PN>()).normal_map(CGAL::Second_of_pair_property_map<PN>())
        .neighbor_radius(3. * rho).callback(cb).geom_traits(Sc())
        .epd_threshold(rho).neighbor_screening(true).average_spacing(rho).gaussian_width(rho).number_of_scales(8)
        .normal_radius(3. * rho).epd_map(By_address_map<double>{pn.data(), &epd2})
        .curvature_map(By_address_map<RV::Mls_curvature<Sc> >{pn.data(), &curv2}));
    const Run reference = run<Sc>(samples, true, RV_np::average_spacing(rho));
    CHECK(out1.size() == reference.features.size() && out2.size() == reference.features.size());
    for (std::size_t k = 0; k < out1.size(); ++k)
      CHECK(to_fp(out1[k]) == reference.features[k] && to_fp(out2[k]) == reference.features[k]);
    for (std::size_t i = 0; i < pn.size(); ++i) {
      CHECK(epd1[i] == reference.epd[i] || (std::isinf(epd1[i]) && std::isinf(reference.epd[i])));
      CHECK(epd2[i] == epd1[i] || (std::isinf(epd1[i]) && std::isinf(epd2[i])));
      CHECK(curv1[i].mean_curvature == reference.mean[i] && curv2[i].mean_curvature == reference.mean[i]);
    }
    CHECK(calls > 0);
    std::cout << "  every named parameter, both orders: OK" << std::endl;
  }

  // unoriented normals: flip half of them at random; the lines stay where they are, the type of a
  // feature point is then relative to its source's normal (a ridge seen from below is a valley)
  {
    std::vector<Sample> flipped = samples;
    std::vector<char> is_flipped(samples.size(), 0);
    CGAL::Random rnd(41);
    for (std::size_t i = 0; i < flipped.size(); ++i)
      if (rnd.get_bool()) {
        is_flipped[i] = 1;
        for (int c = 0; c < 3; ++c) flipped[i].n[c] = -flipped[i].n[c];
      }
    const Run r = run<Sc>(flipped, true);
    const std::vector<True_line> lines = sine_surface_lines();
    CHECK(r.features.size() >= all.features.size() / 2);
    for (Fp f : r.features) {
      if (is_flipped[f.source])
        f.type = f.type == RV::Feature_type::RIDGE ? RV::Feature_type::VALLEY : RV::Feature_type::RIDGE;
      std::vector<Fp> one(1, f);
      CHECK(max_distance(one, lines) < rho);
    }
    std::cout << "  unoriented normals: " << r.features.size() << " feature points (oriented: " << all.features.size()
              << "), all on the right line: OK" << std::endl;
  }

  // callback: progress reaches 1; interrupting leaves the output and the EPD map untouched
  {
    std::vector<Point> pts;
    for (const Sample& smp : samples) pts.push_back(Point(smp.p[0], smp.p[1], smp.p[2]));
    double last = -1.;
    bool monotone = true;
    std::vector<RV::Feature_point<Sc> > out;
    CGAL::detect_ridge_valley_points<CGAL::Sequential_tag>(
      pts, std::back_inserter(out), RV_np::callback([&](double x) { monotone = monotone && x >= last; last = x; return true; }));
    CHECK(monotone && last == 1.);
    CHECK(!out.empty());  // defaults only, estimated normals
    // interrupted before the finest scale is done: nothing written; after it: the curvature and
    // status maps for every point, the EPD map and the output untouched (a cloud of two scales at
    // least: with one, the finest scale ends at an advancement of 1)
    std::vector<Point> dense;
    for (const Sample& smp : sine_surface(0.05, 0.1, 3)) dense.push_back(Point(smp.p[0], smp.p[1], smp.p[2]));
    for (const double stop_at : {0.1, 0.8}) {
      std::size_t writes = 0, status_writes = 0;
      std::vector<RV::Feature_point<Sc> > none;
      CGAL::detect_ridge_valley_points<CGAL::Sequential_tag>(
        dense, std::back_inserter(none),
        RV_np::callback([stop_at](double x) { return x < stop_at; })
          .epd_map(Counting_map{&writes})
          .fit_status_map(Counting_status_map{&status_writes}));
      CHECK(none.empty() && writes == 0);
      CHECK(status_writes == (stop_at < 0.5 ? 0 : dense.size()));
    }
    std::size_t writes = 0;
    std::vector<RV::Feature_point<Sc> > none;
    CGAL::detect_ridge_valley_points<CGAL::Sequential_tag>(pts, std::back_inserter(none), RV_np::epd_map(Counting_map{&writes}));
    CHECK(writes == pts.size());
  }

  // degenerate clouds never crash and give no feature point
  {
    std::vector<std::vector<Point> > clouds(4);
    clouds[0].push_back(Point(0., 0., 0.));
    for (int i = 0; i < 5; ++i) clouds[1].push_back(Point(i, i * i, 0.));
    for (int i = 0; i < 40; ++i) clouds[2].push_back(Point(0.1 * i, 0.2 * i, 0.3 * i));  // collinear
    for (int i = 0; i < 50; ++i) clouds[3].push_back(Point(1., 2., 3.));                 // one point, repeated
    for (const std::vector<Point>& c : clouds) {
      std::vector<RV::Feature_point<Sc> > out;
      CGAL::detect_ridge_valley_points<CGAL::Sequential_tag>(c, std::back_inserter(out));
      CHECK(out.empty());
    }
    std::vector<Point> empty;
    std::vector<RV::Feature_point<Sc> > out;
    bool thrown = false;
    try { CGAL::detect_ridge_valley_points<CGAL::Sequential_tag>(empty, std::back_inserter(out)); }
    catch (const std::invalid_argument&) { thrown = true; }
    CHECK(thrown);
    thrown = false;
    try {
      CGAL::detect_ridge_valley_points<CGAL::Sequential_tag>(clouds[2], std::back_inserter(out), RV_np::epd_threshold(-1.));
    } catch (const std::invalid_argument&) { thrown = true; }
    CHECK(thrown);
    std::cout << "  degenerate and bad input: OK" << std::endl;
  }
  return true;
}

// Issue 6, the bad-input table of the manual (section "Bad Input") for the detection, each row
// against the documented behaviour: zero, NaN or infinite normals and coordinates throw and write
// nothing; non-unit normals are normalised (same result as unit ones); outliers far above the surface
// neither become feature points nor move the ones of the surface off the lines; a cloud twice as
// dense on one half still gives both lines (within the local spacing, with the right type).
bool test_bad_input_table()
{
  typedef Sc::Point_3 Point;
  typedef Sc::Vector_3 Vector;
  const std::vector<Sample> samples = sine_surface(0.08, 0.1, 5);
  const double rho = spacing_of(samples);
  const std::vector<True_line> lines = sine_surface_lines();
  auto to_pairs = [](const std::vector<Sample>& in) {
    std::vector<PN> out;
    for (const Sample& x : in) out.push_back(PN(Point(x.p[0], x.p[1], x.p[2]), Vector(x.n[0], x.n[1], x.n[2])));
    return out;
  };
  auto np = RV_np::point_map(CGAL::First_of_pair_property_map<PN>()).normal_map(CGAL::Second_of_pair_property_map<PN>());
  // throws std::invalid_argument, and neither the output iterator nor the EPD map is written
  auto throws_untouched = [&](const std::vector<PN>& pn) {
    std::vector<RV::Feature_point<Sc> > out;
    std::size_t writes = 0;
    try {
      CGAL::detect_ridge_valley_points<CGAL::Sequential_tag>(pn, std::back_inserter(out), np.epd_map(Counting_map{&writes}));
    } catch (const std::invalid_argument&) {
      return out.empty() && writes == 0;
    }
    return false;
  };
  const std::vector<PN> good = to_pairs(samples);
  for (const Vector bad : {Vector(0., 0., 0.), Vector(std::nan(""), 0., 1.), Vector(0., std::numeric_limits<double>::infinity(), 1.)}) {
    std::vector<PN> pn = good;
    pn[pn.size() / 2].second = bad;
    CHECK(throws_untouched(pn));
  }
  for (const double bad : {std::nan(""), std::numeric_limits<double>::infinity()}) {
    std::vector<PN> pn = good;
    pn[7].first = Point(pn[7].first.x(), bad, pn[7].first.z());
    CHECK(throws_untouched(pn));
  }
  // non-unit normals: normalised
  {
    std::vector<PN> scaled = good;
    for (std::size_t i = 0; i < scaled.size(); ++i) scaled[i].second = (i % 2 ? 3.7 : 0.01) * scaled[i].second;
    std::vector<RV::Feature_point<Sc> > a, b;
    CGAL::detect_ridge_valley_points<CGAL::Sequential_tag>(good, std::back_inserter(a), np);
    CGAL::detect_ridge_valley_points<CGAL::Sequential_tag>(scaled, std::back_inserter(b), np);
    CHECK(!a.empty() && a.size() == b.size());
    for (std::size_t k = 0; k < a.size(); ++k)
      CHECK(a[k].source_index == b[k].source_index && CGAL::squared_distance(a[k].position, b[k].position) <= 1e-20 * rho * rho);
  }
  // outliers: 60 points 1 to 3 above the surface (r = 3 rho is 0.25 here: no outlier is in a
  // neighbourhood of the surface, but each one shifts rho, by about 1 % in all)
  {
    std::vector<Sample> with_outliers = samples;
    CGAL::Random rnd(8);
    for (int k = 0; k < 60; ++k) {
      Sample o = samples[std::size_t(rnd.get_int(0, int(samples.size())))];
      o.p[2] += rnd.get_double(1., 3.);
      with_outliers.push_back(o);
    }
    const Run ref = run<Sc>(samples, true), r = run<Sc>(with_outliers, true);
    std::size_t on_outliers = 0;
    for (const Fp& f : r.features) on_outliers += f.source >= samples.size();
    const double worst = max_distance(r.features, lines);
    std::cout << "  60 outliers: " << r.features.size() << " feature points (without: " << ref.features.size() << "), "
              << on_outliers << " on outliers, max distance to the lines " << worst / rho << " rho" << std::endl;
    CHECK(on_outliers == 0 && worst < rho);
    CHECK(double(r.features.size()) >= 0.9 * double(ref.features.size()));
  }
  // dense and sparse: the half x < pi (the ridge) sampled twice as finely as the valley's half
  {
    std::vector<Sample> mixed;
    for (const Sample& x : sine_surface(0.04, 0.1, 6)) if (x.p[0] < PI) mixed.push_back(x);
    for (const Sample& x : samples) if (x.p[0] >= PI) mixed.push_back(x);
    const Run r = run<Sc>(mixed, true);
    const double rho_dense = spacing_of(sine_surface(0.04, 0.1, 6)), rho_sparse = rho;
    double worst[2] = {0., 0.};
    std::size_t count[2] = {0, 0};
    for (const Fp& f : r.features) {
      const int k = f.type == RV::Feature_type::RIDGE ? 0 : 1;
      worst[k] = (std::max)(worst[k], lines[k].distance(f.p));
      ++count[k];
    }
    const double cov_r = coverage(lines[0], positions_of_type(r.features, RV::Feature_type::RIDGE), rho_dense, 3. * rho_dense, rho_dense / 4.);
    const double cov_v = coverage(lines[1], positions_of_type(r.features, RV::Feature_type::VALLEY), rho_sparse, 3. * rho_sparse, rho_sparse / 4.);
    std::cout << "  dense ridge half (rho " << rho_dense << "), sparse valley half (rho " << rho_sparse << "): " << count[0]
              << " ridge points, worst " << worst[0] / rho_dense << " local rho, coverage " << cov_r << "; " << count[1]
              << " valley points, worst " << worst[1] / rho_sparse << " local rho, coverage " << cov_v << std::endl;
    CHECK(count[0] > 0 && count[1] > 0 && worst[0] < rho_dense && worst[1] < rho_sparse);
    CHECK(cov_r >= 0.95 && cov_v >= 0.95);  // as on the uniform surface (test_sine_surface)
  }
  return true;
}

// ------------------------------------------------------------------------------------------------

/*
  (7) CGAL's fandisk sampled at random by area (20000 points) and moved onto the mesh blurred by a
  Gaussian of sigma = 2 rho (exact normals of the blurred surface), the detection benchmark's case
  mesh:fandisk (quality::mesh_case(), benchmarks/Ridge_valley_3/Quality/mesh_cases.h). Truth: the crest
  of the blurred surface across each sharp edge (dihedral angle above 30 degrees) of the mesh, from the
  mesh and the blur only. Scores of the benchmark (detection_quality.h): a feature point is right within
  rho of a true line of its type, a true-line sample is found with a feature point of its type within
  rho; corners, the 4-30 degree creases of the tessellated faces and the edges whose crest vanished in
  the blur are not scored around. Bound: F1 >= 0.95 for the feature points and for the polylines, with
  the given and with estimated normals (the target of the issue on accuracy on real scans). Measured at
  commit e227f80: points 0.980 / 0.980, lines 0.969 / 0.964 (exact / estimated normals).

  (8) The same samples left on the sharp mesh, with its face normals (what `ridge_valley_3 sample`
  writes) or none: the truth is the sharp edges themselves. Face normals jump across an edge, which
  every tangent-frame fit of the package misreads unless they are replaced near the jumps
  (smooth_normal_jumps() in Point_cloud.h), and the EPD test's border and bending rules misread the
  fold unless they look at it twice (Epd_crease.h). Bound: F1 >= 0.78 for the points and 0.85 for the
  polylines with either normals, 0.05 below what was measured when it was set: points 0.833 / 0.864,
  lines 0.900 / 0.925 (face / estimated normals); with the plain rules 0.701 / 0.731 and 0.756 / 0.794,
  with the face normals taken as they are 0.07 / 0.07.

  (9) CGAL's joint blurred by sigma = rho, its samples moved along the exact normals by a Gaussian
  noise of 0.2 rho (the benchmark's mesh:joint --blur 1 --noise 0.2): crests of radius about rho along
  the rims of its bores, which the finest scale widened for the noise (7 rho) smears, and which the
  strong peaks of the narrow scale keep (strong_narrow_peaks() in Detection_smoothing.h). Bound: F1 >=
  0.88 for the points and the polylines with either normals, 0.05 below what was measured when it was
  set: points 0.951 / 0.933, lines 0.947 / 0.929 (exact / estimated normals); without the narrow
  peaks 0.660 / 0.685 and 0.658 / 0.670.
*/
bool test_cad_mesh(const std::string& mesh, double blur, double noise, double min_point_f1, double min_line_f1)
{
  const std::string name = std::string(blur > 0. ? "blurred " : "sharp ") + mesh + (noise > 0. ? ", noisy" : "");
  quality::Case c = quality::mesh_case(RV3_CGAL_DATA_DIR, mesh, 20000, blur, 1);
  if (c.samples.empty()) {
    std::cout << "  " << name << ": no samples (run scripts/fetch_cgal_data.sh)\n";
    return false;
  }
  quality::prepare_truth(c);
  CGAL::Random rnd(18);
  for (bench::Sample& x : c.samples) {  // along the exact normal, which stays the given one
    const double e = noise > 0. ? noise * c.rho * gaussian(rnd) : 0.;
    for (int k = 0; k < 3; ++k) x.p[k] += e * x.n[k];
  }
  for (bool given_normals : {true, false}) {
    CGAL::Point_set_3<Epick::Point_3> ps;
    if (given_normals) ps.add_normal_map();
    for (const bench::Sample& x : c.samples) {
      const auto it = ps.insert(Epick::Point_3(x.p[0], x.p[1], x.p[2]));
      if (given_normals) ps.normal(*it) = Epick::Vector_3(x.n[0], x.n[1], x.n[2]);
    }
    std::vector<RV::Feature_point<Epick> > found;
    CGAL::detect_ridge_valley_points<CGAL::Parallel_if_available_tag>(ps, std::back_inserter(found), ps.parameters());
    std::vector<quality::Detection> det;
    for (const auto& f : found)
      det.push_back(quality::Detection{{f.position.x(), f.position.y(), f.position.z()},
                                       f.type == RV::Feature_type::RIDGE ? quality::RIDGE : quality::VALLEY});
    std::vector<RV::Feature_line<Epick> > lines;
    CGAL::extract_ridge_valley_lines(found, std::back_inserter(lines));
    std::vector<quality::Line> polylines;
    for (const auto& l : lines) {
      quality::Line q;
      for (const auto& nd : l.nodes) q.pts.push_back({nd.position.x(), nd.position.y(), nd.position.z()});
      if (l.is_closed) q.pts.push_back(q.pts.front());
      q.type = l.type == RV::Feature_type::RIDGE ? quality::RIDGE : quality::VALLEY;
      polylines.push_back(q);
    }
    const quality::Score points = quality::score(c, det, true);
    const quality::Line_score ls = quality::score_lines(c, polylines);
    std::cout << "  " << name << ", " << (given_normals ? "given" : "estimated") << " normals: " << found.size()
              << " feature points, P / R / F1 " << points.precision << " / " << points.recall << " / " << points.f1
              << "; " << lines.size() << " polylines (" << ls.fragments << " fragments), F1 " << ls.s.f1 << "\n";
    CHECK(points.f1 >= min_point_f1);
    CHECK(ls.s.f1 >= min_line_f1);
  }
  return test::report(name + ", random samples", true);
}

int main()
{
  bool ok = true;
  ok = test_sine_surface(0.1, 0., "sine_j01") && ok;
  ok = test_sine_surface(0.3, 6., "sine_j03_r6") && ok;
  ok = test_sine_surface_dense() && ok;
  ok = test_paper_criterion() && ok;
  ok = test_close_ridges() && ok;
  ok = test_noisy_close_ridges() && ok;
  ok = test_far_outliers() && ok;
  ok = test_uniform_outliers() && ok;
  ok = test_holes() && ok;
  for (unsigned int seed : {1u, 2u}) ok = test_density_step(seed) && ok;
  ok = test_noisy_density_step() && ok;
  for (double offset : {0.2, 0.5}) ok = test_overlapping_scans(offset) && ok;
  ok = test_mesh_holes() && ok;
  ok = test_cad_mesh("fandisk", 2., 0., 0.95, 0.95) && ok;
  ok = test_cad_mesh("fandisk", 0., 0., 0.78, 0.85) && ok;
  ok = test_cad_mesh("joint", 1., 0.2, 0.88, 0.88) && ok;
  ok = test_constant_curvature() && ok;
  ok = test_random_sphere() && ok;
  ok = test_noise() && ok;
  ok = test_kernels_and_concurrency() && ok;
  ok = test_offset_and_scale() && ok;
  ok = test_input_order() && ok;
  ok = test_coincident_points() && ok;
  ok = test::report("bad input table", test_bad_input_table()) && ok;
  ok = test_attributes() && ok;
  ok = test_parameters_and_bad_input() && ok;
  std::cout << (ok ? "OK" : "FAILED") << std::endl;
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
