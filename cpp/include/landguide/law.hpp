// landguide — the terminal-angle-constrained sliding-mode landing law (Modali, Ghosh, Sujit), as pure functions.
//
// Frame and sign conventions (docs/law.md):
//  * The paper's inertial x is North, y is East, z is Up.
//  * alpha_p, alpha_t (headings) and psi (line-of-sight azimuth, UAV -> target) are compass bearings, measured
//    from North toward East, in rad. gamma > 0 is climbing. theta = atan(-r_z / r_xy) is the LOS elevation.
//  * r_z is the target's height minus the UAV's: negative when the UAV is above the target.
//  * The UAV's NED velocity is (v_p cos(gamma) cos(alpha_p), v_p cos(gamma) sin(alpha_p), -v_p sin(gamma)).
//  * Angle differences inside the sliding variables are wrapped to (-pi, pi].
//
// Every function here is noexcept and allocates nothing.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "landguide/params.hpp"
#include "landguide/result.hpp"

namespace landguide {

//! pi, to the last bit of a double.
inline constexpr double kPi = 3.14159265358979323846;

//! The engagement state the law reads (paper Section II-B). Units: m, m/s, rad, rad/s, rad/s^2.
#define LANDGUIDE_ENGAGEMENT_STATE_FIELDS(P, S)                                                                \
  P(double, r_xy, 0.0, "m", range::any(), "horizontal range UAV -> target (>= 0)")                            \
  P(double, r_z, 0.0, "m", range::any(), "target height minus UAV height (negative when the UAV is above)")    \
  P(double, psi, 0.0, "rad", range::any(), "LOS azimuth UAV -> target, bearing from North")                   \
  P(double, v_p, 0.0, "m/s", range::any(), "UAV speed (>= 0)")                                                \
  P(double, alpha_p, 0.0, "rad", range::any(), "UAV heading, bearing from North")                             \
  P(double, gamma, 0.0, "rad", range::any(), "UAV flight-path angle, positive climbing, in [-pi/2, pi/2]")     \
  P(double, v_t, 0.0, "m/s", range::any(), "target speed (>= 0)")                                             \
  P(double, alpha_t, 0.0, "rad", range::any(), "target heading, bearing from North")                          \
  P(double, v_t_dot, 0.0, "m/s^2", range::any(), "target speed rate")                                         \
  P(double, alpha_t_dot, 0.0, "rad/s", range::any(), "target heading rate")                                   \
  P(double, alpha_t_ddot, 0.0, "rad/s^2", range::any(), "target heading acceleration")
struct EngagementState {
  LANDGUIDE_DECLARE_PARAMS(LANDGUIDE_ENGAGEMENT_STATE_FIELDS)
};
LANDGUIDE_DECLARE_TABLE(EngagementState, LANDGUIDE_ENGAGEMENT_STATE_FIELDS, "the engagement state the law reads")

//! Engagement kinematics derived from a state (Eqs. Rxydot, Rzdot, psidot; theta and R of Section II-B).
#define LANDGUIDE_KINEMATICS_FIELDS(P, S)                                                                      \
  P(double, r_xy_dot, 0.0, "m/s", range::any(), "Eq. (Rxydot)")                                               \
  P(double, r_z_dot, 0.0, "m/s", range::any(), "Eq. (Rzdot)")                                                 \
  P(double, psi_dot, 0.0, "rad/s", range::any(), "Eq. (psidot)")                                              \
  P(double, theta, 0.0, "rad", range::any(), "LOS elevation atan2(-r_z, r_xy)")                               \
  P(double, r, 0.0, "m", range::any(), "range sqrt(r_xy^2 + r_z^2)")
struct Kinematics {
  LANDGUIDE_DECLARE_PARAMS(LANDGUIDE_KINEMATICS_FIELDS)
};
LANDGUIDE_DECLARE_TABLE(Kinematics, LANDGUIDE_KINEMATICS_FIELDS, "the engagement's kinematics")

//! The six gains of the law: k_a, k_b, k_c shape the sliding surface (Eq. Sdefn), k_1..k_3 the reaching law
//! (Eq. Sdotdefn). All must be positive (zero: not given, as with multi-stage tuning).
#define LANDGUIDE_GAINS_PARAMS(P, S)                                                                           \
  P(double, k_a, 0.0, "1/s", range::positive(), "decay rate of r_xy on the surface (Eq. Sdefn)")              \
  P(double, k_b, 0.0, "1/s", range::positive(), "decay rate of r_z + tan(theta_des) r_xy (Eq. Sdefn)")        \
  P(double, k_c, 0.0, "1/s", range::positive(), "decay rate of the azimuth error (Eq. Sdefn)")                \
  P(double, k_1, 0.0, "", range::positive(), "reaching gain of S1 (Eq. Sdotdefn)")                            \
  P(double, k_2, 0.0, "", range::positive(), "reaching gain of S2 (Eq. Sdotdefn)")                            \
  P(double, k_3, 0.0, "", range::positive(), "reaching gain of S3 (Eq. Sdotdefn)")
struct Gains {
  LANDGUIDE_DECLARE_PARAMS(LANDGUIDE_GAINS_PARAMS)
};
LANDGUIDE_DECLARE_TABLE(Gains, LANDGUIDE_GAINS_PARAMS, "the law's six gains (Tuning::Fixed)")

//! Algorithm 1's constants: the guards M1, M2 and the symmetric clamps N1..N3 (paper Section IV values).
#define LANDGUIDE_LIMITS_PARAMS(P, S)                                                                          \
  P(double, v_p_dot_max, 10.0, "m/s^2", range::positive(), "N1: |v_p_dot| clamped to this")                   \
  P(double, alpha_p_dot_max, kPi / 2, "rad/s", range::positive(), "N2: |alpha_p_dot| clamped to this")        \
  P(double, gamma_dot_max, kPi / 2, "rad/s", range::positive(), "N3: |gamma_dot| clamped to this")            \
  P(double, v_p_min, 0.1, "m/s", range::positive(), "M1: below it v_p is not commanded to fall further")      \
  P(double, cos_gamma_min, 0.15, "", range::open(0.0, 1.0), "M2: below it |gamma| is not commanded to grow")  \
  P(bool, turn_around, true, "", range::any(), "slow, slowing and heading away from the LOS: turn toward it at N2")
struct Limits {
  LANDGUIDE_DECLARE_PARAMS(LANDGUIDE_LIMITS_PARAMS)
};
LANDGUIDE_DECLARE_TABLE(Limits, LANDGUIDE_LIMITS_PARAMS, "Algorithm 1: the guards M1, M2 and the clamps N1..N3")

//! Where the solve is refused rather than attempted (the law's singularities, paper Section III-C).
#define LANDGUIDE_SINGULARITY_GUARDS_PARAMS(P, S)                                                              \
  P(double, r_xy_min_m, 1e-3, "m", range::positive(), "psi_dot = (...)/r_xy is refused below this range")     \
  P(double, v_p_min_mps, 1e-3, "m/s", range::positive(), "det(A) = v_p^2 cos(gamma): refused below this speed") \
  P(double, cos_gamma_min, 1e-6, "", range::open(0.0, 1.0), "refused below this cos(gamma)")                  \
  P(double, rcond_min, 1e-12, "", range::open(0.0, 1.0), "refused below this reciprocal 1-norm condition of A")
struct SingularityGuards {
  LANDGUIDE_DECLARE_PARAMS(LANDGUIDE_SINGULARITY_GUARDS_PARAMS)
};
LANDGUIDE_DECLARE_TABLE(SingularityGuards, LANDGUIDE_SINGULARITY_GUARDS_PARAMS,
                        "where the solve is refused rather than attempted")

//! Which sliding surface is in force.
#define LANDGUIDE_SURFACE_VALUES(V)                                                                            \
  V(OnePhase, 0, "Eq. (Sdefn): S3 tracks psi - alpha_t -> zeta_des throughout")                               \
  V(Phase1, 1, "Eq. (Sdefn2i): S3 tracks a fixed LOS azimuth psi -> xi")                                      \
  V(Phase2, 2, "Eq. (Sdefn2ii): as OnePhase, after the switch at R_switch")
enum class Surface : int { LANDGUIDE_SURFACE_VALUES(LANDGUIDE_ENUM_VALUE_) };
LANDGUIDE_DECLARE_CHOICE(Surface, LANDGUIDE_SURFACE_VALUES)

//! Everything the law needs besides the state.
#define LANDGUIDE_LAW_PARAMS_PARAMS(P, S)                                                                      \
  P(Surface, surface, Surface::OnePhase, "", range::any(), "sliding-variable form")                           \
  S(Gains, gains, "the gains in force")                                                                       \
  P(double, theta_des, kPi / 4, "rad", range::open(0.0, kPi / 2, "(0, pi/2)"), "desired LOS elevation at touchdown") \
  P(double, zeta_des, 0.0, "rad", range::finite(), "desired psi - alpha_t at touchdown")                      \
  P(double, xi, 0.0, "rad", range::finite(), "phase-1 LOS azimuth")                                           \
  P(int, n, 3, "", range::at_least(1.0), "reaching-law exponent numerator (odd, 0 < n < m)")                  \
  P(int, m, 5, "", range::at_least(1.0), "reaching-law exponent denominator (odd, co-prime with n)")          \
  S(Limits, limits, "Algorithm 1")                                                                            \
  S(SingularityGuards, guards, "refusal thresholds")
struct LawParams {
  LANDGUIDE_DECLARE_PARAMS(LANDGUIDE_LAW_PARAMS_PARAMS)
};
LANDGUIDE_DECLARE_TABLE(LawParams, LANDGUIDE_LAW_PARAMS_PARAMS, "everything one evaluation of the law needs")

//! Bits of LawOutput::flags / Command::flags: which guard or clamp of Algorithm 1 acted, and switches.
#define LANDGUIDE_COMMAND_FLAG_VALUES(V)                                                                       \
  V(GuardSpeed, 1 << 0, "v_p < M1 and v_p_dot' < 0: v_p_dot set to 0")                                        \
  V(GuardFlightPath, 1 << 1, "cos(gamma) < M2 and gamma_dot' gamma > 0: gamma_dot set to 0")                  \
  V(ClampVpDot, 1 << 2, "|v_p_dot| clamped to N1")                                                            \
  V(ClampAlphaPDot, 1 << 3, "|alpha_p_dot| clamped to N2")                                                    \
  V(ClampGammaDot, 1 << 4, "|gamma_dot| clamped to N3")                                                       \
  V(PhaseSwitched, 1 << 5, "Guidance: phase 1 -> 2 on this step")                                             \
  V(StageSwitched, 1 << 6, "Guidance: a new multi-stage stage began on this step")                            \
  V(TurnAround, 1 << 7, "v_p <= M1, slowing, heading away from the LOS: alpha_p_dot = +-N2")
#define LANDGUIDE_COMMAND_FLAG_ENUM_(name, value, doc) kFlag##name = value,
enum CommandFlag : std::uint32_t { LANDGUIDE_COMMAND_FLAG_VALUES(LANDGUIDE_COMMAND_FLAG_ENUM_) };
#undef LANDGUIDE_COMMAND_FLAG_ENUM_
LANDGUIDE_DECLARE_CHOICE(CommandFlag, LANDGUIDE_COMMAND_FLAG_VALUES)

//! What one evaluation of the law gives.
struct LawOutput {
  Eigen::Vector3d u = Eigen::Vector3d::Zero();        //!< (v_p_dot m/s^2, alpha_p_dot rad/s, gamma_dot rad/s)
  Eigen::Vector3d u_raw = Eigen::Vector3d::Zero();    //!< A^-1 B before Algorithm 1
  Eigen::Vector3d sliding = Eigen::Vector3d::Zero();  //!< (S1, S2, S3)
  Kinematics kin;                                     //!< kinematics at the state
  std::uint32_t flags = 0;                            //!< CommandFlag bits
  Result status = Result::Ok;                         //!< what evaluate_law returned
};

//! Wraps an angle to (-pi, pi].
double wrap_angle(double angle_rad) noexcept;

//! The real odd root sign(s) |s|^(n/m) (NOTES: S^(n/m) with n, m odd).
double odd_power(double s, int n, int m) noexcept;

//! Engagement kinematics (Eqs. Rxydot, Rzdot, psidot, theta, R). Requires r_xy > 0 for psi_dot.
Kinematics kinematics(const EngagementState& state) noexcept;

//! The sliding vector S for the surface in force: Eq. (Sdefn), (Sdefn2i) or (Sdefn2ii).
Eigen::Vector3d sliding_variables(const EngagementState& state, const Kinematics& kin,
                                  const LawParams& params) noexcept;

//! A and B of A U = B (Eqs. matrixformA, matrixformAp, matrixformB), row 3 multiplied through by r_xy.
void matrices(const EngagementState& state, const Kinematics& kin, const LawParams& params,
              const Eigen::Vector3d& sliding, Eigen::Matrix3d& a, Eigen::Vector3d& b) noexcept;

//! Checks a state against the domain and the singularity guards (before any solve).
Result check_state(const EngagementState& state, const SingularityGuards& guards) noexcept;

//! U = A^-1 B (Eq. input) with a reciprocal-condition check; u is zero unless Result::Ok.
Result solve_command(const Eigen::Matrix3d& a, const Eigen::Vector3d& b, double rcond_min,
                     Eigen::Vector3d& u) noexcept;

//! Algorithm 1: the M1 and M2 guards, then the symmetric clamps to [-N_i, N_i]. ORs CommandFlag bits into flags.
//! With limits.turn_around (ours, not the paper's): when v_p <= M1, the raw v_p_dot < 0 and the UAV heads away from
//! the LOS (cos(alpha_p - psi) < 0), the law is asking to reverse the velocity through zero speed, which V_p >= 0
//! cannot give; alpha_p_dot is set to +-N2 toward the LOS (+N2 when exactly opposite) so the UAV turns instead of
//! stalling at M1 while flying away.
void apply_algorithm1(const EngagementState& state, const Limits& limits, Eigen::Vector3d& u,
                      std::uint32_t& flags) noexcept;

//! One evaluation of the law: check, kinematics, S, A and B, solve, Algorithm 1.
//! On error, out.u and out.u_raw are zero (the safe command) and the other fields hold what was computed.
//! Parameters that fail validate_law_params give ErrorInvalidConfig and an all-zero output.
Result evaluate_law(const EngagementState& state, const LawParams& params, LawOutput& out) noexcept;

//! What a step computes of the state before it needs the gains: the sines and cosines the law uses and the
//! kinematics. Guidance::step computes it once and gives it to a new stage's select_gains and to the law.
struct LawBasis {
  double ca = 1.0, sa = 0.0;  //!< cos, sin of (alpha_p - psi)
  double ct = 1.0, st = 0.0;  //!< cos, sin of (alpha_t - psi)
  double cg = 1.0, sg = 0.0;  //!< cos, sin of gamma
  Kinematics kin;             //!< Eqs. (Rxydot), (Rzdot), (psidot), theta and R
};

//! The basis of a state, after the checks of check_state (its result; basis is zeroed unless Ok).
Result law_basis(const EngagementState& state, const SingularityGuards& guards, LawBasis& basis) noexcept;

//! S for the surface in force (as sliding_variables) with tan(theta_des) given.
Eigen::Vector3d sliding_variables(const EngagementState& state, const Kinematics& kin, const LawParams& params,
                                  double tan_theta_des) noexcept;

//! evaluate_law from a state's basis (law_basis returned Ok) and tan(params.theta_des), computed by the caller.
Result evaluate_law(const EngagementState& state, const LawParams& params, double tan_theta_des,
                    const LawBasis& basis, LawOutput& out) noexcept;

}  // namespace landguide
