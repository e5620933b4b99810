"""firmware_sim against ArduCopter SITL: the same GUIDED manoeuvres flown on both over MAVLink (plain pymavlink), the
responses measured the same way and compared.

    python tests/sitl/conformance.py [--speedup X] [--json out.json]

prints a comparison table and exits 1 when a criterion fails (2 when a flight could not be flown).

The flight (one per vehicle, in this order; times are the vehicle's own simulated seconds, from the time_boot_ms of its
messages, so the figures do not depend on the speedup or the machine):
 1. take-off: GUIDED re-sent before each arming attempt (SITL arms only ~42 s after boot), NAV_TAKEOFF 10 m; the time
    from the command to 9.5 m.
 2. velocity steps from a hover, velocity-only SET_POSITION_TARGET_LOCAL_NED (type_mask 3527) at 50 Hz: 2 m/s north
    for 5 s (90 % rise time, distance in 5 s), then 1 m/s down and 1 m/s up for 3 s each (90 % rise time).
 3. a landing-like trajectory, streamed at 60 Hz: 3 m/s on a 9 m-radius arc with 3 m of descent, speed ramped up and
    down smoothly (accelerations <= 2 m/s^2), once as position+velocity+acceleration (type_mask 0b110000000000) and
    once as velocity+acceleration (0b110000000111) on the same path from where the vehicle is; the distance between
    the target and LOCAL_POSITION_NED and the velocity error, p50/p95.
 4. GUID_TIMEOUT 0.5 s (PARAM_SET), 2 m/s north streamed, then nothing: how long the vehicle keeps going (speed above
    90 %) and when it has stopped (below 0.2 m/s).

Criteria (the issue "firmware_sim agrees with SITL"): every 90 % rise time within 0.3 s of SITL's, every tracking p95
within 30 % of SITL's; also the take-off within 1 s and the GUID_TIMEOUT keep-going time within 0.3 s.

SITL is instance 3 (-I3: TCP 5790, 5792, 5793), no ship; firmware_sim on a free port (--tcp 127.0.0.1:0).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import pathlib
import select
import subprocess
import sys
import threading
import time
from collections import deque
from dataclasses import dataclass, field
from typing import Any, Callable

os.environ.setdefault("MAVLINK20", "1")

import numpy as np  # noqa: E402
from pymavlink import mavutil  # noqa: E402

from landguide.cli import stop_process  # noqa: E402

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parents[1]
if str(HERE) not in sys.path:
    sys.path.insert(0, str(HERE))
import sitl_process  # noqa: E402

ML = mavutil.mavlink
GUIDED = 4
MASK_VEL = 3527                # 0b110111000111: velocity only, yaw and yaw rate ignored
MASK_POS = 3576                # position only
MASK_PVA = 0b110000000000      # position + velocity + acceleration
MASK_VA = 0b110000000111       # velocity + acceleration
SITL_INSTANCE = 3
TAKEOFF_ALT_M = 10.0


class FlightError(RuntimeError):
    """The flight could not be flown (no heartbeat, arming refused, a timeout)."""


# ---- the trajectory -----------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Path:
    """3 m/s on an arc of radius `radius_m`, speed ramped from 0 and back to 0 over `ramp_s` (a raised-cosine
    acceleration), `descent_m` lost on a smoothstep over the whole run. Relative to the start point and heading north
    at the start; turning right (clockwise seen from above)."""

    speed_ms: float = 3.0
    radius_m: float = 9.0
    ramp_s: float = 4.0
    cruise_s: float = 10.0
    descent_m: float = 3.0

    @property
    def duration_s(self) -> float:
        return 2 * self.ramp_s + self.cruise_s

    def _arc(self, t: float) -> tuple[float, float, float]:
        """Arc length, speed and tangential acceleration at t."""
        v, tr, tc = self.speed_ms, self.ramp_s, self.cruise_s
        w = 2 * math.pi / tr

        def up(u: float) -> tuple[float, float, float]:  # 0 <= u <= tr
            s = v / tr * (u * u / 2 - (1 - math.cos(w * u)) / (w * w))
            return s, v / tr * (u - math.sin(w * u) / w), v / tr * (1 - math.cos(w * u))

        s_ramp = v * tr / 2
        t = min(max(t, 0.0), self.duration_s)
        if t <= tr:
            return up(t)
        if t <= tr + tc:
            return s_ramp + v * (t - tr), v, 0.0
        u = self.duration_s - t  # mirror image of the ramp up
        s, sp, a = up(u)
        return 2 * s_ramp + v * tc - s, sp, -a

    def at(self, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(position, velocity, acceleration) NED relative to the start, at t seconds from the start."""
        s, sp, at = self._arc(t)
        r = self.radius_m
        th = s / r                                  # heading turned, rad
        pos = np.array([r * math.sin(th), r * (1 - math.cos(th)), 0.0])
        tang = np.array([math.cos(th), math.sin(th), 0.0])
        normal = np.array([-math.sin(th), math.cos(th), 0.0])
        vel = tang * sp
        acc = tang * at + normal * sp * sp / r
        big_t = self.duration_s
        x = min(max(t / big_t, 0.0), 1.0)
        d = self.descent_m
        pos[2] = d * (3 * x * x - 2 * x ** 3)
        vel[2] = d * (6 * x - 6 * x * x) / big_t if 0 < t < big_t else 0.0
        acc[2] = d * (6 - 12 * x) / big_t ** 2 if 0 < t < big_t else 0.0
        return pos, vel, acc

    def max_accel(self) -> float:
        return max(float(np.linalg.norm(self.at(t)[2])) for t in np.arange(0, self.duration_s, 0.01))


