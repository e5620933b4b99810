"""Every failsafe of the bridge under firmware_sim's faults, asserting the vehicle's true state afterwards (from
firmware_sim's control channel), what was sent (from the session's tlog) and the record."""

from __future__ import annotations

import math
import threading
import time

import numpy as np
import pytest

from pymavlink import mavutil

import landguide as lg
from landguide.bridge.fly import Bridge
from landguide.bridge.options import FlyOptions

ML = mavutil.mavlink
FAULT_T_S = 25.0  # simulated seconds after boot: take-off done (about 14 s), the approach under way
GUIDED, LOITER = 4, 5


def setpoints(messages):  # type: ignore[no-untyped-def]
    return [m for m in messages if m.get_type() == "SET_POSITION_TARGET_LOCAL_NED"]


def assert_handed_back_hovering(flight, min_alt_m: float = 3.0) -> None:  # type: ignore[no-untyped-def]
    s = flight.final_state
    assert s["mode_name"] == "LOITER" and s["armed"], s
    assert -s["pos_ned"][2] > min_alt_m, s


def test_stale_target_holds_then_resumes_and_lands(fly) -> None:  # type: ignore[no-untyped-def]
    flight = fly("paper-sitl-straight", faults=((FAULT_T_S, {"cmd": "target_outage", "duration_s": 2.5}),))
    assert flight.result.landed, flight.result.reason
    assert flight.events("hold") and flight.events("resume")
    # While holding, the setpoints are a hold: zero velocity and acceleration.
    holds = [m for m in setpoints(flight.tlog()) if (m.vx, m.vy, m.vz, m.afx, m.afy, m.afz) == (0,) * 6]
    assert len(holds) > 20


def test_stale_target_for_too_long_hands_back(fly) -> None:  # type: ignore[no-untyped-def]
    flight = fly("paper-sitl-straight", faults=((FAULT_T_S, {"cmd": "target_outage", "duration_s": 60}),))
    assert not flight.result.landed and "stale target" in flight.result.reason
    assert_handed_back_hovering(flight)
    assert flight.events("hand_back")
    messages = flight.tlog()
    last_setpoint = max(i for i, m in enumerate(messages) if m.get_type() == "SET_POSITION_TARGET_LOCAL_NED")
    hand_back = max(i for i, m in enumerate(messages) if m.get_type() == "SET_MODE")
    assert last_setpoint < hand_back  # nothing sent after handing back


def test_stale_uav_telemetry_stops_the_setpoints_then_resumes(fly) -> None:  # type: ignore[no-untyped-def]
    flight = fly("paper-sitl-straight", faults=((FAULT_T_S, {"cmd": "position_outage", "duration_s": 2.0}),))
    assert flight.result.landed, flight.result.reason
    assert "stale UAV telemetry" in flight.events("stale_uav")[0]["text"] and flight.events("resume")
    # From stale_uav_s after the last position report before the gap until the first one after it: nothing sent.
    messages = flight.tlog()
    times = [(m._timestamp, m.get_type()) for m in messages
             if m.get_type() in ("LOCAL_POSITION_NED", "SET_POSITION_TARGET_LOCAL_NED")]
    positions = [t for t, kind in times if kind == "LOCAL_POSITION_NED"]
    gaps = [(a, b) for a, b in zip(positions, positions[1:]) if b - a > 1.0 / 3.0]  # > 1 simulated s
    assert len(gaps) == 1
    start, end = gaps[0]
    quiet_from = start + 0.5 / 3.0 + 0.02
    assert not [t for t, kind in times if kind == "SET_POSITION_TARGET_LOCAL_NED" and quiet_from < t < end]


def test_link_loss_stops_then_resumes_on_reconnection(fly) -> None:  # type: ignore[no-untyped-def]
    flight = fly("paper-sitl-straight", faults=((FAULT_T_S, {"cmd": "link_outage", "duration_s": 4.0}),))
    assert flight.result.landed, flight.result.reason
    assert flight.events("stale_uav") and flight.events("resume")


def test_long_link_loss_ends_the_flight_and_the_autopilot_stops_the_vehicle(fly) -> None:  # type: ignore
    flight = fly("paper-sitl-straight", faults=((FAULT_T_S, {"cmd": "link_outage", "duration_s": 60}),),
                 reconnect_timeout_s=8.0, hand_back_window_s=5.0)
    assert not flight.result.landed and "link lost" in flight.result.reason
    assert "did not come back within 5 s" in flight.result.reason
    # Copter's pos-vel-accel controller moves its target on along the last velocity and acceleration for GUID_TIMEOUT
    # (3 s), then zeroes them and holds the position it reached: the vehicle comes to a stop there, in GUIDED.
    deadline = time.monotonic() + 10.0  # wall seconds: 30 simulated at the tests' speedup
    while np.linalg.norm((s := flight.sim.state())["vel_ned"]) > 0.2 and time.monotonic() < deadline:
        time.sleep(0.1)
    assert s["mode_name"] == "GUIDED" and s["armed"]
    assert np.linalg.norm(s["vel_ned"]) < 0.2 and -s["pos_ned"][2] > 3.0


