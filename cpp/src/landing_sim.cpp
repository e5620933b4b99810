#include "landguide/landing_sim.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "config_checker.hpp"

namespace landguide {

namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

constexpr double kEps = 1e-9;  // clock comparisons, s

double wrap(double a) noexcept { return std::remainder(a, 2.0 * kPi); }

// The config as flown: the controller's integration step is the simulator's control period.
LandingSimConfig owned(LandingSimConfig c) noexcept {
  if (std::isfinite(c.control_rate_hz) && c.control_rate_hz > 0.0) c.controller.control_period_s = 1.0 / c.control_rate_hz;
  return c;
}

Vector3d deck_velocity(const TargetState& s) noexcept {
  return Vector3d(s.speed_mps * std::cos(s.heading_rad), s.speed_mps * std::sin(s.heading_rad), 0.0);
}

// A NED point's horizontal offset from the deck's centre in the deck's frame (x forward, y right).
Vector2d deck_offset(const TargetState& s, const Vector3d& p) noexcept {
  const double c = std::cos(s.heading_rad), sn = std::sin(s.heading_rad);
  const double dn = p.x() - s.north_m, de = p.y() - s.east_m;
  return Vector2d(c * dn + sn * de, -sn * dn + c * de);
}

// A sensor's own seed from the run's (SplitMix64 of seed and stream): each sensor draws from its own generator.
std::uint64_t sensor_seed(std::uint64_t seed, std::uint64_t stream) noexcept {
  std::uint64_t z = seed + stream * 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace

ConfigCheck validate_landing_sim_config(const LandingSimConfig& given) noexcept {
  const LandingSimConfig c = owned(given);
  ConfigCheck check;
  detail::Checker v(check);
  v.nested("controller", validate_landing_config(c.controller));
  v.nested("autopilot", validate_autopilot_config(c.autopilot));
  v.nested("target", validate_target_motion(c.target));
  v.nested("deck_gnss", validate_gnss_error_config(c.deck_gnss));
  v.nested("uav_gnss", validate_gnss_error_config(c.uav_gnss));
  v.nested("camera", validate_camera_config(c.camera));
  v.nested("rtk", validate_rtk_baseline_config(c.rtk));
  v.params(c);
  if (!c.uav_pos_ned.allFinite()) v.fail("uav_pos_ned", "uav_pos_ned must be finite");
  if (!c.uav_vel_ned.allFinite()) v.fail("uav_vel_ned", "uav_vel_ned must be finite");
  if (!v.failed() && c.physics_dt_s > 1.0 / c.control_rate_hz + kEps) {
    v.fail("physics_dt_s", "physics_dt_s must not exceed the control period 1 / control_rate_hz (%g s), got %g",
           1.0 / c.control_rate_hz, c.physics_dt_s);
  }
  if (!v.failed() && c.fix_latency_s * c.fix_rate_hz > kLandingSimInFlight - 4) {
    v.fail("fix_latency_s", "fix_latency_s x fix_rate_hz (fixes in flight) must be at most %d, got %g",
           kLandingSimInFlight - 4, c.fix_latency_s * c.fix_rate_hz);
  }
  if (!v.failed()) {
    const double in_flight = c.uav_latency_s * std::min(c.uav_rate_hz, 1.0 / c.physics_dt_s);
    if (in_flight > kLandingSimInFlight - 4) {
      v.fail("uav_latency_s", "uav_latency_s x uav_rate_hz (samples in flight) must be at most %d, got %g",
             kLandingSimInFlight - 4, in_flight);
    }
  }
  if (!v.failed()) {
    // the relative measurements in flight, and the telemetry kept back to their time (the ring's span)
    const double in_flight = (c.camera_fixes ? c.camera.latency_s * c.camera.rate_hz : 0.0) +
                             (c.rtk_fixes ? c.rtk.latency_s * c.rtk.rate_hz : 0.0);
    const double tel_hz = std::min(c.uav_rate_hz, 1.0 / c.physics_dt_s);
    if (in_flight > kLandingSimInFlight - 4) {
      v.fail(c.camera_fixes ? "camera.latency_s" : "rtk.latency_s",
             "the relative measurements in flight (latency_s x rate_hz, camera and RTK) must be at most %d, got %g",
             kLandingSimInFlight - 4, in_flight);
    } else if (c.camera_fixes && (c.camera.latency_s + c.uav_latency_s) * tel_hz > kLandingSimInFlight - 4) {
      v.fail("camera.latency_s", "camera.latency_s + uav_latency_s must be within the telemetry kept (%g s), got %g",
             (kLandingSimInFlight - 4) / tel_hz, c.camera.latency_s + c.uav_latency_s);
    } else if (c.rtk_fixes && (c.rtk.latency_s + c.uav_latency_s) * tel_hz > kLandingSimInFlight - 4) {
      v.fail("rtk.latency_s", "rtk.latency_s + uav_latency_s must be within the telemetry kept (%g s), got %g",
             (kLandingSimInFlight - 4) / tel_hz, c.rtk.latency_s + c.uav_latency_s);
    }
  }
  return check;
}

LandingSim::LandingSim(const LandingSimConfig& config) noexcept
    : config_(owned(config)),
      check_(validate_landing_sim_config(config)),
      controller_(config_.controller),
      autopilot_(config_.autopilot),
      rng_(config.seed),
      deck_gnss_(config_.deck_gnss, sensor_seed(config.seed, 1)),
      uav_gnss_(config_.uav_gnss, sensor_seed(config.seed, 2)),
      camera_(config_.camera, sensor_seed(config.seed, 3)),
      rtk_(config_.rtk, sensor_seed(config.seed, 4)) {
  if (!ok()) {
    stop(LandingSimStop::InvalidConfig);
    return;
  }
  const LandingSimConfig& c = config_;
  target_ = target_initial(c.target, c.target_north_m, c.target_east_m);
  autopilot_.reset(c.uav_pos_ned, c.uav_vel_ned, 0.0);
  autopilot_.seed_turbulence(c.seed);  // its own generator (SplitMix64): the gusts replay with the seed too
  uav_pos_ = c.uav_pos_ned;
  uav_vel_ = c.uav_vel_ned;
  prev_ = Truth{0.0, uav_pos_, uav_vel_, target_};
  result_.min_height_m = -uav_pos_.z();
  result_.max_speed_mps = uav_vel_.norm();
  if (c.autopilot_reach) {
    const Reach reach = autopilot_reach(c.autopilot.wp_accel_mps2, c.autopilot.wp_accel_z_mps2, c.autopilot.angle_max_rad);
    controller_.set_reach(reach.xy_mps2, reach.z_mps2);
  }
  // t = 0: one fix (age 0) and one telemetry sample, then engage
  take_fix(0.0, target_);
  fixes_[fix_first_].received_s = 0.0;
  fixes_[fix_first_].age_s = 0.0;
  controller_.add_fix(fixes_[fix_first_]);
  fix_first_ = (fix_first_ + 1) % kRing;
  --fix_count_;
  fix_i_ = 1;
  sample_uav();
  uav_j_ = 1;
  const Telemetry& tel = telemetry_[(tel_next_ + kRing - 1) % kRing];
  UavMeasurement m;
  m.t_s = 0.0;
  m.pos_ned = tel.pos_ned;
  m.vel_ned = tel.vel_ned;
  m.age_s = 0.0;
  const Result r = controller_.engage(m);
  if (r != Result::Ok) {
    result_.controller_status = r;
    stop(LandingSimStop::ControllerError);
    return;
  }
  LandingTransition engaged;
  engaged.state = controller_.state();
  engaged.reason = controller_.reason();
  std::snprintf(engaged.text, sizeof(engaged.text), "guidance engaged");
  record_transition(0.0, engaged);
}

double LandingSim::normal(double sigma) noexcept { return sigma * normal_(rng_); }

void LandingSim::take_fix(double t_s, const TargetState& s) noexcept {
  if (fix_count_ >= kRing) {  // never with a validated latency: the oldest dropped
    fix_first_ = (fix_first_ + 1) % kRing;
    --fix_count_;
  }
  const LandingSimConfig& c = config_;
  TargetFix& f = fixes_[(fix_first_ + fix_count_) % kRing];
  ++fix_count_;
  f = TargetFix{};
  f.received_s = t_s + c.fix_latency_s;
  f.north_m = s.north_m + normal(c.fix_pos_sigma_m);
  f.east_m = s.east_m + normal(c.fix_pos_sigma_m);
  Vector3d gnss = Vector3d::Zero();
  deck_gnss_.sample(t_s, gnss);  // the deck receiver's error (zero unless configured)
  f.north_m += gnss.x();
  f.east_m += gnss.y();
  const Vector3d v = deck_velocity(s);
  const double vn = v.x() + normal(c.fix_vel_sigma_mps);
  const double ve = v.y() + normal(c.fix_vel_sigma_mps);
  const double h = wrap(s.heading_rad + normal(c.fix_heading_sigma_rad));
  f.has_velocity = c.fix_velocity;
  f.vel_north_mps = vn;
  f.vel_east_mps = ve;
  f.has_heading = c.fix_heading;
  f.heading_rad = h;
  f.has_age = true;
  f.age_s = c.fix_latency_s;
}

void LandingSim::sample_uav() noexcept {
  const LandingSimConfig& c = config_;
  Telemetry& s = telemetry_[tel_next_];
  s.t_s = t_phys_s_;
  for (int i = 0; i < 3; ++i) s.pos_ned(i) = uav_pos_(i) + normal(c.uav_pos_sigma_m);
  for (int i = 0; i < 3; ++i) s.vel_ned(i) = uav_vel_(i) + normal(c.uav_vel_sigma_mps);
  Vector3d gnss = Vector3d::Zero();
  uav_gnss_.sample(t_phys_s_, gnss);  // the UAV receiver's error, its autopilot's frame (zero unless configured)
  s.pos_ned += gnss;
  tel_next_ = (tel_next_ + 1) % kRing;
  tel_count_ = std::min(tel_count_ + 1, kRing);
}

void LandingSim::physics_step() noexcept {
  const LandingSimConfig& c = config_;
  const double t0 = t_phys_s_;
  const double t1 = static_cast<double>(physics_n_ + 1) * c.physics_dt_s;
  prev_ = Truth{t0, uav_pos_, uav_vel_, target_};
  const TargetState before = target_;
  target_ = advance_target(c.target, before, t0, t1 - t0);
  // the fixes taken within (t0, t1], on the vehicle's own trajectory
  for (;;) {
    const double tf = static_cast<double>(fix_i_) / c.fix_rate_hz;
    if (tf > t1 + kEps) break;
    take_fix(tf, t1 - tf < kEps ? target_ : advance_target(c.target, before, t0, std::max(tf - t0, 0.0)));
    ++fix_i_;
  }
  if (!on_deck_) {
    autopilot_.step(t1 - t0);
    uav_pos_ = autopilot_.pos_ned();
    uav_vel_ = autopilot_.vel_ned();
    const Vector2d off = deck_offset(target_, uav_pos_);
    const double half = 0.5 * c.deck_size_m;
    if (uav_pos_.z() >= 0.0 && std::abs(off.x()) <= half && std::abs(off.y()) <= half &&
        uav_pos_.z() <= c.below_deck_m) {
      // onto the deck: the touch's figures, then the UAV rides with the deck where it came down
      const Vector3d dv = deck_velocity(target_);
      on_deck_ = true;
      deck_offset_ = off;
      result_.contact_valid = true;
      result_.contact_t_s = t1;
      result_.contact_offset_m = off.norm();
      result_.contact_relative_speed_mps = (uav_vel_ - dv).norm();
      result_.contact_vertical_speed_mps = uav_vel_.z();
    } else if (uav_pos_.z() > c.below_deck_m) {
      below_deck_ = true;
    }
  }
  if (on_deck_) {
    const double ch = std::cos(target_.heading_rad), sh = std::sin(target_.heading_rad);
    const Vector2d r(ch * deck_offset_.x() - sh * deck_offset_.y(), sh * deck_offset_.x() + ch * deck_offset_.y());
    const double w = target_rates(c.target, t1, target_.speed_mps).alpha_t_dot;
    uav_pos_ = Vector3d(target_.north_m + r.x(), target_.east_m + r.y(), 0.0);
    uav_vel_ = deck_velocity(target_) + Vector3d(-w * r.y(), w * r.x(), 0.0);
  }
  if (c.camera_fixes || c.rtk_fixes) sample_relative(t0, t1, before);
  ++physics_n_;
  t_phys_s_ = t1;
  result_.min_height_m = std::min(result_.min_height_m, -uav_pos_.z());
  result_.max_speed_mps = std::max(result_.max_speed_mps, uav_vel_.norm());
  // telemetry due by now, sampled at this step
  if (static_cast<double>(uav_j_) / c.uav_rate_hz <= t1 + kEps) {
    sample_uav();
    while (static_cast<double>(uav_j_) / c.uav_rate_hz <= t1 + kEps) ++uav_j_;
  }
}

LandingSim::Truth LandingSim::truth_at(double t) const noexcept {
  // between the last two physics instants: the UAV linearly, the vehicle on its own trajectory
  Truth now{t_phys_s_, uav_pos_, uav_vel_, target_};
  if (t >= t_phys_s_ || t_phys_s_ - prev_.t_s <= 0.0) return now;
  if (t <= prev_.t_s) return prev_;
  const double a = (t - prev_.t_s) / (t_phys_s_ - prev_.t_s);
  Truth out;
  out.t_s = t;
  out.uav_pos = prev_.uav_pos + a * (uav_pos_ - prev_.uav_pos);
  out.uav_vel = prev_.uav_vel + a * (uav_vel_ - prev_.uav_vel);
  out.target = advance_target(config_.target, prev_.target, prev_.t_s, t - prev_.t_s);
  return out;
}

void LandingSim::truth_at_box(double t) noexcept {
  const Truth tr = truth_at(t);
  const GuidanceConfig& g = config_.controller.guidance;
  const Vector3d rel = tr.uav_vel - deck_velocity(tr.target);
  const double dn = tr.target.north_m - tr.uav_pos.x(), de = tr.target.east_m - tr.uav_pos.y();
  const double r_xy = std::hypot(dn, de);
  const double height = -tr.uav_pos.z();
  result_.box_valid = true;
  result_.box_t_s = t;
  result_.box_relative_speed_mps = rel.norm();
  result_.box_relative_vertical_speed_mps = std::abs(rel.z());
  result_.box_zeta_error_rad = wrap(std::atan2(de, dn) - tr.target.heading_rad - g.zeta_des);
  result_.box_theta_rad = std::atan2(height, r_xy);
  result_.box_theta_error_rad = result_.box_theta_rad - g.theta_des;
  result_.box_r_xy_m = r_xy;
  result_.box_height_m = height;
}

void LandingSim::record_transition(double t, const LandingTransition& transition) noexcept {
  ++result_.transitions_total;
  if (result_.transition_count >= LandingSimResult::kMaxTransitions) return;
  LandingSimTransition& tr = result_.transitions[result_.transition_count++];
  tr.t_s = t;
  tr.transition = transition;
}

void LandingSim::stop(LandingSimStop why) noexcept {
  result_.stop = why;
  result_.landed = why == LandingSimStop::Landed;
  result_.state = controller_.state();
  result_.reason = controller_.reason();
  result_.time_s = t_control_s_;
  result_.go_arounds = controller_.go_arounds();
  result_.reseeds = controller_.reseeds();
  result_.summary = controller_.summary();
  result_.bias_true_north_m = deck_gnss_.bias_ned().x() - uav_gnss_.bias_ned().x();
  result_.bias_true_east_m = deck_gnss_.bias_ned().y() - uav_gnss_.bias_ned().y();
  result_.relative_used = static_cast<long>(controller_.estimator().relative_used());
  result_.bias_est_north_m = out_.deck.bias_north_m;
  result_.bias_est_east_m = out_.deck.bias_east_m;
}

LandingSimStop LandingSim::step() noexcept {
  if (result_.stop != LandingSimStop::Running) return result_.stop;
  const LandingSimConfig& c = config_;
  ++control_k_;
  const double t = static_cast<double>(control_k_) / c.control_rate_hz;
  t_control_s_ = t;
  while (t_phys_s_ < t - kEps) physics_step();
  result_.control_steps = control_k_;
  if (below_deck_) {
    stop(LandingSimStop::BelowDeck);
    return result_.stop;
  }
  deliver_fixes(t);
  // the newest telemetry received by now
  const Telemetry* tel = nullptr;
  for (int k = 1; k <= tel_count_; ++k) {
    const Telemetry& s = telemetry_[(tel_next_ + kRing - k) % kRing];
    if (s.t_s + c.uav_latency_s <= t + kEps) {
      tel = &s;
      break;
    }
  }
  if (tel == nullptr) tel = &telemetry_[(tel_next_ + kRing - tel_count_) % kRing];  // the oldest kept
  UavMeasurement m;
  m.t_s = t;
  m.pos_ned = tel->pos_ned;
  m.vel_ned = tel->vel_ned;
  m.age_s = std::max(t - tel->t_s, 0.0);
  const Result r = controller_.step(m, out_);
  if (r != Result::Ok) {
    result_.controller_status = r;
    stop(LandingSimStop::ControllerError);
    return result_.stop;
  }
  for (int i = 0; i < out_.transition_count; ++i) record_transition(t, out_.transitions[i]);
  const TouchdownSummary& sum = controller_.summary();
  if (sum.valid && sum.box_t_s != last_box_t_s_) {
    last_box_t_s_ = sum.box_t_s;
    truth_at_box(t);
  }
  if (controller_.state() == LandingState::Done) {
    const Truth tr = truth_at(t);
    result_.done_t_s = t;
    result_.done_offset_m = std::hypot(tr.uav_pos.x() - tr.target.north_m, tr.uav_pos.y() - tr.target.east_m);
    stop(LandingSimStop::Landed);
    return result_.stop;
  }
  if (controller_.state() == LandingState::Aborted) {
    stop(LandingSimStop::Aborted);
    return result_.stop;
  }
  if (out_.kind != SetpointKind::None) {
    AutopilotSetpoint sp;
    sp.kind = out_.kind;
    sp.pos_ned = out_.pos_ned - uav_gnss_.bias_ned();  // the autopilot flies its own (biased) frame
    sp.vel_ned = out_.vel_ned;
    sp.acc_ned = out_.acc_ned;
    sp.t_s = autopilot_.time_s();
    autopilot_.set_setpoint(sp);
  }
  if (on_deck_ && t - result_.contact_t_s > c.contact_timeout_s) {
    stop(LandingSimStop::ContactMissed);
    return result_.stop;
  }
  if (t >= c.t_max_s - kEps) stop(LandingSimStop::TimeLimit);
  return result_.stop;
}

// ---- the sensors (issue 24) -----------------------------------------------------------------------------------

void LandingSim::sample_relative(double t0, double t1, const TargetState& before) noexcept {
  // the frames and epochs due within (t0, t1], of the truth at their time: the UAV between its physics instants
  // (linearly; prev_ holds t0's), the deck on its own trajectory
  const LandingSimConfig& c = config_;
  const Vector3d axis = body_down_axis_from_thrust(autopilot_.thrust_acc_ned());
  const auto truth_rel = [&](double tf) {
    const double a = t1 - t0 > 0.0 ? (tf - t0) / (t1 - t0) : 1.0;
    const Vector3d uav = prev_.uav_pos + a * (uav_pos_ - prev_.uav_pos);
    const TargetState deck = t1 - tf < kEps ? target_ : advance_target(c.target, before, t0, std::max(tf - t0, 0.0));
    return Vector3d(deck.north_m - uav.x(), deck.east_m - uav.y(), -uav.z());
  };
  RelativeMeasurement m;
  for (int guard = 0; c.camera_fixes && guard < kRing; ++guard) {
    const double tf = std::max(camera_.next_sample_s(), 0.0);
    if (tf > t1 + kEps) break;
    const SensorStatus s = camera_.sample(tf, truth_rel(tf), axis, m);
    ++result_.camera_frames;
    if (s == SensorStatus::Measured) {
      ++result_.camera_measured;
      push_relative(m);
    }
  }
  for (int guard = 0; c.rtk_fixes && guard < kRing; ++guard) {
    const double tf = std::max(rtk_.next_sample_s(), 0.0);
    if (tf > t1 + kEps) break;
    if (rtk_.sample(tf, truth_rel(tf), m) == SensorStatus::Measured) {
      ++result_.rtk_measured;
      push_relative(m);
    }
  }
}

void LandingSim::push_relative(const RelativeMeasurement& m) noexcept {
  if (rel_count_ >= kRing) {  // never with a validated latency: the oldest dropped
    for (int i = 1; i < rel_count_; ++i) rel_[i - 1] = rel_[i];
    --rel_count_;
  }
  int at = rel_count_;  // in the order taken (the camera's and the RTK's interleaved)
  while (at > 0 && rel_[at - 1].taken_s > m.taken_s) {
    rel_[at] = rel_[at - 1];
    --at;
  }
  rel_[at] = m;
  ++rel_count_;
}

Vector3d LandingSim::uav_measured_at(double t, double now) const noexcept {
  // the telemetry received by now (taken at most now - uav_latency_s): the two samples about t, interpolated; past
  // the newest, it and its velocity; before the oldest kept, the oldest
  const double latest = now - config_.uav_latency_s + kEps;
  const Telemetry* newer = nullptr;
  for (int k = 1; k <= tel_count_; ++k) {
    const Telemetry& s = telemetry_[(tel_next_ + kRing - k) % kRing];
    if (s.t_s > latest) continue;
    if (s.t_s <= t) {
      if (newer == nullptr) return s.pos_ned + (t - s.t_s) * s.vel_ned;
      const double a = newer->t_s - s.t_s > 0.0 ? (t - s.t_s) / (newer->t_s - s.t_s) : 0.0;
      return s.pos_ned + a * (newer->pos_ned - s.pos_ned);
    }
    newer = &s;
  }
  return newer != nullptr ? newer->pos_ned : telemetry_[(tel_next_ + kRing - 1) % kRing].pos_ned;
}

TargetFix LandingSim::relative_fix(const RelativeMeasurement& m, double now) const noexcept {
  const Vector3d uav = uav_measured_at(m.taken_s, now);
  TargetFix f;
  f.received_s = m.received_s;
  f.north_m = uav.x() + m.rel_ned_m.x();
  f.east_m = uav.y() + m.rel_ned_m.y();
  f.has_age = true;
  f.age_s = m.received_s - m.taken_s;
  f.relative = true;
  f.has_pos_sigma = true;
  f.pos_sigma_m = m.sigma_m;
  return f;
}

void LandingSim::deliver_fixes(double t) noexcept {
  // the fixes received by now, absolute and relative, in the order taken
  int rel_used = 0;
  for (;;) {
    const bool abs_due = fix_count_ > 0 && fixes_[fix_first_].received_s <= t + kEps;
    const bool rel_due = rel_used < rel_count_ && rel_[rel_used].received_s <= t + kEps;
    if (!abs_due && !rel_due) break;
    const TargetFix& a = fixes_[fix_first_];
    const bool take_abs = abs_due && (!rel_due || a.received_s - a.age_s <= rel_[rel_used].taken_s);
    if (take_abs) {
      controller_.add_fix(a);
      fix_first_ = (fix_first_ + 1) % kRing;
      --fix_count_;
    } else {
      controller_.add_fix(relative_fix(rel_[rel_used], t));
      ++rel_used;
      ++result_.relative_fixes;
    }
  }
  // the relative ones not due stay, in order (a later-taken one may be due before an earlier one of the other
  // source: it waits for it; the absolute fixes go in as they are due, an earlier-taken one replayed by the estimator)
  if (rel_used > 0) {
    for (int i = rel_used; i < rel_count_; ++i) rel_[i - rel_used] = rel_[i];
    rel_count_ -= rel_used;
  }
}

LandingSimStop LandingSim::run() noexcept {
  while (step() == LandingSimStop::Running) {
  }
  return result_.stop;
}

}  // namespace landguide
