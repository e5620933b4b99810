// validate_config: every rule, the dotted field it names, and what a Guidance built from a bad config does.
#include <gtest/gtest.h>

#include <cstring>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "landguide/landguide.hpp"
#include "test_support.hpp"

namespace lg = landguide;
using lg::GuidanceConfig;
using lg::kPi;
using lg::Result;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct BadCase {
  std::string field;                           // expected ConfigCheck::field
  GuidanceConfig base;                         // a valid config
  std::function<void(GuidanceConfig&)> spoil;  // makes exactly that field bad
};

GuidanceConfig multistage() { return GuidanceConfig{}; }  // the default: two-phase, multi-stage
GuidanceConfig fixed_two_phase() { return lgtest::fixed_config(lg::Scheme::TwoPhase); }

// Adds one case per bad value of a double field.
void add(std::vector<BadCase>& cases, const std::string& field, GuidanceConfig (*base)(),
         double GuidanceConfig::*member, std::initializer_list<double> bad) {
  for (double v : bad) cases.push_back({field, base(), [member, v](GuidanceConfig& c) { c.*member = v; }});
}

std::vector<BadCase> bad_cases() {
  std::vector<BadCase> cases;
  auto push = [&](const std::string& field, GuidanceConfig base, std::function<void(GuidanceConfig&)> spoil) {
    cases.push_back({field, base, std::move(spoil)});
  };
  push("scheme", multistage(), [](GuidanceConfig& c) { c.scheme = static_cast<lg::Scheme>(7); });
  push("tuning", multistage(), [](GuidanceConfig& c) { c.tuning = static_cast<lg::Tuning>(-1); });
  // n, m odd and co-prime with 0 < n < m (Eq. Sdotdefn).
  for (int n : {0, -1, 2, 4}) push("n", multistage(), [n](GuidanceConfig& c) { c.n = n; });
  for (int m : {4, 3, 1, 9}) push("m", multistage(), [m](GuidanceConfig& c) { c.m = m; });  // n = 3
  add(cases, "theta_des", multistage, &GuidanceConfig::theta_des, {0.0, -0.1, kPi / 2, 2.0, kNaN, kInf});
  add(cases, "zeta_des", multistage, &GuidanceConfig::zeta_des, {kNaN, kInf, -kInf});
  add(cases, "xi", multistage, &GuidanceConfig::xi, {kNaN, kInf});
  add(cases, "r_switch_m", multistage, &GuidanceConfig::r_switch_m, {0.0, -1.0, kNaN, kInf});

  // Fixed gains: each positive and finite, k_b > k_a, k_c > k_a (Section III-D); phase-2 set when two-phase.
  const char* names[6] = {"k_a", "k_b", "k_c", "k_1", "k_2", "k_3"};
  double lg::Gains::*members[6] = {&lg::Gains::k_a, &lg::Gains::k_b, &lg::Gains::k_c,
                                   &lg::Gains::k_1, &lg::Gains::k_2, &lg::Gains::k_3};
  for (int set = 0; set < 2; ++set) {
    lg::Gains GuidanceConfig::*gains = set == 0 ? &GuidanceConfig::gains : &GuidanceConfig::gains_phase2;
    const std::string prefix = set == 0 ? "gains." : "gains_phase2.";
    for (int i = 0; i < 6; ++i) {
      for (double v : {0.0, -0.1, kNaN, kInf}) {
        push(prefix + names[i], fixed_two_phase(), [=](GuidanceConfig& c) { c.*gains.*members[i] = v; });
      }
    }
    push(prefix + "k_b", fixed_two_phase(), [=](GuidanceConfig& c) { (c.*gains).k_b = (c.*gains).k_a; });
    push(prefix + "k_c", fixed_two_phase(), [=](GuidanceConfig& c) { (c.*gains).k_c = 0.5 * (c.*gains).k_a; });
  }

  // The multi-stage rule.
  auto rule = [&](const std::string& field, std::function<void(lg::MultiStageRule&)> spoil) {
    push(field, multistage(), [spoil](GuidanceConfig& c) { spoil(c.multistage); });
  };
  for (double v : {0.0, -1.0, kNaN}) rule("multistage.factors.c", [v](lg::MultiStageRule& r) { r.factors.c = v; });
  for (double v : {1.0, 0.5, kInf}) {
    rule("multistage.factors.kb_over_ka", [v](lg::MultiStageRule& r) { r.factors.kb_over_ka = v; });
    rule("multistage.factors.kc_over_ka", [v](lg::MultiStageRule& r) { r.factors.kc_over_ka = v; });
    rule("multistage.final_kb_over_ka", [v](lg::MultiStageRule& r) { r.final_kb_over_ka = v; });
    rule("multistage.final_kc_over_ka", [v](lg::MultiStageRule& r) { r.final_kc_over_ka = v; });
  }
  for (double v : {0.0, -1.0, kInf}) {
    rule("multistage.factors.k1_margin", [v](lg::MultiStageRule& r) { r.factors.k1_margin = v; });
    rule("multistage.factors.k_min", [v](lg::MultiStageRule& r) { r.factors.k_min = v; });
    rule("multistage.stage_regrow_m", [v](lg::MultiStageRule& r) { r.stage_regrow_m = v; });
  }
  for (double v : {0.0, 1.0, 1.5, kNaN}) {
    rule("multistage.stage_shrink_ratio", [v](lg::MultiStageRule& r) { r.stage_shrink_ratio = v; });
  }
  for (double v : {-0.1, kNaN, kInf}) rule("multistage.r_xy_floor_m", [v](lg::MultiStageRule& r) { r.r_xy_floor_m = v; });

  // Algorithm 1's limits and the singularity guards.
  auto limits = [&](const std::string& field, std::function<void(lg::Limits&)> spoil) {
    push(field, multistage(), [spoil](GuidanceConfig& c) { spoil(c.limits); });
  };
  for (double v : {0.0, -1.0, kNaN}) {
    limits("limits.v_p_dot_max", [v](lg::Limits& l) { l.v_p_dot_max = v; });
    limits("limits.alpha_p_dot_max", [v](lg::Limits& l) { l.alpha_p_dot_max = v; });
    limits("limits.gamma_dot_max", [v](lg::Limits& l) { l.gamma_dot_max = v; });
    limits("limits.v_p_min", [v](lg::Limits& l) { l.v_p_min = v; });
  }
  for (double v : {0.0, 1.0, kNaN}) limits("limits.cos_gamma_min", [v](lg::Limits& l) { l.cos_gamma_min = v; });
  auto guards = [&](const std::string& field, std::function<void(lg::SingularityGuards&)> spoil) {
    push(field, multistage(), [spoil](GuidanceConfig& c) { spoil(c.guards); });
  };
  for (double v : {0.0, -1.0, kInf}) {
    guards("guards.r_xy_min_m", [v](lg::SingularityGuards& g) { g.r_xy_min_m = v; });
    guards("guards.v_p_min_mps", [v](lg::SingularityGuards& g) { g.v_p_min_mps = v; });
  }
  for (double v : {0.0, 1.0, kNaN}) {
    guards("guards.cos_gamma_min", [v](lg::SingularityGuards& g) { g.cos_gamma_min = v; });
    guards("guards.rcond_min", [v](lg::SingularityGuards& g) { g.rcond_min = v; });
  }
  // The guards must sit below Algorithm 1's M1 and M2 so that the algorithm acts first.
  guards("guards.v_p_min_mps", [](lg::SingularityGuards& g) { g.v_p_min_mps = 0.1; });  // == M1
  guards("guards.cos_gamma_min", [](lg::SingularityGuards& g) { g.cos_gamma_min = 0.2; });  // > M2
  push("guards.cos_gamma_min", multistage(), [](GuidanceConfig& c) { c.limits.cos_gamma_min = 1e-7; });
  return cases;
}

}  // namespace

