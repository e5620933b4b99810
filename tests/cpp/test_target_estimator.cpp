// The target estimator (target_estimator.hpp) on known trajectories, and every way a fix can be refused. Its
// parity with the numpy twin (landguide.reference_estimator) is tests/python/test_estimator.py's.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "landguide/landguide.hpp"

namespace lg = landguide;

namespace {

// The vehicle on a circle: speed v, heading rate omega, from heading0 at the origin, at time t.
struct Circle {
  double v = 3.0, omega = 0.1, heading0 = 0.4;
  double heading(double t) const { return heading0 + omega * t; }
  double north(double t) const { return v / omega * (std::sin(heading(t)) - std::sin(heading0)); }
  double east(double t) const { return v / omega * (std::cos(heading0) - std::cos(heading(t))); }
  lg::TargetFix fix(double taken_s, double latency_s, bool velocity, bool heading_given) const {
    lg::TargetFix f;
    f.received_s = taken_s + latency_s;
    f.north_m = north(taken_s);
    f.east_m = east(taken_s);
    f.has_velocity = velocity;
    f.vel_north_mps = v * std::cos(heading(taken_s));
    f.vel_east_mps = v * std::sin(heading(taken_s));
    f.has_heading = heading_given;
    f.heading_rad = heading(taken_s);
    return f;
  }
};

double wrapped(double a) { return std::remainder(a, 2.0 * lg::kPi); }

}  // namespace

TEST(TargetEstimator, FollowsACircleAndCompensatesTheLatency) {
  const Circle circle;
  lg::TargetEstimatorConfig config;
  config.latency_s = 0.3;
  lg::TargetEstimator estimator(config);
  ASSERT_TRUE(estimator.ok());
  lg::TargetEstimate e;
  for (int k = 0; k <= 200; ++k) {  // 40 s at 5 Hz, received 0.3 s late
    const double t = 0.2 * k;
    EXPECT_GE(static_cast<int>(estimator.update(circle.fix(t, config.latency_s, true, true))), 0) << k;
    const double now = t + config.latency_s + 0.1;  // the guidance runs between fixes
    ASSERT_EQ(estimator.at(now, e), lg::Result::Ok);
    if (t < 20.0) continue;
    EXPECT_NEAR(e.north_m, circle.north(now), 0.02) << t;
    EXPECT_NEAR(e.east_m, circle.east(now), 0.02) << t;
    EXPECT_NEAR(e.v_t, circle.v, 2e-3) << t;
    EXPECT_NEAR(wrapped(e.alpha_t - circle.heading(now)), 0.0, 1e-3) << t;
    EXPECT_NEAR(e.alpha_t_dot, circle.omega, 1e-3) << t;
    EXPECT_NEAR(e.alpha_t_ddot, 0.0, 2e-3) << t;
    EXPECT_NEAR(e.v_t_dot, 0.0, 5e-3) << t;
    EXPECT_NEAR(e.age_s, 0.4, 1e-12) << t;
  }
  EXPECT_EQ(estimator.rejected(), 0);
  EXPECT_EQ(estimator.gated(), 0);
}

TEST(TargetEstimator, LearnsSpeedAndTurnFromPositionsAlone) {
  const Circle circle{2.0, -0.05, -1.0};
  lg::TargetEstimator estimator;
  for (int k = 0; k <= 300; ++k) estimator.update(circle.fix(0.2 * k, 0.0, false, false));
  lg::TargetEstimate e;
  ASSERT_EQ(estimator.at(60.0, e), lg::Result::Ok);
  EXPECT_NEAR(e.v_t, 2.0, 0.01);
  EXPECT_NEAR(wrapped(e.alpha_t - circle.heading(60.0)), 0.0, 0.01);
  EXPECT_NEAR(e.alpha_t_dot, -0.05, 0.005);
}

TEST(TargetEstimator, ABackingVehicleIsReportedAlongItsMotion) {
  // Heading 0 given, but moving South at 1 m/s: v goes negative in the filter, the estimate turns it round.
  lg::TargetEstimator estimator;
  for (int k = 0; k <= 100; ++k) {
    lg::TargetFix f;
    f.received_s = 0.2 * k;
    f.north_m = -0.2 * k;
    f.has_heading = true;
    f.heading_rad = 0.0;
    estimator.update(f);
  }
  lg::TargetEstimate e;
  ASSERT_EQ(estimator.at(20.0, e), lg::Result::Ok);
  EXPECT_NEAR(e.v_t, 1.0, 0.02);
  EXPECT_NEAR(std::abs(e.alpha_t), lg::kPi, 0.02);
  EXPECT_LT(estimator.state()(2), 0.0);
}

