// landguide — the whole landing in closed loop, in C++: the LandingController flown against the AutopilotModel
// (ArduCopter's GUIDED as firmware_sim has it), the ground vehicle on a TargetMotion, the links between them as a
// companion computer sees them. For campaigns (thousands of landings a minute) where firmware_sim over MAVLink is
// too slow.
//
// Clocks (one, the simulator's, from t = 0):
// - physics: the autopilot model and the vehicle (advance_target, RK4) every physics_dt_s;
// - the vehicle's fixes: taken every 1 / fix_rate_hz with Gaussian noise on position, velocity and heading,
//   received fix_latency_s later and given to the controller then with age_s = fix_latency_s (the estimator
//   compensates it); the first, at t = 0, with age 0;
// - the UAV's telemetry: position and velocity sampled every 1 / uav_rate_hz (at the first physics step on or after
//   its time) with Gaussian noise, received uav_latency_s later; the first, at t = 0, taken as received then;
// - the controller: every 1 / control_rate_hz on the newest telemetry received (UavMeasurement.age_s its age); its
//   setpoint goes to the autopilot model at once (None: the one in force kept).
// The run engages at t = 0 and ends when the controller is Done (landed) or Aborted, at t_max_s, when the UAV goes
// more than below_deck_m below the deck's height (NED z = 0) off the deck, or when it touched the deck and the
// controller did not see the contact within contact_timeout_s. The deck: a square of deck_size_m turning with the
// vehicle at z = 0; a UAV coming down onto it stops there and rides with it (the autopilot model no longer flown),
// which is what the controller's contact test sees.
//
// The sensors (sensors.hpp; each off by default, so the runs are those of before them bit for bit):
// - deck_gnss: the deck receiver's error (a Gauss-Markov bias and white noise) added to each fix's position at its
//   time; uav_gnss: the UAV's added to the telemetry's position. The UAV's bias is its autopilot's frame too: a
//   setpoint's position is flown where the autopilot's (biased) estimate puts it (pos_ned less the bias now);
// Each sensor draws from its own generator seeded from the run's seed: turning one on leaves the others' draws.
//
// The truth (no noise, no latency) gives the touchdown figures: at the touchdown box, at the controller's instant
// (interpolated between physics steps; TouchdownSummary has the same on the measurements), and at the touch, at its
// physics step. Deterministic: one seed (std::mt19937_64) gives the same run, bit for bit. Memory: everything by
// value (a LandingSim is about 42 kB); nothing allocates, nothing throws.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>

#include "landguide/autopilot_model.hpp"
#include "landguide/landing_controller.hpp"
#include "landguide/motion.hpp"
#include "landguide/sensors.hpp"

