// The sensors (sensors.hpp): the GNSS error's Gauss-Markov bias, the downward camera and the RTK moving baseline.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "landguide/landing_sim.hpp"
#include "landguide/sensors.hpp"

namespace lg = landguide;
using Eigen::Vector3d;

namespace {

constexpr double kDeg = lg::kPi / 180.0;

// Sample variance and lag-1 correlation of one axis of the bias, sampled every dt_s (n samples).
void bias_statistics(double dt_s, int n, double& variance, double& lag1) {
  lg::GnssErrorConfig c;
  c.bias_sigma_m = 1.5;
  c.bias_tau_s = 60.0;
  lg::GnssError g(c, 7);
  std::vector<double> x(static_cast<std::size_t>(n));
  Vector3d e;
  for (int k = 0; k < n; ++k) {
    ASSERT_EQ(g.sample(dt_s * k, e), lg::Result::Ok);
    x[static_cast<std::size_t>(k)] = g.bias_ned().x();
    ASSERT_EQ(e, g.bias_ned());  // no white noise configured
  }
  double sum = 0.0, sum2 = 0.0, cross = 0.0;
  for (int k = 0; k < n; ++k) {
    sum += x[static_cast<std::size_t>(k)];
    sum2 += x[static_cast<std::size_t>(k)] * x[static_cast<std::size_t>(k)];
    if (k > 0) cross += x[static_cast<std::size_t>(k)] * x[static_cast<std::size_t>(k - 1)];
  }
  const double mean = sum / n;
  variance = sum2 / n - mean * mean;
  lag1 = (cross / (n - 1) - mean * mean) / variance;
}

}  // namespace

TEST(GnssError, SteadySigmaAndCorrelationForAnyStep) {
  // The exact discretisation keeps the steady variance sigma^2 and the correlation e^(-dt/tau) whatever the step:
  // an Euler step (q = sqrt(2 dt / tau)) would give 1.9x the variance at dt = 60 s.
  for (const double dt : {0.2, 60.0}) {
    double variance = 0.0, lag1 = 0.0;
    bias_statistics(dt, dt < 1.0 ? 400000 : 40000, variance, lag1);
    SCOPED_TRACE(dt);
    EXPECT_NEAR(std::sqrt(variance), 1.5, 0.1);
    EXPECT_NEAR(lag1, std::exp(-dt / 60.0), 0.02);
  }
}

TEST(GnssError, WhiteNoiseOnTopOfTheBiasAndDown) {
  lg::GnssErrorConfig c;
  c.bias_sigma_m = 1.0;
  c.white_sigma_m = 0.3;
  c.bias_sigma_d_m = 0.0;
  c.white_sigma_d_m = 0.0;
  lg::GnssError g(c, 3);
  Vector3d e;
  double sum2 = 0.0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    ASSERT_EQ(g.sample(0.01 * k, e), lg::Result::Ok);
    sum2 += (e - g.bias_ned()).head<2>().squaredNorm();
    EXPECT_EQ(e.z(), 0.0);  // Down off
  }
  EXPECT_NEAR(std::sqrt(sum2 / (2 * n)), 0.3, 0.01);
}

TEST(GnssError, DeterministicFromItsSeedAndHeldBackwards) {
  lg::GnssErrorConfig c;
  c.bias_sigma_m = 1.5;
  lg::GnssError a(c, 11), b(c, 11), other(c, 12);
  Vector3d ea, eb, eo;
  for (int k = 0; k < 50; ++k) {
    a.sample(k * 0.2, ea);
    b.sample(k * 0.2, eb);
    other.sample(k * 0.2, eo);
    ASSERT_EQ(ea, eb);
  }
  EXPECT_NE(ea, eo);
  const Vector3d held = a.bias_ned();
  a.sample(1.0, ea);  // before the last: the bias stays
  EXPECT_EQ(a.bias_ned(), held);
  a.reset(11);
  b.reset(11);
  a.sample(0.0, ea);
  b.sample(0.0, eb);
  EXPECT_EQ(ea, eb);
}

