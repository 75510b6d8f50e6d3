# The command-line program ridge_valley_3: every step and the whole pipeline on files, with pictures.
# (target rv3_tool: the name ridge_valley_3 is the library's; the program keeps it as file name)
find_package(PNG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)  # the JSON summary (Debian: nlohmann-json3-dev)
find_package(CLI11 REQUIRED)  # the command-line parsing (Debian: libcli11-dev, header-only)

add_executable(rv3_tool ridge_valley_3.cpp)
set_target_properties(rv3_tool PROPERTIES OUTPUT_NAME ridge_valley_3)
target_link_libraries(rv3_tool PRIVATE ridge_valley_3_programs rv3_samples PNG::PNG nlohmann_json::nlohmann_json
  CLI11::CLI11)
target_include_directories(rv3_tool PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(rv3_tool PRIVATE -Wall -Wextra -pedantic)
target_compile_definitions(rv3_tool PRIVATE RV3_VERSION="${PROJECT_VERSION}")
install(TARGETS rv3_tool RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(BUILD_TESTING)
  # bad input, exit codes, atomic outputs and a full run on the paper's sine surface
  add_test(NAME test_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test/test_cli.sh $<TARGET_FILE:rv3_tool>
    ${PROJECT_SOURCE_DIR}/examples/Ridge_valley_3/data/sine_surface.xyz ${CMAKE_CURRENT_BINARY_DIR}/test_cli_work)
  # the renderer has no CGAL code; the splat size asks the package's coverage radius: a small, fast executable
  add_executable(test_png_renderer test/test_png_renderer.cpp)
  target_link_libraries(test_png_renderer PRIVATE PNG::PNG ridge_valley_3_programs)  # with the sanitizer flags
  target_include_directories(test_png_renderer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_compile_features(test_png_renderer PRIVATE cxx_std_17)
  target_compile_options(test_png_renderer PRIVATE -Wall -Wextra -pedantic)
  add_test(NAME test_png_renderer COMMAND test_png_renderer WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  # the binary PLY reader and writer against CGAL's, and the files they leave to CGAL
  add_executable(test_binary_ply test/test_binary_ply.cpp)
  target_link_libraries(test_binary_ply PRIVATE ridge_valley_3_programs)  # CGAL, with the sanitizer flags
  target_include_directories(test_binary_ply PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_compile_features(test_binary_ply PRIVATE cxx_std_17)
  target_compile_options(test_binary_ply PRIVATE -Wall -Wextra -pedantic)
  add_test(NAME test_binary_ply COMMAND test_binary_ply)
endif()
