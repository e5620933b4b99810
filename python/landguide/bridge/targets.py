"""Where the ground vehicle's state comes from: one interface, three sources.

- ``MavlinkTarget``: a MAVLink system (ArduPilot SITL's ship is sysid 17) on the autopilot's link or a second one:
  FOLLOW_TARGET when it sends it, else GLOBAL_POSITION_INT (lat, lon, vx, vy, hdg).
- ``ScenarioTarget``: a simulated vehicle in-process, driving a landguide scenario's motion model (the core's, the one
  the simulator and firmware_sim use) from an offset to the local origin.
- ``UdpJsonTarget``: a plain UDP feed, one JSON object per datagram, for anything else (a rover's own computer, a
  motion-capture system): ``{"north_m": N, "east_m": E}`` or ``{"lat_deg": LAT, "lon_deg": LON}``, optionally
  ``"vel_north_mps"``/``"vel_east_mps"``, ``"heading_rad"`` and ``"age_s"`` (how old the fix is when sent).

Each source turns what arrives into ``TargetFix`` values in the UAV's local NED frame (``LocalFrame``: geodetic to
local NED, flat earth around the autopilot's origin); the bridge feeds them to its estimator.
"""

from __future__ import annotations

import json
import math
import os
import socket
from dataclasses import dataclass
from typing import Any

import numpy as np

os.environ.setdefault("MAVLINK20", "1")
from pymavlink import mavutil  # noqa: E402

import landguide as lg  # noqa: E402
from landguide.bridge.transport import GuardedTransport, open_connection  # noqa: E402

EARTH_RADIUS_M = 6378137.0


class LocalFrame:
    """The autopilot's local NED frame: flat earth around its origin (lat0, lon0 in degrees)."""

    def __init__(self, lat0_deg: float, lon0_deg: float) -> None:
        self.lat0_deg, self.lon0_deg = lat0_deg, lon0_deg
        self._cos_lat0 = math.cos(math.radians(lat0_deg))

    @classmethod
    def from_pair(cls, lat_deg: float, lon_deg: float, north_m: float, east_m: float) -> "LocalFrame":
        """The origin from one global position and the local position that goes with it."""
        lat0 = lat_deg - math.degrees(north_m / EARTH_RADIUS_M)
        lon0 = lon_deg - math.degrees(east_m / (EARTH_RADIUS_M * math.cos(math.radians(lat_deg))))
        return cls(lat0, lon0)

    def to_local(self, lat_deg: float, lon_deg: float) -> tuple[float, float]:
        return (math.radians(lat_deg - self.lat0_deg) * EARTH_RADIUS_M,
                math.radians(lon_deg - self.lon0_deg) * EARTH_RADIUS_M * self._cos_lat0)


def onboard_heartbeat(link: Any) -> None:
    """The companion's HEARTBEAT on a pymavlink connection: an onboard controller, not an autopilot."""
    link.mav.heartbeat_send(mavutil.mavlink.MAV_TYPE_ONBOARD_CONTROLLER, mavutil.mavlink.MAV_AUTOPILOT_INVALID, 0, 0,
                            mavutil.mavlink.MAV_STATE_ACTIVE)


