// landguide — the ground vehicle's state for the law, from what its telemetry gives: position, maybe velocity and
// heading, at 10 Hz or less, late by a latency.
//
// The model (constant acceleration along the path, constant turn-rate jerk: the speed's rate and the turn rate's
// second derivative are random walks). The vehicle moves on the ground plane with speed v and heading alpha:
//
//     n' = v cos(alpha),  e' = v sin(alpha),  v' = a,  alpha' = omega,  omega' = omega_dot,
//     omega_dot' = omega_ddot,  a' = w_a,  omega_ddot' = w_w          (w_a, w_w white noise)
//     n' = ... + u_n,  e' = ... + u_e                                  (the UAV's frame drifting: u)
//     beta' = -beta / bias_tau_s - u + w_b                             (Gauss-Markov, steady sigma bias_sigma_m)
//     u' = -u / drift_tau_s + w_u                                      (Gauss-Markov, steady sigma drift_sigma_mps)
//
// The position (n, e) is the deck's in the caller's frame: the UAV's own measured frame, so that a relative fix (a
// camera, an IR beacon, an RTK moving baseline: the vector UAV->deck added to the UAV's measured position) measures
// it as it is; an absolute fix (the deck's own GNSS) measures n + beta_n, e + beta_e, beta being the deck receiver's
// error less the UAV's. With relative fixes beta is estimated and the absolute fixes, which still give the velocity
// and heading, go on corrected between them; without, beta stays a prior (bias_sigma_m 0: none, the filter as it was).
// The UAV's frame moves as its receiver's error does (u, the rate of that error): the deck moves in it at its own
// velocity plus u, which the velocity fixes (the deck's, the world's) do not carry and the relative fixes do; u moves
// beta the other way. drift_sigma_mps 0: none.
//
// so it carries the law's v_t, alpha_t, v_t_dot = a, alpha_t_dot = omega and alpha_t_ddot = omega_dot, which the
// paper got from finite differences (its Section VI names them as the source of its tracking errors). An extended
// Kalman filter updates the state with each fix at the time it was taken (received time less its age), and at(t)
// predicts it to the moment the guidance runs: the latency is compensated, not inherited. Sources of different
// latencies (a camera's 75 ms, a telemetry radio's 200 ms) deliver fixes out of the order taken: one taken within
// reorder_window_s of the newest is put in its place and the fixes after it replayed from the filter as it was
// before them (each fix's filter is kept, kReplayFixes of them), so the result is the in-order filter's. A fix whose innovation
// fails a chi-square gate is not flown; fixes gated for reset_after_s restart the filter from the newest one. A fix
// with a position, velocity or heading no vehicle has is refused by name; a state or covariance that is no longer
// finite (or leaves kStateEnvelope) restarts the filter from the fix: no finite input leaves it non-finite.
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
#define LANDGUIDE_TARGET_ESTIMATOR_CONFIG_PARAMS(P, S)                                                         \
  P(double, latency_s, 0.0, "s", range::non_negative(), "a fix's age at reception when it gives none")        \
  P(double, accel_noise, 0.5, "m/s^3/sqrt(Hz)", range::closed(0.0, 1e6), "spectral density of w_a (a' = w_a)") \
  P(double, turn_snap_noise, 1.0, "rad/s^4/sqrt(Hz)", range::closed(0.0, 1e6),                              \
    "spectral density of w_w (omega_ddot' = w_w); lower (0.3) for a noisy heading")                           \
  P(double, pos_sigma_m, 0.1, "m", range::closed(0.0, 1e6), "a position fix's 1-sigma noise (floored at 1 mm)") \
  P(double, vel_sigma_mps, 0.1, "m/s", range::closed(0.0, 1e6), "a velocity fix's 1-sigma noise (floored at 1 mm/s)") \
  P(double, heading_sigma_rad, 0.02, "rad", range::closed(0.0, 1e6),                                          \
    "a heading fix's 1-sigma noise (floored at 1e-4 rad)")                                                    \
  P(double, gate_pos_m, 3.0, "m", range::non_negative(), "a position residual within this is never gated")    \
  P(double, gate_vel_mps, 3.0, "m/s", range::non_negative(), "a velocity residual within this is never gated") \
  P(double, gate_heading_rad, 0.8, "rad", range::non_negative(), "a heading residual within this is never gated") \
  P(double, reset_after_s, 2.0, "s", range::non_negative(), "fixes gated this long restart the filter from the newest") \
  P(double, max_prediction_s, 10.0, "s", range::left_open(0.0, 60.0),                                        \
    "the longest the model predicts across: a later fix restarts, at() refuses")                            \
  P(double, bias_sigma_m, 0.0, "m", range::closed(0.0, 1e3),                                                  \
    "beta's steady 1-sigma per axis: the deck receiver's error less the UAV's (0: none modelled; ~2 m for two "  \
    "uncorrected GNSS receivers)")                                                                            \
  P(double, bias_tau_s, 60.0, "s", range::closed(1.0, 1e5), "beta's time constant (the receivers' errors wander)") \
  P(double, drift_sigma_mps, 0.0, "m/s", range::closed(0.0, 1e3),                                             \
    "u's steady 1-sigma per axis: the rate of the UAV's receiver error, its frame's drift (0: none modelled)")  \
  P(double, drift_tau_s, 5.0, "s", range::closed(0.1, 1e5), "u's time constant")                              \
  P(double, relative_pos_sigma_m, 0.05, "m", range::closed(0.0, 1e6),                                         \
    "a relative fix's 1-sigma noise when it gives none (floored at 1 mm)")                                   \
  P(double, reorder_window_s, 0.5, "s", range::closed(0.0, 10.0),                                             \
    "a fix taken up to this long before the newest is fused in its place, the later ones replayed (at most "   \
    "TargetEstimator::kReplayFixes of them); older: OutOfOrder (0: every older fix)")
