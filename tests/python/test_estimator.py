"""The target estimator: the core's (``lg.TargetEstimator``, which the bridge flies) against its numpy twin
(``landguide.reference_estimator``) to 1e-9 on random fix streams, and both against the paper's finite differences
on telemetry like the SITL ship's (position, velocity and heading at 5 Hz, late by a latency), with the vehicle's
true motion from the core's models. The model's Jacobians are checked against finite differences of the model."""

from __future__ import annotations

import math
import os

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import landguide as lg
from landguide import reference_estimator as ref
from landguide.bridge import FiniteDifferenceEstimator


def core(**fields):
    return lg.TargetEstimator(lg.TargetEstimatorConfig(**fields))


def used(verdict) -> bool:
    """A verdict of either twin: the core's FixVerdict or the reference's name of one."""
    return verdict in ("Used", "Started", "Restarted") if isinstance(verdict, str) else verdict.used


TWINS = pytest.mark.parametrize("make", [core, ref.ReferenceTargetEstimator], ids=["core", "reference"])
FIELDS = ("t_s", "north_m", "east_m", "v_t", "alpha_t", "v_t_dot", "alpha_t_dot", "alpha_t_ddot", "age_s",
          "bias_north_m", "bias_east_m", "drift_north_mps", "drift_east_mps", "relative_age_s")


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


@TWINS
def test_filter_beats_the_papers_finite_differences_on_the_sinusoid(make) -> None:
    samples, truth = telemetry(SINUSOID, 60.0, 5.0, np.random.default_rng(1), 0.1, 0.05, math.radians(1.0))
    latency = 0.2
    # A heading this noisy (1 deg at 5 Hz) wants less process noise than the default (1.0, for a clean feed such as
    # SITL's ship or an RTK receiver): at 1.0 alpha_t_dot's RMS error is 0.17 rad/s here, at 0.3 it is 0.094.
    ekf = fly(make(latency_s=latency, pos_sigma_m=0.1, vel_sigma_mps=0.05,
                              heading_sigma_rad=math.radians(1.0), turn_snap_noise=0.3), samples, truth, latency)
    fd = fly(FiniteDifferenceEstimator(), samples, truth, latency)
    # What we get (seed 1): alpha_t_dot RMS 0.094 vs 0.172 rad/s, alpha_t_ddot 0.19 vs 1.12 rad/s^2, position 0.05
    # vs 0.91 m. The heading noise bounds alpha_t_dot; the second derivative is where differencing fails, and the
    # latency is where holding the last sample fails.
    assert ekf["alpha_t_dot"] < 0.7 * fd["alpha_t_dot"], (ekf, fd)
    assert ekf["alpha_t_ddot"] < 0.25 * fd["alpha_t_ddot"], (ekf, fd)
    assert ekf["position"] < 0.1 * fd["position"], (ekf, fd)
    assert ekf["alpha_t_dot"] < 0.12 and ekf["alpha_t_ddot"] < 0.25  # rad/s, rad/s^2 (the manoeuvre: 0.52, 0.41)


@TWINS
def test_turn_jerk_state_follows_a_weaving_vehicle_on_a_clean_feed(make) -> None:
    """A clean 5 Hz feed (SITL's ship, firmware_sim, RTK): what the final approach's feed-forward rests on. The
    constant-turn-acceleration model this replaced (omega_dot a random walk) got alpha_t_dot 0.042 rad/s,
    alpha_t_ddot 0.158 rad/s^2 and 11 mm here (seed 1); this one 0.013, 0.068 and 3 mm."""
    samples, truth = telemetry(SINUSOID, 60.0, 5.0, np.random.default_rng(1), 0.0, 0.0, 0.0)
    ekf = fly(make(), samples, truth, 0.0)
    assert ekf["alpha_t_dot"] < 0.02 and ekf["alpha_t_ddot"] < 0.09 and ekf["position"] < 0.005, ekf


@TWINS
def test_latency_is_compensated(make) -> None:
    circle = lg.TargetMotion(kind=lg.MotionKind.ConstantTurn, speed_mps=3.0, turn_rate_rads=0.1)
    samples, truth = telemetry(circle, 40.0, 5.0, np.random.default_rng(2), 0.0, 0.0, 0.0)
    latency = 0.3
    ekf = fly(make(latency_s=latency), samples, truth, latency)
    fd = fly(FiniteDifferenceEstimator(), samples, truth, latency)
    assert ekf["position"] < 0.05        # predicted to the guidance's time
    assert fd["position"] > 0.7          # about v (latency + half a sample period) behind
    assert ekf["alpha_t_dot"] < 1e-3


