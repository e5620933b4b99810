"""ArduRover SITL as the ground vehicle of the SITL tests, and the simulators' truth on a link of the test's own.

- ``Rover``: starts ArduRover SITL (instance 1 by default, MAV_SYSID 2) with its home ``north_m`` north of the
  copter's (Table 3's 20 m) facing ``heading_deg``, and on its SERIAL0 link (the one boot waits for) a thread that
  sets GUIDED and arms it as soon as it is armable (about 43 s after boot), waits for the test's ``start`` condition,
  then drives ``route`` at ``speed_mps`` with velocity-only GUIDED targets (SET_POSITION_TARGET_LOCAL_NED, type_mask
  0b110111000111) sent at ``send_hz`` of the wall clock (Rover stops after 3 s without one). The same link records the
  simulator's truth (SIM_STATE) and the rover's own GLOBAL_POSITION_INT (what it reports) at ``truth_hz``.
  The bridge's link is another port: ``target_url`` (SERIAL2).
- ``Truth``: another SITL's truth (the copter's SIM_STATE and HEARTBEAT) on a link of its own, for judging a landing.

A route is a list of legs (duration in s, heading rate in deg/s) flown from the home heading and repeated: the
default is a rounded rectangle (20 s straight, a 90 deg left turn at 10 deg/s, ...), 116 s a lap at 3 m/s.
Times in a route are the rover's own (its time_boot_ms), so a simulator that falls behind its speedup still drives it.
Sample times in the records are the wall clock's (time.monotonic) at reception, the one clock both SITLs' samples
can be compared on; ``at(wall_s)`` interpolates them.
"""

from __future__ import annotations

import bisect
import math
import os
import sys
import threading
import time
from dataclasses import dataclass, field
from typing import Any, Callable, Sequence

os.environ.setdefault("MAVLINK20", "1")
import numpy as np  # noqa: E402
from pymavlink import mavutil  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from sitl_process import HOME, Sitl, port_free  # noqa: E402

ML = mavutil.mavlink
ROVER_SYSID = 2
ROVER_GUIDED = 15
EARTH_RADIUS_M = 6378137.0
PAIRED_S = 0.002  # SIM_STATE and GLOBAL_POSITION_INT received this close together: sent by one loop
VELOCITY_ONLY = 0b110111000111  # SET_POSITION_TARGET_LOCAL_NED: velocity used; position, acceleration, yaw ignored
ROUNDED_RECTANGLE: tuple[tuple[float, float], ...] = ((20.0, 0.0), (9.0, -10.0)) * 4
WEAVE: tuple[tuple[float, float], ...] = ((15.0, 0.0),) + ((6.0, 10.0), (6.0, -10.0), (6.0, -10.0), (6.0, 10.0)) * 4


def offset_home(home: str, north_m: float, east_m: float = 0.0, heading_deg: float | None = None) -> str:
    """A SITL --home 'lat,lon,alt,heading' moved north_m/east_m (flat earth, as the bridge's LocalFrame)."""
    lat, lon, alt, hdg = (float(v) for v in home.split(","))
    lat2 = lat + math.degrees(north_m / EARTH_RADIUS_M)
    lon2 = lon + math.degrees(east_m / (EARTH_RADIUS_M * math.cos(math.radians(lat))))
    return f"{lat2:.9f},{lon2:.9f},{alt:g},{hdg if heading_deg is None else heading_deg:g}"


def ne_m(lat_deg: float, lon_deg: float, lat0_deg: float, lon0_deg: float) -> tuple[float, float]:
    """North, east (m) of a point from an origin (flat earth)."""
    return (math.radians(lat_deg - lat0_deg) * EARTH_RADIUS_M,
            math.radians(lon_deg - lon0_deg) * EARTH_RADIUS_M * math.cos(math.radians(lat0_deg)))


