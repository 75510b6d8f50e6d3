# Each example is built and run by ctest on its small default input.
set(RV3_EXAMPLES estimate_mls_curvature_example detect_ridge_valley_points_example
                 extract_ridge_valley_lines_example augment_point_set_example enhance_features_example
                 segment_by_feature_lines_example)
foreach(e ${RV3_EXAMPLES})
  add_executable(${e} ${e}.cpp)
  target_link_libraries(${e} PRIVATE ridge_valley_3_programs)
  target_compile_definitions(${e} PRIVATE RV3_EXAMPLE_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  if(BUILD_TESTING)
    add_test(NAME example_${e} COMMAND ${e} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  endif()
endforeach()
