"""The Python face of the core: keyword construction with the paper's defaults, errors that name the field,
errors as values from step, the batch call, and the command line."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

import landguide as lg
from landguide import cli

PAPER_START = dict(r_xy=100.0, r_z=-100.0 * math.sqrt(3.0), psi=-math.pi / 3, v_p=5.0, alpha_p=-math.pi / 3)


def test_defaults_are_the_papers() -> None:
    limits = lg.Limits()
    assert (limits.v_p_dot_max, limits.alpha_p_dot_max, limits.gamma_dot_max) == (10.0, math.pi / 2, math.pi / 2)
    assert (limits.v_p_min, limits.cos_gamma_min) == (0.1, 0.15)
    config = lg.GuidanceConfig()
    assert (config.theta_des, config.r_switch_m, config.xi, config.n, config.m) == (math.pi / 4, 7.5, 0.0, 3, 5)
    assert (config.scheme, config.tuning) == (lg.Scheme.TwoPhase, lg.Tuning.MultiStage)
    factors = config.multistage.factors
    assert (factors.c, factors.kb_over_ka, factors.kc_over_ka) == (1.5, 3.0, 2.0)
    assert (config.multistage.stage_shrink_ratio, config.multistage.stage_regrow_m) == (0.5, 5.0)


def test_construction_is_keyword_only() -> None:
    with pytest.raises(TypeError):
        lg.EngagementState(1.0, 2.0)  # type: ignore[misc]
    with pytest.raises(TypeError):
        lg.Gains(0.1, 0.3)  # type: ignore[misc]


@pytest.mark.parametrize("kwargs, field", [
    (dict(m=4), "m"),
    (dict(n=2), "n"),
    (dict(n=3, m=9), "m"),
    (dict(theta_des=math.pi / 2), "theta_des"),
    (dict(theta_des=0.0), "theta_des"),
    (dict(zeta_des=math.nan), "zeta_des"),
    (dict(r_switch_m=-1.0), "r_switch_m"),
    (dict(limits=lg.Limits(v_p_dot_max=math.inf)), "limits.v_p_dot_max"),
    (dict(limits=lg.Limits(cos_gamma_min=1.0)), "limits.cos_gamma_min"),
    (dict(guards=lg.SingularityGuards(v_p_min_mps=0.5)), "guards.v_p_min_mps"),
    (dict(multistage=lg.MultiStageRule(factors=lg.GainFactors(c=0.0))), "multistage.factors.c"),
    (dict(multistage=lg.MultiStageRule(factors=lg.GainFactors(kb_over_ka=1.0))), "multistage.factors.kb_over_ka"),
    (dict(multistage=lg.MultiStageRule(stage_shrink_ratio=1.0)), "multistage.stage_shrink_ratio"),
    (dict(multistage=lg.MultiStageRule(r_xy_floor_m=-1.0)), "multistage.r_xy_floor_m"),
    (dict(tuning=lg.Tuning.Fixed), "gains.k_a"),
    (dict(tuning=lg.Tuning.Fixed, gains=lg.Gains(k_a=0.1, k_b=0.05, k_c=0.2, k_1=1, k_2=1, k_3=1)), "gains.k_b"),
    (dict(tuning=lg.Tuning.Fixed, gains=lg.Gains(k_a=0.1, k_b=0.3, k_c=0.2, k_1=1, k_2=1, k_3=1)),
     "gains_phase2.k_a"),
])
def test_invalid_config_raises_config_error_naming_the_field(kwargs: dict, field: str) -> None:
    config = lg.GuidanceConfig(**kwargs)
    with pytest.raises(lg.ConfigError) as info:
        lg.Guidance(config)
    assert isinstance(info.value, ValueError)
    assert info.value.code == int(lg.Result.ErrorInvalidConfig)
    assert info.value.field == field
    assert field in str(info.value)
    check = lg.validate_config(config)
    assert (check.code, check.field) == (lg.Result.ErrorInvalidConfig, field)


def test_errors_are_values_from_step() -> None:
    guidance = lg.Guidance()
    good = guidance.step(lg.EngagementState(**PAPER_START))
    assert good.ok and good.stage == 1 and good.phase == 1
    for bad, status in [(dict(PAPER_START, v_p=math.nan), lg.Result.ErrorNonFiniteInput),
                        (dict(PAPER_START, r_xy=-1.0), lg.Result.ErrorInvalidState),
                        (dict(PAPER_START, r_xy=1e-9), lg.Result.ErrorRangeTooSmall),
                        (dict(PAPER_START, v_p=0.0), lg.Result.ErrorSpeedTooSmall),
                        (dict(PAPER_START, gamma=math.pi / 2), lg.Result.ErrorFlightPathVertical),
                        (dict(PAPER_START, v_p=1e300), lg.Result.ErrorIllConditioned)]:
        cmd = guidance.step(lg.EngagementState(**bad))
        assert cmd.status == status, bad
        assert not cmd.ok
        assert (cmd.v_p_dot, cmd.alpha_p_dot, cmd.gamma_dot) == (0.0, 0.0, 0.0)
        assert (cmd.phase, cmd.stage) == (good.phase, good.stage)
        assert lg.result_message(cmd.status)


def _command_fields(cmd: lg.Command) -> tuple:
    k = cmd.kinematics
    return (cmd.v_p_dot, cmd.alpha_p_dot, cmd.gamma_dot, *cmd.u_raw, *cmd.sliding, k.r_xy_dot, k.r_z_dot, k.psi_dot,
            k.theta, k.r, cmd.phase, cmd.stage, repr(cmd.gains), cmd.status, cmd.flags)


def test_step_into_out_writes_every_field_and_returns_it() -> None:
    """step(state, out) is step(state) written into the caller's Command: the same object back, every field
    overwritten (an error after a good step leaves nothing of the good command), no aliasing between calls."""
    by_value, into = lg.Guidance(), lg.Guidance()
    out = lg.Command()
    assert (out.stage, out.v_p_dot, out.status) == (0, 0.0, lg.Result.Ok)  # a fresh buffer: stage 0, no step yet
    states = [PAPER_START, dict(PAPER_START, r_xy=60.0), dict(PAPER_START, v_p=math.nan),
              dict(PAPER_START, r_xy=8.0, r_z=-8.0), dict(PAPER_START, gamma=math.pi / 2)]
    for fields in states:
        state = lg.EngagementState(**fields)
        want = by_value.step(state)
        got = into.step(state, out)
        assert got is out
        assert _command_fields(out) == _command_fields(want), fields
    assert into.step(lg.EngagementState(**PAPER_START), out=out) is out
    with pytest.raises(TypeError):
        into.step(lg.EngagementState(**PAPER_START), 3.0)
    with pytest.raises(TypeError):
        into.step(lg.EngagementState(**PAPER_START), None)


def test_result_codes_are_stable() -> None:
    assert {r.name: int(r) for r in lg.Result.__members__.values()} == {
        "Ok": 0, "ErrorNonFiniteInput": -1, "ErrorInvalidState": -2, "ErrorRangeTooSmall": -3,
        "ErrorSpeedTooSmall": -4, "ErrorFlightPathVertical": -5, "ErrorIllConditioned": -6,
        "ErrorNonFiniteCommand": -7, "ErrorInvalidConfig": -10, "ErrorNoMeasurement": -11,
        "ErrorStaleEstimate": -12}
    messages = [lg.result_message(r) for r in lg.Result.__members__.values()]
    assert len(set(messages)) == len(messages)


def test_state_array_round_trip_and_repr() -> None:
    state = lg.EngagementState(**PAPER_START, v_t=3.0, alpha_t_dot=0.1)
    values = state.to_array()
    assert values.shape == (11,) and values[lg.STATE_FIELDS.index("v_t")] == 3.0
    assert repr(lg.EngagementState.from_array(values)) == repr(state)
    assert "alpha_t_dot=0.1," in repr(state)  # Python's shortest repr of each float, which reads back exactly
    assert eval(repr(state), {"EngagementState": lg.EngagementState}).to_array().tolist() == values.tolist()
    with pytest.raises(ValueError):
        lg.EngagementState.from_array(np.zeros(10))


def test_batch_matches_single_calls_and_checks_its_shape() -> None:
    rng = np.random.default_rng(3)
    states = np.column_stack([rng.uniform(1, 50, 64), rng.uniform(-50, 0, 64), rng.uniform(-3, 3, 64),
                              rng.uniform(1, 8, 64), rng.uniform(-3, 3, 64), rng.uniform(-0.5, 0.5, 64),
                              rng.uniform(0, 4, 64), rng.uniform(-3, 3, 64), np.zeros(64), np.zeros(64),
                              np.zeros(64)])
    params = lg.LawParams(surface=lg.Surface.Phase2, gains=lg.Gains(k_a=0.2, k_b=0.6, k_c=0.4, k_1=0.35, k_2=0.12,
                                                                    k_3=0.34), zeta_des=math.pi / 2)
    out = lg.evaluate_law_batch(states, params)
    for i in range(len(states)):
        single = lg.evaluate_law(lg.EngagementState.from_array(states[i]), params)
        assert np.array_equal(single.u, out["u"][i])
        assert int(single.status) == out["status"][i]
    with pytest.raises(ValueError, match="shape"):
        lg.evaluate_law_batch(np.zeros((4, 10)), params)


def test_integrate_rates_holds_the_guards_within_the_period() -> None:
    limits = lg.Limits()
    slow = lg.integrate_rates(lg.VelocitySetpoint(v_p=0.15, alpha_p=3.1, gamma=0.0), np.array([-10.0, 1.0, 0.0]),
                              0.1, limits)
    assert slow.v_p == limits.v_p_min  # does not fall through M1 by integration
    assert slow.alpha_p == pytest.approx(lg.wrap_angle(3.2))
    steep = lg.integrate_rates(lg.VelocitySetpoint(v_p=2.0, gamma=1.4), np.array([0.0, 0.0, 1.0]), 0.5, limits)
    assert steep.gamma == pytest.approx(math.acos(limits.cos_gamma_min))
    v = lg.velocity_ned(lg.VelocitySetpoint(v_p=2.0, alpha_p=math.pi / 2, gamma=math.pi / 6))
    assert v == pytest.approx([0.0, 2.0 * math.cos(math.pi / 6), -1.0], abs=1e-15)


def test_integrate_rates_refuses_what_it_cannot_integrate() -> None:
    """Issue 11, row 14: a huge dt returned inf and NaN; now each bad argument is a ValueError that names it."""
    sp, u = lg.VelocitySetpoint(v_p=3.0, alpha_p=1.0), np.array([10.0, 1.0, 0.0])
    for args, field in [((sp, u, 1e308), "dt_s too large"), ((sp, u, math.inf), "dt_s"), ((sp, u, -0.1), "dt_s"),
                        ((sp, np.array([math.nan, 0.0, 0.0]), 0.1), "u must be finite"),
                        ((lg.VelocitySetpoint(v_p=math.inf), u, 0.1), "setpoint")]:
        with pytest.raises(ValueError, match=field):
            lg.integrate_rates(*args)


def test_acceleration_ned_is_the_derivative_of_velocity_ned() -> None:
    sp = lg.VelocitySetpoint(v_p=4.0, alpha_p=0.7, gamma=-0.3)
    u = np.array([0.5, -0.2, 0.1])
    h = 1e-6
    ahead = lg.VelocitySetpoint(v_p=sp.v_p + u[0] * h, alpha_p=sp.alpha_p + u[1] * h, gamma=sp.gamma + u[2] * h)
    numeric = (lg.velocity_ned(ahead) - lg.velocity_ned(sp)) / h
    assert lg.acceleration_ned(sp, u) == pytest.approx(numeric, rel=1e-5)


def test_cli_prints_the_command(capsys: pytest.CaptureFixture[str]) -> None:
    code = cli.main(["command", "--state.r_xy", "20", "--state.r_z", "-20", "--state.v_p", "5", "--state.alpha_p", str(math.pi),
                     "--state.v_t", "3", "--json"])
    assert code == 0
    out = json.loads(capsys.readouterr().out)
    assert out["status"] == "Ok" and out["phase"] == 1 and out["stage"] == 1
    expected = lg.Guidance().step(lg.EngagementState(r_xy=20, r_z=-20, v_p=5, alpha_p=math.pi, v_t=3))
    assert out["v_p_dot_mps2"] == expected.v_p_dot


def test_cli_reports_a_bad_config_by_field(capsys: pytest.CaptureFixture[str]) -> None:
    assert cli.main(["command", "--state.r_xy", "20", "--state.r_z", "-20", "--state.v_p", "5",
                     "--guidance.theta_des", "2"]) == 2
    assert "guidance.theta_des" in capsys.readouterr().err
    assert cli.main(["command", "--state.r_xy", "20", "--state.v_p", "5"]) == 2
    assert "--state.r_z" in capsys.readouterr().err
    with pytest.raises(SystemExit):  # argparse: no such key
        cli.main(["command", "--state.r_xy", "20", "--state.r_z", "-20", "--state.v_p", "5", "--state.speed", "1"])


def test_cli_reports_an_error_status(capsys: pytest.CaptureFixture[str]) -> None:
    assert cli.main(["command", "--state.r_xy", "20", "--state.r_z", "-20", "--state.v_p", "0"]) == 1
    assert "ErrorSpeedTooSmall" in capsys.readouterr().out


def test_set_xi_moves_phase_one_azimuth_and_refuses_non_finite() -> None:
    state = lg.EngagementState(r_xy=40.0, r_z=-20.0, psi=0.3, v_p=5.0, alpha_p=0.2, gamma=0.0, v_t=3.0, alpha_t=0.1)
    g = lg.Guidance(lg.GuidanceConfig())
    s3_at_zero = g.step(state).sliding[2]
    g.set_xi(0.7)
    assert g.config.xi == 0.7
    fresh = lg.Guidance(lg.GuidanceConfig(xi=0.7))
    fresh.step(state)
    assert g.step(state).sliding[2] == fresh.step(state).sliding[2] != s3_at_zero
    with pytest.raises(ValueError, match="xi_rad"):
        g.set_xi(math.nan)
    assert g.config.xi == 0.7
