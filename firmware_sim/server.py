"""The flight-controller side: MAVLink in and out on every link, ArduCopter's command and stream behaviour, the ground
vehicle as a second system, faults, signing, and the clock (real time or a speedup, stepped in fixed simulated time).
"""

from __future__ import annotations

import json
import math
import os
import select
import socket
import sys
import time
from collections import deque
from dataclasses import dataclass, field
from typing import Any

import numpy as np

os.environ.setdefault("MAVLINK20", "1")
from pymavlink.dialects.v20 import ardupilotmega as mavlink2  # noqa: E402

from firmware_sim.copter import (  # noqa: E402
    DEFAULT_PARAMS, FORCE_SET, GUIDED, IGNORE_ACC, IGNORE_POS, IGNORE_VEL, IGNORE_YAW, IGNORE_YAW_RATE, LAND, MODES,
    Copter, Target)
from firmware_sim.links import Link, TcpServerLink  # noqa: E402
from firmware_sim.sensors import SensorConfig, Sensors  # noqa: E402
from firmware_sim.ship import GroundVehicle  # noqa: E402

EARTH_RADIUS_M = 6378137.0
PHYSICS_DT_S = 0.01
PREARM_BIT = 0x10000000  # MAV_SYS_STATUS_PREARM_CHECK
MAV_RESULT_ACCEPTED, MAV_RESULT_DENIED, MAV_RESULT_FAILED, MAV_RESULT_UNSUPPORTED = 0, 2, 4, 3


# A float parameter read as an integer the way ArduPilot's C++ does on x86-64 with gcc (as the SITL binaries run):
# (uint32_t)x truncates through 64 bits, so NaN, the infinities and |x| >= 2^63 give 0 and a negative x wraps;
# (int32_t)x gives INT32_MIN for NaN, the infinities and anything out of range. Measured on ArduCopter SITL
# (2026-12-17): REQUEST_MESSAGE and SET_MESSAGE_INTERVAL with a NaN message id are ACCEPTED (id 0, HEARTBEAT),
# DO_SET_MODE with a NaN mode ACCEPTED (mode 0, STABILIZE), ARM_DISARM with a NaN param1 and
# PREFLIGHT_REBOOT_SHUTDOWN with a NaN param1 UNSUPPORTED, and SITL goes on.
def c_uint32(x: float) -> int:
    if not math.isfinite(x) or abs(x) >= 2.0 ** 63:
        return 0
    return int(x) & 0xFFFFFFFF


def c_int32(x: float) -> int:
    if not math.isfinite(x) or not -2.0 ** 31 <= x < 2.0 ** 31:
        return -(2 ** 31)
    return int(x)


# NAV_TAKEOFF to a non-finite altitude, or beyond this one, FAILS (ours: SITL was measured only disarmed, where it
# FAILS anyway).
TAKEOFF_ALT_MAX_M = 10000.0
FLT_MAX_CM = 3.4028234663852886e38 / 100.0  # a setpoint's largest magnitude Copter's cm floats hold
SANE_VEL_MAX_MPS = 1000.0  # GCS_MAVLINK_Copter::sane_vel_or_acc_vector: a velocity component past it stops the copter
# A gps_glitch farther than this is another place, not a glitch (and keeps the reported lat/lon in their int32 fields).
GPS_GLITCH_MAX_M = 1e5
CONTROL_LINE_MAX = 1 << 20  # a control line longer than this (no newline yet) is refused and dropped


class ControlError(ValueError):
    """A control request that cannot be carried out; its text names the field."""


def control_number(request: dict[str, Any], key: str, default: float | None = None, lo: float = -math.inf,
                   hi: float = math.inf) -> float:
    """request[key] as a finite number within [lo, hi] (default when absent, unless None: required)."""
    if key not in request:
        if default is None:
            raise ControlError(f"{key} is required")
        return default
    value = request[key]
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ControlError(f"{key} must be a number, got {str(value)[:40]!r}")
    try:
        number = float(value)
    except OverflowError:  # an integer too long for a float
        raise ControlError(f"{key} must be a finite number, got an integer of {len(str(value))} digits") from None
    if not (math.isfinite(number) and lo <= number <= hi):
        raise ControlError(f"{key} must be finite and within [{lo:g}, {hi:g}], got {number!r}")
    return number


@dataclass

class Faults:
    """Faults on demand (flags at start, or the control channel while running)."""

    loss: float = 0.0             # fraction of outgoing messages dropped
    latency_ms: float = 0.0       # added one-way latency of outgoing messages
    corrupt: float = 0.0          # fraction of outgoing messages with one byte flipped
    link_outage_until_s: float = -1.0    # nothing in or out before this simulated time
    target_outage_until_s: float = -1.0  # no ground-vehicle messages before this time
    position_outage_until_s: float = -1.0  # the EKF has no position (no LOCAL/GLOBAL_POSITION) before this time
    gps_offset_ned: np.ndarray = field(default_factory=lambda: np.zeros(3))  # a GPS glitch: reported position jump


