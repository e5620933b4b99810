#include "landguide/autopilot_model.hpp"

#include <algorithm>
#include <cmath>

#include "config_checker.hpp"

namespace landguide {

namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

constexpr double kG = 9.80665;
constexpr double kMaxD = 7.5;  // AC_PosControl: the vertical shaping's upward-acceleration ceiling, m/s^2
constexpr double kOverspeedGain = 2.0;

// ---- AP_Math/control.cpp, as firmware_sim/poscontrol.py ports it (same operations, same order) ----

double clamp(double x, double lo, double hi) noexcept { return x < lo ? lo : (x > hi ? hi : x); }

// v scaled down to length m (m >= 0) when longer; true when it was.
bool limit_length(Vector2d& v, double m) noexcept {
  const double n = std::hypot(v.x(), v.y());
  if (m >= 0.0 && n > m && n > 0.0) {
    v *= m / n;
    return true;
  }
  return false;
}

double sqrt_controller(double error, double p, double second_ord_lim, double dt) noexcept {
  double rate;
  if (second_ord_lim <= 0.0) {
    rate = error * p;
  } else if (p == 0.0) {
    rate = error != 0.0 ? std::copysign(std::sqrt(2.0 * second_ord_lim * std::abs(error)), error) : 0.0;
  } else {
    const double linear_dist = second_ord_lim / (p * p);
    if (error > linear_dist) {
      rate = std::sqrt(2.0 * second_ord_lim * (error - linear_dist / 2.0));
    } else if (error < -linear_dist) {
      rate = -std::sqrt(2.0 * second_ord_lim * (-error - linear_dist / 2.0));
    } else {
      rate = error * p;
    }
  }
  if (dt > 0.0) {
    const double bound = std::abs(error) / dt;  // never past the error within one step
    return clamp(rate, -bound, bound);
  }
  return rate;
}

Vector2d sqrt_controller2(const Vector2d& e, double p, double second_ord_lim, double dt) noexcept {
  const double n = std::hypot(e.x(), e.y());
  if (n <= 0.0) return Vector2d::Zero();
  const double c = sqrt_controller(n, p, second_ord_lim, dt) / n;
  return Vector2d(e.x() * c, e.y() * c);
}

double inv_sqrt_controller(double output, double p, double d_max) noexcept {
  if (d_max > 0.0 && p == 0.0) return output * output / (2.0 * d_max);
  if (d_max <= 0.0 && p != 0.0) return output / p;
  if (d_max <= 0.0 && p == 0.0) return 0.0;
  const double linear_velocity = d_max / p;
  if (std::abs(output) < linear_velocity) return output / p;
  const double linear_dist = d_max / (p * p);
  const double stopping_dist = linear_dist * 0.5 + output * output / (2.0 * d_max);
  return output > 0.0 ? stopping_dist : -stopping_dist;
}

double sqrt_controller_accel(double error, double rate_cmd, double rate_state, double p,
                             double second_ord_lim) noexcept {
  if (!(rate_cmd * rate_state > 0.0)) return 0.0;
  if (second_ord_lim <= 0.0) return -p * rate_state;
  if (p <= 0.0) return rate_cmd == 0.0 ? 0.0 : -(second_ord_lim / std::abs(rate_cmd)) * rate_state;
  if (std::abs(error) <= second_ord_lim / (p * p)) return -p * rate_state;
  if (rate_cmd == 0.0) return 0.0;
  return -(second_ord_lim / std::abs(rate_cmd)) * rate_state;
}

double shape_accel(double accel_desired, double accel, double jerk_max, double dt) noexcept {
  if (dt > 0.0) {
    const double step = jerk_max * dt;
    accel += clamp(accel_desired - accel, -step, step);
  }
  return accel;
}

Vector2d shape_accel_xy(const Vector2d& accel_desired, const Vector2d& accel, double jerk_max, double dt) noexcept {
  if (dt <= 0.0) return accel;
  Vector2d d = accel_desired - accel;
  limit_length(d, jerk_max * dt);
  return accel + d;
}

// The acceleration within accel_max with the part across the velocity kept first; true when it was limited.
bool limit_accel_xy(const Vector2d& vel, Vector2d& accel, double accel_max) noexcept {
  if (accel_max <= 0.0) return false;
  if (accel.x() * accel.x() + accel.y() * accel.y() <= accel_max * accel_max) return false;
  const double vn = std::hypot(vel.x(), vel.y());
  if (vn == 0.0) {
    limit_length(accel, accel_max);
    return true;
  }
  const Vector2d u(vel.x() / vn, vel.y() / vn);
  double a_dir = u.x() * accel.x() + u.y() * accel.y();
  Vector2d cross(accel.x() - u.x() * a_dir, accel.y() - u.y() * a_dir);
  if (limit_length(cross, accel_max)) {
    a_dir = 0.0;
  } else {
    const double m = std::sqrt(std::max(accel_max * accel_max - (cross.x() * cross.x() + cross.y() * cross.y()), 0.0));
    a_dir = clamp(a_dir, -m, m);
  }
  accel = Vector2d(cross.x() + u.x() * a_dir, cross.y() + u.y() * a_dir);
  return true;
}

// The acceleration within accel_max: braking along the velocity first, else the part across it first.
Vector2d limit_accel_corner_xy(const Vector2d& vel, const Vector2d& accel_in, double accel_max) noexcept {
  if (accel_max <= 0.0) return accel_in;
  Vector2d accel = accel_in;
  const double vn = std::hypot(vel.x(), vel.y());
  if (vn == 0.0) {
    limit_length(accel, accel_max);
    return accel;
  }
  limit_length(accel, 2.0 * accel_max);
  const Vector2d u(vel.x() / vn, vel.y() / vn);
  double a_dir = accel.x() * u.x() + accel.y() * u.y();
  Vector2d along(u.x() * a_dir, u.y() * a_dir);
  Vector2d cross(accel.x() - along.x(), accel.y() - along.y());
  if (a_dir > 0.0) {
    const double c = std::min(std::hypot(cross.x(), cross.y()), accel_max);
    const double along_max = std::sqrt(std::max(accel_max * accel_max - c * c, 0.0));
    limit_length(cross, accel_max);
    limit_length(along, along_max);
    return cross + along;
  }
  a_dir = std::max(a_dir, -accel_max);
  along = Vector2d(u.x() * a_dir, u.y() * a_dir);
  const double cross_max = std::sqrt(std::max(accel_max * accel_max - a_dir * a_dir, 0.0));
  limit_length(cross, cross_max);
  return cross + along;
}

double shape_vel_accel(double vel_desired, double accel_desired, double vel, double accel, double accel_min,
                       double accel_max, double jerk_max, double dt, bool limit_total_accel) noexcept {
  const double vel_error = vel_desired - vel;
  const double kpa = vel_error > 0.0 ? jerk_max / accel_max : jerk_max / -accel_min;
  double accel_target = clamp(sqrt_controller(vel_error, kpa, jerk_max, dt), accel_min, accel_max);
  accel_target += accel_desired;
  if (limit_total_accel) accel_target = clamp(accel_target, accel_min, accel_max);
  return shape_accel(accel_target, accel, jerk_max, dt);
}

Vector2d shape_vel_accel_xy(const Vector2d& vel_desired, const Vector2d& accel_desired, const Vector2d& vel,
                            const Vector2d& accel, double accel_max, double jerk_max, double dt,
                            bool limit_total_accel) noexcept {
  const double kpa = jerk_max / accel_max;
  Vector2d target = sqrt_controller2(vel_desired - vel, kpa, jerk_max, dt);
  target = limit_accel_corner_xy(vel, target, accel_max);
  target += accel_desired;
  if (limit_total_accel) limit_length(target, accel_max);
  return shape_accel_xy(target, accel, jerk_max, dt);
}

double shape_pos_vel_accel(double pos_desired, double vel_desired, double accel_desired, double pos, double vel,
                           double accel, double vel_min, double vel_max, double accel_min, double accel_max,
                           double jerk_max, double dt, bool limit_total) noexcept {
  const double pos_error = pos_desired - pos;
  const double accel_lim = pos_error > 0.0 ? -accel_min : accel_max;
  const double k_v = jerk_max / accel_lim;
  const double vel_corr = vel - vel_desired;
  double cmd = sqrt_controller(pos_error, k_v, accel_lim, dt);
  cmd += sqrt_controller_accel(pos_error, cmd, vel_corr, k_v, accel_lim) / k_v;
  if (vel_min < 0.0) cmd = std::max(cmd, vel_min);
  if (vel_max > 0.0) cmd = std::min(cmd, vel_max);
  double vel_target = vel_desired + cmd;
  if (limit_total) {
    if (vel_min < 0.0) vel_target = std::max(vel_target, vel_min);
    if (vel_max > 0.0) vel_target = std::min(vel_target, vel_max);
  }
  double accel_target = clamp((vel_target - vel) * k_v, accel_min, accel_max) + accel_desired;
  if (limit_total) accel_target = clamp(accel_target, accel_min, accel_max);
  return shape_accel(accel_target, accel, jerk_max, dt);
}

Vector2d shape_pos_vel_accel_xy(const Vector2d& pos_desired, const Vector2d& vel_desired,
                                const Vector2d& accel_desired, const Vector2d& pos, const Vector2d& vel,
                                const Vector2d& accel, double vel_max, double accel_max, double jerk_max, double dt,
                                bool limit_total) noexcept {
  const double k_v = jerk_max / accel_max;
  const Vector2d e = pos_desired - pos;
  const double n = std::hypot(e.x(), e.y());
  Vector2d corr = Vector2d::Zero();
  if (n > 0.0) {
    const double proj = ((vel.x() - vel_desired.x()) * e.x() + (vel.y() - vel_desired.y()) * e.y()) / n;
    double c = sqrt_controller(n, k_v, accel_max, dt);
    c += sqrt_controller_accel(n, c, proj, k_v, accel_max) / k_v;
    if (vel_max > 0.0) c = clamp(c, -vel_max, vel_max);
    corr = Vector2d(e.x() * c / n, e.y() * c / n);
  }
  Vector2d vel_target = vel_desired + corr;
  if (limit_total && vel_max > 0.0) limit_length(vel_target, vel_max);
  Vector2d a = limit_accel_corner_xy(vel, (vel_target - vel) * k_v, accel_max);
  a += accel_desired;
  if (limit_total) limit_length(a, accel_max);
  return shape_accel_xy(a, accel, jerk_max, dt);
}

// The desired trajectory's step (update_pos_vel_accel_xy): not moved on along the limit vector while the errors
// point that way.
void update_pos_vel_accel_xy(Vector2d& pos, Vector2d& vel, const Vector2d& accel, double dt, const Vector2d& limit,
                             const Vector2d& pos_error, const Vector2d& vel_error) noexcept {
  const double half = 0.5 * dt * dt;
  Vector2d dp(vel.x() * dt + accel.x() * half, vel.y() * dt + accel.y() * half);
  const bool has_limit = !(limit.x() == 0.0 && limit.y() == 0.0);
  if (has_limit && dp.dot(limit) > 0.0 && pos_error.dot(limit) > 0.0) dp.setZero();
  pos += dp;
  Vector2d dv(accel.x() * dt, accel.y() * dt);
  if (has_limit && !(dv.x() == 0.0 && dv.y() == 0.0)) {
    if (dv.dot(limit) > 0.0 && vel_error.dot(limit) > 0.0 && !(vel.dot(limit) < 0.0)) dv.setZero();
  }
  vel += dv;
}

// The vertical's (limit 0: free), and a setpoint's own advance.
void update_pos_vel_accel(double& pos, double& vel, double accel, double dt) noexcept {
  pos += vel * dt + accel * 0.5 * dt * dt;
  vel += accel * dt;
}

double lowpass_alpha(double dt, double hz) noexcept {
  if (hz <= 0.0 || dt <= 0.0) return 1.0;
  const double rc = 1.0 / (2.0 * kPi * hz);
  return dt / (dt + rc);
}

// The thrust curve of SITL's motors, (1 - e) t + e t^2.
double thrust_curve(double throttle, double expo) noexcept { return (1.0 - expo) * throttle + expo * throttle * throttle; }

}  // namespace

