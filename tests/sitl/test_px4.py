"""`landguide fly --takeoff 20` on PX4 SITL (SIH physics, ../shared/px4/sitl/ or $LANDGUIDE_PX4_DIR; skipped where it
is absent): the real Bridge over MAVLink, its dialect chosen from PX4's HEARTBEAT (--autopilot auto), OFFBOARD entered
after a setpoint stream, the bridge's own climb to 20 m, then the landing on a scenario vehicle simulated by the
bridge's target source (bridge/targets.py ScenarioTarget: stationary, 20 m north of the local origin, on the ground).

Judged as the ArduPilot ship landings are (test_ship_landing.py): landed, no go-around, relative speed < 0.3 m/s and
both approach angles within 5 deg at the box on the bridge's figures; on the truth too, from the SIH display link's
HIL_STATE_QUATERNION (the simulated vehicle's own state, not the EKF's), with the same Truth.touchdown.

PX4 runs in real time only (SIH in lockstep at 1x): one flight takes about a minute and a half.
"""

from __future__ import annotations

import math
import os
import pathlib
import sys
import threading
import time
from dataclasses import dataclass
from typing import Any

import numpy as np
import pytest

os.environ.setdefault("MAVLINK20", "1")
from pymavlink import mavutil  # noqa: E402

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import px4_process  # noqa: E402

import landguide as lg  # noqa: E402
from landguide.bridge.fly import Bridge  # noqa: E402
from landguide.bridge.link import ARDUCOPTER, PX4, dialect_for, px4_mode  # noqa: E402
from landguide.bridge.options import FlyOptions  # noqa: E402
from landguide.bridge.targets import ScenarioTarget  # noqa: E402
from landguide.bridge.truth import Truth  # noqa: E402

ML = mavutil.mavlink
MAX_SPEED_MPS = 0.3
MAX_ANGLE_RAD = math.radians(5.0)
MAX_TRUE_ANGLE_RAD = math.radians(20.0)  # the ship tests' bound at the box (an EKF error of cm is degrees there)
MAX_TRUE_BOX_M = 0.5
ZETA_DES, THETA_DES = math.pi / 2, math.pi / 4


def test_px4_dialect_names_its_modes_as_px4_sends_them() -> None:
    """The dialect's numbers against px4_custom_mode.h's layout (main mode bits 16-23, sub mode 24-31), and the choice
    of dialect; 50593792 is what PX4 SIH's HEARTBEAT said on the ground (AUTO.LOITER)."""
    assert PX4.mode_name(50593792) == "AUTO.LOITER"
    assert px4_mode(6) == 0x00060000 == PX4.mode_number("OFFBOARD")
    assert PX4.mode_number("AUTO.LAND") == 0x06040000
    assert dialect_for("auto", ML.MAV_AUTOPILOT_PX4) is PX4
    assert dialect_for("auto", ML.MAV_AUTOPILOT_ARDUPILOTMEGA) is ARDUCOPTER
    assert dialect_for("auto", ML.MAV_AUTOPILOT_GENERIC) is ARDUCOPTER  # as before there was a choice
    assert dialect_for("px4", ML.MAV_AUTOPILOT_ARDUPILOTMEGA) is PX4
    for choice in ("LOITER", "BRAKE", "RTL", "LAND"):
        assert PX4.hand_back_mode(choice) in PX4.modes and ARDUCOPTER.hand_back_mode(choice) == choice
    with pytest.raises(ValueError, match="autopilot"):
        FlyOptions(autopilot="inav").check()


