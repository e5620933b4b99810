// landguide — the stateful guidance: one-phase or two-phase switching, fixed or multi-stage gains.
//
// Memory: Guidance holds everything by value; nothing here allocates, ever. The constructor validates the
// config (writing a message into a fixed buffer); step() is noexcept, allocates nothing and never returns a
// non-finite command.
//
// Switching is one-way within an engagement (reset() starts a new one):
//  * Phase: two-phase guidance leaves phase 1 on the first step with r_xy <= r_switch_m and never returns, even
//    if r_xy grows again: going back would swap S3's definition to and fro around R_switch.
//  * Stage (multi-stage tuning): a new stage begins on the first step, at the phase switch, when r_xy has grown
//    by stage_regrow_m since the stage began, and — unless the stage is final — when r_xy has shrunk to
//    stage_shrink_ratio of its start value or below r_xy_floor_m. A stage that begins below r_xy_floor_m is
//    final: its k_a is c / r_xy_floor_m (not c / r_xy0, which would keep the closing speed up to touchdown) and
//    it uses the final ratios k_b/k_a and k_c/k_a. Stage numbers only grow.
#pragma once

#include <cstdint>

#include "landguide/gain_selection.hpp"
#include "landguide/law.hpp"

namespace landguide {

//! One-phase (Section III) or two-phase (Section V) sliding surfaces.
#define LANDGUIDE_SCHEME_VALUES(V)                                                                             \
  V(OnePhase, 0, "Eq. (Sdefn) throughout")                                                                    \
  V(TwoPhase, 1, "Eq. (Sdefn2i) while r_xy > r_switch_m, then Eq. (Sdefn2ii)")
enum class Scheme : int { LANDGUIDE_SCHEME_VALUES(LANDGUIDE_ENUM_VALUE_) };
LANDGUIDE_DECLARE_CHOICE(Scheme, LANDGUIDE_SCHEME_VALUES)

//! How gains are chosen.
#define LANDGUIDE_TUNING_VALUES(V)                                                                             \
  V(Fixed, 0, "the given gains (phase 2: gains_phase2): the paper's Tables 1 and 2")                          \
  V(MultiStage, 1, "re-tuned at each stage by Section III-D (Section VI), with a re-tuning floor")
enum class Tuning : int { LANDGUIDE_TUNING_VALUES(LANDGUIDE_ENUM_VALUE_) };
LANDGUIDE_DECLARE_CHOICE(Tuning, LANDGUIDE_TUNING_VALUES)

//! The multi-stage rule of Section VI plus our finish (re-tuning floor and final stage).
#define LANDGUIDE_MULTI_STAGE_RULE_PARAMS(P, S)                                                                \
  S(GainFactors, factors, "selection factors of every stage but the final one")                               \
  P(double, stage_shrink_ratio, 0.5, "", range::open(0.0, 1.0),                                               \
    "new stage when r_xy <= ratio x r_xy at the stage's start (paper: halved)")                               \
  P(double, stage_regrow_m, 5.0, "m", range::positive(),                                                      \
    "new stage when r_xy >= r_xy at the stage's start + this (paper: 5)")                                     \
  P(double, r_xy_floor_m, 3.0, "m", range::non_negative(),                                                    \
    "no ordinary re-tuning below this range; 0 gives the rule as printed")                                    \
  P(double, final_kb_over_ka, 6.0, "", range::above(1.0), "k_b / k_a of the final stage")                     \
  P(double, final_kc_over_ka, 8.0, "", range::above(1.0), "k_c / k_a of the final stage")
struct MultiStageRule {
  LANDGUIDE_DECLARE_PARAMS(LANDGUIDE_MULTI_STAGE_RULE_PARAMS)
};
LANDGUIDE_DECLARE_TABLE(MultiStageRule, LANDGUIDE_MULTI_STAGE_RULE_PARAMS,
                        "Section VI's multi-stage re-tuning, and the finish's floor and final stage")

//! Everything a Guidance is built from. Defaults are the paper's where it gives one (Sections IV-VI).
#define LANDGUIDE_GUIDANCE_CONFIG_PARAMS(P, S)                                                                 \
  P(Scheme, scheme, Scheme::TwoPhase, "", range::any(), "one- or two-phase surfaces")                         \
  P(Tuning, tuning, Tuning::MultiStage, "", range::any(), "fixed or automatic gains")                         \
  P(double, theta_des, kPi / 4, "rad", range::open(0.0, kPi / 2, "(0, pi/2)"), "desired LOS elevation at touchdown") \
  P(double, zeta_des, 0.0, "rad", range::finite(), "desired psi - alpha_t at touchdown (0: from behind the vehicle)") \
  P(double, xi, 0.0, "rad", range::finite(), "phase-1 LOS azimuth (paper: 0)")                                \
  P(double, r_switch_m, 7.5, "m", range::positive(), "the phase switch range R_switch (paper: 7.5)")          \
  P(int, n, 3, "", range::at_least(1.0), "reaching-law exponent numerator (paper: 3; odd, 0 < n < m)")        \
  P(int, m, 5, "", range::at_least(1.0), "reaching-law exponent denominator (paper: 5; odd, co-prime with n)") \
  S(Gains, gains, "Tuning::Fixed: the one-phase or phase-1 gains")                                            \
  S(Gains, gains_phase2, "Tuning::Fixed with Scheme::TwoPhase: the phase-2 gains")                            \
  S(MultiStageRule, multistage, "Tuning::MultiStage")                                                         \
  S(Limits, limits, "Algorithm 1")                                                                            \
  S(SingularityGuards, guards, "refusal thresholds")
struct GuidanceConfig {
  LANDGUIDE_DECLARE_PARAMS(LANDGUIDE_GUIDANCE_CONFIG_PARAMS)
};
LANDGUIDE_DECLARE_TABLE(GuidanceConfig, LANDGUIDE_GUIDANCE_CONFIG_PARAMS,
                        "the paper's guidance: surfaces, gains, Algorithm 1")

//! Validates a config; names the first offending field.
ConfigCheck validate_config(const GuidanceConfig& config) noexcept;

//! Validates the parameters of one law evaluation (as validate_config: surface, positive gains, n and m, the
//! angles, Algorithm 1's limits, the guards); evaluate_law refuses invalid ones with ErrorInvalidConfig.
ConfigCheck validate_law_params(const LawParams& params) noexcept;

//! The command of one guidance step.
struct Command {
  double v_p_dot = 0.0;                               //!< commanded speed rate, m/s^2
  double alpha_p_dot = 0.0;                           //!< commanded heading rate, rad/s
  double gamma_dot = 0.0;                             //!< commanded flight-path-angle rate, rad/s
  Eigen::Vector3d u_raw = Eigen::Vector3d::Zero();    //!< A^-1 B before Algorithm 1
  Eigen::Vector3d sliding = Eigen::Vector3d::Zero();  //!< (S1, S2, S3) of the surface in force
  Kinematics kin;                                     //!< kinematics at the state
  int phase = 0;                                      //!< 0 one-phase, 1 or 2 two-phase
  int stage = 0;                                      //!< multi-stage stage number from 1; 1 with fixed gains
  Gains gains;                                        //!< gains in force
  Result status = Result::Ok;                         //!< Ok, or why the safe (zero) command was given
  std::uint32_t flags = 0;                            //!< CommandFlag bits
};

//! The stateful guidance law. Build once from a config; step once per control period.
class Guidance {
 public:
  //! Validates and stores the config. Does not allocate. Check config_check() (or ok()) before stepping.
  explicit Guidance(const GuidanceConfig& config) noexcept;