TEST(TargetEstimator, RefusesBadFixesWithoutTouchingTheState) {
  const Circle circle;
  lg::TargetEstimator estimator;
  lg::TargetEstimate e;
  EXPECT_EQ(estimator.at(0.0, e), lg::Result::ErrorNoMeasurement);
  EXPECT_EQ(estimator.update(circle.fix(1.0, 0.0, true, true)), lg::FixVerdict::Started);
  const lg::TargetEstimator::StateVector x = estimator.state();
  lg::TargetFix nan_fix = circle.fix(1.2, 0.0, true, true);
  nan_fix.vel_east_mps = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(estimator.update(nan_fix), lg::FixVerdict::NonFinite);
  lg::TargetFix inf_age = circle.fix(1.2, 0.0, true, true);
  inf_age.has_age = true;
  inf_age.age_s = std::numeric_limits<double>::infinity();
  EXPECT_EQ(estimator.update(inf_age), lg::FixVerdict::NonFinite);
  EXPECT_EQ(estimator.update(circle.fix(0.4, 0.0, true, true)), lg::FixVerdict::OutOfOrder);  // past the window
  lg::TargetFix unused_nan = circle.fix(1.4, 0.0, false, false);
  unused_nan.vel_north_mps = std::numeric_limits<double>::quiet_NaN();  // not given: not read
  EXPECT_EQ(estimator.update(unused_nan), lg::FixVerdict::Used);
  EXPECT_EQ(estimator.rejected(), 3);
  EXPECT_EQ(estimator.at(std::numeric_limits<double>::quiet_NaN(), e), lg::Result::ErrorNonFiniteInput);
  EXPECT_EQ(estimator.at(1.4 + 10.5, e), lg::Result::ErrorStaleEstimate);
  EXPECT_EQ(e.north_m, 0.0);
  EXPECT_NE(estimator.state(), x);  // the one good fix moved it
  estimator.reset();
  EXPECT_FALSE(estimator.initialized());
  EXPECT_EQ(estimator.rejected(), 0);
}

// A camera at 25 Hz, 75 ms late, with the deck's own fixes at 5 Hz, 250 ms late, with relative fixes and beta on,
// in the order received: the filter ends exactly where the one fed in the order taken does.
TEST(TargetEstimator, FusesFixesOutOfOrderAsTheInOrderFilterDoes) {
  const Circle circle;
  lg::TargetEstimatorConfig config;
  config.bias_sigma_m = 2.0;
  config.drift_sigma_mps = 0.05;
  std::vector<std::pair<double, lg::TargetFix>> fixes;  // (received, fix)
  for (int k = 0; k < 250; ++k) {
    lg::TargetFix camera = circle.fix(0.04 * k, 0.075, false, false);
    camera.relative = true;
    camera.has_age = true;
    camera.age_s = 0.075;
    fixes.emplace_back(camera.received_s, camera);
  }
  for (int k = 0; k < 50; ++k) {
    lg::TargetFix deck = circle.fix(0.2 * k + 0.01, 0.25, true, true);
    deck.north_m += 1.5;  // the receivers' disagreement
    deck.has_age = true;
    deck.age_s = 0.25;
    fixes.emplace_back(deck.received_s, deck);
  }
  auto taken = [](const lg::TargetFix& f) { return f.received_s - f.age_s; };
  std::vector<lg::TargetFix> in_order, as_received;
  std::stable_sort(fixes.begin(), fixes.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [received, f] : fixes) as_received.push_back(f);
  in_order = as_received;
  std::stable_sort(in_order.begin(), in_order.end(),
                   [&](const auto& a, const auto& b) { return taken(a) < taken(b); });
  ASSERT_NE(in_order.size(), 0u);
  lg::TargetEstimator sorted(config), received(config);
  for (const auto& f : in_order) EXPECT_GE(static_cast<int>(sorted.update(f)), 0);
  for (const auto& f : as_received) EXPECT_NE(received.update(f), lg::FixVerdict::OutOfOrder);
  EXPECT_GT(received.reordered(), 40);  // every deck fix arrived after camera fixes taken later
  EXPECT_EQ(received.state(), sorted.state());
  EXPECT_EQ(received.covariance(), sorted.covariance());
  EXPECT_EQ(received.t_s(), sorted.t_s());
  EXPECT_EQ(received.relative_used(), sorted.relative_used());
  EXPECT_EQ(received.rejected(), sorted.rejected());
  EXPECT_EQ(received.gated(), sorted.gated());
}

