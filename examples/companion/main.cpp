// A companion computer's landing loop, on the installed package alone: the core's LandingController at 60 Hz, the
// vehicle's position fixes at 5 Hz (100 ms late), the UAV's telemetry at 50 Hz, and the core's AutopilotModel
// (ArduCopter's GUIDED as firmware_sim has it) in place of the flight controller. On a real aircraft the three
// marked lines are MAVLink: LOCAL_POSITION_NED in, the vehicle's fixes in, SET_POSITION_TARGET_LOCAL_NED out.
// The vehicle: ArduPilot SITL's ship, 3 m/s on a 100 m circle; the approach from its side (zeta_des pi/2) at 45 deg.
// Prints a line per transition and per 5 s, and the touchdown.
#include <cmath>
#include <cstdio>

#include <landguide/landguide.hpp>

int main() {
  using namespace landguide;
  LandingConfig config;  // the bridge's defaults: two-phase multi-stage guidance, final approach below 4 m
  config.guidance.zeta_des = kPi / 2;
  config.guidance.theta_des = kPi / 4;
  LandingController controller(config);
  AutopilotModel autopilot;
  if (!controller.ok() || !autopilot.ok()) {
    const ConfigCheck& bad = controller.ok() ? autopilot.config_check() : controller.config_check();
    std::fprintf(stderr, "invalid config: %s: %s\n", bad.field, bad.message);
    return 2;
  }
  // The law's accelerations within what the autopilot's GUIDED gives its corrections (WP_ACC, the lean angle).
  controller.set_reach(2.5, 1.0);

  const double physics_dt_s = AutopilotModel::kDefaultDt;  // 100 Hz
  const double v_t = 3.0, turn_rads = 0.03, latency_s = 0.1;
  double ship_n = 0.0, ship_e = 0.0, heading = 0.0;
  autopilot.reset(Eigen::Vector3d(-20.0, 0.0, -20.0), Eigen::Vector3d::Zero());

  LandingOutput out;
  UavMeasurement uav;  // <- MAVLink: the newest LOCAL_POSITION_NED (50 Hz), and when it was taken
  double uav_time_s = 0.0;
  for (int k = 0; k <= 100 * 300; ++k) {
    const double t = k * physics_dt_s;
    if (k % 2 == 0) {
      uav.pos_ned = autopilot.pos_ned();
      uav.vel_ned = autopilot.vel_ned();
      uav_time_s = t;
    }
    // The vehicle's fix (here: the true one, taken latency_s ago) every 0.2 s.
    if (k % 20 == 0) {
      TargetFix fix;  // <- MAVLink: the vehicle's GLOBAL_POSITION_INT, in the local NED frame
      fix.received_s = t;
      fix.has_age = true;
      fix.age_s = latency_s;
      fix.north_m = ship_n - latency_s * v_t * std::cos(heading);
      fix.east_m = ship_e - latency_s * v_t * std::sin(heading);
      fix.has_velocity = true;
      fix.vel_north_mps = v_t * std::cos(heading);
      fix.vel_east_mps = v_t * std::sin(heading);
      fix.has_heading = true;
      fix.heading_rad = heading - latency_s * turn_rads;
      controller.add_fix(fix);
    }
    // The controller at 60 Hz on the newest telemetry; its age is the lead the controller adds.
    if (std::floor(t * 60.0 + 1e-9) != std::floor((t - physics_dt_s) * 60.0 + 1e-9) || k == 0) {
      UavMeasurement now = uav;
      now.t_s = t;
      now.age_s = t - uav_time_s;
      if (k == 0) {
        if (controller.engage(now) != Result::Ok) return 1;
        std::printf("t=%6.2f s  engaged\n", t);
      } else if (controller.step(now, out) != Result::Ok) {
        std::fprintf(stderr, "the controller refused the measurement\n");
        return 1;
      }
      for (int i = 0; k > 0 && i < out.transition_count; ++i) {
        std::printf("t=%6.2f s  %-13s %s\n", t, choice_name(out.transitions[i].state), out.transitions[i].text);
      }
      if (k > 0 && out.state == LandingState::Done) {
        const TouchdownSummary& s = controller.summary();
        std::printf("touchdown at t=%.2f s: relative speed %.2f m/s, azimuth error %+.1f deg, elevation %.1f deg\n",
                    t, s.relative_speed_mps, s.zeta_error_rad * 180.0 / kPi, s.theta_rad * 180.0 / kPi);
        return 0;
      }
      if (k > 0 && out.state == LandingState::Aborted) {
        std::fprintf(stderr, "aborted: %s (brake and hand back to the pilot)\n", out.text);
        return 1;
      }
      if (k > 0 && k % 500 == 0) {
        std::printf("t=%6.2f s  %-13s r_xy %6.2f m  height %6.2f m\n", t, choice_name(out.state),
                    out.measured.r_xy, -out.measured.r_z);
      }
      AutopilotSetpoint sp;  // -> MAVLink: SET_POSITION_TARGET_LOCAL_NED (out.kind says which fields)
      sp.kind = out.kind;
      sp.pos_ned = out.pos_ned;
      sp.vel_ned = out.vel_ned;
      sp.acc_ned = out.acc_ned;
      sp.t_s = t;
      if (k > 0) autopilot.set_setpoint(sp);
    }
    autopilot.step(physics_dt_s);
    ship_n += v_t * std::cos(heading) * physics_dt_s;
    ship_e += v_t * std::sin(heading) * physics_dt_s;
    heading += turn_rads * physics_dt_s;
  }
  std::fprintf(stderr, "no touchdown within 300 s\n");
  return 1;
}
