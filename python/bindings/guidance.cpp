// landguide/guidance.hpp: the stateful guidance (two-phase switching, multi-stage gains) and its config.
#include "tables.hpp"

namespace lgpy {

void bind_guidance(py::module_& m) {
  bind_choice<Scheme>(m, "Scheme", "One-phase (Section III) or two-phase (Section V) guidance.");
  bind_choice<Tuning>(m, "Tuning", "Fixed gains (the paper's tables) or multi-stage re-tuning (Section VI).");
  bind_struct<MultiStageRule>(m, "MultiStageRule");
  bind_config<GuidanceConfig>(m, "GuidanceConfig", &validate_config, "validate_config");

  py::class_<Command>(m, "Command", "The command of one guidance step.")
      .def(py::init<>(), "A zero command with stage 0 (no step has written it): a buffer for Guidance.step's out.")
      .def_readonly("v_p_dot", &Command::v_p_dot, "commanded speed rate, m/s^2")
      .def_readonly("alpha_p_dot", &Command::alpha_p_dot, "commanded heading rate, rad/s")
      .def_readonly("gamma_dot", &Command::gamma_dot, "commanded flight-path-angle rate, rad/s")
      .def_property_readonly("u", [](const Command& c) { return Eigen::Vector3d(c.v_p_dot, c.alpha_p_dot, c.gamma_dot); },
                             "(v_p_dot, alpha_p_dot, gamma_dot)")
      .def_property_readonly("u_raw", [](const Command& c) { return Eigen::Vector3d(c.u_raw); },
                             "A^-1 B before Algorithm 1")
      .def_property_readonly("sliding", [](const Command& c) { return Eigen::Vector3d(c.sliding); }, "(S1, S2, S3)")
      .def_readonly("kinematics", &Command::kin, "kinematics at the state")
      .def_readonly("phase", &Command::phase, "0 one-phase, 1 or 2 two-phase")
      .def_readonly("stage", &Command::stage, "stage number from 1")
      .def_readonly("gains", &Command::gains, "gains in force")
      .def_readonly("status", &Command::status, "Result")
      .def_readonly("flags", &Command::flags, "CommandFlag bits")
      .def_property_readonly("ok", [](const Command& c) { return c.status == Result::Ok; }, "status is Ok")
      .def("__repr__", [](const Command& c) {
        return "Command(v_p_dot=" + fmt(c.v_p_dot) + ", alpha_p_dot=" + fmt(c.alpha_p_dot) + ", gamma_dot=" +
               fmt(c.gamma_dot) + ", phase=" + std::to_string(c.phase) + ", stage=" + std::to_string(c.stage) +
               ", status=" + result_name(c.status) + ", flags=" + std::to_string(c.flags) + ")";
      });

  py::class_<Guidance>(m, "Guidance", "The stateful guidance law: build once from a config, step once per period.")
      .def(checked_init<Guidance>(&validate_config),
           py::arg("config") = GuidanceConfig{}, "Raises ConfigError (with .code and .field) on an invalid config.")
      .def(
          "step",
          [](Guidance& g, const EngagementState& s) {
            Command out;
            g.step(s, out);
            return out;
          },
          py::arg("state"), "One step; errors are values: see Command.status (the command is then zero).")
      // The caller's Command is written and returned (pybind11 finds its existing Python object): no new object.
      .def(
          "step",
          [](Guidance& g, const EngagementState& s, Command& out) -> Command& {
            g.step(s, out);
            return out;
          },
          py::arg("state"), py::arg("out"), py::return_value_policy::reference,
          "The same step written into out (a Command), which is returned: no new object per step, for a loop at a "
          "high rate.")
      .def(
          "_call_floor", [](Guidance&, const EngagementState&) { return Command{}; }, py::arg("state"),
          "step(state)'s call with its argument and result and no step: the binding's own cost "
          "(benchmarks/bench_python.py).")
      .def(
          "_call_floor", [](Guidance&, const EngagementState&, Command& out) -> Command& { return out; },
          py::arg("state"), py::arg("out"), py::return_value_policy::reference,
          "step(state, out)'s call with its arguments and result and no step.")
      .def("reset", &Guidance::reset, "Start a new engagement.")
      .def(
          "set_xi",
          [](Guidance& g, double xi_rad) {
            if (g.set_xi(xi_rad) != Result::Ok) throw py::value_error("xi_rad must be finite, got " + fmt(xi_rad));
          },
          py::arg("xi_rad"),
          "Sets the phase-1 LOS azimuth xi, rad, for the steps that follow (e.g. alpha_t + zeta_des). "
          "Raises ValueError on a non-finite value.")
      .def_property_readonly("config", &Guidance::config, "the config")
      .def_property_readonly("phase", &Guidance::phase, "current phase")
      .def_property_readonly("stage", &Guidance::stage, "current stage (0 before the first step)")
      .def_property_readonly("gains", &Guidance::gains, "gains in force")
      .def_property_readonly("stage_start_r_xy_m", &Guidance::stage_start_r_xy_m, "r_xy when the stage began, m")
      .def("__repr__", [](const Guidance& g) {
        return "Guidance(phase=" + std::to_string(g.phase()) + ", stage=" + std::to_string(g.stage()) + ", " +
               repr_of(g.gains()) + ")";
      });
}

}  // namespace lgpy