TEST(TargetEstimator, RefusesAFixOlderThanTheWindowOrTheFixesKept) {
  const Circle circle;
  lg::TargetEstimatorConfig config;
  config.reorder_window_s = 2.0;
  lg::TargetEstimator estimator(config);
  for (int k = 0; k <= lg::TargetEstimator::kReplayFixes; ++k) {
    EXPECT_GE(static_cast<int>(estimator.update(circle.fix(0.1 * k, 0.0, true, true))), 0);
  }
  // 17 fixes, 16 kept: the first (at 0 s) was dropped, so one taken before it can't be put in its place
  const lg::TargetEstimator::StateVector x = estimator.state();
  EXPECT_EQ(estimator.update(circle.fix(-0.05, 0.0, true, true)), lg::FixVerdict::OutOfOrder);
  EXPECT_EQ(estimator.state(), x);
  EXPECT_EQ(estimator.update(circle.fix(0.05, 0.0, true, true)), lg::FixVerdict::Used);
  EXPECT_EQ(estimator.reordered(), 1);
  EXPECT_EQ(estimator.rejected(), 1);
  // reorder_window_s 0: every older fix refused, as before the window
  config.reorder_window_s = 0.0;
  lg::TargetEstimator strict(config);
  EXPECT_EQ(strict.update(circle.fix(1.0, 0.0, true, true)), lg::FixVerdict::Started);
  EXPECT_EQ(strict.update(circle.fix(0.99, 0.0, true, true)), lg::FixVerdict::OutOfOrder);
  EXPECT_EQ(strict.reordered(), 0);
}

TEST(TargetEstimator, GatesAGlitchAndRestartsAfterALastingJump) {
  const Circle circle;
  lg::TargetEstimator estimator;
  for (int k = 0; k < 50; ++k) ASSERT_GE(static_cast<int>(estimator.update(circle.fix(0.2 * k, 0.0, true, true))), 0);
  lg::TargetFix glitch = circle.fix(10.0, 0.0, true, true);
  glitch.north_m += 30.0;
  EXPECT_EQ(estimator.update(glitch), lg::FixVerdict::Gated);
  lg::TargetFix overflow = circle.fix(10.2, 0.0, true, true);
  overflow.vel_north_mps = 1e308;  // no vehicle's: refused before the gate
  EXPECT_EQ(estimator.update(overflow), lg::FixVerdict::VelocityOutOfRange);
  lg::TargetFix wrong_heading = circle.fix(10.4, 0.0, false, true);
  wrong_heading.heading_rad += 2.0;
  EXPECT_EQ(estimator.update(wrong_heading), lg::FixVerdict::Gated);
  EXPECT_EQ(estimator.update(circle.fix(10.6, 0.0, true, true)), lg::FixVerdict::Used);  // the run is over
  EXPECT_EQ(estimator.gated(), 2);
  // Moved 50 m for good: gated for reset_after_s (2 s at 5 Hz: ten fixes), then restarted at the new place.
  int first_used = -1;
  for (int k = 0; k < 20; ++k) {
    lg::TargetFix moved = circle.fix(10.8 + 0.2 * k, 0.0, true, true);
    moved.north_m += 50.0;
    const lg::FixVerdict verdict = estimator.update(moved);
    if (first_used < 0 && static_cast<int>(verdict) >= 0) {
      first_used = k;
      EXPECT_EQ(verdict, lg::FixVerdict::Restarted);
    }
  }
  EXPECT_EQ(first_used, 10);
  EXPECT_EQ(estimator.resets(), 1);
  lg::TargetEstimate e;
  ASSERT_EQ(estimator.at(14.6, e), lg::Result::Ok);
  EXPECT_NEAR(e.north_m, circle.north(14.6) + 50.0, 0.1);
  // A gap past max_prediction_s restarts without a gate.
  EXPECT_EQ(estimator.update(circle.fix(30.0, 0.0, true, true)), lg::FixVerdict::Restarted);
  EXPECT_EQ(estimator.gap_restarts(), 1);
}

