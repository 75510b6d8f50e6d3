// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Detection quality benchmark (issue 3, "Benchmark"): on analytic surfaces with known ridge and valley
// lines, clean (jittered sampling only) and with Gaussian noise of 0.2 rho along the normal, scores
//   * CGAL::detect_ridge_valley_points() with its DEFAULT parameters (normals estimated by the package,
//     and the variant with the exact normals given);
//   * curvature thresholding of CGAL::Monge_via_jet_fitting (|k| of largest magnitude, |mean curvature|);
//   * CGAL's VCM sharp-edge test (compute_vcm + vcm_is_on_feature_edge), type-blind;
//   * CGAL's Ridges_3 (compute_max_ridges / compute_min_ridges) on a triangulation of the same points;
// by detected points, precision, recall, F1 and mean distance to the true lines (detection_quality.h).
// Not a test: it prints one machine-readable line per (surface, noise, method, threshold) and a
// Markdown summary (best threshold per baseline).
//
//   bench_detection_quality [--surfaces sine,two_ridges,curved_ridge,box] [--noise clean,0.2] [--methods epd,jet,vcm,ridges[,epd_r6,epd_r9]]
//                           [--seed S] [--threads T] [--epd-custom r,h,nr] [--sine-step S] [--normals both|estimated|exact]
// (more surfaces: random_box:N, the rounded box at N area-uniform random points; scan_box:N[:G], the
// same box as about N points on scan lines G rho_even apart, default 3; mesh:NAME, a CGAL mesh
// (--mesh-points, --blur); scan_mesh:NAME[:G], the same mesh as a scan-line cloud; NAME+DEFECT, a case
// with a scan defect: +outliers0.01, +holes8, +thin4, +density4, +overlap0.3, see cloud_defects.h)
// (--sine-step: grid step of the sine surface, default 0.04 = 23k points; 0.02 = 92k, 0.01 = 370k: the
// density at which broad lines leave the finest scales to the coarser ones)
// (epd_r6, epd_r9 and --epd-custom add NON-default EPD runs, radii in rho, for diagnosis only;
// RV3_DUMP_DIR=DIR also writes the cloud and the EPD feature points of each run to DIR, for pictures)

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/compute_average_spacing.h>
#include <CGAL/detect_ridge_valley_points.h>
#include <CGAL/extract_ridge_valley_lines.h>
#include <CGAL/Random.h>
#include <CGAL/Real_timer.h>
#include <CGAL/tags.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <memory>
#include <sstream>
#include <map>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "cloud_defects.h"
#include "detection_quality.h"
#include "detection_quality_baselines.h"
#include "mesh_cases.h"

#include <rv3_samples/blurred_surface.h>
#include <rv3_samples/random_rounded_box.h>
#include <rv3_samples/scan_lines.h>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef K::Vector_3 Vector;
using quality::P3;
const double PI = 3.14159265358979323846;

// Feature_point::spacing (the scale that found a point) exists only in multi-scale versions of the package
template <typename T, typename = void>
struct Has_spacing : std::false_type {};
template <typename T>
struct Has_spacing<T, std::void_t<decltype(std::declval<T>().spacing)> > : std::true_type {};

template <typename F>
double scale_of(const F& f, double rho)
{
  if constexpr (Has_spacing<F>::value) return f.spacing > 0. ? CGAL::to_double(f.spacing) / rho : 1.;
  else { (void)f; (void)rho; return 1.; }
}

double spacing_of(const std::vector<bench::Sample>& s)
{
  std::vector<Point> pts;
  for (const bench::Sample& x : s) pts.push_back(Point(x.p[0], x.p[1], x.p[2]));
  // CGAL divides the sum over the point itself and its 6 neighbours by 7: rho = 7/6 of it
  return 7. / 6. * CGAL::compute_average_spacing<CGAL::Sequential_tag>(pts, 6);
}

quality::Line straight(P3 a, P3 b, int type)
{
  quality::Line l;
  l.pts = {a, b};
  l.type = type;
  return l;
}

// The paper's surface: ridge x = pi/2, valley x = 3 pi/2 (straight lines in 3D).
quality::Case sine_case(CGAL::Random& rnd, double step)
{
  quality::Case c;
  c.name = "sine";
  const bench::Grid_cloud g = bench::paper_sine_surface(step, 0.1, rnd);
  c.samples = g.samples; c.nx = g.nx; c.ny = g.ny;
  const double top = 2. * (1. + PI / 10.);
  c.lines = {straight({PI / 2., 0., 2.}, {PI / 2., PI, top}, quality::RIDGE),
             straight({1.5 * PI, 0., -2.}, {1.5 * PI, PI, -top}, quality::VALLEY)};
  c.open = true; c.x0 = 0.; c.x1 = 2. * PI; c.y0 = 0.; c.y1 = PI;
  return c;
}

