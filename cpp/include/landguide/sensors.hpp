// landguide — the sensors a landing is flown with, modelled once for every layer (LandingSim here, firmware_sim and
// the SITL tests through the bindings): a GNSS receiver's error, a downward camera's fix of the deck and an RTK
// moving-baseline vector. Each is built from its config (validated: check ok()) and a seed the caller owns, and is
// deterministic from them (std::mt19937_64, as LandingSim's).
//
// Timing: a sensor does not hold its measurements back. sample() is called with the truth at the time it is given
// (at least as often as the sensor's rate); a measurement says when it was taken (taken_s: that time) and when it
// is received (received_s = taken_s + latency_s). The caller delivers it then: LandingSim through its ring of fixes
// in flight, firmware_sim through its scheduler.
//
// Frames: local NED, m, s. The relative vector is the UAV's to the deck's reference point (the camera's marker,
// the RTK's deck antenna), from the UAV's centre (the camera's and the antennas' lever arms are left out).
//
// Memory: everything by value, fixed-size Eigen; nothing allocates, nothing throws.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>

#include "landguide/guidance.hpp"
#include "landguide/params.hpp"

namespace landguide {

//! A GNSS receiver's position error: a slowly wandering bias, a first-order Gauss-Markov process in each axis
//! (steady 1-sigma bias_sigma_m, time constant bias_tau_s), plus white noise on each fix. The defaults: none (a
//! standalone receiver's is about 1.5 m and a minute; its fix-to-fix noise a few decimetres). A first-order
//! process is rough: over dt it steps sigma sqrt(2 dt / tau) at random (4 cm in 20 ms at 1.5 m and 60 s, which at
//! 50 Hz reads as metres per second); an autopilot's EKF, blending the receiver with its IMU, reports it smoothed,
//! which smoothing_tau_s models (a first-order low-pass of the bias).
#define LANDGUIDE_GNSS_ERROR_CONFIG_PARAMS(P, S)                                                               \
  P(double, bias_sigma_m, 0.0, "m", range::closed(0.0, 1e3), "the bias's steady 1-sigma, North and East each (0: none)") \
  P(double, bias_tau_s, 60.0, "s", range::left_open(0.0, 1e6), "its time constant (first-order Gauss-Markov)") \
  P(double, bias_sigma_d_m, 0.0, "m", range::closed(0.0, 1e3), "the bias's steady 1-sigma, Down (0: none)")    \
  P(double, white_sigma_m, 0.0, "m", range::closed(0.0, 1e3), "white noise on each fix, 1-sigma, North and East each") \
  P(double, white_sigma_d_m, 0.0, "m", range::closed(0.0, 1e3), "... Down")                                   \
  P(double, smoothing_tau_s, 0.0, "s", range::closed(0.0, 1e4),                                               \
    "the bias as a filter reports it (an autopilot's EKF): low-passed with this time constant (0: raw)")
struct GnssErrorConfig {
  LANDGUIDE_DECLARE_PARAMS(LANDGUIDE_GNSS_ERROR_CONFIG_PARAMS)
};
LANDGUIDE_DECLARE_TABLE(GnssErrorConfig, LANDGUIDE_GNSS_ERROR_CONFIG_PARAMS,
                        "a GNSS receiver's position error: a Gauss-Markov bias and white noise")

//! Validates a GNSS error config; names the first offending field.
ConfigCheck validate_gnss_error_config(const GnssErrorConfig& config) noexcept;

//! A downward camera (or an IR beacon's sensor) seeing the deck's marker: frames at rate_hz, each measured
//! latency_s later; the marker seen within a cone of fov_half_angle_rad about the camera's axis, between min_range_m
//! and max_range_m (3-D); each axis's noise grows with the range, sigma = noise_sigma_m + noise_per_m * range. The
//! axis is the UAV's body down axis (a body-fixed camera tilts with the UAV) unless stabilised (a gimbal holds it
//! straight down). The cone is round: the UAV's yaw does not enter.
#define LANDGUIDE_CAMERA_CONFIG_PARAMS(P, S)                                                                   \
  P(double, rate_hz, 25.0, "Hz", range::closed(0.1, 1000.0), "frames per second")                             \
  P(double, latency_s, 0.075, "s", range::closed(0.0, 2.0), "from a frame to its measurement's reception")     \
  P(double, fov_half_angle_rad, 60.0 * (kPi / 180.0), "rad", range::open(0.0, kPi / 2, "(0, pi/2)"),          \
    "the view: a cone about the camera's axis of this half-angle (60 deg: a 120 deg lens)")                    \
  P(bool, stabilised, false, "", range::any(), "the axis held straight down (a gimbal); else the UAV's body down axis") \
  P(double, min_range_m, 1.0, "m", range::non_negative(), "no fix nearer than this (the marker fills the view)") \
  P(double, max_range_m, 30.0, "m", range::positive(), "no fix farther than this (the marker too small)")     \
  P(double, noise_sigma_m, 0.01, "m", range::closed(0.0, 100.0), "1-sigma noise per axis at zero range")       \
  P(double, noise_per_m, 0.005, "m/m", range::closed(0.0, 1.0), "... growing by this per metre of range")     \
  P(double, dropout, 0.0, "", range::closed(0.0, 1.0), "the probability a frame with the marker in view gives no fix")
struct CameraConfig {
  LANDGUIDE_DECLARE_PARAMS(LANDGUIDE_CAMERA_CONFIG_PARAMS)
};
LANDGUIDE_DECLARE_TABLE(CameraConfig, LANDGUIDE_CAMERA_CONFIG_PARAMS,
                        "a downward camera's fix of the deck: rate, latency, view, ranges, noise")

//! Validates a camera config (min_range_m below max_range_m); names the first offending field.
ConfigCheck validate_camera_config(const CameraConfig& config) noexcept;

//! An RTK moving-baseline receiver pair (one antenna on the deck, one on the UAV): the vector between them in NED,
//! centimetres, at rate_hz, latency_s late, at any attitude, within max_baseline_m; its fix is lost at
//! loss_rate_per_s (a Poisson process) for an exponential time of mean loss_mean_s.
#define LANDGUIDE_RTK_BASELINE_CONFIG_PARAMS(P, S)                                                             \
  P(double, rate_hz, 5.0, "Hz", range::closed(0.1, 100.0), "vectors per second")                              \
  P(double, latency_s, 0.1, "s", range::closed(0.0, 2.0), "from a vector's epoch to its reception")           \
  P(double, sigma_m, 0.02, "m", range::closed(0.0, 100.0), "1-sigma noise, North and East each")               \
  P(double, sigma_d_m, 0.04, "m", range::closed(0.0, 100.0), "... Down")                                      \
  P(double, max_baseline_m, 1000.0, "m", range::positive(), "no fix on a longer baseline")                    \
  P(double, loss_rate_per_s, 0.0, "1/s", range::closed(0.0, 100.0), "fix losses begin at this rate (0: none)") \
  P(double, loss_mean_s, 2.0, "s", range::left_open(0.0, 1e4), "a loss's mean duration (exponential)")
struct RtkBaselineConfig {
  LANDGUIDE_DECLARE_PARAMS(LANDGUIDE_RTK_BASELINE_CONFIG_PARAMS)
};
LANDGUIDE_DECLARE_TABLE(RtkBaselineConfig, LANDGUIDE_RTK_BASELINE_CONFIG_PARAMS,
                        "an RTK moving-baseline vector: rate, latency, noise, fix losses")

//! Validates an RTK baseline config; names the first offending field.
ConfigCheck validate_rtk_baseline_config(const RtkBaselineConfig& config) noexcept;

//! What a relative sensor's sample() came to.
#define LANDGUIDE_SENSOR_STATUS_VALUES(V)                                                                      \
  V(Measured, 0, "a measurement (the output is set)")                                                         \
  V(NotDue, 1, "no frame or epoch is due yet (before next_sample_s())")                                       \
  V(OutOfView, 2, "the deck is outside the camera's cone")                                                    \
  V(TooNear, 3, "nearer than min_range_m")                                                                    \
  V(TooFar, 4, "farther than max_range_m (the camera's) or max_baseline_m (the RTK's)")                       \
  V(Dropout, 5, "the frame gave no fix (dropout)")                                                            \
  V(FixLost, 6, "the RTK's fix is lost")                                                                      \
  V(NonFiniteInput, 7, "t_s, the vector or the axis is NaN or infinite (or the axis zero)")                   \
  V(InvalidConfig, 8, "the sensor's config is invalid")
enum class SensorStatus : int { LANDGUIDE_SENSOR_STATUS_VALUES(LANDGUIDE_ENUM_VALUE_) };
LANDGUIDE_DECLARE_CHOICE(SensorStatus, LANDGUIDE_SENSOR_STATUS_VALUES)

//! A relative sensor's measurement of the vector from the UAV to the deck.
struct RelativeMeasurement {
  double taken_s = 0.0;                                //!< the frame's or epoch's time, s
  double received_s = 0.0;                             //!< taken_s + latency_s: when the caller delivers it, s
  Eigen::Vector3d rel_ned_m = Eigen::Vector3d::Zero(); //!< measured UAV -> deck, NED, m
  double sigma_m = 0.0;                                //!< its 1-sigma noise, North and East each, m
  double sigma_d_m = 0.0;                              //!< ... Down, m
};

//! The UAV's body down axis in NED from its Euler angles (ZYX: yaw, pitch, roll, as MAVLink's ATTITUDE).
Eigen::Vector3d body_down_axis(double roll_rad, double pitch_rad, double yaw_rad) noexcept;
//! ... from the thrust's acceleration (NED, gravity excluded: AutopilotModel::thrust_acc_ned()), whose horizontal
//! part is g tan(tilt): the axis along -(a_xy, -g). Non-finite input: straight down.
Eigen::Vector3d body_down_axis_from_thrust(const Eigen::Vector3d& thrust_acc_ned) noexcept;

//! A GNSS receiver's error (GnssErrorConfig).
class GnssError {
 public:
  explicit GnssError(const GnssErrorConfig& config = GnssErrorConfig{}, std::uint64_t seed = 1) noexcept;
  bool ok() const noexcept { return check_.code == Result::Ok; }
  const ConfigCheck& config_check() const noexcept { return check_; }
  const GnssErrorConfig& config() const noexcept { return config_; }

