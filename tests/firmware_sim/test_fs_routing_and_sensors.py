"""firmware_sim's links route another component's messages as ArduPilot's MAVLink_routing does (a companion's
STATUSTEXT and NAMED_VALUE_FLOAT reach a ground station on another link), and its sensors (the core's camera, RTK
baseline and GNSS error models) send LANDING_TARGET and GPS_RTK computed from its truth."""

from __future__ import annotations

import math
import time

import numpy as np
from pymavlink import mavutil


def drain(conn, seconds: float) -> list:  # type: ignore[no-untyped-def]
    """Every message on conn for seconds of wall time, heartbeating (a link that has not spoken gets nothing)."""
    out, end, next_hb = [], time.monotonic() + seconds, 0.0
    while time.monotonic() < end:
        if time.monotonic() >= next_hb:
            conn.mav.heartbeat_send(6, 8, 0, 0, 0)  # MAV_TYPE_GCS, MAV_AUTOPILOT_INVALID
            next_hb = time.monotonic() + 0.2
        msg = conn.recv_match(blocking=True, timeout=0.05)
        if msg is not None and msg.get_type() != "BAD_DATA":
            out.append(msg)
    return out


def test_a_companions_broadcasts_reach_the_other_links_and_commands_for_the_autopilot_do_not(fsim) -> None:
    sim = fsim("--tcp", "127.0.0.1:0", "--tcp", "127.0.0.1:0")
    urls = [line.split("firmware_sim: ")[1] for line in sim.lines if line.startswith("firmware_sim: tcp:")]
    assert len(urls) == 3, sim.lines
    companion = sim.mav  # the first link, as the bridge
    gcs = mavutil.mavlink_connection(urls[1], source_system=255, source_component=190, retries=3)
    silent = mavutil.mavlink_connection(urls[2], source_system=254, source_component=190, retries=3)
    try:
        companion.mav.srcSystem, companion.mav.srcComponent = 1, 191
        drain(gcs, 0.5)  # the ground station speaks first: its route is learnt
        for _ in range(3):
            companion.mav.heartbeat_send(18, 8, 0, 0, 4)  # MAV_TYPE_ONBOARD_CONTROLLER
            companion.mav.statustext_send(5, b"landguide: FinalApproach (BoxReached)", 0, 0)
            companion.mav.named_value_float_send(1234, b"lg_rxy", 3.5)
            companion.mav.command_long_send(1, 1, 400, 0, 0, 0, 0, 0, 0, 0, 0)  # disarm: for the autopilot only
            time.sleep(0.1)
        got = drain(gcs, 1.0)
        from_companion = [m for m in got if (m.get_srcSystem(), m.get_srcComponent()) == (1, 191)]
        kinds = {m.get_type() for m in from_companion}
        assert {"STATUSTEXT", "NAMED_VALUE_FLOAT", "HEARTBEAT"} <= kinds, kinds
        assert "COMMAND_LONG" not in kinds
        text = next(m for m in from_companion if m.get_type() == "STATUSTEXT")
        assert text.text == "landguide: FinalApproach (BoxReached)" and text.severity == 5
        value = next(m for m in from_companion if m.get_type() == "NAMED_VALUE_FLOAT")
        assert value.name == "lg_rxy" and value.value == 3.5
        # a link that never spoke has no route: only the HEARTBEAT comes (handle_heartbeat sends to every link)
        heard = []
        end = time.monotonic() + 0.5
        while time.monotonic() < end:
            msg = silent.recv_match(blocking=True, timeout=0.05)
            if msg is not None and (msg.get_srcSystem(), msg.get_srcComponent()) == (1, 191):
                heard.append(msg.get_type())
        assert "STATUSTEXT" not in heard and "NAMED_VALUE_FLOAT" not in heard
        assert sim.state()["forwarded"] > 0
    finally:
        gcs.close()
        silent.close()