// Two Gaussian ridges 3 sigma apart; the true lines are the extrema of the profile's curvature
// f'' / (1 + f'^2)^(3/2) (the only non-zero principal curvature), found on a 1e-5 grid: two crests
// (ridges), the valley between them and one valley at each outer foot.
quality::Case two_ridges_case(CGAL::Random& rnd)
{
  const double step = 0.01, sigma = 0.03, d = 0.09, a = 0.03, W = 0.25, L = 2.5;
  quality::Case c;
  c.name = "two_ridges";
  const bench::Grid_cloud g = bench::two_gaussian_ridges(step, 0.1, rnd, sigma, d, a, W, L);
  c.samples = g.samples; c.nx = g.nx; c.ny = g.ny;
  auto kappa = [&](double x) {
    double f1, f2;
    bench::two_ridges_height(x, sigma, d, a, &f1, &f2);
    return f2 / std::pow(1. + f1 * f1, 1.5);
  };
  const double h = 1e-5;
  double kmax = 0.;
  for (double x = -W; x <= W; x += h) kmax = (std::max)(kmax, std::abs(kappa(x)));
  for (double x = -W + h; x <= W - h; x += h) {
    const double k0 = kappa(x - h), k1 = kappa(x), k2 = kappa(x + h);
    if (std::abs(k1) < 0.05 * kmax) continue;
    if ((k1 > k0 && k1 >= k2) || (k1 < k0 && k1 <= k2)) {
      const double z = bench::two_ridges_height(x, sigma, d, a);
      c.lines.push_back(straight({x, 0., z}, {x, L, z}, k1 < 0. ? quality::RIDGE : quality::VALLEY));
    }
  }
  c.open = true; c.x0 = -W; c.x1 = W; c.y0 = 0.; c.y1 = L;
  return c;
}

// A curved Gaussian ridge (crest y ~ b sin(x / lambda), bending radius >= lambda^2 / b = 12 sigma). True
// lines: for every x (every 0.003), the extrema of the analytic mean curvature along y (found on a
// sigma/400 grid): the crest (a ridge) and the two feet (valleys). Along a bent crest the extremum along
// y and along the true cross direction differ by far less than rho here.
quality::Case curved_ridge_case(CGAL::Random& rnd)
{
  const double step = 0.012, a = 0.05, sigma = 0.05, b = 0.15, lambda = 0.3, X = 4. * PI * lambda, Y = 0.45;
  quality::Case c;
  c.name = "curved_ridge";
  const bench::Grid_cloud g = bench::curved_gaussian_ridge(step, 0.1, rnd, a, sigma, b, lambda, X, Y);
  c.samples = g.samples; c.nx = g.nx; c.ny = g.ny;
  quality::Line lines[3];
  lines[0].type = quality::VALLEY; lines[1].type = quality::RIDGE; lines[2].type = quality::VALLEY;
  const double hmin = 0.05 * a / (sigma * sigma) / 2.;
  for (double x = 0.; x <= X + 1e-12; x += 0.003) {
    const double y0 = b * std::sin(x / lambda), h = sigma / 400.;
    std::vector<std::pair<double, double> > ext;  // (y, z) of the extrema, in increasing y
    bench::Sample s0, s1, s2;
    bench::curved_ridge_sample(x, y0 - 5. * sigma - h, a, sigma, b, lambda, s0);
    bench::curved_ridge_sample(x, y0 - 5. * sigma, a, sigma, b, lambda, s1);
    for (double y = y0 - 5. * sigma; y <= y0 + 5. * sigma; y += h) {
      bench::curved_ridge_sample(x, y + h, a, sigma, b, lambda, s2);
      if (std::abs(s1.H) > hmin && ((s1.H > s0.H && s1.H >= s2.H) || (s1.H < s0.H && s1.H <= s2.H)))
        ext.push_back({y, s1.p[2]});
      s0 = s1; s1 = s2;
    }
    if (ext.size() != 3) continue;
    for (int k = 0; k < 3; ++k) lines[k].pts.push_back(P3{x, ext[std::size_t(k)].first, ext[std::size_t(k)].second});
  }
  c.lines.assign(lines, lines + 3);
  c.open = true; c.x0 = 0.; c.x1 = X; c.y0 = -Y; c.y1 = Y;
  return c;
}

