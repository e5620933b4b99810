"""Relative fixes: the deck's position measured from the UAV, not by the deck's own receiver.

- ``LandingTargetSource``: MAVLink LANDING_TARGET, as a downward camera or an IR beacon sends it to a precision
  landing: the angles to the target and its distance, or its position x/y/z with position_valid, in the frames the
  autopilots accept (ArduPilot AC_PrecLand_MAVLink::handle_msg: MAV_FRAME_BODY_FRD and MAV_FRAME_LOCAL_FRD; PX4
  MavlinkReceiver::handle_message_landing_target: position_valid in MAV_FRAME_LOCAL_NED) and MAV_FRAME_LOCAL_OFFSET_NED;
  on the autopilot's link (another component's, e.g. MAV_COMP_ID_CAMERA, which the autopilot routes to every link) or
  on a link of its own.
- ``RtkBaselineSource``: GPS_RTK / GPS2_RTK's moving-baseline vector (NED, mm), from the base antenna to the rover's
  (u-blox RELPOSNED, Septentrio's; ArduPilot's GPS drivers fill it so), from a receiver pair with one antenna on the
  deck and one on the UAV; on its own link or the autopilot's.

Each turns a measurement into a relative ``TargetFix``: the vector UAV->deck (NED) added to the UAV's own measured
position (LOCAL_POSITION_NED, interpolated) at the time the measurement was taken, with its 1-sigma. A message that
cannot be used is refused and counted by its reason's name (``refused``), never flown.
"""

from __future__ import annotations

import math
import os
from collections import Counter, deque
from typing import Any, Protocol

import numpy as np

os.environ.setdefault("MAVLINK20", "1")
from pymavlink import mavutil  # noqa: E402

from landguide.bridge.targets import BootClock, LocalFrame, TargetFix, TargetSource, onboard_heartbeat  # noqa: E402
from landguide.bridge.transport import GuardedTransport, open_connection  # noqa: E402

ML = mavutil.mavlink
HISTORY_S = 10.0  # how far back the UAV's own positions and attitudes are kept (a fix older than this is refused)
EXTRAPOLATE_S = 0.1  # a fix this much newer than the newest report: the UAV's position moved on by its velocity


class UavHistory:
    """The UAV's measured states on the bridge's clock (the autopilot's time_boot_ms through its BootClock):
    LOCAL_POSITION_NED (position, velocity) and ATTITUDE (roll, pitch, yaw), interpolated at a measurement's time."""

    def __init__(self, keep_s: float = HISTORY_S) -> None:
        self.keep_s = keep_s
        self.pos: deque[tuple[float, float, float, float, float, float, float]] = deque()
        self.att: deque[tuple[float, float, float, float]] = deque()

    def add_position(self, t_s: float, pos: np.ndarray, vel: np.ndarray) -> None:
        if self.pos and t_s < self.pos[-1][0]:  # the autopilot's clock went back (a reboot): a new history
            self.pos.clear()
        self.pos.append((t_s, float(pos[0]), float(pos[1]), float(pos[2]), float(vel[0]), float(vel[1]),
                         float(vel[2])))
        while self.pos and self.pos[0][0] < t_s - self.keep_s:
            self.pos.popleft()

    def add_attitude(self, t_s: float, roll: float, pitch: float, yaw: float) -> None:
        if self.att and t_s < self.att[-1][0]:
            self.att.clear()
        if self.att:  # unwrapped, so that interpolation across +-pi is right
            yaw = self.att[-1][3] + math.remainder(yaw - self.att[-1][3], 2 * math.pi)
        self.att.append((t_s, roll, pitch, yaw))
        while self.att and self.att[0][0] < t_s - self.keep_s:
            self.att.popleft()

    def position_at(self, t_s: float) -> np.ndarray | None:
        """The UAV's measured NED position at t_s: interpolated between reports, or moved on by the newest velocity
        up to EXTRAPOLATE_S past it; None outside that."""
        if not self.pos or t_s < self.pos[0][0]:
            return None
        last = self.pos[-1]
        if t_s >= last[0]:
            if t_s - last[0] > EXTRAPOLATE_S:
                return None
            return np.array(last[1:4]) + (t_s - last[0]) * np.array(last[4:7])
        a = np.asarray(self.pos)
        return np.array([np.interp(t_s, a[:, 0], a[:, k]) for k in (1, 2, 3)])

    def attitude_at(self, t_s: float, max_gap_s: float = 0.25) -> tuple[float, float, float] | None:
        """Roll, pitch, yaw (rad) at t_s, interpolated; None when no ATTITUDE brackets it within max_gap_s."""
        if not self.att or t_s < self.att[0][0] - max_gap_s or t_s > self.att[-1][0] + max_gap_s:
            return None
        a = np.asarray(self.att)
        roll, pitch, yaw = (float(np.interp(t_s, a[:, 0], a[:, k])) for k in (1, 2, 3))
        return roll, pitch, math.remainder(yaw, 2 * math.pi)


