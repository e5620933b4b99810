// landguide — phase 1's LOS azimuth xi (Eq. Sdefn2i: S3 = psi - xi) set each cycle to the bearing the touchdown
// will need, alpha_t + zeta_des, at the time phase 2 is predicted to begin, so that phase 2 is left a small swing on
// a turning vehicle too (with the paper's fixed xi = 0 it swings far inside R_switch: docs/results.md).
//
// The time to phase 2 is t_go = (r_xy - r_switch) / closing speed (the closing speed at least min_closing_mps,
// t_go at most 60 s). The heading then is predicted by a straight line fitted to the estimated headings of the last
// window_s (one every 0.2 s, unwrapped): on a circle that is exact and hardly moves (t_go shrinks as the heading
// turns), which phase 1's S3, blind to xi's rate, needs (a xi that followed alpha_t itself left the UAV 165 deg
// behind on the 23 m circle). On a weaving vehicle the fitted line has a slope, which the prediction carries t_go
// ahead: on the paper's sinusoid xi swings 35 deg about the mean heading 1 s before the switch and 175 deg 21 s
// before it (tests/python/test_xi_predictor.py). xi is then smoothed over tau_s. Used with Guidance::set_xi.
//
// Memory: a fixed ring of headings; nothing allocates, nothing throws.
#pragma once

#include "landguide/guidance.hpp"

namespace landguide {

//! The xi predictor's settings. The defaults are the bridge's.
#define LANDGUIDE_XI_PREDICTOR_CONFIG_PARAMS(P, S)                                                             \
  P(double, zeta_des, 0.0, "rad", range::finite(), "desired psi - alpha_t at touchdown (in a LandingConfig: the guidance's)") \
  P(double, r_switch_m, 7.5, "m", range::positive(), "the phase switch range (in a LandingConfig: the guidance's)") \
  P(double, window_s, 8.0, "s", range::left_open(0.0, 100.0), "the headings the line is fitted to")           \
  P(double, min_closing_mps, 1.0, "m/s", range::positive(), "the closing speed below which t_go stops growing") \
  P(double, tau_s, 1.0, "s", range::positive(), "xi's smoothing time constant")
struct XiPredictorConfig {
  LANDGUIDE_DECLARE_PARAMS(LANDGUIDE_XI_PREDICTOR_CONFIG_PARAMS)
};
LANDGUIDE_DECLARE_TABLE(XiPredictorConfig, LANDGUIDE_XI_PREDICTOR_CONFIG_PARAMS,
                        "phase 1's xi: the touchdown's bearing predicted to the phase switch")

//! Validates an xi predictor config; names the first offending field.
ConfigCheck validate_xi_predictor_config(const XiPredictorConfig& config) noexcept;

//! Phase 1's xi, cycle by cycle.
class XiPredictor {
 public:
  static constexpr int kCapacity = 512;     //!< headings held at most (100 s at one per 0.2 s)
  static constexpr double kSampleEvery_s = 0.2;

  explicit XiPredictor(const XiPredictorConfig& config = XiPredictorConfig{}) noexcept;
  bool ok() const noexcept { return check_.code == Result::Ok; }
  const ConfigCheck& config_check() const noexcept { return check_; }

  //! One cycle at time t_s: the deck's estimated heading alpha_t_rad, the engagement's r_xy and r_xy_dot (the
  //! measured state's kinematics), dt_s since the last cycle. Ok with xi_rad in (-pi, pi]; ErrorInvalidConfig,
  //! or ErrorNonFiniteInput (nothing changed, xi_rad the last one).
  Result update(double t_s, double alpha_t_rad, double r_xy_m, double r_xy_dot_mps, double dt_s,
                double& xi_rad) noexcept;

  //! Forgets the headings and xi.
  void reset() noexcept;

  int samples() const noexcept { return count_; }
  double xi_rad() const noexcept { return xi_; }
  bool has_xi() const noexcept { return has_xi_; }

 private:
  XiPredictorConfig config_;
  ConfigCheck check_;
  double t_[kCapacity] = {};
  double heading_[kCapacity] = {};
  int first_ = 0;   // the oldest heading's index in the ring
  int count_ = 0;
  bool has_xi_ = false;
  double xi_ = 0.0;
};

}  // namespace landguide
