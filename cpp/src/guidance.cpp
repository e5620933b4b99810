#include "landguide/guidance.hpp"

#include <cmath>

#include "config_checker.hpp"

namespace landguide {

namespace {

using detail::Checker;

int gcd(int a, int b) {
  while (b != 0) {
    const int r = a % b;
    a = b;
    b = r;
  }
  return a;
}

constexpr const char* kGainNames[6] = {"gains.k_a", "gains.k_b", "gains.k_c",
                                       "gains.k_1", "gains.k_2", "gains.k_3"};
constexpr const char* kGainPhase2Names[6] = {"gains_phase2.k_a", "gains_phase2.k_b", "gains_phase2.k_c",
                                             "gains_phase2.k_1", "gains_phase2.k_2", "gains_phase2.k_3"};

// What a GuidanceConfig and a LawParams share: the exponents, the approach angles, Algorithm 1's limits and the
// refusal guards.
void check_law_constants(Checker& v, int n, int m, double theta_des, double zeta_des, double xi, const Limits& limits,
                         const SingularityGuards& guards) {
  const bool n_ok = n > 0 && n % 2 == 1;
  const bool m_ok = m > n && m % 2 == 1;
  if (!n_ok || !m_ok || gcd(m, n) != 1) {
    v.fail(n_ok ? "m" : "n", "m and n must be odd and co-prime with 0 < n < m, got n=%d, m=%d", n, m);
  }
  v.open_interval("theta_des", theta_des, 0.0, kPi / 2, "(0, pi/2) rad");
  v.finite("zeta_des", zeta_des);
  v.finite("xi", xi);
  v.positive("limits.v_p_dot_max", limits.v_p_dot_max);
  v.positive("limits.alpha_p_dot_max", limits.alpha_p_dot_max);
  v.positive("limits.gamma_dot_max", limits.gamma_dot_max);
  v.positive("limits.v_p_min", limits.v_p_min);
  v.open_interval("limits.cos_gamma_min", limits.cos_gamma_min, 0.0, 1.0, "(0, 1)");
  v.positive("guards.r_xy_min_m", guards.r_xy_min_m);
  v.positive("guards.v_p_min_mps", guards.v_p_min_mps);
  v.open_interval("guards.cos_gamma_min", guards.cos_gamma_min, 0.0, 1.0, "(0, 1)");
  v.open_interval("guards.rcond_min", guards.rcond_min, 0.0, 1.0, "(0, 1)");
  if (!v.failed() && !(guards.v_p_min_mps < limits.v_p_min)) {
    v.fail("guards.v_p_min_mps",
           "guards.v_p_min_mps must be below limits.v_p_min (M1) so Algorithm 1's guard acts first, got %g >= %g",
           guards.v_p_min_mps, limits.v_p_min);
  }
  if (!v.failed() && !(guards.cos_gamma_min < limits.cos_gamma_min)) {
    v.fail("guards.cos_gamma_min",
           "guards.cos_gamma_min must be below limits.cos_gamma_min (M2) so Algorithm 1's guard acts first, "
           "got %g >= %g",
           guards.cos_gamma_min, limits.cos_gamma_min);
  }
}

}  // namespace

ConfigCheck validate_law_params(const LawParams& p) noexcept {
  ConfigCheck check;
  Checker v(check);
  if (p.surface != Surface::OnePhase && p.surface != Surface::Phase1 && p.surface != Surface::Phase2) {
    v.fail("surface", "surface must be OnePhase (0), Phase1 (1) or Phase2 (2), got %d", static_cast<int>(p.surface));
  }
  // One evaluation of the law is defined for any positive gains; Section III-D's k_b > k_a and k_c > k_a are
  // criteria of convergence, checked on a GuidanceConfig.
  v.positive("gains.k_a", p.gains.k_a);
  v.positive("gains.k_b", p.gains.k_b);
  v.positive("gains.k_c", p.gains.k_c);
  v.positive("gains.k_1", p.gains.k_1);
  v.positive("gains.k_2", p.gains.k_2);
  v.positive("gains.k_3", p.gains.k_3);
  check_law_constants(v, p.n, p.m, p.theta_des, p.zeta_des, p.xi, p.limits, p.guards);
  return check;
}

ConfigCheck validate_config(const GuidanceConfig& c) noexcept {
  ConfigCheck check;
  Checker v(check);

  if (c.scheme != Scheme::OnePhase && c.scheme != Scheme::TwoPhase) {
    v.fail("scheme", "scheme must be OnePhase (0) or TwoPhase (1), got %d", static_cast<int>(c.scheme));
  }
  if (c.tuning != Tuning::Fixed && c.tuning != Tuning::MultiStage) {
    v.fail("tuning", "tuning must be Fixed (0) or MultiStage (1), got %d", static_cast<int>(c.tuning));
  }
  check_law_constants(v, c.n, c.m, c.theta_des, c.zeta_des, c.xi, c.limits, c.guards);
  if (c.scheme == Scheme::TwoPhase) v.positive("r_switch_m", c.r_switch_m);

  if (c.tuning == Tuning::Fixed) {
    v.gains(c.gains, kGainNames);
    if (c.scheme == Scheme::TwoPhase) v.gains(c.gains_phase2, kGainPhase2Names);
  } else {
    const MultiStageRule& r = c.multistage;
    v.positive("multistage.factors.c", r.factors.c);
    v.above_one("multistage.factors.kb_over_ka", r.factors.kb_over_ka);
    v.above_one("multistage.factors.kc_over_ka", r.factors.kc_over_ka);
    v.positive("multistage.factors.k1_margin", r.factors.k1_margin);
    v.positive("multistage.factors.k_min", r.factors.k_min);
    v.open_interval("multistage.stage_shrink_ratio", r.stage_shrink_ratio, 0.0, 1.0, "(0, 1)");
    v.positive("multistage.stage_regrow_m", r.stage_regrow_m);
    if (!(std::isfinite(r.r_xy_floor_m) && r.r_xy_floor_m >= 0.0)) {
      v.fail("multistage.r_xy_floor_m", "multistage.r_xy_floor_m must be finite and >= 0, got %g", r.r_xy_floor_m);
    }
    v.above_one("multistage.final_kb_over_ka", r.final_kb_over_ka);
    v.above_one("multistage.final_kc_over_ka", r.final_kc_over_ka);
  }

  return check;
}

Guidance::Guidance(const GuidanceConfig& config) noexcept : config_(config), check_(validate_config(config)) {
  constexpr Surface kSurfaceOfPhase[3] = {Surface::OnePhase, Surface::Phase1, Surface::Phase2};
  for (int phase = 0; phase < 3; ++phase) {
    LawParams& p = params_[phase];
    p.surface = kSurfaceOfPhase[phase];
    p.theta_des = config_.theta_des;
    p.zeta_des = config_.zeta_des;
    p.xi = config_.xi;
    p.n = config_.n;
    p.m = config_.m;
    p.limits = config_.limits;
    p.guards = config_.guards;
  }
  tan_theta_des_ = std::tan(config_.theta_des);
  reset();
}

Result Guidance::set_xi(double xi_rad) noexcept {
  if (!std::isfinite(xi_rad)) return Result::ErrorNonFiniteInput;
  config_.xi = xi_rad;
  for (LawParams& p : params_) p.xi = xi_rad;
  return Result::Ok;
}

void Guidance::reset() noexcept {
  phase_ = config_.scheme == Scheme::TwoPhase ? 1 : 0;
  stage_ = 0;
  started_ = false;
  final_stage_ = false;
  stage_r0_ = 0.0;
  gains_ = Gains{};
}

Result Guidance::step(const EngagementState& state, Command& out) noexcept {
  out = Command{};
  out.phase = phase_;
  out.stage = stage_;
  out.gains = gains_;
  if (!ok()) return out.status = Result::ErrorInvalidConfig;
  // The state is checked first, and nothing below is committed unless the law succeeds, so an invalid state (for
  // which the tentative phase, stage and gains are meaningless) changes nothing. Its trigonometry and kinematics
  // (the basis) serve a new stage's gain selection and the law alike.
  LawBasis basis;
  const Result checked = law_basis(state, config_.guards, basis);
  if (checked != Result::Ok) return out.status = checked;

  // Phase (one-way): two-phase leaves phase 1 at the first r_xy <= R_switch.
  int phase = phase_;
  bool phase_switched = false;
  if (config_.scheme == Scheme::TwoPhase && phase == 1 && state.r_xy <= config_.r_switch_m) {
    phase = 2;
    phase_switched = started_;
  }
  LawParams params = params_[phase];

  // Stage and gains.
  int stage = stage_;
  bool final_stage = final_stage_;
  double stage_r0 = stage_r0_;
  bool stage_switched = false;
  if (config_.tuning == Tuning::Fixed) {
    stage = 1;
    params.gains = phase == 2 ? config_.gains_phase2 : config_.gains;
  } else {
    const MultiStageRule& rule = config_.multistage;
    const double r = state.r_xy;
    const bool new_stage = !started_ || phase_switched || r >= stage_r0 + rule.stage_regrow_m ||
                           (!final_stage && (r <= rule.stage_shrink_ratio * stage_r0 || r < rule.r_xy_floor_m));
    if (new_stage) {
      final_stage = r < rule.r_xy_floor_m;
      GainFactors factors = rule.factors;
      if (final_stage) {
        factors.kb_over_ka = rule.final_kb_over_ka;
        factors.kc_over_ka = rule.final_kc_over_ka;
      }
      params.gains = select_gains(state, params, factors, rule.r_xy_floor_m, basis.kin, tan_theta_des_);
      stage_r0 = r;
      stage_switched = started_;
      ++stage;
    } else {
      params.gains = gains_;
    }
  }

  LawOutput law;
  const Result result = evaluate_law(state, params, tan_theta_des_, basis, law);
  out.u_raw = law.u_raw;
  out.sliding = law.sliding;
  out.kin = law.kin;
  out.status = result;
  if (result != Result::Ok) return result;  // the safe command; phase and stage do not advance

  phase_ = phase;
  stage_ = stage;
  final_stage_ = final_stage;
  stage_r0_ = stage_r0;
  gains_ = params.gains;
  started_ = true;

  out.v_p_dot = law.u(0);
  out.alpha_p_dot = law.u(1);
  out.gamma_dot = law.u(2);
  out.phase = phase_;
  out.stage = stage_;
  out.gains = gains_;
  out.flags = law.flags | (phase_switched ? kFlagPhaseSwitched : 0u) | (stage_switched ? kFlagStageSwitched : 0u);
  return result;
}

}  // namespace landguide
