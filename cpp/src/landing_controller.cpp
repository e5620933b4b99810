#include "landguide/landing_controller.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>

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

// One step(): the measurement, the clock, and what the cycle has found so far (each found once per cycle).
struct LandingController::Cycle {
  const UavMeasurement& uav;
  LandingOutput& out;
  double t = 0.0;   // the caller's clock, s
  double dt = 0.0;  // since the last cycle, s
  Eigen::Vector3d pos_c = Eigen::Vector3d::Zero();  // the UAV's position brought to t (uav_lead)
  bool has_deck = false;  // out.deck: the vehicle at t (observe_deck)
  bool measured = false;  // out.measured, and the rest below (watch_estimate)
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  TargetRates rates{};
  VelocitySetpoint measured_sp;
  DeckFrame frame;

  Cycle(const UavMeasurement& u, LandingOutput& o) noexcept : uav(u), out(o), t(u.t_s), pos_c(u.pos_ned) {}
};

namespace {

// The states each supervisor watches (LandingController::supervise).
using StateMask = unsigned;
constexpr StateMask mask(LandingState s) noexcept { return 1u << static_cast<int>(s); }
constexpr StateMask kApproachStates = mask(LandingState::Approach) | mask(LandingState::FinalApproach);
constexpr StateMask kFlying = kApproachStates | mask(LandingState::Finish) | mask(LandingState::GoAround) |
                              mask(LandingState::Hold);
constexpr StateMask kFinalStates = mask(LandingState::FinalApproach) | mask(LandingState::Finish);
constexpr bool watches(StateMask m, LandingState s) noexcept { return (m & mask(s)) != 0; }

// A position jump is judged only between measurements at most this far apart: across a longer gap (an outage) the
// last velocity does not say where the UAV is (as the bridge's JUMP_GAP_MAX_S).
constexpr double kJumpGapMaxS = 0.5;

// A cycle goes on into each state it enters, so that it ends with that state's setpoint; each pass but the last
// ends in a transition. A cycle records at most kMaxTransitions: a longer chain (a go-around whose retry loses its
// line at once, ...) is a loop between states, cut here and taken up next cycle.
constexpr int kMaxPasses = LandingOutput::kMaxTransitions;

}  // namespace

