// landguide/simulator.hpp: the paper's point-mass engagement, its config, summary and records.
#include "tables.hpp"

namespace lgpy {

namespace {

// The simulator's samples as numpy arrays, one row per control period.
py::dict records_of(const Simulator& sim) {
  const std::vector<Sample>& samples = sim.samples();
  const py::ssize_t n = static_cast<py::ssize_t>(samples.size());
  const py::ssize_t width = ParamTableOf<EngagementState>::table.param_count;
  py::array_t<double> t(n), uav({n, py::ssize_t{3}}), tgt({n, py::ssize_t{3}}), state({n, width});
  py::array_t<double> u({n, py::ssize_t{3}}), u_raw({n, py::ssize_t{3}}), sliding({n, py::ssize_t{3}});
  py::array_t<double> kin({n, py::ssize_t{5}}), gains({n, py::ssize_t{6}});
  py::array_t<std::int32_t> phase(n), stage(n), status(n);
  py::array_t<std::uint32_t> flags(n);
  auto pt = t.mutable_unchecked<1>();
  auto pu = uav.mutable_unchecked<2>();
  auto pg = tgt.mutable_unchecked<2>();
  auto pc = u.mutable_unchecked<2>();
  auto pr = u_raw.mutable_unchecked<2>();
  auto pl = sliding.mutable_unchecked<2>();
  auto pk = kin.mutable_unchecked<2>();
  auto pn = gains.mutable_unchecked<2>();
  auto pph = phase.mutable_unchecked<1>();
  auto pst = stage.mutable_unchecked<1>();
  auto pss = status.mutable_unchecked<1>();
  auto pf = flags.mutable_unchecked<1>();
  double* ps = state.mutable_data();
  for (py::ssize_t i = 0; i < n; ++i) {
    const Sample& x = samples[static_cast<std::size_t>(i)];
    pt(i) = x.t_s;
    state_row(x.state, ps + i * width);
    for (int j = 0; j < 3; ++j) {
      pu(i, j) = x.uav_ned_m(j);
      pg(i, j) = x.target_ned_m(j);
      pr(i, j) = x.command.u_raw(j);
      pl(i, j) = x.command.sliding(j);
    }
    pc(i, 0) = x.command.v_p_dot;
    pc(i, 1) = x.command.alpha_p_dot;
    pc(i, 2) = x.command.gamma_dot;
    const Kinematics& k = x.command.kin;
    const double kv[5] = {k.r_xy_dot, k.r_z_dot, k.psi_dot, k.theta, k.r};
    for (int j = 0; j < 5; ++j) pk(i, j) = kv[j];
    const Gains& g = x.command.gains;
    const double gv[6] = {g.k_a, g.k_b, g.k_c, g.k_1, g.k_2, g.k_3};
    for (int j = 0; j < 6; ++j) pn(i, j) = gv[j];
    pph(i) = x.command.phase;
    pst(i) = x.command.stage;
    pss(i) = static_cast<std::int32_t>(x.command.status);
    pf(i) = x.command.flags;
  }
  py::dict d;
  d["t_s"] = t;
  d["uav_ned_m"] = uav;
  d["target_ned_m"] = tgt;
  d["state"] = state;
  d["u"] = u;
  d["u_raw"] = u_raw;
  d["sliding"] = sliding;
  d["kinematics"] = kin;
  d["gains"] = gains;
  d["phase"] = phase;
  d["stage"] = stage;
  d["status"] = status;
  d["flags"] = flags;
  return d;
}

}  // namespace

void bind_simulator(py::module_& m) {
  bind_choice<StopReason>(m, "StopReason", "Why a simulation stopped.");
  bind_struct<InitialConditions>(m, "InitialConditions");
  auto config = bind_class<SimConfig>(m, "SimConfig");
  def_kwargs_init<SimConfig>(config, {"record"});
  config.def_readwrite("record", &SimConfig::record, "keep a Sample per control period (the run's choice)")
      .def("__repr__", [](const SimConfig& c) { return repr_of(c); });
  m.def("validate_sim_config", &validate_sim_config, py::arg("config"),
        "Validates a SimConfig; names the first bad field (dotted: 'initial.r_xy0_m').");

  py::class_<Summary>(m, "Summary", "What a run came to.")
      .def_readonly("reason", &Summary::reason, "StopReason")
      .def_readonly("guidance_status", &Summary::guidance_status, "the last guidance Result")
      .def_readonly("time_s", &Summary::time_s, "time at the stop, s")
      .def_readonly("final_state", &Summary::final_state, "engagement state at the stop")
      .def_readonly("final_kinematics", &Summary::final_kinematics, "its kinematics")
      .def_readonly("zeta_error_rad", &Summary::zeta_error_rad, "wrap(psi - alpha_t - zeta_des) at the stop")
      .def_readonly("alpha_error_rad", &Summary::alpha_error_rad, "wrap(alpha_p - alpha_t) at the stop")
      .def_readonly("v_p_max_mps", &Summary::v_p_max_mps, "largest UAV speed, m/s")
      .def_readonly("v_p_dot_abs_max", &Summary::v_p_dot_abs_max, "largest |v_p_dot|, m/s^2")
      .def_readonly("alpha_p_dot_abs_max", &Summary::alpha_p_dot_abs_max, "largest |alpha_p_dot|, rad/s")
      .def_readonly("gamma_dot_abs_max", &Summary::gamma_dot_abs_max, "largest |gamma_dot|, rad/s")
      .def_readonly("phase_switch_time_s", &Summary::phase_switch_time_s, "phase 2 began, s (-1: never)")
      .def_readonly("stage_switch_times_s", &Summary::stage_switch_times_s, "new stages began, s")
      .def_readonly("steps", &Summary::steps, "control periods run");

  py::class_<Simulator>(m, "Simulator", "The point-mass engagement simulator (Sections IV-V).")
      .def(checked_init<Simulator>(&validate_sim_config),
           py::arg("config"), "Raises ConfigError (with .field) on an invalid config.")
      .def("step", &Simulator::step, "One control period; returns the StopReason (Running while it goes on).")
      .def(
          "run",
          [](Simulator& sim) {
            // Without the GIL, in chunks: Ctrl-C (or another signal's handler raising) stops a long run between them.
            constexpr int kChunk = 20000;
            StopReason reason = StopReason::Running;
            while (reason == StopReason::Running) {
              {
                py::gil_scoped_release release;
                for (int i = 0; i < kChunk && reason == StopReason::Running; ++i) reason = sim.step();
              }
              if (reason == StopReason::Running && PyErr_CheckSignals() != 0) throw py::error_already_set();
            }
            return reason;
          },
          "Runs to a stop (without the GIL; a KeyboardInterrupt between chunks of 20,000 control periods).")
      .def_property_readonly("summary", &Simulator::summary, "the summary so far")
      .def_property_readonly("time_s", &Simulator::time_s, "current time, s")
      .def_property_readonly("config", &Simulator::config, "the config")
      .def("records", &records_of, "The recorded samples as a dict of numpy arrays, one row per control period.");
}

}  // namespace lgpy
