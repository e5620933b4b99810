// The landing controller (landing_controller.hpp) in a closed loop with a follower that lags its velocity setpoint
// (a first-order velocity loop with the acceleration fed forward, tau 0.4 s): it lands on a stationary, a straight
// and a turning deck through Approach, FinalApproach, Finish and Done, each transition with its reason; it holds on
// stale fixes and re-engages when they return; it goes around and gives up when told to; it refuses what it may
// not send; bad configs name their field. The autopilot model measured on SITL is test_landing_sim.cpp's.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <set>
#include <vector>

#include "landguide/landguide.hpp"

namespace lg = landguide;

namespace {

struct Transition {
  double t_s;
  lg::LandingState state;
  lg::LandingReason reason;
};

// A deck at speed v and turn rate w from (20, 0) heading North.
struct Deck {
  double v = 0.0, w = 0.0, n = 20.0, e = 0.0, heading = 0.0;
  void advance(double dt) {
    n += v * std::cos(heading) * dt;
    e += v * std::sin(heading) * dt;
    heading += w * dt;
  }
};

struct Flight {
  lg::LandingController controller;
  Deck deck;
  Eigen::Vector3d pos{0.0, 0.0, -15.0}, vel{0.0, 0.0, 0.0};
  std::vector<Transition> transitions;
  double t = 0.0;
  bool fixes = true;  // the deck's fixes are sent (5 Hz)
  double tau_s = 0.4;
  bool frozen = false;  // the UAV does not follow its setpoints
  std::function<void(Flight&, const lg::LandingOutput&)> after_step;  // a test's own hand in the loop
  std::set<lg::LandingReason> seen;

  explicit Flight(const lg::LandingConfig& c) : controller(c) {}

  void fix() {
    lg::TargetFix f;
    f.received_s = t;
    f.north_m = deck.n;
    f.east_m = deck.e;
    f.has_velocity = true;
    f.vel_north_mps = deck.v * std::cos(deck.heading);
    f.vel_east_mps = deck.v * std::sin(deck.heading);
    f.has_heading = deck.v > 0.0;
    f.heading_rad = deck.heading;
    controller.add_fix(f);
  }

  // Flies until Done or Aborted or t_max; returns the final state.
  lg::LandingState fly(double t_max_s, double stop_fixes_at_s = -1.0, double fixes_back_at_s = -1.0) {
    const double dt = 1.0 / 60.0;
    fix();
    lg::UavMeasurement m{t, pos, vel, 0.0};
    EXPECT_EQ(controller.engage(m), lg::Result::Ok);
    lg::LandingOutput out;
    int k = 0;
    while (t < t_max_s) {
      t += dt;
      ++k;
      deck.advance(dt);
      fixes = !(stop_fixes_at_s >= 0 && t > stop_fixes_at_s && (fixes_back_at_s < 0 || t < fixes_back_at_s));
      if (k % 12 == 0 && fixes) fix();
      m = lg::UavMeasurement{t, pos, vel, 0.0};
      EXPECT_EQ(controller.step(m, out), lg::Result::Ok);
      for (int i = 0; i < out.transition_count; ++i) {
        transitions.push_back({t, out.transitions[i].state, out.transitions[i].reason});
        seen.insert(out.transitions[i].reason);
        // every transition enters its reason's state in the table
        EXPECT_EQ(out.transitions[i].state, lg::transition_rule(out.transitions[i].reason).state)
            << lg::transition_rule(out.transitions[i].reason).name;
      }
      if (out.state == lg::LandingState::Done || out.state == lg::LandingState::Aborted) return out.state;
      if (after_step) after_step(*this, out);
      if (frozen) continue;
      Eigen::Vector3d vel_sp = out.vel_ned, acc_sp = out.acc_ned;
      if (out.kind == lg::SetpointKind::Brake) {
        vel_sp = 0.5 * (out.pos_ned - pos);
        acc_sp.setZero();
      }
      EXPECT_NE(out.kind, lg::SetpointKind::None);
      EXPECT_TRUE(out.vel_ned.allFinite() && out.acc_ned.allFinite());
      const Eigen::Vector3d acc = acc_sp + (vel_sp - vel) / tau_s;
      pos += vel * dt + 0.5 * acc * dt * dt;
      vel += acc * dt;
    }
    return controller.state();
  }

