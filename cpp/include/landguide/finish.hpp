// landguide — after the touchdown box: the finish, and the go-around when the landing must be tried again.
//
// Finish: match the deck (its velocity, acceleration and turn) and go down to its centre at descent_mps. The UAV's
// offset from the centre, in the deck's frame, shrinks with its height, so it goes on along its approach line to
// the centre; contact (within contact_height_m of the deck, slower than contact_vertical_mps vertically) is where
// the bridge disarms, since an autopilot's landing detector takes seconds on a moving deck.
//
// GoAround: fly back out to a point on the approach's line that rides with the deck, back_m of horizontal range
// along zeta_des and back_m tan(theta_des) above the deck (at least climb_m), at up to speed_mps relative to it,
// slower while low over the deck (it climbs first); reached within 1 m. Climbing straight up had left the retry above
// the deck, inside the 1 m at which the approach angles are judged: it went around again.
//
// The deck's height is the local frame's z = 0. Memory: everything by value; nothing allocates, nothing throws.
#pragma once

#include <Eigen/Core>
#include <limits>

#include "landguide/final_approach.hpp"
#include "landguide/guidance.hpp"
#include "landguide/target_estimator.hpp"

namespace landguide {

//! The finish's descent and its contact test. The defaults are the bridge's.
#define LANDGUIDE_FINISH_CONFIG_PARAMS(P, S)                                                                   \
  P(double, descent_mps, 0.3, "m/s", range::positive(), "descent rate relative to the deck")                  \
  P(double, contact_height_m, 0.05, "m", range::positive(), "contact: the UAV this close above the deck ...")  \
  P(double, contact_vertical_mps, 0.2, "m/s", range::positive(), "... and slower than this vertically")
struct FinishConfig {
  LANDGUIDE_DECLARE_PARAMS(LANDGUIDE_FINISH_CONFIG_PARAMS)
};
LANDGUIDE_DECLARE_TABLE(FinishConfig, LANDGUIDE_FINISH_CONFIG_PARAMS, "the finish: the descent onto the deck and contact")

//! Validates a finish config; names the first offending field.
ConfigCheck validate_finish_config(const FinishConfig& config) noexcept;

//! A setpoint fixed to the deck: position, velocity, acceleration, NED.
struct DeckSetpoint {
  Eigen::Vector3d pos_ned = Eigen::Vector3d::Zero();  //!< m
  Eigen::Vector3d vel_ned = Eigen::Vector3d::Zero();  //!< m/s
  Eigen::Vector3d acc_ned = Eigen::Vector3d::Zero();  //!< m/s^2
};

//! The finish: start() at the box, then step() each cycle until contact().
class Finish {
 public:
  explicit Finish(const FinishConfig& config = FinishConfig{}) noexcept;
  bool ok() const noexcept { return check_.code == Result::Ok; }
  const ConfigCheck& config_check() const noexcept { return check_; }
  const FinishConfig& config() const noexcept { return config_; }

  //! From the UAV's measured position (NED) over the deck: its offset in the deck's frame and its height.
  //! ErrorInvalidConfig or ErrorNonFiniteInput.
  Result start(const TargetEstimate& deck, const Eigen::Vector3d& uav_pos_ned) noexcept;

  //! One cycle: the setpoint going down at descent_mps with the offset shrinking. ErrorNoMeasurement before
  //! start(); out is zero on error.
  Result step(const TargetEstimate& deck, double dt_s, DeckSetpoint& out) noexcept;

  //! Contact with the deck, from the UAV's measured position and velocity (NED).
  bool contact(const Eigen::Vector3d& uav_pos_ned, const Eigen::Vector3d& uav_vel_ned) const noexcept;

  bool started() const noexcept { return started_; }
  double down_m() const noexcept { return down_; }    //!< the setpoint's height, NED down, m (0: the deck)
  const Eigen::Vector2d& offset_deck() const noexcept { return offset_; }  //!< the offset at start, deck frame, m