@TWINS
def test_stationary_pad_takes_its_heading_from_telemetry(make) -> None:
    still = lg.TargetMotion(kind=lg.MotionKind.Stationary, heading_rad=1.2)
    rng = np.random.default_rng(3)
    samples, truth = telemetry(still, 20.0, 5.0, rng, 0.05, 0.02, math.radians(0.5))
    est = make(pos_sigma_m=0.05, vel_sigma_mps=0.02, heading_sigma_rad=math.radians(0.5))
    for t, n, e, vn, ve, hd in samples:
        est.update(t, n, e, (vn, ve), hd)
    final = est.at(20.0)
    assert final.v_t < 0.05 and abs(math.remainder(final.alpha_t - 1.2, 2 * math.pi)) < math.radians(1.0)
    assert math.hypot(final.north_m, final.east_m) < 0.05


@TWINS
def test_bad_measurements_are_rejected_without_corrupting_the_state(make) -> None:
    est = make()
    assert used(est.update(1.0, 10.0, 5.0, (3.0, 0.0), 0.0))
    before = est.at(1.0)
    assert not used(est.update(1.2, math.nan, 5.0, (3.0, 0.0), 0.0))
    assert not used(est.update(1.3, 10.0, 5.0, (math.inf, 0.0), 0.0))
    assert not used(est.update(0.4, 10.0, 5.0, (3.0, 0.0), 0.0))  # taken before the one used, past reorder_window_s
    assert est.rejected == 3 and [getattr(est.at(1.0), f) for f in FIELDS] == [getattr(before, f) for f in FIELDS]
    with pytest.raises(RuntimeError):
        make().at(0.0)
    with pytest.raises(ValueError, match="latency_s"):
        make(latency_s=-1.0)


@TWINS
def test_innovation_gate_rejects_a_jump_and_restarts_after_a_lasting_one(make) -> None:
    """Issue 11, row 11: one fix 300 m away, one at 1e308 m, one whose velocity is 1e308 m/s and one GPS-glitch jump
    of 30 m are rejected and counted (the two at 1e308 out of range, before the gate: issue 23), and the estimate
    goes on as if they had not come; a jump that lasts (reset_after_s of gated fixes) restarts the filter at the
    vehicle's new place instead of leaving it blind."""
    straight = lg.TargetMotion(kind=lg.MotionKind.Straight, speed_mps=3.0, heading_rad=0.4)
    samples, truth = telemetry(straight, 30.0, 5.0, np.random.default_rng(4), 0.05, 0.02, math.radians(0.5))
    est = make()
    clean = make()
    bad = {40: (300.0, 0.0, None), 45: (1e308, 0.0, None), 50: (0.0, 0.0, (1e308, 0.0)), 55: (30.0, 0.0, None)}
    for k, (t, n, e, vn, ve, hd) in enumerate(samples[:100]):
        clean.update(t, n, e, (vn, ve), hd)
        if k in bad:
            dn, de, vel = bad[k]
            assert not used(est.update(t, n + dn, e + de, vel or (vn, ve), hd)), k
        else:
            assert used(est.update(t, n, e, (vn, ve), hd)), k
    assert est.gated == 2 and est.rejected == 4 and est.resets == 0
    got, want = est.at(20.0), clean.at(20.0)
    assert math.hypot(got.north_m - want.north_m, got.east_m - want.east_m) < 0.05
    assert abs(got.v_t - want.v_t) < 0.02
    # The vehicle (or the feed's frame) moves 50 m for good: 2 s of gated fixes, then a restart there.
    moved = [(t, n + 50.0, e, vn, ve, hd) for t, n, e, vn, ve, hd in samples[100:]]
    accepted = [used(est.update(t, n, e, (vn, ve), hd)) for t, n, e, vn, ve, hd in moved]
    assert est.resets == 1 and accepted.index(True) == 10  # 2 s at 5 Hz
    assert all(accepted[10:])
    t_end, n_end, e_end = truth[-1][:3]
    final = est.at(t_end)
    assert math.hypot(final.north_m - n_end - 50.0, final.east_m - e_end) < 0.1  # 50 m on from the truth
    with pytest.raises(ValueError, match="gate_pos_m"):
        make(gate_pos_m=-1.0)


