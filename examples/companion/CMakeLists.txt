# A companion-computer program that links the installed core: cmake --install puts landguide where
# find_package finds it (pass -DCMAKE_PREFIX_PATH=<install prefix>).
cmake_minimum_required(VERSION 3.18)
project(landguide_companion LANGUAGES CXX)

find_package(landguide 0.1 CONFIG REQUIRED)

add_executable(companion main.cpp)
target_link_libraries(companion PRIVATE landguide::core)
