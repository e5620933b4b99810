#include "landguide/xi_predictor.hpp"

#include <algorithm>
#include <cmath>

#include "config_checker.hpp"
#include "landguide/law.hpp"

namespace landguide {

ConfigCheck validate_xi_predictor_config(const XiPredictorConfig& c) noexcept { return detail::check_params(c); }

XiPredictor::XiPredictor(const XiPredictorConfig& config) noexcept
    : config_(config), check_(validate_xi_predictor_config(config)) {}

void XiPredictor::reset() noexcept {
  first_ = count_ = 0;
  has_xi_ = false;
  xi_ = 0.0;
}

Result XiPredictor::update(double t_s, double alpha_t, double r_xy, double r_xy_dot, double dt, double& xi_rad) noexcept {
  xi_rad = xi_;
  if (!ok()) return Result::ErrorInvalidConfig;
  if (!std::isfinite(t_s) || !std::isfinite(alpha_t) || !std::isfinite(r_xy) || !std::isfinite(r_xy_dot) ||
      !std::isfinite(dt)) {
    return Result::ErrorNonFiniteInput;
  }
  // A heading every 0.2 s, unwrapped against the one before, over the last window_s.
  const int last = (first_ + count_ - 1) % kCapacity;
  if (count_ == 0 || t_s - t_[last] >= kSampleEvery_s) {
    const double unwrapped = count_ == 0 ? alpha_t : heading_[last] + wrap_angle(alpha_t - heading_[last]);
    if (count_ == kCapacity) {  // cannot happen within a valid window; the oldest gives way
      first_ = (first_ + 1) % kCapacity;
      --count_;
    }
    const int at = (first_ + count_) % kCapacity;
    t_[at] = t_s;
    heading_[at] = unwrapped;
    ++count_;
    while (t_[first_] < t_s - config_.window_s) {
      first_ = (first_ + 1) % kCapacity;
      --count_;
    }
  }
  const double t_go =
      std::min(std::max(0.0, r_xy - config_.r_switch_m) / std::max(-r_xy_dot, config_.min_closing_mps), 60.0);
  const int newest = (first_ + count_ - 1) % kCapacity;
  double heading = alpha_t;
  if (count_ >= 5 && t_[newest] - t_[first_] >= 1.0) {
    // Least squares line heading = offset + slope (t - t_newest).
    double mean_x = 0.0, mean_y = 0.0;
    for (int i = 0; i < count_; ++i) {
      const int k = (first_ + i) % kCapacity;
      mean_x += t_[k] - t_[newest];
      mean_y += heading_[k];
    }
    mean_x /= count_;
    mean_y /= count_;
    double sxy = 0.0, sxx = 0.0;
    for (int i = 0; i < count_; ++i) {
      const int k = (first_ + i) % kCapacity;
      const double dx = t_[k] - t_[newest] - mean_x;
      sxy += dx * (heading_[k] - mean_y);
      sxx += dx * dx;
    }
    const double slope = sxy / sxx;
    const double offset = mean_y - slope * mean_x;
    heading = offset + slope * (t_s - t_[newest] + t_go);
  }
  const double target = heading + config_.zeta_des;
  xi_ = has_xi_ ? wrap_angle(xi_ + wrap_angle(target - xi_) * std::min(1.0, dt / config_.tau_s)) : wrap_angle(target);
  has_xi_ = true;
  xi_rad = xi_;
  return Result::Ok;
}

}  // namespace landguide
