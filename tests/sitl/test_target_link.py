"""MavlinkTarget on a link of its own (`--target mavlink:URL`): it asks the vehicle for GLOBAL_POSITION_INT at the
target rate and asks again until that rate is seen.

The first test needs no SITL (a stand-in link); the second opens the link on ArduRover SITL while it boots, when a
request can be lost, and checks the rate it reaches and the heading it reports at rest."""

from __future__ import annotations

import math
import os
import sys
import time
from typing import Any

import numpy as np
import pytest

os.environ.setdefault("MAVLINK20", "1")
from pymavlink import mavutil  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sitl_process  # noqa: E402

from landguide.bridge.targets import LocalFrame, MavlinkTarget  # noqa: E402

ML = mavutil.mavlink


class FakeLink:
    """What MavlinkTarget uses of a pymavlink connection: mav's sends, recv_match, close."""

    def __init__(self) -> None:
        self.inbox: list[Any] = []
        self.commands: list[tuple[Any, ...]] = []
        self.heartbeats = 0
        link = self

        class Mav:
            def command_long_send(self, *args: Any) -> None:
                link.commands.append(args)

            def heartbeat_send(self, *args: Any) -> None:
                link.heartbeats += 1

        self.mav = Mav()

    def recv_match(self, blocking: bool = False) -> Any:
        return self.inbox.pop(0) if self.inbox else None

    def close(self) -> None:
        pass


def from_vehicle(msg: Any, sysid: int = 2) -> Any:
    """A message as received from sysid (packed and parsed, so its header says who sent it)."""
    buf = msg.pack(ML.MAVLink(None, srcSystem=sysid, srcComponent=1))
    parsed = ML.MAVLink(None).parse_buffer(buf)
    assert parsed is not None
    return parsed[0]


def position(boot_ms: int, hdg_cdeg: int = 9000) -> Any:
    return from_vehicle(ML.MAVLink_global_position_int_message(boot_ms, 129700000, 800400000, 0, 0, 300, 0, 0,
                                                               hdg_cdeg))


def test_asks_for_the_rate_until_it_is_seen() -> None:
    target = MavlinkTarget(sysid=2, rate_hz=10.0)
    link = target.link = FakeLink()
    frame = LocalFrame(12.97, 80.04)
    asks = []
    now = 0.0
    boot_ms = 50_000
    # 1 Hz, the vehicle's default: asked at once, then every 2 s
    for _ in range(50):
        now += 0.1
        if round(now * 10) % 10 == 0:
            boot_ms += 1000
            link.inbox.append(position(boot_ms))
        fixes = target.poll(now, frame)
        asks.append(len(link.commands))
        assert all(math.isclose(f.heading_rad or 0, math.pi / 2) for f in fixes)
    assert asks[0] == 1 and asks[-1] == 3, asks
    cmd = link.commands[0]
    assert cmd[:3] == (2, 1, ML.MAV_CMD_SET_MESSAGE_INTERVAL)
    assert cmd[4] == ML.MAVLINK_MSG_ID_GLOBAL_POSITION_INT and cmd[5] == 1e5
    # the vehicle takes it: 10 Hz, no more requests
    link.inbox.append(from_vehicle(ML.MAVLink_command_ack_message(ML.MAV_CMD_SET_MESSAGE_INTERVAL, 0)))
    for _ in range(60):
        now += 0.1
        boot_ms += 100
        link.inbox.append(position(boot_ms))
        target.poll(now, frame)
    assert target.rate_ack == 0 and target.rate_seen_hz >= 9
    settled = len(link.commands)
    for _ in range(60):
        now += 0.1
        boot_ms += 100
        link.inbox.append(position(boot_ms))
        target.poll(now, frame)
    assert len(link.commands) == settled
    # it reboots (its clock goes back) and streams at 1 Hz again: asked again
    boot_ms = 3000
    for _ in range(40):
        now += 0.1
        if round(now * 10) % 10 == 0:
            boot_ms += 1000
            link.inbox.append(position(boot_ms))
        target.poll(now, frame)
    assert len(link.commands) > settled
    # silence: asked again too
    n = len(link.commands)
    for _ in range(50):
        now += 0.1
        target.poll(now, frame)
    assert len(link.commands) > n
    assert link.heartbeats >= 20  # one a second on its own link


def test_messages_of_the_autopilots_link_are_ignored_on_an_own_link() -> None:
    target = MavlinkTarget(sysid=2)
    target.link = FakeLink()
    frame = LocalFrame(12.97, 80.04)
    target.offer(position(1000), 1.0, frame)
    assert target.poll(1.0, frame) == []
    on_the_autopilots = MavlinkTarget(sysid=2)
    on_the_autopilots.offer(position(1000), 1.0, frame)
    assert len(on_the_autopilots.poll(1.0, frame)) == 1


WHY_NOT = sitl_process.missing("ardurover")


@pytest.mark.skipif(bool(WHY_NOT), reason=f"ArduRover SITL not available: {WHY_NOT}")
def test_rover_link_from_boot_reaches_the_rate() -> None:
    speedup = 3.0
    rover = sitl_process.Sitl("ardurover", instance=1, speedup=speedup, params={"MAV_SYSID": 2},
                              home="12.97,80.04,0,90")
    driver = target = None
    try:
        driver = mavutil.mavlink_connection(rover.url, source_system=250, source_component=191)  # boots it
        deadline = time.monotonic() + 20
        while sitl_process.port_free(rover.port + 3) and time.monotonic() < deadline:
            time.sleep(0.02)
        target = MavlinkTarget(sysid=2, connect=rover.url_serial2, rate_hz=10.0)
        frame = LocalFrame(12.97, 80.04)
        t0 = time.monotonic()
        fixes = []
        reached = None
        while time.monotonic() - t0 < 30 / speedup:
            now = (time.monotonic() - t0) * speedup
            fixes += target.poll(now, frame)
            driver.recv_match(blocking=False)  # keep the driver's socket drained
            if reached is None and target.rate_seen_hz >= 9:
                reached = now
            time.sleep(1 / 60 / speedup)
        assert reached is not None, (target.rate_seen_hz, target.rate_requests, target.rate_ack)
        assert target.rate_ack == 0
        late = [f for f in fixes if f.time_s > reached + 1]
        gaps = np.diff([f.time_s for f in late])
        # 10 Hz from then on, on the rover's own clock: the median gap 0.1 s, 95 % of them within 0.05-0.15 s, none
        # missing for half a second. Not every gap: on this 2-core machine at speedup 3, SITL's loop now and then
        # sends one fix 80 ms late (0.18 s after the one before; once in a CI run of 2026-12-17).
        assert abs(float(np.median(gaps)) - 0.1) < 0.01, float(np.median(gaps))
        assert np.mean((gaps > 0.05) & (gaps < 0.15)) >= 0.95, sorted(gaps.tolist())[-5:]
        assert gaps.max() < 0.5, gaps.max()
        # at rest: the heading is the vehicle's yaw (home heading 90 deg), the velocity about nothing
        assert all(f.heading_rad is not None and abs(math.degrees(f.heading_rad) - 90) < 3 for f in late)
        assert all(f.vel_ne_mps is not None and math.hypot(*f.vel_ne_mps) < 0.1 for f in late)
        print(f"10 Hz seen {reached:.1f} s (simulated) after the link opened, {target.rate_requests} request(s)")
    finally:
        if target is not None:
            target.close()
        if driver is not None:
            driver.close()
        rover.stop()
