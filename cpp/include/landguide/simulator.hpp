// landguide — the point-mass engagement simulator of the paper's Sections IV and V, stepped from Python or C++.
//
// The UAV is a point mass whose speed, heading and flight-path angle integrate the commanded rates (the paper's
// point-mass model); the ground vehicle follows a TargetMotion. The guidance runs once per control period; in
// between, UAV and vehicle are integrated together by classical RK4 (substeps per period) with the command held.
// Positions are integrated in NED; r_xy, r_z and psi come from positions (engagement_from_ned), so nothing is
// singular as r_xy -> 0. Algorithm 1's guards hold within the period as in integrate_rates.
//
// Bounds: control_period_s in [1e-4, 1] s and at most kMaxSteps control periods (t_max_s / control_period_s), so a
// run ends; recording, at most kMaxRecordedSteps (a Sample is 320 bytes: 320 MB at most).
// Memory: the constructor reserves the whole record (t_max_s / control_period_s samples) when recording; step()
// then allocates nothing.
#pragma once

#include <vector>

#include "landguide/engagement.hpp"
#include "landguide/guidance.hpp"
#include "landguide/motion.hpp"

namespace landguide {

//! The most control periods a run may take (t_max_s / control_period_s), and the most it may record.
constexpr double kMaxSteps = 1e8;
constexpr double kMaxRecordedSteps = 1e6;

//! Why a simulation stopped (or that it runs on).
#define LANDGUIDE_STOP_REASON_VALUES(V)                                                                        \
  V(Running, 0, "not stopped")                                                                                \
  V(Touchdown, 1, "r_xy < touchdown_r_xy_m and |r_z| < touchdown_r_z_m")                                      \
  V(TimeLimit, 2, "t reached t_max_s")                                                                        \
  V(GuidanceError, 3, "the guidance returned an error status (Summary::guidance_status says which)")          \
  V(BelowDeck, 4, "the UAV went more than touchdown_r_z_m below the deck away from it")
enum class StopReason : int { LANDGUIDE_STOP_REASON_VALUES(LANDGUIDE_ENUM_VALUE_) };
LANDGUIDE_DECLARE_CHOICE(StopReason, LANDGUIDE_STOP_REASON_VALUES)

//! Where the engagement begins (the paper's Section IV start by default): the vehicle at the origin, the UAV
//! r_xy0_m from it at the bearing psi0_rad, -r_z0_m above it.
#define LANDGUIDE_INITIAL_CONDITIONS_PARAMS(P, S)                                                              \
  P(double, r_xy0_m, 100.0, "m", range::non_negative(), "initial horizontal range")                           \
  P(double, r_z0_m, -173.20508075688772, "m", range::finite(), "initial vehicle height minus UAV height")     \
  P(double, psi0_rad, -kPi / 3, "rad", range::finite(), "initial LOS azimuth")                                \
  P(double, v_p0_mps, 5.0, "m/s", range::non_negative(), "initial UAV speed")                                 \
  P(double, alpha_p0_rad, -kPi / 3, "rad", range::finite(), "initial UAV heading")                            \
  P(double, gamma0_rad, 0.0, "rad", range::open(-kPi / 2, kPi / 2, "(-pi/2, pi/2)"), "initial UAV flight-path angle")
struct InitialConditions {
  LANDGUIDE_DECLARE_PARAMS(LANDGUIDE_INITIAL_CONDITIONS_PARAMS)
};
LANDGUIDE_DECLARE_TABLE(InitialConditions, LANDGUIDE_INITIAL_CONDITIONS_PARAMS, "the engagement's start")

//! Everything a simulation is built from. Defaults: the paper's Section IV start (V_p0 = 5 m/s, R_xy0 = 100 m,
//! R_z0 = -100 sqrt(3) m, alpha_p0 = psi_0 = -pi/3, gamma_0 = 0), a stationary vehicle at the origin, 60 Hz.
#define LANDGUIDE_SIM_CONFIG_PARAMS(P, S)                                                                      \
  S(GuidanceConfig, guidance, "the guidance under test")                                                      \
  S(TargetMotion, target, "the vehicle's motion model")                                                       \
  S(InitialConditions, initial, "the engagement's start")                                                     \
  P(double, control_period_s, 1.0 / 60.0, "s", range::closed(1e-4, 1.0), "the guidance period")              \
  P(int, substeps, 1, "", range::closed(1.0, 1000.0), "RK4 steps per control period")                         \
  P(double, t_max_s, 300.0, "s", range::left_open(0.0, 1e5), "the time limit")                                \
  P(double, touchdown_r_xy_m, 0.3, "m", range::positive(), "touchdown when r_xy is below this ...")           \
  P(double, touchdown_r_z_m, 0.3, "m", range::positive(), "... and |r_z| below this")
struct SimConfig {
  LANDGUIDE_DECLARE_PARAMS(LANDGUIDE_SIM_CONFIG_PARAMS)
  bool record = true;  //!< keep a Sample per control period (the run's choice, not a parameter)
};
LANDGUIDE_DECLARE_TABLE(SimConfig, LANDGUIDE_SIM_CONFIG_PARAMS, "the paper's point-mass engagement")

//! One control period's record: the state the guidance saw and what it commanded.
struct Sample {
  double t_s = 0.0;                 //!< time, s
  Eigen::Vector3d uav_ned_m;        //!< UAV position, NED, m
  Eigen::Vector3d target_ned_m;     //!< vehicle position, NED, m (down = 0: the deck)
  EngagementState state;            //!< engagement state
  Command command;                  //!< the guidance's command (with kinematics, S, gains, phase, stage)
};

//! What a run came to.
struct Summary {
  StopReason reason = StopReason::Running;  //!< why it stopped
  Result guidance_status = Result::Ok;      //!< the last guidance status
  double time_s = 0.0;                      //!< time at the stop, s
  EngagementState final_state;              //!< state at the stop
  Kinematics final_kinematics;              //!< its kinematics (r_xy_dot, r_z_dot, theta, ...)
  double zeta_error_rad = 0.0;              //!< wrap(psi - alpha_t - zeta_des) at the stop
  double alpha_error_rad = 0.0;             //!< wrap(alpha_p - alpha_t) at the stop
  double v_p_max_mps = 0.0;                 //!< largest UAV speed
  double v_p_dot_abs_max = 0.0;             //!< largest |v_p_dot| commanded, m/s^2
  double alpha_p_dot_abs_max = 0.0;         //!< largest |alpha_p_dot| commanded, rad/s
  double gamma_dot_abs_max = 0.0;           //!< largest |gamma_dot| commanded, rad/s
  double phase_switch_time_s = -1.0;        //!< when phase 2 began, s (-1: never)
  std::vector<double> stage_switch_times_s; //!< when each new stage began, s
  long steps = 0;                           //!< control periods run
};

//! Validates a SimConfig: the guidance config, the motion model and the simulation's own numbers.
ConfigCheck validate_sim_config(const SimConfig& config) noexcept;

//! The simulator. Build from a config, then step() or run().
class Simulator {
 public:
  //! Validates the config (check() tells) and sets the initial state; reserves the record.
  explicit Simulator(const SimConfig& config);

  //! One control period: touchdown check, guidance step, RK4 over the period. Returns the reason once stopped.
  StopReason step() noexcept;
  //! Steps until a stop; returns the reason.
  StopReason run() noexcept;

  //! The validation result.
  const ConfigCheck& check() const noexcept { return check_; }
  //! The config as given.
  const SimConfig& config() const noexcept { return config_; }
  //! Recorded samples (empty unless config.record).
  const std::vector<Sample>& samples() const noexcept { return samples_; }
  //! The summary so far (final once stopped).
  const Summary& summary() const noexcept { return summary_; }
  //! Current time, s.
  double time_s() const noexcept { return t_s_; }

 private:
  struct State {  // what RK4 integrates
    Eigen::Vector3d uav_ned;
    VelocitySetpoint uav_vel;
    TargetState target;
  };
  State derivative(const State& s, double t, const Eigen::Vector3d& u) const noexcept;
  EngagementState engagement(const State& s, double t) const noexcept;
  void stop(StopReason reason, const EngagementState& state) noexcept;

  SimConfig config_;
  ConfigCheck check_;
  Guidance guidance_;
  State state_;
  double t_s_ = 0.0;
  Summary summary_;
  std::vector<Sample> samples_;
};

}  // namespace landguide
