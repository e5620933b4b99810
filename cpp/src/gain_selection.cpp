#include "landguide/gain_selection.hpp"

#include <algorithm>
#include <cmath>

namespace landguide {

namespace {
double reaching_exponent(int n, int m) noexcept { return static_cast<double>(m - n) / static_cast<double>(m); }
}  // namespace

double reaching_time(double s0, double k, int n, int m) noexcept {
  // Eq. (tsliding): t = m/(m-n) |S0|^((m-n)/m) / k
  const double q = reaching_exponent(n, m);
  return std::pow(std::abs(s0), q) / (q * k);
}

double reaching_gain(double s0, double time_s, int n, int m) noexcept {
  const double q = reaching_exponent(n, m);
  return std::pow(std::abs(s0), q) / (q * time_s);
}

double range_time_lower_bound(double r_xy0_m, double r_xy_dot0_mps, double k_a) noexcept {
  return r_xy0_m / (std::abs(r_xy_dot0_mps) + k_a * r_xy0_m);  // Eq. (tR1)
}

double k1_sufficient(double s1_0, double r_xy0_m, double r_xy_dot0_mps, double k_a, int n, int m) noexcept {
  // k_1 >= m/(m-n) S10^((m-n)/m) (|R_xy_dot0| + k_a R_xy0) / R_xy0: t_reach1 <= t_R1
  return reaching_gain(s1_0, range_time_lower_bound(r_xy0_m, r_xy_dot0_mps, k_a), n, m);
}

double k_equal_time(double k1, double s1_0, double si_0, int n, int m) noexcept {
  return k1 * std::pow(std::abs(si_0) / std::abs(s1_0), reaching_exponent(n, m));
}

Gains select_gains(const EngagementState& state0, const LawParams& params, const GainFactors& factors,
                   double r_xy_floor_m) noexcept {
  return select_gains(state0, params, factors, r_xy_floor_m, kinematics(state0), std::tan(params.theta_des));
}

Gains select_gains(const EngagementState& state0, const LawParams& params, const GainFactors& factors,
                   double r_xy_floor_m, const Kinematics& kin, double tan_theta_des) noexcept {
  Gains g;
  g.k_a = factors.c / std::max(state0.r_xy, r_xy_floor_m);
  g.k_b = factors.kb_over_ka * g.k_a;
  g.k_c = factors.kc_over_ka * g.k_a;
  LawParams p = params;
  p.gains = g;  // S does not depend on k_1..k_3
  const Eigen::Vector3d s0 = sliding_variables(state0, kin, p, tan_theta_des);
  // Same reaching time for all three (equal convergence), no later than t_R1 (sufficient condition on k_1);
  // written per component so that S10 = 0 divides nothing.
  const double t_r1 = range_time_lower_bound(state0.r_xy, kin.r_xy_dot, g.k_a);
  g.k_1 = std::max(factors.k1_margin * reaching_gain(s0(0), t_r1, params.n, params.m), factors.k_min);
  g.k_2 = std::max(factors.k1_margin * reaching_gain(s0(1), t_r1, params.n, params.m), factors.k_min);
  g.k_3 = std::max(factors.k1_margin * reaching_gain(s0(2), t_r1, params.n, params.m), factors.k_min);
  return g;
}

}  // namespace landguide