PATH = Path()


# ---- the link --------------------------------------------------------------------------------------------------------
@dataclass
class Sample:
    t: float                # vehicle time, s since boot
    pos: np.ndarray
    vel: np.ndarray


@dataclass
class Vehicle:
    """One MAVLink connection to the autopilot (SITL or firmware_sim), with its clock and its samples."""

    url: str
    speedup: float
    name: str
    m: Any = None
    samples: list[Sample] = field(default_factory=list)
    acks: deque = field(default_factory=lambda: deque(maxlen=50))
    texts: list[tuple[float, str]] = field(default_factory=list)
    params: dict[str, float] = field(default_factory=dict)
    heartbeat: Any = None
    attitudes: list[tuple[float, float, float, float]] = field(default_factory=list)
    offsets: deque = field(default_factory=lambda: deque(maxlen=100))
    next_gcs_heartbeat: float = 0.0

    def connect(self, timeout_s: float = 60.0) -> None:
        self.m = mavutil.mavlink_connection(self.url, source_system=255, source_component=190, retries=20,
                                            reconnect_delay=0.25)
        deadline = time.monotonic() + timeout_s
        while self.heartbeat is None:
            if time.monotonic() > deadline:
                raise FlightError(f"{self.name}: no HEARTBEAT within {timeout_s} s")
            self.pump(0.1)

    def close(self) -> None:
        if self.m is not None:
            self.m.close()

    # ---- clock: the vehicle's time_boot_ms, mapped to the wall clock
    def _stamp(self, boot_ms: int) -> None:
        now = time.monotonic()
        self.offsets.append((now, now * self.speedup - boot_ms / 1000.0))

    def now(self) -> float:
        """The vehicle's time (s since its boot) now: the smallest recent offset of its stamps (the least delayed)."""
        if not self.offsets:
            return math.nan
        wall = time.monotonic()
        recent = [o for w, o in self.offsets if wall - w < 2.0] or [self.offsets[-1][1]]
        return wall * self.speedup - min(recent)

    # ---- messages
    def pump(self, wait_s: float = 0.0) -> None:
        """Reads everything that has arrived, waiting up to wait_s (wall) for the first byte."""
        if wait_s > 0:
            select.select([self.m.fd], [], [], wait_s)
        while True:
            msg = self.m.recv_msg()
            if msg is None:
                break
            self._handle(msg)
        wall = time.monotonic()
        if wall >= self.next_gcs_heartbeat:
            self.next_gcs_heartbeat = wall + 1.0
            self.m.mav.heartbeat_send(ML.MAV_TYPE_GCS, ML.MAV_AUTOPILOT_INVALID, 0, 0, 0)

    def _handle(self, msg: Any) -> None:
        kind = msg.get_type()
        if kind == "BAD_DATA" or msg.get_srcSystem() != 1:
            return
        if hasattr(msg, "time_boot_ms") and kind in ("LOCAL_POSITION_NED", "ATTITUDE", "SYSTEM_TIME"):
            self._stamp(msg.time_boot_ms)
        if kind == "LOCAL_POSITION_NED":
            self.samples.append(Sample(msg.time_boot_ms / 1000.0, np.array([msg.x, msg.y, msg.z]),
                                       np.array([msg.vx, msg.vy, msg.vz])))
        elif kind == "ATTITUDE":
            self.attitudes.append((msg.time_boot_ms / 1000.0, msg.roll, msg.pitch, msg.yaw))
        elif kind == "HEARTBEAT" and msg.get_srcComponent() == 1:
            self.heartbeat = msg
        elif kind == "COMMAND_ACK":
            self.acks.append(msg)
        elif kind == "STATUSTEXT":
            self.texts.append((self.now(), msg.text))
        elif kind == "PARAM_VALUE":
            self.params[msg.param_id] = msg.param_value

    def wait(self, sim_s: float, until: Callable[[], bool] | None = None, what: str = "") -> bool:
        """Pumps for sim_s vehicle seconds or until `until()`; True when `until` held."""
        t_end = self.now() + sim_s if math.isfinite(self.now()) else math.nan
        wall_end = time.monotonic() + sim_s / self.speedup * 3 + 5
        while True:
            if until is not None and until():
                return True
            if time.monotonic() > wall_end or (math.isfinite(t_end) and self.now() >= t_end):
                if until is not None and what:
                    raise FlightError(f"{self.name}: {what} not within {sim_s:g} s")
                return False
            self.pump(0.005)

    def command(self, command: int, *params: float, timeout_s: float = 3.0) -> int | None:
        p = list(params) + [0.0] * (7 - len(params))
        self.acks.clear()
        self.m.mav.command_long_send(1, 1, command, 0, *p)
        result: list[int] = []

        def acked() -> bool:
            for a in self.acks:
                if a.command == command:
                    result.append(a.result)
                    return True
            return False
        wall_end = time.monotonic() + timeout_s
        while time.monotonic() < wall_end:
            if acked():
                return result[0]
            self.pump(0.01)
        return None

    def set_interval(self, msg_id: int, hz: float) -> None:
        self.command(ML.MAV_CMD_SET_MESSAGE_INTERVAL, msg_id, 1e6 / hz)

    def set_mode(self, mode: int) -> None:
        self.m.mav.set_mode_send(1, ML.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED, mode)

    @property
    def mode(self) -> int:
        return -1 if self.heartbeat is None else int(self.heartbeat.custom_mode)

    @property
    def armed(self) -> bool:
        return bool(self.heartbeat is not None and self.heartbeat.base_mode & ML.MAV_MODE_FLAG_SAFETY_ARMED)

    def set_param(self, name: str, value: float) -> None:
        self.params.pop(name, None)
        for _ in range(5):
            self.m.mav.param_set_send(1, 1, name.encode(), value, ML.MAV_PARAM_TYPE_REAL32)
            if self.wait(1.0, lambda: name in self.params):
                break
        if abs(self.params.get(name, math.nan) - value) > 1e-4:
            raise FlightError(f"{self.name}: PARAM_SET {name} {value} not echoed ({self.params.get(name)})")

    def stream(self, duration_s: float, rate_hz: float,
               target: Callable[[float], tuple[int, np.ndarray, np.ndarray, np.ndarray]]) -> tuple[float, float]:
        """Sends SET_POSITION_TARGET_LOCAL_NED (frame LOCAL_NED) at rate_hz of vehicle time for duration_s;
        target(t from the start) gives (type_mask, pos, vel, acc). Returns the vehicle times of the first and the
        last setpoint."""
        t0 = self.now()
        period_wall = 1.0 / (rate_hz * self.speedup)
        next_wall = time.monotonic()
        wall_end = next_wall + duration_s / self.speedup * 3 + 5
        last = t0
        while True:
            t = self.now() - t0
            if t >= duration_s or time.monotonic() > wall_end:
                return t0, last
            mask, p, v, a = target(t)
            self.m.mav.set_position_target_local_ned_send(0, 1, 1, ML.MAV_FRAME_LOCAL_NED, mask, *p, *v, *a, 0, 0)
            last = t0 + t
            next_wall += period_wall
            while True:
                remaining = next_wall - time.monotonic()
                if remaining <= 0:
                    break
                self.pump(min(remaining, 0.004))
            if next_wall < time.monotonic() - 0.1:  # fell behind (a stall): do not send a burst
                next_wall = time.monotonic()

    def window(self, t_from: float, t_to: float) -> list[Sample]:
        return [s for s in self.samples if t_from <= s.t <= t_to]

    def position(self) -> np.ndarray:
        return self.samples[-1].pos.copy()