TEST(TargetEstimator, RefusesAFixNoVehicleHasByName) {
  // Issue 23, row 6: a first fix 1e300 m East at -3.4e38 m/s started the filter, and 39 good fixes after it were
  // Used while its state went NaN. And a heading of 1e300 rad, read modulo 2 pi (-0.72 rad), passed the gate.
  lg::TargetEstimator estimator;
  lg::TargetFix far;
  far.east_m = 1e300;
  far.has_velocity = true;
  far.vel_north_mps = -3.4e38;
  EXPECT_EQ(estimator.update(far), lg::FixVerdict::PositionOutOfRange);
  far.east_m = 0.0;
  EXPECT_EQ(estimator.update(far), lg::FixVerdict::VelocityOutOfRange);
  far.vel_north_mps = 0.0;
  far.has_heading = true;
  far.heading_rad = 1e300;
  EXPECT_EQ(estimator.update(far), lg::FixVerdict::HeadingOutOfRange);
  far.heading_rad = -1e6 - 2.0 * lg::kPi;
  EXPECT_EQ(estimator.update(far), lg::FixVerdict::HeadingOutOfRange);
  EXPECT_FALSE(estimator.initialized());
  EXPECT_EQ(estimator.rejected(), 4);
  for (int k = 1; k < 40; ++k) {  // North at 3 m/s, 5 Hz
    lg::TargetFix f;
    f.received_s = 0.2 * k;
    f.north_m = 0.6 * k;
    f.has_velocity = true;
    f.vel_north_mps = 3.0;
    EXPECT_EQ(estimator.update(f), k == 1 ? lg::FixVerdict::Started : lg::FixVerdict::Used) << k;
  }
  lg::TargetEstimate e;
  ASSERT_EQ(estimator.at(8.0, e), lg::Result::Ok);
  EXPECT_TRUE(lg::all_finite(e));
  EXPECT_NEAR(e.north_m, 24.0, 0.05);
  EXPECT_TRUE(estimator.covariance().allFinite());
  lg::TargetFix heading = lg::TargetFix{};
  heading.received_s = 8.0;
  heading.north_m = 24.0;
  heading.has_heading = true;
  heading.heading_rad = 2.0 * lg::kPi - 0.01;  // [0, 2 pi): 0.01 rad off North, a heading
  EXPECT_EQ(estimator.update(heading), lg::FixVerdict::Used);
  heading.heading_rad = 20.0 * lg::kPi + 0.01;  // unwrapped, ten turns on: a heading too
  EXPECT_EQ(estimator.update(heading), lg::FixVerdict::Used);
}

TEST(TargetEstimator, NoFiniteFixLeavesItNonFinite) {
  // Issue 23, row 6: hostile finite fixes (1e300, -3.4e38, 1e308, gaps of 1e300 s, ages of their own) in any
  // order: the state and covariance stay finite, and at() gives finite fields or its own error.
  // (tests/python/test_estimator.py's hypothesis property does this at random on both twins.)
  const double hostile[] = {0.0, 1.0, -2.5, 1e300, -1e300, -3.4e38, 3.4e38, 1e308, -1e308, 1e7, -1e7,
                            9.99e6, 999.0, -1e3, 1e6, 4.0 * lg::kPi, 1e-300, 5e-324, 123.456, -7.0, 0.2};
  constexpr int kCount = static_cast<int>(sizeof(hostile) / sizeof(hostile[0]));
  std::uint64_t seed = 20261214;
  auto pick = [&]() {
    seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
    return hostile[(seed >> 33) % kCount];
  };
  for (int run = 0; run < 200; ++run) {
    lg::TargetEstimator estimator;
    double t = 0.0;
    for (int k = 0; k < 40; ++k) {
      lg::TargetFix f;
      const double dt = (seed >> 20) % 3 == 0 ? pick() : 0.2;
      t = std::isfinite(t + dt) ? t + dt : dt;
      f.received_s = t;
      f.north_m = (seed >> 24) % 2 != 0 ? pick() : 0.6 * k;
      f.east_m = (seed >> 25) % 2 != 0 ? pick() : 0.0;
      f.has_velocity = (seed >> 26) % 2 != 0;
      f.vel_north_mps = (seed >> 27) % 2 != 0 ? pick() : 3.0;
      f.vel_east_mps = pick();
      f.has_heading = (seed >> 28) % 2 != 0;
      f.heading_rad = pick();
      f.has_age = (seed >> 29) % 4 == 0;
      f.age_s = pick();
      estimator.update(f);
      ASSERT_TRUE(estimator.state().allFinite()) << run << " " << k;
      ASSERT_TRUE(estimator.covariance().allFinite()) << run << " " << k;
      lg::TargetEstimate e;
      if (estimator.at(t, e) == lg::Result::Ok) {
        ASSERT_TRUE(lg::all_finite(e)) << run << " " << k;
      }
      pick();
    }
  }
}

