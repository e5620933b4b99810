#include "landguide/landing_controller.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>

#include "config_checker.hpp"
#include "landguide/engagement.hpp"

namespace landguide {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kRadToDeg = 180.0 / kPi;
constexpr double kRetryClimbMps = 1.5;  // a go-around with no retry left climbs at this before handing back
// Below this speed a deck's direction of motion is noise about its orientation (LandingController::steady).
constexpr double kSlowDeckMps = 0.3;
constexpr double kG = 9.80665;
constexpr double kLeanShare = 0.8;               // of the lean limit's acceleration, for the law (autopilot_reach)
constexpr double kLeanMaxRad = 80.0 * kPi / 180.0;

double wrap(double a) noexcept { return std::remainder(a, 2.0 * kPi); }

// The sub-configs with the fields the controller owns set from its own (LandingConfig's text).
LandingConfig owned(LandingConfig c) noexcept {
  const GuidanceConfig& g = c.guidance;
  c.final_approach.theta_des = c.go_around.theta_des = g.theta_des;
  c.final_approach.zeta_des = c.go_around.zeta_des = c.xi.zeta_des = g.zeta_des;
  c.final_approach.touchdown_r_xy_m = c.touchdown_r_xy_m;
  c.final_approach.touchdown_r_z_m = c.touchdown_r_z_m;
  c.xi.r_switch_m = g.r_switch_m;
  return c;
}

}  // namespace

const TransitionRule& transition_rule(LandingReason reason) noexcept {
  const int i = static_cast<int>(reason);
  return kTransitions[i >= 0 && i < kTransitionCount && kTransitions[i].reason == reason ? i : 0];
}

Reach autopilot_reach(double wp_accel_mps2, double wp_accel_z_mps2, double angle_max_rad) noexcept {
  const auto known = [](double v) { return std::isfinite(v) && v > 0.0; };
  Reach reach;
  if (known(wp_accel_mps2)) reach.xy_mps2 = wp_accel_mps2;
  if (known(angle_max_rad)) reach.xy_mps2 = std::min(reach.xy_mps2, kLeanShare * kG * std::tan(std::min(angle_max_rad, kLeanMaxRad)));
  if (known(wp_accel_z_mps2)) reach.z_mps2 = wp_accel_z_mps2;
  return reach;
}

ConfigCheck validate_landing_config(const LandingConfig& given) noexcept {
  const LandingConfig c = owned(given);
  ConfigCheck check;
  detail::Checker v(check);
  v.nested("guidance", validate_config(c.guidance));
  v.nested("estimator", validate_target_estimator_config(c.estimator));
  v.nested("final_approach", validate_final_approach_config(c.final_approach));
  v.nested("finish", validate_finish_config(c.finish));
  v.nested("go_around", validate_go_around_config(c.go_around));
  v.nested("xi", validate_xi_predictor_config(c.xi));
  v.params(c);
  if (!(c.final_approach.speed_mps < c.max_touchdown_speed_mps)) {
    v.fail("final_approach.speed_mps", "final_approach.speed_mps must be below max_touchdown_speed_mps (%g), got %g",
           c.max_touchdown_speed_mps, c.final_approach.speed_mps);
  }
  if (!(c.stale_target_s + c.target_timeout_s < c.estimator.max_prediction_s)) {
    v.fail("target_timeout_s", "stale_target_s + target_timeout_s must be below estimator.max_prediction_s (%g s), "
           "got %g", c.estimator.max_prediction_s, c.stale_target_s + c.target_timeout_s);
  }
  return check;
}

LandingController::LandingController(const LandingConfig& config) noexcept
    : config_(owned(config)),
      check_(validate_landing_config(config)),
      estimator_(config_.estimator),
      guidance_(config_.guidance),
      xi_(config_.xi),
      final_(config_.final_approach),
      finish_(config_.finish) {
  low_and_wide_r_xy_m_ = config_.go_around_r_xy_m * std::max(1.0, 1.0 / std::tan(config_.guidance.theta_des));
}

