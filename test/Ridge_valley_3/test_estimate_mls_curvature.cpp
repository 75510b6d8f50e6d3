// Tests of CGAL::estimate_mls_curvature() against analytic surfaces (sphere, cylinder, plane,
// saddle, torus), invariants (normal flip, rigid motion, scaling, point order), input types,
// concurrency, kernels, noise, callbacks and bad input, and the orientation of estimated normals on
// CGAL's part.off.

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/IO/read_points.h>
#include <CGAL/compute_average_spacing.h>
#include <CGAL/estimate_mls_curvature.h>

#include "test_utils.h"

#include <rv3_samples/blurred_surface.h>

#include <map>
#include <stdexcept>
#include <utility>

namespace RV = CGAL::Ridge_valley_3;
namespace RV_np = CGAL::Ridge_valley_3::parameters;
typedef CGAL::Simple_cartesian<double> Sc;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
typedef CGAL::Exact_predicates_exact_constructions_kernel Epeck;

// Output maps keyed by the element itself, for ranges that are not Point_set_3.
typedef std::pair<Sc::Point_3, Sc::Vector_3> PN;
template <typename Traits = Sc>
struct Address_map  // key: the element's address, so that equal points do not collide
{
  typedef PN key_type; typedef RV::Mls_curvature<Traits> value_type; typedef value_type& reference;
  typedef boost::writable_property_map_tag category;
  std::map<const PN*, value_type>* m;
  friend void put(const Address_map& a, const PN& k, const value_type& v) { (*a.m)[&k] = v; }
};
struct Discard
{
  typedef Sc::Point_3 key_type; typedef RV::Mls_curvature<Sc> value_type; typedef value_type reference;
  typedef boost::writable_property_map_tag category;
  friend void put(const Discard&, const key_type&, const value_type&) {}
};

// Curvature results in double, in sample order.
struct Result { double mean, gaussian, k_max, k_min; double dmax[3], dmin[3]; RV::Fit_status status; double normal[3]; };

template <typename Kernel, typename Concurrency = CGAL::Sequential_tag, typename ExtraNP = RV_np::Default_named_parameters>
std::vector<Result> run(const std::vector<test::Sample>& samples, bool with_normals,
                        const ExtraNP& extra = RV_np::default_values())
{
  typedef typename Kernel::Point_3 Point;
  typedef typename Kernel::Vector_3 Vector;
  CGAL::Point_set_3<Point> ps;
  if (with_normals) ps.add_normal_map();
  for (const test::Sample& s : samples) {
    const Point p(s.p[0], s.p[1], s.p[2]);
    if (with_normals) ps.insert(p, Vector(s.n[0], s.n[1], s.n[2])); else ps.insert(p);
  }
  auto curv = ps.template add_property_map<RV::Mls_curvature<Kernel> >("curvature").first;
  auto status = ps.template add_property_map<RV::Fit_status>("status", RV::Fit_status::DEGENERATE).first;
  CGAL::estimate_mls_curvature<Concurrency>(
    ps, curv, RV_np::combine(RV_np::combine(ps.parameters(), extra), RV_np::fit_status_map(status)));
  std::vector<Result> out;
  for (auto i : ps) {
    const RV::Mls_curvature<Kernel>& c = curv[i];
    Result r = {CGAL::to_double(c.mean_curvature), CGAL::to_double(c.gaussian_curvature),
                CGAL::to_double(c.k_max), CGAL::to_double(c.k_min),
                {CGAL::to_double(c.max_direction.x()), CGAL::to_double(c.max_direction.y()), CGAL::to_double(c.max_direction.z())},
                {CGAL::to_double(c.min_direction.x()), CGAL::to_double(c.min_direction.y()), CGAL::to_double(c.min_direction.z())},
                status[i],
                {CGAL::to_double(c.normal.x()), CGAL::to_double(c.normal.y()), CGAL::to_double(c.normal.z())}};
    out.push_back(r);
  }
  return out;
}

template <typename F>
test::Error_stats errors(const std::vector<test::Sample>& s, const std::vector<Result>& r, F field)
{
  std::vector<double> e;
  for (std::size_t i = 0; i < s.size(); ++i) e.push_back(field(s[i], r[i]));
  return test::error_stats(e);
}

double rel_mean_error(const test::Sample& s, const Result& r) { return (r.mean - s.mean) / s.mean; }

// Sphere of radius R: H = 1/R, K = 1/R^2, k_max = k_min = 1/R. The MLS estimate carries a
// discretisation error that shrinks with the angle r/R subtended by the neighbourhood; with exact
// normals we measured 0.4-0.6 % mean and < 5 % worst relative error from 2k to 32k points (the
// worst points sit where the Fibonacci lattice is least regular); bounds: 2 % mean, 8 % max.
template <typename Kernel>
bool test_sphere(std::size_t N)
{
  const double R = 2.;
  const std::vector<test::Sample> s = test::sphere(N, R);
  const std::vector<Result> r = run<Kernel>(s, true);
  const test::Error_stats h = errors(s, r, rel_mean_error);
  const test::Error_stats k = errors(s, r, [](const test::Sample& a, const Result& b) { return (b.gaussian - a.gaussian) / a.gaussian; });
  const test::Error_stats k1 = errors(s, r, [](const test::Sample& a, const Result& b) { return (b.k_max - a.mean) / a.mean; });
  const test::Error_stats k2 = errors(s, r, [](const test::Sample& a, const Result& b) { return (b.k_min - a.mean) / a.mean; });
  std::cout << "  sphere N=" << N << ": |dH|/H mean " << h.mean << " max " << h.max << ", |dK|/K mean " << k.mean
            << ", k_max " << k1.mean << ", k_min " << k2.mean << std::endl;
  CHECK(h.mean < 0.02 && h.max < 0.08);
  CHECK(k.mean < 0.04 && k.max < 0.16);  // K ~ H^2: twice the relative error
  CHECK(k1.mean < 0.04 && k2.mean < 0.04);
  for (const Result& x : r) CHECK(x.status == RV::Fit_status::SUCCESS);
  return true;
}

