// landguide — the one place where NED positions and velocities become the law's engagement variables.
//
// NED: x North, y East, z Down, m and m/s. The law's frame (NOTES) is x North, y East, z Up, so heights are -down.
#pragma once

#include <Eigen/Core>

#include "landguide/law.hpp"
#include "landguide/motion.hpp"
#include "landguide/setpoint.hpp"

namespace landguide {

//! The engagement state from the UAV's NED position and velocity (as speed, heading, flight-path angle) and the
//! vehicle's NED position, speed, heading and rates: r_xy = |horizontal offset|, r_z = vehicle height minus UAV
//! height, psi = bearing of the vehicle from the UAV.
EngagementState engagement_from_ned(const Eigen::Vector3d& uav_pos_ned_m, const VelocitySetpoint& uav_velocity,
                                    const Eigen::Vector3d& target_pos_ned_m, double v_t_mps, double alpha_t_rad,
                                    const TargetRates& target_rates) noexcept;

//! Speed, heading and flight-path angle of a NED velocity; the heading is fallback_heading_rad when the horizontal
//! speed is below 1e-6 m/s (hovering: the heading is undefined).
VelocitySetpoint polar_from_velocity_ned(const Eigen::Vector3d& vel_ned_mps, double fallback_heading_rad) noexcept;

}  // namespace landguide
