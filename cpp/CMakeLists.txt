# The guidance core: a static library, landguide::core. Knows nothing of Python, MAVLink or files.
include(GNUInstallDirs)
configure_file(include/landguide/version.hpp.in "${CMAKE_CURRENT_BINARY_DIR}/generated/landguide/version.hpp" @ONLY)

add_library(landguide_core STATIC
  src/result.cpp
  src/params.cpp
  src/law.cpp
  src/gain_selection.cpp
  src/guidance.cpp
  src/setpoint.cpp
  src/motion.cpp
  src/engagement.cpp
  src/simulator.cpp
  src/target_estimator.cpp
  src/final_approach.cpp
  src/finish.cpp
  src/xi_predictor.cpp
  src/landing_controller.cpp
  src/autopilot_model.cpp
  src/landing_sim.cpp
  src/sensors.cpp)
add_library(landguide::core ALIAS landguide_core)
set_target_properties(landguide_core PROPERTIES EXPORT_NAME core OUTPUT_NAME landguide)
target_include_directories(landguide_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(landguide_core PUBLIC Eigen3::Eigen)
target_compile_features(landguide_core PUBLIC cxx_std_17)

# Flags for landguide's own code (the core, its tests, its examples): the strict set when asked.
add_library(landguide_warnings INTERFACE)
target_compile_options(landguide_warnings INTERFACE -Wall -Wextra)
if(LANDGUIDE_STRICT)
  target_compile_options(landguide_warnings INTERFACE
    -Wpedantic -Wconversion -Wsign-conversion -Wshadow -Wdouble-promotion -Wold-style-cast -Werror)
endif()
target_link_libraries(landguide_core PRIVATE $<BUILD_INTERFACE:landguide_warnings>)
# The core never reads errno: without it GCC inlines sqrt and pairs sin/cos into sincos (results unchanged).
target_compile_options(landguide_core PRIVATE -fno-math-errno)
if(LANDGUIDE_EMBEDDED)
  target_compile_options(landguide_core PRIVATE -fno-exceptions -fno-rtti)
endif()

include(CMakePackageConfigHelpers)
install(TARGETS landguide_core EXPORT landguideTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)
install(DIRECTORY include/landguide DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev
  FILES_MATCHING PATTERN "*.hpp")
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/generated/landguide/version.hpp"
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/landguide COMPONENT dev)
install(EXPORT landguideTargets NAMESPACE landguide:: FILE landguideTargets.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/landguide COMPONENT dev)
configure_package_config_file(landguideConfig.cmake.in "${CMAKE_CURRENT_BINARY_DIR}/landguideConfig.cmake"
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/landguide)
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/landguideConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/landguideConfig.cmake"
  "${CMAKE_CURRENT_BINARY_DIR}/landguideConfigVersion.cmake"
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/landguide COMPONENT dev)
