// landguide — the ground vehicle's motion models, in one place for the simulator, firmware_sim's ground vehicle and
// the bridge's scenario target source (bound to Python as landguide.TargetMotion).
//
// The vehicle moves on the horizontal plane, x North, y East. Its state is position, speed and heading; a model
// gives the speed rate and heading rate (and the heading acceleration the law needs) as functions of time.
// No call here allocates.
#pragma once

#include <array>

namespace landguide {

//! Which motion model.
enum class MotionKind : int {
  Stationary = 0,            //!< never moves
  Straight = 1,              //!< constant speed and heading
  ConstantTurn = 2,          //!< constant speed, alpha_t_dot = turn_rate_rads (a circle)
  SinusoidalTurn = 3,        //!< constant speed, alpha_t_dot = amplitude_rads sin(omega_rads t)
  ConstantAcceleration = 4,  //!< constant heading, v_t_dot = accel_mps2 (speed kept within [0, speed_max_mps])
  Schedule = 5,              //!< piecewise-constant speed rate and turn rate, segment after segment
};

//! One piece of a Schedule: for duration_s, the speed changes at accel_mps2 and the heading at turn_rate_rads.
struct MotionSegment {
  double duration_s = 0.0;      //!< how long the segment lasts, s
  double accel_mps2 = 0.0;      //!< speed rate, m/s^2
  double turn_rate_rads = 0.0;  //!< heading rate, rad/s
};

//! The most segments a Schedule holds.
inline constexpr int kMaxMotionSegments = 32;

//! A motion model as plain data. Fields a kind does not use are ignored.
struct TargetMotion {
  MotionKind kind = MotionKind::Stationary;  //!< the model
  double speed_mps = 0.0;                    //!< initial speed, m/s (Stationary: ignored, 0)
  double heading_rad = 0.0;                  //!< initial heading, bearing from North, rad
  double turn_rate_rads = 0.0;               //!< ConstantTurn: heading rate, rad/s
  double amplitude_rads = 0.0;               //!< SinusoidalTurn: heading-rate amplitude A, rad/s
  double omega_rads = 0.0;                   //!< SinusoidalTurn: angular frequency w, rad/s
  double accel_mps2 = 0.0;                   //!< ConstantAcceleration: speed rate, m/s^2
  double speed_max_mps = 1e9;                //!< ConstantAcceleration and Schedule: speed ceiling, m/s
  std::array<MotionSegment, kMaxMotionSegments> segments{};  //!< Schedule: the segments, in order
  int segment_count = 0;                     //!< Schedule: how many of segments are used; after them all rates are 0
};

//! The vehicle's rates at time t (s since the start) and speed v (m/s): what the law reads as v_t_dot,
//! alpha_t_dot and alpha_t_ddot. Speed rates are zeroed where they would take v below 0 or above speed_max_mps.
struct TargetRates {
  double v_t_dot = 0.0;       //!< m/s^2
  double alpha_t_dot = 0.0;   //!< rad/s
  double alpha_t_ddot = 0.0;  //!< rad/s^2 (a schedule's jumps in turn rate are not impulses here: 0)
};
TargetRates target_rates(const TargetMotion& motion, double t_s, double v_mps) noexcept;

//! The vehicle's horizontal state.
struct TargetState {
  double north_m = 0.0;    //!< position North, m
  double east_m = 0.0;     //!< position East, m
  double speed_mps = 0.0;  //!< speed, m/s
  double heading_rad = 0.0;  //!< heading, bearing from North, rad (not wrapped: integrates continuously)
};

//! The state at t = 0 for a model starting at (north_m, east_m).
TargetState target_initial(const TargetMotion& motion, double north_m, double east_m) noexcept;

//! Advances the vehicle alone from t_s by dt_s with classical RK4 (firmware_sim and the bridge's scenario source).
TargetState advance_target(const TargetMotion& motion, const TargetState& state, double t_s, double dt_s) noexcept;

//! Validation of a motion model: empty string when valid, else the offending field's name; message gets a
//! sentence (at most message_size bytes including the terminator).
const char* validate_motion(const TargetMotion& motion, char* message, int message_size) noexcept;

}  // namespace landguide
