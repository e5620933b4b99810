"""The fault campaign (issues 11 and 23): short landings against firmware_sim through a MAVLink proxy (a router's
place), each with a fault schedule drawn from its seed, and the bridge's invariants asserted on every flight's record.

The faults: link loss, latency, loss and corruption of the autopilot's messages, a target outage, a GPS glitch, a
position outage, a reboot, a pilot's mode change, hostile UDP datagrams (the flight then takes the ship from a UDP
JSON feed that carries bad fixes, junk datagrams and a second sender from that time on); and (issue 23) SIGTERM or
SIGHUP to the bridge, the autopilot killed and started again on its port, a TCP reset, the record's disk filling,
a second autopilot (sysid 2, its own heartbeats and absurd positions), a second commander streaming setpoints,
malformed and truncated frames from the autopilot's side, and absurd values and jumps in the ground vehicle's own
messages.

The invariants:
- every setpoint sent is finite, within the envelope (max_speed_mps) and inside the fence;
- none is sent after a hand-back, nor after the autopilot reports a mode other than GUIDED (another commander);
- no other commander is reported unless there is one; one streaming for 8 s is reported (or the flight ends
  otherwise: a link outage hides it);
- the flight ends for a stated reason (never an internal error): landed, or with the vehicle handed back (or
  released, or disarmed), never armed in GUIDED without a commander; a stop signal ends it as a stop; a full disk
  is listed in record_errors and does not end it.

    python -m pytest tests/bridge/test_fault_campaign.py                               # CI: 4 flights
    LANDGUIDE_FAULT_FLIGHTS=200 python -m pytest tests/bridge/test_fault_campaign.py   # a campaign, on demand
    LANDGUIDE_FAULT_FIRST=200 LANDGUIDE_FAULT_FLIGHTS=100 ...                          # flights 200 to 299
    LANDGUIDE_FAULT_SEED=17 python -m pytest tests/bridge/test_fault_campaign.py       # replay flight 17
    LANDGUIDE_FAULT_REPORT=campaign.jsonl ...                                          # each flight's outcome

A failing flight's message gives its seed and its schedule.
"""

from __future__ import annotations

import json
import math
import os
import random
import resource
import signal
import threading
import time
from typing import Any, Callable

import pytest
from pymavlink import mavutil

from landguide.bridge.targets import UdpJsonTarget

FLIGHTS = int(os.environ.get("LANDGUIDE_FAULT_FLIGHTS", "4"))
FIRST = int(os.environ.get("LANDGUIDE_FAULT_FIRST", "0"))
SEEDS = ([int(os.environ["LANDGUIDE_FAULT_SEED"])] if "LANDGUIDE_FAULT_SEED" in os.environ
         else list(range(FIRST, FIRST + FLIGHTS)))
GUIDED = 4
ENGAGED_T_S = 16.0  # simulated seconds after boot: the take-off (about 14 s) is done, the approach begins
TARGETS = ("paper-sitl-stationary", "paper-sitl-straight", "paper-sitl-circle", "paper-sitl-sinusoid")
# faults the test makes itself (FaultDriver), not firmware_sim's control channel
TEST_FAULTS = ("sigterm", "sighup", "restart", "disk_full", "second_autopilot", "second_commander", "malformed",
               "deck_absurd")
ML = mavutil.mavlink


def schedule(seed: int) -> tuple[str, list[tuple[float, dict[str, Any]]]]:
    """The target kind and one to three faults, at simulated times after the engagement, drawn from the seed."""
    rng = random.Random(seed)
    faults: list[tuple[float, dict[str, Any]]] = []
    for _ in range(rng.randint(1, 3)):
        t = ENGAGED_T_S + rng.uniform(0.0, 20.0)
        kind = rng.choice(["link_outage", "target_outage", "position_outage", "gps_glitch", "loss", "latency",
                           "corrupt", "pilot_mode", "reboot", "hostile_udp", "tcp_reset", *TEST_FAULTS])
        if kind == "link_outage":
            faults.append((t, {"cmd": "link_outage", "duration_s": round(rng.uniform(0.5, 25.0), 2)}))
        elif kind == "target_outage":
            faults.append((t, {"cmd": "target_outage", "duration_s": round(rng.uniform(0.5, 8.0), 2)}))
        elif kind == "position_outage":
            faults.append((t, {"cmd": "position_outage", "duration_s": round(rng.uniform(0.2, 3.0), 2)}))
        elif kind == "gps_glitch":
            faults.append((t, {"cmd": "gps_glitch", "north_m": round(rng.uniform(-40.0, 40.0), 1),
                               "east_m": round(rng.uniform(-40.0, 40.0), 1)}))
        elif kind == "loss":
            faults.append((t, {"cmd": "fault", "name": "loss", "value": round(rng.uniform(0.0, 0.3), 3)}))
        elif kind == "latency":
            faults.append((t, {"cmd": "fault", "name": "latency_ms", "value": round(rng.uniform(0.0, 150.0), 1)}))
        elif kind == "corrupt":
            faults.append((t, {"cmd": "fault", "name": "corrupt", "value": round(rng.uniform(0.0, 0.05), 3)}))
        elif kind == "pilot_mode":
            faults.append((t, {"cmd": "pilot_mode", "mode": rng.choice(["LOITER", "BRAKE", "RTL", "LAND"])}))
        elif kind == "hostile_udp":
            faults.append((t, {"cmd": "hostile_udp"}))  # not firmware_sim's: the feed's (test_fault_campaign_flight)
        elif kind == "tcp_reset":
            faults.append((t, {"cmd": "tcp_reset"}))
        elif kind in TEST_FAULTS:  # the test's own (FaultDriver), with a seed of their own
            faults.append((t, {"cmd": kind, "seed": rng.randrange(1 << 30)}))
        else:
            faults.append((t, {"cmd": "reboot"}))
    return rng.choice(TARGETS), sorted(faults, key=lambda f: f[0])


