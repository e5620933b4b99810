// landguide — the gain-selection criteria of the paper's Section III-D, as functions a user tunes with.
#pragma once

#include "landguide/law.hpp"

namespace landguide {

//! Eq. (tsliding): time for S_i to reach 0 from s0 under S_dot = -k S^(n/m), s.
double reaching_time(double s0, double k, int n, int m) noexcept;

//! Inverse of reaching_time: the gain that brings s0 to 0 in time_s: k = m/(m-n) |s0|^((m-n)/m) / time_s.
double reaching_gain(double s0, double time_s, int n, int m) noexcept;

//! Eq. (tR1): lower bound on the time for r_xy to reach 0, r_xy0 / (|r_xy_dot0| + k_a r_xy0), s.
double range_time_lower_bound(double r_xy0_m, double r_xy_dot0_mps, double k_a) noexcept;

//! The sufficient condition on k_1 (Section III-D): S1 reaches 0 no later than r_xy could.
double k1_sufficient(double s1_0, double r_xy0_m, double r_xy_dot0_mps, double k_a, int n, int m) noexcept;

//! Equal convergence times (Section III-D): k_i = k_1 (|S_i0| / |S_10|)^((m-n)/m).
double k_equal_time(double k1, double s1_0, double si_0, int n, int m) noexcept;

//! Factors of the automatic (multi-stage) gain selection.
#define LANDGUIDE_GAIN_FACTORS_PARAMS(P, S)                                                                    \
  P(double, c, 1.5, "m/s", range::positive(), "k_a = c / max(r_xy0, r_xy_floor_m) (paper: 1.5)")             \
  P(double, kb_over_ka, 3.0, "", range::above(1.0), "k_b = kb_over_ka k_a (paper: 3; Section III-D: k_b > k_a)") \
  P(double, kc_over_ka, 2.0, "", range::above(1.0), "k_c = kc_over_ka k_a (paper: 2; Section III-D: k_c > k_a)") \
  P(double, k1_margin, 1.0, "", range::positive(), "k_1 = k1_margin x the sufficient value")                  \
  P(double, k_min, 0.01, "", range::positive(), "floor of k_1, k_2, k_3 (keeps a correcting gain when S_i0 = 0)")
struct GainFactors {
  LANDGUIDE_DECLARE_PARAMS(LANDGUIDE_GAIN_FACTORS_PARAMS)
};
LANDGUIDE_DECLARE_TABLE(GainFactors, LANDGUIDE_GAIN_FACTORS_PARAMS,
                        "factors of the automatic gain selection (Section III-D)")

//! Gains selected at a stage's start state by Section III-D: k_a = c / max(r_xy0, r_xy_floor_m),
//! k_b, k_c by the ratios, k_1 from the sufficient condition and k_2, k_3 for equal convergence times,
//! computed as k_i = k1_margin m/(m-n) |S_i0|^((m-n)/m) / t_R1, each floored at k_min.
//! Uses params.surface, theta_des, zeta_des, xi, n, m; ignores params.gains.
Gains select_gains(const EngagementState& state0, const LawParams& params, const GainFactors& factors,
                   double r_xy_floor_m) noexcept;

//! select_gains with the state's kinematics and tan(params.theta_des) given (Guidance::step has them already).
Gains select_gains(const EngagementState& state0, const LawParams& params, const GainFactors& factors,
                   double r_xy_floor_m, const Kinematics& kin0, double tan_theta_des) noexcept;

}  // namespace landguide