  bool went_through(lg::LandingState s, lg::LandingReason r) const {
    for (const Transition& tr : transitions) {
      if (tr.state == s && tr.reason == r) return true;
    }
    return false;
  }
};

lg::LandingConfig paper_like(double zeta_des) {
  lg::LandingConfig c;
  c.guidance.theta_des = lg::kPi / 4;
  c.guidance.zeta_des = zeta_des;
  return c;
}

}  // namespace

struct DeckCase {
  double v, w, zeta_des;
};

class LandingControllerLands : public ::testing::TestWithParam<DeckCase> {};

TEST_P(LandingControllerLands, ThroughEachStateWithItsReason) {
  const DeckCase dc = GetParam();
  Flight f(paper_like(dc.zeta_des));
  f.deck.v = dc.v;
  f.deck.w = dc.w;
  ASSERT_EQ(f.fly(200.0), lg::LandingState::Done);
  EXPECT_TRUE(f.went_through(lg::LandingState::FinalApproach, lg::LandingReason::FinalApproachRange));
  EXPECT_TRUE(f.went_through(lg::LandingState::Finish, lg::LandingReason::TouchdownBox));
  EXPECT_TRUE(f.went_through(lg::LandingState::Done, lg::LandingReason::Contact));
  EXPECT_EQ(f.controller.go_arounds(), 0);
  const lg::TouchdownSummary& s = f.controller.summary();
  ASSERT_TRUE(s.valid);
  EXPECT_LT(s.relative_speed_mps, 0.3);
  EXPECT_LT(std::abs(s.zeta_error_rad), 5.0 * lg::kPi / 180.0);
  EXPECT_LT(std::abs(s.theta_rad - lg::kPi / 4), 5.0 * lg::kPi / 180.0);
  EXPECT_TRUE(s.has_at_1m);
}

INSTANTIATE_TEST_SUITE_P(Decks, LandingControllerLands,
                         ::testing::Values(DeckCase{0.0, 0.0, 0.0}, DeckCase{3.0, 0.0, 0.0},
                                           DeckCase{3.0, 0.0, lg::kPi / 2}, DeckCase{2.0, 0.05, 0.0}));

TEST(LandingController, HoldsOnStaleFixesAndReengagesWhenTheyReturn) {
  Flight f(paper_like(0.0));
  f.deck.v = 2.0;
  ASSERT_EQ(f.fly(200.0, 5.0, 8.0), lg::LandingState::Done);
  EXPECT_TRUE(f.went_through(lg::LandingState::Hold, lg::LandingReason::TargetStale));
  EXPECT_TRUE(f.went_through(lg::LandingState::Approach, lg::LandingReason::TargetBack));
  EXPECT_EQ(f.controller.reseeds(), 1);
}

TEST(LandingController, AbortsWhenTheFixesStayAway) {
  Flight f(paper_like(0.0));
  f.deck.v = 2.0;
  ASSERT_EQ(f.fly(200.0, 5.0), lg::LandingState::Aborted);
  EXPECT_EQ(f.controller.reason(), lg::LandingReason::TargetTimeout);
  ASSERT_GE(f.transitions.size(), 2u);
  // stale at 5 s + stale_target_s 1, aborted target_timeout_s 5 later
  EXPECT_NEAR(f.transitions.back().t_s, 5.0 + 1.0 + 5.0, 0.25);
}

