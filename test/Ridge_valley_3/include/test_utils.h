// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Shared helpers of the tests: a CHECK that survives Release builds, analytic surfaces sampled as
// point clouds with their exact normals and curvatures (the independent truth of the tests).

#ifndef RIDGE_VALLEY_3_TEST_UTILS_H
#define RIDGE_VALLEY_3_TEST_UTILS_H

#include <CGAL/Random.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#define CHECK(cond)                                                                     \
  do {                                                                                  \
    if (!(cond)) {                                                                      \
      std::cerr << __FILE__ << ":" << __LINE__ << ": CHECK failed: " #cond << std::endl; \
      return false;                                                                     \
    }                                                                                   \
  } while (false)

#define CHECK_MSG(cond, msg)                                                            \
  do {                                                                                  \
    if (!(cond)) {                                                                      \
      std::cerr << __FILE__ << ":" << __LINE__ << ": CHECK failed: " #cond << " ("      \
                << msg << ")" << std::endl;                                             \
      return false;                                                                     \
    }                                                                                   \
  } while (false)

namespace test {

/// A sample with its exact normal and curvatures (outward normal; convex side positive). The
/// principal curvatures k1 >= k2 and the direction d1 of k1 are set by the samplers that know them
/// (`has_principal`).
struct Sample
{
  double p[3];
  double n[3];
  double mean, gaussian;
  double k1 = 0., k2 = 0.;
  double d1[3] = {0., 0., 0.};
  bool has_principal = false;
};

inline Sample make_sample(double x, double y, double z, double nx, double ny, double nz, double h, double k)
{
  const double l = std::sqrt(nx * nx + ny * ny + nz * nz);
  Sample s = {{x, y, z}, {nx / l, ny / l, nz / l}, h, k};
  return s;
}

/// N points spread evenly on a sphere of radius R centred at the origin (Fibonacci lattice).
inline std::vector<Sample> sphere(std::size_t N, double R)
{
  std::vector<Sample> out;
  const double golden = CGAL_PI * (3. - std::sqrt(5.));
  for (std::size_t i = 0; i < N; ++i) {
    const double z = 1. - 2. * (double(i) + 0.5) / double(N), r = std::sqrt(1. - z * z);
    const double x = r * std::cos(golden * double(i)), y = r * std::sin(golden * double(i));
    out.push_back(make_sample(R * x, R * y, R * z, x, y, z, 1. / R, 1. / (R * R)));
  }
  return out;
}

/// A cylinder of radius R around the z axis, height L, on a grid of about N points jittered by
/// `jitter` cells.
inline std::vector<Sample> cylinder(std::size_t N, double R, double L, double jitter, CGAL::Random& rnd)
{
  std::vector<Sample> out;
  const double area = 2. * CGAL_PI * R * L, step = std::sqrt(area / double(N));
  const int nu = int(2. * CGAL_PI * R / step), nv = int(L / step);
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = (i + 0.5 + jitter * rnd.get_double(-0.5, 0.5)) * 2. * CGAL_PI / nu;
      const double z = (j + 0.5 + jitter * rnd.get_double(-0.5, 0.5)) * L / nv - 0.5 * L;
      out.push_back(make_sample(R * std::cos(u), R * std::sin(u), z, std::cos(u), std::sin(u), 0., 0.5 / R, 0.));
    }
  return out;
}

/// A torus (axis z, radii R > r), area-uniform random samples; truth from the standard formulas.
inline std::vector<Sample> torus(std::size_t N, double R, double r, CGAL::Random& rnd)
{
  std::vector<Sample> out;
  while (out.size() < N) {
    const double u = rnd.get_double(0., 2. * CGAL_PI), v = rnd.get_double(0., 2. * CGAL_PI);
    if (rnd.get_double(0., R + r) > R + r * std::cos(v)) continue;  // area element (R + r cos v)
    const double c = std::cos(v), w = R + r * c;
    const double n[3] = {c * std::cos(u), c * std::sin(u), std::sin(v)};
    const double mean = (R + 2. * r * c) / (2. * r * w), gauss = c / (r * w);
    Sample x = make_sample(w * std::cos(u), w * std::sin(u), r * std::sin(v), n[0], n[1], n[2], mean, gauss);
    // across the tube 1 / r, along it cos v / (R + r cos v) <= 1 / (R + r) < 1 / r
    x.k1 = 1. / r;
    x.k2 = c / w;
    x.d1[0] = -std::sin(v) * std::cos(u); x.d1[1] = -std::sin(v) * std::sin(u); x.d1[2] = c;
    x.has_principal = true;
    out.push_back(x);
  }
  return out;
}