TEST(GnssError, RefusesNonFiniteTimeAndNamesABadField) {
  lg::GnssError g;
  Vector3d e(1.0, 2.0, 3.0);
  EXPECT_EQ(g.sample(std::nan(""), e), lg::Result::ErrorNonFiniteInput);
  EXPECT_EQ(e, Vector3d::Zero());
  lg::GnssErrorConfig c;
  c.bias_tau_s = 0.0;
  lg::GnssError bad(c);
  EXPECT_FALSE(bad.ok());
  EXPECT_STREQ(bad.config_check().field, "bias_tau_s");
  EXPECT_EQ(bad.sample(0.0, e), lg::Result::ErrorInvalidConfig);
}

TEST(Camera, RateLatencyAndRangeGrowingNoise) {
  lg::CameraConfig c;  // 25 Hz, 75 ms, 1 cm + 0.5 % of range
  lg::Camera cam(c, 5);
  const Vector3d rel(3.0, 4.0, 12.0);  // 13 m away, 22.6 deg off nadir
  lg::RelativeMeasurement m;
  int frames = 0;
  double sum2 = 0.0;
  for (int k = 0; k < 100000; ++k) {  // 1000 s at 100 Hz
    const double t = k * 0.01;
    const lg::SensorStatus s = cam.sample(t, rel, Vector3d::UnitZ(), m);
    if (s == lg::SensorStatus::NotDue) continue;
    ASSERT_EQ(s, lg::SensorStatus::Measured);
    ++frames;
    EXPECT_DOUBLE_EQ(m.taken_s, t);
    EXPECT_NEAR(m.received_s - m.taken_s, 0.075, 1e-12);
    EXPECT_NEAR(m.sigma_m, 0.01 + 0.005 * 13.0, 1e-12);
    sum2 += (m.rel_ned_m - rel).squaredNorm();
  }
  EXPECT_EQ(frames, 25000);
  EXPECT_NEAR(std::sqrt(sum2 / (3.0 * frames)), 0.075, 0.002);
}

TEST(Camera, ViewConeTiltAndRanges) {
  lg::CameraConfig c;
  c.fov_half_angle_rad = 40.0 * kDeg;
  lg::Camera cam(c, 1);
  lg::RelativeMeasurement m;
  double t = 0.0;
  const auto frame = [&](const Vector3d& rel, const Vector3d& axis) {
    t += 1.0;
    return cam.sample(t, rel, axis, m);
  };
  // the deck 45 deg off nadir, forward: out of a level camera's 40 deg cone ...
  const Vector3d ahead(5.0, 0.0, 5.0);
  EXPECT_EQ(frame(ahead, Vector3d::UnitZ()), lg::SensorStatus::OutOfView);
  // ... in view pitched 10 deg nose up (the body's bottom toward it), out of view pitched 10 deg nose down
  EXPECT_EQ(frame(ahead, lg::body_down_axis(0.0, 10.0 * kDeg, 0.0)), lg::SensorStatus::Measured);
  EXPECT_EQ(frame(ahead, lg::body_down_axis(0.0, -10.0 * kDeg, 0.0)), lg::SensorStatus::OutOfView);
  // above the UAV's horizon: never
  EXPECT_EQ(frame(Vector3d(5.0, 0.0, -1.0), Vector3d::UnitZ()), lg::SensorStatus::OutOfView);
  // the ranges (3-D)
  EXPECT_EQ(frame(Vector3d(0.1, 0.1, 0.9), Vector3d::UnitZ()), lg::SensorStatus::TooNear);
  EXPECT_EQ(frame(Vector3d(0.0, 0.0, 31.0), Vector3d::UnitZ()), lg::SensorStatus::TooFar);
  EXPECT_EQ(frame(Vector3d(0.0, 0.0, 29.0), Vector3d::UnitZ()), lg::SensorStatus::Measured);
  // stabilised: the tilt does not matter
  c.stabilised = true;
  lg::Camera gimbal(c, 1);
  EXPECT_EQ(gimbal.sample(0.0, Vector3d(3.0, 0.0, 5.0), lg::body_down_axis(0.0, -30.0 * kDeg, 0.0), m),
            lg::SensorStatus::Measured);
  // a frame not due yet
  EXPECT_EQ(gimbal.sample(0.01, Vector3d(3.0, 0.0, 5.0), Vector3d::UnitZ(), m), lg::SensorStatus::NotDue);
  EXPECT_NEAR(gimbal.next_sample_s(), 0.04, 1e-12);
}