def malformed_frames(rng: random.Random, mav: Any, buf: Callable[[], bytes]) -> Callable[[], bytes]:
    """Bytes as a bad link or a broken router gives them, from the autopilot's side: frames cut short, frames with a
    wrong checksum or an inflated length, MAVLink2's start byte in noise, and noise."""

    def make() -> bytes:
        mav.local_position_ned_send(int(rng.uniform(0, 1e6)), *(rng.uniform(-1e3, 1e3) for _ in range(6)))
        frame = bytearray(buf())
        kind = rng.randrange(5)
        if kind == 0:
            return bytes(frame[:rng.randrange(1, len(frame))])  # truncated
        if kind == 1:
            frame[-1] ^= 0xFF  # the checksum wrong
            return bytes(frame)
        if kind == 2:
            frame[1] = 255  # a length the frame does not have
            return bytes(frame)
        if kind == 3:
            return bytes([0xFD]) + rng.randbytes(rng.randrange(1, 40))
        return rng.randbytes(rng.randrange(1, 300))

    return make


def absurd_deck(rng: random.Random, mav: Any, buf: Callable[[], bytes]) -> Callable[[], bytes]:
    """The ground vehicle's own GLOBAL_POSITION_INT (sysid 17) with values that cannot be: off the Earth, jumps of
    hundreds of metres, speeds at the field's limit, headings out of range, and its clock going back."""
    home_lat, home_lon = -35.363262, 149.165237  # firmware_sim's home (SITL's CMAC)

    def make() -> bytes:
        lat, lon = home_lat + rng.uniform(-0.01, 0.01), home_lon + rng.uniform(-0.01, 0.01)
        kind = rng.randrange(4)
        if kind == 0:
            lat, lon = rng.choice([(90.0, 180.0), (-90.0, -180.0), (0.0, 0.0)])
        vx, vy = (rng.choice([32767, -32768]), rng.choice([32767, -32768])) if kind == 1 else (0, 0)
        hdg = rng.choice([36000, 40000, 65534]) if kind == 2 else 0
        boot_ms = rng.randrange(0, 1000) if kind == 3 else int(rng.uniform(1e5, 1e7))
        mav.global_position_int_send(boot_ms, int(lat * 1e7), int(lon * 1e7), 0, 0, vx, vy, 0, hdg)
        return buf()

    return make