struct TargetEstimatorConfig {
  LANDGUIDE_DECLARE_PARAMS(LANDGUIDE_TARGET_ESTIMATOR_CONFIG_PARAMS)
};
LANDGUIDE_DECLARE_TABLE(TargetEstimatorConfig, LANDGUIDE_TARGET_ESTIMATOR_CONFIG_PARAMS,
                        "the vehicle's EKF: its process noise, measurement model and gate")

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
  //! A relative fix: north_m, east_m are the vector UAV->deck as measured (a camera, an IR beacon, an RTK moving
  //! baseline) added to the UAV's measured position when the fix was taken; no receiver bias in it.
  bool relative = false;
  bool has_pos_sigma = false;  //!< pos_sigma_m is given (else pos_sigma_m or relative_pos_sigma_m of the config)
  double pos_sigma_m = 0.0;    //!< this fix's 1-sigma position noise, m (a camera's grows with range)
};

//! What the estimator did with a fix. Negative: not used.
#define LANDGUIDE_FIX_VERDICT_VALUES(V)                                                                        \
  V(Used, 0, "predicted to its time and updated")                                                             \
  V(Started, 1, "the first fix: the filter starts from it")                                                   \
  V(Restarted, 2, "gated for reset_after_s, or after a gap past max_prediction_s: starts again from it")      \
  V(Gated, -1, "its innovation failed the gate: a glitch, not flown")                                         \
  V(NonFinite, -2, "a field it gives is NaN or infinite")                                                     \
  V(OutOfOrder, -3, "taken before a fix already used, beyond reorder_window_s or kReplayFixes")                                                        \
  V(InvalidConfig, -4, "the estimator's config is invalid")                                                   \
  V(PositionOutOfRange, -5, "north_m or east_m beyond TargetEstimator::kMaxFixPosition_m (1e7 m)")            \
  V(VelocityOutOfRange, -6, "vel_north_mps or vel_east_mps beyond TargetEstimator::kMaxFixSpeed_mps (1e3 m/s)") \
  V(HeadingOutOfRange, -7, "heading_rad beyond TargetEstimator::kMaxFixHeading_rad (1e6 rad) either way")     \
  V(SigmaOutOfRange, -8, "pos_sigma_m negative or beyond TargetEstimator::kMaxFixSigma_m (1e6 m)")
