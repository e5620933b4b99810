// landguide — the final approach: below a few metres of range the law's command is recorded, not flown; the UAV
// flies a line fixed in the deck's frame to the touchdown box, along the desired approach direction (zeta_des,
// theta_des), closing at a speed that falls linearly with the distance to `speed_mps` at the box.
//
// The deck's frame: x forward, y right (the vehicle's heading alpha_t), z down, origin at the deck's centre. The
// line is s u, u the unit vector from the deck toward the UAV at the desired angles; the UAV's offset from it when
// the final approach begins, e0, and its rate across it are flown out by the box along A x^n + B x^(n+1),
// x = (s - s_box) / (s0 - s_box). The point is carried into NED with the deck's velocity, acceleration and turn
// (Coriolis and centripetal terms: turning_frame_to_ned). An outer integral loop in the deck's frame flies out the
// steady offset the autopilot leaves (drag, its velocity loop's lag), and damping on the velocity the ringing of
// that loop with the autopilot's lag. Optionally (FinalHold) the line's point waits before the box for a UAV off
// the line. Measured on ArduCopter SITL: docs/results.md.
//
// Memory: everything by value; nothing here allocates, and no call throws.
#pragma once

#include <Eigen/Core>

#include "landguide/guidance.hpp"
#include "landguide/target_estimator.hpp"

namespace landguide {

//! The final approach's shape, speeds and loops. The defaults are the bridge's. The hold (FinalHold): from hold_m to
//! hold_min_m before the box, along the line, the line's point stops closing while the UAV is more than hold_err_m
//! across the line, and goes on within two thirds of that; the closing eased over hold_ease_s; hold_max_s of
//! holding in all. hold_m 0: off.
#define LANDGUIDE_FINAL_APPROACH_CONFIG_PARAMS(P, S)                                                           \
  P(double, theta_des, kPi / 4, "rad", range::open(0.0, kPi / 2, "(0, pi/2)"),                                \
    "desired LOS elevation at touchdown (in a LandingConfig: the guidance's)")                                \
  P(double, zeta_des, 0.0, "rad", range::finite(), "desired psi - alpha_t at touchdown (in a LandingConfig: the guidance's)") \
  P(double, touchdown_r_xy_m, 0.3, "m", range::positive(), "the touchdown box: r_xy below this ...")          \
  P(double, touchdown_r_z_m, 0.3, "m", range::positive(), "... and |r_z| below this")                         \
  P(double, speed_mps, 0.2, "m/s", range::positive(), "the closing speed at the box")                         \
  P(double, shape, 3.0, "", range::at_least(1.0), "the offset from the line shrinks as (distance past the box)^shape") \
  P(double, track_ki, 0.6, "1/s", range::non_negative(), "the outer integral loop's gain (0: off)")           \
  P(double, track_int_max_m, 0.75, "m", range::positive(), "the integral held within this")                   \
  P(double, track_kd, 0.5, "1/s", range::non_negative(), "damping: kd (line's velocity - UAV's) added to the velocity sent") \
  P(double, lead_s, 0.0, "s", range::closed(0.0, 1.0), "the feed-forward led by this (0: none)")              \
  P(double, lead_fade_rads2, kPi / 18, "rad/s^2", range::positive(), "the lead fades out as |alpha_t_ddot| grows to this") \
  P(double, hold_m, 0.0, "m", range::non_negative(), "the hold's window begins this far before the box (0: off)") \
  P(double, hold_min_m, 0.3, "m", range::non_negative(), "... and ends this far before it")                    \
  P(double, hold_err_m, 0.025, "m", range::at_least(1e-3), "hold while the UAV is more than this across the line") \
  P(double, hold_ease_s, 0.5, "s", range::at_least(1e-3), "the closing eased out and in over this")           \
  P(double, hold_max_s, 8.0, "s", range::non_negative(), "holding this long in all at most")
struct FinalApproachConfig {
  LANDGUIDE_DECLARE_PARAMS(LANDGUIDE_FINAL_APPROACH_CONFIG_PARAMS)
};
LANDGUIDE_DECLARE_TABLE(FinalApproachConfig, LANDGUIDE_FINAL_APPROACH_CONFIG_PARAMS,
                        "the final approach: the line to the deck, its speed, loops and hold")

//! Validates a final approach config; names the first offending field (e.g. "shape").
ConfigCheck validate_final_approach_config(const FinalApproachConfig& config) noexcept;

//! A horizontal point q (with q', q'') in a frame turning at w (w' its rate; rot: that frame to NED), seen in NED
//! relative to the frame's origin: R q, R (q' + w J q), R (q'' + 2 w J q' + w' J q - w^2 q), J q = (-q_y, q_x).
void turning_frame_to_ned(const Eigen::Matrix2d& rot, double w, double w_dot, const Eigen::Vector2d& q,
                          const Eigen::Vector2d& q_dot, const Eigen::Vector2d& q_ddot, Eigen::Vector2d& pos,
                          Eigen::Vector2d& vel, Eigen::Vector2d& acc) noexcept;

//! The deck's frame from an estimate: its rotation (deck -> NED, horizontal), position, velocity, acceleration.
struct DeckFrame {
  Eigen::Matrix2d rot = Eigen::Matrix2d::Identity();
  Eigen::Vector3d pos_ned = Eigen::Vector3d::Zero();
  Eigen::Vector3d vel_ned = Eigen::Vector3d::Zero();
  Eigen::Vector3d acc_ned = Eigen::Vector3d::Zero();
};
DeckFrame deck_frame(const TargetEstimate& deck) noexcept;

//! The horizontal unit vector from the deck toward the UAV on the approach's line, in the deck's frame: the UAV
//! sits at psi + pi from the deck, psi = alpha_t + zeta_des.
Eigen::Vector2d approach_bearing(double zeta_des_rad) noexcept;

//! What a FinalHold step did.
#define LANDGUIDE_HOLD_EVENT_VALUES(V)                                                                         \
  V(Unchanged, 0, "nothing changed")                                                                          \
  V(Holding, 1, "the UAV went more than hold_err_m across the line in the window: holding")                   \
  V(OnLineAgain, 2, "back within two thirds of hold_err_m: closing again")                                    \
  V(HeldTooLong, 3, "held hold_max_s in all: closing again, for good")                                        \
  V(InsideHoldMin, 4, "eased past hold_min_m while held: closing again")
enum class HoldEvent : int { LANDGUIDE_HOLD_EVENT_VALUES(LANDGUIDE_ENUM_VALUE_) };
LANDGUIDE_DECLARE_CHOICE(HoldEvent, LANDGUIDE_HOLD_EVENT_VALUES)

//! The final approach's hold gate: the line's closing factor (1 closing, 0 held), eased at 1 / hold_ease_s.
class FinalHold {
 public:
  //! One cycle: has_err false before the first error is known; across_m the UAV's last error across the line,
  //! to_box_m the line's point's distance to the box along it.
  HoldEvent update(const FinalApproachConfig& c, bool has_err, double across_m, double to_box_m,
                   double dt_s) noexcept;
  double closing() const noexcept { return closing_; }
  bool holding() const noexcept { return holding_; }
  double held_s() const noexcept { return held_s_; }

