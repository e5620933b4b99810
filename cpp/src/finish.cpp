#include "landguide/finish.hpp"

#include <algorithm>
#include <cmath>

#include "config_checker.hpp"

namespace landguide {

namespace {

constexpr double kMaxGoAroundTheta = 80.0 * kPi / 180.0;  // the retry point's elevation at most

// The retry point's offset from the deck: horizontal (NED) in rel_h, and the point itself (NED).
Eigen::Vector3d retry_point(const GoAroundConfig& c, const DeckFrame& f, double range_m,
                            Eigen::Vector2d& rel_h) noexcept {
  rel_h = f.rot * (range_m * approach_bearing(c.zeta_des));
  const double height = std::max(c.climb_m, range_m * std::tan(std::min(c.theta_des, kMaxGoAroundTheta)));
  return f.pos_ned + Eigen::Vector3d(rel_h.x(), rel_h.y(), -height);
}

}  // namespace

ConfigCheck validate_finish_config(const FinishConfig& c) noexcept { return detail::check_params(c); }

Finish::Finish(const FinishConfig& config) noexcept : config_(config), check_(validate_finish_config(config)) {}

Result Finish::start(const TargetEstimate& deck, const Eigen::Vector3d& uav_pos) noexcept {
  started_ = false;
  if (!ok()) return Result::ErrorInvalidConfig;
  if (!all_finite(deck) || !uav_pos.allFinite()) return Result::ErrorNonFiniteInput;
  const DeckFrame f = deck_frame(deck);
  offset_ = f.rot.transpose() * (uav_pos.head<2>() - f.pos_ned.head<2>());
  down0_ = down_ = std::min(uav_pos.z(), -0.05);
  started_ = true;
  return Result::Ok;
}

Result Finish::step(const TargetEstimate& deck, double dt, DeckSetpoint& out) noexcept {
  out = DeckSetpoint{};
  if (!ok()) return Result::ErrorInvalidConfig;
  if (!started_) return Result::ErrorNoMeasurement;
  if (!all_finite(deck) || !std::isfinite(dt) || dt < 0.0) return Result::ErrorNonFiniteInput;
  const double rate = config_.descent_mps;
  const DeckFrame f = deck_frame(deck);
  down_ = std::min(down_ + rate * dt, 0.5);  // on through the deck's surface, so the UAV presses onto it
  const bool shrinking = down_ < 0.0;
  const Eigen::Vector2d off = offset_ * (shrinking ? down_ / down0_ : 0.0);
  const Eigen::Vector2d off_dot = shrinking ? Eigen::Vector2d(offset_ * (rate / down0_)) : Eigen::Vector2d::Zero();
  Eigen::Vector2d p_h, v_h, a_h;
  turning_frame_to_ned(f.rot, deck.alpha_t_dot, deck.alpha_t_ddot, off, off_dot, Eigen::Vector2d::Zero(), p_h, v_h,
                       a_h);
  out.pos_ned = f.pos_ned + Eigen::Vector3d(p_h.x(), p_h.y(), down_);
  out.vel_ned = f.vel_ned + Eigen::Vector3d(v_h.x(), v_h.y(), rate);
  out.acc_ned = f.acc_ned + Eigen::Vector3d(a_h.x(), a_h.y(), 0.0);
  return Result::Ok;
}

bool Finish::contact(const Eigen::Vector3d& uav_pos, const Eigen::Vector3d& uav_vel) const noexcept {
  return -uav_pos.z() < config_.contact_height_m && std::abs(uav_vel.z()) < config_.contact_vertical_mps;
}

ConfigCheck validate_go_around_config(const GoAroundConfig& c) noexcept {
  ConfigCheck check;
  detail::Checker v(check);
  v.params(c);
  if (!(c.min_back_m <= c.back_m)) {
    v.fail("min_back_m", "min_back_m must be at most back_m (%g m), got %g", c.back_m, c.min_back_m);
  }
  return check;
}

double go_around_range(const GoAroundConfig& c, const TargetEstimate& deck, double reach_xy_mps2) noexcept {
  // The offset's own acceleration in the turning frame, w' J q - w^2 q: |.| = r sqrt(w^4 + w'^2).
  const double w = deck.alpha_t_dot, w_dot = deck.alpha_t_ddot;
  const double per_m = std::sqrt(w * w * w * w + w_dot * w_dot);
  const double allowed = c.reach_share * reach_xy_mps2;
  if (!(per_m > 0.0) || !(allowed < std::numeric_limits<double>::infinity())) return c.back_m;
  return std::min(c.back_m, std::max(c.min_back_m, allowed / per_m));
}

Eigen::Vector3d go_around_point(const GoAroundConfig& c, const TargetEstimate& deck, double reach_xy_mps2) noexcept {
  Eigen::Vector2d rel_h;
  return retry_point(c, deck_frame(deck), go_around_range(c, deck, reach_xy_mps2), rel_h);
}

Result go_around_step(const GoAroundConfig& c, const TargetEstimate& deck, const Eigen::Vector3d& uav_pos,
                      bool& reached, Eigen::Vector3d& vel_ned) noexcept {
  Eigen::Vector3d acc_ned;
  return go_around_step(c, deck, uav_pos, reached, vel_ned, acc_ned);
}

Result go_around_step(const GoAroundConfig& c, const TargetEstimate& deck, const Eigen::Vector3d& uav_pos,
                      bool& reached, Eigen::Vector3d& vel_ned, Eigen::Vector3d& acc_ned,
                      double reach_xy_mps2) noexcept {
  reached = false;
  vel_ned.setZero();
  acc_ned.setZero();
  if (validate_go_around_config(c).code != Result::Ok) return Result::ErrorInvalidConfig;
  if (!all_finite(deck) || !uav_pos.allFinite()) return Result::ErrorNonFiniteInput;
  const DeckFrame f = deck_frame(deck);
  Eigen::Vector2d rel_h;
  if (!(reach_xy_mps2 > 0.0)) return Result::ErrorNonFiniteInput;  // NaN too
  const Eigen::Vector3d err = retry_point(c, f, go_around_range(c, deck, reach_xy_mps2), rel_h) - uav_pos;
  if (err.norm() < 1.0) {
    reached = true;
    return Result::Ok;
  }
  // Horizontal: toward the point at 0.5/s, within speed_mps, slowed while low over the deck (it climbs first); the
  // point's own velocity (the deck's, and its turn carrying rel_h) fed forward.
  const double above_m = -uav_pos.z();
  Eigen::Vector2d v_h = 0.5 * err.head<2>();
  const double v_max = c.speed_mps * std::min(std::max(above_m / 2.0, 0.1), 1.0);
  if (v_h.norm() > v_max) v_h *= v_max / v_h.norm();
  v_h += f.vel_ned.head<2>() + deck.alpha_t_dot * Eigen::Vector2d(-rel_h.y(), rel_h.x());
  const double v_d = std::min(std::max(0.5 * err.z(), -1.5), 1.0);  // climbing at up to 1.5 m/s, down at up to 1
  vel_ned << v_h, v_d;
  // The point's acceleration: the deck's, and its turn carrying rel_h (w' J q - w^2 q). Without it the UAV trails a
  // point on a tight circle by the autopilot's lag, metres, and never comes within the finish's reach of it.
  const double w = deck.alpha_t_dot;
  const Eigen::Vector2d a_h = f.acc_ned.head<2>() + deck.alpha_t_ddot * Eigen::Vector2d(-rel_h.y(), rel_h.x()) -
                              w * w * rel_h;
  acc_ned << a_h, 0.0;
  return Result::Ok;
}

}  // namespace landguide