enum class FixVerdict : int { LANDGUIDE_FIX_VERDICT_VALUES(LANDGUIDE_ENUM_VALUE_) };
LANDGUIDE_DECLARE_CHOICE(FixVerdict, LANDGUIDE_FIX_VERDICT_VALUES)

//! The vehicle's state at one time, in the law's variables.
#define LANDGUIDE_TARGET_ESTIMATE_FIELDS(P, S)                                                                 \
  P(double, t_s, 0.0, "s", range::any(), "the time it is predicted to")                                       \
  P(double, north_m, 0.0, "m", range::any(), "position North")                                                \
  P(double, east_m, 0.0, "m", range::any(), "position East")                                                  \
  P(double, v_t, 0.0, "m/s", range::any(), "speed along the direction of motion, >= 0")                       \
  P(double, alpha_t, 0.0, "rad", range::any(), "heading of the motion, [-pi, pi]")                            \
  P(double, v_t_dot, 0.0, "m/s^2", range::any(), "speed rate")                                                \
  P(double, alpha_t_dot, 0.0, "rad/s", range::any(), "heading rate")                                          \
  P(double, alpha_t_ddot, 0.0, "rad/s^2", range::any(), "heading acceleration")                               \
  P(double, age_s, 0.0, "s", range::any(), "time since the newest fix used was taken")                       \
  P(double, bias_north_m, 0.0, "m", range::any(), "beta North: the deck's absolute fixes less its position")   \
  P(double, bias_east_m, 0.0, "m", range::any(), "beta East")                                                 \
  P(double, drift_north_mps, 0.0, "m/s", range::any(), "u North: the UAV's frame's drift")                     \
  P(double, drift_east_mps, 0.0, "m/s", range::any(), "u East")                                               \
  P(double, relative_age_s, 0.0, "s", range::any(), "time since the newest relative fix used was taken (inf: none)")
struct TargetEstimate {
  LANDGUIDE_DECLARE_PARAMS(LANDGUIDE_TARGET_ESTIMATE_FIELDS)
};
LANDGUIDE_DECLARE_TABLE(TargetEstimate, LANDGUIDE_TARGET_ESTIMATE_FIELDS, "the vehicle's state at one time")

//! True when every field the law reads (position, v_t, alpha_t and the three rates) is finite.
bool all_finite(const TargetEstimate& estimate) noexcept;

//! The EKF of the constant-turn-jerk model above.
class TargetEstimator {
 public:
  //! n, e, v, alpha, omega, a, omega_dot, omega_ddot, beta_n, beta_e, u_n, u_e
  static constexpr int kStates = 12;
  //! A fix beyond these is no vehicle's, refused (the OutOfRange verdicts) before it can overflow the filter.
  static constexpr double kMaxFixPosition_m = 1e7;  //!< |north_m|, |east_m|: 10,000 km is no local frame
  static constexpr double kMaxFixSpeed_mps = 1e3;   //!< |vel_*_mps|: ArduCopter's bound (sane_vel_or_acc_vector)
  //! |heading_rad|: an unwrapped heading counts turns (the motion models' does), and at 1e6 rad (160,000 turns) a
  //! double still resolves 1e-10 rad; at 1e300 its remainder modulo 2 pi is noise (read as -0.72 rad, it passed).
  static constexpr double kMaxFixHeading_rad = 1e6;
  static constexpr double kMaxFixSigma_m = 1e6;  //!< a fix's pos_sigma_m
  //! A state component past this (m, m/s, rad, ...) is a diverged filter: it restarts. Within it and
  //! max_prediction_s (at most 60 s), a prediction stays finite.
  static constexpr double kStateEnvelope = 1e9;
  //! The fixes kept for a replay (each with the filter as it was before it): a 25 Hz camera and 10 Hz fixes over
  //! 0.45 s. An out-of-order fix older than the oldest kept is OutOfOrder.
  static constexpr int kReplayFixes = 16;
  using StateVector = Eigen::Matrix<double, kStates, 1>;
  using Covariance = Eigen::Matrix<double, kStates, kStates>;

