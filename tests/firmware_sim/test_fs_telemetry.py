"""What is streamed: only HEARTBEAT by default; SET_MESSAGE_INTERVAL rates and -1; REQUEST_DATA_STREAM;
REQUEST_MESSAGE."""

from __future__ import annotations

import math

import pytest

STREAMS = {"LOCAL_POSITION_NED", "GLOBAL_POSITION_INT", "ATTITUDE", "VFR_HUD", "SYS_STATUS", "GPS_RAW_INT",
           "EXTENDED_SYS_STATE", "HOME_POSITION", "SYSTEM_TIME", "POSITION_TARGET_LOCAL_NED"}


def sent_counts(got, t0, t1):
    """The vehicle's messages of `got` per type that firmware_sim sent within [t0, t1) simulated s: each stamped with
    the time_boot_ms last seen before it on the link (which keeps their order), not with when the reader got it
    (beside another build the reader fell 2.3 simulated s behind, and a window closed by its clock counted 77 % of
    every rate)."""
    counts: dict[str, int] = {}
    sent_s = None
    for _, m in got:
        if m.get_srcSystem() != 1:
            continue
        if getattr(m, "time_boot_ms", None) is not None:
            sent_s = m.time_boot_ms / 1000.0
        if sent_s is not None and t0 <= sent_s < t1:
            counts[m.get_type()] = counts.get(m.get_type(), 0) + 1
    return counts


def rate(sim, msg_type, window, settle=0.5, tick=None):
    """Messages of msg_type from the vehicle per simulated second sent over `window` s after `settle` s (collected
    3 s longer, for the reader to catch up)."""
    sim.sleep(settle)
    t0 = sim.t()
    got = sim.collect(window + 3.0, tick=tick, tick_s=1.0)
    n = sent_counts(got, t0, t0 + window).get(msg_type, 0)
    return n / window, n


def test_nothing_but_heartbeat_by_default(fsim):
    sim = fsim(ekf_delay=2.0)
    got = sim.collect(8.0, tick=lambda t: sim.heartbeat(), tick_s=1.0)
    counts = {}
    for _, m in got:
        if m.get_srcSystem() == 1:
            counts[m.get_type()] = counts.get(m.get_type(), 0) + 1
    assert 5 <= counts.get("HEARTBEAT", 0) <= 10, counts
    streamed = {k: v for k, v in counts.items() if k in STREAMS - {"HOME_POSITION"}}
    assert not streamed, f"streamed without a request: {streamed}"
    periodic = {k: v for k, v in counts.items()
                if k not in ("HEARTBEAT", "STATUSTEXT", "PARAM_VALUE", "TIMESYNC") and v > 2}
    assert not periodic, f"sent repeatedly without a request: {periodic}"


RATES = [(32, "LOCAL_POSITION_NED", 30.0), (33, "GLOBAL_POSITION_INT", 10.0), (30, "ATTITUDE", 20.0),
         (74, "VFR_HUD", 4.0), (1, "SYS_STATUS", 2.0), (24, "GPS_RAW_INT", 5.0), (245, "EXTENDED_SYS_STATE", 2.0),
         (242, "HOME_POSITION", 1.0), (2, "SYSTEM_TIME", 2.0)]


def test_set_message_interval_rates_met(sim):
    """Counted by when firmware_sim sent them (sent_counts)."""
    sim.wait_ekf()
    for msgid, _, hz in RATES:
        sim.request(msgid, hz)
    sim.sleep(1.0)
    t0, span = sim.t(), 10.0
    counts = sent_counts(sim.collect(span + 3.0), t0, t0 + span)  # 3 s more for the reader to catch up
    bad = {}
    for _, name, hz in RATES:
        n, expect = counts.get(name, 0), hz * span
        if abs(n - expect) > max(0.1 * expect, 2):
            bad[name] = f"{n / span:.2f} Hz (asked {hz})"
    assert not bad, f"rates not met over {span:.1f} simulated s: {bad}"


@pytest.mark.parametrize("hz", [50.0, 5.0])
def test_set_message_interval_attitude(sim, hz):
    sim.request(30, hz)
    r, n = rate(sim, "ATTITUDE", 6.0)
    assert abs(r - hz) <= max(0.1 * hz, 0.4), f"ATTITUDE at {r:.2f} Hz, asked {hz}"


def test_set_message_interval_minus_one_disables(sim):
    sim.request(30, 20)
    r, _ = rate(sim, "ATTITUDE", 2.0)
    assert r > 15
    sim.request(30, 0)       # interval -1
    r, n = rate(sim, "ATTITUDE", 3.0, settle=0.5)
    assert n == 0, f"{n} ATTITUDE after interval -1"