def random_fixes(rng: np.random.Generator, count: int) -> list[tuple]:
    """A vehicle weaving at random, its fixes at irregular times with every kind of defect: missing velocity or
    heading, an age of their own, noise, glitches the gate must catch, a jump that lasts, NaNs, fixes out of order,
    a gap past max_prediction_s. Each: (received_s, north_m, east_m, vel_ne_mps | None, heading_rad | None,
    age_s | None)."""
    fixes, t, n, e, v, heading, omega = [], 0.0, 0.0, 0.0, 3.0, 0.5, 0.0
    offset_n = 0.0
    for k in range(count):
        dt = float(rng.uniform(0.05, 0.4))
        if k == count // 2:
            dt = 12.0  # a gap: the model is not trusted across it
        omega = float(np.clip(omega + rng.normal(0, 0.05), -0.5, 0.5))
        v = float(np.clip(v + rng.normal(0, 0.2), -1.0, 8.0))
        t, heading = t + dt, heading + omega * dt
        n, e = n + v * math.cos(heading) * dt, e + v * math.sin(heading) * dt
        if k == count // 4:
            offset_n = 40.0  # the feed's frame moves for good
        glitch = 25.0 if rng.random() < 0.03 else 0.0
        vel = (v * math.cos(heading) + rng.normal(0, 0.05), v * math.sin(heading) + rng.normal(0, 0.05)) \
            if rng.random() < 0.7 else None
        hd = heading + rng.normal(0, 0.02) if rng.random() < 0.6 else None
        age = float(rng.uniform(0.0, 0.3)) if rng.random() < 0.3 else None
        received = t + (age if age is not None else 0.1)
        north = n + offset_n + glitch + rng.normal(0, 0.05)
        if rng.random() < 0.02:
            north = math.nan
        if rng.random() < 0.02:
            received -= 3.0  # out of order
        fixes.append((received, north, e + rng.normal(0, 0.05), vel, hd, age))
    return fixes


def assert_estimates_match(a, b, tol: float, where) -> None:
    for name in FIELDS:
        x, y = getattr(a, name), getattr(b, name)
        if x == y:  # relative_age_s is inf before a relative fix
            continue
        bound = tol * max(1.0, abs(y))
        if name == "alpha_t":  # [-pi, pi]: the two ends are one heading
            assert abs(math.remainder(x - y, 2 * math.pi)) <= bound, (where, name, x, y)
        else:
            assert abs(x - y) <= bound, (where, name, x, y)


def with_relative_fixes(rng: np.random.Generator, fixes: list[tuple]) -> list[tuple]:
    """The stream with a receiver bias on its absolute fixes (wandering, about 2 m) and a third of the fixes made
    relative (no bias), some with a sigma of their own, a few with one no sensor gives (negative, NaN, 1e7)."""
    out, bias = [], np.array([1.5, -1.0])
    for received, north, east, vel, hd, age in fixes:
        bias = 0.98 * bias + rng.normal(0, 0.1, 2)
        relative = bool(rng.random() < 0.35)
        sigma = float(rng.uniform(0.01, 0.3)) if rng.random() < 0.5 else None
        if rng.random() < 0.02:
            sigma = float(rng.choice([-0.1, math.nan, 1e7]))
        if not relative:
            north, east = north + bias[0], east + bias[1]
        out.append((received, north, east, vel, hd, age, relative, sigma))
    return out


def run_twins(seed: int, resync: bool, relative: bool = False) -> tuple[float, set[str]]:
    """Feeds one random stream to both twins; after each fix compares verdicts, counters, state, covariance and an
    estimate up to 0.5 s ahead. With resync the reference then takes the core's state and covariance, so that each
    comparison is of one update from the same (random) state; without, rounding accumulates over the stream. With
    relative, the receivers' bias is modelled and the stream mixes relative fixes in (with_relative_fixes).
    Returns the largest state difference (relative to the state's size) and the verdicts seen."""
    rng = np.random.default_rng(seed)
    fields = dict(latency_s=0.1, accel_noise=float(rng.uniform(0.2, 1.0)), turn_snap_noise=float(rng.uniform(0.3, 2)),
                  pos_sigma_m=0.05, vel_sigma_mps=0.05, heading_sigma_rad=0.02)
    fixes = [fix + (False, None) for fix in random_fixes(rng, 400)]
    if relative:
        fields.update(bias_sigma_m=float(rng.uniform(0.5, 3.0)), bias_tau_s=float(rng.uniform(5.0, 120.0)),
                      drift_sigma_mps=float(rng.choice([0.0, rng.uniform(0.02, 0.3)])),
                      drift_tau_s=float(rng.choice([5.0, rng.uniform(0.5, 30.0)])), relative_pos_sigma_m=0.03)
        fixes = with_relative_fixes(rng, [fix[:6] for fix in fixes])
    got, want = core(**fields), ref.ReferenceTargetEstimator(**fields)
    verdicts, worst = set(), 0.0
    for k, (received, north, east, vel, hd, age, rel, sigma) in enumerate(fixes):
        v_core = got.update(received, north, east, vel, hd, age, rel, sigma)
        v_ref = want.update(received, north, east, vel, hd, age, rel, sigma)
        assert v_core.name == v_ref, (k, v_core, v_ref)
        verdicts.add(v_ref)
        assert (got.gated, got.resets, got.gap_restarts, got.divergence_restarts, got.rejected, got.relative_used,
                got.reordered) == (want.gated, want.resets, want.gap_restarts, want.divergence_restarts, want.rejected,
                                   want.relative_used, want.reordered), k
        if want.x is None:
            continue
        assert (got.t_s, got.last_measurement_s, got.last_relative_s) == \
            (want.t_s, want.last_measurement_s, want.last_relative_s)
        scale = 1.0 + np.abs(want.x).max()
        worst = max(worst, float(np.abs(got.state - want.x).max()) / scale)
        if resync:
            np.testing.assert_allclose(got.state, want.x, rtol=0, atol=1e-9 * scale)
            np.testing.assert_allclose(got.covariance, want.p, rtol=0, atol=1e-9 * np.abs(want.p).max())
        t_query = received + float(rng.uniform(0.0, 0.5))
        if t_query - want.t_s > want.max_prediction_s:  # both refuse
            for twin in (got, want):
                with pytest.raises(RuntimeError, match="max_prediction_s"):
                    twin.at(t_query)
        else:
            assert_estimates_match(got.at(t_query), want.at(t_query), 1e-9 if resync else 1e-6, k)
        if resync:
            want.x, want.p = np.array(got.state), np.array(got.covariance)
    return worst, verdicts


