// landguide/engagement.hpp: the one place NED positions become the law's engagement variables.
#include "tables.hpp"

namespace lgpy {

void bind_engagement(py::module_& m) {
  m.def("engagement_from_ned", &engagement_from_ned, py::arg("uav_pos_ned_m"), py::arg("uav_velocity"),
        py::arg("target_pos_ned_m"), py::arg("v_t_mps"), py::arg("alpha_t_rad"), py::arg("target_rates"),
        "The engagement state from NED positions: the one place frames are converted.");
  m.def("polar_from_velocity_ned", &polar_from_velocity_ned, py::arg("vel_ned_mps"), py::arg("fallback_heading_rad"),
        "(v_p, alpha_p, gamma) of a NED velocity; the fallback heading when hovering.");
}

}  // namespace lgpy
