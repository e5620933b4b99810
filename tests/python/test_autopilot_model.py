"""The simulator's autopilot model (C++ AutopilotModel) against its twin, firmware_sim's Copter (firmware_sim/copter.py):
the same setpoint streams from the same trimmed hover, in still air and in SITL's wind (SIM_WIND_SPD from
SIM_WIND_DIR on SIM_WIND_T's profile, SIM_WIND_TURB's turbulence with the same seed): the same positions and
velocities to rounding. And the wind itself as SITL computes it (libraries/SITL/SIM_Aircraft.cpp update_wind,
libraries/AP_HAL/SIMState.cpp update_simulated_wind): its direction, profile and turbulence's statistics.
"""

from __future__ import annotations

import math
import pathlib
import sys

import numpy as np
import pytest

import landguide as lg

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2]))
from firmware_sim.copter import DEFAULT_PARAMS, GUIDED, IGNORE_ACC, IGNORE_POS, IGNORE_YAW, IGNORE_YAW_RATE  # noqa
from firmware_sim.copter import LANDED_IN_AIR, Copter, Target, Wind  # noqa: E402
from firmware_sim.poscontrol import G  # noqa: E402

DT = 0.01


def wind_params(spd: float = 0.0, dir_deg: float = 180.0, turb: float = 0.0, profile: int = 0) -> dict[str, float]:
    return {"SIM_WIND_SPD": spd, "SIM_WIND_DIR": dir_deg, "SIM_WIND_TURB": turb, "SIM_WIND_T": float(profile)}


def model_config(p: dict[str, float]) -> lg.AutopilotConfig:
    return lg.AutopilotConfig(sim_wind_spd_mps=p["SIM_WIND_SPD"], sim_wind_dir_rad=math.radians(p["SIM_WIND_DIR"]),
                              sim_wind_turb_mps=p["SIM_WIND_TURB"], sim_wind_t=lg.WindProfile(int(p["SIM_WIND_T"])))


def airborne_copter(params: dict[str, float], pos: tuple[float, float, float], seed: int) -> Copter:
    """firmware_sim's Copter in GUIDED, flying, trimmed as AutopilotModel.reset() is: the tilt holding off the drag
    of the mean wind at its height (within the lean limit), thrust at hover, holding zero velocity."""
    p = dict(DEFAULT_PARAMS)
    p.update(params)
    c = Copter(p, np.random.default_rng(0), seed=seed)
    c.pos = np.array(pos, dtype=float)
    c.vel = np.zeros(3)
    c.armed, c.mode, c.on_ground, c.landed_state = True, GUIDED, False, LANDED_IN_AIR
    drag = c.wind.drag(c.vel, -pos[2], DT, turbulent=False)
    trim = -drag[:2]
    limit = G * math.tan(math.radians(p["ANGLE_MAX"] / 100.0))
    if np.hypot(*trim) > limit:
        trim = trim * limit / np.hypot(*trim)
    c.att = [math.atan2(trim[0], G), math.atan2(trim[1], G)]
    c.att_target = list(c.att)
    c.acc = np.array([G * math.tan(c.att[0]), G * math.tan(c.att[1]), 0.0])
    c.drag = drag
    c.throttle = c.psc.throttle_in = p["MOT_THST_HOVER"]
    c.target = Target(type_mask=IGNORE_POS | IGNORE_YAW | IGNORE_YAW_RATE, received_s=0.0)
    c.submode = "velaccel"
    c._start_controllers()
    return c


def fly_both(params: dict[str, float], pos: tuple[float, float, float], setpoint, steps: int, seed: int = 7):
    """Both twins on the same stream: setpoint(t) -> ('vel', v) or ('posvel', p, v) at 10 Hz; their largest
    position and velocity differences, and both final states."""
    model = lg.AutopilotModel(model_config(params))
    assert model.ok
    model.reset(np.array(pos), np.zeros(3))
    model.seed_turbulence(seed)
    copter = airborne_copter(params, pos, seed)
    worst_pos = worst_vel = 0.0
    for k in range(steps):
        t = k * DT
        if k % 10 == 0:
            sp = setpoint(t)
            if sp is not None:
                if sp[0] == "vel":
                    model.set_velocity(np.array(sp[1]))
                    copter.set_target(Target(type_mask=IGNORE_POS | IGNORE_ACC | IGNORE_YAW | IGNORE_YAW_RATE,
                                             vel=np.array(sp[1], dtype=float), received_s=copter.t_s))
                else:
                    model.set_position_velocity(np.array(sp[1]), np.array(sp[2]))
                    copter.set_target(Target(type_mask=IGNORE_ACC | IGNORE_YAW | IGNORE_YAW_RATE,
                                             pos=np.array(sp[1], dtype=float), vel=np.array(sp[2], dtype=float),
                                             received_s=copter.t_s))
        model.step(DT)
        copter.step(DT, None)
        worst_pos = max(worst_pos, float(np.linalg.norm(model.pos_ned - copter.pos)))
        worst_vel = max(worst_vel, float(np.linalg.norm(model.vel_ned - copter.vel)))
    return worst_pos, worst_vel, model, copter


