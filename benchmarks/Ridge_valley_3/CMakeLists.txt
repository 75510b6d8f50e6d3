# Benchmarks: built only with -DRIDGE_VALLEY_3_BUILD_BENCHMARKS=ON, never registered as tests.
set(RIDGE_VALLEY_3_CGAL_DATA_DIR "${PROJECT_SOURCE_DIR}/data/cgal" CACHE PATH
    "Directory of the meshes of CGAL's data set used by the tests (fandisk.off; see scripts/fetch_cgal_data.sh)")
# One executable (performance and, with --quality, accuracy): CGAL code compiles slowly.
add_executable(bench_estimate_mls_curvature bench_estimate_mls_curvature.cpp)
target_link_libraries(bench_estimate_mls_curvature PRIVATE ridge_valley_3_programs)
target_include_directories(bench_estimate_mls_curvature PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# -O2 rather than CMake's Release -O3: what the measured numbers were taken with, and a shorter compile
target_compile_options(bench_estimate_mls_curvature PRIVATE -Wall -Wextra $<$<CONFIG:Release>:-O2>)

# Detection and lines against jet normals (run_detect_benchmarks.sh)
add_executable(bench_detect_ridge_valley_points bench_detect_ridge_valley_points.cpp)
target_link_libraries(bench_detect_ridge_valley_points PRIVATE ridge_valley_3_programs)
target_include_directories(bench_detect_ridge_valley_points PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(bench_detect_ridge_valley_points PRIVATE -Wall -Wextra $<$<CONFIG:Release>:-O2>)

# Detection quality against thresholding, VCM and Ridges_3 (Quality/run_detection_quality.sh); the
# baselines are a second translation unit, not recompiled when the package's headers change
add_executable(bench_detection_quality Quality/bench_detection_quality.cpp Quality/detection_quality_baselines.cpp)
target_link_libraries(bench_detection_quality PRIVATE ridge_valley_3_programs)
target_include_directories(bench_detection_quality PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/Quality)
target_link_libraries(bench_detection_quality PRIVATE rv3_samples)
target_compile_options(bench_detection_quality PRIVATE -Wall -Wextra $<$<CONFIG:Release>:-O2>)
target_compile_definitions(bench_detection_quality PRIVATE RV3_CGAL_DATA_DIR="${RIDGE_VALLEY_3_CGAL_DATA_DIR}")

# Enhancement (SHARPEN, CAD) on a rounded box against one bilateral_smooth_point_set() iteration
add_executable(bench_enhance_features bench_enhance_features.cpp)
target_link_libraries(bench_enhance_features PRIVATE ridge_valley_3_programs)
target_include_directories(bench_enhance_features PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(bench_enhance_features PRIVATE -Wall -Wextra $<$<CONFIG:Release>:-O2>)

# Enhancement quality: the three modes against bilateral_smooth_point_set() and
# edge_aware_upsample_point_set() on the rounded box and blurred fandisk (Quality/run_enhancement_quality.sh)
add_executable(bench_enhancement_quality Quality/bench_enhancement_quality.cpp)
target_link_libraries(bench_enhancement_quality PRIVATE ridge_valley_3_programs)
target_include_directories(bench_enhancement_quality PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bench_enhancement_quality PRIVATE rv3_samples)
target_compile_definitions(bench_enhancement_quality PRIVATE RV3_CGAL_DATA_DIR="${RIDGE_VALLEY_3_CGAL_DATA_DIR}")
target_compile_options(bench_enhancement_quality PRIVATE -Wall -Wextra $<$<CONFIG:Release>:-O2>)

# Segmentation by feature lines on blurred CAD parts against sharp_edges_segmentation() of the mesh
add_executable(bench_segmentation_quality Quality/bench_segmentation_quality.cpp)
target_link_libraries(bench_segmentation_quality PRIVATE ridge_valley_3_programs rv3_samples)
target_compile_definitions(bench_segmentation_quality PRIVATE RV3_CGAL_DATA_DIR="${RIDGE_VALLEY_3_CGAL_DATA_DIR}")
target_compile_options(bench_segmentation_quality PRIVATE -Wall -Wextra $<$<CONFIG:Release>:-O2>)

# Line significance: the rule's kept lines against hand-labelled lines (kitten) and CAD crest lines
add_executable(bench_line_significance Quality/bench_line_significance.cpp)
target_link_libraries(bench_line_significance PRIVATE ridge_valley_3_programs rv3_samples)
target_include_directories(bench_line_significance PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/Quality)
target_compile_definitions(bench_line_significance PRIVATE RV3_CGAL_DATA_DIR="${RIDGE_VALLEY_3_CGAL_DATA_DIR}"
                           RV3_LINE_LABELS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/Quality/line_labels")
target_compile_options(bench_line_significance PRIVATE -Wall -Wextra $<$<CONFIG:Release>:-O2>)

# Curvature, detection and enhancement on one cloud, each preparing it and sharing one prepared cloud
add_executable(bench_prepared_cloud bench_prepared_cloud.cpp)
target_link_libraries(bench_prepared_cloud PRIVATE ridge_valley_3_programs rv3_samples)
target_compile_options(bench_prepared_cloud PRIVATE -Wall -Wextra $<$<CONFIG:Release>:-O2>)

# The paper's experiments (Paper/make_paper_figures.sh): analytic surfaces, measures against their truth and
# pictures of point subsets, drawn with the program's renderer (needs libpng, as the program does)
find_package(PNG QUIET)
if(PNG_FOUND)
  add_executable(paper_figure_data Paper/paper_figure_data.cpp)
  target_link_libraries(paper_figure_data PRIVATE ridge_valley_3_programs PNG::PNG)
  target_include_directories(paper_figure_data PRIVATE ${PROJECT_SOURCE_DIR}/tools/Ridge_valley_3/include)
  target_compile_options(paper_figure_data PRIVATE -Wall -Wextra $<$<CONFIG:Release>:-O2>)
else()
  message(STATUS "NOTICE: paper_figure_data requires libpng and will not be compiled.")
endif()
# Fig. 10: the library's pipeline with noisy node normals, with and without rotation optimisation
add_executable(paper_node_normals Paper/paper_node_normals.cpp)
target_link_libraries(paper_node_normals PRIVATE ridge_valley_3_programs)
target_compile_options(paper_node_normals PRIVATE -Wall -Wextra $<$<CONFIG:Release>:-O2>)