namespace landguide {

//! The most fixes, and telemetry samples, a LandingSim holds in flight (their latencies are validated against it).
inline constexpr int kLandingSimInFlight = 64;

//! Everything a closed-loop landing is built from. Defaults: the bridge's landing, firmware_sim's autopilot, a
//! stationary vehicle at the origin, the UAV 20 m south of it (behind: zeta_des 0) and 15 m above, hovering. The
//! fixes' noise is of the order of SITL's vehicles' (the ship's reports are exact, the rover's its EKF's) and an
//! RTK receiver's; the UAV's telemetry is ArduCopter's EKF's on SITL (a little behind the truth, smooth; its
//! figures in docs/results.md). The run's figures: docs/simulator.md.
#define LANDGUIDE_LANDING_SIM_CONFIG_PARAMS(P, S)                                                              \
  S(LandingConfig, controller, "the landing (its control_period_s set from control_rate_hz)")                 \
  S(AutopilotConfig, autopilot, "the autopilot and airframe")                                                 \
  S(TargetMotion, target, "the vehicle's motion")                                                             \
  P(bool, autopilot_reach, true, "", range::any(), "the law's accelerations within the autopilot's (autopilot_reach)") \
  P(double, target_north_m, 0.0, "m", range::finite(), "the vehicle's start, North")                          \
  P(double, target_east_m, 0.0, "m", range::finite(), "... East")                                             \
  P(double, deck_size_m, 10.0, "m", range::positive(), "the deck's side (firmware_sim's SIM_SHIP_DSIZE)")      \
  P(double, control_rate_hz, 60.0, "Hz", range::closed(1.0, 1000.0), "the controller's rate")                 \
  P(double, physics_dt_s, 0.01, "s", range::closed(1e-4, 0.1), "the autopilot model's and the vehicle's step (firmware_sim's)") \
  P(double, fix_rate_hz, 5.0, "Hz", range::left_open(0.0, 100.0), "the vehicle's fixes")                     \
  P(double, fix_latency_s, 0.1, "s", range::non_negative(), "from a fix's time to its reception")             \
  P(bool, fix_velocity, true, "", range::any(), "fixes carry the vehicle's velocity ...")                     \
  P(bool, fix_heading, true, "", range::any(), "... and heading")                                             \
  P(double, fix_pos_sigma_m, 0.01, "m", range::non_negative(), "a fix's 1-sigma noise: position (each axis)") \
  P(double, fix_vel_sigma_mps, 0.01, "m/s", range::non_negative(), "... velocity (each axis)")                \
  P(double, fix_heading_sigma_rad, 0.002, "rad", range::non_negative(), "... heading")                        \
  P(double, uav_rate_hz, 50.0, "Hz", range::left_open(0.0, 1000.0), "the UAV's telemetry (LOCAL_POSITION_NED)") \
  P(double, uav_latency_s, 0.03, "s", range::non_negative(), "from its time to its reception")                \
  P(double, uav_pos_sigma_m, 0.005, "m", range::non_negative(), "its 1-sigma noise: position (each axis)")    \
  P(double, uav_vel_sigma_mps, 0.01, "m/s", range::non_negative(), "... velocity (each axis)")                \
  P(double, below_deck_m, 0.3, "m", range::positive(), "a UAV this far below the deck's height (off the deck): stopped") \
  P(double, contact_timeout_s, 2.0, "s", range::positive(), "on the deck this long without the controller's Done: stopped") \
  P(double, t_max_s, 300.0, "s", range::left_open(0.0, 1e5), "the run's time limit")                        \
  LANDGUIDE_LANDING_SIM_SENSOR_PARAMS(P, S)
// The sensors (issue 24, sensors.hpp), each off by default: the receivers' GNSS errors (none) and the relative
// sources (not flown).
#define LANDGUIDE_LANDING_SIM_SENSOR_PARAMS(P, S)                                                              \
  S(GnssErrorConfig, deck_gnss, "the deck's receiver: its error on each fix's position, beyond fix_pos_sigma_m") \
  S(GnssErrorConfig, uav_gnss, "the UAV's: its error on the telemetry's position, beyond uav_pos_sigma_m (the autopilot's frame)")
struct LandingSimConfig {
  LANDGUIDE_DECLARE_PARAMS(LANDGUIDE_LANDING_SIM_CONFIG_PARAMS)
  // The start and the noise's seed: the run's, not parameters (a scenario's [initial], its simulation.seed).
  Eigen::Vector3d uav_pos_ned = Eigen::Vector3d(-20.0, 0.0, -15.0);  //!< the UAV's start, m
  Eigen::Vector3d uav_vel_ned = Eigen::Vector3d::Zero();             //!< m/s
  std::uint64_t seed = 1;                                            //!< the noise's
};
namespace detail {
inline constexpr const char* kLandingSimOwned[] = {"controller.control_period_s", nullptr};
}  // namespace detail
LANDGUIDE_DECLARE_TABLE_OWNED(LandingSimConfig, LANDGUIDE_LANDING_SIM_CONFIG_PARAMS,
                              "the whole landing in closed loop: the controller against the autopilot model",
                              detail::kLandingSimOwned)

//! Validates a LandingSimConfig: its own fields by name; a sub-config's failure as "controller", "autopilot" or
//! "target" with the sub-config's message dotted under it ("autopilot.wp_accel_mps2 must be ...").
ConfigCheck validate_landing_sim_config(const LandingSimConfig& config) noexcept;

//! Why a run stopped (or that it runs on).
#define LANDGUIDE_LANDING_SIM_STOP_VALUES(V)                                                                   \
  V(Running, 0, "not stopped")                                                                                \
  V(Landed, 1, "the controller is Done (contact)")                                                            \
  V(Aborted, 2, "the controller gave up (LandingSimResult::reason says why)")                                 \
  V(TimeLimit, 3, "t_max_s reached")                                                                          \
  V(BelowDeck, 4, "the UAV went below_deck_m below the deck's height off the deck")                           \
  V(ContactMissed, 5, "on the deck contact_timeout_s without the controller's Done (e.g. hit in a go-around)") \
  V(ControllerError, 6, "engage() or step() returned an error (LandingSimResult::controller_status)")         \
  V(InvalidConfig, 7, "the config failed validation (LandingSim::config_check())")
enum class LandingSimStop : int { LANDGUIDE_LANDING_SIM_STOP_VALUES(LANDGUIDE_ENUM_VALUE_) };
LANDGUIDE_DECLARE_CHOICE(LandingSimStop, LANDGUIDE_LANDING_SIM_STOP_VALUES)

//! One transition of the controller, and the cycle's time.
struct LandingSimTransition {
  double t_s = 0.0;
  LandingTransition transition;  //!< the state entered, why, in words
};

//! What a run came to.
struct LandingSimResult {
  bool landed = false;                              //!< stop == Landed
  LandingSimStop stop = LandingSimStop::Running;
  LandingState state = LandingState::Idle;          //!< the controller's, at the stop
  LandingReason reason = LandingReason::None;       //!< its last transition's
  Result controller_status = Result::Ok;            //!< the last error engage() or step() returned
  double time_s = 0.0;                              //!< at the stop, s
  long control_steps = 0;                           //!< controller cycles run
  int go_arounds = 0;
  int reseeds = 0;
  TouchdownSummary summary;                         //!< the controller's (on its measurements)
  // The truth at the touchdown box (the cycle the controller met it: the last time, if several).
  bool box_valid = false;
  double box_t_s = 0.0;
  double box_relative_speed_mps = 0.0;              //!< |v_uav - v_deck|, m/s
  double box_relative_vertical_speed_mps = 0.0;     //!< its vertical part, m/s
  double box_zeta_error_rad = 0.0;                  //!< wrap(psi - alpha_t - zeta_des), rad
  double box_theta_rad = 0.0;                       //!< atan2(height, r_xy), rad
  double box_theta_error_rad = 0.0;                 //!< box_theta_rad - theta_des, rad
  double box_r_xy_m = 0.0;
  double box_height_m = 0.0;                        //!< above the deck, m
  // The truth at contact (the UAV's first touch of the deck), and at the controller's Done.
  bool contact_valid = false;
  double contact_t_s = 0.0;
  double contact_offset_m = 0.0;                    //!< horizontal distance from the deck's centre, m
  double contact_relative_speed_mps = 0.0;          //!< |v_uav - v_deck| at the touch, m/s
  double contact_vertical_speed_mps = 0.0;          //!< down, m/s
  double done_t_s = 0.0;                            //!< when the controller said Done, s
  double done_offset_m = 0.0;                       //!< the UAV's distance from the deck's centre then, m
  // extremes over the run
  double min_height_m = 0.0;                        //!< the UAV's lowest height above the deck's level, m
  double max_speed_mps = 0.0;                       //!< its greatest speed, m/s
  // the controller's transitions, in order (the first kMaxTransitions; transitions_total counts them all)
  static constexpr int kMaxTransitions = 32;
  int transition_count = 0;
  int transitions_total = 0;
  LandingSimTransition transitions[kMaxTransitions];
  // the sensors (issue 24): relative fixes, and the deck-minus-UAV GNSS bias at the stop
  double bias_true_north_m = 0.0;                   //!< the deck receiver's bias less the UAV's, North, at the stop, m
  double bias_true_east_m = 0.0;                    //!< ... East, m
};

//! The closed-loop landing. Build from a config (validated: check ok()), then step() or run().
class LandingSim {
 public:
  explicit LandingSim(const LandingSimConfig& config) noexcept;
  bool ok() const noexcept { return check_.code == Result::Ok; }
  const ConfigCheck& config_check() const noexcept { return check_; }
  const LandingSimConfig& config() const noexcept { return config_; }

