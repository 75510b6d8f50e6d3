# One executable per public header (CGAL code compiles slowly: few executables, many cases each).
set(RV3_TESTS test_estimate_mls_curvature test_parameters test_detect_ridge_valley_points test_extract_ridge_valley_lines test_enhance_features)
foreach(t ${RV3_TESTS})
  add_executable(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE ridge_valley_3_programs)
  target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_compile_options(${t} PRIVATE -Wall -Wextra -pedantic)
  target_compile_definitions(${t} PRIVATE RV3_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  add_test(NAME ${t} COMMAND ${t})
endforeach()

# The enhancement tests also run on fandisk of CGAL's data set, sampled and blurred by
# rv3_samples/blurred_mesh_sample.h, the detection's on elephant with and without holes, the
# curvature's normal orientation on part;
# scripts/fetch_cgal_data.sh (run by install_dependencies.sh) puts the meshes there. Without them the
# tests fail and say so.
set(RIDGE_VALLEY_3_CGAL_DATA_DIR "${PROJECT_SOURCE_DIR}/data/cgal" CACHE PATH
    "Directory of the meshes of CGAL's data set used by the tests (fandisk.off, elephant*.off; see scripts/fetch_cgal_data.sh)")
# The line tests and the density step of the detection's sample a rounded box at random with
# rv3_samples/random_rounded_box.h.
foreach(t test_enhance_features test_extract_ridge_valley_lines test_detect_ridge_valley_points test_estimate_mls_curvature)
  target_link_libraries(${t} PRIVATE rv3_samples)
endforeach()
foreach(t test_enhance_features test_detect_ridge_valley_points test_estimate_mls_curvature)
  target_compile_definitions(${t} PRIVATE RV3_CGAL_DATA_DIR="${RIDGE_VALLEY_3_CGAL_DATA_DIR}")
endforeach()
# The detection's case on blurred fandisk is the detection benchmark's (mesh_cases.h), scored as there
# (detection_quality.h): one truth and one scoring for both.
target_include_directories(test_detect_ridge_valley_points PRIVATE ${PROJECT_SOURCE_DIR}/benchmarks/Ridge_valley_3
                           ${PROJECT_SOURCE_DIR}/benchmarks/Ridge_valley_3/Quality)

# Negative compile tests of the concept RidgeValleyTraits_3 (compile_fail/not_a_model.cpp): case N
# calls a public function with a traits class that misses one requirement, and must fail to build
# with the message of internal/Input/Traits_check.h that names it. Not in the sanitizer build (the same
# compile-time checks).
if(NOT RIDGE_VALLEY_3_SANITIZE)
  set(rv3_missing_requirement_messages
    "has no nested type FT"
    "Point_3 must be constructible from three FT"
    "Vector_3 must have x\\(\\), y\\(\\) and z\\(\\)"
    "needs Point_3 \\+ Vector_3"
    "Vector_3 must have x\\(\\), y\\(\\) and z\\(\\)")
  set(case 0)
  foreach(message IN LISTS rv3_missing_requirement_messages)
    math(EXPR case "${case} + 1")
    add_executable(not_a_model_${case} EXCLUDE_FROM_ALL compile_fail/not_a_model.cpp)
    target_link_libraries(not_a_model_${case} PRIVATE ridge_valley_3_programs)
    target_compile_definitions(not_a_model_${case} PRIVATE RV3_CASE=${case})
    add_test(NAME not_a_model_${case} COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target not_a_model_${case})
    set_tests_properties(not_a_model_${case} PROPERTIES PASS_REGULAR_EXPRESSION "Ridge_valley_3: [^\n]*${message}")
  endforeach()
endif()

# The sanitizer build (scripts/run_sanitizer_tests.sh) also replays the fuzz targets' kept regression
# inputs and seed corpus (fuzz/), with a plain main() instead of libFuzzer: each bug the fuzzers found
# stays fixed, checked by AddressSanitizer + UndefinedBehaviorSanitizer, without clang.
if(RIDGE_VALLEY_3_SANITIZE)
  foreach(t read_point_cloud pipeline)
    add_executable(replay_fuzz_${t} fuzz/fuzz_${t}.cpp fuzz/replay_main.cpp)
    target_link_libraries(replay_fuzz_${t} PRIVATE ridge_valley_3_programs)
    target_include_directories(replay_fuzz_${t} PRIVATE ${PROJECT_SOURCE_DIR}/tools/Ridge_valley_3/include)
    set(dir ${CMAKE_CURRENT_SOURCE_DIR}/fuzz)
    add_test(NAME replay_fuzz_${t} COMMAND replay_fuzz_${t} ${dir}/regressions/${t} ${dir}/corpus/${t})
    # the reader's target writes each input to a temporary file; a huge allocation is a finding
    # (libFuzzer's -rss_limit_mb=2048 of scripts/run_fuzzers.sh)
    set_tests_properties(replay_fuzz_${t} PROPERTIES TIMEOUT 600
      ENVIRONMENT "TMPDIR=${CMAKE_CURRENT_BINARY_DIR};ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:hard_rss_limit_mb=2048:allocator_may_return_null=0")
  endforeach()
endif()

# A separate CGAL application consuming the installed package through find_package()
# (not part of the sanitizer build: it compiles a plain application).
if(NOT RIDGE_VALLEY_3_SANITIZE)
  add_test(NAME consumer_install
    COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
    -DGENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
endif()
