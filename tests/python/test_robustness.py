"""Extreme and non-finite inputs in every field: each case gives a finite, bounded command with status Ok, or
an error status with the safe (all-zero) command. Never a crash, never a NaN.

CI runs --robustness-cases (default 50,000) per test; `pytest --robustness-cases 1000000` runs a million.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import landguide as lg

EXTREMES = np.array([
    0.0, -0.0, 5e-324, -5e-324, 2.2250738585072014e-308, 1e-300, -1e-300, 1e-12, 1.0, -1.0, math.pi / 2,
    -math.pi / 2, math.pi / 2 + 1e-12, math.pi, -math.pi, 1e6, -1e6, 1e150, 1e300, -1e300, 1.7976931348623157e308,
    -1.7976931348623157e308, math.nan, math.inf, -math.inf,
])


def extreme_states(rng: np.random.Generator, n: int) -> np.ndarray:
    """Plausible states with each field, independently with probability 0.3, replaced by an extreme value."""
    states = np.column_stack([
        rng.uniform(0.0, 100.0, n), rng.uniform(-100.0, 5.0, n), rng.uniform(-4.0, 4.0, n),
        rng.uniform(0.0, 12.0, n), rng.uniform(-4.0, 4.0, n), rng.uniform(-1.6, 1.6, n),
        rng.uniform(0.0, 8.0, n), rng.uniform(-4.0, 4.0, n), rng.uniform(-3.0, 3.0, n),
        rng.uniform(-1.0, 1.0, n), rng.uniform(-1.0, 1.0, n),
    ])
    replace = rng.random(states.shape) < 0.3
    states[replace] = rng.choice(EXTREMES, size=int(replace.sum()))
    return states


def check_outputs(u: np.ndarray, status: np.ndarray, limits: lg.Limits) -> None:
    ok = status == int(lg.Result.Ok)
    assert np.all(np.isfinite(u)), "a non-finite command left the core"
    bounds = np.array([limits.v_p_dot_max, limits.alpha_p_dot_max, limits.gamma_dot_max])
    assert np.all(np.abs(u[ok]) <= bounds), "an Ok command exceeds Algorithm 1's clamps"
    assert np.all(u[~ok] == 0.0), "an error status came with a non-zero command"
    known = {int(r) for r in lg.Result.__members__.values()}
    assert set(np.unique(status).tolist()) <= known


def test_law_batch_survives_extreme_inputs(robustness_cases: int, seed: int) -> None:
    rng = np.random.default_rng(seed)
    states = extreme_states(rng, robustness_cases)
    statuses = set()
    for surface in (lg.Surface.OnePhase, lg.Surface.Phase1, lg.Surface.Phase2):
        params = lg.LawParams(surface=surface, gains=lg.Gains(k_a=0.2, k_b=0.6, k_c=0.4, k_1=0.35, k_2=0.12,
                                                              k_3=0.34), zeta_des=math.pi)
        out = lg.evaluate_law_batch(states, params)
        check_outputs(out["u"], out["status"], params.limits)
        assert np.all(np.isfinite(out["u_raw"])) and np.all(np.isfinite(out["sliding"]))
        statuses |= set(np.unique(out["status"]).tolist())
    # The mix reaches the success path and the input errors alike.
    for expected in (lg.Result.Ok, lg.Result.ErrorNonFiniteInput, lg.Result.ErrorInvalidState,
                     lg.Result.ErrorRangeTooSmall):
        assert int(expected) in statuses


def test_guidance_step_survives_extreme_inputs(robustness_cases: int, seed: int) -> None:
    """The stateful step (phase and stage switching, gain re-selection at absurd states) over a stream of cases."""
    rng = np.random.default_rng(seed + 1)
    n = max(robustness_cases // 10, 1000)  # one Python call per case: a tenth of the batch count
    states = extreme_states(rng, n)
    for scheme in (lg.Scheme.OnePhase, lg.Scheme.TwoPhase):
        guidance = lg.Guidance(lg.GuidanceConfig(scheme=scheme))
        u = np.empty((n, 3))
        status = np.empty(n, dtype=np.int64)
        for i in range(n):
            if i % 97 == 0:
                guidance.reset()
            cmd = guidance.step(lg.EngagementState.from_array(states[i]))
            u[i] = cmd.u
            status[i] = int(cmd.status)
            gains = np.array([cmd.gains.k_a, cmd.gains.k_b, cmd.gains.k_c, cmd.gains.k_1, cmd.gains.k_2,
                              cmd.gains.k_3])
            assert np.all(np.isfinite(gains)), f"non-finite gains in force at case {i}"
        check_outputs(u, status, guidance.config.limits)
        assert np.any(status == int(lg.Result.Ok))


def test_law_params_are_validated_with_the_field_named() -> None:
    """Issue 11, row 6: NaN limits gave Ok and a NaN command, inf limits Ok and alpha_p_dot = inf (the turn-around
    branch), negative limits an inverted clamp. Now evaluate_law and evaluate_law_batch refuse such params with a
    ConfigError naming the field, and the batch refuses a complex array instead of dropping its imaginary part."""
    good = lg.LawParams(gains=lg.Gains(k_a=0.015, k_b=0.045, k_c=0.03, k_1=0.0914, k_2=0.1297, k_3=0.0169))
    state = lg.EngagementState(r_xy=30.0, r_z=-20.0, psi=0.3, v_p=0.05, alpha_p=3.0, gamma=0.1, v_t=3.0)
    assert lg.evaluate_law(state, good).status == lg.Result.Ok
    states = np.tile([30.0, -20.0, 0.3, 0.05, 3.0, 0.1, 3.0, 0.0, 0.0, 0.0, 0.0], (4, 1))
    for field, value in [("limits.v_p_dot_max", math.nan), ("limits.alpha_p_dot_max", math.inf),
                         ("limits.gamma_dot_max", -0.5), ("limits.v_p_min", -1.0), ("limits.cos_gamma_min", 2.0),
                         ("gains.k_1", math.nan), ("theta_des", 0.0), ("zeta_des", math.inf), ("n", 4),
                         ("guards.rcond_min", math.nan)]:
        params = lg.LawParams(gains=good.gains)
        owner, _, name = field.rpartition(".")
        target = getattr(params, owner) if owner else params
        setattr(target, name, value)
        if owner:
            setattr(params, owner, target)
        check = lg.validate_law_params(params)
        assert (check.code, check.field) == (lg.Result.ErrorInvalidConfig, field), (field, check)
        for call in (lambda: lg.evaluate_law(state, params), lambda: lg.evaluate_law_batch(states, params)):
            with pytest.raises(lg.ConfigError) as info:
                call()
            assert info.value.field == field and field in str(info.value)
    with pytest.raises(TypeError, match="real numbers"):
        lg.evaluate_law_batch(states.astype(complex), good)
    with pytest.raises(TypeError, match="real numbers"):
        lg.evaluate_law_batch(np.full((2, 11), "x", dtype=object), good)
    assert np.all(lg.evaluate_law_batch(states.astype(np.float32), good)["status"] == int(lg.Result.Ok))