FixVerdict LandingController::add_fix(const TargetFix& fix) noexcept {
  if (!ok()) return FixVerdict::InvalidConfig;
  return estimator_.update(fix);
}

Result LandingController::set_reach(double xy, double z) noexcept {
  if (!(xy > 0.0) || !(z > 0.0)) return Result::ErrorInvalidConfig;
  config_.reach_xy_mps2 = xy;
  config_.reach_z_mps2 = z;
  return Result::Ok;
}

void LandingController::transition(LandingState to, LandingReason why, LandingOutput& out, const char* format,
                                   ...) noexcept {
  state_ = to;
  reason_ = why;
  va_list args;
  va_start(args, format);
  std::vsnprintf(text_, sizeof(text_), format, args);
  va_end(args);
  out.transitioned = true;
  out.state = to;
  out.reason = why;
  std::snprintf(out.text, sizeof(out.text), "%s", text_);
  if (out.transition_count < LandingOutput::kMaxTransitions) {
    LandingTransition& tr = out.transitions[out.transition_count++];
    tr.state = to;
    tr.reason = why;
    std::snprintf(tr.text, sizeof(tr.text), "%s", text_);
  }
}

void LandingController::seed(const TargetEstimate& deck, const Eigen::Vector3d& pos, const Eigen::Vector3d& vel)
    noexcept {
  // The reference from the measured state: along the line of sight at least engage_speed_mps, within +-30 deg of
  // level (a climb or descent at engagement is not a flight path to keep).
  const double los = std::atan2(deck.east_m - pos.y(), deck.north_m - pos.x());
  ref_ = polar_from_velocity_ned(vel, los);
  ref_.v_p = std::max(ref_.v_p, config_.engage_speed_mps);
  ref_.gamma = std::clamp(ref_.gamma, -kPi / 6, kPi / 6);
  ref_pos_ = pos;
}

void LandingController::steady(TargetEstimate& deck) noexcept {
  // The estimator gives alpha_t as the heading of the motion: a speed estimate wandering below zero (a stopped deck,
  // noisy fixes) turns it by pi, and with it the deck's frame that the final approach's line, the finish and
  // zeta_des are fixed to (the line jumped to the deck's other side: a go-around). Below kSlowDeckMps the
  // orientation is kept continuous instead; the deck's velocity, at most that slow, then points back.
  if (has_orientation_ && deck.v_t < kSlowDeckMps && std::abs(wrap(deck.alpha_t - orientation_rad_)) > kPi / 2) {
    deck.alpha_t = wrap(deck.alpha_t + kPi);
  }
  orientation_rad_ = deck.alpha_t;
  has_orientation_ = true;
}

Result LandingController::engage(const UavMeasurement& uav) noexcept {
  if (!ok()) return Result::ErrorInvalidConfig;
  if (!std::isfinite(uav.t_s) || !uav.pos_ned.allFinite() || !uav.vel_ned.allFinite() || !std::isfinite(uav.age_s)) {
    return Result::ErrorNonFiniteInput;
  }
  TargetEstimate deck;
  const Result r = estimator_.at(uav.t_s, deck);
  if (r != Result::Ok) return r;
  start_s_ = t_prev_s_ = uav.t_s;
  go_arounds_ = reseeds_ = 0;
  reseed_count_ = reseed_first_ = 0;
  phase_switch_s_ = kNaN;
  stage_switches_ = 0;
  std::fill(std::begin(peaks_), std::end(peaks_), 0.0);
  summary_ = TouchdownSummary{};
  has_orientation_ = false;
  xi_.reset();
  new_approach(deck, uav);
  LandingOutput ignored;
  transition(LandingState::Approach, LandingReason::Engaged, ignored, "guidance engaged");
  return Result::Ok;
}

Result LandingController::resume(const UavMeasurement& uav) noexcept {
  if (state_ == LandingState::Idle) return Result::ErrorNoMeasurement;
  if (state_ == LandingState::Done || state_ == LandingState::Aborted) return Result::Ok;
  LandingOutput ignored;
  return reengage(uav, LandingReason::Resumed, ignored, "UAV telemetry back");
}

