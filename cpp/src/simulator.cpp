#include "landguide/simulator.hpp"

#include "config_checker.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace landguide {

ConfigCheck validate_sim_config(const SimConfig& c) noexcept {
  ConfigCheck check;
  detail::Checker v(check);
  v.nested("guidance", validate_config(c.guidance));
  v.nested("target", validate_target_motion(c.target));
  v.nested("initial", detail::check_params(c.initial));
  v.params(c);
  if (v.failed()) return check;
  const double steps = std::ceil(c.t_max_s / c.control_period_s);
  if (steps > kMaxSteps) {
    v.fail("t_max_s", "t_max_s / control_period_s must be at most 1e8 control periods, got %g", steps);
  }
  if (c.record && steps > kMaxRecordedSteps) {
    v.fail("t_max_s", "t_max_s / control_period_s must be at most 1e6 control periods when recording (320 MB), got %g",
           steps);
  }
  return check;
}

Simulator::Simulator(const SimConfig& config)
    : config_(config), check_(validate_sim_config(config)), guidance_(config.guidance) {
  state_.target = target_initial(config_.target, 0.0, 0.0);
  // The vehicle at the origin; the UAV r_xy0 back along the line of sight psi_0, -r_z0 above the deck.
  state_.uav_ned = Eigen::Vector3d(-config_.initial.r_xy0_m * std::cos(config_.initial.psi0_rad),
                                   -config_.initial.r_xy0_m * std::sin(config_.initial.psi0_rad), config_.initial.r_z0_m);
  state_.uav_vel = VelocitySetpoint{config_.initial.v_p0_mps, config_.initial.alpha_p0_rad, config_.initial.gamma0_rad};
  if (check_.code != Result::Ok) {
    summary_.reason = StopReason::GuidanceError;
    summary_.guidance_status = Result::ErrorInvalidConfig;
    return;
  }
  summary_.stage_switch_times_s.reserve(256);
  if (config_.record) {
    samples_.reserve(static_cast<std::size_t>(std::ceil(config_.t_max_s / config_.control_period_s)) + 2);
  }
}

EngagementState Simulator::engagement(const State& s, double t) const noexcept {
  const TargetRates rates = target_rates(config_.target, t, s.target.speed_mps);
  return engagement_from_ned(s.uav_ned, s.uav_vel, Eigen::Vector3d(s.target.north_m, s.target.east_m, 0.0),
                             s.target.speed_mps, s.target.heading_rad, rates);
}

Simulator::State Simulator::derivative(const State& s, double t, const Eigen::Vector3d& u) const noexcept {
  const Limits& lim = config_.guidance.limits;
  State d;
  d.uav_ned = velocity_ned(s.uav_vel);
  // The command, held over the period, with Algorithm 1's guards applied in continuous time.
  d.uav_vel.v_p = (s.uav_vel.v_p <= lim.v_p_min && u(0) < 0.0) ? 0.0 : u(0);
  d.uav_vel.alpha_p = u(1);
  d.uav_vel.gamma = (std::cos(s.uav_vel.gamma) <= lim.cos_gamma_min && u(2) * s.uav_vel.gamma > 0.0) ? 0.0 : u(2);
  const TargetRates r = target_rates(config_.target, t, s.target.speed_mps);
  d.target.north_m = s.target.speed_mps * std::cos(s.target.heading_rad);
  d.target.east_m = s.target.speed_mps * std::sin(s.target.heading_rad);
  d.target.speed_mps = r.v_t_dot;
  d.target.heading_rad = r.alpha_t_dot;
  return d;
}

namespace {

// s + h d, component-wise.
template <typename S>
S axpy(const S& s, const S& d, double h) noexcept {
  S out = s;
  out.uav_ned += h * d.uav_ned;
  out.uav_vel.v_p += h * d.uav_vel.v_p;
  out.uav_vel.alpha_p += h * d.uav_vel.alpha_p;
  out.uav_vel.gamma += h * d.uav_vel.gamma;
  out.target.north_m += h * d.target.north_m;
  out.target.east_m += h * d.target.east_m;
  out.target.speed_mps += h * d.target.speed_mps;
  out.target.heading_rad += h * d.target.heading_rad;
  return out;
}

}  // namespace

