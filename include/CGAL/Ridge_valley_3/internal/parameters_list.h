// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The package's own named parameters, one line each: (tag type, tag value, function name).
// Included several times by <CGAL/Ridge_valley_3/parameters.h> with different definitions
// of CGAL_RV3_add_named_parameter; no include guard on purpose.

// estimate_mls_curvature()
CGAL_RV3_add_named_parameter(normal_radius_t, normal_radius, normal_radius)
CGAL_RV3_add_named_parameter(gaussian_width_t, gaussian_width, gaussian_width)
CGAL_RV3_add_named_parameter(average_spacing_t, average_spacing, average_spacing)
CGAL_RV3_add_named_parameter(fit_status_t, fit_status, fit_status_map)
CGAL_RV3_add_named_parameter(curvature_estimator_t, curvature_estimator, curvature_estimator)
CGAL_RV3_add_named_parameter(prepared_cloud_t, prepared_cloud, prepared_cloud)

// detect_ridge_valley_points()
CGAL_RV3_add_named_parameter(epd_threshold_t, epd_threshold, epd_threshold)
CGAL_RV3_add_named_parameter(neighbor_screening_t, neighbor_screening, neighbor_screening)
CGAL_RV3_add_named_parameter(number_of_scales_t, number_of_scales, number_of_scales)
CGAL_RV3_add_named_parameter(curvature_t, curvature, curvature_map)
CGAL_RV3_add_named_parameter(epd_t, epd, epd_map)
CGAL_RV3_add_named_parameter(detection_criterion_t, detection_criterion, detection_criterion)

// enhance_features()
CGAL_RV3_add_named_parameter(enhancement_mode_t, enhancement_mode, enhancement_mode)
CGAL_RV3_add_named_parameter(enhancement_amplitude_t, enhancement_amplitude, enhancement_amplitude)
CGAL_RV3_add_named_parameter(position_weight_t, position_weight, position_weight)
CGAL_RV3_add_named_parameter(enhance_radius_t, enhance_radius, enhance_radius)
CGAL_RV3_add_named_parameter(maintain_radius_t, maintain_radius, maintain_radius)
CGAL_RV3_add_named_parameter(adaptive_regions_t, adaptive_regions, adaptive_regions)
CGAL_RV3_add_named_parameter(enhancement_parameterization_t, enhancement_parameterization, enhancement_parameterization)
CGAL_RV3_add_named_parameter(rotation_optimization_t, rotation_optimization, rotation_optimization)

// augment_point_set()
CGAL_RV3_add_named_parameter(twofold_normals_t, twofold_normals, twofold_normals)

// extract_ridge_valley_lines()
CGAL_RV3_add_named_parameter(maximum_link_length_t, maximum_link_length, maximum_link_length)
CGAL_RV3_add_named_parameter(minimum_spur_length_t, minimum_spur_length, minimum_spur_length)
CGAL_RV3_add_named_parameter(minimum_line_length_t, minimum_line_length, minimum_line_length)
CGAL_RV3_add_named_parameter(merge_distance_t, merge_distance, merge_distance)
CGAL_RV3_add_named_parameter(minimum_line_crease_angle_t, minimum_line_crease_angle, minimum_line_crease_angle)
CGAL_RV3_add_named_parameter(minimum_line_contrast_t, minimum_line_contrast, minimum_line_contrast)

// segment_by_feature_lines()
CGAL_RV3_add_named_parameter(barrier_width_t, barrier_width, barrier_width)
CGAL_RV3_add_named_parameter(gap_closing_length_t, gap_closing_length, gap_closing_length)
CGAL_RV3_add_named_parameter(minimum_patch_size_t, minimum_patch_size, minimum_patch_size)
CGAL_RV3_add_named_parameter(minimum_crease_angle_t, minimum_crease_angle, minimum_crease_angle)