  //! One control period: the physics up to the controller's next instant, the fixes and telemetry received by then,
  //! the controller's step and its setpoint to the autopilot. The stop reason once stopped (then nothing happens).
  LandingSimStop step() noexcept;
  //! Steps until a stop.
  LandingSimStop run() noexcept;

  const LandingSimResult& result() const noexcept { return result_; }
  const LandingController& controller() const noexcept { return controller_; }
  const AutopilotModel& autopilot() const noexcept { return autopilot_; }
  const LandingOutput& output() const noexcept { return out_; }   //!< the last cycle's
  double time_s() const noexcept { return t_control_s_; }          //!< the last controller instant, s
  //! The truth now (the last physics step): the UAV's position and velocity, the vehicle's state.
  const Eigen::Vector3d& uav_pos_ned() const noexcept { return uav_pos_; }
  const Eigen::Vector3d& uav_vel_ned() const noexcept { return uav_vel_; }
  const TargetState& target_state() const noexcept { return target_; }

 private:
  static constexpr int kRing = kLandingSimInFlight;
  struct Telemetry {
    double t_s = 0.0;
    Eigen::Vector3d pos_ned = Eigen::Vector3d::Zero();
    Eigen::Vector3d vel_ned = Eigen::Vector3d::Zero();
  };
  struct Truth {  // at one physics instant
    double t_s = 0.0;
    Eigen::Vector3d uav_pos = Eigen::Vector3d::Zero();
    Eigen::Vector3d uav_vel = Eigen::Vector3d::Zero();
    TargetState target;
  };

