"""Faults injected through the control channel: loss, latency, corruption, link outage, ground-vehicle outage,
GPS glitch, reboot."""

from __future__ import annotations

import json
import math
import subprocess
import sys
import time

import pytest


def count(sim, msg_type, seconds, src=1, tick=None):
    got = sim.collect(seconds, tick=tick, tick_s=1.0)
    return sum(1 for _, m in got if m.get_type() == msg_type and m.get_srcSystem() == src)


def test_loss_drops_a_fraction(sim):
    sim.request(30, 20)
    sim.sleep(0.5)
    base = count(sim, "ATTITUDE", 5.0)
    assert base > 80
    assert sim.ctl.ok(cmd="fault", name="loss", value=0.5)
    lossy = count(sim, "ATTITUDE", 5.0)
    assert 0.3 * base < lossy < 0.7 * base, f"loss 0.5: {lossy} of {base}"
    sim.ctl.ok(cmd="fault", name="loss", value=0.0)
    sim.sleep(0.3)
    again = count(sim, "ATTITUDE", 5.0)
    assert again > 0.9 * base, f"after loss 0: {again} of {base}"


def test_loss_option(fsim):
    sim = fsim("--loss", "0.4", "--seed", "3")
    sim.request(30, 20, tries=10)
    sim.request(33, 20, tries=10)
    sim.sleep(0.5)
    t0 = sim.t()
    got = sim.collect(6.0)
    span = sim.t() - t0
    n = sum(1 for _, m in got if m.get_type() in ("ATTITUDE", "GLOBAL_POSITION_INT") and m.get_srcSystem() == 1)
    sent = 40 * span
    assert 0.4 * sent < n < 0.8 * sent, f"--loss 0.4 delivered {n} of about {sent:.0f}"


def rtt_sim(sim, ml):
    t0 = sim.t()
    sim.send_command(ml.MAV_CMD_REQUEST_MESSAGE, 2)
    ack = sim.wait("COMMAND_ACK", 20.0, cond=lambda a: a.command == ml.MAV_CMD_REQUEST_MESSAGE)
    assert ack is not None, "no ACK"
    return sim.t() - t0


def test_latency_delays_messages(sim, ml):
    sim.heartbeat_of()
    base = min(rtt_sim(sim, ml) for _ in range(3))
    assert base < 0.3, f"round trip {base:.3f} simulated s without latency"
    sim.request(30, 10)
    sim.ctl.ok(cmd="fault", name="latency_ms", value=1000)
    sim.sleep(0.2)
    delayed = rtt_sim(sim, ml)
    assert delayed >= 0.8, f"round trip {delayed:.3f} simulated s with 1000 ms latency"
    assert delayed <= 2 * 1.0 * sim.speedup + 1.0
    sim.sleep(2.0)
    n = count(sim, "ATTITUDE", 4.0)
    assert n > 30, f"latency should delay, not drop: {n} ATTITUDE in 4 s at 10 Hz"
    sim.ctl.ok(cmd="fault", name="latency_ms", value=0)
    sim.sleep(3.0)
    assert rtt_sim(sim, ml) < 0.3


def test_corrupt_bytes_fail_crc(sim):
    sim.request(30, 20)
    sim.request(33, 20)
    sim.sleep(0.5)
    e0 = sim.mav.mav.total_receive_errors
    good = count(sim, "ATTITUDE", 3.0)
    assert sim.mav.mav.total_receive_errors == e0, "receive errors without corruption"
    sim.ctl.ok(cmd="fault", name="corrupt", value=0.3)
    bad = count(sim, "ATTITUDE", 5.0)
    errors = sim.mav.mav.total_receive_errors - e0
    assert errors > 5, f"only {errors} receive errors with corrupt 0.3"
    assert 0 < bad < 5.0 / 3.0 * good, f"{bad} good ATTITUDE under corruption ({good} in 3 s before)"
    sim.ctl.ok(cmd="fault", name="corrupt", value=0.0)
    sim.sleep(0.5)
    e1 = sim.mav.mav.total_receive_errors
    assert count(sim, "ATTITUDE", 2.0) > 30
    assert sim.mav.mav.total_receive_errors - e1 <= 1


def gaps(times):
    return [(b - a, a) for a, b in zip(times, times[1:])]


