#include "landguide/law.hpp"

#include "landguide/guidance.hpp"

#include <Eigen/LU>
#include <cmath>

namespace landguide {

namespace {

constexpr double kTwoPi = 2.0 * kPi;

bool all_finite(const EngagementState& s) noexcept {
  return std::isfinite(s.r_xy) && std::isfinite(s.r_z) && std::isfinite(s.psi) && std::isfinite(s.v_p) &&
         std::isfinite(s.alpha_p) && std::isfinite(s.gamma) && std::isfinite(s.v_t) && std::isfinite(s.alpha_t) &&
         std::isfinite(s.v_t_dot) && std::isfinite(s.alpha_t_dot) && std::isfinite(s.alpha_t_ddot);
}

// 1-norm: largest absolute column sum.
double norm1(const Eigen::Matrix3d& a) noexcept { return a.cwiseAbs().colwise().sum().maxCoeff(); }

// Sines and cosines the law uses, computed once per evaluation (LawBasis; its kin is filled by kinematics_of).
using Trig = LawBasis;

Trig trig_of(const EngagementState& s) noexcept {
  const double heading_p = s.alpha_p - s.psi;
  const double heading_t = s.alpha_t - s.psi;
  Trig t;
  t.ca = std::cos(heading_p);
  t.sa = std::sin(heading_p);
  t.ct = std::cos(heading_t);
  t.st = std::sin(heading_t);
  t.cg = std::cos(s.gamma);
  t.sg = std::sin(s.gamma);
  return t;
}

// check_state without the cos(gamma) guard, which evaluate_law checks on the cosine it computes anyway.
Result check_domain(const EngagementState& s, const SingularityGuards& guards) noexcept {
  if (!all_finite(s)) return Result::ErrorNonFiniteInput;
  if (s.r_xy < 0.0 || s.v_p < 0.0 || s.v_t < 0.0 || std::abs(s.gamma) > kPi / 2) return Result::ErrorInvalidState;
  if (s.r_xy < guards.r_xy_min_m) return Result::ErrorRangeTooSmall;
  if (s.v_p < guards.v_p_min_mps) return Result::ErrorSpeedTooSmall;
  return Result::Ok;
}

Kinematics kinematics_of(const EngagementState& s, const Trig& t) noexcept;
void algorithm1_of(const EngagementState& s, const Trig& t, const Limits& limits, Eigen::Vector3d& u,
                   std::uint32_t& flags) noexcept;
Eigen::Vector3d sliding_of(const EngagementState& s, const Kinematics& k, const LawParams& p, double tan_td) noexcept;
void matrices_of(const EngagementState& s, const Trig& t, const Kinematics& k, const LawParams& p, double tan_td,
                 const Eigen::Vector3d& sv, Eigen::Matrix3d& a, Eigen::Vector3d& b) noexcept;
Result evaluate_law_into(const EngagementState& s, const LawParams& p, double tan_td, const LawBasis& basis,
                         LawOutput& out) noexcept;

}  // namespace

double wrap_angle(double angle_rad) noexcept {
  // (-pi, pi]. Within one turn of the interval a single exact subtraction (Sterbenz) does it; beyond,
  // std::remainder is exact and lands in [-pi, pi] for any finite angle. -pi becomes +pi.
  double wrapped = angle_rad;
  if (wrapped > kPi && wrapped <= 3.0 * kPi) {
    wrapped -= kTwoPi;
  } else if (wrapped <= -kPi && wrapped > -3.0 * kPi) {
    wrapped += kTwoPi;
  } else if (!(wrapped > -kPi && wrapped <= kPi)) {
    wrapped = std::remainder(wrapped, kTwoPi);
  }
  return wrapped <= -kPi ? kPi : wrapped;
}

double odd_power(double s, int n, int m) noexcept {
  const double magnitude = std::pow(std::abs(s), static_cast<double>(n) / static_cast<double>(m));
  return s < 0.0 ? -magnitude : magnitude;
}

Kinematics kinematics(const EngagementState& s) noexcept { return kinematics_of(s, trig_of(s)); }

Eigen::Vector3d sliding_variables(const EngagementState& s, const Kinematics& k, const LawParams& p) noexcept {
  return sliding_of(s, k, p, std::tan(p.theta_des));
}

Eigen::Vector3d sliding_variables(const EngagementState& s, const Kinematics& k, const LawParams& p,
                                  double tan_theta_des) noexcept {
  return sliding_of(s, k, p, tan_theta_des);
}

Result law_basis(const EngagementState& s, const SingularityGuards& guards, LawBasis& basis) noexcept {
  basis = LawBasis{};
  const Result checked = check_domain(s, guards);
  if (checked != Result::Ok) return checked;
  const Trig t = trig_of(s);
  if (t.cg < guards.cos_gamma_min) return Result::ErrorFlightPathVertical;
  basis = t;
  basis.kin = kinematics_of(s, t);
  return Result::Ok;
}

void matrices(const EngagementState& s, const Kinematics& k, const LawParams& p, const Eigen::Vector3d& sv,
              Eigen::Matrix3d& a, Eigen::Vector3d& b) noexcept {
  matrices_of(s, trig_of(s), k, p, std::tan(p.theta_des), sv, a, b);
}

Result check_state(const EngagementState& s, const SingularityGuards& guards) noexcept {
  const Result domain = check_domain(s, guards);
  if (domain != Result::Ok) return domain;
  return std::cos(s.gamma) < guards.cos_gamma_min ? Result::ErrorFlightPathVertical : Result::Ok;
}

Result solve_command(const Eigen::Matrix3d& a, const Eigen::Vector3d& b, double rcond_min,
                     Eigen::Vector3d& u) noexcept {
  u.setZero();
  const Eigen::Matrix3d a_inv = a.inverse();  // fixed-size 3x3: cofactors, no allocation
  if (!a_inv.allFinite()) return Result::ErrorIllConditioned;
  const double rcond = 1.0 / (norm1(a) * norm1(a_inv));
  if (!(rcond >= rcond_min)) return Result::ErrorIllConditioned;
  const Eigen::Vector3d x = a_inv * b;  // Eq. (input): U = A^-1 B
  if (!x.allFinite()) return Result::ErrorNonFiniteCommand;
  u = x;
  return Result::Ok;
}

void apply_algorithm1(const EngagementState& s, const Limits& limits, Eigen::Vector3d& u,
                      std::uint32_t& flags) noexcept {
  algorithm1_of(s, trig_of(s), limits, u, flags);
}

Result evaluate_law(const EngagementState& s, const LawParams& p, LawOutput& out) noexcept {
  if (validate_law_params(p).code != Result::Ok) {  // the field: validate_law_params
    out = LawOutput{};
    return out.status = Result::ErrorInvalidConfig;
  }
  LawBasis basis;
  const Result checked = law_basis(s, p.guards, basis);
  if (checked != Result::Ok) {
    out = LawOutput{};
    return out.status = checked;
  }
  return out.status = evaluate_law_into(s, p, std::tan(p.theta_des), basis, out);
}

Result evaluate_law(const EngagementState& s, const LawParams& p, double tan_theta_des, const LawBasis& basis,
                    LawOutput& out) noexcept {
  return out.status = evaluate_law_into(s, p, tan_theta_des, basis, out);
}

namespace {

Kinematics kinematics_of(const EngagementState& s, const Trig& t) noexcept {
  Kinematics k;
  k.r_xy_dot = s.v_t * t.ct - s.v_p * t.cg * t.ca;           // Eq. (Rxydot)
  k.r_z_dot = -s.v_p * t.sg;                                  // Eq. (Rzdot)
  k.psi_dot = (s.v_t * t.st - s.v_p * t.cg * t.sa) / s.r_xy;  // Eq. (psidot)
  k.theta = std::atan2(-s.r_z, s.r_xy);                       // theta = atan(-R_z / R_xy)
  k.r = std::hypot(s.r_xy, s.r_z);                            // R
  return k;
}

Eigen::Vector3d sliding_of(const EngagementState& s, const Kinematics& k, const LawParams& p, double tan_td) noexcept {
  const Gains& g = p.gains;
  Eigen::Vector3d sv;
  sv(0) = k.r_xy_dot + g.k_a * s.r_xy;                                         // S1
  sv(1) = k.r_z_dot + tan_td * k.r_xy_dot + g.k_b * (s.r_z + tan_td * s.r_xy);  // S2
  if (p.surface == Surface::Phase1) {
    sv(2) = k.psi_dot + g.k_c * wrap_angle(s.psi - p.xi);  // S3 of Eq. (Sdefn2i)
  } else {
    sv(2) = (k.psi_dot - s.alpha_t_dot) + g.k_c * wrap_angle(s.psi - (s.alpha_t + p.zeta_des));  // Eqs. (Sdefn), (Sdefn2ii)
  }
  return sv;
}

void matrices_of(const EngagementState& s, const Trig& t, const Kinematics& k, const LawParams& p, double tan_td,
                 const Eigen::Vector3d& sv, Eigen::Matrix3d& a, Eigen::Vector3d& b) noexcept {
  const Gains& g = p.gains;
  const double vp = s.v_p;

  // Eq. (matrixformAp); A = L A_p with L unit lower-triangular (Eq. matrixformA).
  const double ap10 = -t.cg * t.ca, ap11 = vp * t.sa * t.cg, ap12 = vp * t.ca * t.sg;
  const double ap20 = -t.sg, ap22 = -vp * t.cg;
  a << ap10, ap11, ap12,                                      //
      tan_td * ap10 + ap20, tan_td * ap11, tan_td * ap12 + ap22,  //
      -t.sa * t.cg, -vp * t.ca * t.cg, vp * t.sa * t.sg;

  // Eq. (matrixformB). `drift` is the part of R_xy_ddot free of U, moved to the right side.
  const double los_rate_diff = s.alpha_t_dot - k.psi_dot;
  const double drift = vp * t.sa * t.cg * k.psi_dot - s.v_t_dot * t.ct + s.v_t * t.st * los_rate_diff;
  b(0) = -g.k_1 * odd_power(sv(0), p.n, p.m) + drift - g.k_a * k.r_xy_dot;
  b(1) = tan_td * (drift - g.k_b * k.r_xy_dot) - g.k_2 * odd_power(sv(1), p.n, p.m) + g.k_b * vp * t.sg;
  // Phase 1 (NOTES): S3 does not track alpha_t, so its alpha_t_dot and alpha_t_ddot leave k_c R_xy (...) and
  // the alpha_t_ddot R_xy term; the alpha_t_dot from differentiating R_xy psi_dot (the target's motion) stays.
  const bool phase1 = p.surface == Surface::Phase1;
  const double tracked_rate = phase1 ? 0.0 : s.alpha_t_dot;
  const double tracked_accel = phase1 ? 0.0 : s.alpha_t_ddot;
  b(2) = -s.r_xy * g.k_3 * odd_power(sv(2), p.n, p.m) - g.k_c * s.r_xy * (k.psi_dot - tracked_rate) +
         tracked_accel * s.r_xy + k.r_xy_dot * k.psi_dot - vp * t.ca * t.cg * k.psi_dot -
         s.v_t * t.ct * los_rate_diff - s.v_t_dot * t.st;
}

void algorithm1_of(const EngagementState& s, const Trig& t, const Limits& limits, Eigen::Vector3d& u,
                   std::uint32_t& flags) noexcept {
  // Ours, not the paper's: at or below M1, still asked to slow, and heading away from the LOS -> turn toward it.
  if (limits.turn_around && s.v_p <= limits.v_p_min && u(0) < 0.0 && t.ca < 0.0) {
    u(1) = wrap_angle(s.psi - s.alpha_p) >= 0.0 ? limits.alpha_p_dot_max : -limits.alpha_p_dot_max;
    flags |= kFlagTurnAround;
  }
  if (s.v_p < limits.v_p_min && u(0) < 0.0) {  // M1 guard
    u(0) = 0.0;
    flags |= kFlagGuardSpeed;
  }
  if (t.cg < limits.cos_gamma_min && u(2) * s.gamma > 0.0) {  // M2 guard
    u(2) = 0.0;
    flags |= kFlagGuardFlightPath;
  }
  // Symmetric clamps to [-N_i, N_i] (NOTES: the printed max() is a misprint).
  const double bound[3] = {limits.v_p_dot_max, limits.alpha_p_dot_max, limits.gamma_dot_max};
  const std::uint32_t bit[3] = {kFlagClampVpDot, kFlagClampAlphaPDot, kFlagClampGammaDot};
  for (int i = 0; i < 3; ++i) {
    if (u(i) > bound[i]) {
      u(i) = bound[i];
      flags |= bit[i];
    } else if (u(i) < -bound[i]) {
      u(i) = -bound[i];
      flags |= bit[i];
    }
  }
}

Result evaluate_law_into(const EngagementState& s, const LawParams& p, double tan_td, const LawBasis& basis,
                         LawOutput& out) noexcept {
  out.u.setZero();
  out.u_raw.setZero();
  out.flags = 0;
  const Trig& t = basis;
  out.kin = basis.kin;
  out.sliding = sliding_of(s, out.kin, p, tan_td);
  Eigen::Matrix3d a;
  Eigen::Vector3d b;
  matrices_of(s, t, out.kin, p, tan_td, out.sliding, a, b);
  Eigen::Vector3d u;
  const Result solved = solve_command(a, b, p.guards.rcond_min, u);
  if (solved != Result::Ok) {
    // Overflowing inputs can make S or the kinematics non-finite too: report none of it.
    if (!out.sliding.allFinite()) out.sliding.setZero();
    if (!std::isfinite(out.kin.r_xy_dot + out.kin.r_z_dot + out.kin.psi_dot + out.kin.theta + out.kin.r)) {
      out.kin = Kinematics{};
    }
    return solved;
  }
  out.u_raw = u;
  algorithm1_of(s, t, p.limits, u, out.flags);
  out.u = u;
  return Result::Ok;
}

}  // namespace

}  // namespace landguide
