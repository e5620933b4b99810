"""The C++ core against the independent numpy reference (landguide.reference) at random states.

Tolerance: normwise relative error below 1e-9, i.e. max_i |core_i - ref_i| <= 1e-9 * max(1, max_i |ref_i|)
per vector (the law's outputs are O(1) or larger in SI units, so the floor of 1 matters only for tiny vectors).
The reference has no defaults of its own: every constant is passed from the core's config.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import landguide as lg
from landguide import reference as ref

RTOL = 1e-9
SURFACES = {"one_phase": lg.Surface.OnePhase, "phase1": lg.Surface.Phase1, "phase2": lg.Surface.Phase2}


def limits_dict(limits: lg.Limits) -> dict[str, float]:
    return {name: getattr(limits, name) for name in ref.LIMIT_FIELDS}


def gains_dict(gains: lg.Gains) -> dict[str, float]:
    return {name: getattr(gains, name) for name in ref.GAIN_FIELDS}


def random_states(rng: np.random.Generator, n: int) -> np.ndarray:
    """(n, 11) states over the envelope of a landing: ranges to 200 m, speeds to 15 m/s, all headings."""
    cols = {
        "r_xy": rng.uniform(0.05, 200.0, n),
        "r_z": rng.uniform(-200.0, 10.0, n),
        "psi": rng.uniform(-math.pi, math.pi, n),
        "v_p": rng.uniform(0.01, 15.0, n),
        "alpha_p": rng.uniform(-math.pi, math.pi, n),
        "gamma": rng.uniform(-1.5, 1.5, n),
        "v_t": rng.uniform(0.0, 10.0, n),
        "alpha_t": rng.uniform(-math.pi, math.pi, n),
        "v_t_dot": rng.uniform(-3.0, 3.0, n),
        "alpha_t_dot": rng.uniform(-0.8, 0.8, n),
        "alpha_t_ddot": rng.uniform(-0.8, 0.8, n),
    }
    return np.column_stack([cols[name] for name in lg.STATE_FIELDS])


def as_state_dict(states: np.ndarray) -> dict[str, np.ndarray]:
    return {name: states[:, j] for j, name in enumerate(lg.STATE_FIELDS)}


def assert_normwise_close(core: np.ndarray, expected: np.ndarray, what: str) -> None:
    core = core.reshape(core.shape[0], -1)
    expected = expected.reshape(expected.shape[0], -1)
    assert np.all(np.isfinite(core)), f"{what}: core gave a non-finite value"
    scale = np.maximum(1.0, np.max(np.abs(expected), axis=1))
    err = np.max(np.abs(core - expected), axis=1) / scale
    worst = int(np.argmax(err))
    assert err[worst] < RTOL, f"{what}: normwise relative error {err[worst]:.3e} at row {worst}"


@pytest.mark.parametrize("surface", list(SURFACES))
def test_law_matches_reference_at_random_states(surface: str, parity_cases: int, seed: int) -> None:
    rng = np.random.default_rng([seed, list(SURFACES).index(surface)])
    states = random_states(rng, parity_cases)
    # Wrap boundaries: psi - alpha_t - zeta_des within 1e-9 of +-pi makes S3 jump by 2 pi k_c; both
    # implementations are right, so keep away from that measure-zero set.
    zeta_des, xi = 0.7, -0.4
    err = states[:, 2] - (states[:, 7] + zeta_des) if surface != "phase1" else states[:, 2] - xi
    keep = np.abs(np.abs(np.angle(np.exp(1j * err))) - math.pi) > 1e-6
    states = states[keep]
    for k_a, (n, m) in [(0.05, (3, 5)), (0.4, (1, 3)), (1.3, (5, 7))]:
        gains = lg.Gains(k_a=k_a, k_b=2.5 * k_a, k_c=1.7 * k_a, k_1=0.3, k_2=0.2, k_3=0.15)
        params = lg.LawParams(surface=SURFACES[surface], gains=gains, theta_des=0.6, zeta_des=zeta_des, xi=xi,
                              n=n, m=m, limits=lg.Limits())
        core = lg.evaluate_law_batch(states, params)
        expected = ref.law(as_state_dict(states), gains_dict(gains), surface, params.theta_des, zeta_des, xi, n, m,
                           limits_dict(params.limits))
        assert np.all(core["status"] == int(lg.Result.Ok))
        kin = np.column_stack([expected[key] for key in ("r_xy_dot", "r_z_dot", "psi_dot", "theta", "r")])
        assert_normwise_close(core["kinematics"], kin, "kinematics")
        assert_normwise_close(core["sliding"], expected["sliding"], "S")
        assert_normwise_close(core["u_raw"], expected["u_raw"], "A^-1 B")
        assert_normwise_close(core["u"], expected["u"], "U after Algorithm 1")
        # Flags can differ only where a clamp is within rounding of its bound.
        differs = core["flags"] != expected["flags"]
        assert np.count_nonzero(differs) <= 0.0001 * len(states) + 1


def test_matrices_match_reference_per_call(seed: int) -> None:
    rng = np.random.default_rng(seed + 7)
    states = random_states(rng, 300)
    gains = lg.Gains(k_a=0.2, k_b=0.6, k_c=0.4, k_1=0.35, k_2=0.12, k_3=0.34)
    for surface, enum in SURFACES.items():
        params = lg.LawParams(surface=enum, gains=gains, theta_des=math.pi / 4, zeta_des=math.pi / 2, xi=0.0)
        a_ref, b_ref = ref.matrices(as_state_dict(states), gains_dict(gains), surface, params.theta_des,
                                    params.zeta_des, params.xi, params.n, params.m)
        for i in range(len(states)):
            a, b = lg.matrices(lg.EngagementState.from_array(states[i]), params)
            assert np.max(np.abs(a - a_ref[i])) <= RTOL * max(1.0, np.max(np.abs(a_ref[i])))
            assert np.max(np.abs(b - b_ref[i])) <= RTOL * max(1.0, np.max(np.abs(b_ref[i])))


def test_select_gains_matches_reference(seed: int) -> None:
    rng = np.random.default_rng(seed + 11)
    states = random_states(rng, 500)
    for i, row in enumerate(states):
        surface = list(SURFACES)[i % 3]
        factors = lg.GainFactors(c=rng.uniform(0.5, 3.0), kb_over_ka=rng.uniform(1.1, 5.0),
                                 kc_over_ka=rng.uniform(1.1, 5.0), k1_margin=rng.uniform(0.5, 2.0),
                                 k_min=rng.uniform(1e-3, 0.05))
        floor = float(rng.uniform(0.0, 5.0))
        params = lg.LawParams(surface=SURFACES[surface], theta_des=0.8, zeta_des=-2.0, xi=0.3)
        core = lg.select_gains(lg.EngagementState.from_array(row), params, factors, floor)
        expected = ref.select_gains(as_state_dict(row[None, :]), surface, 0.8, -2.0, 0.3, 3, 5, factors.c,
                                    factors.kb_over_ka, factors.kc_over_ka, factors.k1_margin, factors.k_min, floor)
        got = np.array([getattr(core, k) for k in ref.GAIN_FIELDS])
        want = np.array([float(np.squeeze(expected[k])) for k in ref.GAIN_FIELDS])
        assert np.max(np.abs(got - want)) <= RTOL * max(1.0, np.max(np.abs(want)))


def engagement_sequence(rng: np.random.Generator, steps: int) -> np.ndarray:
    """States of one engagement: r_xy shrinking from 60 m to 0.4 m with two regrowth bumps, smooth angles."""
    t = np.linspace(0.0, 1.0, steps)
    r_xy = 60.0 * np.exp(-5.0 * t) + 0.4
    r_xy += 9.0 * np.exp(-((t - 0.3) / 0.03) ** 2) + 7.0 * np.exp(-((t - 0.75) / 0.02) ** 2)
    base = random_states(rng, 1)[0]
    states = np.tile(base, (steps, 1))
    states[:, 0] = r_xy
    states[:, 1] = -0.8 * r_xy
    states[:, 2] = base[2] + 2.0 * t
    states[:, 3] = np.clip(base[3], 1.0, 8.0) + np.sin(7 * t)
    states[:, 5] = 0.3 * np.sin(3 * t)
    return states


@pytest.mark.parametrize("two_phase", [False, True])
@pytest.mark.parametrize("multistage", [False, True])
def test_guidance_matches_reference_state_machine(two_phase: bool, multistage: bool, seed: int) -> None:
    rng = np.random.default_rng([seed, int(two_phase), int(multistage)])
    g1 = lg.Gains(k_a=0.015, k_b=0.045, k_c=0.03, k_1=0.0914, k_2=0.1297, k_3=0.0169)  # Table 2, phase 1
    g2 = lg.Gains(k_a=0.2, k_b=0.6001, k_c=0.4001, k_1=0.3542, k_2=0.1231, k_3=0.2828)  # Table 2, phase 2
    config = lg.GuidanceConfig(
        scheme=lg.Scheme.TwoPhase if two_phase else lg.Scheme.OnePhase,
        tuning=lg.Tuning.MultiStage if multistage else lg.Tuning.Fixed,
        zeta_des=math.pi / 2, gains=g1, gains_phase2=g2)
    rule = config.multistage
    mirror = ref.ReferenceGuidance(
        two_phase=two_phase, multistage=multistage, theta_des=config.theta_des, zeta_des=config.zeta_des,
        xi=config.xi, r_switch=config.r_switch_m, n=config.n, m=config.m, limits=limits_dict(config.limits),
        gains=gains_dict(g1), gains_phase2=gains_dict(g2), c=rule.factors.c, kb_over_ka=rule.factors.kb_over_ka,
        kc_over_ka=rule.factors.kc_over_ka, k1_margin=rule.factors.k1_margin, k_min=rule.factors.k_min,
        stage_shrink_ratio=rule.stage_shrink_ratio, stage_regrow_m=rule.stage_regrow_m,
        r_xy_floor=rule.r_xy_floor_m, final_kb_over_ka=rule.final_kb_over_ka,
        final_kc_over_ka=rule.final_kc_over_ka)
    guidance = lg.Guidance(config)
    stages = set()
    for row in engagement_sequence(rng, 600):
        cmd = guidance.step(lg.EngagementState.from_array(row))
        want = mirror.step(dict(zip(lg.STATE_FIELDS, row)))
        assert cmd.status == lg.Result.Ok
        assert (cmd.phase, cmd.stage) == (want["phase"], want["stage"])
        assert bool(cmd.flags & int(lg.CommandFlag.PhaseSwitched)) == want["phase_switched"]
        assert bool(cmd.flags & int(lg.CommandFlag.StageSwitched)) == want["stage_switched"]
        got_gains = np.array([getattr(cmd.gains, k) for k in ref.GAIN_FIELDS])
        want_gains = np.array([want["gains"][k] for k in ref.GAIN_FIELDS])
        assert np.max(np.abs(got_gains - want_gains)) <= RTOL * np.max(np.abs(want_gains))
        assert np.max(np.abs(cmd.u - want["u"])) <= RTOL * max(1.0, np.max(np.abs(want["u"])))
        stages.add(cmd.stage)
    # The sequence exercises the switching it is meant to: several stages with multi-stage tuning.
    assert len(stages) >= (5 if multistage else 1)