LandingController::LandingController(const LandingConfig& config) noexcept
    : config_(owned(config)),
      check_(validate_landing_config(config)),
      estimator_(config_.estimator),
      guidance_(config_.guidance),
      xi_(config_.xi),
      final_approach_{FinalApproach(config_.final_approach)},
      finish_{Finish(config_.finish)} {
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

// -- transitions

bool LandingController::switch_to(LandingReason why, Cycle& cy, const char* format, ...) noexcept {
  // The state is the reason's row of the transition table; its entry actions are its enter(), which may refuse.
  const LandingState to = transition_rule(why).state;
  if (!enter(to, why, cy)) return false;
  state_ = to;
  reason_ = why;
  va_list args;
  va_start(args, format);
  std::vsnprintf(text_, sizeof(text_), format, args);
  va_end(args);
  if (to == LandingState::FinalApproach) {  // the line's own figures, known once it has begun
    const FinalApproach& line = final_approach_.line;
    const std::size_t n = std::strlen(text_);
    std::snprintf(text_ + n, sizeof(text_) - n, " %.2f m at %.2f m/s (offset %.2f m from the line)", line.s(),
                  line.v0(), line.e0().norm());
  }
  LandingOutput& out = cy.out;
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
  return true;
}

bool LandingController::enter(LandingState to, LandingReason why, Cycle& cy) noexcept {
  switch (to) {
    case LandingState::Approach: return approach_.enter(*this, cy, why);
    case LandingState::FinalApproach: return final_approach_.enter(*this, cy, why);
    case LandingState::Finish: return finish_.enter(*this, cy, why);
    case LandingState::GoAround: return go_around_.enter(*this, cy, why);
    case LandingState::Hold: return hold_.enter(*this, cy, why);
    case LandingState::Done:
    case LandingState::Aborted: return ended_.enter(*this, cy, why);
    case LandingState::Idle: break;
  }
  return false;  // no reason leads to Idle but None
}

LandingController::Flow LandingController::run_state(Cycle& cy) noexcept {
  switch (state_) {
    case LandingState::Approach: return approach_.step(*this, cy);
    case LandingState::FinalApproach: return final_approach_.step(*this, cy);
    case LandingState::Finish: return finish_.step(*this, cy);
    case LandingState::GoAround: return go_around_.step(*this, cy);
    case LandingState::Hold: return hold_.step(*this, cy);
    case LandingState::Idle:
    case LandingState::Done:
    case LandingState::Aborted: break;
  }
  return ended_.step(*this, cy);
}

// -- the engagement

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

void LandingController::new_approach(const TargetEstimate& deck, const UavMeasurement& uav) noexcept {
  // A new approach from wherever the vehicle is now: phases and stages are one-way, and the ones in force were
  // chosen for the approach before.
  guidance_ = Guidance(config_.guidance);
  at_1m_.judged = false;
  runaway_.least_r_xy_m = runaway_.last_r_xy_m = kInf;
  refusal_.refusing = false;
  seed(deck, uav.pos_ned, uav.vel_ned);
}

void LandingController::remember_measurement(const UavMeasurement& uav) noexcept {
  jump_.has_last = true;
  jump_.last_t_s = uav.t_s - uav.age_s;
  jump_.last_pos_ned = uav.pos_ned;
  jump_.last_vel_ned = uav.vel_ned;
}

const char* non_finite_field(const UavMeasurement& uav) noexcept {
  if (!std::isfinite(uav.t_s)) return "t_s";
  if (!uav.pos_ned.allFinite()) return "pos_ned";
  if (!uav.vel_ned.allFinite()) return "vel_ned";
  if (!std::isfinite(uav.age_s)) return "age_s";
  return nullptr;
}

Result LandingController::engage(const UavMeasurement& uav) noexcept {
  if (!ok()) return Result::ErrorInvalidConfig;
  if (non_finite_field(uav) != nullptr) return Result::ErrorNonFiniteInput;
  LandingOutput ignored;
  Cycle cy(uav, ignored);
  const Result r = estimator_.at(uav.t_s, ignored.deck);
  if (r != Result::Ok) return r;
  cy.has_deck = true;
  // A new engagement: the counts, the record of the approaches and the summary start again.
  start_s_ = t_prev_s_ = uav.t_s;
  reseeds_ = 0;
  go_around_.count = 0;
  runaway_.count = runaway_.first = 0;
  approach_.phase_switch_s = kNaN;
  approach_.stage_switches = 0;
  approach_.v_p_max_mps = approach_.v_p_dot_abs_max_mps2 = 0.0;
  approach_.alpha_p_dot_abs_max_rads = approach_.gamma_dot_abs_max_rads = 0.0;
  summary_ = TouchdownSummary{};
  has_orientation_ = false;
  xi_.reset();
  remember_measurement(uav);
  switch_to(LandingReason::Engaged, cy, "guidance engaged");
  return Result::Ok;
}

Result LandingController::resume(const UavMeasurement& uav) noexcept {
  if (state_ == LandingState::Idle) return Result::ErrorNoMeasurement;
  if (non_finite_field(uav) != nullptr) return Result::ErrorNonFiniteInput;  // it would seed the approach
  if (state_ == LandingState::Done || state_ == LandingState::Aborted) return Result::Ok;
  LandingOutput ignored;
  Cycle cy(uav, ignored);
  const Result r = estimator_.at(uav.t_s, ignored.deck);
  if (r != Result::Ok) return r;
  cy.has_deck = true;
  remember_measurement(uav);
  switch_to(LandingReason::Resumed, cy, "UAV telemetry back");
  return Result::Ok;
}

// -- the supervisors

void LandingController::supervise(Cycle& cy) noexcept {
  // Before each state's step, in this order, each in the states it watches (read again after each: a supervisor's
  // switch may leave them):
  //   1. position jump   flying          the UAV's measurement jumped: abort (PositionJump)
  //   2. fixes           flying          no fix for stale_target_s: Hold (TargetStale); fixes back: TargetBack
  //   3. estimate        flying but Hold the vehicle at t, the engagement measured (EstimateFailed)
  //   3b. relative fix   final approach, finish: relative fixes lost beyond relative_blind_m (RelativeFixLost)
  //   4. reference       approach states re-seeded when more than reseed_m from the UAV
  //   5. re-seed storm   approach states reseed_storm re-seeds within reseed_storm_s: abort (ReseedStorm)
  //   6. range growth    approach states the range range_growth_m past its least: abort (RangeGrowth)
  // and on what the state sends: 7. the envelope, and refuse_timeout_s of refusals: abort (send, brake_refused).
  // Each judges the cycle's measurement once: run again after a transition within the cycle, it finds the same.
  if (watches(kFlying, state_)) watch_position_jump(cy);
  if (watches(kFlying, state_)) watch_fixes(cy);
  if (watches(kFlying & ~mask(LandingState::Hold), state_)) watch_estimate(cy);
  if (watches(kFinalStates, state_)) watch_relative_fix(cy);
  if (watches(kApproachStates, state_)) keep_reference(cy);
  if (watches(kApproachStates, state_)) watch_reseed_storm(cy);
  if (watches(kApproachStates, state_)) watch_range_growth(cy);
}

void LandingController::watch_position_jump(Cycle& cy) noexcept {
  // Where the last measurement and its velocity put the UAV now, against where this one does (a GPS glitch, an EKF
  // reset): the law would chase a position that is not the UAV's.
  const UavMeasurement& uav = cy.uav;
  const double taken_s = uav.t_s - uav.age_s;
  const double gap_s = taken_s - jump_.last_t_s;
  const bool judged = jump_.has_last && gap_s >= 0.0 && gap_s <= kJumpGapMaxS;
  const double jump_m = judged ? (uav.pos_ned - (jump_.last_pos_ned + jump_.last_vel_ned * gap_s)).norm() : 0.0;
  remember_measurement(uav);
  if (jump_m > config_.position_jump_m) {
    switch_to(LandingReason::PositionJump, cy, "the UAV's measured position jumped %.1f m in %.2f s", jump_m, gap_s);
  }
}

void LandingController::watch_fixes(Cycle& cy) noexcept {
  LandingOutput& out = cy.out;
  out.target_age_s = cy.t - estimator_.last_measurement_s();
  if (out.target_age_s > config_.stale_target_s) {
    if (state_ != LandingState::Hold) {
      switch_to(LandingReason::TargetStale, cy, "no target data for %.2f s: holding", out.target_age_s);
    }
  } else if (state_ == LandingState::Hold) {
    if (!observe_deck(cy)) return;
    switch_to(LandingReason::TargetBack, cy, "target data back after %.2f s", cy.t - hold_.entered_s);
  }
}

bool LandingController::observe_deck(Cycle& cy) noexcept {
  // The vehicle at the cycle's time, its orientation kept continuous; abort without it.
  if (cy.has_deck) return true;
  TargetEstimate& deck = cy.out.deck;
  const Result er = estimator_.at(cy.t, deck);
  if (er != Result::Ok || !all_finite(deck)) {
    switch_to(LandingReason::EstimateFailed, cy, "no estimate of the vehicle: %s", result_name(er));
    return false;
  }
  steady(deck);
  cy.has_deck = true;
  return true;
}

void LandingController::watch_estimate(Cycle& cy) noexcept {
  if (cy.measured || !observe_deck(cy)) return;
  const TargetEstimate& deck = cy.out.deck;
  cy.target = Eigen::Vector3d(deck.north_m, deck.east_m, 0.0);
  cy.rates = TargetRates{deck.v_t_dot, deck.alpha_t_dot, deck.alpha_t_ddot};
  cy.measured_sp = polar_from_velocity_ned(cy.uav.vel_ned, ref_.alpha_p);
  cy.out.measured = engagement_from_ned(cy.pos_c, cy.measured_sp, cy.target, deck.v_t, deck.alpha_t, cy.rates);
  cy.frame = deck_frame(deck);
  cy.measured = true;
}

void LandingController::watch_relative_fix(Cycle& cy) noexcept {
  // A landing that has had a relative fix (a camera, RTK) relies on it for the last metres: lost beyond the
  // camera's blind range, go around; within it, fly on (beta, estimated while it lasted, corrects the absolute fixes).
  if (!(config_.relative_timeout_s > 0.0) || estimator_.relative_used() == 0 || !cy.measured) return;
  const double age_s = cy.t - estimator_.last_relative_s();
  if (age_s <= config_.relative_timeout_s) return;
  const double range_m = (cy.pos_c - cy.target).norm();
  if (range_m <= config_.relative_blind_m) return;
  switch_to(LandingReason::RelativeFixLost, cy, "no relative fix for %.2f s at %.1f m from the deck: going around",
            age_s, range_m);
}

void LandingController::keep_reference(Cycle& cy) noexcept {
  if ((ref_pos_ - cy.uav.pos_ned).norm() <= config_.reseed_m) return;
  cy.out.events |= EventReseeded;
  seed(cy.out.deck, cy.uav.pos_ned, cy.uav.vel_ned);
  ++reseeds_;
  RunawayWatch& w = runaway_;
  w.reseed_t_s[(w.first + w.count) % RunawayWatch::kRing] = cy.t;
  if (w.count < RunawayWatch::kRing) {
    ++w.count;
  } else {
    w.first = (w.first + 1) % RunawayWatch::kRing;
  }
}

void LandingController::watch_reseed_storm(Cycle& cy) noexcept {
  // A UAV that does not follow its setpoints is re-seeded again and again.
  RunawayWatch& w = runaway_;
  while (w.count > 0 && cy.t - w.reseed_t_s[w.first] > config_.reseed_storm_s) {
    w.first = (w.first + 1) % RunawayWatch::kRing;
    --w.count;
  }
  if (config_.reseed_storm > 0 && w.count >= config_.reseed_storm) {
    switch_to(LandingReason::ReseedStorm, cy, "%d re-seeds within %g s: the UAV does not follow its setpoints",
              w.count, config_.reseed_storm_s);
  }
}

void LandingController::watch_range_growth(Cycle& cy) noexcept {
  RunawayWatch& w = runaway_;
  w.least_r_xy_m = std::min(w.least_r_xy_m, cy.out.measured.r_xy);
  w.last_r_xy_m = cy.out.measured.r_xy;
  if (w.last_r_xy_m - w.least_r_xy_m > config_.range_growth_m) {
    switch_to(LandingReason::RangeGrowth, cy,
              "the range grew to %.1f m from %.1f m in the approach: the UAV is not closing", w.last_r_xy_m,
              w.least_r_xy_m);
  }
}

bool LandingController::send(Cycle& cy, SetpointKind kind, const Eigen::Vector3d& pos, const Eigen::Vector3d& vel,
                             const Eigen::Vector3d& acc) noexcept {
  // The envelope of what may be sent: never a non-finite or out-of-envelope setpoint (drag_ff_per_s's included).
  // Refused, the UAV brakes (brake_refused).
  LandingOutput& out = cy.out;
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
    brake_refused(cy);
    return false;
  }
  out.kind = kind;
  out.pos_ned = pos;
  out.vel_ned = vel;
  out.acc_ned = acc_sent;
  refusal_.refusing = false;
  return true;
}