// The true lines of the box [-A, A] grown by a ball of radius R: the 12 crests of the fillets, each
// continued on the corner ball octants by the great-circle arc to the octant's centre, where three
// crests meet (all ridges).
void add_box_lines(const double* A, double R, quality::Case& c)
{
  for (int ax = 0; ax < 3; ++ax) {
    const int u = (ax + 1) % 3, v = (ax + 2) % 3;
    for (int su = -1; su <= 1; su += 2)
      for (int sv = -1; sv <= 1; sv += 2) {
        quality::Line l;
        l.type = quality::RIDGE;
        for (int end = -1; end <= 1; end += 2) {
          // the arc from the crest end (normal n0) to the octant centre (normal n1), on the ball of centre C
          double n0[3], n1[3], C[3];
          n0[ax] = 0.; n0[u] = su / std::sqrt(2.); n0[v] = sv / std::sqrt(2.);
          n1[ax] = end / std::sqrt(3.); n1[u] = su / std::sqrt(3.); n1[v] = sv / std::sqrt(3.);
          C[ax] = end * A[ax]; C[u] = su * A[u]; C[v] = sv * A[v];
          const double om = std::acos(n0[0] * n1[0] + n0[1] * n1[1] + n0[2] * n1[2]);
          std::vector<P3> arc;
          for (int k = 0; k <= 8; ++k) {
            const double t = k / 8., w0 = std::sin((1. - t) * om) / std::sin(om), w1 = std::sin(t * om) / std::sin(om);
            P3 p;
            for (int x = 0; x < 3; ++x) p[std::size_t(x)] = C[x] + R * (w0 * n0[x] + w1 * n1[x]);
            arc.push_back(p);
          }
          if (end < 0) l.pts.insert(l.pts.end(), arc.rbegin(), arc.rend());
          else l.pts.insert(l.pts.end(), arc.begin(), arc.end());
        }
        c.lines.push_back(l);
      }
  }
  c.open = false;
}

// Box with fillets of radius 2 rho on a jittered grid
quality::Case box_case(CGAL::Random& rnd)
{
  const double A[3] = {0.6, 0.45, 0.35}, step = 0.02;
  CGAL::Random probe_rnd(rnd.get_int(0, 1 << 30));
  const double rho_faces = spacing_of(bench::rounded_box(A, 0.05, step, 0.1, probe_rnd));
  const double R = 2. * rho_faces;
  quality::Case c;
  c.name = "box";
  c.samples = bench::rounded_box(A, R, step, 0.1, rnd);
  add_box_lines(A, R, c);
  return c;
}

// the samples of a rounded box of fillet radius R, with their analytic mean curvature
std::vector<bench::Sample> box_samples(const rv3_samples::Rounded_box_sample& sample, double R)
{
  std::vector<bench::Sample> out;
  for (std::size_t i = 0; i < sample.points.size(); ++i) {
    bench::Sample x;
    for (int k = 0; k < 3; ++k) { x.p[k] = sample.points[i][std::size_t(k)]; x.n[k] = sample.normals[i][std::size_t(k)]; }
    x.H = sample.part[i] == 0 ? 0. : sample.part[i] == 1 ? 0.5 / R : 1. / R;
    out.push_back(x);
  }
  return out;
}

// The rounded box 2 x 1.5 x 1 with fillets of radius 0.1, N points at random by area
// (rv3_samples/random_rounded_box.h): the same object at every N, its fillets 6.5 rho wide at 2 10^4
// points, 14.5 rho at 10^5, 45 rho at 10^6.
quality::Case random_box_case(std::size_t N, unsigned int seed)
{
  const double R = 0.1, A[3] = {1. - R, 0.75 - R, 0.5 - R};
  quality::Case c;
  c.name = "random_box_" + std::to_string(N);
  c.samples = box_samples(rv3_samples::random_rounded_box(A, R, N, seed), R);
  add_box_lines(A, R, c);
  // the corner octants are umbilic (the same curvature in every direction): no crest there, the arcs
  // of add_box_lines() only a convention that the lines' junctions need not follow once R spans many rho
  for (int k = 0; k < 8; ++k) {
    const double u = 1. / std::sqrt(3.);
    c.corners.push_back(P3{(k & 1 ? 1. : -1.) * (A[0] + R * u), (k & 2 ? 1. : -1.) * (A[1] + R * u), (k & 4 ? 1. : -1.) * (A[2] + R * u)});
  }
  c.corner_radius = R;
  return c;
}

// The same rounded box as a scan-line cloud of about N points (rv3_samples/scan_lines.h): planes oblique
// to the axes, G times rho_even apart, rho_even = sqrt(area / N) the spacing of N points spread evenly,
// which is also the tolerance of the scores (the mean distance to the 6 nearest points measures the
// spacing along the lines: about 0.6 rho_even at G = 3). Along a line the points are rho_even / G apart
// on average; the planes keep the points within half of that of them.
quality::Case scan_box_case(std::size_t N, double G, unsigned int seed)
{
  const double R = 0.1, A[3] = {1. - R, 0.75 - R, 0.5 - R};
  double rho_even = 0.;
  const rv3_samples::Rounded_box_sample sample = rv3_samples::scan_line_rounded_box(A, R, N, G, seed, rho_even);
  quality::Case c = random_box_case(0, seed);
  c.name = "scan_box_" + std::to_string(N) + "_gap" + std::to_string(G).substr(0, 3);
  c.samples = box_samples(sample, R);
  c.rho = rho_even;
  return c;
}

double gaussian(CGAL::Random& rnd)  // Box-Muller
{
  const double u1 = rnd.get_double(1e-12, 1.), u2 = rnd.get_double(0., 1.);
  return std::sqrt(-2. * std::log(u1)) * std::cos(2. * PI * u2);
}

