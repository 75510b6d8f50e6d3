# The `doc` target: Doxygen documentation of Ridge_valley_3 (HTML in <build>/doc/Ridge_valley_3/html).
# Added by the top-level CMakeLists.txt when RIDGE_VALLEY_3_BUILD_DOC is ON (scripts/run_tests.sh builds
# it). Every Doxygen warning fails the target (WARN_AS_ERROR in Doxyfile.in), and so does a manual whose
# formulas would need the network (check_formulas.cmake).
find_package(Doxygen OPTIONAL_COMPONENTS dot)

if(NOT DOXYGEN_FOUND)
  message(FATAL_ERROR "RIDGE_VALLEY_3_BUILD_DOC needs Doxygen (Debian: doxygen)")
endif()

set(RV3_SOURCE_DIR ${PROJECT_SOURCE_DIR})
set(RV3_DOC_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(RV3_DOC_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
set(RV3_INCLUDE_DIR ${PROJECT_SOURCE_DIR}/include)
set(RV3_EXAMPLE_DIR ${PROJECT_SOURCE_DIR}/examples)

# Class diagrams need Graphviz' dot; without it Doxygen draws none.
if(TARGET Doxygen::dot)
  set(RV3_HAVE_DOT YES)
  get_filename_component(RV3_DOT_PATH "${DOXYGEN_DOT_EXECUTABLE}" DIRECTORY)
else()
  set(RV3_HAVE_DOT NO)
  set(RV3_DOT_PATH "")
  message(STATUS "NOTICE: Graphviz dot not found, the documentation has no class diagrams")
endif()

# Formulas are rendered by MathJax 2 in the browser, from the local copy of Debian's libjs-mathjax.
# RIDGE_VALLEY_3_MATHJAX_RELPATH may name another copy (a URL: the manual then needs the network).
find_file(RV3_LOCAL_MATHJAX MathJax.js
  PATHS /usr/share/javascript/mathjax /usr/share/mathjax
  NO_DEFAULT_PATH)
set(RV3_MATHJAX_DEFAULT "")
if(RV3_LOCAL_MATHJAX)
  get_filename_component(RV3_MATHJAX_DEFAULT "${RV3_LOCAL_MATHJAX}" DIRECTORY)
  set(RV3_MATHJAX_DEFAULT "file://${RV3_MATHJAX_DEFAULT}")
endif()
set(RIDGE_VALLEY_3_MATHJAX_RELPATH "${RV3_MATHJAX_DEFAULT}" CACHE STRING
  "Location of MathJax 2 (the folder of MathJax.js) used by the HTML documentation")
set(RV3_MATHJAX_RELPATH "${RIDGE_VALLEY_3_MATHJAX_RELPATH}")
if(RV3_MATHJAX_RELPATH STREQUAL "")
  message(FATAL_ERROR "RIDGE_VALLEY_3_BUILD_DOC: no local MathJax 2 (Debian: libjs-mathjax), so the manual's "
                      "formulas would not render; install it or set RIDGE_VALLEY_3_MATHJAX_RELPATH")
endif()

configure_file(${CMAKE_CURRENT_SOURCE_DIR}/Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile @ONLY)

add_custom_target(doc
  COMMAND ${CMAKE_COMMAND} -E remove_directory ${CMAKE_CURRENT_BINARY_DIR}/html
  COMMAND Doxygen::doxygen ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
  COMMAND ${CMAKE_COMMAND} -DHTML_DIR=${CMAKE_CURRENT_BINARY_DIR}/html -P ${CMAKE_CURRENT_SOURCE_DIR}/check_formulas.cmake
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  COMMENT "Building the Ridge_valley_3 documentation (Doxygen warnings are errors)"
  VERBATIM)