  //! One guidance step. noexcept, allocates nothing; out.status == the return value. On error the command is
  //! zero (hold the current velocity) and the phase and stage do not advance.
  Result step(const EngagementState& state, Command& out) noexcept;

  //! Starts a new engagement: phase and stage return to their initial values.
  void reset() noexcept;

  //! Sets the phase-1 LOS azimuth xi (rad) for the steps that follow, e.g. to the bearing the touchdown will
  //! need (alpha_t + zeta_des) so that phase 2 has only a small swing left. Phase 1's S3 = psi - xi treats xi as
  //! constant (Eq. Sdefn2i): a caller moving it should move it slowly against k_c. A non-finite xi is refused
  //! (ErrorNonFiniteInput) and the old one kept.
  Result set_xi(double xi_rad) noexcept;

  //! The config as given.
  const GuidanceConfig& config() const noexcept { return config_; }
  //! The validation result of the config.
  const ConfigCheck& config_check() const noexcept { return check_; }
  //! True when the config is valid.
  bool ok() const noexcept { return check_.code == Result::Ok; }
  //! Current phase: 0 one-phase, 1 or 2 two-phase (before the first step: the initial phase).
  int phase() const noexcept { return phase_; }
  //! Current stage (0 before the first successful step).
  int stage() const noexcept { return stage_; }
  //! Gains in force (zero before the first successful step with multi-stage tuning).
  const Gains& gains() const noexcept { return gains_; }
  //! r_xy at which the current stage began, m.
  double stage_start_r_xy_m() const noexcept { return stage_r0_; }

 private:

  GuidanceConfig config_;
  ConfigCheck check_;
  LawParams params_[3];  // the law's parameters in phase 0, 1 and 2 (gains filled per step)
  double tan_theta_des_ = 1.0;  // tan(config_.theta_des), once (Eqs. Sdefn, matrixformB use it every step)
  int phase_ = 0;
  int stage_ = 0;
  bool started_ = false;
  bool final_stage_ = false;
  double stage_r0_ = 0.0;
  Gains gains_;
};

}  // namespace landguide
