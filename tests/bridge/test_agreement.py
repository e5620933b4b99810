"""Agreement: one landing flown twice from the same engagement, by the bridge over MAVLink on firmware_sim, and by
the simulator's autopilot model (LandingSim: the same LandingController against the AutopilotModel, C++) started
where the bridge engaged. Both land, and their touchdown figures (each on the controller's own measurements at the
touchdown box, as the bridge judges it) agree within the stated band:

- relative speed within 0.08 m/s of each other;
- the azimuth and elevation errors within 6 deg of each other (at the box, r = 0.42 m, the model's 1 cm of fix noise
  alone scatters its azimuth by about 1.5 deg, one sigma; two runs of it differed by 2.1 deg);
- the time from engagement to touchdown within 15 %.

(The autopilot model is a port of firmware_sim's ArduCopter: within 1e-12 m of it on the same setpoints,
tests/cpp/test_landing_sim.cpp. What differs here is everything around it: the bridge's 60 Hz loop on a clock,
MAVLink's stamps and the BootClock, the vehicle's fixes over the link, and the random noise of the model's fixes.)
The SITL landings themselves are tests/sitl's; firmware_sim agrees with SITL by tests/sitl/test_conformance.py."""

from __future__ import annotations

import math

import landguide as lg
from landguide import scenarios, sim
from landguide.bridge.options import FlyOptions

BAND_SPEED_MPS = 0.08
BAND_ANGLE_RAD = math.radians(6.0)
BAND_TIME = 0.15


def test_the_simulator_and_the_bridge_on_firmware_sim_land_alike(fly) -> None:  # type: ignore[no-untyped-def]
    name = "paper-sitl-straight"
    flight = fly(name)
    s = flight.summary
    assert flight.result.landed, (flight.result.reason, s["events"])
    scenario = scenarios.builtin(name)
    assert scenario.config.target.kind == lg.MotionKind.Straight  # its heading and speed do not change while the
    # bridge takes off, so the scenario's motion goes on from where the bridge engaged
    r = sim.landing_from_engagement(flight.record, FlyOptions(landing=lg.LandingConfig(guidance=scenario.config.guidance)).landing_config(),
                                    scenario.config.target)
    assert r.landed, r.transitions
    modelled = r.summary.as_dict()
    theta_des = scenario.config.guidance.theta_des
    for who, x in (("bridge on firmware_sim", s), ("autopilot model", modelled)):  # shown with pytest -s
        print(f"{who}: {x['relative_speed_mps']:.3f} m/s, azimuth {math.degrees(x['zeta_error_rad']):+.2f} deg, "
              f"elevation {math.degrees(x['theta_rad'] - theta_des):+.2f} deg, {x['touchdown_time_s']:.1f} s")
    d = sim.touchdown_differences(s, modelled)
    assert d["relative_speed_mps"] < BAND_SPEED_MPS, d
    assert d["zeta_error_rad"] < BAND_ANGLE_RAD and d["theta_rad"] < BAND_ANGLE_RAD, d
    assert d["touchdown_time"] < BAND_TIME, d