Result LandingController::reengage(const UavMeasurement& uav, LandingReason why, LandingOutput& out,
                                   const char* text) noexcept {
  // A fresh guidance, reference and final approach from the state the vehicle is in now: phases and stages are
  // one-way, and the ones in force were chosen for the engagement before.
  TargetEstimate deck;
  const Result r = estimator_.at(uav.t_s, deck);
  if (r != Result::Ok) return r;
  ++reseeds_;
  new_approach(deck, uav);
  transition(LandingState::Approach, why, out, "%s", text);
  return Result::Ok;
}

void LandingController::retry(const UavMeasurement& uav, const Eigen::Vector3d& pos_c, const TargetEstimate& deck,
                              LandingOutput& out) noexcept {
  // The retry point is on the approach's line: the line is flown from there, not the guidance's manoeuvre again
  // (phase 2's swing that went around on a tight turn would go around again from the same place).
  if (!config_.retry_on_line) {
    if (reengage(uav, LandingReason::Retry, out, "guidance re-engaged after the go-around on the approach's line") !=
        Result::Ok) {
      transition(LandingState::Aborted, LandingReason::EstimateFailed, out, "no estimate of the vehicle");
    }
    return;
  }
  ++reseeds_;
  new_approach(deck, uav);
  if (begin_line(deck, pos_c, uav.vel_ned, config_.retry_speed_mps)) {
    transition(LandingState::FinalApproach, LandingReason::Retry, out,
               "retry: the final approach from the retry point, %.2f m at %.2f m/s (offset %.2f m from the line)",
               final_.s(), final_.v0(), final_.e0().norm());
  } else {  // the point off the line (theta_des past 80 deg): the guidance
    transition(LandingState::Approach, LandingReason::Retry, out,
               "guidance re-engaged after the go-around: the retry point is off the approach's line");
  }
}

bool LandingController::begin_line(const TargetEstimate& deck, const Eigen::Vector3d& pos_c,
                                   const Eigen::Vector3d& vel, double min_speed_mps) noexcept {
  // The final approach from here, if the UAV is within final_lost_m of its line: one begun farther off it would be
  // lost at once (else none is left started).
  if (final_.start(deck, pos_c, vel, min_speed_mps) == Result::Ok && final_.e0().norm() <= config_.final_lost_m) {
    return true;
  }
  final_ = FinalApproach(config_.final_approach);
  return false;
}

void LandingController::new_approach(const TargetEstimate& deck, const UavMeasurement& uav) noexcept {
  // A new approach from wherever the vehicle is now (engage() and every re-engagement).
  guidance_ = Guidance(config_.guidance);
  final_ = FinalApproach(config_.final_approach);
  at_1m_ = false;
  least_r_xy_ = last_r_xy_ = kInf;
  refusing_ = false;
  seed(deck, uav.pos_ned, uav.vel_ned);
}

void LandingController::go_around(LandingReason why, LandingOutput& out, const char* text) noexcept {
  ++go_arounds_;
  since_s_ = t_prev_s_;
  transition(LandingState::GoAround, why, out, "%s", text);
}

bool LandingController::offer(LandingOutput& out, SetpointKind kind, const Eigen::Vector3d& pos,
                              const Eigen::Vector3d& vel, const Eigen::Vector3d& acc) noexcept {
  // The envelope of what may be sent: never a non-finite or out-of-envelope setpoint (drag_ff_per_s's included).
  const Eigen::Vector3d acc_sent =
      config_.drag_ff_per_s > 0.0 ? Eigen::Vector3d(acc + config_.drag_ff_per_s * Eigen::Vector3d(vel.x(), vel.y(), 0.0))
                                  : acc;
  Refusal why = Refusal::None;
  if (!pos.allFinite() || !vel.allFinite() || !acc_sent.allFinite()) {
    why = Refusal::NonFinite;
  } else if (std::hypot(vel.x(), vel.y()) > config_.max_speed_mps) {
    why = Refusal::HorizontalSpeed;
  } else if (std::abs(vel.z()) > config_.max_vertical_mps) {
    why = Refusal::VerticalSpeed;
  } else if (acc_sent.norm() > config_.max_accel_mps2) {
    why = Refusal::Acceleration;
  }
  if (why != Refusal::None) {
    out.refusal = why;
    return false;
  }
  out.kind = kind;
  out.pos_ned = pos;
  out.vel_ned = vel;
  out.acc_ned = acc_sent;
  refusing_ = false;
  return true;
}