// Accuracy of the default estimator on area-uniform random samples (20000 points, exact outward
// normals, default parameters), against the analytic curvatures, clean and with Gaussian noise of
// 0.2 rho on every coordinate. The bounds are the package's stated accuracy on irregular samples:
// relative RMS error of H <= 0.01 clean and <= 0.15 noisy, the sign of H right at >= 99 % of the
// points, the direction of the larger principal curvature within 0.5 degree (median, clean, where
// k1 - k2 exceeds a tenth of the largest |k|), no |k| beyond 10 times the largest true one, every
// fit a success. Measured (slope fit): torus 0.0044 clean / 0.091 noisy, ellipsoid 0.0020 / 0.071,
// sign 1.000, direction 0.013 / 0.011 degree; the paper's implicit MLS on the same clouds: 0.37 /
// 16.5 and 0.31 / 28.6 (printed, not asserted).
struct Random_accuracy { double h_error, sign_right, direction_median, k_ratio; std::size_t failures; };

Random_accuracy random_accuracy(const std::vector<test::Sample>& s, const std::vector<Result>& r)
{
  double se = 0., st = 0., k_true = 0., k_est = 0.;
  std::size_t right = 0, failures = 0;
  for (const test::Sample& x : s) k_true = (std::max)(k_true, (std::max)(std::abs(x.k1), std::abs(x.k2)));
  std::vector<double> angles;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (r[i].status != RV::Fit_status::SUCCESS) ++failures;
    se += (r[i].mean - s[i].mean) * (r[i].mean - s[i].mean);
    st += s[i].mean * s[i].mean;
    right += (r[i].mean > 0.) == (s[i].mean > 0.);
    k_est = (std::max)(k_est, (std::max)(std::abs(r[i].k_max), std::abs(r[i].k_min)));
    if (s[i].k1 - s[i].k2 <= 0.1 * k_true) continue;
    const double* d = r[i].k_max >= r[i].k_min ? r[i].dmax : r[i].dmin;  // the larger signed one
    const double c = std::abs(d[0] * s[i].d1[0] + d[1] * s[i].d1[1] + d[2] * s[i].d1[2]);
    angles.push_back(std::acos((std::min)(1., c)) * 180. / CGAL_PI);
  }
  std::sort(angles.begin(), angles.end());
  return {std::sqrt(se / st), double(right) / double(s.size()), angles.empty() ? 0. : angles[angles.size() / 2],
          k_est / k_true, failures};
}

bool test_random_samples()
{
  for (const char* name : {"torus", "ellipsoid"}) {
    CGAL::Random rnd(5);
    std::vector<test::Sample> s = std::string(name) == "torus" ? test::torus(20000, 1., 0.35, rnd)
                                                               : test::ellipsoid(20000, 1., 0.7, 0.45, rnd);
    std::vector<Sc::Point_3> pts;
    for (const test::Sample& x : s) pts.push_back(Sc::Point_3(x.p[0], x.p[1], x.p[2]));
    const double rho = test::reference_spacing(pts);
    for (double noise : {0., 0.2}) {
      std::vector<test::Sample> noisy = s;
      CGAL::Random nrnd(6);
      if (noise > 0.) test::add_noise(noisy, noise * rho, nrnd);
      const Random_accuracy a = random_accuracy(noisy, run<Sc, CGAL::Parallel_if_available_tag>(noisy, true));
      const Random_accuracy paper = random_accuracy(
        noisy, run<Sc, CGAL::Parallel_if_available_tag>(noisy, true, RV_np::curvature_estimator(RV::Curvature_estimator::IMPLICIT_MLS)));
      std::cout << "  random " << name << ", noise " << noise << " rho: H error " << a.h_error << ", sign right "
                << a.sign_right << ", direction median " << a.direction_median << " deg, max |k| / true "
                << a.k_ratio << ", failures " << a.failures << " (implicit MLS: H error " << paper.h_error
                << ", sign right " << paper.sign_right << ")" << std::endl;
      CHECK(a.h_error <= (noise > 0. ? 0.15 : 0.01));
      CHECK(a.sign_right >= 0.99);
      if (noise == 0.) CHECK(a.direction_median <= 0.5);
      CHECK(a.k_ratio <= 10.);
      CHECK(a.failures == 0);
    }
  }
  return true;
}

// The paper's estimator (curvature_estimator = IMPLICIT_MLS) on random samples: at a fixed
// neighbourhood radius its error is a sampling error that falls like 1/sqrt(points per
// neighbourhood), i.e. halves when the density quadruples. Measured on a random torus with
// r = 0.25: mean |dH| r = 0.14, 0.083, 0.041 at 10k, 40k, 160k points. Bound: each quadrupling
// cuts the error by at least 25 %, and the densest run is below 6 %.
bool test_convergence_random_sampling()
{
  double previous = 1e9, last = 0.;
  for (std::size_t N : {10000, 40000, 160000}) {
    CGAL::Random rnd(7);
    const std::vector<test::Sample> s = test::torus(N, 2., 0.7, rnd);
    const test::Error_stats h = errors(s, run<Sc, CGAL::Parallel_if_available_tag>(s, true, RV_np::neighbor_radius(0.25)
                                         .curvature_estimator(RV::Curvature_estimator::IMPLICIT_MLS)),
                                       [](const test::Sample& a, const Result& b) { return (b.mean - a.mean) * 0.7; });
    std::cout << "  random torus, r = 0.25, N=" << N << ": mean |dH| r " << h.mean << " p90 " << h.p90 << std::endl;
    CHECK(h.mean < 0.75 * previous);
    previous = last = h.mean;
  }
  CHECK(last < 0.06);
  return true;
}

