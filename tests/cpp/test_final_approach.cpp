// The flight fixed to the deck (final_approach.hpp, finish.hpp): the final approach flown as told reaches the box at
// the desired angles and the box speed, the finish goes down to the deck's centre, a go-around flown as told
// reaches its retry point; bad configs and inputs are refused. The derivatives (finite differences) and the hold
// gate are tests/python/test_final_approach.py's.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "landguide/landguide.hpp"

namespace lg = landguide;

namespace {

// A deck at constant speed and turn rate from (north0, east0, heading0), at time t.
lg::TargetEstimate deck_at(double t, double turn_rads) {
  lg::TargetEstimate d;
  const double v = 3.0, heading0 = 0.4;
  d.v_t = v;
  d.alpha_t = heading0 + turn_rads * t;
  d.alpha_t_dot = turn_rads;
  if (turn_rads == 0.0) {
    d.north_m = 5.0 + v * t * std::cos(heading0);
    d.east_m = -3.0 + v * t * std::sin(heading0);
  } else {
    d.north_m = 5.0 + v / turn_rads * (std::sin(d.alpha_t) - std::sin(heading0));
    d.east_m = -3.0 + v / turn_rads * (std::cos(heading0) - std::cos(d.alpha_t));
  }
  return d;
}

}  // namespace

class FinalApproachFlown : public ::testing::TestWithParam<double> {};

TEST_P(FinalApproachFlown, ReachesTheBoxAtTheDesiredAngles) {
  const double turn = GetParam();
  lg::FinalApproachConfig c;
  c.theta_des = 0.6;
  c.zeta_des = 2.0;
  lg::FinalApproach final_approach(c);
  ASSERT_TRUE(final_approach.ok());
  const lg::TargetEstimate d0 = deck_at(0.0, turn);
  const lg::DeckFrame f0 = lg::deck_frame(d0);
  const Eigen::Vector2d bearing = f0.rot * lg::approach_bearing(c.zeta_des);
  const Eigen::Vector2d side(-bearing.y(), bearing.x());
  Eigen::Vector3d uav;
  uav << f0.pos_ned.head<2>() + 3.5 * bearing + 1.2 * side, -2.5;
  Eigen::Vector3d uav_vel = f0.vel_ned;
  ASSERT_EQ(final_approach.start(d0, uav, uav_vel), lg::Result::Ok);
  const double dt = 1.0 / 60.0;
  lg::LineSetpoint line;
  lg::TargetEstimate d = d0;
  double t = 0.0;
  bool first = true;
  while (final_approach.s() > final_approach.s_box()) {
    t += dt;
    d = deck_at(t, turn);
    if (!first) {  // flown as told: last cycle's setpoint carried on by its velocity and acceleration
      uav = line.pos_ned + line.vel_ned * dt + 0.5 * line.acc_ned * dt * dt;
      uav_vel = line.vel_ned + line.acc_ned * dt;
    }
    first = false;
    ASSERT_EQ(final_approach.step(d, uav, uav_vel, dt, line), lg::Result::Ok);
    ASSERT_LT(t, 60.0);
  }
  const Eigen::Vector3d rel = line.pos_ned - lg::deck_frame(d).pos_ned;
  const double r_xy = rel.head<2>().norm();
  EXPECT_NEAR(lg::wrap_angle(std::atan2(-rel.y(), -rel.x()) - d.alpha_t - c.zeta_des), 0.0, 1e-6);
  EXPECT_NEAR(std::atan2(-rel.z(), r_xy), c.theta_des, 1e-6);
  const Eigen::Vector3d rel_v = line.vel_ned - lg::deck_frame(d).vel_ned;
  EXPECT_NEAR(-rel_v.dot(rel) / rel.norm(), c.speed_mps, 1e-4);
  EXPECT_LT(final_approach.integral_deck().norm(), 1e-5);
}

INSTANTIATE_TEST_SUITE_P(Turns, FinalApproachFlown, ::testing::Values(0.0, 0.17, -0.3));

TEST(FinalApproach, RefusesBadConfigsAndInputs) {
  lg::FinalApproachConfig c;
  c.shape = 0.5;
  EXPECT_STREQ(lg::validate_final_approach_config(c).field, "shape");
  lg::FinalApproach bad(c);
  EXPECT_FALSE(bad.ok());
  lg::LineSetpoint out;
  EXPECT_EQ(bad.start(lg::TargetEstimate{}, Eigen::Vector3d(-3, 0, -3), Eigen::Vector3d::Zero()),
            lg::Result::ErrorInvalidConfig);
  lg::FinalApproach good;
  EXPECT_EQ(good.step(lg::TargetEstimate{}, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.01, out),
            lg::Result::ErrorNoMeasurement);
  lg::TargetEstimate nan_deck;
  nan_deck.alpha_t_dot = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(good.start(nan_deck, Eigen::Vector3d(-3, 0, -3), Eigen::Vector3d::Zero()),
            lg::Result::ErrorNonFiniteInput);
  ASSERT_EQ(good.start(lg::TargetEstimate{}, Eigen::Vector3d(-3, 0, -3), Eigen::Vector3d::Zero()), lg::Result::Ok);
  EXPECT_EQ(good.step(lg::TargetEstimate{}, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), -0.01, out),
            lg::Result::ErrorNonFiniteInput);
  EXPECT_EQ(out.vel_ned, Eigen::Vector3d::Zero());
  EXPECT_EQ(good.step(lg::TargetEstimate{}, Eigen::Vector3d(-2.9, 0, -2.9), Eigen::Vector3d::Zero(), 0.01, out),
            lg::Result::Ok);
  EXPECT_TRUE(out.vel_ned.allFinite());
}