ConfigCheck validate_autopilot_config(const AutopilotConfig& c) noexcept { return detail::check_params(c); }

AutopilotModel::AutopilotModel(const AutopilotConfig& config) noexcept
    : config_(config), check_(validate_autopilot_config(config)) {
  reset(Vector3d::Zero(), Vector3d::Zero(), 0.0);
}

double AutopilotModel::accel_max_lean_mps2() const noexcept { return kG * std::tan(config_.angle_max_rad); }

Vector3d AutopilotModel::pos_desired_ned() const noexcept {
  return Vector3d(pos_desired_ne_.x(), pos_desired_ne_.y(), pos_desired_d_);
}

Vector3d AutopilotModel::vel_desired_ned() const noexcept {
  return Vector3d(vel_desired_ne_.x(), vel_desired_ne_.y(), vel_desired_d_);
}

double AutopilotModel::lift_mps2(double throttle) const noexcept {
  // Upward acceleration above gravity; the hover throttle holds 1 g.
  const double e = config_.mot_thst_expo;
  return kG * (thrust_curve(throttle, e) / thrust_curve(config_.mot_thst_hover, e) - 1.0);
}

Vector3d AutopilotModel::mean_wind_ned(double height_m) const noexcept {
  // SIMState.cpp update_simulated_wind: SIM_WIND_SPD scaled by SIM_WIND_T's profile at the height above ground,
  // never negative; SIM_Aircraft.cpp update_wind: the vector it comes from (SIM_WIND_DIR, SIM_WIND_DIR_Z), negated.
  const AutopilotConfig& c = config_;
  const double h = std::max(height_m, 0.0);
  double speed = c.sim_wind_spd_mps;
  if (c.sim_wind_t == WindProfile::SquareLaw) {
    if (h < c.sim_wind_t_alt_m) speed *= std::sqrt(h / c.sim_wind_t_alt_m);
  } else if (c.sim_wind_t == WindProfile::Linear) {
    speed += (h - c.sim_wind_t_alt_m) * c.sim_wind_t_coef;
  }
  speed = std::max(speed, 0.0);
  return -speed * Vector3d(std::cos(c.sim_wind_dir_rad) * std::cos(c.sim_wind_dir_z_rad),
                           std::sin(c.sim_wind_dir_rad) * std::cos(c.sim_wind_dir_z_rad),
                           std::sin(c.sim_wind_dir_z_rad));
}