  //! The error of a fix taken at t_s: the bias advanced to t_s (exactly, x <- e^(-dt/tau) x + sigma
  //! sqrt(1 - e^(-2 dt/tau)) w, for any step), smoothed (the low-pass's step holds the new bias over dt: exact
  //! for dt well below smoothing_tau_s), plus a white draw. The first call draws the bias from its steady
  //! distribution (the smoothed one starts there); a t_s before the last leaves the bias where it is. Ok, or
  //! ErrorNonFiniteInput / ErrorInvalidConfig with error_ned zero.
  Result sample(double t_s, Eigen::Vector3d& error_ned) noexcept;
  //! The bias at the last sample's time as the fixes carry it (smoothed, with smoothing_tau_s; zero before one),
  //! NED, m.
  const Eigen::Vector3d& bias_ned() const noexcept { return smoothed_; }
  //! The Gauss-Markov bias itself (before the smoothing), NED, m.
  const Eigen::Vector3d& raw_bias_ned() const noexcept { return bias_; }
  //! The last sample's time, s (-inf before one).
  double t_s() const noexcept { return t_s_; }
  //! Starts again from seed (the bias drawn afresh at the next sample).
  void reset(std::uint64_t seed) noexcept;

 private:
  GnssErrorConfig config_;
  ConfigCheck check_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  bool started_ = false;
  double t_s_;
  Eigen::Vector3d bias_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d smoothed_ = Eigen::Vector3d::Zero();
};

//! A downward camera (CameraConfig).
class Camera {
 public:
  explicit Camera(const CameraConfig& config = CameraConfig{}, std::uint64_t seed = 1) noexcept;
  bool ok() const noexcept { return check_.code == Result::Ok; }
  const ConfigCheck& config_check() const noexcept { return check_; }
  const CameraConfig& config() const noexcept { return config_; }

