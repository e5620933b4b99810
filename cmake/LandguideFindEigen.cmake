# Finds Eigen 3: a system package (Debian's libeigen3-dev) first, else PyPI's cmeel-eigen in the Python that
# runs the build (a build requirement in pyproject.toml), so `pip install .` needs nothing from apt.
find_package(Eigen3 3.3 CONFIG QUIET)
if(NOT Eigen3_FOUND)
  find_package(Python COMPONENTS Interpreter QUIET)
  if(Python_EXECUTABLE)
    execute_process(COMMAND "${Python_EXECUTABLE}" -m cmeel cmake
                    OUTPUT_VARIABLE _landguide_cmeel_prefix OUTPUT_STRIP_TRAILING_WHITESPACE
                    RESULT_VARIABLE _landguide_cmeel_rc ERROR_QUIET)
    if(_landguide_cmeel_rc EQUAL 0 AND _landguide_cmeel_prefix)
      list(APPEND CMAKE_PREFIX_PATH ${_landguide_cmeel_prefix})
    endif()
  endif()
  find_package(Eigen3 3.3 CONFIG REQUIRED)
endif()
message(STATUS "landguide: Eigen ${Eigen3_VERSION} from ${Eigen3_DIR}")
