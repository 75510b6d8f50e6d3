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
