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

//! The finish's descent and its contact test. The defaults are the bridge's (FlyOptions.finish_*).
struct FinishConfig {
  double descent_mps = 0.3;            //!< descent rate relative to the deck, m/s
  double contact_height_m = 0.05;      //!< contact: the UAV this close above the deck ...
  double contact_vertical_mps = 0.2;   //!< ... and slower than this vertically
};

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

//! The go-around's retry point and the flight to it. The defaults are the bridge's (FlyOptions.go_around_*).
struct GoAroundConfig {
  double theta_des = kPi / 4;  //!< desired LOS elevation (the guidance's), rad, in (0, pi/2)
  double zeta_des = 0.0;       //!< desired psi - alpha_t (the guidance's), rad
  double back_m = 6.0;         //!< the retry point's horizontal range from the deck, m
  double climb_m = 5.0;        //!< its least height above the deck, m
  double speed_mps = 3.0;      //!< the horizontal speed relative to the deck at most, m/s
  // On a tight turn the point comes in: riding at range r from the deck asks r sqrt(w^4 + w'^2) more acceleration
  // than the deck's (w = alpha_t_dot), and r is held to where that is at most reach_share of the autopilot's
  // horizontal reach, but no nearer than min_back_m. (At 6 m on the outside of a 10 m, 21 deg/s circle the autopilot
  // could not ride there: its retries oscillated off the line.)
  double reach_share = 0.25;   //!< in (0, 1]
  double min_back_m = 2.5;     //!< m, at most back_m
};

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