# ---- the flight ------------------------------------------------------------------------------------------------------
def zero3() -> np.ndarray:
    return np.zeros(3)


def vel_target(v: tuple[float, float, float]) -> Callable[[float], tuple[int, np.ndarray, np.ndarray, np.ndarray]]:
    vv = np.array(v, dtype=float)
    return lambda t: (MASK_VEL, zero3(), vv, zero3())


def rise_time(samples: list[Sample], t0: float, axis: int, target: float, fraction: float = 0.9) -> float | None:
    for s in samples:
        if s.t >= t0 and s.vel[axis] * math.copysign(1.0, target) >= fraction * abs(target):
            return round(s.t - t0, 3)
    return None


def interp_pos(samples: list[Sample], t: float) -> np.ndarray:
    ts = np.array([s.t for s in samples])
    ps = np.array([s.pos for s in samples])
    return np.array([np.interp(t, ts, ps[:, i]) for i in range(3)])


def arm_and_take_off(v: Vehicle, out: dict[str, Any], max_wait_s: float = 120.0) -> None:
    """GUIDED re-sent before each arming attempt until armed; NAV_TAKEOFF right after the arming ACK (as a companion
    does: the motors start only ARMING_DELAY, 2 s, after arming, so the take-off time depends on how soon after
    arming the command comes; sent at once it is repeatable)."""
    t_start = v.now()
    while True:
        if v.now() - t_start > max_wait_s:
            raise FlightError(f"{v.name}: not armed within {max_wait_s:g} s: {[t for _, t in v.texts[-5:]]}")
        v.set_mode(GUIDED)
        v.wait(1.5, lambda: v.mode == GUIDED)
        if v.mode == GUIDED:
            t_arm = v.now()
            if v.command(ML.MAV_CMD_COMPONENT_ARM_DISARM, 1) == 0:
                break
        v.wait(2.0)
    out["armed_at_s"] = round(t_arm, 1)
    t_cmd = v.now()
    r = v.command(ML.MAV_CMD_NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, TAKEOFF_ALT_M)
    if r != 0:
        raise FlightError(f"{v.name}: NAV_TAKEOFF -> {r} (mode {v.mode}, armed {v.armed})")
    v.wait(30.0, lambda: bool(v.samples) and v.samples[-1].t > t_cmd and -v.samples[-1].pos[2] >= 9.5,
           "9.5 m after NAV_TAKEOFF")
    s = next(s for s in v.samples if s.t > t_cmd and -s.pos[2] >= 9.5)
    out["takeoff_9p5_s"] = round(s.t - t_cmd, 2)
    out["arm_to_9p5_s"] = round(s.t - t_arm, 2)
    v.wait(4.0)  # settle at 10 m
    late = v.window(v.now() - 1.0, v.now())
    out["takeoff_alt_m"] = round(float(-np.mean([x.pos[2] for x in late])), 2)
    trace_window(v, out, "takeoff", t_cmd - 0.5, s.t + 4.0, t_cmd)
    if not (v.armed and v.mode == GUIDED):
        raise FlightError(f"{v.name}: after the take-off armed {v.armed}, mode {v.mode}")


