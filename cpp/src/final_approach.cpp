#include "landguide/final_approach.hpp"

#include <algorithm>
#include <cmath>

#include "config_checker.hpp"

namespace landguide {

namespace {

Eigen::Vector2d perp(const Eigen::Vector2d& a) noexcept { return {-a.y(), a.x()}; }  // J a

}  // namespace

ConfigCheck validate_final_approach_config(const FinalApproachConfig& c) noexcept {
  return detail::check_params(c);
}

void turning_frame_to_ned(const Eigen::Matrix2d& rot, double w, double w_dot, const Eigen::Vector2d& q,
                          const Eigen::Vector2d& q_dot, const Eigen::Vector2d& q_ddot, Eigen::Vector2d& pos,
                          Eigen::Vector2d& vel, Eigen::Vector2d& acc) noexcept {
  pos = rot * q;
  vel = rot * (q_dot + w * perp(q));
  acc = rot * (q_ddot + 2 * w * perp(q_dot) + w_dot * perp(q) - w * w * q);
}

DeckFrame deck_frame(const TargetEstimate& d) noexcept {
  const double c = std::cos(d.alpha_t), s = std::sin(d.alpha_t);
  DeckFrame f;
  f.rot << c, -s, s, c;
  f.pos_ned << d.north_m, d.east_m, 0.0;
  f.vel_ned << d.v_t * c, d.v_t * s, 0.0;
  f.acc_ned << d.v_t_dot * c - d.v_t * d.alpha_t_dot * s, d.v_t_dot * s + d.v_t * d.alpha_t_dot * c, 0.0;
  return f;
}

Eigen::Vector2d approach_bearing(double zeta_des_rad) noexcept {
  const double bearing = zeta_des_rad + kPi;
  return {std::cos(bearing), std::sin(bearing)};
}

HoldEvent FinalHold::update(const FinalApproachConfig& c, bool has_err, double across_m, double to_box_m,
                            double dt_s) noexcept {
  HoldEvent event = HoldEvent::Unchanged;
  if (has_err && c.hold_min_m < to_box_m && to_box_m < c.hold_m) {
    if (held_s_ >= c.hold_max_s) {
      holding_ = false;
    } else if (holding_ && across_m < 2.0 / 3.0 * c.hold_err_m) {
      holding_ = false;
      event = HoldEvent::OnLineAgain;
    } else if (!holding_ && across_m > c.hold_err_m) {
      holding_ = true;
      event = HoldEvent::Holding;
    }
    if (holding_) {
      held_s_ += dt_s;
      if (held_s_ >= c.hold_max_s) event = HoldEvent::HeldTooLong;
    }
  } else if (holding_) {  // eased past hold_min_m while stopping: the box is close enough to go on to
    holding_ = false;
    event = HoldEvent::InsideHoldMin;
  }
  const double target = holding_ ? 0.0 : 1.0;
  const double step = dt_s / c.hold_ease_s;
  closing_ = std::min(std::max(target, closing_ - step), closing_ + step);
  return event;
}

FinalApproach::FinalApproach(const FinalApproachConfig& config) noexcept
    : config_(config), check_(validate_final_approach_config(config)) {}

Result FinalApproach::start(const TargetEstimate& deck, const Eigen::Vector3d& uav_pos,
                            const Eigen::Vector3d& uav_vel, double min_speed_mps) noexcept {
  started_ = false;
  if (!ok()) return Result::ErrorInvalidConfig;
  if (!all_finite(deck) || !uav_pos.allFinite() || !uav_vel.allFinite() || !(min_speed_mps >= 0.0) ||
      !std::isfinite(min_speed_mps)) {
    return Result::ErrorNonFiniteInput;
  }
  const FinalApproachConfig& c = config_;
  const DeckFrame f = deck_frame(deck);
  const double w = deck.alpha_t_dot;
  // On the approach's bearing from the deck, theta_des above the horizon.
  u_ << std::cos(c.theta_des) * approach_bearing(c.zeta_des), -std::sin(c.theta_des);
  const Eigen::Vector3d rel = uav_pos - f.pos_ned;
  Eigen::Vector3d q;
  q << f.rot.transpose() * rel.head<2>(), rel.z();
  const Eigen::Vector3d rel_v = uav_vel - f.vel_ned;
  Eigen::Vector3d qd;
  qd << f.rot.transpose() * rel_v.head<2>(), rel_v.z();
  qd.head<2>() -= w * perp(q.head<2>());  // the velocity seen in the rotating deck frame
  const double s_start = q.dot(u_);
  // The box's distance along the line: where the line enters r_xy < touchdown_r_xy_m and |r_z| < touchdown_r_z_m.
  s_box_ = std::min(c.touchdown_r_xy_m / std::max(std::cos(c.theta_des), 1e-6),
                    c.touchdown_r_z_m / std::max(std::sin(c.theta_des), 1e-6));
  v0_ = std::max({c.speed_mps, min_speed_mps, -qd.dot(u_)});
  s0_ = std::max(s_start, s_box_ + 1e-3);
  // The offset from the line starts with the UAV's own offset e0 and its rate across the line (the plan begins at
  // the measured relative position and velocity, not with a step in velocity):
  // offset(x) = A x^n + B x^(n+1), offset(1) = e0, d offset / dx (1) = d0.
  e0_ = q - s_start * u_;
  Eigen::Vector3d d0 = -(qd - qd.dot(u_) * u_) * (s0_ - s_box_) / v0_;
  const double n = c.shape;
  const double cap = (n + 1) * e0_.norm();  // a slow closing speed: match no more than keeps the plan near e0
  if (d0.norm() > cap) d0 *= cap / d0.norm();
  b_off_ = d0 - n * e0_;
  a_off_ = e0_ - b_off_;
  s_ = s_start;
  z_.setZero();
  err_.setZero();
  has_err_ = false;
  hold_ = FinalHold{};
  started_ = true;
  return Result::Ok;
}

void FinalApproach::line_speed(double s, double& v, double& dv_ds) const noexcept {
  const double k = (v0_ - config_.speed_mps) / (s0_ - s_box_);
  if (s > s_box_) {
    v = config_.speed_mps + k * (s - s_box_);
    dv_ds = k;
  } else {
    v = config_.speed_mps;
    dv_ds = 0.0;
  }
}

void FinalApproach::line_point(const DeckFrame& f, double w, double w_dot, double s, double closing,
                               Eigen::Vector3d& pos, Eigen::Vector3d& vel, Eigen::Vector3d& acc) const noexcept {
  double v = 0.0, dv = 0.0;
  line_speed(s, v, dv);
  const double s_dot = s > 0 ? -closing * v : 0.0;
  const double s_ddot = -dv * s_dot * closing;
  const double span = s0_ - s_box_;
  const double x = std::max(s - s_box_, 0.0) / span;
  const double x_dot = s > s_box_ ? s_dot / span : 0.0;
  const double x_ddot = s > s_box_ ? s_ddot / span : 0.0;
  const double n = config_.shape;
  const Eigen::Vector3d off = a_off_ * std::pow(x, n) + b_off_ * std::pow(x, n + 1);
  const Eigen::Vector3d off1 = a_off_ * (n * std::pow(x, n - 1)) + b_off_ * ((n + 1) * std::pow(x, n));
  const Eigen::Vector3d off2 = (x > 0 ? Eigen::Vector3d(a_off_ * (n * (n - 1) * std::pow(x, n - 2)))
                                      : Eigen::Vector3d::Zero()) +
                               b_off_ * ((n + 1) * n * std::pow(x, n - 1));
  const Eigen::Vector3d q = s * u_ + off;
  const Eigen::Vector3d qd = s_dot * u_ + off1 * x_dot;
  const Eigen::Vector3d qdd = s_ddot * u_ + off2 * x_dot * x_dot + off1 * x_ddot;
  Eigen::Vector2d p_h, v_h, a_h;
  turning_frame_to_ned(f.rot, w, w_dot, q.head<2>(), qd.head<2>(), qdd.head<2>(), p_h, v_h, a_h);
  pos = f.pos_ned + Eigen::Vector3d(p_h.x(), p_h.y(), q.z());
  vel = f.vel_ned + Eigen::Vector3d(v_h.x(), v_h.y(), qd.z());
  acc = f.acc_ned + Eigen::Vector3d(a_h.x(), a_h.y(), qdd.z());
}

Result FinalApproach::step(const TargetEstimate& deck, const Eigen::Vector3d& uav_pos, const Eigen::Vector3d& uav_vel,
                           double dt, LineSetpoint& out) noexcept {
  out = LineSetpoint{};
  if (!ok()) return Result::ErrorInvalidConfig;
  if (!started_) return Result::ErrorNoMeasurement;
  if (!all_finite(deck) || !uav_pos.allFinite() || !uav_vel.allFinite() || !std::isfinite(dt) || dt < 0.0) {
    return Result::ErrorNonFiniteInput;
  }
  const FinalApproachConfig& c = config_;
  // The hold gate judges last cycle's error across the line.
  out.across_m = (err_ - err_.dot(u_) * u_).norm();
  out.to_box_m = s_ - s_box_;
  out.hold = hold_.update(c, has_err_, out.across_m, out.to_box_m, dt);
  double v = 0.0, dv = 0.0;
  line_speed(s_, v, dv);
  s_ = std::max(s_ - hold_.closing() * v * dt, 0.0);
  const DeckFrame f = deck_frame(deck);
  const double w = deck.alpha_t_dot, wd = deck.alpha_t_ddot;
  Eigen::Vector3d pos, vel, acc;
  line_point(f, w, wd, s_, hold_.closing(), pos, vel, acc);
  // The feed-forward led by lead_s: the velocity moved on by the acceleration, the horizontal acceleration turned on
  // with the deck (in a steady turn it rotates at alpha_t_dot); faded out on a changing turn.
  const double lead = c.lead_s * std::max(0.0, 1.0 - std::abs(wd) / c.lead_fade_rads2);
  const Eigen::Vector3d vel_ff = vel + lead * acc;
  const double cl = std::cos(w * lead), sl = std::sin(w * lead);
  const Eigen::Vector3d acc_ff(cl * acc.x() - sl * acc.y(), sl * acc.x() + cl * acc.y(), acc.z());
  // The outer integral loop, in the deck's frame: the offset the autopilot leaves while it rides with the deck is
  // steady there, not in NED where it turns with the deck.
  const Eigen::Vector3d err = pos - uav_pos;
  err_ << f.rot.transpose() * err.head<2>(), err.z();
  has_err_ = true;
  Eigen::Vector3d z = z_ + c.track_ki * err_ * dt;
  const double z_norm = z.norm();
  if (z_norm > c.track_int_max_m) z *= c.track_int_max_m / z_norm;  // held: no wind-up the autopilot cannot follow
  const Eigen::Vector3d z_rate = dt > 0 ? Eigen::Vector3d((z - z_) / dt) : Eigen::Vector3d::Zero();
  z_ = z;
  const Eigen::Vector2d z_h = z.head<2>();
  Eigen::Vector3d z_ned, z_dot, z_acc;
  z_ned << f.rot * z_h, z.z();
  z_dot << f.rot * (z_rate.head<2>() + w * perp(z_h)), z_rate.z();
  z_acc << f.rot * (wd * perp(z_h) - w * w * z_h), 0.0;
  const Eigen::Vector3d damping = c.track_kd * (vel + z_dot - uav_vel);
  out.pos_ned = pos + z_ned;
  out.vel_ned = vel_ff + z_dot + damping;
  out.acc_ned = acc_ff + z_acc;
  out.err_deck = err_;
  out.integral_deck = z_;
  return Result::Ok;
}

}  // namespace landguide
