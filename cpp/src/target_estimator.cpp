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

constexpr int kBias = 8;   // beta_n, beta_e
constexpr int kDrift = 10; // u_n, u_e

// The motion's right-hand side (the header's equations; the linear beta and u apart, exactly: Linear).
State model_rate(const State& x) noexcept {
  const double v = x(2), alpha = x(3);
  State f = State::Zero();
  f.head<8>() << v * std::cos(alpha), v * std::sin(alpha), x(5), x(4), x(6), 0.0, x(7), 0.0;
  return f;
}

// The exact transition of the linear part over dt: n' += u, beta' = -beta / bias_tau_s - u, u' = -u / drift_tau_s.
struct Linear {
  double bias_decay, drift_decay;  // beta from beta, u from u
  double bias_from_drift;          // beta from u: -(e^(-b dt) - e^(-a dt)) / (a - b), a = 1/bias_tau, b = 1/drift_tau
  double pos_from_drift;           // n from u: (1 - e^(-b dt)) / b
};
Linear linear(double dt, const TargetEstimatorConfig& c) noexcept {
  const double a = 1.0 / c.bias_tau_s, b = 1.0 / c.drift_tau_s;
  Linear l;
  l.bias_decay = std::exp(-a * dt);
  l.drift_decay = std::exp(-b * dt);
  l.bias_from_drift = std::abs(a - b) > 1e-12 ? -(l.drift_decay - l.bias_decay) / (a - b) : -dt * l.bias_decay;
  l.pos_from_drift = (1.0 - l.drift_decay) / b;
  return l;
}