TEST(Camera, DropoutDeterminismAndBadInput) {
  lg::CameraConfig c;
  c.dropout = 0.3;
  lg::Camera a(c, 9), b(c, 9);
  lg::RelativeMeasurement ma, mb;
  int dropped = 0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const lg::SensorStatus sa = a.sample(k * 0.04, Vector3d(1.0, 1.0, 5.0), Vector3d::UnitZ(), ma);
    const lg::SensorStatus sb = b.sample(k * 0.04, Vector3d(1.0, 1.0, 5.0), Vector3d::UnitZ(), mb);
    ASSERT_EQ(sa, sb);
    if (sa == lg::SensorStatus::Measured) ASSERT_EQ(ma.rel_ned_m, mb.rel_ned_m);
    dropped += sa == lg::SensorStatus::Dropout;
  }
  EXPECT_NEAR(static_cast<double>(dropped) / n, 0.3, 0.015);
  EXPECT_EQ(a.sample(1e6, Vector3d(std::nan(""), 0.0, 1.0), Vector3d::UnitZ(), ma), lg::SensorStatus::NonFiniteInput);
  EXPECT_EQ(a.sample(1e6, Vector3d(0.0, 0.0, 5.0), Vector3d::Zero(), ma), lg::SensorStatus::NonFiniteInput);
  c.dropout = 0.0;
  c.min_range_m = 40.0;
  lg::Camera bad(c);
  EXPECT_FALSE(bad.ok());
  EXPECT_STREQ(bad.config_check().field, "min_range_m");
  c.min_range_m = 1.0;
  c.rate_hz = 0.0;
  EXPECT_STREQ(lg::validate_camera_config(c).field, "rate_hz");
}

TEST(RtkBaseline, RateNoiseBaselineAndLosses) {
  lg::RtkBaselineConfig c;  // 5 Hz, 100 ms, 2 cm / 4 cm
  lg::RtkBaseline rtk(c, 2);
  lg::RelativeMeasurement m;
  const Vector3d rel(-20.0, 5.0, 15.0);
  int epochs = 0;
  double sum2_ne = 0.0, sum2_d = 0.0;
  for (int k = 0; k < 50000; ++k) {  // 500 s at 100 Hz
    const lg::SensorStatus s = rtk.sample(k * 0.01, rel, m);
    if (s == lg::SensorStatus::NotDue) continue;
    ASSERT_EQ(s, lg::SensorStatus::Measured);
    ++epochs;
    EXPECT_NEAR(m.received_s - m.taken_s, 0.1, 1e-12);
    sum2_ne += (m.rel_ned_m - rel).head<2>().squaredNorm();
    sum2_d += (m.rel_ned_m.z() - rel.z()) * (m.rel_ned_m.z() - rel.z());
  }
  EXPECT_EQ(epochs, 2500);
  EXPECT_NEAR(std::sqrt(sum2_ne / (2.0 * epochs)), 0.02, 0.001);
  EXPECT_NEAR(std::sqrt(sum2_d / epochs), 0.04, 0.002);
  EXPECT_EQ(rtk.sample(1e4, Vector3d(2000.0, 0.0, 0.0), m), lg::SensorStatus::TooFar);

  // losses at 0.1 / s lasting 2 s on average: lost 0.2 / 1.2 of the time
  c.loss_rate_per_s = 0.1;
  lg::RtkBaseline lossy(c, 4);
  int lost = 0, n = 0;
  for (int k = 0; k < 500000; ++k) {  // 100,000 s at 5 Hz
    const lg::SensorStatus s = lossy.sample(k * 0.2, rel, m);
    ++n;
    lost += s == lg::SensorStatus::FixLost;
    ASSERT_TRUE(s == lg::SensorStatus::Measured || s == lg::SensorStatus::FixLost);
  }
  EXPECT_NEAR(static_cast<double>(lost) / n, 0.2 / 1.2, 0.012);
}