class BootClock:
    """One MAVLink system's clock (time_boot_ms) on the bridge's: sample times, not reception times.

    The bridge takes its messages once a cycle, so a reception time is late by up to a period. The delay seen,
    received - sent, is the link's delay plus that wait; its lower envelope is the link's shortest delay, which stays
    in the result (landing.estimator.latency_s adds what is known beyond it). The envelope is a line, not a constant:
    the two clocks run at rates that differ (crystals; a simulator's speedup), and a constant least delay tracks a
    clock that runs ahead only by the samples that happen to set a new least one, a jitter in the stamps. So the
    least delay of each bin_s of the system's time is kept for window_s, and the line fitted through those minima and
    lowered until none lies below it gives the stamp. It is refitted as each bin fills, leaving out
    a bin far below the rest (a burst of a simulator's lumpy speedup: one such bin would move one system's stamps
    and not the other's); a sample that came in sooner than the line says keeps its reception time.
    Until three bins are full: the least delay seen, allowed to creep up by drift_per_s. The clock starts again when
    the system's goes back (a reboot); a stamp that does not advance gives the reception time."""

    def __init__(self, drift_per_s: float = 1e-4, bin_s: float = 1.0, window_s: float = 20.0,
                 max_rate_error: float = 0.05) -> None:
        self.drift_per_s = drift_per_s
        self.bin_s, self.window_s, self.max_rate_error = bin_s, window_s, max_rate_error
        self.offset_s: float | None = None
        self.offset_at_s = 0.0  # the system's time of the line's reference point
        self.rate = 0.0         # d(offset)/d(sent): the line's slope (0 until fitted: the creep allowance is used)
        self.fitted = False
        self.last_s = -math.inf
        self._bins: list[list[float]] = []  # [bin index, least delay seen, its sent time], oldest first

    def _restart(self) -> None:
        self.offset_s, self.rate, self.fitted, self._bins = None, 0.0, False, []

    def _offset(self, sent_s: float) -> float:
        assert self.offset_s is not None
        if self.fitted:
            return self.offset_s + self.rate * (sent_s - self.offset_at_s)
        return self.offset_s + self.drift_per_s * (sent_s - self.offset_at_s)

    def _fit(self) -> None:
        """The line through the full bins' minima, lowered onto the lowest of them (once a bin is full). A bin far
        below the others (median - 4 MAD - 1 ms) is left out: one burst is not the envelope."""
        full = np.array([(b[2], b[1]) for b in self._bins[:-1]])
        if len(full) < 3:
            return
        t, d = full[:, 0] - full[-1, 0], full[:, 1]
        keep = np.ones(len(t), dtype=bool)
        for _ in range(2):
            rate = float(np.polyfit(t[keep], d[keep], 1)[0])
            res = d - rate * t
            mid = float(np.median(res[keep]))
            keep = res >= mid - 4.0 * float(np.median(np.abs(res[keep] - mid))) - 1e-3
        self.rate = min(max(rate, -self.max_rate_error), self.max_rate_error)
        self.offset_s = float(np.min((d - self.rate * t)[keep]))
        self.offset_at_s, self.fitted = float(full[-1, 0]), True

    def local(self, boot_ms: float, received_s: float) -> float:
        """The bridge-clock time of a sample the system stamped boot_ms (never later than its reception)."""
        sent_s = boot_ms / 1000.0
        if sent_s < self.last_s - 1.0:  # the system rebooted
            self._restart()
        elif sent_s <= self.last_s:  # a stamp that does not advance (a sender without a clock) says nothing
            return received_s
        self.last_s = sent_s
        seen = received_s - sent_s
        index = math.floor(sent_s / self.bin_s)
        if not self._bins or self._bins[-1][0] != index:
            self._bins.append([index, seen, sent_s])
            while self._bins and self._bins[0][0] * self.bin_s < sent_s - self.window_s:
                self._bins.pop(0)
            self._fit()
        elif seen < self._bins[-1][1]:
            self._bins[-1][1:] = [seen, sent_s]
        if self.offset_s is None or (not self.fitted and seen < self._offset(sent_s)):
            self.offset_s, self.offset_at_s = seen, sent_s  # a new least delay (until the line is fitted)
        return min(sent_s + self._offset(sent_s), received_s)

    def stamp(self, boot_ms: float, received_s: float) -> float:
        """As local, for another message of the same system, without teaching the clock anything."""
        if self.offset_s is None:
            return received_s
        sent_s = boot_ms / 1000.0
        return min(sent_s + self._offset(sent_s), received_s)


@dataclass(frozen=True)
class TargetFix:
    """One report of the ground vehicle, in local NED: position (m), maybe velocity (m/s) and heading (rad)."""

    time_s: float  # on the bridge's clock: when it was sent (boot-time stamps) or received
    north_m: float
    east_m: float
    vel_ne_mps: tuple[float, float] | None = None
    heading_rad: float | None = None
    age_s: float | None = None  # how old the fix was at time_s; None: the estimator's configured latency
    # a relative fix (bridge/relative.py): the UAV's measured position plus a measured vector UAV->deck
    relative: bool = False
    pos_sigma_m: float | None = None  # its own 1-sigma position noise, m (None: the estimator's configured one)