/// Curvatures of the level set F = 0 through `p` from the gradient `g` and the Hessian `H` of F
/// (outside where F > 0): the outward normal g / |g| and the shape operator t^T H t / |g| on the
/// tangent plane, diagonalised in closed form.
inline Sample implicit_surface_sample(const double* p, const double* g, const double H[3][3])
{
  const double gl = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
  const double n[3] = {g[0] / gl, g[1] / gl, g[2] / gl};
  double t1[3];  // e_x x n (or e_y x n when n is near e_x), normalised; t2 = n x t1
  if (std::abs(n[0]) < 0.6) { t1[0] = 0.; t1[1] = -n[2]; t1[2] = n[1]; }
  else { t1[0] = n[2]; t1[1] = 0.; t1[2] = -n[0]; }
  const double l1 = std::sqrt(t1[0] * t1[0] + t1[1] * t1[1] + t1[2] * t1[2]);
  for (double& c : t1) c /= l1;
  const double t2[3] = {n[1] * t1[2] - n[2] * t1[1], n[2] * t1[0] - n[0] * t1[2], n[0] * t1[1] - n[1] * t1[0]};
  auto form = [&](const double* a, const double* b) {
    double s = 0.;
    for (int i = 0; i < 3; ++i) for (int j = 0; j < 3; ++j) s += a[i] * H[i][j] * b[j];
    return s / gl;
  };
  const double s11 = form(t1, t1), s12 = form(t1, t2), s22 = form(t2, t2);
  const double half = 0.5 * (s11 + s22), rad = std::sqrt(0.25 * (s11 - s22) * (s11 - s22) + s12 * s12);
  const double angle = 0.5 * std::atan2(2. * s12, s11 - s22);  // direction of the larger eigenvalue
  Sample x = make_sample(p[0], p[1], p[2], n[0], n[1], n[2], half, (half + rad) * (half - rad));
  x.k1 = half + rad;
  x.k2 = half - rad;
  for (int i = 0; i < 3; ++i) x.d1[i] = std::cos(angle) * t1[i] + std::sin(angle) * t2[i];
  x.has_principal = true;
  return x;
}

/// An ellipsoid of semi-axes a, b, c (along x, y, z), area-uniform random samples: a direction u
/// uniform on the unit sphere maps to (a u_x, b u_y, c u_z), whose area element is the sphere's times
/// |(bc u_x, ac u_y, ab u_z)|, so that factor is the acceptance rate.
inline std::vector<Sample> ellipsoid(std::size_t N, double a, double b, double c, CGAL::Random& rnd)
{
  std::vector<Sample> out;
  const double top = (std::max)((std::max)(b * c, a * c), a * b);
  while (out.size() < N) {
    double u[3], l2 = 0.;
    do {
      l2 = 0.;
      for (double& x : u) { x = rnd.get_double(-1., 1.); l2 += x * x; }
    } while (l2 > 1. || l2 < 1e-12);
    for (double& x : u) x /= std::sqrt(l2);
    const double density = std::sqrt(std::pow(b * c * u[0], 2) + std::pow(a * c * u[1], 2) + std::pow(a * b * u[2], 2));
    if (rnd.get_double(0., top) > density) continue;
    const double p[3] = {a * u[0], b * u[1], c * u[2]};
    const double g[3] = {2. * p[0] / (a * a), 2. * p[1] / (b * b), 2. * p[2] / (c * c)};
    const double H[3][3] = {{2. / (a * a), 0., 0.}, {0., 2. / (b * b), 0.}, {0., 0., 2. / (c * c)}};
    out.push_back(implicit_surface_sample(p, g, H));
  }
  return out;
}

/// A height field z = f(x, y) with its first and second derivatives.
struct Height_field
{
  std::function<double(double, double)> f, fx, fy, fxx, fyy, fxy;
};

