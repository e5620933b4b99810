// landguide/autopilot_model.hpp: ArduCopter's GUIDED in the air and SITL's airframe, as the simulator's model.
#include "tables.hpp"

namespace lgpy {

void bind_autopilot_model(py::module_& m) {
  bind_config<AutopilotConfig>(m, "AutopilotConfig", &validate_autopilot_config, "validate_autopilot_config");
}

}  // namespace lgpy