void LandingController::line_setpoint(LandingOutput& out, const Eigen::Vector3d& pos, const Eigen::Vector3d& vel,
                                      const Eigen::Vector3d& acc, const Eigen::Vector3d& pos_c, bool& sent) noexcept {
  // A deck-fixed setpoint, as position + velocity + acceleration, or (one kind of setpoint from engagement to
  // disarm: ArduCopter re-initialises its position controller at a GUIDED sub-mode switch) as velocity with a pull
  // toward the point.
  if (config_.send_position) {
    sent = offer(out, SetpointKind::PositionVelocity, pos, vel, acc);
  } else {
    sent = offer(out, SetpointKind::Velocity, pos, vel + config_.final_track_kp * (pos - pos_c), acc);
  }
}

void LandingController::refused(double t, const Eigen::Vector3d& pos, LandingOutput& out) noexcept {
  // Brake; abort after refuse_timeout_s of refusals in a row.
  if (!refusing_) {
    refusing_ = true;
    refused_since_s_ = t;
  }
  out.events |= EventRefused;
  out.kind = SetpointKind::Brake;
  out.pos_ned = pos;
  out.vel_ned.setZero();
  out.acc_ned.setZero();
  if (t - refused_since_s_ > config_.refuse_timeout_s) {
    const char* what = out.refusal == Refusal::Law ? result_name(out.command.status) : choice_name(out.refusal);
    transition(LandingState::Aborted, LandingReason::SetpointRefused, out, "%s for %g s: braked", what,
               config_.refuse_timeout_s);
  }
}

void LandingController::box(const UavMeasurement& uav, const Eigen::Vector3d& pos_c, const TargetEstimate& deck,
                            const EngagementState& meas, const VelocitySetpoint& measured_sp, double t) noexcept {
  // The fields of `landguide simulate --json`, from the measured state at the touchdown box.
  TouchdownSummary& s = summary_;
  s = TouchdownSummary{};
  s.valid = true;
  const DeckFrame f = deck_frame(deck);
  const Eigen::Vector3d rel = uav.vel_ned - f.vel_ned;
  const Kinematics kin = kinematics(meas);
  const GuidanceConfig& g = config_.guidance;
  s.touchdown_time_s = t - start_s_;
  s.r_xy_m = meas.r_xy;
  s.r_z_m = meas.r_z;
  s.r_xy_dot_mps = kin.r_xy_dot;
  s.r_z_dot_mps = kin.r_z_dot;
  s.relative_speed_mps = rel.norm();
  s.relative_vertical_speed_mps = std::abs(rel.z());
  s.v_p_mps = meas.v_p;
  s.v_t_mps = meas.v_t;
  s.zeta_error_rad = wrap(meas.psi - meas.alpha_t - g.zeta_des);
  s.theta_rad = kin.theta;
  s.theta_error_rad = kin.theta - g.theta_des;
  s.alpha_error_rad = wrap(meas.alpha_p - meas.alpha_t);
  s.gamma_rad = meas.gamma;
  s.v_p_max_mps = peaks_[0];
  s.v_p_dot_abs_max_mps2 = peaks_[1];
  s.alpha_p_dot_abs_max_rads = peaks_[2];
  s.gamma_dot_abs_max_rads = peaks_[3];
  s.phase_switch_time_s = phase_switch_s_;
  s.stage_switches = stage_switches_;
  std::copy(stage_switch_s_, stage_switch_s_ + stage_switches_, s.stage_switch_times_s);
  s.has_at_1m = at_1m_;
  s.zeta_error_at_1m_rad = at_1m_zeta_error_;
  s.theta_at_1m_rad = at_1m_theta_;
  const Eigen::Vector3d target(deck.north_m, deck.east_m, 0.0);
  const TargetRates rates{deck.v_t_dot, deck.alpha_t_dot, deck.alpha_t_ddot};
  const EngagementState raw =
      engagement_from_ned(uav.pos_ned, measured_sp, target, deck.v_t, deck.alpha_t, rates);
  s.raw_zeta_error_rad = wrap(raw.psi - raw.alpha_t - g.zeta_des);
  s.raw_theta_rad = std::atan2(-raw.r_z, raw.r_xy);
  s.raw_r_xy_m = raw.r_xy;
  s.raw_r_z_m = raw.r_z;
  s.uav_age_s = uav.age_s;
  s.box_t_s = t;
  s.box_uav_pos_ned = pos_c;
  s.box_deck_pos_ned = target;
}

