// Hand-written cases for the pure functions of the law, the result codes and the gain-selection helpers.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <limits>
#include <random>
#include <set>
#include <string>

#include "landguide/landguide.hpp"
#include "test_support.hpp"

namespace lg = landguide;
using lg::kPi;
using lg::Result;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

// ---------------------------------------------------------------------------------------------------------------
// wrap_angle: (-pi, pi], +pi stays +pi and -pi becomes +pi.

TEST(WrapAngle, Edges) {
  EXPECT_EQ(lg::wrap_angle(kPi), kPi);
  EXPECT_EQ(lg::wrap_angle(-kPi), kPi);
  EXPECT_EQ(lg::wrap_angle(0.0), 0.0);
  EXPECT_EQ(lg::wrap_angle(2 * kPi), 0.0);
  EXPECT_EQ(lg::wrap_angle(1.0), 1.0);
  EXPECT_EQ(lg::wrap_angle(-1.0), -1.0);
  // Odd multiples of pi land on +pi, never on -pi.
  EXPECT_NEAR(lg::wrap_angle(3 * kPi), kPi, 1e-15);
  EXPECT_NEAR(lg::wrap_angle(-3 * kPi), kPi, 1e-15);
  // Just past +pi wraps to just above -pi; just above -pi stays.
  EXPECT_NEAR(lg::wrap_angle(kPi + 1e-9), -kPi + 1e-9, 1e-15);
  EXPECT_NEAR(lg::wrap_angle(-kPi + 1e-9), -kPi + 1e-9, 1e-15);
  // A large angle: in range and the same direction.
  const double w = lg::wrap_angle(1e6);
  EXPECT_GT(w, -kPi);
  EXPECT_LE(w, kPi);
  EXPECT_NEAR(std::sin(w), std::sin(1e6), 1e-9);
  EXPECT_NEAR(std::cos(w), std::cos(1e6), 1e-9);
}

TEST(WrapAngle, SweepStaysInRangeAndDiffersByWholeTurns) {
  for (double x = -50.0; x <= 50.0; x += 0.0137) {
    const double w = lg::wrap_angle(x);
    ASSERT_GT(w, -kPi) << x;
    ASSERT_LE(w, kPi) << x;
    const double turns = (x - w) / (2 * kPi);
    EXPECT_NEAR(turns, std::round(turns), 1e-12) << x;
  }
}

TEST(WrapAngle, StaysInRangeForHugeAngles) {
  for (double x : {9259516858843662.0, 1e17, -3.3e100, 1.7e308, -1.7976931348623157e308}) {
    const double w = lg::wrap_angle(x);
    EXPECT_GT(w, -kPi) << x;
    EXPECT_LE(w, kPi) << x;
  }
}

// integrate_rates: the paper's Section VI integration, with Algorithm 1's guards held within the period.
TEST(IntegrateRates, EulerStepWrapsHeadingAndHoldsTheGuards) {
  const lg::Limits limits;
  const lg::VelocitySetpoint sp{3.0, 3.1, 0.2};
  const lg::VelocitySetpoint next = lg::integrate_rates(sp, Eigen::Vector3d(1.0, 0.5, -0.1), 0.1, limits);
  EXPECT_DOUBLE_EQ(next.v_p, 3.1);
  EXPECT_DOUBLE_EQ(next.alpha_p, lg::wrap_angle(3.15));
  EXPECT_DOUBLE_EQ(next.gamma, 0.19);
  // v_p does not fall through M1 by integration; above M1 it may fall to M1 but not below.
  EXPECT_DOUBLE_EQ(lg::integrate_rates({0.15, 0.0, 0.0}, Eigen::Vector3d(-10.0, 0, 0), 0.1, limits).v_p, limits.v_p_min);
  EXPECT_DOUBLE_EQ(lg::integrate_rates({0.05, 0.0, 0.0}, Eigen::Vector3d(-10.0, 0, 0), 0.1, limits).v_p, 0.05);
  // |gamma| does not grow past acos(M2) by integration.
  EXPECT_DOUBLE_EQ(lg::integrate_rates({2.0, 0.0, -1.4}, Eigen::Vector3d(0, 0, -1.0), 0.5, limits).gamma,
                   -std::acos(limits.cos_gamma_min));
}