// RK4 of the motion over dt, split so that no step exceeds 0.05 s; then beta and u, exactly.
State propagate(State x, double dt, const TargetEstimatorConfig& c) noexcept {
  const Linear l = linear(dt, c);
  const Eigen::Vector2d drift = x.segment<2>(kDrift);
  const int steps = std::max(1, static_cast<int>(std::ceil(std::abs(dt) / kMaxRk4Step_s)));
  const double h = dt / steps;
  for (int i = 0; i < steps; ++i) {
    const State k1 = model_rate(x);
    const State k2 = model_rate(x + h / 2 * k1);
    const State k3 = model_rate(x + h / 2 * k2);
    const State k4 = model_rate(x + h * k3);
    x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  x.head<2>() += l.pos_from_drift * drift;
  x.segment<2>(kBias) = l.bias_decay * x.segment<2>(kBias) + l.bias_from_drift * drift;
  x.segment<2>(kDrift) = l.drift_decay * drift;
  return x;
}

// F = I + A with A sparse (the motion's Jacobian times the step and beta's and u's transition): p <- F p F^T by rows
// and columns, in O(nnz n) rather than two dense 12x12 products.
struct SparseStep {
  static constexpr int kMax = 16;
  int row[kMax] = {};
  int col[kMax] = {};
  double a[kMax] = {};
  int count = 0;
  void add(int r, int c, double v) noexcept {
    row[count] = r;
    col[count] = c;
    a[count] = v;
    ++count;
  }
};

void transition(const SparseStep& f, Cov& p) noexcept {
  Cov m = p;  // F p
  for (int k = 0; k < f.count; ++k) m.row(f.row[k]) += f.a[k] * p.row(f.col[k]);
  p = m;  // (F p) F^T
  for (int k = 0; k < f.count; ++k) p.col(f.row[k]) += f.a[k] * m.col(f.col[k]);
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
  constexpr double kNever = -std::numeric_limits<double>::infinity();
  filter_ = Filter{};
  filter_.t_s = filter_.last_measurement_s = filter_.last_relative_s = kNever;
  kept_first_ = kept_count_ = 0;
  dropped_taken_s_ = kNever;
  refused_ = reordered_ = 0;
}

void TargetEstimator::predict(double dt, State& x, Cov& p) const noexcept {
  if (!(dt > 0.0)) return;
  // In the state's own RK4 steps: one first-order transition across a 0.2 s fix interval mis-states the turn-jerk
  // chain's cross terms, and the filter diverged on a straight 10 m/s run with 1 cm fixes (bench_prediction.py).
  const int steps = std::max(1, static_cast<int>(std::ceil(dt / kMaxRk4Step_s)));
  const double h = dt / steps;
  const Linear l = linear(h, config_);  // beta's and u's, exact
  // beta's and u's noise: what keeps their steady variances at bias_sigma_m^2 and drift_sigma_mps^2.
  const double bias_q = config_.bias_sigma_m * config_.bias_sigma_m * (1.0 - l.bias_decay * l.bias_decay);
  const double drift_q = config_.drift_sigma_mps * config_.drift_sigma_mps * (1.0 - l.drift_decay * l.drift_decay);
  for (int step = 0; step < steps; ++step) {
    // the motion's first order (d model_rate / dx, at the state before the step), and beta's and u's exact
    const double v = x(2), ca = std::cos(x(3)), sa = std::sin(x(3));
    SparseStep f;
    f.add(0, 2, ca * h);
    f.add(0, 3, -v * sa * h);
    f.add(1, 2, sa * h);
    f.add(1, 3, v * ca * h);
    f.add(2, 5, h);
    f.add(3, 4, h);
    f.add(4, 6, h);
    f.add(6, 7, h);
    for (int i = 0; i < 2; ++i) {
      f.add(i, kDrift + i, l.pos_from_drift);
      f.add(kBias + i, kBias + i, l.bias_decay - 1.0);
      f.add(kBias + i, kDrift + i, l.bias_from_drift);
      f.add(kDrift + i, kDrift + i, l.drift_decay - 1.0);
    }
    transition(f, p);
    // White noise on a' and omega_ddot': the integrated (discrete) noise of random walks on a and omega_ddot.
    p(5, 5) += config_.accel_noise * config_.accel_noise * h;
    p(7, 7) += config_.turn_snap_noise * config_.turn_snap_noise * h;
    for (int i = 0; i < 2; ++i) {
      p(kBias + i, kBias + i) += bias_q;
      p(kDrift + i, kDrift + i) += drift_q;
    }
    x = propagate(x, h, config_);
  }
}

double TargetEstimator::pos_sigma(const TargetFix& fix) const noexcept {
  if (fix.has_pos_sigma) return std::max(fix.pos_sigma_m, 1e-3);
  return fix.relative ? std::max(config_.relative_pos_sigma_m, 1e-3) : sigma_[0];
}

void TargetEstimator::start(const TargetFix& fix, double taken_s, bool keep_bias) noexcept {
  // beta and u: kept across a restart of the motion (the receivers did not change), predicted to the fix; else
  // their priors.
  Filter& f = filter_;
  using Vector4 = Eigen::Matrix<double, 4, 1>;
  using Matrix4 = Eigen::Matrix<double, 4, 4>;
  Vector4 prior = Vector4::Zero();
  prior << config_.bias_sigma_m, config_.bias_sigma_m, config_.drift_sigma_mps, config_.drift_sigma_mps;
  prior = prior.cwiseProduct(prior);
  Vector4 kept_x = Vector4::Zero();  // beta_n, beta_e, u_n, u_e
  Matrix4 kept_p = prior.asDiagonal();
  if (keep_bias && taken_s >= f.t_s && sane(f.x, f.p)) {
    const Linear l = linear(taken_s - f.t_s, config_);
    Matrix4 m = Matrix4::Zero();
    Vector4 q = Vector4::Zero();
    for (int i = 0; i < 2; ++i) {
      m(i, i) = l.bias_decay;
      m(i, 2 + i) = l.bias_from_drift;
      m(2 + i, 2 + i) = l.drift_decay;
      q(i) = prior(i) * (1.0 - l.bias_decay * l.bias_decay);
      q(2 + i) = prior(2 + i) * (1.0 - l.drift_decay * l.drift_decay);
    }
    const Vector4 x4 = m * f.x.segment<4>(kBias);
    const Matrix4 p4 = m * f.p.block<4, 4>(kBias, kBias) * m.transpose() + Matrix4(q.asDiagonal());
    if (x4.allFinite() && p4.allFinite() && x4.cwiseAbs().maxCoeff() <= kStateEnvelope) {
      kept_x = x4;
      kept_p = p4;
    }
  }
  const Eigen::Vector2d beta = kept_x.head<2>();
  const Eigen::Matrix2d p_beta = kept_p.topLeftCorner<2, 2>();
  double speed = 0.0;
  double heading = fix.has_heading ? fix.heading_rad : 0.0;
  if (fix.has_velocity) {
    speed = std::hypot(fix.vel_north_mps, fix.vel_east_mps);
    if (speed > 0.2) heading = std::atan2(fix.vel_east_mps, fix.vel_north_mps);
  }
  // An absolute fix puts the position at the fix less beta: its variance has beta's in it, and the two correlate.
  const double bias = fix.relative ? 0.0 : 1.0;
  f.x << fix.north_m - bias * beta(0), fix.east_m - bias * beta(1), speed, heading, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
      0.0, 0.0;
  f.x.segment<4>(kBias) = kept_x;
  const double s = pos_sigma(fix), s2 = s * s;
  f.p.setZero();
  f.p.diagonal().head<8>() << s2, s2, 1.0, 0.5, 0.1, 0.5, 0.05, 0.1;
  f.p.block<4, 4>(kBias, kBias) = kept_p;
  // the position is the fix less beta: its rows are beta's, negated
  f.p.block<2, 2>(0, 0) += bias * p_beta;
  f.p.block<2, 4>(0, kBias) = -bias * kept_p.topRows<2>();
  f.p.block<4, 2>(kBias, 0) = -bias * kept_p.leftCols<2>();
  f.t_s = f.last_measurement_s = taken_s;
  if (fix.relative) {
    f.last_relative_s = taken_s;
    ++f.relative_used;
  }
  f.initialized = true;
}

FixVerdict TargetEstimator::update(const TargetFix& fix) noexcept {
  if (!ok()) {
    ++refused_;
    return FixVerdict::InvalidConfig;
  }
  if (!fix_finite(fix)) {
    ++refused_;
    return FixVerdict::NonFinite;
  }
  const double taken = fix.received_s - (fix.has_age ? fix.age_s : config_.latency_s);
  if (!std::isfinite(taken)) {
    ++refused_;
    return FixVerdict::NonFinite;
  }
  const FixVerdict range = fix_in_range(fix);
  if (range != FixVerdict::Used) {
    ++refused_;
    return range;
  }
  const double newest = kept_count_ > 0 ? kept_[(kept_first_ + kept_count_ - 1) % kReplayFixes].taken_s : filter_.t_s;
  if (taken < newest) return replay(fix, taken);
  return fuse(fix, taken);
}

FixVerdict TargetEstimator::fuse(const TargetFix& fix, double taken_s) noexcept {
  if (config_.reorder_window_s > 0.0) {  // kept, with the filter before it, for a replay
    if (kept_count_ == kReplayFixes) {
      dropped_taken_s_ = kept_[kept_first_].taken_s;
      kept_first_ = (kept_first_ + 1) % kReplayFixes;
      --kept_count_;
    }
    Kept& k = kept_[(kept_first_ + kept_count_) % kReplayFixes];
    k.fix = fix;
    k.taken_s = taken_s;
    k.before = filter_;
    ++kept_count_;
  }
  return apply(fix, taken_s);
}

FixVerdict TargetEstimator::replay(const TargetFix& fix, double taken_s) noexcept {
  // the first kept fix taken after this one: the filter goes back to before it, then takes this one and the rest
  int first = 0;
  while (first < kept_count_ && kept_[(kept_first_ + first) % kReplayFixes].taken_s <= taken_s) ++first;
  const double newest = kept_count_ > 0 ? kept_[(kept_first_ + kept_count_ - 1) % kReplayFixes].taken_s : filter_.t_s;
  if (kept_count_ == 0 || newest - taken_s > config_.reorder_window_s || taken_s < dropped_taken_s_) {
    ++refused_;
    return FixVerdict::OutOfOrder;
  }
  TargetFix later[kReplayFixes];
  double later_taken[kReplayFixes];
  const int count = kept_count_ - first;
  for (int i = 0; i < count; ++i) {
    const Kept& k = kept_[(kept_first_ + first + i) % kReplayFixes];
    later[i] = k.fix;
    later_taken[i] = k.taken_s;
  }
  filter_ = kept_[(kept_first_ + first) % kReplayFixes].before;
  kept_count_ = first;
  ++reordered_;
  const FixVerdict verdict = fuse(fix, taken_s);
  for (int i = 0; i < count; ++i) fuse(later[i], later_taken[i]);
  return verdict;
}

FixVerdict TargetEstimator::apply(const TargetFix& fix, double taken) noexcept {
  Filter& f = filter_;  // taken >= f.t_s: update() sends an older fix to replay()
  FixVerdict verdict = FixVerdict::Used;
  bool keep_bias = false;  // a restart for a gap or the gate keeps beta: the receivers did not change
  if (f.initialized && taken - f.t_s > config_.max_prediction_s) {
    ++f.gap_restarts;  // the model is not trusted across the gap: start again from this fix
    f.initialized = false;
    keep_bias = true;
    verdict = FixVerdict::Restarted;
  }
  // The state and covariance predicted to the fix's time, and the fix against them: judged by the gate, then used.
  State x = f.x;
  Cov p = f.p;
  Measurement m;
  if (f.initialized) {
    predict(taken - f.t_s, x, p);
    if (!sane(x, p)) {
      ++f.divergence_restarts;  // the prediction overflowed: nothing to judge the fix against
      f.initialized = false;
      verdict = FixVerdict::Restarted;
    }
  }
  if (f.initialized) {
    measure(fix, x, pos_sigma(fix), sigma_, config_, m);
    if (fails_gate(m, p)) {
      if (!f.gated_run) {
        f.gated_run = true;
        f.gated_since_s = taken;
      }
      if (taken - f.gated_since_s < config_.reset_after_s) {
        ++f.gated;
        return FixVerdict::Gated;
      }
      ++f.resets;  // gated for reset_after_s: start again from this fix
      f.initialized = false;
      keep_bias = true;
      verdict = FixVerdict::Restarted;
    }
  }
  f.gated_run = false;
  if (!f.initialized) {
    start(fix, taken, keep_bias);
    return verdict == FixVerdict::Restarted ? verdict : FixVerdict::Started;
  }
  f.x = x;
  f.p = p;
  f.t_s = taken;
  const int rows = static_cast<int>(m.residual.size());
  Rows noise(rows);
  for (int b = 0; b < m.block_count; ++b) {
    noise.segment(m.blocks[b].first, m.blocks[b].rows).setConstant(m.blocks[b].sigma * m.blocks[b].sigma);
  }
  RowsS s = m.h * f.p * m.h.transpose();
  s.diagonal() += noise;
  const Eigen::Matrix<double, kN, Eigen::Dynamic, 0, kN, kMaxRows> gain = f.p * m.h.transpose() * s.inverse();
  f.x += gain * m.residual;
  f.p = (Cov::Identity() - gain * m.h) * f.p;
  f.p = 0.5 * (f.p + f.p.transpose()).eval();
  f.x(3) = std::remainder(f.x(3), kTwoPi);  // v may go negative: a vehicle backing up
  f.last_measurement_s = taken;
  if (!sane(f.x, f.p)) {  // the update overflowed (an ill-conditioned covariance): start again from the fix
    ++f.divergence_restarts;
    start(fix, taken, false);
    return FixVerdict::Restarted;
  }
  if (fix.relative) {
    f.last_relative_s = taken;
    ++f.relative_used;
  }
  return verdict;
}

Result TargetEstimator::at(double t_s, TargetEstimate& out) const noexcept {
  out = TargetEstimate{};
  if (!ok()) return Result::ErrorInvalidConfig;
  if (!filter_.initialized) return Result::ErrorNoMeasurement;
  if (!std::isfinite(t_s)) return Result::ErrorNonFiniteInput;
  if (t_s - filter_.t_s > config_.max_prediction_s) return Result::ErrorStaleEstimate;
  const State x = t_s > filter_.t_s ? propagate(filter_.x, t_s - filter_.t_s, config_) : filter_.x;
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
  out.age_s = t_s - filter_.last_measurement_s;
  out.bias_north_m = x(kBias);
  out.bias_east_m = x(kBias + 1);
  out.drift_north_mps = x(kDrift);
  out.drift_east_mps = x(kDrift + 1);
  out.relative_age_s = t_s - filter_.last_relative_s;  // inf before a relative fix
  return Result::Ok;
}

}  // namespace landguide