TEST(Finish, GoesDownToTheDeckCentreAndTouches) {
  lg::Finish finish;
  ASSERT_TRUE(finish.ok());
  const lg::TargetEstimate deck = deck_at(0.0, 0.2);
  const lg::DeckFrame f = lg::deck_frame(deck);
  Eigen::Vector3d uav;
  uav << f.pos_ned.head<2>() + f.rot * Eigen::Vector2d(0.2, -0.1), -0.25;
  ASSERT_EQ(finish.start(deck, uav), lg::Result::Ok);
  lg::DeckSetpoint sp;
  double t = 0.0;
  for (int k = 0; k < 60 && finish.down_m() < 0.0; ++k) {
    t += 1.0 / 60.0;
    ASSERT_EQ(finish.step(deck_at(t, 0.2), 1.0 / 60.0, sp), lg::Result::Ok);
  }
  // At the deck's surface: over its centre, going down at descent_mps relative to it.
  const lg::DeckFrame now = lg::deck_frame(deck_at(t, 0.2));
  EXPECT_LT((sp.pos_ned.head<2>() - now.pos_ned.head<2>()).norm(), 0.01);
  EXPECT_NEAR(sp.vel_ned.z(), 0.3, 1e-12);
  EXPECT_TRUE(finish.contact(Eigen::Vector3d(0, 0, -0.04), Eigen::Vector3d(3, 0, 0.1)));
  EXPECT_FALSE(finish.contact(Eigen::Vector3d(0, 0, -0.04), Eigen::Vector3d(3, 0, 0.3)));
}

TEST(GoAround, FlownAsToldReachesTheRetryPoint) {
  lg::GoAroundConfig c;
  c.zeta_des = 2.0;
  c.theta_des = 0.6;
  Eigen::Vector3d uav = lg::deck_frame(deck_at(0.0, 0.2)).pos_ned + Eigen::Vector3d(0, 0, -0.3);
  bool reached = false;
  double t = 0.0;
  Eigen::Vector3d vel;
  while (!reached && t < 30.0) {
    ASSERT_EQ(lg::go_around_step(c, deck_at(t, 0.2), uav, reached, vel), lg::Result::Ok);
    uav += vel * 0.02;
    t += 0.02;
  }
  EXPECT_TRUE(reached);
  EXPECT_LT((lg::go_around_point(c, deck_at(t - 0.02, 0.2)) - uav).norm(), 1.0);
  EXPECT_EQ(lg::go_around_step(c, deck_at(0.0, 0.2), Eigen::Vector3d(0, std::nan(""), 0), reached, vel),
            lg::Result::ErrorNonFiniteInput);
  EXPECT_FALSE(reached);
  c.back_m = -1.0;
  EXPECT_STREQ(lg::validate_go_around_config(c).field, "back_m");
}

TEST(GoAround, TheRetryPointComesInOnATightTurn) {
  // Riding r from the deck asks r sqrt(w^4 + w'^2) beyond the deck's acceleration: held to reach_share of the reach.
  lg::GoAroundConfig c;
  lg::TargetEstimate deck = deck_at(0.0, 0.37);
  EXPECT_EQ(lg::go_around_range(c, deck, std::numeric_limits<double>::infinity()), c.back_m);
  const double r = lg::go_around_range(c, deck, 2.5);
  EXPECT_NEAR(r * 0.37 * 0.37, c.reach_share * 2.5, 1e-12);
  EXPECT_GT(r, c.min_back_m);
  EXPECT_LT(r, c.back_m);
  EXPECT_EQ(lg::go_around_range(c, deck_at(0.0, 2.0), 2.5), c.min_back_m);
  EXPECT_EQ(lg::go_around_range(c, deck_at(0.0, 0.0), 2.5), c.back_m);
  const lg::DeckFrame f = lg::deck_frame(deck);
  const Eigen::Vector3d point = lg::go_around_point(c, deck, 2.5);
  EXPECT_NEAR((point.head<2>() - f.pos_ned.head<2>()).norm(), r, 1e-12);
  bool reached = false;
  Eigen::Vector3d vel, acc;
  EXPECT_EQ(lg::go_around_step(c, deck, point, reached, vel, acc, 2.5), lg::Result::Ok);
  EXPECT_TRUE(reached);
  EXPECT_EQ(lg::go_around_step(c, deck, point, reached, vel, acc, std::nan("")), lg::Result::ErrorNonFiniteInput);
  c.min_back_m = c.back_m + 1.0;
  EXPECT_STREQ(lg::validate_go_around_config(c).field, "min_back_m");
  c = lg::GoAroundConfig{};
  c.reach_share = 0.0;
  EXPECT_STREQ(lg::validate_go_around_config(c).field, "reach_share");
}