def body_to_ned(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """The rotation from body FRD to NED (ZYX Euler angles, as MAVLink's ATTITUDE and ArduPilot's Tbn)."""
    cr, sr, cp, sp, cy, sy = math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch), math.cos(yaw), \
        math.sin(yaw)
    return np.array([[cp * cy, sr * sp * cy - cr * sy, cr * sp * cy + sr * sy],
                     [cp * sy, sr * sp * sy + cr * cy, cr * sp * sy - sr * cy],
                     [-sp, sr * cp, cr * cp]])


class UavProvider(Protocol):
    history: UavHistory


class RelativeSource(TargetSource):
    """A relative source's common part: the UAV's history (attach), its own link or the autopilot's (offer), the
    refusals counted by name, and the fix from a measured vector UAV->deck."""

    kind = "relative"
    needs_attitude = False
    latency_s = 0.0  # how much older than sent its measurements are

    def __init__(self, connect: str | None, source_system: int, source_component: int, max_range_m: float) -> None:
        super().__init__()
        self.refused: Counter[str] = Counter()
        self.used = 0  # fixes made (the estimator may still gate them)
        self.max_range_m = max_range_m
        self.uav: UavProvider | None = None
        self.pending: list[TargetFix] = []
        self.clock = BootClock()
        self.link = (open_connection(connect, f"--{self.kind.replace('_', '-')}", source_system=source_system,
                                     source_component=source_component, retries=0) if connect else None)
        self.transport = (GuardedTransport(self.link, f"the {self.kind} link {connect}", self._transport_changed)
                          if self.link is not None else None)
        self._next_heartbeat_s = -math.inf

    def attach(self, uav: UavProvider) -> None:
        """Where the UAV's own measured positions (and attitudes) come from: the bridge's Link."""
        self.uav = uav

    def _transport_changed(self, text: str) -> None:
        self.last_error = text

    def refuse(self, name: str, why: str) -> None:
        """A message not used: counted under name, why kept as last_error."""
        self.refused[name] += 1
        self._reject(f"{name}: {why}")

    def offer(self, msg: Any, now_s: float, frame: LocalFrame | None) -> None:
        if self.link is None:
            self.take(msg, now_s, frame)

    def take(self, msg: Any, now_s: float, frame: LocalFrame | None) -> None:
        raise NotImplementedError

    def poll(self, now_s: float, frame: LocalFrame | None) -> list[TargetFix]:
        if self.link is not None:
            if self.transport is not None:
                self.transport.poll()
            if now_s >= self._next_heartbeat_s:  # a UDP sender learns where we are from what we send
                onboard_heartbeat(self.link)
                self._next_heartbeat_s = now_s + 1.0
            while (msg := self.link.recv_match(blocking=False)) is not None:
                if msg.get_type() != "BAD_DATA":
                    self.take(msg, now_s, frame)
        fixes, self.pending = self.pending, []
        return fixes

    def close(self) -> None:
        if self.link is not None:
            self.link.close()

    def fix(self, taken_s: float, age_s: float, vec_ned: np.ndarray, sigma_m: float) -> None:
        """The fix of a vector UAV->deck measured at taken_s - age_s (bridge clock): the UAV's measured position
        then, plus the vector; refused when the UAV's position at that time is not known."""
        if self.uav is None:
            self.refuse("no_uav_history", "the source is not attached to the UAV's telemetry")
            return
        pos = self.uav.history.position_at(taken_s - age_s)
        if pos is None:
            self.refuse("no_uav_position", f"no LOCAL_POSITION_NED at the fix's time ({taken_s - age_s:.2f} s)")
            return
        self.used += 1
        self.pending.append(TargetFix(taken_s, float(pos[0] + vec_ned[0]), float(pos[1] + vec_ned[1]), age_s=age_s,
                                      relative=True, pos_sigma_m=sigma_m))

    def check_range(self, vec_ned: np.ndarray) -> bool:
        rng = float(np.linalg.norm(vec_ned))
        if not math.isfinite(rng) or rng > self.max_range_m:
            self.refuse("range", f"a distance of {rng:.4g} m, beyond relative_max_range_m ({self.max_range_m:g} m)")
            return False
        return True

    def stats(self) -> dict[str, Any]:
        return {"source": self.name, "fixes": self.used, "refused": dict(self.refused),
                "last_error": self.last_error}


