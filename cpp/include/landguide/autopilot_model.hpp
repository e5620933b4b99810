// landguide — a multirotor flying ArduCopter's GUIDED mode in the air, as firmware_sim has it (firmware_sim/copter.py
// and firmware_sim/poscontrol.py, themselves held to ArduCopter 4.8 SITL): the model the landing is flown against in
// C++ (LandingSim), without MAVLink, Python or a clock of its own.
//
// Each step (10 ms as firmware_sim; the caller sub-steps):
// - the GUIDED setpoint in force goes to AC_PosControl as mode_guided.cpp gives it: velocity + acceleration through
//   input_vel_accel (the desired trajectory's position integrated from its velocity, and pulled toward, unless
//   GUID_OPTIONS bit 4 or 5), position + velocity + acceleration through input_pos_vel_accel (the target itself
//   moving on along its velocity and acceleration between setpoints); a new kind of setpoint re-initialises the
//   controllers from the vehicle's state (pva_control_start); GUID_TIMEOUT zeroes a setpoint's velocity and
//   acceleration (a stop, shaped);
// - the jerk-limited shaping (AP_Math/control.cpp: shape_vel_accel, shape_pos_vel_accel, sqrt_controller,
//   limit_accel_*) within WPNAV_SPEED / _ACCEL / _ACCEL_Z and PSC_JERK_XY / _Z, then P on position and PID on
//   velocity with the desired acceleration fed forward, limited to the lean angle (ANGLE_MAX);
// - the airframe: the tilt follows the acceleration target through the attitude command model (ATC_INPUT_TC,
//   ATC_ACCEL_R_MAX) and the rate loop's lag (SIM_ATT_TC); vertically the acceleration PID (PSC_ACCZ_P/I) gives a
//   throttle, the thrust follows it (SIM_THR_TC) on SITL's thrust curve (MOT_THST_HOVER, MOT_THST_EXPO); SITL's
//   drag on the air-relative velocity (SIM_Frame.cpp, SIM_Motor.cpp): rotor momentum drag SIM_DRAG_MCOEF (wind - v)
//   and body drag 0.5 rho |v| v / SIM_DRAG_BCOEF, horizontally and (per axis, as SITL's body z) vertically;
// - SITL's wind (SIM_Aircraft.cpp update_wind, SIMState.cpp update_simulated_wind): SIM_WIND_SPD from SIM_WIND_DIR
//   (and SIM_WIND_DIR_Z) scaled with height by SIM_WIND_T's profile, plus SIM_WIND_TURB's turbulence: a first-order
//   IIR (0.98) on Gaussian draws at SITL's physics rate (SIM_RATE_HZ, 1200 Hz: sub-steps of the drag), horizontally
//   along an azimuth drawn anew each physics step; the draws from a generator the caller seeds (seed_turbulence).
// Left out (not flown in a landing's air phase): take-off, the ground, modes other than GUIDED, yaw, position-only and
// acceleration-only setpoints, the EKF (the controllers see the true state); of SITL's wind: SIM_WIND_TC's slew of a
// changed wind (the config is fixed for a run), thermals, and SITL's own random stream (rand(), shared with its
// sensor noise: the turbulence agrees in its statistics, not draw for draw).
//
// Frame: local NED, m, m/s, s. Memory: everything by value, fixed-size Eigen; nothing allocates, nothing throws.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "landguide/guidance.hpp"
#include "landguide/landing_controller.hpp"

