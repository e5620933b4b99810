"""The bridge's flight: connect, take off or engage, fly the guidance at 60 Hz as GUIDED velocity setpoints with
their acceleration feed-forward, and finish on the deck. In progress (the bridge issue): the first complete path
through, against firmware_sim or ArduPilot SITL; failsafes so far: release on a mode change, stale telemetry, a
non-finite setpoint is never sent.

Design choices (see the README when the bridge is complete):
- The law reads the integrated setpoint (v_p, alpha_p, gamma) as the paper's Section VI does, and the setpoint goes to
  the autopilot with its acceleration (acceleration_ned) as feed-forward: examples/finish_study.py shows that without
  the feed-forward a 0.6 s autopilot lag leaves the law circling a turning vehicle.
- At engagement the integrator is seeded from the measured velocity, with at least engage_speed_mps along the line
  of sight (a hover has no heading).
- The vehicle's position comes from its own telemetry (LOCAL_POSITION_NED); the ground vehicle's from its
  GLOBAL_POSITION_INT, placed in the same local frame through the UAV's GLOBAL_POSITION_INT / LOCAL_POSITION_NED pair,
  and filtered by TargetEstimator.
"""

from __future__ import annotations

import csv
import json
import math
import os
import pathlib
import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np

os.environ.setdefault("MAVLINK20", "1")
from pymavlink import mavutil  # noqa: E402

import landguide as lg  # noqa: E402
from landguide.bridge.estimator import TargetEstimator  # noqa: E402

GUIDED, LAND = 4, 9
VELOCITY_ACCEL_MASK = 0b110000000111  # use velocity and acceleration; ignore position, yaw and yaw rate
EARTH_RADIUS_M = 6378137.0


@dataclass
class FlyOptions:
    connect: str = "tcp:127.0.0.1:5760"
    target_sysid: int = 17
    rate_hz: float = 60.0
    speedup: float = 1.0              # when flying firmware_sim faster than real time
    takeoff_alt_m: float | None = None
    config: lg.GuidanceConfig = field(default_factory=lg.GuidanceConfig)
    engage_speed_mps: float = 1.0
    touchdown_r_xy_m: float = 0.3
    touchdown_r_z_m: float = 0.3
    target_latency_s: float = 0.0     # age of the target telemetry at reception (0: SITL and firmware_sim)
    stale_uav_s: float = 0.5          # no UAV telemetry for this long: stop commanding
    stale_target_s: float = 2.0       # no target telemetry for this long: abort (brake, hand back in LOITER)
    timeout_s: float = 180.0
    record_dir: str | None = None
    source_system: int = 1
    source_component: int = 191


@dataclass
class FlightResult:
    landed: bool
    reason: str
    time_s: float
    summary: dict[str, Any]


