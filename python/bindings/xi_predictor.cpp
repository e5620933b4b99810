// landguide/xi_predictor.hpp: phase 1's xi, the touchdown's bearing predicted to the phase switch.
#include "tables.hpp"

namespace lgpy {

void bind_xi_predictor(py::module_& m) {
  bind_config<XiPredictorConfig>(m, "XiPredictorConfig", &validate_xi_predictor_config,
                                 "validate_xi_predictor_config");
  py::class_<XiPredictor>(m, "XiPredictor", "Phase 1's xi, cycle by cycle (use with Guidance.set_xi).")
      .def(checked_init<XiPredictor>(&validate_xi_predictor_config),
           py::arg("config") = XiPredictorConfig{}, "Raises ConfigError (with .code and .field) on a bad config.")
      .def(
          "update",
          [](XiPredictor& x, double t_s, double alpha_t_rad, double r_xy_m, double r_xy_dot_mps, double dt_s) {
            double xi = 0.0;
            if (x.update(t_s, alpha_t_rad, r_xy_m, r_xy_dot_mps, dt_s, xi) != Result::Ok) {
              throw py::value_error("update: non-finite input");
            }
            return xi;
          },
          py::arg("t_s"), py::arg("alpha_t_rad"), py::arg("r_xy_m"), py::arg("r_xy_dot_mps"), py::arg("dt_s"),
          "One cycle: the deck's heading, the engagement's r_xy and r_xy_dot; xi, rad.")
      .def("reset", &XiPredictor::reset, "Forget the headings and xi.")
      .def_property_readonly("samples", &XiPredictor::samples, "headings held")
      .def_property_readonly("xi_rad", &XiPredictor::xi_rad, "the last xi, rad")
      .def_property_readonly("has_xi", &XiPredictor::has_xi, "an xi has been computed");
}

}  // namespace lgpy