class TargetSource:
    """The interface. ``offer`` sees every message of the autopilot's link; ``poll`` returns the fixes since the last
    call. ``rejected`` counts what arrived and could not be used, ``last_error`` says why the last one was not."""

    name = "target"

    def __init__(self) -> None:
        self.rejected = 0
        self.last_error = ""

    def offer(self, msg: Any, now_s: float, frame: LocalFrame | None) -> None:
        """A message of the autopilot's link (ignored unless the source listens there)."""

    def poll(self, now_s: float, frame: LocalFrame | None) -> list[TargetFix]:
        raise NotImplementedError

    def close(self) -> None:
        """Releases what the source holds."""

    def _reject(self, why: str) -> None:
        self.rejected += 1
        self.last_error = why


class MavlinkTarget(TargetSource):
    """A MAVLink system's GLOBAL_POSITION_INT or FOLLOW_TARGET, on the autopilot's link or on its own (connect).

    On its own link (a rover's telemetry radio, a second SITL) the source talks to the vehicle: it sends a HEARTBEAT
    every second (ArduPilot routes nothing to a link that has not spoken) and asks the vehicle (sysid, component 1)
    for GLOBAL_POSITION_INT at rate_hz with MAV_CMD_SET_MESSAGE_INTERVAL, again every ask_every_s while the rate
    seen on the vehicle's own clock stays below 80 % of it (ArduRover streams it at 1 Hz until asked; a request sent
    while the vehicle boots, or lost, is sent again; a vehicle that reboots is asked again). Only that link's messages
    are used then: the same system forwarded on the autopilot's link too would come twice."""

    def __init__(self, sysid: int = 17, connect: str | None = None, source_system: int = 1,
                 source_component: int = 191, rate_hz: float = 10.0, ask_every_s: float = 2.0) -> None:
        super().__init__()
        if not 1 <= sysid <= 255:
            raise ValueError(f"target sysid must be 1..255, got {sysid}")
        if not (math.isfinite(rate_hz) and 0 < rate_hz <= 100):
            raise ValueError(f"target rate_hz must be within 0..100 Hz, got {rate_hz}")
        self.sysid = sysid
        self.name = f"mavlink sysid {sysid}" + (f" on {connect}" if connect else "")
        self.pending: list[TargetFix] = []
        self.follow_target_seen = False
        self.clock = BootClock()
        self.link = (open_connection(connect, "--target mavlink:", source_system=source_system,
                                     source_component=source_component, retries=0) if connect else None)
        # its transport's errors are its outage (the controller holds on stale fixes), said in last_error
        self.transport = (GuardedTransport(self.link, f"the vehicle's link {connect}", self._transport_changed)
                          if self.link is not None else None)
        self._next_heartbeat_s = -math.inf
        # The rate request on the own link.
        self.rate_hz = rate_hz
        self.ask_every_s = ask_every_s
        self.rate_requests = 0           # SET_MESSAGE_INTERVAL sent
        self.rate_ack: int | None = None  # the vehicle's COMMAND_ACK result to the last one (0: accepted)
        self.rate_seen_hz = 0.0          # GLOBAL_POSITION_INT per second over the last second of the vehicle's clock
        self._stamps: list[float] = []   # the vehicle's time_boot_ms (s) of its recent GLOBAL_POSITION_INT
        self._next_ask_s = -math.inf
        self._last_rx_s = -math.inf

    def offer(self, msg: Any, now_s: float, frame: LocalFrame | None) -> None:
        if self.link is None:
            self._take(msg, now_s, frame)

    def _take(self, msg: Any, now_s: float, frame: LocalFrame | None) -> None:
        if msg.get_srcSystem() != self.sysid:
            return
        kind = msg.get_type()
        if kind == "COMMAND_ACK" and msg.command == mavutil.mavlink.MAV_CMD_SET_MESSAGE_INTERVAL:
            self.rate_ack = int(msg.result)
            return
        if kind not in ("GLOBAL_POSITION_INT", "FOLLOW_TARGET"):
            return
        if kind == "GLOBAL_POSITION_INT":
            self._count(msg.time_boot_ms / 1000.0)
            self._last_rx_s = now_s
        if frame is None:
            self._reject("no local frame yet (the autopilot's GLOBAL_POSITION_INT / LOCAL_POSITION_NED pair)")
            return
        if kind == "FOLLOW_TARGET":
            self.follow_target_seen = True
            if not msg.est_capabilities & 1:
                self._reject("FOLLOW_TARGET without position (est_capabilities bit 0)")
                return
            n, e = frame.to_local(msg.lat / 1e7, msg.lon / 1e7)
            vel = (float(msg.vel[0]), float(msg.vel[1])) if msg.est_capabilities & 2 else None
            self.pending.append(TargetFix(self.clock.local(msg.timestamp, now_s), n, e, vel, None))
        elif not self.follow_target_seen:  # FOLLOW_TARGET, when it comes, is the richer source
            n, e = frame.to_local(msg.lat / 1e7, msg.lon / 1e7)
            heading = math.radians(msg.hdg / 100.0) if msg.hdg != 65535 else None
            self.pending.append(TargetFix(self.clock.local(msg.time_boot_ms, now_s), n, e,
                                          (msg.vx / 100.0, msg.vy / 100.0), heading))

    def _count(self, sent_s: float) -> None:
        """The rate of GLOBAL_POSITION_INT on the vehicle's clock (a reboot starts it again)."""
        if self._stamps and sent_s < self._stamps[-1] - 1.0:
            self._stamps = []
        self._stamps.append(sent_s)
        while self._stamps and self._stamps[0] <= sent_s - 1.0:
            self._stamps.pop(0)
        self.rate_seen_hz = float(len(self._stamps))

    def _ask_rate(self, now_s: float) -> None:
        assert self.link is not None
        if now_s - self._last_rx_s > 2.0:  # nothing for a while: whatever rate was seen is not the rate now
            self._stamps, self.rate_seen_hz = [], 0.0
        seen = self.rate_seen_hz >= 0.8 * self.rate_hz and self._stamps[-1] - self._stamps[0] > 0.5
        if seen or now_s < self._next_ask_s:
            return
        self.link.mav.command_long_send(self.sysid, 1, mavutil.mavlink.MAV_CMD_SET_MESSAGE_INTERVAL, 0,
                                        mavutil.mavlink.MAVLINK_MSG_ID_GLOBAL_POSITION_INT, 1e6 / self.rate_hz,
                                        0, 0, 0, 0, 0)
        self.rate_requests += 1
        self._next_ask_s = now_s + self.ask_every_s

    def _transport_changed(self, text: str) -> None:
        self.last_error = text

    def poll(self, now_s: float, frame: LocalFrame | None) -> list[TargetFix]:
        if self.link is not None:
            if self.transport is not None:
                self.transport.poll()
            if now_s >= self._next_heartbeat_s:  # ArduPilot forwards other systems' messages only to a talking link
                onboard_heartbeat(self.link)
                self._next_heartbeat_s = now_s + 1.0
            while (msg := self.link.recv_match(blocking=False)) is not None:
                self._take(msg, now_s, frame)
            self._ask_rate(now_s)
        fixes, self.pending = self.pending, []
        return fixes

    def close(self) -> None:
        if self.link is not None:
            self.link.close()


