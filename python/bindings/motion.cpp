// landguide/motion.hpp: the ground vehicle's motion models, the one implementation every layer uses.
#include "tables.hpp"

namespace lgpy {

namespace {

void set_segments(TargetMotion& t, const std::vector<MotionSegment>& segments) {
  if (segments.size() > static_cast<std::size_t>(kMaxMotionSegments)) {
    throw py::value_error("segments: at most " + std::to_string(kMaxMotionSegments) + " segments");
  }
  for (std::size_t k = 0; k < segments.size(); ++k) t.segments[k] = segments[k];
  t.segment_count = static_cast<int>(segments.size());
}

}  // namespace

void bind_motion(py::module_& m) {
  bind_choice<MotionKind>(m, "MotionKind", "The ground vehicle's motion model.");
  bind_struct<MotionSegment>(m, "MotionSegment");
  auto motion = bind_class<TargetMotion>(m, "TargetMotion");
  def_kwargs_init<TargetMotion>(motion, {"segments"});
  motion
      .def_property(
          "segments",
          [](const TargetMotion& t) {
            return std::vector<MotionSegment>(t.segments.begin(), t.segments.begin() + t.segment_count);
          },
          &set_segments, "Schedule: the segments, in order (at most 32)")
      .def("__repr__", [](const TargetMotion& t) {
        const std::string r = repr_of(t);
        return r.substr(0, r.size() - 1) + ", segments=" + py::repr(py::cast(t).attr("segments")).cast<std::string>() +
               ")";
      });
  bind_struct<TargetRates>(m, "TargetRates");
  bind_struct<TargetState>(m, "TargetState");
  m.def("target_rates", &target_rates, py::arg("motion"), py::arg("t_s"), py::arg("v_mps"),
        "The vehicle's rates at time t_s and speed v_mps.");
  m.def("target_initial", &target_initial, py::arg("motion"), py::arg("north_m") = 0.0, py::arg("east_m") = 0.0,
        "The vehicle's state at t = 0.");
  m.def("advance_target", &advance_target, py::arg("motion"), py::arg("state"), py::arg("t_s"), py::arg("dt_s"),
        "Advances the vehicle from t_s by dt_s (RK4).");
  m.def("validate_target_motion", &validate_target_motion, py::arg("motion"),
        "Validates a TargetMotion; names the first bad field (a segment's as 'segments[2].duration_s').");
}

}  // namespace lgpy