// Issue 11, row 14: a dt_s so large that a rate times it overflows gave an infinite speed and a NaN heading.
TEST(IntegrateRates, AnOverflowingPeriodLeavesTheSetpoint) {
  const lg::VelocitySetpoint sp{3.0, 1.0, 0.2};
  for (const Eigen::Vector3d& u : {Eigen::Vector3d(10.0, 0, 0), Eigen::Vector3d(0, 10.0, 0), Eigen::Vector3d(0, 0, -10.0)}) {
    const lg::VelocitySetpoint next = lg::integrate_rates(sp, u, 1e308, lg::Limits{});
    EXPECT_EQ(next.v_p, sp.v_p);
    EXPECT_EQ(next.alpha_p, sp.alpha_p);
    EXPECT_EQ(next.gamma, sp.gamma);
  }
  const lg::VelocitySetpoint far = lg::integrate_rates(sp, Eigen::Vector3d(0.5, 0, 0), 1e6, lg::Limits{});
  EXPECT_DOUBLE_EQ(far.v_p, 3.0 + 0.5e6);  // large but finite: integrated as asked
}

TEST(IntegrateRates, NonFiniteInputLeavesTheSetpoint) {
  const lg::VelocitySetpoint sp{3.0, 1.0, 0.2};
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    const lg::VelocitySetpoint a = lg::integrate_rates(sp, Eigen::Vector3d(bad, 0, 0), 0.1, lg::Limits{});
    const lg::VelocitySetpoint b = lg::integrate_rates(sp, Eigen::Vector3d(0, 0, 0), bad, lg::Limits{});
    EXPECT_EQ(a.v_p, sp.v_p);
    EXPECT_EQ(b.alpha_p, sp.alpha_p);
  }
}

TEST(VelocityNed, FollowsTheNotesConvention) {
  const Eigen::Vector3d v = lg::velocity_ned({2.0, kPi / 2, kPi / 6});
  EXPECT_NEAR(v.x(), 0.0, 1e-15);
  EXPECT_NEAR(v.y(), 2.0 * std::cos(kPi / 6), 1e-15);
  EXPECT_NEAR(v.z(), -1.0, 1e-15);
}

// odd_power: the real odd root sign(s) |s|^(n/m) (NOTES).
TEST(OddPower, SignAndZero) {
  EXPECT_EQ(lg::odd_power(0.0, 3, 5), 0.0);
  EXPECT_EQ(lg::odd_power(-0.0, 3, 5), 0.0);
  EXPECT_EQ(lg::odd_power(1.0, 3, 5), 1.0);
  EXPECT_EQ(lg::odd_power(-1.0, 3, 5), -1.0);
  EXPECT_NEAR(lg::odd_power(-8.0, 1, 3), -2.0, 1e-15);
  EXPECT_NEAR(lg::odd_power(32.0, 3, 5), 8.0, 1e-14);
  EXPECT_NEAR(lg::odd_power(-32.0, 3, 5), -8.0, 1e-14);
  for (double s : {1e-9, 0.3, 2.5, 1e6}) {
    EXPECT_GT(lg::odd_power(s, 3, 7), 0.0);
    EXPECT_EQ(lg::odd_power(-s, 3, 7), -lg::odd_power(s, 3, 7));
  }
}

// ---------------------------------------------------------------------------------------------------------------
// Algorithm 1, branch by branch, with the paper's constants N = (10, pi/2, pi/2), M1 = 0.1, M2 = 0.15, and
// landguide's turn-around (law.hpp).

