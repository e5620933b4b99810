# landguide._core: the bindings, one file per core header (bindings/<header>.cpp), made from the core's tables.
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

pybind11_add_module(_core MODULE
  bindings/module.cpp
  bindings/params.cpp
  bindings/law.cpp
  bindings/gain_selection.cpp
  bindings/guidance.cpp
  bindings/setpoint.cpp
  bindings/motion.cpp
  bindings/engagement.cpp
  bindings/simulator.cpp
  bindings/target_estimator.cpp
  bindings/final_approach.cpp
  bindings/finish.cpp
  bindings/xi_predictor.cpp
  bindings/landing_controller.cpp
  bindings/autopilot_model.cpp
  bindings/landing_sim.cpp
  bindings/sensors.cpp)
target_link_libraries(_core PRIVATE landguide::core)
install(TARGETS _core LIBRARY DESTINATION landguide COMPONENT python)