 private:
  double closing_ = 1.0;
  bool holding_ = false;
  double held_s_ = 0.0;
};

//! One cycle's setpoint of the final approach, NED, and the loop's state.
struct LineSetpoint {
  Eigen::Vector3d pos_ned = Eigen::Vector3d::Zero();  //!< the line's point plus the integral, m
  Eigen::Vector3d vel_ned = Eigen::Vector3d::Zero();  //!< its velocity, led, plus the integral's rate and damping
  Eigen::Vector3d acc_ned = Eigen::Vector3d::Zero();  //!< its acceleration, led, plus the integral's
  Eigen::Vector3d err_deck = Eigen::Vector3d::Zero(); //!< the line's point less the UAV, in the deck's frame, m
  Eigen::Vector3d integral_deck = Eigen::Vector3d::Zero();  //!< the integral loop's state, deck frame, m
  HoldEvent hold = HoldEvent::Unchanged;              //!< what the hold gate did this cycle
  double across_m = 0.0;                              //!< the error across the line the gate judged, m
  double to_box_m = 0.0;                              //!< the point's distance to the box along the line, m
};

//! The final approach: start() where the UAV is, then step() each cycle.
class FinalApproach {
 public:
  explicit FinalApproach(const FinalApproachConfig& config = FinalApproachConfig{}) noexcept;
  bool ok() const noexcept { return check_.code == Result::Ok; }
  const ConfigCheck& config_check() const noexcept { return check_; }
  const FinalApproachConfig& config() const noexcept { return config_; }

  //! The line from the UAV's measured position and velocity (NED) and the deck's estimate: the plan begins at the
  //! measured relative position and velocity, closing at no less than min_speed_mps (and speed_mps) where it begins
  //! (a start from rest relative to the deck: a retry). ErrorInvalidConfig, or ErrorNonFiniteInput for a non-finite
  //! input or a negative min_speed_mps.
  Result start(const TargetEstimate& deck, const Eigen::Vector3d& uav_pos_ned, const Eigen::Vector3d& uav_vel_ned,
               double min_speed_mps = 0.0) noexcept;

  //! One cycle: the point moved on along the line by s' = -closing v(s), the integral loop, the damping. out is
  //! zero on error (ErrorInvalidConfig; ErrorNonFiniteInput; ErrorNoMeasurement before start()).
  Result step(const TargetEstimate& deck, const Eigen::Vector3d& uav_pos_ned, const Eigen::Vector3d& uav_vel_ned,
              double dt_s, LineSetpoint& out) noexcept;

  //! The line's point at distance s along it (position, velocity, acceleration, NED) for the deck's state: no
  //! integral, no lead, no damping; closing scales s' (its easing's own rate is left out).
  void line_point(const DeckFrame& frame, double w, double w_dot, double s, double closing, Eigen::Vector3d& pos,
                  Eigen::Vector3d& vel, Eigen::Vector3d& acc) const noexcept;

  //! The closing speed v(s) and dv/ds: falling linearly from v0 at s0 to speed_mps at the box.
  void line_speed(double s, double& v, double& dv_ds) const noexcept;

  bool started() const noexcept { return started_; }
  double s() const noexcept { return s_; }          //!< the point's distance along the line, m
  double s0() const noexcept { return s0_; }        //!< where the speed profile begins, m
  double s_box() const noexcept { return s_box_; }  //!< the box's distance along the line, m
  double v0() const noexcept { return v0_; }        //!< the closing speed it began at, m/s
  const Eigen::Vector3d& u() const noexcept { return u_; }    //!< the line's direction, deck frame
  const Eigen::Vector3d& e0() const noexcept { return e0_; }  //!< the UAV's offset from the line at the start
  const Eigen::Vector3d& integral_deck() const noexcept { return z_; }
  const FinalHold& hold() const noexcept { return hold_; }

 private:
  FinalApproachConfig config_;
  ConfigCheck check_;
  bool started_ = false;
  bool has_err_ = false;
  Eigen::Vector3d u_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d e0_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_off_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d b_off_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d z_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d err_ = Eigen::Vector3d::Zero();
  double s_ = 0.0, s0_ = 0.0, s_box_ = 0.0, v0_ = 0.0;
  FinalHold hold_;
};

}  // namespace landguide