bool LandingController::send_deck_fixed(Cycle& cy, const Eigen::Vector3d& pos, const Eigen::Vector3d& vel,
                                        const Eigen::Vector3d& acc) noexcept {
  // A deck-fixed setpoint, as position + velocity + acceleration, or (one kind of setpoint from engagement to
  // disarm: ArduCopter re-initialises its position controller at a GUIDED sub-mode switch) as velocity with a pull
  // toward the point.
  if (config_.send_position) return send(cy, SetpointKind::PositionVelocity, pos, vel, acc);
  return send(cy, SetpointKind::Velocity, pos, vel + config_.final_track_kp * (pos - cy.pos_c), acc);
}

void LandingController::brake_refused(Cycle& cy) noexcept {
  // Brake at the UAV; abort after refuse_timeout_s of refusals in a row (out.refusal says why).
  LandingOutput& out = cy.out;
  if (!refusal_.refusing) {
    refusal_.refusing = true;
    refusal_.since_s = cy.t;
  }
  out.events |= EventRefused;
  out.kind = SetpointKind::Brake;
  out.pos_ned = cy.uav.pos_ned;
  out.vel_ned.setZero();
  out.acc_ned.setZero();
  if (cy.t - refusal_.since_s > config_.refuse_timeout_s) {
    const char* what = out.refusal == Refusal::Law ? result_name(out.command.status) : choice_name(out.refusal);
    switch_to(LandingReason::SetpointRefused, cy, "%s for %g s: braked", what, config_.refuse_timeout_s);
  }
}