def test_a_link_back_after_the_guidance_ended_gets_the_vehicle_handed_back(fly) -> None:  # type: ignore
    """Issue 11, row 13: after a link loss longer than reconnect_timeout_s the bridge exited and the vehicle was left
    armed in GUIDED with no commander. It now waits hand_back_window_s for the link and hands back when it returns."""
    flight = fly("paper-sitl-straight", faults=((FAULT_T_S, {"cmd": "link_outage", "duration_s": 25}),),
                 reconnect_timeout_s=8.0, hand_back_window_s=60.0)
    assert not flight.result.landed
    assert "the link came back, handed back in LOITER" in flight.result.reason, flight.result.reason
    assert_handed_back_hovering(flight)
    messages = flight.tlog()
    last_setpoint = max(i for i, m in enumerate(messages) if m.get_type() == "SET_POSITION_TARGET_LOCAL_NED")
    first_hand_back = min(i for i, m in enumerate(messages) if m.get_type() == "SET_MODE" and m.custom_mode == LOITER)
    assert last_setpoint < first_hand_back  # nothing flown after the outage: the guidance had ended


def test_a_pilot_mode_change_releases_control_at_once_and_for_good(fly) -> None:  # type: ignore[no-untyped-def]
    flight = fly("paper-sitl-straight", faults=((FAULT_T_S, {"cmd": "pilot_mode", "mode": "LOITER"}),))
    assert not flight.result.landed and "control released" in flight.result.reason
    messages = flight.tlog()
    first_loiter = next(i for i, m in enumerate(messages)
                        if m.get_type() == "HEARTBEAT" and m.get_srcSystem() == 1 and m.get_srcComponent() == 1
                        and m.custom_mode == LOITER)
    sent_after = [m for m in messages[first_loiter:]
                  if m.get_type() in ("SET_POSITION_TARGET_LOCAL_NED", "SET_MODE", "COMMAND_LONG")]
    assert sent_after == []
    time.sleep(1.0)
    assert flight.sim.state()["mode_name"] == "LOITER"  # never taken back


def test_geofence_brakes_and_hands_back(fly) -> None:  # type: ignore[no-untyped-def]
    # The fence (8 m around where the guidance engaged) is smaller than the way to the vehicle (20 m).
    flight = fly("paper-sitl-straight", fence_radius_m=8.0)
    assert not flight.result.landed
    assert "geofence" in flight.result.reason or "outside the geofence" in flight.result.reason
    assert_handed_back_hovering(flight)
    home = np.zeros(2)
    assert np.linalg.norm(np.array(flight.final_state["pos_ned"][:2]) - home) < 8.0 + 6.0


@pytest.mark.parametrize("jump_m", [30.0, 6.0])
def test_a_gps_glitch_brakes_and_hands_back_at_once(fly, jump_m: float) -> None:  # type: ignore[no-untyped-def]
    """Issue 11, row 2: a 30 m GPS jump during the approach gave 101 re-seeds, 478 refused setpoints and a UAV that
    ran about 970 m to the fence; 5 m gave 273 re-seeds and two go-arounds. A jump in the reported position beyond
    what the UAV can move between two reports (landing.position_jump_m, 5 m) is caught by the controller's first
    supervisor (PositionJump: Aborted): brake, hand back, and say why, within a cycle or two."""
    flight = fly("paper-sitl-straight", faults=((FAULT_T_S, {"cmd": "gps_glitch", "north_m": jump_m,
                                                             "east_m": 0.0}),))
    assert not flight.result.landed and "position jumped" in flight.result.reason, flight.result.reason
    assert "handed back in LOITER" in flight.result.reason
    assert_handed_back_hovering(flight)
    assert flight.summary["reseeds"] <= 2 and flight.summary["setpoints_not_sent"] <= 2, flight.summary
    hand_back = flight.events("hand_back")[-1]["t_s"]
    assert hand_back < FAULT_T_S - 13.0, flight.summary["events"][-5:]  # engaged ~14 s after boot: within ~1 s
    s = flight.final_state
    assert math.hypot(s["pos_ned"][0], s["pos_ned"][1]) < 60.0, s  # not run off toward the fence


