// landguide/sensors.hpp: the GNSS error, the downward camera and the RTK moving baseline, for every layer that flies
// them (LandingSim in C++, firmware_sim and the SITL tests from Python).
#include <cmath>

#include "tables.hpp"

namespace lgpy {

namespace {

// A non-finite input named: what the core's NonFiniteInput / ErrorNonFiniteInput means, as a ValueError.
void require_finite(double t_s, const Eigen::Vector3d* rel_ned_m, const Eigen::Vector3d* axis) {
  if (!std::isfinite(t_s)) throw py::value_error("t_s must be finite, got " + fmt(t_s));
  if (rel_ned_m != nullptr && !rel_ned_m->allFinite()) throw py::value_error("rel_ned_m must be finite");
  if (axis != nullptr && !(axis->allFinite() && axis->norm() > 0.0)) {
    throw py::value_error("body_down_ned must be finite and not zero");
  }
}

py::object measurement_or_none(SensorStatus status, const RelativeMeasurement& m) {
  if (status == SensorStatus::Measured) return py::cast(m);
  return py::none();
}

}  // namespace

void bind_sensors(py::module_& m) {
  bind_config<GnssErrorConfig>(m, "GnssErrorConfig", &validate_gnss_error_config, "validate_gnss_error_config");
  bind_config<CameraConfig>(m, "CameraConfig", &validate_camera_config, "validate_camera_config");
  bind_config<RtkBaselineConfig>(m, "RtkBaselineConfig", &validate_rtk_baseline_config,
                                 "validate_rtk_baseline_config");
  bind_choice<SensorStatus>(m, "SensorStatus", "What a relative sensor's sample() came to.");

  py::class_<RelativeMeasurement>(m, "RelativeMeasurement",
                                  "A relative sensor's measurement of the vector from the UAV to the deck.")
      .def_readonly("taken_s", &RelativeMeasurement::taken_s, "the frame's or epoch's time, s")
      .def_readonly("received_s", &RelativeMeasurement::received_s, "taken_s + latency_s: deliver it then, s")
      .def_readonly("rel_ned_m", &RelativeMeasurement::rel_ned_m, "measured UAV -> deck, NED, m")
      .def_readonly("sigma_m", &RelativeMeasurement::sigma_m, "its 1-sigma noise, North and East each, m")
      .def_readonly("sigma_d_m", &RelativeMeasurement::sigma_d_m, "... Down, m")
      .def_property_readonly("age_s", [](const RelativeMeasurement& r) { return r.received_s - r.taken_s; },
                             "its age at reception (the sensor's latency), s")
      .def("__repr__", [](const RelativeMeasurement& r) {
        return "RelativeMeasurement(taken_s=" + fmt(r.taken_s) + ", received_s=" + fmt(r.received_s) +
               ", rel_ned_m=[" + fmt(r.rel_ned_m.x()) + ", " + fmt(r.rel_ned_m.y()) + ", " + fmt(r.rel_ned_m.z()) +
               "], sigma_m=" + fmt(r.sigma_m) + ", sigma_d_m=" + fmt(r.sigma_d_m) + ")";
      });

  m.def("body_down_axis", &body_down_axis, py::arg("roll_rad"), py::arg("pitch_rad"), py::arg("yaw_rad") = 0.0,
        "The UAV's body down axis in NED from its Euler angles (ZYX, as MAVLink's ATTITUDE).");
  m.def("body_down_axis_from_thrust", &body_down_axis_from_thrust, py::arg("thrust_acc_ned"),
        "The body down axis from the thrust's acceleration (NED, gravity excluded; its horizontal part g tan(tilt)).");

  py::class_<GnssError>(m, "GnssError",
                        "A GNSS receiver's position error: a first-order Gauss-Markov bias and white noise.")
      .def(py::init([](const GnssErrorConfig& config, std::uint64_t seed) {
             require(validate_gnss_error_config(config));
             return std::make_unique<GnssError>(config, seed);
           }),
           py::arg("config") = GnssErrorConfig{}, py::arg("seed") = 1,
           "Raises ConfigError (with .field) on a bad config.")
      .def(
          "sample",
          [](GnssError& g, double t_s) {
            require_finite(t_s, nullptr, nullptr);
            Eigen::Vector3d e;
            g.sample(t_s, e);
            return e;
          },
          py::arg("t_s"),
          "The error (NED, m) of a fix taken at t_s: the bias advanced to t_s exactly, plus white noise. A t_s "
          "before the last leaves the bias where it is. ValueError for a non-finite t_s.")
      .def_property_readonly("bias_ned", &GnssError::bias_ned,
                             "the bias at the last sample as the fixes carry it (smoothed; NED, m)")
      .def_property_readonly("raw_bias_ned", &GnssError::raw_bias_ned,
                             "the Gauss-Markov bias before the smoothing (NED, m)")
      .def_property_readonly("t_s", &GnssError::t_s, "the last sample's time, s (-inf before one)")
      .def_property_readonly("config", &GnssError::config, "the config")
      .def("reset", &GnssError::reset, py::arg("seed"), "Start again from seed.");

  py::class_<Camera>(m, "Camera",
                     "A downward camera's fix of the deck: rate, latency, a cone of view about its axis, ranges, "
                     "noise growing with range.")
      .def(py::init([](const CameraConfig& config, std::uint64_t seed) {
             require(validate_camera_config(config));
             return std::make_unique<Camera>(config, seed);
           }),
           py::arg("config") = CameraConfig{}, py::arg("seed") = 1,
           "Raises ConfigError (with .field) on a bad config.")
      .def(
          "sample",
          [](Camera& c, double t_s, const Eigen::Vector3d& rel_ned_m, std::optional<Eigen::Vector3d> body_down_ned) {
            const Eigen::Vector3d axis = body_down_ned ? *body_down_ned : Eigen::Vector3d::UnitZ();
            require_finite(t_s, &rel_ned_m, c.config().stabilised ? nullptr : &axis);
            RelativeMeasurement out;
            const SensorStatus s = c.sample(t_s, rel_ned_m, axis, out);
            return measurement_or_none(s, out);
          },
          py::arg("t_s"), py::arg("rel_ned_m"), py::arg("body_down_ned") = py::none(),
          "A frame at t_s when one is due, of the true vector UAV -> deck (NED, m), the UAV's body down axis "
          "body_down_ned (None: level). The RelativeMeasurement, or None (last_status says why). ValueError for a "
          "non-finite input.")
      .def("sigma_at", &Camera::sigma_at, py::arg("range_m"), "the per-axis 1-sigma at a range, m")
      .def_property_readonly("next_sample_s", &Camera::next_sample_s, "when the next frame is due, s")
      .def_property_readonly("last_status", &Camera::last_status, "the last sample()'s SensorStatus")
      .def_property_readonly("config", &Camera::config, "the config")
      .def("reset", &Camera::reset, py::arg("seed"), "Start again from seed.");

  py::class_<RtkBaseline>(m, "RtkBaseline",
                          "An RTK moving-baseline vector UAV -> deck: rate, latency, cm noise, fix losses.")
      .def(py::init([](const RtkBaselineConfig& config, std::uint64_t seed) {
             require(validate_rtk_baseline_config(config));
             return std::make_unique<RtkBaseline>(config, seed);
           }),
           py::arg("config") = RtkBaselineConfig{}, py::arg("seed") = 1,
           "Raises ConfigError (with .field) on a bad config.")
      .def(
          "sample",
          [](RtkBaseline& r, double t_s, const Eigen::Vector3d& rel_ned_m) {
            require_finite(t_s, &rel_ned_m, nullptr);
            RelativeMeasurement out;
            const SensorStatus s = r.sample(t_s, rel_ned_m, out);
            return measurement_or_none(s, out);
          },
          py::arg("t_s"), py::arg("rel_ned_m"),
          "An epoch at t_s when one is due, of the true vector UAV -> deck (NED, m): the RelativeMeasurement, or "
          "None (last_status says why). ValueError for a non-finite input.")
      .def_property_readonly("next_sample_s", &RtkBaseline::next_sample_s, "when the next epoch is due, s")
      .def_property_readonly("last_status", &RtkBaseline::last_status, "the last sample()'s SensorStatus")
      .def_property_readonly("lost", &RtkBaseline::lost, "the fix is lost now")
      .def_property_readonly("lost_until_s", &RtkBaseline::lost_until_s, "... until then, s")
      .def_property_readonly("config", &RtkBaseline::config, "the config")
      .def("reset", &RtkBaseline::reset, py::arg("seed"), "Start again from seed.");
}

}  // namespace lgpy
