// landguide — the whole landing as one state machine: the target estimator, the paper's guidance (the approach),
// the final approach along a deck-fixed line, the finish on the deck, the go-around and its retry, and the hold
// while the vehicle's data is stale. The bridge (MAVLink), the simulator and a companion computer fly this one
// controller; each keeps only its own link, clock and failsafes.
//
// Each cycle: the vehicle's fixes go in as they come (add_fix), then step() with the UAV's measured NED position and
// velocity returns the setpoint to send and the controller's state. Every transition carries a reason and a line of
// text. The states:
//
//   Approach       the paper's guidance (two-phase surfaces, multi-stage gains), its rates integrated into the
//                  reference (velocity_ned, acceleration_ned: Section VI), scaled down to what the autopilot flies
//   FinalApproach  below final_approach_m of range: the law's command is computed and recorded, the line flown
//   Finish         from the touchdown box: match the deck and go down onto it; Done at contact
//   GoAround       fly back out to the retry point on the approach's line; then Approach again (retries times)
//   Hold           no fix for stale_target_s: hold position; resume (a new engagement) when fixes come back
//   Done           contact with the deck: the caller disarms
//   Aborted        the landing is given up (retries used up, a timeout, refused setpoints, a runaway): the caller
//                  brakes and hands the vehicle back
//
// Each state is a mode with its own data and entry actions; a transition's state is its reason's row of the
// transition table (kTransitions). Before a state's step the supervisors run, in one order (supervise() in
// landing_controller.cpp): the position jump, the fixes (Hold), the estimate, the re-seed storm and the range's
// growth; what a state sends passes the envelope (refuse_timeout_s of refusals: abort).
//
// Frames: local NED, metres, seconds on the caller's clock. Memory: everything by value, fixed-size Eigen; nothing
// here allocates, and no call throws.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>

#include "landguide/final_approach.hpp"
#include "landguide/finish.hpp"
#include "landguide/guidance.hpp"
#include "landguide/setpoint.hpp"
#include "landguide/target_estimator.hpp"
#include "landguide/xi_predictor.hpp"