namespace landguide {

//! SIM_WIND_T: how SITL scales SIM_WIND_SPD with the height above ground h (SIMState.cpp update_simulated_wind).
#define LANDGUIDE_WIND_PROFILE_VALUES(V)                                                                      \
  V(SquareLaw, 0, "below SIM_WIND_T_ALT: x sqrt(h / SIM_WIND_T_ALT) (SITL's default)")                        \
  V(NoProfile, 1, "the same at every height")                                                                  \
  V(Linear, 2, "+ (h - SIM_WIND_T_ALT) x SIM_WIND_T_COEF, at least 0")
enum class WindProfile : int { LANDGUIDE_WIND_PROFILE_VALUES(LANDGUIDE_ENUM_VALUE_) };
LANDGUIDE_DECLARE_CHOICE(WindProfile, LANDGUIDE_WIND_PROFILE_VALUES)

//! ArduCopter's parameters the model flies with, and SITL's airframe. Defaults: firmware_sim's DEFAULT_PARAMS
//! (ArduCopter 4.8's names in brackets where they changed).
#define LANDGUIDE_AUTOPILOT_CONFIG_PARAMS(P, S)                                                                \
  P(double, guid_timeout_s, 3.0, "s", range::positive(), "GUID_TIMEOUT: a setpoint older than this is stopped (at least 0.1 s)") \
  P(bool, guid_no_position_xy, false, "", range::any(), "GUID_OPTIONS bit 4: no horizontal position correction of velocities") \
  P(bool, guid_no_velocity_xy, false, "", range::any(), "GUID_OPTIONS bit 5: no horizontal velocity correction either") \
  P(double, wp_speed_mps, 10.0, "m/s", range::positive(), "WPNAV_SPEED [WP_SPD]: horizontal speed of the position correction") \
  P(double, wp_speed_up_mps, 2.5, "m/s", range::positive(), "WPNAV_SPEED_UP [WP_SPD_UP]")                     \
  P(double, wp_speed_dn_mps, 1.5, "m/s", range::positive(), "WPNAV_SPEED_DN [WP_SPD_DN]")                     \
  P(double, wp_accel_mps2, 2.5, "m/s^2", range::positive(), "WPNAV_ACCEL [WP_ACC]: horizontal shaping's acceleration") \
  P(double, wp_accel_z_mps2, 1.0, "m/s^2", range::positive(), "WPNAV_ACCEL_Z [WP_ACC_Z]: vertical shaping's acceleration") \
  P(double, psc_pos_xy_p, 1.0, "1/s", range::positive(), "PSC_POSXY_P [PSC_NE_POS_P]")                        \
  P(double, psc_vel_xy_p, 2.0, "1/s", range::non_negative(), "PSC_VELXY_P [PSC_NE_VEL_P]")                    \
  P(double, psc_vel_xy_i, 1.0, "1/s^2", range::non_negative(), "PSC_VELXY_I [PSC_NE_VEL_I]")                  \
  P(double, psc_vel_xy_d, 0.25, "", range::non_negative(), "PSC_VELXY_D [PSC_NE_VEL_D]")                      \
  P(double, psc_vel_xy_imax_mps2, 10.0, "m/s^2", range::non_negative(), "PSC_VELXY_IMAX [PSC_NE_VEL_IMAX] (1000 cm/s^2)") \
  P(double, psc_vel_xy_filt_hz, 5.0, "Hz", range::positive(), "the velocity PID's error and derivative filters") \
  P(double, psc_pos_z_p, 1.0, "1/s", range::positive(), "PSC_POSZ_P [PSC_D_POS_P]")                           \
  P(double, psc_vel_z_p, 5.0, "1/s", range::non_negative(), "PSC_VELZ_P [PSC_D_VEL_P]")                       \
  P(double, psc_vel_z_filt_hz, 5.0, "Hz", range::positive(), "its error filter")                              \
  P(double, psc_acc_z_p, 0.05, "1/(m/s^2)", range::non_negative(), "PSC_ACCZ_P x 0.1 [PSC_D_ACC_P]: throttle per m/s^2") \
  P(double, psc_acc_z_i, 0.1, "1/(m/s)", range::non_negative(), "PSC_ACCZ_I x 0.1 [PSC_D_ACC_I]: throttle per m/s^2 s") \
  P(double, psc_acc_z_imax, 0.8, "", range::non_negative(), "its I term's limit (at least the hover throttle), throttle") \
  P(double, psc_acc_z_filt_hz, 20.0, "Hz", range::positive(), "its error filter")                             \
  P(double, psc_jerk_xy_mps3, 5.0, "m/s^3", range::positive(), "PSC_JERK_XY [PSC_JERK_NE]")                   \
  P(double, psc_jerk_z_mps3, 5.0, "m/s^3", range::positive(), "PSC_JERK_Z [PSC_JERK_D]")                      \
  P(double, angle_max_rad, 30.0 * (kPi / 180.0), "rad", range::open(0.0, 80.0 * kPi / 180.0, "(0, 80 deg)"),  \
    "ANGLE_MAX [ATC_ANGLE_MAX]: the lean-angle limit")                                                        \
  P(double, atc_input_tc_s, 0.15, "s", range::non_negative(), "ATC_INPUT_TC: the attitude command model's time constant") \
  P(double, atc_accel_max_radss, 1100.0 * (kPi / 180.0), "rad/s^2", range::positive(), "ATC_ACCEL_R_MAX (110000 cdeg/s^2)") \
  P(double, mot_thst_hover, 0.39, "", range::open(0.0, 1.0), "MOT_THST_HOVER: SITL's copter's hover throttle") \
  P(double, mot_thst_expo, 0.65, "", range::closed(-1.0, 1.0), "MOT_THST_EXPO: the thrust curve (1 - e) t + e t^2") \
  P(double, sim_att_tc_s, 0.02, "s", range::non_negative(), "SIM_ATT_TC: the tilt's lag behind the attitude target") \
  P(double, sim_thr_tc_s, 0.05, "s", range::non_negative(), "SIM_THR_TC: the thrust's lag behind the throttle") \
  P(double, sim_drag_mcoef_per_s, 0.25, "1/s", range::non_negative(), "SIM_DRAG_MCOEF: rotor momentum drag")  \
  P(double, sim_drag_bcoef_kgm2, 17.2, "kg/m^2", range::non_negative(), "SIM_DRAG_BCOEF: body drag's ballistic coefficient (0: none)") \
  P(double, air_density_kgm3, 1.225, "kg/m^3", range::non_negative(), "rho of the body drag")                 \
  P(double, sim_wind_spd_mps, 0.0, "m/s", range::closed(0.0, 100.0), "SIM_WIND_SPD: the mean wind's speed (at sim_wind_t_alt_m and above with SITL's profile)") \
  P(double, sim_wind_dir_rad, kPi, "rad", range::closed(-2.0 * kPi, 2.0 * kPi, "[-2 pi, 2 pi]"),            \
    "SIM_WIND_DIR: the direction the wind comes FROM, clockwise from North (SITL: deg, default 180)")         \
  P(double, sim_wind_dir_z_rad, 0.0, "rad", range::closed(-kPi / 2, kPi / 2, "[-pi/2, pi/2]"),                \
    "SIM_WIND_DIR_Z: the wind's elevation (90 deg: a pure updraft)")                                         \
  P(double, sim_wind_turb_mps, 0.0, "m/s", range::closed(0.0, 20.0),                           \
    "SIM_WIND_TURB: the turbulence's standard deviation, horizontal and vertical (0: none)")                    \
  P(WindProfile, sim_wind_t, WindProfile::SquareLaw, "", range::any(), "SIM_WIND_T: the mean wind's profile with height") \
  P(double, sim_wind_t_alt_m, 60.0, "m", range::positive(), "SIM_WIND_T_ALT: the height of full strength (SquareLaw, Linear)") \
  P(double, sim_wind_t_coef, 0.01, "1/s", range::finite(), "SIM_WIND_T_COEF: Linear: (height - sim_wind_t_alt_m) x this, m/s") \
  P(double, sim_rate_hz, 1200.0, "Hz", range::closed(100.0, 10000.0), "SIM_RATE_HZ: SITL's physics rate, the turbulence's (its IIR runs per physics step)")
struct AutopilotConfig {
  LANDGUIDE_DECLARE_PARAMS(LANDGUIDE_AUTOPILOT_CONFIG_PARAMS)
};
LANDGUIDE_DECLARE_TABLE(AutopilotConfig, LANDGUIDE_AUTOPILOT_CONFIG_PARAMS,
                        "ArduCopter's GUIDED in the air and SITL's airframe, as the simulator's autopilot model")

//! Validates an autopilot config; names the first offending field (e.g. "wp_accel_mps2").
ConfigCheck validate_autopilot_config(const AutopilotConfig& config) noexcept;

//! One GUIDED setpoint (SET_POSITION_TARGET_LOCAL_NED). Velocity: vel_ned + acc_ned, pos_ned ignored;
//! PositionVelocity: all three; Brake: hold pos_ned (a PositionVelocity with zero velocity and acceleration);
//! None: ignored (the one in force is kept).
struct AutopilotSetpoint {
  SetpointKind kind = SetpointKind::None;
  Eigen::Vector3d pos_ned = Eigen::Vector3d::Zero();  //!< m
  Eigen::Vector3d vel_ned = Eigen::Vector3d::Zero();  //!< m/s
  Eigen::Vector3d acc_ned = Eigen::Vector3d::Zero();  //!< m/s^2
  double t_s = 0.0;  //!< when the autopilot receives it, on the model's clock (time_s()), s: GUID_TIMEOUT's start
};

//! The vehicle in GUIDED, in the air. reset() where it flies, set_setpoint() as they arrive, step() the time.
class AutopilotModel {
 public:
  static constexpr double kDefaultDt = 0.01;  //!< firmware_sim's physics and control step, s

