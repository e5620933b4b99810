"""The point-mass simulator: against a second integration (the numpy reference law stepped by a Python RK4), the
motion models against their closed forms, the frame conversion, stop reasons and the recorded outputs."""

from __future__ import annotations

import csv
import json
import math

import numpy as np
import pytest

import landguide as lg
from landguide import reference as ref
from landguide import scenarios, sim


def reference_fly(scenario: scenarios.Scenario) -> tuple[np.ndarray, np.ndarray]:
    """The same engagement with landguide.reference's law and a Python RK4 written from simulator.hpp's contract
    (command held over the period, Algorithm 1's guards in continuous time and after the step, heading wrapped)."""
    c = scenario.config
    g = c.guidance
    rule = g.multistage
    limits = {name: getattr(g.limits, name) for name in ref.LIMIT_FIELDS}
    guidance = ref.ReferenceGuidance(
        two_phase=g.scheme == lg.Scheme.TwoPhase, multistage=g.tuning == lg.Tuning.MultiStage,
        theta_des=g.theta_des, zeta_des=g.zeta_des, xi=g.xi, r_switch=g.r_switch_m, n=g.n, m=g.m, limits=limits,
        gains={k: getattr(g.gains, k) for k in ref.GAIN_FIELDS},
        gains_phase2={k: getattr(g.gains_phase2, k) for k in ref.GAIN_FIELDS},
        c=rule.factors.c, kb_over_ka=rule.factors.kb_over_ka, kc_over_ka=rule.factors.kc_over_ka,
        k1_margin=rule.factors.k1_margin, k_min=rule.factors.k_min, stage_shrink_ratio=rule.stage_shrink_ratio,
        stage_regrow_m=rule.stage_regrow_m, r_xy_floor=rule.r_xy_floor_m, final_kb_over_ka=rule.final_kb_over_ka,
        final_kc_over_ka=rule.final_kc_over_ka)
    assert c.target.kind == lg.MotionKind.Straight
    v_t, alpha_t = c.target.speed_mps, c.target.heading_rad
    # x = (uav n, e, d, v_p, alpha_p, gamma, target n, e)
    i = c.initial
    x = np.array([-i.r_xy0_m * math.cos(i.psi0_rad), -i.r_xy0_m * math.sin(i.psi0_rad), i.r_z0_m,
                  i.v_p0_mps, i.alpha_p0_rad, i.gamma0_rad, 0.0, 0.0])
    m1, m2 = g.limits.v_p_min, g.limits.cos_gamma_min

    def f(x: np.ndarray, u: np.ndarray) -> np.ndarray:
        v, a, gm = x[3], x[4], x[5]
        v_dot = 0.0 if (v <= m1 and u[0] < 0) else u[0]
        g_dot = 0.0 if (math.cos(gm) <= m2 and u[2] * gm > 0) else u[2]
        return np.array([v * math.cos(gm) * math.cos(a), v * math.cos(gm) * math.sin(a), -v * math.sin(gm),
                         v_dot, u[1], g_dot, v_t * math.cos(alpha_t), v_t * math.sin(alpha_t)])

    dt = c.control_period_s
    times, positions = [], []
    t = 0.0
    while t < c.t_max_s:
        dn, de = x[6] - x[0], x[7] - x[1]
        state = dict(r_xy=math.hypot(dn, de), r_z=x[2], psi=math.atan2(de, dn), v_p=x[3], alpha_p=x[4], gamma=x[5],
                     v_t=v_t, alpha_t=alpha_t, v_t_dot=0.0, alpha_t_dot=0.0, alpha_t_ddot=0.0)
        if state["r_xy"] < c.touchdown_r_xy_m and abs(state["r_z"]) < c.touchdown_r_z_m:
            break
        u = guidance.step(state)["u"]
        times.append(t)
        positions.append(x[:3].copy())
        k1 = f(x, u)
        k2 = f(x + dt / 2 * k1, u)
        k3 = f(x + dt / 2 * k2, u)
        k4 = f(x + dt * k3, u)
        before = x.copy()
        x = x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        x[3] = max(x[3], min(before[3], m1))
        gamma_max = max(abs(before[5]), math.acos(m2))
        x[5] = min(max(x[5], -gamma_max), gamma_max)
        x[4] = ref.wrap_angle(x[4])
        t += dt
    return np.array(times), np.array(positions)


