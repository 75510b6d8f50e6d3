// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Smooth test surfaces for the benchmarks: N points with analytic unit normals and the analytic
// mean curvature at each point. Sign convention of the package: positive where the surface curves
// away from the normal (a convex bump under outward normals).

#ifndef RIDGE_VALLEY_3_BENCH_SURFACES_H
#define RIDGE_VALLEY_3_BENCH_SURFACES_H

#include <CGAL/Random.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace bench {

struct Sample
{
  double p[3];  // position
  double n[3];  // unit normal (outward / upward)
  double H;     // analytic mean curvature, sign as above
};

inline void normalize(double* v)
{
  const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  for (int i = 0; i < 3; ++i) v[i] /= l;
}

/*
  Height field z = 0.3 sin(3x) cos(2y) over [-1, 1]^2, sampled on a jittered n x n grid (n = ceil(sqrt(N)),
  filled row by row up to N points; each point moved by up to a quarter of the grid step), upward normals.
*/
inline std::vector<Sample> height_field(std::size_t N, CGAL::Random& rnd)
{
  std::vector<Sample> out(N);
  const std::size_t n = static_cast<std::size_t>(std::ceil(std::sqrt(double(N))));
  const double step = 2. / double(n);
  for (std::size_t k = 0; k < N; ++k) {
    const double x = -1. + (double(k % n) + 0.5 + 0.5 * (rnd.get_double() - 0.5)) * step;
    const double y = -1. + (double(k / n) + 0.5 + 0.5 * (rnd.get_double() - 0.5)) * step;
    const double s3 = std::sin(3. * x), c3 = std::cos(3. * x), s2 = std::sin(2. * y), c2 = std::cos(2. * y);
    const double fx = 0.9 * c3 * c2, fy = -0.6 * s3 * s2;
    const double fxx = -2.7 * s3 * c2, fyy = -1.2 * s3 * c2, fxy = -1.8 * c3 * s2;
    const double w2 = 1. + fx * fx + fy * fy;
    Sample& s = out[k];
    s.p[0] = x; s.p[1] = y; s.p[2] = 0.3 * s3 * c2;
    s.n[0] = -fx; s.n[1] = -fy; s.n[2] = 1.;
    normalize(s.n);
    // a maximum of f (fxx, fyy < 0) is a convex bump under the upward normal: positive
    s.H = -((1. + fy * fy) * fxx - 2. * fx * fy * fxy + (1. + fx * fx) * fyy) / (2. * w2 * std::sqrt(w2));
  }
  return out;
}

/// Sphere of radius R: a Fibonacci lattice, each point jittered by up to a quarter of the spacing.
inline std::vector<Sample> sphere(std::size_t N, CGAL::Random& rnd, double R = 1.)
{
  std::vector<Sample> out(N);
  const double golden = 3.14159265358979323846 * (3. - std::sqrt(5.));
  const double jitter = 0.25 * std::sqrt(4. * 3.14159265358979323846 / double(N));  // on the unit sphere
  for (std::size_t i = 0; i < N; ++i) {
    const double z = 1. - (2. * double(i) + 1.) / double(N);
    const double rho = std::sqrt((std::max)(0., 1. - z * z));
    double u[3] = {rho * std::cos(golden * double(i)), rho * std::sin(golden * double(i)), z};
    for (int c = 0; c < 3; ++c) u[c] += jitter * (2. * rnd.get_double() - 1.);
    normalize(u);
    Sample& s = out[i];
    for (int c = 0; c < 3; ++c) { s.n[c] = u[c]; s.p[c] = R * u[c]; }
    s.H = 1. / R;
  }
  return out;
}