  explicit AutopilotModel(const AutopilotConfig& config = AutopilotConfig{}) noexcept;
  bool ok() const noexcept { return check_.code == Result::Ok; }
  const ConfigCheck& config_check() const noexcept { return check_; }
  const AutopilotConfig& config() const noexcept { return config_; }

  //! Flying at pos_ned with vel_ned at t_s, trimmed (tilted against the drag at vel_ned, within the lean limit,
  //! thrust at hover), the controllers initialised from that state, GUIDED holding vel_ned (a Velocity setpoint
  //! received at t_s). Non-finite input: nothing changes.
  void reset(const Eigen::Vector3d& pos_ned, const Eigen::Vector3d& vel_ned, double t_s = 0.0) noexcept;

  //! A setpoint arrives. False (ignored, as ArduCopter) when a field it uses is non-finite; None: true, kept.
  bool set_setpoint(const AutopilotSetpoint& setpoint) noexcept;

  //! Advances dt_s (in (0, 0.1] s; else nothing happens): one loop of the controllers and the airframe.
  void step(double dt_s = kDefaultDt) noexcept;

  //! Seeds the turbulence's draws (and zeroes its filters): the same seed, the same gusts. Unseeded: seed 0.
  void seed_turbulence(std::uint64_t seed) noexcept;
  //! The mean wind (no turbulence) at a height above ground (NED z = 0), where it blows to, NED, m/s.
  Eigen::Vector3d mean_wind_ned(double height_m) const noexcept;
  //! The wind the last step flew in (the mean and the turbulence, averaged over its physics sub-steps), m/s.
  const Eigen::Vector3d& wind_ned() const noexcept { return wind_; }

