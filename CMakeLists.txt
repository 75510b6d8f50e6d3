cmake_minimum_required(VERSION 3.14...3.27)
project(Ridge_valley_3 VERSION 0.1.0 LANGUAGES CXX)

# before find_package(CGAL): CGAL declares BUILD_TESTING OFF otherwise
include(CTest)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

option(RIDGE_VALLEY_3_BUILD_EXAMPLES "Build the examples (run by ctest)" ON)
option(RIDGE_VALLEY_3_BUILD_TOOLS "Build the command-line program ridge_valley_3 (needs libpng, nlohmann-json, CLI11)" ON)
option(RIDGE_VALLEY_3_BUILD_BENCHMARKS "Build the benchmarks (never run by ctest)" OFF)
option(RIDGE_VALLEY_3_BUILD_DOC "Add the doc target (needs Doxygen)" OFF)
option(RIDGE_VALLEY_3_SANITIZE "Build tests and examples with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 QUIET)
include(CGAL_Eigen3_support)
find_package(TBB QUIET)
include(CGAL_TBB_support)

add_library(ridge_valley_3 INTERFACE)
add_library(Ridge_valley_3::Ridge_valley_3 ALIAS ridge_valley_3)
set_target_properties(ridge_valley_3 PROPERTIES EXPORT_NAME Ridge_valley_3)
target_include_directories(ridge_valley_3 INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ridge_valley_3 INTERFACE CGAL::CGAL)
target_compile_features(ridge_valley_3 INTERFACE cxx_std_17)

# What tests, examples and benchmarks link: the package plus the support targets found.
add_library(ridge_valley_3_programs INTERFACE)
target_link_libraries(ridge_valley_3_programs INTERFACE Ridge_valley_3::Ridge_valley_3)
if(TARGET CGAL::Eigen3_support)
  target_link_libraries(ridge_valley_3_programs INTERFACE CGAL::Eigen3_support)
else()
  message(FATAL_ERROR "Ridge_valley_3 requires Eigen 3.3 (Debian: libeigen3-dev)")
endif()
if(TARGET CGAL::TBB_support)
  target_link_libraries(ridge_valley_3_programs INTERFACE CGAL::TBB_support)
else()
  message(STATUS "NOTICE: TBB not found, parallel runs are disabled")
endif()

# Samplers of surfaces with a known ground truth (random, scan-line and blurred CAD samples, in
# test/Ridge_valley_3/samples/rv3_samples/), shared by the tests, the benchmarks and the program's
# `sample` step. Not part of the package.
add_library(rv3_samples INTERFACE)
target_include_directories(rv3_samples INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/test/Ridge_valley_3/samples)

if(RIDGE_VALLEY_3_SANITIZE)
  set(rv3_sanitize_flags -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_compile_options(ridge_valley_3_programs INTERFACE ${rv3_sanitize_flags})
  target_link_options(ridge_valley_3_programs INTERFACE ${rv3_sanitize_flags})
endif()

if(BUILD_TESTING)
  add_subdirectory(test/Ridge_valley_3)
endif()
if(RIDGE_VALLEY_3_BUILD_EXAMPLES)
  add_subdirectory(examples/Ridge_valley_3)
endif()
if(RIDGE_VALLEY_3_BUILD_TOOLS)
  add_subdirectory(tools/Ridge_valley_3)
endif()
if(RIDGE_VALLEY_3_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks/Ridge_valley_3)
endif()
if(RIDGE_VALLEY_3_BUILD_DOC)
  add_subdirectory(doc/Ridge_valley_3)
endif()

# Installation: headers, an exported target and a package config for find_package(Ridge_valley_3).
install(TARGETS ridge_valley_3 EXPORT Ridge_valley_3Targets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(RV3_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/cmake/Ridge_valley_3)
install(EXPORT Ridge_valley_3Targets NAMESPACE Ridge_valley_3:: DESTINATION ${RV3_CMAKE_DIR})
configure_package_config_file(cmake/Ridge_valley_3Config.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/Ridge_valley_3Config.cmake INSTALL_DESTINATION ${RV3_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/Ridge_valley_3ConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/Ridge_valley_3Config.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/Ridge_valley_3ConfigVersion.cmake
        DESTINATION ${RV3_CMAKE_DIR})