namespace {
struct Alg1 {
  Eigen::Vector3d u;
  std::uint32_t flags;
};
// heading = alpha_p - psi (0: flying down the LOS).
Alg1 alg1(double v_p, double gamma, Eigen::Vector3d u, std::uint32_t flags = 0, double heading = 0.0,
          bool turn_around = true) {
  lg::EngagementState s = lgtest::approach_state(20.0);
  s.v_p = v_p;
  s.gamma = gamma;
  s.psi = 0.4;
  s.alpha_p = 0.4 + heading;
  lg::Limits limits;
  limits.turn_around = turn_around;
  lg::apply_algorithm1(s, limits, u, flags);
  return {u, flags};
}
const Eigen::Vector3d kInside(1.0, -0.5, 0.25);
}  // namespace

TEST(Algorithm1, NothingActsInsideTheLimits) {
  const Alg1 r = alg1(5.0, 0.3, kInside);
  EXPECT_EQ(r.u, kInside);
  EXPECT_EQ(r.flags, 0u);
}

TEST(Algorithm1, SpeedGuardOnlyWhenSlowAndDecelerating) {
  Alg1 r = alg1(0.05, 0.0, {-1.0, 0.0, 0.0});  // v_p < M1 and v_p_dot' < 0: v_p_dot' = 0
  EXPECT_EQ(r.u(0), 0.0);
  EXPECT_EQ(r.flags, lg::kFlagGuardSpeed);
  r = alg1(0.05, 0.0, {1.0, 0.0, 0.0});  // accelerating: untouched
  EXPECT_EQ(r.u(0), 1.0);
  EXPECT_EQ(r.flags, 0u);
  r = alg1(0.2, 0.0, {-1.0, 0.0, 0.0});  // fast enough: untouched
  EXPECT_EQ(r.u(0), -1.0);
  EXPECT_EQ(r.flags, 0u);
  r = alg1(0.1, 0.0, {-1.0, 0.0, 0.0});  // v_p == M1 is not below M1
  EXPECT_EQ(r.u(0), -1.0);
  EXPECT_EQ(r.flags, 0u);
}

TEST(Algorithm1, FlightPathGuardOnlyWhenSteepAndSteepening) {
  // cos(1.5) = 0.07 < M2. gamma_dot' gamma > 0 (steepening): gamma_dot' = 0.
  Alg1 r = alg1(5.0, 1.5, {0.0, 0.0, 0.5});
  EXPECT_EQ(r.u(2), 0.0);
  EXPECT_EQ(r.flags, lg::kFlagGuardFlightPath);
  r = alg1(5.0, -1.5, {0.0, 0.0, -0.5});
  EXPECT_EQ(r.u(2), 0.0);
  EXPECT_EQ(r.flags, lg::kFlagGuardFlightPath);
  r = alg1(5.0, 1.5, {0.0, 0.0, -0.5});  // levelling off: untouched
  EXPECT_EQ(r.u(2), -0.5);
  EXPECT_EQ(r.flags, 0u);
  r = alg1(5.0, -1.5, {0.0, 0.0, 0.5});
  EXPECT_EQ(r.u(2), 0.5);
  EXPECT_EQ(r.flags, 0u);
  r = alg1(5.0, 0.5, {0.0, 0.0, 0.5});  // cos(0.5) = 0.88 >= M2: untouched
  EXPECT_EQ(r.u(2), 0.5);
  EXPECT_EQ(r.flags, 0u);
}

TEST(Algorithm1, SymmetricClampsAtPlusAndMinusN) {
  const lg::Limits lim;
  const double bound[3] = {lim.v_p_dot_max, lim.alpha_p_dot_max, lim.gamma_dot_max};
  const std::uint32_t bit[3] = {lg::kFlagClampVpDot, lg::kFlagClampAlphaPDot, lg::kFlagClampGammaDot};
  for (int i = 0; i < 3; ++i) {
    SCOPED_TRACE("component " + std::to_string(i));
    for (double sign : {1.0, -1.0}) {
      Eigen::Vector3d u = Eigen::Vector3d::Zero();
      u(i) = sign * 2.0 * bound[i];
      Alg1 r = alg1(5.0, 0.0, u);
      EXPECT_EQ(r.u(i), sign * bound[i]);
      EXPECT_EQ(r.flags, bit[i]);
      u(i) = sign * bound[i];  // |u| == N exactly: no clamp, no flag
      r = alg1(5.0, 0.0, u);
      EXPECT_EQ(r.u(i), sign * bound[i]);
      EXPECT_EQ(r.flags, 0u);
    }
  }
}