def descent(t: float):
    return ("vel", (2.0, 1.0, 1.5) if t < 12.0 else (0.0, 0.0, 0.5))


def moving_point(t: float):
    return ("posvel", (2 + 3 * t, t, -20.0), (3.0, 1.0, 0.0)) if t < 12.0 else ("posvel", (38, 12, -20), (0, 0, 0))


CASES = {
    "still air, a descent": (wind_params(), (0.0, 0.0, -30.0), descent),
    "still air, a moving point": (wind_params(), (0.0, 0.0, -20.0), moving_point),
    "8 m/s from 60 deg, square law, a descent through it": (wind_params(8.0, 60.0), (0.0, 0.0, -40.0), descent),
    "10 m/s from 200 deg, turbulence 3 m/s, a descent": (wind_params(10.0, 200.0, 3.0), (0, 0, -30.0), descent),
    "6 m/s from 300 deg, no profile, turbulence 2 m/s": (wind_params(6.0, 300.0, 2.0, 1), (0, 0, -20.0), moving_point),
}


@pytest.mark.parametrize("case", list(CASES))
def test_the_autopilot_model_flies_as_firmware_sim_s_copter(case: str) -> None:
    params, pos, setpoint = CASES[case]
    worst_pos, worst_vel, model, copter = fly_both(params, pos, setpoint, 2000)
    assert worst_pos < 1e-9 and worst_vel < 1e-9, (worst_pos, worst_vel, model.pos_ned, copter.pos)


def test_a_different_turbulence_seed_flies_another_path() -> None:
    params = wind_params(10.0, 200.0, 3.0)
    a = fly_both(params, (0, 0, -30.0), descent, 1000, seed=1)[2]
    b = fly_both(params, (0, 0, -30.0), descent, 1000, seed=2)[2]
    assert np.linalg.norm(a.pos_ned - b.pos_ned) > 1e-3


def test_the_mean_wind_blows_from_sim_wind_dir_on_sitl_s_profile() -> None:
    # SIM_WIND_DIR is where it comes FROM: 90 deg (from the East) blows West, -E
    m = lg.AutopilotModel(lg.AutopilotConfig(sim_wind_spd_mps=10.0, sim_wind_dir_rad=math.pi / 2))
    np.testing.assert_allclose(m.mean_wind_ned(60.0), [0.0, -10.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(m.mean_wind_ned(100.0), [0.0, -10.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(m.mean_wind_ned(15.0), [0.0, -5.0, 0.0], atol=1e-12)  # sqrt(15 / 60)
    np.testing.assert_allclose(m.mean_wind_ned(0.0), [0.0, 0.0, 0.0], atol=1e-12)
    flat = lg.AutopilotModel(lg.AutopilotConfig(sim_wind_spd_mps=10.0, sim_wind_dir_rad=0.0,
                                                sim_wind_t=lg.WindProfile.NoProfile))
    np.testing.assert_allclose(flat.mean_wind_ned(1.0), [-10.0, 0.0, 0.0], atol=1e-12)
    linear = lg.AutopilotModel(lg.AutopilotConfig(sim_wind_spd_mps=1.0, sim_wind_dir_rad=0.0,
                                                  sim_wind_t=lg.WindProfile.Linear, sim_wind_t_coef=0.05))
    np.testing.assert_allclose(linear.mean_wind_ned(50.0), [-0.5, 0.0, 0.0], atol=1e-12)   # 1 + (50 - 60) 0.05
    np.testing.assert_allclose(linear.mean_wind_ned(0.0), [0.0, 0.0, 0.0], atol=1e-12)    # never negative
    updraft = lg.AutopilotModel(lg.AutopilotConfig(sim_wind_spd_mps=2.0, sim_wind_dir_z_rad=math.pi / 2,
                                                   sim_wind_t=lg.WindProfile.NoProfile))
    np.testing.assert_allclose(updraft.mean_wind_ned(10.0), [0.0, 0.0, -2.0], atol=1e-12)  # up is -D


def test_the_turbulence_has_sim_wind_turb_s_spread_and_sitl_s_correlation() -> None:
    """SITL's IIR y = 0.98 y + 0.02 x 10 T N(0, 1) once a physics step (1200 Hz): the standard deviation of its
    speeds is 10 T 0.02 / sqrt(1 - 0.98^2) = 1.005 T, the correlation time 1 / (1200 ln(1 / 0.98)) = 41 ms."""
    w = Wind({**DEFAULT_PARAMS, **wind_params(0.0, 0.0, 3.0)}, seed=3)
    h, v = [], []
    for _ in range(240_000):  # 200 s at 1200 Hz
        w.drag(np.zeros(3), 30.0, 1 / 1200.0)
        h.append(w.turb_h)
        v.append(w.turb_v)
    for x in (np.array(h[1200:]), np.array(v[1200:])):
        assert abs(np.std(x) / 3.0 - 1.005) < 0.03, np.std(x)
        lag = 49  # 41 ms: the autocorrelation falls to 1/e
        r = np.corrcoef(x[:-lag], x[lag:])[0, 1]
        assert abs(r - 0.98 ** lag) < 0.03, r