TEST(TargetEstimator, CovarianceStaysSymmetricAndPositive) {
  // Without beta and u (bias_sigma_m, drift_sigma_mps 0) their rows stay zero: the motion's block is positive. With
  // them and relative fixes among the absolute ones (every fourth), the whole covariance is.
  const Circle circle{4.0, 0.3, 0.0};
  for (const double bias_sigma_m : {0.0, 2.0}) {
    lg::TargetEstimatorConfig config;
    config.bias_sigma_m = bias_sigma_m;
    config.drift_sigma_mps = bias_sigma_m > 0.0 ? 0.1 : 0.0;
    lg::TargetEstimator estimator(config);
    for (int k = 0; k < 3000; ++k) {
      lg::TargetFix fix = circle.fix(0.1 * k, 0.0, k % 2 == 0, k % 3 == 0);
      fix.relative = bias_sigma_m > 0.0 && k % 4 == 0;
      EXPECT_GE(static_cast<int>(estimator.update(fix)), 0) << k;
    }
    const lg::TargetEstimator::Covariance& p = estimator.covariance();
    EXPECT_LT((p - p.transpose()).cwiseAbs().maxCoeff(), 1e-15);
    const int n = bias_sigma_m > 0.0 ? lg::TargetEstimator::kStates : 8;
    const Eigen::MatrixXd block = p.topLeftCorner(n, n);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(block);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0) << bias_sigma_m;
    if (bias_sigma_m == 0.0) {
      EXPECT_EQ(p.bottomRows(4).cwiseAbs().maxCoeff(), 0.0);
    }
  }
}

TEST(TargetEstimator, ValidationNamesTheField) {
  const char* fields[] = {"latency_s", "accel_noise", "turn_snap_noise", "pos_sigma_m", "vel_sigma_mps",
                          "heading_sigma_rad", "gate_pos_m", "gate_vel_mps", "gate_heading_rad", "reset_after_s",
                          "max_prediction_s", "bias_sigma_m", "bias_tau_s", "drift_sigma_mps", "drift_tau_s",
                          "relative_pos_sigma_m"};
  for (int i = 0; i < 16; ++i) {
    for (const double bad : {-1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
      lg::TargetEstimatorConfig c;
      double* members[] = {&c.latency_s,     &c.accel_noise,  &c.turn_snap_noise,  &c.pos_sigma_m,
                           &c.vel_sigma_mps, &c.heading_sigma_rad, &c.gate_pos_m, &c.gate_vel_mps,
                           &c.gate_heading_rad, &c.reset_after_s, &c.max_prediction_s, &c.bias_sigma_m,
                           &c.bias_tau_s, &c.drift_sigma_mps, &c.drift_tau_s, &c.relative_pos_sigma_m};
      *members[i] = bad;
      const lg::ConfigCheck check = lg::validate_target_estimator_config(c);
      EXPECT_EQ(check.code, lg::Result::ErrorInvalidConfig) << fields[i];
      EXPECT_STREQ(check.field, fields[i]);
      lg::TargetEstimator estimator(c);
      EXPECT_FALSE(estimator.ok());
      EXPECT_EQ(estimator.update(lg::TargetFix{}), lg::FixVerdict::InvalidConfig);
      lg::TargetEstimate e;
      EXPECT_EQ(estimator.at(0.0, e), lg::Result::ErrorInvalidConfig);
    }
  }
  lg::TargetEstimatorConfig zero_horizon;
  zero_horizon.max_prediction_s = 0.0;
  EXPECT_STREQ(lg::validate_target_estimator_config(zero_horizon).field, "max_prediction_s");
  // Bounded where a larger value overflows the filter: 60 s of prediction at most (a longer one, 1e300 s, cast its
  // RK4 step count to int: undefined), and noises whose squares stay far from overflow.
  lg::TargetEstimatorConfig far_horizon;
  far_horizon.max_prediction_s = 60.5;
  EXPECT_STREQ(lg::validate_target_estimator_config(far_horizon).field, "max_prediction_s");
  far_horizon.max_prediction_s = 60.0;
  EXPECT_EQ(lg::validate_target_estimator_config(far_horizon).code, lg::Result::Ok);
  lg::TargetEstimatorConfig loud;
  loud.pos_sigma_m = 1e200;  // its square was inf in the covariance the filter starts from
  EXPECT_STREQ(lg::validate_target_estimator_config(loud).field, "pos_sigma_m");
  loud = lg::TargetEstimatorConfig{};
  loud.accel_noise = 1e200;
  EXPECT_STREQ(lg::validate_target_estimator_config(loud).field, "accel_noise");
  EXPECT_EQ(lg::validate_target_estimator_config(lg::TargetEstimatorConfig{}).code, lg::Result::Ok);
}