TEST(Algorithm1, GuardsActBeforeClampsAndFlagsAreOred) {
  // A guarded component is zeroed before the clamp sees it: no clamp flag.
  Alg1 r = alg1(0.05, 1.5, {-50.0, 0.0, 50.0}, lg::kFlagPhaseSwitched);
  EXPECT_EQ(r.u, Eigen::Vector3d(0.0, 0.0, 0.0));
  EXPECT_EQ(r.flags, lg::kFlagPhaseSwitched | lg::kFlagGuardSpeed | lg::kFlagGuardFlightPath);
}

TEST(Algorithm1, TurnAroundWhenSlowSlowingAndHeadingAway) {
  const double n2 = lg::Limits{}.alpha_p_dot_max;
  // v_p <= M1, v_p_dot' < 0, cos(alpha_p - psi) < 0: alpha_p_dot = +-N2 toward the LOS, no clamp flag.
  Alg1 r = alg1(0.1, 0.0, {-1.0, 0.2, 0.0}, 0, 2.5);  // at M1: turn, but the speed guard needs v_p < M1
  EXPECT_EQ(r.u, Eigen::Vector3d(-1.0, -n2, 0.0));     // psi - alpha_p = -2.5: turn negative
  EXPECT_EQ(r.flags, lg::kFlagTurnAround);
  r = alg1(0.05, 0.0, {-1.0, 0.2, 0.0}, 0, -2.5);
  EXPECT_EQ(r.u, Eigen::Vector3d(0.0, n2, 0.0));
  EXPECT_EQ(r.flags, lg::kFlagTurnAround | lg::kFlagGuardSpeed);
  for (double opposite : {kPi, -kPi}) {  // exactly opposite: +N2
    r = alg1(0.05, 0.0, {-1.0, -0.2, 0.0}, 0, opposite);
    EXPECT_EQ(r.u(1), n2) << opposite;
  }
  // Any condition missing: no turn.
  EXPECT_EQ(alg1(0.05, 0.0, {-1.0, 0.2, 0.0}, 0, 2.5, false).flags, lg::kFlagGuardSpeed);  // turn_around off
  EXPECT_EQ(alg1(0.05, 0.0, {-1.0, 0.2, 0.0}, 0, 1.0).flags, lg::kFlagGuardSpeed);  // heading toward the LOS
  EXPECT_EQ(alg1(0.05, 0.0, {1.0, 0.2, 0.0}, 0, 2.5).flags, 0u);                    // accelerating
  EXPECT_EQ(alg1(0.2, 0.0, {-1.0, 0.2, 0.0}, 0, 2.5).flags, 0u);                    // above M1
  EXPECT_EQ(alg1(0.2, 0.0, {-1.0, 0.2, 0.0}, 0, 2.5).u(1), 0.2);
}

// ---------------------------------------------------------------------------------------------------------------
// det(A) = V_p^2 cos(gamma) (Section III-C; NOTES: the left factor of Eq. matrixformA is unit lower-triangular).

TEST(Matrices, DeterminantIsVpSquaredCosGamma) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> theta_des(0.1, 1.4);
  for (int k = 0; k < 1000; ++k) {
    const lg::EngagementState s = lgtest::random_state(rng);
    lg::LawParams p = lgtest::table1_params(k % 2 == 0 ? lg::Surface::OnePhase : lg::Surface::Phase1);
    p.theta_des = theta_des(rng);
    const lg::Kinematics kin = lg::kinematics(s);
    Eigen::Matrix3d a;
    Eigen::Vector3d b;
    lg::matrices(s, kin, p, lg::sliding_variables(s, kin, p), a, b);
    const double det = s.v_p * s.v_p * std::cos(s.gamma);
    ASSERT_NEAR(a.determinant(), det, 1e-12 * det) << "state " << k;
  }
}

// ---------------------------------------------------------------------------------------------------------------
// check_state: domain and singularity guards, in that order.

