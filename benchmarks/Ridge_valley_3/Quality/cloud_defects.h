// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Detection quality benchmark: the defects of real scans applied to a test case's clean samples
// (issue 16), so that every case can be scored with them against the same true lines.
//
//   outliersF   F (e.g. 0.01) times N points uniform in the samples' bounding box, random normals
//   holesK      K holes of radius 5 rho around random samples (the samples within removed); the true
//               lines within 3 rho of a hole are not asked for (recall), a detection there still scored
//   thinF       every sample kept with probability 1/F (the uniform reference of densityF: of one seed,
//               the same samples as densityF's sparse half there)
//   densityF    the samples with x below the bounding box's centre kept with probability 1/F: one half
//               F times denser than the other
//   overlapD    the samples with x above the centre scanned twice: a copy of each, moved in its tangent
//               plane by up to rho / 2 at random and then by D rho along (1, 1, 1) / sqrt(3), one rigid
//               misregistration of the second scan
// All keep the case's rho (the clean cloud's spacing) as the scores' tolerance. No CGAL algorithm here.

#ifndef RIDGE_VALLEY_3_CLOUD_DEFECTS_H
#define RIDGE_VALLEY_3_CLOUD_DEFECTS_H

#include "detection_quality.h"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace quality {

struct Bounds
{
  double lo[3], hi[3];
};

inline Bounds bounds_of(const std::vector<bench::Sample>& s)
{
  Bounds b;
  for (int k = 0; k < 3; ++k) { b.lo[k] = std::numeric_limits<double>::infinity(); b.hi[k] = -b.lo[k]; }
  for (const bench::Sample& x : s)
    for (int k = 0; k < 3; ++k) { b.lo[k] = std::min(b.lo[k], x.p[k]); b.hi[k] = std::max(b.hi[k], x.p[k]); }
  return b;
}

inline void add_uniform_outliers(Case& c, double fraction, std::mt19937& gen)
{
  const Bounds b = bounds_of(c.samples);
  std::uniform_real_distribution<double> u(0., 1.);
  std::normal_distribution<double> g(0., 1.);
  const std::size_t n = std::size_t(std::lround(fraction * double(c.samples.size())));
  for (std::size_t i = 0; i < n; ++i) {
    bench::Sample s;
    for (int k = 0; k < 3; ++k) { s.p[k] = b.lo[k] + u(gen) * (b.hi[k] - b.lo[k]); s.n[k] = g(gen); }
    bench::normalize(s.n);
    s.H = std::numeric_limits<double>::quiet_NaN();
    c.samples.push_back(s);
  }
}

inline void cut_holes(Case& c, int count, std::mt19937& gen)
{
  c.hole_radius = 5. * c.rho;
  std::uniform_int_distribution<std::size_t> pick(0, c.samples.size() - 1);
  for (int h = 0; h < count; ++h) {
    const bench::Sample& s = c.samples[pick(gen)];
    c.holes.push_back(P3{s.p[0], s.p[1], s.p[2]});
  }
  std::vector<bench::Sample> kept;
  for (const bench::Sample& s : c.samples)
    if (!near_hole(c, P3{s.p[0], s.p[1], s.p[2]}, 0.)) kept.push_back(s);
  c.samples.swap(kept);
}

// keeps a sample with probability 1 / factor where `where` holds; one draw per sample wherever it lies,
// so that thinF and densityF of one seed keep the same samples where both thin
template <typename Where>
void thin(Case& c, double factor, std::mt19937& gen, Where where)
{
  std::uniform_real_distribution<double> u(0., 1.);
  std::vector<bench::Sample> kept;
  for (const bench::Sample& s : c.samples) {
    const double draw = u(gen);
    if (!where(s) || draw * factor < 1.) kept.push_back(s);
  }
  c.samples.swap(kept);
}

inline void scan_twice(Case& c, double offset, std::mt19937& gen)
{
  const Bounds b = bounds_of(c.samples);
  const double mid = 0.5 * (b.lo[0] + b.hi[0]), shift = offset * c.rho / std::sqrt(3.);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  const std::size_t n = c.samples.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (c.samples[i].p[0] <= mid) continue;
    bench::Sample s = c.samples[i];
    // a tangent frame (t1, t2) of the normal
    double t1[3] = {0., 0., 0.}, t2[3];
    t1[std::abs(s.n[0]) < 0.6 ? 0 : 1] = 1.;
    const double d = t1[0] * s.n[0] + t1[1] * s.n[1] + t1[2] * s.n[2];
    for (int k = 0; k < 3; ++k) t1[k] -= d * s.n[k];
    bench::normalize(t1);
    t2[0] = s.n[1] * t1[2] - s.n[2] * t1[1]; t2[1] = s.n[2] * t1[0] - s.n[0] * t1[2]; t2[2] = s.n[0] * t1[1] - s.n[1] * t1[0];
    const double a = u(gen) * c.rho, e = u(gen) * c.rho;
    for (int k = 0; k < 3; ++k) s.p[k] += a * t1[k] + e * t2[k] + shift;
    c.samples.push_back(s);
  }
}

/// Applies the defect `spec` (see above) to `c`'s samples; the case's name gets "+spec". Throws on an unknown spec.
inline void apply_defect(Case& c, const std::string& spec, unsigned int seed)
{
  std::mt19937 gen(seed * 7919u + 13u);
  auto value = [&](const char* key) {
    const std::string k(key);
    return spec.compare(0, k.size(), k) == 0 ? std::atof(spec.c_str() + k.size()) : 0.;
  };
  const Bounds b = bounds_of(c.samples);
  const double mid = 0.5 * (b.lo[0] + b.hi[0]);
  if (value("outliers") > 0.) add_uniform_outliers(c, value("outliers"), gen);
  else if (value("holes") > 0.) cut_holes(c, int(value("holes")), gen);
  else if (value("thin") > 1.) thin(c, value("thin"), gen, [](const bench::Sample&) { return true; });
  else if (value("density") > 1.) thin(c, value("density"), gen, [mid](const bench::Sample& s) { return s.p[0] < mid; });
  else if (value("overlap") > 0.) scan_twice(c, value("overlap"), gen);
  else throw std::invalid_argument("unknown defect '" + spec + "' (outliersF, holesK, thinF, densityF, overlapD)");
  c.name += "+" + spec;
  c.nx = c.ny = 0;  // no longer a parameter grid
}

} // namespace quality

#endif // RIDGE_VALLEY_3_CLOUD_DEFECTS_H