Vector3d AutopilotModel::drag(const Vector3d& vel, const Vector3d& wind) const noexcept {
  // SITL's frame on the air-relative velocity: rotor momentum drag and body drag; horizontally on the airspeed's
  // magnitude, vertically per axis (SIM_Frame.cpp's drag_bf.z, SIM_Motor.cpp's momentum_drag.z).
  const Vector3d air = wind - vel;
  Vector3d d = config_.sim_drag_mcoef_per_s * air;
  if (config_.sim_drag_bcoef_kgm2 > 0.0) {
    const double k = 0.5 * config_.air_density_kgm3 / config_.sim_drag_bcoef_kgm2;
    const double h = std::hypot(air.x(), air.y());
    d += Vector3d(k * h * air.x(), k * h * air.y(), k * std::abs(air.z()) * air.z());
  }
  return d;
}

void AutopilotModel::seed_turbulence(std::uint64_t seed) noexcept {
  rng_state_ = seed;
  has_normal_cached_ = false;
  normal_cached_ = 0.0;
  turb_h_ = turb_v_ = 0.0;
}

double AutopilotModel::uniform() noexcept {
  // SplitMix64 (firmware_sim/copter.py's Turbulence: the same draws); 53 bits to [0, 1)
  rng_state_ += 0x9E3779B97F4A7C15ULL;
  std::uint64_t z = rng_state_;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * (1.0 / 9007199254740992.0);
}