  //! A frame at t_s when one is due (t_s at or past next_sample_s()), of the true vector UAV -> deck (NED) with
  //! the UAV's body down axis body_down_ned (any length; unused when stabilised). Measured: out set, taken at t_s;
  //! otherwise why not (out untouched). Frames are due at each k / rate_hz of the caller's clock (the first call
  //! takes one at once); a caller slower than the rate gets one at each call.
  SensorStatus sample(double t_s, const Eigen::Vector3d& rel_ned_m, const Eigen::Vector3d& body_down_ned,
                      RelativeMeasurement& out) noexcept;
  //! The per-axis 1-sigma at a range, m.
  double sigma_at(double range_m) const noexcept { return config_.noise_sigma_m + config_.noise_per_m * range_m; }
  //! When the next frame is due, s (-inf before the first).
  double next_sample_s() const noexcept { return next_s_; }
  SensorStatus last_status() const noexcept { return last_; }
  void reset(std::uint64_t seed) noexcept;

 private:
  CameraConfig config_;
  ConfigCheck check_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  double next_s_;
  SensorStatus last_ = SensorStatus::NotDue;
};

//! An RTK moving-baseline vector (RtkBaselineConfig).
class RtkBaseline {
 public:
  explicit RtkBaseline(const RtkBaselineConfig& config = RtkBaselineConfig{}, std::uint64_t seed = 1) noexcept;
  bool ok() const noexcept { return check_.code == Result::Ok; }
  const ConfigCheck& config_check() const noexcept { return check_; }
  const RtkBaselineConfig& config() const noexcept { return config_; }

  //! An epoch at t_s when one is due, of the true vector UAV -> deck (NED): as Camera::sample, at any attitude.
  SensorStatus sample(double t_s, const Eigen::Vector3d& rel_ned_m, RelativeMeasurement& out) noexcept;
  double next_sample_s() const noexcept { return next_s_; }
  SensorStatus last_status() const noexcept { return last_; }
  //! The fix is lost now (until lost_until_s()).
  bool lost() const noexcept { return lost_; }
  double lost_until_s() const noexcept { return lost_until_s_; }
  void reset(std::uint64_t seed) noexcept;

 private:
  double uniform() noexcept;  // in (0, 1]

  RtkBaselineConfig config_;
  ConfigCheck check_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  double next_s_;
  double last_epoch_s_;
  bool lost_ = false;
  double lost_until_s_ = 0.0;
  SensorStatus last_ = SensorStatus::NotDue;
};

}  // namespace landguide
