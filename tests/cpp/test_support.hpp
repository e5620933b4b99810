// Helpers shared by the landguide tests: states, parameters and configs clear of every guard.
#pragma once

#include <cmath>
#include <random>

#include "landguide/landguide.hpp"

namespace lgtest {

//! A UAV above and behind a moving vehicle, closing in; clear of every guard and clamp-free at moderate range.
inline landguide::EngagementState approach_state(double r_xy) {
  landguide::EngagementState s;
  s.r_xy = r_xy;
  s.r_z = -r_xy;
  s.psi = 0.3;
  s.v_p = 5.0;
  s.alpha_p = 0.2;
  s.gamma = -0.1;
  s.v_t = 3.0;
  s.alpha_t = 0.5;
  s.v_t_dot = 0.1;
  s.alpha_t_dot = 0.05;
  s.alpha_t_ddot = 0.01;
  return s;
}

//! Table 1 (non-manoeuvring target) gains.
inline landguide::Gains table1_gains() { return {0.015, 0.045, 0.03, 0.0914, 0.1297, 0.0323}; }

//! Table 2 (non-manoeuvring target, phase 2) gains.
inline landguide::Gains table2_phase2_gains() { return {0.2, 0.6001, 0.4001, 0.3542, 0.1231, 0.2828}; }

inline landguide::LawParams table1_params(landguide::Surface surface = landguide::Surface::OnePhase) {
  landguide::LawParams p;
  p.surface = surface;
  p.gains = table1_gains();
  p.zeta_des = landguide::kPi / 2;
  return p;
}

//! A random state over the envelope of the parity vectors (every guard clear).
inline landguide::EngagementState random_state(std::mt19937_64& rng) {
  auto u = [&rng](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  const double pi = landguide::kPi;
  landguide::EngagementState s;
  s.r_xy = u(0.5, 200.0);
  s.r_z = u(-200.0, 5.0);
  s.psi = u(-pi, pi);
  s.v_p = u(0.2, 15.0);
  s.alpha_p = u(-pi, pi);
  s.gamma = u(-1.2, 1.2);
  s.v_t = u(0.0, 10.0);
  s.alpha_t = u(-pi, pi);
  s.v_t_dot = u(-2.0, 2.0);
  s.alpha_t_dot = u(-0.6, 0.6);
  s.alpha_t_ddot = u(-0.5, 0.5);
  return s;
}

//! The eleven state fields, by name.
struct StateField {
  const char* name;
  double landguide::EngagementState::*member;
};
inline constexpr StateField kStateFields[11] = {
    {"r_xy", &landguide::EngagementState::r_xy},
    {"r_z", &landguide::EngagementState::r_z},
    {"psi", &landguide::EngagementState::psi},
    {"v_p", &landguide::EngagementState::v_p},
    {"alpha_p", &landguide::EngagementState::alpha_p},
    {"gamma", &landguide::EngagementState::gamma},
    {"v_t", &landguide::EngagementState::v_t},
    {"alpha_t", &landguide::EngagementState::alpha_t},
    {"v_t_dot", &landguide::EngagementState::v_t_dot},
    {"alpha_t_dot", &landguide::EngagementState::alpha_t_dot},
    {"alpha_t_ddot", &landguide::EngagementState::alpha_t_ddot},
};

//! A valid fixed-gain config with the paper's Table 1 / Table 2 gains.
inline landguide::GuidanceConfig fixed_config(landguide::Scheme scheme) {
  landguide::GuidanceConfig c;
  c.scheme = scheme;
  c.tuning = landguide::Tuning::Fixed;
  c.zeta_des = landguide::kPi / 2;
  c.gains = table1_gains();
  c.gains_phase2 = table2_phase2_gains();
  return c;
}

//! True when the command of a step is the safe command: all three rates exactly zero.
inline bool is_zero_command(const landguide::Command& c) {
  return c.v_p_dot == 0.0 && c.alpha_p_dot == 0.0 && c.gamma_dot == 0.0 && c.u_raw.isZero(0.0);
}

}  // namespace lgtest