/*
  Torus of radii R (centre circle) and r (tube): rings of constant tube angle v spaced by the
  sample spacing, each ring holding as many points as its length allows (so the density is even),
  with a random phase per ring and a jitter of a quarter spacing in both angles. About N points.
*/
inline std::vector<Sample> torus(std::size_t N, CGAL::Random& rnd, double R = 1., double r = 0.4)
{
  const double pi = 3.14159265358979323846;
  const double spacing = std::sqrt(4. * pi * pi * R * r / double(N));
  const std::size_t rings = (std::max<std::size_t>)(3, std::size_t(std::lround(2. * pi * r / spacing)));
  std::vector<Sample> out;
  out.reserve(N + N / 10);
  for (std::size_t j = 0; j < rings; ++j) {
    const double v0 = 2. * pi * double(j) / double(rings);
    const double ring_radius = R + r * std::cos(v0);
    const std::size_t count = (std::max<std::size_t>)(3, std::size_t(std::lround(2. * pi * ring_radius / spacing)));
    const double phase = 2. * pi * rnd.get_double();
    for (std::size_t i = 0; i < count; ++i) {
      const double v = v0 + 0.25 * (2. * rnd.get_double() - 1.) * spacing / r;
      const double u = phase + 2. * pi * double(i) / double(count) +
                       0.25 * (2. * rnd.get_double() - 1.) * spacing / ring_radius;
      const double cu = std::cos(u), su = std::sin(u), cv = std::cos(v), sv = std::sin(v);
      Sample s;
      s.p[0] = (R + r * cv) * cu; s.p[1] = (R + r * cv) * su; s.p[2] = r * sv;
      s.n[0] = cv * cu; s.n[1] = cv * su; s.n[2] = sv;
      // principal curvatures 1/r (around the tube) and cos v / (R + r cos v) (around the axis)
      s.H = 0.5 * (1. / r + cv / (R + r * cv));
      out.push_back(s);
    }
  }
  return out;
}

/*
  The paper's test surface z = 2 sin(x) (1 + y/10) over [0, 2 pi] x [0, pi]: a ridge along x = pi/2 and a
  valley along x = 3 pi/2, whose height grows with y. Jittered grid of square cells (nx = round(2 pi / step)
  columns, filled row by row up to N points; each coordinate moved by up to `jitter` grid steps), upward normals.
*/
inline std::vector<Sample> sine_ridge(std::size_t N, CGAL::Random& rnd, double jitter = 0.1)
{
  const double pi = 3.14159265358979323846;
  const double step = std::sqrt(2. * pi * pi / double(N));
  const std::size_t nx = (std::max<std::size_t>)(1, std::size_t(std::lround(2. * pi / step)));
  const double sx = 2. * pi / double(nx), sy = pi / std::ceil(double(N) / double(nx));
  std::vector<Sample> out(N);
  for (std::size_t k = 0; k < N; ++k) {
    const double x = (double(k % nx) + 0.5 + jitter * (2. * rnd.get_double() - 1.)) * sx;
    const double y = (double(k / nx) + 0.5 + jitter * (2. * rnd.get_double() - 1.)) * sy;
    const double sn = std::sin(x), cs = std::cos(x), g = 1. + 0.1 * y;
    const double fx = 2. * cs * g, fy = 0.2 * sn;
    const double fxx = -2. * sn * g, fyy = 0., fxy = 0.2 * cs;
    const double w2 = 1. + fx * fx + fy * fy;
    Sample& s = out[k];
    s.p[0] = x; s.p[1] = y; s.p[2] = 2. * sn * g;
    s.n[0] = -fx; s.n[1] = -fy; s.n[2] = 1.;
    normalize(s.n);
    s.H = -((1. + fy * fy) * fxx - 2. * fx * fy * fxy + (1. + fx * fx) * fyy) / (2. * w2 * std::sqrt(w2));
  }
  return out;
}

inline std::vector<Sample> make_surface(const std::string& name, std::size_t N, CGAL::Random& rnd)
{
  if (name == "sphere") return sphere(N, rnd);
  if (name == "torus") return torus(N, rnd);
  if (name == "sine_ridge") return sine_ridge(N, rnd);
  return height_field(N, rnd);
}

} // namespace bench

#endif // RIDGE_VALLEY_3_BENCH_SURFACES_H
