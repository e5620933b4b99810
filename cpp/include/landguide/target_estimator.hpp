// landguide — the ground vehicle's state for the law, from what its telemetry gives: position, maybe velocity and
// heading, at 10 Hz or less, late by a latency.
//
// The model (constant acceleration along the path, constant turn-rate jerk: the speed's rate and the turn rate's
// second derivative are random walks). The vehicle moves on the ground plane with speed v and heading alpha:
//
//     n' = v cos(alpha),  e' = v sin(alpha),  v' = a,  alpha' = omega,  omega' = omega_dot,
//     omega_dot' = omega_ddot,  a' = w_a,  omega_ddot' = w_w          (w_a, w_w white noise)
//
// so it carries the law's v_t, alpha_t, v_t_dot = a, alpha_t_dot = omega and alpha_t_ddot = omega_dot, which the
// paper got from finite differences (its Section VI names them as the source of its tracking errors). An extended
// Kalman filter updates the state with each fix at the time it was taken (received time less its age), and at(t)
// predicts it to the moment the guidance runs: the latency is compensated, not inherited. A fix whose innovation
// fails a chi-square gate is not flown; fixes gated for reset_after_s restart the filter from the newest one.
//
// The twin is python/landguide/reference_estimator.py (numpy), line for line; tests/python/test_estimator.py holds
// the two to 1e-9. Memory: everything by value, fixed-size Eigen; nothing here allocates, and no call throws.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "landguide/guidance.hpp"
#include "landguide/result.hpp"

namespace landguide {

//! The estimator's tuning and its measurement model. The defaults are the bridge's.
struct TargetEstimatorConfig {
  double latency_s = 0.0;           //!< a fix's age at reception when it gives none, s
  double accel_noise = 0.5;         //!< spectral density of w_a (a' = w_a), m/s^3 per sqrt(Hz)
  double turn_snap_noise = 1.0;     //!< spectral density of w_w (omega_ddot' = w_w), rad/s^4 per sqrt(Hz)
  double pos_sigma_m = 0.1;         //!< a position fix's 1-sigma noise, m (floored at 1 mm)
  double vel_sigma_mps = 0.1;       //!< a velocity fix's 1-sigma noise, m/s (floored at 1 mm/s)
  double heading_sigma_rad = 0.02;  //!< a heading fix's 1-sigma noise, rad (floored at 1e-4 rad)
  double gate_pos_m = 3.0;          //!< a position residual within this is never gated, m
  double gate_vel_mps = 3.0;        //!< a velocity residual within this is never gated, m/s
  double gate_heading_rad = 0.8;    //!< a heading residual within this is never gated, rad
  double reset_after_s = 2.0;       //!< fixes gated this long restart the filter from the newest, s
  double max_prediction_s = 10.0;   //!< the longest the model predicts across: a later fix restarts, at() refuses, s
};

//! Validates an estimator config; names the first offending field (e.g. "gate_pos_m").
ConfigCheck validate_target_estimator_config(const TargetEstimatorConfig& config) noexcept;

//! One fix of the ground vehicle, in the caller's local NED frame and clock.
struct TargetFix {
  double received_s = 0.0;     //!< when it arrived, s
  double north_m = 0.0;        //!< position North, m
  double east_m = 0.0;         //!< position East, m
  bool has_velocity = false;   //!< vel_north_mps and vel_east_mps are given
  double vel_north_mps = 0.0;  //!< velocity North, m/s
  double vel_east_mps = 0.0;   //!< velocity East, m/s
  bool has_heading = false;    //!< heading_rad is given
  double heading_rad = 0.0;    //!< heading, bearing from North, rad
  bool has_age = false;        //!< age_s is given (else the config's latency_s)
  double age_s = 0.0;          //!< how long before received_s it was taken, s
};

//! What the estimator did with a fix. Negative: not used.
enum class FixVerdict : int {
  Used = 0,           //!< predicted to its time and updated
  Started = 1,        //!< the first fix: the filter starts from it
  Restarted = 2,      //!< gated for reset_after_s, or after a gap past max_prediction_s: starts again from it
  Gated = -1,         //!< its innovation failed the gate: a glitch, not flown
  NonFinite = -2,     //!< a field it gives is NaN or infinite
  OutOfOrder = -3,    //!< taken before a fix already used
  InvalidConfig = -4, //!< the estimator's config is invalid
};

//! Short stable identifier of a verdict, e.g. "Gated".
const char* fix_verdict_name(FixVerdict verdict) noexcept;

//! The vehicle's state at one time, in the law's variables.
struct TargetEstimate {
  double t_s = 0.0;           //!< the time it is predicted to, s
  double north_m = 0.0;       //!< position North, m
  double east_m = 0.0;        //!< position East, m
  double v_t = 0.0;           //!< speed along the direction of motion, >= 0, m/s
  double alpha_t = 0.0;       //!< heading of the motion, [-pi, pi], rad
  double v_t_dot = 0.0;       //!< speed rate, m/s^2
  double alpha_t_dot = 0.0;   //!< heading rate, rad/s
  double alpha_t_ddot = 0.0;  //!< heading acceleration, rad/s^2
  double age_s = 0.0;         //!< time since the newest fix used was taken, s
};

//! True when every field the law reads (position, v_t, alpha_t and the three rates) is finite.
bool all_finite(const TargetEstimate& estimate) noexcept;

//! The EKF of the constant-turn-jerk model above.
class TargetEstimator {
 public:
  static constexpr int kStates = 8;  //!< n, e, v, alpha, omega, a, omega_dot, omega_ddot
  using StateVector = Eigen::Matrix<double, kStates, 1>;
  using Covariance = Eigen::Matrix<double, kStates, kStates>;

