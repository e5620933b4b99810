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

// What a GuidanceConfig and a LawParams share beyond their tables: the exponents' rule, and Algorithm 1's guards
// acting before the solve's refusals.
void check_law_constants(Checker& v, int n, int m, const Limits& limits, const SingularityGuards& guards) {
  v.nested("limits", detail::check_params(limits));
  v.nested("guards", detail::check_params(guards));
  const bool n_ok = n > 0 && n % 2 == 1;
  const bool m_ok = m > n && m % 2 == 1;
  if (!n_ok || !m_ok || gcd(m, n) != 1) {
    v.fail(n_ok ? "m" : "n", "m and n must be odd and co-prime with 0 < n < m, got n=%d, m=%d", n, m);
  }
  if (!(guards.v_p_min_mps < limits.v_p_min)) {
    v.fail("guards.v_p_min_mps",
           "guards.v_p_min_mps must be below limits.v_p_min (M1) so Algorithm 1's guard acts first, got %g >= %g",
           guards.v_p_min_mps, limits.v_p_min);
  }
  if (!(guards.cos_gamma_min < limits.cos_gamma_min)) {
    v.fail("guards.cos_gamma_min",
           "guards.cos_gamma_min must be below limits.cos_gamma_min (M2) so Algorithm 1's guard acts first, "
           "got %g >= %g",
           guards.cos_gamma_min, limits.cos_gamma_min);
  }
}

// A fixed-gain set: positive gains (its table), and the paper's criteria k_b > k_a and k_c > k_a (Section III-D).
ConfigCheck validate_gains(const Gains& g) {
  ConfigCheck check;
  Checker v(check);
  v.params(g);
  if (!(g.k_b > g.k_a)) {
    v.fail("k_b", "k_b must exceed k_a (Section III-D: theta converges only if k_b > k_a), got k_b=%g, k_a=%g", g.k_b,
           g.k_a);
  }
  if (!(g.k_c > g.k_a)) v.fail("k_c", "k_c must exceed k_a (Section III-D: k_c > k_a), got k_c=%g, k_a=%g", g.k_c, g.k_a);
  return check;
}

ConfigCheck validate_multistage(const MultiStageRule& r) {
  ConfigCheck check;
  Checker v(check);
  v.nested("factors", detail::check_params(r.factors));
  v.params(r);
  return check;
}

}  // namespace

ConfigCheck validate_law_params(const LawParams& p) noexcept {
  // One evaluation of the law is defined for any positive gains; Section III-D's k_b > k_a and k_c > k_a are
  // criteria of convergence, checked on a GuidanceConfig.
  ConfigCheck check;
  Checker v(check);
  v.params(p);
  v.nested("gains", detail::check_params(p.gains));
  check_law_constants(v, p.n, p.m, p.limits, p.guards);
  return check;
}

ConfigCheck validate_config(const GuidanceConfig& c) noexcept {
  ConfigCheck check;
  Checker v(check);
  v.params(c, c.scheme == Scheme::OnePhase ? "r_switch_m" : nullptr);  // one phase: no switch
  check_law_constants(v, c.n, c.m, c.limits, c.guards);
  if (c.tuning == Tuning::Fixed) {
    v.nested("gains", validate_gains(c.gains));
    if (c.scheme == Scheme::TwoPhase) v.nested("gains_phase2", validate_gains(c.gains_phase2));
  } else {
    v.nested("multistage", validate_multistage(c.multistage));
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