namespace landguide {

//! The controller's state.
#define LANDGUIDE_LANDING_STATE_VALUES(V)                                                                      \
  V(Idle, 0, "not engaged yet")                                                                               \
  V(Approach, 1, "the paper's guidance")                                                                      \
  V(FinalApproach, 2, "the deck-fixed line to the touchdown box")                                             \
  V(Finish, 3, "matching the deck, going down onto it")                                                       \
  V(GoAround, 4, "flying back out to the retry point")                                                        \
  V(Hold, 5, "holding position while the vehicle's data is stale")                                            \
  V(Done, 6, "contact: disarm")                                                                               \
  V(Aborted, 7, "given up: brake and hand back")
enum class LandingState : int { LANDGUIDE_LANDING_STATE_VALUES(LANDGUIDE_ENUM_VALUE_) };
LANDGUIDE_DECLARE_CHOICE(LandingState, LANDGUIDE_LANDING_STATE_VALUES)

//! What a transition is, for whoever flies the controller: its record, a ground station, a campaign's count.
#define LANDGUIDE_TRANSITION_KIND_VALUES(V)                                                                    \
  V(None, 0, "no transition")                                                                                 \
  V(Landing, 1, "on toward the deck")                                                                         \
  V(GoAround, 2, "a go-around: the approach is flown again")                                                  \
  V(Retry, 3, "the retry after a go-around")                                                                  \
  V(Hold, 4, "holding while the vehicle's data is away")                                                      \
  V(Resume, 5, "a new engagement after a hold or the caller's outage")                                        \
  V(Abort, 6, "the landing is given up")
enum class TransitionKind : int { LANDGUIDE_TRANSITION_KIND_VALUES(LANDGUIDE_ENUM_VALUE_) };
LANDGUIDE_DECLARE_CHOICE(TransitionKind, LANDGUIDE_TRANSITION_KIND_VALUES)

//! Why a transition happened: the transition table. Each reason leads to one state, and is of one kind.
#define LANDGUIDE_LANDING_REASON_ROWS(R)                                                                       \
  R(None, 0, Idle, None, "no transition yet")                                                                 \
  R(Engaged, 1, Approach, Landing, "engage(): the guidance begins")                                           \
  R(FinalApproachRange, 2, FinalApproach, Landing, "r_xy below final_approach_m, near the line")              \
  R(TouchdownBox, 3, Finish, Landing, "the touchdown box met slowly enough")                                  \
  R(Contact, 4, Done, Landing, "on the deck")                                                                 \
  R(AnglesOffAt1m, 5, GoAround, GoAround, "approach angles more than go_around_angle_rad off at r_xy = 1 m")  \
  R(TooFastAtBox, 6, GoAround, GoAround, "relative speed at the box above max_touchdown_speed_mps")           \
  R(RangeGrewAfterSwitch, 7, GoAround, GoAround, "r_xy past phase2_max_r_xy_m after the phase switch")        \
  R(LowAndWide, 8, GoAround, GoAround, "below go_around_height_m while wide of the deck")                     \
  R(LostLine, 9, GoAround, GoAround, "the final approach more than final_lost_m from its point")              \
  R(FinishTimeout, 10, GoAround, GoAround, "no contact within finish_timeout_s")                              \
  R(Retry, 11, FinalApproach, Retry, "the retry point reached: the final approach down the line from it")    \
  R(RetriesUsedUp, 12, Aborted, Abort, "a go-around with no retry left, climbed to go_around.climb_m")        \
  R(GoAroundTimeout, 13, Aborted, Abort, "the retry point not reached within go_around_timeout_s")            \
  R(TargetStale, 14, Hold, Hold, "no fix for stale_target_s")                                                 \
  R(TargetBack, 15, Approach, Resume, "fixes again after a hold")                                             \
  R(TargetTimeout, 16, Aborted, Abort, "no fix for stale_target_s + target_timeout_s")                        \
  R(Resumed, 17, Approach, Resume, "resume() after the caller's outage (its link)")                           \
  R(SetpointRefused, 18, Aborted, Abort, "the law refused, or its setpoint was out of the envelope, for refuse_timeout_s") \
  R(RangeGrowth, 19, Aborted, Abort, "the range grew range_growth_m past its least in the approach")          \
  R(ReseedStorm, 20, Aborted, Abort, "reseed_storm re-seeds within reseed_storm_s")                           \
  R(EstimateFailed, 21, Aborted, Abort, "the estimator could not give the vehicle's state")                   \
  R(RetryByGuidance, 22, Approach, Retry,                                                                     \
    "the retry point reached: the guidance again (retry_on_line off, or the point off the line)")               \
  R(PositionJump, 23, Aborted, Abort,                                                                         \
    "the UAV's measured position jumped position_jump_m from where its last one put it (a GPS glitch, an EKF reset)") \
  R(RelativeFixLost, 24, GoAround, GoAround,                                                                  \
    "no relative fix for relative_timeout_s in the final approach or finish, farther than relative_blind_m")
#define LANDGUIDE_REASON_ENUM_(name, value, state, kind, doc) name = value,
enum class LandingReason : int { LANDGUIDE_LANDING_REASON_ROWS(LANDGUIDE_REASON_ENUM_) };
#define LANDGUIDE_REASON_CHOICE_(name, value, state, kind, doc) ::landguide::ChoiceValue{#name, value, doc},
template <>
struct ChoiceTable<LandingReason> {
  static constexpr ChoiceValue rows[] = {LANDGUIDE_LANDING_REASON_ROWS(LANDGUIDE_REASON_CHOICE_)};
  static constexpr const ChoiceValue* values = rows;
  static constexpr int count = static_cast<int>(sizeof(rows) / sizeof(rows[0]));
  static constexpr const char* type_name = "LandingReason";
};

//! One row of the transition table.
struct TransitionRule {
  LandingReason reason;
  LandingState state;   //!< the state it leads to
  TransitionKind kind;
  const char* name;     //!< the reason's, e.g. "LowAndWide"
  const char* doc;      //!< one line
};
#define LANDGUIDE_TRANSITION_RULE_(name, value, state, kind, doc)                                              \
  TransitionRule{LandingReason::name, LandingState::state, TransitionKind::kind, #name, doc},
//! The transition table, in LandingReason's order (kTransitions[int(reason)] is its row).
inline constexpr TransitionRule kTransitions[] = {LANDGUIDE_LANDING_REASON_ROWS(LANDGUIDE_TRANSITION_RULE_)};
inline constexpr int kTransitionCount = static_cast<int>(sizeof(kTransitions) / sizeof(kTransitions[0]));
//! The reason's row (None's for a value out of the table).
const TransitionRule& transition_rule(LandingReason reason) noexcept;

//! What the caller sends this cycle.
#define LANDGUIDE_SETPOINT_KIND_VALUES(V)                                                                      \
  V(None, 0, "nothing (Idle, Done, Aborted)")                                                                 \
  V(Velocity, 1, "vel_ned + acc_ned (SET_POSITION_TARGET_LOCAL_NED, position ignored)")                       \
  V(PositionVelocity, 2, "pos_ned + vel_ned + acc_ned")                                                       \
  V(Brake, 3, "hold pos_ned: velocity and acceleration zero")
enum class SetpointKind : int { LANDGUIDE_SETPOINT_KIND_VALUES(LANDGUIDE_ENUM_VALUE_) };
LANDGUIDE_DECLARE_CHOICE(SetpointKind, LANDGUIDE_SETPOINT_KIND_VALUES)

//! Things that happened this cycle besides a transition (LandingOutput::events bits).
#define LANDGUIDE_LANDING_EVENT_VALUES(V)                                                                      \
  V(Reseeded, 1 << 0, "the reference was more than reseed_m from the UAV: re-seeded")                    \
  V(FinalHold, 1 << 1, "the final approach's hold gate changed (LandingOutput::line.hold)")               \
  V(Refused, 1 << 2, "a setpoint was refused this cycle (refusal says why): braking")                    \
  V(At1m, 1 << 3, "r_xy fell below 1 m: the approach angles were judged (summary().at_1m_*)")             \
  V(LawStepped, 1 << 4, "the guidance ran this cycle (command, law_state valid)")
#define LANDGUIDE_LANDING_EVENT_ENUM_(name, value, doc) Event##name = value,
enum LandingEvent : std::uint32_t { LANDGUIDE_LANDING_EVENT_VALUES(LANDGUIDE_LANDING_EVENT_ENUM_) };
#undef LANDGUIDE_LANDING_EVENT_ENUM_
LANDGUIDE_DECLARE_CHOICE(LandingEvent, LANDGUIDE_LANDING_EVENT_VALUES)

//! Why a setpoint was refused.
#define LANDGUIDE_REFUSAL_VALUES(V)                                                                            \
  V(None, 0, "not refused")                                                                                   \
  V(Law, 1, "the guidance refused the state (command.status)")                                                \
  V(NonFinite, 2, "a non-finite setpoint")                                                                    \
  V(HorizontalSpeed, 3, "faster than max_speed_mps horizontally")                                             \
  V(VerticalSpeed, 4, "faster than max_vertical_mps vertically")                                              \
  V(Acceleration, 5, "more than max_accel_mps2")
enum class Refusal : int { LANDGUIDE_REFUSAL_VALUES(LANDGUIDE_ENUM_VALUE_) };
LANDGUIDE_DECLARE_CHOICE(Refusal, LANDGUIDE_REFUSAL_VALUES)

constexpr int kReseedStormMax = 64;  //!< LandingConfig::reseed_storm at most (the controller's ring of re-seeds)

//! Everything the landing is built from. The sub-configs' approach angles, phase switch and touchdown box are the
//! guidance's and the controller's own (kLandingOwned): the controller sets them, so they are given once.
#define LANDGUIDE_LANDING_CONFIG_PARAMS(P, S)                                                                  \
  S(GuidanceConfig, guidance, "the paper's guidance, flown in the approach")                                  \
  S(TargetEstimatorConfig, estimator, "the vehicle's EKF")                                                    \
  S(FinalApproachConfig, final_approach, "the line to the deck")                                              \
  S(FinishConfig, finish, "the descent onto the deck")                                                        \
  S(GoAroundConfig, go_around, "the go-around's retry point")                                                 \
  S(XiPredictorConfig, xi, "phase 1's xi")                                                                    \
  P(double, control_period_s, 1.0 / 60.0, "s", range::left_open(0.0, 1.0),                                   \
    "the rate integration's step: the caller's cycle (the bridge and LandingSim set it from their rate)")     \
  P(bool, xi_follows_target, true, "", range::any(), "phase 1's xi from the XiPredictor (else the guidance's fixed xi)") \
  P(bool, law_position_reference, false, "", range::any(), "the law's UAV position: the reference's (else the measured)") \
  P(bool, send_position, false, "", range::any(), "PositionVelocity setpoints throughout (else Velocity)")      \
  P(bool, uav_lead, true, "", range::any(), "the UAV's measurement brought to the cycle's time (+ vel x age)") \
  P(double, engage_speed_mps, 1.0, "m/s", range::positive(), "the reference's least speed at a seed")         \
  P(double, reseed_m, 2.0, "m", range::positive(), "re-seed when the reference is this far from the UAV")     \
  P(double, reach_xy_mps2, range::kInf, "m/s^2", range::positive_or_inf(),                                    \
    "the law's horizontal acceleration within this (inf: none; set_reach, autopilot_reach)")                  \
  P(double, reach_z_mps2, range::kInf, "m/s^2", range::positive_or_inf(), "... and its vertical (inf: none)") \
  P(double, drag_ff_per_s, 0.0, "1/s", range::non_negative(),                                                 \
    "a linear drag added to every setpoint's acceleration, for an autopilot that adds it as thrust (not ArduCopter)") \
  P(double, final_approach_m, 4.0, "m", range::non_negative(), "the final approach below this r_xy (0: none)") \
  P(double, final_track_kp, 1.0, "1/s", range::non_negative(), "Velocity setpoints' pull toward the line's point") \
  P(double, final_lost_m, 1.5, "m", range::positive(), "the final approach lost past this from its point")    \
  P(double, touchdown_r_xy_m, 0.3, "m", range::positive(), "the touchdown box: r_xy below this ...")          \
  P(double, touchdown_r_z_m, 0.3, "m", range::positive(), "... and |r_z| below this")                         \
  P(double, max_touchdown_speed_mps, 0.5, "m/s", range::positive(), "relative speed at the box above this: go around") \
  P(double, finish_timeout_s, 10.0, "s", range::positive(), "no contact within this of the box: go around")   \
  P(double, go_around_angle_rad, 20.0 * kPi / 180.0, "rad", range::open(0.0, kPi, "(0, pi)"),                 \
    "approach angle errors at r_xy = 1 m above this: go around")                                              \
  P(double, go_around_height_m, 1.0, "m", range::positive(), "lower than this above the deck ...")            \
  P(double, go_around_r_xy_m, 1.5, "m", range::positive(),                                                    \
    "... while farther than this (x max(1, 1/tan(theta_des))): go around")                                    \
  P(double, go_around_timeout_s, 30.0, "s", range::positive(), "the retry point within this")                 \
  P(int, retries, 1, "", range::closed(0.0, 100.0), "go-arounds that retry")                                  \
  P(bool, retry_on_line, true, "", range::any(),                                                              \
    "a retry flies the final approach down the line from the retry point (else the guidance again)")          \
  P(double, retry_speed_mps, 1.0, "m/s", range::positive(), "the retry's closing speed where it begins")      \
  P(double, phase2_max_r_xy_m, 20.0, "m", range::positive(), "r_xy past this after the phase switch: go around") \
  P(double, stale_target_s, 1.0, "s", range::positive(), "no fix for this long: hold")                        \
  P(double, target_timeout_s, 5.0, "s", range::positive(), "... and abort when it goes on this long")         \
  P(double, refuse_timeout_s, 1.0, "s", range::positive(), "refused setpoints for this long: abort")          \
  P(int, reseed_storm, 0, "", range::closed(0.0, kReseedStormMax), "this many re-seeds within reseed_storm_s: abort (0: off)") \
  P(double, reseed_storm_s, 2.0, "s", range::positive(), "the re-seed storm's window")                        \
  P(double, range_growth_m, 25.0, "m", range::positive(), "the range grown this far past its least in the approach: abort") \
  P(double, relative_timeout_s, 1.0, "s", range::non_negative(),                                              \
    "once a relative fix was used: none for this long in FinalApproach or Finish, beyond relative_blind_m: go around (0: off)") \
  P(double, relative_blind_m, 1.0, "m", range::non_negative(),                                                \
    "within this of the deck (3-D) a lost relative fix is flown on: the estimated bias corrects the absolute fixes") \
  P(double, position_jump_m, 5.0, "m", range::positive(),                                                     \
    "the UAV's measured position this far from where its last one and its velocity put it: abort")            \
  P(double, max_speed_mps, 15.0, "m/s", range::positive(), "the envelope of what is sent: horizontal speed")  \
  P(double, max_vertical_mps, 5.0, "m/s", range::positive(), "... vertical speed")                            \
  P(double, max_accel_mps2, 20.0, "m/s^2", range::positive(), "... acceleration")
struct LandingConfig {
  LANDGUIDE_DECLARE_PARAMS(LANDGUIDE_LANDING_CONFIG_PARAMS)
};
namespace detail {
inline constexpr const char* kLandingOwned[] = {
    "final_approach.theta_des", "final_approach.zeta_des", "final_approach.touchdown_r_xy_m",
    "final_approach.touchdown_r_z_m", "go_around.theta_des", "go_around.zeta_des", "xi.zeta_des", "xi.r_switch_m",
    nullptr};
}  // namespace detail
LANDGUIDE_DECLARE_TABLE_OWNED(LandingConfig, LANDGUIDE_LANDING_CONFIG_PARAMS, "the whole landing", detail::kLandingOwned)

//! The horizontal and vertical accelerations an ArduCopter's GUIDED mode gives its own corrections, for the law
//! (LandingController::set_reach): WP_ACC and 80 % of the lean limit g tan(ATC_ANGLE_MAX) horizontally (the rest is
//! left for the drag and a margin), WP_ACC_Z vertically. An argument that is not positive and finite is not known.
struct Reach {
  double xy_mps2 = range::kInf;
  double z_mps2 = range::kInf;
};
Reach autopilot_reach(double wp_accel_mps2, double wp_accel_z_mps2, double angle_max_rad) noexcept;

//! Validates a landing config (its sub-configs' fields dotted: "final_approach.shape"); names the first field.
ConfigCheck validate_landing_config(const LandingConfig& config) noexcept;

//! The UAV's measurement for one cycle (local NED).
struct UavMeasurement {
  double t_s = 0.0;                                   //!< the cycle's time, s
  Eigen::Vector3d pos_ned = Eigen::Vector3d::Zero();  //!< measured position, m
  Eigen::Vector3d vel_ned = Eigen::Vector3d::Zero();  //!< measured velocity, m/s
  double age_s = 0.0;                                 //!< how old they are at t_s, s (uav_lead)
};

//! The first field of a measurement that is not finite ("t_s", "pos_ned", "vel_ned", "age_s"), or nullptr: what
//! engage(), resume() and step() refuse with ErrorNonFiniteInput (the bindings' ValueError names it).
const char* non_finite_field(const UavMeasurement& uav) noexcept;

//! The touchdown figures, taken at the box on the measured state (the fields of `landguide simulate --json`).
struct TouchdownSummary {
  bool valid = false;                 //!< the box has been met
  double touchdown_time_s = 0.0;      //!< since engage(), s
  double r_xy_m = 0.0, r_z_m = 0.0, r_xy_dot_mps = 0.0, r_z_dot_mps = 0.0;
  double relative_speed_mps = 0.0, relative_vertical_speed_mps = 0.0, v_p_mps = 0.0, v_t_mps = 0.0;
  double zeta_error_rad = 0.0, theta_rad = 0.0, theta_error_rad = 0.0, alpha_error_rad = 0.0, gamma_rad = 0.0;
  // peaks over the approach flown: v_p, |v_p_dot|, |alpha_p_dot|, |gamma_dot|
  double v_p_max_mps = 0.0, v_p_dot_abs_max_mps2 = 0.0, alpha_p_dot_abs_max_rads = 0.0, gamma_dot_abs_max_rads = 0.0;
  double phase_switch_time_s = std::numeric_limits<double>::quiet_NaN();  //!< since engage(); NaN: none
  static constexpr int kMaxStageSwitches = 16;
  int stage_switches = 0;
  double stage_switch_times_s[kMaxStageSwitches] = {};
  bool has_at_1m = false;             //!< the approach angles at r_xy = 1 m (this approach's)
  double zeta_error_at_1m_rad = 0.0, theta_at_1m_rad = 0.0;
  // the box on the raw measurement (no uav_lead), and the measurement's age
  double raw_zeta_error_rad = 0.0, raw_theta_rad = 0.0, raw_r_xy_m = 0.0, raw_r_z_m = 0.0, uav_age_s = 0.0;
  double box_t_s = 0.0;               //!< the caller's clock at the box, s
  Eigen::Vector3d box_uav_pos_ned = Eigen::Vector3d::Zero();   //!< led, m
  Eigen::Vector3d box_deck_pos_ned = Eigen::Vector3d::Zero();  //!< the deck's estimate, m
};

//! One transition: the state entered, why, and the same in words with its figures.
struct LandingTransition {
  LandingState state = LandingState::Idle;
  LandingReason reason = LandingReason::None;
  char text[160] = {};
};

//! One cycle's output.
struct LandingOutput {
  static constexpr int kMaxTransitions = 4;  //!< a cycle goes on into the state it enters: at most this many
  LandingState state = LandingState::Idle;
  bool transitioned = false;           //!< the state changed this cycle (transitions[] say why)
  LandingReason reason = LandingReason::None;  //!< the last transition's (this cycle's or before)
  char text[160] = {};                 //!< the last transition's, in words with its figures
  int transition_count = 0;            //!< this cycle's transitions, in order
  LandingTransition transitions[kMaxTransitions];
  std::uint32_t events = 0;            //!< LandingEvent bits
  Refusal refusal = Refusal::None;     //!< EventRefused: why
  SetpointKind kind = SetpointKind::None;
  Eigen::Vector3d pos_ned = Eigen::Vector3d::Zero();  //!< m
  Eigen::Vector3d vel_ned = Eigen::Vector3d::Zero();  //!< m/s
  Eigen::Vector3d acc_ned = Eigen::Vector3d::Zero();  //!< m/s^2
  double elapsed_s = 0.0;              //!< since engage(), s
  double target_age_s = 0.0;           //!< since the newest fix used was taken, s
  TargetEstimate deck;                 //!< the vehicle's estimate at t_s
  EngagementState measured;            //!< the engagement on the measured (led) UAV state
  EngagementState law_state;           //!< what the law saw (EventLawStepped)
  Command command;                     //!< the law's command (EventLawStepped)
  VelocitySetpoint reference;          //!< the reference after this cycle
  Eigen::Vector3d reference_pos_ned = Eigen::Vector3d::Zero();
  bool has_line = false;               //!< the final approach stepped (line valid)
  LineSetpoint line;
};

//! The landing.
class LandingController {
 public:
  explicit LandingController(const LandingConfig& config = LandingConfig{}) noexcept;
  bool ok() const noexcept { return check_.code == Result::Ok; }
  const ConfigCheck& config_check() const noexcept { return check_; }
  const LandingConfig& config() const noexcept { return config_; }

  //! A vehicle fix (before engage() too: the estimator must have one to engage).
  FixVerdict add_fix(const TargetFix& fix) noexcept;

  //! The autopilot's acceleration limits for the law (ArduCopter: WP_ACC, WP_ACC_Z, the lean angle), positive or
  //! infinite; ErrorInvalidConfig otherwise (the old ones kept).
  Result set_reach(double reach_xy_mps2, double reach_z_mps2) noexcept;

  //! Starts the landing where the UAV is: Approach. ErrorInvalidConfig, ErrorNonFiniteInput (non_finite_field), or
  //! ErrorNoMeasurement / ErrorStaleEstimate when the estimator has no state for uav.t_s.
  Result engage(const UavMeasurement& uav) noexcept;

  //! A new engagement after the caller's own outage (its link): Approach, reason Resumed. ErrorNoMeasurement
  //! before engage(), ErrorNonFiniteInput for a non-finite measurement (nothing changed); Ok in Done and Aborted.
  Result resume(const UavMeasurement& uav) noexcept;

  //! One cycle. ErrorNoMeasurement before engage(); ErrorNonFiniteInput for a non-finite measurement
  //! (non_finite_field names it; out: kind None, nothing changed). Done and Aborted are final: kind None.
  Result step(const UavMeasurement& uav, LandingOutput& out) noexcept;

  LandingState state() const noexcept { return state_; }
  LandingReason reason() const noexcept { return reason_; }
  const TargetEstimator& estimator() const noexcept { return estimator_; }
  const Guidance& guidance() const noexcept { return guidance_; }
  const FinalApproach& final_approach() const noexcept { return final_approach_.line; }
  const Finish& finish() const noexcept { return finish_.finish; }
  const TouchdownSummary& summary() const noexcept { return summary_; }
  //! The approach angles at r_xy = 1 m of the current approach, and when (the caller's clock) and where (led).
  bool has_at_1m() const noexcept { return at_1m_.judged; }
  double at_1m_t_s() const noexcept { return at_1m_.t_s; }
  const Eigen::Vector3d& at_1m_uav_pos_ned() const noexcept { return at_1m_.uav_pos_ned; }
  int go_arounds() const noexcept { return go_around_.count; }
  int reseeds() const noexcept { return reseeds_; }
  double start_s() const noexcept { return start_s_; }

 private:
  struct Cycle;  // one step()'s measurement, clock and what it has found (landing_controller.cpp)
  //! What a state's step did: sent the cycle's setpoint (or braked, or nothing in Done and Aborted), or switched
  //! state, and the cycle goes on into the new one.
  enum class Flow { Sent, Switched };

  // -- The states, as ArduCopter's modes (init, run) and PX4's precision landing (switch_to_state_*, run_state_*):
  // each its own data; switch_to() is the one way into a state, and enter() its entry actions. enter() may refuse
  // (false: nothing changed), as ArduCopter's init(); step() runs the state's cycle. No state has an exit action.

  //! Approach: the paper's guidance, its command flown (Section VI); and the record of the approaches flown.
  struct ApproachMode {
    double phase_switch_s = 0.0;  // since engage(); NaN: none yet
    int stage_switches = 0;
    double stage_switch_s[TouchdownSummary::kMaxStageSwitches] = {};
    double v_p_max_mps = 0.0, v_p_dot_abs_max_mps2 = 0.0, alpha_p_dot_abs_max_rads = 0.0,
           gamma_dot_abs_max_rads = 0.0;  // peaks of the commands flown
    bool enter(LandingController& lc, Cycle& cy, LandingReason why) noexcept;
    Flow step(LandingController& lc, Cycle& cy) noexcept;
    Flow fly(LandingController& lc, Cycle& cy) noexcept;  // the law's command, stepped this cycle
  };
  //! FinalApproach: the deck-fixed line flown, the law's command recorded.
  struct FinalApproachMode {
    FinalApproach line;
    bool enter(LandingController& lc, Cycle& cy, LandingReason why) noexcept;  // false: no line from here
    Flow step(LandingController& lc, Cycle& cy) noexcept;
    Flow fly(LandingController& lc, Cycle& cy) noexcept;  // the line, the law stepped this cycle
  };
  //! Finish: matching the deck and going down onto it.
  struct FinishMode {
    Finish finish;
    double entered_s = 0.0;  // the caller's clock
    bool enter(LandingController& lc, Cycle& cy, LandingReason why) noexcept;
    Flow step(LandingController& lc, Cycle& cy) noexcept;
  };
  //! GoAround: out to the retry point, then the retry; with no retry left, a climb and the abort.
  struct GoAroundMode {
    int count = 0;           // go-arounds since engage()
    double entered_s = 0.0;  // the caller's clock
    bool enter(LandingController& lc, Cycle& cy, LandingReason why) noexcept;
    Flow step(LandingController& lc, Cycle& cy) noexcept;
  };
  //! Hold: position held while the vehicle's fixes are stale (the fixes' supervisor enters it and leaves it).
  struct HoldMode {
    double entered_s = 0.0;  // the caller's clock
    Eigen::Vector3d pos_ned = Eigen::Vector3d::Zero();
    bool enter(LandingController& lc, Cycle& cy, LandingReason why) noexcept;
    Flow step(LandingController& lc, Cycle& cy) noexcept;
  };
  //! Done and Aborted: nothing is sent.
  struct EndedMode {
    bool enter(LandingController&, Cycle&, LandingReason) noexcept { return true; }
    Flow step(LandingController& lc, Cycle& cy) noexcept;
  };

  // -- The supervisors' own data (the order they run in: supervise()).
  struct PositionJumpWatch {
    bool has_last = false;
    double last_t_s = 0.0;  // when the last measurement was taken (t_s - age_s)
    Eigen::Vector3d last_pos_ned = Eigen::Vector3d::Zero();
    Eigen::Vector3d last_vel_ned = Eigen::Vector3d::Zero();
  };
  struct RunawayWatch {
    static constexpr int kRing = kReseedStormMax;
    double reseed_t_s[kRing] = {};  // the re-seeds within reseed_storm_s, oldest first from `first`
    int count = 0;
    int first = 0;
    double least_r_xy_m = 0.0;  // in the approach states since the last new approach
    double last_r_xy_m = 0.0;
  };
  struct RefusalWatch {
    bool refusing = false;
    double since_s = 0.0;  // the first refusal in a row (the caller's clock)
  };
  //! The approach angles at r_xy = 1 m (Eq. desiredapproach's errors), of the current approach.
  struct At1m {
    bool judged = false;
    double t_s = 0.0, zeta_error_rad = 0.0, theta_rad = 0.0;
    Eigen::Vector3d uav_pos_ned = Eigen::Vector3d::Zero();
  };

  bool switch_to(LandingReason why, Cycle& cy, const char* format, ...) noexcept;
  bool enter(LandingState to, LandingReason why, Cycle& cy) noexcept;
  Flow run_state(Cycle& cy) noexcept;
  void supervise(Cycle& cy) noexcept;
  void watch_position_jump(Cycle& cy) noexcept;
  void watch_fixes(Cycle& cy) noexcept;
  void watch_estimate(Cycle& cy) noexcept;
  void watch_relative_fix(Cycle& cy) noexcept;
  bool observe_deck(Cycle& cy) noexcept;
  void keep_reference(Cycle& cy) noexcept;
  void watch_reseed_storm(Cycle& cy) noexcept;
  void watch_range_growth(Cycle& cy) noexcept;
  void remember_measurement(const UavMeasurement& uav) noexcept;
  bool judge_approach(Cycle& cy) noexcept;
  void step_law(Cycle& cy) noexcept;
  void retry(Cycle& cy) noexcept;
  void steady(TargetEstimate& deck) noexcept;
  void new_approach(const TargetEstimate& deck, const UavMeasurement& uav) noexcept;
  void seed(const TargetEstimate& deck, const Eigen::Vector3d& pos, const Eigen::Vector3d& vel) noexcept;
  bool send(Cycle& cy, SetpointKind kind, const Eigen::Vector3d& pos, const Eigen::Vector3d& vel,
            const Eigen::Vector3d& acc) noexcept;
  bool send_deck_fixed(Cycle& cy, const Eigen::Vector3d& pos, const Eigen::Vector3d& vel,
                       const Eigen::Vector3d& acc) noexcept;
  void brake_refused(Cycle& cy) noexcept;
  void box(const Cycle& cy) noexcept;

  LandingConfig config_;
  ConfigCheck check_;
  TargetEstimator estimator_;
  Guidance guidance_;
  XiPredictor xi_;
  LandingState state_ = LandingState::Idle;
  LandingReason reason_ = LandingReason::None;
  char text_[160] = {};
  double start_s_ = 0.0;
  double t_prev_s_ = 0.0;
  VelocitySetpoint ref_;  // the reference: what the law integrates and what is sent (Section VI)
  Eigen::Vector3d ref_pos_ = Eigen::Vector3d::Zero();
  double low_and_wide_r_xy_m_ = 0.0;
  bool has_orientation_ = false;  // the deck's orientation kept continuous at low speed (steady)
  double orientation_rad_ = 0.0;
  int reseeds_ = 0;
  At1m at_1m_;
  TouchdownSummary summary_;
  ApproachMode approach_;
  FinalApproachMode final_approach_;
  FinishMode finish_;
  GoAroundMode go_around_;
  HoldMode hold_;
  EndedMode ended_;
  PositionJumpWatch jump_;
  RunawayWatch runaway_;
  RefusalWatch refusal_;
};

}  // namespace landguide