def test_the_camera_sends_landing_target_of_the_true_vector(fsim) -> None:
    """LANDING_TARGET from component 100, angles in ArduPilot's convention: the vector they give, times the
    distance, rotated by the ATTITUDE reported, is the true vector copter -> deck within the camera's noise."""
    sim = fsim("--camera", "autopilot", "--camera.noise_sigma_m", "0", "--camera.noise_per_m", "0",
               "--camera.latency_s", "0", "--target", "paper-sitl-stationary", "--target-offset-m", "3,2")
    sim.takeoff(8.0)
    sim.request(30, 50)
    msgs = [m for _, m in sim.collect(1.0)]
    targets = [m for m in msgs if m.get_type() == "LANDING_TARGET"]
    assert targets and all((m.get_srcSystem(), m.get_srcComponent()) == (1, 100) for m in targets)
    st = sim.state()
    att = [m for m in msgs if m.get_type() == "ATTITUDE"][-1]
    lt = targets[-1]
    assert lt.frame == mavutil.mavlink.MAV_FRAME_BODY_FRD and lt.position_valid == 0
    unit = np.array([-math.tan(lt.angle_y), math.tan(lt.angle_x), 1.0])
    body = unit / np.linalg.norm(unit) * lt.distance
    cr, sr, cp, sp, cy, sy = (f(a) for a in (att.roll, att.pitch, att.yaw) for f in (math.cos, math.sin))
    rot = np.array([[cp * cy, sr * sp * cy - cr * sy, cr * sp * cy + sr * sy],
                    [cp * sy, sr * sp * sy + cr * cy, cr * sp * sy - sr * cy], [-sp, sr * cp, cr * cp]])
    true = np.array(st["ship_pos_ned"]) - np.array(st["pos_ned"])
    assert np.allclose(rot @ body, true, atol=0.3), (rot @ body, true)  # a second of the ship's motion at most
    sim.ctl.ok(cmd="sensor", name="camera", on=False)
    sim.collect(0.3)
    assert not [m for _, m in sim.collect(1.0) if m.get_type() == "LANDING_TARGET"]


def test_the_rtk_baseline_and_the_gnss_bias(fsim) -> None:
    """GPS_RTK on its own UDP port: NED, base on the deck (deck -> copter), within its noise of the truth; the
    copter's reported position carries its GNSS bias, the control channel says how much."""
    sim = fsim("--rtk", "udp:127.0.0.1:0", "--rtk.sigma_m", "0", "--rtk.sigma_d_m", "0", "--rtk.latency_s", "0",
               "--gnss.bias_sigma_m", "2", "--gnss.bias_tau_s", "1e5", "--target", "paper-sitl-stationary",
               "--target-offset-m", "5,1")  # a bias that stays put while the test reads it
    url = sim._wait_line("rtk:")
    rtk = mavutil.mavlink_connection("udpout:" + url.removeprefix("udp:"), source_system=1, source_component=191)
    try:
        got = [m for m in drain(rtk, 1.0) if m.get_type() == "GPS_RTK"]
        assert got and got[-1].baseline_coords_type == 1 and got[-1].iar_num_hypotheses == 1
        st = sim.state()
        baseline = np.array([got[-1].baseline_a_mm, got[-1].baseline_b_mm, got[-1].baseline_c_mm]) / 1000.0
        true = np.array(st["pos_ned"]) - np.array(st["ship_pos_ned"])
        assert np.allclose(baseline, true, atol=0.05), (baseline, true)
        bias = np.array(st["gnss_error_ned"])
        assert np.linalg.norm(bias[:2]) > 0.1  # drawn from its steady distribution, 2 m per axis
        sim.request(32, 20)  # LOCAL_POSITION_NED
        local = sim.wait("LOCAL_POSITION_NED", 2.0)
        st = sim.state()
        reported = np.array([local.x, local.y, local.z])
        assert np.allclose(reported - np.array(st["pos_ned"]), st["gnss_error_ned"], atol=0.05)
    finally:
        rtk.close()