// Cylinder of radius R: H = 1/(2R), K = 0, k_max = 1/R across the axis, k_min = 0 along it.
// Points closer than 2r to the open ends are left out (their neighbourhoods are one-sided).
bool test_cylinder()
{
  CGAL::Random rnd(7);
  const double R = 1., L = 4.;
  const std::vector<test::Sample> s = test::cylinder(20000, R, L, 0., rnd);  // regular grid
  const std::vector<Result> r = run<Sc>(s, true);
  const double rho = std::sqrt(2. * CGAL_PI * R * L / 20000.);
  std::vector<double> eh, ek, ekmax, axis_dot, kmin;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (std::abs(s[i].p[2]) > 0.5 * L - 6. * rho) continue;
    eh.push_back((r[i].mean - 0.5 / R) * 2. * R);
    ek.push_back(r[i].gaussian * R * R);
    ekmax.push_back((r[i].k_max - 1. / R) * R);
    kmin.push_back(r[i].k_min * R);
    axis_dot.push_back(r[i].dmax[2]);  // k_max direction is perpendicular to the axis (z)
  }
  const test::Error_stats h = test::error_stats(eh), k = test::error_stats(ek), d = test::error_stats(axis_dot);
  const test::Error_stats k1 = test::error_stats(ekmax), k2 = test::error_stats(kmin);
  std::cout << "  cylinder: |dH|/H mean " << h.mean << " max " << h.max << ", |K| R^2 mean " << k.mean
            << ", k_max rel " << k1.mean << ", |k_min| R " << k2.mean << ", |dir_max . axis| max " << d.max << std::endl;
  // regular sampling, rho ~ 0.035 R: the same discretisation error bound as the sphere
  CHECK(h.mean < 0.02 && h.max < 0.08);
  CHECK(k.mean < 0.02 && k1.mean < 0.03 && k2.mean < 0.02);
  CHECK(d.max < 0.1);  // within ~6 degrees of perpendicular everywhere
  return true;
}

// Plane: every curvature vanishes (exact normals make g linear along the normal).
bool test_plane()
{
  CGAL::Random rnd(3);
  const std::vector<test::Sample> s = test::height_field(test::plane(), -1., 1., -1., 1., 0.05, 0.6, rnd);
  const std::vector<Result> r = run<Sc>(s, true);
  double worst = 0.;
  for (const Result& x : r)
    worst = (std::max)({worst, std::abs(x.mean), std::abs(x.k_max), std::abs(x.k_min), std::sqrt(std::abs(x.gaussian))});
  std::cout << "  plane: max |curvature| " << worst << std::endl;
  CHECK(worst < 1e-6);  // rounding only: six orders below the curvatures (~1) of the other surfaces
  return true;
}

// Saddle z = x^2 - y^2 near the origin: H = 0, K = -4, k = +-2 (|k_max| = |k_min|) at the
// origin, and the Monge-patch formulas at every point within 0.3 of it.
bool test_saddle()
{
  CGAL::Random rnd(5);
  const double step = 0.01;
  const std::vector<test::Sample> s = test::height_field(test::saddle(), -0.5, 0.5, -0.5, 0.5, step, 0., rnd);
  const std::vector<Result> r = run<Sc>(s, true);
  std::vector<double> eh, ek;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i].p[0] * s[i].p[0] + s[i].p[1] * s[i].p[1] > 0.09) continue;
    eh.push_back(r[i].mean - s[i].mean);                 // absolute: H crosses 0
    ek.push_back((r[i].gaussian - s[i].gaussian) / 4.);  // relative to |K(0)| = 4
  }
  const test::Error_stats h = test::error_stats(eh), k = test::error_stats(ek);
  std::cout << "  saddle: |dH| mean " << h.mean << " max " << h.max << ", |dK|/4 mean " << k.mean << " max " << k.max << std::endl;
  // |k| ~ 2 here: 2 % of it is 0.04
  CHECK(h.mean < 0.04 && h.max < 0.16);
  CHECK(k.mean < 0.04 && k.max < 0.16);
  return true;
}

// Torus R = 2, r = 0.7 on a regular (u, v) grid: curvature varies over the surface, K changes
// sign, H > 0 everywhere. Same discretisation bounds as the sphere, relative to the tube's 1/r.
// On 40k random samples the default estimator (slope fit) measured mean |dH| r = 0.0011, p90 0.0015
// (commit 4c8f71c); bounded at 0.005 / 0.01, half the goal of 1 % for the RMS error of H
// (the implicit MLS has its own random-sample test, test_convergence_random_sampling()).
bool test_torus()
{
  const double R = 2., r = 0.7;
  std::vector<test::Sample> grid;
  const int nu = 400, nv = 140;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2. * CGAL_PI * i / nu, v = 2. * CGAL_PI * j / nv, c = std::cos(v), w = R + r * c;
      grid.push_back(test::make_sample(w * std::cos(u), w * std::sin(u), r * std::sin(v), c * std::cos(u),
                                       c * std::sin(u), std::sin(v), (R + 2. * r * c) / (2. * r * w), c / (r * w)));
    }
  const std::vector<Result> g = run<Sc, CGAL::Parallel_if_available_tag>(grid, true);
  const test::Error_stats h = errors(grid, g, [&](const test::Sample& a, const Result& b) { return (b.mean - a.mean) * r; });
  const test::Error_stats k = errors(grid, g, [&](const test::Sample& a, const Result& b) { return (b.gaussian - a.gaussian) * r * r; });
  std::size_t positive = 0;
  for (const Result& x : g) positive += x.mean > 0.;
  CGAL::Random rnd(11);
  const std::vector<test::Sample> s = test::torus(40000, R, r, rnd);
  const test::Error_stats hr = errors(s, run<Sc, CGAL::Parallel_if_available_tag>(s, true),
                                      [&](const test::Sample& a, const Result& b) { return (b.mean - a.mean) * r; });
  std::cout << "  torus grid: |dH| r mean " << h.mean << " max " << h.max << ", |dK| r^2 mean " << k.mean
            << "; random: |dH| r mean " << hr.mean << " p90 " << hr.p90 << std::endl;
  CHECK(h.mean < 0.02 && h.max < 0.08);
  CHECK(k.mean < 0.04);
  CHECK(positive == grid.size());
  CHECK(hr.mean < 0.005 && hr.p90 < 0.01);
  return true;
}