  //! Validates and stores the config (check ok() or config_check()).
  explicit TargetEstimator(const TargetEstimatorConfig& config = TargetEstimatorConfig{}) noexcept;

  //! One fix (absolute or relative). Never throws, allocates nothing.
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
  bool initialized() const noexcept { return filter_.initialized; }
  //! The time the state is at: the newest fix used, s (-inf before one).
  double t_s() const noexcept { return filter_.t_s; }
  //! When the newest fix used was taken, s (-inf before one).
  double last_measurement_s() const noexcept { return filter_.last_measurement_s; }
  //! When the newest relative fix used was taken, s (-inf before one).
  double last_relative_s() const noexcept { return filter_.last_relative_s; }
  std::int64_t relative_used() const noexcept { return filter_.relative_used; }  //!< relative fixes used
  const StateVector& state() const noexcept { return filter_.x; }
  const Covariance& covariance() const noexcept { return filter_.p; }
  std::int64_t gated() const noexcept { return filter_.gated; }      //!< fixes refused by the gate
  std::int64_t resets() const noexcept { return filter_.resets; }    //!< restarts after reset_after_s of gated fixes
  std::int64_t gap_restarts() const noexcept { return filter_.gap_restarts; }  //!< restarts after a gap
  //! restarts after the state or covariance went non-finite or left kStateEnvelope
  std::int64_t divergence_restarts() const noexcept { return filter_.divergence_restarts; }
  //! fixes not used, for any reason (as the in-order filter's, after a replay)
  std::int64_t rejected() const noexcept { return refused_ + filter_.gated; }
  std::int64_t reordered() const noexcept { return reordered_; }  //!< fixes fused out of order (a replay each)

 private:
  // Everything a fix changes: what a replay restores.
  struct Filter {
    StateVector x = StateVector::Zero();
    Covariance p = Covariance::Identity();
    bool initialized = false;
    double t_s = 0.0;
    double last_measurement_s = 0.0;
    double last_relative_s = 0.0;
    bool gated_run = false;      // the fixes since gated_since_s were all gated
    double gated_since_s = 0.0;  // when the current run of gated fixes began (taken time), s
    std::int64_t gated = 0;
    std::int64_t resets = 0;
    std::int64_t gap_restarts = 0;
    std::int64_t divergence_restarts = 0;
    std::int64_t relative_used = 0;
  };
  // A fix the filter took (used or gated), when it was taken, and the filter before it.
  struct Kept {
    TargetFix fix;
    double taken_s = 0.0;
    Filter before;
  };

  FixVerdict fuse(const TargetFix& fix, double taken_s) noexcept;  // the filter's step; keeps the fix
  FixVerdict apply(const TargetFix& fix, double taken_s) noexcept;  // the filter's step alone
  FixVerdict replay(const TargetFix& fix, double taken_s) noexcept;  // an out-of-order fix put in its place
  void start(const TargetFix& fix, double taken_s, bool keep_bias) noexcept;
  void predict(double dt_s, StateVector& x, Covariance& p) const noexcept;
  double pos_sigma(const TargetFix& fix) const noexcept;  // the fix's position 1-sigma, floored

  TargetEstimatorConfig config_;
  ConfigCheck check_;
  double sigma_[3] = {0.1, 0.1, 0.02};  // pos, vel, heading 1-sigma, floored
  Filter filter_;
  Kept kept_[kReplayFixes];  // a ring, in the order taken: the oldest at kept_first_
  int kept_first_ = 0;
  int kept_count_ = 0;
  double dropped_taken_s_ = 0.0;  // when the newest fix dropped from the ring was taken (-inf: none)
  std::int64_t refused_ = 0;      // fixes refused before the filter (NonFinite, the ranges, OutOfOrder, the config)
  std::int64_t reordered_ = 0;
};

}  // namespace landguide