class LandingTargetSource(RelativeSource):
    """LANDING_TARGET (see the module's text). Angles (position_valid 0): ArduPilot's convention, the unit vector
    (-tan(angle_y), tan(angle_x), 1) in the frame, times distance (must be > 0: the bridge has no rangefinder).
    Position (position_valid 1): x/y/z in the frame; in MAV_FRAME_LOCAL_NED the target's position in the autopilot's
    local frame (PX4's x_abs: already the UAV's position plus the vector). BODY_FRD is rotated by the UAV's
    attitude, LOCAL_FRD by its yaw (ATTITUDE at the measurement's time), LOCAL_OFFSET_NED is a NED vector.
    time_usec, the sender's clock, is put on the bridge's by a BootClock (0: none, the reception time), and the
    measurement is latency_s older than that (a stamp cannot say how long the frame took: ArduPilot's PLND_LAG).
    1-sigma: sigma_m + sigma_per_m * distance (a camera's error grows with
    range)."""

    kind = "landing_target"
    FRAMES = {ML.MAV_FRAME_BODY_FRD: "BODY_FRD", ML.MAV_FRAME_LOCAL_FRD: "LOCAL_FRD",
              ML.MAV_FRAME_LOCAL_NED: "LOCAL_NED", ML.MAV_FRAME_LOCAL_OFFSET_NED: "LOCAL_OFFSET_NED"}

    def __init__(self, connect: str | None = None, *, sysid: int = 0, compid: int = 0, autopilot_compid: int = 1,
                 sigma_m: float = 0.01, sigma_per_m: float = 0.005, latency_s: float = 0.075,
                 max_range_m: float = 100.0, source_system: int = 1, source_component: int = 191) -> None:
        super().__init__(connect, source_system, source_component, max_range_m)
        self.sysid, self.compid, self.autopilot_compid = sysid, compid, autopilot_compid
        self.sigma_m, self.sigma_per_m, self.latency_s = sigma_m, sigma_per_m, latency_s
        self.needs_attitude = True
        self.name = "landing_target" + (f" on {connect}" if connect else " on the autopilot's link")

    def take(self, msg: Any, now_s: float, frame: LocalFrame | None) -> None:
        if msg.get_type() != "LANDING_TARGET":
            return
        if self.sysid and msg.get_srcSystem() != self.sysid:
            return
        if self.compid and msg.get_srcComponent() != self.compid:
            return
        if not self.compid and self.link is None and msg.get_srcComponent() == self.autopilot_compid:
            return  # the autopilot's own (PX4 streams its estimator's target as LANDING_TARGET): not a measurement
        self.handle(msg, now_s)

    def handle(self, msg: Any, now_s: float) -> None:
        name = self.FRAMES.get(int(msg.frame))
        if name is None:
            self.refuse("frame", f"frame {msg.frame} (accepted: BODY_FRD 12, LOCAL_FRD 20, LOCAL_NED 1 with "
                                 "position_valid, LOCAL_OFFSET_NED 7)")
            return
        valid = int(msg.position_valid) == 1
        values = (msg.x, msg.y, msg.z, msg.distance) if valid else (msg.angle_x, msg.angle_y, msg.distance)
        if not all(math.isfinite(v) for v in values):
            self.refuse("not_finite", f"a field not finite ({'x/y/z/distance' if valid else 'angles/distance'})")
            return
        # time_usec is taken as the send time on the sender's clock (jitter out); the processing latency is known
        taken_s = self.clock.local(msg.time_usec / 1000.0, now_s) if msg.time_usec else now_s
        age_s = self.latency_s
        if valid:
            vec = np.array([msg.x, msg.y, msg.z], dtype=float)
            if name == "LOCAL_NED":  # the target's position in the local frame (PX4's)
                if not abs(vec[0]) <= 1e5 or not abs(vec[1]) <= 1e5:
                    self.refuse("range", f"a local position of {vec[0]:.4g}, {vec[1]:.4g} m")
                    return
                rng = msg.distance if msg.distance > 0 else 0.0
                self.used += 1
                self.pending.append(TargetFix(taken_s, float(vec[0]), float(vec[1]), age_s=age_s, relative=True,
                                              pos_sigma_m=self.sigma_m + self.sigma_per_m * rng))
                return
        else:
            if name == "LOCAL_NED":
                self.refuse("frame", "angles (position_valid 0) in LOCAL_NED: a position frame")
                return
            if not msg.distance > 0:
                self.refuse("no_distance", "angles without a distance (the bridge has no rangefinder)")
                return
            if not (abs(msg.angle_x) < math.pi / 2 and abs(msg.angle_y) < math.pi / 2):
                self.refuse("angle", f"angles {msg.angle_x:.3g}, {msg.angle_y:.3g} rad beyond 90 deg")
                return
            unit = np.array([-math.tan(msg.angle_y), math.tan(msg.angle_x), 1.0])
            vec = unit / np.linalg.norm(unit) * float(msg.distance)
        if not self.check_range(vec):
            return
        if name in ("BODY_FRD", "LOCAL_FRD"):
            attitude = self.uav.history.attitude_at(taken_s - age_s) if self.uav is not None else None
            if attitude is None:
                self.refuse("no_attitude", "no ATTITUDE at the fix's time (a body frame needs it)")
                return
            roll, pitch, yaw = attitude
            vec = body_to_ned(roll, pitch, yaw) @ vec if name == "BODY_FRD" else body_to_ned(0.0, 0.0, yaw) @ vec
        self.fix(taken_s, age_s, vec, self.sigma_m + self.sigma_per_m * float(np.linalg.norm(vec)))