// Flipping every normal flips H, k_max and k_min and leaves K unchanged.
bool test_sign_flip()
{
  CGAL::Random rnd(13);
  std::vector<test::Sample> s = test::torus(5000, 2., 0.7, rnd);
  const std::vector<Result> a = run<Sc>(s, true);
  for (test::Sample& x : s) for (double& c : x.n) c = -c;
  const std::vector<Result> b = run<Sc>(s, true);
  double average = 0.;
  for (std::size_t i = 0; i < s.size(); ++i) {
    CHECK(std::abs(a[i].mean + b[i].mean) <= 1e-12 * (1. + std::abs(a[i].mean)));
    CHECK(std::abs(a[i].k_max + b[i].k_max) <= 1e-12 * (1. + std::abs(a[i].k_max)));
    CHECK(std::abs(a[i].gaussian - b[i].gaussian) <= 1e-12 * (1. + std::abs(a[i].gaussian)));
    average += a[i].mean / double(s.size());
  }
  CHECK(average > 0.5);  // outward normals: H of this torus is 1.0 on average over its area
  return true;
}

// Curvature is a property of the shape: rigid motions leave it, uniform scaling by s divides it
// by s (all default radii follow the data's spacing), and point order does not matter.
bool test_invariants()
{
  CGAL::Random rnd(17);
  const std::vector<test::Sample> s = test::torus(6000, 2., 0.7, rnd);
  const std::vector<Result> ref = run<Sc>(s, true);
  const double c = std::cos(0.7), sn = std::sin(0.7);
  for (double scale : {1e-3, 1., 1e3}) {
    for (double offset : {0., 1e6}) {
      std::vector<test::Sample> t = s;
      for (test::Sample& x : t) {
        const double p[3] = {x.p[0], x.p[1], x.p[2]}, n[3] = {x.n[0], x.n[1], x.n[2]};
        x.p[0] = scale * (c * p[0] - sn * p[1]) + offset; x.p[1] = scale * (sn * p[0] + c * p[1]) - offset;
        x.p[2] = scale * p[2] + 0.5 * offset;
        x.n[0] = c * n[0] - sn * n[1]; x.n[1] = sn * n[0] + c * n[1]; x.n[2] = n[2];
      }
      const std::vector<Result> r = run<Sc>(t, true);
      double worst = 0.;
      for (std::size_t i = 0; i < s.size(); ++i)
        worst = (std::max)(worst, std::abs(r[i].mean * scale - ref[i].mean) / (std::abs(ref[i].mean) + 0.1));
      // The input itself is rounded to ~offset * 2.2e-16 absolute; relative to the spacing
      // (0.03 * scale) that is the precision any method can reach; allow 100x for the second
      // derivatives. Without offset the results agree to rounding (1e-9).
      const double input_rounding = offset * 2.2e-16 / (0.03 * scale);
      const double bound = offset > 0. ? 100. * input_rounding : 1e-9;
      std::cout << "  scale " << scale << " offset " << offset << ": max relative change of H " << worst
                << " (bound " << bound << ")" << std::endl;
      CHECK(worst < bound);
    }
  }
  // reversed order
  std::vector<test::Sample> rev(s.rbegin(), s.rend());
  const std::vector<Result> r = run<Sc>(rev, true);
  for (std::size_t i = 0; i < s.size(); ++i)
    CHECK(std::abs(r[s.size() - 1 - i].mean - ref[i].mean) <= 1e-9 * (1. + std::abs(ref[i].mean)));
  return true;
}

// Point_set_3 and a std::vector of (point, normal) pairs give the same result.
bool test_input_types()
{
  const std::vector<test::Sample> s = test::sphere(3000, 1.);
  std::vector<PN> pairs;
  for (const test::Sample& x : s) pairs.push_back(PN(Sc::Point_3(x.p[0], x.p[1], x.p[2]), Sc::Vector_3(x.n[0], x.n[1], x.n[2])));
  std::map<const PN*, RV::Mls_curvature<Sc> > out;
  CGAL::estimate_mls_curvature<CGAL::Sequential_tag>(
    pairs, Address_map<>{&out},
    RV_np::point_map(CGAL::First_of_pair_property_map<PN>()).normal_map(CGAL::Second_of_pair_property_map<PN>()));
  const std::vector<Result> r = run<Sc>(s, true);
  CHECK(out.size() == pairs.size());
  for (std::size_t i = 0; i < pairs.size(); ++i)
    CHECK(CGAL::to_double(out[&pairs[i]].mean_curvature) == r[i].mean);
  return true;
}

// Sequential and parallel runs give identical results.
bool test_concurrency()
{
#ifdef CGAL_LINKED_WITH_TBB
  CGAL::Random rnd(19);
  const std::vector<test::Sample> s = test::torus(20000, 2., 0.7, rnd);
  const std::vector<Result> a = run<Sc, CGAL::Sequential_tag>(s, true);
  const std::vector<Result> b = run<Sc, CGAL::Parallel_tag>(s, true);
  for (std::size_t i = 0; i < s.size(); ++i)
    CHECK(a[i].mean == b[i].mean && a[i].gaussian == b[i].gaussian && a[i].dmax[0] == b[i].dmax[0]);
  const std::vector<Result> c = run<Sc, CGAL::Parallel_tag>(s, false);  // estimated normals too
  const std::vector<Result> d = run<Sc, CGAL::Sequential_tag>(s, false);
  for (std::size_t i = 0; i < s.size(); ++i) CHECK(c[i].mean == d[i].mean);
#else
  std::cout << "  (TBB not available: parallel run skipped)" << std::endl;
#endif
  return true;
}

