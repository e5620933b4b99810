// landguide/landing_controller.hpp: the whole landing, its config, states, reasons, transition table and output.
#include "tables.hpp"

namespace lgpy {

namespace {

// ErrorNonFiniteInput as a ValueError naming the field (the core's non_finite_field), e.g.
// "step: pos_ned must be finite, got [0, nan, 0]".
[[noreturn]] void raise_non_finite(const char* call, const UavMeasurement& uav) {
  const char* field = non_finite_field(uav);
  std::string got;
  if (field == nullptr) {
    field = "the measurement";
  } else if (std::string(field) == "t_s") {
    got = fmt(uav.t_s);
  } else if (std::string(field) == "age_s") {
    got = fmt(uav.age_s);
  } else {
    const Eigen::Vector3d& v = std::string(field) == "pos_ned" ? uav.pos_ned : uav.vel_ned;
    got = "[" + fmt(v.x()) + ", " + fmt(v.y()) + ", " + fmt(v.z()) + "]";
  }
  throw py::value_error(std::string(call) + ": " + field + " must be finite, got " + got);
}

}  // namespace

void bind_landing_controller(py::module_& m) {
  bind_choice<LandingState>(m, "LandingState", "The landing controller's state.");
  bind_choice<TransitionKind>(m, "TransitionKind", "What a transition is: on toward the deck, a go-around, an abort, ...");
  bind_choice<LandingReason>(m, "LandingReason", "Why the landing controller's last transition happened.");
  py::class_<TransitionRule>(m, "TransitionRule", "One row of the transition table: a reason, its state and kind.")
      .def_readonly("reason", &TransitionRule::reason)
      .def_readonly("state", &TransitionRule::state, "the state it leads to")
      .def_readonly("kind", &TransitionRule::kind)
      .def_property_readonly("doc", [](const TransitionRule& r) { return std::string(r.doc); })
      .def("__repr__", [](const TransitionRule& r) {
        return std::string("TransitionRule(") + r.name + " -> " + choice_name(r.state) + ", " + choice_name(r.kind) +
               ")";
      });
  m.attr("TRANSITIONS") = std::vector<TransitionRule>(kTransitions, kTransitions + kTransitionCount);
  m.def("transition_rule", &transition_rule, py::arg("reason"), "The transition table's row of a reason.");
  bind_choice<SetpointKind>(m, "SetpointKind", "What the caller sends this cycle.");
  bind_choice<Refusal>(m, "Refusal", "Why the landing controller refused a setpoint.");
  bind_choice<LandingEvent>(m, "LandingEvent", "Bits of LandingOutput.events.", py::arithmetic());
  bind_config<LandingConfig>(m, "LandingConfig", &validate_landing_config, "validate_landing_config");
  py::class_<Reach>(m, "Reach", "The accelerations the law is held within, m/s^2 (inf: none).")
      .def_readonly("xy_mps2", &Reach::xy_mps2)
      .def_readonly("z_mps2", &Reach::z_mps2)
      .def("__repr__", [](const Reach& r) { return "Reach(xy_mps2=" + fmt(r.xy_mps2) + ", z_mps2=" + fmt(r.z_mps2) + ")"; });
  m.def("autopilot_reach", &autopilot_reach, py::arg("wp_accel_mps2"), py::arg("wp_accel_z_mps2"),
        py::arg("angle_max_rad"),
        "The accelerations an ArduCopter's GUIDED mode gives its own corrections: WP_ACC and 80 % of the lean "
        "limit horizontally, WP_ACC_Z vertically (an argument not positive and finite is not known: NaN).");

  py::class_<UavMeasurement>(m, "UavMeasurement", "The UAV's measurement for one cycle (local NED).")
      .def(py::init([](double t_s, const Eigen::Vector3d& pos, const Eigen::Vector3d& vel, double age_s) {
             return UavMeasurement{t_s, pos, vel, age_s};
           }),
           py::kw_only(), py::arg("t_s"), py::arg("pos_ned"), py::arg("vel_ned"), py::arg("age_s") = 0.0)
      .def_readwrite("t_s", &UavMeasurement::t_s, "the cycle's time, s")
      .def_readwrite("pos_ned", &UavMeasurement::pos_ned, "m")
      .def_readwrite("vel_ned", &UavMeasurement::vel_ned, "m/s")
      .def_readwrite("age_s", &UavMeasurement::age_s, "how old they are at t_s, s");

  m.def(
      "non_finite_field",
      [](const UavMeasurement& uav) -> std::optional<std::string> {
        const char* field = non_finite_field(uav);
        return field == nullptr ? std::nullopt : std::optional<std::string>(field);
      },
      py::arg("uav"),
      "The first field of a measurement that is not finite (t_s, pos_ned, vel_ned, age_s), or None: what engage, "
      "resume and step refuse with a ValueError.");

  py::class_<TouchdownSummary>(m, "TouchdownSummary", "The touchdown figures at the box, on the measured state.")
      .def_readonly("valid", &TouchdownSummary::valid, "the box has been met")
      .def_readonly("box_t_s", &TouchdownSummary::box_t_s, "the caller's clock at the box, s")
      .def_readonly("box_uav_pos_ned", &TouchdownSummary::box_uav_pos_ned, "m")
      .def_readonly("box_deck_pos_ned", &TouchdownSummary::box_deck_pos_ned, "m")
      .def_readonly("relative_speed_mps", &TouchdownSummary::relative_speed_mps, "m/s")
      .def_readonly("zeta_error_rad", &TouchdownSummary::zeta_error_rad, "rad")
      .def_readonly("theta_rad", &TouchdownSummary::theta_rad, "rad")
      .def(
          "as_dict",
          [](const TouchdownSummary& s) {
            py::dict d;
            d["r_xy_m"] = s.r_xy_m;
            d["r_z_m"] = s.r_z_m;
            d["r_xy_dot_mps"] = s.r_xy_dot_mps;
            d["r_z_dot_mps"] = s.r_z_dot_mps;
            d["relative_speed_mps"] = s.relative_speed_mps;
            d["relative_vertical_speed_mps"] = s.relative_vertical_speed_mps;
            d["v_p_mps"] = s.v_p_mps;
            d["v_t_mps"] = s.v_t_mps;
            d["zeta_error_rad"] = s.zeta_error_rad;
            d["theta_rad"] = s.theta_rad;
            d["theta_error_rad"] = s.theta_error_rad;
            d["alpha_error_rad"] = s.alpha_error_rad;
            d["gamma_rad"] = s.gamma_rad;
            d["v_p_max_mps"] = s.v_p_max_mps;
            d["v_p_dot_abs_max_mps2"] = s.v_p_dot_abs_max_mps2;
            d["alpha_p_dot_abs_max_rads"] = s.alpha_p_dot_abs_max_rads;
            d["gamma_dot_abs_max_rads"] = s.gamma_dot_abs_max_rads;
            const double switch_s = s.phase_switch_time_s;
            d["phase_switch_time_s"] = std::isnan(switch_s) ? py::object(py::none()) : py::object(py::float_(switch_s));
            py::list stages;
            for (int i = 0; i < s.stage_switches; ++i) stages.append(s.stage_switch_times_s[i]);
            d["stage_switch_times_s"] = stages;
            d["touchdown_time_s"] = s.touchdown_time_s;
            if (s.has_at_1m) {
              d["zeta_error_at_1m_rad"] = s.zeta_error_at_1m_rad;
              d["theta_at_1m_rad"] = s.theta_at_1m_rad;
            }
            d["raw_zeta_error_rad"] = s.raw_zeta_error_rad;
            d["raw_theta_rad"] = s.raw_theta_rad;
            d["raw_r_xy_m"] = s.raw_r_xy_m;
            d["raw_r_z_m"] = s.raw_r_z_m;
            d["uav_age_s"] = s.uav_age_s;
            return d;
          },
          "The fields of `landguide simulate --json` (the bridge's summary), as a dict ({} before the box).");

  py::class_<LandingTransition>(m, "LandingTransition", "One transition of the landing controller.")
      .def_readonly("state", &LandingTransition::state, "the state entered")
      .def_readonly("reason", &LandingTransition::reason, "why")
      .def_property_readonly("text", [](const LandingTransition& tr) { return std::string(tr.text); },
                             "why, in words with its figures");
  py::class_<LandingOutput>(m, "LandingOutput", "One cycle of the landing controller.")
      .def(py::init<>())
      .def_readonly("state", &LandingOutput::state)
      .def_readonly("transitioned", &LandingOutput::transitioned, "the state changed this cycle")
      .def_readonly("reason", &LandingOutput::reason, "the last transition's")
      .def_property_readonly("text", [](const LandingOutput& o) { return std::string(o.text); },
                             "the last transition's, in words")
      .def_property_readonly(
          "transitions",
          [](const LandingOutput& o) {
            std::vector<LandingTransition> list(o.transitions, o.transitions + o.transition_count);
            return list;
          },
          "this cycle's transitions, in order")
      .def_readonly("events", &LandingOutput::events, "LandingEvent bits")
      .def_readonly("refusal", &LandingOutput::refusal, "why a setpoint was refused (events & Refused)")
      .def_readonly("kind", &LandingOutput::kind, "what to send")
      .def_readonly("pos_ned", &LandingOutput::pos_ned, "m")
      .def_readonly("vel_ned", &LandingOutput::vel_ned, "m/s")
      .def_readonly("acc_ned", &LandingOutput::acc_ned, "m/s^2")
      .def_readonly("elapsed_s", &LandingOutput::elapsed_s, "since engage, s")
      .def_readonly("target_age_s", &LandingOutput::target_age_s, "since the newest fix was taken, s")
      .def_readonly("deck", &LandingOutput::deck, "the vehicle's estimate")
      .def_readonly("measured", &LandingOutput::measured, "the engagement on the measured UAV state")
      .def_readonly("law_state", &LandingOutput::law_state, "what the law saw (events & LawStepped)")
      .def_readonly("command", &LandingOutput::command, "the law's command (events & LawStepped)")
      .def_readonly("reference", &LandingOutput::reference, "the reference after the cycle")
      .def_readonly("reference_pos_ned", &LandingOutput::reference_pos_ned, "m")
      .def_readonly("has_line", &LandingOutput::has_line, "the final approach stepped")
      .def_readonly("line", &LandingOutput::line, "the final approach's setpoint and loop (has_line)");

  py::class_<LandingController>(m, "LandingController",
                                "The whole landing: estimator, approach, final approach, finish, go-around, hold.")
      .def(py::init([](const std::optional<LandingConfig>& given) {
             const LandingConfig c = given.value_or(LandingConfig{});
             require(validate_landing_config(c));
             return LandingController(c);
           }),
           py::arg("config") = py::none(),
           "None: LandingConfig()'s defaults. Raises ConfigError (with .code and .field) on a bad config.")
      .def(
          "add_fix",
          [](LandingController& lc, double received_s, double north_m, double east_m, OptionalVelocity vel_ne_mps,
             std::optional<double> heading_rad, std::optional<double> age_s, bool relative,
             std::optional<double> pos_sigma_m) {
            return lc.add_fix(
                make_fix(received_s, north_m, east_m, vel_ne_mps, heading_rad, age_s, relative, pos_sigma_m));
          },
          py::arg("received_s"), py::arg("north_m"), py::arg("east_m"), py::arg("vel_ne_mps") = py::none(),
          py::arg("heading_rad") = py::none(), py::arg("age_s") = py::none(), py::arg("relative") = false,
          py::arg("pos_sigma_m") = py::none(),
          "One vehicle fix, as TargetEstimator.update; returns its FixVerdict.")
      .def(
          "set_reach",
          [](LandingController& lc, double xy, double z) {
            if (lc.set_reach(xy, z) != Result::Ok) {
              throw py::value_error("reach must be > 0 (inf: none), got " + fmt(xy) + ", " + fmt(z));
            }
          },
          py::arg("reach_xy_mps2"), py::arg("reach_z_mps2"), "The autopilot's acceleration limits for the law.")
      .def(
          "engage",
          [](LandingController& lc, const UavMeasurement& uav) {
            const Result r = lc.engage(uav);
            if (r == Result::ErrorNonFiniteInput) raise_non_finite("engage", uav);
            if (r != Result::Ok) throw std::runtime_error(std::string("engage: ") + result_message(r));
          },
          py::arg("uav"),
          "Starts the landing where the UAV is. ValueError naming the field (t_s, pos_ned, vel_ned, age_s) of a "
          "non-finite measurement; RuntimeError without an estimate of the vehicle.")
      .def(
          "resume",
          [](LandingController& lc, const UavMeasurement& uav) {
            const Result r = lc.resume(uav);
            if (r == Result::ErrorNonFiniteInput) raise_non_finite("resume", uav);
            if (r != Result::Ok) throw std::runtime_error(std::string("resume: ") + result_message(r));
          },
          py::arg("uav"),
          "A new engagement after the caller's outage: Approach, reason Resumed. ValueError naming the field of a "
          "non-finite measurement (nothing changed); RuntimeError before engage or without an estimate.")
      .def(
          "step",
          [](LandingController& lc, const UavMeasurement& uav) {
            LandingOutput out;
            const Result r = lc.step(uav, out);
            if (r == Result::ErrorNonFiniteInput) raise_non_finite("step", uav);
            if (r != Result::Ok) throw std::runtime_error(std::string("step: ") + result_message(r));
            return out;
          },
          py::arg("uav"),
          "One cycle: the setpoint to send and the state. ValueError naming the field (t_s, pos_ned, vel_ned, age_s) "
          "of a non-finite measurement (nothing changed); RuntimeError before engage.")
      .def_property_readonly("config", &LandingController::config, "the config (the owned fields set)")
      .def_property_readonly("state", &LandingController::state)
      .def_property_readonly("reason", &LandingController::reason)
      .def_property_readonly("estimator", &LandingController::estimator, py::return_value_policy::reference_internal,
                             "the vehicle's EKF")
      .def_property_readonly("guidance", &LandingController::guidance, py::return_value_policy::reference_internal,
                             "the guidance in force")
      .def_property_readonly("final_approach", &LandingController::final_approach,
                             py::return_value_policy::reference_internal, "the final approach")
      .def_property_readonly("summary", &LandingController::summary, "the touchdown figures (valid once at the box)")
      .def_property_readonly("has_at_1m", &LandingController::has_at_1m, "the approach angles at 1 m were judged")
      .def_property_readonly("at_1m_t_s", &LandingController::at_1m_t_s, "when, the caller's clock, s")
      .def_property_readonly("at_1m_uav_pos_ned", &LandingController::at_1m_uav_pos_ned, "where, m")
      .def_property_readonly("go_arounds", &LandingController::go_arounds)
      .def_property_readonly("reseeds", &LandingController::reseeds)
      .def_property_readonly("start_s", &LandingController::start_s, "when engaged, s");

}

}  // namespace lgpy
