// landguide._core — the compiled core, bound one header at a time (the files beside this one, each named after the
// header it binds). The public API is re-exported by landguide/__init__.py.
#include "tables.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() = "landguide's compiled guidance core (private: use the `landguide` package).";
  m.attr("__version__") = landguide::kVersion;
  // Dependency order: a type is bound before another's default arguments use it.
  lgpy::bind_params(m);
  lgpy::bind_law(m);
  lgpy::bind_gain_selection(m);
  lgpy::bind_guidance(m);
  lgpy::bind_setpoint(m);
  lgpy::bind_motion(m);
  lgpy::bind_engagement(m);
  lgpy::bind_simulator(m);
  lgpy::bind_target_estimator(m);
  lgpy::bind_final_approach(m);
  lgpy::bind_finish(m);
  lgpy::bind_xi_predictor(m);
  lgpy::bind_landing_controller(m);
  lgpy::bind_sensors(m);
  lgpy::bind_autopilot_model(m);
  lgpy::bind_landing_sim(m);
}