quality::Cloud make_cloud(const quality::Case& c, double noise, unsigned int seed, const std::string& label)
{
  quality::Cloud cl;
  cl.samples = c.samples;
  cl.noise = noise > 0. ? label + "rho" : "clean";
  if (noise > 0.) {
    CGAL::Random rnd(seed);
    for (bench::Sample& s : cl.samples) {
      const double e = noise * c.rho * gaussian(rnd);
      for (int k = 0; k < 3; ++k) s.p[k] += e * s.n[k];
    }
  }
  return cl;
}

// EPD with default parameters (radius_factor = 0); normals given (exact, of the clean surface) or
// estimated by the package. radius_factor > 0: the NON-default variant neighbor_radius = F rho,
// normal_radius = 6 rho (what the detection's documentation recommends for 0.2 rho noise), for diagnosis.
// Prints a "# diag" line: how many points got an EPD at all (a sound, significant fit), how many of the
// points near a true line did, and the error of the MLS mean curvature against the analytic one.
std::vector<quality::Line> polylines_of(const std::vector<CGAL::Ridge_valley_3::Feature_line<K> >& lines)
{
  std::vector<quality::Line> pl;
  for (const auto& l : lines) {
    quality::Line q;
    for (const auto& nd : l.nodes) q.pts.push_back(P3{nd.position.x(), nd.position.y(), nd.position.z()});
    if (l.is_closed && !l.nodes.empty()) q.pts.push_back(q.pts.front());
    q.type = l.type == CGAL::Ridge_valley_3::Feature_type::RIDGE ? quality::RIDGE : quality::VALLEY;
    pl.push_back(q);
  }
  return pl;
}

