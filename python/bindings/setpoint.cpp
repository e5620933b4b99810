// landguide/setpoint.hpp: the commanded rates integrated into a velocity setpoint (the paper's Section VI).
#include "tables.hpp"

namespace lgpy {

void bind_setpoint(py::module_& m) {
  bind_struct<VelocitySetpoint>(m, "VelocitySetpoint");
  m.def(
      "integrate_rates",
      [](const VelocitySetpoint& sp, const Eigen::Vector3d& u, double dt_s, const Limits& limits) {
        if (!(std::isfinite(dt_s) && dt_s >= 0.0)) throw py::value_error("dt_s must be finite and >= 0, got " + fmt(dt_s));
        if (!u.allFinite()) throw py::value_error("u must be finite");
        if (!(std::isfinite(sp.v_p) && std::isfinite(sp.alpha_p) && std::isfinite(sp.gamma))) {
          throw py::value_error("setpoint must be finite");
        }
        const VelocitySetpoint next{sp.v_p + u(0) * dt_s, sp.alpha_p + u(1) * dt_s, sp.gamma + u(2) * dt_s};
        if (!(std::isfinite(next.v_p) && std::isfinite(next.alpha_p) && std::isfinite(next.gamma))) {
          throw py::value_error("dt_s too large: the integrated setpoint is not finite (dt_s=" + fmt(dt_s) + ")");
        }
        return integrate_rates(sp, u, dt_s, limits);
      },
      py::arg("setpoint"), py::arg("u"), py::arg("dt_s"), py::arg("limits") = Limits{},
      "Integrates commanded rates over dt_s (Euler, Section VI), holding Algorithm 1's guards within the period. "
      "Raises ValueError on a non-finite or negative dt_s, a non-finite u or setpoint, or a dt_s that overflows.");
  m.def("velocity_ned", &velocity_ned, py::arg("setpoint"), "NED velocity of a setpoint, m/s.");
  m.def("acceleration_ned", &acceleration_ned, py::arg("setpoint"), py::arg("u"),
        "NED acceleration the rates u produce at the setpoint, m/s^2 (velocity feed-forward).");
}

}  // namespace lgpy