  //! Validates and stores the config (check ok() or config_check()).
  explicit TargetEstimator(const TargetEstimatorConfig& config = TargetEstimatorConfig{}) noexcept;

  //! One fix. Never throws, allocates nothing.
  FixVerdict update(const TargetFix& fix) noexcept;

  //! The state predicted to t_s (forward only: an earlier t_s gives the state at its own time). Ok, or
  //! ErrorNoMeasurement before the first fix, ErrorNonFiniteInput for a non-finite t_s, ErrorStaleEstimate past
  //! max_prediction_s, ErrorInvalidConfig; out is zero on error.
  Result at(double t_s, TargetEstimate& out) const noexcept;

  //! Forgets every fix (the counters too).
  void reset() noexcept;

  const TargetEstimatorConfig& config() const noexcept { return config_; }
  const ConfigCheck& config_check() const noexcept { return check_; }
  bool ok() const noexcept { return check_.code == Result::Ok; }
  bool initialized() const noexcept { return initialized_; }
  //! The time the state is at: the newest fix used, s (-inf before one).
  double t_s() const noexcept { return t_s_; }
  //! When the newest fix used was taken, s (-inf before one).
  double last_measurement_s() const noexcept { return last_measurement_s_; }
  const StateVector& state() const noexcept { return x_; }
  const Covariance& covariance() const noexcept { return p_; }
  std::int64_t gated() const noexcept { return gated_; }      //!< fixes refused by the gate
  std::int64_t resets() const noexcept { return resets_; }    //!< restarts after reset_after_s of gated fixes
  std::int64_t gap_restarts() const noexcept { return gap_restarts_; }  //!< restarts after a gap
  std::int64_t rejected() const noexcept { return rejected_; }  //!< fixes not used, for any reason

 private:
  void start(const TargetFix& fix, double taken_s) noexcept;
  void predict(double dt_s, StateVector& x, Covariance& p) const noexcept;

  TargetEstimatorConfig config_;
  ConfigCheck check_;
  double sigma_[3] = {0.1, 0.1, 0.02};  // pos, vel, heading 1-sigma, floored
  StateVector x_ = StateVector::Zero();
  Covariance p_ = Covariance::Identity();
  bool initialized_ = false;
  double t_s_;
  double last_measurement_s_;
  bool gated_run_ = false;      // the fixes since gated_since_s_ were all gated
  double gated_since_s_ = 0.0;  // when the current run of gated fixes began (taken time), s
  std::int64_t gated_ = 0;
  std::int64_t resets_ = 0;
  std::int64_t gap_restarts_ = 0;
  std::int64_t rejected_ = 0;
};

}  // namespace landguide
