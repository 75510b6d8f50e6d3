// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Smooth test surfaces for the benchmarks: N points with analytic unit normals and the analytic
// mean curvature at each point. Sign convention of the package: positive where the surface curves
// away from the normal (a convex bump under outward normals). Also the benchmarks' one helper of
// their command lines, split_list().

#ifndef RIDGE_VALLEY_3_BENCH_SURFACES_H
#define RIDGE_VALLEY_3_BENCH_SURFACES_H

#include <CGAL/Random.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>
#include <vector>

namespace bench {

/// the items of a comma-separated list ("a,b,c"), empty items left out
inline std::vector<std::string> split_list(const std::string& text)
{
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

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

// ------------------------------------------------------------------------------------------------
// Surfaces with known ridge and valley lines (Quality/bench_detection_quality.cpp)

/// A jittered grid on a height field z = f(x, y): `samples[i * (ny + 1) + j]` is grid node (i, j),
/// 0 <= i <= nx along x, 0 <= j <= ny along y (so the parameter grid can be triangulated).
struct Grid_cloud
{
  std::vector<Sample> samples;
  int nx = 0, ny = 0;
};

/// Fills a sample of a height field from f and its first and second derivatives at (x, y).
inline void height_field_sample(double x, double y, double f, double fx, double fy, double fxx, double fxy,
                                double fyy, Sample& s)
{
  const double w2 = 1. + fx * fx + fy * fy;
  s.p[0] = x; s.p[1] = y; s.p[2] = f;
  s.n[0] = -fx; s.n[1] = -fy; s.n[2] = 1.;
  normalize(s.n);
  s.H = -((1. + fy * fy) * fxx - 2. * fx * fy * fxy + (1. + fx * fx) * fyy) / (2. * w2 * std::sqrt(w2));
}

/*
  The paper's surface z = 2 sin x (1 + y/10) over [0, 2 pi] x [0, pi], sampled evenly on the surface:
  columns equally spaced in arc length of the profile x -> (x, A sin x) at the middle amplitude
  A = 2 (1 + pi/20) (the flanks have slope up to 2.6), rows equally spaced in y, about `step` apart;
  each node moved by a uniform +-`jitter` step in both parameters (clamped to the domain).
*/
inline Grid_cloud paper_sine_surface(double step, double jitter, CGAL::Random& rnd)
{
  const double pi = 3.14159265358979323846, A = 2. * (1. + pi / 20.);
  const int table = 16384;
  std::vector<double> arc(table + 1, 0.);  // arc length of the profile at x = 2 pi k / table
  for (int k = 1; k <= table; ++k) {
    const double xa = 2. * pi * (k - 1) / table, xb = 2. * pi * k / table;
    const double ga = std::sqrt(1. + A * A * std::cos(xa) * std::cos(xa));
    const double gb = std::sqrt(1. + A * A * std::cos(xb) * std::cos(xb));
    arc[std::size_t(k)] = arc[std::size_t(k - 1)] + 0.5 * (ga + gb) * (xb - xa);
  }
  const double total = arc.back();
  auto x_at = [&](double l) {
    l = (std::max)(0., (std::min)(total, l));
    const std::size_t k = std::size_t(std::lower_bound(arc.begin(), arc.end(), l) - arc.begin());
    if (k == 0) return 0.;
    return 2. * pi * (double(k - 1) + (l - arc[k - 1]) / (arc[k] - arc[k - 1])) / table;
  };
  Grid_cloud g;
  g.nx = int(std::lround(total / step));
  g.ny = int(std::lround(pi / step));
  const double sx = total / g.nx, sy = pi / g.ny;
  for (int i = 0; i <= g.nx; ++i)
    for (int j = 0; j <= g.ny; ++j) {
      const double x = x_at((i + jitter * (2. * rnd.get_double() - 1.)) * sx);
      const double y = (std::max)(0., (std::min)(pi, (j + jitter * (2. * rnd.get_double() - 1.)) * sy));
      const double sn = std::sin(x), cs = std::cos(x), a = 1. + 0.1 * y;
      Sample s;
      height_field_sample(x, y, 2. * sn * a, 2. * cs * a, 0.2 * sn, -2. * sn * a, 0.2 * cs, 0., s);
      g.samples.push_back(s);
    }
  return g;
}

/*
  Two parallel Gaussian ridges z = a (g(x - d/2) + g(x + d/2)), g(u) = exp(-u^2 / (2 sigma^2)), over
  [-W, W] x [0, L]: crests near x = +-d/2, a valley between them and one at the foot of each ridge.
  Jittered grid of step `step` (uniform +-`jitter` step, clamped).
*/
inline double two_ridges_height(double x, double sigma, double d, double a, double* fx = nullptr,
                                double* fxx = nullptr)
{
  double f = 0., f1 = 0., f2 = 0.;
  for (int k = -1; k <= 1; k += 2) {
    const double u = x - 0.5 * k * d, g = std::exp(-u * u / (2. * sigma * sigma));
    f += a * g;
    f1 += -a * g * u / (sigma * sigma);
    f2 += a * g * (u * u / (sigma * sigma) - 1.) / (sigma * sigma);
  }
  if (fx) *fx = f1;
  if (fxx) *fxx = f2;
  return f;
}

inline Grid_cloud two_gaussian_ridges(double step, double jitter, CGAL::Random& rnd, double sigma, double d,
                                      double a, double W, double L)
{
  Grid_cloud g;
  g.nx = int(std::lround(2. * W / step));
  g.ny = int(std::lround(L / step));
  const double sx = 2. * W / g.nx, sy = L / g.ny;
  for (int i = 0; i <= g.nx; ++i)
    for (int j = 0; j <= g.ny; ++j) {
      const double x = (std::max)(-W, (std::min)(W, -W + (i + jitter * (2. * rnd.get_double() - 1.)) * sx));
      const double y = (std::max)(0., (std::min)(L, (j + jitter * (2. * rnd.get_double() - 1.)) * sy));
      double fx, fxx;
      const double f = two_ridges_height(x, sigma, d, a, &fx, &fxx);
      Sample s;
      height_field_sample(x, y, f, fx, 0., fxx, 0., 0., s);
      g.samples.push_back(s);
    }
  return g;
}

/*
  The box [-A0, A0] x [-A1, A1] x [-A2, A2] grown by a ball of radius R: flat faces, quarter cylinders
  of radius R along the 12 edges, ball octants at the 8 corners. Faces: grid of about `step`; fillets:
  rings every `step` of arc; corners: rings of latitude. Every sample jittered by a uniform +-`jitter`
  step in its parameters, outward analytic normals, H = 0 / 1/(2R) / 1/R.
*/
inline std::vector<Sample> rounded_box(const double* A, double R, double step, double jitter, CGAL::Random& rnd)
{
  const double pi = 3.14159265358979323846;
  auto jit = [&]() { return jitter * (2. * rnd.get_double() - 1.); };
  auto clampv = [](double v, double lo, double hi) { return (std::max)(lo, (std::min)(hi, v)); };
  std::vector<Sample> out;
  for (int c = 0; c < 3; ++c) {
    const int u = (c + 1) % 3, v = (c + 2) % 3;
    const int nu = (std::max)(1, int(std::lround(2. * A[u] / step))), nv = (std::max)(1, int(std::lround(2. * A[v] / step)));
    for (int sg = -1; sg <= 1; sg += 2)
      for (int i = 0; i <= nu; ++i)
        for (int j = 0; j <= nv; ++j) {
          Sample s;
          s.p[c] = sg * (A[c] + R);
          s.p[u] = clampv(-A[u] + (i + jit()) * 2. * A[u] / nu, -A[u], A[u]);
          s.p[v] = clampv(-A[v] + (j + jit()) * 2. * A[v] / nv, -A[v], A[v]);
          s.n[c] = sg; s.n[u] = 0.; s.n[v] = 0.;
          s.H = 0.;
          out.push_back(s);
        }
  }
  const int na = (std::max)(2, int(std::lround(0.5 * pi * R / step)));  // arc steps on a quarter circle
  for (int c = 0; c < 3; ++c) {
    const int u = (c + 1) % 3, v = (c + 2) % 3;
    const int nc = (std::max)(1, int(std::lround(2. * A[c] / step)));
    for (int su = -1; su <= 1; su += 2)
      for (int sv = -1; sv <= 1; sv += 2)
        for (int i = 0; i <= nc; ++i)
          for (int k = 1; k < na; ++k) {
            const double t = (k + jit()) * 0.5 * pi / na;
            Sample s;
            s.n[c] = 0.; s.n[u] = su * std::cos(t); s.n[v] = sv * std::sin(t);
            s.p[c] = clampv(-A[c] + (i + jit()) * 2. * A[c] / nc, -A[c], A[c]);
            s.p[u] = su * A[u] + R * s.n[u];
            s.p[v] = sv * A[v] + R * s.n[v];
            s.H = 0.5 / R;
            out.push_back(s);
          }
  }
  for (int sx = -1; sx <= 1; sx += 2)
    for (int sy = -1; sy <= 1; sy += 2)
      for (int sz = -1; sz <= 1; sz += 2)
        for (int k = 1; k < na; ++k) {
          const double th = (k + jit()) * 0.5 * pi / na;
          const int nphi = (std::max)(1, int(std::lround(std::sin(th) * na)));
          for (int l = 0; l < nphi; ++l) {
            const double ph = (l + 0.5 + jit()) * 0.5 * pi / nphi;
            Sample s;
            s.n[0] = sx * std::sin(th) * std::cos(ph); s.n[1] = sy * std::sin(th) * std::sin(ph); s.n[2] = sz * std::cos(th);
            s.p[0] = sx * A[0] + R * s.n[0]; s.p[1] = sy * A[1] + R * s.n[1]; s.p[2] = sz * A[2] + R * s.n[2];
            s.H = 1. / R;
            out.push_back(s);
          }
        }
  return out;
}

/*
  A curved Gaussian ridge z = a exp(-u^2 / (2 sigma^2)), u = y - b sin(x / lambda), over [0, X] x [-Y, Y]:
  a crest that snakes along x, a valley at each foot. Jittered grid of step `step`.
*/
inline void curved_ridge_sample(double x, double y, double a, double sigma, double b, double lambda, Sample& s)
{
  const double g1 = b / lambda * std::cos(x / lambda), g2 = -b / (lambda * lambda) * std::sin(x / lambda);
  const double u = y - b * std::sin(x / lambda), E = a * std::exp(-u * u / (2. * sigma * sigma));
  const double Eu = -E * u / (sigma * sigma), Euu = E * (u * u / (sigma * sigma) - 1.) / (sigma * sigma);
  height_field_sample(x, y, E, -g1 * Eu, Eu, g1 * g1 * Euu - g2 * Eu, -g1 * Euu, Euu, s);
}

inline Grid_cloud curved_gaussian_ridge(double step, double jitter, CGAL::Random& rnd, double a, double sigma, double b,
                                        double lambda, double X, double Y)
{
  Grid_cloud g;
  g.nx = int(std::lround(X / step));
  g.ny = int(std::lround(2. * Y / step));
  const double sx = X / g.nx, sy = 2. * Y / g.ny;
  for (int i = 0; i <= g.nx; ++i)
    for (int j = 0; j <= g.ny; ++j) {
      const double x = (std::max)(0., (std::min)(X, (i + jitter * (2. * rnd.get_double() - 1.)) * sx));
      const double y = (std::max)(-Y, (std::min)(Y, -Y + (j + jitter * (2. * rnd.get_double() - 1.)) * sy));
      Sample s;
      curved_ridge_sample(x, y, a, sigma, b, lambda, s);
      g.samples.push_back(s);
    }
  return g;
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