def test_a_bridge_held_up_between_waking_and_draining_sees_no_jump(fly, monkeypatch) -> None:  # type: ignore
    """CI, 2026-12-22: the loaded machine held the bridge up about 0.4 s (wall) after a cycle had read its time and
    before it read the link. The reports that came meanwhile were newer than the cycle's time; their age was clamped
    to 0, so the controller judged 1.2 s of flight as 0.04 s apart: "position jumped 5.6 m", handed back. A cycle's
    time is now read after its messages, so no report is newer than the cycle that uses it."""
    from landguide.bridge import loop

    wait, cycles = loop.Deadline.wait, [0]

    def held_up(self):  # type: ignore[no-untyped-def]
        out = wait(self)
        cycles[0] += 1
        if cycles[0] % 300 == 0:  # every 5 s of the landing: 0.5 s wall, 1.5 s simulated, about 6 m flown
            time.sleep(0.5)
        return out

    monkeypatch.setattr(loop.Deadline, "wait", held_up)
    flight = fly("paper-sitl-straight")
    assert cycles[0] >= 300
    assert flight.result.landed, (flight.result.reason, flight.summary["events"])
    assert not flight.events("abort"), flight.events("abort")


def test_an_autopilot_that_restarts_mid_flight_is_a_lost_link_not_a_crash(fly) -> None:  # type: ignore
    """Issue 23, row 2: kill -9 firmware_sim at 22 s and start it again on the same port 3 s later: pymavlink's
    reconnection raised ConnectionRefusedError inside send(): "internal error", "hand-back NOT confirmed", rc 1.
    Now the transport's errors are a lost link: the bridge opens the link again, finds the autopilot restarted (on
    the ground, disarmed) and ends: nothing of the flight is left to fly or hand back."""
    restarted: list[float] = []

    def restart(sim) -> None:  # type: ignore[no-untyped-def]
        sim.at(22.0, lambda: (sim.kill_and_restart(3.0), restarted.append(time.time())))

    flight = fly("paper-sitl-straight", on_start=restart)
    assert restarted
    assert not flight.result.landed
    # Its HEARTBEAT (which has no clock) comes first: the restart shows as a vehicle disarmed in another mode.
    assert flight.result.reason in ("control released: mode changed to STABILIZE (disarmed)",
                                    "control released: the autopilot restarted (it reports STABILIZE, disarmed)"), \
        flight.result.reason
    notes = [e["text"] for e in flight.summary["events"] if e["kind"] == "note"]
    assert any("open again" in text for text in notes), notes
    state = flight.final_state
    assert not state["armed"] and state["on_ground"], state
    # Nothing was commanded to the new autopilot (the ship's stream may be asked for again: it restarted too).
    after = [m for m in flight.tlog() if m._timestamp > restarted[0] and
             (m.get_type() in ("SET_POSITION_TARGET_LOCAL_NED", "SET_MODE") or
              m.get_type() == "COMMAND_LONG" and m.target_system == 1)]
    assert not after, [m.to_dict() for m in after[:3]]


def test_a_tcp_reset_mid_flight_reconnects_and_lands(fly) -> None:  # type: ignore[no-untyped-def]
    """Issue 23, row 2: the TCP connection reset while the vehicle flies on (firmware_sim's tcp_reset): the bridge
    opens it again within a second, the telemetry is back within reconnect_timeout_s, and the landing resumes."""
    flight = fly("paper-sitl-straight", faults=((FAULT_T_S, {"cmd": "tcp_reset"}),))
    assert flight.result.landed, (flight.result.reason, flight.summary["events"])
    notes = [e["text"] for e in flight.summary["events"] if e["kind"] == "note"]
    assert any("open again" in text for text in notes), notes
    assert flight.events("resume"), flight.summary["events"]


def _second_autopilot(mavlink_from):  # type: ignore[no-untyped-def]
    """HEARTBEATs of a second ArduCopter, sysid 2, which answers nothing else: from the link's first moment, so
    they come before firmware_sim's own (sysid 1, once a second)."""
    mav = mavlink_from(2)

    def heartbeat() -> bytes:
        mav.heartbeat_send(ML.MAV_TYPE_QUADROTOR, ML.MAV_AUTOPILOT_ARDUPILOTMEGA, 81, 4, ML.MAV_STATE_ACTIVE)
        return mav.buf()

    return heartbeat