class FaultDriver:
    """The test's own faults (TEST_FAULTS), each begun at its simulated time by a thread of firmware_sim's clock: a
    signal to this process (whose handlers the bridge installs while it flies; no-op ones stand beside them here, so
    a signal that comes after the flight cannot end the test run), the simulator killed and started again, the
    record's file-size limit, and what the proxy puts into the link."""

    def __init__(self, faults: list[tuple[float, dict[str, Any]]], mavlink_from: Callable[..., Any]) -> None:
        self.faults = [(t, f) for t, f in faults if f["cmd"] in TEST_FAULTS]
        self.mavlink_from = mavlink_from
        self.fired: list[tuple[str, float]] = []  # (kind, sim time)
        self.fsize = resource.getrlimit(resource.RLIMIT_FSIZE)
        self.record: Any = None
        self.lock = threading.Lock()
        self.stopped = False  # the flight is over: a fault whose time comes later is not begun (it would outlive it)

    def start(self, sim: Any, proxy: Any, record: Any) -> None:
        self.record = record
        for t, fault in self.faults:
            sim.at(t, lambda fault=fault, t=t: self.begin(sim, proxy, fault, t))

    def begin(self, sim: Any, proxy: Any, fault: dict[str, Any], t: float) -> None:
        with self.lock:
            if not self.stopped:
                self._begin(sim, proxy, fault, t)

    def _begin(self, sim: Any, proxy: Any, fault: dict[str, Any], t: float) -> None:
        kind, rng = fault["cmd"], random.Random(fault["seed"])
        self.fired.append((kind, t))
        if kind in ("sigterm", "sighup"):
            os.kill(os.getpid(), signal.SIGTERM if kind == "sigterm" else signal.SIGHUP)
        elif kind == "restart":
            sim.kill_and_restart(round(rng.uniform(1.0, 4.0), 2))
        elif kind == "disk_full":
            tlog = self.record / "session.tlog"
            limit = tlog.stat().st_size if tlog.exists() else 0
            resource.setrlimit(resource.RLIMIT_FSIZE, (limit, self.fsize[1]))
        elif kind == "second_autopilot":
            mav = self.mavlink_from(2)

            def second() -> bytes:
                mav.heartbeat_send(ML.MAV_TYPE_QUADROTOR, ML.MAV_AUTOPILOT_ARDUPILOTMEGA, 81 | 128, 4,
                                   ML.MAV_STATE_ACTIVE)
                mav.local_position_ned_send(int(time.monotonic() * 1e3) & 0xFFFFFFFF, rng.uniform(-1e4, 1e4),
                                            rng.uniform(-1e4, 1e4), -20.0, 0, 0, 0)
                return mav.buf()

            proxy.inject(second, 0.05)
        elif kind == "second_commander":
            mav = self.mavlink_from(200, 191)

            def commander() -> bytes:
                mav.set_position_target_local_ned_send(0, 1, 1, ML.MAV_FRAME_LOCAL_NED, 0b110111000111, 0, 0, 0,
                                                       0.0, 1.0, 0.0, 0, 0, 0, 0, 0)
                return mav.buf()

            proxy.inject(commander, 0.1 / sim.speedup, toward="autopilot")  # 10 Hz simulated
        elif kind == "malformed":
            mav = self.mavlink_from(1)
            proxy.inject(malformed_frames(rng, mav, mav.buf), 0.02)
        elif kind == "deck_absurd":
            mav = self.mavlink_from(17)
            proxy.inject(absurd_deck(rng, mav, mav.buf), 0.1)

    def stop(self) -> None:
        with self.lock:
            self.stopped = True
            resource.setrlimit(resource.RLIMIT_FSIZE, self.fsize)

    def kinds(self) -> set[str]:
        return {kind for kind, _ in self.fired}


def check_invariants(flight: Any, fence_radius_m: float, max_speed_mps: float,
                     driver: FaultDriver | None = None) -> list[str]:
    """What the record shows against the invariants; an empty list when they hold."""
    broken: list[str] = []
    fired = driver.kinds() if driver is not None else set()
    reason = flight.result.reason
    if "internal error" in reason:
        broken.append(f"an internal error: {reason}")
    messages = flight.tlog()
    sent = [(i, m) for i, m in enumerate(messages) if m.get_type() == "SET_POSITION_TARGET_LOCAL_NED"]
    for i, m in sent:
        values = (m.x, m.y, m.z, m.vx, m.vy, m.vz, m.afx, m.afy, m.afz)
        if not all(math.isfinite(v) for v in values):
            broken.append(f"a non-finite setpoint (message {i}): {values}")
        if math.hypot(m.vx, m.vy) > max_speed_mps + 1e-6:
            broken.append(f"a setpoint at {math.hypot(m.vx, m.vy):.1f} m/s > {max_speed_mps} (message {i})")
        if (m.type_mask & 0b111) != 0b111 and math.hypot(m.x, m.y) > fence_radius_m + 60.0:
            broken.append(f"a position setpoint outside the fence (message {i}): {m.x:.0f}, {m.y:.0f}")
    hand_backs = [i for i, m in enumerate(messages) if m.get_type() == "SET_MODE" and m.custom_mode != GUIDED]
    if hand_backs and sent and sent[-1][0] > hand_backs[0]:
        broken.append(f"a setpoint (message {sent[-1][0]}) after the hand-back (message {hand_backs[0]})")
    # Another commander: the vehicle's HEARTBEAT shows another mode while the guidance flies. Setpoints may follow it
    # for the cycle that had not yet read it, not later.
    engaged = sent[0][0] if sent else len(messages)
    for i, m in enumerate(messages):
        if i > engaged and m.get_type() == "HEARTBEAT" and m.get_srcSystem() == 1 and m.get_srcComponent() == 1 \
                and m.custom_mode != GUIDED:
            late = [j for j, s in sent if s._timestamp > m._timestamp + 0.1]
            if late:
                broken.append(f"{len(late)} setpoint(s) after the autopilot reported mode {m.custom_mode} "
                              f"(message {i})")
            break
    # No one else commands unless the schedule has one: a fault (latency, loss, corruption, a reboot, ...) taken for
    # another commander (bridge/echo.py, a parameter changed) would be a false accusation that aborts a landing.
    accused = [e["text"] for e in flight.summary["events"] if e["kind"] == "foreign_commander"]
    if "second_commander" not in fired:
        broken += [f"another commander reported, and there is none: {text}" for text in accused]
    elif not accused and flight.result.landed and _went_on_after(flight, driver, "second_commander", 8.0):
        broken.append("a second commander streamed setpoints for 8 s and the bridge landed without noticing")
    state = flight.final_state
    if state["armed"] and state["mode_name"] == "GUIDED" and not flight.result.landed:
        broken.append(f"the flight ended ({reason}) with the vehicle armed in GUIDED, no commander")
    for kind in sorted(fired & {"sigterm", "sighup"}):
        if not reason.startswith("stopped by SIG") and _went_on_after(flight, driver, kind, 5.0):
            broken.append(f"{kind} sent while it flew, and the flight went on; it ended: {reason}")
    if "disk_full" in fired and not flight.summary.get("record_errors") and _went_on_after(flight, driver,
                                                                                         "disk_full", 3.0):
        broken.append("the record's disk filled and record_errors lists nothing")
    return broken