class ScenarioTarget(TargetSource):
    """A simulated ground vehicle in-process: a scenario's motion model from offset_ne_m, reported at rate_hz."""

    def __init__(self, motion: lg.TargetMotion, offset_ne_m: tuple[float, float] = (20.0, 0.0),
                 rate_hz: float = 10.0, name: str = "scenario") -> None:
        super().__init__()
        check = lg.validate_target_motion(motion)
        if check.code != lg.Result.Ok:
            raise ValueError(f"target.{check.field}: {check.message}")
        if not (math.isfinite(rate_hz) and rate_hz > 0):
            raise ValueError(f"target rate_hz must be > 0, got {rate_hz}")
        self.name = f"scenario {name}"
        self.motion = motion
        self.state = lg.target_initial(motion, float(offset_ne_m[0]), float(offset_ne_m[1]))
        self.period_s = 1.0 / rate_hz
        self.start_s: float | None = None  # the vehicle's clock (t_s) starts at the first poll
        self.t_s = 0.0
        self.next_report_s = 0.0

    @classmethod
    def from_scenario(cls, name_or_file: str, offset_ne_m: tuple[float, float] = (20.0, 0.0),
                      rate_hz: float = 10.0) -> "ScenarioTarget":
        from landguide import scenarios

        scenario = scenarios.builtin_or_file(name_or_file)
        return cls(scenario.config.target, offset_ne_m, rate_hz, scenario.name)

    def poll(self, now_s: float, frame: LocalFrame | None) -> list[TargetFix]:
        if self.start_s is None:
            self.start_s = now_s
        fixes = []
        local_t = now_s - self.start_s
        while self.t_s + 1e-9 < local_t:
            dt = min(0.01, local_t - self.t_s)
            self.state = lg.advance_target(self.motion, self.state, self.t_s, dt)
            self.t_s += dt
            if self.t_s + 1e-9 >= self.next_report_s:
                s = self.state
                vel = (s.speed_mps * math.cos(s.heading_rad), s.speed_mps * math.sin(s.heading_rad))
                fixes.append(TargetFix(self.start_s + self.t_s, s.north_m, s.east_m, vel, s.heading_rad, 0.0))
                self.next_report_s += self.period_s
        return fixes