TEST(CheckState, NonFiniteFieldIsErrorNonFiniteInput) {
  const lg::SingularityGuards guards;
  for (const auto& f : lgtest::kStateFields) {
    for (double bad : {kNaN, kInf, -kInf}) {
      lg::EngagementState s = lgtest::approach_state(20.0);
      s.*f.member = bad;
      EXPECT_EQ(lg::check_state(s, guards), Result::ErrorNonFiniteInput) << f.name << " = " << bad;
    }
  }
}

TEST(CheckState, OutOfDomainIsErrorInvalidState) {
  const lg::SingularityGuards guards;
  const lg::EngagementState ok = lgtest::approach_state(20.0);
  ASSERT_EQ(lg::check_state(ok, guards), Result::Ok);
  lg::EngagementState s = ok;
  s.r_xy = -1.0;
  EXPECT_EQ(lg::check_state(s, guards), Result::ErrorInvalidState);
  s = ok;
  s.v_p = -1.0;
  EXPECT_EQ(lg::check_state(s, guards), Result::ErrorInvalidState);
  s = ok;
  s.v_t = -0.1;
  EXPECT_EQ(lg::check_state(s, guards), Result::ErrorInvalidState);
  for (double g : {1.6, -1.6, kPi}) {
    s = ok;
    s.gamma = g;
    EXPECT_EQ(lg::check_state(s, guards), Result::ErrorInvalidState) << g;
  }
}

TEST(CheckState, SingularityGuards) {
  lg::SingularityGuards guards;
  const lg::EngagementState ok = lgtest::approach_state(20.0);
  lg::EngagementState s = ok;
  for (double r : {0.0, 0.5e-3}) {
    s.r_xy = r;
    EXPECT_EQ(lg::check_state(s, guards), Result::ErrorRangeTooSmall) << r;
  }
  s.r_xy = guards.r_xy_min_m;  // at the guard: not below it
  EXPECT_EQ(lg::check_state(s, guards), Result::Ok);
  s = ok;
  for (double v : {0.0, 0.5e-3}) {
    s.v_p = v;
    EXPECT_EQ(lg::check_state(s, guards), Result::ErrorSpeedTooSmall) << v;
  }
  s = ok;
  for (double g : {kPi / 2 - 1e-7, -(kPi / 2 - 1e-7), kPi / 2}) {  // cos(gamma) < 1e-6
    s.gamma = g;
    EXPECT_EQ(lg::check_state(s, guards), Result::ErrorFlightPathVertical) << g;
  }
  // The thresholds are the guards', not constants.
  guards.r_xy_min_m = 2.0;
  guards.v_p_min_mps = 1.0;
  guards.cos_gamma_min = 0.5;
  s = ok;
  s.r_xy = 1.5;
  EXPECT_EQ(lg::check_state(s, guards), Result::ErrorRangeTooSmall);
  s = ok;
  s.v_p = 0.9;
  EXPECT_EQ(lg::check_state(s, guards), Result::ErrorSpeedTooSmall);
  s = ok;
  s.gamma = 1.1;  // cos = 0.45
  EXPECT_EQ(lg::check_state(s, guards), Result::ErrorFlightPathVertical);
}

TEST(EvaluateLaw, RefusedStateGivesZeroCommand) {
  const lg::LawParams p = lgtest::table1_params();
  lg::EngagementState s = lgtest::approach_state(20.0);
  s.v_p = 0.0;
  lg::LawOutput out;
  out.u = Eigen::Vector3d::Constant(7.0);
  out.u_raw = Eigen::Vector3d::Constant(7.0);
  out.flags = 99u;
  EXPECT_EQ(lg::evaluate_law(s, p, out), Result::ErrorSpeedTooSmall);
  EXPECT_EQ(out.status, Result::ErrorSpeedTooSmall);
  EXPECT_TRUE(out.u.isZero(0.0));
  EXPECT_TRUE(out.u_raw.isZero(0.0));
  EXPECT_EQ(out.flags, 0u);
}

// ---------------------------------------------------------------------------------------------------------------
// solve_command: U = A^-1 B (Eq. input) with a reciprocal 1-norm condition check; u zero unless Ok.