  double time_s() const noexcept { return t_s_; }
  const Eigen::Vector3d& pos_ned() const noexcept { return pos_; }
  const Eigen::Vector3d& vel_ned() const noexcept { return vel_; }
  //! The vehicle's acceleration over the last step: the thrust's and the drag's, m/s^2.
  Eigen::Vector3d acc_ned() const noexcept { return acc_ + drag_; }
  //! The thrust's acceleration alone: g tan(tilt) horizontally, thrust - g vertically (NED), m/s^2.
  const Eigen::Vector3d& thrust_acc_ned() const noexcept { return acc_; }
  //! The horizontal acceleration the position controller asked for (within g tan(angle_max)), NE, m/s^2.
  const Eigen::Vector2d& accel_target_ne() const noexcept { return accel_target_ne_; }
  //! The sub-mode in force: Velocity or PositionVelocity (a Brake is one).
  SetpointKind submode() const noexcept { return submode_; }
  //! The GUIDED target as it stands (moved on along its velocity and acceleration since it arrived).
  const Eigen::Vector3d& target_pos_ned() const noexcept { return target_pos_; }
  const Eigen::Vector3d& target_vel_ned() const noexcept { return target_vel_; }
  const Eigen::Vector3d& target_acc_ned() const noexcept { return target_acc_; }
  //! AC_PosControl's desired trajectory (the shaped one the controllers follow).
  Eigen::Vector3d pos_desired_ned() const noexcept;
  Eigen::Vector3d vel_desired_ned() const noexcept;
  double throttle() const noexcept { return throttle_; }
  //! g tan(angle_max): the horizontal acceleration the lean-angle limit allows, m/s^2.
  double accel_max_lean_mps2() const noexcept;

