// landguide/finish.hpp: the finish on the deck, and the go-around's retry point and flight.
#include "tables.hpp"

namespace lgpy {

void bind_finish(py::module_& m) {
  bind_config<FinishConfig>(m, "FinishConfig", &validate_finish_config, "validate_finish_config");
  py::class_<DeckSetpoint>(m, "DeckSetpoint", "A setpoint fixed to the deck (NED).")
      .def(py::init<>())
      .def_readonly("pos_ned", &DeckSetpoint::pos_ned, "m")
      .def_readonly("vel_ned", &DeckSetpoint::vel_ned, "m/s")
      .def_readonly("acc_ned", &DeckSetpoint::acc_ned, "m/s^2");
  py::class_<Finish>(m, "Finish", "The finish: match the deck, go down to its centre, contact.")
      .def(checked_init<Finish>(&validate_finish_config),
           py::arg("config") = FinishConfig{}, "Raises ConfigError (with .code and .field) on a bad config.")
      .def(
          "start",
          [](Finish& f, const TargetEstimate& deck, const Eigen::Vector3d& pos) {
            if (f.start(deck, pos) != Result::Ok) throw py::value_error("start: non-finite input");
          },
          py::arg("deck"), py::arg("uav_pos_ned"), "From the UAV's measured position (NED, m) over the deck.")
      .def(
          "step",
          [](Finish& f, const TargetEstimate& deck, double dt_s) {
            DeckSetpoint out;
            const Result r = f.step(deck, dt_s, out);
            if (r == Result::ErrorNoMeasurement) throw std::runtime_error("step before start");
            if (r != Result::Ok) throw py::value_error("step: non-finite input or a negative dt_s");
            return out;
          },
          py::arg("deck"), py::arg("dt_s"), "One cycle: the setpoint going down with the offset shrinking.")
      .def("contact", &Finish::contact, py::arg("uav_pos_ned"), py::arg("uav_vel_ned"),
           "Contact with the deck, from the UAV's measured position and velocity (NED).")
      .def_property_readonly("config", &Finish::config, "the config")
      .def_property_readonly("started", &Finish::started, "start() has been called")
      .def_property_readonly("down_m", &Finish::down_m, "the setpoint's height, NED down, m")
      .def_property_readonly("offset_deck", &Finish::offset_deck, "the offset at start, deck frame, m");
  bind_config<GoAroundConfig>(m, "GoAroundConfig", &validate_go_around_config, "validate_go_around_config");
  m.def("go_around_range", &go_around_range, py::arg("config"), py::arg("deck"),
        py::arg("reach_xy_mps2") = std::numeric_limits<double>::infinity(),
        "The retry point's horizontal range from the deck for its turn, m (back_m with an infinite reach).");
  m.def("go_around_point", &go_around_point, py::arg("config"), py::arg("deck"),
        py::arg("reach_xy_mps2") = std::numeric_limits<double>::infinity(),
        "The retry point (NED, m) for the deck's state and the autopilot's horizontal reach (m/s^2).");
  m.def(
      "go_around_step",
      [](const GoAroundConfig& c, const TargetEstimate& deck, const Eigen::Vector3d& pos, double reach_xy_mps2) {
        bool reached = false;
        Eigen::Vector3d vel, acc;
        const Result r = go_around_step(c, deck, pos, reached, vel, acc, reach_xy_mps2);
        if (r == Result::ErrorInvalidConfig) raise_config_error(validate_go_around_config(c));
        if (r != Result::Ok) throw py::value_error("go_around_step: non-finite input, or reach_xy_mps2 not > 0");
        return py::make_tuple(reached, vel, acc);
      },
      py::arg("config"), py::arg("deck"), py::arg("uav_pos_ned"),
      py::arg("reach_xy_mps2") = std::numeric_limits<double>::infinity(),
      "One cycle of the flight to the retry point: (reached, the velocity to send, NED, m/s, the point's acceleration\n"
      "to feed forward, NED, m/s^2).");
}

}  // namespace lgpy