 private:
  FinishConfig config_;
  ConfigCheck check_;
  bool started_ = false;
  Eigen::Vector2d offset_ = Eigen::Vector2d::Zero();
  double down0_ = -0.05;
  double down_ = -0.05;
};

//! The go-around's retry point and the flight to it. The defaults are the bridge's. On a tight turn the point comes
//! in: riding at range r from the deck asks r sqrt(w^4 + w'^2) more acceleration than the deck's (w = alpha_t_dot),
//! and r is held to where that is at most reach_share of the autopilot's horizontal reach, but no nearer than
//! min_back_m.
#define LANDGUIDE_GO_AROUND_CONFIG_PARAMS(P, S)                                                                \
  P(double, theta_des, kPi / 4, "rad", range::open(0.0, kPi / 2, "(0, pi/2)"),                                \
    "desired LOS elevation (in a LandingConfig: the guidance's)")                                             \
  P(double, zeta_des, 0.0, "rad", range::finite(), "desired psi - alpha_t (in a LandingConfig: the guidance's)") \
  P(double, back_m, 6.0, "m", range::positive(), "the retry point's horizontal range from the deck")          \
  P(double, climb_m, 5.0, "m", range::positive(), "its least height above the deck")                          \
  P(double, speed_mps, 3.0, "m/s", range::positive(), "the horizontal speed relative to the deck at most")    \
  P(double, reach_share, 0.25, "", range::left_open(0.0, 1.0), "the share of the autopilot's reach the ride may ask") \
  P(double, min_back_m, 2.5, "m", range::positive(), "the point no nearer than this (at most back_m)")
struct GoAroundConfig {
  LANDGUIDE_DECLARE_PARAMS(LANDGUIDE_GO_AROUND_CONFIG_PARAMS)
};
LANDGUIDE_DECLARE_TABLE(GoAroundConfig, LANDGUIDE_GO_AROUND_CONFIG_PARAMS, "the go-around: its retry point and the flight to it")

//! Validates a go-around config; names the first offending field.
ConfigCheck validate_go_around_config(const GoAroundConfig& config) noexcept;

//! The retry point's horizontal range from the deck for its turn (see reach_share), m: back_m with reach_xy_mps2
//! infinite or the deck not turning.
double go_around_range(const GoAroundConfig& config, const TargetEstimate& deck, double reach_xy_mps2) noexcept;

//! The retry point (NED) for the deck's state: r = go_around_range along zeta_des, r tan(min(theta_des, 80 deg)) up
//! (at least climb_m). reach_xy_mps2: the autopilot's horizontal acceleration (infinite: r = back_m).
Eigen::Vector3d go_around_point(const GoAroundConfig& config, const TargetEstimate& deck,
                                double reach_xy_mps2 = std::numeric_limits<double>::infinity()) noexcept;

//! One cycle of the flight to the retry point: reached once the UAV is within 1 m of it (vel_ned then zero), else
//! the velocity to send (NED, no acceleration): toward the point at 0.5/s within speed_mps, scaled down below 2 m
//! above the deck, plus the point's own velocity (the deck's, and its turn carrying the offset); climbing at up to
//! 1.5 m/s, going down at up to 1 m/s. ErrorInvalidConfig or ErrorNonFiniteInput: not reached, vel_ned zero.
Result go_around_step(const GoAroundConfig& config, const TargetEstimate& deck, const Eigen::Vector3d& uav_pos_ned,
                      bool& reached, Eigen::Vector3d& vel_ned) noexcept;
//! The same, with the retry point's acceleration (NED, horizontal: the deck's and its turn's) to feed forward, for
//! the autopilot's horizontal reach (go_around_range; ErrorNonFiniteInput unless reach_xy_mps2 > 0).
Result go_around_step(const GoAroundConfig& config, const TargetEstimate& deck, const Eigen::Vector3d& uav_pos_ned,
                      bool& reached, Eigen::Vector3d& vel_ned, Eigen::Vector3d& acc_ned,
                      double reach_xy_mps2 = std::numeric_limits<double>::infinity()) noexcept;

}  // namespace landguide
