"""Issue 24: landing on real ArduCopter SITL's ship in SITL's own wind, and the simulator's autopilot model in the
same wind against it.

SITL's wind (libraries/SITL/SIM_Aircraft.cpp update_wind, libraries/AP_HAL/SIMState.cpp update_simulated_wind):
SIM_WIND_SPD from SIM_WIND_DIR (where it comes from) on SIM_WIND_T's square-law profile (full strength at 60 m:
5.8 m/s at the 20 m take-off height of SIM_WIND_SPD 10, 0 at the deck) and SIM_WIND_TURB's turbulence (standard
deviation SIM_WIND_TURB, 41 ms correlation, at every height). From 225 deg (the south-west): across the first
approach, with the ship turning under it (a wind from ahead of the ship, 45 deg, was flown too: the copter could not
close on a ship running into a 5.8 m/s wind at ANGLE_MAX 30 deg: "the range grew", see docs/sitl.md).

- The ship (200 m circle, 3 m/s) in SIM_WIND_SPD 10, SIM_WIND_TURB 3: held to the still-air ship tests' figures
  (test_ship_landing.assert_landed), which SITL's turbulence alone takes it past in six flights of eight: see the
  test.
- Agreement in wind: the stationary ship's landing, and the model (LandingSim in the same wind) flown from where the
  bridge engaged with ten turbulence seeds. SITL's turbulence is its own random stream (rand(), unseeded, shared with
  its sensors): the model agrees in distribution, not draw for draw, so SITL's one landing is held to the model's ten
  (its relative speed and angles within their range widened by the bands below), the times within 15 %, and the
  buffeting itself: the standard deviation of the vertical velocity about its 1 s running mean, from 15 m to 0.5 m
  above the deck. SITL buffets more than the model: 0.066-0.070 m/s in two flights against the model's 0.047-0.055
  (the model flies SITL's turbulence draw for draw in its statistics, and the drag on it; what it leaves out, e.g.
  SITL's rotor inflow, its IMU and EKF filtering before the acceleration loop, lets ArduCopter reject less of it);
  held to 0.8-2 times the model's (without the turbulence the model's is 0.006 m/s). Its angles at the box spread
  wider than the model's: in three flights azimuth -1.0, -6.2, +0.2 deg, elevation +3.0, -8.1, +6.3 deg, against the
  model's ten within -3.3 to +5.4 and -6.0 to +2.9 deg (and -3.0 to +4.7, -2.0 to +0.6): held to their range +-8 deg.
  Measured: docs/sitl.md, BENCHMARKS.md "Wind (issue 24)".
"""

from __future__ import annotations

import csv
import math
import statistics

import numpy as np
import pytest

import landguide as lg
from landguide import sim
from landguide.bridge.options import FlyOptions
from test_ship_landing import MAX_TRUE_ANGLE_AT_1M_RAD, assert_landed

WIND = {"SIM_WIND_SPD": 10.0, "SIM_WIND_DIR": 225.0, "SIM_WIND_TURB": 3.0}
TURBULENT_MAX_SPEED_MPS = 0.45  # the ship in turbulence: what it buffets to at most (measured 0.40 m/s, 5.9 deg)
# At the box (r_xy 0.3 m) 5 deg is 2.6 cm across, and the gusts move the copter by that: SITL's box azimuth ran
# -5.8 to +5.9 deg in eight flights and -8.6 in CI (its standard deviation about 4-6 deg: the model's 4.0 deg at
# SIM_WIND_TURB 2.5-3 m/s, SITL buffeting 1.35-1.57 times it), so the box angles are held to about three of them. The
# direction of arrival is held where a gust cannot turn it: on the truth at 1 m (the still-air tests' 10 deg).
TURBULENT_MAX_ANGLE_RAD = math.radians(15.0)
BAND_SPEED_MPS = 0.1
BAND_ANGLE_RAD = math.radians(8.0)  # SITL buffets 1.35-1.57 times the model: its box angles spread wider
BAND_TIME = 0.15
BUFFETING_RATIO = (0.8, 2.0)  # SITL's over the model's: measured 1.35 (0.066 / 0.049 m/s), see the docstring
SEEDS = range(1, 11)


def model_autopilot() -> lg.AutopilotConfig:
    return lg.AutopilotConfig(sim_wind_spd_mps=WIND["SIM_WIND_SPD"], sim_wind_dir_rad=math.radians(WIND["SIM_WIND_DIR"]),
                              sim_wind_turb_mps=WIND["SIM_WIND_TURB"])


def buffeting(t_s: list[float], vd_mps: list[float]) -> float:
    """The vertical buffeting: the standard deviation of the vertical velocity about its 1 s running mean."""
    t, v = np.array(t_s), np.array(vd_mps)
    return float(np.std([v[i] - v[np.abs(t - t[i]) < 0.5].mean() for i in range(len(t))]))


def sitl_buffeting(record) -> float:  # type: ignore[no-untyped-def]
    """SITL's, on the EKF's velocity the bridge flew by (SIM_STATE's truth gave the same within 1 %), in the air
    between 15 m and 0.5 m above the deck, engaged."""
    t, v = [], []
    with open(record / "cycles.csv", encoding="utf-8") as f:
        for r in csv.DictReader(f):
            if r["uav_down_m"] and r["state"] and int(r["state"]) >= 1 and 0.5 < -float(r["uav_down_m"]) < 15.0:
                t.append(float(r["t_s"]))
                v.append(float(r["uav_vd_mps"]))
    return buffeting(t, v)