TEST(ValidateConfig, DefaultAndFixedConfigsAreValid) {
  for (const GuidanceConfig& c : {multistage(), fixed_two_phase(), lgtest::fixed_config(lg::Scheme::OnePhase)}) {
    const lg::ConfigCheck check = lg::validate_config(c);
    EXPECT_EQ(check.code, Result::Ok) << check.field << ": " << check.message;
    EXPECT_STREQ(check.field, "");
    EXPECT_TRUE(lg::Guidance(c).ok());
  }
}

TEST(ValidateConfig, EachBadFieldIsNamed) {
  const std::vector<BadCase> cases = bad_cases();
  const lg::EngagementState state = lgtest::approach_state(20.0);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const BadCase& bc = cases[i];
    SCOPED_TRACE("case " + std::to_string(i) + ", field " + bc.field);
    ASSERT_EQ(lg::validate_config(bc.base).code, Result::Ok);
    GuidanceConfig c = bc.base;
    bc.spoil(c);
    const lg::ConfigCheck check = lg::validate_config(c);
    EXPECT_EQ(check.code, Result::ErrorInvalidConfig);
    ASSERT_NE(check.field, nullptr);
    EXPECT_EQ(std::string(check.field), bc.field);
    const std::string message(check.message);  // fits the buffer, NUL-terminated
    EXPECT_LT(std::strlen(check.message), sizeof(check.message));
    EXPECT_NE(message.find(bc.field), std::string::npos) << message;

    // A Guidance built from it refuses every step with the safe command.
    lg::Guidance g(c);
    EXPECT_FALSE(g.ok());
    EXPECT_EQ(g.config_check().code, Result::ErrorInvalidConfig);
    lg::Command out;
    EXPECT_EQ(g.step(state, out), Result::ErrorInvalidConfig);
    EXPECT_EQ(out.status, Result::ErrorInvalidConfig);
    EXPECT_TRUE(lgtest::is_zero_command(out));
    EXPECT_EQ(out.flags, 0u);
  }
}

