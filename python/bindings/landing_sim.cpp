// landguide/landing_sim.hpp: the whole landing in closed loop against the autopilot model, its config and result.
#include "tables.hpp"

namespace lgpy {

void bind_landing_sim(py::module_& m) {
  bind_choice<LandingSimStop>(m, "LandingSimStop", "Why a LandingSim run stopped.");
  auto config = bind_class<LandingSimConfig>(m, "LandingSimConfig");
  def_kwargs_init<LandingSimConfig>(config, {"uav_pos_ned", "uav_vel_ned", "seed"});
  config.def_readwrite("uav_pos_ned", &LandingSimConfig::uav_pos_ned, "the UAV's start, NED, m")
      .def_readwrite("uav_vel_ned", &LandingSimConfig::uav_vel_ned, "its velocity, NED, m/s")
      .def_readwrite("seed", &LandingSimConfig::seed, "the noise's seed")
      .def("__repr__", [](const LandingSimConfig& c) { return repr_of(c); });
  m.def("validate_landing_sim_config", &validate_landing_sim_config, py::arg("config"),
        "Validates a LandingSimConfig; names the first bad field (dotted: 'controller.retries').");
  py::class_<LandingSimResult> landing_sim_result(m, "LandingSimResult", "What a closed-loop landing came to.");
  landing_sim_result.def_readonly("stop", &LandingSimResult::stop);
  landing_sim_result.def_readonly("state", &LandingSimResult::state, "the controller's, at the stop");
  landing_sim_result.def_readonly("reason", &LandingSimResult::reason, "its last transition's");
  landing_sim_result.def_readonly("controller_status", &LandingSimResult::controller_status);
  landing_sim_result.def_readonly("landed", &LandingSimResult::landed);
  landing_sim_result.def_readonly("time_s", &LandingSimResult::time_s);
  landing_sim_result.def_readonly("control_steps", &LandingSimResult::control_steps);
  landing_sim_result.def_readonly("go_arounds", &LandingSimResult::go_arounds);
  landing_sim_result.def_readonly("reseeds", &LandingSimResult::reseeds);
  landing_sim_result.def_readonly("summary", &LandingSimResult::summary);
  landing_sim_result.def_readonly("box_valid", &LandingSimResult::box_valid);
  landing_sim_result.def_readonly("box_t_s", &LandingSimResult::box_t_s);
  landing_sim_result.def_readonly("box_relative_speed_mps", &LandingSimResult::box_relative_speed_mps);
  landing_sim_result.def_readonly("box_relative_vertical_speed_mps",
                                  &LandingSimResult::box_relative_vertical_speed_mps);
  landing_sim_result.def_readonly("box_zeta_error_rad", &LandingSimResult::box_zeta_error_rad);
  landing_sim_result.def_readonly("box_theta_rad", &LandingSimResult::box_theta_rad);
  landing_sim_result.def_readonly("box_theta_error_rad", &LandingSimResult::box_theta_error_rad);
  landing_sim_result.def_readonly("box_r_xy_m", &LandingSimResult::box_r_xy_m);
  landing_sim_result.def_readonly("box_height_m", &LandingSimResult::box_height_m);
  landing_sim_result.def_readonly("contact_valid", &LandingSimResult::contact_valid);
  landing_sim_result.def_readonly("contact_t_s", &LandingSimResult::contact_t_s);
  landing_sim_result.def_readonly("contact_offset_m", &LandingSimResult::contact_offset_m);
  landing_sim_result.def_readonly("contact_relative_speed_mps", &LandingSimResult::contact_relative_speed_mps);
  landing_sim_result.def_readonly("contact_vertical_speed_mps", &LandingSimResult::contact_vertical_speed_mps);
  landing_sim_result.def_readonly("done_t_s", &LandingSimResult::done_t_s);
  landing_sim_result.def_readonly("done_offset_m", &LandingSimResult::done_offset_m);
  landing_sim_result.def_readonly("min_height_m", &LandingSimResult::min_height_m);
  landing_sim_result.def_readonly("max_speed_mps", &LandingSimResult::max_speed_mps);
  // the sensors (issue 24)
  landing_sim_result.def_readonly("bias_true_north_m", &LandingSimResult::bias_true_north_m,
                                  "the deck receiver's GNSS bias less the UAV's, North, at the stop, m");
  landing_sim_result.def_readonly("bias_true_east_m", &LandingSimResult::bias_true_east_m, "... East, m");
  landing_sim_result.def_readonly("transition_count", &LandingSimResult::transition_count);
  landing_sim_result.def_readonly("transitions_total", &LandingSimResult::transitions_total);
  landing_sim_result.def_property_readonly(
      "transitions",
      [](const LandingSimResult& r) {
        py::list list;
        for (int i = 0; i < r.transition_count; ++i) {
          const LandingSimTransition& tr = r.transitions[i];
          list.append(
              py::make_tuple(tr.t_s, tr.transition.state, tr.transition.reason, std::string(tr.transition.text)));
        }
        return list;
      },
      "the controller's transitions, (t_s, state, reason, text), the first 32");
  py::class_<LandingSim>(m, "LandingSim", "The landing controller flown against the autopilot model (C++).")
      .def(checked_init<LandingSim>(&validate_landing_sim_config),
           py::arg("config"), "Raises ConfigError (with .field) on an invalid config.")
      .def("step", &LandingSim::step, "One control period; the LandingSimStop (Running while it goes on).")
      .def(
          "run",
          [](LandingSim& sim) {
            py::gil_scoped_release release;
            return sim.run();
          },
          "Runs to a stop, without the GIL.")
      .def_property_readonly("result", &LandingSim::result, "the result so far")
      .def_property_readonly("output", &LandingSim::output, "the controller's last output")
      .def_property_readonly("time_s", &LandingSim::time_s, "the last controller instant, s")
      .def_property_readonly("uav_pos_ned", &LandingSim::uav_pos_ned, "the truth: the UAV's position, m")
      .def_property_readonly("uav_vel_ned", &LandingSim::uav_vel_ned, "the truth: its velocity, m/s")
      .def_property_readonly("target_state", &LandingSim::target_state, "the truth: the vehicle's state")
      .def_property_readonly("config", &LandingSim::config, "the config");

}

}  // namespace lgpy
