// The stateful guidance: phase switching (Section V), multi-stage re-tuning (Section VI) and its final stage,
// fixed tuning, reset(), and what an error does to the state machine.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <iterator>
#include <string>
#include <utility>

#include "landguide/landguide.hpp"
#include "test_support.hpp"

namespace lg = landguide;
using lg::Result;

namespace {

lg::Command step_ok(lg::Guidance& g, double r_xy) {
  lg::Command out;
  const Result r = g.step(lgtest::approach_state(r_xy), out);
  EXPECT_EQ(r, Result::Ok) << "r_xy = " << r_xy << ": " << lg::result_name(r);
  return out;
}

bool has(const lg::Command& c, std::uint32_t flag) { return (c.flags & flag) != 0; }

void expect_gains_eq(const lg::Gains& got, const lg::Gains& want) {
  EXPECT_EQ(got.k_a, want.k_a);
  EXPECT_EQ(got.k_b, want.k_b);
  EXPECT_EQ(got.k_c, want.k_c);
  EXPECT_EQ(got.k_1, want.k_1);
  EXPECT_EQ(got.k_2, want.k_2);
  EXPECT_EQ(got.k_3, want.k_3);
}

// The law parameters the Guidance should use at a phase (surface, angles, exponents, limits of the config).
lg::LawParams params_of(const lg::GuidanceConfig& c, int phase) {
  lg::LawParams p;
  p.surface = phase == 0 ? lg::Surface::OnePhase : (phase == 1 ? lg::Surface::Phase1 : lg::Surface::Phase2);
  p.theta_des = c.theta_des;
  p.zeta_des = c.zeta_des;
  p.xi = c.xi;
  p.n = c.n;
  p.m = c.m;
  p.limits = c.limits;
  p.guards = c.guards;
  return p;
}

// The command equals the law evaluated with the surface of the reported phase and the reported gains.
void expect_law_output(const lg::GuidanceConfig& c, double r_xy, const lg::Command& out) {
  lg::LawParams p = params_of(c, out.phase);
  p.gains = out.gains;
  lg::LawOutput law;
  ASSERT_EQ(lg::evaluate_law(lgtest::approach_state(r_xy), p, law), Result::Ok);
  EXPECT_EQ(out.v_p_dot, law.u(0));
  EXPECT_EQ(out.alpha_p_dot, law.u(1));
  EXPECT_EQ(out.gamma_dot, law.u(2));
  EXPECT_EQ(out.sliding, law.sliding);
  EXPECT_EQ(out.flags & ~(lg::kFlagPhaseSwitched | lg::kFlagStageSwitched), law.flags);
}

lg::GuidanceConfig multistage_config(lg::Scheme scheme) {
  lg::GuidanceConfig c;
  c.scheme = scheme;
  c.tuning = lg::Tuning::MultiStage;
  c.multistage.final_kb_over_ka = 4.0;  // distinct from the ordinary ratios (3, 2)
  c.multistage.final_kc_over_ka = 6.0;
  return c;
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------------
// Phases.

TEST(Phase, OnePhaseReportsPhaseZero) {
  const lg::GuidanceConfig c = lgtest::fixed_config(lg::Scheme::OnePhase);
  lg::Guidance g(c);
  EXPECT_EQ(g.phase(), 0);
  for (double r : {20.0, 7.5, 5.0, 12.0, 1.0}) {
    const lg::Command out = step_ok(g, r);
    EXPECT_EQ(out.phase, 0) << r;
    EXPECT_FALSE(has(out, lg::kFlagPhaseSwitched)) << r;
    expect_law_output(c, r, out);
  }
}

TEST(Phase, TwoPhaseSwitchesOnceAtRSwitchAndNeverBack) {
  const lg::GuidanceConfig c = lgtest::fixed_config(lg::Scheme::TwoPhase);  // r_switch_m = 7.5
  lg::Guidance g(c);
  EXPECT_EQ(g.phase(), 1);  // before the first step
  struct Step {
    double r_xy;
    int phase;
    bool switched;
  };
  const Step steps[] = {{20.0, 1, false}, {10.0, 1, false}, {7.5000001, 1, false}, {7.5, 2, true},
                        {6.0, 2, false},  {12.0, 2, false}, {30.0, 2, false},      {7.0, 2, false}};
  for (const Step& s : steps) {
    const lg::Command out = step_ok(g, s.r_xy);
    EXPECT_EQ(out.phase, s.phase) << s.r_xy;
    EXPECT_EQ(g.phase(), s.phase) << s.r_xy;
    EXPECT_EQ(has(out, lg::kFlagPhaseSwitched), s.switched) << s.r_xy;
    expect_law_output(c, s.r_xy, out);  // Eq. (Sdefn2i) in phase 1, Eq. (Sdefn2ii) in phase 2
  }
}

TEST(Phase, StartingInsideRSwitchIsPhaseTwoWithoutSwitch) {
  for (lg::Tuning tuning : {lg::Tuning::Fixed, lg::Tuning::MultiStage}) {
    lg::GuidanceConfig c = lgtest::fixed_config(lg::Scheme::TwoPhase);
    c.tuning = tuning;
    lg::Guidance g(c);
    const lg::Command out = step_ok(g, 5.0);
    EXPECT_EQ(out.phase, 2);
    EXPECT_EQ(out.stage, 1);
    EXPECT_EQ(out.flags & (lg::kFlagPhaseSwitched | lg::kFlagStageSwitched), 0u);
    EXPECT_FALSE(has(step_ok(g, 4.0), lg::kFlagPhaseSwitched));
  }
}

// ---------------------------------------------------------------------------------------------------------------
// Stages (multi-stage tuning, Section VI, with the re-tuning floor r_xy_floor_m = 3 m and a final stage).

TEST(Stage, NewStageWhenRangeHalvesOrRegrowsAndAFinalStageBelowTheFloor) {
  const lg::GuidanceConfig c = multistage_config(lg::Scheme::OnePhase);
  lg::Guidance g(c);
  EXPECT_EQ(g.stage(), 0);
  struct Step {
    double r_xy;
    int stage;      // expected stage number
    bool fresh;     // a new stage begins on this step
    bool is_final;  // ... and it is the final one
  };
  const Step steps[] = {
      {40.0, 1, true, false},  // first step: stage 1, but no switch flag
      {30.0, 1, false, false}, {20.5, 1, false, false},
      {20.0, 2, true, false},  // <= 0.5 x 40
      {24.9, 2, false, false},
      {25.0, 3, true, false},  // >= 20 + 5
      {12.0, 4, true, false},  // <= 0.5 x 25
      {6.5, 4, false, false},  {5.9, 5, true, false}, {3.2, 5, false, false},
      {2.9, 6, true, true},    // below the floor: the final stage
      {1.0, 6, false, false},  {0.3, 6, false, false},  // no shrink stages in the final stage
      {7.8, 6, false, false},  // < 2.9 + 5
      {8.0, 7, true, false},   // >= 2.9 + 5: regrowth leaves the final stage
      {3.5, 8, true, false},   // <= 0.5 x 8, at or above the floor: ordinary
      {2.0, 9, true, true},
  };
  lg::Gains previous;
  for (std::size_t i = 0; i < std::size(steps); ++i) {
    const Step& s = steps[i];
    SCOPED_TRACE("r_xy = " + std::to_string(s.r_xy));
    const lg::Command out = step_ok(g, s.r_xy);
    EXPECT_EQ(out.stage, s.stage);
    EXPECT_EQ(g.stage(), s.stage);
    EXPECT_EQ(has(out, lg::kFlagStageSwitched), s.fresh && i > 0);
    expect_gains_eq(g.gains(), out.gains);
    if (!s.fresh) {
      expect_gains_eq(out.gains, previous);
    } else {
      EXPECT_EQ(g.stage_start_r_xy_m(), s.r_xy);
      lg::GainFactors f = c.multistage.factors;
      if (s.is_final) {
        f.kb_over_ka = c.multistage.final_kb_over_ka;
        f.kc_over_ka = c.multistage.final_kc_over_ka;
        EXPECT_DOUBLE_EQ(out.gains.k_a, 1.5 / 3.0);  // c / r_xy_floor_m
        EXPECT_DOUBLE_EQ(out.gains.k_b, 4.0 * out.gains.k_a);
        EXPECT_DOUBLE_EQ(out.gains.k_c, 6.0 * out.gains.k_a);
      } else {
        EXPECT_DOUBLE_EQ(out.gains.k_a, 1.5 / s.r_xy);  // c / r_xy0
        EXPECT_DOUBLE_EQ(out.gains.k_b, 3.0 * out.gains.k_a);
        EXPECT_DOUBLE_EQ(out.gains.k_c, 2.0 * out.gains.k_a);
      }
      expect_gains_eq(out.gains, lg::select_gains(lgtest::approach_state(s.r_xy), params_of(c, 0), f,
                                                  c.multistage.r_xy_floor_m));
    }
    expect_law_output(c, s.r_xy, out);
    previous = out.gains;
  }
}

TEST(Stage, FloorZeroIsTheRuleAsPrinted) {
  lg::GuidanceConfig c = multistage_config(lg::Scheme::OnePhase);
  c.multistage.r_xy_floor_m = 0.0;  // re-tune whenever r_xy halves, down to the deck
  lg::Guidance g(c);
  int stage = 0;
  for (double r = 40.0; r > 0.05; r *= 0.5) {
    const lg::Command out = step_ok(g, r);
    EXPECT_EQ(out.stage, ++stage);
    EXPECT_DOUBLE_EQ(out.gains.k_a, 1.5 / r);
    EXPECT_DOUBLE_EQ(out.gains.k_b, 3.0 * out.gains.k_a);  // never the final ratios
  }
}

TEST(Stage, PhaseSwitchStartsAStageWithPhaseTwoGains) {
  const lg::GuidanceConfig c = multistage_config(lg::Scheme::TwoPhase);  // r_switch_m = 7.5
  lg::Guidance g(c);
  lg::Command out = step_ok(g, 20.0);
  EXPECT_EQ(out.stage, 1);
  EXPECT_EQ(out.phase, 1);
  out = step_ok(g, 11.0);
  EXPECT_EQ(out.stage, 1);
  EXPECT_EQ(out.flags & (lg::kFlagPhaseSwitched | lg::kFlagStageSwitched), 0u);
  out = step_ok(g, 7.5);  // not halved from 20, but the phase switches
  EXPECT_EQ(out.phase, 2);
  EXPECT_EQ(out.stage, 2);
  EXPECT_TRUE(has(out, lg::kFlagPhaseSwitched));
  EXPECT_TRUE(has(out, lg::kFlagStageSwitched));
  expect_gains_eq(out.gains, lg::select_gains(lgtest::approach_state(7.5), params_of(c, 2), c.multistage.factors,
                                              c.multistage.r_xy_floor_m));
  out = step_ok(g, 4.0);
  EXPECT_EQ(out.stage, 2);
  EXPECT_EQ(out.flags & (lg::kFlagPhaseSwitched | lg::kFlagStageSwitched), 0u);
  out = step_ok(g, 3.75);  // <= 0.5 x 7.5
  EXPECT_EQ(out.stage, 3);
  EXPECT_EQ(out.flags & (lg::kFlagPhaseSwitched | lg::kFlagStageSwitched), lg::kFlagStageSwitched);
}

// ---------------------------------------------------------------------------------------------------------------
// Fixed tuning: gains, then gains_phase2 after the switch (Tables 1 and 2); stage 1 throughout.

TEST(FixedTuning, GainsThenPhaseTwoGains) {
  const lg::GuidanceConfig c = lgtest::fixed_config(lg::Scheme::TwoPhase);
  lg::Guidance g(c);
  const std::pair<double, int> steps[] = {{60.0, 1}, {20.0, 1}, {8.0, 1}, {7.0, 2}, {3.0, 2}, {10.0, 2}, {0.5, 2}};
  for (const auto& [r, phase] : steps) {
    SCOPED_TRACE("r_xy = " + std::to_string(r));
    const lg::Command out = step_ok(g, r);
    EXPECT_EQ(out.phase, phase);
    EXPECT_EQ(out.stage, 1);
    EXPECT_FALSE(has(out, lg::kFlagStageSwitched));
    expect_gains_eq(out.gains, phase == 1 ? c.gains : c.gains_phase2);
    expect_law_output(c, r, out);
  }
  lg::Guidance one(lgtest::fixed_config(lg::Scheme::OnePhase));
  for (double r : {60.0, 5.0}) expect_gains_eq(step_ok(one, r).gains, c.gains);
}

// ---------------------------------------------------------------------------------------------------------------
// reset() starts a new engagement.

TEST(Reset, RestartsPhaseAndStage) {
  const lg::GuidanceConfig c = multistage_config(lg::Scheme::TwoPhase);
  lg::Guidance g(c);
  for (double r : {40.0, 20.0, 7.0, 2.0}) step_ok(g, r);
  ASSERT_EQ(g.phase(), 2);
  ASSERT_GT(g.stage(), 2);
  g.reset();
  EXPECT_EQ(g.phase(), 1);
  EXPECT_EQ(g.stage(), 0);
  expect_gains_eq(g.gains(), lg::Gains{});
  lg::Guidance fresh(c);
  for (double r : {40.0, 30.0, 7.0}) {
    const lg::Command a = step_ok(g, r), b = step_ok(fresh, r);
    EXPECT_EQ(a.phase, b.phase);
    EXPECT_EQ(a.stage, b.stage);
    EXPECT_EQ(a.flags, b.flags);
    expect_gains_eq(a.gains, b.gains);
    EXPECT_EQ(a.v_p_dot, b.v_p_dot);
    EXPECT_EQ(a.alpha_p_dot, b.alpha_p_dot);
    EXPECT_EQ(a.gamma_dot, b.gamma_dot);
  }
  EXPECT_EQ(g.stage(), 2);  // 40 -> stage 1, 7 -> phase switch -> stage 2
}

// ---------------------------------------------------------------------------------------------------------------
// Errors: the command is exactly zero and neither the phase nor the stage advances.

TEST(GuidanceErrors, SafeCommandAndNoAdvance) {
  struct Bad {
    const char* what;
    void (*spoil)(lg::EngagementState&);
    Result code;
  };
  const Bad bad[] = {
      {"NaN v_p", [](lg::EngagementState& s) { s.v_p = std::numeric_limits<double>::quiet_NaN(); },
       Result::ErrorNonFiniteInput},
      {"v_t < 0", [](lg::EngagementState& s) { s.v_t = -1.0; }, Result::ErrorInvalidState},
      {"r_xy 0", [](lg::EngagementState& s) { s.r_xy = 0.0; }, Result::ErrorRangeTooSmall},
      {"v_p 0", [](lg::EngagementState& s) { s.v_p = 0.0; }, Result::ErrorSpeedTooSmall},
      {"gamma pi/2", [](lg::EngagementState& s) { s.gamma = lg::kPi / 2; }, Result::ErrorFlightPathVertical},
      {"alpha_t_ddot 1.7e308", [](lg::EngagementState& s) { s.alpha_t_ddot = 1.7e308; },
       Result::ErrorNonFiniteCommand},
  };
  for (lg::Scheme scheme : {lg::Scheme::OnePhase, lg::Scheme::TwoPhase}) {
    for (const Bad& b : bad) {
      SCOPED_TRACE(std::string(b.what) + (scheme == lg::Scheme::TwoPhase ? ", two-phase" : ", one-phase"));
      const lg::GuidanceConfig c = multistage_config(scheme);
      lg::Guidance g(c);
      lg::Command first = step_ok(g, 20.0);
      const int phase = g.phase(), stage = g.stage();
      // At 5 m a valid state would switch phase and (range quartered) stage.
      lg::EngagementState s = lgtest::approach_state(5.0);
      b.spoil(s);
      lg::Command out;
      out.v_p_dot = 9.0;
      EXPECT_EQ(g.step(s, out), b.code);
      EXPECT_EQ(out.status, b.code);
      EXPECT_TRUE(lgtest::is_zero_command(out));
      EXPECT_EQ(out.flags, 0u);
      EXPECT_EQ(out.phase, phase);
      EXPECT_EQ(out.stage, stage);
      EXPECT_EQ(g.phase(), phase);
      EXPECT_EQ(g.stage(), stage);
      EXPECT_EQ(g.stage_start_r_xy_m(), 20.0);
      expect_gains_eq(g.gains(), first.gains);
      // The next valid step carries the switches the refused one did not make.
      const lg::Command next = step_ok(g, 5.0);
      EXPECT_EQ(next.stage, stage + 1);
      EXPECT_TRUE(has(next, lg::kFlagStageSwitched));
      EXPECT_EQ(has(next, lg::kFlagPhaseSwitched), scheme == lg::Scheme::TwoPhase);
    }
  }
}

TEST(GuidanceErrors, IllConditionedBeforeTheFirstStepLeavesTheEngagementUnstarted) {
  lg::GuidanceConfig c = multistage_config(lg::Scheme::TwoPhase);
  c.guards.rcond_min = 0.999;  // valid, but refuses every A the law builds
  lg::Guidance g(c);
  lg::Command out;
  EXPECT_EQ(g.step(lgtest::approach_state(5.0), out), Result::ErrorIllConditioned);
  EXPECT_TRUE(lgtest::is_zero_command(out));
  EXPECT_EQ(g.phase(), 1);
  EXPECT_EQ(g.stage(), 0);
  EXPECT_EQ(out.stage, 0);
  expect_gains_eq(g.gains(), lg::Gains{});
}

// set_xi: the phase-1 LOS azimuth the caller sets per step (the bridge: the bearing the touchdown will need) is the
// one the law then uses; a non-finite xi is refused and the old one kept.
TEST(SetXi, PhaseOneUsesTheNewXiAndRefusesNonFinite) {
  lg::GuidanceConfig c;  // two-phase, multi-stage
  lg::Guidance g(c);
  ASSERT_TRUE(g.ok());
  const double r_xy = 40.0;  // beyond r_switch: phase 1
  lg::Command before = step_ok(g, r_xy);
  ASSERT_EQ(before.phase, 1);
  EXPECT_EQ(g.set_xi(0.7), Result::Ok);
  EXPECT_EQ(g.config().xi, 0.7);
  lg::Command after = step_ok(g, r_xy);
  lg::GuidanceConfig with_xi = c;
  with_xi.xi = 0.7;
  expect_law_output(with_xi, r_xy, after);
  EXPECT_NE(after.sliding(2), before.sliding(2));
  EXPECT_EQ(g.set_xi(std::numeric_limits<double>::quiet_NaN()), Result::ErrorNonFiniteInput);
  EXPECT_EQ(g.set_xi(std::numeric_limits<double>::infinity()), Result::ErrorNonFiniteInput);
  EXPECT_EQ(g.config().xi, 0.7);
}

TEST(XiPredictor, OnACircleIsTheHeadingAtThePredictedSwitch) {
  lg::XiPredictorConfig c;
  c.zeta_des = 1.2;
  c.tau_s = 1e-6;  // unsmoothed
  lg::XiPredictor xi(c);
  ASSERT_TRUE(xi.ok());
  const double dt = 1.0 / 60.0, turn = 0.12, closing = 2.5;
  double got = 0.0;
  for (int k = 1; k < 600; ++k) {
    const double t = k * dt, r_xy = 60.0 - closing * t;
    ASSERT_EQ(xi.update(t, lg::wrap_angle(0.3 + turn * t), r_xy, -closing, dt, got), lg::Result::Ok);
    if (t >= 1.2) {
      const double t_go = (r_xy - c.r_switch_m) / closing;
      EXPECT_NEAR(lg::wrap_angle(got - (0.3 + turn * (t + t_go) + c.zeta_des)), 0.0, 1e-9) << t;
    }
  }
  EXPECT_EQ(xi.update(10.0, std::nan(""), 40.0, -2.0, dt, got), lg::Result::ErrorNonFiniteInput);
  c.window_s = 0.0;
  EXPECT_STREQ(lg::validate_xi_predictor_config(c).field, "window_s");
}
