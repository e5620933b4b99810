// landguide/target_estimator.hpp: the ground vehicle's EKF, its config, fixes, verdicts and estimates.
#include "tables.hpp"

namespace lgpy {

TargetFix make_fix(double received_s, double north_m, double east_m, OptionalVelocity vel_ne_mps,
                   std::optional<double> heading_rad, std::optional<double> age_s, bool relative,
                   std::optional<double> pos_sigma_m) {
  TargetFix f;
  f.received_s = received_s;
  f.north_m = north_m;
  f.east_m = east_m;
  if (vel_ne_mps) {
    f.has_velocity = true;
    f.vel_north_mps = (*vel_ne_mps)[0];
    f.vel_east_mps = (*vel_ne_mps)[1];
  }
  if (heading_rad) {
    f.has_heading = true;
    f.heading_rad = *heading_rad;
  }
  if (age_s) {
    f.has_age = true;
    f.age_s = *age_s;
  }
  f.relative = relative;
  if (pos_sigma_m) {
    f.has_pos_sigma = true;
    f.pos_sigma_m = *pos_sigma_m;
  }
  return f;
}

void bind_target_estimator(py::module_& m) {
  bind_config<TargetEstimatorConfig>(m, "TargetEstimatorConfig", &validate_target_estimator_config,
                                     "validate_target_estimator_config");
  bind_choice<FixVerdict>(m, "FixVerdict", "What the target estimator did with a fix (negative: not used).")
      .def_property_readonly("used", [](FixVerdict v) { return static_cast<int>(v) >= 0; }, "the fix was used");
  bind_struct<TargetEstimate>(m, "TargetEstimate", nullptr, true);
  py::class_<TargetEstimator> estimator(m, "TargetEstimator",
                                        "The ground vehicle's EKF (constant acceleration, constant turn jerk): fixes "
                                        "in, the law's target variables out, predicted to the guidance's time.");
  estimator.attr("MAX_FIX_POSITION_M") = TargetEstimator::kMaxFixPosition_m;
  estimator.attr("MAX_FIX_SPEED_MPS") = TargetEstimator::kMaxFixSpeed_mps;
  estimator.attr("MAX_FIX_HEADING_RAD") = TargetEstimator::kMaxFixHeading_rad;
  estimator.attr("MAX_FIX_SIGMA_M") = TargetEstimator::kMaxFixSigma_m;
  estimator.attr("REPLAY_FIXES") = TargetEstimator::kReplayFixes;
  estimator
      .def(checked_init<TargetEstimator>(&validate_target_estimator_config),
           py::arg("config") = TargetEstimatorConfig{}, "Raises ConfigError (with .code and .field) on a bad config.")
      .def(
          "update",
          [](TargetEstimator& e, double received_s, double north_m, double east_m, OptionalVelocity vel_ne_mps,
             std::optional<double> heading_rad, std::optional<double> age_s, bool relative,
             std::optional<double> pos_sigma_m) {
            return e.update(
                make_fix(received_s, north_m, east_m, vel_ne_mps, heading_rad, age_s, relative, pos_sigma_m));
          },
          py::arg("received_s"), py::arg("north_m"), py::arg("east_m"), py::arg("vel_ne_mps") = py::none(),
          py::arg("heading_rad") = py::none(), py::arg("age_s") = py::none(), py::arg("relative") = false,
          py::arg("pos_sigma_m") = py::none(),
          "One fix, received at received_s and taken age_s earlier (default: config.latency_s). relative: a relative "
          "fix (the vector UAV->deck added to the UAV's measured position when it was taken); pos_sigma_m: its own "
          "1-sigma position noise. The verdict's .used says whether it was used; a bad fix is refused, never "
          "raised: NonFinite, OutOfOrder, Gated, or PositionOutOfRange, VelocityOutOfRange, HeadingOutOfRange, "
          "SigmaOutOfRange past MAX_FIX_POSITION_M, MAX_FIX_SPEED_MPS, MAX_FIX_HEADING_RAD, MAX_FIX_SIGMA_M.")
      .def(
          "at",
          [](const TargetEstimator& e, double t_s) {
            TargetEstimate out;
            const Result r = e.at(t_s, out);
            if (r == Result::ErrorNonFiniteInput) throw py::value_error("t_s must be finite, got " + fmt(t_s));
            if (r != Result::Ok) throw std::runtime_error(std::string(result_message(r)));
            return out;
          },
          py::arg("t_s"),
          "The state predicted to t_s. Raises RuntimeError before the first fix or past max_prediction_s, "
          "ValueError for a non-finite t_s.")
      .def("reset", &TargetEstimator::reset, "Forget every fix (the counters too).")
      .def_property_readonly("config", &TargetEstimator::config, "the config")
      .def_property_readonly("initialized", &TargetEstimator::initialized, "a fix has been used")
      .def_property_readonly("t_s", &TargetEstimator::t_s, "the time the state is at, s (-inf before a fix)")
      .def_property_readonly("last_measurement_s", &TargetEstimator::last_measurement_s,
                             "when the newest fix used was taken, s (-inf before one)")
      .def_property_readonly("latency_s", [](const TargetEstimator& e) { return e.config().latency_s; },
                             "config.latency_s")
      .def_property_readonly("reset_after_s", [](const TargetEstimator& e) { return e.config().reset_after_s; },
                             "config.reset_after_s")
      .def_property_readonly(
          "state", [](const TargetEstimator& e) { return TargetEstimator::StateVector(e.state()); },
          "the state (n, e, v, alpha, omega, a, omega_dot, omega_ddot, beta_n, beta_e, u_n, u_e) at t_s, a copy")
      .def_property_readonly(
          "covariance", [](const TargetEstimator& e) { return TargetEstimator::Covariance(e.covariance()); },
          "its covariance, a copy")
      .def_property_readonly("gated", &TargetEstimator::gated, "fixes refused by the innovation gate")
      .def_property_readonly("resets", &TargetEstimator::resets, "restarts after reset_after_s of gated fixes")
      .def_property_readonly("gap_restarts", &TargetEstimator::gap_restarts,
                             "restarts after a gap past max_prediction_s")
      .def_property_readonly("divergence_restarts", &TargetEstimator::divergence_restarts,
                             "restarts after the state or covariance went non-finite or left the state's envelope")
      .def_property_readonly("rejected", &TargetEstimator::rejected, "fixes not used, for any reason")
      .def_property_readonly("reordered", &TargetEstimator::reordered,
                             "fixes fused out of the order received, in their place (a replay each)")
      .def_property_readonly("relative_used", &TargetEstimator::relative_used, "relative fixes used")
      .def_property_readonly("last_relative_s", &TargetEstimator::last_relative_s,
                             "when the newest relative fix used was taken, s (-inf before one)");
}

}  // namespace lgpy