def _with_second_autopilot(proxy, mavlink_from) -> str:  # type: ignore[no-untyped-def]
    proxy.inject(_second_autopilot(mavlink_from), 0.2)
    return proxy.url


def test_two_autopilots_answering_are_refused_by_name(fly, link_proxy, mavlink_from) -> None:  # type: ignore
    """Issue 23, row 4: a second autopilot's HEARTBEAT (sysid 2) came before sysid 1's; the bridge locked onto sysid
    2, got no answers and tried to arm it for 120 s. Now two autopilots answering are refused, by name, at once."""
    flight = fly("paper-sitl-straight", via=lambda sim: _with_second_autopilot(link_proxy(sim), mavlink_from))
    assert flight.result.reason.startswith("autopilots sysid 1, 2 answer on tcp:"), flight.result.reason
    assert "--autopilot-sysid" in flight.result.reason
    assert not flight.final_state["armed"]


def test_the_autopilot_chosen_by_sysid_is_flown_and_the_other_named(fly, link_proxy, mavlink_from) -> None:  # type: ignore
    flight = fly("paper-sitl-straight", via=lambda sim: _with_second_autopilot(link_proxy(sim), mavlink_from), autopilot_sysid=1)
    assert flight.result.landed, (flight.result.reason, flight.summary["events"])
    warnings = [e["text"] for e in flight.events("warning")]
    assert any(text.startswith("autopilot sysid 2 answers on") for text in warnings), warnings


def test_a_hand_back_that_finds_the_link_down_waits_for_it(fly) -> None:  # type: ignore[no-untyped-def]
    """The fault campaign, seeds 34 and 53 (2026-12-22): a stop (SIGHUP) or another commander while the link was out
    ended in "hand-back to LOITER NOT confirmed (the vehicle reports GUIDED)": the vehicle left armed in GUIDED with
    nobody commanding it. A hand-back that cannot reach the vehicle is tried again when the link returns (within
    hand_back_window_s), and nothing else is sent meanwhile."""
    import os
    import signal

    def stop_during_the_outage(sim) -> None:  # type: ignore[no-untyped-def]
        sim.at(FAULT_T_S + 1.0, lambda: os.kill(os.getpid(), signal.SIGTERM))

    previous = signal.signal(signal.SIGTERM, lambda *_: None)  # a signal after the flight must not end the run
    try:
        flight = fly("paper-sitl-straight", faults=((FAULT_T_S, {"cmd": "link_outage", "duration_s": 6.0}),),
                     on_start=stop_during_the_outage)
    finally:
        signal.signal(signal.SIGTERM, previous)
    assert flight.result.reason == "stopped by SIGTERM: braked and handed back in LOITER", flight.result.reason
    notes = [e["text"] for e in flight.events("note")]
    assert any(text.startswith("hand-back to LOITER not confirmed: no HEARTBEAT") for text in notes), notes
    assert_handed_back_hovering(flight)


@pytest.mark.parametrize("at_s, duration_s", [(16.6, 13.53), (FAULT_T_S, 12.0)])
def test_a_link_outage_past_the_estimator_s_horizon(fly, at_s: float, duration_s: float) -> None:  # type: ignore
    """The fault campaign, seed 140 (2026-12-22): a 13.5 s link outage just before the engagement left the vehicle's
    newest fix older than the estimator's max_prediction_s (10 s), and LandingController.engage raised: an internal
    error. Mid-flight the same outage made resume raise when the UAV's telemetry came back before the ship's next
    fix. The bridge now engages, or resumes, only once the estimate is there again: within reconnect_timeout_s the
    landing goes on; an engagement that cannot be made hands back the vehicle the bridge took off."""
    flight = fly("paper-sitl-stationary", faults=((at_s, {"cmd": "link_outage", "duration_s": duration_s}),))
    assert "internal error" not in flight.result.reason, flight.result.reason
    assert flight.result.landed, (flight.result.reason, [e for e in flight.summary["events"] if e["kind"] != "param"])


def test_no_target_after_the_take_off_hands_the_vehicle_back(fly) -> None:  # type: ignore[no-untyped-def]
    """A flight that cannot start after the bridge's own take-off (here: a UDP feed that never sends) ended with the
    vehicle left hovering in GUIDED, nobody commanding it; it is the bridge's, so it is handed back."""
    from landguide.bridge.targets import UdpJsonTarget

    flight = fly("paper-sitl-straight", source=UdpJsonTarget("127.0.0.1", 0))
    assert flight.result.reason.startswith("no target (udp"), flight.result.reason
    assert flight.result.reason.endswith("within 20 s: handed back in LOITER"), flight.result.reason
    assert_handed_back_hovering(flight)