@dataclass
class Config:
    links: list[Link]
    speedup: float = 1.0
    seed: int = 0
    ekf_delay_s: float = 5.0
    home: tuple[float, float, float, float] = (-35.363261, 149.165230, 584.0, 353.0)
    ground_vehicle: GroundVehicle | None = None
    ship_sysid: int = 17
    ship_rate_hz: float = 5.0
    follow_target: bool = False
    wind_ned: np.ndarray = field(default_factory=lambda: np.zeros(3))  # SIM_WIND_SPD / SIM_WIND_DIR at boot
    wind_turb_mps: float = 0.0  # SIM_WIND_TURB at boot
    gps_noise_m: float = 0.0
    gps_latency_ms: float = 0.0
    signing_key: bytes | None = None
    control: tuple[str, int] | None = None
    duration_s: float | None = None
    faults: Faults = field(default_factory=Faults)
    scheduled: list[tuple[float, dict[str, Any]]] = field(default_factory=list)  # (sim time, control request)
    sensors: SensorConfig | None = None  # GNSS errors, the camera, the RTK baseline (firmware_sim/sensors.py)


class Outbox:
    """The file a link's MAVLink encoders write to: applies loss, corruption, latency and outages."""

    def __init__(self, server: "Server", link: Link) -> None:
        self.server = server
        self.link = link
        self.queue: deque[tuple[float, bytes]] = deque()

    def write(self, data: bytes) -> None:
        s = self.server
        f = s.config.faults
        if s.t_s < f.link_outage_until_s or s.rebooting or not self.link.connected:
            return
        if f.loss > 0 and s.rng.random() < f.loss:
            return
        data = bytes(data)
        if f.corrupt > 0 and s.rng.random() < f.corrupt:
            buf = bytearray(data)
            buf[int(s.rng.integers(len(buf)))] ^= 0xFF
            data = bytes(buf)
        self.queue.append((s.t_s + f.latency_ms / 1000.0, data))

    def flush(self) -> None:
        while self.queue and self.queue[0][0] <= self.server.t_s:
            self.link.write(self.queue.popleft()[1])
        self.link.flush(PHYSICS_DT_S)


class Peer:
    """What the vehicle keeps per link: parser, encoders (its own and the ground vehicle's), stream intervals."""

    def __init__(self, server: "Server", link: Link, link_id: int) -> None:
        self.link = link
        self.out = Outbox(server, link)
        self.parser = mavlink2.MAVLink(None, srcSystem=1, srcComponent=1)
        self.parser.robust_parsing = True
        self.vehicle = mavlink2.MAVLink(self.out, srcSystem=1, srcComponent=1)
        self.ship = mavlink2.MAVLink(self.out, srcSystem=server.config.ship_sysid, srcComponent=1)
        self.camera = mavlink2.MAVLink(self.out, srcSystem=1, srcComponent=100)  # MAV_COMP_ID_CAMERA, routed
        key = server.config.signing_key
        if key is not None:
            for mav in (self.parser, self.vehicle, self.ship, self.camera):
                mav.signing.secret_key = key
                mav.signing.link_id = link_id
                mav.signing.sign_outgoing = True
                mav.signing.timestamp = int((time.time() - 1420070400) * 1e5)
            # ArduPilot accepts only RADIO_STATUS unsigned once a key is set.
            self.parser.signing.allow_unsigned_callback = lambda mav, msg_id: msg_id == mavlink2.MAVLINK_MSG_ID_RADIO_STATUS
        self.intervals: dict[int, list[float]] = {}  # msgid -> [interval_s, next_due_s]
        self.heard = False  # ArduPilot forwards other systems' messages only to a link that has sent something
        self.routes: set[tuple[int, int]] = set()  # (sysid, compid) heard on this link (MAVLink_routing's routes)
        self.next_heartbeat_s = 0.0