double AutopilotModel::normal() noexcept {
  // Aircraft::rand_normal: the polar Box-Muller, its second value kept for the next call
  if (has_normal_cached_) {
    has_normal_cached_ = false;
    return normal_cached_;
  }
  double x, y, r;
  do {
    x = 2.0 * uniform() - 1.0;
    y = 2.0 * uniform() - 1.0;
    r = x * x + y * y;
  } while (r == 0.0 || r > 1.0);
  const double d = std::sqrt(-2.0 * std::log(r) / r);
  normal_cached_ = y * d;
  has_normal_cached_ = true;
  return x * d;
}

Vector3d AutopilotModel::flown_drag(double dt) noexcept {
  // The drag over one step. Without turbulence the wind is the mean at the vehicle's height. With it, SITL's
  // update_wind once a physics step (SIM_RATE_HZ): the azimuth drawn anew (SITL adds 2 rand() degrees, which
  // leaves it uniform), each speed through the IIR y = 0.98 y + (1 - 0.98) 10 SIM_WIND_TURB N(0, 1) (standard
  // deviation SIM_WIND_TURB); the drag averaged over those sub-steps, the vehicle's velocity held.
  const AutopilotConfig& c = config_;
  const Vector3d mean = mean_wind_ned(-pos_.z());
  if (!(c.sim_wind_turb_mps > 0.0)) {
    wind_ = mean;
    return drag(vel_, mean);
  }
  constexpr double kIir = 0.98;
  const double turb = 10.0 * c.sim_wind_turb_mps;
  const int n = std::max(1, static_cast<int>(std::lround(dt * c.sim_rate_hz)));
  Vector3d sum_drag = Vector3d::Zero(), sum_wind = Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    const double azimuth = 2.0 * kPi * uniform();
    turb_h_ = turb_h_ * kIir + turb * normal() * (1.0 - kIir);
    turb_v_ = turb_v_ * kIir + turb * normal() * (1.0 - kIir);
    const Vector3d wind = mean - Vector3d(std::cos(azimuth) * turb_h_, std::sin(azimuth) * turb_h_, turb_v_);
    sum_drag += drag(vel_, wind);
    sum_wind += wind;
  }
  wind_ = sum_wind / n;
  return sum_drag / n;
}

