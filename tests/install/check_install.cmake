# CTest: installs the built core into a scratch prefix, builds examples/companion against it with
# find_package(landguide), runs it and expects a touchdown. Run by ctest (see the top-level CMakeLists.txt).
foreach(var BUILD_DIR SOURCE_DIR WORK_DIR GENERATOR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "check_install.cmake needs -D${var}=...")
  endif()
endforeach()

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE "${WORK_DIR}")
run("cmake --install" "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${WORK_DIR}/prefix" --component dev)
run("configure the example" "${CMAKE_COMMAND}" -S "${SOURCE_DIR}/examples/companion" -B "${WORK_DIR}/build"
    -G "${GENERATOR}" "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix")
run("build the example" "${CMAKE_COMMAND}" --build "${WORK_DIR}/build")
run("run the example" "${WORK_DIR}/build/companion")
if(NOT last_output MATCHES "touchdown at t=")
  message(FATAL_ERROR "the example did not report a touchdown:\n${last_output}")
endif()
message(STATUS "installed package found, example built and landed")