// -- the approach's judgement and the law, shared by Approach and FinalApproach

void LandingController::box(const Cycle& cy) noexcept {
  // The fields of `landguide simulate --json`, from the measured state at the touchdown box.
  const UavMeasurement& uav = cy.uav;
  const TargetEstimate& deck = cy.out.deck;
  const EngagementState& meas = cy.out.measured;
  TouchdownSummary& s = summary_;
  s = TouchdownSummary{};
  s.valid = true;
  const Eigen::Vector3d rel = uav.vel_ned - cy.frame.vel_ned;
  const Kinematics kin = kinematics(meas);
  const GuidanceConfig& g = config_.guidance;
  s.touchdown_time_s = cy.t - start_s_;
  s.r_xy_m = meas.r_xy;
  s.r_z_m = meas.r_z;
  s.r_xy_dot_mps = kin.r_xy_dot;
  s.r_z_dot_mps = kin.r_z_dot;
  s.relative_speed_mps = rel.norm();
  s.relative_vertical_speed_mps = std::abs(rel.z());
  s.v_p_mps = meas.v_p;
  s.v_t_mps = meas.v_t;
  s.zeta_error_rad = wrap(meas.psi - meas.alpha_t - g.zeta_des);  // Eq. (desiredapproach)
  s.theta_rad = kin.theta;
  s.theta_error_rad = kin.theta - g.theta_des;
  s.alpha_error_rad = wrap(meas.alpha_p - meas.alpha_t);  // Eq. (desiredheadspeed)
  s.gamma_rad = meas.gamma;
  const ApproachMode& a = approach_;
  s.v_p_max_mps = a.v_p_max_mps;
  s.v_p_dot_abs_max_mps2 = a.v_p_dot_abs_max_mps2;
  s.alpha_p_dot_abs_max_rads = a.alpha_p_dot_abs_max_rads;
  s.gamma_dot_abs_max_rads = a.gamma_dot_abs_max_rads;
  s.phase_switch_time_s = a.phase_switch_s;
  s.stage_switches = a.stage_switches;
  std::copy(a.stage_switch_s, a.stage_switch_s + a.stage_switches, s.stage_switch_times_s);
  s.has_at_1m = at_1m_.judged;
  s.zeta_error_at_1m_rad = at_1m_.zeta_error_rad;
  s.theta_at_1m_rad = at_1m_.theta_rad;
  const EngagementState raw =
      engagement_from_ned(uav.pos_ned, cy.measured_sp, cy.target, deck.v_t, deck.alpha_t, cy.rates);
  s.raw_zeta_error_rad = wrap(raw.psi - raw.alpha_t - g.zeta_des);
  s.raw_theta_rad = std::atan2(-raw.r_z, raw.r_xy);
  s.raw_r_xy_m = raw.r_xy;
  s.raw_r_z_m = raw.r_z;
  s.uav_age_s = uav.age_s;
  s.box_t_s = cy.t;
  s.box_uav_pos_ned = cy.pos_c;
  s.box_deck_pos_ned = cy.target;
}