@pytest.mark.parametrize("seed", range(8))
def test_core_matches_the_reference_with_relative_fixes_and_the_bias(seed: int) -> None:
    """Issue 24: the same, with beta modelled and relative fixes (some with their own sigma) among absolute ones
    that carry a wandering bias: the same verdicts (SigmaOutOfRange too), counters, state and covariance to 1e-9."""
    worst, verdicts = run_twins(seed, resync=True, relative=True)
    assert {"Started", "Used", "Gated", "Restarted", "SigmaOutOfRange"} <= verdicts, verdicts
    assert worst < 1e-9
    # (Unsynced, these streams part: their gated runs, seconds of prediction on a turning state whose beta and u just
    # jumped, amplify the twins' rounding to 1e-5 of the state by fix 200 and flip a gate by fix 276 (seed 5). The
    # whole-stream check is the absolute streams' below; this one holds each update.)


@pytest.mark.parametrize("seed", range(12))
def test_core_matches_the_reference_fix_by_fix(seed: int) -> None:
    """The core's EKF and its numpy twin, one update at a time from the same state (the reference resynced to the
    core after each fix): the same verdict and counters, the state and covariance to 1e-9 of their size, and the
    estimate up to 0.5 s ahead to 1e-9."""
    worst, verdicts = run_twins(seed, resync=True)
    # The stream reached every branch.
    assert verdicts == {"Started", "Used", "Gated", "Restarted", "NonFinite", "OutOfOrder"}, verdicts
    assert worst < 1e-9


def test_core_and_reference_stay_together_over_whole_streams() -> None:
    """Without resyncing, the twins' rounding (numpy's inv against Eigen's LU, the products' summation order)
    accumulates through 400 fixes and the predictions across gated runs of up to 2 s: what we get is a state 1e-11 of
    its size apart at worst over these seeds and estimates within 1e-6 (asserted); a wrong line would differ at once
    by far more."""
    worst = max(run_twins(seed, resync=False)[0] for seed in range(6))
    assert worst < 1e-9, worst


def test_model_jacobians_match_finite_differences() -> None:
    """The EKF's linearisations (the reference's, which the core matches): d(model)/dx and the velocity
    measurement's H, against central differences at random states."""
    rng = np.random.default_rng(5)
    for _ in range(20):
        x = rng.normal(0, 2, ref.N_STATE)
        h = 1e-6
        numeric = np.column_stack([(ref._f(x + h * u) - ref._f(x - h * u)) / (2 * h) for u in np.eye(ref.N_STATE)])
        np.testing.assert_allclose(ref._jacobian(x), numeric, atol=1e-8)
        est = ref.ReferenceTargetEstimator()

        def velocity_residual(state: np.ndarray) -> np.ndarray:
            return est._measurement(state, 0.0, 0.0, (0.0, 0.0), None)[1][0]

        numeric_h = -np.column_stack([(velocity_residual(x + h * u) - velocity_residual(x - h * u)) / (2 * h)
                                      for u in np.eye(ref.N_STATE)])
        np.testing.assert_allclose(est._measurement(x, 0.0, 0.0, (0.0, 0.0), None)[1][1], numeric_h, atol=1e-8)