def test_request_data_stream(sim, ml):
    sim.wait_ekf()
    sim.mav.mav.request_data_stream_send(1, 1, ml.MAV_DATA_STREAM_EXTRA1, 4, 1)
    sim.mav.mav.request_data_stream_send(1, 1, ml.MAV_DATA_STREAM_POSITION, 3, 1)
    r_att, _ = rate(sim, "ATTITUDE", 6.0, settle=1.0)
    sim.sleep(0.0)
    r_gpi, _ = rate(sim, "GLOBAL_POSITION_INT", 6.0, settle=0.0)
    assert 3.0 <= r_att <= 5.0, f"EXTRA1 at 4 Hz gave ATTITUDE at {r_att:.2f} Hz"
    assert 2.2 <= r_gpi <= 3.8, f"POSITION at 3 Hz gave GLOBAL_POSITION_INT at {r_gpi:.2f} Hz"
    sim.mav.mav.request_data_stream_send(1, 1, ml.MAV_DATA_STREAM_EXTRA1, 0, 0)
    r, n = rate(sim, "ATTITUDE", 3.0, settle=0.5)
    assert n == 0, f"{n} ATTITUDE after stopping EXTRA1"


def test_request_message_sends_once(sim, ml, consts):
    sim.wait_ekf()
    sim.sleep(1.0)
    start = len(sim.log)
    r = sim.command(ml.MAV_CMD_REQUEST_MESSAGE, 2)
    assert r == consts.ACCEPTED
    sim.sleep(3.0)
    n = len(sim.logged(start, "SYSTEM_TIME"))
    assert n == 1, f"{n} SYSTEM_TIME after one REQUEST_MESSAGE"
    start = len(sim.log)
    assert sim.command(ml.MAV_CMD_REQUEST_MESSAGE, 242) == consts.ACCEPTED
    sim.sleep(2.0)
    homes = sim.logged(start, "HOME_POSITION")
    assert len(homes) == 1, f"{len(homes)} HOME_POSITION after one REQUEST_MESSAGE"
    assert homes[0].latitude != 0 or homes[0].longitude != 0


def test_rates_apply_per_link(fsim):
    sim = fsim("--udp", "127.0.0.1:0")
    udp_url = sim._wait_line("udp:")
    udp = mavutil_udpout(udp_url)
    try:
        sim.heartbeat(conn=udp)
        sim.request(30, 20)                     # on the TCP link only
        sim.sleep(0.5)
        t0 = sim.t()
        got_tcp, got_udp = [], []
        end = t0 + 3.0
        while sim.t() < end:
            m = sim.recv(0.002)
            if m is not None:
                got_tcp.append(m)
            while True:
                u = udp.recv_match(blocking=False)
                if u is None:
                    break
                got_udp.append(u)
        n_tcp = sum(1 for m in got_tcp if m.get_type() == "ATTITUDE" and m.get_srcSystem() == 1)
        n_udp = sum(1 for m in got_udp if m.get_type() == "ATTITUDE" and m.get_srcSystem() == 1)
        assert any(m.get_type() == "HEARTBEAT" for m in got_udp), "the UDP link gets nothing"
        assert n_tcp > 45, f"{n_tcp} ATTITUDE on the link that asked (20 Hz for 3 s)"
        assert n_udp == 0, f"{n_udp} ATTITUDE on the link that did not ask"
    finally:
        udp.close()


def mavutil_udpout(url):
    from pymavlink import mavutil
    return mavutil.mavlink_connection("udpout:" + url, source_system=254, source_component=190)


def test_gps_noise_option(fsim, consts):
    sim = fsim("--gps-noise-m", "2.0", "--seed", "5")
    sim.wait_ekf()
    sim.request(24, 10)
    sim.sleep(0.5)
    fixes = [m for _, m in sim.collect(10.0) if m.get_type() == "GPS_RAW_INT"]
    assert len(fixes) > 50
    ref = fixes[0]
    offs = [consts.ne_offset_m(ref.lat / 1e7, ref.lon / 1e7, m.lat / 1e7, m.lon / 1e7) for m in fixes]
    spread = max(math.hypot(n, e) for n, e in offs)
    assert 0.3 < spread < 30.0, f"reported positions spread {spread:.2f} m with --gps-noise-m 2"
    assert all(abs(x) < 1.0 for x in sim.state()["pos_ned"][:2]), "the true position should not move"