// Without normals: estimated by jet fitting and oriented by MST. Clean sphere: same accuracy
// bound on average. Gaussian noise of 0.2 rho: position noise sigma enters H as ~sigma / h^2 /
// sqrt(points under the Gaussian), so at the default r = 3 rho (h = rho) it swamps 1/R (measured
// mean error > 400 %); the paper's remedy is a larger radius: with normal_radius = 6 rho and
// neighbor_radius = 9 rho (h = 3 rho) we measured 15 % mean, 31 % p90; bounds 25 % / 50 %.
bool test_estimated_normals_and_noise()
{
  const double R = 1.;
  std::vector<test::Sample> s = test::sphere(20000, R);
  const std::vector<Result> clean = run<Sc>(s, false);
  const test::Error_stats e = errors(s, clean, rel_mean_error);
  const double rho = std::sqrt(4. * CGAL_PI * R * R / 20000.);
  CGAL::Random rnd(23);
  test::add_noise(s, 0.2 * rho, rnd);
  const std::vector<Result> noisy =
    run<Sc, CGAL::Parallel_if_available_tag>(s, false, RV_np::normal_radius(6. * rho).neighbor_radius(9. * rho));
  const test::Error_stats n = errors(s, noisy, rel_mean_error);
  std::cout << "  estimated normals: clean mean " << e.mean << " p90 " << e.p90 << "; noise 0.2 rho: mean " << n.mean
            << " p90 " << n.p90 << std::endl;
  CHECK(e.mean < 0.02);
  CHECK(n.mean < 0.25 && n.p90 < 0.5);
  return true;
}

// Estimated normals must be as good as exact ones on a smooth, densely sampled surface: the
// paper's z = 2 sin x (1 + y/10) on a jittered grid (interior points, one radius from the border).
// Measured mean |dH| 0.0256 with exact normals, 0.0261 estimated (|H| up to 1.3); bound: the
// estimate costs at most 25 % more error, and both stay below 0.04.
bool test_estimated_normals_match_exact()
{
  test::Height_field hf;
  hf.f = [](double x, double y) { return 2. * std::sin(x) * (1. + y / 10.); };
  hf.fx = [](double x, double y) { return 2. * std::cos(x) * (1. + y / 10.); };
  hf.fy = [](double x, double) { return 0.2 * std::sin(x); };
  hf.fxx = [](double x, double y) { return -2. * std::sin(x) * (1. + y / 10.); };
  hf.fyy = [](double, double) { return 0.; };
  hf.fxy = [](double x, double) { return 0.2 * std::cos(x); };
  CGAL::Random rnd(1);
  const std::vector<test::Sample> s = test::height_field(hf, 0., 2. * CGAL_PI, 0., CGAL_PI, 0.05, 0.3, rnd);
  const std::vector<Result> exact = run<Sc, CGAL::Parallel_if_available_tag>(s, true);
  const std::vector<Result> estimated = run<Sc, CGAL::Parallel_if_available_tag>(s, false);
  std::vector<double> e1, e2;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double x = s[i].p[0], y = s[i].p[1];
    if (x < 0.3 || x > 2. * CGAL_PI - 0.3 || y < 0.3 || y > CGAL_PI - 0.3) continue;
    e1.push_back(exact[i].mean - s[i].mean);
    e2.push_back(estimated[i].mean - s[i].mean);
  }
  const test::Error_stats a = test::error_stats(e1), b = test::error_stats(e2);
  std::cout << "  sine surface: mean |dH| exact normals " << a.mean << ", estimated " << b.mean << std::endl;
  CHECK(a.mean < 0.04 && b.mean < 0.04);
  CHECK(b.mean <= 1.25 * a.mean);
  return true;
}

// Unoriented normals: neighbours are oriented locally, so |H| is right and the sign follows
// each point's own normal.
bool test_unoriented_normals()
{
  CGAL::Random rnd(29);
  std::vector<test::Sample> s = test::sphere(8000, 1.);
  std::vector<bool> flipped(s.size());
  for (std::size_t i = 0; i < s.size(); ++i)
    if ((flipped[i] = rnd.get_bool())) for (double& c : s[i].n) c = -c;
  const std::vector<Result> r = run<Sc>(s, true);
  const test::Error_stats e = errors(s, r, [&](const test::Sample& a, const Result& b) { return (std::abs(b.mean) - a.mean) / a.mean; });
  for (std::size_t i = 0; i < s.size(); ++i) CHECK((r[i].mean < 0.) == flipped[i]);
  CHECK(e.mean < 0.02);
  return true;
}

// Estimated normals on a cloud of two separate parts (two unit spheres 3 apart, 4000 points each):
// each part is oriented from its own highest point, so the normals point outward and H = +1 on both.
// CGAL::mst_orient_normals() orients the part of its seed only (on this pair, 5000 of 10000 points
// of a random sample), which is why the package orients each connected part itself. Bound: the sign
// of H right at >= 99 % of the points of each sphere (measured: every point).
bool test_estimated_normals_on_separate_parts()
{
  std::vector<test::Sample> s = test::sphere(4000, 1.);
  const std::size_t half = s.size();
  for (std::size_t i = 0; i < half; ++i) {
    test::Sample copy = s[i];
    copy.p[0] += 3.;
    s.push_back(copy);
  }
  const std::vector<Result> r = run<Sc>(s, false);
  std::size_t right[2] = {0, 0};
  for (std::size_t i = 0; i < s.size(); ++i) right[i < half ? 0 : 1] += r[i].mean > 0. ? 1 : 0;
  std::cout << "  two spheres, estimated normals: H > 0 at " << right[0] << " and " << right[1] << " of " << half
            << " points" << std::endl;
  CHECK(double(right[0]) >= 0.99 * double(half) && double(right[1]) >= 0.99 * double(half));
  return true;
}