TEST(LandingController, GoesAroundRetriesAndGivesUp) {
  lg::LandingConfig c = paper_like(0.0);
  c.go_around_height_m = 25.0;  // "low" above the whole flight: low and wide at once
  c.retries = 1;
  Flight f(c);
  ASSERT_EQ(f.fly(200.0), lg::LandingState::Aborted);
  EXPECT_EQ(f.controller.reason(), lg::LandingReason::RetriesUsedUp);
  EXPECT_TRUE(f.went_through(lg::LandingState::GoAround, lg::LandingReason::LowAndWide));
  EXPECT_TRUE(f.went_through(lg::LandingState::FinalApproach, lg::LandingReason::Retry));  // on the line
  EXPECT_EQ(f.controller.go_arounds(), 2);
  EXPECT_GE(-f.pos.z(), c.go_around.climb_m - 0.1);  // climbed before giving up
}

TEST(LandingController, ARetryWithoutTheLineFliesTheGuidanceAgain) {
  lg::LandingConfig c = paper_like(0.0);
  c.go_around_height_m = 25.0;
  c.retries = 1;
  c.retry_on_line = false;
  Flight f(c);
  ASSERT_EQ(f.fly(200.0), lg::LandingState::Aborted);
  EXPECT_TRUE(f.went_through(lg::LandingState::Approach, lg::LandingReason::RetryByGuidance));
  EXPECT_FALSE(f.went_through(lg::LandingState::FinalApproach, lg::LandingReason::Retry));
  c.retry_speed_mps = 0.0;
  EXPECT_STREQ(lg::validate_landing_config(c).field, "retry_speed_mps");
}

TEST(LandingController, RefusesWhatItMayNotSendAndAbortsAfterASecond) {
  lg::LandingConfig c = paper_like(0.0);
  c.max_speed_mps = 0.5;  // the engagement's own 1 m/s is out of the envelope
  Flight f(c);
  ASSERT_EQ(f.fly(20.0), lg::LandingState::Aborted);
  EXPECT_EQ(f.controller.reason(), lg::LandingReason::SetpointRefused);
  EXPECT_NEAR(f.transitions.back().t_s, c.refuse_timeout_s, 0.05);
}

TEST(LandingController, NeedsAFixToEngageAndFiniteMeasurements) {
  lg::LandingController lc;
  lg::UavMeasurement m;
  lg::LandingOutput out;
  EXPECT_EQ(lc.step(m, out), lg::Result::ErrorNoMeasurement);
  EXPECT_EQ(lc.engage(m), lg::Result::ErrorNoMeasurement);
  lg::TargetFix fix;
  fix.north_m = 10.0;
  lc.add_fix(fix);
  ASSERT_EQ(lc.engage(m), lg::Result::Ok);
  m.vel_ned.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(lc.step(m, out), lg::Result::ErrorNonFiniteInput);
  EXPECT_EQ(out.kind, lg::SetpointKind::None);
}

TEST(LandingController, ANonFiniteMeasurementIsRefusedByName) {
  // Issue 23, row 7: engage(), resume() and step() refuse each field not finite, and non_finite_field names it
  // (the bindings' ValueError says it); nothing changes (resume() seeded the approach from a NaN position).
  const char* fields[] = {"t_s", "pos_ned", "vel_ned", "age_s"};
  for (int i = 0; i < 4; ++i) {
    for (const double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity()}) {
      lg::UavMeasurement m;
      m.t_s = 0.5;
      double* members[] = {&m.t_s, &m.pos_ned.y(), &m.vel_ned.z(), &m.age_s};
      *members[i] = bad;
      EXPECT_STREQ(lg::non_finite_field(m), fields[i]);
      lg::LandingController lc;
      lg::TargetFix fix;
      fix.north_m = 10.0;
      lc.add_fix(fix);
      EXPECT_EQ(lc.engage(m), lg::Result::ErrorNonFiniteInput) << fields[i];
      EXPECT_EQ(lc.state(), lg::LandingState::Idle);
      ASSERT_EQ(lc.engage(lg::UavMeasurement{}), lg::Result::Ok);
      lg::LandingOutput out;
      EXPECT_EQ(lc.step(m, out), lg::Result::ErrorNonFiniteInput) << fields[i];
      EXPECT_EQ(out.kind, lg::SetpointKind::None);
      EXPECT_EQ(lc.resume(m), lg::Result::ErrorNonFiniteInput) << fields[i];
      EXPECT_EQ(lc.reason(), lg::LandingReason::Engaged);
    }
  }
  EXPECT_EQ(lg::non_finite_field(lg::UavMeasurement{}), nullptr);
}