class RtkBaselineSource(RelativeSource):
    """GPS_RTK / GPS2_RTK (see the module's text): baseline_coords_type 1 (NED) only; baseline_a/b/c_mm the vector
    from the base antenna to the rover's. base says where the base is: 'deck' (the UAV's receiver is the rover; the
    deck's position is then minus the baseline) or 'uav'. accuracy (mm, when > 0) is the fix's 1-sigma, else
    sigma_m. iar_num_hypotheses above 1 is a float solution (the integer ambiguities not resolved): refused when
    fixed_only. time_last_baseline_ms (the sender's boot clock; ArduPilot sends 0) through a BootClock (else the
    reception time), the epoch latency_s older than that."""

    kind = "rtk"

    def __init__(self, connect: str | None = None, *, sysid: int = 0, base: str = "deck", sigma_m: float = 0.02,
                 latency_s: float = 0.1, fixed_only: bool = True, max_range_m: float = 100.0,
                 source_system: int = 1, source_component: int = 191) -> None:
        super().__init__(connect, source_system, source_component, max_range_m)
        if base not in ("deck", "uav"):
            raise ValueError(f"rtk_base must be deck or uav, got {base!r}")
        self.sysid, self.base = sysid, base
        self.sigma_m, self.latency_s, self.fixed_only = sigma_m, latency_s, fixed_only
        self.name = "rtk baseline" + (f" on {connect}" if connect else " on the autopilot's link")

    def take(self, msg: Any, now_s: float, frame: LocalFrame | None) -> None:
        if msg.get_type() not in ("GPS_RTK", "GPS2_RTK"):
            return
        if self.sysid and msg.get_srcSystem() != self.sysid:
            return
        self.handle(msg, now_s)

    def handle(self, msg: Any, now_s: float) -> None:
        if int(msg.baseline_coords_type) != 1:
            self.refuse("coords", f"baseline_coords_type {msg.baseline_coords_type} (only 1, NED)")
            return
        if self.fixed_only and int(msg.iar_num_hypotheses) > 1:
            self.refuse("float_solution", f"{msg.iar_num_hypotheses} integer ambiguity hypotheses (not fixed)")
            return
        baseline = np.array([msg.baseline_a_mm, msg.baseline_b_mm, msg.baseline_c_mm], dtype=float) / 1000.0
        vec = -baseline if self.base == "deck" else baseline
        if not self.check_range(vec):
            return
        taken_s = self.clock.local(float(msg.time_last_baseline_ms), now_s) if msg.time_last_baseline_ms else now_s
        age_s = self.latency_s
        sigma = msg.accuracy / 1000.0 if msg.accuracy > 0 else self.sigma_m
        if sigma > 1.0:
            self.refuse("accuracy", f"accuracy {msg.accuracy} mm: not an RTK baseline")
            return
        self.fix(taken_s, age_s, vec, sigma)


def relative_sources(o: Any) -> list[RelativeSource]:
    """The relative sources FlyOptions asks for: landing_target and rtk, each '' (none), 'link' (on the autopilot's
    link) or a pymavlink URL of their own."""
    out: list[RelativeSource] = []
    kw = {"source_system": o.source_system, "source_component": o.source_component,
          "max_range_m": o.relative_max_range_m}
    try:
        if o.landing_target:
            out.append(LandingTargetSource(None if o.landing_target == "link" else o.landing_target,
                                           sysid=o.landing_target_sysid, compid=o.landing_target_compid,
                                           sigma_m=o.landing_target_sigma_m, sigma_per_m=o.landing_target_sigma_per_m,
                                           latency_s=o.landing_target_latency_s, **kw))
        if o.rtk:
            out.append(RtkBaselineSource(None if o.rtk == "link" else o.rtk, sysid=o.rtk_sysid, base=o.rtk_base,
                                         sigma_m=o.rtk_sigma_m, latency_s=o.rtk_latency_s,
                                         fixed_only=o.rtk_fixed_only, **kw))
    except BaseException:
        for source in out:
            source.close()
        raise
    return out


__all__ = ["LandingTargetSource", "RelativeSource", "RtkBaselineSource", "UavHistory", "body_to_ned",
           "relative_sources"]