def velocity_steps(v: Vehicle, out: dict[str, Any]) -> None:
    t0, _ = v.stream(5.0, 50, vel_target((2.0, 0.0, 0.0)))
    w = v.window(t0, t0 + 5.0)
    out["step_north_t90_s"] = rise_time(w, t0, 0, 2.0)
    out["step_north_5s_m"] = round(float(interp_pos(v.samples, t0 + 5.0)[0] - interp_pos(v.samples, t0)[0]), 2)
    out["step_north_max_ms"] = round(max(s.vel[0] for s in w), 2)
    out["step_north_alt_dev_m"] = round(max(abs(s.pos[2] - w[0].pos[2]) for s in w), 2)
    trace_window(v, out, "step_north", t0 - 0.5, t0 + 9.0, t0)
    v.stream(4.0, 50, vel_target((0.0, 0.0, 0.0)))
    t0, _ = v.stream(3.0, 50, vel_target((0.0, 0.0, 1.0)))
    out["step_down_t90_s"] = rise_time(v.window(t0, t0 + 3.0), t0, 2, 1.0)
    trace_window(v, out, "step_down", t0 - 0.5, t0 + 6.0, t0)
    v.stream(3.0, 50, vel_target((0.0, 0.0, 0.0)))
    t0, _ = v.stream(3.0, 50, vel_target((0.0, 0.0, -1.0)))
    out["step_up_t90_s"] = rise_time(v.window(t0, t0 + 3.0), t0, 2, -1.0)
    trace_window(v, out, "step_up", t0 - 0.5, t0 + 6.0, t0)
    v.stream(3.0, 50, vel_target((0.0, 0.0, 0.0)))