TEST(LandingController, ConfigNamesTheField) {
  lg::LandingConfig c;
  c.final_approach.shape = 0.5;
  lg::ConfigCheck check = lg::validate_landing_config(c);
  EXPECT_STREQ(check.field, "final_approach.shape");
  EXPECT_EQ(std::strncmp(check.message, "final_approach.shape", 20), 0) << check.message;
  c = lg::LandingConfig{};
  c.reseed_m = -1.0;
  EXPECT_STREQ(lg::validate_landing_config(c).field, "reseed_m");
  c = lg::LandingConfig{};
  c.target_timeout_s = 20.0;  // past the estimator's 10 s of prediction
  EXPECT_STREQ(lg::validate_landing_config(c).field, "target_timeout_s");
  c = lg::LandingConfig{};
  c.guidance.theta_des = 2.0;
  EXPECT_STREQ(lg::validate_landing_config(c).field, "guidance.theta_des");
  lg::LandingController lc(c);
  EXPECT_FALSE(lc.ok());
  lg::UavMeasurement m;
  EXPECT_EQ(lc.engage(m), lg::Result::ErrorInvalidConfig);
}

TEST(LandingController, LowAndWideIsJudgedOnTheHeightTheUavWouldStopAt) {
  // 3 m above the deck, 10 m from it, coming down at 2.5 m/s: with the autopilot's vertical acceleration 1 m/s^2 it
  // stops 3.1 m lower, below the deck (a go-around judged at the height alone went around too late to climb).
  lg::LandingConfig c = paper_like(0.0);
  lg::TargetFix fix;
  fix.north_m = 10.0;
  for (double reach_z : {std::numeric_limits<double>::infinity(), 1.0}) {
    lg::LandingController lc(c);
    ASSERT_EQ(lc.set_reach(2.5, reach_z), lg::Result::Ok);
    lc.add_fix(fix);
    const lg::UavMeasurement m{0.0, Eigen::Vector3d(0.0, 0.0, -3.0), Eigen::Vector3d(1.0, 0.0, 2.5), 0.0};
    ASSERT_EQ(lc.engage(m), lg::Result::Ok);
    lg::LandingOutput out;
    ASSERT_EQ(lc.step(lg::UavMeasurement{1.0 / 60.0, m.pos_ned, m.vel_ned, 0.0}, out), lg::Result::Ok);
    if (std::isinf(reach_z)) {
      EXPECT_EQ(out.state, lg::LandingState::Approach);  // no limit known: the height alone, 3 m, is not low
    } else {
      EXPECT_EQ(out.state, lg::LandingState::GoAround);
      EXPECT_EQ(out.reason, lg::LandingReason::LowAndWide);
      EXPECT_NE(std::strstr(out.text, "descending at 2.5 m/s"), nullptr) << out.text;
    }
  }
}

// -- the transition table and the states' entry actions