void Simulator::stop(StopReason reason, const EngagementState& s) noexcept {
  summary_.reason = reason;
  summary_.time_s = t_s_;
  summary_.final_state = s;
  if (s.r_xy > 0.0) summary_.final_kinematics = kinematics(s);
  summary_.zeta_error_rad = wrap_angle(s.psi - s.alpha_t - config_.guidance.zeta_des);
  summary_.alpha_error_rad = wrap_angle(s.alpha_p - s.alpha_t);
}

StopReason Simulator::step() noexcept {
  if (summary_.reason != StopReason::Running) return summary_.reason;
  const EngagementState s = engagement(state_, t_s_);
  if (s.r_xy < config_.touchdown_r_xy_m && std::abs(s.r_z) < config_.touchdown_r_z_m) {
    stop(StopReason::Touchdown, s);
    return summary_.reason;
  }
  if (s.r_z > config_.touchdown_r_z_m) {  // more than the touchdown tolerance below the deck, away from it
    stop(StopReason::BelowDeck, s);
    return summary_.reason;
  }
  if (t_s_ >= config_.t_max_s) {
    stop(StopReason::TimeLimit, s);
    return summary_.reason;
  }

  Command cmd;
  summary_.guidance_status = guidance_.step(s, cmd);
  if (config_.record && samples_.size() < samples_.capacity()) {
    Sample& sample = samples_.emplace_back();
    sample.t_s = t_s_;
    sample.uav_ned_m = state_.uav_ned;
    sample.target_ned_m = Eigen::Vector3d(state_.target.north_m, state_.target.east_m, 0.0);
    sample.state = s;
    sample.command = cmd;
  }
  if (cmd.status != Result::Ok) {
    stop(StopReason::GuidanceError, s);
    return summary_.reason;
  }
  summary_.v_p_max_mps = std::max(summary_.v_p_max_mps, s.v_p);
  summary_.v_p_dot_abs_max = std::max(summary_.v_p_dot_abs_max, std::abs(cmd.v_p_dot));
  summary_.alpha_p_dot_abs_max = std::max(summary_.alpha_p_dot_abs_max, std::abs(cmd.alpha_p_dot));
  summary_.gamma_dot_abs_max = std::max(summary_.gamma_dot_abs_max, std::abs(cmd.gamma_dot));
  if ((cmd.flags & kFlagPhaseSwitched) != 0u) summary_.phase_switch_time_s = t_s_;
  if ((cmd.flags & kFlagStageSwitched) != 0u && summary_.stage_switch_times_s.size() < 256) {
    summary_.stage_switch_times_s.push_back(t_s_);  // reserved in the constructor: no allocation
  }

  // RK4 over the period with the command held (zero-order hold), in `substeps` steps.
  const Eigen::Vector3d u(cmd.v_p_dot, cmd.alpha_p_dot, cmd.gamma_dot);
  const double h = config_.control_period_s / config_.substeps;
  const VelocitySetpoint before = state_.uav_vel;
  double t = t_s_;
  for (int i = 0; i < config_.substeps; ++i) {
    const State k1 = derivative(state_, t, u);
    const State k2 = derivative(axpy(state_, k1, h / 2), t + h / 2, u);
    const State k3 = derivative(axpy(state_, k2, h / 2), t + h / 2, u);
    const State k4 = derivative(axpy(state_, k3, h), t + h, u);
    State next = axpy(state_, k1, h / 6);
    next = axpy(next, k2, h / 3);
    next = axpy(next, k3, h / 3);
    state_ = axpy(next, k4, h / 6);
    t += h;
  }
  // As integrate_rates: the guards hold within the period, the heading is wrapped.
  state_.uav_vel = hold_guards(before, state_.uav_vel, config_.guidance.limits);
  state_.target.speed_mps = std::max(state_.target.speed_mps, 0.0);
  ++summary_.steps;
  t_s_ = config_.t_max_s - t < 1e-9 * config_.control_period_s ? config_.t_max_s : t;
  summary_.time_s = t_s_;
  return StopReason::Running;
}

StopReason Simulator::run() noexcept {
  while (step() == StopReason::Running) {
  }
  return summary_.reason;
}

}  // namespace landguide
