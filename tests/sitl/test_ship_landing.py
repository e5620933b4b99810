"""The bridge lands on real ArduCopter SITL's ship from Table 3's start (ship 20 m north, copter taken off to 20 m by
the bridge, the ship started once the copter is up), on the issue's cases and a spread of the envelope.

Judged at the touchdown box (r_xy < 0.3 m, |r_z| < 0.3 m):
- on what the bridge flies by (the autopilot's EKF and the ship's telemetry): relative speed and vertical speed under
  0.3 m/s, azimuth and elevation within 5 deg, no go-around;
- on SITL's truth (SIM_STATE, the ship's own reports): the same speeds, the UAV truly inside 0.5 m of the deck's
  centre in range and height, the deck's estimate within 10 cm of the ship's true position, and after the disarm the
  copter riding the deck within 0.5 m of its centre; the true approach angles within 10 deg where r_xy fell below
  1 m. At the box the true angles are only bounded: at r = 0.42 m a degree is 7 mm, and ArduCopter SITL's EKF
  position lags SIM_STATE's truth by 29-30 ms (measured in five flights: 9 cm at 3 m/s, 15 at 5 m/s, along the
  track; 4-16 cm at the box, summary 'true.uav_position_error_m'). The bridge cannot see that error, and no autopilot
  flies closer than its own estimate; so the bound is 20 deg, or 5 deg plus the angle the EKF's error subtends at
  the true range where that is more (the steep 5 m/s case: true r_xy 0.04 m once, 84 deg, the estimate 0.15 m).
"""

from __future__ import annotations

import math

import pytest
from pymavlink import mavutil

MAX_SPEED_MPS = 0.3
MAX_ANGLE_RAD = math.radians(5.0)
MAX_TRUE_ANGLE_RAD = math.radians(20.0)
MAX_TRUE_BOX_M = 0.5
MAX_TRUE_ANGLE_AT_1M_RAD = math.radians(10.0)
MAX_DECK_ERROR_M = 0.1
MAX_DECK_OFFSET_M = 0.5

# The steep, fast case (theta_des = pi/3, 5 m/s) enters the box at r_xy = 0.17 m, where 5 deg of elevation is 2 cm
# of range. It was held to 10 deg until the fitted BootClock (its box elevation -6.1 to +8.4 deg before; with it and
# the outlier bins left out, 2026-12-16: -0.1, 1.1, 1.9, 2.2, 3.4 deg in five flights). Now 5 deg, as every case.

CASES = {
    # name: (SIM_SHIP_PSIZE m, SIM_SHIP_SPEED m/s, zeta_des, theta_des)
    "circle-200m-zeta-pi/2": (200.0, 3.0, math.pi / 2, math.pi / 4),   # the first case
    "circle-23m-zeta-pi/2": (23.0, 3.0, math.pi / 2, math.pi / 4),     # the paper's SITL case, pi/12 rad/s
    "stationary-zeta-pi/2": (200.0, 0.0, math.pi / 2, math.pi / 4),
    "circle-200m-zeta-pi": (200.0, 3.0, math.pi, math.pi / 4),         # from ahead of the ship
    "circle-1000m-5mps-zeta-0-theta-pi/3": (1000.0, 5.0, 0.0, math.pi / 3),       # from behind, steep
    "circle-60m-2mps-zeta--pi/2-theta-pi/6": (60.0, 2.0, -math.pi / 2, math.pi / 6),  # from the left, shallow
}


def assert_landed(flight, theta_des: float) -> None:  # type: ignore[no-untyped-def]
    s = flight.summary
    events = [(e["t_s"], e["kind"], e["text"]) for e in s["events"] if e["kind"] not in ("note", "param")]
    assert flight.result.landed, (flight.result.reason, events)
    assert s["go_arounds"] == 0, events
    assert s["relative_speed_mps"] < MAX_SPEED_MPS and s["relative_vertical_speed_mps"] < MAX_SPEED_MPS, s
    assert abs(s["zeta_error_rad"]) < MAX_ANGLE_RAD, math.degrees(s["zeta_error_rad"])
    assert abs(s["theta_rad"] - theta_des) < MAX_ANGLE_RAD, math.degrees(s["theta_rad"])
    true = s["true"]
    assert true["relative_speed_mps"] < MAX_SPEED_MPS and true["relative_vertical_speed_mps"] < MAX_SPEED_MPS, true
    assert true["r_xy_m"] < MAX_TRUE_BOX_M and abs(true["r_z_m"]) < MAX_TRUE_BOX_M, true
    assert true["deck_position_error_m"] < MAX_DECK_ERROR_M, true
    assert abs(true["zeta_error_at_1m_rad"]) < MAX_TRUE_ANGLE_AT_1M_RAD, true
    assert abs(true["theta_at_1m_rad"] - theta_des) < MAX_TRUE_ANGLE_AT_1M_RAD, true
    # What the estimates' errors explain at the box (the EKF's and the deck's): the most they can turn the true line
    # of sight from the estimated one, asin(error / true range), in range (elevation) and horizontally (azimuth).
    error_m = true["uav_position_error_m"] + true["deck_position_error_m"]
    r_true = math.hypot(true["r_xy_m"], true["r_z_m"])
    theta_bound = max(MAX_TRUE_ANGLE_RAD, MAX_ANGLE_RAD + math.asin(min(1.0, error_m / r_true)))
    zeta_bound = max(MAX_TRUE_ANGLE_RAD, MAX_ANGLE_RAD + math.asin(min(1.0, error_m / max(true["r_xy_m"], 1e-3))))
    assert abs(true["zeta_error_rad"]) < zeta_bound, (math.degrees(true["zeta_error_rad"]), true)
    assert abs(true["theta_rad"] - theta_des) < theta_bound, (math.degrees(true["theta_rad"]), true)
    assert true["deck_offset_after_disarm_m"] < MAX_DECK_OFFSET_M, true
    # ArduCopter reported flying the bridge's setpoints (13 Hz), and no report was anyone else's (bridge/echo.py)
    echo = s["setpoint_echo"]
    assert echo["matched"] > 13 * s["time_s"] * 0.5 and echo["mismatches"] == 0, echo


