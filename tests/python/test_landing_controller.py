"""The landing controller from Python (landguide.LandingController, the core's): a landing flown by a follower that
lags its velocity setpoint reports each transition with its reason, its touchdown summary has the fields of
`landguide simulate --json`, the bridge's options become its config field by field, and bad configs and inputs are
refused by name. The C++ side (every state, no allocation) is tests/cpp/test_landing_controller.cpp's."""

from __future__ import annotations

import math

import numpy as np
import pytest

import landguide as lg
from landguide.bridge.options import FlyOptions

S = lg.LandingState
R = lg.LandingReason


Transitions = list[tuple[float, lg.LandingTransition]]


def fly(config: lg.LandingConfig, deck_speed_mps: float = 3.0, t_max_s: float = 200.0, tau_s: float = 0.4,
        frozen: bool = False, bias_ne_m: tuple[float, float] = (0.0, 0.0),
        camera_until_m: float | None = None) -> tuple[lg.LandingController, Transitions]:
    """A landing on a deck running North at deck_speed_mps from (20, 0), the UAV 15 m up at the origin, flown by a
    first-order velocity follower (the acceleration fed forward; frozen: a UAV that does not move), fixes at 5 Hz
    (off by bias_ne_m: the receivers' error); with camera_until_m, relative fixes at 30 Hz (exact) until the UAV
    first comes within that range of the deck (3-D)."""
    lc = lg.LandingController(config)
    pos, vel = np.array([0.0, 0.0, -15.0]), np.zeros(3)
    dt = 1.0 / 60.0
    lc.add_fix(0.0, 20.0 + bias_ne_m[0], bias_ne_m[1], (deck_speed_mps, 0.0), 0.0)
    lc.engage(lg.UavMeasurement(t_s=0.0, pos_ned=pos, vel_ned=vel))
    transitions: Transitions = []
    camera = camera_until_m is not None
    for k in range(1, int(t_max_s / dt)):
        t = k * dt
        deck = np.array([20.0 + deck_speed_mps * t, 0.0, 0.0])
        if k % 12 == 0:
            lc.add_fix(t, deck[0] + bias_ne_m[0], deck[1] + bias_ne_m[1], (deck_speed_mps, 0.0), 0.0)
        if camera and camera_until_m is not None and np.linalg.norm(deck - pos) < camera_until_m:
            camera = False
        if camera and k % 2 == 0:
            lc.add_fix(t, deck[0], deck[1], None, None, 0.0, True, 0.01)
        out = lc.step(lg.UavMeasurement(t_s=t, pos_ned=pos, vel_ned=vel))
        transitions += [(t, tr) for tr in out.transitions]
        if out.state in (S.Done, S.Aborted):
            break
        assert out.kind != lg.SetpointKind.None_ and np.all(np.isfinite(out.vel_ned))
        vel_sp, acc_sp = (0.5 * (out.pos_ned - pos), np.zeros(3)) if out.kind == lg.SetpointKind.Brake else \
            (out.vel_ned, out.acc_ned)
        acc = acc_sp + (vel_sp - vel) / tau_s
        if not frozen:
            pos, vel = pos + vel * dt + 0.5 * acc * dt * dt, vel + acc * dt
    return lc, transitions


def test_a_landing_reports_each_transition_with_its_reason_and_the_simulator_s_summary() -> None:
    lc, transitions = fly(lg.LandingConfig(guidance=lg.GuidanceConfig(theta_des=math.pi / 4, zeta_des=math.pi / 2)))
    assert [(tr.state, tr.reason) for _, tr in transitions] == [
        (S.FinalApproach, R.FinalApproachRange), (S.Finish, R.TouchdownBox), (S.Done, R.Contact)]
    assert transitions[0][1].text.startswith("final approach from ")
    summary = lc.summary.as_dict()
    sim_fields = {"r_xy_m", "r_z_m", "r_xy_dot_mps", "r_z_dot_mps", "relative_speed_mps", "v_p_mps", "v_t_mps",
                  "zeta_error_rad", "theta_rad", "theta_error_rad", "alpha_error_rad", "gamma_rad", "v_p_max_mps",
                  "v_p_dot_abs_max_mps2", "alpha_p_dot_abs_max_rads", "gamma_dot_abs_max_rads",
                  "phase_switch_time_s", "stage_switch_times_s"}
    assert sim_fields <= set(summary)
    assert summary["relative_speed_mps"] < 0.3
    assert abs(summary["zeta_error_rad"]) < math.radians(5) and abs(summary["theta_error_rad"]) < math.radians(5)
    assert summary["phase_switch_time_s"] is not None and "zeta_error_at_1m_rad" in summary
    assert lc.go_arounds == 0 and lc.estimator.initialized


GNSS_BIAS_NE_M = (1.2, -0.9)  # the deck's fixes against the UAV's frame: 1.5 m


