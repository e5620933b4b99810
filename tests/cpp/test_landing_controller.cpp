// The landing controller (landing_controller.hpp) in a closed loop with a follower that lags its velocity setpoint
// (a first-order velocity loop with the acceleration fed forward, tau 0.4 s): it lands on a stationary, a straight
// and a turning deck through Approach, FinalApproach, Finish and Done, each transition with its reason; it holds on
// stale fixes and re-engages when they return; it goes around and gives up when told to; it refuses what it may
// not send; bad configs name their field. The autopilot model measured on SITL is test_landing_sim.cpp's.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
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
      }
      if (out.state == lg::LandingState::Done || out.state == lg::LandingState::Aborted) return out.state;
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
  EXPECT_TRUE(f.went_through(lg::LandingState::Approach, lg::LandingReason::Retry));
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
