"""Phase 1's xi (the core's XiPredictor, which the bridge flies): the bearing the touchdown will need when phase 2
begins. On a circle it is exactly the heading at the predicted switch plus zeta_des; on a weaving vehicle it swings
more the longer it predicts (what we get); before it has a second of headings, the heading now; smoothed over
tau_s."""

from __future__ import annotations

import math

import numpy as np
import pytest

import landguide as lg


def test_on_a_circle_xi_is_the_heading_at_the_predicted_switch() -> None:
    zeta, r_switch, turn = 1.2, 7.5, 0.12
    xi = lg.XiPredictor(lg.XiPredictorConfig(zeta_des=zeta, r_switch_m=r_switch, tau_s=1e-6))  # unsmoothed
    dt, alpha0, closing = 1.0 / 60.0, 0.3, 2.5
    for k in range(1, 600):
        t = k * dt
        r_xy = 60.0 - closing * t
        got = xi.update(t, lg.wrap_angle(alpha0 + turn * t), r_xy, -closing, dt)
        if t >= 1.2:  # a second of headings: the line is fitted
            t_go = (r_xy - r_switch) / closing
            assert abs(lg.wrap_angle(got - (alpha0 + turn * (t + t_go) + zeta))) < 1e-9, t
    assert 36 <= xi.samples <= 41  # 8 s of headings, one per 0.2 s or a cycle more


def test_before_a_second_of_headings_xi_is_the_heading_now() -> None:
    xi = lg.XiPredictor(lg.XiPredictorConfig(zeta_des=-0.5, tau_s=1e-6))
    for k in range(1, 50):
        t = k / 60.0
        assert abs(xi.update(t, 0.2 + 0.3 * t, 40.0, -3.0, 1 / 60) - (0.2 + 0.3 * t - 0.5)) < 1e-12


@pytest.mark.parametrize("r_xy_m, worst_deg", [(9.5, 35.0), (20.0, 71.4), (50.0, 175.2)])
def test_on_a_weaving_vehicle_xi_swings_more_the_longer_it_predicts(r_xy_m: float, worst_deg: float) -> None:
    """What we get on the paper's sinusoid (alpha_t = 0.7 + (A / w) (1 - cos w t), A = pi/6 rad/s, w = pi/4 rad/s:
    the heading swings 38 deg each way about its mean): the line fitted over the 8 s window (one period of the weave)
    has a slope, which the prediction carries t_go ahead. At 1 s from the phase switch xi swings 35 deg about the
    mean heading, less than the heading itself; at 6 s, 71 deg; at 21 s, 175 deg, far more. So on a weaving vehicle
    xi is not the mean heading; the module's text said so and was wrong (issue 12's note)."""
    amplitude, omega = math.pi / 6, math.pi / 4
    mean = 0.7 + amplitude / omega
    xi = lg.XiPredictor(lg.XiPredictorConfig(zeta_des=0.0))
    worst = heading_swing = 0.0
    for k in range(1, 60 * 60):
        t = k / 60.0
        alpha = 0.7 + amplitude / omega * (1 - math.cos(omega * t))
        got = xi.update(t, lg.wrap_angle(alpha), r_xy_m, -2.0, 1 / 60)
        if t > 20.0:
            worst = max(worst, abs(lg.wrap_angle(got - mean)))
            heading_swing = max(heading_swing, abs(lg.wrap_angle(alpha - mean)))
    assert abs(math.degrees(heading_swing) - 38.2) < 0.1
    assert abs(math.degrees(worst) - worst_deg) < 0.5, math.degrees(worst)


def test_xi_is_smoothed_over_tau() -> None:
    xi = lg.XiPredictor(lg.XiPredictorConfig(tau_s=1.0))
    assert xi.update(0.0, 0.0, 40.0, -3.0, 0.02) == 0.0
    got = xi.update(0.02, 1.0, 40.0, -3.0, 0.02)  # the heading jumps by 1 rad: xi moves dt / tau of the way
    assert abs(got - 0.02) < 1e-12
    assert xi.has_xi and xi.xi_rad == got
    xi.reset()
    assert not xi.has_xi and xi.samples == 0


def test_bad_input_is_refused_naming_the_field() -> None:
    with pytest.raises(lg.ConfigError) as info:
        lg.XiPredictor(lg.XiPredictorConfig(window_s=0.0))
    assert info.value.field == "window_s"
    check = lg.validate_xi_predictor_config(lg.XiPredictorConfig(tau_s=-1.0))
    assert (check.code, check.field) == (lg.Result.ErrorInvalidConfig, "tau_s")
    xi = lg.XiPredictor()
    xi.update(0.0, 0.1, 40.0, -3.0, 0.02)
    with pytest.raises(ValueError, match="non-finite"):
        xi.update(0.02, math.nan, 40.0, -3.0, 0.02)
    assert xi.xi_rad == pytest.approx(0.1) and xi.samples == 1  # nothing changed
    assert np.isfinite(xi.update(0.04, 0.1, 40.0, -3.0, 0.02))


def test_the_bridge_names_the_landings_field() -> None:
    from landguide.bridge.options import FlyOptions
    options = FlyOptions()
    options.landing.xi.window_s = 120.0
    with pytest.raises(ValueError, match=r"^landing\.xi\.window_s: "):
        options.check()
    options.landing.xi.window_s = 100.0
    options.check()
