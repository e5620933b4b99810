// landguide/law.hpp and result.hpp: the result codes, the law's state, gains, limits and guards, and the pure law
// with its batch evaluation over numpy arrays (without the GIL).
#include "tables.hpp"

namespace lgpy {

namespace {

constexpr std::size_t kStateSize = static_cast<std::size_t>(ParamTableOf<EngagementState>::table.param_count);

// The state's fields as an array, in its table's order (STATE_FIELDS): the columns of the batch input.
template <std::size_t... I>
void state_to(const EngagementState& s, double* out, std::index_sequence<I...>) {
  ((out[I] = s.*std::get<I>(ParamTableOf<EngagementState>::members)), ...);
}
template <std::size_t... I>
void state_from(const double* in, EngagementState& s, std::index_sequence<I...>) {
  ((s.*std::get<I>(ParamTableOf<EngagementState>::members) = in[I]), ...);
}
constexpr auto kStateIndex = std::make_index_sequence<kStateSize>{};

py::tuple state_fields() {
  py::tuple names(kStateSize);
  for (std::size_t j = 0; j < kStateSize; ++j) names[j] = ParamTableOf<EngagementState>::table.params[j].name;
  return names;
}

// Batch evaluation of the law: states is (N, 11) in STATE_FIELDS order, real numbers (a complex array is refused,
// not cast with a warning); params are validated once, then each state goes through the checked law.
py::dict evaluate_law_batch(const py::array& states_in, const LawParams& params) {
  const char kind = states_in.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u') {
    throw py::type_error("states must be an array of real numbers, got dtype " +
                         std::string(py::str(states_in.dtype())));
  }
  require(validate_law_params(params));
  const auto states = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(states_in);
  const auto width = static_cast<py::ssize_t>(kStateSize);
  if (!states || states.ndim() != 2 || states.shape(1) != width) {
    throw py::value_error("states must have shape (N, 11) with columns " +
                          py::str(", ").attr("join")(state_fields()).cast<std::string>());
  }
  const py::ssize_t n = states.shape(0);
  py::array_t<double> u({n, py::ssize_t{3}}), u_raw({n, py::ssize_t{3}}), sliding({n, py::ssize_t{3}});
  py::array_t<double> kin({n, py::ssize_t{5}});
  py::array_t<std::int32_t> status(n);
  py::array_t<std::uint32_t> flags(n);
  const double* in = states.data();
  double* pu = u.mutable_data();
  double* pr = u_raw.mutable_data();
  double* ps = sliding.mutable_data();
  double* pk = kin.mutable_data();
  std::int32_t* pst = status.mutable_data();
  std::uint32_t* pf = flags.mutable_data();
  {
    py::gil_scoped_release release;
    EngagementState s;
    LawOutput out;
    LawBasis basis;
    const double tan_theta_des = std::tan(params.theta_des);
    for (py::ssize_t i = 0; i < n; ++i) {
      state_from(in + i * width, s, kStateIndex);
      const Result checked = law_basis(s, params.guards, basis);  // evaluate_law without its params check
      if (checked != Result::Ok) {
        out = LawOutput{};
        out.status = checked;
      } else {
        evaluate_law(s, params, tan_theta_des, basis, out);
      }
      for (int j = 0; j < 3; ++j) {
        pu[i * 3 + j] = out.u(j);
        pr[i * 3 + j] = out.u_raw(j);
        ps[i * 3 + j] = out.sliding(j);
      }
      const double k[5] = {out.kin.r_xy_dot, out.kin.r_z_dot, out.kin.psi_dot, out.kin.theta, out.kin.r};
      for (int j = 0; j < 5; ++j) pk[i * 5 + j] = k[j];
      pst[i] = static_cast<std::int32_t>(out.status);
      pf[i] = out.flags;
    }
  }
  py::dict d;
  d["u"] = u;
  d["u_raw"] = u_raw;
  d["sliding"] = sliding;
  d["kinematics"] = kin;
  d["status"] = status;
  d["flags"] = flags;
  return d;
}

}  // namespace

//! The state as a row of STATE_FIELDS (the simulator's records use it too).
void state_row(const EngagementState& s, double* out) { state_to(s, out, kStateIndex); }

