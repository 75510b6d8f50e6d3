// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RIDGE_VALLEY_3_INTERNAL_JET_H
#define CGAL_RIDGE_VALLEY_3_INTERNAL_JET_H

namespace CGAL {
namespace Ridge_valley_3 {
namespace internal {

/*
  Second-order forward automatic differentiation in three variables: a value with its exact
  gradient and (symmetric) Hessian. The MLS function g(x) is a composition of sums, products and
  smooth scalar functions, so carrying jets through it gives exact derivatives of g, never finite
  differences. Hessian storage: xx, yy, zz, xy, xz, yz.
*/
struct Jet
{
  double v = 0.;
  double d[3] = {0., 0., 0.};
  double h[6] = {0., 0., 0., 0., 0., 0.};

  static Jet constant(double c) { Jet j; j.v = c; return j; }
  static Jet variable(double value, int axis) { Jet j; j.v = value; j.d[axis] = 1.; return j; }

  double hessian(int a, int b) const
  {
    static const int index[3][3] = {{0, 3, 4}, {3, 1, 5}, {4, 5, 2}};
    return h[index[a][b]];
  }

  Jet& operator+=(const Jet& o)
  {
    v += o.v;
    for (int i = 0; i < 3; ++i) d[i] += o.d[i];
    for (int i = 0; i < 6; ++i) h[i] += o.h[i];
    return *this;
  }

  /// `*this += s * o` for a constant `s`
  void add_scaled(const Jet& o, double s)
  {
    v += s * o.v;
    for (int i = 0; i < 3; ++i) d[i] += s * o.d[i];
    for (int i = 0; i < 6; ++i) h[i] += s * o.h[i];
  }
};

// symmetric outer-product terms a b^T + b a^T, in Jet's Hessian storage order
inline void add_sym_outer(double* h, const double* a, const double* b, double s)
{
  h[0] += s * 2. * a[0] * b[0];
  h[1] += s * 2. * a[1] * b[1];
  h[2] += s * 2. * a[2] * b[2];
  h[3] += s * (a[0] * b[1] + a[1] * b[0]);
  h[4] += s * (a[0] * b[2] + a[2] * b[0]);
  h[5] += s * (a[1] * b[2] + a[2] * b[1]);
}

inline Jet operator+(Jet a, const Jet& b) { a += b; return a; }

inline Jet operator*(const Jet& a, const Jet& b)
{
  Jet r;
  r.v = a.v * b.v;
  for (int i = 0; i < 3; ++i) r.d[i] = a.d[i] * b.v + a.v * b.d[i];
  for (int i = 0; i < 6; ++i) r.h[i] = a.h[i] * b.v + a.v * b.h[i];
  add_sym_outer(r.h, a.d, b.d, 1.);
  return r;
}

/// f(u) given f, f' and f'' at u.v (chain rule to second order)
inline Jet compose(const Jet& u, double f, double df, double ddf)
{
  Jet r;
  r.v = f;
  for (int i = 0; i < 3; ++i) r.d[i] = df * u.d[i];
  for (int i = 0; i < 6; ++i) r.h[i] = df * u.h[i];
  add_sym_outer(r.h, u.d, u.d, 0.5 * ddf);
  return r;
}

} // namespace internal
} // namespace Ridge_valley_3
} // namespace CGAL

#endif // CGAL_RIDGE_VALLEY_3_INTERNAL_JET_H