/*
  Samples a height field on a jittered grid of step `h` over [x0,x1]x[y0,y1], with the upward
  normal. Curvatures of a Monge patch; with the upward normal as "outside", a bump z = -x^2 - y^2
  is convex and gets positive mean curvature (sign opposite to the textbook H of the graph).
*/
inline std::vector<Sample> height_field(const Height_field& hf, double x0, double x1, double y0, double y1,
                                        double h, double jitter, CGAL::Random& rnd)
{
  std::vector<Sample> out;
  for (double x = x0; x <= x1 + 1e-12; x += h)
    for (double y = y0; y <= y1 + 1e-12; y += h) {
      const double px = x + jitter * h * rnd.get_double(-0.5, 0.5), py = y + jitter * h * rnd.get_double(-0.5, 0.5);
      const double fx = hf.fx(px, py), fy = hf.fy(px, py);
      const double fxx = hf.fxx(px, py), fyy = hf.fyy(px, py), fxy = hf.fxy(px, py);
      const double w = 1. + fx * fx + fy * fy;
      const double mean = -((1. + fy * fy) * fxx - 2. * fx * fy * fxy + (1. + fx * fx) * fyy) / (2. * std::pow(w, 1.5));
      const double gauss = (fxx * fyy - fxy * fxy) / (w * w);
      out.push_back(make_sample(px, py, hf.f(px, py), -fx, -fy, 1., mean, gauss));
    }
  return out;
}

inline Height_field saddle()  // z = x^2 - y^2: at the origin H = 0, K = -4
{
  Height_field hf;
  hf.f = [](double x, double y) { return x * x - y * y; };
  hf.fx = [](double x, double) { return 2. * x; };
  hf.fy = [](double, double y) { return -2. * y; };
  hf.fxx = [](double, double) { return 2.; };
  hf.fyy = [](double, double) { return -2.; };
  hf.fxy = [](double, double) { return 0.; };
  return hf;
}

inline Height_field plane()  // z = 0.3 x - 0.2 y + 1
{
  Height_field hf;
  hf.f = [](double x, double y) { return 0.3 * x - 0.2 * y + 1.; };
  hf.fx = [](double, double) { return 0.3; };
  hf.fy = [](double, double) { return -0.2; };
  hf.fxx = hf.fyy = hf.fxy = [](double, double) { return 0.; };
  return hf;
}

/// adds isotropic Gaussian noise of standard deviation `sigma` to the positions
inline void add_noise(std::vector<Sample>& samples, double sigma, CGAL::Random& rnd)
{
  for (Sample& s : samples)
    for (int c = 0; c < 3; ++c) {
      // Box-Muller on CGAL::Random for a seeded normal deviate
      const double u1 = (std::max)(rnd.get_double(0., 1.), 1e-300), u2 = rnd.get_double(0., 1.);
      s.p[c] += sigma * std::sqrt(-2. * std::log(u1)) * std::cos(2. * CGAL_PI * u2);
    }
}

/// mean of |v[i] - truth[i]| and its maximum over the samples accepted by `keep`
struct Error_stats { double mean = 0., max = 0., p90 = 0.; std::size_t count = 0; };

inline Error_stats error_stats(const std::vector<double>& errors)
{
  Error_stats e;
  std::vector<double> a;
  for (double v : errors) a.push_back(std::abs(v));
  e.count = a.size();
  if (a.empty()) return e;
  for (double v : a) { e.mean += v; e.max = (std::max)(e.max, v); }
  e.mean /= double(a.size());
  std::sort(a.begin(), a.end());
  e.p90 = a[std::min(a.size() - 1, std::size_t(0.9 * double(a.size())))];
  return e;
}

inline bool report(const std::string& name, bool ok)
{
  std::cout << name << ": " << (ok ? "OK" : "FAILED") << std::endl;
  return ok;
}

/// rho as the package defines it (mean distance to the 6 nearest other points), computed with CGAL's
/// own kd-tree search, independently of the package.
inline double reference_spacing(const std::vector<CGAL::Simple_cartesian<double>::Point_3>& p)
{
  typedef CGAL::Search_traits_3<CGAL::Simple_cartesian<double> > Traits;
  typedef CGAL::Orthogonal_k_neighbor_search<Traits> Knn;
  Knn::Tree tree(p.begin(), p.end());
  double sum = 0.;
  for (const auto& q : p) {
    Knn search(tree, q, 7);  // the point itself comes first, at distance 0
    for (auto it = search.begin(); it != search.end(); ++it) sum += std::sqrt(it->second);
  }
  return sum / (6. * double(p.size()));
}