class Server:
    def __init__(self, config: Config) -> None:
        self.config = config
        self.rng = np.random.default_rng(config.seed)
        self.params = dict(DEFAULT_PARAMS)
        self.params["SIM_SPEEDUP"] = config.speedup
        self.params["SIM_SHIP_SYSID"] = float(config.ship_sysid)
        self.params["SIM_GPS_NOISE"] = config.gps_noise_m
        north, east = float(config.wind_ned[0]), float(config.wind_ned[1])
        if north != 0.0 or east != 0.0:  # the wind's velocity as SITL's parameters: its speed, where it comes from
            self.params["SIM_WIND_SPD"] = math.hypot(north, east)
            self.params["SIM_WIND_DIR"] = math.degrees(math.atan2(-east, -north)) % 360.0
        self.params["SIM_WIND_TURB"] = config.wind_turb_mps
        self.copter = Copter(self.params, self.rng, seed=config.seed)
        self.ship = config.ground_vehicle
        self.sensors = Sensors(config.sensors, config.seed) if config.sensors is not None else None
        self.forwarded = 0  # messages routed from one link to another
        self.peers = [Peer(self, link, i) for i, link in enumerate(config.links)]
        self.t_s = 0.0
        self.boot_s = 0.0
        self.rebooting = False
        self.reboot_until_s = -1.0
        self.gps_walk = np.zeros(3)
        self.history: deque[tuple[float, np.ndarray, np.ndarray]] = deque(maxlen=2000)
        self.next_prearm_text_s = 1.0
        self.next_ship_s = 0.0
        self.next_ship_heartbeat_s = 0.0
        self.home_sent = False
        self.control_server: socket.socket | None = None
        self.control_clients: list[tuple[socket.socket, bytearray]] = []
        if config.control is not None:
            self.control_server = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
            self.control_server.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
            self.control_server.bind(config.control)
            self.control_server.listen(4)
            self.control_server.setblocking(False)

    # ---- time and state ---------------------------------------------------------------------------------------
    @property
    def boot_ms(self) -> int:
        return int(1000 * (self.t_s - self.boot_s))

    @property
    def ekf_ready(self) -> bool:
        return self.t_s - self.boot_s >= self.config.ekf_delay_s

    @property
    def gps_fix(self) -> bool:
        return self.t_s - self.boot_s >= self.config.ekf_delay_s / 2

    def reported(self) -> tuple[np.ndarray, np.ndarray]:
        """Position and velocity as the EKF reports them: delayed by the GPS latency, with noise and any glitch."""
        latency = self.config.gps_latency_ms / 1000.0
        pos, vel = self.copter.pos, self.copter.vel
        for t, p, v in reversed(self.history):
            if t <= self.t_s - latency:
                pos, vel = p, v
                break
        return pos + self.gps_walk + self.config.faults.gps_offset_ned + self.gnss_error(), vel

    def gnss_error(self) -> np.ndarray:
        """The GNSS receiver's error on the reported position (sensors.py's Gauss-Markov bias), NED."""
        return self.sensors.gnss_error_ned if self.sensors is not None else np.zeros(3)

    def attitude(self) -> tuple[float, float, float]:
        """Roll, pitch, yaw as ATTITUDE reports them: the tilt from the horizontal acceleration (a multirotor leans
        into it)."""
        c = self.copter
        fwd = c.acc[0] * math.cos(c.yaw) + c.acc[1] * math.sin(c.yaw)
        right = -c.acc[0] * math.sin(c.yaw) + c.acc[1] * math.cos(c.yaw)
        return math.atan2(right, 9.80665), -math.atan2(fwd, 9.80665), c.yaw

    def to_global(self, ned: np.ndarray) -> tuple[int, int, int, int]:
        lat0, lon0, alt0, _ = self.config.home
        lat = lat0 + math.degrees(ned[0] / EARTH_RADIUS_M)
        lon = lon0 + math.degrees(ned[1] / (EARTH_RADIUS_M * math.cos(math.radians(lat0))))
        return int(lat * 1e7), int(lon * 1e7), int((alt0 - ned[2]) * 1000), int(-ned[2] * 1000)

    # ---- MAVLink out --------------------------------------------------------------------------------------------
    def statustext(self, text: str, severity: int = 6) -> None:
        for peer in self.peers:
            peer.vehicle.statustext_send(severity, text.encode()[:50])

    def send_message(self, peer: Peer, msg_id: int) -> bool:
        """Sends one message of a stream; False when it is not one the vehicle sends (or not yet)."""
        c, mav = self.copter, peer.vehicle
        pos, vel = self.reported()
        if msg_id == mavlink2.MAVLINK_MSG_ID_HEARTBEAT:
            base = mavlink2.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED | (mavlink2.MAV_MODE_FLAG_SAFETY_ARMED if c.armed else 0)
            status = mavlink2.MAV_STATE_ACTIVE if c.armed else mavlink2.MAV_STATE_STANDBY
            mav.heartbeat_send(mavlink2.MAV_TYPE_QUADROTOR, mavlink2.MAV_AUTOPILOT_ARDUPILOTMEGA, base, c.mode, status)
        elif msg_id == mavlink2.MAVLINK_MSG_ID_LOCAL_POSITION_NED:
            if not self.ekf_ready or self.t_s < self.config.faults.position_outage_until_s:
                return False
            mav.local_position_ned_send(self.boot_ms, *pos, *vel)
        elif msg_id == mavlink2.MAVLINK_MSG_ID_GLOBAL_POSITION_INT:
            if self.t_s < self.config.faults.position_outage_until_s:
                return False
            lat, lon, alt, rel = self.to_global(pos)
            hdg = int(math.degrees(c.yaw) % 360 * 100)
            mav.global_position_int_send(self.boot_ms, lat, lon, alt, rel, *(int(100 * x) for x in vel), hdg)
        elif msg_id == mavlink2.MAVLINK_MSG_ID_ATTITUDE:
            roll, pitch, yaw = self.attitude()
            mav.attitude_send(self.boot_ms, roll, pitch, yaw, 0, 0, c.yaw_rate)
        elif msg_id == mavlink2.MAVLINK_MSG_ID_VFR_HUD:
            speed = math.hypot(vel[0], vel[1])
            mav.vfr_hud_send(speed, speed, int(math.degrees(c.yaw) % 360), 50 if c.armed else 0, -pos[2], -vel[2])
        elif msg_id == mavlink2.MAVLINK_MSG_ID_SYS_STATUS:
            sensors = 0x0020FC2F | (PREARM_BIT if self.ekf_ready else 0)
            mav.sys_status_send(sensors, sensors, sensors, 200, 12600, -1, -1, 0, 0, 0, 0, 0, 0)
        elif msg_id == mavlink2.MAVLINK_MSG_ID_GPS_RAW_INT:
            lat, lon, alt, _ = self.to_global(pos)
            fix = 3 if self.gps_fix else 1
            mav.gps_raw_int_send(int(self.t_s * 1e6), fix, lat, lon, alt, 121, 200,
                                 int(100 * math.hypot(vel[0], vel[1])), int(math.degrees(c.yaw) % 360 * 100),
                                 10 if self.gps_fix else 0)
        elif msg_id == mavlink2.MAVLINK_MSG_ID_EXTENDED_SYS_STATE:
            mav.extended_sys_state_send(0, c.landed_state)
        elif msg_id == mavlink2.MAVLINK_MSG_ID_HOME_POSITION:
            if not self.ekf_ready:
                return False
            lat, lon, alt, _ = self.to_global(np.zeros(3))
            mav.home_position_send(lat, lon, alt, 0, 0, 0, [1, 0, 0, 0], 0, 0, 0)
        elif msg_id == mavlink2.MAVLINK_MSG_ID_SYSTEM_TIME:
            mav.system_time_send(int(time.time() * 1e6), self.boot_ms)
        elif msg_id == mavlink2.MAVLINK_MSG_ID_POSITION_TARGET_LOCAL_NED:
            reported = c.reported_target()
            if reported is None:
                return False
            mask, t_pos, t_vel, t_acc = reported
            mav.position_target_local_ned_send(self.boot_ms, mavlink2.MAV_FRAME_LOCAL_NED, mask, *t_pos, *t_vel,
                                               *t_acc, 0.0, 0.0)
        elif msg_id == mavlink2.MAVLINK_MSG_ID_EKF_STATUS_REPORT:
            flags = 0x1F | 0x200 if self.ekf_ready else 0
            mav.ekf_status_report_send(flags, 0.1, 0.1, 0.1, 0.1, 0.1)
        else:
            return False
        return True

    def send_ship(self, peer: Peer, what: str) -> None:
        g = self.ship
        assert g is not None
        mav = peer.ship
        if what == "heartbeat":
            mav.heartbeat_send(mavlink2.MAV_TYPE_SURFACE_BOAT, mavlink2.MAV_AUTOPILOT_INVALID, 0, 0,
                               mavlink2.MAV_STATE_ACTIVE)
            return
        pos, vel = g.pos_ned + (self.sensors.ship_error_ned if self.sensors is not None else 0.0), g.vel_ned
        lat, lon, alt, rel = self.to_global(pos)
        hdg = int(math.degrees(g.heading_rad) % 360 * 100)
        mav.global_position_int_send(self.boot_ms, lat, lon, alt, rel, int(100 * vel[0]), int(100 * vel[1]), 0, hdg)
        mav.attitude_send(self.boot_ms, 0, 0, math.remainder(g.heading_rad, 2 * math.pi), 0, 0, g.turn_rate_rads)
        if self.config.follow_target:
            acc = g.accel_ned
            mav.follow_target_send(int(self.t_s * 1000), 0b1111, lat, lon, alt / 1000.0, [vel[0], vel[1], 0.0],
                                   [acc[0], acc[1], 0.0], [1, 0, 0, 0], [0, 0, g.turn_rate_rads], [0, 0, 0], 0)

    def ack(self, peer: Peer, command: int, result: int) -> None:
        peer.vehicle.command_ack_send(command, result)

    # ---- MAVLink in ----------------------------------------------------------------------------------------------
    def route(self, peer: Peer, msg: Any) -> None:
        """Another component's or system's message forwarded to the other links as ArduPilot's MAVLink_routing does
        (check_and_forward, forward, handle_heartbeat): the route to its sender learnt on this link; a HEARTBEAT to
        every other connected link not known as that sender's; RADIO and RADIO_STATUS not at all; a broadcast (no
        target, or target system 0) to every other link with a route; one for another system to the links with a
        route to it. Its bytes as received (a signature too)."""
        if msg.get_type() == "BAD_DATA":
            return
        sysid, compid = msg.get_srcSystem(), msg.get_srcComponent()
        if (sysid, compid) == (1, 1):  # our own, looped back
            return
        if sysid != 0 and (sysid, compid) != (1, 0):
            peer.routes.add((sysid, compid))
        kind = msg.get_type()
        if kind in ("RADIO", "RADIO_STATUS"):
            return
        data = msg.get_msgbuf()
        if kind == "HEARTBEAT":
            for other in self.peers:
                if other is not peer and other.link.connected and (sysid, compid) not in other.routes:
                    other.out.write(data)
                    self.forwarded += 1
            return
        target_system = getattr(msg, "target_system", 0)
        target_component = getattr(msg, "target_component", 0)
        broadcast_system = target_system == 0
        broadcast_component = target_component == 0
        match_system = broadcast_system or target_system == 1
        if match_system and not broadcast_system and not broadcast_component and target_component == 1:
            return  # for the autopilot alone
        for other in self.peers:
            if other is peer:
                continue
            if any(broadcast_system or (target_system == r_sys and (broadcast_component or target_component == r_comp
                                                                      or not match_system))
                   for r_sys, r_comp in other.routes):
                other.out.write(data)
                self.forwarded += 1

    def handle(self, peer: Peer, msg: Any) -> None:
        kind = msg.get_type()
        if kind == "BAD_DATA":
            return
        peer.heard = True
        target = getattr(msg, "target_system", 1)
        if target not in (0, 1):
            return
        c = self.copter
        if kind == "SET_MODE":
            c.set_mode(int(msg.custom_mode))
        elif kind in ("COMMAND_LONG", "COMMAND_INT"):
            p = [msg.param1, msg.param2, msg.param3, msg.param4]
            p += [msg.param5, msg.param6, msg.param7] if kind == "COMMAND_LONG" else [msg.x, msg.y, msg.z]
            self.ack(peer, msg.command, self.command(peer, int(msg.command), p))
        elif kind == "SET_POSITION_TARGET_LOCAL_NED":
            self.position_target(msg)
        elif kind == "PARAM_REQUEST_LIST":
            names = sorted(self.params)
            for i, name in enumerate(names):
                peer.vehicle.param_value_send(name.encode(), self.params[name], mavlink2.MAV_PARAM_TYPE_REAL32,
                                              len(names), i)
        elif kind == "PARAM_REQUEST_READ":
            names = sorted(self.params)
            name = msg.param_id if msg.param_index < 0 else (names[msg.param_index] if msg.param_index < len(names)
                                                              else "")
            if name in self.params:
                peer.vehicle.param_value_send(name.encode(), self.params[name], mavlink2.MAV_PARAM_TYPE_REAL32,
                                              len(names), names.index(name))
        elif kind == "PARAM_SET":
            if msg.param_id in self.params and math.isfinite(msg.param_value):
                self.params[msg.param_id] = float(msg.param_value)
                names = sorted(self.params)
                for each in self.peers:  # broadcast, as ArduPilot does: every link learns of the change
                    each.vehicle.param_value_send(msg.param_id.encode(), self.params[msg.param_id],
                                                  mavlink2.MAV_PARAM_TYPE_REAL32, len(names),
                                                  names.index(msg.param_id))
        elif kind == "REQUEST_DATA_STREAM":
            streams = {1: [24], 2: [1, 24, 193], 3: [], 6: [32, 33], 10: [30], 11: [74], 12: [245, 2]}
            ids = sorted({i for v in streams.values() for i in v}) if msg.req_stream_id == 0 else \
                streams.get(msg.req_stream_id, [])
            for msg_id in ids:
                if msg.start_stop and msg.req_message_rate > 0:
                    peer.intervals[msg_id] = [1.0 / msg.req_message_rate, self.t_s]
                else:
                    peer.intervals.pop(msg_id, None)

    def command(self, peer: Peer, command: int, p: list[float]) -> int:
        c = self.copter
        if command == mavlink2.MAV_CMD_DO_SET_MODE:
            return MAV_RESULT_ACCEPTED if c.set_mode(c_uint32(p[1])) else MAV_RESULT_DENIED
        if command == mavlink2.MAV_CMD_COMPONENT_ARM_DISARM:
            if p[0] not in (0.0, 1.0):  # NaN too: Copter arms on exactly 1 and disarms on exactly 0
                return MAV_RESULT_UNSUPPORTED
            if p[0] == 1:
                if c.armed:
                    return MAV_RESULT_ACCEPTED
                if not self.ekf_ready:
                    self.statustext("Arm: Need Position Estimate", 3)
                    return MAV_RESULT_FAILED
                c.arm()
                self.statustext("Arming motors")
                return MAV_RESULT_ACCEPTED
            if c.on_ground or p[1] == 21196:  # 21196: forced disarm
                c.disarm()
                return MAV_RESULT_ACCEPTED
            return MAV_RESULT_FAILED
        if command == mavlink2.MAV_CMD_NAV_TAKEOFF:
            if c.mode != GUIDED or not c.armed or not c.on_ground or not (0 < p[6] <= TAKEOFF_ALT_MAX_M):
                return MAV_RESULT_FAILED
            c.takeoff(float(p[6]))
            return MAV_RESULT_ACCEPTED
        if command == mavlink2.MAV_CMD_NAV_LAND:
            c.set_mode(LAND)
            return MAV_RESULT_ACCEPTED
        if command == mavlink2.MAV_CMD_SET_MESSAGE_INTERVAL:
            msg_id, interval_us = c_uint32(p[0]), c_int32(p[1])
            if interval_us < 0:
                peer.intervals.pop(msg_id, None)
            elif interval_us == 0:
                peer.intervals.pop(msg_id, None)  # the default rate: Copter streams nothing by default
            else:
                peer.intervals[msg_id] = [interval_us / 1e6, self.t_s]
            return MAV_RESULT_ACCEPTED
        if command == mavlink2.MAV_CMD_REQUEST_MESSAGE:
            return MAV_RESULT_ACCEPTED if self.send_message(peer, c_uint32(p[0])) else MAV_RESULT_FAILED
        if command == mavlink2.MAV_CMD_PREFLIGHT_REBOOT_SHUTDOWN and p[0] == 1:
            if c.armed:
                return MAV_RESULT_DENIED
            self.reboot()
            return MAV_RESULT_ACCEPTED
        return MAV_RESULT_UNSUPPORTED

    def position_target(self, msg: Any) -> None:
        c = self.copter
        if c.mode != GUIDED or msg.target_system not in (0, 1):
            return  # ignored outside GUIDED, silently (as Copter)
        frame, mask = int(msg.coordinate_frame), int(msg.type_mask) & ~FORCE_SET
        # Only what the mask uses is read, as Copter's handler (GCS_MAVLink_Copter.cpp) reads it.
        zero = np.zeros(3)
        pos = np.array([msg.x, msg.y, msg.z]) if (mask & IGNORE_POS) != IGNORE_POS else zero
        vel = np.array([msg.vx, msg.vy, msg.vz]) if (mask & IGNORE_VEL) != IGNORE_VEL else zero
        acc = np.array([msg.afx, msg.afy, msg.afz]) if (mask & IGNORE_ACC) != IGNORE_ACC else zero
        yaw = float(msg.yaw) if not (mask & IGNORE_YAW) else 0.0
        yaw_rate = float(msg.yaw_rate) if not (mask & IGNORE_YAW_RATE) else 0.0
        # Copter's one check: a velocity with a NaN or a component past 1000 m/s (sane_vel_or_acc_vector) stops it
        # (ModeGuided::init, as another frame does).
        if (mask & IGNORE_VEL) != IGNORE_VEL and not float(np.max(np.abs(vel))) <= SANE_VEL_MAX_MPS:
            c.set_target(Target(pos=c.pos.copy(), received_s=c.t_s))
            return
        # Another field it uses not finite: not followed. Copter passes position, acceleration, yaw and yaw_rate on
        # unchecked (not measured on SITL); a NaN heading cannot be flown here (the true yaw became NaN and
        # firmware_sim exited), so it is refused.
        if not (all(np.isfinite(v).all() for v in (pos, vel, acc)) and math.isfinite(yaw) and math.isfinite(yaw_rate)):
            return
        # Copter takes them in cm as floats (packet.x * 100.0f): past FLT_MAX / 100 that is inf, and the setpoint
        # is not followed (measured on SITL: a 3.4e38 m/s descent ignored, the copter held, as the velocity check
        # above has it; a finite 30 m/s one flown down at up to 14.7 m/s, into the ground: GUIDED velocities are not
        # held to WPNAV_SPEED_DN)
        if any(float(np.max(np.abs(v))) > FLT_MAX_CM for v in (pos, vel, acc)):
            return
        if frame in (mavlink2.MAV_FRAME_BODY_NED, mavlink2.MAV_FRAME_BODY_OFFSET_NED):
            cy, sy = math.cos(c.yaw), math.sin(c.yaw)
            rot = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
            pos, vel, acc = rot @ pos, rot @ vel, rot @ acc
        if frame in (mavlink2.MAV_FRAME_LOCAL_OFFSET_NED, mavlink2.MAV_FRAME_BODY_NED,
                     mavlink2.MAV_FRAME_BODY_OFFSET_NED):
            pos = c.pos + pos
        elif frame == mavlink2.MAV_FRAME_LOCAL_NED:
            # A position in the EKF's frame: its estimate is flown to it, so the truth to it less the GNSS error.
            pos = pos - self.gnss_error()
        else:
            # Another frame: Copter stops and holds position.
            c.set_target(Target(pos=c.pos.copy(), received_s=c.t_s))
            return
        target = Target(frame=frame, type_mask=mask, pos=pos if (mask & IGNORE_POS) != IGNORE_POS else c.pos.copy(),
                        vel=vel if (mask & IGNORE_VEL) != IGNORE_VEL else np.zeros(3),
                        acc=acc if (mask & IGNORE_ACC) != IGNORE_ACC else np.zeros(3),
                        yaw=yaw, yaw_rate=yaw_rate, received_s=c.t_s)
        if (mask & IGNORE_POS) == IGNORE_POS and (mask & IGNORE_VEL) == IGNORE_VEL and \
                (mask & IGNORE_ACC) == IGNORE_ACC and (mask & IGNORE_YAW) and (mask & IGNORE_YAW_RATE):
            return  # nothing to follow
        c.set_target(target)

    # ---- control channel ------------------------------------------------------------------------------------
    def control(self, request: Any) -> dict[str, Any]:
        """One control request; an error reply (naming the field) for one that is not a request or cannot be done."""
        if not isinstance(request, dict):
            return {"ok": False, "error": f"a request is a JSON object, got {type(request).__name__}"}
        try:
            return self._control(request)
        except (ValueError, KeyError, TypeError) as err:
            return {"ok": False, "error": str(err)}

    def _control(self, request: dict[str, Any]) -> dict[str, Any]:
        c, f = self.copter, self.config.faults
        what = request.get("cmd")
        if what == "state":
            out: dict[str, Any] = {"ok": True, "t_s": self.t_s, "armed": c.armed, "mode": c.mode,
                                   "mode_name": MODES[c.mode], "pos_ned": c.pos.tolist(), "vel_ned": c.vel.tolist(),
                                   "yaw_rad": c.yaw, "on_ground": c.on_ground, "landed_state": c.landed_state,
                                   "rebooting": self.rebooting, "ekf_ready": self.ekf_ready,
                                   "target_type_mask": c.target.type_mask}
            if self.ship is not None:
                out.update(ship_pos_ned=self.ship.pos_ned.tolist(), ship_vel_ned=self.ship.vel_ned.tolist(),
                           ship_heading_rad=self.ship.heading_rad)
            if self.sensors is not None:
                out.update(self.sensors.state())
            out["forwarded"] = self.forwarded
            return out
        if what == "sensor":  # a sensor switched off or on: camera, rtk, gnss, ship_gnss
            if self.sensors is None:
                return {"ok": False, "error": "no sensors configured (--camera, --rtk, --gnss.*)"}
            on = request.get("on")
            if not isinstance(on, bool):
                return {"ok": False, "error": f"on must be true or false, got {str(on)[:40]!r}"}
            self.sensors.switch(str(request.get("name", ""))[:40], on)
            return {"ok": True}
        if what == "fault":
            name = request.get("name")
            highest = {"loss": 1.0, "corrupt": 1.0, "latency_ms": 3.6e6}  # fractions; an hour
            if not isinstance(name, str) or name not in highest:
                return {"ok": False, "error": f"unknown fault {str(name)[:40]!r}: loss, latency_ms or corrupt"}
            setattr(f, name, control_number(request, "value", 0.0, 0.0, highest[name]))
            return {"ok": True}
        if what in ("link_outage", "target_outage", "position_outage"):
            until_s = self.t_s + control_number(request, "duration_s", None, 0.0)
            setattr(f, f"{what}_until_s", until_s)
            return {"ok": True, "until_s": until_s}
        if what == "pilot_mode":
            # The pilot's mode switch (an RC channel): the mode changes whoever is commanding.
            name = str(request.get("mode", ""))
            mode = {v: k for k, v in MODES.items()}.get(name)
            if mode is None or not c.set_mode(mode):
                return {"ok": False, "error": f"mode {name!r} not available"}
            self.statustext(f"Mode {name} (pilot)")
            return {"ok": True, "mode": c.mode}
        if what == "gps_glitch":
            north, east = (control_number(request, key, 0.0, -GPS_GLITCH_MAX_M, GPS_GLITCH_MAX_M)
                           for key in ("north_m", "east_m"))
            f.gps_offset_ned = np.array([north, east, 0.0])
            return {"ok": True}
        if what == "reboot":
            self.reboot()
            return {"ok": True}
        if what == "tcp_reset":  # every TCP client's connection reset; the vehicle flies on
            for peer in self.peers:
                if isinstance(peer.link, TcpServerLink):
                    peer.link.reset()
            return {"ok": True}
        return {"ok": False, "error": f"unknown cmd {str(what)[:40]!r}"}

    def reboot(self, down_s: float = 2.0) -> None:
        self.rebooting = True
        self.reboot_until_s = self.t_s + down_s

    def _poll_control(self) -> None:
        if self.control_server is None:
            return
        try:
            client, _ = self.control_server.accept()
            client.setblocking(False)
            self.control_clients.append((client, bytearray()))
        except BlockingIOError:
            pass
        for client, buf in list(self.control_clients):
            try:
                chunk = client.recv(65536)
            except BlockingIOError:
                continue
            except OSError:
                chunk = b""
            if not chunk:
                client.close()
                self.control_clients.remove((client, buf))
                continue
            buf += chunk
            replies = []
            while b"\n" in buf:
                line, _, rest = bytes(buf).partition(b"\n")
                buf[:] = rest
                try:
                    request = json.loads(line)
                except (ValueError, RecursionError) as err:  # bad UTF-8 or JSON, a number too long, nesting too deep
                    replies.append({"ok": False, "error": f"not JSON: {type(err).__name__}: {str(err)[:80]}"})
                    continue
                replies.append(self.control(request))
            if len(buf) > CONTROL_LINE_MAX:
                buf.clear()
                replies.append({"ok": False, "error": f"a line longer than {CONTROL_LINE_MAX} bytes: dropped"})
            try:
                for reply in replies:
                    client.sendall((json.dumps(reply) + "\n").encode())
            except OSError:  # the client went away: it is closed at its next read
                pass

    # ---- the loop -----------------------------------------------------------------------------------------------
    def announce(self) -> None:
        for peer in self.peers:
            print(f"firmware_sim: {peer.link.name}", flush=True)
        if self.sensors is not None:
            for name, link in self.sensors.links():
                print(f"firmware_sim: {name}:{link.name}", flush=True)
        if self.control_server is not None:
            host, port = self.control_server.getsockname()
            print(f"firmware_sim: control:{host}:{port}", flush=True)

    def tick(self) -> None:
        """One physics step of PHYSICS_DT_S simulated seconds, with its I/O."""
        f = self.config.faults
        while self.config.scheduled and self.config.scheduled[0][0] <= self.t_s:
            request = self.config.scheduled.pop(0)[1]  # faults given as flags, at their simulated time
            reply = self.control(request)
            if not reply.get("ok"):
                print(f"firmware_sim: {request['cmd']} at {self.t_s:.2f} s refused: {reply['error']}", file=sys.stderr,
                      flush=True)
        for peer in self.peers:
            data = peer.link.poll()
            if getattr(peer.link, "new_client", False):
                peer.link.new_client = False  # type: ignore[attr-defined]
                peer.heard = False
                peer.routes.clear()
            if not data or self.t_s < f.link_outage_until_s or self.rebooting:
                continue
            for msg in peer.parser.parse_buffer(data) or []:
                self.route(peer, msg)
                self.handle(peer, msg)
        self._poll_control()

        if self.rebooting:
            if self.t_s >= self.reboot_until_s:
                self.rebooting = False
                self.copter.reset()
                self.boot_s = self.t_s
                self.next_prearm_text_s = self.t_s + 1.0
                self.home_sent = False
                for peer in self.peers:
                    peer.intervals.clear()
                    peer.next_heartbeat_s = self.t_s + 1.0
        else:
            deck = None
            if self.ship is not None and self.ship.over_deck(self.copter.pos):
                deck = self.ship.vel_ned
            self.copter.step(PHYSICS_DT_S, deck)
            if self.config.gps_noise_m > 0:
                self.gps_walk = 0.98 * self.gps_walk + self.rng.normal(0.0, self.config.gps_noise_m * 0.2, 3)
            self.history.append((self.t_s, self.copter.pos.copy(), self.copter.vel.copy()))
        if self.ship is not None:
            self.ship.advance(self.t_s, PHYSICS_DT_S)
        self.t_s += PHYSICS_DT_S
        if self.sensors is not None and not self.rebooting:
            self.sensors.step(self)

        if self.rebooting:
            for peer in self.peers:
                peer.out.flush()
            return
        for text in self.copter.events:
            self.statustext(text)
        self.copter.events.clear()
        if not self.ekf_ready and self.t_s >= self.next_prearm_text_s:
            self.statustext("PreArm: Need Position Estimate", 3)
            self.next_prearm_text_s = self.t_s + 10.0
        if self.ekf_ready and not self.home_sent:
            self.home_sent = True
            self.statustext("EKF3 IMU0 is using GPS")
            for peer in self.peers:
                self.send_message(peer, mavlink2.MAVLINK_MSG_ID_HOME_POSITION)
        for peer in self.peers:
            if self.t_s >= peer.next_heartbeat_s:
                peer.next_heartbeat_s = max(peer.next_heartbeat_s + 1.0, self.t_s)
                self.send_message(peer, mavlink2.MAVLINK_MSG_ID_HEARTBEAT)
            for msg_id, slot in list(peer.intervals.items()):
                if self.t_s >= slot[1]:
                    slot[1] = max(slot[1] + slot[0], self.t_s - slot[0])
                    self.send_message(peer, msg_id)
        if self.ship is not None and self.t_s >= f.target_outage_until_s:
            listeners = [p for p in self.peers if p.heard]
            if self.t_s >= self.next_ship_heartbeat_s:
                self.next_ship_heartbeat_s += 1.0
                for peer in listeners:
                    self.send_ship(peer, "heartbeat")
            if self.t_s >= self.next_ship_s:
                self.next_ship_s += 1.0 / self.config.ship_rate_hz
                if self.sensors is not None:
                    self.sensors.ship_report_error(self.t_s)
                for peer in listeners:
                    self.send_ship(peer, "state")
        for peer in self.peers:
            peer.out.flush()

    def run(self) -> None:
        self.announce()
        wall0 = time.monotonic()
        sim0 = self.t_s
        fds = [p.link.fileno() for p in self.peers]
        while True:
            wall = time.monotonic()
            if self.config.duration_s is not None and wall - wall0 > self.config.duration_s:
                return
            due = wall0 + (self.t_s - sim0) / self.config.speedup
            if due > wall:
                readable = [fd for fd in fds if fd is not None]
                if self.control_server is not None:
                    readable.append(self.control_server.fileno())
                select.select(readable, [], [], min(due - wall, 0.01)) if readable else time.sleep(due - wall)
                if time.monotonic() < due:
                    continue
            self.tick()


def parse_pair(text: str, name: str) -> tuple[float, float]:
    try:
        a, b = (float(x) for x in text.split(","))
    except ValueError:
        sys.exit(f"firmware_sim: {name} must be two numbers A,B, got {text!r}")
    return a, b
