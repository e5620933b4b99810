"""Agreement: one landing flown twice from the same engagement, by the bridge over MAVLink on firmware_sim, and by
the simulator's autopilot model (LandingSim: the same LandingController against the AutopilotModel, C++) started
where the bridge engaged. Both land, and their touchdown figures (each on the controller's own measurements at the
touchdown box, as the bridge judges it) agree within the stated band:

- relative speed within 0.08 m/s of each other;
- the azimuth and elevation errors within 4 deg of each other;
- the time from engagement to touchdown within 15 %.

(The autopilot model is a port of firmware_sim's ArduCopter: within 1e-12 m of it on the same setpoints,
tests/cpp/test_landing_sim.cpp. What differs here is everything around it: the bridge's 60 Hz loop on a clock,
MAVLink's stamps and the BootClock, the vehicle's fixes over the link, and the random noise of the model's fixes.)
The SITL landings themselves are tests/sitl's; firmware_sim agrees with SITL by tests/sitl/test_conformance.py."""

from __future__ import annotations

import csv
import math

import numpy as np

import landguide as lg
from landguide import scenarios, sim
from landguide.bridge.fly import FlyOptions

BAND_SPEED_MPS = 0.08
BAND_ANGLE_RAD = math.radians(4.0)
BAND_TIME = 0.15


def test_the_simulator_and_the_bridge_on_firmware_sim_land_alike(fly) -> None:  # type: ignore[no-untyped-def]
    name = "paper-sitl-straight"
    flight = fly(name)
    s = flight.summary
    assert flight.result.landed, (flight.result.reason, s["events"])
    with open(flight.record / "cycles.csv", newline="") as f:
        first = next(csv.DictReader(f))  # the engagement's cycle
    scenario = scenarios.builtin(name)
    motion = scenario.config.target
    config = sim.landing_sim_config(scenario)
    config.controller = FlyOptions(config=scenario.config.guidance).landing_config()  # the landing the bridge flew
    config.uav_pos_ned = np.array([float(first[k]) for k in ("uav_north_m", "uav_east_m", "uav_down_m")])
    config.uav_vel_ned = np.array([float(first[k]) for k in ("uav_vn_mps", "uav_ve_mps", "uav_vd_mps")])
    config.target_north_m, config.target_east_m = float(first["target_north_m"]), float(first["target_east_m"])
    assert motion.kind == lg.MotionKind.Straight  # its heading and speed do not change while the bridge takes off
    landing = lg.LandingSim(config)
    landing.run()
    r = landing.result
    assert r.landed, r.transitions
    modelled = r.summary.as_dict()
    theta_des = scenario.config.guidance.theta_des
    for who, x in (("bridge on firmware_sim", s), ("autopilot model", modelled)):  # shown with pytest -s
        print(f"{who}: {x['relative_speed_mps']:.3f} m/s, azimuth {math.degrees(x['zeta_error_rad']):+.2f} deg, "
              f"elevation {math.degrees(x['theta_rad'] - theta_des):+.2f} deg, {x['touchdown_time_s']:.1f} s")
    assert abs(modelled["relative_speed_mps"] - s["relative_speed_mps"]) < BAND_SPEED_MPS, \
        (modelled["relative_speed_mps"], s["relative_speed_mps"])
    assert abs(lg.wrap_angle(modelled["zeta_error_rad"] - s["zeta_error_rad"])) < BAND_ANGLE_RAD, \
        (math.degrees(modelled["zeta_error_rad"]), math.degrees(s["zeta_error_rad"]))
    assert abs((modelled["theta_rad"] - theta_des) - (s["theta_rad"] - theta_des)) < BAND_ANGLE_RAD, \
        (math.degrees(modelled["theta_rad"]), math.degrees(s["theta_rad"]))
    assert abs(modelled["touchdown_time_s"] - s["touchdown_time_s"]) < BAND_TIME * s["touchdown_time_s"], \
        (modelled["touchdown_time_s"], s["touchdown_time_s"])
