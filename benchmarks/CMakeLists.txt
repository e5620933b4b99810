# landguide benchmarks: plain C++ (std::chrono::steady_clock), no dependency beyond the core.
# Built with -DLANDGUIDE_BUILD_BENCHMARKS=ON; run through benchmarks/run.sh. They measure and print; they never
# assert a time (they are not tests).
add_executable(bench_step bench_step.cpp)
target_link_libraries(bench_step PRIVATE landguide::core)
target_compile_features(bench_step PRIVATE cxx_std_17)
if(TARGET landguide_warnings)  # the project's flags (-Wall -Wextra; the strict set with LANDGUIDE_STRICT)
  target_link_libraries(bench_step PRIVATE landguide_warnings)
else()
  target_compile_options(bench_step PRIVATE -Wall -Wextra)
endif()

# Record how the benchmark (and the core, built with the same flags) was compiled, for the JSON it prints.
string(TOUPPER "${CMAKE_BUILD_TYPE}" _landguide_bench_bt)
set(_landguide_bench_flags "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_landguide_bench_bt}}")
string(STRIP "${_landguide_bench_flags}" _landguide_bench_flags)
target_compile_definitions(bench_step PRIVATE
  "LANDGUIDE_BENCH_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\""
  "LANDGUIDE_BENCH_CXX_FLAGS=\"${_landguide_bench_flags}\""
  "LANDGUIDE_BENCH_COMPILER=\"${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}\"")