// Estimated normals on a noisy CAD part: CGAL's part.off (a block with a pocket, holes and sharp
// edges), 20000 points at random by area, Gaussian noise of 0.2 rho (four noise seeds), no normals
// given. Truth: the outward normal of the face each point was drawn on. Across a sharp edge the
// faces' normals meet at 90 degrees or more, so one pair of noisy neighbours cannot tell the sign;
// smooth regions oriented against each other by all the edges along their border get the pocket
// and its walls right. Measured: 1 to 4 points inward per seed (eight seeds); a spanning tree over
// the points (as CGAL::mst_orient_normals) turned the whole pocket inward, about 4900 points, at two
// of the eight. Bound: at most 1 % inward (a point at an edge, whose estimated normal is the bisector
// of two faces, may lean past 90 degrees from its own face).
bool test_estimated_normals_on_noisy_cad_part()
{
  const rv3_samples::Reference_mesh mesh(std::string(RV3_CGAL_DATA_DIR) + "/part.off");
  const std::vector<rv3_samples::Surface_point> on_mesh = rv3_samples::area_uniform_sample(mesh, 20000, 1);
  std::vector<test::Sample> clean;
  std::vector<Sc::Point_3> positions;
  for (const rv3_samples::Surface_point& q : on_mesh) {
    const rv3_samples::Vec3 n = mesh.face_normal(q.face);
    clean.push_back(test::make_sample(q.p[0], q.p[1], q.p[2], n[0], n[1], n[2], 0., 0.));
    positions.push_back(Sc::Point_3(q.p[0], q.p[1], q.p[2]));
  }
  const double rho = CGAL::compute_average_spacing<CGAL::Sequential_tag>(positions, 6);
  for (unsigned int seed = 1; seed <= 4; ++seed) {
    std::vector<test::Sample> s = clean;
    CGAL::Random rnd(seed);
    test::add_noise(s, 0.2 * rho, rnd);
    const std::vector<Result> r = run<Sc, CGAL::Parallel_if_available_tag>(s, false);
    std::size_t inward = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
      inward += r[i].normal[0] * s[i].n[0] + r[i].normal[1] * s[i].n[1] + r[i].normal[2] * s[i].n[2] < 0.;
    std::cout << "  part.off, 0.2 rho noise (seed " << seed << "), estimated normals: " << inward << " of " << s.size()
              << " inward" << std::endl;
    CHECK(double(inward) <= 0.01 * double(s.size()));
  }
  return true;
}

// Estimated normals on thin-walled parts: CGAL's part.off blurred by a Gaussian of 3 rho with 0.1 rho
// of noise along the normals, and rotor.off (a hub with thin blades) blurred by 2 rho with 0.2 rho of
// noise; 20000 points at random by area (rv3_samples::random_blurred_sample), no normals given. Truth:
// the outward normals of the blurred surface. Where a wall is not much thicker than the fit's reach,
// the jet spans both of its sides and its normal lies near the surface's tangent plane: a chain of
// such points turns the orientation inside a smooth region (part: 8266 and 18833 of 19968 inward with
// the two noise draws below when the orientation spread depth-first through them), and a blade reached
// through a few such points comes out inside out (rotor: 10384 of 13859 inward). The orientation
// spreads through the points whose neighbours lie near their tangent plane first, and a piece reached
// only through a weak link is turned outward by its own farthest points (Orient_normals.h). Measured:
// part 251 and 205 of 19972 inward, rotor 8 of 13862. Bound: at most 2 % inward (part's rims thinner
// than the fit's reach hold 628 normals more than 25 degrees off, which may come out either way).
void add_noise_along_normals(std::vector<test::Sample>& s, double sigma, unsigned int seed)
{
  CGAL::Random rnd(seed);
  for (test::Sample& x : s) {
    const double u1 = rnd.get_double(1e-12, 1.), u2 = rnd.get_double(0., 1.);
    const double e = sigma * std::sqrt(-2. * std::log(u1)) * std::cos(2. * CGAL_PI * u2);
    for (int c = 0; c < 3; ++c) x.p[c] += e * x.n[c];
  }
}

bool test_estimated_normals_on_thin_walls()
{
  struct Case { const char* mesh; double blur, noise; unsigned int noise_seed; };
  const Case cases[] = {{"part", 3., 0.1, 18}, {"part", 3., 0.1, 5}, {"rotor", 2., 0.2, 18}};
  std::string last_mesh;
  double last_blur = 0.;
  std::vector<test::Sample> clean;
  double rho = 0.;
  for (const Case& c : cases) {
    if (c.mesh != last_mesh || c.blur != last_blur) {
      const rv3_samples::Reference_mesh mesh(std::string(RV3_CGAL_DATA_DIR) + "/" + c.mesh + ".off");
      const rv3_samples::Random_blurred_sample sample = rv3_samples::random_blurred_sample(mesh, 20000, c.blur, 1);
      clean.clear();
      for (std::size_t i = 0; i < sample.points.size(); ++i) {
        const rv3_samples::Vec3 &p = sample.points[i], &n = sample.normals[i];
        clean.push_back(test::make_sample(p[0], p[1], p[2], n[0], n[1], n[2], 0., 0.));
      }
      rho = rv3_samples::mean_spacing(sample.points);
      last_mesh = c.mesh;
      last_blur = c.blur;
    }
    std::vector<test::Sample> s = clean;
    add_noise_along_normals(s, c.noise * rho, c.noise_seed);
    const std::vector<Result> r = run<Sc, CGAL::Parallel_if_available_tag>(s, false);
    std::size_t inward = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
      inward += r[i].normal[0] * s[i].n[0] + r[i].normal[1] * s[i].n[1] + r[i].normal[2] * s[i].n[2] < 0.;
    std::cout << "  " << c.mesh << " blurred by " << c.blur << " rho, " << c.noise << " rho noise (seed " << c.noise_seed
              << "), estimated normals: " << inward << " of " << s.size() << " inward" << std::endl;
    CHECK(double(inward) <= 0.02 * double(s.size()));
  }
  return true;
}