class Bridge:
    def __init__(self, options: FlyOptions) -> None:
        self.o = options
        self.m = mavutil.mavlink_connection(options.connect, source_system=options.source_system,
                                            source_component=options.source_component, autoreconnect=True)
        self.estimator = TargetEstimator(latency_s=options.target_latency_s)
        self.uav_pos: np.ndarray | None = None
        self.uav_vel = np.zeros(3)
        self.uav_time = -math.inf
        self.uav_global: tuple[float, float] | None = None  # lat, lon (deg) matching uav_pos
        self.origin: tuple[float, float] | None = None      # lat, lon of the local frame's origin
        self.mode = -1
        self.armed = False
        self.target_time = -math.inf
        self.records: list[list[float]] = []
        self.at_1m: dict[str, float] = {}
        self.t0 = time.monotonic()

    def close(self) -> None:
        """Closes the link."""
        self.m.close()

    # ---- time: simulated seconds when firmware_sim runs faster than real time --------------------------------
    def now(self) -> float:
        return (time.monotonic() - self.t0) * self.o.speedup

    # ---- MAVLink -------------------------------------------------------------------------------------------------
    def command(self, command: int, *params: float, timeout_s: float = 3.0) -> int | None:
        p = list(params) + [0.0] * (7 - len(params))
        self.m.mav.command_long_send(self.m.target_system, self.m.target_component, command, 0, *p)
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            msg = self.m.recv_match(type="COMMAND_ACK", blocking=True, timeout=0.1)
            if msg is not None and msg.command == command:
                return int(msg.result)
            self.drain()
        return None

    def drain(self) -> None:
        """Takes every message waiting, without blocking: the loop never waits on a receive."""
        while True:
            msg = self.m.recv_match(blocking=False)
            if msg is None:
                return
            self.handle(msg)

    def handle(self, msg: Any) -> None:
        kind = msg.get_type()
        src = msg.get_srcSystem()
        if src == self.o.target_sysid:
            if kind == "GLOBAL_POSITION_INT" and self.origin is not None:
                n, e = self.local_of(msg.lat / 1e7, msg.lon / 1e7)
                heading = math.radians(msg.hdg / 100.0) if msg.hdg != 65535 else None
                if self.estimator.update(self.now(), n, e, (msg.vx / 100.0, msg.vy / 100.0), heading):
                    self.target_time = self.now()
            return
        if src != self.m.target_system:
            return
        if kind == "HEARTBEAT" and msg.type != mavutil.mavlink.MAV_TYPE_GCS:
            self.mode = int(msg.custom_mode)
            self.armed = bool(msg.base_mode & mavutil.mavlink.MAV_MODE_FLAG_SAFETY_ARMED)
        elif kind == "LOCAL_POSITION_NED":
            self.uav_pos = np.array([msg.x, msg.y, msg.z])
            self.uav_vel = np.array([msg.vx, msg.vy, msg.vz])
            self.uav_time = self.now()
        elif kind == "GLOBAL_POSITION_INT" and self.uav_pos is not None and self.origin is None:
            # The local frame's origin: the UAV's global position less its local offset.
            lat, lon = msg.lat / 1e7, msg.lon / 1e7
            self.origin = (lat - math.degrees(self.uav_pos[0] / EARTH_RADIUS_M),
                           lon - math.degrees(self.uav_pos[1] / (EARTH_RADIUS_M * math.cos(math.radians(lat)))))

    def local_of(self, lat: float, lon: float) -> tuple[float, float]:
        assert self.origin is not None
        lat0, lon0 = self.origin
        return (math.radians(lat - lat0) * EARTH_RADIUS_M,
                math.radians(lon - lon0) * EARTH_RADIUS_M * math.cos(math.radians(lat0)))

    def heartbeat(self) -> None:
        self.m.mav.heartbeat_send(mavutil.mavlink.MAV_TYPE_ONBOARD_CONTROLLER, mavutil.mavlink.MAV_AUTOPILOT_INVALID,
                                  0, 0, mavutil.mavlink.MAV_STATE_ACTIVE)

    def send_velocity(self, vel_ned: np.ndarray, accel_ned: np.ndarray) -> bool:
        """SET_POSITION_TARGET_LOCAL_NED with velocity and feed-forward; never a non-finite one."""
        if not (np.all(np.isfinite(vel_ned)) and np.all(np.isfinite(accel_ned))):
            return False
        self.m.mav.set_position_target_local_ned_send(
            int(self.now() * 1000) & 0xFFFFFFFF, self.m.target_system, self.m.target_component,
            mavutil.mavlink.MAV_FRAME_LOCAL_NED, VELOCITY_ACCEL_MASK, 0, 0, 0, *vel_ned, *accel_ned, 0, 0)
        return True

    # ---- the flight ------------------------------------------------------------------------------------------------
    def setup(self) -> None:
        if self.m.wait_heartbeat(timeout=30) is None:
            raise RuntimeError(f"no heartbeat on {self.o.connect}")
        self.heartbeat()  # ArduPilot routes other systems' messages only to links that have sent something
        for msg_id, hz in ((32, 50), (33, 10)):
            self.command(mavutil.mavlink.MAV_CMD_SET_MESSAGE_INTERVAL, msg_id, 1e6 / hz)

    def wait_until(self, condition, timeout_s: float) -> bool:  # type: ignore[no-untyped-def]
        deadline = self.now() + timeout_s
        next_hb = 0.0
        while self.now() < deadline:
            self.drain()
            if self.now() >= next_hb:
                self.heartbeat()
                next_hb = self.now() + 1.0
            if condition():
                return True
            time.sleep(0.005)
        return False

    def take_off(self, alt_m: float) -> None:
        self.m.mav.set_mode_send(self.m.target_system, mavutil.mavlink.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED, GUIDED)
        if not self.wait_until(lambda: self.mode == GUIDED, 10):
            raise RuntimeError("the vehicle did not enter GUIDED")
        deadline = self.now() + 120
        while self.command(mavutil.mavlink.MAV_CMD_COMPONENT_ARM_DISARM, 1) != 0:
            if self.now() > deadline:
                raise RuntimeError("arming refused for 120 s")
            self.wait_until(lambda: False, 1.0)
        if self.command(mavutil.mavlink.MAV_CMD_NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, alt_m) != 0:
            raise RuntimeError("take-off refused")
        if not self.wait_until(lambda: self.uav_pos is not None and -self.uav_pos[2] > alt_m - 0.3
                               and abs(self.uav_vel[2]) < 0.3, 60):
            raise RuntimeError(f"did not reach {alt_m} m")

    def fly(self) -> FlightResult:
        o = self.o
        self.setup()
        if o.takeoff_alt_m is not None:
            self.take_off(o.takeoff_alt_m)
        if not self.wait_until(lambda: self.estimator.initialized and self.uav_pos is not None, 20):
            return self.finish(False, "no target or UAV telemetry", 0.0, {})
        guidance = lg.Guidance(o.config)
        period = 1.0 / o.rate_hz
        start = self.now()
        sp = self.seed_setpoint()
        next_cycle = start
        next_hb = start
        errors_since: float | None = None
        while True:
            # Deadline scheduling on the monotonic clock (in simulated seconds at a speedup).
            wait = (next_cycle - self.now()) / o.speedup
            if wait > 0:
                time.sleep(wait)
            t = self.now()
            next_cycle += period
            if next_cycle < t:  # late by more than a period: skip the missed cycles, do not bunch them
                next_cycle = t + period
            self.drain()
            if t >= next_hb:
                self.heartbeat()
                next_hb = t + 1.0
            if self.mode != GUIDED:
                return self.finish(False, f"control released: mode changed to {self.mode}", t - start, {})
            if t - self.uav_time > o.stale_uav_s:
                return self.finish(False, "stale UAV telemetry: stopped commanding", t - start, {})
            if t - self.target_time > o.stale_target_s:
                self.m.mav.set_mode_send(self.m.target_system, mavutil.mavlink.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED, 5)
                return self.finish(False, "stale target telemetry: handed back in LOITER", t - start, {})
            if t - start > o.timeout_s:
                return self.finish(False, "time limit", t - start, {})
            est = self.estimator.at(t)
            rates = lg.TargetRates(v_t_dot=est.v_t_dot, alpha_t_dot=est.alpha_t_dot, alpha_t_ddot=est.alpha_t_ddot)
            assert self.uav_pos is not None
            state = lg.engagement_from_ned(self.uav_pos, sp, np.array([est.north_m, est.east_m, 0.0]), est.v_t,
                                           est.alpha_t, rates)
            if state.r_xy < 1.0 and not self.at_1m:
                # The approach angles where they still mean a direction: at 0.3 m a 6 cm offset is 11 deg.
                self.at_1m = {"zeta_error_at_1m_rad": lg.wrap_angle(state.psi - state.alpha_t - o.config.zeta_des),
                              "theta_at_1m_rad": math.atan2(-state.r_z, state.r_xy)}
            if state.r_xy < o.touchdown_r_xy_m and abs(state.r_z) < o.touchdown_r_z_m:
                return self.touch_down(est, t - start, state)
            cmd = guidance.step(state)
            if not cmd.ok:
                # The law refused the state: brake (zero velocity) and hand back if it goes on for a second.
                errors_since = t if errors_since is None else errors_since
                self.send_velocity(np.zeros(3), np.zeros(3))
                if t - errors_since > 1.0:
                    self.m.mav.set_mode_send(self.m.target_system,
                                             mavutil.mavlink.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED, 5)
                    return self.finish(False, f"guidance error {cmd.status.name}: handed back in LOITER",
                                       t - start, {})
                continue
            errors_since = None
            u = cmd.u
            accel = lg.acceleration_ned(sp, u)
            sp = lg.integrate_rates(sp, u, period, o.config.limits)
            velocity = lg.velocity_ned(sp)
            self.send_velocity(velocity, accel)
            self.records.append([t - start, *self.uav_pos, *self.uav_vel, est.north_m, est.east_m, est.v_t, est.alpha_t,
                                 state.r_xy, state.r_z, state.psi, *cmd.u, *velocity, cmd.phase, cmd.stage,
                                 int(cmd.status)])

    def seed_setpoint(self) -> lg.VelocitySetpoint:
        assert self.uav_pos is not None
        est = self.estimator.at(self.now())
        measured = lg.polar_from_velocity_ned(self.uav_vel, math.atan2(est.east_m - self.uav_pos[1],
                                                                       est.north_m - self.uav_pos[0]))
        measured.v_p = max(measured.v_p, self.o.engage_speed_mps)
        # A climb or descent at engagement is not a flight path to keep: start within +-30 deg of level.
        measured.gamma = float(np.clip(measured.gamma, -math.pi / 6, math.pi / 6))
        return measured

    def touch_down(self, est: Any, elapsed_s: float, state: lg.EngagementState) -> FlightResult:
        """Finish: match the deck's velocity while settling onto it, then disarm on contact."""
        deck_vel = np.array([est.v_t * math.cos(est.alpha_t), est.v_t * math.sin(est.alpha_t), 0.0])
        rel = self.uav_vel - deck_vel
        summary = {"r_xy_m": state.r_xy, "r_z_m": state.r_z, "relative_speed_mps": float(np.linalg.norm(rel)),
                   "relative_vertical_speed_mps": float(abs(rel[2])),
                   "zeta_error_rad": lg.wrap_angle(state.psi - state.alpha_t - self.o.config.zeta_des),
                   "theta_rad": math.atan2(-state.r_z, state.r_xy), **self.at_1m}
        deadline = self.now() + 10.0
        while self.now() < deadline:
            self.drain()
            e = self.estimator.at(self.now())
            deck_vel = np.array([e.v_t * math.cos(e.alpha_t), e.v_t * math.sin(e.alpha_t), 0.3])
            self.send_velocity(deck_vel, np.zeros(3))
            if self.uav_pos is not None and -self.uav_pos[2] < 0.05:
                self.command(mavutil.mavlink.MAV_CMD_COMPONENT_ARM_DISARM, 0, 21196)
                break
            time.sleep(0.02 / self.o.speedup)
        return self.finish(True, "touchdown", elapsed_s, summary)

    def finish(self, landed: bool, reason: str, elapsed_s: float, summary: dict[str, Any]) -> FlightResult:
        summary = {"landed": landed, "reason": reason, "time_s": elapsed_s, **summary}
        if self.o.record_dir:
            out = pathlib.Path(self.o.record_dir)
            out.mkdir(parents=True, exist_ok=True)
            (out / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
            with open(out / "cycles.csv", "w", newline="") as f:
                writer = csv.writer(f)
                writer.writerow(["t_s", "uav_n", "uav_e", "uav_d", "uav_vn", "uav_ve", "uav_vd", "target_n",
                                 "target_e", "v_t", "alpha_t", "r_xy", "r_z", "psi", "v_p_dot", "alpha_p_dot",
                                 "gamma_dot", "sp_vn", "sp_ve", "sp_vd", "phase", "stage", "status"])
                writer.writerows(self.records)
        return FlightResult(landed=landed, reason=reason, time_s=elapsed_s, summary=summary)
