// landguide — umbrella header: the law, the gain selection, the stateful guidance, the setpoint integration, the
// vehicle's motion models, the point-mass engagement simulator, the target estimator, phase 1's xi predictor, the
// final approach, the finish and the go-around.
#pragma once

#include "landguide/autopilot_model.hpp"
#include "landguide/engagement.hpp"
#include "landguide/final_approach.hpp"
#include "landguide/finish.hpp"
#include "landguide/gain_selection.hpp"
#include "landguide/guidance.hpp"
#include "landguide/landing_controller.hpp"
#include "landguide/landing_sim.hpp"
#include "landguide/law.hpp"
#include "landguide/motion.hpp"
#include "landguide/result.hpp"
#include "landguide/sensors.hpp"
#include "landguide/setpoint.hpp"
#include "landguide/simulator.hpp"
#include "landguide/target_estimator.hpp"
#include "landguide/version.hpp"
#include "landguide/xi_predictor.hpp"