def test_simulator_matches_a_second_integration_with_the_reference_law() -> None:
    """paper-sitl-straight: two-phase, multi-stage, turn-around at the start; the UAV's path agrees to 1e-6 m."""
    scenario = scenarios.builtin("paper-sitl-straight")
    run = sim.simulate(scenario)
    times, positions = reference_fly(scenarios.builtin("paper-sitl-straight"))
    core_positions = run.records["uav_ned_m"]
    assert run.landed and len(times) == len(core_positions)
    assert np.max(np.abs(core_positions - positions)) < 1e-6
    assert np.allclose(run.records["t_s"], times, atol=1e-9)


@pytest.mark.parametrize("motion, closed_form", [
    (lg.TargetMotion(kind=lg.MotionKind.Straight, speed_mps=3.0, heading_rad=0.5),
     lambda t: (3 * t * math.cos(0.5), 3 * t * math.sin(0.5), 3.0, 0.5)),
    (lg.TargetMotion(kind=lg.MotionKind.ConstantTurn, speed_mps=3.0, turn_rate_rads=0.2),
     lambda t: (15 * math.sin(0.2 * t), 15 * (1 - math.cos(0.2 * t)), 3.0, 0.2 * t)),
    (lg.TargetMotion(kind=lg.MotionKind.ConstantAcceleration, speed_mps=1.0, accel_mps2=0.5),
     lambda t: (t + 0.25 * t * t, 0.0, 1.0 + 0.5 * t, 0.0)),
])
def test_motion_models_follow_their_closed_forms(motion: lg.TargetMotion, closed_form) -> None:  # type: ignore[no-untyped-def]
    state = lg.target_initial(motion)
    dt = 0.01
    for k in range(1000):
        state = lg.advance_target(motion, state, k * dt, dt)
    n, e, v, a = closed_form(10.0)
    assert (state.north_m, state.east_m, state.speed_mps, state.heading_rad) == pytest.approx((n, e, v, a), abs=1e-8)


def test_sinusoidal_and_schedule_rates() -> None:
    sinus = lg.TargetMotion(kind=lg.MotionKind.SinusoidalTurn, speed_mps=3, amplitude_rads=math.pi / 6,
                            omega_rads=math.pi / 4)
    r = lg.target_rates(sinus, 1.0, 3.0)
    assert r.alpha_t_dot == pytest.approx(math.pi / 6 * math.sin(math.pi / 4))
    assert r.alpha_t_ddot == pytest.approx(math.pi / 6 * math.pi / 4 * math.cos(math.pi / 4))
    schedule = lg.TargetMotion(kind=lg.MotionKind.Schedule, speed_mps=2.0, speed_max_mps=4.0, segments=[
        lg.MotionSegment(duration_s=5, accel_mps2=0.0, turn_rate_rads=0.1),
        lg.MotionSegment(duration_s=5, accel_mps2=1.0, turn_rate_rads=-0.2)])
    assert (lg.target_rates(schedule, 2.0, 2.0).alpha_t_dot, lg.target_rates(schedule, 2.0, 2.0).v_t_dot) == (0.1, 0.0)
    assert (lg.target_rates(schedule, 7.0, 3.0).alpha_t_dot, lg.target_rates(schedule, 7.0, 3.0).v_t_dot) == (-0.2, 1.0)
    assert lg.target_rates(schedule, 7.0, 4.0).v_t_dot == 0.0  # at speed_max_mps
    assert lg.target_rates(schedule, 11.0, 3.0).alpha_t_dot == 0.0  # after the last segment
    state = lg.target_initial(schedule)
    for k in range(1000):
        state = lg.advance_target(schedule, state, k * 0.01, 0.01)
    assert state.speed_mps == pytest.approx(4.0, abs=0.02)  # 2 m/s, +1 m/s^2 for 5 s, capped at 4