  void physics_step() noexcept;
  void take_fix(double t_s, const TargetState& state) noexcept;
  void sample_uav() noexcept;
  Truth truth_at(double t_s) const noexcept;
  void stop(LandingSimStop why) noexcept;
  void record_transition(double t_s, const LandingTransition& transition) noexcept;
  void truth_at_box(double t_s) noexcept;
  double normal(double sigma) noexcept;

  LandingSimConfig config_;
  ConfigCheck check_;
  LandingController controller_;
  AutopilotModel autopilot_;
  LandingOutput out_;
  LandingSimResult result_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  long control_k_ = 0;         // controller cycles so far (t = k / control_rate_hz)
  double t_control_s_ = 0.0;
  long physics_n_ = 0;         // physics steps so far (t = n physics_dt_s)
  double t_phys_s_ = 0.0;
  Truth prev_;                 // the physics instant before the last
  Eigen::Vector3d uav_pos_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d uav_vel_ = Eigen::Vector3d::Zero();
  TargetState target_;
  bool on_deck_ = false;       // the UAV came down onto the deck: rides with it
  Eigen::Vector2d deck_offset_ = Eigen::Vector2d::Zero();  // where, in the deck's frame
  bool below_deck_ = false;
  long fix_i_ = 0;             // fixes taken (the next at fix_i / fix_rate_hz)
  long uav_j_ = 0;             // telemetry samples taken
  TargetFix fixes_[kRing];     // taken, not yet received (a ring)
  int fix_first_ = 0, fix_count_ = 0;
  Telemetry telemetry_[kRing]; // taken (a ring of the newest)
  int tel_next_ = 0, tel_count_ = 0;
  double last_box_t_s_ = -1.0;
  // the sensors (issue 24)
  GnssError deck_gnss_;
  GnssError uav_gnss_;
};

}  // namespace landguide