namespace {
Result solve(const Eigen::Matrix3d& a, Eigen::Vector3d& u, const Eigen::Vector3d& b = {1.0, 2.0, 3.0}) {
  u = Eigen::Vector3d::Constant(7.0);  // solve_command must overwrite it
  return lg::solve_command(a, b, 1e-12, u);
}
}  // namespace

TEST(SolveCommand, SingularNaNAndIllConditionedAreRefused) {
  Eigen::Vector3d u;
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  EXPECT_EQ(solve(a, u), Result::ErrorIllConditioned);
  EXPECT_TRUE(u.isZero(0.0));
  a << 1, 2, 3, 4, 5, 6, 7, 8, 9;  // rank 2
  EXPECT_EQ(solve(a, u), Result::ErrorIllConditioned);
  EXPECT_TRUE(u.isZero(0.0));
  a << 1, 2, 3, 2, 4, 6, 0, 1, 1;  // rank 2, exactly
  EXPECT_EQ(solve(a, u), Result::ErrorIllConditioned);
  EXPECT_TRUE(u.isZero(0.0));
  a = Eigen::Matrix3d::Identity();
  a(1, 2) = kNaN;
  EXPECT_EQ(solve(a, u), Result::ErrorIllConditioned);
  EXPECT_TRUE(u.isZero(0.0));
  a = Eigen::Vector3d(1.0, 1.0, 1e-13).asDiagonal();  // rcond = 1e-13 < 1e-12
  EXPECT_EQ(solve(a, u), Result::ErrorIllConditioned);
  EXPECT_TRUE(u.isZero(0.0));
}

TEST(SolveCommand, SolvesWellConditionedSystems) {
  Eigen::Vector3d u;
  Eigen::Matrix3d a = Eigen::Vector3d(1.0, 1.0, 1e-11).asDiagonal();  // rcond = 1e-11: accepted
  ASSERT_EQ(solve(a, u), Result::Ok);
  EXPECT_NEAR(u(2), 3e11, 1e-3);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  for (int k = 0; k < 100; ++k) {
    a = Eigen::Matrix3d::NullaryExpr([&]() { return d(rng); }) + 3.0 * Eigen::Matrix3d::Identity();
    const Eigen::Vector3d b(d(rng), d(rng), d(rng));
    ASSERT_EQ(solve(a, u, b), Result::Ok);
    EXPECT_LE((a * u - b).cwiseAbs().maxCoeff(), 1e-14);
  }
}

TEST(SolveCommand, OverflowIsErrorNonFiniteCommand) {
  Eigen::Vector3d u;
  const Eigen::Matrix3d a = Eigen::Vector3d(0.5, 1.0, 1.0).asDiagonal();
  const double big = std::numeric_limits<double>::max();
  EXPECT_EQ(solve(a, u, {big, 0.0, 0.0}), Result::ErrorNonFiniteCommand);
  EXPECT_TRUE(u.isZero(0.0));
}