def test_engagement_from_ned_is_the_notes_convention() -> None:
    s = lg.engagement_from_ned(np.array([0.0, 0.0, -20.0]), lg.VelocitySetpoint(v_p=5.0, alpha_p=1.0, gamma=0.1),
                               np.array([10.0, 10.0, 0.0]), 3.0, 0.5, lg.TargetRates(alpha_t_dot=0.1))
    assert (s.r_xy, s.r_z, s.psi) == pytest.approx((math.hypot(10, 10), -20.0, math.pi / 4))
    assert (s.v_p, s.alpha_p, s.gamma, s.v_t, s.alpha_t, s.alpha_t_dot) == (5.0, 1.0, 0.1, 3.0, 0.5, 0.1)
    polar = lg.polar_from_velocity_ned(np.array([0.0, 3.0, -4.0]), 0.0)
    assert (polar.v_p, polar.alpha_p, polar.gamma) == pytest.approx((5.0, math.pi / 2, math.atan2(4, 3)))
    assert lg.polar_from_velocity_ned(np.zeros(3), 1.25).alpha_p == 1.25


def test_stop_reasons() -> None:
    assert sim.simulate(scenarios.builtin("paper-sitl-straight"), record=False).summary.reason == \
        lg.StopReason.Touchdown
    short = scenarios.builtin("paper-2phase-straight")
    short.config.t_max_s = 5.0
    run = sim.simulate(short, record=False)
    assert run.summary.reason == lg.StopReason.TimeLimit and run.summary.time_s == pytest.approx(5.0)
    climbing = scenarios.builtin("paper-sitl-straight")
    climbing.config.initial.r_z0_m = 5.0  # start 5 m below the deck
    assert sim.simulate(climbing, record=False).summary.reason == lg.StopReason.BelowDeck
    overfly = scenarios.from_dict({"initial": {"r_xy0_m": 0.0005, "r_z0_m": -10.0}})
    run = sim.simulate(overfly, record=False)
    assert run.summary.reason == lg.StopReason.GuidanceError
    assert run.summary.guidance_status == lg.Result.ErrorRangeTooSmall


def test_outputs_json_csv(tmp_path) -> None:  # type: ignore[no-untyped-def]
    run = sim.simulate(scenarios.builtin("paper-sitl-circle"))
    sim.write_json(run, tmp_path / "s.json")
    sim.write_csv(run, tmp_path / "s.csv")
    summary = json.loads((tmp_path / "s.json").read_text())
    for key in ("landed", "reason", "time_s", "r_xy_m", "r_z_m", "r_xy_dot_mps", "r_z_dot_mps", "v_p_mps", "v_t_mps",
                "zeta_error_rad", "theta_rad", "alpha_error_rad", "gamma_rad", "v_p_max_mps", "v_p_dot_abs_max_mps2",
                "alpha_p_dot_abs_max_rads", "gamma_dot_abs_max_rads", "phase_switch_time_s",
                "stage_switch_times_s"):
        assert key in summary, key
    assert summary["landed"] is True and summary["phase_switch_time_s"] > 0 and summary["stage_switch_times_s"]
    with open(tmp_path / "s.csv") as f:
        rows = list(csv.reader(f))
    assert rows[0] == sim.CSV_COLUMNS and len(rows) - 1 == summary["steps"]
    assert float(rows[-1][0]) == pytest.approx(summary["time_s"] - run.scenario.config.control_period_s)


def test_simulator_rejects_a_bad_config_naming_the_field() -> None:
    with pytest.raises(lg.ConfigError) as info:
        lg.Simulator(lg.SimConfig(control_period_s=0.0))
    assert info.value.field == "control_period_s"
    with pytest.raises(lg.ConfigError) as info:
        lg.Simulator(lg.SimConfig(target=lg.TargetMotion(kind=lg.MotionKind.Straight, speed_mps=-1.0)))
    assert "target.speed_mps" in str(info.value)
