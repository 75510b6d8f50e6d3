# Installs the package into a private prefix, then builds and runs a separate CGAL application
# that finds it with find_package(Ridge_valley_3): the way users consume the package.
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "command failed (${rc}): ${ARGN}\n${out}")
  endif()
endfunction()
run(${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/package -G ${GENERATOR}
    -DBUILD_TESTING=OFF -DRIDGE_VALLEY_3_BUILD_EXAMPLES=OFF -DRIDGE_VALLEY_3_BUILD_TOOLS=OFF -DCMAKE_INSTALL_PREFIX=${prefix})
run(${CMAKE_COMMAND} --install ${WORK_DIR}/package)
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/test/Ridge_valley_3/consumer/app -B ${WORK_DIR}/app -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/app)
run(${WORK_DIR}/app/consumer_app)
message(STATUS "consumer application built against the installed package and passed")