quality::Row run_epd(const quality::Case& c, const quality::Cloud& cl, bool with_normals, double radius_factor = 0.,
                     double width_factor = 0., double normal_factor = 6., bool paper = false)
{
  namespace RV = CGAL::Ridge_valley_3;
  namespace RV_np = CGAL::Ridge_valley_3::parameters;
  CGAL::Point_set_3<Point> ps;
  if (with_normals) ps.add_normal_map();
  for (const bench::Sample& s : cl.samples) {
    const Point p(s.p[0], s.p[1], s.p[2]);
    if (with_normals) ps.insert(p, Vector(s.n[0], s.n[1], s.n[2])); else ps.insert(p);
  }
  auto epd = ps.add_property_map<double>("epd", 0.).first;
  auto curv = ps.add_property_map<RV::Mls_curvature<K> >("curvature").first;
  std::vector<RV::Feature_point<K> > found;
  CGAL::Real_timer timer;
  timer.start();
  if (radius_factor > 0. && width_factor > 0.)
    CGAL::detect_ridge_valley_points<CGAL::Parallel_if_available_tag>(
      ps, std::back_inserter(found),
      RV_np::combine(ps.parameters(), RV_np::epd_map(epd).curvature_map(curv).neighbor_radius(radius_factor * c.rho)
                                        .normal_radius(normal_factor * c.rho).gaussian_width(width_factor * c.rho)));
  else if (radius_factor > 0.)
    CGAL::detect_ridge_valley_points<CGAL::Parallel_if_available_tag>(
      ps, std::back_inserter(found),
      RV_np::combine(ps.parameters(), RV_np::epd_map(epd).curvature_map(curv).neighbor_radius(radius_factor * c.rho)
                                        .normal_radius(normal_factor * c.rho)));
  else if (paper)  // the paper's criterion alone (section 3), with its curvature
    CGAL::detect_ridge_valley_points<CGAL::Parallel_if_available_tag>(
      ps, std::back_inserter(found),
      RV_np::combine(ps.parameters(), RV_np::epd_map(epd).curvature_map(curv)
                                        .detection_criterion(RV::Detection_criterion::PAPER)));
  else
    CGAL::detect_ridge_valley_points<CGAL::Parallel_if_available_tag>(
      ps, std::back_inserter(found), RV_np::combine(ps.parameters(), RV_np::epd_map(epd).curvature_map(curv)));
  timer.stop();
  std::vector<quality::Detection> det;
  std::size_t ridges = 0;
  std::map<int, std::pair<std::size_t, std::size_t> > by_scale;  // round(log2(spacing / rho)) -> (points, within rho of their line)
  for (const auto& f : found) {
    quality::Detection d;
    d.p = P3{f.position.x(), f.position.y(), f.position.z()};
    d.type = f.type == RV::Feature_type::RIDGE ? quality::RIDGE : quality::VALLEY;
    ridges += d.type == quality::RIDGE;
    det.push_back(d);
    auto& b = by_scale[int(std::lround(std::log2((std::max)(1e-9, scale_of(f, c.rho)))))];
    ++b.first;
    for (const quality::Line& l : c.lines)
      if (l.type == d.type && quality::line_distance(d.p, l) <= c.rho) { ++b.second; break; }
  }
  std::string method = std::string(paper ? "epd_paper" : "epd") + (with_normals ? "_exact_normals" : "_estimated_normals");
  std::ostringstream setting;
  setting << "r=" << radius_factor << "rho," << (width_factor > 0. ? "h=" : "") << (width_factor > 0. ? std::to_string(width_factor).substr(0, 4) + "rho," : "")
          << "nr=" << normal_factor << "rho";
  if (radius_factor > 0.) method += (width_factor > 0. ? "_custom" : "_r" + std::to_string(int(radius_factor)) + "rho") + std::string("_NOT_DEFAULT");
  quality::Row r{c.name, cl.noise, method, radius_factor > 0. ? setting.str() : "defaults",
                 quality::score(c, det, true), timer.time(),
                 std::to_string(ridges) + " ridge / " + std::to_string(found.size() - ridges) + " valley points"};
  quality::print_row(r);
  {
    // the two halves of the samples' bounding box in x scored apart (the sparse and the dense half of a
    // densityF defect, the single and the twice scanned half of overlapD; cloud_defects.h)
    const quality::Bounds b = quality::bounds_of(cl.samples);
    const double mid = 0.5 * (b.lo[0] + b.hi[0]);
    const quality::Score lo = quality::score_in(c, det, true, [mid](const quality::P3& p) { return p[0] < mid; });
    const quality::Score hi = quality::score_in(c, det, true, [mid](const quality::P3& p) { return p[0] >= mid; });
    std::printf("halves, %s, %s, %s, x below the centre: precision %.4f, recall %.4f, f1 %.4f; above: precision %.4f, recall %.4f, f1 %.4f\n",
                c.name.c_str(), cl.noise.c_str(), method.c_str(), lo.precision, lo.recall, lo.f1, hi.precision, hi.recall, hi.f1);
  }
  {
    // the polylines of the feature points (default parameters), scored against the true lines
    std::vector<RV::Feature_line<K> > lines;
    CGAL::extract_ridge_valley_lines(found, std::back_inserter(lines));
    const std::vector<quality::Line> pl = polylines_of(lines);
    const quality::Line_score ls = quality::score_lines(c, pl);
    // the polylines (kind 5 ridge, 6 valley, then the line index, then -1), the truth samples (kind 3
    // ridge, 4 valley, then the line index, then its chain of sharp edges between corners), the weak
    // creases (kind 7, then the segment index, then -1)
    if (const char* dir = std::getenv("RV3_DUMP_DIR")) {
      std::ofstream out(std::string(dir) + "/" + c.name + "_" + cl.noise + "_" + method + "_lines.csv");
      out.precision(10);
      for (std::size_t k = 0; k < pl.size(); ++k)
        for (const P3& q : pl[k].pts) out << q[0] << ',' << q[1] << ',' << q[2] << ',' << (pl[k].type == quality::RIDGE ? 5 : 6) << ',' << k << ",-1\n";
      for (const quality::Detection& t : c.truth)
        out << t.p[0] << ',' << t.p[1] << ',' << t.p[2] << ',' << (t.type == quality::RIDGE ? 3 : 4) << ',' << t.line << ','
            << c.lines[std::size_t(t.line)].chain << '\n';
      for (std::size_t k = 0; k < c.ignore.size(); ++k)
        for (const P3& q : c.ignore[k].pts) out << q[0] << ',' << q[1] << ',' << q[2] << ",7," << k << ",-1\n";
    }
    // feature points on a face: farther than 3 blur widths + 3 rho from every true line and weak crease;
    // along a border: within 2 rho of a hole's rim or of an open case's border, farther than rho from the lines
    std::size_t far = 0, border = 0;
    for (const quality::Detection& d : det) {
      double nearest = 1e300;
      for (const quality::Line& l : c.lines) nearest = (std::min)(nearest, quality::line_distance(d.p, l));
      const double to_lines = nearest;
      for (const quality::Line& l : c.ignore) nearest = (std::min)(nearest, quality::line_distance(d.p, l));
      far += nearest > (3. * c.blur + 3.) * c.rho;
      const bool at_border = quality::near_hole(c, d.p, 2. * c.rho) ||
        (c.open && (d.p[0] < c.x0 + 2. * c.rho || d.p[0] > c.x1 - 2. * c.rho || d.p[1] < c.y0 + 2. * c.rho || d.p[1] > c.y1 - 2. * c.rho));
      border += at_border && to_lines > c.rho;
    }
    std::printf("lines, %s, %s, %s, polylines %zu, chains %zu, matched %zu, fragments %zu, unmatched %zu, precision %.4f, "
                "recall %.4f, f1 %.4f, far_points %zu, border_points %zu\n", c.name.c_str(), cl.noise.c_str(), method.c_str(), ls.lines,
                ls.chains, ls.matched_chains, ls.fragments, ls.unmatched, ls.s.precision, ls.s.recall, ls.s.f1, far, border);
    // the lines that the significance rule keeps (automatic thresholds: the program's default)
    std::vector<RV::Feature_line<K> > kept;
    const RV::Line_significance_thresholds t = RV::line_significance_thresholds(lines);
    RV::select_significant_lines(lines, t, std::back_inserter(kept), CGAL::Emptyset_iterator());
    const std::vector<quality::Line> kpl = polylines_of(kept);
    const quality::Line_score ks = quality::score_lines(c, kpl);
    if (const char* dir = std::getenv("RV3_DUMP_DIR")) {  // the kept polylines as the lines above, kinds 5 and 6
      std::ofstream out(std::string(dir) + "/" + c.name + "_" + cl.noise + "_" + method + "_kept_lines.csv");
      out.precision(10);
      for (std::size_t k = 0; k < kpl.size(); ++k)
        for (const P3& q : kpl[k].pts) out << q[0] << ',' << q[1] << ',' << q[2] << ',' << (kpl[k].type == quality::RIDGE ? 5 : 6) << ',' << k << ",-1\n";
    }
    std::printf("kept_lines, %s, %s, %s, polylines %zu, chains %zu, matched %zu, fragments %zu, unmatched %zu, precision %.4f, "
                "recall %.4f, f1 %.4f, crease_angle %.1f\n", c.name.c_str(), cl.noise.c_str(), method.c_str(), ks.lines,
                ks.chains, ks.matched_chains, ks.fragments, ks.unmatched, ks.s.precision, ks.s.recall, ks.s.f1,
                t.crease_angle);
    std::fflush(stdout);
  }
  // RV3_DUMP_DIR=DIR: the cloud (kind 0) and the feature points (1 ridge, 2 valley) as x,y,z,kind per line,
  // in DIR/<surface>_<noise>_<method>.csv, for pictures
  if (const char* dir = std::getenv("RV3_DUMP_DIR")) {
    std::ofstream out(std::string(dir) + "/" + c.name + "_" + cl.noise + "_" + method + ".csv");
    out.precision(10);
    for (auto it = ps.begin(); it != ps.end(); ++it)
      out << ps.point(*it).x() << ',' << ps.point(*it).y() << ',' << ps.point(*it).z() << ",0\n";
    for (const quality::Detection& d : det) out << d.p[0] << ',' << d.p[1] << ',' << d.p[2] << ',' << (d.type == quality::RIDGE ? 1 : 2) << '\n';
  }

  std::size_t peaks = 0, near = 0, near_peak = 0, near_below = 0, interior = 0, flipped = 0;
  double err2 = 0.;
  std::vector<double> line_h, abs_err;  // exact |H| on the lines, |H error| of the interior points
  std::size_t i = 0;
  for (auto it = ps.begin(); it != ps.end(); ++it, ++i) {
    const double e = epd[*it];
    const bool peak = std::isfinite(e);
    peaks += peak;
    const P3 p = {cl.samples[i].p[0], cl.samples[i].p[1], cl.samples[i].p[2]};
    if (quality::in_band(c, p)) continue;
    ++interior;
    const double h = CGAL::to_double(curv[*it].mean_curvature), h0 = cl.samples[i].H;
    if (std::isnan(h0) && !c.from_mesh) continue;  // an outlier (cloud_defects.h)
    err2 += (h - h0) * (h - h0);
    abs_err.push_back(std::abs(h - h0));
    flipped += h * h0 < 0. && std::abs(h0) > 1e-9;
    double dl = 1e300;
    for (const quality::Line& l : c.lines) dl = (std::min)(dl, quality::line_distance(p, l));
    if (dl <= c.rho) {
      ++near;
      near_peak += peak;
      near_below += peak && e < c.rho;
      line_h.push_back(std::abs(h0));
    }
  }
  std::string per_line = " Recall per true line:";
  const std::vector<double> rl = quality::recall_per_line(c, det);
  if (!c.from_mesh)
    for (std::size_t k = 0; k < rl.size(); ++k)
      per_line += std::string(" ") + (c.lines[k].type == quality::RIDGE ? "R" : "V") + " " + std::to_string(rl[k]).substr(0, 4);
  else
    per_line += " (mesh case: " + std::to_string(rl.size()) + " edges, see the lines row)";
  std::string scales;
  for (const auto& b : by_scale)
    scales += " " + std::to_string(1 << (std::max)(0, b.first)) + "rho: " + std::to_string(b.second.first) + " (" +
              std::to_string(b.second.second) + " within rho of their line);";
  std::printf("# diag %s %s %s: finest scale (epd_map): %zu of %zu points got an EPD (sound fit, peak of |H|); of the %zu points"
              " within rho of a true line (outside the band): %.1f %% got an EPD, %.1f %% an EPD < rho; MLS H (curvature_map) error:"
              " median %.3g, 90th percentile %.3g, 99th %.3g, RMS %.3g, against a median exact |H| of %.3g on the lines; sign of H opposite to the exact one at %.1f %%"
              " of the points.%s. Feature points by scale (spacing):%s\n",
              c.name.c_str(), cl.noise.c_str(), method.c_str(), peaks, ps.size(), near, near ? 100. * near_peak / near : 0.,
              near ? 100. * near_below / near : 0., quality::quantile(abs_err, 0.5), quality::quantile(abs_err, 0.9), quality::quantile(abs_err, 0.99), interior ? std::sqrt(err2 / interior) : 0.,
              quality::quantile(line_h, 0.5), interior ? 100. * flipped / interior : 0., per_line.c_str(), scales.c_str());
  return r;
}

