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
    return lg.velocity_ned(lg.VelocitySetpoint(v_p=v, alpha_p=alpha, gamma=gamma))


# The paper's Table 3 cases plus the SITL ship: (name, v_t m/s, alpha_t0 rad, alpha_t_dot(t), alpha_t_ddot(t), zeta_des)
CASES = (
    ("stationary", 0.0, 0.0, lambda t: 0.0, lambda t: 0.0, math.pi),
    ("straight", 3.0, math.pi / 4, lambda t: 0.0, lambda t: 0.0, math.pi / 2),
    ("circle pi/12", 3.0, 0.0, lambda t: math.pi / 12, lambda t: 0.0, math.pi / 2),
    ("sinusoid", 3.0, 0.0, lambda t: math.pi / 6 * math.sin(math.pi * t / 4),
     lambda t: math.pi / 6 * math.pi / 4 * math.cos(math.pi * t / 4), -3 * math.pi / 4),
    ("SITL ship", 3.0, 0.0, lambda t: 0.03, lambda t: 0.0, math.pi / 2),
)


def fly(rule: lg.MultiStageRule, case=CASES[-1], t_max_s: float = 120.0, law_sees_measured: bool = True,
        feed_forward: bool = True, limits: lg.Limits | None = None) -> dict[str, float]:
    _, v_t, alpha_t, turn_rate_of, turn_accel_of, zeta_des = case
    config = lg.GuidanceConfig(scheme=lg.Scheme.TwoPhase, tuning=lg.Tuning.MultiStage, zeta_des=zeta_des,
                               multistage=rule, limits=limits or lg.Limits())
    guidance = lg.Guidance(config)
    target_ned = np.zeros(3)
    # psi_0 = 0: the target is due north of the UAV, 20 m away; the UAV is 20 m up.
    uav_ned = np.array([-20.0, 0.0, -20.0])
    setpoint = lg.VelocitySetpoint(v_p=5.0, alpha_p=math.pi, gamma=0.0)
    uav_vel = lg.velocity_ned(setpoint)
    v_max = 0.0
    t = 0.0
    while t < t_max_s:
        turn_rate = turn_rate_of(t)
        rel = target_ned - uav_ned
        r_xy = math.hypot(rel[0], rel[1])
        r_z = -(rel[2])  # target height minus UAV height (Up positive)
        seen = lg.polar_from_velocity_ned(uav_vel, setpoint.alpha_p) if law_sees_measured else setpoint
        state = lg.EngagementState(r_xy=r_xy, r_z=r_z, psi=math.atan2(rel[1], rel[0]), v_p=seen.v_p,
                                   alpha_p=seen.alpha_p, gamma=seen.gamma, v_t=v_t, alpha_t=alpha_t, alpha_t_dot=turn_rate,
                                   alpha_t_ddot=turn_accel_of(t))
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
            return {"landed": 0.0, "time_s": t, "status": float(int(cmd.status)), "r_xy": r_xy, "r_z": r_z}
        # The paper's Section VI: integrate the commanded rates into the velocity setpoint.
        accel_ff = lg.acceleration_ned(setpoint, cmd.u) if feed_forward else np.zeros(3)
        setpoint = lg.integrate_rates(setpoint, cmd.u, DT_S, config.limits)
        # Autopilot: first-order velocity lag with an acceleration limit, and the feed-forward if given.
        accel = accel_ff + (lg.velocity_ned(setpoint) - uav_vel) / TAU_S
        norm = float(np.linalg.norm(accel))
        if norm > ACCEL_MAX_MPS2:
            accel *= ACCEL_MAX_MPS2 / norm
        uav_vel = uav_vel + accel * DT_S
        uav_ned = uav_ned + uav_vel * DT_S
        target_ned = target_ned + ned_velocity(v_t, alpha_t, 0.0) * DT_S
        alpha_t += turn_rate * DT_S
        v_max = max(v_max, float(np.linalg.norm(uav_vel)))
        t += DT_S
    return {"landed": 0.0, "time_s": t, "r_xy": r_xy, "r_z": r_z}


def main() -> None:
    for law_sees_measured in (False, True):
        for feed_forward in (False, True):
            print(f"--- law sees {'measured velocity' if law_sees_measured else 'its setpoint'}, "
                  f"{'with' if feed_forward else 'no'} acceleration feed-forward")
            table(law_sees_measured, feed_forward)


def table(law_sees_measured: bool, feed_forward: bool) -> None:
    variants = [("as printed (no floor)", lg.MultiStageRule(r_xy_floor_m=0.0)),
                ("landguide default", lg.MultiStageRule())]
    for floor in (2.0, 3.0, 5.0):
        for kb, kc in ((3.0, 2.0), (3.0, 4.0), (6.0, 8.0)):
            variants.append((f"floor {floor:g} m, final {kb:g}/{kc:g}",
                             lg.MultiStageRule(r_xy_floor_m=floor, final_kb_over_ka=kb, final_kc_over_ka=kc)))
    print(f"{'rule':28s} {'t_max':>6s} {'|dv|':>6s} {'vz':>6s} {'|zeta_err|':>10s} {'|theta_err|':>11s} {'v_max':>6s}")
    for name, rule in variants:
        runs = [fly(rule, case, law_sees_measured=law_sees_measured, feed_forward=feed_forward) for case in CASES]
        failed = [c[0] for c, r in zip(CASES, runs) if not r["landed"]]
        if failed:
            print(f"{name:28s} did not land: {', '.join(failed)}")
            continue
        worst = {key: max(abs(r[key]) for r in runs) for key in runs[0]}
        print(f"{name:28s} {worst['time_s']:6.1f} {worst['rel_speed_mps']:6.2f} {worst['vert_speed_mps']:6.2f} "
              f"{worst['zeta_err_deg']:9.1f}° {worst['theta_err_deg']:10.1f}° {worst['v_max_mps']:6.2f}")


if __name__ == "__main__":
    main()