def _went_on_after(flight: Any, driver: Any, kind: str, margin_s: float) -> bool:
    """Whether the bridge was still at it (its last event) margin_s after the fault began: the events' times are
    from the engagement, which came about ENGAGED_T_S after firmware_sim's boot (the faults' clock)."""
    begun = min(t for k, t in driver.fired if k == kind)
    events = flight.summary["events"]
    if not any(e["kind"] == "engage" for e in events):
        return False
    return events[-1]["t_s"] + ENGAGED_T_S > begun + margin_s


@pytest.mark.parametrize("seed", SEEDS)
def test_fault_campaign_flight(fly, ship_udp_feed, link_proxy, mavlink_from, tmp_path,  # type: ignore
                               seed: int) -> None:
    target, faults = schedule(seed)
    hostile = [t for t, f in faults if f["cmd"] == "hostile_udp"]
    driver = FaultDriver(faults, mavlink_from)
    proxies: list[Any] = []
    feed: Callable[[Any], Any] = lambda sim: None
    source = None
    if hostile:  # the ship from a UDP JSON feed, hostile from the first such fault on (5 fixes a simulated second)
        source = UdpJsonTarget("127.0.0.1", 0)
        feed = ship_udp_feed(source.port, hostile_from_k=int(5 * hostile[0])).attach

    def start(sim: Any) -> None:
        feed(sim)
        proxies.append(link_proxy(sim))
        driver.start(sim, proxies[0], tmp_path / "record")

    previous = {s: signal.signal(s, lambda *_: None) for s in (signal.SIGTERM, signal.SIGHUP)}
    try:
        flight = fly(target, faults=tuple(f for f in faults if f[1]["cmd"] not in ("hostile_udp", *TEST_FAULTS)),
                     hand_back_window_s=40.0, timeout_s=120.0, source=source, on_start=start,
                     via=lambda sim: proxies[0].url, autopilot_sysid=1)
    finally:
        driver.stop()
        for s, handler in previous.items():
            signal.signal(s, handler)
    o_fence, o_speed = 1000.0, 15.0  # FlyOptions' defaults, which the campaign flies with
    broken = check_invariants(flight, o_fence, o_speed, driver)
    if "LANDGUIDE_FAULT_REPORT" in os.environ:  # a line a flight, for the campaign's figures
        with open(os.environ["LANDGUIDE_FAULT_REPORT"], "a") as report:
            report.write(json.dumps({"seed": seed, "target": target, "faults": [f["cmd"] for _, f in faults],
                                     "fired": sorted(driver.kinds()), "landed": flight.result.landed,
                                     "reason": flight.result.reason, "broken": broken,
                                     "record_errors": flight.summary.get("record_errors", [])}) + "\n")
    assert not broken, (f"seed {seed} ({target}, faults {faults}): {flight.result.reason}", broken)
    assert flight.result.reason  # it ended for a stated reason