bool LandingController::judge_approach(Cycle& cy) noexcept {
  // The approach's go-arounds and its touchdown box, in both approach states; true when it switched state.
  const LandingConfig& c = config_;
  const GuidanceConfig& g = c.guidance;
  const EngagementState& meas = cy.out.measured;
  if (meas.r_xy < 1.0 && !at_1m_.judged) {
    // The approach angles (Eq. desiredapproach) where they still mean a direction: at 0.3 m a 3 cm offset is 6 deg.
    at_1m_.judged = true;
    cy.out.events |= EventAt1m;
    at_1m_.zeta_error_rad = wrap(meas.psi - meas.alpha_t - g.zeta_des);
    at_1m_.theta_rad = std::atan2(-meas.r_z, meas.r_xy);
    at_1m_.t_s = cy.t;
    at_1m_.uav_pos_ned = cy.pos_c;
    const double off = std::max(std::abs(at_1m_.zeta_error_rad), std::abs(at_1m_.theta_rad - g.theta_des));
    if (off > c.go_around_angle_rad) {
      return switch_to(LandingReason::AnglesOffAt1m, cy, "approach angles %.1f deg off at 1 m", off * kRadToDeg);
    }
  }
  if (meas.r_xy < c.touchdown_r_xy_m && std::abs(meas.r_z) < c.touchdown_r_z_m) {  // Section VI's threshold
    box(cy);
    if (summary_.relative_speed_mps > c.max_touchdown_speed_mps) {
      return switch_to(LandingReason::TooFastAtBox, cy, "relative speed %.2f m/s at the deck",
                       summary_.relative_speed_mps);
    }
    return switch_to(LandingReason::TouchdownBox, cy, "touchdown conditions met: finish (%.2f m/s)",
                     summary_.relative_speed_mps);
  }
  if (guidance_.phase() == 2 && !final_approach_.line.started() && meas.r_xy > c.phase2_max_r_xy_m) {
    return switch_to(LandingReason::RangeGrewAfterSwitch, cy, "the range grew to %.1f m after the phase switch",
                     meas.r_xy);
  }
  // Low and wide, judged on the height the UAV would stop at: a descent of v_d needs v_d^2 / (2 reach_z) to stop
  // at the autopilot's vertical acceleration (judged at the height alone, a go-around began too low to climb).
  const double descent_mps = std::max(0.0, cy.uav.vel_ned.z() - cy.frame.vel_ned.z());
  const double stop_m = std::isfinite(c.reach_z_mps2) ? descent_mps * descent_mps / (2.0 * c.reach_z_mps2) : 0.0;
  if (-meas.r_z - stop_m < c.go_around_height_m && meas.r_xy > low_and_wide_r_xy_m_) {
    return switch_to(LandingReason::LowAndWide, cy, "%.2f m above the deck %.2f m from it (descending at %.1f m/s)",
                     -meas.r_z, meas.r_xy, descent_mps);
  }
  return false;
}