TEST(LandingTransitions, EachReasonHasOneRowInItsOrder) {
  ASSERT_EQ(lg::kTransitionCount, lg::ChoiceTable<lg::LandingReason>::count);
  for (int i = 0; i < lg::kTransitionCount; ++i) {
    const lg::TransitionRule& rule = lg::kTransitions[i];
    EXPECT_EQ(static_cast<int>(rule.reason), i);
    EXPECT_EQ(&lg::transition_rule(rule.reason), &rule);
    // the kinds agree with the states: a go-around enters GoAround, an abort Aborted
    if (rule.kind == lg::TransitionKind::GoAround) {
      EXPECT_EQ(rule.state, lg::LandingState::GoAround) << rule.name;
    }
    if (rule.kind == lg::TransitionKind::Abort) {
      EXPECT_EQ(rule.state, lg::LandingState::Aborted) << rule.name;
    }
  }
  EXPECT_EQ(lg::transition_rule(lg::LandingReason::PositionJump).state, lg::LandingState::Aborted);
  EXPECT_EQ(lg::transition_rule(lg::LandingReason::PositionJump).kind, lg::TransitionKind::Abort);
  EXPECT_EQ(lg::transition_rule(lg::LandingReason::RetryByGuidance).state, lg::LandingState::Approach);
  EXPECT_EQ(lg::transition_rule(static_cast<lg::LandingReason>(999)).reason, lg::LandingReason::None);
}

struct ReasonCase {
  const char* name;
  lg::LandingReason reason;
  std::function<void(lg::LandingConfig&)> configure;
  std::function<void(Flight&)> arrange;
};

class LandingReaches : public ::testing::TestWithParam<ReasonCase> {};

TEST_P(LandingReaches, TheReasonAndItsTableState) {
  const ReasonCase& rc = GetParam();
  lg::LandingConfig c = paper_like(0.0);
  if (rc.configure) rc.configure(c);
  ASSERT_TRUE(lg::validate_landing_config(c).code == lg::Result::Ok) << lg::validate_landing_config(c).message;
  Flight f(c);
  f.deck.v = 2.0;
  if (rc.arrange) rc.arrange(f);
  f.fly(200.0);
  EXPECT_TRUE(f.seen.count(rc.reason)) << rc.name;  // each transition's state is checked against the table in fly()
}

INSTANTIATE_TEST_SUITE_P(
    Reasons, LandingReaches,
    ::testing::Values(
        ReasonCase{"AnglesOffAt1m", lg::LandingReason::AnglesOffAt1m, [](lg::LandingConfig& c) {
                     c.go_around_angle_rad = 1e-4;
                   }, nullptr},
        ReasonCase{"TooFastAtBox", lg::LandingReason::TooFastAtBox, [](lg::LandingConfig& c) {
                     c.final_approach_m = 0.0;
                     c.final_approach.speed_mps = 0.005;
                     c.max_touchdown_speed_mps = 0.01;
                   }, nullptr},
        ReasonCase{"RangeGrewAfterSwitch", lg::LandingReason::RangeGrewAfterSwitch, [](lg::LandingConfig& c) {
                     c.phase2_max_r_xy_m = 1.0;
                   }, nullptr},
        ReasonCase{"FinishTimeout", lg::LandingReason::FinishTimeout, [](lg::LandingConfig& c) {
                     c.finish_timeout_s = 0.05;
                   }, nullptr},
        ReasonCase{"GoAroundTimeout", lg::LandingReason::GoAroundTimeout, [](lg::LandingConfig& c) {
                     c.go_around_height_m = 25.0;
                     c.go_around_timeout_s = 0.5;
                   }, nullptr},
        ReasonCase{"LostLine", lg::LandingReason::LostLine, nullptr, [](Flight& f) {
                     f.after_step = [](Flight& fl, const lg::LandingOutput& out) {
                       if (out.state == lg::LandingState::FinalApproach && fl.controller.go_arounds() == 0) {
                         fl.pos.y() += 0.05;  // pushed off the line, less than a position jump each cycle
                       }
                     };
                   }},
        ReasonCase{"ReseedStorm", lg::LandingReason::ReseedStorm, [](lg::LandingConfig& c) {
                     c.reseed_m = 0.05;
                     c.reseed_storm = 3;
                   }, [](Flight& f) { f.frozen = true; }},
        ReasonCase{"RangeGrowth", lg::LandingReason::RangeGrowth, [](lg::LandingConfig& c) {
                     c.range_growth_m = 3.0;
                   }, [](Flight& f) {
                     f.frozen = true;
                     f.deck.v = 8.0;
                   }}),
    [](const ::testing::TestParamInfo<ReasonCase>& param) { return std::string(param.param.name); });

