#include "landguide/setpoint.hpp"

#include <algorithm>
#include <cmath>

namespace landguide {

VelocitySetpoint integrate_rates(const VelocitySetpoint& sp, const Eigen::Vector3d& u, double dt_s,
                                 const Limits& limits) noexcept {
  if (!(u.allFinite() && std::isfinite(dt_s) && dt_s >= 0.0 && std::isfinite(sp.v_p) && std::isfinite(sp.alpha_p) &&
        std::isfinite(sp.gamma))) {
    return sp;
  }
  const VelocitySetpoint next{sp.v_p + u(0) * dt_s, sp.alpha_p + u(1) * dt_s, sp.gamma + u(2) * dt_s};
  // A dt_s so large that a rate times it overflows (1e308 s) would give inf, and wrapping it NaN.
  if (!(std::isfinite(next.v_p) && std::isfinite(next.alpha_p) && std::isfinite(next.gamma))) return sp;
  return hold_guards(sp, next, limits);
}

VelocitySetpoint hold_guards(const VelocitySetpoint& before, VelocitySetpoint after, const Limits& limits) noexcept {
  after.v_p = std::max(after.v_p, std::min(before.v_p, limits.v_p_min));  // M1 held within the period
  after.alpha_p = wrap_angle(after.alpha_p);
  const double gamma_max = std::max(std::abs(before.gamma), std::acos(limits.cos_gamma_min));  // M2 likewise
  after.gamma = std::clamp(after.gamma, -gamma_max, gamma_max);
  return after;
}

Eigen::Vector3d velocity_ned(const VelocitySetpoint& sp) noexcept {
  const double cg = std::cos(sp.gamma);
  return {sp.v_p * cg * std::cos(sp.alpha_p), sp.v_p * cg * std::sin(sp.alpha_p), -sp.v_p * std::sin(sp.gamma)};
}

Eigen::Vector3d acceleration_ned(const VelocitySetpoint& sp, const Eigen::Vector3d& u) noexcept {
  const double ca = std::cos(sp.alpha_p), sa = std::sin(sp.alpha_p);
  const double cg = std::cos(sp.gamma), sg = std::sin(sp.gamma);
  const double v = sp.v_p;
  // d/dt of velocity_ned: columns d/dv, d/dalpha, d/dgamma times (v_dot, alpha_dot, gamma_dot).
  return {u(0) * cg * ca - u(1) * v * cg * sa - u(2) * v * sg * ca,
          u(0) * cg * sa + u(1) * v * cg * ca - u(2) * v * sg * sa,
          -u(0) * sg - u(2) * v * cg};
}

}  // namespace landguide