def test_rk4_prediction_converges_at_fourth_order() -> None:
    """The prediction's RK4 (0.05 s steps) on a turning, accelerating state against a much finer integration:
    halving the step cuts the error about sixteen times."""
    x = np.array([0.0, 0.0, 3.0, 0.2, 0.4, 0.5, -0.3, 0.2, 0.0, 0.0, 0.0, 0.0])  # beta, u 0: apart, exact

    def rk4(x: np.ndarray, dt: float, steps: int) -> np.ndarray:
        h = dt / steps
        for _ in range(steps):
            k1 = ref._f(x)
            k2 = ref._f(x + h / 2 * k1)
            k3 = ref._f(x + h / 2 * k2)
            k4 = ref._f(x + h * k3)
            x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        return x

    truth = rk4(x, 4.0, 20000)
    coarse, fine = (np.abs(rk4(x, 4.0, n) - truth).max() for n in (40, 80))
    assert 12 < coarse / fine < 20, (coarse, fine)
    np.testing.assert_allclose(ref._propagate(x, 4.0), rk4(x, 4.0, 80), rtol=0, atol=1e-13)  # 80 steps of 0.05 s
    got = core()
    got.update(0.0, 0.0, 0.0, (3.0 * math.cos(0.2), 3.0 * math.sin(0.2)), 0.2)
    assert abs(got.at(4.0).north_m - ref._propagate(np.array([0, 0, 3.0, 0.2, 0, 0, 0, 0, 0, 0, 0, 0.0]), 4.0)[0]) < 1e-12


def test_core_refusals_are_errors_that_say_why() -> None:
    est = core()
    with pytest.raises(RuntimeError, match="no fix"):
        est.at(0.0)
    assert est.update(1.0, 0.0, 0.0) == lg.FixVerdict.Started
    with pytest.raises(ValueError, match="t_s must be finite"):
        est.at(math.nan)
    with pytest.raises(RuntimeError, match="max_prediction_s"):
        est.at(11.5)
    with pytest.raises(lg.ConfigError, match="max_prediction_s") as info:
        core(max_prediction_s=0.0)
    assert info.value.field == "max_prediction_s"
    check = lg.validate_target_estimator_config(lg.TargetEstimatorConfig(reset_after_s=math.nan))
    assert (check.code, check.field) == (lg.Result.ErrorInvalidConfig, "reset_after_s")
    assert est.update(1.2, math.nan, 0.0) == lg.FixVerdict.NonFinite and not lg.FixVerdict.NonFinite.used


def verdict_name(verdict) -> str:
    """A verdict of either twin by name."""
    return verdict if isinstance(verdict, str) else verdict.name


def covariance(estimator) -> np.ndarray:
    return np.asarray(estimator.covariance if hasattr(estimator, "covariance") else estimator.p)


def state(estimator) -> np.ndarray | None:
    if hasattr(estimator, "covariance"):
        return np.asarray(estimator.state) if estimator.initialized else None
    return estimator.x


# The vehicle running North at 3 m/s, fixes at 5 Hz with its velocity.
NORTH_FEED = [(0.2 * k, 0.6 * k, 0.0, (3.0, 0.0)) for k in range(1, 40)]


@TWINS
def test_a_fix_that_would_overflow_the_filter_is_refused_by_name(make) -> None:
    """Issue 23, row 6: a first fix 1e300 m East moving at -3.4e38 m/s, then 39 good fixes. The core started from
    it, called the good fixes Used and at(8) was NaN in every field, the covariance too. A position or velocity no
    vehicle has is now refused by a verdict that names it, and the good fixes start the filter."""
    est = make()
    assert verdict_name(est.update(0.0, 0.0, 1e300, (-3.4e38, 0.0))) == "PositionOutOfRange"
    assert verdict_name(est.update(0.0, 0.0, 0.0, (-3.4e38, 0.0))) == "VelocityOutOfRange"
    assert verdict_name(est.update(0.0, -1e300, 0.0)) == "PositionOutOfRange"
    assert not est.initialized and est.rejected == 3
    verdicts = [verdict_name(est.update(*fix)) for fix in NORTH_FEED]
    assert verdicts == ["Started"] + ["Used"] * 38
    got = est.at(8.0)
    assert all(math.isfinite(getattr(got, f)) for f in FIELDS if f != "relative_age_s"), got  # inf: none yet
    assert abs(got.north_m - 24.0) < 0.05 and abs(got.v_t - 3.0) < 0.02
    assert np.isfinite(covariance(est)).all()
    assert (lg.TargetEstimator.MAX_FIX_POSITION_M, lg.TargetEstimator.MAX_FIX_SPEED_MPS) == \
        (ref.MAX_FIX_POSITION_M, ref.MAX_FIX_SPEED_MPS) == (1e7, 1e3)  # the twins' bounds are one


