// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RIDGE_VALLEY_3_INTERNAL_DETECTION_SMOOTHING_H
#define CGAL_RIDGE_VALLEY_3_INTERNAL_DETECTION_SMOOTHING_H

#include <CGAL/Ridge_valley_3/internal/Detection/Detection_scales.h>
#include <CGAL/Ridge_valley_3/internal/Curvature/Height_quadric.h>
#include <CGAL/Ridge_valley_3/internal/Curvature/Mls_curvature.h>
#include <CGAL/Ridge_valley_3/internal/Curvature/Mls_surface.h>
#include <CGAL/Ridge_valley_3/internal/Input/Point_cloud.h>

#include <CGAL/for_each.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <vector>

namespace CGAL {
namespace Ridge_valley_3 {
namespace internal {

/*
  Noise-adaptive detection (issue "detection quality under noise"). Under Gaussian noise of 0.2 rho
  along the normals, the MLS curvature at h = rho has the wrong sign at 35-46 % of the points and
  the EPD fits reject almost every point (F1 0.02-0.68 on the quality benchmark). When the
  estimated noise exceeds `min_noise` (0.05 rho; clean jittered samples estimate 0.0000-0.005 rho),
  the detection therefore
    1. smooths the positions first (the paper smooths first, its Fig. 13(b)): `passes` times, every
       point moves along its normal onto the Gaussian-weighted height quadric of its neighbours;
    2. widens the finest scale with the noise: h = (1 + 0.6 t) rho, MLS radius 3 h, EPD radius
       (3 + 4 t) rho, t = noise_scale_factor() in [0, 1] (t = 1 from 0.15 rho of noise: r = 7 rho,
       h = 1.6 rho; beyond 7 rho the 2 rho fillets of the benchmark's box break). The growth is a
       compromise measured at 0.1 rho of noise (t = 0.5, r = 5 rho): full from 0.12 rho the sine's
       broad ridge scores F1 0.97 but the narrow steps of fandisk mix and its SHARPEN restoration falls
       from -56 % (no noise handling) to -48 %; full from 0.18 rho fandisk gains (-58 %) and the sine
       falls to 0.73 (0.83 without noise handling); from 0.15 rho: 0.84-0.86 and -55 %;
    3. asks the bending a0 of the EPD height fit to be significant against the estimated noise of
       the raw positions (Epd_settings::min_noise_bending_t): after smoothing the residuals are
       correlated and no longer tell noise bumps from features;
    4. keeps beside the widened finest scale the strong peaks of the narrow one, the features that the
       widening smears (strong_narrow_peaks()).
  Why (quality benchmark, benchmarks README "Detection quality", 0.2 rho of noise): without these
  steps and the settling below, F1 is 0.02-0.68 on the sine, two ridges, curved ridge and box; with
  them 0.93-1.00; clean clouds are not affected (no noise is estimated).
*/
struct Smoothing_settings
{
  double estimate_radius = 2.;  // radius of the noise-estimate fits, in rho
  double radius = 3.;           // radius of the smoothing fits, in rho
  double width = 1.5;           // Gaussian width of the smoothing weights, in rho
  unsigned int passes = 3;      // smoothing passes when the cloud is noisy
  double min_noise = 0.05;      // estimated noise (in rho) above which the cloud is noisy
  double full_noise = 0.15;     // estimated noise (in rho) from which the finest scale is widest
  double min_narrow_strength = 0.1;  // |H| rho of a strong peak of the narrow scale (strong_narrow_peaks())
  double refit_over_median_turn = 2.;  // refit_estimated_normals(): the jet replaces the quadric beyond this
};

/// growth of the finest scale with the estimated `noise` (in rho): 0 up to `min_noise`, 1 from `full_noise`
inline double noise_scale_factor(double noise, const Smoothing_settings& s)
{
  const double t = (noise - s.min_noise) / (s.full_noise - s.min_noise);
  return t < 0. ? 0. : (t > 1. ? 1. : t);
}

/// the lengths of the finest scale of a noisy cloud of spacing `rho` and noise `noise` (in rho):
/// h = (1 + 0.6 t) rho, MLS radius 3 h, EPD radius (3 + 4 t) rho, t = noise_scale_factor()
inline void widen_for_noise(double rho, double noise, const Smoothing_settings& s, Mls_settings& mls, double& epd_radius)
{
  const double t = noise_scale_factor(noise, s);
  mls.width = rho * (1. + 0.6 * t);
  mls.radius = 3. * mls.width;
  epd_radius = rho * (3. + 4. * t);
}

/*
  The lengths of scale k for each density level (Density_levels.h): entry 0 `scale_lengths`, those
  of the densest region; entry L (1 <= L <= k) those of a cloud sampled as region L alone (spacing
  `region_spacing[L]`; `noise` > 0, in units of `base`'s spacing: widened for that noise in units of
  its own), doubled for each scale above its finest, L. `base`: the lengths of scale 0 before any
  widening. So a sparser region meets the lengths of its own density at every scale, its coarser
  ones included, which judge the persistence of its features.
*/
inline std::vector<Scale_settings> lengths_by_level(const Scale_settings& scale_lengths, const Scale_settings& base,
                                                   const std::vector<double>& region_spacing, unsigned int k,
                                                   double noise, const Smoothing_settings& s)
{
  std::vector<Scale_settings> by_level(1, scale_lengths);
  const double rho = base.epd.spacing;
  for (unsigned int level = 1; level <= k && level < region_spacing.size(); ++level) {
    if (!(region_spacing[level] > 0.)) { by_level.push_back(scale_lengths); continue; }
    const double own = region_spacing[level] / rho;
    Scale_settings region{scaled(base.mls, own), scaled(base.epd, own)};
    if (noise > 0.) widen_for_noise(own * rho, noise / own, s, region.mls, region.epd.radius);
    const double up = std::ldexp(1., int(k - level));
    by_level.push_back(Scale_settings{scaled(region.mls, up), scaled(region.epd, up)});
  }
  return by_level;
}

/// unit vectors completing unit `n` to an orthonormal frame (the MLS step's tangent_basis())
inline void frame_of(const Dvector& n, Dvector& ex, Dvector& ey)
{
  const double nn[3] = {n.x(), n.y(), n.z()};
  double t1[3], t2[3];
  tangent_basis(nn, t1, t2);
  ex = Dvector(t1[0], t1[1], t1[2]);
  ey = Dvector(t2[0], t2[1], t2[2]);
}

/*
  Least-squares height quadric z = a0 x^2 + a1 y^2 + a2 xy + a3 x + a4 y + a5 (Height_quadric.h) in
  the frame (p, ex, ey, n) of the neighbours `idx`, coordinates divided by rho, weights
  exp(-d^2 / w^2) (w in rho; w <= 0: unweighted). Writes the coefficients and, if `rss` is given,
  the unweighted residual sum of squares. Returns false for too few points or an ill-conditioned
  system.
*/
inline bool fit_height_quadric(const std::vector<Dpoint>& points, const Dpoint& p, const Dvector& n,
                               const std::vector<std::size_t>& idx, double rho, double w,
                               Eigen::Matrix<double, 6, 1>& a, double* rss)
{
  if (idx.size() < 8) return false;
  Dvector ex, ey;
  frame_of(n, ex, ey);
  const double inv_rho = 1. / rho;
  const double inv_w2 = w > 0. ? 1. / (w * w) : 0.;
  Height_quadric_system<1> system;
  for (std::size_t j : idx) {
    const Dvector d = (points[j] - p) * inv_rho;
    const double x = d * ex, y = d * ey;
    const double weight = w > 0. ? std::exp(-(x * x + y * y) * inv_w2) : 1.;
    system.add(x, y, d * n, weight);
  }
  if (!system.solve(a)) return false;
  if (rss) {
    double s = 0.;
    for (std::size_t j : idx) {
      const Dvector d = (points[j] - p) * inv_rho;
      const double r = height_quadric_value(a, d * ex, d * ey) - d * n;
      s += r * r;
    }
    *rss = s;
  }
  return true;
}

/*
  Noise of the positions along the normals, in units of rho: the median over (a regular
  subsample of) the points of the residual standard deviation of an unweighted height quadric
  fitted within `estimate_radius`. The median ignores the few points whose neighbourhood spans a
  feature that a quadric does not model.
*/
template <typename ConcurrencyTag>
double estimate_noise(const Point_cloud& cloud, const Smoothing_settings& s)
{
  const double rho = cloud.spacing > 0. ? cloud.spacing : 1.;
  const std::size_t n = cloud.size();
  const std::size_t stride = (std::max<std::size_t>)(1, n / 4000);  // a median of about 4000 fits
  const std::size_t m = (n + stride - 1) / stride;
  std::vector<double> sigma(m, -1.);
  CGAL::for_each<ConcurrencyTag>(CGAL::make_counting_range<std::size_t>(0, m), [&](std::size_t k) -> bool {
    thread_local std::vector<std::size_t> idx;
    const std::size_t i = k * stride;
    cloud.query->neighborhood(cloud.points[i], s.estimate_radius * rho, 12, idx);
    Eigen::Matrix<double, 6, 1> a;
    double rss = 0.;
    if (fit_height_quadric(cloud.points, cloud.points[i], cloud.normals[i], idx, rho, 0., a, &rss))
      sigma[k] = std::sqrt(rss / double(idx.size() - 6));
    return true;
  });
  sigma.erase(std::remove(sigma.begin(), sigma.end(), -1.), sigma.end());
  if (sigma.empty()) return 0.;
  std::nth_element(sigma.begin(), sigma.begin() + std::ptrdiff_t(sigma.size() / 2), sigma.end());
  return sigma[sigma.size() / 2];
}

/*
  One smoothing pass: every point moves along its normal onto the Gaussian-weighted height quadric
  of its neighbours within `radius`; estimated normals (and the jet normals that replaced given
  ones at their jumps, Point_cloud::jet_normals) are replaced by the quadric's normal (on the side of
  the old one), the frame of the next pass. Rebuilds the kd-tree (the spacing rho is kept).
*/
template <typename ConcurrencyTag>
void smooth_positions(Point_cloud& cloud, const Smoothing_settings& s, const std::vector<unsigned char>& levels)
{
  const double cloud_rho = cloud.spacing > 0. ? cloud.spacing : 1.;
  const std::size_t n = cloud.size();
  std::vector<Dpoint> points(cloud.points);
  std::vector<Dvector> normals(cloud.normals);
  CGAL::for_each<ConcurrencyTag>(CGAL::make_counting_range<std::size_t>(0, n), [&](std::size_t i) -> bool {
    thread_local std::vector<std::size_t> idx;
    // the point's own sampling: rho doubled per density level (Density_levels.h)
    const double rho = region_spacing(cloud_rho, levels, i);
    const Dpoint& p = cloud.points[i];
    const Dvector& nz = cloud.normals[i];
    const double radius = (std::max)(s.radius * rho, cloud.surround_radius);
    cloud.query->neighborhood(p, radius, 12, idx);
    Eigen::Matrix<double, 6, 1> a;
    if (!fit_height_quadric(cloud.points, p, nz, idx, rho, s.width * radius / (s.radius * rho), a, nullptr)) return true;
    if (!(std::abs(a(5)) < s.radius)) return true;  // a wild fit: keep the point
    points[i] = p + (a(5) * rho) * nz;
    if (cloud.normals_estimated || (!cloud.jet_normals.empty() && cloud.jet_normals[i])) {
      Dvector ex, ey;
      frame_of(nz, ex, ey);
      Dvector m = nz - a(3) * ex - a(4) * ey;
      const double l = std::sqrt(m.squared_length());
      if (l > 0. && std::isfinite(l)) normals[i] = m / l;
    }
    return true;
  });
  std::copy(points.begin(), points.end(), cloud.points.begin());
  std::copy(normals.begin(), normals.end(), cloud.normals.begin());
  cloud.query.reset(new Neighbor_query(cloud.points, Coincident_points::ONCE, is_parallel<ConcurrencyTag>()));
  cloud.query->build_grid(s.radius * cloud_rho);
}

/// the positions of a noisy cloud before smoothing, kept for the final lift of its feature points
struct Raw_positions
{
  std::vector<Dpoint> points;
  std::unique_ptr<Neighbor_query> query;
};

/// the median of `values` (entries below 0 left out) per density level (`levels` empty: all 0); 0 for
/// a level without values
inline std::vector<double> median_per_level(const std::vector<float>& values, const std::vector<unsigned char>& levels)
{
  const std::size_t n_levels = levels.empty() ? 1 : std::size_t(*std::max_element(levels.begin(), levels.end())) + 1;
  std::vector<std::vector<float> > of_level(n_levels);
  for (std::size_t i = 0; i < values.size(); ++i)
    if (values[i] >= 0.f) of_level[levels.empty() ? 0 : levels[i]].push_back(values[i]);
  std::vector<double> median(n_levels, 0.);
  for (std::size_t l = 0; l < n_levels; ++l)
    if (!of_level[l].empty()) median[l] = median_in_place(of_level[l]);
  return median;
}

/*
  After the smoothing passes, the normals that the package estimated (and the jet normals that
  replaced given ones at their jumps) are checked against a jet fitted within the radius of their
  first fit (normal_fit_radius(): `normal_radius`, or `radius_of_level` in sparser regions) through
  the smoothed positions. The smoothing quadric, fitted within 3-4 rho and of degree 2, averages the
  normal across a crease narrower than its reach; the jet follows the crease but carries more of the
  noise. With CGAL's joint and fandisk blurred by sigma = rho and 0.1 rho of noise (quality
  benchmark, 20000 random samples), where the exact normals of 6 nearest neighbours differ by more
  than 10 degrees, the quadric's normals are 7.2 degrees off (median), the jets' 3.7; elsewhere 1.1
  and 1.6. So the jet's normal replaces the quadric's only where the two differ by more than
  `s.refit_over_median_turn` times their median difference in the point's density level (the jet's
  own scatter): there the quadric is biased. Point F1 of the detection at 0.1 / 0.2 rho of noise:
  joint 0.91 / 0.93 with the quadric's normals, 0.96 / 0.95 with this choice; fandisk 0.95 / 0.96
  and 0.97 / 0.97. The jets everywhere score the same there, but they draw a false line along the
  overlap of a region scanned twice 0.5 rho apart (test_detect_ridge_valley_points). Not on an
  anisotropic cloud (cloud.surround_radius > 0: scan lines), whose jets span a few noisy lines: on the
  quality benchmark's scan-line box of 20000 points with 0.2 rho_even of noise the refit lowers the
  point F1 from 0.94-0.95 / 0.85 / 0.82 to 0.86-0.88 / 0.68-0.71 / 0.75 at gaps of 2 / 2.5 / 3
  rho_even (seeds 1 and 2).
  What it costs (benchmarks README, "Scan defects"): the box with a density step at 0.2 rho of noise
  loses 0.01-0.02 of point F1, a region scanned twice 0.5 rho apart 0.01-0.02 on the box, up to 0.09
  on the clean sine, and one draw of the noisy sine with a density step 0.23 in its sparse half. It is
  not the accuracy of the jets: in that box's sparse half they are closer to the true normals than the
  quadric's where they replace them (3.2-3.5 against 4.7-7.0 degrees, median), yet its recall falls
  0.895 -> 0.860, and as far with the jets everywhere. A larger threshold trades one for the other
  (6 median differences: that sine draw 0.67 -> 0.91, fandisk -0.01 at 0.1 and 0.2 rho).
*/
template <typename ConcurrencyTag>
void refit_estimated_normals(Point_cloud& cloud, const Smoothing_settings& s, double normal_radius,
                             const std::vector<unsigned char>& levels, const std::vector<double>& radius_of_level)
{
  if ((!cloud.normals_estimated && cloud.jet_normals.empty()) || cloud.surround_radius > 0.) return;
  std::vector<Dvector> jets(cloud.size(), CGAL::NULL_VECTOR);
  std::vector<float> turn(cloud.size(), -1.f);  // angle between the jet's normal and the quadric's
  CGAL::for_each<ConcurrencyTag>(CGAL::make_counting_range<std::size_t>(0, cloud.size()), [&](std::size_t i) -> bool {
    if (!cloud.normals_estimated && !cloud.jet_normals[i]) return true;
    Dvector jet;
    if (!jet_normal(cloud, i, normal_fit_radius(cloud, i, normal_radius, levels, radius_of_level), jet)) return true;
    jets[i] = jet * cloud.normals[i] < 0. ? -jet : jet;
    turn[i] = float(std::acos((std::min)(1., jets[i] * cloud.normals[i])));
    return true;
  });
  const std::vector<double> median_turn = median_per_level(turn, levels);
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (turn[i] >= 0.f && turn[i] > s.refit_over_median_turn * median_turn[levels.empty() ? 0 : levels[i]])
      cloud.normals[i] = jets[i];
}

/// Smooths `cloud` if its estimated noise exceeds `min_noise`, keeping its positions before in `raw`,
/// and fits its estimated normals again where the smoothing bent them (refit_estimated_normals():
/// within `normal_radius`, or `normal_radius_of_level` in sparser regions); returns the estimated
/// noise in rho. `levels`: the points' density levels (empty: all 0), whose sampling sets the lengths
/// of their smoothing fits.
template <typename ConcurrencyTag>
double smooth_if_noisy(Point_cloud& cloud, const Smoothing_settings& s, double normal_radius,
                       const std::vector<double>& normal_radius_of_level, const std::vector<unsigned char>& levels,
                       Raw_positions& raw)
{
  if (cloud.size() < 12) return 0.;
  const double noise = estimate_noise<ConcurrencyTag>(cloud, s);
  if (noise > s.min_noise) {
    raw.points = cloud.points;
    raw.query.reset(new Neighbor_query(raw.points, Coincident_points::ONCE, is_parallel<ConcurrencyTag>()));
    for (unsigned int k = 0; k < s.passes; ++k) smooth_positions<ConcurrencyTag>(cloud, s, levels);
    refit_estimated_normals<ConcurrencyTag>(cloud, s, normal_radius, levels, normal_radius_of_level);
  }
  return noise;
}

/*
  The feature points of the widened finest scale of a noisy cloud, moved to the extremum that the
  EPD fit of the clean scale (`narrow`: MLS h = rho within 3 rho, fits within 3 rho) finds from
  the cloud point nearest to each. The widened scale decides *whether* there is a feature (at 3 rho
  the noise makes false peaks: precision 0.28 on the noisy sine), the clean scale *where*: the
  widened fits shift the extremum of an asymmetric profile away from the stronger side (the feet
  of the quality benchmark's curved ridge: 0.6 rho outward at 0.2 rho of noise, of which 0.3 rho
  comes from the smoothing alone). Only the position changes, across the line, and only where the
  narrow fit finds a peak of the same type within `max_shift` across (tau: the paper's bound on the
  distance from a feature point to its extremum); its significance is not asked, the widened scale
  answered that question. The noise of the narrow fits is averaged out along the line: each point
  moves by the mean shift of the points of its line within `mean_radius` (5 rho: about ten points
  on each side), which keeps a bias, shared along the line, and cancels the scatter (a shift per
  point, not averaged, gives the noisy sine of test_detect_ridge_valley_points a coverage of 0.896
  against 0.926 without the narrow location; averaged within 3 / 5 rho: 0.904 / 0.909).
  Why: the widened fit leaves the feet of a curved ridge outward by about half a rho and scatters
  them as much; with the narrow location the quality benchmark's noisy curved ridge and two ridges
  gain 0.005-0.06 in F1 (estimated normals, seeds 1-3) and the sine and box keep theirs within 0.007.
*/
template <typename ConcurrencyTag>
void refine_noisy_positions(const Point_cloud& cloud, const Mls_settings& narrow_mls, const Epd_settings& narrow,
                            double max_shift, double mean_radius, std::vector<Scaled_feature>& features)
{
  const double rho = narrow.spacing;
  std::vector<std::size_t> centre(features.size()), idx;
  std::vector<char> needed(cloud.size(), 0);
  for (std::size_t f = 0; f < features.size(); ++f) {
    if (features[f].spacing > 1.5 * rho) { centre[f] = cloud.size(); continue; }  // a coarser scale's
    cloud.query->k_nearest(features[f].epd.position, 1, idx);
    centre[f] = idx.empty() ? cloud.size() : idx[0];
    if (centre[f] == cloud.size()) continue;
    needed[centre[f]] = 1;
    cloud.query->neighborhood(cloud.points[centre[f]], narrow.radius, narrow.min_points, idx);
    for (std::size_t j : idx) needed[j] = 1;
  }
  std::vector<std::size_t> points;
  for (std::size_t j = 0; j < cloud.size(); ++j)
    if (needed[j]) points.push_back(j);
  std::vector<Point_curvature> curvatures(cloud.size());  // only those of `points` are computed
  CGAL::for_each<ConcurrencyTag>(CGAL::make_counting_range<std::size_t>(0, points.size()), [&](std::size_t k) -> bool {
    thread_local Curvature_buffers buffers;
    curvatures[points[k]] = mls_curvature_at(cloud, points[k], narrow_mls, buffers);
    return true;
  });
  Epd_settings locate = narrow;  // every significance test passed: only the extremum is asked for
  locate.min_contrast = locate.min_curvature_t = locate.min_bending_t = locate.min_curvature = 0.;
  locate.min_noise_bending_t = 0.;
  // the shift across the line of each point (along it or along the normal the narrow fit knows no
  // better, and its noisier directions could bunch the points up along the line)
  const double none = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> shift(features.size(), none);
  CGAL::for_each<ConcurrencyTag>(CGAL::make_counting_range<std::size_t>(0, features.size()), [&](std::size_t f) -> bool {
    if (centre[f] == cloud.size()) return true;
    thread_local Epd_buffers buffers;
    const Epd_point e = epd_at(cloud, curvatures, centre[f], locate, buffers);
    const Epd_point& old = features[f].epd;
    if (e.status != Epd_point::PEAK || e.type != old.type) return true;
    const double d = (e.position - old.position) * CGAL::cross_product(old.normal, old.tangent);
    if (std::abs(d) <= max_shift) shift[f] = d;
    return true;
  });
  // a bias is shared along the line, the noise of the narrow fits is not: each point moves by the
  // mean shift of the points of its line within `mean_radius` (same type, tangent within 30 degrees)
  if (features.empty()) return;
  std::vector<Dpoint> positions(features.size());
  std::vector<Dvector> across(features.size());
  for (std::size_t f = 0; f < features.size(); ++f) {
    positions[f] = features[f].epd.position;
    across[f] = CGAL::cross_product(features[f].epd.normal, features[f].epd.tangent);
  }
  const Neighbor_query near(positions);
  for (std::size_t f = 0; f < features.size(); ++f) {
    if (std::isnan(shift[f])) continue;
    near.in_radius(positions[f], mean_radius, idx);
    double sum = 0.;
    std::size_t count = 0;
    for (std::size_t g : idx) {
      if (std::isnan(shift[g]) || !on_one_line(features[g].epd, features[f].epd)) continue;
      sum += (across[g] * across[f] < 0. ? -shift[g] : shift[g]);  // in this point's across direction
      ++count;
    }
    features[f].epd.position = positions[f] + (sum / double(count)) * across[f];
  }
}

/*
  The strong peaks of the narrow scale of a noisy cloud (MLS h = rho within 3 rho, EPD fits within 3
  rho, every acceptance rule of the noisy finest scale): its PEAKs within `threshold` of their
  extremum whose mean curvature there is at least `min_strength` / rho, in the order of the points.
  The widened finest scale smears a feature narrower than its radius (7 rho at 0.2 rho of noise) and
  one that lies closer than that to another: on CGAL's joint blurred by sigma = rho (area-uniform
  random samples, 0.2 rho of noise), 39 % of the points within rho / 2 of its circular crests were
  BORDER at 7 rho (the fit reaches down the bore) and the extremum of the others lay 1.3 rho away
  (median), so that 0.54 of the crests were found. Such features are strong at the narrow scale:
  |H| = 1 / (2 R) for a crest of radius R, so |H| rho >= 0.1 takes the crests of radius up to 5 rho,
  those that the widened fits smear. The noise makes weaker narrow peaks: on the quality benchmark's
  noisy sine (0.2 rho, estimated normals) 216 of them reached 0.05 / rho and none 0.1 / rho. The
  pass costs 7-18 % of the detection time of a noisy cloud (benchmarks README, blurred CAD meshes).
  Runs over the points in blocks, each collecting its own, so that the order does not depend on the
  threads; false when the callback interrupted it.
*/
template <typename ConcurrencyTag>
bool strong_narrow_peaks(const Point_cloud& cloud, const Mls_settings& narrow_mls, const Epd_settings& narrow,
                         const std::vector<unsigned char>& levels, double threshold, double min_strength,
                         Progress& progress, std::vector<Scaled_feature>& out)
{
  out.clear();
  std::vector<Point_curvature> curvatures;
  if (!compute_mls_curvatures<ConcurrencyTag>(cloud, narrow_mls, curvatures, progress)) return false;
  constexpr std::size_t block = 1024;
  const std::size_t n = cloud.size(), blocks = (n + block - 1) / block;
  std::vector<std::vector<Scaled_feature> > found(blocks);
  CGAL::for_each<ConcurrencyTag>(CGAL::make_counting_range<std::size_t>(0, blocks), [&](std::size_t b) -> bool {
    thread_local Epd_buffers buffers;
    for (std::size_t i = b * block; i < (std::min)(n, (b + 1) * block); ++i) {
      if (undersampled(levels, i, 0)) continue;
      const Epd_point e = epd_at(cloud, curvatures, i, narrow, buffers);
      if (e.status == Epd_point::PEAK && e.epd < threshold && e.strength * narrow.spacing >= min_strength)
        found[b].push_back(Scaled_feature{e, i, narrow.spacing, false});
      if (!progress.step()) return false;
    }
    return true;
  });
  if (progress.interrupted()) return false;
  for (const std::vector<Scaled_feature>& f : found) out.insert(out.end(), f.begin(), f.end());
  return true;
}

/// appends to `features` each of `strong` with no feature point of its type within `spacing`
inline void add_unmatched_features(const std::vector<Scaled_feature>& strong, double spacing,
                                   std::vector<Scaled_feature>& features)
{
  std::vector<Dpoint> positions;
  for (const Scaled_feature& f : features) positions.push_back(f.epd.position);
  const std::size_t had = features.size();
  std::unique_ptr<Neighbor_query> query(positions.empty() ? nullptr : new Neighbor_query(positions));
  std::vector<std::size_t> near;
  for (const Scaled_feature& s : strong) {
    bool matched = false;
    if (query) {
      query->in_radius(s.epd.position, spacing, near);
      for (std::size_t j : near)
        if (j < had && features[j].epd.type == s.epd.type) { matched = true; break; }
    }
    if (!matched) features.push_back(s);
  }
}

/*
  refine_noisy_positions() for the feature points of the sparser regions (Density_levels.h): those
  of a level-L region found at scale L, the region's finest, are located by the narrow fits of that
  scale's subsample (which holds every point of the region), every length multiplied by the scale's
  factor. Without it they keep the place of the widened fit, which costs the sparse half of the
  quality benchmark's noisy density4 cases 0.002-0.14 in F1 (box and sine, both normals, seeds 1, 2).
*/
template <typename ConcurrencyTag>
void refine_sparser_regions(const std::vector<std::unique_ptr<Scale_level> >& levels, const std::vector<Scale_result>& scales,
                            const std::vector<unsigned char>& density_level, const Mls_settings& narrow_mls,
                            const Epd_settings& narrow, double max_shift, double mean_radius,
                            std::vector<Scaled_feature>& features)
{
  for (std::size_t L = 1; L < scales.size() && L <= levels.size(); ++L) {
    const double spacing = scales[L].settings.spacing, factor = spacing / scales[0].settings.spacing;
    std::vector<std::size_t> which;
    std::vector<Scaled_feature> subset;
    for (std::size_t f = 0; f < features.size(); ++f)
      if (density_level[features[f].source] == L && features[f].spacing == spacing) {
        which.push_back(f);
        subset.push_back(features[f]);
      }
    if (subset.empty()) continue;
    refine_noisy_positions<ConcurrencyTag>(levels[L - 1]->cloud, scaled(narrow_mls, factor), scaled(narrow, factor),
                                           factor * max_shift, factor * mean_radius, subset);
    for (std::size_t k = 0; k < which.size(); ++k) features[which[k]].epd.position = subset[k].epd.position;
  }
}

/*
  Dense noisy clouds, between the regimes of scale_agreement(): the finest scale kept finds the
  lines but places them badly, since at a fixed spacing the curvature profile across a broad feature
  flattens as the density grows (x_max = -b3 / (2 b0) with b0 small). The next scale, whose MLS
  curvatures average 4 times more points, places them far better: on the noisy sine (0.2 rho) at 20k,
  30k, 50k and 70k points its feature points lie within 0.04-0.14 of its spacing from the lines,
  those of the finest scale wobble by about one spacing (mean offsets of 0.5 over a third of a line).
  So each feature point of the finest kept scale whose own location is uncertain (standard error
  >= `min_se` spacing) takes the inverse-variance mean of its place across the line and that of the
  nearest feature point of the same type of the next scale (within 2 of that scale's spacings, at
  most `max_offset` spacings across); the coarser variance gets a floor of (`bias_floor` spacing)^2
  for what its residuals do not show (its wider window sees the neighbouring feature: the quality
  benchmark's two ridges 9 rho apart: F1 0.988 with the floor and bounds, 0.971 without).
  Why: on the noisy sine of `sine_ridge()` (analytic normals, precision within the spacing) the
  pooling gives a precision of 0.76-0.99 at 20k-70k points, against 0.63-0.97 without (from 100k on the
  finest scale is left out and nothing changes); the quality benchmark's noisy rows move by at most
  0.016. The bounds are the price of the two ridges: without them (any offset within 2 spacings,
  every point) the sine at 50k / 70k reaches 0.92 / 0.96 but the two ridges fall from 0.99 to 0.97.
*/
struct Pooling_settings
{
  double min_se = 0.1;      // in the spacing of the finest kept scale
  double max_offset = 1.5;  // in that spacing
  double bias_floor = 0.1;  // in that spacing
};

inline void pool_with_next_scale(const std::vector<Scale_result>& scales, std::size_t first,
                                 std::vector<Scaled_feature>& features, const Pooling_settings& s = Pooling_settings())
{
  if (first + 1 >= scales.size()) return;
  const Scale_result& fine = scales[first];
  const Scale_result& next = scales[first + 1];
  std::vector<Dpoint> positions;
  std::vector<const Epd_point*> partners;
  for (std::size_t j = 0; j < next.results.size(); ++j)
    if (next.is_feature(j)) {
      positions.push_back(next.results[j].position);
      partners.push_back(&next.results[j]);
    }
  if (positions.empty()) return;
  const Neighbor_query query(positions);
  const double spacing = fine.settings.spacing;
  const double floor2 = s.bias_floor * spacing * s.bias_floor * spacing;
  std::vector<std::size_t> near;
  for (Scaled_feature& f : features) {
    if (f.spacing != spacing || !(f.epd.location_se >= s.min_se * spacing)) continue;  // another scale's, or sure
    query.in_radius(f.epd.position, 2. * next.settings.spacing, near);
    const Epd_point* partner = nullptr;
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t k : near) {
      const double d2 = CGAL::squared_distance(positions[k], f.epd.position);
      if (partners[k]->type == f.epd.type && d2 < nearest) { nearest = d2; partner = partners[k]; }
    }
    if (!partner) continue;
    const Dvector across = CGAL::cross_product(f.epd.normal, f.epd.tangent);
    const double offset = (partner->position - f.epd.position) * across;
    if (!(std::abs(offset) <= s.max_offset * spacing)) continue;
    const double own = f.epd.location_se * f.epd.location_se;
    const double other = partner->location_se * partner->location_se + floor2;
    f.epd.position = f.epd.position + (offset * own / (own + other)) * across;
  }
}

/*
  The feature points of a noisy cloud, put back on its line and on its surface. Measured on a box
  with 3 rho fillets and 0.1 rho of noise: the points of one edge scatter about 0.25 rho across it,
  and sit 0.4 rho inside the surface (the smoothing and the 6 rho height fits of the noisy scale
  both cut the fillet), which split each edge into several overlapping lines. Hence, for each point:
  1. `passes` times, it moves by the mean offset *across its tangent* of the feature points of its
     type within `across_radius` times its scale's spacing whose tangent is within 30 degrees of
     its own: the band collapses to its middle, while the line keeps its length and the lines
     meeting at a corner do not mix;
  2. it is lifted along its normal onto the height quadric of the raw positions within
     `lift_radius` rho (the default radius of a clean cloud, whose height fits keep fillets).
*/
struct Settling_settings
{
  double across_radius = 1.5;  // in the spacing of the feature point's scale
  unsigned int passes = 2;
  double lift_radius = 3.;     // in rho
  double lift_width = 1.5;     // Gaussian width of the lift's weights, in rho
};

inline void settle_noisy_features(const Raw_positions& raw, double cloud_rho, std::vector<Scaled_feature>& features,
                                  const std::vector<unsigned char>& levels, const Settling_settings& s = Settling_settings())
{
  if (features.empty()) return;  // (a kd-tree over no point is not defined)
  std::vector<Dpoint> positions(features.size());
  std::vector<std::size_t> idx;
  for (unsigned int pass = 0; pass < s.passes; ++pass) {
    for (std::size_t i = 0; i < features.size(); ++i) positions[i] = features[i].epd.position;
    const Neighbor_query near(positions);
    for (std::size_t i = 0; i < features.size(); ++i) {
      Epd_point& e = features[i].epd;
      const Dvector& t = e.tangent;
      near.in_radius(positions[i], s.across_radius * features[i].spacing, idx);
      Dvector sum = CGAL::NULL_VECTOR;
      std::size_t count = 0;
      for (std::size_t j : idx) {
        if (!on_one_line(features[j].epd, e)) continue;
        const Dvector d = positions[j] - positions[i];
        sum = sum + (d - (d * t) * t);
        ++count;
      }
      if (count > 0) e.position = positions[i] + sum / double(count);
    }
  }
  for (Scaled_feature& f : features) {
    Epd_point& e = f.epd;
    // a point of a sparser region (Density_levels.h): the lift of a cloud sampled as its region
    const double rho = region_spacing(cloud_rho, levels, f.source);
    raw.query->neighborhood(e.position, s.lift_radius * rho, 12, idx);
    Eigen::Matrix<double, 6, 1> a;
    if (fit_height_quadric(raw.points, e.position, e.normal, idx, rho, s.lift_width, a, nullptr) &&
        std::abs(a(5)) < s.lift_radius)
      e.position = e.position + (a(5) * rho) * e.normal;
  }
}

} // namespace internal
} // namespace Ridge_valley_3
} // namespace CGAL

#endif // CGAL_RIDGE_VALLEY_3_INTERNAL_DETECTION_SMOOTHING_H
