// landguide/autopilot_model.hpp: ArduCopter's GUIDED in the air and SITL's airframe, as the simulator's model.
#include "tables.hpp"

namespace lgpy {

void bind_autopilot_model(py::module_& m) {
  bind_choice<WindProfile>(m, "WindProfile", "SIM_WIND_T: how SITL's mean wind varies with height.");
  bind_config<AutopilotConfig>(m, "AutopilotConfig", &validate_autopilot_config, "validate_autopilot_config");
  // The model alone, for its twin tests against firmware_sim's Copter (tests/python/test_autopilot_model.py).
  py::class_<AutopilotModel>(m, "AutopilotModel", "ArduCopter's GUIDED in the air and SITL's airframe (C++).")
      .def(py::init<const AutopilotConfig&>(), py::arg("config") = AutopilotConfig{})
      .def_property_readonly("ok", &AutopilotModel::ok)
      .def("reset", &AutopilotModel::reset, py::arg("pos_ned"), py::arg("vel_ned"), py::arg("t_s") = 0.0,
           "Flying at pos_ned with vel_ned, trimmed, GUIDED holding vel_ned.")
      .def(
          "set_velocity",
          [](AutopilotModel& a, const Eigen::Vector3d& vel, const Eigen::Vector3d& acc) {
            AutopilotSetpoint sp;
            sp.kind = SetpointKind::Velocity;
            sp.vel_ned = vel;
            sp.acc_ned = acc;
            sp.t_s = a.time_s();
            return a.set_setpoint(sp);
          },
          py::arg("vel_ned"), py::arg("acc_ned") = Eigen::Vector3d::Zero(),
          "A velocity (+ acceleration) setpoint received now.")
      .def(
          "set_position_velocity",
          [](AutopilotModel& a, const Eigen::Vector3d& pos, const Eigen::Vector3d& vel) {
            AutopilotSetpoint sp;
            sp.kind = SetpointKind::PositionVelocity;
            sp.pos_ned = pos;
            sp.vel_ned = vel;
            sp.t_s = a.time_s();
            return a.set_setpoint(sp);
          },
          py::arg("pos_ned"), py::arg("vel_ned"), "A position + velocity setpoint received now.")
      .def("step", &AutopilotModel::step, py::arg("dt_s") = AutopilotModel::kDefaultDt)
      .def("seed_turbulence", &AutopilotModel::seed_turbulence, py::arg("seed"))
      .def("mean_wind_ned", &AutopilotModel::mean_wind_ned, py::arg("height_m"))
      .def_property_readonly("wind_ned", &AutopilotModel::wind_ned)
      .def_property_readonly("time_s", &AutopilotModel::time_s)
      .def_property_readonly("pos_ned", &AutopilotModel::pos_ned)
      .def_property_readonly("vel_ned", &AutopilotModel::vel_ned)
      .def_property_readonly("acc_ned", &AutopilotModel::acc_ned);
}

}  // namespace lgpy
