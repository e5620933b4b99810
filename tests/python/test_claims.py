"""The paper's claims (the numbers the paper reports) as assertions on the built-in scenarios. Where our run
disagrees with a claim, the test asserts what we get and says so; docs/law.md explains why."""

from __future__ import annotations

import math

import numpy as np
import pytest

import landguide as lg
from landguide import scenarios, sim

DEG = math.pi / 180
KINDS = ("stationary", "straight", "circle", "sinusoid")


@pytest.fixture(scope="module")
def runs() -> dict[str, sim.Run]:
    return {name: sim.simulate(scenarios.builtin(name)) for name in scenarios.builtin_names()}


def summary(runs: dict[str, sim.Run], name: str) -> dict:
    return sim.summary_dict(runs[name])


def commands_outside(run: sim.Run, window_s: float) -> np.ndarray:
    """|commands| outside [t_switch, t_switch + window_s]: 'apart from a bounded spike at the switch'."""
    t = run.records["t_s"]
    ts = run.summary.phase_switch_time_s
    keep = (t < ts) | (t > ts + window_s)
    return np.abs(run.records["u"][keep])


def test_one_phase_stationary(runs) -> None:
    s = summary(runs, "paper-1phase-stationary")
    assert s["landed"]
    assert s["v_p_mps"] == pytest.approx(0.1, abs=0.01)          # touchdown speed about 0.1 m/s (M1)
    assert abs(s["zeta_error_rad"]) < 1 * DEG                      # psi - alpha_t -> -pi (zeta_des = pi)
    assert abs(s["theta_error_rad"]) < 1 * DEG                     # theta -> pi/4
    # Disagreement: the paper reports a peak speed of about 6 m/s; our UAV only slows from its initial 5 m/s.
    assert s["v_p_max_mps"] == pytest.approx(5.0, abs=1e-9)


def test_one_phase_straight(runs) -> None:
    s = summary(runs, "paper-1phase-straight")
    assert s["landed"]
    assert s["v_p_mps"] == pytest.approx(3.0, abs=0.02)            # V_p = V_t = 3 m/s
    assert abs(s["alpha_error_rad"]) < 0.5 * DEG                    # alpha_p = alpha_t
    assert abs(s["gamma_rad"]) < 0.5 * DEG                          # gamma = 0
    assert abs(s["zeta_error_rad"]) < 0.5 * DEG                     # psi - alpha_t = pi/2
    assert abs(s["theta_error_rad"]) < 0.5 * DEG                    # theta = pi/4
    assert abs(s["r_xy_dot_mps"]) < 0.01 and abs(s["r_z_dot_mps"]) < 0.01
    # Disagreement: the paper reports a peak speed of about 7 m/s; we get 5.8 m/s.
    assert 5.5 < s["v_p_max_mps"] < 6.0


def test_one_phase_circle_demands_a_very_high_speed(runs) -> None:
    s = summary(runs, "paper-1phase-circle")
    two = summary(runs, "paper-2phase-circle")
    assert s["landed"]                                              # it lands, on the approach angles
    assert abs(s["zeta_error_rad"]) < 0.5 * DEG and abs(s["theta_error_rad"]) < 0.5 * DEG
    assert s["v_p_max_mps"] > 30.0                                  # very high speed early on (we get 34 m/s)
    assert s["v_p_max_mps"] > 4 * two["v_p_max_mps"]
    # The high demand shows in the speed more than in V_p_dot: its peak is 3.8 m/s^2 (the two-phase one 3.0).
    assert 3.0 < s["v_p_dot_abs_max_mps2"] < 4.5


def test_one_phase_sinusoid_saturates_and_does_not_converge(runs) -> None:
    run = runs["paper-1phase-sinusoid"]
    u = run.records["u"]
    assert u[:, 0].max() == 10.0 and u[:, 0].min() == -10.0         # V_p_dot rides both clamps, -10 and +10
    assert np.count_nonzero(np.abs(u[:, 0]) == 10.0) > 100
    # Disagreement: the paper says it converges slowly; ours does not touch down within 600 s. The heading-rate
    # demand (R_xy times the target's manoeuvre in S3's dynamics) exceeds N2 = pi/2 rad/s: after 300 s the raw
    # alpha_p_dot averages 2.7 rad/s, a third of the steps are clamped, and r_xy settles near 97 m.
    assert run.summary.reason == lg.StopReason.TimeLimit
    late = run.records["t_s"] > 300
    assert np.mean(np.abs(run.records["u_raw"][late, 1])) > 2.0
    assert np.mean(run.records["flags"][late] & int(lg.CommandFlag.ClampAlphaPDot) > 0) > 0.3
    assert 90 < run.summary.final_state.r_xy < 105


@pytest.mark.parametrize("kind", KINDS)
def test_two_phase_lands_with_bounded_commands_faster_than_one_phase(runs, kind: str) -> None:
    two = runs[f"paper-2phase-{kind}"]
    s = sim.summary_dict(two)
    assert s["landed"]
    assert abs(s["zeta_error_rad"]) < 2 * DEG and abs(s["theta_error_rad"]) < 1 * DEG
    assert abs(s["r_xy_dot_mps"]) < 0.1 and abs(s["r_z_dot_mps"]) < 0.1
    peaks = commands_outside(two, window_s=2.0).max(axis=0)        # apart from the spike at the switch
    assert peaks[0] <= 4.0 and peaks[1] <= math.pi / 2 + 1e-12 and peaks[2] <= math.pi / 4
    assert s["v_p_max_mps"] < 7.0                                   # speed below 7 m/s
    one = runs[f"paper-1phase-{kind}"]
    assert s["time_s"] < one.summary.time_s                         # markedly faster than one-phase
    assert s["phase_switch_time_s"] is not None


@pytest.mark.parametrize("kind", KINDS)
def test_sitl_cases_land_softly_on_the_approach_angles(runs, kind: str) -> None:
    s = summary(runs, f"paper-sitl-{kind}")
    assert s["landed"]
    assert s["relative_speed_mps"] < 0.3                            # soft
    assert abs(s["zeta_error_rad"]) < 1 * DEG and abs(s["theta_error_rad"]) < 1 * DEG
    assert len(s["stage_switch_times_s"]) >= 2                      # re-tuned over stages


def test_sitl_speed_stays_below_six_except_on_the_tight_circle(runs) -> None:
    """The paper: V_p < 6 m/s throughout. We get that on three of four; on the pi/12 rad/s circle (an 11 m radius
    at 3 m/s) the UAV peaks at 6.2 m/s just after the phase switch."""
    for kind in ("stationary", "straight", "sinusoid"):
        assert summary(runs, f"paper-sitl-{kind}")["v_p_max_mps"] < 6.0
    assert 6.0 < summary(runs, "paper-sitl-circle")["v_p_max_mps"] < 6.5