TEST(Sensors, BodyDownAxis) {
  EXPECT_TRUE(lg::body_down_axis(0.0, 0.0, 1.0).isApprox(Vector3d::UnitZ()));
  // nose up: the bottom faces forward (North at yaw 0, East at yaw 90 deg); right wing down: the bottom faces left
  EXPECT_TRUE(lg::body_down_axis(0.0, 0.2, 0.0).isApprox(Vector3d(std::sin(0.2), 0.0, std::cos(0.2))));
  EXPECT_TRUE(lg::body_down_axis(0.0, 0.2, lg::kPi / 2).isApprox(Vector3d(0.0, std::sin(0.2), std::cos(0.2))));
  EXPECT_TRUE(lg::body_down_axis(0.2, 0.0, 0.0).isApprox(Vector3d(0.0, -std::sin(0.2), std::cos(0.2))));
  // accelerating North at g tan(0.2): nose down by 0.2 rad
  const Vector3d a(9.80665 * std::tan(0.2), 0.0, 0.0);
  EXPECT_TRUE(lg::body_down_axis_from_thrust(a).isApprox(lg::body_down_axis(0.0, -0.2, 0.0)));
  EXPECT_TRUE(lg::body_down_axis_from_thrust(Vector3d(std::nan(""), 0.0, 0.0)).isApprox(Vector3d::UnitZ()));
}

TEST(GnssError, SmoothedAsAnEkfReportsIt) {
  // The raw first-order process steps sigma sqrt(2 dt / tau) each sample (3.9 cm at 50 Hz); smoothed over 2 s, a
  // fraction of a millimetre, with nearly the same steady sigma (sigma sqrt(tau / (tau + T)) for a slow bias).
  lg::GnssErrorConfig c;
  c.bias_sigma_m = 1.5;
  c.bias_tau_s = 60.0;
  c.smoothing_tau_s = 2.0;
  lg::GnssError g(c, 21);
  Vector3d e, last;
  double raw_step2 = 0.0, step2 = 0.0, sum2 = 0.0;
  Vector3d raw_last = Vector3d::Zero();
  const int n = 500000;  // 10,000 s at 50 Hz
  for (int k = 0; k < n; ++k) {
    ASSERT_EQ(g.sample(0.02 * k, e), lg::Result::Ok);
    if (k > 0) {
      step2 += (e.x() - last.x()) * (e.x() - last.x());
      raw_step2 += (g.raw_bias_ned().x() - raw_last.x()) * (g.raw_bias_ned().x() - raw_last.x());
    }
    last = e;
    raw_last = g.raw_bias_ned();
    sum2 += e.x() * e.x();
  }
  EXPECT_NEAR(std::sqrt(raw_step2 / (n - 1)), 1.5 * std::sqrt(2.0 * 0.02 / 60.0), 0.002);
  EXPECT_LT(std::sqrt(step2 / (n - 1)), 0.002);
  EXPECT_NEAR(std::sqrt(sum2 / n), 1.5 * std::sqrt(60.0 / 62.0), 0.2);
}

// A landing with a constant GNSS bias (a time constant far longer than the run) on the deck's fixes or the UAV's
// telemetry: the controller lands where its own frame puts the deck, so the contact is the bias off the centre.
TEST(LandingSimGnss, ContactIsOffByTheReceiversRelativeBias) {
  for (const bool deck : {true, false}) {
    SCOPED_TRACE(deck ? "the deck's receiver" : "the UAV's");
    lg::LandingSimConfig c;
    lg::GnssErrorConfig& gnss = deck ? c.deck_gnss : c.uav_gnss;
    gnss.bias_sigma_m = 1.5;
    gnss.bias_tau_s = 1e6;
    c.seed = 3;
    lg::LandingSim sim(c);
    ASSERT_TRUE(sim.ok());
    ASSERT_EQ(sim.run(), lg::LandingSimStop::Landed);
    const lg::LandingSimResult& r = sim.result();
    const double bias_m = std::hypot(r.bias_true_north_m, r.bias_true_east_m);
    ASSERT_GT(bias_m, 0.5);  // this seed's draw: a bias worth seeing
    EXPECT_NEAR(r.contact_offset_m, bias_m, 0.15);
  }
  // off (the default): today's landing, on the centre
  lg::LandingSimConfig c;
  c.seed = 3;
  lg::LandingSim sim(c);
  ASSERT_EQ(sim.run(), lg::LandingSimStop::Landed);
  EXPECT_LT(sim.result().contact_offset_m, 0.15);
  EXPECT_EQ(sim.result().bias_true_north_m, 0.0);
}
