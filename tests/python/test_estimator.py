"""The bridge's target estimator against the paper's finite differences, on telemetry like the SITL ship's
(position, velocity and heading at 5 Hz, late by a latency), with the vehicle's true motion from the core's models."""

from __future__ import annotations

import math

import numpy as np
import pytest

import landguide as lg
from landguide.bridge import FiniteDifferenceEstimator, TargetEstimator


def telemetry(motion: lg.TargetMotion, duration_s: float, rate_hz: float, rng: np.random.Generator,
              pos_sigma: float, vel_sigma: float, heading_sigma: float):
    """(t_taken, n, e, vn, ve, heading) samples of the true motion, with noise."""
    dt = 0.01
    state = lg.target_initial(motion)
    samples, truth = [], []
    every = int(round(1 / (rate_hz * dt)))
    for k in range(int(duration_s / dt) + 1):
        t = k * dt
        r = lg.target_rates(motion, t, state.speed_mps)
        truth.append((t, state.north_m, state.east_m, state.speed_mps, state.heading_rad, r.alpha_t_dot,
                      r.alpha_t_ddot))
        if k % every == 0:
            v = state.speed_mps
            samples.append((t, state.north_m + rng.normal(0, pos_sigma), state.east_m + rng.normal(0, pos_sigma),
                            v * math.cos(state.heading_rad) + rng.normal(0, vel_sigma),
                            v * math.sin(state.heading_rad) + rng.normal(0, vel_sigma),
                            state.heading_rad + rng.normal(0, heading_sigma)))
        state = lg.advance_target(motion, state, t, dt)
    return samples, np.array(truth)


def fly(estimator, samples, truth: np.ndarray, latency_s: float, warmup_s: float = 10.0) -> dict[str, float]:
    """Feeds the samples as they would arrive (latency_s late) and queries at 60 Hz; RMS errors after warm-up."""
    errors = {"alpha_t_dot": [], "alpha_t_ddot": [], "position": []}
    i = 0
    for t, n, e, _, heading, alpha_dot, alpha_ddot in truth[::int(round(1 / 60 / 0.01)) or 1]:
        while i < len(samples) and samples[i][0] + latency_s <= t:
            ts, sn, se, vn, ve, hd = samples[i]
            estimator.update(ts + latency_s, sn, se, (vn, ve), hd)
            i += 1
        if t < warmup_s or i == 0:
            continue
        est = estimator.at(t)
        assert getattr(estimator, "gated", 0) == 0, "a fix of the true motion failed the innovation gate"
        errors["alpha_t_dot"].append(est.alpha_t_dot - alpha_dot)
        errors["alpha_t_ddot"].append(est.alpha_t_ddot - alpha_ddot)
        errors["position"].append(math.hypot(est.north_m - n, est.east_m - e))
    return {k: float(np.sqrt(np.mean(np.square(v)))) for k, v in errors.items()}


SINUSOID = lg.TargetMotion(kind=lg.MotionKind.SinusoidalTurn, speed_mps=3.0, amplitude_rads=math.pi / 6,
                           omega_rads=math.pi / 4)  # the paper's manoeuvre, Tables 1-3


def test_filter_beats_the_papers_finite_differences_on_the_sinusoid() -> None:
    samples, truth = telemetry(SINUSOID, 60.0, 5.0, np.random.default_rng(1), 0.1, 0.05, math.radians(1.0))
    latency = 0.2
    # A heading this noisy (1 deg at 5 Hz) wants less process noise than the default (1.0, for a clean feed such as
    # SITL's ship or an RTK receiver): at 1.0 alpha_t_dot's RMS error is 0.17 rad/s here, at 0.3 it is 0.094.
    ekf = fly(TargetEstimator(latency_s=latency, pos_sigma_m=0.1, vel_sigma_mps=0.05,
                              heading_sigma_rad=math.radians(1.0), turn_snap_noise=0.3), samples, truth, latency)
    fd = fly(FiniteDifferenceEstimator(), samples, truth, latency)
    # What we get (seed 1): alpha_t_dot RMS 0.094 vs 0.172 rad/s, alpha_t_ddot 0.19 vs 1.12 rad/s^2, position 0.05
    # vs 0.91 m. The heading noise bounds alpha_t_dot; the second derivative is where differencing fails, and the
    # latency is where holding the last sample fails.
    assert ekf["alpha_t_dot"] < 0.7 * fd["alpha_t_dot"], (ekf, fd)
    assert ekf["alpha_t_ddot"] < 0.25 * fd["alpha_t_ddot"], (ekf, fd)
    assert ekf["position"] < 0.1 * fd["position"], (ekf, fd)
    assert ekf["alpha_t_dot"] < 0.12 and ekf["alpha_t_ddot"] < 0.25  # rad/s, rad/s^2 (the manoeuvre: 0.52, 0.41)