void LandingController::step_law(Cycle& cy) noexcept {
  // The law runs every cycle of the approach states: flown in the approach, recorded in the final approach.
  LandingOutput& out = cy.out;
  const TargetEstimate& deck = out.deck;
  const Eigen::Vector3d& law_pos = config_.law_position_reference ? ref_pos_ : cy.pos_c;
  if (config_.xi_follows_target && guidance_.phase() == 1) {
    double xi = 0.0;
    if (xi_.update(cy.t, deck.alpha_t, out.measured.r_xy, kinematics(out.measured).r_xy_dot, cy.dt, xi) ==
        Result::Ok) {
      guidance_.set_xi(xi);
    }
  }
  out.law_state = engagement_from_ned(law_pos, ref_, cy.target, deck.v_t, deck.alpha_t, cy.rates);
  guidance_.step(out.law_state, out.command);
  out.events |= EventLawStepped;
}

// -- Approach

bool LandingController::ApproachMode::enter(LandingController& lc, Cycle& cy, LandingReason why) noexcept {
  // A new approach from where the UAV is (the engagement's first, or a re-engagement), no line begun.
  if (why != LandingReason::Engaged) ++lc.reseeds_;
  lc.new_approach(cy.out.deck, cy.uav);
  lc.final_approach_.line = FinalApproach(lc.config_.final_approach);
  return true;
}

LandingController::Flow LandingController::ApproachMode::step(LandingController& lc, Cycle& cy) noexcept {
  if (lc.judge_approach(cy)) return Flow::Switched;
  lc.step_law(cy);
  // Near the deck the final approach takes over, on this cycle's law step; off its line (passing over the deck
  // high, say) no line is begun: the law goes on, and the line is tried again next cycle.
  const LandingConfig& c = lc.config_;
  if (c.final_approach_m > 0.0 && cy.out.measured.r_xy < c.final_approach_m &&
      lc.switch_to(LandingReason::FinalApproachRange, cy, "final approach from")) {
    return lc.final_approach_.fly(lc, cy);
  }
  return fly(lc, cy);
}

LandingController::Flow LandingController::ApproachMode::fly(LandingController& lc, Cycle& cy) noexcept {
  LandingOutput& out = cy.out;
  const Command& cmd = out.command;
  if (cmd.status != Result::Ok) {
    out.refusal = Refusal::Law;
    lc.brake_refused(cy);
    return Flow::Sent;
  }
  // Section VI: the rates integrated into the velocity setpoint, the acceleration they give fed forward; the rates
  // first scaled down together (direction kept) to what the autopilot flies (reach_*).
  const LandingConfig& c = lc.config_;
  const VelocitySetpoint& ref = lc.ref_;
  Eigen::Vector3d u(cmd.v_p_dot, cmd.alpha_p_dot, cmd.gamma_dot);  // U, Eq. (input_vector)
  const Eigen::Vector3d a = acceleration_ned(ref, u);
  const double h = std::hypot(a.x(), a.y()), v = std::abs(a.z());
  const double scale = std::min({1.0, h > 0.0 ? c.reach_xy_mps2 / h : 1.0, v > 0.0 ? c.reach_z_mps2 / v : 1.0});
  u *= scale;
  const Eigen::Vector3d acc = acceleration_ned(ref, u);
  const Eigen::Vector3d v_before = velocity_ned(ref);
  const VelocitySetpoint next = integrate_rates(ref, u, c.control_period_s, c.guidance.limits);
  const Eigen::Vector3d vel = velocity_ned(next);
  const Eigen::Vector3d next_pos = lc.ref_pos_ + 0.5 * (v_before + vel) * c.control_period_s;
  const SetpointKind kind = c.send_position ? SetpointKind::PositionVelocity : SetpointKind::Velocity;
  if (!lc.send(cy, kind, next_pos, vel, acc)) return Flow::Sent;
  lc.ref_ = next;
  lc.ref_pos_ = next_pos;
  const double since_engage_s = cy.t - lc.start_s_;
  if (cmd.phase == 2 && std::isnan(phase_switch_s)) phase_switch_s = since_engage_s;
  if (cmd.stage > stage_switches + 1 && stage_switches < TouchdownSummary::kMaxStageSwitches) {
    stage_switch_s[stage_switches++] = since_engage_s;
  }
  v_p_max_mps = std::max(v_p_max_mps, next.v_p);
  v_p_dot_abs_max_mps2 = std::max(v_p_dot_abs_max_mps2, std::abs(cmd.v_p_dot));
  alpha_p_dot_abs_max_rads = std::max(alpha_p_dot_abs_max_rads, std::abs(cmd.alpha_p_dot));
  gamma_dot_abs_max_rads = std::max(gamma_dot_abs_max_rads, std::abs(cmd.gamma_dot));
  return Flow::Sent;
}