def route_heading(route: Sequence[tuple[float, float]], heading0_rad: float, t_s: float) -> float:
    """The heading (rad) t_s into a route of (duration s, heading rate deg/s) legs repeated from heading0_rad."""
    lap_s = sum(d for d, _ in route)
    lap_turn = math.radians(sum(d * r for d, r in route))
    laps, t = divmod(max(t_s, 0.0), lap_s)
    heading = heading0_rad + laps * lap_turn
    for duration, rate in route:
        step = min(t, duration)
        heading += math.radians(rate) * step
        t -= step
        if t <= 0:
            break
    return heading


@dataclass
class Sample:
    wall_s: float
    lat_deg: float
    lon_deg: float
    alt_m: float
    vel_ned: tuple[float, float, float]
    yaw_rad: float
    boot_s: float | None = None  # the vehicle's time_boot_ms of the loop that sent it (see Truth.restamp)


@dataclass
class Report:
    """The vehicle's own GLOBAL_POSITION_INT, as the bridge gets it."""

    wall_s: float
    boot_s: float
    lat_deg: float
    lon_deg: float
    vel_ne: tuple[float, float]
    hdg_rad: float | None


def interpolate(samples: Sequence[Sample], wall_s: float) -> tuple[float, float]:
    """lat, lon (deg) at wall_s, linear between the samples around it (the nearest one beyond them)."""
    if not samples:
        raise ValueError("no samples")
    i = bisect.bisect_right([s.wall_s for s in samples] if not isinstance(samples, _Samples) else samples.walls,
                            wall_s)
    if i == 0:
        return samples[0].lat_deg, samples[0].lon_deg
    if i == len(samples):
        return samples[-1].lat_deg, samples[-1].lon_deg
    a, b = samples[i - 1], samples[i]
    f = (wall_s - a.wall_s) / max(b.wall_s - a.wall_s, 1e-9)
    return a.lat_deg + f * (b.lat_deg - a.lat_deg), a.lon_deg + f * (b.lon_deg - a.lon_deg)


class _Samples(list):  # type: ignore[type-arg]
    """Samples in reception order, with their times kept beside them for bisect."""

    def __init__(self) -> None:
        super().__init__()
        self.walls: list[float] = []

    def append(self, sample: Sample) -> None:  # type: ignore[override]
        super().append(sample)  # first: a reader in another thread never finds a time without its sample
        self.walls.append(sample.wall_s)


def connect(url: str, timeout_s: float = 20.0, source_system: int = 250) -> Any:
    """A pymavlink link to a SITL port, retried while it does not listen yet (SITL opens SERIAL1/2 once booted)."""
    deadline = time.monotonic() + timeout_s
    port = int(url.rpartition(":")[2])
    while port_free(port) and time.monotonic() < deadline:  # pymavlink would retry with a print and a 1 s sleep
        time.sleep(0.05)
    while True:
        try:
            return mavutil.mavlink_connection(url, source_system=source_system, source_component=191)
        except OSError:
            if time.monotonic() > deadline:
                raise
            time.sleep(0.2)