def test_low_and_wide_goes_around_then_hands_back(fly) -> None:  # type: ignore[no-untyped-def]
    # "Low" set above the whole flight (25 m) while the UAV is 20 m from the deck, well off a 45-degree line: go
    # around, retry once, hand back. (A shallow theta_des is not low and wide: the rule's range scales with
    # 1 / tan(theta_des), so a 3-degree approach flown on its line lands.)
    config = lg.GuidanceConfig(theta_des=math.pi / 4, zeta_des=0.0)
    flight = fly("paper-sitl-straight", guidance=config, landing={"retries": 1, "go_around_height_m": 25.0})
    assert not flight.result.landed and "retries used up" in flight.result.reason
    assert len(flight.events("go_around")) == 2 and flight.events("retry")
    assert_handed_back_hovering(flight, min_alt_m=4.0)


def _glitch_in_the_final_approach(sim, east_m: float = 2.0, within_m: float = 3.0) -> None:  # type: ignore
    """Once the UAV is within_m of the deck horizontally (the final approach begins at 4 m): the reported position
    jumps east_m east for 1 simulated second, then back (a jump under position_jump_m, so no runaway)."""
    def watch() -> None:
        deadline = time.monotonic() + 300
        while time.monotonic() < deadline and sim.proc.poll() is None:
            try:
                s = sim.state()
                if s["armed"] and math.dist(s["pos_ned"][:2], s["ship_pos_ned"][:2]) < within_m:
                    sim.control(cmd="gps_glitch", east_m=east_m)
                    until = s["t_s"] + 1.0
                    while sim.state()["t_s"] < until:
                        time.sleep(0.02)
                    sim.control(cmd="gps_glitch", east_m=0.0)
                    return
            except (OSError, ValueError, AssertionError):
                return
            time.sleep(0.02)
    threading.Thread(target=watch, daemon=True).start()


def test_a_final_approach_that_loses_its_line_goes_around_and_the_retry_lands(fly) -> None:  # type: ignore
    """The final approach gives up once the UAV is final_lost_m from its line's point (here a 2 m jump of the
    reported position) and goes around; the go-around flies back out along the approach's line to its retry point
    (go_around_back_m out, riding with the moving deck), and the retry lands, its angles judged at 1 m again. (The
    go-around used to climb straight up: the retry began above the deck, inside the 1 m at which the angles are
    judged, was 62.7 deg off there and went around again: retries used up, handed back.)"""
    flight = fly("paper-sitl-straight", on_start=_glitch_in_the_final_approach)
    assert flight.result.landed, (flight.result.reason, [e for e in flight.summary["events"] if e["kind"] != "param"])
    go_arounds = flight.events("go_around")
    assert len(go_arounds) == 1 and "the final approach lost its line" in go_arounds[0]["text"], go_arounds
    assert len(flight.events("retry")) == 1
    retry_s, go_around_s = flight.events("retry")[0]["t_s"], flight.events("go_around")[0]["t_s"]
    assert retry_s - go_around_s < 20.0
    # The retry began at its point, out on the line, and was judged at 1 m and at the box as a first approach is.
    s = flight.summary
    assert abs(s["zeta_error_at_1m_rad"]) < math.radians(12.0), math.degrees(s["zeta_error_at_1m_rad"])
    assert s["r_xy_m"] < 0.3 and abs(s["r_z_m"]) < 0.3 and s["relative_speed_mps"] < 0.3
    state = flight.final_state
    assert not state["armed"] and state["on_ground"]
    assert math.dist(state["pos_ned"][:2], state["ship_pos_ned"][:2]) < 0.3


