# The command-line program ridge_valley_3: every step and the whole pipeline on files, with pictures.
# (target rv3_tool: the name ridge_valley_3 is the library's; the program keeps it as file name)
find_package(PNG REQUIRED)

add_executable(rv3_tool ridge_valley_3.cpp)
set_target_properties(rv3_tool PROPERTIES OUTPUT_NAME ridge_valley_3)
target_link_libraries(rv3_tool PRIVATE ridge_valley_3_programs PNG::PNG)
target_include_directories(rv3_tool PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(rv3_tool PRIVATE -Wall -Wextra -pedantic)
target_compile_definitions(rv3_tool PRIVATE RV3_VERSION="${PROJECT_VERSION}")
install(TARGETS rv3_tool RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