class Truth:
    """A SITL's truth on a link of its own: SIM_STATE (position, velocity, attitude of the simulator, not the EKF),
    HEARTBEAT (armed) and STATUSTEXT, read by a thread. Subclasses do more on each pass (``tick``)."""

    def __init__(self, url: str, sysid: int = 1, speedup: float = 1.0, truth_hz: float = 25.0, name: str = "sitl",
                 source_system: int = 250) -> None:
        self.url, self.sysid, self.speedup, self.truth_hz, self.name = url, sysid, speedup, truth_hz, name
        self.link = connect(url, source_system=source_system)
        self.lock = threading.Lock()  # sends from the thread and the test's
        self.samples: list[Sample] = _Samples()
        self.reports: list[Report] = []
        self._unpaired_boot: tuple[float, float] | None = None
        self.texts: list[tuple[float, str]] = []
        self.armed = False
        self.armed_changes: list[tuple[float, bool]] = []
        self.mode = -1
        self.acks: dict[int, int] = {}
        self.boot_s = math.nan  # the vehicle's newest time_boot_ms (s), and when it came
        self.boot_wall_s = math.nan
        self.error: BaseException | None = None
        self._next_ask = 0.0
        self._asked: dict[int, int] = {}  # SET_MESSAGE_INTERVAL sent, per message
        self._times: dict[int, list[float]] = {}  # reception times of the last second, per message asked for
        self._stop = threading.Event()
        self.thread = threading.Thread(target=self._run, name=f"{name} link", daemon=True)
        self.thread.start()

    # ---- the thread --------------------------------------------------------------------------------------------
    def _run(self) -> None:
        next_hb = 0.0
        try:
            while not self._stop.is_set():
                now = time.monotonic()
                if now >= next_hb:
                    with self.lock:
                        self.link.mav.heartbeat_send(ML.MAV_TYPE_GCS, ML.MAV_AUTOPILOT_INVALID, 0, 0,
                                                     ML.MAV_STATE_ACTIVE)
                    next_hb = now + 1.0
                self._ask_streams(now)
                msg = self.link.recv_match(blocking=True, timeout=self.wait_s())
                while msg is not None:
                    self._handle(msg, time.monotonic())
                    msg = self.link.recv_match(blocking=False)
                self.tick(time.monotonic())
        except BaseException as e:  # noqa: BLE001 - kept for the test to report
            if not self._stop.is_set():
                self.error = e

    def wait_s(self) -> float:
        return 0.05

    def streams(self) -> dict[int, float]:
        """The messages and rates (Hz, simulated) to ask for on this link."""
        return {ML.MAVLINK_MSG_ID_SIM_STATE: self.truth_hz, ML.MAVLINK_MSG_ID_GLOBAL_POSITION_INT: self.truth_hz}

    def _ask_streams(self, now: float) -> None:
        """SET_MESSAGE_INTERVAL, again each wall second for a message not coming at 70 % of its rate (a request
        sent while SITL boots may be lost)."""
        if now < self._next_ask:
            return
        self._next_ask = now + 1.0
        for msg_id, hz in self.streams().items():
            times = self._times.setdefault(msg_id, [])
            while times and times[0] < now - 1.0:
                times.pop(0)
            if self._asked.get(msg_id, 0) and len(times) >= 0.7 * hz * self.speedup:
                continue
            with self.lock:
                self.link.mav.command_long_send(self.sysid, 1, ML.MAV_CMD_SET_MESSAGE_INTERVAL, 0, msg_id, 1e6 / hz,
                                                0, 0, 0, 0, 0)
            self._asked[msg_id] = self._asked.get(msg_id, 0) + 1

    def _handle(self, msg: Any, wall: float) -> None:
        if msg.get_srcSystem() != self.sysid:
            return
        kind = msg.get_type()
        times = self._times.get(msg.get_msgId())
        if times is not None:
            times.append(wall)
        if kind == "SIM_STATE":
            sample = Sample(wall, msg.lat_int / 1e7, msg.lon_int / 1e7, msg.alt, (msg.vn, msg.ve, msg.vd), msg.yaw)
            if self._unpaired_boot is not None and wall - self._unpaired_boot[0] < PAIRED_S:
                sample.boot_s, self._unpaired_boot = self._unpaired_boot[1], None
            self.samples.append(sample)
        elif kind == "GLOBAL_POSITION_INT":
            self.boot_s, self.boot_wall_s = msg.time_boot_ms / 1000.0, wall
            last = self.samples[-1] if self.samples else None
            if last is not None and last.boot_s is None and wall - last.wall_s < PAIRED_S:
                last.boot_s = self.boot_s  # SIM_STATE and GLOBAL_POSITION_INT of one loop, asked at one rate
            else:
                self._unpaired_boot = (wall, self.boot_s)
            self.reports.append(Report(wall, msg.time_boot_ms / 1000.0, msg.lat / 1e7, msg.lon / 1e7,
                                       (msg.vx / 100.0, msg.vy / 100.0),
                                       math.radians(msg.hdg / 100.0) if msg.hdg != 65535 else None))
        elif kind == "HEARTBEAT" and msg.get_srcComponent() == 1:
            armed = bool(msg.base_mode & ML.MAV_MODE_FLAG_SAFETY_ARMED)
            if armed != self.armed:
                self.armed_changes.append((wall, armed))
            self.armed, self.mode = armed, int(msg.custom_mode)
        elif kind == "STATUSTEXT":
            self.texts.append((wall, msg.text))
        elif kind == "COMMAND_ACK":
            self.acks[int(msg.command)] = int(msg.result)

    def tick(self, now: float) -> None:
        """Each pass of the thread (after the messages waiting)."""

    # ---- for the test ------------------------------------------------------------------------------------------
    def at(self, wall_s: float) -> tuple[float, float]:
        return interpolate(self.samples, wall_s)

    def clock_ratio(self, since_wall_s: float = -math.inf) -> float | None:
        """The vehicle's clock against the wall clock times the speedup since since_wall_s (1: it kept its
        speedup; below 1: it fell behind), from the reception of its GLOBAL_POSITION_INT."""
        pairs = [(r.wall_s, r.boot_s) for r in self.reports if r.wall_s >= since_wall_s]
        if len(pairs) < 2 or pairs[-1][0] - pairs[0][0] < 1.0:
            return None
        return (pairs[-1][1] - pairs[0][1]) / ((pairs[-1][0] - pairs[0][0]) * self.speedup)

    def restamp(self, window_s: float = 1.0) -> dict[str, float]:
        """After the flight: each sample's and report's time from the vehicle's own clock (time_boot_ms) instead of
        its reception, put on the wall clock by the least delay seen within window_s around it (the link's delay,
        drift followed), so two SITLs' samples compare at one instant whatever the threads reading them were doing.
        Samples without a paired time_boot_ms keep their reception time. Returns what it found."""
        if len(self.reports) < 2:
            return {}
        wall = np.array([r.wall_s for r in self.reports])
        boot = np.array([r.boot_s for r in self.reports])
        order = np.argsort(boot)
        wall, boot = wall[order], boot[order]
        offset = wall - boot / self.speedup
        lo = np.searchsorted(wall, wall - window_s)
        hi = np.searchsorted(wall, wall + window_s)
        least = np.array([offset[a:b].min() for a, b in zip(lo, hi)])

        def on_wall(b: float) -> float:
            return float(b / self.speedup + np.interp(b, boot, least))

        delays = offset - least
        paired = 0
        for s in self.samples:
            if s.boot_s is not None:
                s.wall_s = on_wall(s.boot_s)
                paired += 1
        for r in self.reports:
            r.wall_s = on_wall(r.boot_s)
        ordered = sorted(self.samples, key=lambda x: x.wall_s)
        self.samples = _Samples()
        for s in ordered:
            self.samples.append(s)
        return {"paired_share": paired / max(len(self.samples), 1),
                "delay_above_least_p50_ms": float(1e3 * np.percentile(delays, 50)),
                "delay_above_least_p99_ms": float(1e3 * np.percentile(delays, 99))}

    def check(self) -> None:
        if self.error is not None:
            raise RuntimeError(f"{self.name} link thread failed: {self.error!r}") from self.error

    def stop_reading(self) -> None:
        """Ends the thread (the records stay)."""
        self._stop.set()
        self.thread.join(timeout=5)

    def close(self) -> None:
        self.stop_reading()
        self.link.close()