def test_another_system_rewriting_guid_timeout_in_flight_is_another_commander(fly) -> None:  # type: ignore
    """Issue 11, row 13: two bridges on one autopilot did not notice each other (the second rewrote GUID_TIMEOUT
    while the first flew). The autopilot tells every link of a parameter set (PARAM_VALUE, as ArduPilot does), so a
    change of GUID_TIMEOUT or GUID_OPTIONS the bridge did not make stops it: braked and handed back, and said why.
    Here a second MAVLink connection (UDP) sets GUID_TIMEOUT to 0.5 s mid-approach."""
    from pymavlink import mavutil

    ml = mavutil.mavlink

    def second_commander(sim) -> None:  # type: ignore[no-untyped-def]
        def rewrite() -> None:
            other = mavutil.mavlink_connection("udpout:" + sim.links["udp"], source_system=200, source_component=191)
            try:
                for _ in range(5):
                    other.mav.heartbeat_send(ml.MAV_TYPE_ONBOARD_CONTROLLER, ml.MAV_AUTOPILOT_INVALID, 0, 0, 0)
                    other.mav.param_set_send(1, 1, b"GUID_TIMEOUT", 0.5, ml.MAV_PARAM_TYPE_REAL32)
                    time.sleep(0.1)
            finally:
                other.close()
        sim.at(FAULT_T_S, rewrite)

    flight = fly("paper-sitl-straight", sim_args=("--udp", "127.0.0.1:0"), on_start=second_commander)
    assert not flight.result.landed
    assert flight.result.reason.startswith("GUID_TIMEOUT changed from 3 to 0.5 by another system while the bridge "
                                           "flew (another commander?): handed back in LOITER"), flight.result.reason
    assert flight.events("foreign_commander")
    assert_handed_back_hovering(flight)
    messages = flight.tlog()
    last_setpoint = max(i for i, m in enumerate(messages) if m.get_type() == "SET_POSITION_TARGET_LOCAL_NED")
    hand_back = max(i for i, m in enumerate(messages) if m.get_type() == "SET_MODE")
    assert last_setpoint < hand_back


class Rival:
    """Another GUIDED commander on firmware_sim's UDP link (system 200): it can take the vehicle off and stream
    velocity-only setpoints (type_mask 0x0DC7) at 10 Hz of simulated time, as a second companion computer would."""

    def __init__(self, sim) -> None:  # type: ignore[no-untyped-def]
        from pymavlink import mavutil

        self.ml = mavutil.mavlink
        self.sim = sim
        self.m = mavutil.mavlink_connection("udpout:" + sim.links["udp"], source_system=200, source_component=191)
        self.stop = threading.Event()
        self.thread: threading.Thread | None = None
        self.first_setpoint_wall = math.inf  # time.time(), as the tlog stamps

    def hello(self) -> None:
        self.m.mav.heartbeat_send(self.ml.MAV_TYPE_ONBOARD_CONTROLLER, self.ml.MAV_AUTOPILOT_INVALID, 0, 0, 0)

    def take_off(self, alt_m: float = 15.0, timeout_s: float = 60.0) -> None:
        """GUIDED, armed, NAV_TAKEOFF to alt_m; returns once up there (firmware_sim's truth)."""
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            self.hello()
            state = self.sim.state()
            if state["mode"] != GUIDED:
                self.m.mav.set_mode_send(1, self.ml.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED, GUIDED)
            elif not state["armed"]:
                self.m.mav.command_long_send(1, 1, self.ml.MAV_CMD_COMPONENT_ARM_DISARM, 0, 1, 0, 0, 0, 0, 0, 0)
            elif -state["pos_ned"][2] < 1.0 and not state.get("landed_state") == 3:
                self.m.mav.command_long_send(1, 1, self.ml.MAV_CMD_NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, 0, alt_m)
            elif -state["pos_ned"][2] > alt_m - 0.5:
                return
            time.sleep(0.2)
        raise AssertionError(f"the rival did not take off: {self.sim.state()}")

    def stream(self, vel_ned: tuple[float, float, float], duration_s: float, speedup: float) -> None:
        """Velocity setpoints at 10 Hz (simulated) for duration_s (simulated), in a thread."""
        def run() -> None:
            end = time.monotonic() + duration_s / speedup
            self.first_setpoint_wall = time.time()
            while not self.stop.is_set() and time.monotonic() < end:
                self.hello()
                self.m.mav.set_position_target_local_ned_send(0, 1, 1, self.ml.MAV_FRAME_LOCAL_NED, 0x0DC7, 0, 0, 0,
                                                              *vel_ned, 0, 0, 0, 0, 0)
                time.sleep(0.1 / speedup)
        self.thread = threading.Thread(target=run, daemon=True)
        self.thread.start()

    def close(self) -> None:
        self.stop.set()
        if self.thread is not None:
            self.thread.join(timeout=5)
        self.m.close()