bool has(const std::vector<std::string>& v, const std::string& x) { return std::find(v.begin(), v.end(), x) != v.end(); }

// the rows among which the summary keeps the best threshold: those of one method (e.g. "jet_kmax_k=40")
std::string family(const quality::Row& r) { return r.method; }

} // namespace

int main(int argc, char** argv)
{
  std::vector<std::string> surfaces = {"sine", "two_ridges", "curved_ridge", "box"}, noises = {"clean", "0.2"},
                           methods = {"epd", "jet", "vcm", "ridges"};
  unsigned int seed = 1;
  int threads = 0;
  double custom[3] = {0., 0., 0.};  // --epd-custom r,h,nr (in rho): one more NON-default EPD run, for diagnosis
  double sine_step = 0.04;          // --sine-step: the sine surface's grid step (0.04: 23k points)
  std::size_t mesh_points = 20000;  // --mesh-points: samples of a mesh case (mesh:NAME)
  double blur = 2.;                 // --blur: the Gaussian blur of a mesh case, in rho
  std::string normals = "both";     // --normals: the default EPD runs with estimated, exact or both normals
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string o = argv[i], v = argv[i + 1];
    if (o == "--surfaces") surfaces = bench::split_list(v);
    else if (o == "--noise") noises = bench::split_list(v);
    else if (o == "--methods") methods = bench::split_list(v);
    else if (o == "--seed") seed = unsigned(std::atoi(v.c_str()));
    else if (o == "--threads") threads = std::atoi(v.c_str());
    else if (o == "--sine-step") sine_step = std::atof(v.c_str());
    else if (o == "--mesh-points") mesh_points = std::size_t(std::atol(v.c_str()));
    else if (o == "--blur") blur = std::atof(v.c_str());
    else if (o == "--normals") normals = v;
    else if (o == "--epd-custom") {
      const std::vector<std::string> f = bench::split_list(v);
      for (std::size_t k = 0; k < 3 && k < f.size(); ++k) custom[k] = std::atof(f[k].c_str());
    }
    else { std::fprintf(stderr, "unknown option %s\n", o.c_str()); return EXIT_FAILURE; }
  }