def percentiles(x: list[float]) -> tuple[float, float, float]:
    a = np.array(x)
    return round(float(np.percentile(a, 50)), 3), round(float(np.percentile(a, 95)), 3), round(float(a.max()), 3)


def trajectory(v: Vehicle, out: dict[str, Any], key: str, mask: int) -> None:
    origin = v.position()

    def target(t: float) -> tuple[int, np.ndarray, np.ndarray, np.ndarray]:
        p, vel, a = PATH.at(t)
        return mask, origin + p, vel, a

    t0, _ = v.stream(PATH.duration_s, 60, target)
    v.stream(2.0, 60, lambda t: target(PATH.duration_s))  # hold the end point
    pos_err, vel_err = [], []
    for s in v.window(t0, t0 + PATH.duration_s):
        p, vel, _ = PATH.at(s.t - t0)
        pos_err.append(float(np.linalg.norm(origin + p - s.pos)))
        vel_err.append(float(np.linalg.norm(vel - s.vel)))
    if len(pos_err) < 10 * PATH.duration_s:
        raise FlightError(f"{v.name}: only {len(pos_err)} LOCAL_POSITION_NED during the {key} trajectory")
    out[f"{key}_pos_p50_m"], out[f"{key}_pos_p95_m"], out[f"{key}_pos_max_m"] = percentiles(pos_err)
    out[f"{key}_vel_p50_ms"], out[f"{key}_vel_p95_ms"], out[f"{key}_vel_max_ms"] = percentiles(vel_err)
    trace_window(v, out, key, t0 - 1.0, t0 + PATH.duration_s + 2.0, t0)
    out["trace"][key + "_origin"] = origin.tolist()


def trace_window(v: Vehicle, out: dict[str, Any], key: str, t_from: float, t_to: float, t0: float) -> None:
    """The samples of a manoeuvre, kept for --trace (times from its start)."""
    trace = out.setdefault("trace", {})
    trace[key] = [[round(s.t - t0, 3), *np.round(s.pos, 3).tolist(), *np.round(s.vel, 3).tolist()]
                  for s in v.window(t_from, t_to)]
    trace[key + "_attitude"] = [[round(t - t0, 3), round(r, 4), round(p, 4), round(y, 4)]
                                for t, r, p, y in v.attitudes if t_from <= t <= t_to]


