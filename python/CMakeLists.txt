# landguide._core: the one pybind11 binding file over the core.
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

pybind11_add_module(_core MODULE bindings/core.cpp)
target_link_libraries(_core PRIVATE landguide::core)
install(TARGETS _core LIBRARY DESTINATION landguide COMPONENT python)