UDP_FIELDS = frozenset(("north_m", "east_m", "lat_deg", "lon_deg", "vel_north_mps", "vel_east_mps", "heading_rad",
                        "age_s"))


class UdpJsonTarget(TargetSource):
    """JSON fixes over UDP, one object per datagram (see the module's text for the fields).

    Listens on 127.0.0.1 unless given another host (0.0.0.0 for every interface). Only one sender feeds the
    estimator: ``sender`` (an IP address) when given, else the first whose datagram parsed; datagrams from any other
    address are rejected and counted (``foreign``), so a second stream cannot interleave its fixes with the first.
    A datagram with a key that is not a field is rejected with the key named (a misspelt field is not ignored)."""

    def __init__(self, host: str = "127.0.0.1", port: int = 14600, sender: str | None = None) -> None:
        super().__init__()
        if sender is not None:
            try:
                socket.inet_aton(sender)
            except OSError:
                raise ValueError(f"--target udp: sender must be an IPv4 address, got {sender!r}") from None
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        try:
            self.sock.bind((host, port))
        except (OSError, OverflowError) as err:
            self.sock.close()
            raise ValueError(f"--target udp: cannot listen on {host}:{port}: {err}") from None
        self.sock.setblocking(False)
        self.port = int(self.sock.getsockname()[1])
        self.sender = sender
        self.locked = sender is not None
        self.foreign = 0  # datagrams from an address other than the sender's
        self.foreign_senders: set[str] = set()
        self.name = f"udp json {host}:{self.port}" + (f" from {sender}" if sender else "")

    def parse(self, data: bytes, now_s: float, frame: LocalFrame | None) -> TargetFix | None:
        """One datagram to a fix, or None with last_error naming the field."""
        try:
            obj = json.loads(data)
        except (ValueError, RecursionError) as err:  # bad UTF-8 or JSON, an integer past Python's digit limit, nesting
            self._reject(f"not JSON: {type(err).__name__}: {str(err)[:80]}")
            return None
        if not isinstance(obj, dict):
            self._reject("not a JSON object")
            return None
        unknown = sorted(str(k)[:40] for k in obj if k not in UDP_FIELDS)
        if unknown:
            self._reject(f"unknown field(s) {unknown}")
            return None

        def number(key: str, required: bool) -> float | None:
            if key not in obj:
                if required:
                    raise KeyError(key)
                return None
            value = obj[key]
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise ValueError(f"{key} must be a finite number, got {str(value)[:40]!r}")
            try:
                number = float(value)  # an integer of 400 digits overflows here
            except OverflowError:
                raise ValueError(f"{key} must be a finite number, got an integer of {len(str(value))} digits") from None
            if not math.isfinite(number):
                raise ValueError(f"{key} must be a finite number, got {value!r}")
            return number

        try:
            if "north_m" in obj or "east_m" in obj:
                n, e = number("north_m", True), number("east_m", True)
            elif "lat_deg" in obj or "lon_deg" in obj:
                lat, lon = number("lat_deg", True), number("lon_deg", True)
                assert lat is not None and lon is not None
                if not (-90 <= lat <= 90 and -180 <= lon <= 180):
                    raise ValueError(f"lat_deg/lon_deg out of range: {lat}, {lon}")
                if frame is None:
                    self._reject("lat_deg/lon_deg before the local frame is known")
                    return None
                n, e = frame.to_local(lat, lon)
            else:
                raise KeyError("north_m/east_m or lat_deg/lon_deg")
            vn, ve = number("vel_north_mps", False), number("vel_east_mps", False)
            if (vn is None) != (ve is None):
                raise KeyError("vel_north_mps and vel_east_mps go together")
            heading = number("heading_rad", False)
            age = number("age_s", False)
            if age is not None and not 0 <= age <= 5:
                raise ValueError(f"age_s must be within 0..5 s, got {age}")
        except KeyError as err:  # (not e: that is the east coordinate here)
            self._reject(f"missing field {err.args[0]}")
            return None
        except ValueError as err:
            self._reject(str(err))
            return None
        assert n is not None and e is not None
        return TargetFix(now_s, n, e, None if vn is None or ve is None else (vn, ve), heading, age)

    def accept(self, data: bytes, address: str, now_s: float, frame: LocalFrame | None) -> TargetFix | None:
        """A datagram from address: parsed if it is the sender's (the first sender whose datagram parses is taken as
        the sender when none was given), else rejected as foreign."""
        if self.locked and address != self.sender:
            self.foreign += 1
            self.foreign_senders.add(address)
            self._reject(f"a datagram from {address}, not the sender {self.sender} (a second stream?)")
            return None
        fix = self.parse(data, now_s, frame)
        if fix is not None and not self.locked:
            self.sender, self.locked = address, True
        return fix

    def poll(self, now_s: float, frame: LocalFrame | None) -> list[TargetFix]:
        fixes: list[TargetFix] = []
        while True:
            try:
                data, (address, _port) = self.sock.recvfrom(65536)
            except BlockingIOError:
                return fixes
            except OSError as err:  # e.g. ICMP port unreachable reported on the socket: not a datagram
                self._reject(f"receive failed: {err}")
                return fixes
            fix = self.accept(data, address, now_s, frame)
            if fix is not None:
                fixes.append(fix)

    def close(self) -> None:
        self.sock.close()