@dataclass
class Drive:
    """What the rover's thread is doing, and the figures of it."""

    state: str = "booting"        # booting, arming, armed (waiting for start), driving, stopped, failed
    arm_attempts: int = 0
    armed_boot_s: float = math.nan  # the rover's clock when it armed
    start_boot_s: float = math.nan  # ... when it began to drive
    start_wall_s: float = math.nan
    sent: int = 0
    reason: str = ""
    refusals: list[str] = field(default_factory=list)


class Rover(Truth):
    """ArduRover SITL and the thread that arms it and drives its route (see the module's text)."""

    def __init__(self, speedup: float = 1.0, instance: int = 1, home: str = HOME, north_m: float = 20.0,
                 east_m: float = 0.0, heading_deg: float = 90.0, sysid: int = ROVER_SYSID,
                 route: Sequence[tuple[float, float]] = ROUNDED_RECTANGLE, speed_mps: float = 3.0,
                 start: Callable[[], bool] | None = None, send_hz: float = 20.0, truth_hz: float = 25.0,
                 report_hz: float = 10.0, params: dict[str, float] | None = None) -> None:
        self.speedup = speedup
        self.route, self.speed_mps, self.heading0 = tuple(route), speed_mps, math.radians(heading_deg)
        self.start = start or (lambda: True)
        self.send_period = 1.0 / send_hz
        self.report_hz = report_hz
        self.drive = Drive()
        self._next_send = 0.0
        self._next_arm = 0.0
        self.sitl = Sitl("ardurover", instance=instance, speedup=speedup,
                         params={"MAV_SYSID": sysid, **(params or {})},
                         home=offset_home(home, north_m, east_m, heading_deg))
        try:
            super().__init__(self.sitl.url, sysid=sysid, speedup=speedup, truth_hz=truth_hz, name="rover")
            deadline = time.monotonic() + 20
            while port_free(self.sitl.port + 3):  # the bridge's port opens once SITL has booted
                if time.monotonic() > deadline:
                    raise RuntimeError(f"rover SITL did not open {self.target_url}:\n{self.sitl.output()}")
                time.sleep(0.1)
        except BaseException:
            self.sitl.stop()
            raise

    @property
    def target_url(self) -> str:
        """The bridge's link to the rover (SERIAL2; the driver holds SERIAL0)."""
        return self.sitl.url_serial2

    def streams(self) -> dict[int, float]:
        return {ML.MAVLINK_MSG_ID_SIM_STATE: self.truth_hz,
                ML.MAVLINK_MSG_ID_GLOBAL_POSITION_INT: max(self.truth_hz, self.report_hz)}

    def wait_s(self) -> float:
        return min(0.05, self.send_period / 2)

    def boot_now(self, wall: float) -> float:
        """The rover's clock now, from its newest stamp and the speedup since."""
        return self.boot_s + (wall - self.boot_wall_s) * self.speedup

    def send(self, vn: float, ve: float) -> None:
        with self.lock:
            self.link.mav.set_position_target_local_ned_send(
                0, self.sysid, 1, ML.MAV_FRAME_LOCAL_NED, VELOCITY_ONLY, 0, 0, 0, vn, ve, 0, 0, 0, 0, 0, 0)
        self.drive.sent += 1

    def tick(self, now: float) -> None:
        d = self.drive
        if d.state in ("stopped", "failed"):
            return
        if d.state in ("booting", "arming"):
            if self.armed and self.mode == ROVER_GUIDED:
                d.state, d.armed_boot_s = "armed", self.boot_now(now)
                return
            if now < self._next_arm:
                return
            self._next_arm = now + 1.0 / self.speedup  # a simulated second between attempts
            with self.lock:
                if self.mode != ROVER_GUIDED:
                    self.link.mav.set_mode_send(self.sysid, ML.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED, ROVER_GUIDED)
                elif math.isfinite(self.boot_s):
                    d.state = "arming"
                    d.arm_attempts += 1
                    self.link.mav.command_long_send(self.sysid, 1, ML.MAV_CMD_COMPONENT_ARM_DISARM, 0, 1,
                                                    0, 0, 0, 0, 0, 0)
            return
        if d.state == "armed":
            if not self.armed:
                d.state = "booting"  # disarmed again: arm again
                return
            if self.start():
                d.state, d.start_boot_s, d.start_wall_s = "driving", self.boot_now(now), now
            return
        # driving
        if self.mode != ROVER_GUIDED or not self.armed:
            d.state, d.reason = "failed", f"rover left GUIDED/armed while driving (mode {self.mode})"
            return
        if now >= self._next_send:
            self._next_send = now + self.send_period
            heading = route_heading(self.route, self.heading0, self.boot_now(now) - d.start_boot_s)
            self.send(self.speed_mps * math.cos(heading), self.speed_mps * math.sin(heading))

    def stop_driving(self) -> None:
        """Stop at once (zero velocity) and send nothing more (Rover holds still)."""
        if self.drive.state == "driving":
            self.drive.state = "stopped"
            for _ in range(3):
                self.send(0.0, 0.0)

    def wait_armed(self, timeout_s: float) -> bool:
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            self.check()
            if self.drive.state in ("armed", "driving"):
                return True
            time.sleep(0.05)
        return False

    def close(self) -> None:
        try:
            super().close()
        finally:
            self.sitl.stop()

    def __enter__(self) -> "Rover":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def main() -> None:
    """Drive the rover alone for a while and print what it reports against the truth: python tests/sitl/rover.py"""
    import argparse
    import statistics

    p = argparse.ArgumentParser(description=main.__doc__)
    p.add_argument("--speedup", type=float, default=1.0)
    p.add_argument("--drive-s", type=float, default=60.0, help="simulated seconds of driving")
    p.add_argument("--route", choices=("rectangle", "weave"), default="rectangle")
    args = p.parse_args()
    route = ROUNDED_RECTANGLE if args.route == "rectangle" else WEAVE
    t0 = time.monotonic()
    with Rover(speedup=args.speedup, route=route) as rover:
        if not rover.wait_armed(120 / args.speedup + 30):
            raise SystemExit(f"not armed: {rover.drive}, {rover.texts[-5:]}")
        print(f"armed after {time.monotonic() - t0:.1f} s wall, rover clock {rover.drive.armed_boot_s:.1f} s")
        while rover.drive.state != "driving":
            time.sleep(0.05)
        time.sleep(args.drive_s / args.speedup)
        rover.check()
        rover.stop_driving()
        reports = [r for r in rover.reports if r.wall_s > rover.drive.start_wall_s]
        gaps = [b.boot_s - a.boot_s for a, b in zip(reports, reports[1:])]
        lat0, lon0 = rover.samples[0].lat_deg, rover.samples[0].lon_deg
        errs, speeds, slips = [], [], []
        for r in reports:
            t_lat, t_lon = rover.at(r.wall_s)
            n, e = ne_m(r.lat_deg, r.lon_deg, lat0, lon0)
            tn, te = ne_m(t_lat, t_lon, lat0, lon0)
            errs.append(math.hypot(n - tn, e - te))
            speed = math.hypot(*r.vel_ne)
            speeds.append(speed)
            if speed > 1 and r.hdg_rad is not None:
                slips.append(math.degrees(math.remainder(r.hdg_rad - math.atan2(r.vel_ne[1], r.vel_ne[0]),
                                                         2 * math.pi)))
        q = statistics.quantiles
        print(f"GLOBAL_POSITION_INT: {len(reports)} in {reports[-1].boot_s - reports[0].boot_s:.1f} s of the "
              f"rover's clock, gap p50 {statistics.median(gaps):.3f} max {max(gaps):.3f} s")
        print(f"reported vs truth (reception-time interpolated): p50 {statistics.median(errs):.2f} "
              f"p95 {q(errs, n=20)[-1]:.2f} max {max(errs):.2f} m")
        print(f"speed p50 {statistics.median(speeds):.2f} max {max(speeds):.2f} m/s; hdg - course p50 "
              f"{statistics.median(slips):.1f} p5 {q(slips, n=20)[0]:.1f} p95 {q(slips, n=20)[-1]:.1f} deg")
        print("texts:", [t for _, t in rover.texts[-8:]])


if __name__ == "__main__":
    main()