void bind_law(py::module_& m) {
  m.attr("STATE_FIELDS") = state_fields();
  m.def("result_message", &result_message, py::arg("result"), "One-sentence description of a result code.");
  bind_choice<Surface>(m, "Surface", "Which sliding surface is in force.");
  bind_choice<CommandFlag>(m, "CommandFlag", "Bits of Command.flags.", py::arithmetic());

  bind_struct<EngagementState>(m, "EngagementState",
                               "Engagement state (paper Section II-B). Units m, m/s, rad, rad/s, rad/s^2; bearings "
                               "from North toward East; r_z is target height minus UAV height.")
      .def(
          "to_array",
          [](const EngagementState& s) {
            py::array_t<double> a(static_cast<py::ssize_t>(kStateSize));
            state_to(s, a.mutable_data(), kStateIndex);
            return a;
          },
          "The fields in STATE_FIELDS order.")
      .def_static(
          "from_array",
          [](py::array_t<double, py::array::c_style | py::array::forcecast> a) {
            if (a.ndim() != 1 || a.shape(0) != static_cast<py::ssize_t>(kStateSize)) {
              throw py::value_error("from_array needs 11 values");
            }
            EngagementState s;
            state_from(a.data(), s, kStateIndex);
            return s;
          },
          py::arg("values"), "A state from 11 values in STATE_FIELDS order.");
  bind_struct<Kinematics>(m, "Kinematics", nullptr, true);
  bind_struct<Gains>(m, "Gains");
  bind_struct<Limits>(m, "Limits");
  bind_struct<SingularityGuards>(m, "SingularityGuards");
  bind_struct<LawParams>(m, "LawParams");

  py::class_<LawOutput>(m, "LawOutput", "One evaluation of the law.")
      .def_property_readonly("u", [](const LawOutput& o) { return Eigen::Vector3d(o.u); },
                             "(v_p_dot, alpha_p_dot, gamma_dot) after Algorithm 1")
      .def_property_readonly("u_raw", [](const LawOutput& o) { return Eigen::Vector3d(o.u_raw); }, "A^-1 B")
      .def_property_readonly("sliding", [](const LawOutput& o) { return Eigen::Vector3d(o.sliding); },
                             "(S1, S2, S3)")
      .def_readonly("kinematics", &LawOutput::kin, "kinematics at the state")
      .def_readonly("flags", &LawOutput::flags, "CommandFlag bits")
      .def_readonly("status", &LawOutput::status, "Result");

  m.def("wrap_angle", &wrap_angle, py::arg("angle_rad"), "Wraps an angle to (-pi, pi].");
  m.def("odd_power", &odd_power, py::arg("s"), py::arg("n"), py::arg("m"), "The real odd root sign(s)|s|^(n/m).");
  m.def("kinematics", &kinematics, py::arg("state"), "Eqs. (Rxydot), (Rzdot), (psidot), theta and R.");
  m.def(
      "sliding_variables",
      [](const EngagementState& s, const LawParams& p) { return Eigen::Vector3d(sliding_variables(s, kinematics(s), p)); },
      py::arg("state"), py::arg("params"), "S of Eq. (Sdefn), (Sdefn2i) or (Sdefn2ii) by params.surface.");
  m.def(
      "matrices",
      [](const EngagementState& s, const LawParams& p) {
        const Kinematics k = kinematics(s);
        Eigen::Matrix3d a;
        Eigen::Vector3d b;
        matrices(s, k, p, sliding_variables(s, k, p), a, b);
        return py::make_tuple(a, b);
      },
      py::arg("state"), py::arg("params"), "(A, B) of A U = B, Eqs. (matrixformA), (matrixformAp), (matrixformB).");
  m.def("check_state", &check_state, py::arg("state"), py::arg("guards") = SingularityGuards{},
        "Result of checking a state against its domain and the singularity guards.");
  m.def("validate_law_params", &validate_law_params, py::arg("params"),
        "Validates the parameters of a law evaluation; names the first bad field.");
  m.def(
      "evaluate_law",
      [](const EngagementState& s, const LawParams& p) {
        require(validate_law_params(p));
        LawOutput out;
        evaluate_law(s, p, out);
        return out;
      },
      py::arg("state"), py::arg("params"),
      "One evaluation of the law (check, S, A, B, solve, Algorithm 1). Raises ConfigError (with .code and .field) "
      "on invalid params; a bad state is a status.");
  m.def("evaluate_law_batch", &evaluate_law_batch, py::arg("states"), py::arg("params"),
        "Evaluates the law at N states, an (N, 11) array of reals in STATE_FIELDS order, without the GIL (ConfigError "
        "on invalid params). Returns a dict of arrays: u, u_raw, sliding (N, 3), kinematics (N, 5: r_xy_dot, "
        "r_z_dot, psi_dot, theta, r), status (N,) int32 Result codes, flags (N,) uint32.");
}

}  // namespace lgpy