def test_turn_jerk_state_follows_a_weaving_vehicle_on_a_clean_feed() -> None:
    """A clean 5 Hz feed (SITL's ship, firmware_sim, RTK): what the final approach's feed-forward rests on. The
    constant-turn-acceleration model this replaced (omega_dot a random walk) got alpha_t_dot 0.042 rad/s,
    alpha_t_ddot 0.158 rad/s^2 and 11 mm here (seed 1); this one 0.013, 0.068 and 3 mm."""
    samples, truth = telemetry(SINUSOID, 60.0, 5.0, np.random.default_rng(1), 0.0, 0.0, 0.0)
    ekf = fly(TargetEstimator(), samples, truth, 0.0)
    assert ekf["alpha_t_dot"] < 0.02 and ekf["alpha_t_ddot"] < 0.09 and ekf["position"] < 0.005, ekf


def test_latency_is_compensated() -> None:
    circle = lg.TargetMotion(kind=lg.MotionKind.ConstantTurn, speed_mps=3.0, turn_rate_rads=0.1)
    samples, truth = telemetry(circle, 40.0, 5.0, np.random.default_rng(2), 0.0, 0.0, 0.0)
    latency = 0.3
    ekf = fly(TargetEstimator(latency_s=latency), samples, truth, latency)
    fd = fly(FiniteDifferenceEstimator(), samples, truth, latency)
    assert ekf["position"] < 0.05        # predicted to the guidance's time
    assert fd["position"] > 0.7          # about v (latency + half a sample period) behind
    assert ekf["alpha_t_dot"] < 1e-3


def test_stationary_pad_takes_its_heading_from_telemetry() -> None:
    still = lg.TargetMotion(kind=lg.MotionKind.Stationary, heading_rad=1.2)
    rng = np.random.default_rng(3)
    samples, truth = telemetry(still, 20.0, 5.0, rng, 0.05, 0.02, math.radians(0.5))
    est = TargetEstimator(pos_sigma_m=0.05, vel_sigma_mps=0.02, heading_sigma_rad=math.radians(0.5))
    for t, n, e, vn, ve, hd in samples:
        est.update(t, n, e, (vn, ve), hd)
    final = est.at(20.0)
    assert final.v_t < 0.05 and abs(math.remainder(final.alpha_t - 1.2, 2 * math.pi)) < math.radians(1.0)
    assert math.hypot(final.north_m, final.east_m) < 0.05


def test_bad_measurements_are_rejected_without_corrupting_the_state() -> None:
    est = TargetEstimator()
    assert est.update(1.0, 10.0, 5.0, (3.0, 0.0), 0.0)
    before = est.at(1.0)
    assert not est.update(1.2, math.nan, 5.0, (3.0, 0.0), 0.0)
    assert not est.update(1.3, 10.0, 5.0, (math.inf, 0.0), 0.0)
    assert not est.update(0.5, 10.0, 5.0, (3.0, 0.0), 0.0)  # older than what was used
    assert est.rejected == 3 and est.at(1.0) == before
    with pytest.raises(RuntimeError):
        TargetEstimator().at(0.0)
    with pytest.raises(ValueError, match="latency_s"):
        TargetEstimator(latency_s=-1.0)


def test_innovation_gate_rejects_a_jump_and_restarts_after_a_lasting_one() -> None:
    """Issue 11, row 11: one fix 300 m away, one at 1e308 m, one whose velocity is 1e308 m/s and one GPS-glitch jump
    of 30 m are rejected and counted, and the estimate goes on as if they had not come; a jump that lasts
    (reset_after_s of gated fixes) restarts the filter at the vehicle's new place instead of leaving it blind."""
    straight = lg.TargetMotion(kind=lg.MotionKind.Straight, speed_mps=3.0, heading_rad=0.4)
    samples, truth = telemetry(straight, 30.0, 5.0, np.random.default_rng(4), 0.05, 0.02, math.radians(0.5))
    est = TargetEstimator()
    clean = TargetEstimator()
    bad = {40: (300.0, 0.0, None), 45: (1e308, 0.0, None), 50: (0.0, 0.0, (1e308, 0.0)), 55: (30.0, 0.0, None)}
    for k, (t, n, e, vn, ve, hd) in enumerate(samples[:100]):
        clean.update(t, n, e, (vn, ve), hd)
        if k in bad:
            dn, de, vel = bad[k]
            assert not est.update(t, n + dn, e + de, vel or (vn, ve), hd), k
        else:
            assert est.update(t, n, e, (vn, ve), hd), k
    assert est.gated == 4 and est.rejected == 4 and est.resets == 0
    got, want = est.at(20.0), clean.at(20.0)
    assert math.hypot(got.north_m - want.north_m, got.east_m - want.east_m) < 0.05
    assert abs(got.v_t - want.v_t) < 0.02
    # The vehicle (or the feed's frame) moves 50 m for good: 2 s of gated fixes, then a restart there.
    moved = [(t, n + 50.0, e, vn, ve, hd) for t, n, e, vn, ve, hd in samples[100:]]
    accepted = [est.update(t, n, e, (vn, ve), hd) for t, n, e, vn, ve, hd in moved]
    assert est.resets == 1 and accepted.index(True) == 10  # 2 s at 5 Hz
    assert all(accepted[10:])
    t_end, n_end, e_end = truth[-1][:3]
    final = est.at(t_end)
    assert math.hypot(final.north_m - n_end - 50.0, final.east_m - e_end) < 0.1  # 50 m on from the truth
    with pytest.raises(ValueError, match="gate_pos_m"):
        TargetEstimator(gate_pos_m=-1.0)