TEST(LandingController, ResumeReengagesOnceFromAnyFlyingState) {
  Flight f(paper_like(0.0));
  f.deck.v = 2.0;
  f.after_step = [](Flight& fl, const lg::LandingOutput& out) {
    if (fl.t > 3.0 && fl.controller.reseeds() == 0 && out.state == lg::LandingState::Approach) {
      const lg::UavMeasurement m{fl.t, fl.pos, fl.vel, 0.0};
      ASSERT_EQ(fl.controller.resume(m), lg::Result::Ok);
      EXPECT_EQ(fl.controller.state(), lg::transition_rule(lg::LandingReason::Resumed).state);
      EXPECT_EQ(fl.controller.reason(), lg::LandingReason::Resumed);
    }
  };
  ASSERT_EQ(f.fly(200.0), lg::LandingState::Done);
  EXPECT_EQ(f.controller.reseeds(), 1);  // the re-engagement counted once
}

TEST(LandingController, HoldIsEnteredOnceAndHoldsOnePoint) {
  lg::LandingConfig c = paper_like(0.0);
  Flight f(c);
  f.deck.v = 2.0;
  std::vector<Eigen::Vector3d> held;
  f.after_step = [&held](Flight&, const lg::LandingOutput& out) {
    if (out.state == lg::LandingState::Hold) {
      EXPECT_EQ(out.kind, lg::SetpointKind::Brake);
      held.push_back(out.pos_ned);
    }
  };
  ASSERT_EQ(f.fly(200.0, 5.0, 8.0), lg::LandingState::Done);
  int stale = 0, back = 0;
  for (const Transition& tr : f.transitions) {
    stale += tr.reason == lg::LandingReason::TargetStale;
    back += tr.reason == lg::LandingReason::TargetBack;
  }
  EXPECT_EQ(stale, 1);
  EXPECT_EQ(back, 1);
  ASSERT_GT(held.size(), 60u);  // about 2 s of hold
  for (const Eigen::Vector3d& p : held) EXPECT_EQ(p, held.front());  // the entry's point, taken once
  EXPECT_LE(held.front().z(), -c.go_around_height_m);
}

TEST(LandingController, EachGoAroundCountsOnceAndATransitionRecordsOnce) {
  lg::LandingConfig c = paper_like(0.0);
  c.go_around_height_m = 25.0;
  c.retries = 1;
  Flight f(c);
  ASSERT_EQ(f.fly(200.0), lg::LandingState::Aborted);
  int entered = 0;
  for (const Transition& tr : f.transitions) entered += tr.state == lg::LandingState::GoAround;
  EXPECT_EQ(entered, 2);
  EXPECT_EQ(f.controller.go_arounds(), entered);
  EXPECT_EQ(f.controller.reason(), lg::LandingReason::RetriesUsedUp);
  for (std::size_t i = 1; i < f.transitions.size(); ++i) {  // no state entered twice in a row
    EXPECT_FALSE(f.transitions[i].state == f.transitions[i - 1].state &&
                 f.transitions[i].t_s == f.transitions[i - 1].t_s);
  }
}

// -- the position jump: the UAV's measurement farther than position_jump_m from where the last one put it