 private:
  // AC_PosControl's controllers and shaping (names as poscontrol.py's)
  void start_controllers(bool accel_from_estimate) noexcept;
  void ne_init_controller(bool accel_from_estimate) noexcept;
  void d_init_controller() noexcept;
  void advance_ne(double dt) noexcept;
  void advance_d(double dt) noexcept;
  double overspeed_gain() const noexcept;
  Eigen::Vector2d input_vel_accel_ne(const Eigen::Vector2d& vel, const Eigen::Vector2d& accel, double dt) noexcept;
  double input_vel_accel_d(double vel, double accel, double dt) noexcept;
  void input_pos_vel_accel_ne(Eigen::Vector2d& pos, Eigen::Vector2d& vel, const Eigen::Vector2d& accel,
                              double dt) noexcept;
  void input_pos_vel_accel_d(double& pos, double& vel, double accel, double dt) noexcept;
  Eigen::Vector2d ne_update_controller(double dt) noexcept;
  void d_update_controller(double dt) noexcept;
  void guided(double dt) noexcept;
  void tilt(const Eigen::Vector2d& accel_ne, double dt) noexcept;
  Eigen::Vector3d drag(const Eigen::Vector3d& vel, const Eigen::Vector3d& wind) const noexcept;
  Eigen::Vector3d flown_drag(double dt) noexcept;  // over a step: the turbulence's sub-steps
  double uniform() noexcept;                       // the turbulence's draws: [0, 1), and N(0, 1) (SITL's polar
  double normal() noexcept;                        // Box-Muller, Aircraft::rand_normal)
  double lift_mps2(double throttle) const noexcept;

  AutopilotConfig config_;
  ConfigCheck check_;
  double t_s_ = 0.0;
  // the airframe
  Eigen::Vector3d pos_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d vel_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d acc_ = Eigen::Vector3d::Zero();   // the thrust's (the estimate the controllers initialise from)
  Eigen::Vector3d drag_ = Eigen::Vector3d::Zero();
  double att_[2] = {0.0, 0.0};         // the tilt about N and E: tan(att) g = the acceleration, rad
  double att_target_[2] = {0.0, 0.0};  // the attitude command model's target, its rate and acceleration
  double att_rate_[2] = {0.0, 0.0};
  double att_accel_[2] = {0.0, 0.0};
  double throttle_ = 0.39;             // the motors' (lagging throttle_in_)
  // the GUIDED target
  SetpointKind submode_ = SetpointKind::Velocity;
  Eigen::Vector3d target_pos_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d target_vel_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d target_acc_ = Eigen::Vector3d::Zero();
  double received_s_ = 0.0;
  // AC_PosControl: limits
  double vel_max_ne_ = 10.0, accel_max_ne_ = 2.5, jerk_max_ne_ = 5.0;
  double vel_max_up_ = 2.5, vel_max_down_ = 1.5, accel_max_d_ = 1.0, jerk_max_d_ = 5.0;
  // horizontal: desired trajectory, targets, the limit vector
  Eigen::Vector2d pos_desired_ne_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d vel_desired_ne_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d accel_desired_ne_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d vel_target_ne_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d accel_target_ne_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d limit_ne_ = Eigen::Vector2d::Zero();
  // vertical
  double pos_desired_d_ = 0.0, vel_desired_d_ = 0.0, accel_desired_d_ = 0.0;
  double vel_target_d_ = 0.0, accel_target_d_ = 0.0;
  double throttle_in_ = 0.39;
  // the position P controllers (AC_P_2D, AC_P_1D): their limits and last error
  double p_ne_error_max_ = 0.0, p_ne_d1_max_ = 0.0;
  Eigen::Vector2d p_ne_error_ = Eigen::Vector2d::Zero();
  double p_d_error_min_ = 0.0, p_d_error_max_ = 0.0, p_d_d1_max_ = 0.0, p_d_error_ = 0.0;
  // the horizontal velocity PID (AC_PID_2D)
  Eigen::Vector2d v_ne_error_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d v_ne_derivative_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d v_ne_integrator_ = Eigen::Vector2d::Zero();
  bool v_ne_reset_ = true;
  // the vertical velocity P (AC_PID_Basic, P only) and the acceleration PID (AC_PID_Basic)
  double v_d_error_ = 0.0;
  bool v_d_reset_ = true;
  double a_d_error_ = 0.0, a_d_integrator_ = 0.0;
  bool a_d_reset_ = true;
  // the wind: SITL's turbulence filters (Aircraft::turbulence_horizontal_speed, _vertical_speed), the draws'
  // generator (SplitMix64) and the polar method's second value, the last step's wind
  double turb_h_ = 0.0, turb_v_ = 0.0;
  std::uint64_t rng_state_ = 0;
  double normal_cached_ = 0.0;
  bool has_normal_cached_ = false;
  Eigen::Vector3d wind_ = Eigen::Vector3d::Zero();
};

}  // namespace landguide