TEST(ValidateConfig, FieldsOutsideTheSchemeAndTuningAreIgnored) {
  GuidanceConfig c = lgtest::fixed_config(lg::Scheme::OnePhase);
  c.gains_phase2 = lg::Gains{};  // one-phase: no phase 2
  c.r_switch_m = 0.0;            // one-phase: no switch
  c.multistage.factors.c = 0.0;  // fixed gains: no rule
  EXPECT_EQ(lg::validate_config(c).code, Result::Ok);
  GuidanceConfig m = multistage();
  m.gains = lg::Gains{};  // multi-stage: the given gains are unused
  m.multistage.r_xy_floor_m = 0.0;  // the rule as printed
  EXPECT_EQ(lg::validate_config(m).code, Result::Ok);
}

TEST(ValidateConfig, NamesTheFirstBadField) {
  GuidanceConfig c = multistage();
  c.theta_des = 0.0;
  c.limits.v_p_dot_max = -1.0;
  EXPECT_STREQ(lg::validate_config(c).field, "theta_des");
}

// Issue 11, row 6: LawParams are validated as a GuidanceConfig is, and evaluate_law refuses bad ones (before, NaN
// limits gave Ok and a NaN command, inf limits Ok with alpha_p_dot = inf, negative limits an inverted clamp).
TEST(ValidateLawParams, EachBadFieldIsNamedAndEvaluateLawRefusesIt) {
  const lg::LawParams good = [] {
    lg::LawParams p;
    p.gains = lg::Gains{0.015, 0.045, 0.03, 0.0914, 0.1297, 0.0169};
    return p;
  }();
  ASSERT_EQ(lg::validate_law_params(good).code, Result::Ok);
  const lg::EngagementState s{30.0, -20.0, 0.3, 0.05, 3.0, 0.1, 3.0, 0.5, 0.1, 0.01, 0.001};  // slow, turned away
  lg::LawOutput ok_out;
  ASSERT_EQ(lg::evaluate_law(s, good, ok_out), Result::Ok);

  struct Case {
    const char* field;
    std::function<void(lg::LawParams&)> spoil;
  };
  const std::vector<Case> cases = {
      {"surface", [](lg::LawParams& p) { p.surface = static_cast<lg::Surface>(7); }},
      {"gains.k_a", [](lg::LawParams& p) { p.gains.k_a = kNaN; }},
      {"gains.k_3", [](lg::LawParams& p) { p.gains.k_3 = -1.0; }},
      {"n", [](lg::LawParams& p) { p.n = 2; }},
      {"m", [](lg::LawParams& p) { p.m = 3; p.n = 5; }},
      {"theta_des", [](lg::LawParams& p) { p.theta_des = kPi; }},
      {"zeta_des", [](lg::LawParams& p) { p.zeta_des = kInf; }},
      {"xi", [](lg::LawParams& p) { p.xi = kNaN; }},
      {"limits.v_p_dot_max", [](lg::LawParams& p) { p.limits.v_p_dot_max = kNaN; }},
      {"limits.alpha_p_dot_max", [](lg::LawParams& p) { p.limits.alpha_p_dot_max = kInf; }},
      {"limits.gamma_dot_max", [](lg::LawParams& p) { p.limits.gamma_dot_max = -0.5; }},
      {"limits.v_p_min", [](lg::LawParams& p) { p.limits.v_p_min = 0.0; }},
      {"limits.cos_gamma_min", [](lg::LawParams& p) { p.limits.cos_gamma_min = 1.5; }},
      {"guards.r_xy_min_m", [](lg::LawParams& p) { p.guards.r_xy_min_m = kNaN; }},
      {"guards.rcond_min", [](lg::LawParams& p) { p.guards.rcond_min = 0.0; }},
      {"guards.v_p_min_mps", [](lg::LawParams& p) { p.guards.v_p_min_mps = 2.0 * p.limits.v_p_min; }},
  };
  for (const Case& c : cases) {
    lg::LawParams p = good;
    c.spoil(p);
    const lg::ConfigCheck check = lg::validate_law_params(p);
    EXPECT_EQ(check.code, Result::ErrorInvalidConfig) << c.field;
    EXPECT_STREQ(check.field, c.field);
    EXPECT_NE(std::strstr(check.message, c.field), nullptr) << check.message;
    lg::LawOutput out;
    out.u = Eigen::Vector3d::Constant(7.0);
    EXPECT_EQ(lg::evaluate_law(s, p, out), Result::ErrorInvalidConfig) << c.field;
    EXPECT_EQ(out.status, Result::ErrorInvalidConfig);
    EXPECT_TRUE(out.u.isZero() && out.u_raw.isZero()) << c.field;
  }
}