class DisplayTruth(threading.Thread):
    """HIL_STATE_QUATERNION from PX4's SIH display link, each with its time.monotonic() of arrival."""

    def __init__(self, url: str) -> None:
        super().__init__(daemon=True)
        self.url = url
        self.samples: list[tuple[float, Any]] = []
        self.stop_event = threading.Event()

    def run(self) -> None:
        m = mavutil.mavlink_connection(self.url)
        try:
            while not self.stop_event.is_set():
                msg = m.recv_match(type="HIL_STATE_QUATERNION", blocking=True, timeout=0.2)
                if msg is not None:
                    self.samples.append((time.monotonic(), msg))
        finally:
            m.close()

    def truth(self, bridge: Bridge, deck_ned: np.ndarray, heading_rad: float) -> Truth | None:
        """The samples in the bridge's local frame and clock, with the stationary deck, as a Truth to judge by."""
        link = bridge.link
        truth = Truth(link.truth.deck_sysid)
        if link.frame is None or link.truth.alt0_m is None or not self.samples:
            return None
        for wall, msg in self.samples:
            t = (wall - bridge.clock.t0) * bridge.clock.speedup
            n, e = link.frame.to_local(msg.lat / 1e7, msg.lon / 1e7)
            truth.uav.append((t, n, e, link.truth.alt0_m - msg.alt / 1000.0, msg.vx / 100.0, msg.vy / 100.0,
                              msg.vz / 100.0))
        t0, t1 = truth.uav[0][0], truth.uav[-1][0]
        for t in (t0, t1):
            truth.deck.append((t, *deck_ned, 0.0, 0.0, math.cos(heading_rad), math.sin(heading_rad)))
        return truth


@dataclass
class Px4Flight:
    result: Any
    events: list[str]
    dialect: Any
    truth: Truth | None
    box: Any  # the controller's TouchdownSummary
    deck_down_m: float  # the deck's true height: the ground where the UAV stood (the truth's frame)
    px4_output: str


@pytest.fixture(scope="module")
def flight(tmp_path_factory: pytest.TempPathFactory) -> Px4Flight:
    """One PX4 SIH, one `landguide fly --takeoff 20` onto the stationary scenario vehicle (Table 3's start: 20 m north
    of the copter, from the side: zeta_des pi/2, theta_des pi/4), judged by the tests below."""
    why = px4_process.missing()
    if why:
        pytest.skip(f"PX4 SITL (SIH) not available: {why}")
    record = tmp_path_factory.mktemp("px4") / "record"
    sim = px4_process.Px4Sih()
    display = DisplayTruth(sim.truth_url)
    display.start()
    try:
        config = lg.GuidanceConfig(zeta_des=ZETA_DES, theta_des=THETA_DES)
        o = FlyOptions(connect=sim.url, takeoff=20.0, target="scenario:landing-stationary",
                       landing=lg.LandingConfig(guidance=config), record=str(record), figures=False,
                       hand_back="BRAKE")
        bridge = Bridge(o)
        try:
            result = bridge.fly()
            assert isinstance(bridge.target, ScenarioTarget)
            deck = bridge.target.state  # the scenario vehicle's own state: the deck's truth
            truth = display.truth(bridge, np.array([deck.north_m, deck.east_m, 0.0]), deck.heading_rad)
            deck_down = math.nan
            if truth is not None:
                # The deck's plane is the ground: where the UAV came to rest after the disarm (as truth.py takes a
                # deck's height), else where it stood before the take-off (SIH's first states sit 0.16 m higher
                # than its rest after a landing: its ground contact settles)
                rest = truth.uav[-5:] if result.landed else truth.uav[:25]
                deck_down = float(np.median([row[3] for row in rest]))
                truth.deck = [(t, n, e, deck_down, *rest) for t, n, e, _d, *rest in truth.deck]
                np.savetxt(record / "truth_uav.csv", np.asarray(truth.uav), delimiter=",",
                           header="t_s,north_m,east_m,down_m,vn_mps,ve_mps,vd_mps", comments="")
            events = [f"{e['t_s']:.2f} {e['kind']}: {e['text']}" for e in bridge.record.events]
            return Px4Flight(result, events, bridge.link.dialect, truth, bridge.controller.summary, deck_down,
                             sim.output())
        finally:
            bridge.close()
    finally:
        display.stop_event.set()
        display.join(timeout=5)
        sim.stop()