void AutopilotModel::reset(const Vector3d& pos, const Vector3d& vel, double t_s) noexcept {
  if (!pos.allFinite() || !vel.allFinite() || !std::isfinite(t_s)) return;
  t_s_ = t_s;
  pos_ = pos;
  vel_ = vel;
  // Trimmed: the tilt holds the drag at this velocity off (within the lean limit), thrust at hover.
  wind_ = mean_wind_ned(-pos.z());
  Vector2d trim = -drag(vel, wind_).head<2>();
  limit_length(trim, accel_max_lean_mps2());
  for (int i = 0; i < 2; ++i) {
    att_[i] = att_target_[i] = std::atan2(trim(i), kG);
    att_rate_[i] = att_accel_[i] = 0.0;
  }
  acc_ = Vector3d(kG * std::tan(att_[0]), kG * std::tan(att_[1]), 0.0);
  drag_ = drag(vel, wind_);
  throttle_ = throttle_in_ = config_.mot_thst_hover;
  submode_ = SetpointKind::Velocity;
  target_pos_ = pos;
  target_vel_ = vel;
  target_acc_.setZero();
  received_s_ = t_s;
  limit_ne_.setZero();
  p_ne_error_.setZero();
  p_d_error_ = 0.0;
  v_ne_error_.setZero();
  v_ne_derivative_.setZero();
  v_ne_integrator_.setZero();
  v_d_error_ = 0.0;
  a_d_error_ = 0.0;
  start_controllers(true);
}

// ---- AC_PosControl ----------------------------------------------------------------------------------------------

void AutopilotModel::start_controllers(bool accel_from_estimate) noexcept {
  // ModeGuided::pva_control_start: the limits from WPNAV_*, both controllers from the vehicle's state.
  const AutopilotConfig& c = config_;
  vel_max_ne_ = c.wp_speed_mps;
  accel_max_ne_ = c.wp_accel_mps2;
  jerk_max_ne_ = c.psc_jerk_xy_mps3;
  p_ne_d1_max_ = c.wp_accel_mps2;
  p_ne_error_max_ = inv_sqrt_controller(c.wp_speed_mps, c.psc_pos_xy_p, p_ne_d1_max_);
  vel_max_down_ = c.wp_speed_dn_mps;
  vel_max_up_ = c.wp_speed_up_mps;
  accel_max_d_ = c.wp_accel_z_mps2;
  // not beyond what the vertical acceleration PID's 20 Hz filters pass
  jerk_max_d_ = std::min(c.psc_jerk_z_mps3, std::min(kG, accel_max_d_) * (2.0 * kPi * 20.0) / 5.0);
  p_d_d1_max_ = c.wp_accel_z_mps2;
  p_d_error_min_ = inv_sqrt_controller(-c.wp_speed_dn_mps, c.psc_pos_z_p, p_d_d1_max_);
  p_d_error_max_ = inv_sqrt_controller(c.wp_speed_up_mps, c.psc_pos_z_p, p_d_d1_max_);
  d_init_controller();
  ne_init_controller(accel_from_estimate);
}

void AutopilotModel::ne_init_controller(bool accel_from_estimate) noexcept {
  // To the current position and velocity; the acceleration target kept (or, not running, the tilt's), and the
  // velocity PID's I term holding it.
  pos_desired_ne_ = pos_.head<2>();
  vel_target_ne_ = vel_desired_ne_ = vel_.head<2>();
  accel_desired_ne_.setZero();
  if (accel_from_estimate) accel_target_ne_ = acc_.head<2>();
  limit_length(accel_target_ne_, accel_max_lean_mps2());
  v_ne_reset_ = true;
  v_ne_integrator_ = accel_target_ne_;  // kff 0
  limit_length(v_ne_integrator_, config_.psc_vel_xy_imax_mps2);
}

