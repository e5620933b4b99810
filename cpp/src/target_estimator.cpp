#include "landguide/target_estimator.hpp"

#include <Eigen/LU>
#include <cmath>
#include <limits>

#include "config_checker.hpp"

namespace landguide {

namespace {

using State = TargetEstimator::StateVector;
using Cov = TargetEstimator::Covariance;
constexpr int kN = TargetEstimator::kStates;
constexpr double kTwoPi = 2.0 * kPi;
constexpr double kMaxRk4Step_s = 0.05;

// Innovation gate: chi-square quantiles at a false-rejection probability of 1e-6 (two degrees of freedom:
// -2 ln p; one: the square of the normal quantile), for the position pair, the velocity pair and the heading.
const double kGateChi2Two = -2.0 * std::log(1e-6);
constexpr double kGateChi2One = 4.8916 * 4.8916;

constexpr int kBias = 8;  // beta_n, beta_e: the last two states

// The motion's right-hand side (the header's equations; beta decays apart, exactly: propagate()).
State model_rate(const State& x) noexcept {
  const double v = x(2), alpha = x(3);
  State f;
  f << v * std::cos(alpha), v * std::sin(alpha), x(5), x(4), x(6), 0.0, x(7), 0.0, 0.0, 0.0;
  return f;
}

// RK4 over dt, split so that no step exceeds 0.05 s; beta times exp(-dt / tau).
State propagate(State x, double dt, double bias_tau_s) noexcept {
  const double decay = std::exp(-std::abs(dt) / bias_tau_s);
  const int steps = std::max(1, static_cast<int>(std::ceil(std::abs(dt) / kMaxRk4Step_s)));
  const double h = dt / steps;
  for (int i = 0; i < steps; ++i) {
    const State k1 = model_rate(x);
    const State k2 = model_rate(x + h / 2 * k1);
    const State k3 = model_rate(x + h / 2 * k2);
    const State k4 = model_rate(x + h * k3);
    x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  x.segment<2>(kBias) *= decay;
  return x;
}

// d(model_rate)/dx.
Cov model_jacobian(const State& x) noexcept {
  const double v = x(2), alpha = x(3);
  Cov j = Cov::Zero();
  j(0, 2) = std::cos(alpha);
  j(0, 3) = -v * std::sin(alpha);
  j(1, 2) = std::sin(alpha);
  j(1, 3) = v * std::cos(alpha);
  j(2, 5) = 1.0;
  j(3, 4) = 1.0;
  j(4, 6) = 1.0;
  j(6, 7) = 1.0;
  return j;
}

// A fix's measurement rows against a state: position (2; an absolute fix's is n + beta_n, e + beta_e), then velocity
// (2) and heading (1) where given.
constexpr int kMaxRows = 5;
using Rows = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxRows, 1>;
using RowsH = Eigen::Matrix<double, Eigen::Dynamic, kN, Eigen::RowMajor, kMaxRows, kN>;
using RowsS = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxRows, kMaxRows>;

struct Block {
  int first = 0;  // its first row
  int rows = 0;
  double sigma = 0.0;
  double gate_floor = 0.0;
};

struct Measurement {
  Rows residual;
  RowsH h;
  Block blocks[3];
  int block_count = 0;
};

void measure(const TargetFix& fix, const State& x, double pos_sigma, const double (&sigma)[3],
             const TargetEstimatorConfig& c, Measurement& m) noexcept {
  const int rows = 2 + (fix.has_velocity ? 2 : 0) + (fix.has_heading ? 1 : 0);
  m.residual.resize(rows);
  m.h.setZero(rows, kN);
  const double v = x(2), alpha = x(3);
  const double bias = fix.relative ? 0.0 : 1.0;
  m.residual(0) = fix.north_m - (x(0) + bias * x(kBias));
  m.residual(1) = fix.east_m - (x(1) + bias * x(kBias + 1));
  m.h(0, 0) = 1.0;
  m.h(1, 1) = 1.0;
  m.h(0, kBias) = bias;
  m.h(1, kBias + 1) = bias;
  m.blocks[0] = Block{0, 2, pos_sigma, c.gate_pos_m};
  m.block_count = 1;
  int row = 2;
  if (fix.has_velocity) {
    const double ca = std::cos(alpha), sa = std::sin(alpha);
    m.residual(row) = fix.vel_north_mps - v * ca;
    m.residual(row + 1) = fix.vel_east_mps - v * sa;
    m.h(row, 2) = ca;
    m.h(row, 3) = -v * sa;
    m.h(row + 1, 2) = sa;
    m.h(row + 1, 3) = v * ca;
    m.blocks[m.block_count++] = Block{row, 2, sigma[1], c.gate_vel_mps};
    row += 2;
  }
  if (fix.has_heading) {
    m.residual(row) = std::remainder(fix.heading_rad - alpha, kTwoPi);
    m.h(row, 3) = 1.0;
    m.blocks[m.block_count++] = Block{row, 1, sigma[2], c.gate_heading_rad};
  }
}

// Whether a fix fails the innovation gate, block by block, against the predicted covariance p.
bool fails_gate(const Measurement& m, const Cov& p) noexcept {
  for (int b = 0; b < m.block_count; ++b) {
    const Block& blk = m.blocks[b];
    const auto r = m.residual.segment(blk.first, blk.rows);
    if (!(r.cwiseAbs().maxCoeff() > blk.gate_floor)) continue;
    const auto h = m.h.middleRows(blk.first, blk.rows);
    RowsS s = h * p * h.transpose();
    s.diagonal().array() += blk.sigma * blk.sigma;
    // A residual of 1e308 overflows: an inf or NaN statistic is gated too.
    const double nis = r.dot(s.partialPivLu().solve(r));
    const double quantile = blk.rows == 2 ? kGateChi2Two : kGateChi2One;
    if (!(nis <= quantile)) return true;
  }
  return false;
}

bool fix_finite(const TargetFix& f) noexcept {
  bool finite = std::isfinite(f.received_s) && std::isfinite(f.north_m) && std::isfinite(f.east_m);
  if (f.has_pos_sigma) finite = finite && std::isfinite(f.pos_sigma_m);
  if (f.has_velocity) finite = finite && std::isfinite(f.vel_north_mps) && std::isfinite(f.vel_east_mps);
  if (f.has_heading) finite = finite && std::isfinite(f.heading_rad);
  return finite;
}

// A finite fix's fields against what a vehicle can have: Used (in range) or the OutOfRange verdict naming them.
FixVerdict fix_in_range(const TargetFix& f) noexcept {
  constexpr double pos = TargetEstimator::kMaxFixPosition_m, speed = TargetEstimator::kMaxFixSpeed_mps;
  if (std::abs(f.north_m) > pos || std::abs(f.east_m) > pos) return FixVerdict::PositionOutOfRange;
  if (f.has_velocity && (std::abs(f.vel_north_mps) > speed || std::abs(f.vel_east_mps) > speed)) {
    return FixVerdict::VelocityOutOfRange;
  }
  if (f.has_heading && std::abs(f.heading_rad) > TargetEstimator::kMaxFixHeading_rad) {
    return FixVerdict::HeadingOutOfRange;
  }
  if (f.has_pos_sigma && !(f.pos_sigma_m >= 0.0 && f.pos_sigma_m <= TargetEstimator::kMaxFixSigma_m)) {
    return FixVerdict::SigmaOutOfRange;
  }
  return FixVerdict::Used;
}

// A state and covariance the filter can go on from: finite, and the state within the envelope.
bool sane(const State& x, const Cov& p) noexcept {
  return x.allFinite() && p.allFinite() && x.cwiseAbs().maxCoeff() <= TargetEstimator::kStateEnvelope;
}

}  // namespace

bool all_finite(const TargetEstimate& d) noexcept {
  return std::isfinite(d.north_m) && std::isfinite(d.east_m) && std::isfinite(d.v_t) && std::isfinite(d.alpha_t) &&
         std::isfinite(d.v_t_dot) && std::isfinite(d.alpha_t_dot) && std::isfinite(d.alpha_t_ddot);
}

ConfigCheck validate_target_estimator_config(const TargetEstimatorConfig& c) noexcept {
  return detail::check_params(c);
}

TargetEstimator::TargetEstimator(const TargetEstimatorConfig& config) noexcept
    : config_(config), check_(validate_target_estimator_config(config)) {
  sigma_[0] = std::max(config.pos_sigma_m, 1e-3);
  sigma_[1] = std::max(config.vel_sigma_mps, 1e-3);
  sigma_[2] = std::max(config.heading_sigma_rad, 1e-4);
  reset();
}

void TargetEstimator::reset() noexcept {
  x_.setZero();
  p_.setIdentity();
  initialized_ = false;
  t_s_ = -std::numeric_limits<double>::infinity();
  last_measurement_s_ = -std::numeric_limits<double>::infinity();
  last_relative_s_ = -std::numeric_limits<double>::infinity();
  gated_run_ = false;
  gated_since_s_ = 0.0;
  gated_ = resets_ = gap_restarts_ = divergence_restarts_ = rejected_ = relative_used_ = 0;
}

void TargetEstimator::predict(double dt, State& x, Cov& p) const noexcept {
  if (!(dt > 0.0)) return;
  Cov f = Cov::Identity() + model_jacobian(x) * dt;  // first order, at the state before the step
  const double decay = std::exp(-dt / config_.bias_tau_s);
  f(kBias, kBias) = f(kBias + 1, kBias + 1) = decay;  // beta's, exact
  p = f * p * f.transpose();
  // White noise on a' and omega_ddot': the integrated (discrete) noise of random walks on a and omega_ddot.
  p(5, 5) += config_.accel_noise * config_.accel_noise * dt;
  p(7, 7) += config_.turn_snap_noise * config_.turn_snap_noise * dt;
  // beta's: what keeps its steady variance at bias_sigma_m^2.
  const double bias_q = config_.bias_sigma_m * config_.bias_sigma_m * (1.0 - decay * decay);
  p(kBias, kBias) += bias_q;
  p(kBias + 1, kBias + 1) += bias_q;
  x = propagate(x, dt, config_.bias_tau_s);
}

double TargetEstimator::pos_sigma(const TargetFix& fix) const noexcept {
  if (fix.has_pos_sigma) return std::max(fix.pos_sigma_m, 1e-3);
  return fix.relative ? std::max(config_.relative_pos_sigma_m, 1e-3) : sigma_[0];
}

void TargetEstimator::start(const TargetFix& fix, double taken_s, bool keep_bias) noexcept {
  // beta: kept across a restart of the motion (the receivers did not change), predicted to the fix; else the prior.
  const double prior = config_.bias_sigma_m * config_.bias_sigma_m;
  Eigen::Vector2d beta = Eigen::Vector2d::Zero();
  Eigen::Matrix2d p_beta = prior * Eigen::Matrix2d::Identity();
  if (keep_bias && taken_s >= t_s_ && sane(x_, p_)) {
    const double decay = std::exp(-(taken_s - t_s_) / config_.bias_tau_s);
    const Eigen::Vector2d kept = decay * x_.segment<2>(kBias);
    const Eigen::Matrix2d kept_p = decay * decay * p_.block<2, 2>(kBias, kBias) +
                                   prior * (1.0 - decay * decay) * Eigen::Matrix2d::Identity();
    if (kept.allFinite() && kept_p.allFinite() && kept.cwiseAbs().maxCoeff() <= kStateEnvelope) {
      beta = kept;
      p_beta = kept_p;
    }
  }
  double speed = 0.0;
  double heading = fix.has_heading ? fix.heading_rad : 0.0;
  if (fix.has_velocity) {
    speed = std::hypot(fix.vel_north_mps, fix.vel_east_mps);
    if (speed > 0.2) heading = std::atan2(fix.vel_east_mps, fix.vel_north_mps);
  }
  // An absolute fix puts the position at the fix less beta: its variance has beta's in it, and the two correlate.
  const double bias = fix.relative ? 0.0 : 1.0;
  x_ << fix.north_m - bias * beta(0), fix.east_m - bias * beta(1), speed, heading, 0.0, 0.0, 0.0, 0.0, beta(0),
      beta(1);
  const double s = pos_sigma(fix), s2 = s * s;
  p_.setZero();
  p_.diagonal() << s2, s2, 1.0, 0.5, 0.1, 0.5, 0.05, 0.1, 0.0, 0.0;
  p_.block<2, 2>(0, 0) += bias * p_beta;
  p_.block<2, 2>(0, kBias) = -bias * p_beta;
  p_.block<2, 2>(kBias, 0) = -bias * p_beta;
  p_.block<2, 2>(kBias, kBias) = p_beta;
  t_s_ = last_measurement_s_ = taken_s;
  if (fix.relative) {
    last_relative_s_ = taken_s;
    ++relative_used_;
  }
  initialized_ = true;
}

FixVerdict TargetEstimator::update(const TargetFix& fix) noexcept {
  if (!ok()) {
    ++rejected_;
    return FixVerdict::InvalidConfig;
  }
  if (!fix_finite(fix)) {
    ++rejected_;
    return FixVerdict::NonFinite;
  }
  const double taken = fix.received_s - (fix.has_age ? fix.age_s : config_.latency_s);
  if (!std::isfinite(taken)) {
    ++rejected_;
    return FixVerdict::NonFinite;
  }
  const FixVerdict range = fix_in_range(fix);
  if (range != FixVerdict::Used) {
    ++rejected_;
    return range;
  }
  if (taken < t_s_) {
    ++rejected_;
    return FixVerdict::OutOfOrder;
  }
  FixVerdict verdict = FixVerdict::Used;
  bool keep_bias = false;  // a restart for a gap or the gate keeps beta: the receivers did not change
  if (initialized_ && taken - t_s_ > config_.max_prediction_s) {
    ++gap_restarts_;  // the model is not trusted across the gap: start again from this fix
    initialized_ = false;
    keep_bias = true;
    verdict = FixVerdict::Restarted;
  }
  // The state and covariance predicted to the fix's time, and the fix against them: judged by the gate, then used.
  State x = x_;
  Cov p = p_;
  Measurement m;
  if (initialized_) {
    predict(taken - t_s_, x, p);
    if (!sane(x, p)) {
      ++divergence_restarts_;  // the prediction overflowed: nothing to judge the fix against
      initialized_ = false;
      verdict = FixVerdict::Restarted;
    }
  }
  if (initialized_) {
    measure(fix, x, pos_sigma(fix), sigma_, config_, m);
    if (fails_gate(m, p)) {
      if (!gated_run_) {
        gated_run_ = true;
        gated_since_s_ = taken;
      }
      if (taken - gated_since_s_ < config_.reset_after_s) {
        ++gated_;
        ++rejected_;
        return FixVerdict::Gated;
      }
      ++resets_;  // gated for reset_after_s: start again from this fix
      initialized_ = false;
      keep_bias = true;
      verdict = FixVerdict::Restarted;
    }
  }
  gated_run_ = false;
  if (!initialized_) {
    start(fix, taken, keep_bias);
    return verdict == FixVerdict::Restarted ? verdict : FixVerdict::Started;
  }
  x_ = x;
  p_ = p;
  t_s_ = taken;
  const int rows = static_cast<int>(m.residual.size());
  Rows noise(rows);
  for (int b = 0; b < m.block_count; ++b) {
    noise.segment(m.blocks[b].first, m.blocks[b].rows).setConstant(m.blocks[b].sigma * m.blocks[b].sigma);
  }
  RowsS s = m.h * p_ * m.h.transpose();
  s.diagonal() += noise;
  const Eigen::Matrix<double, kN, Eigen::Dynamic, 0, kN, kMaxRows> gain = p_ * m.h.transpose() * s.inverse();
  x_ += gain * m.residual;
  p_ = (Cov::Identity() - gain * m.h) * p_;
  p_ = 0.5 * (p_ + p_.transpose()).eval();
  x_(3) = std::remainder(x_(3), kTwoPi);  // v may go negative: a vehicle backing up
  last_measurement_s_ = taken;
  if (!sane(x_, p_)) {  // the update overflowed (an ill-conditioned covariance): start again from the fix
    ++divergence_restarts_;
    start(fix, taken, false);
    return FixVerdict::Restarted;
  }
  if (fix.relative) {
    last_relative_s_ = taken;
    ++relative_used_;
  }
  return verdict;
}

Result TargetEstimator::at(double t_s, TargetEstimate& out) const noexcept {
  out = TargetEstimate{};
  if (!ok()) return Result::ErrorInvalidConfig;
  if (!initialized_) return Result::ErrorNoMeasurement;
  if (!std::isfinite(t_s)) return Result::ErrorNonFiniteInput;
  if (t_s - t_s_ > config_.max_prediction_s) return Result::ErrorStaleEstimate;
  const State x = t_s > t_s_ ? propagate(x_, t_s - t_s_, config_.bias_tau_s) : x_;
  double v = x(2), alpha = x(3), v_dot = x(5);
  if (v < -0.05) {  // clearly backing up: the law's v_t >= 0 along the direction of motion
    v = -v;
    alpha += kPi;
    v_dot = -v_dot;
  }
  out.t_s = t_s;
  out.north_m = x(0);
  out.east_m = x(1);
  out.v_t = std::max(v, 0.0);
  out.alpha_t = std::remainder(alpha, kTwoPi);
  out.v_t_dot = v_dot;
  out.alpha_t_dot = x(4);
  out.alpha_t_ddot = x(6);
  out.age_s = t_s - last_measurement_s_;
  out.bias_north_m = x(kBias);
  out.bias_east_m = x(kBias + 1);
  out.relative_age_s = t_s - last_relative_s_;  // inf before a relative fix
  return Result::Ok;
}

}  // namespace landguide