#ifdef CGAL_LINKED_WITH_TBB
  std::unique_ptr<tbb::global_control> limit;
  if (threads > 0) limit.reset(new tbb::global_control(tbb::global_control::max_allowed_parallelism, std::size_t(threads)));
#endif
  quality::Baseline_options opt;
  opt.jet = has(methods, "jet"); opt.vcm = has(methods, "vcm"); opt.ridges = has(methods, "ridges");

  quality::print_header();
  std::vector<quality::Row> all;
  for (const std::string& surface : surfaces) {
    CGAL::Random rnd(seed);
    const std::string name = surface.substr(0, surface.find('+'));  // NAME+DEFECT (cloud_defects.h)
    const std::size_t colon = name.find(':', 10);  // scan_mesh:NAME:G
    quality::Case c = name.compare(0, 5, "mesh:") == 0 ? quality::mesh_case(RV3_CGAL_DATA_DIR, name.substr(5), mesh_points, blur, seed)
                    : name.compare(0, 10, "scan_mesh:") == 0
                      ? quality::mesh_case(RV3_CGAL_DATA_DIR, name.substr(10, colon == std::string::npos ? std::string::npos : colon - 10), mesh_points, blur,
                                  seed, colon == std::string::npos ? 3. : std::atof(name.substr(colon + 1).c_str()))
                    : name.compare(0, 11, "random_box:") == 0 ? random_box_case(std::size_t(std::atof(name.substr(11).c_str())), seed)
                    : name.compare(0, 9, "scan_box:") == 0 ? scan_box_case(std::size_t(std::atof(name.substr(9).c_str())),
                                                                           name.find(':', 9) == std::string::npos ? 3.
                                                                             : std::atof(name.substr(name.find(':', 9) + 1).c_str()), seed)
                    : name == "sine" ? sine_case(rnd, sine_step) : name == "two_ridges" ? two_ridges_case(rnd)
                    : name == "curved_ridge" ? curved_ridge_case(rnd) : box_case(rnd);
    if (c.rho == 0.) c.rho = spacing_of(c.samples);  // a scan-line case sets its own (scan_box_case())
    for (std::size_t at = surface.find('+'); at != std::string::npos; at = surface.find('+', at + 1))
      quality::apply_defect(c, surface.substr(at + 1, surface.find('+', at + 1) - at - 1), seed);
    c.band = c.open ? 3. * c.rho : 0.;
    quality::prepare_truth(c);
    std::ostringstream note;
    note << "# case " << c.name << ": N = " << c.samples.size() << ", rho = " << c.rho << ", " << c.lines.size()
         << " true lines (";
    if (!c.from_mesh)
      for (const quality::Line& l : c.lines) note << (l.type == quality::RIDGE ? "R" : "V");
    else
      note << "one per sharp edge of the mesh";
    note << "), " << c.truth.size() << " truth samples every rho/4"
         << (c.open ? ", border band 3 rho excluded" : ", closed surface");
    for (const quality::Line& l : c.lines) if (l.pts.size() < 2) note << " (EMPTY TRUE LINE)";
    if (c.name == "two_ridges") {
      note << ", lines at x =";
      for (const quality::Line& l : c.lines) note << " " << l.pts[0][0];
    }
    if (c.from_mesh)
      note << ", " << c.ignore.size() << " weak creases (4-30 degrees) ignored within " << c.ignore_radius / c.rho << " rho, "
           << c.corners.size() << " corners not scored within " << c.corner_radius / c.rho << " rho";
    else if (!c.corners.empty())
      note << ", " << c.corners.size() << " corners not scored within " << c.corner_radius / c.rho << " rho";
    std::printf("%s\n", note.str().c_str());
    for (const std::string& nz : noises) {
      const double sigma = nz == "clean" ? 0. : std::atof(nz.c_str());
      const quality::Cloud cl = make_cloud(c, sigma, seed + 17, nz);
      if (has(methods, "epd")) {
        if (normals != "exact") all.push_back(run_epd(c, cl, false));
        if (normals != "estimated") all.push_back(run_epd(c, cl, true));
      }
      if (has(methods, "epd_paper")) {  // Detection_criterion::PAPER, its own defaults
        all.push_back(run_epd(c, cl, false, 0., 0., 6., true));
        all.push_back(run_epd(c, cl, true, 0., 0., 6., true));
      }
      for (double f : {6., 9.})  // not the defaults: for diagnosis only
        if (has(methods, "epd_r" + std::to_string(int(f)))) {
          all.push_back(run_epd(c, cl, false, f));
          all.push_back(run_epd(c, cl, true, f));
        }
      if (custom[0] > 0.) {
        all.push_back(run_epd(c, cl, false, custom[0], custom[1], custom[2] > 0. ? custom[2] : 6.));
        all.push_back(run_epd(c, cl, true, custom[0], custom[1], custom[2] > 0. ? custom[2] : 6.));
      }
      const std::vector<quality::Row> b = quality::run_baselines(c, cl, opt);
      all.insert(all.end(), b.begin(), b.end());
    }
  }

  // Markdown summary: EPD rows as they are, the best F1 over the thresholds of every baseline
  std::printf("\n| surface | noise | method | threshold | detected | precision | recall | F1 | mean dist (rho) |\n");
  std::printf("| --- | --- | --- | --- | ---: | ---: | ---: | ---: | ---: |\n");
  std::vector<bool> used(all.size(), false);
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (used[i]) continue;
    std::size_t best = i;
    for (std::size_t j = i; j < all.size(); ++j)
      if (!used[j] && all[j].surface == all[i].surface && all[j].noise == all[i].noise && family(all[j]) == family(all[i])) {
        used[j] = true;
        if (all[j].s.f1 > all[best].s.f1) best = j;
      }
    const quality::Row& r = all[best];
    const bool epd = r.method.compare(0, 3, "epd") == 0 && r.threshold == "defaults";
    std::printf("| %s | %s | %s%s%s | %s | %zu | %.3f | %.3f | %s%.3f%s | %.2f |\n", r.surface.c_str(), r.noise.c_str(),
                epd ? "**" : "", r.method.c_str(), epd ? "**" : "", epd ? "defaults" : r.method.compare(0, 3, "epd") == 0 ? r.threshold.c_str() : (r.threshold + " (best)").c_str(),
                r.s.scored, r.s.precision, r.s.recall, epd ? "**" : "", r.s.f1, epd ? "**" : "", r.s.mean_distance);
  }

  // F1 matrix: one row per (surface, noise), one column per method (best threshold for the baselines)
  std::vector<std::string> fams, cases;
  for (const quality::Row& r : all) {
    if (!has(fams, family(r))) fams.push_back(family(r));
    if (!has(cases, r.surface + " | " + r.noise)) cases.push_back(r.surface + " | " + r.noise);
  }
  std::printf("\nF1 (baselines: best threshold)\n\n| surface | noise |");
  for (const std::string& f : fams) std::printf(" %s |", f.c_str());
  std::printf("\n| --- | --- |");
  for (std::size_t k = 0; k < fams.size(); ++k) std::printf(" ---: |");
  std::printf("\n");
  for (const std::string& cs : cases) {
    std::printf("| %s |", cs.c_str());
    for (const std::string& f : fams) {
      double best = -1.;
      for (const quality::Row& r : all)
        if (r.surface + " | " + r.noise == cs && family(r) == f) best = (std::max)(best, r.s.f1);
      if (best < 0.) std::printf(" |");
      else if (f.compare(0, 3, "epd") == 0) std::printf(" **%.3f** |", best);
      else std::printf(" %.3f |", best);
    }
    std::printf("\n");
  }
  return EXIT_SUCCESS;
}