def test_another_component_streaming_setpoints_in_flight_is_another_commander(fly) -> None:  # type: ignore
    """Issue 11, row 13: another component sending GUIDED setpoints (without touching a parameter) while the bridge
    flies. ArduCopter reports the target it flies (POSITION_TARGET_LOCAL_NED): a report that is none of the bridge's
    setpoints moved on by itself is someone else's (bridge/echo.py). Here a second companion computer streams 1 m/s
    east at 10 Hz mid-approach: the bridge hands back and says why, within seconds."""
    rivals: list[Rival] = []

    def start(sim) -> None:  # type: ignore[no-untyped-def]
        rival = Rival(sim)
        rivals.append(rival)
        sim.at(FAULT_T_S, lambda: rival.stream((0.0, 1.0, 0.0), 10.0, sim.speedup))

    try:
        flight = fly("paper-sitl-straight", sim_args=("--udp", "127.0.0.1:0"), on_start=start)
    finally:
        for rival in rivals:
            rival.close()
    assert not flight.result.landed
    assert flight.result.reason.startswith("another component is sending GUIDED setpoints: the autopilot flies a "
                                           "target none of the bridge's setpoints explains"), flight.result.reason
    assert flight.result.reason.endswith("handed back in LOITER"), flight.result.reason
    assert len(flight.events("foreign_commander")) == 1
    echo = flight.summary["setpoint_echo"]
    assert echo["mismatches"] >= 2 and echo["matched"] > 50, echo
    assert_handed_back_hovering(flight)
    messages = flight.tlog()
    last_setpoint = max(i for i, m in enumerate(messages) if m.get_type() == "SET_POSITION_TARGET_LOCAL_NED")
    hand_back = min(i for i, m in enumerate(messages) if m.get_type() == "SET_MODE" and i > last_setpoint)
    # Seen within 6 simulated seconds of the rival's first setpoint. Measured in six flights: 0.3-1.9 s. A report
    # shows the rival's setpoint only in the 1/60 s until the bridge's next one replaces it: at 13 Hz about two
    # reports a second do, and two are needed (P(slower than 6 s) ~ 3e-5).
    detected_s = (messages[hand_back]._timestamp - rivals[0].first_setpoint_wall) * flight.sim.speedup
    assert 0 < detected_s < 6.0, detected_s


@pytest.mark.parametrize("rival_streams", [True, False], ids=["rival-streaming", "rival-gone-quiet"])
def test_engage_refuses_a_vehicle_another_component_streams_to(fly, rival_streams: bool) -> None:  # type: ignore
    """Issue 11, row 13, before the first setpoint: --engage on a vehicle another component flies in GUIDED. While
    that component streams a velocity, the reports show a velocity target that outlives GUID_TIMEOUT (3 s): the
    bridge refuses to engage and leaves the vehicle alone (no setpoint, no mode change). Once it has gone quiet,
    GUID_TIMEOUT zeroes the target and the bridge engages and lands."""
    rivals: list[Rival] = []

    def start(sim) -> None:  # type: ignore[no-untyped-def]
        rival = Rival(sim)
        rivals.append(rival)
        rival.take_off(20.0)
        if rival_streams:
            rival.stream((0.5, 0.0, 0.0), 60.0, sim.speedup)

    try:
        flight = fly("paper-sitl-straight", sim_args=("--udp", "127.0.0.1:0"), on_start=start, takeoff=None,
                     engage=True)
    finally:
        for rival in rivals:
            rival.close()
    messages = flight.tlog()
    if rival_streams:
        assert not flight.result.landed
        assert flight.result.reason == ("another component is sending GUIDED setpoints: the GUIDED target changed "
                                        "before the bridge sent a setpoint: a velocity target kept beyond "
                                        "GUID_TIMEOUT (3 s): not engaged, the vehicle left as it was"), \
            flight.result.reason
        assert not setpoints(messages)
        assert not [m for m in messages if m.get_type() == "SET_MODE"]
        assert flight.final_state["mode"] == GUIDED and flight.final_state["armed"]
    else:
        assert flight.result.landed, (flight.result.reason, flight.summary["events"])
        echo = flight.summary["setpoint_echo"]
        assert echo["mismatches"] == 0 and echo["matched"] > 50, echo


def test_non_finite_or_out_of_envelope_setpoints_are_never_sent(firmware_sim, tmp_path) -> None:  # type: ignore
    sim = firmware_sim("--no-ship")
    bridge = Bridge(FlyOptions(connect=sim.url, speedup=3, record=str(tmp_path)))
    try:
        bridge.setup()
        sup = bridge.supervisor
        sup.in_control = True
        z = np.zeros(3)
        # The envelope (finite, the speeds, the acceleration) is the controller's (its offer; the Brake it sends
        # instead: tests/python/test_landing_controller.py); the bridge refuses a non-finite position, one outside
        # the fence, and anything while not in control.
        for pos in (np.array([0, 0, math.inf]), np.array([math.nan, 0, -10]), np.array([5000.0, 0, -10])):
            assert not sup.send(pos, z, z)
        assert sup.refusal(np.array([5000.0, 0, -10])) == "position outside the geofence"
        assert sup.refusal(None) == "" and sup.refusal(np.array([1.0, 0, -10])) == ""
        sup.in_control = False
        assert not sup.send(None, np.array([1.0, 0, 0]), z) and sup.last_refusal == "not in control"
        assert sup.not_sent == 4
    finally:
        bridge.record.close()
        bridge.close()
    from pymavlink import mavutil

    log = mavutil.mavlink_connection(str(tmp_path / "session.tlog"))
    kinds = set()
    while (msg := log.recv_match()) is not None:
        kinds.add(msg.get_type())
    log.close()
    assert "HEARTBEAT" in kinds and "SET_POSITION_TARGET_LOCAL_NED" not in kinds


