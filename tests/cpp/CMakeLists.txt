# The GoogleTest suite of the guidance core. Parity vectors in data/ come from generate_vectors.py (the reference).
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(landguide_tests
  test_vectors.cpp
  test_law.cpp
  test_validation.cpp
  test_guidance.cpp
  test_simulator.cpp
  test_target_estimator.cpp
  test_final_approach.cpp
  test_landing_controller.cpp
  test_landing_sim.cpp
  test_sensors.cpp)
target_link_libraries(landguide_tests PRIVATE landguide::core GTest::gtest_main landguide_warnings)
target_compile_definitions(landguide_tests PRIVATE LANDGUIDE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(landguide_tests DISCOVERY_MODE PRE_TEST)

# Its own executable: it replaces the global operator new/delete to count allocations.
add_executable(landguide_no_alloc_tests test_no_alloc.cpp)
target_link_libraries(landguide_no_alloc_tests PRIVATE landguide::core GTest::gtest_main landguide_warnings)
gtest_discover_tests(landguide_no_alloc_tests DISCOVERY_MODE PRE_TEST)
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  # Also count the C allocators called from the core's own objects (Eigen's heap is malloc, not operator new).
  target_link_options(landguide_no_alloc_tests PRIVATE -Wl,--wrap=malloc -Wl,--wrap=calloc -Wl,--wrap=realloc
                      -Wl,--wrap=aligned_alloc -Wl,--wrap=posix_memalign)
  target_compile_definitions(landguide_no_alloc_tests PRIVATE LANDGUIDE_TEST_WRAP_MALLOC)
endif()
