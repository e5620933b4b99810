// Steps the landing guidance at 60 Hz against a target driving a circle, as a companion computer would
// (with a perfect autopilot: the UAV flies the integrated setpoint). Prints one line per second and the touchdown.
#include <cmath>
#include <cstdio>

#include <landguide/landguide.hpp>

int main() {
  using namespace landguide;
  GuidanceConfig config;  // two-phase, multi-stage gains, theta_des = pi/4
  config.zeta_des = kPi / 2;  // touch down beside the vehicle's heading
  Guidance guidance(config);
  if (!guidance.ok()) {
    std::fprintf(stderr, "invalid config: %s\n", guidance.config_check().message);
    return 2;
  }

  const double dt_s = 1.0 / 60.0;
  double uav_n = -20.0, uav_e = 0.0, uav_d = -20.0;  // NED, m
  double tgt_n = 0.0, tgt_e = 0.0, alpha_t = 0.0;
  const double v_t = 3.0, alpha_t_dot = 0.03;  // ArduPilot SITL's ship: 3 m/s on a 100 m radius circle
  VelocitySetpoint setpoint{5.0, kPi, 0.0};

  for (int k = 0; k < 60 * 120; ++k) {
    EngagementState s;
    s.r_xy = std::hypot(tgt_n - uav_n, tgt_e - uav_e);
    s.r_z = uav_d;  // target height (0) minus UAV height (-down)
    s.psi = std::atan2(tgt_e - uav_e, tgt_n - uav_n);
    s.v_p = setpoint.v_p;
    s.alpha_p = setpoint.alpha_p;
    s.gamma = setpoint.gamma;
    s.v_t = v_t;
    s.alpha_t = alpha_t;
    s.alpha_t_dot = alpha_t_dot;
    if (s.r_xy < 0.3 && std::abs(s.r_z) < 0.3) {
      std::printf("touchdown at t=%.2f s, stage %d\n", k * dt_s, guidance.stage());
      return 0;
    }
    Command cmd;
    if (guidance.step(s, cmd) != Result::Ok) {
      std::fprintf(stderr, "guidance refused the state: %s\n", result_message(cmd.status));
      return 1;
    }
    if (k % 60 == 0) {
      std::printf("t=%5.1f s  r_xy=%6.2f m  r_z=%6.2f m  phase %d stage %d  v_p_dot=%+6.2f alpha_p_dot=%+6.3f\n",
                  k * dt_s, s.r_xy, s.r_z, cmd.phase, cmd.stage, cmd.v_p_dot, cmd.alpha_p_dot);
    }
    setpoint = integrate_rates(setpoint, Eigen::Vector3d(cmd.v_p_dot, cmd.alpha_p_dot, cmd.gamma_dot), dt_s,
                               config.limits);
    const Eigen::Vector3d v_ned = velocity_ned(setpoint);
    uav_n += v_ned.x() * dt_s;
    uav_e += v_ned.y() * dt_s;
    uav_d += v_ned.z() * dt_s;
    tgt_n += v_t * std::cos(alpha_t) * dt_s;
    tgt_e += v_t * std::sin(alpha_t) * dt_s;
    alpha_t += alpha_t_dot * dt_s;
  }
  std::fprintf(stderr, "no touchdown within 120 s\n");
  return 1;
}