// -- FinalApproach

bool LandingController::FinalApproachMode::enter(LandingController& lc, Cycle& cy, LandingReason why) noexcept {
  // The line from here, if the UAV is within final_lost_m of it: one begun farther off would be lost at once. A
  // retry's line is a new approach too, begun at retry_speed_mps.
  const LandingConfig& c = lc.config_;
  const bool retry = why == LandingReason::Retry;
  line = FinalApproach(c.final_approach);
  if (line.start(cy.out.deck, cy.pos_c, cy.uav.vel_ned, retry ? c.retry_speed_mps : 0.0) != Result::Ok ||
      line.e0().norm() > c.final_lost_m) {
    line = FinalApproach(c.final_approach);
    return false;
  }
  if (retry) {
    ++lc.reseeds_;
    lc.new_approach(cy.out.deck, cy.uav);
  }
  return true;
}

LandingController::Flow LandingController::FinalApproachMode::step(LandingController& lc, Cycle& cy) noexcept {
  if (lc.judge_approach(cy)) return Flow::Switched;
  lc.step_law(cy);
  return fly(lc, cy);
}

LandingController::Flow LandingController::FinalApproachMode::fly(LandingController& lc, Cycle& cy) noexcept {
  // The law's command is recorded, not flown: the line to the deck is.
  LandingOutput& out = cy.out;
  out.has_line = line.step(out.deck, cy.pos_c, cy.uav.vel_ned, cy.dt, out.line) == Result::Ok;
  if (out.line.hold != HoldEvent::Unchanged) out.events |= EventFinalHold;
  const double lost_m = out.line.err_deck.norm();
  if (!out.has_line || lost_m > lc.config_.final_lost_m) {
    lc.switch_to(LandingReason::LostLine, cy, "the final approach lost its line: %.2f m from its point", lost_m);
    return Flow::Switched;
  }
  if (lc.send_deck_fixed(cy, out.line.pos_ned, out.line.vel_ned, out.line.acc_ned)) {
    lc.ref_ = polar_from_velocity_ned(out.line.vel_ned, lc.ref_.alpha_p);
    lc.ref_pos_ = out.line.pos_ned;
  }
  return Flow::Sent;
}

// -- Finish

bool LandingController::FinishMode::enter(LandingController& lc, Cycle& cy, LandingReason) noexcept {
  finish = Finish(lc.config_.finish);  // a new one for each touchdown (a retry's too); it begins on its first step
  entered_s = cy.t;
  return true;
}

LandingController::Flow LandingController::FinishMode::step(LandingController& lc, Cycle& cy) noexcept {
  const TargetEstimate& deck = cy.out.deck;
  const UavMeasurement& uav = cy.uav;
  if (!finish.started() && finish.start(deck, uav.pos_ned) != Result::Ok) {
    lc.switch_to(LandingReason::EstimateFailed, cy, "the finish could not start");
    return Flow::Switched;
  }
  if (finish.contact(uav.pos_ned, uav.vel_ned)) {
    lc.switch_to(LandingReason::Contact, cy, "contact with the deck");
    return Flow::Switched;
  }
  if (cy.t - entered_s > lc.config_.finish_timeout_s) {
    lc.switch_to(LandingReason::FinishTimeout, cy, "no contact within the finish's time");
    return Flow::Switched;
  }
  DeckSetpoint sp;
  finish.step(deck, cy.dt, sp);
  lc.send_deck_fixed(cy, sp.pos_ned, sp.vel_ned, sp.acc_ned);
  return Flow::Sent;
}

// -- GoAround

bool LandingController::GoAroundMode::enter(LandingController&, Cycle& cy, LandingReason) noexcept {
  ++count;
  entered_s = cy.t;
  return true;
}