@TWINS
def test_a_heading_that_cannot_be_one_is_refused(make) -> None:
    """Issue 23: a heading of 1e300 rad was read modulo 2 pi (-0.72 rad), passed the 0.8 rad heading gate against a
    vehicle heading 0 and was flown; a feed mixing such fixes made the landing go around twice. A heading beyond
    1e6 rad either way is refused, by name; one in [0, 2 pi) (the other convention) or unwrapped is used."""
    est = make()
    for k, (t, n, e, vel) in enumerate(NORTH_FEED[:20]):
        assert used(est.update(t, n, e, vel, 0.0)), k
    before = est.at(4.0)
    for k, heading in enumerate((1e300, -1e300, 1e6 + 2 * math.pi, -3.4e38)):
        t = 4.0 + 0.2 * k
        assert verdict_name(est.update(t, 3.0 * t, 0.0, (3.0, 0.0), heading)) == "HeadingOutOfRange", heading
    assert est.rejected == 4 and getattr(est, "gated", 0) == 0
    assert [getattr(est.at(4.0), f) for f in FIELDS] == [getattr(before, f) for f in FIELDS]
    assert used(est.update(5.0, 15.0, 0.0, (3.0, 0.0), 2 * math.pi - 0.01))  # [0, 2 pi): 0.01 rad off North
    assert used(est.update(5.2, 15.6, 0.0, (3.0, 0.0), 20 * math.pi + 0.01))  # unwrapped: ten turns on
    assert abs(est.at(5.2).alpha_t) < 0.01
    assert lg.TargetEstimator.MAX_FIX_HEADING_RAD == ref.MAX_FIX_HEADING_RAD == 1e6


LAW_FIELDS = FIELDS[1:8]  # what the law reads (lg.all_finite's fields)
FUZZ_EXAMPLES = int(os.environ.get("LANDGUIDE_FUZZ_EXAMPLES", "200"))
HOSTILE = st.one_of(st.floats(allow_nan=False, allow_infinity=False), st.floats(-50.0, 50.0),
                    st.sampled_from([0.0, 1e300, -1e300, -3.4e38, 3.4e38, 1e308, -1e308, 1e7, -1e7, 1e3, -1e3,
                                     1e6, 4 * math.pi, 5e-324, 1e-300]))
TIMES = st.one_of(st.floats(0.0, 1.0), st.floats(allow_nan=False, allow_infinity=False),
                  st.sampled_from([0.0, 9.99, 10.0, 10.01, 59.9, 1e300, -1e300, 1e308]))
HOSTILE_FIXES = st.lists(st.tuples(TIMES, HOSTILE, HOSTILE, st.none() | st.tuples(HOSTILE, HOSTILE),
                                   st.none() | HOSTILE, st.none() | st.one_of(st.floats(0.0, 1.0), HOSTILE)),
                         min_size=1, max_size=40)
ESTIMATOR_CONFIGS = st.fixed_dictionaries({}, optional={
    "latency_s": st.floats(0.0, 1e300), "accel_noise": st.floats(0.0, 1e6), "turn_snap_noise": st.floats(0.0, 1e6),
    "pos_sigma_m": st.floats(0.0, 1e6), "vel_sigma_mps": st.floats(0.0, 1e6),
    "heading_sigma_rad": st.floats(0.0, 1e6), "gate_pos_m": st.floats(0.0, 1e300),
    "gate_vel_mps": st.floats(0.0, 1e300), "gate_heading_rad": st.floats(0.0, 1e300),
    "reset_after_s": st.floats(0.0, 1e300), "max_prediction_s": st.floats(1e-3, 60.0)})