def test_link_outage(sim, consts):
    sim.request(30, 10)
    sim.sleep(1.0)
    mark = len(sim.log)
    sim.ctl.ok(cmd="link_outage", duration_s=3.0)
    w0, t0 = time.monotonic(), sim.t()
    sim.send_set_mode(consts.GUIDED)                       # lost: nothing goes in during an outage
    seen = []

    def resumed(m):
        if m.get_type() == "ATTITUDE" and m.get_srcSystem() == 1:
            seen.append((time.monotonic(), sim.t_est()))
        return len(seen) >= 10 and seen[-10][1] - t0 > 2.0
    # an outage counted in wall seconds would last 3 * speedup simulated s: wait long enough for both
    sim.run(3.0 * sim.speedup + 6.0, until=resumed)
    assert len(seen) >= 10, f"traffic did not resume ({len(seen)} ATTITUDE after the outage began)"
    walls = [w0] + [w for w, _ in seen]
    sims = [t0] + [t for _, t in seen]
    i = max(range(len(sims) - 1), key=lambda k: sims[k + 1] - sims[k])
    g_sim, g_wall = sims[i + 1] - sims[i], walls[i + 1] - walls[i]
    assert g_sim >= 2.4, f"largest ATTITUDE gap {g_sim:.2f} simulated s for a 3 s outage"
    assert g_sim <= 4.5 or 2.4 <= g_wall <= 4.5, f"gap {g_sim:.2f} simulated s / {g_wall:.2f} wall s for 3 s"
    assert mark < len(sim.log)
    assert sim.mode() == consts.STABILIZE, "a SET_MODE sent during the outage took effect"


def test_target_outage(sim):
    sim.heartbeat()
    sim.request(30, 10)
    sim.sleep(1.0)
    assert sim.wait("GLOBAL_POSITION_INT", 2.0, src=17) is not None
    mark = len(sim.log)
    sim.ctl.ok(cmd="target_outage", duration_s=3.0)
    t0 = sim.t()
    sim.collect(7.0, tick=lambda t: sim.heartbeat(), tick_s=1.0)
    ship = [t for _, t, m in sim.log[mark:] if m.get_srcSystem() == 17]
    veh = [t for _, t, m in sim.log[mark:] if m.get_srcSystem() == 1 and m.get_type() == "ATTITUDE"]
    g_ship = max(g for g, _ in gaps([t0] + ship)) if ship else 0
    assert ship, "ship messages did not resume after the target outage"
    assert 2.4 <= g_ship <= 4.5, f"ship gap {g_ship:.2f} s for a 3 s target outage"
    g_veh = max(g for g, _ in gaps([t0] + veh))
    assert g_veh < 0.6, f"the vehicle's own messages stopped too ({g_veh:.2f} s gap)"
    assert [t for t in ship if t > t0 + 3.0], "ship traffic did not resume"


def test_gps_glitch_jumps_reported_position(sim, consts):
    sim.wait_ekf()
    sim.request(24, 10)
    sim.request(33, 10)
    sim.sleep(1.0)
    g0 = sim.must("GPS_RAW_INT")
    p0 = sim.must("GLOBAL_POSITION_INT")
    true0 = sim.state()["pos_ned"]
    mark = len(sim.log)
    sim.ctl.ok(cmd="gps_glitch", north_m=50.0, east_m=-20.0)
    sim.sleep(3.0)
    best = None
    for m in sim.logged(mark, "GPS_RAW_INT") + sim.logged(mark, "GLOBAL_POSITION_INT"):
        ref = g0 if m.get_type() == "GPS_RAW_INT" else p0
        dn, de = consts.ne_offset_m(ref.lat / 1e7, ref.lon / 1e7, m.lat / 1e7, m.lon / 1e7)
        if best is None or abs(dn - 50) + abs(de + 20) < abs(best[0] - 50) + abs(best[1] + 20):
            best = (dn, de)
    assert best is not None
    assert abs(best[0] - 50) < 10 and abs(best[1] + 20) < 10, f"reported jump {best} for a (50, -20) m glitch"
    true1 = sim.state()["pos_ned"]
    assert math.dist(true0, true1) < 1.0, "the glitch moved the true position"


