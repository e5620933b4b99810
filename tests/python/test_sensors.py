"""The sensors (cpp/include/landguide/sensors.hpp) from Python, as firmware_sim and the SITL tests fly them: the GNSS
error's Gauss-Markov bias, the downward camera and the RTK moving baseline. The statistics' own checks are the C++
tests' (tests/cpp/test_sensors.cpp); these hold the Python face: the calls, None for no fix with the reason, bad
configs and inputs refused by name, the same numbers from the same seed."""

from __future__ import annotations

import math

import numpy as np
import pytest

import landguide as lg


def test_gnss_error_is_a_gauss_markov_bias_with_white_noise_on_top() -> None:
    config = lg.GnssErrorConfig(bias_sigma_m=1.5, bias_tau_s=60.0, white_sigma_m=0.2)
    g = lg.GnssError(config, seed=3)
    errors, biases = [], []
    for k in range(20000):  # every 10 s for 200,000 s: nearly independent draws of the bias
        errors.append(g.sample(10.0 * k))
        biases.append(g.bias_ned.copy())
    e, b = np.array(errors), np.array(biases)
    assert np.std(b[:, :2]) == pytest.approx(1.5, rel=0.05)
    assert np.std((e - b)[:, :2]) == pytest.approx(0.2, rel=0.05)
    assert np.all(e[:, 2] == 0.0)  # Down off by default
    lag1 = np.corrcoef(b[1:, 0], b[:-1, 0])[0, 1]
    assert lag1 == pytest.approx(math.exp(-10.0 / 60.0), abs=0.02)
    again = lg.GnssError(config, seed=3)
    assert np.array_equal(again.sample(0.0), errors[0])


def test_gnss_error_refuses_bad_config_and_time_by_name() -> None:
    with pytest.raises(lg.ConfigError) as err:
        lg.GnssError(lg.GnssErrorConfig(bias_tau_s=0.0))
    assert err.value.field == "bias_tau_s"
    with pytest.raises(ValueError, match="t_s"):
        lg.GnssError().sample(math.nan)


def test_camera_sees_the_deck_in_its_cone_at_its_rate_and_latency() -> None:
    cam = lg.Camera(lg.CameraConfig(rate_hz=25.0, latency_s=0.075), seed=1)
    rel = np.array([2.0, 1.0, 6.0])
    got = [cam.sample(0.01 * k, rel) for k in range(100)]  # 1 s at 100 Hz
    frames = [m for m in got if m is not None]
    assert len(frames) == 25
    m = frames[3]
    assert isinstance(m, lg.RelativeMeasurement)
    assert m.taken_s == pytest.approx(0.12) and m.age_s == pytest.approx(0.075)
    assert m.sigma_m == pytest.approx(cam.sigma_at(float(np.linalg.norm(rel))))
    assert np.linalg.norm(m.rel_ned_m - rel) < 6 * m.sigma_m
    # no fix, and why: out of the cone (60 deg), too near (1 m), too far (30 m), and between frames
    cases = [(np.array([10.0, 0.0, 2.0]), lg.SensorStatus.OutOfView),
             (np.array([0.2, 0.0, 0.5]), lg.SensorStatus.TooNear),
             (np.array([0.0, 0.0, 40.0]), lg.SensorStatus.TooFar)]
    for k, (vector, status) in enumerate(cases):
        assert cam.sample(10.0 + k, vector) is None
        assert cam.last_status == status
    assert cam.sample(10.0 + len(cases) + 0.001, rel) is not None
    assert cam.sample(10.0 + len(cases) + 0.002, rel) is None and cam.last_status == lg.SensorStatus.NotDue


def test_a_body_fixed_camera_tilts_with_the_uav_a_stabilised_one_does_not() -> None:
    ahead = np.array([6.0, 0.0, 5.0])  # 50 deg off nadir, North
    nose_down = lg.body_down_axis(0.0, math.radians(-15.0), 0.0)  # the bottom faces back: 65 deg off the axis
    assert lg.Camera(lg.CameraConfig()).sample(0.0, ahead, nose_down) is None
    assert lg.Camera(lg.CameraConfig()).sample(0.0, ahead) is not None  # level: 50 deg, in view
    assert lg.Camera(lg.CameraConfig(stabilised=True)).sample(0.0, ahead, nose_down) is not None
    braking = lg.body_down_axis_from_thrust(np.array([-2.0, 0.0, 0.0]))  # decelerating North: nose up
    assert braking[0] > 0.0 and lg.Camera(lg.CameraConfig()).sample(0.0, ahead, braking) is not None


def test_camera_refuses_bad_config_and_input_by_name() -> None:
    with pytest.raises(lg.ConfigError) as err:
        lg.Camera(lg.CameraConfig(min_range_m=5.0, max_range_m=2.0))
    assert err.value.field == "min_range_m"
    with pytest.raises(lg.ConfigError) as err:
        lg.Camera(lg.CameraConfig(fov_half_angle_rad=2.0))
    assert err.value.field == "fov_half_angle_rad"
    cam = lg.Camera()
    with pytest.raises(ValueError, match="rel_ned_m"):
        cam.sample(0.0, np.array([math.nan, 0.0, 1.0]))
    with pytest.raises(ValueError, match="body_down_ned"):
        cam.sample(0.0, np.array([0.0, 0.0, 5.0]), np.zeros(3))
    with pytest.raises(ValueError, match="t_s"):
        cam.sample(math.inf, np.array([0.0, 0.0, 5.0]))


def test_rtk_baseline_at_any_attitude_with_cm_noise_and_fix_losses() -> None:
    rtk = lg.RtkBaseline(lg.RtkBaselineConfig(rate_hz=10.0, latency_s=0.05, sigma_m=0.01), seed=2)
    rel = np.array([-30.0, 4.0, 20.0])  # far outside any camera's view
    got = [rtk.sample(0.1 * k, rel) for k in range(2000)]
    assert all(m is not None for m in got)
    errors = np.array([m.rel_ned_m - rel for m in got if m is not None])
    assert np.std(errors[:, :2]) == pytest.approx(0.01, rel=0.1)
    assert got[5].age_s == pytest.approx(0.05)
    lossy = lg.RtkBaseline(lg.RtkBaselineConfig(loss_rate_per_s=0.2, loss_mean_s=1.0), seed=5)
    statuses = []
    for k in range(20000):
        lossy.sample(0.2 * k, rel)
        statuses.append(lossy.last_status)
    lost = statuses.count(lg.SensorStatus.FixLost) / len(statuses)
    assert 0.1 < lost < 0.3  # 0.2 / 1.2 of the time, and a little for the epochs' grid
    assert lg.RtkBaseline(lg.RtkBaselineConfig(max_baseline_m=10.0)).sample(0.0, rel) is None
    with pytest.raises(lg.ConfigError) as err:
        lg.RtkBaseline(lg.RtkBaselineConfig(rate_hz=0.0))
    assert err.value.field == "rate_hz"