def guid_timeout(v: Vehicle, out: dict[str, Any], timeout_s: float = 0.5) -> None:
    v.set_param("GUID_TIMEOUT", timeout_s)
    _, t_last = v.stream(4.0, 50, vel_target((2.0, 0.0, 0.0)))
    v.wait(5.0)
    after = v.window(t_last, t_last + 5.0)

    def speed(s: Sample) -> float:
        return math.hypot(s.vel[0], s.vel[1])
    keep = next((s.t - t_last for s in after if speed(s) < 1.8), None)
    stop = next((s.t - t_last for s in after if speed(s) < 0.2), None)
    out["timeout_keep_s"] = None if keep is None else round(keep, 2)
    out["timeout_stop_s"] = None if stop is None else round(stop, 2)
    out["timeout_dist_m"] = round(float(np.linalg.norm(interp_pos(v.samples, t_last + 5.0)[:2]
                                                       - interp_pos(v.samples, t_last)[:2])), 2)
    # After the stop: does it come back (to a desired position left behind) or hold where it stopped?
    tail = v.window(t_last + 3.0, t_last + 5.0)
    out["timeout_back_ms"] = round(-min(s.vel[0] for s in tail), 2) if tail else None
    trace_window(v, out, "timeout", t_last - 4.0, t_last + 5.0, t_last)


def fly(v: Vehicle) -> dict[str, Any]:
    """The whole conformance flight on a connected vehicle; returns its figures."""
    out: dict[str, Any] = {"vehicle": v.name, "speedup": v.speedup}
    for msg_id, hz in ((ML.MAVLINK_MSG_ID_LOCAL_POSITION_NED, 50), (ML.MAVLINK_MSG_ID_ATTITUDE, 25),
                       (ML.MAVLINK_MSG_ID_SYSTEM_TIME, 5), (ML.MAVLINK_MSG_ID_SYS_STATUS, 1)):
        v.set_interval(msg_id, hz)
    v.wait(2.0, lambda: math.isfinite(v.now()), "a stamped message")
    arm_and_take_off(v, out)
    velocity_steps(v, out)
    trajectory(v, out, "pva", MASK_PVA)
    trajectory(v, out, "va", MASK_VA)
    guid_timeout(v, out)
    samples = v.samples
    gaps = np.diff([s.t for s in samples])
    out["lpn_rate_hz"] = round(float(1.0 / np.median(gaps)), 1) if len(gaps) else None
    return out


# ---- the two vehicles ------------------------------------------------------------------------------------------------
def run_sitl(speedup: float = 3.0) -> dict[str, Any]:
    """Flies ArduCopter SITL (instance 3, no ship)."""
    why = sitl_process.missing("arducopter")
    if why:
        raise FileNotFoundError(why)
    wall0 = time.monotonic()
    sitl = sitl_process.Sitl("arducopter", instance=SITL_INSTANCE, speedup=speedup)
    v = Vehicle(sitl.url, speedup, "SITL")
    try:
        v.connect()
        out = fly(v)
    except FlightError as err:
        raise FlightError(f"{err}\n--- SITL output ---\n{sitl.output()}") from err
    finally:
        v.close()
        sitl.stop()
    out["wall_s"] = round(time.monotonic() - wall0, 1)
    return out


class FirmwareSim:
    """python -m firmware_sim on a free TCP port, no ground vehicle."""

    def __init__(self, speedup: float, ekf_delay_s: float = 3.0, root: pathlib.Path = ROOT) -> None:
        self.cmd = [sys.executable, "-m", "firmware_sim", "--tcp", "127.0.0.1:0", "--speedup", f"{speedup:g}",
                    "--ekf-delay-s", f"{ekf_delay_s:g}", "--no-ship", "--home", sitl_process.HOME,
                    "--duration-s", "900"]
        env = dict(os.environ, PYTHONUNBUFFERED="1", MAVLINK20="1")
        env["PYTHONPATH"] = os.pathsep.join([str(root), env.get("PYTHONPATH", "")]).rstrip(os.pathsep)
        self.proc = subprocess.Popen(self.cmd, cwd=root, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                                     stderr=subprocess.STDOUT, text=True, env=env)
        self.lines: list[str] = []
        self.url = ""
        assert self.proc.stdout is not None
        deadline = time.monotonic() + 30
        while not self.url and time.monotonic() < deadline:
            line = self.proc.stdout.readline()
            if not line:
                break
            self.lines.append(line.rstrip())
            if line.startswith("firmware_sim: tcp:"):
                self.url = line.strip()[len("firmware_sim: "):]
        if not self.url:
            self.stop()
            raise FlightError("firmware_sim did not start:\n" + "\n".join(self.lines))
        self.drain = threading.Thread(target=self._drain, daemon=True)
        self.drain.start()

    def _drain(self) -> None:
        assert self.proc.stdout is not None
        for line in self.proc.stdout:
            self.lines.append(line.rstrip())

    def stop(self) -> None:
        stop_process(self.proc)
        drain = getattr(self, "drain", None)
        if drain is not None:
            drain.join(timeout=5)
        if self.proc.stdout is not None:
            self.proc.stdout.close()