def test_lands_on_the_sitl_ship_in_wind_and_turbulence(ship_flight) -> None:  # type: ignore[no-untyped-def]
    """Held to the still-air figures (test_ship_landing.assert_landed). SITL's turbulence at 3 m/s buffets the copter
    by about their size at the box: in eight flights (2026-12-22) every one landed without a go-around, on the deck, the
    truth at the box within 0.5 m, but only two met all the still-air figures: relative speed 0.18-0.40 m/s (the
    vertical 0.08-0.35), azimuth -5.8 to +5.9 deg, elevation -4.0 to +5.6 deg on the estimate. So: what the turbulence
    cannot explain fails (not landed, a go-around, off the deck, a wrong deck estimate, speeds from 0.45 m/s, box angles
    from 15 deg, the true angles at 1 m from 10 deg); a flight within those but short of the still-air figures is an
    expected failure, with its figures. A ninth flight (CI, 2026-12-22): 0.27 m/s, azimuth -8.6 deg at the box, +2.1 deg
    on the truth at 1 m."""
    flight = ship_flight(psize_m=200.0, speed_mps=3.0, zeta_des=math.pi / 2, theta_des=math.pi / 4, sitl_params=WIND)
    s, true = flight.summary, flight.summary["true"]
    figures = (f"{s['relative_speed_mps']:.3f} m/s (vertical {s['relative_vertical_speed_mps']:.3f}), azimuth "
               f"{math.degrees(s['zeta_error_rad']):+.1f} deg, elevation {math.degrees(s['theta_rad'] - math.pi / 4):+.1f} "
               f"deg; true {true}")
    print(f"SITL's ship in wind: {figures}")  # shown with pytest -s
    assert flight.result.landed and s["go_arounds"] == 0, (flight.result.reason, s["events"])
    assert max(s["relative_speed_mps"], true["relative_speed_mps"]) < TURBULENT_MAX_SPEED_MPS, figures
    assert abs(s["zeta_error_rad"]) < TURBULENT_MAX_ANGLE_RAD, figures
    assert abs(s["theta_rad"] - math.pi / 4) < TURBULENT_MAX_ANGLE_RAD, figures
    assert abs(true["zeta_error_at_1m_rad"]) < MAX_TRUE_ANGLE_AT_1M_RAD, figures
    assert abs(true["theta_at_1m_rad"] - math.pi / 4) < MAX_TRUE_ANGLE_AT_1M_RAD, figures
    assert true["r_xy_m"] < 0.5 and abs(true["r_z_m"]) < 0.5 and true["deck_offset_after_disarm_m"] < 0.5, true
    assert true["deck_position_error_m"] < 0.1, true
    try:
        assert_landed(flight, math.pi / 4)
    except AssertionError as err:
        pytest.xfail(f"SITL's turbulence: within its bounds, short of the still-air figures: {figures} ({err})")


def test_the_simulator_s_autopilot_model_lands_as_sitl_does_in_wind(ship_flight) -> None:  # type: ignore
    flight = ship_flight(psize_m=200.0, speed_mps=0.0, zeta_des=math.pi / 2, theta_des=math.pi / 4, sitl_params=WIND)
    assert flight.result.landed, flight.result.reason
    s = flight.summary
    heading = sim.engagement_from_record(flight.record)["alpha_t"]
    controller = FlyOptions(landing=lg.LandingConfig(guidance=flight.config)).landing_config()
    target = lg.TargetMotion(kind=lg.MotionKind.Stationary, heading_rad=heading)
    modelled, shakes = [], []
    for seed in SEEDS:
        landing = sim.landing_sim_from_engagement(flight.record, controller, target, seed, model_autopilot())
        t, v = [], []
        while landing.step() == lg.LandingSimStop.Running:
            if 0.5 < -landing.uav_pos_ned[2] < 15.0:
                t.append(landing.time_s)
                v.append(float(landing.uav_vel_ned[2]))
        assert landing.result.landed, (seed, landing.result.transitions)
        modelled.append(landing.result.summary.as_dict())
        shakes.append(buffeting(t, v))
    theta_des = math.pi / 4
    figures = {
        "relative_speed_mps": (s["relative_speed_mps"], [m["relative_speed_mps"] for m in modelled], BAND_SPEED_MPS),
        "zeta_error_rad": (s["zeta_error_rad"], [m["zeta_error_rad"] for m in modelled], BAND_ANGLE_RAD),
        "theta_error_rad": (s["theta_rad"] - theta_des, [m["theta_rad"] - theta_des for m in modelled], BAND_ANGLE_RAD),
    }
    flown_shake = sitl_buffeting(flight.record)
    model_shake = statistics.mean(shakes)
    time_ratio = statistics.median(m["touchdown_time_s"] for m in modelled) / s["touchdown_time_s"]
    print(f"SITL vs the model in wind: {({k: (v[0], min(v[1]), max(v[1])) for k, v in figures.items()})}, "
          f"buffeting {flown_shake} vs {model_shake}, time ratio {time_ratio:.3f}")  # shown with pytest -s
    for key, (flown, model, band) in figures.items():
        assert min(model) - band <= flown <= max(model) + band, (key, flown, model)
    assert abs(time_ratio - 1.0) < BAND_TIME, time_ratio
    assert BUFFETING_RATIO[0] < flown_shake / model_shake < BUFFETING_RATIO[1], (flown_shake, model_shake)