def test_guid_timeout_is_checked_and_set_only_with_consent(firmware_sim, tmp_path) -> None:  # type: ignore
    sim = firmware_sim("--no-ship")
    for consent, expect in ((None, "warning"), (0.5, "param")):
        bridge = Bridge(FlyOptions(connect=sim.url, speedup=3, set_guid_timeout=consent))
        try:
            bridge.setup()
            kinds = [e["kind"] for e in bridge.record.events if "GUID_TIMEOUT" in e["text"]]
            assert kinds == [expect]
        finally:
            bridge.close()
    bridge = Bridge(FlyOptions(connect=sim.url, speedup=3))
    try:
        bridge.setup()  # reads it back, and no warning now
        assert bridge.link.params["GUID_TIMEOUT"] == pytest.approx(0.5)
        assert not [e for e in bridge.record.events if "GUID_TIMEOUT" in e["text"]]
    finally:
        bridge.close()


def test_guid_options_bit4_is_set_only_with_consent_and_restored(firmware_sim, tmp_path) -> None:  # type: ignore
    sim = firmware_sim("--no-ship")
    bridge = Bridge(FlyOptions(connect=sim.url, speedup=3))
    try:
        bridge.setup()  # no consent: read, reported, left as it is
        texts = [(e["kind"], e["text"]) for e in bridge.record.events if "GUID_OPTIONS" in e["text"]]
        assert len(texts) == 1 and texts[0][0] == "param" and "--set-guid-no-pos-xy" in texts[0][1]
        assert bridge.link.get_param("GUID_OPTIONS") == 0
        assert bridge.link.set_param("GUID_OPTIONS", 1.0) == 1  # another bit of the user's own, to keep
    finally:
        bridge.close()
    # With consent, for a whole flight (it ends without a target): bit 4 set, the user's bit kept, 1 put back after.
    bridge = Bridge(FlyOptions(connect=sim.url, speedup=3, takeoff=5.0, set_guid_no_pos_xy=True,
                               record=str(tmp_path / "f"), figures=False))
    try:
        result = bridge.fly()
        assert not result.landed
        texts = [e["text"] for e in bridge.record.events if "GUID_OPTIONS" in e["text"]]
        assert texts[0].startswith("GUID_OPTIONS set to 17 for the flight") and texts[-1] == "GUID_OPTIONS restored to 1"
        assert bridge.link.get_param("GUID_OPTIONS") == 1
    finally:
        bridge.close()


def test_signed_link(fly, firmware_sim) -> None:  # type: ignore[no-untyped-def]
    key = bytes(range(32))
    flight = fly("paper-sitl-stationary", sim_args=("--signing-key", key.hex()), signing_key=key.hex())
    assert flight.result.landed, flight.result.reason
    # Without the key nothing we send is accepted: the flight does not start.
    sim = firmware_sim("--no-ship", "--signing-key", key.hex())
    bridge = Bridge(FlyOptions(connect=sim.url, speedup=3, takeoff=10.0))
    try:
        result = bridge.fly()
    finally:
        bridge.close()
    # Issue 11, row 12: that said "GUID_TIMEOUT not confirmed" (or that GUIDED was refused); a wrong key said "no
    # heartbeat within 30 s" while heartbeats arrived. Each now says what is wrong, and the flight does not start.
    assert not result.landed and result.reason == (
        "the autopilot requires signing: its messages are signed and it answers no unsigned command (give its "
        "--signing-key)"), result.reason
    assert not sim.state()["armed"]
    bridge = Bridge(FlyOptions(connect=sim.url, speedup=3, takeoff=10.0, signing_key=bytes(32).hex()))
    started = time.monotonic()
    try:
        result = bridge.fly()
    finally:
        bridge.close()
    assert not result.landed and "heartbeats arrive" in result.reason and "fail the signature check" in \
        result.reason and "--signing-key is not the autopilot's" in result.reason, result.reason
    assert time.monotonic() - started < 40.0 and not sim.state()["armed"]