void AutopilotModel::d_init_controller() noexcept {
  pos_desired_d_ = pos_.z();
  vel_target_d_ = vel_desired_d_ = vel_.z();
  v_d_reset_ = true;
  // the vertical acceleration as the IMU measures it: the thrust's and the drag's
  const double accel_d = acc_.z() + drag_.z();
  accel_target_d_ = clamp(accel_d, -accel_max_d_, accel_max_d_);
  accel_desired_d_ = accel_target_d_;
  // the acceleration PID's I term set to give the current throttle
  a_d_reset_ = true;
  a_d_integrator_ = -(throttle_in_ - config_.mot_thst_hover) - config_.psc_acc_z_p * (accel_target_d_ - accel_d);
}

void AutopilotModel::advance_ne(double dt) noexcept {
  update_pos_vel_accel_xy(pos_desired_ne_, vel_desired_ne_, accel_desired_ne_, dt, limit_ne_, p_ne_error_,
                          v_ne_error_);
}

void AutopilotModel::advance_d(double dt) noexcept {
  update_pos_vel_accel(pos_desired_d_, vel_desired_d_, accel_desired_d_, dt);
}

double AutopilotModel::overspeed_gain() const noexcept {
  if (vel_desired_d_ > vel_max_down_ && vel_max_down_ != 0.0) return kOverspeedGain * vel_desired_d_ / vel_max_down_;
  if (vel_desired_d_ < -vel_max_up_ && vel_max_up_ != 0.0) return -kOverspeedGain * vel_desired_d_ / vel_max_up_;
  return 1.0;
}

Vector2d AutopilotModel::input_vel_accel_ne(const Vector2d& vel, const Vector2d& accel, double dt) noexcept {
  advance_ne(dt);
  accel_desired_ne_ = shape_vel_accel_xy(vel, accel, vel_desired_ne_, accel_desired_ne_, accel_max_ne_, jerk_max_ne_,
                                         dt, false);
  return vel + accel * dt;  // the caller's target moves on by its acceleration
}

double AutopilotModel::input_vel_accel_d(double vel, double accel, double dt) noexcept {
  const double gain = overspeed_gain();
  const double amax = accel_max_d_ * gain, jerk = jerk_max_d_ * gain;
  advance_d(dt);
  accel_desired_d_ = shape_vel_accel(vel, accel, vel_desired_d_, accel_desired_d_, -amax, clamp(amax, 0.0, kMaxD),
                                     jerk, dt, false);
  return vel + accel * dt;
}

void AutopilotModel::input_pos_vel_accel_ne(Vector2d& pos, Vector2d& vel, const Vector2d& accel, double dt) noexcept {
  advance_ne(dt);
  accel_desired_ne_ = shape_pos_vel_accel_xy(pos, vel, accel, pos_desired_ne_, vel_desired_ne_, accel_desired_ne_,
                                             vel_max_ne_, accel_max_ne_, jerk_max_ne_, dt, false);
  update_pos_vel_accel_xy(pos, vel, accel, dt, Vector2d::Zero(), Vector2d::Zero(), Vector2d::Zero());
}

void AutopilotModel::input_pos_vel_accel_d(double& pos, double& vel, double accel, double dt) noexcept {
  const double gain = overspeed_gain();
  const double amax = accel_max_d_ * gain, jerk = jerk_max_d_ * gain;
  advance_d(dt);
  accel_desired_d_ = shape_pos_vel_accel(pos, vel, accel, pos_desired_d_, vel_desired_d_, accel_desired_d_,
                                         -vel_max_up_, vel_max_down_, -amax, clamp(amax, 0.0, kMaxD), jerk, dt, false);
  update_pos_vel_accel(pos, vel, accel, dt);
}