/// A box with rounded edges: the box [-A, A] (half sizes A) grown by a sphere of radius R (flat faces,
/// quarter cylinders along the 12 edges, sphere octants at the 8 corners), each part sampled with step
/// s and jitter +-0.1 s, analytic normals. Its sharp counterpart is the box [-(A + R), A + R]. Each
/// sample is tagged 0 face, 1 fillet, 2 corner, with the axis of its face or edge (-1 at corners).
struct Rounded_box
{
  typedef CGAL::Simple_cartesian<double>::Point_3 Point;
  typedef CGAL::Simple_cartesian<double>::Vector_3 Vector;
  std::vector<std::pair<Point, Vector> > pts;
  std::vector<int> tag, axis;
};

inline Rounded_box rounded_box(const double* A, double R, double s, unsigned int seed)
{
  CGAL::Random rnd(seed);
  const double J = 0.1;
  auto jit = [&]() { return rnd.get_double(-J, J); };
  typedef Rounded_box::Point Point;
  typedef Rounded_box::Vector Vector;
  const double PI = 3.14159265358979323846;
  Rounded_box out;
  auto push = [&](const Point& p, const Vector& n, int tag, int axis) {
    out.pts.push_back(std::make_pair(p, n)); out.tag.push_back(tag); out.axis.push_back(axis);
  };
  for (int c = 0; c < 3; ++c)
    for (int sg = -1; sg <= 1; sg += 2) {
      const int u = (c + 1) % 3, v = (c + 2) % 3;
      const int nu = int(2. * A[u] / s), nv = int(2. * A[v] / s);
      for (int i = 0; i <= nu; ++i)
        for (int j = 0; j <= nv; ++j) {
          double x[3], n[3] = {0., 0., 0.};
          x[c] = sg * (A[c] + R);
          x[u] = (std::max)(-A[u], (std::min)(A[u], -A[u] + (i + jit()) * 2. * A[u] / nu));
          x[v] = (std::max)(-A[v], (std::min)(A[v], -A[v] + (j + jit()) * 2. * A[v] / nv));
          n[c] = sg;
          push(Point(x[0], x[1], x[2]), Vector(n[0], n[1], n[2]), 0, c);
        }
    }
  const int na = (std::max)(2, int(PI / 2. * R / s + 0.5));
  for (int c = 0; c < 3; ++c) {
    const int u = (c + 1) % 3, v = (c + 2) % 3, nc = int(2. * A[c] / s);
    for (int su = -1; su <= 1; su += 2)
      for (int sv = -1; sv <= 1; sv += 2)
        for (int i = 0; i <= nc; ++i)
          for (int k = 1; k < na; ++k) {
            const double t = (k + jit()) * (PI / 2.) / na;
            double x[3], n[3];
            n[c] = 0.; n[u] = su * std::cos(t); n[v] = sv * std::sin(t);
            x[c] = (std::max)(-A[c], (std::min)(A[c], -A[c] + (i + jit()) * 2. * A[c] / nc));
            x[u] = su * A[u] + R * n[u];
            x[v] = sv * A[v] + R * n[v];
            push(Point(x[0], x[1], x[2]), Vector(n[0], n[1], n[2]), 1, c);
          }
  }
  for (int sx = -1; sx <= 1; sx += 2)
    for (int sy = -1; sy <= 1; sy += 2)
      for (int sz = -1; sz <= 1; sz += 2)
        for (int k = 1; k < na; ++k) {
          const double th = (k + jit()) * (PI / 2.) / na;
          const int nphi = (std::max)(1, int(std::sin(th) * na + 0.5));
          for (int l = 0; l < nphi; ++l) {
            const double ph = (l + 0.5 + jit()) * (PI / 2.) / nphi;
            const double n[3] = {sx * std::sin(th) * std::cos(ph), sy * std::sin(th) * std::sin(ph), sz * std::cos(th)};
            push(Point(sx * A[0] + R * n[0], sy * A[1] + R * n[1], sz * A[2] + R * n[2]), Vector(n[0], n[1], n[2]), 2, -1);
          }
        }
  return out;
}

} // namespace test

#endif // RIDGE_VALLEY_3_TEST_UTILS_H