def test_reboot(sim, ml, consts):
    assert sim.set_mode(consts.GUIDED)
    sim.arm()
    sim.heartbeat_of()
    w_last = time.monotonic()
    sim.ctl.ok(cmd="reboot")
    t_wall_cap = time.monotonic() + 30.0
    gap = 0.0
    hb = None
    while time.monotonic() < t_wall_cap:
        if sim.eof:
            try:
                sim.reconnect()
            except OSError:
                time.sleep(0.1)
                continue
        try:
            m = sim.mav.recv_match(type="HEARTBEAT", blocking=True, timeout=0.1)
        except OSError:
            sim.eof = True
            continue
        if m is not None and m.get_srcSystem() == 1:
            now = time.monotonic()
            gap = max(gap, now - w_last)
            w_last = now
            if gap * sim.speedup >= 1.8:
                hb = m
                break
    assert hb is not None, f"heartbeats never stopped (largest gap {gap * sim.speedup:.2f} simulated s)"
    assert hb.custom_mode == consts.STABILIZE, f"came back in mode {hb.custom_mode}"
    assert not hb.base_mode & ml.MAV_MODE_FLAG_SAFETY_ARMED, "came back armed"
    st = sim.state()
    assert st["armed"] is False and st["mode"] == consts.STABILIZE
    # and it works again: pre-arm refusal during the new EKF delay is allowed, arming afterwards must work
    assert sim.set_mode(consts.GUIDED)
    sim.sleep(sim.ekf_delay + 0.5)
    assert sim.command(ml.MAV_CMD_COMPONENT_ARM_DISARM, 1) == consts.ACCEPTED


def test_control_lines_that_are_not_a_request_get_an_error_and_the_server_goes_on(sim):
    """Issue 23, row 8: the control lines [1], 5, "x" and 100,000 ['s made firmware_sim exit (AttributeError,
    RecursionError), and a gps_glitch of 1e308 m (OverflowError). Each gets an error reply naming what is wrong, and
    the server goes on; a glitch must be finite and within 100 km, a duration finite and >= 0, a fault's value within
    its range."""
    sock = sim.ctl.sock
    replies = []
    for line in (b"[1]", b"5", b'"x"', b"[" * 100_000, b"\xff\xfe", b"{",
                 b'{"cmd": "gps_glitch", "north_m": 1e308}', b'{"cmd": "gps_glitch", "east_m": "x"}',
                 b'{"cmd": "gps_glitch", "north_m": NaN}', b'{"cmd": "gps_glitch", "east_m": -1e5, "north_m": 1e400}',
                 b'{"cmd": "gps_glitch", "north_m": true}', b'{"cmd": "link_outage", "duration_s": NaN}',
                 b'{"cmd": "target_outage", "duration_s": -1}', b'{"cmd": "position_outage"}',
                 b'{"cmd": "fault", "name": "loss", "value": 2}',
                 b'{"cmd": "fault", "name": "latency_ms", "value": Infinity}',
                 b'{"cmd": ["state"]}'):
        sock.sendall(line + b"\n")
        while b"\n" not in sim.ctl.buf:
            chunk = sock.recv(65536)
            assert chunk, f"the control channel closed after {line[:40]!r}\n{sim.output()}"
            sim.ctl.buf += chunk
        answer, sim.ctl.buf = sim.ctl.buf.split(b"\n", 1)
        replies.append((line[:40], json.loads(answer)))
    assert all(reply.get("ok") is False and reply.get("error") for _, reply in replies), replies
    errors = [reply["error"] for _, reply in replies]
    assert all("JSON object" in e for e in errors[:3]), errors
    for e, field in zip(errors[6:16], ["north_m", "east_m", "north_m", "north_m", "north_m", "duration_s",
                                        "duration_s", "duration_s", "value", "value"]):
        assert field in e, (field, e)
    st = sim.state()  # still serving, its position untouched
    assert st["ok"] and all(math.isfinite(x) for x in st["pos_ned"]), st
    sim.check_alive()
    sim.ctl.ok(cmd="gps_glitch", north_m=1e5, east_m=-1e5)  # the bound itself is a glitch
    sim.sleep(0.5)
    sim.check_alive()


@pytest.mark.parametrize("flag, value", [("--loss", "nan"), ("--corrupt", "1.5"), ("--latency-ms", "-1"),
                                         ("--speedup", "0"), ("--gps-noise-m", "inf"), ("--ship-rate-hz", "0")])
def test_a_fault_flag_out_of_range_is_refused_by_name(flag: str, value: str) -> None:
    """Issue 23, row 8 (the flags): `--loss nan` was taken, and the link then dropped nothing or everything."""
    out = subprocess.run([sys.executable, "-m", "firmware_sim", flag, value, "--duration-s", "1"],
                         capture_output=True, text=True, timeout=60)
    assert out.returncode == 2 and f"{flag} must be within" in out.stderr, out.stderr
