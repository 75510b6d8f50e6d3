// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Ridge_valley_3 developers

// Colour maps of the ridge_valley_3 tool's pictures: a diverging map for signed quantities (curvature), a
// sequential map for magnitudes (EPD), and a robust range so that a few outliers do not wash the picture out.

#ifndef RV3_TOOL_COLOR_MAPS_H
#define RV3_TOOL_COLOR_MAPS_H

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace rv3_tool {

/// An 8-bit sRGB colour (defined here rather than in png_renderer.h so that colour maps need no libpng).
struct Rgb { unsigned char r = 0, g = 0, b = 0; };

inline bool operator==(const Rgb& a, const Rgb& b) { return a.r == b.r && a.g == b.g && a.b == b.b; }
inline bool operator!=(const Rgb& a, const Rgb& b) { return !(a == b); }

/// Colour given to undefined values (NaN) by all maps.
inline Rgb undefined_color() { return Rgb{150, 150, 150}; }

namespace internal {

struct Color_stop { double t; Rgb c; };

inline unsigned char lerp_channel(unsigned char a, unsigned char b, double s)
{
  const double v = double(a) + (double(b) - double(a)) * s;
  return static_cast<unsigned char>(std::clamp(std::lround(v), 0L, 255L));
}

/// Piecewise-linear interpolation through `n` stops sorted by `t`; `t` already clamped to [stops[0].t, stops[n-1].t].
inline Rgb interpolate_stops(const Color_stop* stops, std::size_t n, double t)
{
  for (std::size_t i = 1; i < n; ++i) {
    if (t <= stops[i].t || i + 1 == n) {
      const double w = stops[i].t - stops[i - 1].t;
      const double s = w > 0. ? std::clamp((t - stops[i - 1].t) / w, 0., 1.) : 1.;
      return Rgb{lerp_channel(stops[i - 1].c.r, stops[i].c.r, s), lerp_channel(stops[i - 1].c.g, stops[i].c.g, s),
                 lerp_channel(stops[i - 1].c.b, stops[i].c.b, s)};
    }
  }
  return stops[n - 1].c;
}

} // namespace internal

/// End colours of `diverging_color()` (exposed so that legends and tests agree with the map).
inline Rgb diverging_negative_end() { return Rgb{30, 60, 170}; }
inline Rgb diverging_positive_end() { return Rgb{175, 20, 30}; }

/// maps `value` in [-range, range] to blue - white - red (white at 0), clamped outside; NaN gives
/// `undefined_color()`. A non-positive or non-finite `range` keeps only the sign of `value`.
inline Rgb diverging_color(double value, double range)
{
  if (std::isnan(value)) return undefined_color();
  double t;
  if (range > 0. && std::isfinite(range))
    t = std::clamp(value / range, -1., 1.);
  else
    t = value > 0. ? 1. : (value < 0. ? -1. : 0.);
  // A pale intermediate stop keeps the half-way colours saturated enough to read on a shaded surface.
  static const internal::Color_stop negative[] = {
      {0., Rgb{255, 255, 255}}, {0.5, Rgb{145, 175, 230}}, {1., diverging_negative_end()}};
  static const internal::Color_stop positive[] = {
      {0., Rgb{255, 255, 255}}, {0.5, Rgb{235, 150, 130}}, {1., diverging_positive_end()}};
  return t < 0. ? internal::interpolate_stops(negative, 3, -t) : internal::interpolate_stops(positive, 3, t);
}

/// maps `t` in [0, 1] to a sequential map (dark purple - blue - green - yellow, close to viridis, stops chosen so
/// that luminance increases strictly), clamped outside; NaN gives `undefined_color()`.
inline Rgb heat_color(double t)
{
  if (std::isnan(t)) return undefined_color();
  static const internal::Color_stop stops[] = {
      {0.000, Rgb{68, 1, 84}},    {0.125, Rgb{71, 45, 123}},   {0.250, Rgb{59, 82, 139}},
      {0.375, Rgb{44, 114, 142}}, {0.500, Rgb{33, 145, 140}},  {0.625, Rgb{39, 173, 129}},
      {0.750, Rgb{94, 201, 98}},  {0.875, Rgb{170, 220, 50}},  {1.000, Rgb{253, 231, 37}}};
  return internal::interpolate_stops(stops, sizeof(stops) / sizeof(stops[0]), std::clamp(t, 0., 1.));
}

/// returns the `quantile` (in [0, 1], nearest rank) of the absolute values of the finite entries of `values`,
/// to be used as the `range` of `diverging_color()` or the normaliser of `heat_color()`. Always `> 0`: `1` when
/// no entry is finite, the largest absolute value when the quantile is zero (and `1` if all are zero).
inline double robust_abs_range(const std::vector<double>& values, double quantile = 0.95)
{
  std::vector<double> a;
  a.reserve(values.size());
  for (double v : values)
    if (std::isfinite(v)) a.push_back(std::abs(v));
  if (a.empty()) return 1.;
  const double q = std::isnan(quantile) ? 0.95 : std::clamp(quantile, 0., 1.);
  const std::size_t n = a.size();
  std::size_t k = static_cast<std::size_t>(std::ceil(q * double(n) - 1e-9));
  k = std::clamp<std::size_t>(k, 1, n) - 1;
  std::nth_element(a.begin(), a.begin() + std::ptrdiff_t(k), a.end());
  const double r = a[k];
  if (r > 0.) return r;
  const double m = *std::max_element(a.begin(), a.end());
  return m > 0. ? m : 1.;
}

} // namespace rv3_tool

#endif // RV3_TOOL_COLOR_MAPS_H
