"""How the multi-stage rule finishes: the study behind the defaults of MultiStageRule.

Flies the paper's software-in-the-loop start (Table 3: 20 m away, 20 m up, V_p0 = 5 m/s, alpha_p0 = pi, psi_0 = 0)
onto a ground vehicle like ArduPilot SITL's ship (3 m/s on a 100 m radius circle, zeta_des = pi/2) with the guidance
at 60 Hz, the commanded rates integrated into a velocity setpoint as in the paper's Section VI, and an autopilot
that tracks the setpoint with a first-order lag (tau = 0.6 s: ArduCopter reaches 90 % of a 2 m/s step in about
1.2-1.9 s, ../shared/ardupilot/SITL_OBSERVATIONS.md) and a 5 m/s^2 acceleration limit. Prints touchdown speed and
approach-angle errors for the rule as printed (no floor) and for floors and final-stage ratios.

Run: python examples/finish_study.py
"""

from __future__ import annotations

import math

import numpy as np

import landguide as lg

DT_S = 1.0 / 60.0
TAU_S = 0.6
ACCEL_MAX_MPS2 = 5.0


def ned_velocity(v: float, alpha: float, gamma: float) -> np.ndarray:
    """NOTES: (V cos(gamma) cos(alpha), V cos(gamma) sin(alpha), -V sin(gamma)) in North, East, Down."""
    return np.array([v * math.cos(gamma) * math.cos(alpha), v * math.cos(gamma) * math.sin(alpha), -v * math.sin(gamma)])


def fly(rule: lg.MultiStageRule, t_max_s: float = 90.0) -> dict[str, float]:
    zeta_des = math.pi / 2
    config = lg.GuidanceConfig(scheme=lg.Scheme.TwoPhase, tuning=lg.Tuning.MultiStage, zeta_des=zeta_des,
                               multistage=rule)
    guidance = lg.Guidance(config)
    # Target: 3 m/s on a 100 m radius circle, starting north-bound at the origin.
    v_t, turn_rate = 3.0, 3.0 / 100.0
    target_ned = np.zeros(3)
    alpha_t = 0.0
    # UAV 20 m south... psi_0 = 0 means the target is due north of the UAV; 20 m up.
    uav_ned = np.array([-20.0, 0.0, -20.0])
    v_cmd, alpha_cmd, gamma_cmd = 5.0, math.pi, 0.0
    uav_vel = ned_velocity(v_cmd, alpha_cmd, gamma_cmd)
    v_max = 0.0
    t = 0.0
    while t < t_max_s:
        rel = target_ned - uav_ned
        r_xy = math.hypot(rel[0], rel[1])
        r_z = -(rel[2])  # target height minus UAV height (Up positive)
        state = lg.EngagementState(r_xy=r_xy, r_z=r_z, psi=math.atan2(rel[1], rel[0]), v_p=v_cmd, alpha_p=alpha_cmd,
                                   gamma=gamma_cmd, v_t=v_t, alpha_t=alpha_t, alpha_t_dot=turn_rate)
        if r_xy < 0.3 and abs(r_z) < 0.3:
            target_vel = ned_velocity(v_t, alpha_t, 0.0)
            rel_vel = uav_vel - target_vel
            return {
                "landed": 1.0, "time_s": t, "rel_speed_mps": float(np.linalg.norm(rel_vel)),
                "vert_speed_mps": abs(float(rel_vel[2])), "horiz_speed_mps": float(np.linalg.norm(rel_vel[:2])),
                "zeta_err_deg": math.degrees(lg.wrap_angle(state.psi - alpha_t - zeta_des)),
                "theta_err_deg": math.degrees(math.atan2(-r_z, r_xy) - config.theta_des),
                "v_max_mps": v_max, "stages": guidance.stage,
            }
        cmd = guidance.step(state)
        if not cmd.ok:
            return {"landed": 0.0, "time_s": t, "status": float(int(cmd.status))}
        # The paper's Section VI: integrate the commanded rates into the velocity setpoint.
        v_cmd = max(v_cmd + cmd.v_p_dot * DT_S, 0.0)
        alpha_cmd = lg.wrap_angle(alpha_cmd + cmd.alpha_p_dot * DT_S)
        gamma_cmd = min(max(gamma_cmd + cmd.gamma_dot * DT_S, -1.5), 1.5)
        # Autopilot: first-order velocity lag with an acceleration limit.
        accel = (ned_velocity(v_cmd, alpha_cmd, gamma_cmd) - uav_vel) / TAU_S
        norm = float(np.linalg.norm(accel))
        if norm > ACCEL_MAX_MPS2:
            accel *= ACCEL_MAX_MPS2 / norm
        uav_vel = uav_vel + accel * DT_S
        uav_ned = uav_ned + uav_vel * DT_S
        target_ned = target_ned + ned_velocity(v_t, alpha_t, 0.0) * DT_S
        alpha_t += turn_rate * DT_S
        v_max = max(v_max, float(np.linalg.norm(uav_vel)))
        t += DT_S
    return {"landed": 0.0, "time_s": t}


def main() -> None:
    variants = [
        ("as printed (no floor)", lg.MultiStageRule(r_xy_floor_m=0.0)),
        ("floor 3 m, final 3/2", lg.MultiStageRule(r_xy_floor_m=3.0, final_kb_over_ka=3.0, final_kc_over_ka=2.0)),
    ]
    for floor in (2.0, 3.0, 5.0):
        for kb, kc in ((3.0, 4.0), (4.0, 6.0), (6.0, 8.0)):
            variants.append((f"floor {floor:g} m, final {kb:g}/{kc:g}",
                             lg.MultiStageRule(r_xy_floor_m=floor, final_kb_over_ka=kb, final_kc_over_ka=kc)))
    print(f"{'rule':28s} {'t_s':>6s} {'|dv|':>6s} {'vz':>6s} {'vxy':>6s} {'zeta_err':>9s} {'theta_err':>9s} "
          f"{'v_max':>6s} {'stages':>6s}")
    for name, rule in variants:
        r = fly(rule)
        if not r["landed"]:
            print(f"{name:28s} did not land within {r['time_s']:.0f} s")
            continue
        print(f"{name:28s} {r['time_s']:6.1f} {r['rel_speed_mps']:6.2f} {r['vert_speed_mps']:6.2f} "
              f"{r['horiz_speed_mps']:6.2f} {r['zeta_err_deg']:8.1f}° {r['theta_err_deg']:8.1f}° "
              f"{r['v_max_mps']:6.2f} {int(r['stages']):6d}")


if __name__ == "__main__":
    main()
