// landguide — umbrella header: the law, the gain selection and the stateful guidance.
#pragma once

#include "landguide/gain_selection.hpp"
#include "landguide/guidance.hpp"
#include "landguide/law.hpp"
#include "landguide/result.hpp"
#include "landguide/setpoint.hpp"
#include "landguide/version.hpp"
