// landguide/gain_selection.hpp: Section III-D's criteria, and the automatic gain selection.
#include "tables.hpp"

namespace lgpy {

void bind_gain_selection(py::module_& m) {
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
  bind_struct<GainFactors>(m, "GainFactors");
  m.def("select_gains",
        static_cast<Gains (*)(const EngagementState&, const LawParams&, const GainFactors&, double) noexcept>(
            &select_gains),
        py::arg("state0"), py::arg("params"), py::arg("factors") = GainFactors{}, py::arg("r_xy_floor_m") = 0.0,
        "Gains selected at a stage's start state by Section III-D.");
}

}  // namespace lgpy