def run_firmware_sim(speedup: float = 3.0, root: pathlib.Path = ROOT) -> dict[str, Any]:
    """Flies firmware_sim (the one in `root`, by default this repository's, by PYTHONPATH)."""
    wall0 = time.monotonic()
    sim = FirmwareSim(speedup, root=root)
    v = Vehicle(sim.url, speedup, "firmware_sim")
    try:
        v.connect()
        out = fly(v)
    except FlightError as err:
        raise FlightError(f"{err}\n--- firmware_sim output ---\n" + "\n".join(sim.lines[-40:])) from err
    finally:
        v.close()
        sim.stop()
    out["wall_s"] = round(time.monotonic() - wall0, 1)
    return out


# ---- the comparison --------------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Criterion:
    key: str
    kind: str        # "abs": |fs - sitl| <= tol; "rel": |fs - sitl| <= tol * sitl; "": shown, not judged
    tol: float = 0.0
    label: str = ""


CRITERIA: tuple[Criterion, ...] = (
    Criterion("takeoff_9p5_s", "abs", 1.0, "take-off: NAV_TAKEOFF 10 m to 9.5 m, s"),
    Criterion("step_north_t90_s", "abs", 0.3, "2 m/s north step: 90 % rise, s"),
    Criterion("step_north_5s_m", "", 0.0, "2 m/s north step: distance in 5 s, m"),
    Criterion("step_north_max_ms", "", 0.0, "2 m/s north step: peak speed, m/s"),
    Criterion("step_down_t90_s", "abs", 0.3, "1 m/s down step: 90 % rise, s"),
    Criterion("step_up_t90_s", "abs", 0.3, "1 m/s up step: 90 % rise, s"),
    Criterion("pva_pos_p50_m", "", 0.0, "pos+vel+acc trajectory: position error p50, m"),
    Criterion("pva_pos_p95_m", "rel", 0.3, "pos+vel+acc trajectory: position error p95, m"),
    Criterion("pva_vel_p50_ms", "", 0.0, "pos+vel+acc trajectory: velocity error p50, m/s"),
    Criterion("pva_vel_p95_ms", "rel", 0.3, "pos+vel+acc trajectory: velocity error p95, m/s"),
    Criterion("va_pos_p50_m", "", 0.0, "vel+acc trajectory: position error p50, m"),
    Criterion("va_pos_p95_m", "rel", 0.3, "vel+acc trajectory: position error p95, m"),
    Criterion("va_vel_p50_ms", "", 0.0, "vel+acc trajectory: velocity error p50, m/s"),
    Criterion("va_vel_p95_ms", "rel", 0.3, "vel+acc trajectory: velocity error p95, m/s"),
    Criterion("timeout_keep_s", "abs", 0.3, "GUID_TIMEOUT 0.5 s: keeps 90 % of the speed for, s"),
    Criterion("timeout_stop_s", "", 0.0, "GUID_TIMEOUT 0.5 s: below 0.2 m/s after, s"),
    Criterion("timeout_dist_m", "", 0.0, "GUID_TIMEOUT 0.5 s: distance after the last one, m"),
)


def judge(c: Criterion, sitl: Any, fs: Any) -> bool | None:
    if not c.kind:
        return None
    if sitl is None or fs is None:
        return False
    if c.kind == "abs":
        return abs(fs - sitl) <= c.tol + 1e-9
    return abs(fs - sitl) <= c.tol * abs(sitl) + 1e-9