// Inputs near the top of the double range: an error, or a finite command; never a non-finite one. Through the
// law and through a Guidance (whose multi-stage gains are selected from the same state).
TEST(EvaluateLaw, HugeInputsGiveAnErrorOrAFiniteCommand) {
  const lg::LawParams p = lgtest::table1_params();
  int ok = 0, errors = 0;
  for (const auto& f : lgtest::kStateFields) {
    for (double huge : {1e300, -1e300, 1e154, 1.7e308}) {
      lg::EngagementState s = lgtest::approach_state(20.0);
      s.*f.member = huge;
      lg::LawOutput out;
      const Result r = lg::evaluate_law(s, p, out);
      SCOPED_TRACE(std::string(f.name) + " = " + std::to_string(huge) + ": " + lg::result_name(r));
      EXPECT_EQ(out.status, r);
      EXPECT_TRUE(out.u.allFinite());
      EXPECT_TRUE(out.u_raw.allFinite());
      EXPECT_TRUE(out.sliding.allFinite());
      EXPECT_TRUE(std::isfinite(out.kin.r_xy_dot + out.kin.r_z_dot + out.kin.psi_dot + out.kin.theta + out.kin.r));
      if (r == Result::Ok) {
        ++ok;
      } else {
        ++errors;
        EXPECT_TRUE(out.u.isZero(0.0));
        EXPECT_TRUE(out.u_raw.isZero(0.0));
      }
      for (lg::Tuning tuning : {lg::Tuning::Fixed, lg::Tuning::MultiStage}) {
        lg::GuidanceConfig c = lgtest::fixed_config(lg::Scheme::TwoPhase);
        c.tuning = tuning;
        lg::Guidance g(c);
        lg::Command cmd;
        const Result rg = g.step(s, cmd);
        EXPECT_TRUE(std::isfinite(cmd.v_p_dot) && std::isfinite(cmd.alpha_p_dot) && std::isfinite(cmd.gamma_dot));
        EXPECT_TRUE(cmd.u_raw.allFinite());
        if (rg != Result::Ok) {
          EXPECT_TRUE(lgtest::is_zero_command(cmd)) << lg::result_name(rg);
        }
      }
    }
  }
  EXPECT_GT(ok, 0);
  EXPECT_GT(errors, 0);
}

// ---------------------------------------------------------------------------------------------------------------
// Result codes.

TEST(ResultCodes, NamesAndMessagesNonEmptyAndDistinct) {
  const Result all[] = {Result::Ok,
                        Result::ErrorNonFiniteInput,
                        Result::ErrorInvalidState,
                        Result::ErrorRangeTooSmall,
                        Result::ErrorSpeedTooSmall,
                        Result::ErrorFlightPathVertical,
                        Result::ErrorIllConditioned,
                        Result::ErrorNonFiniteCommand,
                        Result::ErrorInvalidConfig};
  std::set<std::string> names, messages;
  for (Result r : all) {
    ASSERT_NE(lg::result_name(r), nullptr);
    ASSERT_NE(lg::result_message(r), nullptr);
    EXPECT_GT(std::strlen(lg::result_name(r)), 0u);
    EXPECT_GT(std::strlen(lg::result_message(r)), 0u);
    names.insert(lg::result_name(r));
    messages.insert(lg::result_message(r));
    EXPECT_EQ(lg::is_ok(r), r == Result::Ok);
  }
  EXPECT_EQ(names.size(), std::size(all));
  EXPECT_EQ(messages.size(), std::size(all));
  EXPECT_STREQ(lg::result_name(Result::Ok), "Ok");
  EXPECT_STREQ(lg::result_name(Result::ErrorRangeTooSmall), "ErrorRangeTooSmall");
  EXPECT_EQ(static_cast<int>(Result::ErrorInvalidConfig), -10);
}

// ---------------------------------------------------------------------------------------------------------------
// Gain-selection helpers (Section III-D).

TEST(GainHelpers, ReachingTimeIsEqTsliding) {
  // t = m/(m-n) |S0|^((m-n)/m) / k: S0 = 32, k = 2, n/m = 3/5 -> 5/2 * 32^(2/5) / 2 = 5.
  EXPECT_NEAR(lg::reaching_time(32.0, 2.0, 3, 5), 5.0, 1e-14);
  EXPECT_NEAR(lg::reaching_time(-32.0, 2.0, 3, 5), 5.0, 1e-14);
  EXPECT_EQ(lg::reaching_time(0.0, 2.0, 3, 5), 0.0);
}

TEST(GainHelpers, ReachingTimeAndGainAreInverses) {
  const int nm[4][2] = {{3, 5}, {1, 3}, {5, 7}, {3, 7}};
  for (const auto& e : nm) {
    for (double s0 : {-40.0, -0.3, 1e-4, 2.0, 150.0}) {
      for (double t : {0.5, 3.0, 80.0}) {
        const double k = lg::reaching_gain(s0, t, e[0], e[1]);
        EXPECT_GT(k, 0.0);
        EXPECT_NEAR(lg::reaching_time(s0, k, e[0], e[1]), t, 1e-13 * t);
        EXPECT_NEAR(lg::reaching_gain(s0, lg::reaching_time(s0, t, e[0], e[1]), e[0], e[1]), t, 1e-13 * t);
      }
    }
  }
}

