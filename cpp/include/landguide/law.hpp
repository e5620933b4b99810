// landguide — the terminal-angle-constrained sliding-mode landing law (Modali, Ghosh, Sujit), as pure functions.
//
// Frame and sign conventions (see the README and ../shared/paper/NOTES.md):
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

#include "landguide/result.hpp"

namespace landguide {

//! pi, to the last bit of a double.
inline constexpr double kPi = 3.14159265358979323846;

//! The engagement state the law reads (paper Section II-B). Units: m, m/s, rad, rad/s, rad/s^2.
struct EngagementState {
  double r_xy = 0.0;          //!< horizontal range UAV -> target, m (>= 0)
  double r_z = 0.0;           //!< target height minus UAV height, m (negative when the UAV is above)
  double psi = 0.0;           //!< LOS azimuth UAV -> target, bearing from North, rad
  double v_p = 0.0;           //!< UAV speed, m/s (>= 0)
  double alpha_p = 0.0;       //!< UAV heading, bearing from North, rad
  double gamma = 0.0;         //!< UAV flight-path angle, rad, positive climbing, in [-pi/2, pi/2]
  double v_t = 0.0;           //!< target speed, m/s (>= 0)
  double alpha_t = 0.0;       //!< target heading, bearing from North, rad
  double v_t_dot = 0.0;       //!< target speed rate, m/s^2
  double alpha_t_dot = 0.0;   //!< target heading rate, rad/s
  double alpha_t_ddot = 0.0;  //!< target heading acceleration, rad/s^2
};

//! Engagement kinematics derived from a state (Eqs. Rxydot, Rzdot, psidot; theta and R of Section II-B).
struct Kinematics {
  double r_xy_dot = 0.0;  //!< m/s, Eq. (Rxydot)
  double r_z_dot = 0.0;   //!< m/s, Eq. (Rzdot)
  double psi_dot = 0.0;   //!< rad/s, Eq. (psidot)
  double theta = 0.0;     //!< LOS elevation atan2(-r_z, r_xy), rad
  double r = 0.0;         //!< range sqrt(r_xy^2 + r_z^2), m
};

//! The six gains of the law: k_a, k_b, k_c shape the sliding surface (Eq. Sdefn), k_1..k_3 the reaching law
//! (Eq. Sdotdefn). All must be positive.
struct Gains {
  double k_a = 0.0;  //!< decay rate of r_xy on the surface, 1/s
  double k_b = 0.0;  //!< decay rate of r_z + tan(theta_des) r_xy, 1/s
  double k_c = 0.0;  //!< decay rate of the azimuth error, 1/s
  double k_1 = 0.0;  //!< reaching gain of S1
  double k_2 = 0.0;  //!< reaching gain of S2
  double k_3 = 0.0;  //!< reaching gain of S3
};

//! Algorithm 1's constants: the guards M1, M2 and the symmetric clamps N1..N3 (paper Section IV values).
struct Limits {
  double v_p_dot_max = 10.0;          //!< N1, m/s^2
  double alpha_p_dot_max = kPi / 2;   //!< N2, rad/s
  double gamma_dot_max = kPi / 2;     //!< N3, rad/s
  double v_p_min = 0.1;               //!< M1, m/s: below it v_p is not commanded to fall further
  double cos_gamma_min = 0.15;        //!< M2: below it |gamma| is not commanded to grow further
  bool turn_around = true;            //!< slow, slowing and heading away from the LOS: turn toward it at N2
};

//! Where the solve is refused rather than attempted (the law's singularities, paper Section III-C).
struct SingularityGuards {
  double r_xy_min_m = 1e-3;    //!< psi_dot = (...)/r_xy is refused below this range, m
  double v_p_min_mps = 1e-3;   //!< det(A) = v_p^2 cos(gamma): refused below this speed, m/s
  double cos_gamma_min = 1e-6; //!< refused below this cos(gamma)
  double rcond_min = 1e-12;    //!< refused below this reciprocal 1-norm condition number of A
};

//! Which sliding surface is in force.
enum class Surface : int {
  OnePhase = 0,  //!< Eq. (Sdefn): S3 tracks psi - alpha_t -> zeta_des throughout
  Phase1 = 1,    //!< Eq. (Sdefn2i): S3 tracks a fixed LOS azimuth psi -> xi
  Phase2 = 2,    //!< Eq. (Sdefn2ii): as OnePhase, after the switch at R_switch
};

//! Everything the law needs besides the state.
struct LawParams {
  Surface surface = Surface::OnePhase;  //!< sliding-variable form
  Gains gains;                          //!< gains in force
  double theta_des = kPi / 4;           //!< desired LOS elevation at touchdown, rad, in (0, pi/2)
  double zeta_des = 0.0;                //!< desired psi - alpha_t at touchdown, rad
  double xi = 0.0;                      //!< phase-1 LOS azimuth, rad
  int n = 3;                            //!< reaching-law exponent numerator (odd, 0 < n < m)
  int m = 5;                            //!< reaching-law exponent denominator (odd, co-prime with n)
  Limits limits;                        //!< Algorithm 1
  SingularityGuards guards;             //!< refusal thresholds
};

//! Bits of LawOutput::flags / Command::flags: which guard or clamp of Algorithm 1 acted, and switches.
enum CommandFlag : std::uint32_t {
  kFlagGuardSpeed = 1u << 0,        //!< v_p < M1 and v_p_dot' < 0: v_p_dot set to 0
  kFlagGuardFlightPath = 1u << 1,   //!< cos(gamma) < M2 and gamma_dot' gamma > 0: gamma_dot set to 0
  kFlagClampVpDot = 1u << 2,        //!< |v_p_dot| clamped to N1
  kFlagClampAlphaPDot = 1u << 3,    //!< |alpha_p_dot| clamped to N2
  kFlagClampGammaDot = 1u << 4,     //!< |gamma_dot| clamped to N3
  kFlagPhaseSwitched = 1u << 5,     //!< Guidance: phase 1 -> 2 on this step
  kFlagStageSwitched = 1u << 6,     //!< Guidance: a new multi-stage stage began on this step
  kFlagTurnAround = 1u << 7,        //!< v_p <= M1, slowing, heading away from the LOS: alpha_p_dot = +-N2
};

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
