// landguide — from commanded rates to a velocity setpoint (the paper's Section VI), in one place for the
// simulator and the bridge alike.
#pragma once

#include <Eigen/Core>

#include "landguide/law.hpp"

namespace landguide {

//! The velocity setpoint the commanded rates integrate into: speed, heading and flight-path angle.
#define LANDGUIDE_VELOCITY_SETPOINT_FIELDS(P, S)                                                               \
  P(double, v_p, 0.0, "m/s", range::any(), "speed (>= 0)")                                                    \
  P(double, alpha_p, 0.0, "rad", range::any(), "heading, bearing from North, in (-pi, pi]")                   \
  P(double, gamma, 0.0, "rad", range::any(), "flight-path angle, positive climbing")
struct VelocitySetpoint {
  LANDGUIDE_DECLARE_PARAMS(LANDGUIDE_VELOCITY_SETPOINT_FIELDS)
};
LANDGUIDE_DECLARE_TABLE(VelocitySetpoint, LANDGUIDE_VELOCITY_SETPOINT_FIELDS, "the velocity setpoint the rates integrate into")

//! Integrates the commanded rates u = (v_p_dot, alpha_p_dot, gamma_dot) over dt_s (explicit Euler, as the paper
//! integrates its commands), keeping Algorithm 1's guards within the period: integration does not take v_p below
//! min(v_p, M1) nor |gamma| past max(|gamma|, acos(M2)); alpha_p is wrapped. Non-finite input, or a dt_s so large
//! that the result would not be finite, leaves sp unchanged.
VelocitySetpoint integrate_rates(const VelocitySetpoint& sp, const Eigen::Vector3d& u, double dt_s,
                                 const Limits& limits) noexcept;

//! Algorithm 1's guards held over a period that took the setpoint from `before` to `after`: v_p not below
//! min(before.v_p, M1), |gamma| not past max(|before.gamma|, acos(M2)), alpha_p wrapped. integrate_rates and the
//! simulator's RK4 step both end with it.
VelocitySetpoint hold_guards(const VelocitySetpoint& before, VelocitySetpoint after, const Limits& limits) noexcept;

//! NED velocity of a setpoint: (v cos(gamma) cos(alpha), v cos(gamma) sin(alpha), -v sin(gamma)), m/s.
Eigen::Vector3d velocity_ned(const VelocitySetpoint& sp) noexcept;

//! NED acceleration that the rates u produce at sp: the derivative of velocity_ned along u, m/s^2
//! (the feed-forward of a velocity setpoint).
Eigen::Vector3d acceleration_ned(const VelocitySetpoint& sp, const Eigen::Vector3d& u) noexcept;

}  // namespace landguide