namespace {

struct JumpRig {
  lg::LandingController lc;
  lg::LandingOutput out;
  Eigen::Vector3d vel{1.0, 0.0, 0.0};
  explicit JumpRig(const lg::LandingConfig& c = lg::LandingConfig{}) : lc(c) {
    lg::TargetFix fix;
    fix.north_m = 30.0;
    lc.add_fix(fix);
    EXPECT_EQ(lc.engage(lg::UavMeasurement{0.0, Eigen::Vector3d(0.0, 0.0, -15.0), vel, 0.0}), lg::Result::Ok);
  }
  // one measurement taken at t (age 0), where the last one's velocity puts the UAV plus `off`
  lg::LandingState at(double t, const Eigen::Vector3d& off) {
    lg::TargetFix fix;
    fix.received_s = t;
    fix.north_m = 30.0;
    lc.add_fix(fix);  // fresh fixes: no hold
    const Eigen::Vector3d pos = Eigen::Vector3d(0.0, 0.0, -15.0) + vel * t + off;
    EXPECT_EQ(lc.step(lg::UavMeasurement{t, pos, vel, 0.0}, out), lg::Result::Ok);
    return out.state;
  }
};

}  // namespace

TEST(LandingPositionJump, AbortsAboveTheLimitWithinTheGap) {
  JumpRig rig;
  EXPECT_EQ(rig.at(0.02, Eigen::Vector3d::Zero()), lg::LandingState::Approach);
  EXPECT_EQ(rig.at(0.04, Eigen::Vector3d(5.5, 0.0, 0.0)), lg::LandingState::Aborted);
  EXPECT_EQ(rig.out.reason, lg::LandingReason::PositionJump);
  ASSERT_EQ(rig.out.transition_count, 1);
  EXPECT_EQ(rig.out.transitions[0].state, lg::transition_rule(lg::LandingReason::PositionJump).state);
  EXPECT_EQ(rig.out.kind, lg::SetpointKind::None);
  EXPECT_NE(std::strstr(rig.out.text, "jumped 5.5 m"), nullptr) << rig.out.text;
}

TEST(LandingPositionJump, NotBelowTheLimitNorAlongTheVelocity) {
  JumpRig rig;
  EXPECT_EQ(rig.at(0.02, Eigen::Vector3d(0.0, 4.5, 0.0)), lg::LandingState::Approach);  // 4.5 m < 5 m
  // 0.4 s at 1 m/s from there: where the velocity puts it, no jump
  EXPECT_EQ(rig.at(0.42, Eigen::Vector3d(0.0, 4.5, 0.0)), lg::LandingState::Approach);
  lg::LandingConfig c;
  c.position_jump_m = 10.0;
  JumpRig wide(c);
  EXPECT_EQ(wide.at(0.02, Eigen::Vector3d(0.0, 0.0, 7.0)), lg::LandingState::Approach);  // under its own limit
}

TEST(LandingPositionJump, NotAcrossALongerGap) {
  JumpRig rig;
  EXPECT_EQ(rig.at(0.6, Eigen::Vector3d(0.0, 8.0, 0.0)), lg::LandingState::Approach);  // 0.6 s > 0.5 s apart
  EXPECT_EQ(rig.at(0.62, Eigen::Vector3d(0.0, 8.0, 0.0)), lg::LandingState::Approach);  // judged from the new one
  EXPECT_EQ(rig.at(0.64, Eigen::Vector3d(0.0, 14.0, 0.0)), lg::LandingState::Aborted);
}

TEST(LandingPositionJump, TheSameMeasurementAgainIsNoJump) {
  // a controller faster than the telemetry gets the same (older) measurement again: taken at t_s - age_s
  JumpRig rig;
  const Eigen::Vector3d pos(0.3, 0.0, -15.0);
  lg::TargetFix fix;
  fix.received_s = 0.3;
  fix.north_m = 30.0;
  rig.lc.add_fix(fix);
  ASSERT_EQ(rig.lc.step(lg::UavMeasurement{0.3, pos, rig.vel, 0.0}, rig.out), lg::Result::Ok);
  ASSERT_EQ(rig.lc.step(lg::UavMeasurement{0.32, pos, rig.vel, 0.02}, rig.out), lg::Result::Ok);
  EXPECT_EQ(rig.out.state, lg::LandingState::Approach);
}