TEST(GainHelpers, K1SufficientIsThePapersBound) {
  // Eq. (tR1): t_R1 = R_xy0 / (|R_xy_dot0| + k_a R_xy0); k_1 >= m/(m-n) S10^((m-n)/m) (|R_xy_dot0| + k_a R_xy0) / R_xy0.
  const double r0 = 100.0, rdot0 = -4.2, k_a = 0.015, s10 = 2.7;
  EXPECT_NEAR(lg::range_time_lower_bound(r0, rdot0, k_a), 100.0 / 5.7, 1e-12);
  const int nm[3][2] = {{3, 5}, {1, 3}, {5, 7}};
  for (const auto& e : nm) {
    const double n = static_cast<double>(e[0]), m = static_cast<double>(e[1]);
    const double expected = m / (m - n) * std::pow(s10, (m - n) / m) * (std::abs(rdot0) + k_a * r0) / r0;
    EXPECT_NEAR(lg::k1_sufficient(s10, r0, rdot0, k_a, e[0], e[1]), expected, 1e-14 * expected);
    EXPECT_NEAR(lg::k1_sufficient(-s10, r0, -rdot0, k_a, e[0], e[1]), expected, 1e-14 * expected);
    // With that k_1, S1 reaches 0 exactly at the bound t_R1 (Eq. tsliding).
    EXPECT_NEAR(lg::reaching_time(s10, expected, e[0], e[1]), lg::range_time_lower_bound(r0, rdot0, k_a), 1e-12);
  }
}

TEST(GainHelpers, KEqualTimeGivesEqualReachingTimes) {
  // k_i = k_1 (|S_i0| / |S_10|)^((m-n)/m): reaching_time(S_i0, k_i) == reaching_time(S_10, k_1).
  const double k1 = 0.0914, s10 = -3.4;
  for (double si0 : {0.01, -0.7, 5.0, -250.0}) {
    const double ki = lg::k_equal_time(k1, s10, si0, 3, 5);
    EXPECT_NEAR(lg::reaching_time(si0, ki, 3, 5), lg::reaching_time(s10, k1, 3, 5), 1e-12);
  }
}

TEST(GainHelpers, SelectGainsMeetsTheCriteria) {
  // k_a = c / max(r_xy0, floor), k_b, k_c by ratio; k_1..k_3 reach S = 0 at t_R1 / k1_margin unless floored.
  const lg::EngagementState s = lgtest::approach_state(40.0);
  const lg::LawParams p = lgtest::table1_params();
  lg::GainFactors f;
  f.k1_margin = 2.0;
  f.k_min = 1e-6;
  const lg::Gains g = lg::select_gains(s, p, f, 3.0);
  EXPECT_DOUBLE_EQ(g.k_a, 1.5 / 40.0);
  EXPECT_DOUBLE_EQ(g.k_b, 3.0 * g.k_a);
  EXPECT_DOUBLE_EQ(g.k_c, 2.0 * g.k_a);
  lg::LawParams pg = p;
  pg.gains = g;
  const lg::Kinematics kin = lg::kinematics(s);
  const Eigen::Vector3d s0 = lg::sliding_variables(s, kin, pg);
  const double t_r1 = lg::range_time_lower_bound(s.r_xy, kin.r_xy_dot, g.k_a);
  const double k[3] = {g.k_1, g.k_2, g.k_3};
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(lg::reaching_time(s0(i), k[i], 3, 5), t_r1 / 2.0, 1e-12 * t_r1) << i;
  EXPECT_DOUBLE_EQ(lg::select_gains(s, p, f, 80.0).k_a, 1.5 / 80.0);  // below the floor
  f.k_min = 100.0;
  const lg::Gains floored = lg::select_gains(s, p, f, 3.0);
  EXPECT_EQ(floored.k_1, 100.0);
  EXPECT_EQ(floored.k_2, 100.0);
  EXPECT_EQ(floored.k_3, 100.0);
}
