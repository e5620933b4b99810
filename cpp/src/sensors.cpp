#include "landguide/sensors.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "config_checker.hpp"

namespace landguide {

namespace {

using Eigen::Vector3d;

constexpr double kG = 9.80665;
constexpr double kEps = 1e-9;  // clock comparisons, s
constexpr double kNegInf = -std::numeric_limits<double>::infinity();

// The next frame's time after one taken at t_s on the grid k / rate_hz (t_s itself on or past a grid instant).
double next_on_grid(double t_s, double rate_hz) noexcept {
  return (std::floor(t_s * rate_hz + kEps) + 1.0) / rate_hz;
}

}  // namespace

ConfigCheck validate_gnss_error_config(const GnssErrorConfig& c) noexcept { return detail::check_params(c); }

ConfigCheck validate_camera_config(const CameraConfig& c) noexcept {
  ConfigCheck check;
  detail::Checker v(check);
  v.params(c);
  if (!v.failed() && c.min_range_m >= c.max_range_m) {
    v.fail("min_range_m", "min_range_m must be below max_range_m (%g m), got %g", c.max_range_m, c.min_range_m);
  }
  return check;
}

ConfigCheck validate_rtk_baseline_config(const RtkBaselineConfig& c) noexcept { return detail::check_params(c); }

Vector3d body_down_axis(double roll, double pitch, double yaw) noexcept {
  // the third column of R = Rz(yaw) Ry(pitch) Rx(roll): body z in NED
  const double cr = std::cos(roll), sr = std::sin(roll), cp = std::cos(pitch), sp = std::sin(pitch);
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  return Vector3d(cy * sp * cr + sy * sr, sy * sp * cr - cy * sr, cp * cr);
}

Vector3d body_down_axis_from_thrust(const Vector3d& thrust_acc_ned) noexcept {
  if (!thrust_acc_ned.allFinite()) return Vector3d::UnitZ();
  // the thrust along -body z gives a_xy = g tan(tilt): body z along (-a_xy, g)
  return Vector3d(-thrust_acc_ned.x(), -thrust_acc_ned.y(), kG).normalized();
}

// ---- GnssError ------------------------------------------------------------------------------------------------

GnssError::GnssError(const GnssErrorConfig& config, std::uint64_t seed) noexcept
    : config_(config), check_(validate_gnss_error_config(config)), rng_(seed), t_s_(kNegInf) {}

void GnssError::reset(std::uint64_t seed) noexcept {
  rng_.seed(seed);
  normal_.reset();
  started_ = false;
  t_s_ = kNegInf;
  bias_.setZero();
  smoothed_.setZero();
}

Result GnssError::sample(double t_s, Vector3d& error_ned) noexcept {
  error_ned.setZero();
  if (!ok()) return Result::ErrorInvalidConfig;
  if (!std::isfinite(t_s)) return Result::ErrorNonFiniteInput;
  const GnssErrorConfig& c = config_;
  const double sigma[3] = {c.bias_sigma_m, c.bias_sigma_m, c.bias_sigma_d_m};
  if (!started_) {
    for (int i = 0; i < 3; ++i) bias_(i) = sigma[i] * normal_(rng_);  // the steady distribution
    smoothed_ = bias_;
    started_ = true;
    t_s_ = t_s;
  } else if (t_s > t_s_) {
    // first-order Gauss-Markov, exactly discretised: phi = e^(-dt/tau), the driving noise's variance
    // sigma^2 (1 - phi^2) keeps the steady variance sigma^2
    const double dt = t_s - t_s_;
    const double phi = std::exp(-dt / c.bias_tau_s);
    const double q = std::sqrt(std::max(0.0, 1.0 - phi * phi));
    for (int i = 0; i < 3; ++i) bias_(i) = phi * bias_(i) + sigma[i] * q * normal_(rng_);
    const double a = c.smoothing_tau_s > 0.0 ? 1.0 - std::exp(-dt / c.smoothing_tau_s) : 1.0;
    smoothed_ += a * (bias_ - smoothed_);
    t_s_ = t_s;
  }
  const double white[3] = {c.white_sigma_m, c.white_sigma_m, c.white_sigma_d_m};
  for (int i = 0; i < 3; ++i) error_ned(i) = smoothed_(i) + white[i] * normal_(rng_);
  return Result::Ok;
}

// ---- Camera ---------------------------------------------------------------------------------------------------

Camera::Camera(const CameraConfig& config, std::uint64_t seed) noexcept
    : config_(config), check_(validate_camera_config(config)), rng_(seed), next_s_(kNegInf) {}

void Camera::reset(std::uint64_t seed) noexcept {
  rng_.seed(seed);
  normal_.reset();
  next_s_ = kNegInf;
  last_ = SensorStatus::NotDue;
}

SensorStatus Camera::sample(double t_s, const Vector3d& rel_ned_m, const Vector3d& body_down_ned,
                            RelativeMeasurement& out) noexcept {
  const CameraConfig& c = config_;
  if (!ok()) return last_ = SensorStatus::InvalidConfig;
  if (!std::isfinite(t_s) || !rel_ned_m.allFinite() || (!c.stabilised && !body_down_ned.allFinite())) {
    return last_ = SensorStatus::NonFiniteInput;
  }
  const double axis_norm = body_down_ned.norm();
  if (!c.stabilised && !(axis_norm > 0.0)) return last_ = SensorStatus::NonFiniteInput;
  if (t_s < next_s_ - kEps) return last_ = SensorStatus::NotDue;
  next_s_ = next_on_grid(t_s, c.rate_hz);
  // every frame draws the same numbers, seen or not: the noise of one frame does not depend on the last's view
  const double n0 = normal_(rng_), n1 = normal_(rng_), n2 = normal_(rng_);
  const double u = static_cast<double>(rng_() >> 11) * 0x1.0p-53;  // [0, 1)
  const double range_m = rel_ned_m.norm();
  if (range_m < c.min_range_m) return last_ = SensorStatus::TooNear;
  if (range_m > c.max_range_m) return last_ = SensorStatus::TooFar;
  const Vector3d axis = c.stabilised ? Vector3d::UnitZ() : Vector3d(body_down_ned / axis_norm);
  // off the axis by more than the half-angle (range_m > 0 here unless min_range_m is 0: then the marker is seen)
  if (range_m > 0.0 && axis.dot(rel_ned_m) < range_m * std::cos(c.fov_half_angle_rad)) {
    return last_ = SensorStatus::OutOfView;
  }
  if (u < c.dropout) return last_ = SensorStatus::Dropout;
  const double sigma = sigma_at(range_m);
  out.taken_s = t_s;
  out.received_s = t_s + c.latency_s;
  out.rel_ned_m = rel_ned_m + sigma * Vector3d(n0, n1, n2);
  out.sigma_m = sigma;
  out.sigma_d_m = sigma;
  return last_ = SensorStatus::Measured;
}

// ---- RtkBaseline ----------------------------------------------------------------------------------------------

RtkBaseline::RtkBaseline(const RtkBaselineConfig& config, std::uint64_t seed) noexcept
    : config_(config),
      check_(validate_rtk_baseline_config(config)),
      rng_(seed),
      next_s_(kNegInf),
      last_epoch_s_(kNegInf) {}

void RtkBaseline::reset(std::uint64_t seed) noexcept {
  rng_.seed(seed);
  normal_.reset();
  next_s_ = kNegInf;
  last_epoch_s_ = kNegInf;
  lost_ = false;
  lost_until_s_ = 0.0;
  last_ = SensorStatus::NotDue;
}

double RtkBaseline::uniform() noexcept { return (static_cast<double>(rng_() >> 11) + 1.0) * 0x1.0p-53; }

SensorStatus RtkBaseline::sample(double t_s, const Vector3d& rel_ned_m, RelativeMeasurement& out) noexcept {
  const RtkBaselineConfig& c = config_;
  if (!ok()) return last_ = SensorStatus::InvalidConfig;
  if (!std::isfinite(t_s) || !rel_ned_m.allFinite()) return last_ = SensorStatus::NonFiniteInput;
  if (t_s < next_s_ - kEps) return last_ = SensorStatus::NotDue;
  next_s_ = next_on_grid(t_s, c.rate_hz);
  // the fix's losses, a two-state process: a loss begins within the time since the last epoch with probability
  // 1 - e^(-rate dt) and lasts an exponential time of mean loss_mean_s
  const double dt = std::isfinite(last_epoch_s_) ? t_s - last_epoch_s_ : 0.0;
  last_epoch_s_ = t_s;
  const double u_loss = uniform(), u_len = uniform();
  const double n0 = normal_(rng_), n1 = normal_(rng_), n2 = normal_(rng_);
  if (lost_ && t_s >= lost_until_s_) lost_ = false;
  if (!lost_ && c.loss_rate_per_s > 0.0 && dt > 0.0 && u_loss > std::exp(-c.loss_rate_per_s * dt)) {
    lost_ = true;
    lost_until_s_ = t_s - c.loss_mean_s * std::log(u_len);
  }
  if (lost_) return last_ = SensorStatus::FixLost;
  if (rel_ned_m.norm() > c.max_baseline_m) return last_ = SensorStatus::TooFar;
  out.taken_s = t_s;
  out.received_s = t_s + c.latency_s;
  out.rel_ned_m = rel_ned_m + Vector3d(c.sigma_m * n0, c.sigma_m * n1, c.sigma_d_m * n2);
  out.sigma_m = c.sigma_m;
  out.sigma_d_m = c.sigma_d_m;
  return last_ = SensorStatus::Measured;
}

}  // namespace landguide