def target_source(spec: str, *, sysid: int = 17, offset_ne_m: tuple[float, float] = (20.0, 0.0),
                  rate_hz: float = 10.0) -> TargetSource:
    """From the CLI's --target: 'mavlink' (on the autopilot's link), 'mavlink:URL' (a second link),
    'scenario:NAME' (built-in name or TOML file), 'udp:[HOST:]PORT[@SENDER]' (HOST 127.0.0.1 unless given; SENDER the
    one address accepted, else the first that sends a good fix)."""
    kind, _, rest = spec.partition(":")
    if kind == "mavlink":
        return MavlinkTarget(sysid, rest or None, rate_hz=rate_hz)
    if kind == "scenario" and rest:
        return ScenarioTarget.from_scenario(rest, offset_ne_m, rate_hz)
    if kind == "udp" and rest:
        address, at, sender = rest.partition("@")
        host, _, port = address.rpartition(":")
        if not port.isdigit() or not 0 <= int(port) <= 65535 or (at and not sender):
            raise ValueError(f"--target udp: expected udp:[HOST:]PORT[@SENDER], got {spec!r}")
        return UdpJsonTarget(host or "127.0.0.1", int(port), sender or None)
    raise ValueError(f"--target: expected mavlink, mavlink:URL, scenario:NAME or udp:[HOST:]PORT[@SENDER], "
                     f"got {spec!r}")


def deck_velocity_ned(v_t: float, alpha_t: float) -> np.ndarray:
    """The ground vehicle's velocity in NED from the law's (v_t, alpha_t)."""
    return np.array([v_t * math.cos(alpha_t), v_t * math.sin(alpha_t), 0.0])
