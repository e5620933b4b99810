"""TCP reconnection, UDP, a serial pseudo-terminal and its byte budget."""

from __future__ import annotations

import time


def test_tcp_client_reconnects(sim, consts):
    sim.heartbeat_of()
    assert sim.set_mode(consts.GUIDED)
    sim.mav.close()
    time.sleep(1.0 / sim.speedup + 0.2)
    sim.mav = sim.connect()
    hb = sim.heartbeat_of()
    assert hb.custom_mode == consts.GUIDED, "state kept across a reconnection"
    sim.request(30, 10)
    assert sim.wait("ATTITUDE", 2.0) is not None
    assert sim.set_mode(consts.LOITER)


def test_udp_transport(fsim, consts):
    sim = fsim(transport="udp")
    sim.heartbeat()
    hb = sim.heartbeat_of(4.0)
    assert hb.type == 2 and hb.autopilot == 3
    assert sim.set_mode(consts.GUIDED)
    sim.request(30, 10)
    assert sim.wait("ATTITUDE", 2.0) is not None


def test_serial_pty_transport(fsim, consts):
    sim = fsim(transport="serial")
    assert sim.link_url.startswith("/dev/"), sim.link_url
    hb = sim.heartbeat_of(4.0)
    assert hb.type == 2 and hb.autopilot == 3
    assert sim.set_mode(consts.GUIDED)
    sim.request(30, 10)
    assert sim.wait("ATTITUDE", 2.0) is not None


def test_serial_baud_budget(fsim):
    sim = fsim("--baud", "9600", transport="serial", speedup=1.0, ekf_delay=0.5)
    sim.heartbeat_of(4.0)
    sim.sleep(0.6)
    for msgid in (30, 33, 32, 74, 1):
        sim.mav.mav.command_long_send(1, 1, 511, 0, msgid, 20000, 0, 0, 0, 0, 0)   # 50 Hz each: ~8 kB/s
    sim.sleep(1.0)
    t0 = time.monotonic()
    n_bytes = 0
    while time.monotonic() - t0 < 4.0:
        m = sim.recv(0.05)
        if m is not None:
            n_bytes += len(m.get_msgbuf())
    wall = time.monotonic() - t0
    rate = n_bytes / wall
    assert rate <= 960 * 1.15, f"{rate:.0f} B/s through a 9600 baud link (budget 960 B/s)"
    assert rate >= 960 * 0.4, f"only {rate:.0f} B/s: the link should be saturated"