// The curvature map is written only when the computation completes.
bool test_callback()
{
  const std::vector<test::Sample> s = test::sphere(5000, 1.);
  CGAL::Point_set_3<Sc::Point_3> ps;
  ps.add_normal_map();
  for (const test::Sample& x : s) ps.insert(Sc::Point_3(x.p[0], x.p[1], x.p[2]), Sc::Vector_3(x.n[0], x.n[1], x.n[2]));
  auto curv = ps.add_property_map<RV::Mls_curvature<Sc> >("curvature").first;
  double last = 0.;
  std::size_t calls = 0;
  const bool done = CGAL::estimate_mls_curvature<CGAL::Sequential_tag>(
    ps, curv, RV_np::callback(std::function<bool(double)>([&](double f) { ++calls; last = f; return f < 0.5; }))
                .point_map(ps.point_map()).normal_map(ps.normal_map()));
  CHECK(!done);
  CHECK(calls > 1 && last >= 0.5 && last < 0.6);
  for (auto i : ps) CHECK(curv[i].mean_curvature == 0.);  // untouched
  std::vector<double> seen;
  CHECK(CGAL::estimate_mls_curvature<CGAL::Sequential_tag>(
    ps, curv, RV_np::point_map(ps.point_map()).normal_map(ps.normal_map())
                .callback(std::function<bool(double)>([&](double f) { seen.push_back(f); return true; }))));
  CHECK(!seen.empty() && seen.back() == 1.);
  for (std::size_t i = 1; i < seen.size(); ++i) CHECK(seen[i] >= seen[i - 1]);
  return true;
}

// Bad input: clear exceptions, degenerate input: well-defined statuses.
// A writable curvature map that counts its writes.
template <typename Key>
struct Counting_curvature_map
{
  typedef Key key_type;
  typedef RV::Mls_curvature<Sc> value_type;
  typedef value_type reference;
  typedef boost::writable_property_map_tag category;
  std::size_t* count;
  friend void put(const Counting_curvature_map& m, const Key&, const value_type&) { ++*m.count; }
};

bool test_bad_input()
{
  typedef Sc::Point_3 P;
  std::vector<P> empty;
  bool thrown = false;
  try { CGAL::estimate_mls_curvature<CGAL::Sequential_tag>(empty, Discard()); } catch (const std::invalid_argument&) { thrown = true; }
  CHECK(thrown);
  std::vector<P> nan_points = {P(0, 0, 0), P(1, 0, 0), P(std::nan(""), 0, 0)};
  thrown = false;
  try { CGAL::estimate_mls_curvature<CGAL::Sequential_tag>(nan_points, Discard()); } catch (const std::invalid_argument&) { thrown = true; }
  CHECK(thrown);
  // a zero normal: std::invalid_argument, nothing written
  {
    typedef std::pair<P, Sc::Vector_3> Pn;
    std::vector<Pn> pn = {Pn(P(0, 0, 0), Sc::Vector_3(0, 0, 1)), Pn(P(1, 0, 0), Sc::Vector_3(0, 0, 0)),
                          Pn(P(0, 1, 0), Sc::Vector_3(0, 0, 1))};
    std::size_t written = 0;
    thrown = false;
    try {
      CGAL::estimate_mls_curvature<CGAL::Sequential_tag>(
        pn, Counting_curvature_map<Pn>{&written},
        RV_np::point_map(CGAL::First_of_pair_property_map<Pn>()).normal_map(CGAL::Second_of_pair_property_map<Pn>()));
    } catch (const std::invalid_argument&) { thrown = true; }
    CHECK(thrown && written == 0);
  }
  std::vector<P> square = {P(0, 0, 0), P(1, 0, 0), P(0, 1, 0), P(1, 1, 0)};
  thrown = false;
  try { CGAL::estimate_mls_curvature<CGAL::Sequential_tag>(square, Discard(), RV_np::neighbor_radius(-1.)); } catch (const std::invalid_argument&) { thrown = true; }
  CHECK(thrown);
  // two points: too few for a fit; identical points: degenerate, never a crash
  std::vector<P> two = {P(0, 0, 0), P(1, 0, 0)};
  std::map<P, RV::Fit_status> st;
  CGAL::estimate_mls_curvature<CGAL::Sequential_tag>(two, Discard(), RV_np::fit_status_map(boost::make_assoc_property_map(st)));
  CHECK(st[two[0]] == RV::Fit_status::TOO_FEW_NEIGHBORS);
  std::vector<P> same(20, P(1, 2, 3));
  st.clear();
  CGAL::estimate_mls_curvature<CGAL::Sequential_tag>(same, Discard(), RV_np::fit_status_map(boost::make_assoc_property_map(st)));
  CHECK(st[same[0]] != RV::Fit_status::SUCCESS);
  std::vector<P> collinear;
  for (int i = 0; i < 40; ++i) collinear.push_back(P(0.1 * i, 0.2 * i, 0.3 * i));
  st.clear();
  CGAL::estimate_mls_curvature<CGAL::Sequential_tag>(collinear, Discard(), RV_np::fit_status_map(boost::make_assoc_property_map(st)));
  for (const P& p : collinear) CHECK(st[p] != RV::Fit_status::SUCCESS);
  return true;
}