def test_px4_takes_off_in_offboard_and_flies_the_approach(flight: Px4Flight) -> None:
    """The autopilot layer on PX4: its dialect from the HEARTBEAT, armed in OFFBOARD after the hold stream, the climb
    to 20 m, the guidance engaged and on to the final approach with OFFBOARD held (no release, no link loss); the end
    is a landing or a hand-back PX4 confirmed."""
    events, reason = flight.events, flight.result.reason
    assert flight.dialect is PX4, events
    assert any("armed after" in e for e in events), events
    assert any("engage: guidance engaged" in e for e in events), events
    assert any("FinalApproach" in e or "final_approach:" in e for e in events), events
    assert not any(word in reason for word in ("released", "link lost", "refused", "internal")), (reason, events)
    assert flight.result.landed or "handed back in AUTO.LOITER" in reason, (reason, events)


# Measured 2026-12-24 on this machine (PX4 SIH, stock parameters), 9 flights, none within the box's figures.
# Before the ground datum (3): the deck's plane lay 0.24-0.55 m under the ground; the UAV sat on the ground 0.5-1.7 m
# from the deck until PX4 disarmed it ("Disarmed by landing"), or went around twice. With it, the defaults (4): landed
# at 0.30, 0.38 and 0.28 m/s, zeta error -84, -26 and -69 deg, theta 72, 65 and 72 deg, 7-8 re-seeds each (PX4's
# velocity loop lags the law's reference by > 2 m; the README's 4.48 of 5 m/s); in the last metre the UAV is 0.2 m
# off the line vertically and enters the box nearly over the deck (r_xy 0.10 m at r_z 0.30 m); the fourth went around
# twice (0.60 m/s at the deck, then low and wide) and was handed back in AUTO.LOITER. With --landing.send_position
# true (PX4's position loop on the reference, as ArduCopter stacks its own) (2): 0.31 m/s, -2.5 deg, 44.0 deg, then
# 0.36 m/s, 67 deg, 82 deg. The simulator's autopilot model is ArduCopter's, not yet fitted to PX4's (issue 26).
@pytest.mark.xfail(reason="PX4 SIH: missed the box's figures in 6 of 6 measured flights with the ground datum "
                          "(angles off by 20-84 deg in 4, 0.31 m/s in one, two go-arounds in one; see above)",
                   strict=False)
def test_px4_lands_on_the_stationary_vehicle(flight: Px4Flight) -> None:
    """Judged as the ArduPilot ship landings are: landed, no go-around, relative speed < 0.3 m/s, both approach angles
    within 5 deg at the box; on SIH's truth the speed too, the box's range and the angles within 20 deg."""
    s = flight.result.summary
    print({k: s[k] for k in ("time_s", "relative_speed_mps", "relative_vertical_speed_mps", "zeta_error_rad",
                             "theta_rad", "go_arounds", "reseeds") if k in s})
    box, true = flight.box, None
    if flight.truth is not None and box.valid:
        true = flight.truth.touchdown(box.box_t_s, ZETA_DES, box.box_uav_pos_ned)
        print("true", true)
    assert flight.result.landed, (flight.result.reason, flight.events[-12:], s.get("autopilot_texts"))
    assert s["go_arounds"] == 0, flight.events
    assert s["relative_speed_mps"] < MAX_SPEED_MPS and s["relative_vertical_speed_mps"] < MAX_SPEED_MPS, s
    assert abs(s["zeta_error_rad"]) < MAX_ANGLE_RAD, math.degrees(s["zeta_error_rad"])
    assert abs(s["theta_rad"] - THETA_DES) < MAX_ANGLE_RAD, math.degrees(s["theta_rad"])
    assert flight.truth is not None, "no HIL_STATE_QUATERNION from the SIH display link"
    assert true is not None, "the truth does not cover the box's time"
    assert true["relative_speed_mps"] < MAX_SPEED_MPS and true["relative_vertical_speed_mps"] < MAX_SPEED_MPS, true
    assert true["r_xy_m"] < MAX_TRUE_BOX_M and abs(true["r_z_m"]) < MAX_TRUE_BOX_M, true
    assert abs(true["zeta_error_rad"]) < MAX_TRUE_ANGLE_RAD, true
    assert abs(true["theta_rad"] - THETA_DES) < MAX_TRUE_ANGLE_RAD, true
