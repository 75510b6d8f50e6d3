// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The baselines of the detection quality benchmark, in their own translation unit
// (detection_quality_baselines.cpp) so that a change of the package's headers does not recompile them:
// curvature thresholding with CGAL::Monge_via_jet_fitting, CGAL's VCM sharp-edge test and CGAL's Ridges_3.

#ifndef RIDGE_VALLEY_3_DETECTION_QUALITY_BASELINES_H
#define RIDGE_VALLEY_3_DETECTION_QUALITY_BASELINES_H

#include "detection_quality.h"

#include <cstddef>
#include <string>
#include <vector>

namespace quality {

struct Baseline_options
{
  std::vector<std::size_t> jet_k = {40, 120};   // neighbourhood sizes of the Monge jet fits
  std::vector<double> thresholds = {0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.95};  // x the 99th percentile of |k| (outside the border band)
  double vcm_offset = 3., vcm_convolution = 3.;  // VCM radii, in rho
  std::vector<double> vcm_thresholds = {0.3, 0.5, 0.7, 0.9};  // x the 99th percentile of the VCM ratio (and 0.16 absolute)
  std::vector<double> ridge_strengths = {0., 2., 5., 10., 20.};  // Ridges_3 line strength / (rho x 99th percentile of |k|)
  bool jet = true, vcm = true, ridges = true;
};

/// Runs every enabled baseline on `cloud` (a clean or noisy version of `c`), prints and returns one row per threshold.
std::vector<Row> run_baselines(const Case& c, const Cloud& cloud, const Baseline_options& opt);

} // namespace quality

#endif // RIDGE_VALLEY_3_DETECTION_QUALITY_BASELINES_H
