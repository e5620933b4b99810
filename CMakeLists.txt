cmake_minimum_required(VERSION 3.18)
project(landguide VERSION 0.1.0 LANGUAGES CXX)

# Options. The core is always built; Python bindings when scikit-build-core drives the build.
if(DEFINED SKBUILD)
  set(_landguide_python_default ON)
else()
  set(_landguide_python_default OFF)
endif()
option(LANDGUIDE_BUILD_PYTHON "Build the pybind11 module landguide._core" ${_landguide_python_default})
option(LANDGUIDE_BUILD_TESTS "Build the GoogleTest suite" OFF)
option(LANDGUIDE_BUILD_BENCHMARKS "Build the C++ benchmarks in benchmarks/" OFF)
option(LANDGUIDE_STRICT "Warnings are errors (-Wall -Wextra -Wpedantic -Wconversion -Wshadow ...)" OFF)
option(LANDGUIDE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LANDGUIDE_EMBEDDED "Build the core with -fno-exceptions -fno-rtti" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(LandguideFindEigen)

if(LANDGUIDE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(cpp)

if(LANDGUIDE_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(LANDGUIDE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests/cpp)
  # A companion program finds the installed core with find_package(landguide) and steps the law
  # (not under the sanitizers: the installed library would carry ASan's symbols into a plain build).
  if(NOT LANDGUIDE_SANITIZE)
  add_test(NAME install_and_build_example
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                   -DWORK_DIR=${CMAKE_BINARY_DIR}/install-check -DGENERATOR=${CMAKE_GENERATOR}
                   -P ${CMAKE_SOURCE_DIR}/tests/install/check_install.cmake)
  endif()
endif()

if(LANDGUIDE_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
