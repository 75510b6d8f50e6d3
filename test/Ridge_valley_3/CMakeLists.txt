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

# The enhancement tests also run on fandisk of CGAL's data set, sampled and blurred by the tools'
# header rv3_tool/blurred_mesh_sample.h; scripts/fetch_cgal_data.sh (run by install_dependencies.sh)
# puts the mesh there. Without it the test fails and says so.
set(RIDGE_VALLEY_3_CGAL_DATA_DIR "${PROJECT_SOURCE_DIR}/data/cgal" CACHE PATH
    "Directory of the meshes of CGAL's data set used by the tests (fandisk.off; see scripts/fetch_cgal_data.sh)")
target_include_directories(test_enhance_features PRIVATE ${PROJECT_SOURCE_DIR}/tools/Ridge_valley_3/include)
target_compile_definitions(test_enhance_features PRIVATE RV3_CGAL_DATA_DIR="${RIDGE_VALLEY_3_CGAL_DATA_DIR}")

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
