#include "landguide/motion.hpp"

#include <cmath>
#include <cstdio>

#include "config_checker.hpp"

namespace landguide {

namespace {

// Speed rate kept from taking the speed outside [0, speed_max].
double bounded_accel(double accel, double v, double v_max) noexcept {
  if ((v <= 0.0 && accel < 0.0) || (v >= v_max && accel > 0.0)) return 0.0;
  return accel;
}

struct Derivative {
  double north, east, speed, heading;
};

Derivative derivative(const TargetMotion& motion, const TargetState& s, double t) noexcept {
  const TargetRates r = target_rates(motion, t, s.speed_mps);
  return {s.speed_mps * std::cos(s.heading_rad), s.speed_mps * std::sin(s.heading_rad), r.v_t_dot, r.alpha_t_dot};
}

TargetState add(const TargetState& s, const Derivative& d, double h) noexcept {
  return {s.north_m + h * d.north, s.east_m + h * d.east, s.speed_mps + h * d.speed, s.heading_rad + h * d.heading};
}

}  // namespace

TargetRates target_rates(const TargetMotion& m, double t, double v) noexcept {
  TargetRates r;
  switch (m.kind) {
    case MotionKind::Stationary:
    case MotionKind::Straight:
      break;
    case MotionKind::ConstantTurn:
      r.alpha_t_dot = m.turn_rate_rads;
      break;
    case MotionKind::SinusoidalTurn:
      r.alpha_t_dot = m.amplitude_rads * std::sin(m.omega_rads * t);
      r.alpha_t_ddot = m.amplitude_rads * m.omega_rads * std::cos(m.omega_rads * t);
      break;
    case MotionKind::ConstantAcceleration:
      r.v_t_dot = bounded_accel(m.accel_mps2, v, m.speed_max_mps);
      break;
    case MotionKind::Schedule: {
      double start = 0.0;
      for (int i = 0; i < m.segment_count && i < kMaxMotionSegments; ++i) {
        const MotionSegment& seg = m.segments[static_cast<std::size_t>(i)];
        if (t < start + seg.duration_s) {
          r.v_t_dot = bounded_accel(seg.accel_mps2, v, m.speed_max_mps);
          r.alpha_t_dot = seg.turn_rate_rads;
          break;
        }
        start += seg.duration_s;
      }
      break;
    }
  }
  return r;
}

TargetState target_initial(const TargetMotion& m, double north_m, double east_m) noexcept {
  return {north_m, east_m, m.kind == MotionKind::Stationary ? 0.0 : m.speed_mps, m.heading_rad};
}

TargetState advance_target(const TargetMotion& m, const TargetState& s, double t, double dt) noexcept {
  const Derivative k1 = derivative(m, s, t);
  const Derivative k2 = derivative(m, add(s, k1, dt / 2), t + dt / 2);
  const Derivative k3 = derivative(m, add(s, k2, dt / 2), t + dt / 2);
  const Derivative k4 = derivative(m, add(s, k3, dt), t + dt);
  TargetState next;
  next.north_m = s.north_m + dt / 6 * (k1.north + 2 * k2.north + 2 * k3.north + k4.north);
  next.east_m = s.east_m + dt / 6 * (k1.east + 2 * k2.east + 2 * k3.east + k4.east);
  next.speed_mps = s.speed_mps + dt / 6 * (k1.speed + 2 * k2.speed + 2 * k3.speed + k4.speed);
  next.heading_rad = s.heading_rad + dt / 6 * (k1.heading + 2 * k2.heading + 2 * k3.heading + k4.heading);
  if (next.speed_mps < 0.0) next.speed_mps = 0.0;
  return next;
}

ConfigCheck validate_target_motion(const TargetMotion& m) noexcept {
  ConfigCheck check;
  detail::Checker v(check);
  v.params(m);
  if (!v.failed() && m.speed_mps > m.speed_max_mps) {
    v.fail("speed_mps", "speed_mps must not exceed speed_max_mps (%g m/s), got %g", m.speed_max_mps, m.speed_mps);
  }
  if (m.segment_count < 0 || m.segment_count > kMaxMotionSegments) {
    v.fail("segment_count", "segment_count must be within [0, %d], got %d", kMaxMotionSegments, m.segment_count);
  }
  if (m.kind == MotionKind::Schedule && m.segment_count == 0) {
    v.fail("segments", "segments must hold at least one segment for a schedule");
  }
  for (int i = 0; i < m.segment_count && i < kMaxMotionSegments && !v.failed(); ++i) {
    char name[24];
    std::snprintf(name, sizeof(name), "segments[%d]", i);
    v.nested(name, detail::check_params(m.segments[static_cast<std::size_t>(i)]));
  }
  return check;
}

}  // namespace landguide