def test_a_relative_fix_lost_beyond_the_blind_range_goes_around_within_it_is_flown_on() -> None:
    """Issue 24: the deck's fixes 1.5 m off, a camera's relative fixes from the start. Lost 3 m from the deck (in
    the final approach, beyond relative_blind_m 1 m): a go-around named RelativeFixLost, 1 s after the last one.
    Lost at 0.8 m (the camera's minimum range): flown on to the deck, which the estimated bias still puts right:
    the UAV comes down within 10 cm of the deck's centre (the absolute fixes alone would put it 1.5 m off)."""
    config = lg.LandingConfig(guidance=lg.GuidanceConfig(theta_des=math.pi / 4, zeta_des=math.pi / 2),
                              estimator=lg.TargetEstimatorConfig(bias_sigma_m=2.0), retries=0)
    lc, transitions = fly(config, bias_ne_m=GNSS_BIAS_NE_M, camera_until_m=3.0)
    seen = [(tr.state, tr.reason) for _, tr in transitions]
    assert seen[:2] == [(S.FinalApproach, R.FinalApproachRange), (S.GoAround, R.RelativeFixLost)], seen
    assert "no relative fix for 1.0" in transitions[1][1].text
    lc, transitions = fly(config, bias_ne_m=GNSS_BIAS_NE_M, camera_until_m=0.8)
    seen = [(tr.state, tr.reason) for _, tr in transitions]
    assert seen == [(S.FinalApproach, R.FinalApproachRange), (S.Finish, R.TouchdownBox), (S.Done, R.Contact)], seen
    t_done = transitions[-1][0]
    deck = lc.estimator.at(t_done)
    assert math.hypot(deck.bias_north_m - GNSS_BIAS_NE_M[0], deck.bias_east_m - GNSS_BIAS_NE_M[1]) < 0.1, deck
    assert math.hypot(deck.north_m - (20.0 + 3.0 * t_done), deck.east_m) < 0.1, deck


def test_go_around_retry_and_give_up_are_told_apart() -> None:
    config = lg.LandingConfig(go_around_height_m=25.0, retries=1)  # low and wide from the start
    lc, transitions = fly(config)
    seen = [(tr.state, tr.reason) for _, tr in transitions]
    assert seen == [(S.GoAround, R.LowAndWide), (S.FinalApproach, R.Retry), (S.GoAround, R.LowAndWide),
                    (S.Aborted, R.RetriesUsedUp)]
    assert lc.go_arounds == 2 and "retries used up" in transitions[-1][1].text


def test_the_bridge_options_become_the_controller_s_config_field_by_field() -> None:
    landing = lg.LandingConfig(go_around_angle_rad=math.radians(12.0), retries=3, final_approach_m=3.5,
                               touchdown_r_xy_m=0.25,
                               guidance=lg.GuidanceConfig(theta_des=0.5, zeta_des=1.0, r_switch_m=9.0))
    o = FlyOptions(rate_hz=50.0, landing=landing)
    c = lg.LandingController(o.landing_config()).config
    assert c.go_around_angle_rad == pytest.approx(math.radians(12.0))
    assert (c.retries, c.final_approach_m, c.control_period_s) == (3, 3.5, 1 / 50)
    assert o.landing.control_period_s == lg.LandingConfig().control_period_s  # the options' own left as given
    # the sub-configs' angles, switch range and box are the controller's own
    assert c.final_approach.theta_des == c.go_around.theta_des == 0.5
    assert c.final_approach.zeta_des == c.go_around.zeta_des == c.xi.zeta_des == 1.0
    assert c.xi.r_switch_m == 9.0 and c.final_approach.touchdown_r_xy_m == 0.25
    o = FlyOptions(landing=lg.LandingConfig(retry_on_line=False, retry_speed_mps=0.7))
    o.landing.go_around.reach_share, o.landing.go_around.min_back_m = 0.5, 3.0
    c = lg.LandingController(o.landing_config()).config
    assert (c.retry_on_line, c.retry_speed_mps, c.go_around.reach_share, c.go_around.min_back_m) == (
        False, 0.7, 0.5, 3.0)
    o = FlyOptions()
    o.landing.go_around.min_back_m = 7.0
    with pytest.raises(ValueError, match="landing.go_around.min_back_m"):
        o.check()  # beyond go_around.back_m


