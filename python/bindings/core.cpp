// landguide._core — the one binding file: structs field by field, the law's functions, the Guidance class and
// a batch evaluation over numpy arrays that releases the GIL. The public API is re-exported by landguide/__init__.py.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <vector>
#include <cstdint>
#include <sstream>
#include <string>

#include "landguide/landguide.hpp"

namespace py = pybind11;
using namespace landguide;

namespace {

// The state's fields in array order: the columns of the batch input.
constexpr std::array<const char*, 11> kStateFields = {"r_xy",    "r_z",    "psi",         "v_p",
                                                      "alpha_p", "gamma",  "v_t",         "alpha_t",
                                                      "v_t_dot", "alpha_t_dot", "alpha_t_ddot"};

std::array<double*, 11> state_members(EngagementState& s) {
  return {&s.r_xy, &s.r_z, &s.psi, &s.v_p, &s.alpha_p, &s.gamma, &s.v_t, &s.alpha_t, &s.v_t_dot, &s.alpha_t_dot,
          &s.alpha_t_ddot};
}

std::string fmt(double v) {
  std::ostringstream o;
  o.precision(17);
  o << v;
  return o.str();
}

std::string repr_gains(const Gains& g) {
  return "Gains(k_a=" + fmt(g.k_a) + ", k_b=" + fmt(g.k_b) + ", k_c=" + fmt(g.k_c) + ", k_1=" + fmt(g.k_1) +
         ", k_2=" + fmt(g.k_2) + ", k_3=" + fmt(g.k_3) + ")";
}

// A config struct with the keyword arguments set on it by field name (TypeError naming an unknown one).
template <typename T>
T with_fields(const T& value, const py::kwargs& kw, const char* type_name) {
  py::object self = py::cast(value);
  for (const auto& item : kw) {
    const std::string key = py::str(item.first);
    if (!py::hasattr(self, key.c_str())) throw py::type_error(std::string(type_name) + " has no field " + key);
    self.attr(key.c_str()) = item.second;
  }
  return self.cast<T>();
}

[[noreturn]] void raise_config_error(const ConfigCheck& check) {
  py::object cls = py::module_::import("landguide._errors").attr("ConfigError");
  py::object err = cls(std::string(check.message), static_cast<int>(check.code), std::string(check.field));
  PyErr_SetObject(cls.ptr(), err.ptr());
  throw py::error_already_set();
}

void require_valid(const GuidanceConfig& c) {
  const ConfigCheck check = validate_config(c);
  if (check.code != Result::Ok) raise_config_error(check);
}

void require_valid(const LawParams& p) {
  const ConfigCheck check = validate_law_params(p);
  if (check.code != Result::Ok) raise_config_error(check);
}

// Batch evaluation of the law: states is (N, 11) in kStateFields order, real numbers (a complex array is refused,
// not cast with a warning); params are validated once, then each state goes through the checked law.
py::dict evaluate_law_batch(const py::array& states_in, const LawParams& params) {
  const char kind = states_in.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u') {
    throw py::type_error("states must be an array of real numbers, got dtype " +
                         std::string(py::str(states_in.dtype())));
  }
  require_valid(params);
  const auto states = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(states_in);
  if (!states || states.ndim() != 2 || states.shape(1) != 11) {
    throw py::value_error("states must have shape (N, 11) with columns " + std::string("r_xy, r_z, psi, v_p, "
                          "alpha_p, gamma, v_t, alpha_t, v_t_dot, alpha_t_dot, alpha_t_ddot"));
  }
  const py::ssize_t n = states.shape(0);
  py::array_t<double> u({n, py::ssize_t{3}});
  py::array_t<double> u_raw({n, py::ssize_t{3}});
  py::array_t<double> sliding({n, py::ssize_t{3}});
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
    const std::array<double*, 11> members = state_members(s);
    LawOutput out;
    LawBasis basis;
    const double tan_theta_des = std::tan(params.theta_des);
    for (py::ssize_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j < 11; ++j) *members[j] = in[i * 11 + static_cast<py::ssize_t>(j)];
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
      pk[i * 5 + 0] = out.kin.r_xy_dot;
      pk[i * 5 + 1] = out.kin.r_z_dot;
      pk[i * 5 + 2] = out.kin.psi_dot;
      pk[i * 5 + 3] = out.kin.theta;
      pk[i * 5 + 4] = out.kin.r;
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


// The simulator's samples as numpy arrays, one row per control period.
py::dict records_of(const Simulator& sim) {
  const std::vector<Sample>& samples = sim.samples();
  const py::ssize_t n = static_cast<py::ssize_t>(samples.size());
  py::array_t<double> t(n), uav({n, py::ssize_t{3}}), tgt({n, py::ssize_t{3}}), state({n, py::ssize_t{11}});
  py::array_t<double> u({n, py::ssize_t{3}}), u_raw({n, py::ssize_t{3}}), sliding({n, py::ssize_t{3}});
  py::array_t<double> kin({n, py::ssize_t{5}}), gains({n, py::ssize_t{6}});
  py::array_t<std::int32_t> phase(n), stage(n), status(n);
  py::array_t<std::uint32_t> flags(n);
  auto pt = t.mutable_unchecked<1>();
  auto pu = uav.mutable_unchecked<2>();
  auto pg = tgt.mutable_unchecked<2>();
  auto ps = state.mutable_unchecked<2>();
  auto pc = u.mutable_unchecked<2>();
  auto pr = u_raw.mutable_unchecked<2>();
  auto pl = sliding.mutable_unchecked<2>();
  auto pk = kin.mutable_unchecked<2>();
  auto pn = gains.mutable_unchecked<2>();
  auto pph = phase.mutable_unchecked<1>();
  auto pst = stage.mutable_unchecked<1>();
  auto pss = status.mutable_unchecked<1>();
  auto pf = flags.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const Sample& x = samples[static_cast<std::size_t>(i)];
    pt(i) = x.t_s;
    EngagementState st = x.state;
    const std::array<double*, 11> members = state_members(st);
    for (int j = 0; j < 3; ++j) {
      pu(i, j) = x.uav_ned_m(j);
      pg(i, j) = x.target_ned_m(j);
      pr(i, j) = x.command.u_raw(j);
      pl(i, j) = x.command.sliding(j);
    }
    for (std::size_t j = 0; j < 11; ++j) ps(i, static_cast<py::ssize_t>(j)) = *members[j];
    pc(i, 0) = x.command.v_p_dot;
    pc(i, 1) = x.command.alpha_p_dot;
    pc(i, 2) = x.command.gamma_dot;
    const Kinematics& k = x.command.kin;
    pk(i, 0) = k.r_xy_dot;
    pk(i, 1) = k.r_z_dot;
    pk(i, 2) = k.psi_dot;
    pk(i, 3) = k.theta;
    pk(i, 4) = k.r;
    const Gains& g = x.command.gains;
    pn(i, 0) = g.k_a;
    pn(i, 1) = g.k_b;
    pn(i, 2) = g.k_c;
    pn(i, 3) = g.k_1;
    pn(i, 4) = g.k_2;
    pn(i, 5) = g.k_3;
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

PYBIND11_MODULE(_core, m) {
  m.doc() = "landguide's compiled guidance core (private: use the `landguide` package).";
  m.attr("__version__") = kVersion;
  m.attr("STATE_FIELDS") = py::make_tuple(kStateFields[0], kStateFields[1], kStateFields[2], kStateFields[3],
                                          kStateFields[4], kStateFields[5], kStateFields[6], kStateFields[7],
                                          kStateFields[8], kStateFields[9], kStateFields[10]);

  py::enum_<Result>(m, "Result", "Result codes: 0 is success, negative values are errors.")
      .value("Ok", Result::Ok)
      .value("ErrorNonFiniteInput", Result::ErrorNonFiniteInput)
      .value("ErrorInvalidState", Result::ErrorInvalidState)
      .value("ErrorRangeTooSmall", Result::ErrorRangeTooSmall)
      .value("ErrorSpeedTooSmall", Result::ErrorSpeedTooSmall)
      .value("ErrorFlightPathVertical", Result::ErrorFlightPathVertical)
      .value("ErrorIllConditioned", Result::ErrorIllConditioned)
      .value("ErrorNonFiniteCommand", Result::ErrorNonFiniteCommand)
      .value("ErrorInvalidConfig", Result::ErrorInvalidConfig)
      .value("ErrorNoMeasurement", Result::ErrorNoMeasurement)
      .value("ErrorStaleEstimate", Result::ErrorStaleEstimate);
  m.def("result_message", &result_message, py::arg("result"), "One-sentence description of a result code.");

  py::enum_<Surface>(m, "Surface", "Which sliding surface is in force.")
      .value("OnePhase", Surface::OnePhase, "Eq. (Sdefn)")
      .value("Phase1", Surface::Phase1, "Eq. (Sdefn2i): fixed LOS azimuth xi")
      .value("Phase2", Surface::Phase2, "Eq. (Sdefn2ii)");
  py::enum_<Scheme>(m, "Scheme", "One-phase (Section III) or two-phase (Section V) guidance.")
      .value("OnePhase", Scheme::OnePhase)
      .value("TwoPhase", Scheme::TwoPhase);
  py::enum_<Tuning>(m, "Tuning", "Fixed gains (the paper's tables) or multi-stage re-tuning (Section VI).")
      .value("Fixed", Tuning::Fixed)
      .value("MultiStage", Tuning::MultiStage);
  py::enum_<CommandFlag>(m, "CommandFlag", py::arithmetic(), "Bits of Command.flags.")
      .value("GuardSpeed", kFlagGuardSpeed, "Algorithm 1: v_p < M1 and v_p_dot < 0, v_p_dot set to 0")
      .value("GuardFlightPath", kFlagGuardFlightPath, "Algorithm 1: cos(gamma) < M2 and gamma_dot gamma > 0")
      .value("ClampVpDot", kFlagClampVpDot, "|v_p_dot| clamped to N1")
      .value("ClampAlphaPDot", kFlagClampAlphaPDot, "|alpha_p_dot| clamped to N2")
      .value("ClampGammaDot", kFlagClampGammaDot, "|gamma_dot| clamped to N3")
      .value("PhaseSwitched", kFlagPhaseSwitched, "phase 1 -> 2 on this step")
      .value("StageSwitched", kFlagStageSwitched, "a new stage began on this step")
      .value("TurnAround", kFlagTurnAround, "M1 guard while heading away from the LOS: turning toward it at N2");

  py::class_<EngagementState>(m, "EngagementState",
                              "Engagement state (paper Section II-B). Units m, m/s, rad, rad/s, rad/s^2; bearings "
                              "from North toward East; r_z is target height minus UAV height.")
      .def(py::init([](double r_xy, double r_z, double psi, double v_p, double alpha_p, double gamma, double v_t,
                       double alpha_t, double v_t_dot, double alpha_t_dot, double alpha_t_ddot) {
             return EngagementState{r_xy, r_z, psi, v_p, alpha_p, gamma, v_t, alpha_t, v_t_dot, alpha_t_dot,
                                    alpha_t_ddot};
           }),
           py::kw_only(), py::arg("r_xy") = 0.0, py::arg("r_z") = 0.0, py::arg("psi") = 0.0, py::arg("v_p") = 0.0,
           py::arg("alpha_p") = 0.0, py::arg("gamma") = 0.0, py::arg("v_t") = 0.0, py::arg("alpha_t") = 0.0,
           py::arg("v_t_dot") = 0.0, py::arg("alpha_t_dot") = 0.0, py::arg("alpha_t_ddot") = 0.0)
      .def_readwrite("r_xy", &EngagementState::r_xy, "horizontal range UAV -> target, m (>= 0)")
      .def_readwrite("r_z", &EngagementState::r_z, "target height minus UAV height, m (negative: UAV above)")
      .def_readwrite("psi", &EngagementState::psi, "LOS azimuth UAV -> target, bearing from North, rad")
      .def_readwrite("v_p", &EngagementState::v_p, "UAV speed, m/s")
      .def_readwrite("alpha_p", &EngagementState::alpha_p, "UAV heading, bearing from North, rad")
      .def_readwrite("gamma", &EngagementState::gamma, "UAV flight-path angle, rad, positive climbing")
      .def_readwrite("v_t", &EngagementState::v_t, "target speed, m/s")
      .def_readwrite("alpha_t", &EngagementState::alpha_t, "target heading, bearing from North, rad")
      .def_readwrite("v_t_dot", &EngagementState::v_t_dot, "target speed rate, m/s^2")
      .def_readwrite("alpha_t_dot", &EngagementState::alpha_t_dot, "target heading rate, rad/s")
      .def_readwrite("alpha_t_ddot", &EngagementState::alpha_t_ddot, "target heading acceleration, rad/s^2")
      .def("to_array",
           [](EngagementState s) {
             py::array_t<double> a(11);
             const std::array<double*, 11> members = state_members(s);
             for (std::size_t j = 0; j < 11; ++j) a.mutable_at(static_cast<py::ssize_t>(j)) = *members[j];
             return a;
           },
           "The 11 fields in STATE_FIELDS order.")
      .def_static("from_array",
                  [](py::array_t<double, py::array::c_style | py::array::forcecast> a) {
                    if (a.ndim() != 1 || a.shape(0) != 11) throw py::value_error("from_array needs 11 values");
                    EngagementState s;
                    const std::array<double*, 11> members = state_members(s);
                    for (std::size_t j = 0; j < 11; ++j) *members[j] = a.at(static_cast<py::ssize_t>(j));
                    return s;
                  },
                  py::arg("values"), "A state from 11 values in STATE_FIELDS order.")
      .def("__repr__", [](EngagementState s) {
        std::string r = "EngagementState(";
        const std::array<double*, 11> members = state_members(s);
        for (std::size_t j = 0; j < 11; ++j) r += std::string(j ? ", " : "") + kStateFields[j] + "=" + fmt(*members[j]);
        return r + ")";
      });

  py::class_<Kinematics>(m, "Kinematics", "Kinematics derived from a state (Eqs. Rxydot, Rzdot, psidot).")
      .def(py::init<>())
      .def_readonly("r_xy_dot", &Kinematics::r_xy_dot, "m/s, Eq. (Rxydot)")
      .def_readonly("r_z_dot", &Kinematics::r_z_dot, "m/s, Eq. (Rzdot)")
      .def_readonly("psi_dot", &Kinematics::psi_dot, "rad/s, Eq. (psidot)")
      .def_readonly("theta", &Kinematics::theta, "LOS elevation atan2(-r_z, r_xy), rad")
      .def_readonly("r", &Kinematics::r, "range, m")
      .def("__repr__", [](const Kinematics& k) {
        return "Kinematics(r_xy_dot=" + fmt(k.r_xy_dot) + ", r_z_dot=" + fmt(k.r_z_dot) + ", psi_dot=" +
               fmt(k.psi_dot) + ", theta=" + fmt(k.theta) + ", r=" + fmt(k.r) + ")";
      });

  py::class_<Gains>(m, "Gains", "The six gains: k_a, k_b, k_c (surface, Eq. Sdefn) and k_1..k_3 (Eq. Sdotdefn).")
      .def(py::init([](double k_a, double k_b, double k_c, double k_1, double k_2, double k_3) {
             return Gains{k_a, k_b, k_c, k_1, k_2, k_3};
           }),
           py::kw_only(), py::arg("k_a") = 0.0, py::arg("k_b") = 0.0, py::arg("k_c") = 0.0, py::arg("k_1") = 0.0,
           py::arg("k_2") = 0.0, py::arg("k_3") = 0.0)
      .def_readwrite("k_a", &Gains::k_a, "decay rate of r_xy on the surface, 1/s")
      .def_readwrite("k_b", &Gains::k_b, "decay rate of r_z + tan(theta_des) r_xy, 1/s")
      .def_readwrite("k_c", &Gains::k_c, "decay rate of the azimuth error, 1/s")
      .def_readwrite("k_1", &Gains::k_1, "reaching gain of S1")
      .def_readwrite("k_2", &Gains::k_2, "reaching gain of S2")
      .def_readwrite("k_3", &Gains::k_3, "reaching gain of S3")
      .def("__repr__", &repr_gains);

  py::class_<Limits>(m, "Limits", "Algorithm 1: guards M1, M2 and symmetric clamps N1..N3 (paper Section IV).")
      .def(py::init([](double n1, double n2, double n3, double m1, double m2, bool turn) {
             return Limits{n1, n2, n3, m1, m2, turn};
           }),
           py::kw_only(), py::arg("v_p_dot_max") = Limits{}.v_p_dot_max,
           py::arg("alpha_p_dot_max") = Limits{}.alpha_p_dot_max, py::arg("gamma_dot_max") = Limits{}.gamma_dot_max,
           py::arg("v_p_min") = Limits{}.v_p_min, py::arg("cos_gamma_min") = Limits{}.cos_gamma_min,
           py::arg("turn_around") = Limits{}.turn_around)
      .def_readwrite("v_p_dot_max", &Limits::v_p_dot_max, "N1, m/s^2")
      .def_readwrite("alpha_p_dot_max", &Limits::alpha_p_dot_max, "N2, rad/s")
      .def_readwrite("gamma_dot_max", &Limits::gamma_dot_max, "N3, rad/s")
      .def_readwrite("v_p_min", &Limits::v_p_min, "M1, m/s")
      .def_readwrite("cos_gamma_min", &Limits::cos_gamma_min, "M2")
      .def_readwrite("turn_around", &Limits::turn_around,
                     "M1 guard while heading away from the LOS: turn toward it at N2 (ours, not the paper's)")
      .def("__repr__", [](const Limits& l) {
        return "Limits(v_p_dot_max=" + fmt(l.v_p_dot_max) + ", alpha_p_dot_max=" + fmt(l.alpha_p_dot_max) +
               ", gamma_dot_max=" + fmt(l.gamma_dot_max) + ", v_p_min=" + fmt(l.v_p_min) +
               ", cos_gamma_min=" + fmt(l.cos_gamma_min) + ", turn_around=" + (l.turn_around ? "True" : "False") +
               ")";
      });

  py::class_<SingularityGuards>(m, "SingularityGuards", "Where the solve is refused rather than attempted.")
      .def(py::init([](double r, double v, double c, double rc) { return SingularityGuards{r, v, c, rc}; }),
           py::kw_only(), py::arg("r_xy_min_m") = SingularityGuards{}.r_xy_min_m,
           py::arg("v_p_min_mps") = SingularityGuards{}.v_p_min_mps,
           py::arg("cos_gamma_min") = SingularityGuards{}.cos_gamma_min,
           py::arg("rcond_min") = SingularityGuards{}.rcond_min)
      .def_readwrite("r_xy_min_m", &SingularityGuards::r_xy_min_m, "refuse below this r_xy, m")
      .def_readwrite("v_p_min_mps", &SingularityGuards::v_p_min_mps, "refuse below this v_p, m/s")
      .def_readwrite("cos_gamma_min", &SingularityGuards::cos_gamma_min, "refuse below this cos(gamma)")
      .def_readwrite("rcond_min", &SingularityGuards::rcond_min, "refuse below this reciprocal condition of A")
      .def("__repr__", [](const SingularityGuards& g) {
        return "SingularityGuards(r_xy_min_m=" + fmt(g.r_xy_min_m) + ", v_p_min_mps=" + fmt(g.v_p_min_mps) +
               ", cos_gamma_min=" + fmt(g.cos_gamma_min) + ", rcond_min=" + fmt(g.rcond_min) + ")";
      });

  py::class_<LawParams>(m, "LawParams", "Everything the law needs besides the state (for the pure functions).")
      .def(py::init([](Surface surface, const Gains& gains, double theta_des, double zeta_des, double xi, int n,
                       int mm, const Limits& limits, const SingularityGuards& guards) {
             return LawParams{surface, gains, theta_des, zeta_des, xi, n, mm, limits, guards};
           }),
           py::kw_only(), py::arg("surface") = Surface::OnePhase, py::arg("gains") = Gains{},
           py::arg("theta_des") = LawParams{}.theta_des, py::arg("zeta_des") = 0.0, py::arg("xi") = 0.0,
           py::arg("n") = 3, py::arg("m") = 5, py::arg("limits") = Limits{},
           py::arg("guards") = SingularityGuards{})
      .def_readwrite("surface", &LawParams::surface, "sliding-variable form")
      .def_readwrite("gains", &LawParams::gains, "gains in force")
      .def_readwrite("theta_des", &LawParams::theta_des, "desired LOS elevation, rad")
      .def_readwrite("zeta_des", &LawParams::zeta_des, "desired psi - alpha_t, rad")
      .def_readwrite("xi", &LawParams::xi, "phase-1 LOS azimuth, rad")
      .def_readwrite("n", &LawParams::n, "exponent numerator")
      .def_readwrite("m", &LawParams::m, "exponent denominator")
      .def_readwrite("limits", &LawParams::limits, "Algorithm 1")
      .def_readwrite("guards", &LawParams::guards, "refusal thresholds");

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
  m.def("sliding_variables",
        [](const EngagementState& s, const LawParams& p) { return Eigen::Vector3d(sliding_variables(s, kinematics(s), p)); },
        py::arg("state"), py::arg("params"), "S of Eq. (Sdefn), (Sdefn2i) or (Sdefn2ii) by params.surface.");
  m.def("matrices",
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
  m.def("evaluate_law",
        [](const EngagementState& s, const LawParams& p) {
          require_valid(p);
          LawOutput out;
          evaluate_law(s, p, out);
          return out;
        },
        py::arg("state"), py::arg("params"),
        "One evaluation of the law (check, S, A, B, solve, Algorithm 1). Raises ConfigError (with .code and .field) "
        "on invalid params; a bad state is a status.");
  m.def("evaluate_law_batch", &evaluate_law_batch, py::arg("states"), py::arg("params"),
        "Evaluates the law at N states, an (N, 11) array of reals in STATE_FIELDS order, without the GIL (ConfigError on "
        "invalid params). Returns a dict of "
        "arrays: u, u_raw, sliding (N, 3), kinematics (N, 5: r_xy_dot, r_z_dot, psi_dot, theta, r), "
        "status (N,) int32 Result codes, flags (N,) uint32.");

  m.def("reaching_time", &reaching_time, py::arg("s0"), py::arg("k"), py::arg("n"), py::arg("m"),
        "Eq. (tsliding): time for S to reach 0 from s0 under S_dot = -k S^(n/m), s.");
  m.def("reaching_gain", &reaching_gain, py::arg("s0"), py::arg("time_s"), py::arg("n"), py::arg("m"),
        "The gain that brings s0 to 0 in time_s (inverse of reaching_time).");
  m.def("range_time_lower_bound", &range_time_lower_bound, py::arg("r_xy0_m"), py::arg("r_xy_dot0_mps"),
        py::arg("k_a"), "Eq. (tR1): r_xy0 / (|r_xy_dot0| + k_a r_xy0), s.");
  m.def("k1_sufficient", &k1_sufficient, py::arg("s1_0"), py::arg("r_xy0_m"), py::arg("r_xy_dot0_mps"),
        py::arg("k_a"), py::arg("n"), py::arg("m"), "Section III-D's sufficient condition on k_1.");
  m.def("k_equal_time", &k_equal_time, py::arg("k1"), py::arg("s1_0"), py::arg("si_0"), py::arg("n"), py::arg("m"),
        "Section III-D: k_i = k_1 (|S_i0| / |S_10|)^((m-n)/m), for equal convergence times.");

  py::class_<GainFactors>(m, "GainFactors", "Factors of the automatic gain selection (Section III-D).")
      .def(py::init([](double c, double kb, double kc, double margin, double k_min) {
             return GainFactors{c, kb, kc, margin, k_min};
           }),
           py::kw_only(), py::arg("c") = GainFactors{}.c, py::arg("kb_over_ka") = GainFactors{}.kb_over_ka,
           py::arg("kc_over_ka") = GainFactors{}.kc_over_ka, py::arg("k1_margin") = GainFactors{}.k1_margin,
           py::arg("k_min") = GainFactors{}.k_min)
      .def_readwrite("c", &GainFactors::c, "k_a = c / max(r_xy0, floor)")
      .def_readwrite("kb_over_ka", &GainFactors::kb_over_ka, "k_b / k_a")
      .def_readwrite("kc_over_ka", &GainFactors::kc_over_ka, "k_c / k_a")
      .def_readwrite("k1_margin", &GainFactors::k1_margin, "k_1 = margin x the sufficient value")
      .def_readwrite("k_min", &GainFactors::k_min, "floor of k_1, k_2, k_3")
      .def("__repr__", [](const GainFactors& f) {
        return "GainFactors(c=" + fmt(f.c) + ", kb_over_ka=" + fmt(f.kb_over_ka) + ", kc_over_ka=" +
               fmt(f.kc_over_ka) + ", k1_margin=" + fmt(f.k1_margin) + ", k_min=" + fmt(f.k_min) + ")";
      });
  m.def("select_gains",
        static_cast<Gains (*)(const EngagementState&, const LawParams&, const GainFactors&, double) noexcept>(
            &select_gains),
        py::arg("state0"), py::arg("params"), py::arg("factors") = GainFactors{},
        py::arg("r_xy_floor_m") = 0.0, "Gains selected at a stage's start state by Section III-D.");

  py::class_<MultiStageRule>(m, "MultiStageRule", "Section VI's multi-stage re-tuning plus our finish.")
      .def(py::init([](const GainFactors& f, double shrink, double regrow, double floor, double fkb, double fkc) {
             return MultiStageRule{f, shrink, regrow, floor, fkb, fkc};
           }),
           py::kw_only(), py::arg("factors") = GainFactors{},
           py::arg("stage_shrink_ratio") = MultiStageRule{}.stage_shrink_ratio,
           py::arg("stage_regrow_m") = MultiStageRule{}.stage_regrow_m,
           py::arg("r_xy_floor_m") = MultiStageRule{}.r_xy_floor_m,
           py::arg("final_kb_over_ka") = MultiStageRule{}.final_kb_over_ka,
           py::arg("final_kc_over_ka") = MultiStageRule{}.final_kc_over_ka)
      .def_readwrite("factors", &MultiStageRule::factors, "selection factors of the ordinary stages")
      .def_readwrite("stage_shrink_ratio", &MultiStageRule::stage_shrink_ratio, "new stage at r_xy <= ratio x r0")
      .def_readwrite("stage_regrow_m", &MultiStageRule::stage_regrow_m, "new stage at r_xy >= r0 + this, m")
      .def_readwrite("r_xy_floor_m", &MultiStageRule::r_xy_floor_m, "no ordinary re-tuning below this, m")
      .def_readwrite("final_kb_over_ka", &MultiStageRule::final_kb_over_ka, "k_b / k_a of the final stage")
      .def_readwrite("final_kc_over_ka", &MultiStageRule::final_kc_over_ka, "k_c / k_a of the final stage")
      .def("__repr__", [](const MultiStageRule& r) {
        return "MultiStageRule(stage_shrink_ratio=" + fmt(r.stage_shrink_ratio) + ", stage_regrow_m=" +
               fmt(r.stage_regrow_m) + ", r_xy_floor_m=" + fmt(r.r_xy_floor_m) + ", final_kb_over_ka=" +
               fmt(r.final_kb_over_ka) + ", final_kc_over_ka=" + fmt(r.final_kc_over_ka) + ")";
      });

  py::class_<GuidanceConfig>(m, "GuidanceConfig", "Everything a Guidance is built from (paper defaults).")
      .def(py::init([](Scheme scheme, Tuning tuning, double theta_des, double zeta_des, double xi, double r_switch_m,
                       int n, int mm, const Gains& gains, const Gains& gains_phase2, const MultiStageRule& multistage,
                       const Limits& limits, const SingularityGuards& guards) {
             GuidanceConfig c;
             c.scheme = scheme;
             c.tuning = tuning;
             c.theta_des = theta_des;
             c.zeta_des = zeta_des;
             c.xi = xi;
             c.r_switch_m = r_switch_m;
             c.n = n;
             c.m = mm;
             c.gains = gains;
             c.gains_phase2 = gains_phase2;
             c.multistage = multistage;
             c.limits = limits;
             c.guards = guards;
             return c;
           }),
           py::kw_only(), py::arg("scheme") = Scheme::TwoPhase, py::arg("tuning") = Tuning::MultiStage,
           py::arg("theta_des") = GuidanceConfig{}.theta_des, py::arg("zeta_des") = 0.0, py::arg("xi") = 0.0,
           py::arg("r_switch_m") = GuidanceConfig{}.r_switch_m, py::arg("n") = 3, py::arg("m") = 5,
           py::arg("gains") = Gains{}, py::arg("gains_phase2") = Gains{}, py::arg("multistage") = MultiStageRule{},
           py::arg("limits") = Limits{}, py::arg("guards") = SingularityGuards{})
      .def_readwrite("scheme", &GuidanceConfig::scheme, "one- or two-phase")
      .def_readwrite("tuning", &GuidanceConfig::tuning, "fixed or multi-stage gains")
      .def_readwrite("theta_des", &GuidanceConfig::theta_des, "desired LOS elevation at touchdown, rad")
      .def_readwrite("zeta_des", &GuidanceConfig::zeta_des, "desired psi - alpha_t at touchdown, rad")
      .def_readwrite("xi", &GuidanceConfig::xi, "phase-1 LOS azimuth, rad")
      .def_readwrite("r_switch_m", &GuidanceConfig::r_switch_m, "phase switch range, m")
      .def_readwrite("n", &GuidanceConfig::n, "exponent numerator")
      .def_readwrite("m", &GuidanceConfig::m, "exponent denominator")
      .def_readwrite("gains", &GuidanceConfig::gains, "Fixed: one-phase or phase-1 gains")
      .def_readwrite("gains_phase2", &GuidanceConfig::gains_phase2, "Fixed, two-phase: phase-2 gains")
      .def_readwrite("multistage", &GuidanceConfig::multistage, "MultiStage: the rule")
      .def_readwrite("limits", &GuidanceConfig::limits, "Algorithm 1")
      .def_readwrite("guards", &GuidanceConfig::guards, "refusal thresholds")
      .def("__repr__", [](const GuidanceConfig& c) {
        return std::string("GuidanceConfig(scheme=") + (c.scheme == Scheme::TwoPhase ? "TwoPhase" : "OnePhase") +
               ", tuning=" + (c.tuning == Tuning::MultiStage ? "MultiStage" : "Fixed") + ", theta_des=" +
               fmt(c.theta_des) + ", zeta_des=" + fmt(c.zeta_des) + ", xi=" + fmt(c.xi) + ", r_switch_m=" +
               fmt(c.r_switch_m) + ", n=" + std::to_string(c.n) + ", m=" + std::to_string(c.m) + ")";
      });

  py::class_<ConfigCheck>(m, "ConfigCheck", "What validation found.")
      .def_readonly("code", &ConfigCheck::code, "Result.Ok or Result.ErrorInvalidConfig")
      .def_property_readonly("field", [](const ConfigCheck& c) { return std::string(c.field); }, "offending field")
      .def_property_readonly("message", [](const ConfigCheck& c) { return std::string(c.message); }, "why")
      .def("__repr__", [](const ConfigCheck& c) {
        return "ConfigCheck(code=" + std::string(result_name(c.code)) + ", field='" + c.field + "', message='" +
               c.message + "')";
      });
  m.def("validate_config", &validate_config, py::arg("config"), "Validates a config; names the first bad field.");
  m.def(
      "validate_law_params",
      [](const LawParams& p) { return validate_law_params(p); }, py::arg("params"),
      "Validates the parameters of a law evaluation; names the first bad field.");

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

  py::class_<VelocitySetpoint>(m, "VelocitySetpoint", "The velocity setpoint the rates integrate into.")
      .def(py::init([](double v_p, double alpha_p, double gamma) { return VelocitySetpoint{v_p, alpha_p, gamma}; }),
           py::kw_only(), py::arg("v_p") = 0.0, py::arg("alpha_p") = 0.0, py::arg("gamma") = 0.0)
      .def_readwrite("v_p", &VelocitySetpoint::v_p, "speed, m/s")
      .def_readwrite("alpha_p", &VelocitySetpoint::alpha_p, "heading, bearing from North, rad")
      .def_readwrite("gamma", &VelocitySetpoint::gamma, "flight-path angle, rad, positive climbing")
      .def("__repr__", [](const VelocitySetpoint& v) {
        return "VelocitySetpoint(v_p=" + fmt(v.v_p) + ", alpha_p=" + fmt(v.alpha_p) + ", gamma=" + fmt(v.gamma) + ")";
      });
  m.def(
      "integrate_rates",
      [](const VelocitySetpoint& sp, const Eigen::Vector3d& u, double dt_s, const Limits& limits) {
        if (!(std::isfinite(dt_s) && dt_s >= 0.0)) {
          throw py::value_error("dt_s must be finite and >= 0, got " + std::to_string(dt_s));
        }
        if (!u.allFinite()) throw py::value_error("u must be finite");
        if (!(std::isfinite(sp.v_p) && std::isfinite(sp.alpha_p) && std::isfinite(sp.gamma))) {
          throw py::value_error("setpoint must be finite");
        }
        const VelocitySetpoint next{sp.v_p + u(0) * dt_s, sp.alpha_p + u(1) * dt_s, sp.gamma + u(2) * dt_s};
        if (!(std::isfinite(next.v_p) && std::isfinite(next.alpha_p) && std::isfinite(next.gamma))) {
          throw py::value_error("dt_s too large: the integrated setpoint is not finite (dt_s=" + std::to_string(dt_s) +
                                ")");
        }
        return integrate_rates(sp, u, dt_s, limits);
      },
      py::arg("setpoint"), py::arg("u"), py::arg("dt_s"), py::arg("limits") = Limits{},
      "Integrates commanded rates over dt_s (Euler, Section VI), holding Algorithm 1's guards within the period. "
      "Raises ValueError on a non-finite or negative dt_s, a non-finite u or setpoint, or a dt_s that overflows.");
  m.def("velocity_ned", &velocity_ned, py::arg("setpoint"), "NED velocity of a setpoint, m/s.");
  m.def("acceleration_ned", &acceleration_ned, py::arg("setpoint"), py::arg("u"),
        "NED acceleration the rates u produce at the setpoint, m/s^2 (velocity feed-forward).");

  py::class_<Guidance>(m, "Guidance", "The stateful guidance law: build once from a config, step once per period.")
      .def(py::init([](const GuidanceConfig& c) {
             require_valid(c);
             return Guidance(c);
           }),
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
            if (g.set_xi(xi_rad) != Result::Ok) throw py::value_error("xi_rad must be finite, got " + std::to_string(xi_rad));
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
               repr_gains(g.gains()) + ")";
      });

  // ---- the ground vehicle's motion models (motion.hpp) ----
  py::enum_<MotionKind>(m, "MotionKind", "The ground vehicle's motion model.")
      .value("Stationary", MotionKind::Stationary)
      .value("Straight", MotionKind::Straight)
      .value("ConstantTurn", MotionKind::ConstantTurn)
      .value("SinusoidalTurn", MotionKind::SinusoidalTurn)
      .value("ConstantAcceleration", MotionKind::ConstantAcceleration)
      .value("Schedule", MotionKind::Schedule);
  py::class_<MotionSegment>(m, "MotionSegment", "One piece of a schedule: duration, speed rate, heading rate.")
      .def(py::init([](double d, double a, double w) { return MotionSegment{d, a, w}; }), py::kw_only(),
           py::arg("duration_s"), py::arg("accel_mps2") = 0.0, py::arg("turn_rate_rads") = 0.0)
      .def_readwrite("duration_s", &MotionSegment::duration_s, "s")
      .def_readwrite("accel_mps2", &MotionSegment::accel_mps2, "m/s^2")
      .def_readwrite("turn_rate_rads", &MotionSegment::turn_rate_rads, "rad/s")
      .def("__repr__", [](const MotionSegment& g) {
        return "MotionSegment(duration_s=" + fmt(g.duration_s) + ", accel_mps2=" + fmt(g.accel_mps2) +
               ", turn_rate_rads=" + fmt(g.turn_rate_rads) + ")";
      });
  py::class_<TargetMotion>(m, "TargetMotion", "A motion model of the ground vehicle, as plain data.")
      .def(py::init([](MotionKind kind, double speed, double heading, double turn, double amp, double omega,
                       double accel, double speed_max, const std::vector<MotionSegment>& segments) {
             if (segments.size() > static_cast<std::size_t>(kMaxMotionSegments)) {
               throw py::value_error("segments: at most " + std::to_string(kMaxMotionSegments) + " segments");
             }
             TargetMotion t;
             t.kind = kind;
             t.speed_mps = speed;
             t.heading_rad = heading;
             t.turn_rate_rads = turn;
             t.amplitude_rads = amp;
             t.omega_rads = omega;
             t.accel_mps2 = accel;
             t.speed_max_mps = speed_max;
             for (std::size_t k = 0; k < segments.size(); ++k) t.segments[k] = segments[k];
             t.segment_count = static_cast<int>(segments.size());
             return t;
           }),
           py::kw_only(), py::arg("kind") = MotionKind::Stationary, py::arg("speed_mps") = 0.0,
           py::arg("heading_rad") = 0.0, py::arg("turn_rate_rads") = 0.0, py::arg("amplitude_rads") = 0.0,
           py::arg("omega_rads") = 0.0, py::arg("accel_mps2") = 0.0, py::arg("speed_max_mps") = 1e9,
           py::arg("segments") = std::vector<MotionSegment>{})
      .def_readwrite("kind", &TargetMotion::kind, "the model")
      .def_readwrite("speed_mps", &TargetMotion::speed_mps, "initial speed, m/s")
      .def_readwrite("heading_rad", &TargetMotion::heading_rad, "initial heading, rad")
      .def_readwrite("turn_rate_rads", &TargetMotion::turn_rate_rads, "ConstantTurn: rad/s")
      .def_readwrite("amplitude_rads", &TargetMotion::amplitude_rads, "SinusoidalTurn: A, rad/s")
      .def_readwrite("omega_rads", &TargetMotion::omega_rads, "SinusoidalTurn: w, rad/s")
      .def_readwrite("accel_mps2", &TargetMotion::accel_mps2, "ConstantAcceleration: m/s^2")
      .def_readwrite("speed_max_mps", &TargetMotion::speed_max_mps, "speed ceiling, m/s")
      .def_property_readonly("segments", [](const TargetMotion& t) {
        return std::vector<MotionSegment>(t.segments.begin(), t.segments.begin() + t.segment_count);
      }, "Schedule: the segments")
      .def("__repr__", [](const TargetMotion& t) {
        return "TargetMotion(kind=" + std::to_string(static_cast<int>(t.kind)) + ", speed_mps=" + fmt(t.speed_mps) +
               ", heading_rad=" + fmt(t.heading_rad) + ", segments=" + std::to_string(t.segment_count) + ")";
      });
  py::class_<TargetRates>(m, "TargetRates", "The vehicle's rates the law reads.")
      .def(py::init([](double a, double b, double c) { return TargetRates{a, b, c}; }), py::kw_only(),
           py::arg("v_t_dot") = 0.0, py::arg("alpha_t_dot") = 0.0, py::arg("alpha_t_ddot") = 0.0)
      .def_readwrite("v_t_dot", &TargetRates::v_t_dot, "m/s^2")
      .def_readwrite("alpha_t_dot", &TargetRates::alpha_t_dot, "rad/s")
      .def_readwrite("alpha_t_ddot", &TargetRates::alpha_t_ddot, "rad/s^2");
  py::class_<TargetState>(m, "TargetState", "The vehicle's horizontal state.")
      .def(py::init([](double n, double e, double v, double a) { return TargetState{n, e, v, a}; }), py::kw_only(),
           py::arg("north_m") = 0.0, py::arg("east_m") = 0.0, py::arg("speed_mps") = 0.0, py::arg("heading_rad") = 0.0)
      .def_readwrite("north_m", &TargetState::north_m, "m")
      .def_readwrite("east_m", &TargetState::east_m, "m")
      .def_readwrite("speed_mps", &TargetState::speed_mps, "m/s")
      .def_readwrite("heading_rad", &TargetState::heading_rad, "rad (continuous, not wrapped)")
      .def("__repr__", [](const TargetState& t) {
        return "TargetState(north_m=" + fmt(t.north_m) + ", east_m=" + fmt(t.east_m) + ", speed_mps=" +
               fmt(t.speed_mps) + ", heading_rad=" + fmt(t.heading_rad) + ")";
      });
  m.def("target_rates", &target_rates, py::arg("motion"), py::arg("t_s"), py::arg("v_mps"),
        "The vehicle's rates at time t_s and speed v_mps.");
  m.def("target_initial", &target_initial, py::arg("motion"), py::arg("north_m") = 0.0, py::arg("east_m") = 0.0,
        "The vehicle's state at t = 0.");
  m.def("advance_target", &advance_target, py::arg("motion"), py::arg("state"), py::arg("t_s"), py::arg("dt_s"),
        "Advances the vehicle from t_s by dt_s (RK4).");
  m.def("validate_motion", [](const TargetMotion& t) {
        char message[160];
        const char* field = validate_motion(t, message, static_cast<int>(sizeof(message)));
        return py::make_tuple(std::string(field), std::string(message));
      }, py::arg("motion"), "(field, message) of the first problem, or ('', '') when valid.");

  // ---- the target estimator (target_estimator.hpp) ----
  py::class_<TargetEstimatorConfig>(m, "TargetEstimatorConfig", "The target estimator's tuning and measurement model.")
      .def(py::init([](double latency_s, double accel_noise, double turn_snap_noise, double pos_sigma_m,
                       double vel_sigma_mps, double heading_sigma_rad, double gate_pos_m, double gate_vel_mps,
                       double gate_heading_rad, double reset_after_s, double max_prediction_s) {
             return TargetEstimatorConfig{latency_s,  accel_noise,  turn_snap_noise,  pos_sigma_m,
                                          vel_sigma_mps, heading_sigma_rad, gate_pos_m, gate_vel_mps,
                                          gate_heading_rad, reset_after_s, max_prediction_s};
           }),
           py::kw_only(), py::arg("latency_s") = TargetEstimatorConfig{}.latency_s,
           py::arg("accel_noise") = TargetEstimatorConfig{}.accel_noise,
           py::arg("turn_snap_noise") = TargetEstimatorConfig{}.turn_snap_noise,
           py::arg("pos_sigma_m") = TargetEstimatorConfig{}.pos_sigma_m,
           py::arg("vel_sigma_mps") = TargetEstimatorConfig{}.vel_sigma_mps,
           py::arg("heading_sigma_rad") = TargetEstimatorConfig{}.heading_sigma_rad,
           py::arg("gate_pos_m") = TargetEstimatorConfig{}.gate_pos_m,
           py::arg("gate_vel_mps") = TargetEstimatorConfig{}.gate_vel_mps,
           py::arg("gate_heading_rad") = TargetEstimatorConfig{}.gate_heading_rad,
           py::arg("reset_after_s") = TargetEstimatorConfig{}.reset_after_s,
           py::arg("max_prediction_s") = TargetEstimatorConfig{}.max_prediction_s)
      .def_readwrite("latency_s", &TargetEstimatorConfig::latency_s, "a fix's age at reception when it gives none, s")
      .def_readwrite("accel_noise", &TargetEstimatorConfig::accel_noise, "w_a's spectral density, m/s^3/sqrt(Hz)")
      .def_readwrite("turn_snap_noise", &TargetEstimatorConfig::turn_snap_noise,
                     "w_w's spectral density, rad/s^4/sqrt(Hz)")
      .def_readwrite("pos_sigma_m", &TargetEstimatorConfig::pos_sigma_m, "position fix 1-sigma, m")
      .def_readwrite("vel_sigma_mps", &TargetEstimatorConfig::vel_sigma_mps, "velocity fix 1-sigma, m/s")
      .def_readwrite("heading_sigma_rad", &TargetEstimatorConfig::heading_sigma_rad, "heading fix 1-sigma, rad")
      .def_readwrite("gate_pos_m", &TargetEstimatorConfig::gate_pos_m, "position residual never gated, m")
      .def_readwrite("gate_vel_mps", &TargetEstimatorConfig::gate_vel_mps, "velocity residual never gated, m/s")
      .def_readwrite("gate_heading_rad", &TargetEstimatorConfig::gate_heading_rad, "heading residual never gated, rad")
      .def_readwrite("reset_after_s", &TargetEstimatorConfig::reset_after_s, "gated this long: restart, s")
      .def_readwrite("max_prediction_s", &TargetEstimatorConfig::max_prediction_s,
                     "the longest the model predicts across, s")
      .def("__repr__", [](const TargetEstimatorConfig& c) {
        return "TargetEstimatorConfig(latency_s=" + fmt(c.latency_s) + ", accel_noise=" + fmt(c.accel_noise) +
               ", turn_snap_noise=" + fmt(c.turn_snap_noise) + ", pos_sigma_m=" + fmt(c.pos_sigma_m) +
               ", vel_sigma_mps=" + fmt(c.vel_sigma_mps) + ", heading_sigma_rad=" + fmt(c.heading_sigma_rad) +
               ", gate_pos_m=" + fmt(c.gate_pos_m) + ", gate_vel_mps=" + fmt(c.gate_vel_mps) +
               ", gate_heading_rad=" + fmt(c.gate_heading_rad) + ", reset_after_s=" + fmt(c.reset_after_s) +
               ", max_prediction_s=" + fmt(c.max_prediction_s) + ")";
      });
  m.def("validate_target_estimator_config", &validate_target_estimator_config, py::arg("config"),
        "Validates a TargetEstimatorConfig; names the first bad field.");
  py::enum_<FixVerdict>(m, "FixVerdict", "What the target estimator did with a fix (negative: not used).")
      .value("Used", FixVerdict::Used)
      .value("Started", FixVerdict::Started)
      .value("Restarted", FixVerdict::Restarted)
      .value("Gated", FixVerdict::Gated)
      .value("NonFinite", FixVerdict::NonFinite)
      .value("OutOfOrder", FixVerdict::OutOfOrder)
      .value("InvalidConfig", FixVerdict::InvalidConfig)
      .def_property_readonly("used", [](FixVerdict v) { return static_cast<int>(v) >= 0; }, "the fix was used");
  py::class_<TargetEstimate>(m, "TargetEstimate", "The vehicle's state at one time, in the law's variables.")
      .def(py::init([](double t_s, double north_m, double east_m, double v_t, double alpha_t, double v_t_dot,
                       double alpha_t_dot, double alpha_t_ddot, double age_s) {
             return TargetEstimate{t_s, north_m, east_m, v_t, alpha_t, v_t_dot, alpha_t_dot, alpha_t_ddot, age_s};
           }),
           py::kw_only(), py::arg("t_s") = 0.0, py::arg("north_m") = 0.0, py::arg("east_m") = 0.0,
           py::arg("v_t") = 0.0, py::arg("alpha_t") = 0.0, py::arg("v_t_dot") = 0.0, py::arg("alpha_t_dot") = 0.0,
           py::arg("alpha_t_ddot") = 0.0, py::arg("age_s") = 0.0)
      .def_readonly("t_s", &TargetEstimate::t_s, "the time it is predicted to, s")
      .def_readonly("north_m", &TargetEstimate::north_m, "position North, m")
      .def_readonly("east_m", &TargetEstimate::east_m, "position East, m")
      .def_readonly("v_t", &TargetEstimate::v_t, "speed along the direction of motion, m/s")
      .def_readonly("alpha_t", &TargetEstimate::alpha_t, "heading of the motion, rad")
      .def_readonly("v_t_dot", &TargetEstimate::v_t_dot, "speed rate, m/s^2")
      .def_readonly("alpha_t_dot", &TargetEstimate::alpha_t_dot, "heading rate, rad/s")
      .def_readonly("alpha_t_ddot", &TargetEstimate::alpha_t_ddot, "heading acceleration, rad/s^2")
      .def_readonly("age_s", &TargetEstimate::age_s, "time since the newest fix used was taken, s")
      .def("__repr__", [](const TargetEstimate& e) {
        return "TargetEstimate(t_s=" + fmt(e.t_s) + ", north_m=" + fmt(e.north_m) + ", east_m=" + fmt(e.east_m) +
               ", v_t=" + fmt(e.v_t) + ", alpha_t=" + fmt(e.alpha_t) + ", v_t_dot=" + fmt(e.v_t_dot) +
               ", alpha_t_dot=" + fmt(e.alpha_t_dot) + ", alpha_t_ddot=" + fmt(e.alpha_t_ddot) + ", age_s=" +
               fmt(e.age_s) + ")";
      });
  py::class_<TargetEstimator>(m, "TargetEstimator",
                              "The ground vehicle's EKF (constant acceleration, constant turn jerk): fixes in, the "
                              "law's target variables out, predicted to the guidance's time.")
      .def(py::init([](const TargetEstimatorConfig& c) {
             const ConfigCheck check = validate_target_estimator_config(c);
             if (check.code != Result::Ok) raise_config_error(check);
             return TargetEstimator(c);
           }),
           py::arg("config") = TargetEstimatorConfig{}, "Raises ConfigError (with .code and .field) on a bad config.")
      .def(
          "update",
          [](TargetEstimator& e, double received_s, double north_m, double east_m,
             std::optional<std::array<double, 2>> vel_ne_mps, std::optional<double> heading_rad,
             std::optional<double> age_s) {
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
            return e.update(f);
          },
          py::arg("received_s"), py::arg("north_m"), py::arg("east_m"), py::arg("vel_ne_mps") = py::none(),
          py::arg("heading_rad") = py::none(), py::arg("age_s") = py::none(),
          "One fix, received at received_s and taken age_s earlier (default: config.latency_s). The verdict's "
          ".used says whether it was used; a bad fix is refused, never raised.")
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
          "state", [](const TargetEstimator& e) { return Eigen::Matrix<double, 8, 1>(e.state()); },
          "the state (n, e, v, alpha, omega, a, omega_dot, omega_ddot) at t_s, a copy")
      .def_property_readonly(
          "covariance", [](const TargetEstimator& e) { return Eigen::Matrix<double, 8, 8>(e.covariance()); },
          "its covariance, a copy")
      .def_property_readonly("gated", &TargetEstimator::gated, "fixes refused by the innovation gate")
      .def_property_readonly("resets", &TargetEstimator::resets, "restarts after reset_after_s of gated fixes")
      .def_property_readonly("gap_restarts", &TargetEstimator::gap_restarts,
                             "restarts after a gap past max_prediction_s")
      .def_property_readonly("rejected", &TargetEstimator::rejected, "fixes not used, for any reason");

  // ---- the final approach (final_approach.hpp) ----
  py::class_<FinalApproachConfig>(m, "FinalApproachConfig", "The final approach's shape, speeds and loops.")
      .def(py::init([](double theta_des, double zeta_des, double touchdown_r_xy_m, double touchdown_r_z_m,
                       double speed_mps, double shape, double track_ki, double track_int_max_m, double track_kd,
                       double lead_s, double lead_fade_rads2, double hold_m, double hold_min_m, double hold_err_m,
                       double hold_ease_s, double hold_max_s) {
             return FinalApproachConfig{theta_des,  zeta_des,      touchdown_r_xy_m, touchdown_r_z_m,
                                        speed_mps,  shape,         track_ki,         track_int_max_m,
                                        track_kd,   lead_s,        lead_fade_rads2,  hold_m,
                                        hold_min_m, hold_err_m,    hold_ease_s,      hold_max_s};
           }),
           py::kw_only(), py::arg("theta_des") = FinalApproachConfig{}.theta_des, py::arg("zeta_des") = 0.0,
           py::arg("touchdown_r_xy_m") = FinalApproachConfig{}.touchdown_r_xy_m,
           py::arg("touchdown_r_z_m") = FinalApproachConfig{}.touchdown_r_z_m,
           py::arg("speed_mps") = FinalApproachConfig{}.speed_mps, py::arg("shape") = FinalApproachConfig{}.shape,
           py::arg("track_ki") = FinalApproachConfig{}.track_ki,
           py::arg("track_int_max_m") = FinalApproachConfig{}.track_int_max_m,
           py::arg("track_kd") = FinalApproachConfig{}.track_kd, py::arg("lead_s") = FinalApproachConfig{}.lead_s,
           py::arg("lead_fade_rads2") = FinalApproachConfig{}.lead_fade_rads2,
           py::arg("hold_m") = FinalApproachConfig{}.hold_m, py::arg("hold_min_m") = FinalApproachConfig{}.hold_min_m,
           py::arg("hold_err_m") = FinalApproachConfig{}.hold_err_m,
           py::arg("hold_ease_s") = FinalApproachConfig{}.hold_ease_s,
           py::arg("hold_max_s") = FinalApproachConfig{}.hold_max_s)
      .def_readwrite("theta_des", &FinalApproachConfig::theta_des, "desired LOS elevation, rad")
      .def_readwrite("zeta_des", &FinalApproachConfig::zeta_des, "desired psi - alpha_t, rad")
      .def_readwrite("touchdown_r_xy_m", &FinalApproachConfig::touchdown_r_xy_m, "the box's r_xy, m")
      .def_readwrite("touchdown_r_z_m", &FinalApproachConfig::touchdown_r_z_m, "the box's |r_z|, m")
      .def_readwrite("speed_mps", &FinalApproachConfig::speed_mps, "closing speed at the box, m/s")
      .def_readwrite("shape", &FinalApproachConfig::shape, "the offset shrinks as (distance past the box)^shape")
      .def_readwrite("track_ki", &FinalApproachConfig::track_ki, "integral loop gain, 1/s")
      .def_readwrite("track_int_max_m", &FinalApproachConfig::track_int_max_m, "integral bound, m")
      .def_readwrite("track_kd", &FinalApproachConfig::track_kd, "damping, 1/s")
      .def_readwrite("lead_s", &FinalApproachConfig::lead_s, "feed-forward lead, s")
      .def_readwrite("lead_fade_rads2", &FinalApproachConfig::lead_fade_rads2, "lead fade, rad/s^2")
      .def_readwrite("hold_m", &FinalApproachConfig::hold_m, "hold window's far end before the box, m (0: off)")
      .def_readwrite("hold_min_m", &FinalApproachConfig::hold_min_m, "hold window's near end, m")
      .def_readwrite("hold_err_m", &FinalApproachConfig::hold_err_m, "hold when farther across the line, m")
      .def_readwrite("hold_ease_s", &FinalApproachConfig::hold_ease_s, "closing eased over this, s")
      .def_readwrite("hold_max_s", &FinalApproachConfig::hold_max_s, "holding in all at most, s")
      .def("__repr__", [](const FinalApproachConfig& c) {
        return "FinalApproachConfig(theta_des=" + fmt(c.theta_des) + ", zeta_des=" + fmt(c.zeta_des) +
               ", touchdown_r_xy_m=" + fmt(c.touchdown_r_xy_m) + ", touchdown_r_z_m=" + fmt(c.touchdown_r_z_m) +
               ", speed_mps=" + fmt(c.speed_mps) + ", shape=" + fmt(c.shape) + ", track_ki=" + fmt(c.track_ki) +
               ", track_int_max_m=" + fmt(c.track_int_max_m) + ", track_kd=" + fmt(c.track_kd) + ", lead_s=" +
               fmt(c.lead_s) + ", lead_fade_rads2=" + fmt(c.lead_fade_rads2) + ", hold_m=" + fmt(c.hold_m) +
               ", hold_min_m=" + fmt(c.hold_min_m) + ", hold_err_m=" + fmt(c.hold_err_m) + ", hold_ease_s=" +
               fmt(c.hold_ease_s) + ", hold_max_s=" + fmt(c.hold_max_s) + ")";
      });
  m.def("validate_final_approach_config", &validate_final_approach_config, py::arg("config"),
        "Validates a FinalApproachConfig; names the first bad field.");
  py::enum_<HoldEvent>(m, "HoldEvent", "What the final approach's hold gate did in a cycle.")
      .value("Unchanged", HoldEvent::Unchanged)
      .value("Holding", HoldEvent::Holding)
      .value("OnLineAgain", HoldEvent::OnLineAgain)
      .value("HeldTooLong", HoldEvent::HeldTooLong)
      .value("InsideHoldMin", HoldEvent::InsideHoldMin);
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
      .def(py::init([](const FinalApproachConfig& c) {
             const ConfigCheck check = validate_final_approach_config(c);
             if (check.code != Result::Ok) raise_config_error(check);
             return FinalApproach(c);
           }),
           py::arg("config") = FinalApproachConfig{}, "Raises ConfigError (with .code and .field) on a bad config.")
      .def(
          "start",
          [](FinalApproach& f, const TargetEstimate& deck, const Eigen::Vector3d& pos, const Eigen::Vector3d& vel,
             double min_speed_mps) {
            if (!(min_speed_mps >= 0.0) || !std::isfinite(min_speed_mps)) {
              throw py::value_error("min_speed_mps must be finite and >= 0, got " + std::to_string(min_speed_mps));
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
  // ---- phase 1's xi (xi_predictor.hpp) ----
  py::class_<XiPredictorConfig>(m, "XiPredictorConfig", "Phase 1's xi predictor: the touchdown's bearing at phase 2.")
      .def(py::init([](double zeta_des, double r_switch_m, double window_s, double min_closing_mps, double tau_s) {
             return XiPredictorConfig{zeta_des, r_switch_m, window_s, min_closing_mps, tau_s};
           }),
           py::kw_only(), py::arg("zeta_des") = 0.0, py::arg("r_switch_m") = XiPredictorConfig{}.r_switch_m,
           py::arg("window_s") = XiPredictorConfig{}.window_s,
           py::arg("min_closing_mps") = XiPredictorConfig{}.min_closing_mps,
           py::arg("tau_s") = XiPredictorConfig{}.tau_s)
      .def_readwrite("zeta_des", &XiPredictorConfig::zeta_des, "desired psi - alpha_t, rad")
      .def_readwrite("r_switch_m", &XiPredictorConfig::r_switch_m, "the guidance's phase switch range, m")
      .def_readwrite("window_s", &XiPredictorConfig::window_s, "the headings the line is fitted to, s")
      .def_readwrite("min_closing_mps", &XiPredictorConfig::min_closing_mps, "least closing speed for t_go, m/s")
      .def_readwrite("tau_s", &XiPredictorConfig::tau_s, "xi's smoothing time constant, s")
      .def("__repr__", [](const XiPredictorConfig& c) {
        return "XiPredictorConfig(zeta_des=" + fmt(c.zeta_des) + ", r_switch_m=" + fmt(c.r_switch_m) +
               ", window_s=" + fmt(c.window_s) + ", min_closing_mps=" + fmt(c.min_closing_mps) + ", tau_s=" +
               fmt(c.tau_s) + ")";
      });
  m.def("validate_xi_predictor_config", &validate_xi_predictor_config, py::arg("config"),
        "Validates an XiPredictorConfig; names the first bad field.");
  py::class_<XiPredictor>(m, "XiPredictor", "Phase 1's xi, cycle by cycle (use with Guidance.set_xi).")
      .def(py::init([](const XiPredictorConfig& c) {
             const ConfigCheck check = validate_xi_predictor_config(c);
             if (check.code != Result::Ok) raise_config_error(check);
             return XiPredictor(c);
           }),
           py::arg("config") = XiPredictorConfig{}, "Raises ConfigError (with .code and .field) on a bad config.")
      .def(
          "update",
          [](XiPredictor& x, double t_s, double alpha_t_rad, double r_xy_m, double r_xy_dot_mps, double dt_s) {
            double xi = 0.0;
            if (x.update(t_s, alpha_t_rad, r_xy_m, r_xy_dot_mps, dt_s, xi) != Result::Ok) {
              throw py::value_error("update: non-finite input");
            }
            return xi;
          },
          py::arg("t_s"), py::arg("alpha_t_rad"), py::arg("r_xy_m"), py::arg("r_xy_dot_mps"), py::arg("dt_s"),
          "One cycle: the deck's heading, the engagement's r_xy and r_xy_dot; xi, rad.")
      .def("reset", &XiPredictor::reset, "Forget the headings and xi.")
      .def_property_readonly("samples", &XiPredictor::samples, "headings held")
      .def_property_readonly("xi_rad", &XiPredictor::xi_rad, "the last xi, rad")
      .def_property_readonly("has_xi", &XiPredictor::has_xi, "an xi has been computed");

  // ---- the finish and the go-around (finish.hpp) ----
  py::class_<FinishConfig>(m, "FinishConfig", "The finish's descent and its contact test.")
      .def(py::init([](double descent_mps, double contact_height_m, double contact_vertical_mps) {
             return FinishConfig{descent_mps, contact_height_m, contact_vertical_mps};
           }),
           py::kw_only(), py::arg("descent_mps") = FinishConfig{}.descent_mps,
           py::arg("contact_height_m") = FinishConfig{}.contact_height_m,
           py::arg("contact_vertical_mps") = FinishConfig{}.contact_vertical_mps)
      .def_readwrite("descent_mps", &FinishConfig::descent_mps, "descent rate relative to the deck, m/s")
      .def_readwrite("contact_height_m", &FinishConfig::contact_height_m, "contact: this close above the deck, m")
      .def_readwrite("contact_vertical_mps", &FinishConfig::contact_vertical_mps,
                     "contact: slower than this vertically, m/s")
      .def("__repr__", [](const FinishConfig& c) {
        return "FinishConfig(descent_mps=" + fmt(c.descent_mps) + ", contact_height_m=" + fmt(c.contact_height_m) +
               ", contact_vertical_mps=" + fmt(c.contact_vertical_mps) + ")";
      });
  m.def("validate_finish_config", &validate_finish_config, py::arg("config"),
        "Validates a FinishConfig; names the first bad field.");
  py::class_<DeckSetpoint>(m, "DeckSetpoint", "A setpoint fixed to the deck (NED).")
      .def(py::init<>())
      .def_readonly("pos_ned", &DeckSetpoint::pos_ned, "m")
      .def_readonly("vel_ned", &DeckSetpoint::vel_ned, "m/s")
      .def_readonly("acc_ned", &DeckSetpoint::acc_ned, "m/s^2");
  py::class_<Finish>(m, "Finish", "The finish: match the deck, go down to its centre, contact.")
      .def(py::init([](const FinishConfig& c) {
             const ConfigCheck check = validate_finish_config(c);
             if (check.code != Result::Ok) raise_config_error(check);
             return Finish(c);
           }),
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
  py::class_<GoAroundConfig>(m, "GoAroundConfig", "The go-around's retry point and the flight to it.")
      .def(py::init([](double theta_des, double zeta_des, double back_m, double climb_m, double speed_mps,
                            double reach_share, double min_back_m) {
             return GoAroundConfig{theta_des, zeta_des, back_m, climb_m, speed_mps, reach_share, min_back_m};
           }),
           py::kw_only(), py::arg("theta_des") = GoAroundConfig{}.theta_des, py::arg("zeta_des") = 0.0,
           py::arg("back_m") = GoAroundConfig{}.back_m, py::arg("climb_m") = GoAroundConfig{}.climb_m,
           py::arg("speed_mps") = GoAroundConfig{}.speed_mps, py::arg("reach_share") = GoAroundConfig{}.reach_share,
           py::arg("min_back_m") = GoAroundConfig{}.min_back_m)
      .def_readwrite("theta_des", &GoAroundConfig::theta_des, "desired LOS elevation, rad")
      .def_readwrite("zeta_des", &GoAroundConfig::zeta_des, "desired psi - alpha_t, rad")
      .def_readwrite("back_m", &GoAroundConfig::back_m, "the retry point's range from the deck, m")
      .def_readwrite("climb_m", &GoAroundConfig::climb_m, "its least height above the deck, m")
      .def_readwrite("speed_mps", &GoAroundConfig::speed_mps, "horizontal speed relative to the deck at most, m/s")
      .def_readwrite("reach_share", &GoAroundConfig::reach_share,
                     "riding at the retry point asks at most this share of the autopilot's reach beyond the deck's")
      .def_readwrite("min_back_m", &GoAroundConfig::min_back_m, "the retry point's range on a tight turn at least, m")
      .def("__repr__", [](const GoAroundConfig& c) {
        return "GoAroundConfig(theta_des=" + fmt(c.theta_des) + ", zeta_des=" + fmt(c.zeta_des) + ", back_m=" +
               fmt(c.back_m) + ", climb_m=" + fmt(c.climb_m) + ", speed_mps=" + fmt(c.speed_mps) +
               ", reach_share=" + fmt(c.reach_share) + ", min_back_m=" + fmt(c.min_back_m) + ")";
      });
  m.def("validate_go_around_config", &validate_go_around_config, py::arg("config"),
        "Validates a GoAroundConfig; names the first bad field.");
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

  // ---- frames (engagement.hpp) ----
  m.def("engagement_from_ned", &engagement_from_ned, py::arg("uav_pos_ned_m"), py::arg("uav_velocity"),
        py::arg("target_pos_ned_m"), py::arg("v_t_mps"), py::arg("alpha_t_rad"), py::arg("target_rates"),
        "The engagement state from NED positions: the one place frames are converted.");
  m.def("polar_from_velocity_ned", &polar_from_velocity_ned, py::arg("vel_ned_mps"), py::arg("fallback_heading_rad"),
        "(v_p, alpha_p, gamma) of a NED velocity; the fallback heading when hovering.");

  // ---- the point-mass simulator (simulator.hpp) ----
  py::enum_<StopReason>(m, "StopReason", "Why a simulation stopped.")
      .value("Running", StopReason::Running)
      .value("Touchdown", StopReason::Touchdown)
      .value("TimeLimit", StopReason::TimeLimit)
      .value("GuidanceError", StopReason::GuidanceError)
      .value("BelowDeck", StopReason::BelowDeck);
  py::class_<SimConfig>(m, "SimConfig", "Everything a simulation is built from (paper Section IV start by default).")
      .def(py::init([](const GuidanceConfig& g, const TargetMotion& t, double r_xy0, double r_z0, double psi0,
                       double v_p0, double alpha_p0, double gamma0, double dt, int substeps, double t_max,
                       double td_xy, double td_z, bool record) {
             SimConfig c;
             c.guidance = g;
             c.target = t;
             c.r_xy0_m = r_xy0;
             c.r_z0_m = r_z0;
             c.psi0_rad = psi0;
             c.v_p0_mps = v_p0;
             c.alpha_p0_rad = alpha_p0;
             c.gamma0_rad = gamma0;
             c.control_period_s = dt;
             c.substeps = substeps;
             c.t_max_s = t_max;
             c.touchdown_r_xy_m = td_xy;
             c.touchdown_r_z_m = td_z;
             c.record = record;
             return c;
           }),
           py::kw_only(), py::arg("guidance") = GuidanceConfig{}, py::arg("target") = TargetMotion{},
           py::arg("r_xy0_m") = SimConfig{}.r_xy0_m, py::arg("r_z0_m") = SimConfig{}.r_z0_m,
           py::arg("psi0_rad") = SimConfig{}.psi0_rad, py::arg("v_p0_mps") = SimConfig{}.v_p0_mps,
           py::arg("alpha_p0_rad") = SimConfig{}.alpha_p0_rad, py::arg("gamma0_rad") = 0.0,
           py::arg("control_period_s") = SimConfig{}.control_period_s, py::arg("substeps") = 1,
           py::arg("t_max_s") = SimConfig{}.t_max_s, py::arg("touchdown_r_xy_m") = 0.3,
           py::arg("touchdown_r_z_m") = 0.3, py::arg("record") = true)
      .def_readwrite("guidance", &SimConfig::guidance, "the guidance config")
      .def_readwrite("target", &SimConfig::target, "the vehicle's motion model")
      .def_readwrite("r_xy0_m", &SimConfig::r_xy0_m, "initial horizontal range, m")
      .def_readwrite("r_z0_m", &SimConfig::r_z0_m, "initial vehicle minus UAV height, m")
      .def_readwrite("psi0_rad", &SimConfig::psi0_rad, "initial LOS azimuth, rad")
      .def_readwrite("v_p0_mps", &SimConfig::v_p0_mps, "initial UAV speed, m/s")
      .def_readwrite("alpha_p0_rad", &SimConfig::alpha_p0_rad, "initial UAV heading, rad")
      .def_readwrite("gamma0_rad", &SimConfig::gamma0_rad, "initial flight-path angle, rad")
      .def_readwrite("control_period_s", &SimConfig::control_period_s, "guidance period, s")
      .def_readwrite("substeps", &SimConfig::substeps, "RK4 steps per period")
      .def_readwrite("t_max_s", &SimConfig::t_max_s, "time limit, s")
      .def_readwrite("touchdown_r_xy_m", &SimConfig::touchdown_r_xy_m, "touchdown r_xy, m")
      .def_readwrite("touchdown_r_z_m", &SimConfig::touchdown_r_z_m, "touchdown |r_z|, m")
      .def_readwrite("record", &SimConfig::record, "keep a sample per period");
  m.def("validate_sim_config", &validate_sim_config, py::arg("config"), "Validates a SimConfig; names the field.");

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
      .def(py::init([](const SimConfig& c) {
             const ConfigCheck check = validate_sim_config(c);
             if (check.code != Result::Ok) raise_config_error(check);
             return std::make_unique<Simulator>(c);
           }),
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

  // ---- the landing controller ---------------------------------------------------------------------------------
  py::enum_<LandingState>(m, "LandingState", "The landing controller's state.")
      .value("Idle", LandingState::Idle, "not engaged yet")
      .value("Approach", LandingState::Approach, "the paper's guidance")
      .value("FinalApproach", LandingState::FinalApproach, "the deck-fixed line to the touchdown box")
      .value("Finish", LandingState::Finish, "matching the deck, going down onto it")
      .value("GoAround", LandingState::GoAround, "flying back out to the retry point")
      .value("Hold", LandingState::Hold, "holding position while the vehicle's data is stale")
      .value("Done", LandingState::Done, "contact: disarm")
      .value("Aborted", LandingState::Aborted, "given up: brake and hand back");
  py::enum_<LandingReason>(m, "LandingReason", "Why the landing controller's last transition happened.")
      .value("None_", LandingReason::None)
      .value("Engaged", LandingReason::Engaged)
      .value("FinalApproachRange", LandingReason::FinalApproachRange)
      .value("TouchdownBox", LandingReason::TouchdownBox)
      .value("Contact", LandingReason::Contact)
      .value("AnglesOffAt1m", LandingReason::AnglesOffAt1m)
      .value("TooFastAtBox", LandingReason::TooFastAtBox)
      .value("RangeGrewAfterSwitch", LandingReason::RangeGrewAfterSwitch)
      .value("LowAndWide", LandingReason::LowAndWide)
      .value("LostLine", LandingReason::LostLine)
      .value("FinishTimeout", LandingReason::FinishTimeout)
      .value("Retry", LandingReason::Retry)
      .value("RetriesUsedUp", LandingReason::RetriesUsedUp)
      .value("GoAroundTimeout", LandingReason::GoAroundTimeout)
      .value("TargetStale", LandingReason::TargetStale)
      .value("TargetBack", LandingReason::TargetBack)
      .value("TargetTimeout", LandingReason::TargetTimeout)
      .value("Resumed", LandingReason::Resumed)
      .value("SetpointRefused", LandingReason::SetpointRefused)
      .value("RangeGrowth", LandingReason::RangeGrowth)
      .value("ReseedStorm", LandingReason::ReseedStorm)
      .value("EstimateFailed", LandingReason::EstimateFailed);
  py::enum_<SetpointKind>(m, "SetpointKind", "What the caller sends this cycle.")
      .value("None_", SetpointKind::None, "nothing (Idle, Done, Aborted)")
      .value("Velocity", SetpointKind::Velocity, "velocity + acceleration")
      .value("PositionVelocity", SetpointKind::PositionVelocity, "position + velocity + acceleration")
      .value("Brake", SetpointKind::Brake, "hold pos_ned, velocity and acceleration zero");
  py::enum_<Refusal>(m, "Refusal", "Why the landing controller refused a setpoint.")
      .value("None_", Refusal::None)
      .value("Law", Refusal::Law, "the guidance refused the state (command.status)")
      .value("NonFinite", Refusal::NonFinite)
      .value("HorizontalSpeed", Refusal::HorizontalSpeed, "past max_speed_mps")
      .value("VerticalSpeed", Refusal::VerticalSpeed, "past max_vertical_mps")
      .value("Acceleration", Refusal::Acceleration, "past max_accel_mps2");
  py::enum_<LandingEvent>(m, "LandingEvent", py::arithmetic(), "Bits of LandingOutput.events.")
      .value("Reseeded", EventReseeded, "the reference was re-seeded from the measured state")
      .value("FinalHold", EventFinalHold, "the final approach's hold gate changed (line.hold)")
      .value("Refused", EventRefused, "a setpoint was refused (refusal): braking")
      .value("At1m", EventAt1m, "r_xy fell below 1 m: the approach angles were judged")
      .value("LawStepped", EventLawStepped, "the guidance ran (command and law_state valid)");

  py::class_<LandingConfig> landing_config(m, "LandingConfig",
                                           "Everything the landing controller is built from; keyword arguments set "
                                           "any field. The sub-configs' theta_des, zeta_des, r_switch_m and "
                                           "touchdown box are the controller's own (set from guidance and "
                                           "touchdown_r_*_m).");
  landing_config
      .def(py::init([](const py::kwargs& kw) { return with_fields(LandingConfig{}, kw, "LandingConfig"); }),
           "Defaults are the bridge's; keyword arguments set fields.")
      .def_readwrite("guidance", &LandingConfig::guidance)
      .def_readwrite("estimator", &LandingConfig::estimator)
      .def_readwrite("final_approach", &LandingConfig::final_approach)
      .def_readwrite("finish", &LandingConfig::finish)
      .def_readwrite("go_around", &LandingConfig::go_around)
      .def_readwrite("xi", &LandingConfig::xi);
#define LG_FIELD(name, doc) landing_config.def_readwrite(#name, &LandingConfig::name, doc)
  LG_FIELD(control_period_s, "the rate integration's step, s");
  LG_FIELD(xi_follows_target, "phase 1's xi from the XiPredictor");
  LG_FIELD(law_position_reference, "the law's UAV position: the reference's (else the measured)");
  LG_FIELD(send_position, "PositionVelocity setpoints throughout (else Velocity)");
  LG_FIELD(uav_lead, "the UAV's measurement brought to the cycle's time");
  LG_FIELD(engage_speed_mps, "the reference's least speed at a seed, m/s");
  LG_FIELD(reseed_m, "re-seed when the reference is this far from the UAV, m");
  LG_FIELD(reach_xy_mps2, "the law's horizontal acceleration within this, m/s^2");
  LG_FIELD(reach_z_mps2, "the law's vertical acceleration within this, m/s^2");
  LG_FIELD(final_approach_m, "the final approach below this r_xy (0: none), m");
  LG_FIELD(final_track_kp, "Velocity setpoints' pull toward the line's point, 1/s");
  LG_FIELD(final_lost_m, "the final approach lost past this from its point, m");
  LG_FIELD(touchdown_r_xy_m, "the touchdown box's r_xy, m");
  LG_FIELD(touchdown_r_z_m, "the touchdown box's |r_z|, m");
  LG_FIELD(max_touchdown_speed_mps, "relative speed at the box above this: go around, m/s");
  LG_FIELD(finish_timeout_s, "no contact within this of the box: go around, s");
  LG_FIELD(go_around_angle_rad, "approach angle errors at r_xy = 1 m above this: go around, rad");
  LG_FIELD(go_around_height_m, "lower than this above the deck while wide: go around, m");
  LG_FIELD(go_around_r_xy_m, "wide: farther than this (x max(1, 1/tan(theta_des))), m");
  LG_FIELD(go_around_timeout_s, "the retry point within this, s");
  LG_FIELD(retries, "go-arounds that retry");
  LG_FIELD(retry_on_line, "a retry flies the final approach from the retry point (else the guidance again)");
  LG_FIELD(retry_speed_mps, "the final approach's closing speed from the retry point, m/s");
  LG_FIELD(phase2_max_r_xy_m, "r_xy past this after the phase switch: go around, m");
  LG_FIELD(stale_target_s, "no fix for this long: hold, s");
  LG_FIELD(target_timeout_s, "and abort when it goes on this long, s");
  LG_FIELD(refuse_timeout_s, "refused setpoints for this long: abort, s");
  LG_FIELD(reseed_storm, "this many re-seeds within reseed_storm_s: abort (0: off)");
  LG_FIELD(reseed_storm_s, "s");
  LG_FIELD(range_growth_m, "the range grown this far past its least: abort, m");
  LG_FIELD(max_speed_mps, "the envelope: horizontal speed, m/s");
  LG_FIELD(max_vertical_mps, "the envelope: vertical speed, m/s");
  LG_FIELD(max_accel_mps2, "the envelope: acceleration, m/s^2");
#undef LG_FIELD
  landing_config.def("__repr__", [](const LandingConfig& c) {
    return "LandingConfig(final_approach_m=" + fmt(c.final_approach_m) + ", retries=" + std::to_string(c.retries) +
           ", ...)";
  });
  m.def("validate_landing_config", &validate_landing_config, py::arg("config"),
        "Validates a LandingConfig; names the first bad field (sub-configs dotted: 'final_approach.shape').");

  py::class_<UavMeasurement>(m, "UavMeasurement", "The UAV's measurement for one cycle (local NED).")
      .def(py::init([](double t_s, const Eigen::Vector3d& pos, const Eigen::Vector3d& vel, double age_s) {
             return UavMeasurement{t_s, pos, vel, age_s};
           }),
           py::kw_only(), py::arg("t_s"), py::arg("pos_ned"), py::arg("vel_ned"), py::arg("age_s") = 0.0)
      .def_readwrite("t_s", &UavMeasurement::t_s, "the cycle's time, s")
      .def_readwrite("pos_ned", &UavMeasurement::pos_ned, "m")
      .def_readwrite("vel_ned", &UavMeasurement::vel_ned, "m/s")
      .def_readwrite("age_s", &UavMeasurement::age_s, "how old they are at t_s, s");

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
             const ConfigCheck check = validate_landing_config(c);
             if (check.code != Result::Ok) raise_config_error(check);
             return LandingController(c);
           }),
           py::arg("config") = py::none(),
           "None: LandingConfig()'s defaults. Raises ConfigError (with .code and .field) on a bad config.")
      .def(
          "add_fix",
          [](LandingController& lc, double received_s, double north_m, double east_m,
             std::optional<std::array<double, 2>> vel_ne_mps, std::optional<double> heading_rad,
             std::optional<double> age_s) {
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
            return lc.add_fix(f);
          },
          py::arg("received_s"), py::arg("north_m"), py::arg("east_m"), py::arg("vel_ne_mps") = py::none(),
          py::arg("heading_rad") = py::none(), py::arg("age_s") = py::none(),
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
            if (r == Result::ErrorNonFiniteInput) throw py::value_error("engage: a non-finite measurement");
            if (r != Result::Ok) throw std::runtime_error(std::string("engage: ") + result_message(r));
          },
          py::arg("uav"), "Starts the landing where the UAV is. RuntimeError without an estimate of the vehicle.")
      .def(
          "resume",
          [](LandingController& lc, const UavMeasurement& uav) {
            const Result r = lc.resume(uav);
            if (r == Result::ErrorNonFiniteInput) throw py::value_error("resume: a non-finite measurement");
            if (r != Result::Ok) throw std::runtime_error(std::string("resume: ") + result_message(r));
          },
          py::arg("uav"), "A new engagement after the caller's outage: Approach, reason Resumed.")
      .def(
          "step",
          [](LandingController& lc, const UavMeasurement& uav) {
            LandingOutput out;
            const Result r = lc.step(uav, out);
            if (r == Result::ErrorNonFiniteInput) throw py::value_error("step: a non-finite measurement");
            if (r != Result::Ok) throw std::runtime_error(std::string("step: ") + result_message(r));
            return out;
          },
          py::arg("uav"), "One cycle: the setpoint to send and the state.")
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

  // ---- the autopilot model and the closed-loop landing (LandingSim) ------------------------------------------
  py::class_<AutopilotConfig> autopilot_config(m, "AutopilotConfig",
      "ArduCopter's GUIDED position controller and SITL's airframe, as firmware_sim has them (parameter names in "
      "the fields' docs); keyword arguments set any field.");
  autopilot_config.def(py::init([](const py::kwargs& kw) {
    return with_fields(AutopilotConfig{}, kw, "AutopilotConfig");
  }),
                       "Defaults are firmware_sim's (ArduCopter 4.8 SITL's).");
  autopilot_config.def_readwrite("guid_timeout_s", &AutopilotConfig::guid_timeout_s,
      "GUID_TIMEOUT: a setpoint older than this is stopped (at least 0.1 s)");
  autopilot_config.def_readwrite("guid_no_position_xy", &AutopilotConfig::guid_no_position_xy,
      "GUID_OPTIONS bit 4: no horizontal position correction of velocities");
  autopilot_config.def_readwrite("guid_no_velocity_xy", &AutopilotConfig::guid_no_velocity_xy,
      "GUID_OPTIONS bit 5: no horizontal velocity correction either");
  autopilot_config.def_readwrite("wp_speed_mps", &AutopilotConfig::wp_speed_mps,
      "WPNAV_SPEED [WP_SPD]: horizontal speed of the position correction");
  autopilot_config.def_readwrite("wp_speed_up_mps", &AutopilotConfig::wp_speed_up_mps, "WPNAV_SPEED_UP [WP_SPD_UP]");
  autopilot_config.def_readwrite("wp_speed_dn_mps", &AutopilotConfig::wp_speed_dn_mps, "WPNAV_SPEED_DN [WP_SPD_DN]");
  autopilot_config.def_readwrite("wp_accel_mps2", &AutopilotConfig::wp_accel_mps2,
      "WPNAV_ACCEL [WP_ACC]: horizontal shaping's acceleration");
  autopilot_config.def_readwrite("wp_accel_z_mps2", &AutopilotConfig::wp_accel_z_mps2,
      "WPNAV_ACCEL_Z [WP_ACC_Z]: vertical shaping's acceleration");
  autopilot_config.def_readwrite("psc_pos_xy_p", &AutopilotConfig::psc_pos_xy_p, "PSC_POSXY_P [PSC_NE_POS_P], 1/s");
  autopilot_config.def_readwrite("psc_vel_xy_p", &AutopilotConfig::psc_vel_xy_p, "PSC_VELXY_P [PSC_NE_VEL_P], 1/s");
  autopilot_config.def_readwrite("psc_vel_xy_i", &AutopilotConfig::psc_vel_xy_i, "PSC_VELXY_I [PSC_NE_VEL_I], 1/s^2");
  autopilot_config.def_readwrite("psc_vel_xy_d", &AutopilotConfig::psc_vel_xy_d, "PSC_VELXY_D [PSC_NE_VEL_D]");
  autopilot_config.def_readwrite("psc_vel_xy_imax_mps2", &AutopilotConfig::psc_vel_xy_imax_mps2,
      "PSC_VELXY_IMAX [PSC_NE_VEL_IMAX] (1000 cm/s^2)");
  autopilot_config.def_readwrite("psc_vel_xy_filt_hz", &AutopilotConfig::psc_vel_xy_filt_hz,
      "the velocity PID's error and derivative filters, Hz");
  autopilot_config.def_readwrite("psc_pos_z_p", &AutopilotConfig::psc_pos_z_p, "PSC_POSZ_P [PSC_D_POS_P], 1/s");
  autopilot_config.def_readwrite("psc_vel_z_p", &AutopilotConfig::psc_vel_z_p, "PSC_VELZ_P [PSC_D_VEL_P], 1/s");
  autopilot_config.def_readwrite("psc_vel_z_filt_hz", &AutopilotConfig::psc_vel_z_filt_hz, "its error filter, Hz");
  autopilot_config.def_readwrite("psc_acc_z_p", &AutopilotConfig::psc_acc_z_p,
      "PSC_ACCZ_P x 0.1 [PSC_D_ACC_P]: throttle per m/s^2");
  autopilot_config.def_readwrite("psc_acc_z_i", &AutopilotConfig::psc_acc_z_i,
      "PSC_ACCZ_I x 0.1 [PSC_D_ACC_I]: throttle per m/s^2 s");
  autopilot_config.def_readwrite("psc_acc_z_imax", &AutopilotConfig::psc_acc_z_imax,
      "its I term's limit (at least the hover throttle), throttle");
  autopilot_config.def_readwrite("psc_acc_z_filt_hz", &AutopilotConfig::psc_acc_z_filt_hz, "its error filter, Hz");
  autopilot_config.def_readwrite("psc_jerk_xy_mps3", &AutopilotConfig::psc_jerk_xy_mps3, "PSC_JERK_XY [PSC_JERK_NE]");
  autopilot_config.def_readwrite("psc_jerk_z_mps3", &AutopilotConfig::psc_jerk_z_mps3, "PSC_JERK_Z [PSC_JERK_D]");
  autopilot_config.def_readwrite("angle_max_rad", &AutopilotConfig::angle_max_rad,
      "ANGLE_MAX [ATC_ANGLE_MAX]: the lean-angle limit, rad");
  autopilot_config.def_readwrite("atc_input_tc_s", &AutopilotConfig::atc_input_tc_s,
      "ATC_INPUT_TC: the attitude command model's time constant");
  autopilot_config.def_readwrite("atc_accel_max_radss", &AutopilotConfig::atc_accel_max_radss,
      "ATC_ACCEL_R_MAX (110000 cdeg/s^2), rad/s^2");
  autopilot_config.def_readwrite("mot_thst_hover", &AutopilotConfig::mot_thst_hover,
      "MOT_THST_HOVER: SITL's copter's hover throttle");
  autopilot_config.def_readwrite("mot_thst_expo", &AutopilotConfig::mot_thst_expo,
      "MOT_THST_EXPO: the thrust curve (1 - e) t + e t^2");
  autopilot_config.def_readwrite("sim_att_tc_s", &AutopilotConfig::sim_att_tc_s,
      "SIM_ATT_TC: the tilt's lag behind the attitude target");
  autopilot_config.def_readwrite("sim_thr_tc_s", &AutopilotConfig::sim_thr_tc_s,
      "SIM_THR_TC: the thrust's lag behind the throttle");
  autopilot_config.def_readwrite("sim_drag_mcoef_per_s", &AutopilotConfig::sim_drag_mcoef_per_s,
      "SIM_DRAG_MCOEF: rotor momentum drag, 1/s");
  autopilot_config.def_readwrite("sim_drag_bcoef_kgm2", &AutopilotConfig::sim_drag_bcoef_kgm2,
      "SIM_DRAG_BCOEF: body drag's ballistic coefficient (0: none), kg/m^2");
  autopilot_config.def_readwrite("air_density_kgm3", &AutopilotConfig::air_density_kgm3, "rho of the body drag");
  autopilot_config.def_readwrite("wind_north_mps", &AutopilotConfig::wind_north_mps,
      "the wind's velocity (where it blows to), m/s");
  autopilot_config.def_readwrite("wind_east_mps", &AutopilotConfig::wind_east_mps, "");
  m.def("validate_autopilot_config", &validate_autopilot_config, py::arg("config"),
        "Validates an AutopilotConfig; names the first bad field.");
  py::enum_<LandingSimStop>(m, "LandingSimStop", "Why a LandingSim run stopped.")
      .value("Running", LandingSimStop::Running)
      .value("Landed", LandingSimStop::Landed, "the controller is Done (contact)")
      .value("Aborted", LandingSimStop::Aborted, "the controller gave up")
      .value("TimeLimit", LandingSimStop::TimeLimit)
      .value("BelowDeck", LandingSimStop::BelowDeck, "the UAV went below the deck's height off the deck")
      .value("ContactMissed", LandingSimStop::ContactMissed, "on the deck without the controller's Done")
      .value("ControllerError", LandingSimStop::ControllerError)
      .value("InvalidConfig", LandingSimStop::InvalidConfig);
  py::class_<LandingSimConfig> landing_sim_config(m, "LandingSimConfig",
      "A closed-loop landing: the controller, the autopilot model, the vehicle, the links; keyword arguments set any "
      "field.");
  landing_sim_config.def(py::init([](const py::kwargs& kw) {
    return with_fields(LandingSimConfig{}, kw, "LandingSimConfig");
  }),
                         "Defaults: the bridge's landing, firmware_sim's autopilot, links of SITL's order.");
  landing_sim_config.def_readwrite("controller", &LandingSimConfig::controller,
      "the landing (its control_period_s is set from control_rate_hz)");
  landing_sim_config.def_readwrite("autopilot", &LandingSimConfig::autopilot, "the autopilot and airframe");
  landing_sim_config.def_readwrite("autopilot_reach", &LandingSimConfig::autopilot_reach,
      "the law's accelerations within the autopilot's (the bridge's read_reach)");
  landing_sim_config.def_readwrite("target", &LandingSimConfig::target, "the vehicle's motion");
  landing_sim_config.def_readwrite("target_north_m", &LandingSimConfig::target_north_m, "its start, m");
  landing_sim_config.def_readwrite("target_east_m", &LandingSimConfig::target_east_m, "");
  landing_sim_config.def_readwrite("deck_size_m", &LandingSimConfig::deck_size_m,
      "the deck's side (firmware_sim's SIM_SHIP_DSIZE), m");
  landing_sim_config.def_readwrite("uav_pos_ned", &LandingSimConfig::uav_pos_ned, "the UAV's start, m");
  landing_sim_config.def_readwrite("uav_vel_ned", &LandingSimConfig::uav_vel_ned, "m/s");
  landing_sim_config.def_readwrite("control_rate_hz", &LandingSimConfig::control_rate_hz, "the controller's rate, Hz");
  landing_sim_config.def_readwrite("physics_dt_s", &LandingSimConfig::physics_dt_s,
      "the autopilot model's and the vehicle's step, s (firmware_sim's)");
  landing_sim_config.def_readwrite("fix_rate_hz", &LandingSimConfig::fix_rate_hz, "the vehicle's fixes, Hz");
  landing_sim_config.def_readwrite("fix_latency_s", &LandingSimConfig::fix_latency_s,
      "from a fix's time to its reception, s");
  landing_sim_config.def_readwrite("fix_velocity", &LandingSimConfig::fix_velocity,
      "fixes carry the vehicle's velocity ...");
  landing_sim_config.def_readwrite("fix_heading", &LandingSimConfig::fix_heading, "... and heading");
  landing_sim_config.def_readwrite("fix_pos_sigma_m", &LandingSimConfig::fix_pos_sigma_m, "position (each axis), m");
  landing_sim_config.def_readwrite("fix_vel_sigma_mps", &LandingSimConfig::fix_vel_sigma_mps,
      "velocity (each axis), m/s");
  landing_sim_config.def_readwrite("fix_heading_sigma_rad", &LandingSimConfig::fix_heading_sigma_rad, "heading, rad");
  landing_sim_config.def_readwrite("uav_rate_hz", &LandingSimConfig::uav_rate_hz,
      "the UAV's telemetry, Hz (LOCAL_POSITION_NED)");
  landing_sim_config.def_readwrite("uav_latency_s", &LandingSimConfig::uav_latency_s,
      "from its time to its reception, s");
  landing_sim_config.def_readwrite("uav_pos_sigma_m", &LandingSimConfig::uav_pos_sigma_m,
      "its 1-sigma noise: position (each axis), m");
  landing_sim_config.def_readwrite("uav_vel_sigma_mps", &LandingSimConfig::uav_vel_sigma_mps,
      "velocity (each axis), m/s");
  landing_sim_config.def_readwrite("below_deck_m", &LandingSimConfig::below_deck_m,
      "a UAV this far below the deck's height (off the deck): stopped, m");
  landing_sim_config.def_readwrite("contact_timeout_s", &LandingSimConfig::contact_timeout_s,
      "on the deck this long without the controller's Done: stopped, s");
  landing_sim_config.def_readwrite("t_max_s", &LandingSimConfig::t_max_s, "the run's time limit, s");
  landing_sim_config.def_readwrite("seed", &LandingSimConfig::seed, "the noise's");
  m.def("validate_landing_sim_config", &validate_landing_sim_config, py::arg("config"),
        "Validates a LandingSimConfig; names the first bad field (sub-configs: controller, autopilot, target).");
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
      .def(py::init([](const LandingSimConfig& c) {
             const ConfigCheck check = validate_landing_sim_config(c);
             if (check.code != Result::Ok) raise_config_error(check);
             return std::make_unique<LandingSim>(c);
           }),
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
