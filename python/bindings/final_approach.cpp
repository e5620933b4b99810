// landguide/final_approach.hpp: the line to the deck, its config, hold gate and setpoints, and the deck's frame.
#include "tables.hpp"

namespace lgpy {

void bind_final_approach(py::module_& m) {
  bind_config<FinalApproachConfig>(m, "FinalApproachConfig", &validate_final_approach_config,
                                   "validate_final_approach_config");
  bind_choice<HoldEvent>(m, "HoldEvent", "What the final approach's hold gate did in a cycle.");
  py::class_<FinalHold>(m, "FinalHold", "The final approach's hold gate: its closing factor, eased.")
      .def(py::init<>())
      .def("update", &FinalHold::update, py::arg("config"), py::arg("has_err"), py::arg("across_m"),
           py::arg("to_box_m"), py::arg("dt_s"), "One cycle; the event it gave.")
      .def_property_readonly("closing", &FinalHold::closing, "1 closing, 0 held")
      .def_property_readonly("holding", &FinalHold::holding, "holding now")
      .def_property_readonly("held_s", &FinalHold::held_s, "held in all, s");
  py::class_<LineSetpoint>(m, "LineSetpoint", "One cycle's setpoint of the final approach (NED) and its loop.")
      .def(py::init<>())
      .def_readonly("pos_ned", &LineSetpoint::pos_ned, "m")
      .def_readonly("vel_ned", &LineSetpoint::vel_ned, "m/s")
      .def_readonly("acc_ned", &LineSetpoint::acc_ned, "m/s^2")
      .def_readonly("err_deck", &LineSetpoint::err_deck, "the line's point less the UAV, deck frame, m")
      .def_readonly("integral_deck", &LineSetpoint::integral_deck, "the integral loop's state, deck frame, m")
      .def_readonly("hold", &LineSetpoint::hold, "what the hold gate did")
      .def_readonly("across_m", &LineSetpoint::across_m, "the error across the line the gate judged, m")
      .def_readonly("to_box_m", &LineSetpoint::to_box_m, "the point's distance to the box, m");
  py::class_<FinalApproach>(m, "FinalApproach", "The final approach: a line in the deck's frame to the box.")
      .def(checked_init<FinalApproach>(&validate_final_approach_config),
           py::arg("config") = FinalApproachConfig{}, "Raises ConfigError (with .code and .field) on a bad config.")
      .def(
          "start",
          [](FinalApproach& f, const TargetEstimate& deck, const Eigen::Vector3d& pos, const Eigen::Vector3d& vel,
             double min_speed_mps) {
            if (!(min_speed_mps >= 0.0) || !std::isfinite(min_speed_mps)) {
              throw py::value_error("min_speed_mps must be finite and >= 0, got " + fmt(min_speed_mps));
            }
            if (f.start(deck, pos, vel, min_speed_mps) != Result::Ok) throw py::value_error("start: non-finite input");
          },
          py::arg("deck"), py::arg("uav_pos_ned"), py::arg("uav_vel_ned"), py::arg("min_speed_mps") = 0.0,
          "The line from the UAV's measured position and velocity (NED, m, m/s) and the deck's estimate, closing at\n"
          "no less than min_speed_mps where it begins.")
      .def(
          "step",
          [](FinalApproach& f, const TargetEstimate& deck, const Eigen::Vector3d& pos, const Eigen::Vector3d& vel,
             double dt_s) {
            LineSetpoint out;
            const Result r = f.step(deck, pos, vel, dt_s, out);
            if (r == Result::ErrorNoMeasurement) throw std::runtime_error("step before start");
            if (r != Result::Ok) throw py::value_error("step: non-finite input or a negative dt_s");
            return out;
          },
          py::arg("deck"), py::arg("uav_pos_ned"), py::arg("uav_vel_ned"), py::arg("dt_s"),
          "One cycle: the setpoint to fly and the loop's state.")
      .def(
          "line_point",
          [](const FinalApproach& f, const TargetEstimate& deck, double s, double closing) {
            Eigen::Vector3d pos, vel, acc;
            f.line_point(deck_frame(deck), deck.alpha_t_dot, deck.alpha_t_ddot, s, closing, pos, vel, acc);
            return py::make_tuple(pos, vel, acc);
          },
          py::arg("deck"), py::arg("s"), py::arg("closing") = 1.0,
          "(position, velocity, acceleration) NED of the line's point at distance s, for the deck's state.")
      .def_property_readonly("config", &FinalApproach::config, "the config")
      .def_property_readonly("started", &FinalApproach::started, "start() has been called")
      .def_property_readonly("s", &FinalApproach::s, "the point's distance along the line, m")
      .def_property_readonly("s0", &FinalApproach::s0, "where the speed profile begins, m")
      .def_property_readonly("s_box", &FinalApproach::s_box, "the box's distance along the line, m")
      .def_property_readonly("v0", &FinalApproach::v0, "the closing speed it began at, m/s")
      .def_property_readonly("u", &FinalApproach::u, "the line's direction, deck frame")
      .def_property_readonly("e0", &FinalApproach::e0, "the UAV's offset from the line at the start, m")
      .def_property_readonly("integral_deck", &FinalApproach::integral_deck, "the integral loop's state, m")
      .def_property_readonly("hold", &FinalApproach::hold, "the hold gate");
  m.def("approach_bearing", &approach_bearing, py::arg("zeta_des_rad"),
        "The horizontal unit vector from the deck toward the UAV on the approach's line, in the deck's frame.");
  m.def(
      "deck_frame",
      [](const TargetEstimate& deck) {
        const DeckFrame f = deck_frame(deck);
        return py::make_tuple(Eigen::Matrix2d(f.rot), Eigen::Vector3d(f.pos_ned), Eigen::Vector3d(f.vel_ned),
                              Eigen::Vector3d(f.acc_ned));
      },
      py::arg("deck"),
      "The deck's frame from an estimate: (rotation deck -> NED (2x2), position, velocity, acceleration (NED)).");
  m.def(
      "turning_frame_to_ned",
      [](double heading_rad, double w, double w_dot, const Eigen::Vector2d& q, const Eigen::Vector2d& q_dot,
         const Eigen::Vector2d& q_ddot) {
        Eigen::Matrix2d rot;
        rot << std::cos(heading_rad), -std::sin(heading_rad), std::sin(heading_rad), std::cos(heading_rad);
        Eigen::Vector2d p, v, a;
        turning_frame_to_ned(rot, w, w_dot, q, q_dot, q_ddot, p, v, a);
        return py::make_tuple(p, v, a);
      },
      py::arg("heading_rad"), py::arg("w"), py::arg("w_dot"), py::arg("q"), py::arg("q_dot"), py::arg("q_ddot"),
      "A horizontal point (q, q', q'') in a frame at heading_rad turning at w (w' its rate), in NED relative to the "
      "frame's origin: (position, velocity, acceleration).");

}

}  // namespace lgpy