Result LandingController::step(const UavMeasurement& uav, LandingOutput& out) noexcept {
  out = LandingOutput{};
  out.state = state_;
  out.reason = reason_;
  std::snprintf(out.text, sizeof(out.text), "%s", text_);
  out.reference = ref_;
  out.reference_pos_ned = ref_pos_;
  if (!ok()) return Result::ErrorInvalidConfig;
  if (state_ == LandingState::Idle) return Result::ErrorNoMeasurement;
  if (!std::isfinite(uav.t_s) || !uav.pos_ned.allFinite() || !uav.vel_ned.allFinite() || !std::isfinite(uav.age_s)) {
    return Result::ErrorNonFiniteInput;
  }
  if (state_ == LandingState::Done || state_ == LandingState::Aborted) return Result::Ok;
  const LandingConfig& c = config_;
  const GuidanceConfig& g = c.guidance;
  const double t = uav.t_s;
  const double dt = std::max(0.0, t - t_prev_s_);
  t_prev_s_ = t;
  out.elapsed_s = t - start_s_;
  const Eigen::Vector3d& pos = uav.pos_ned;
  const Eigen::Vector3d pos_c = c.uav_lead ? Eigen::Vector3d(pos + uav.vel_ned * uav.age_s) : pos;

  // -- the vehicle's data: hold while it is stale, abort if it stays away, re-engage when it is back
  out.target_age_s = t - estimator_.last_measurement_s();
  if (out.target_age_s > c.stale_target_s) {
    if (state_ != LandingState::Hold) {
      since_s_ = t;
      hold_pos_ = pos;
      hold_pos_.z() = std::min(hold_pos_.z(), -c.go_around_height_m);  // never hold below the low limit
      transition(LandingState::Hold, LandingReason::TargetStale, out, "no target data for %.2f s: holding",
                 out.target_age_s);
    }
    if (t - since_s_ > c.target_timeout_s) {
      transition(LandingState::Aborted, LandingReason::TargetTimeout, out, "stale target data for %g s",
                 c.target_timeout_s);
      return Result::Ok;
    }
    out.kind = SetpointKind::Brake;
    out.pos_ned = hold_pos_;
    return Result::Ok;
  }
  if (state_ == LandingState::Hold) {
    char text[96];
    std::snprintf(text, sizeof(text), "target data back after %.2f s", t - since_s_);
    if (reengage(uav, LandingReason::TargetBack, out, text) != Result::Ok) {
      transition(LandingState::Aborted, LandingReason::EstimateFailed, out, "no estimate of the vehicle");
      return Result::Ok;
    }
  }

  TargetEstimate& deck = out.deck;
  const Result er = estimator_.at(t, deck);
  if (er != Result::Ok || !all_finite(deck)) {
    transition(LandingState::Aborted, LandingReason::EstimateFailed, out, "no estimate of the vehicle: %s",
               result_name(er));
    return Result::Ok;
  }
  steady(deck);
  const Eigen::Vector3d target(deck.north_m, deck.east_m, 0.0);
  const TargetRates rates{deck.v_t_dot, deck.alpha_t_dot, deck.alpha_t_ddot};
  const VelocitySetpoint measured_sp = polar_from_velocity_ned(uav.vel_ned, ref_.alpha_p);
  EngagementState& meas = out.measured;
  meas = engagement_from_ned(pos_c, measured_sp, target, deck.v_t, deck.alpha_t, rates);
  const DeckFrame frame = deck_frame(deck);

  // A transition within the cycle goes on into the new state, so every cycle ends with a setpoint.
  for (int pass = 0; pass < LandingOutput::kMaxTransitions; ++pass) {
    if (state_ == LandingState::Done || state_ == LandingState::Aborted) {
      out.kind = SetpointKind::None;
      break;
    }
    if (state_ == LandingState::Finish) {
      if (!finish_.started() && finish_.start(deck, pos) != Result::Ok) {
        transition(LandingState::Aborted, LandingReason::EstimateFailed, out, "the finish could not start");
        continue;
      }
      if (finish_.contact(pos, uav.vel_ned)) {
        transition(LandingState::Done, LandingReason::Contact, out, "contact with the deck");
        continue;
      }
      if (t - since_s_ > c.finish_timeout_s) {
        go_around(LandingReason::FinishTimeout, out, "no contact within the finish's time");
        continue;
      }
      DeckSetpoint sp;
      finish_.step(deck, dt, sp);
      bool sent = false;
      line_setpoint(out, sp.pos_ned, sp.vel_ned, sp.acc_ned, pos_c, sent);
      if (!sent) refused(t, pos, out);
      break;
    }
    if (state_ == LandingState::GoAround) {
      Eigen::Vector3d vel = Eigen::Vector3d::Zero(), acc = Eigen::Vector3d::Zero();
      if (go_arounds_ > c.retries) {  // no retry left: climb, then abort (the caller hands back)
        if (-meas.r_z >= c.go_around.climb_m) {
          transition(LandingState::Aborted, LandingReason::RetriesUsedUp, out, "go-around %d: retries used up",
                     go_arounds_);
          continue;
        }
        vel = frame.vel_ned + Eigen::Vector3d(0.0, 0.0, -kRetryClimbMps);
      } else {
        bool reached = false;
        go_around_step(c.go_around, deck, pos_c, reached, vel, acc, c.reach_xy_mps2);
        if (reached) {
          retry(uav, pos_c, deck, out);
          continue;
        }
        if (t - since_s_ > c.go_around_timeout_s) {
          transition(LandingState::Aborted, LandingReason::GoAroundTimeout, out,
                     "go-around %d: the retry point not reached within %g s", go_arounds_, c.go_around_timeout_s);
          continue;
        }
      }
      if (!offer(out, SetpointKind::Velocity, pos, vel, acc)) refused(t, pos, out);
      break;
    }

    // -- the approach and the final approach
    if ((ref_pos_ - pos).norm() > c.reseed_m) {
      out.events |= EventReseeded;
      seed(deck, pos, uav.vel_ned);
      ++reseeds_;
      reseed_t_[(reseed_first_ + reseed_count_) % kReseedRing] = t;
      if (reseed_count_ < kReseedRing) {
        ++reseed_count_;
      } else {
        reseed_first_ = (reseed_first_ + 1) % kReseedRing;
      }
    }
    least_r_xy_ = std::min(least_r_xy_, meas.r_xy);
    last_r_xy_ = meas.r_xy;
    // -- runaway: a re-seed storm, or a range that keeps growing
    while (reseed_count_ > 0 && t - reseed_t_[reseed_first_] > c.reseed_storm_s) {
      reseed_first_ = (reseed_first_ + 1) % kReseedRing;
      --reseed_count_;
    }
    if (c.reseed_storm > 0 && reseed_count_ >= c.reseed_storm) {
      transition(LandingState::Aborted, LandingReason::ReseedStorm, out,
                 "%d re-seeds within %g s: the UAV does not follow its setpoints", reseed_count_, c.reseed_storm_s);
      continue;
    }
    if (last_r_xy_ - least_r_xy_ > c.range_growth_m) {
      transition(LandingState::Aborted, LandingReason::RangeGrowth, out,
                 "the range grew to %.1f m from %.1f m in the approach: the UAV is not closing", last_r_xy_,
                 least_r_xy_);
      continue;
    }
    if (meas.r_xy < 1.0 && !at_1m_) {
      // The approach angles where they still mean a direction: at 0.3 m a 3 cm offset is 6 deg.
      at_1m_ = true;
      out.events |= EventAt1m;
      at_1m_zeta_error_ = wrap(meas.psi - meas.alpha_t - g.zeta_des);
      at_1m_theta_ = std::atan2(-meas.r_z, meas.r_xy);
      at_1m_t_s_ = t;
      at_1m_pos_ = pos_c;
      const double off = std::max(std::abs(at_1m_zeta_error_), std::abs(at_1m_theta_ - g.theta_des));
      if (off > c.go_around_angle_rad) {
        char text[96];
        std::snprintf(text, sizeof(text), "approach angles %.1f deg off at 1 m", off * kRadToDeg);
        go_around(LandingReason::AnglesOffAt1m, out, text);
        continue;
      }
    }
    if (meas.r_xy < c.touchdown_r_xy_m && std::abs(meas.r_z) < c.touchdown_r_z_m) {
      box(uav, pos_c, deck, meas, measured_sp, t);
      char text[96];
      if (summary_.relative_speed_mps > c.max_touchdown_speed_mps) {
        std::snprintf(text, sizeof(text), "relative speed %.2f m/s at the deck", summary_.relative_speed_mps);
        go_around(LandingReason::TooFastAtBox, out, text);
        continue;
      }
      finish_ = Finish(c.finish);  // a new one for each touchdown (a retry's too)
      since_s_ = t;
      transition(LandingState::Finish, LandingReason::TouchdownBox, out, "touchdown conditions met: finish (%.2f m/s)",
                 summary_.relative_speed_mps);
      continue;
    }
    if (guidance_.phase() == 2 && !final_.started() && meas.r_xy > c.phase2_max_r_xy_m) {
      char text[96];
      std::snprintf(text, sizeof(text), "the range grew to %.1f m after the phase switch", meas.r_xy);
      go_around(LandingReason::RangeGrewAfterSwitch, out, text);
      continue;
    }
    // Low and wide, judged on the height the UAV would stop at: a descent of v_d needs v_d^2 / (2 reach_z) to stop
    // at the autopilot's vertical acceleration (at 2 m/s and WP_ACC_Z 1 m/s^2, 2 m: judged at the height alone,
    // 44 go-arounds in 10,000 simulated landings hit the ground beside the deck).
    const double descent_mps = std::max(0.0, uav.vel_ned.z() - frame.vel_ned.z());
    const double stop_m = std::isfinite(c.reach_z_mps2) ? descent_mps * descent_mps / (2.0 * c.reach_z_mps2) : 0.0;
    if (-meas.r_z - stop_m < c.go_around_height_m && meas.r_xy > low_and_wide_r_xy_m_) {
      char text[128];
      std::snprintf(text, sizeof(text), "%.2f m above the deck %.2f m from it (descending at %.1f m/s)", -meas.r_z,
                    meas.r_xy, descent_mps);
      go_around(LandingReason::LowAndWide, out, text);
      continue;
    }

    // The law runs every cycle, flown in the approach, recorded in the final approach.
    const Eigen::Vector3d& law_pos = c.law_position_reference ? ref_pos_ : pos_c;
    if (c.xi_follows_target && guidance_.phase() == 1) {
      double xi = 0.0;
      if (xi_.update(t, deck.alpha_t, meas.r_xy, kinematics(meas).r_xy_dot, dt, xi) == Result::Ok) {
        guidance_.set_xi(xi);
      }
    }
    out.law_state = engagement_from_ned(law_pos, ref_, target, deck.v_t, deck.alpha_t, rates);
    Command& cmd = out.command;
    guidance_.step(out.law_state, cmd);
    out.events |= EventLawStepped;
    // Near the deck but off its line (passing over it high, say), no line is begun: the law goes on, and the line
    // is tried again next cycle.
    if (state_ == LandingState::Approach && c.final_approach_m > 0.0 && meas.r_xy < c.final_approach_m &&
        begin_line(deck, pos_c, uav.vel_ned, 0.0)) {
      transition(LandingState::FinalApproach, LandingReason::FinalApproachRange, out,
                 "final approach from %.2f m at %.2f m/s (offset %.2f m from the line)", final_.s(), final_.v0(),
                 final_.e0().norm());
    }
    bool sent = false;
    if (state_ == LandingState::FinalApproach) {
      // The law's command is recorded, not flown: the line to the deck is (FinalApproach).
      out.has_line = final_.step(deck, pos_c, uav.vel_ned, dt, out.line) == Result::Ok;
      if (out.line.hold != HoldEvent::Unchanged) out.events |= EventFinalHold;
      const double lost_m = out.line.err_deck.norm();
      if (!out.has_line || lost_m > c.final_lost_m) {
        char text[96];
        std::snprintf(text, sizeof(text), "the final approach lost its line: %.2f m from its point", lost_m);
        go_around(LandingReason::LostLine, out, text);
        continue;
      }
      line_setpoint(out, out.line.pos_ned, out.line.vel_ned, out.line.acc_ned, pos_c, sent);
      if (sent) {
        ref_ = polar_from_velocity_ned(out.line.vel_ned, ref_.alpha_p);
        ref_pos_ = out.line.pos_ned;
      }
    } else if (cmd.status == Result::Ok) {
      // Section VI: the rates integrated into the velocity setpoint, the acceleration they give fed forward; the
      // rates first scaled down together (direction kept) to what the autopilot flies (reach_*).
      Eigen::Vector3d u(cmd.v_p_dot, cmd.alpha_p_dot, cmd.gamma_dot);
      const Eigen::Vector3d a = acceleration_ned(ref_, u);
      const double h = std::hypot(a.x(), a.y()), v = std::abs(a.z());
      const double scale = std::min({1.0, h > 0.0 ? c.reach_xy_mps2 / h : 1.0, v > 0.0 ? c.reach_z_mps2 / v : 1.0});
      u *= scale;
      const Eigen::Vector3d acc = acceleration_ned(ref_, u);
      const Eigen::Vector3d v_before = velocity_ned(ref_);
      const VelocitySetpoint next = integrate_rates(ref_, u, c.control_period_s, g.limits);
      const Eigen::Vector3d vel = velocity_ned(next);
      const Eigen::Vector3d next_pos = ref_pos_ + 0.5 * (v_before + vel) * c.control_period_s;
      sent = offer(out, c.send_position ? SetpointKind::PositionVelocity : SetpointKind::Velocity, next_pos, vel,
                   acc);
      if (sent) {
        ref_ = next;
        ref_pos_ = next_pos;
        if (cmd.phase == 2 && std::isnan(phase_switch_s_)) phase_switch_s_ = t - start_s_;
        if (cmd.stage > stage_switches_ + 1 && stage_switches_ < TouchdownSummary::kMaxStageSwitches) {
          stage_switch_s_[stage_switches_++] = t - start_s_;
        }
        peaks_[0] = std::max(peaks_[0], next.v_p);
        peaks_[1] = std::max(peaks_[1], std::abs(cmd.v_p_dot));
        peaks_[2] = std::max(peaks_[2], std::abs(cmd.alpha_p_dot));
        peaks_[3] = std::max(peaks_[3], std::abs(cmd.gamma_dot));
      }
    } else {
      out.refusal = Refusal::Law;
    }
    if (!sent) refused(t, pos, out);
    break;
  }
  out.state = state_;
  out.reason = reason_;
  out.reference = ref_;
  out.reference_pos_ned = ref_pos_;
  return Result::Ok;
}

}  // namespace landguide