LandingController::Flow LandingController::GoAroundMode::step(LandingController& lc, Cycle& cy) noexcept {
  const LandingConfig& c = lc.config_;
  Eigen::Vector3d vel = Eigen::Vector3d::Zero(), acc = Eigen::Vector3d::Zero();
  if (count > c.retries) {  // no retry left: climb, then abort (the caller hands back)
    if (-cy.out.measured.r_z >= c.go_around.climb_m) {
      lc.switch_to(LandingReason::RetriesUsedUp, cy, "go-around %d: retries used up", count);
      return Flow::Switched;
    }
    vel = cy.frame.vel_ned + Eigen::Vector3d(0.0, 0.0, -kRetryClimbMps);
  } else {
    bool reached = false;
    go_around_step(c.go_around, cy.out.deck, cy.pos_c, reached, vel, acc, c.reach_xy_mps2);
    if (reached) {
      lc.retry(cy);
      return Flow::Switched;
    }
    if (cy.t - entered_s > c.go_around_timeout_s) {
      lc.switch_to(LandingReason::GoAroundTimeout, cy, "go-around %d: the retry point not reached within %g s", count,
                   c.go_around_timeout_s);
      return Flow::Switched;
    }
  }
  lc.send(cy, SetpointKind::Velocity, cy.uav.pos_ned, vel, acc);
  return Flow::Sent;
}

void LandingController::retry(Cycle& cy) noexcept {
  // The retry point is on the approach's line: the line is flown from there, not the guidance's manoeuvre again
  // (phase 2's swing that went around on a tight turn would go around again from the same place).
  if (!config_.retry_on_line) {
    switch_to(LandingReason::RetryByGuidance, cy, "guidance re-engaged after the go-around on the approach's line");
  } else if (!switch_to(LandingReason::Retry, cy, "retry: the final approach from the retry point,")) {
    // the point off the line (theta_des past 80 deg): the guidance
    switch_to(LandingReason::RetryByGuidance, cy,
              "guidance re-engaged after the go-around: the retry point is off the approach's line");
  }
}

// -- Hold

bool LandingController::HoldMode::enter(LandingController& lc, Cycle& cy, LandingReason) noexcept {
  entered_s = cy.t;
  pos_ned = cy.uav.pos_ned;
  pos_ned.z() = std::min(pos_ned.z(), -lc.config_.go_around_height_m);  // never held below the low limit
  return true;
}

LandingController::Flow LandingController::HoldMode::step(LandingController& lc, Cycle& cy) noexcept {
  // Entered and left by the fixes' supervisor; here while the fixes stay stale.
  if (cy.t - entered_s > lc.config_.target_timeout_s) {
    lc.switch_to(LandingReason::TargetTimeout, cy, "stale target data for %g s", lc.config_.target_timeout_s);
    return Flow::Switched;
  }
  cy.out.kind = SetpointKind::Brake;
  cy.out.pos_ned = pos_ned;
  return Flow::Sent;
}

// -- Done, Aborted

LandingController::Flow LandingController::EndedMode::step(LandingController&, Cycle& cy) noexcept {
  cy.out.kind = SetpointKind::None;
  return Flow::Sent;
}

// -- the cycle

Result LandingController::step(const UavMeasurement& uav, LandingOutput& out) noexcept {
  out = LandingOutput{};
  out.state = state_;
  out.reason = reason_;
  std::snprintf(out.text, sizeof(out.text), "%s", text_);
  out.reference = ref_;
  out.reference_pos_ned = ref_pos_;
  if (!ok()) return Result::ErrorInvalidConfig;
  if (state_ == LandingState::Idle) return Result::ErrorNoMeasurement;
  if (non_finite_field(uav) != nullptr) return Result::ErrorNonFiniteInput;
  if (state_ == LandingState::Done || state_ == LandingState::Aborted) return Result::Ok;
  Cycle cy(uav, out);
  cy.dt = std::max(0.0, cy.t - t_prev_s_);
  t_prev_s_ = cy.t;
  out.elapsed_s = cy.t - start_s_;
  if (config_.uav_lead) cy.pos_c = uav.pos_ned + uav.vel_ned * uav.age_s;
  for (int pass = 0; pass < kMaxPasses; ++pass) {
    supervise(cy);
    if (run_state(cy) == Flow::Sent) break;
  }
  out.state = state_;
  out.reason = reason_;
  out.reference = ref_;
  out.reference_pos_ned = ref_pos_;
  return Result::Ok;
}

}  // namespace landguide
