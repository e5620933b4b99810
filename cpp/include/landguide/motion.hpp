// landguide — the ground vehicle's motion models, in one place for the simulator, firmware_sim's ground vehicle and
// the bridge's scenario target source (bound to Python as landguide.TargetMotion).
//
// The vehicle moves on the horizontal plane, x North, y East. Its state is position, speed and heading; a model
// gives the speed rate and heading rate (and the heading acceleration the law needs) as functions of time.
// No call here allocates.
#pragma once

#include <array>

#include "landguide/params.hpp"

namespace landguide {

//! Which motion model.
#define LANDGUIDE_MOTION_KIND_VALUES(V)                                                                        \
  V(Stationary, 0, "never moves")                                                                             \
  V(Straight, 1, "constant speed and heading")                                                                \
  V(ConstantTurn, 2, "constant speed, alpha_t_dot = turn_rate_rads (a circle)")                               \
  V(SinusoidalTurn, 3, "constant speed, alpha_t_dot = amplitude_rads sin(omega_rads t)")                      \
  V(ConstantAcceleration, 4, "constant heading, v_t_dot = accel_mps2 (speed kept within [0, speed_max_mps])")  \
  V(Schedule, 5, "piecewise-constant speed rate and turn rate, segment after segment")
enum class MotionKind : int { LANDGUIDE_MOTION_KIND_VALUES(LANDGUIDE_ENUM_VALUE_) };
LANDGUIDE_DECLARE_CHOICE(MotionKind, LANDGUIDE_MOTION_KIND_VALUES)

//! One piece of a Schedule: for duration_s, the speed changes at accel_mps2 and the heading at turn_rate_rads.
#define LANDGUIDE_MOTION_SEGMENT_PARAMS(P, S)                                                                  \
  P(double, duration_s, 0.0, "s", range::positive(), "how long the segment lasts")                            \
  P(double, accel_mps2, 0.0, "m/s^2", range::finite(), "speed rate")                                          \
  P(double, turn_rate_rads, 0.0, "rad/s", range::finite(), "heading rate")
struct MotionSegment {
  LANDGUIDE_DECLARE_PARAMS(LANDGUIDE_MOTION_SEGMENT_PARAMS)
};
LANDGUIDE_DECLARE_TABLE(MotionSegment, LANDGUIDE_MOTION_SEGMENT_PARAMS, "one piece of a schedule")

//! The most segments a Schedule holds.
inline constexpr int kMaxMotionSegments = 32;

//! A motion model as plain data. Fields a kind does not use are ignored.
#define LANDGUIDE_TARGET_MOTION_PARAMS(P, S)                                                                   \
  P(MotionKind, kind, MotionKind::Stationary, "", range::any(), "the model")                                  \
  P(double, speed_mps, 0.0, "m/s", range::non_negative(), "initial speed (Stationary: ignored, 0)")           \
  P(double, heading_rad, 0.0, "rad", range::finite(), "initial heading, bearing from North")                  \
  P(double, turn_rate_rads, 0.0, "rad/s", range::finite(), "ConstantTurn: the heading rate")                  \
  P(double, amplitude_rads, 0.0, "rad/s", range::finite(), "SinusoidalTurn: the heading rate's amplitude A")   \
  P(double, omega_rads, 0.0, "rad/s", range::finite(), "SinusoidalTurn: its angular frequency w")             \
  P(double, accel_mps2, 0.0, "m/s^2", range::finite(), "ConstantAcceleration: the speed rate")                \
  P(double, speed_max_mps, 1e9, "m/s", range::positive_or_inf(), "ConstantAcceleration and Schedule: the speed ceiling")
struct TargetMotion {
  LANDGUIDE_DECLARE_PARAMS(LANDGUIDE_TARGET_MOTION_PARAMS)
  std::array<MotionSegment, kMaxMotionSegments> segments{};  //!< Schedule: the segments, in order
  int segment_count = 0;  //!< Schedule: how many of segments are used; after them all rates are 0
};
LANDGUIDE_DECLARE_TABLE(TargetMotion, LANDGUIDE_TARGET_MOTION_PARAMS, "the ground vehicle's motion model")

//! The vehicle's rates at time t (s since the start) and speed v (m/s): what the law reads as v_t_dot,
//! alpha_t_dot and alpha_t_ddot. Speed rates are zeroed where they would take v below 0 or above speed_max_mps.
#define LANDGUIDE_TARGET_RATES_FIELDS(P, S)                                                                    \
  P(double, v_t_dot, 0.0, "m/s^2", range::any(), "speed rate")                                                \
  P(double, alpha_t_dot, 0.0, "rad/s", range::any(), "heading rate")                                          \
  P(double, alpha_t_ddot, 0.0, "rad/s^2", range::any(), "heading acceleration (a schedule's jumps are not impulses: 0)")
struct TargetRates {
  LANDGUIDE_DECLARE_PARAMS(LANDGUIDE_TARGET_RATES_FIELDS)
};
LANDGUIDE_DECLARE_TABLE(TargetRates, LANDGUIDE_TARGET_RATES_FIELDS, "the vehicle's rates the law reads")
TargetRates target_rates(const TargetMotion& motion, double t_s, double v_mps) noexcept;

//! The vehicle's horizontal state.
#define LANDGUIDE_TARGET_STATE_FIELDS(P, S)                                                                    \
  P(double, north_m, 0.0, "m", range::any(), "position North")                                                \
  P(double, east_m, 0.0, "m", range::any(), "position East")                                                  \
  P(double, speed_mps, 0.0, "m/s", range::any(), "speed")                                                     \
  P(double, heading_rad, 0.0, "rad", range::any(), "heading, bearing from North (not wrapped: integrates continuously)")
struct TargetState {
  LANDGUIDE_DECLARE_PARAMS(LANDGUIDE_TARGET_STATE_FIELDS)
};
LANDGUIDE_DECLARE_TABLE(TargetState, LANDGUIDE_TARGET_STATE_FIELDS, "the vehicle's horizontal state")

//! The state at t = 0 for a model starting at (north_m, east_m).
TargetState target_initial(const TargetMotion& motion, double north_m, double east_m) noexcept;

//! Advances the vehicle alone from t_s by dt_s with classical RK4 (firmware_sim and the bridge's scenario source).
TargetState advance_target(const TargetMotion& motion, const TargetState& state, double t_s, double dt_s) noexcept;

//! Validates a motion model; names the first offending field (a segment's as "segments[2].duration_s").
ConfigCheck validate_target_motion(const TargetMotion& motion) noexcept;

}  // namespace landguide