Vector2d AutopilotModel::ne_update_controller(double dt) noexcept {
  const AutopilotConfig& c = config_;
  // P on position (the desired position pulled in within error_max of the vehicle)
  Vector2d e = pos_desired_ne_ - pos_.head<2>();
  if (p_ne_error_max_ > 0.0 && limit_length(e, p_ne_error_max_)) pos_desired_ne_ = pos_.head<2>() + e;
  p_ne_error_ = e;
  vel_target_ne_ = sqrt_controller2(e, c.psc_pos_xy_p, p_ne_d1_max_, 0.0) + vel_desired_ne_;
  // PID on velocity (AC_PID_2D: filtered error and derivative; the I term not grown along the limit vector)
  const Vector2d raw = vel_target_ne_ - vel_.head<2>();
  if (v_ne_reset_) {
    v_ne_reset_ = false;
    v_ne_error_ = raw;
    v_ne_derivative_.setZero();
  } else {
    const Vector2d last = v_ne_error_;
    const double a = lowpass_alpha(dt, c.psc_vel_xy_filt_hz);
    v_ne_error_ = last + (raw - last) * a;
    if (dt > 0.0) {
      const double b = lowpass_alpha(dt, c.psc_vel_xy_filt_hz);
      const Vector2d d = (v_ne_error_ - last) / dt;
      v_ne_derivative_ = v_ne_derivative_ + (d - v_ne_derivative_) * b;
    }
  }
  const Vector2d di = v_ne_error_ * c.psc_vel_xy_i * dt;
  const double old = std::hypot(v_ne_integrator_.x(), v_ne_integrator_.y());
  Vector2d integ = v_ne_integrator_ + di;
  if (di.dot(limit_ne_) > 0.0) limit_length(integ, old);
  limit_length(integ, c.psc_vel_xy_imax_mps2);
  v_ne_integrator_ = integ;
  Vector2d accel = v_ne_error_ * c.psc_vel_xy_p + integ + v_ne_derivative_ * c.psc_vel_xy_d;
  accel += accel_desired_ne_;
  const Vector2d unlimited = accel;
  const bool limited = limit_accel_xy(vel_desired_ne_, accel, accel_max_lean_mps2());
  limit_ne_ = limited ? unlimited : Vector2d::Zero();
  accel_target_ne_ = accel;
  return accel;
}

void AutopilotModel::d_update_controller(double dt) noexcept {
  const AutopilotConfig& c = config_;
  // P on position (AC_P_1D)
  double e = pos_desired_d_ - pos_.z();
  if (p_d_error_min_ < 0.0 && e < p_d_error_min_) {
    e = p_d_error_min_;
    pos_desired_d_ = pos_.z() + e;
  } else if (p_d_error_max_ > 0.0 && e > p_d_error_max_) {
    e = p_d_error_max_;
    pos_desired_d_ = pos_.z() + e;
  }
  p_d_error_ = e;
  vel_target_d_ = sqrt_controller(e, c.psc_pos_z_p, p_d_d1_max_, 0.0) + vel_desired_d_;
  // P on velocity (AC_PID_Basic, filtered error)
  if (v_d_reset_) {
    v_d_reset_ = false;
    v_d_error_ = vel_target_d_ - vel_.z();
  } else {
    v_d_error_ += lowpass_alpha(dt, c.psc_vel_z_filt_hz) * ((vel_target_d_ - vel_.z()) - v_d_error_);
  }
  accel_target_d_ = v_d_error_ * c.psc_vel_z_p + accel_desired_d_;
  // the acceleration PID: throttle = hover - PID(target - estimate), both down-positive
  const double hover = c.mot_thst_hover;
  const double imax = std::max(c.psc_acc_z_imax, hover);
  if (a_d_reset_) {
    a_d_reset_ = false;
    a_d_error_ = accel_target_d_ - (acc_.z() + drag_.z());  // the IMU's: the thrust's and the drag's
  } else {
    a_d_error_ += lowpass_alpha(dt, c.psc_acc_z_filt_hz) * ((accel_target_d_ - (acc_.z() + drag_.z())) - a_d_error_);
  }
  if (c.psc_acc_z_i != 0.0) {
    a_d_integrator_ = clamp(a_d_integrator_ + a_d_error_ * c.psc_acc_z_i * dt, -imax, imax);
  } else {
    a_d_integrator_ = 0.0;
  }
  const double thrust_d = a_d_error_ * c.psc_acc_z_p + a_d_integrator_;
  throttle_in_ = clamp(hover - thrust_d, 0.0, 1.0);
}

// ---- GUIDED ------------------------------------------------------------------------------------------------------

bool AutopilotModel::set_setpoint(const AutopilotSetpoint& sp) noexcept {
  if (sp.kind == SetpointKind::None) return true;
  if (!std::isfinite(sp.t_s)) return false;
  SetpointKind submode = SetpointKind::Velocity;
  Vector3d pos = pos_, vel = Vector3d::Zero(), acc = Vector3d::Zero();
  switch (sp.kind) {
    case SetpointKind::Velocity:
      if (!sp.vel_ned.allFinite() || !sp.acc_ned.allFinite()) return false;
      vel = sp.vel_ned;
      acc = sp.acc_ned;
      break;
    case SetpointKind::PositionVelocity:
      if (!sp.pos_ned.allFinite() || !sp.vel_ned.allFinite() || !sp.acc_ned.allFinite()) return false;
      submode = SetpointKind::PositionVelocity;
      pos = sp.pos_ned;
      vel = sp.vel_ned;
      acc = sp.acc_ned;
      break;
    case SetpointKind::Brake:
      if (!sp.pos_ned.allFinite()) return false;
      submode = SetpointKind::PositionVelocity;
      pos = sp.pos_ned;
      break;
    default:
      return false;
  }
  // a new kind of target restarts the controllers from the vehicle's state (pva_control_start)
  if (submode != submode_) start_controllers(false);
  submode_ = submode;
  target_pos_ = pos;
  target_vel_ = vel;
  target_acc_ = acc;
  received_s_ = sp.t_s;
  return true;
}