// Coincident points count once: every point of a sphere given three times, or one point given
// 100000 times (a scanner's repeated return, which overflowed CGAL's kd-tree), changes no result,
// copies included (same position and normal, same neighbourhood). Bound 1e-9 relative: the kd-tree
// over distinct positions sums the neighbours in another order.
bool test_coincident_points()
{
  const std::vector<test::Sample> s = test::sphere(4000, 2.);
  const std::vector<Result> ref = run<Sc>(s, true);
  std::vector<test::Sample> thrice;
  for (const test::Sample& x : s) thrice.insert(thrice.end(), 3, x);
  std::vector<test::Sample> repeated = s;
  repeated.insert(repeated.end(), 100000, s[17]);
  const std::vector<Result> r3 = run<Sc>(thrice, true), rr = run<Sc>(repeated, true);
  double worst = 0.;
  for (std::size_t i = 0; i < thrice.size(); ++i) {
    CHECK(r3[i].status == ref[i / 3].status);
    worst = (std::max)(worst, std::abs(r3[i].mean - ref[i / 3].mean) / std::abs(ref[i / 3].mean));
  }
  for (std::size_t i = 0; i < repeated.size(); ++i) {
    const std::size_t j = i < s.size() ? i : 17;
    CHECK(rr[i].status == ref[j].status);
    worst = (std::max)(worst, std::abs(rr[i].mean - ref[j].mean) / std::abs(ref[j].mean));
  }
  std::cout << "  every point 3 times, one point 100000 times: max relative change of H " << worst << std::endl;
  CHECK(ref[17].status == RV::Fit_status::SUCCESS && worst < 1e-9);
  return true;
}

// A small file shipped with the tests: 600 points of a sphere of radius 1.5 with normals.
bool test_data_file()
{
  std::vector<PN> pts;
  CHECK(CGAL::IO::read_points(RV3_TEST_DATA_DIR "/sphere_r1.5.xyz", std::back_inserter(pts),
                              CGAL::parameters::point_map(CGAL::First_of_pair_property_map<PN>())
                                .normal_map(CGAL::Second_of_pair_property_map<PN>())));
  CHECK(pts.size() == 600);
  std::vector<test::Sample> s;
  for (const PN& p : pts)
    s.push_back(test::make_sample(p.first.x(), p.first.y(), p.first.z(), p.second.x(), p.second.y(), p.second.z(), 1. / 1.5, 1. / 2.25));
  const test::Error_stats e = errors(s, run<Sc>(s, true), rel_mean_error);
  std::cout << "  data file: mean relative error " << e.mean << std::endl;
  CHECK(e.mean < 0.03);  // 600 points: r/R ~ 0.45, a coarser neighbourhood than test_sphere's
  return true;
}

// The requirements of doc/Ridge_valley_3/Concepts/RidgeValleyTraits_3.txt suffice: a traits class
// with only FT, Point_3 and Vector_3 (no kernel functors) instantiates the function and gives the
// kernel's results.
struct Minimal_traits
{
  typedef double FT;
  typedef Sc::Point_3 Point_3;
  typedef Sc::Vector_3 Vector_3;
};

bool test_minimal_traits()
{
  const std::vector<test::Sample> s = test::sphere(2000, 1.);
  std::vector<PN> pairs;
  for (const test::Sample& x : s) pairs.push_back(PN(Sc::Point_3(x.p[0], x.p[1], x.p[2]), Sc::Vector_3(x.n[0], x.n[1], x.n[2])));
  std::map<const PN*, RV::Mls_curvature<Minimal_traits> > out;
  CGAL::estimate_mls_curvature<CGAL::Sequential_tag>(
    pairs, Address_map<Minimal_traits>{&out},
    RV_np::point_map(CGAL::First_of_pair_property_map<PN>()).normal_map(CGAL::Second_of_pair_property_map<PN>())
      .geom_traits(Minimal_traits()));
  const std::vector<Result> r = run<Sc>(s, true);
  for (std::size_t i = 0; i < pairs.size(); ++i) CHECK(out[&pairs[i]].mean_curvature == r[i].mean);
  return true;
}

int main()
{
  bool ok = true;
  ok = test::report("Simple_cartesian sphere", test_sphere<Sc>(8000)) && ok;
  ok = test::report("Epick sphere", test_sphere<Epick>(8000)) && ok;
  ok = test::report("Epeck sphere", test_sphere<Epeck>(2000)) && ok;
  ok = test::report("minimal traits", test_minimal_traits()) && ok;
  ok = test::report("random samples", test_random_samples()) && ok;
  ok = test::report("implicit MLS: convergence on random samples", test_convergence_random_sampling()) && ok;
  ok = test::report("cylinder", test_cylinder()) && ok;
  ok = test::report("plane", test_plane()) && ok;
  ok = test::report("saddle", test_saddle()) && ok;
  ok = test::report("torus", test_torus()) && ok;
  ok = test::report("normal flip", test_sign_flip()) && ok;
  ok = test::report("rigid motion, scaling, order", test_invariants()) && ok;
  ok = test::report("Point_set_3 vs vector of pairs", test_input_types()) && ok;
  ok = test::report("sequential vs parallel", test_concurrency()) && ok;
  ok = test::report("estimated normals and noise", test_estimated_normals_and_noise()) && ok;
  ok = test::report("estimated normals match exact ones", test_estimated_normals_match_exact()) && ok;
  ok = test::report("estimated normals on separate parts", test_estimated_normals_on_separate_parts()) && ok;
  ok = test::report("estimated normals on a noisy CAD part", test_estimated_normals_on_noisy_cad_part()) && ok;
  ok = test::report("estimated normals on thin walls", test_estimated_normals_on_thin_walls()) && ok;
  ok = test::report("unoriented normals", test_unoriented_normals()) && ok;
  ok = test::report("callback", test_callback()) && ok;
  ok = test::report("bad input", test_bad_input()) && ok;
  ok = test::report("coincident points", test_coincident_points()) && ok;
  ok = test::report("data file", test_data_file()) && ok;
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
