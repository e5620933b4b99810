// The point-mass simulator and the motion models (simulator.hpp, motion.hpp, engagement.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "landguide/landguide.hpp"

namespace lg = landguide;

namespace {
lg::SimConfig sitl_start() {  // the paper's Table 3 start
  lg::SimConfig c;
  c.initial.r_xy0_m = 20.0;
  c.initial.r_z0_m = -20.0;
  c.initial.psi0_rad = 0.0;
  c.initial.alpha_p0_rad = lg::kPi;
  c.guidance.zeta_des = lg::kPi / 2;
  c.target.kind = lg::MotionKind::Straight;
  c.target.speed_mps = 3.0;
  c.target.heading_rad = lg::kPi / 4;
  c.t_max_s = 120.0;
  return c;
}
}  // namespace

TEST(Simulator, LandsFromTheTable3StartOnTheApproachAngles) {
  lg::Simulator sim(sitl_start());
  ASSERT_EQ(sim.run(), lg::StopReason::Touchdown);
  const lg::Summary& s = sim.summary();
  EXPECT_LT(s.final_state.r_xy, 0.3);
  EXPECT_LT(std::abs(s.final_state.r_z), 0.3);
  EXPECT_LT(std::abs(s.zeta_error_rad), 0.01);
  EXPECT_NEAR(s.final_kinematics.theta, lg::kPi / 4, 0.01);
  EXPECT_GT(s.phase_switch_time_s, 0.0);
  EXPECT_EQ(static_cast<long>(sim.samples().size()), s.steps);
  // Samples are one control period apart and start at the initial geometry.
  EXPECT_DOUBLE_EQ(sim.samples()[1].t_s - sim.samples()[0].t_s, 1.0 / 60.0);
  EXPECT_NEAR(sim.samples()[0].state.r_xy, 20.0, 1e-12);
  EXPECT_NEAR(sim.samples()[0].state.psi, 0.0, 1e-12);
}

TEST(Simulator, StopsAtTheTimeLimitAndBelowTheDeck) {
  lg::SimConfig c = sitl_start();
  c.t_max_s = 2.0;
  lg::Simulator timed(c);
  EXPECT_EQ(timed.run(), lg::StopReason::TimeLimit);
  EXPECT_DOUBLE_EQ(timed.summary().time_s, 2.0);
  c = sitl_start();
  c.initial.r_z0_m = 1.0;  // starts 1 m below the deck
  lg::Simulator low(c);
  EXPECT_EQ(low.run(), lg::StopReason::BelowDeck);
}

TEST(Simulator, ReportsTheGuidanceErrorThatStoppedIt) {
  lg::SimConfig c;
  c.initial.r_xy0_m = 5e-4;  // right above the vehicle: psi_dot is undefined
  c.initial.r_z0_m = -10.0;
  lg::Simulator sim(c);
  EXPECT_EQ(sim.run(), lg::StopReason::GuidanceError);
  EXPECT_EQ(sim.summary().guidance_status, lg::Result::ErrorRangeTooSmall);
}

TEST(Simulator, InvalidConfigsNameTheField) {
  lg::SimConfig c;
  c.control_period_s = 0.0;
  EXPECT_STREQ(lg::validate_sim_config(c).field, "control_period_s");
  c = lg::SimConfig{};
  c.guidance.n = 2;
  EXPECT_STREQ(lg::validate_sim_config(c).field, "guidance.n");
  c = lg::SimConfig{};
  c.target.kind = lg::MotionKind::Schedule;
  const lg::ConfigCheck check = lg::validate_sim_config(c);
  EXPECT_STREQ(check.field, "target.segments");
  EXPECT_EQ(std::strncmp(check.message, "target.segments", 15), 0) << check.message;
  lg::Simulator refused(c);
  EXPECT_EQ(refused.step(), lg::StopReason::GuidanceError);
  EXPECT_EQ(refused.summary().guidance_status, lg::Result::ErrorInvalidConfig);
}

// Issue 11, row 7: a control period of 1e-300 s passed and the run never ended; 1e-4 s over 1e5 s with a record
// reserved 1e9 samples (320 GB) up front and failed with bad_alloc.
TEST(Simulator, RunsAndRecordsAreBoundedWithTheFieldNamed) {
  lg::SimConfig c;
  c.record = false;
  c.control_period_s = 1e-300;
  EXPECT_STREQ(lg::validate_sim_config(c).field, "control_period_s");
  c.control_period_s = 1e-4;
  EXPECT_EQ(lg::validate_sim_config(c).code, lg::Result::Ok);  // 300 s: 3e6 periods
  c.t_max_s = 1e5;                                              // 1e9 periods
  lg::ConfigCheck check = lg::validate_sim_config(c);
  EXPECT_STREQ(check.field, "t_max_s");
  EXPECT_NE(std::strstr(check.message, "at most 1e8 control periods"), nullptr) << check.message;
  c.t_max_s = 1e4;  // 1e8 periods: allowed, not recorded ...
  EXPECT_EQ(lg::validate_sim_config(c).code, lg::Result::Ok);
  c.record = true;  // ... and refused recorded
  check = lg::validate_sim_config(c);
  EXPECT_STREQ(check.field, "t_max_s");
  EXPECT_NE(std::strstr(check.message, "when recording"), nullptr) << check.message;
  c.t_max_s = 100.0;  // 1e6 periods recorded: the most
  EXPECT_EQ(lg::validate_sim_config(c).code, lg::Result::Ok);
}

TEST(Motion, ConstantTurnIsACircle) {
  lg::TargetMotion m;
  m.kind = lg::MotionKind::ConstantTurn;
  m.speed_mps = 3.0;
  m.turn_rate_rads = 0.25;
  lg::TargetState s = lg::target_initial(m, 0.0, 0.0);
  for (int k = 0; k < 2000; ++k) s = lg::advance_target(m, s, k * 0.01, 0.01);
  const double radius = 3.0 / 0.25;
  EXPECT_NEAR(s.north_m, radius * std::sin(0.25 * 20.0), 1e-8);
  EXPECT_NEAR(s.east_m, radius * (1 - std::cos(0.25 * 20.0)), 1e-8);
}

TEST(Engagement, FromNedFollowsTheNotesConvention) {
  const lg::EngagementState s = lg::engagement_from_ned(Eigen::Vector3d(0, 0, -20), lg::VelocitySetpoint{5, 1, 0.1},
                                                        Eigen::Vector3d(0, 10, 0), 3.0, 0.5, lg::TargetRates{});
  EXPECT_DOUBLE_EQ(s.r_xy, 10.0);
  EXPECT_DOUBLE_EQ(s.r_z, -20.0);  // the UAV 20 m above the deck
  EXPECT_DOUBLE_EQ(s.psi, lg::kPi / 2);  // the vehicle due East
}