@TWINS
@settings(max_examples=FUZZ_EXAMPLES, deadline=None, database=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(config=ESTIMATOR_CONFIGS, fixes=HOSTILE_FIXES, query=TIMES)
def test_no_finite_fix_leaves_the_filter_non_finite(make, config: dict, fixes: list[tuple], query: float) -> None:
    """Issue 23, row 6: whatever finite fixes come (1e300, -3.4e38, 1e308, gaps of 1e300 s, ages of their own), in any
    valid config, the state and covariance stay finite after every fix, and at() gives finite fields or its own
    refusal. (age_s is the caller's clocks' difference: 1e308 apart, it is not finite.) LANDGUIDE_FUZZ_EXAMPLES=20000
    for a long run."""
    est = make(**config)
    t = 0.0
    for k, (dt, north, east, vel, heading, age) in enumerate(fixes):
        t = t + dt if math.isfinite(t + dt) else dt
        est.update(t, north, east, vel, heading, age)
        x = state(est)
        if x is not None:
            assert np.isfinite(x).all() and np.isfinite(covariance(est)).all(), (k, x, covariance(est))
        for when in (t, t + query):
            try:
                got = est.at(when)
            except (RuntimeError, ValueError):
                continue
            assert all(math.isfinite(getattr(got, f)) for f in LAW_FIELDS), (k, when, got)


@TWINS
def test_relative_fixes_estimate_the_receivers_bias_and_it_corrects_the_absolute_fixes(make) -> None:
    """Issue 24: the deck running North at 3 m/s; its GNSS fixes (5 Hz) 2.0 m North and 1.5 m West of where the
    UAV's frame has it; a camera's relative fixes (25 Hz, 3 cm) for 20 s, then none. With beta modelled the
    estimate sits on the relative fixes (within 5 cm), beta reads the bias, and 10 s after the last relative fix the
    absolute fixes alone still put the deck within 15 cm. Without beta (bias_sigma_m 0) the estimate goes back to
    the absolute fixes' error, 2.5 m, once the relative fixes stop."""
    rng = np.random.default_rng(3)
    bias = np.array([2.0, -1.5])

    def fly(est, relative_until_s: float, end_s: float) -> None:
        for k in range(int(end_s * 25) + 1):
            t = k / 25.0
            truth = np.array([3.0 * t, 0.0])
            if k % 5 == 0:
                fix = truth + bias + rng.normal(0, 0.05, 2)
                est.update(t + 0.1, fix[0], fix[1], (3.0, 0.0), 0.0, 0.1)
            if t <= relative_until_s:
                fix = truth + rng.normal(0, 0.03, 2)
                est.update(t + 0.08, fix[0], fix[1], None, None, 0.08, True, 0.03)

    est = make(bias_sigma_m=2.0, bias_tau_s=60.0, accel_noise=0.05, turn_snap_noise=0.05)
    fly(est, 20.0, 20.0)
    got = est.at(20.1)
    assert math.hypot(got.north_m - 3.0 * 20.1, got.east_m) < 0.05, got
    assert math.hypot(got.bias_north_m - bias[0], got.bias_east_m - bias[1]) < 0.1, got
    assert abs(got.relative_age_s - 0.1) < 1e-9 and getattr(est, "relative_used") > 490  # of 501
    est = make(bias_sigma_m=2.0, bias_tau_s=60.0, accel_noise=0.05, turn_snap_noise=0.05)
    fly(est, 20.0, 30.0)
    got = est.at(30.1)
    assert math.hypot(got.north_m - 3.0 * 30.1, got.east_m) < 0.15, got
    assert got.relative_age_s > 10.0
    unmodelled = make(accel_noise=0.05, turn_snap_noise=0.05)
    fly(unmodelled, 20.0, 30.0)
    got = unmodelled.at(30.1)
    assert math.hypot(got.north_m - 3.0 * 30.1, got.east_m) > 2.0, got


@TWINS
def test_a_relative_fix_with_a_sigma_no_sensor_gives_is_refused(make) -> None:
    """A relative fix's own sigma negative, NaN or past MAX_FIX_SIGMA_M is refused by name (NonFinite for NaN);
    the filter is untouched and starts from the next good one."""
    est = make(bias_sigma_m=2.0)
    assert verdict_name(est.update(0.0, 1.0, 2.0, None, None, 0.0, True, -0.1)) == "SigmaOutOfRange"
    assert verdict_name(est.update(0.0, 1.0, 2.0, None, None, 0.0, True, 1e7)) == "SigmaOutOfRange"
    assert verdict_name(est.update(0.0, 1.0, 2.0, None, None, 0.0, True, math.nan)) == "NonFinite"
    assert not est.initialized and est.rejected == 3
    assert verdict_name(est.update(0.1, 1.0, 2.0, None, None, 0.0, True, 0.02)) == "Started"
    got = est.at(0.1)
    assert (got.north_m, got.east_m, got.bias_north_m, got.relative_age_s) == (1.0, 2.0, 0.0, 0.0)
    assert lg.TargetEstimator.MAX_FIX_SIGMA_M == ref.MAX_FIX_SIGMA_M == 1e6


@TWINS
def test_the_uav_s_frame_drifting_is_estimated_and_carried_through_a_blind_stretch(make) -> None:
    """Issue 24: the UAV's receiver error growing at (0.1, -0.05) m/s moves its whole frame: the camera sees the deck
    moving at its velocity plus that drift, the deck's velocity fixes (the world's) do not. With u modelled
    (drift_sigma_mps) the estimate reads the drift and, 3 s after the last relative fix (a camera's blind range),
    still puts the deck within 10 cm (8.6 cm: part of the East drift is read as a turn); without, 37 cm off."""
    drift = np.array([0.1, -0.05])
    deck_error = np.array([1.0, 0.5])

    def fly(est) -> float:
        rng = np.random.default_rng(11)
        for k in range(int(23.0 * 25) + 1):
            t = k / 25.0
            world = np.array([3.0 * t, 0.0])
            in_uav_frame = world + drift * t  # the UAV's frame: its receiver's error, drift t
            if k % 5 == 0:
                fix = world + deck_error + rng.normal(0, 0.02, 2)
                est.update(t + 0.1, fix[0], fix[1], (3.0 + rng.normal(0, 0.02), rng.normal(0, 0.02)), 0.0, 0.1)
            if t <= 20.0:
                fix = in_uav_frame + rng.normal(0, 0.02, 2)
                est.update(t + 0.08, fix[0], fix[1], None, None, 0.08, True, 0.02)
        got = est.at(23.0)
        return math.hypot(got.north_m - (69.0 + drift[0] * 23.0), got.east_m - drift[1] * 23.0)

    tuning = dict(bias_sigma_m=2.0, accel_noise=0.05, turn_snap_noise=0.05, vel_sigma_mps=0.02, pos_sigma_m=0.02)
    modelled = make(drift_sigma_mps=0.2, drift_tau_s=30.0, **tuning)
    error_m = fly(modelled)
    got = modelled.at(20.0)
    assert math.hypot(got.drift_north_mps - drift[0], got.drift_east_mps - drift[1]) < 0.03, got  # 0.023
    assert error_m < 0.1, error_m
    assert fly(make(**tuning)) > 0.25


@TWINS
def test_fixes_out_of_order_end_where_the_in_order_filter_does(make) -> None:
    """A camera (25 Hz, 75 ms late, relative) and the deck's receiver (5 Hz, 250 ms late, 1.5 m off) on a turning
    deck: fed as received, every deck fix arrives after camera fixes taken later, and is put in its place (the later
    ones replayed); the filter ends exactly where the one fed in the order taken does. Older than reorder_window_s,
    or than the REPLAY_FIXES kept: OutOfOrder, the state untouched."""
    fixes = []  # (received, taken, args)
    for k in range(250):
        t = 0.04 * k
        fixes.append((t + 0.075, t, dict(north_m=30 * math.sin(0.1 * t), east_m=30 * (1 - math.cos(0.1 * t)),
                                         age_s=0.075, relative=True)))
    for k in range(50):
        t = 0.2 * k + 0.01
        fixes.append((t + 0.25, t, dict(north_m=30 * math.sin(0.1 * t) + 1.5, east_m=30 * (1 - math.cos(0.1 * t)),
                                        vel_ne_mps=(3 * math.cos(0.1 * t), 3 * math.sin(0.1 * t)),
                                        heading_rad=0.1 * t, age_s=0.25)))
    config = dict(bias_sigma_m=2.0, drift_sigma_mps=0.05)
    in_order, as_received = make(**config), make(**config)
    for received, _, args in sorted(fixes, key=lambda f: f[1]):
        assert used(in_order.update(received, **args))
    for received, _, args in sorted(fixes, key=lambda f: f[0]):
        assert used(as_received.update(received, **args))
    assert as_received.reordered == 50 and in_order.reordered == 0  # each deck fix after camera fixes taken later
    state = np.array(in_order.state if hasattr(in_order, "state") else in_order.x)
    got = np.array(as_received.state if hasattr(as_received, "state") else as_received.x)
    np.testing.assert_array_equal(got, state)
    assert (as_received.t_s, as_received.relative_used, as_received.rejected) == \
        (in_order.t_s, in_order.relative_used, in_order.rejected)
    # past the window, or older than the kept fixes: refused, nothing moved
    before = got.copy()
    assert not used(as_received.update(10.5, 0.0, 0.0, age_s=1.0, relative=True))  # 0.54 s before the newest
    est = make(reorder_window_s=5.0)
    for k in range(ref.REPLAY_FIXES + 1):
        assert used(est.update(0.1 * k, 0.0, 0.3 * k, age_s=0.0, relative=True))
    assert not used(est.update(-0.05, 0.0, 0.0, age_s=0.0, relative=True))  # the first kept was dropped
    assert as_received.rejected == 1 and est.rejected == 1 and est.reordered == 0
    np.testing.assert_array_equal(np.array(as_received.state if hasattr(as_received, "state") else as_received.x),
                                  before)
    assert lg.TargetEstimator.REPLAY_FIXES == ref.REPLAY_FIXES == 16


@TWINS
def test_a_fast_straight_deck_with_centimetre_fixes_stays_converged(make) -> None:
    """A truck at 10 m/s on a straight road, its fixes at 5 Hz with 1 cm and 1 cm/s of noise, at the core's default
    tuning: the covariance carried across each 0.2 s in one first-order step (I + J dt) swung the turn rate to
    -1.1 rad/s, gated the fixes for 2 s and restarted every 7 s (benchmarks/bench_prediction.py, BENCHMARKS.md). In
    the state's RK4 steps: never gated, and 0.5 s ahead within 0.3 m at worst (0.19 m)."""
    rng = np.random.default_rng(3)
    est = make(pos_sigma_m=0.01, vel_sigma_mps=0.01)
    worst = 0.0
    for k in range(300):  # 60 s
        t = 0.2 * k
        n = rng.normal(0.0, 0.01, 4)
        assert used(est.update(t + 0.1, 10.0 * t + n[0], n[1], (10.0 + n[2], n[3]), rng.normal(0.0, 0.02), 0.1)), k
        if t > 10.0:
            ahead = est.at(t + 0.6)
            worst = max(worst, math.hypot(ahead.north_m - 10.0 * (t + 0.6), ahead.east_m))
    assert est.gated == 0 and est.resets == 0
    assert worst < 0.3, worst