def test_bad_configs_and_inputs_are_refused_by_name() -> None:
    config = lg.LandingConfig()
    config.final_approach.shape = 0.5
    with pytest.raises(lg.ConfigError) as err:
        lg.LandingController(config)
    assert err.value.field == "final_approach.shape" and "final_approach.shape" in str(err.value)
    with pytest.raises(lg.ConfigError) as err:
        lg.LandingController(lg.LandingConfig(reseed_storm=1000))
    assert err.value.field == "reseed_storm"
    with pytest.raises(TypeError, match="bogus_m"):
        lg.LandingConfig(bogus_m=1.0)
    with pytest.raises(ValueError, match="landing.reseed_storm"):
        FlyOptions(landing=lg.LandingConfig(reseed_storm=65)).check()
    lc = lg.LandingController()
    with pytest.raises(RuntimeError, match="engage"):  # no fix of the vehicle yet
        lc.engage(lg.UavMeasurement(t_s=0.0, pos_ned=np.zeros(3), vel_ned=np.zeros(3)))
    lc.add_fix(0.0, 10.0, 0.0)
    lc.engage(lg.UavMeasurement(t_s=0.0, pos_ned=np.zeros(3), vel_ned=np.zeros(3)))
    with pytest.raises(ValueError, match="pos_ned must be finite"):
        lc.step(lg.UavMeasurement(t_s=0.1, pos_ned=np.array([math.nan, 0, 0]), vel_ned=np.zeros(3)))
    with pytest.raises(ValueError, match="reach"):
        lc.set_reach(0.0, 1.0)


def test_a_uav_that_does_not_follow_is_a_runaway_the_controller_names() -> None:
    """A re-seed storm (when asked for: reseed_storm) and a range grown range_growth_m past its least: Aborted, with
    the reason. (The follower here never moves.)"""
    lc, transitions = fly(lg.LandingConfig(reseed_storm=3, reseed_storm_s=10.0), frozen=True)
    assert transitions[-1][1].reason == R.ReseedStorm and "3 re-seeds within 10 s" in transitions[-1][1].text
    lc, transitions = fly(lg.LandingConfig(range_growth_m=10.0), deck_speed_mps=3.0, frozen=True)
    assert transitions[-1][1].reason == R.RangeGrowth and "the range grew" in transitions[-1][1].text


def test_the_setpoint_envelope_is_the_controller_s_a_setpoint_beyond_it_is_braked_not_offered() -> None:
    """What the bridge sends is within the envelope (max_speed_mps, max_vertical_mps, max_accel_mps2, finite): the
    controller's offer refuses the rest with its reason, brakes instead, and aborts after refuse_timeout_s."""
    lc, transitions = fly(lg.LandingConfig(max_speed_mps=0.5), t_max_s=5.0, frozen=True)
    assert transitions[-1][1].reason == R.SetpointRefused and "HorizontalSpeed" in transitions[-1][1].text
    lc = lg.LandingController(lg.LandingConfig(max_accel_mps2=1e-3))
    lc.add_fix(0.0, 20.0, 0.0, (3.0, 0.0), 0.0)
    lc.engage(lg.UavMeasurement(t_s=0.0, pos_ned=np.array([0.0, 0.0, -15.0]), vel_ned=np.zeros(3)))
    out = lc.step(lg.UavMeasurement(t_s=1 / 60, pos_ned=np.array([0.0, 0.0, -15.0]), vel_ned=np.zeros(3)))
    assert out.kind == lg.SetpointKind.Brake and out.refusal == lg.Refusal.Acceleration
    assert out.events & int(lg.LandingEvent.Refused) and np.all(out.vel_ned == 0)


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf], ids=["nan", "inf", "-inf"])
@pytest.mark.parametrize("field", ["t_s", "pos_ned", "vel_ned", "age_s"])
def test_a_non_finite_measurement_is_a_value_error_naming_the_field(field: str, bad: float) -> None:
    """Issue 23, row 7: engage, resume and step refuse a measurement with a field not finite (the core's
    ErrorNonFiniteInput, non_finite_field naming it) with a ValueError that names the field; nothing is changed
    (resume took a NaN position and seeded the approach from it)."""
    good = dict(t_s=0.5, pos_ned=np.zeros(3), vel_ned=np.zeros(3), age_s=0.0)
    value = np.array([0.0, bad, 0.0]) if field in ("pos_ned", "vel_ned") else bad
    measurement = lg.UavMeasurement(**dict(good, **{field: value}))
    lc = lg.LandingController()
    lc.add_fix(0.0, 10.0, 0.0)
    with pytest.raises(ValueError, match=f"^engage: {field} must be finite, got .*{bad}"):
        lc.engage(measurement)
    assert lc.state == S.Idle
    lc.engage(lg.UavMeasurement(**dict(good, t_s=0.0)))
    for call in (lc.step, lc.resume):
        with pytest.raises(ValueError, match=f"^{call.__name__}: {field} must be finite, got .*{bad}"):
            call(measurement)
        assert lc.state == S.Approach and lc.reason == R.Engaged
    assert lc.step(lg.UavMeasurement(**good)).kind == lg.SetpointKind.Velocity
    assert lg.non_finite_field(measurement) == field and lg.non_finite_field(lg.UavMeasurement(**good)) is None