void AutopilotModel::guided(double dt) noexcept {
  const AutopilotConfig& c = config_;
  const bool timed_out = (t_s_ - received_s_) > std::max(c.guid_timeout_s, 0.1);
  if (timed_out) {  // GUID_TIMEOUT: velocity and acceleration zeroed, silently
    target_vel_.setZero();
    target_acc_.setZero();
  }
  if (submode_ == SetpointKind::PositionVelocity) {
    // the target moves on along its own velocity and acceleration
    Vector2d p = target_pos_.head<2>(), v = target_vel_.head<2>();
    input_pos_vel_accel_ne(p, v, target_acc_.head<2>(), dt);
    double pz = target_pos_.z(), vz = target_vel_.z();
    input_pos_vel_accel_d(pz, vz, target_acc_.z(), dt);
    target_pos_ = Vector3d(p.x(), p.y(), pz);
    target_vel_ = Vector3d(v.x(), v.y(), vz);
    return;
  }
  if (c.guid_no_velocity_xy) target_vel_.head<2>() = vel_desired_ne_;  // the velocity sent replaced by the desired
  const Vector2d v = input_vel_accel_ne(target_vel_.head<2>(), target_acc_.head<2>(), dt);
  if (c.guid_no_velocity_xy) {
    // no horizontal position or velocity correction: both targets to the vehicle's state, the I term reset
    pos_desired_ne_ = pos_.head<2>();
    vel_target_ne_ = vel_desired_ne_ = vel_.head<2>();
    v_ne_reset_ = true;
    v_ne_integrator_.setZero();
  } else if (c.guid_no_position_xy) {
    pos_desired_ne_ = pos_.head<2>();  // no position correction
  }
  const double vz = input_vel_accel_d(target_vel_.z(), target_acc_.z(), dt);
  target_vel_ = Vector3d(v.x(), v.y(), vz);
}

// ---- the airframe ------------------------------------------------------------------------------------------------

void AutopilotModel::tilt(const Vector2d& accel_ne, double dt) noexcept {
  // The attitude command model (ATC_INPUT_TC, ATC_ACCEL_R_MAX) to the attitude target, then the rate loop's lag.
  const AutopilotConfig& c = config_;
  const double tc = std::max(c.atc_input_tc_s, dt);
  const double accel_max = c.atc_accel_max_radss;
  const double alpha = dt / (std::max(c.sim_att_tc_s, 0.0) + dt);
  for (int i = 0; i < 2; ++i) {
    const double desired = std::atan2(accel_ne(i), kG);
    att_accel_[i] = shape_pos_vel_accel(desired - att_target_[i], 0.0, 0.0, 0.0, att_rate_[i], att_accel_[i], 0.0,
                                        0.0, -accel_max, accel_max, accel_max / tc, dt, true);
    att_rate_[i] += att_accel_[i] * dt;
    att_target_[i] += att_rate_[i] * dt;
    att_[i] += (att_target_[i] - att_[i]) * alpha;
  }
}

void AutopilotModel::step(double dt) noexcept {
  if (!ok() || !std::isfinite(dt) || !(dt > 0.0) || dt > 0.1) return;
  t_s_ += dt;
  guided(dt);
  const Vector2d accel_ne = ne_update_controller(dt);
  d_update_controller(dt);
  tilt(accel_ne, dt);
  // the throttle through the motors' lag to thrust; tilt and angle boost cancel: the vertical acceleration is the
  // thrust's above gravity
  throttle_ += (throttle_in_ - throttle_) * dt / (std::max(config_.sim_thr_tc_s, 0.0) + dt);
  acc_ = Vector3d(kG * std::tan(att_[0]), kG * std::tan(att_[1]), -lift_mps2(throttle_));
  drag_ = flown_drag(dt);
  vel_ += (acc_ + drag_) * dt;
  pos_ += vel_ * dt;
}

}  // namespace landguide