@pytest.mark.parametrize("case", list(CASES))
def test_lands_on_the_sitl_ship(ship_flight, case: str) -> None:  # type: ignore[no-untyped-def]
    psize, speed, zeta, theta = CASES[case]
    flight = ship_flight(psize_m=psize, speed_mps=speed, zeta_des=zeta, theta_des=theta)
    assert_landed(flight, theta)


def test_another_commander_rewriting_guid_timeout_stops_the_bridge(ship_flight) -> None:  # type: ignore
    """Issue 11, row 13, on real ArduCopter: a second link (SERIAL2) sets GUID_TIMEOUT while the bridge flies.
    ArduCopter tells every link (PARAM_VALUE); the bridge, which set it to 0.5 s, stops and hands back."""
    flight = ship_flight(psize_m=200.0, speed_mps=3.0, rewrite=(2.0, "GUID_TIMEOUT", 1.0))
    assert not flight.result.landed
    assert flight.result.reason.startswith("GUID_TIMEOUT changed from 0.5 to 1 by another system while the bridge "
                                           "flew (another commander?): handed back in BRAKE"), flight.result.reason
    assert [e for e in flight.summary["events"] if e["kind"] == "foreign_commander"]


def test_another_commander_streaming_setpoints_stops_the_bridge(ship_flight) -> None:  # type: ignore
    """Issue 11, row 13, on real ArduCopter: a second link (SERIAL2) streams velocity setpoints at 10 Hz while the
    bridge flies, touching no parameter. ArduCopter's POSITION_TARGET_LOCAL_NED shows a target none of the bridge's
    setpoints explains: the bridge stops and hands back, within seconds."""
    flight = ship_flight(psize_m=200.0, speed_mps=3.0, stream=(2.0, (0.0, 1.0, 0.0)))
    assert not flight.result.landed
    assert flight.result.reason.startswith("another component is sending GUIDED setpoints: the autopilot flies a "
                                           "target none of the bridge's setpoints explains (type_mask 0x0C07"), \
        flight.result.reason
    assert flight.result.reason.endswith("handed back in BRAKE"), flight.result.reason
    echo = flight.summary["setpoint_echo"]
    assert echo["matched"] > 20, echo
    assert len([e for e in flight.summary["events"] if e["kind"] == "foreign_commander"]) == 1
    # Seen within 6 simulated seconds of the rival's first setpoint: the bridge's first SET_MODE after it (the tlog's
    # clock is the wall's, as ShipStarter.streamed_from).
    log = mavutil.mavlink_connection(str(flight.record / "session.tlog"))
    first_mode = None
    while (msg := log.recv_match(type="SET_MODE")) is not None:
        if flight.streamed_from is not None and msg._timestamp > flight.streamed_from:
            first_mode = msg._timestamp
            break
    log.close()
    assert flight.streamed_from is not None and first_mode is not None
    detected_s = (first_mode - flight.streamed_from) * flight.speedup
    assert 0 < detected_s < 6.0, detected_s


def test_the_simulator_s_autopilot_model_lands_as_sitl_does(ship_flight) -> None:  # type: ignore[no-untyped-def]
    """Agreement on real ArduCopter: the stationary ship's landing, and the simulator's autopilot model (LandingSim)
    flown from where the bridge engaged with the landing it flew. Both land; at the box their relative speeds are
    within 0.1 m/s, their azimuth and elevation errors within 6 deg and their times within 20 % of each other
    (measured: 0.014 m/s, 0.01 and 1.3 deg, 2 %; the angles' band is firmware_sim's, tests/bridge/test_agreement.py,
    where the model's own noise is the reason)."""
    import landguide as lg
    from landguide import sim
    from landguide.bridge.options import FlyOptions

    flight = ship_flight(psize_m=200.0, speed_mps=0.0, zeta_des=math.pi / 2, theta_des=math.pi / 4)
    assert flight.result.landed, flight.result.reason
    heading = sim.engagement_from_record(flight.record)["alpha_t"]
    modelled = sim.landing_from_engagement(flight.record, FlyOptions(landing=lg.LandingConfig(guidance=flight.config)).landing_config(),
                                           lg.TargetMotion(kind=lg.MotionKind.Stationary, heading_rad=heading))
    assert modelled.landed, modelled.transitions
    d = sim.touchdown_differences(flight.summary, modelled.summary.as_dict())
    print(f"SITL vs the autopilot model: {d}")  # shown with pytest -s
    assert d["relative_speed_mps"] < 0.1, d
    assert d["zeta_error_rad"] < math.radians(6.0) and d["theta_rad"] < math.radians(6.0), d
    assert d["touchdown_time"] < 0.2, d