def compare(sitl: dict[str, Any], fs: dict[str, Any]) -> list[dict[str, Any]]:
    rows = []
    for c in CRITERIA:
        a, b = sitl.get(c.key), fs.get(c.key)
        crit = "" if not c.kind else (f"within {c.tol:g} s" if c.kind == "abs" else f"within {100 * c.tol:g} %")
        rows.append({"key": c.key, "label": c.label, "sitl": a, "firmware_sim": b, "criterion": crit,
                     "ok": judge(c, a, b)})
    return rows


def table(rows: list[dict[str, Any]]) -> str:
    def fmt(x: Any) -> str:
        return "-" if x is None else f"{x:g}" if isinstance(x, (int, float)) else str(x)
    lines = [f"| {'':52} | {'SITL':>7} | {'firmware_sim':>12} | {'criterion':<12} |    |",
             f"|{'-' * 54}|{'-' * 9}|{'-' * 14}|{'-' * 14}|----|"]
    for r in rows:
        ok = "" if r["ok"] is None else ("ok" if r["ok"] else "FAIL")
        lines.append(f"| {r['label']:52} | {fmt(r['sitl']):>7} | {fmt(r['firmware_sim']):>12} | "
                     f"{r['criterion']:<12} | {ok:<2} |")
    return "\n".join(lines)


def failures(rows: list[dict[str, Any]]) -> list[str]:
    return [f"{r['label']}: SITL {r['sitl']}, firmware_sim {r['firmware_sim']} (criterion: {r['criterion']})"
            for r in rows if r["ok"] is False]


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--speedup", type=float, default=3.0, help="both simulators' speedup (default 3)")
    p.add_argument("--json", type=pathlib.Path, help="write both vehicles' figures and the comparison here")
    p.add_argument("--sitl-results", type=pathlib.Path,
                   help="take SITL's figures from an earlier --json output instead of flying SITL (for iterating "
                        "on firmware_sim)")
    p.add_argument("--trace", type=pathlib.Path, help="write the manoeuvres' samples (t, x, y, z, vx, vy, vz) here")
    p.add_argument("--firmware-sim-root", type=pathlib.Path, default=ROOT,
                   help="fly the firmware_sim package found in this folder (default: this repository)")
    p.add_argument("--only", choices=("sitl", "firmware_sim"), help="fly one vehicle only and print its figures")
    a = p.parse_args(argv)
    try:
        if a.only == "firmware_sim":
            fs = run_firmware_sim(a.speedup, a.firmware_sim_root)
            trace = fs.pop("trace", None)
            if a.trace:
                a.trace.write_text(json.dumps({"firmware_sim": trace}))
            print(json.dumps(fs, indent=1))
            return 0
        if a.sitl_results:
            sitl = json.loads(a.sitl_results.read_text())["sitl"]
        else:
            sitl = run_sitl(a.speedup)
        traces = {"sitl": sitl.pop("trace", None)}
        if a.only == "sitl":
            if a.trace:
                a.trace.write_text(json.dumps(traces))
            print(json.dumps(sitl, indent=1))
            if a.json:
                a.json.write_text(json.dumps({"sitl": sitl}, indent=1))
            return 0
        fs = run_firmware_sim(a.speedup, a.firmware_sim_root)
        traces["firmware_sim"] = fs.pop("trace", None)
        if a.trace:
            a.trace.write_text(json.dumps(traces))
    except (FlightError, FileNotFoundError, RuntimeError) as err:
        print(f"conformance: {err}", file=sys.stderr)
        return 2
    rows = compare(sitl, fs)
    print(f"SITL: speedup {sitl['speedup']:g}, {sitl.get('wall_s')} s wall; firmware_sim: speedup "
          f"{fs['speedup']:g}, {fs.get('wall_s')} s wall")
    print(table(rows))
    bad = failures(rows)
    if a.json:
        a.json.write_text(json.dumps({"sitl": sitl, "firmware_sim": fs, "rows": rows}, indent=1))
    if bad:
        print("\nFAILED:\n  " + "\n  ".join(bad))
        return 1
    print("\nall criteria hold")
    return 0


if __name__ == "__main__":
    sys.exit(main())
