#include "landguide/motion.hpp"

#include <cmath>
#include <cstdio>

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

const char* validate_motion(const TargetMotion& m, char* message, int message_size) noexcept {
  const auto fail = [&](const char* field, const char* what, double value) {
    if (message != nullptr && message_size > 0) {
      std::snprintf(message, static_cast<std::size_t>(message_size), "%s %s, got %g", field, what, value);
    }
    return field;
  };
  if (static_cast<int>(m.kind) < 0 || static_cast<int>(m.kind) > static_cast<int>(MotionKind::Schedule)) {
    return fail("kind", "must be a MotionKind", static_cast<double>(static_cast<int>(m.kind)));
  }
  if (!(std::isfinite(m.speed_mps) && m.speed_mps >= 0.0)) return fail("speed_mps", "must be finite and >= 0", m.speed_mps);
  if (!std::isfinite(m.heading_rad)) return fail("heading_rad", "must be finite", m.heading_rad);
  if (!std::isfinite(m.turn_rate_rads)) return fail("turn_rate_rads", "must be finite", m.turn_rate_rads);
  if (!std::isfinite(m.amplitude_rads)) return fail("amplitude_rads", "must be finite", m.amplitude_rads);
  if (!std::isfinite(m.omega_rads)) return fail("omega_rads", "must be finite", m.omega_rads);
  if (!std::isfinite(m.accel_mps2)) return fail("accel_mps2", "must be finite", m.accel_mps2);
  if (!(m.speed_max_mps > 0.0) || std::isnan(m.speed_max_mps)) {
    return fail("speed_max_mps", "must be positive", m.speed_max_mps);
  }
  if (m.speed_mps > m.speed_max_mps) return fail("speed_mps", "must not exceed speed_max_mps", m.speed_mps);
  if (m.segment_count < 0 || m.segment_count > kMaxMotionSegments) {
    return fail("segment_count", "must be between 0 and 32", static_cast<double>(m.segment_count));
  }
  if (m.kind == MotionKind::Schedule && m.segment_count == 0) {
    return fail("segments", "must hold at least one segment for a schedule", 0.0);
  }
  // A segment's message names its index, segments[i].field; the field returned stays the static name.
  const auto fail_segment = [&](int i, const char* field, const char* name, const char* what, double value) {
    if (message != nullptr && message_size > 0) {
      std::snprintf(message, static_cast<std::size_t>(message_size), "segments[%d].%s %s, got %g", i, name, what,
                    value);
    }
    return field;
  };
  for (int i = 0; i < m.segment_count; ++i) {
    const MotionSegment& seg = m.segments[static_cast<std::size_t>(i)];
    if (!(std::isfinite(seg.duration_s) && seg.duration_s > 0.0)) {
      return fail_segment(i, "segments.duration_s", "duration_s", "must be positive and finite", seg.duration_s);
    }
    if (!std::isfinite(seg.accel_mps2)) {
      return fail_segment(i, "segments.accel_mps2", "accel_mps2", "must be finite", seg.accel_mps2);
    }
    if (!std::isfinite(seg.turn_rate_rads)) {
      return fail_segment(i, "segments.turn_rate_rads", "turn_rate_rads", "must be finite", seg.turn_rate_rads);
    }
  }
  if (message != nullptr && message_size > 0) message[0] = '\0';
  return "";
}

}  // namespace landguide
