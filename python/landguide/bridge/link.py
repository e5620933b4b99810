"""The MAVLink link to the autopilot: what it reports (HEARTBEAT's mode and arming, LOCAL_POSITION_NED on the
autopilot's clock, the local frame's origin from GLOBAL_POSITION_INT, a simulator's truth from SIM_STATE, the GUIDED
target it flies into the SetpointEcho, PARAM_VALUE, STATUSTEXT, COMMAND_ACK), and typed calls with a timeout each:
arm(), disarm(), take_off(), set_mode(), ensure_mode(), get_param(), set_param(), set_message_interval(), and the
setpoints send_velocity(), send_position(), hold(). No command goes out as a raw tuple past this module.

The autopilot's own names and ways (its mode numbers, its parameters, how it enters the mode it is commanded in,
how it takes off, whether it echoes the setpoints) are one Dialect: ArduCopter's (ARDUCOPTER) or PX4's (PX4),
chosen from the HEARTBEAT's autopilot field or --autopilot (dialect_for).

Times are the bridge's Clock: simulated seconds when the autopilot runs faster than real time.
"""

from __future__ import annotations

import math
import os
import time
from dataclasses import dataclass, field
from typing import Any, Callable, Mapping

import numpy as np

os.environ.setdefault("MAVLINK20", "1")
from pymavlink import mavutil  # noqa: E402

import landguide as lg  # noqa: E402
from landguide.bridge.echo import SetpointEcho  # noqa: E402
from landguide.bridge.relative import UavHistory  # noqa: E402
from landguide.bridge.targets import BootClock, LocalFrame, onboard_heartbeat  # noqa: E402
from landguide.bridge.transport import BridgeError, GuardedTransport, open_connection  # noqa: E402
from landguide.bridge.truth import Truth  # noqa: E402

ML = mavutil.mavlink
# SET_POSITION_TARGET type_mask: bits 0-2 ignore position, 3-5 velocity, 6-8 acceleration, 10 yaw, 11 yaw rate.
POS_VEL_ACCEL_MASK = 0b110000000000
VEL_ACCEL_MASK = 0b110000000111


@dataclass(frozen=True)
class Dialect:
    """An autopilot's own names: its flight modes' numbers and the parameters the bridge reads or sets, and the few
    ways it differs (how its commanded mode is entered, its take-off, its setpoint echo, its refusals' texts)."""

    name: str
    modes: Mapping[str, int]
    guided: str  # the mode the bridge commands setpoints in
    land: str
    guid_timeout: str  # how long the setpoint stream may pause before the autopilot acts on it (s)
    guid_options: str | None  # GUIDED's option bits (None: the autopilot has none)
    guid_no_pos_xy: int  # its bit: the autopilot adds no position loop of its own to velocity setpoints
    # each limit of the reach, its parameter names in the order tried (newest first) with the scale to m/s^2 or deg
    wp_accel: tuple[tuple[str, float], ...]
    wp_accel_z: tuple[tuple[str, float], ...]
    angle_max_deg: tuple[tuple[str, float], ...]
    force_disarm: float  # MAV_CMD_COMPONENT_ARM_DISARM param2: disarm even in flight
    hand_back: Mapping[str, str]  # --hand-back's choices (HAND_BACK_MODES) as this autopilot's modes
    refusals: tuple[str, ...] = ("Arm", "PreArm")  # how its STATUSTEXTs refusing to arm begin
    setpoint_echo: bool = True  # POSITION_TARGET_LOCAL_NED shows the setpoint in force (echo.py), not a trajectory
    stream_first: bool = False  # the guided mode is entered only with setpoints streaming, and left when they stop
    takeoff_command: bool = True  # MAV_CMD_NAV_TAKEOFF in the guided mode; False: the bridge climbs on setpoints
    # its local origin is not the ground the UAV stands on (PX4 SIH rested 0.3-0.55 m off it): the bridge's heights
    # (and the deck's plane, down 0) are taken from where the UAV rests before its take-off (Link.datum_down_m)
    ground_datum: bool = False

    def mode_number(self, name: str) -> int:
        return self.modes[name]

    def mode_name(self, number: int) -> str:
        return next((name for name, n in self.modes.items() if n == number), str(number))

    def hand_back_mode(self, choice: str) -> str:
        return self.hand_back[choice]


ARDUCOPTER = Dialect(
    name="ArduCopter",
    modes={"STABILIZE": 0, "ALT_HOLD": 2, "GUIDED": 4, "LOITER": 5, "RTL": 6, "LAND": 9, "BRAKE": 17},
    guided="GUIDED", land="LAND", guid_timeout="GUID_TIMEOUT", guid_options="GUID_OPTIONS",
    guid_no_pos_xy=1 << 4,  # "Do not stabilize PositionXY" (ArduCopter mode_guided.cpp, stabilizing_pos_NE)
    wp_accel=(("WP_ACC", 1.0), ("WPNAV_ACCEL", 0.01)),  # 4.8's name, then the older one (cm/s^2)
    wp_accel_z=(("WP_ACC_Z", 1.0), ("WPNAV_ACCEL_Z", 0.01)),
    angle_max_deg=(("ATC_ANGLE_MAX", 1.0), ("ANGLE_MAX", 0.01)),  # deg, then centidegrees
    force_disarm=21196.0,
    hand_back={"LOITER": "LOITER", "BRAKE": "BRAKE", "RTL": "RTL", "LAND": "LAND"})


def px4_mode(main: int, sub: int = 0) -> int:
    """PX4's HEARTBEAT custom_mode: main_mode in bits 16-23, sub_mode in 24-31 (commander/px4_custom_mode.h)."""
    return main << 16 | sub << 24


# PX4 main modes 1 MANUAL, 2 ALTCTL, 3 POSCTL, 4 AUTO, 6 OFFBOARD, 7 STABILIZED; AUTO's sub-modes 1 READY, 2 TAKEOFF,
# 3 LOITER, 4 MISSION, 5 RTL, 6 LAND, 9 PRECLAND (px4_custom_mode.h)
PX4 = Dialect(
    name="PX4",
    modes={"MANUAL": px4_mode(1), "ALTCTL": px4_mode(2), "POSCTL": px4_mode(3), "OFFBOARD": px4_mode(6),
           "STABILIZED": px4_mode(7), "AUTO.READY": px4_mode(4, 1), "AUTO.TAKEOFF": px4_mode(4, 2),
           "AUTO.LOITER": px4_mode(4, 3), "AUTO.MISSION": px4_mode(4, 4), "AUTO.RTL": px4_mode(4, 5),
           "AUTO.LAND": px4_mode(4, 6), "AUTO.PRECLAND": px4_mode(4, 9)},
    guided="OFFBOARD", land="AUTO.LAND",
    # OFFBOARD is left COM_OF_LOSS_T after the last setpoint, for COM_OBL_RC_ACT's mode (commander/failsafe)
    guid_timeout="COM_OF_LOSS_T", guid_options=None,
    guid_no_pos_xy=0,  # a NaN position adds no position loop (mc_pos_control PositionControl::_positionControl)
    # OFFBOARD's setpoints go to PositionControl unshaped (no MPC_ACC_* limit): only the tilt limit bounds them
    wp_accel=(), wp_accel_z=(),
    angle_max_deg=(("MPC_TILTMAX_AIR", 1.0),),
    force_disarm=21196.0,  # Commander::handle_command: param2 21196 forces the disarm
    # AUTO.LOITER (Hold) brakes and holds where it is; POSCTL without RC would fail over at once
    hand_back={"LOITER": "AUTO.LOITER", "BRAKE": "AUTO.LOITER", "RTL": "AUTO.RTL", "LAND": "AUTO.LAND"},
    refusals=("Arming denied", "Preflight Fail", "Disarming denied"),
    setpoint_echo=False,  # its POSITION_TARGET_LOCAL_NED is the position controller's input, not the setpoint sent
    stream_first=True,  # OffboardChecks: offboard_control_mode within COM_OF_LOSS_T, or no OFFBOARD
    takeoff_command=False, ground_datum=True)

DIALECTS = {"ardupilot": ARDUCOPTER, "px4": PX4}


def dialect_for(choice: str, autopilot: int) -> Dialect:
    """--autopilot's dialect: 'ardupilot' or 'px4', or 'auto': PX4's for a HEARTBEAT saying MAV_AUTOPILOT_PX4,
    ArduCopter's otherwise (as before there was a choice)."""
    if choice == "auto":
        return PX4 if autopilot == ML.MAV_AUTOPILOT_PX4 else ARDUCOPTER
    return DIALECTS[choice]


KEEPALIVE_S = 0.05  # the keep-alive stream's period: 20 Hz, well above PX4's 2 Hz minimum for OFFBOARD
# After the first autopilot HEARTBEAT, how long connect() listens for another (simulated s: autopilots send one a second)
ANSWER_WINDOW_S = 1.5


def _is_autopilot(msg: Any) -> bool:
    """A HEARTBEAT from a flight controller (not a ground station, a companion computer, a gimbal or a camera)."""
    return (msg.autopilot != ML.MAV_AUTOPILOT_INVALID and msg.get_srcComponent() == ML.MAV_COMP_ID_AUTOPILOT1
            and msg.type not in (ML.MAV_TYPE_GCS, ML.MAV_TYPE_ONBOARD_CONTROLLER, ML.MAV_TYPE_GIMBAL,
                                 ML.MAV_TYPE_CAMERA, ML.MAV_TYPE_ADSB))


class Clock:
    """The bridge's clock: monotonic, speedup times faster than the wall's (an autopilot simulator's speedup)."""

    def __init__(self, speedup: float = 1.0) -> None:
        self.speedup = speedup
        self.t0 = time.monotonic()

    def now(self) -> float:
        return (time.monotonic() - self.t0) * self.speedup

    def sleep(self, sim_s: float) -> None:
        time.sleep(max(0.0, sim_s) / self.speedup)

    def wall(self, t_s: float) -> float:
        """A time of this clock on time.monotonic."""
        return self.t0 + t_s / self.speedup


@dataclass
class Telemetry:
    """The UAV's newest LOCAL_POSITION_NED: position and velocity (local NED), when it was sent (the autopilot's
    time_boot_ms on the bridge's clock, BootClock) and the same on the wall clock."""

    pos: np.ndarray | None = None
    vel: np.ndarray = field(default_factory=lambda: np.zeros(3))
    time_s: float = -math.inf
    wall_s: float = -math.inf

    def measurement(self, t: float) -> lg.UavMeasurement:
        """For the controller at the cycle's time t, read after the report came (its age: LandingConfig.uav_lead)."""
        assert self.pos is not None and self.time_s <= t, (self.time_s, t)
        return lg.UavMeasurement(t_s=t, pos_ned=self.pos, vel_ned=self.vel, age_s=t - self.time_s)


class Link:
    """The connection to one autopilot (see the module's text). listen() adds a callable given every message (the
    target source's); pollers are called after each drain (the bridge feeds the target's fixes there)."""

    def __init__(self, connect: str, clock: Clock, *, source_system: int = 1, source_component: int = 191,
                 signing_key: bytes | None = None, deck_sysid: int = 17, dialect: Dialect = ARDUCOPTER) -> None:
        self.connect_text = connect
        self.clock = clock
        self.dialect = dialect
        self.connection = open_connection(connect, "--connect", source_system=source_system,
                                          source_component=source_component)
        # A transport error is a lost link (the supervisor's), never a crash; note: where it is said (the Bridge's)
        self.transport = GuardedTransport(self.connection, f"the autopilot's link {connect}",
                                          lambda text: self.on_transport(text))
        self.on_transport: Callable[[str], None] = lambda text: None
        self.signing = signing_key is not None
        if signing_key is not None:
            # Sign what we send; accept unsigned only for RADIO_STATUS (as ArduPilot does).
            self.connection.setup_signing(signing_key, sign_outgoing=True, allow_unsigned_callback=lambda _mav,
                                          msg_id: msg_id == ML.MAVLINK_MSG_ID_RADIO_STATUS)
        self.autopilot_signs = False  # its messages are signed and we have no key (connect() says)
        self.uav = Telemetry()
        self.uav_clock = BootClock()
        self.history = UavHistory()  # the UAV's measured positions and attitudes, for relative fixes
        self.truth = Truth(deck_sysid)  # SITL's SIM_STATE and the deck's own reports, to judge by
        self.deck_clock = BootClock()
        self.sim_state: tuple[Any, float] | None = None  # a SIM_STATE waiting for the LOCAL_POSITION_NED's stamp
        self.frame: LocalFrame | None = None
        self.heartbeat_time = -math.inf
        self.mode = -1
        self.armed = False
        self.params: dict[str, float] = {}
        # parameters watched for another system's change (ArduPilot tells every link of a set: PARAM_VALUE)
        self.watched: dict[str, float] = {}
        self.setting_param: str | None = None
        self.foreign_param = ""
        # Another component's GUIDED setpoints, seen in what the autopilot reports it flies (POSITION_TARGET_LOCAL_NED)
        self.echo = SetpointEcho(guid_timeout_s=3.0)  # ArduCopter's default GUID_TIMEOUT until read at setup
        self.acks: dict[int, int] = {}
        self.texts: list[str] = []
        self.listeners: list[Callable[[Any, float], None]] = []
        self.pollers: list[Callable[[], None]] = []
        self.next_heartbeat_s = -math.inf
        self.last_boot_ms = -math.inf  # the autopilot's newest time_boot_ms
        self.restarts = 0  # times its clock went back (a reboot)
        self.autopilot_type = ML.MAV_AUTOPILOT_INVALID  # the chosen autopilot's HEARTBEAT autopilot field
        # While the bridge waits (wait_until) before the guidance, a setpoint stream some autopilots need (PX4's
        # OFFBOARD): called every KEEPALIVE_S; None when none runs
        self.keepalive: Callable[[], None] | None = None
        # The autopilot's local down of the bridge's height 0 (Dialect.ground_datum): subtracted from what it reports,
        # added to what is sent; 0 unless set
        self.datum_down_m = 0.0

    def close(self) -> None:
        self.connection.close()

    def now(self) -> float:
        return self.clock.now()

    # ---- what the autopilot reports --------------------------------------------------------------------------------
    @property
    def mode_name(self) -> str:
        return self.dialect.mode_name(self.mode)

    def in_mode(self, name: str) -> bool:
        return self.mode == self.dialect.mode_number(name)

    @property
    def guided(self) -> bool:
        return self.in_mode(self.dialect.guided)

    def listen(self, listener: Callable[[Any, float], None]) -> None:
        self.listeners.append(listener)

    def drain(self) -> None:
        """Takes every message waiting, without blocking (the loop never waits on a receive), then the pollers. Each
        message is stamped with the time it was read: one that arrived while the loop was descheduled mid-drain is
        never stamped earlier than it came (the setpoint watch would misjudge how long a target had been in force)."""
        reopened = self.transport.reopened
        self.transport.poll()
        if self.transport.reopened > reopened:
            self.heartbeat()  # at once: a peer (ArduPilot, a UDP one) learns from what we send that we are there
        while (msg := self.connection.recv_match(blocking=False)) is not None:
            self.handle(msg, self.now())
        for poll in self.pollers:
            poll()

    def handle(self, msg: Any, now: float) -> None:
        kind = msg.get_type()
        if kind == "BAD_DATA":
            return
        for listener in self.listeners:
            listener(msg, now)
        if kind == "GLOBAL_POSITION_INT" and msg.get_srcSystem() == self.truth.deck_sysid:
            self.truth.offer_deck(msg, self.deck_clock.local(msg.time_boot_ms, now), self.frame)
        if msg.get_srcSystem() != self.connection.target_system or msg.get_srcComponent() != 1:
            return
        boot_ms = getattr(msg, "time_boot_ms", None)
        if boot_ms is not None:
            if boot_ms < self.last_boot_ms - 1000:  # its clock went back: the autopilot restarted
                self.restarts += 1
            self.last_boot_ms = boot_ms
        if self.sim_state is not None and kind != "LOCAL_POSITION_NED":  # no stamped partner: its reception time
            self.truth.offer_sim_state(self.sim_state[0], self.sim_state[1], self.frame)
            self.sim_state = None
        if kind == "HEARTBEAT":
            self.mode = int(msg.custom_mode)
            self.armed = bool(msg.base_mode & ML.MAV_MODE_FLAG_SAFETY_ARMED)
            self.heartbeat_time = now
        elif kind == "LOCAL_POSITION_NED":
            values = (msg.x, msg.y, msg.z - self.datum_down_m, msg.vx, msg.vy, msg.vz)
            if all(math.isfinite(v) for v in values):
                when = self.uav_clock.local(msg.time_boot_ms, now)
                pos, vel = np.array(values[:3]), np.array(values[3:])
                self.uav = Telemetry(pos, vel, when, self.clock.wall(when))
                self.history.add_position(when, pos, vel)
            if self.sim_state is not None:  # SITL sends SIM_STATE just before the LOCAL_POSITION_NED of its loop
                self.truth.offer_sim_state(self.sim_state[0], self.uav_clock.local(msg.time_boot_ms, now), self.frame)
                self.sim_state = None
        elif kind == "GLOBAL_POSITION_INT" and self.uav.pos is not None and self.frame is None:
            self.frame = LocalFrame.from_pair(msg.lat / 1e7, msg.lon / 1e7, self.uav.pos[0], self.uav.pos[1])
            self.truth.set_origin_alt(msg.alt / 1000.0, float(self.uav.pos[2]))
        elif kind == "ATTITUDE":
            roll, pitch, yaw = float(msg.roll), float(msg.pitch), float(msg.yaw)
            if all(math.isfinite(v) for v in (roll, pitch, yaw)):
                self.history.add_attitude(self.uav_clock.stamp(msg.time_boot_ms, now), roll, pitch, yaw)
        elif kind == "SIM_STATE":
            self.sim_state = (msg, now)
        elif kind == "POSITION_TARGET_LOCAL_NED" and self.dialect.setpoint_echo:
            self.echo.offer(now, self.uav_clock.stamp(msg.time_boot_ms, now), msg)
        elif kind == "COMMAND_ACK":
            self.acks[int(msg.command)] = int(msg.result)
        elif kind == "PARAM_VALUE":
            name, value = msg.param_id.rstrip("\x00"), float(msg.param_value)
            self.params[name] = value
            known = self.watched.get(name)
            if known is not None and name != self.setting_param and not self.foreign_param and \
                    not abs(value - known) <= 1e-6 * max(1.0, abs(known)):
                self.foreign_param = f"{name} changed from {known:g} to {value:g} by another system"
        elif kind == "STATUSTEXT":
            self.texts.append(msg.text)

    def texts_since(self, n: int, prefixes: tuple[str, ...] | None = None) -> str:
        """The autopilot's newest text among those received after the n-th starting with one of prefixes (by default
        its refusals to arm: 'Arm: Need Position Estimate', 'Arming denied: ...'), '' when it gave none."""
        prefixes = self.dialect.refusals if prefixes is None else prefixes
        reasons = [t for t in self.texts[n:] if t.startswith(prefixes)]
        return reasons[-1] if reasons else ""

    def stale(self, t: float, link_lost_s: float, stale_uav_s: float) -> str:
        """Why the link is stale at t ('' when it is not): no HEARTBEAT, or no LOCAL_POSITION_NED, for too long."""
        if t - self.heartbeat_time > link_lost_s:
            return "link lost (no HEARTBEAT)"
        if t - self.uav.time_s > stale_uav_s:
            return "stale UAV telemetry (no LOCAL_POSITION_NED)"
        return ""

    def watch_params(self, names: tuple[str, ...]) -> None:
        """From now on a change of these parameters (as last read) by another system sets foreign_param."""
        self.watched = {name: self.params[name] for name in names if name in self.params}

    # ---- waiting -------------------------------------------------------------------------------------------------
    def heartbeat(self) -> None:
        onboard_heartbeat(self.connection)

    def keep_heartbeat(self, t: float) -> None:
        """Our HEARTBEAT once a second."""
        if t >= self.next_heartbeat_s:
            self.heartbeat()
            self.next_heartbeat_s = t + 1.0

    def wait_until(self, condition: Callable[[], bool], timeout_s: float) -> bool:
        """Drains and heartbeats until condition() or timeout_s of the clock."""
        deadline = self.now() + timeout_s
        next_hb = next_keepalive = -math.inf
        while self.now() < deadline:
            self.drain()
            if self.now() >= next_hb:
                self.heartbeat()
                next_hb = self.now() + 1.0
            if self.keepalive is not None and self.now() >= next_keepalive:
                self.keepalive()
                next_keepalive = self.now() + KEEPALIVE_S
            if condition():
                return True
            time.sleep(0.005)
        return False

    def connect(self, sysid: int = 0, timeout_s: float = 30.0, listen_s: float = ANSWER_WINDOW_S) -> list[int]:
        """Waits for the autopilot's HEARTBEAT, sending ours (a UDP peer learns where we are from what we send), and
        locks onto it: sysid's (0: whichever answers, but then it must be the only one: the first HEARTBEAT is
        followed by listen_s more of listening, and two autopilots are refused by name, since the one pymavlink
        heard first may not be the one meant). Returns the other autopilots heard (ignored from here on)."""
        heard: set[int] = set()  # autopilot sysids
        types: dict[int, int] = {}  # their HEARTBEATs' autopilot field
        deadline, first_s = self.now() + timeout_s, math.inf
        next_hb = -math.inf
        while self.now() < min(deadline, first_s + listen_s) and not (sysid and sysid in heard):
            if self.now() >= next_hb:
                self.heartbeat()
                next_hb = self.now() + 1.0
            msg = self.connection.recv_match(type="HEARTBEAT", blocking=True, timeout=0.1)
            if msg is None or not _is_autopilot(msg) or (not sysid and msg.get_srcSystem() == self.truth.deck_sysid):
                continue
            heard.add(msg.get_srcSystem())
            types[msg.get_srcSystem()] = int(msg.autopilot)
            first_s = min(first_s, self.now())
        chosen = sysid if sysid else (min(heard) if len(heard) == 1 else 0)
        if not heard or (sysid and sysid not in heard):
            signing = self.connection.mav.signing
            if signing.badsig_count > 0:
                raise BridgeError(f"heartbeats arrive on {self.connect_text} but fail the signature check "
                                  f"({signing.badsig_count} messages rejected): --signing-key is not the autopilot's")
            others = f" (heard: sysid {', '.join(map(str, sorted(heard)))})" if heard else ""
            raise BridgeError(f"no heartbeat from {'autopilot sysid %d' % sysid if sysid else 'an autopilot'} on "
                              f"{self.connect_text} within {timeout_s:g} s{others}")
        if not chosen:
            raise BridgeError(f"autopilots sysid {', '.join(map(str, sorted(heard)))} answer on {self.connect_text}: "
                              "say which to fly with --autopilot-sysid")
        self.autopilot_type = types[chosen]
        self.connection.target_system = chosen  # pymavlink locked onto the first HEARTBEAT it saw, maybe another's
        self.heartbeat_time = self.now()
        self.heartbeat()  # ArduPilot routes other systems' messages only to links that have sent something
        # Without a key the bridge still reads signed messages, but an autopilot that signs ignores unsigned commands
        self.autopilot_signs = not self.signing and self.connection.mav.signing.sig_count > 0
        return sorted(s for s in heard if s != chosen)

    # ---- commands --------------------------------------------------------------------------------------------------
    def _command(self, command: int, params: tuple[float, ...], timeout_s: float) -> int | None:
        """COMMAND_LONG and its COMMAND_ACK's result (None: no answer within timeout_s)."""
        p = list(params) + [0.0] * (7 - len(params))
        c = self.connection
        c.mav.command_long_send(c.target_system, c.target_component, command, 0, *p)
        self.acks.pop(command, None)
        self.wait_until(lambda: command in self.acks, timeout_s)
        return self.acks.pop(command, None)

    def arm(self, timeout_s: float = 3.0) -> int | None:
        """MAV_CMD_COMPONENT_ARM_DISARM, arm: its MAV_RESULT (None: no answer)."""
        return self._command(ML.MAV_CMD_COMPONENT_ARM_DISARM, (1.0,), timeout_s)

    def disarm(self, force: bool = False, timeout_s: float = 3.0) -> int | None:
        """Disarm (force: even in flight, as on a moving deck the autopilot's landing detector would take seconds)."""
        params = (0.0, self.dialect.force_disarm) if force else (0.0,)
        return self._command(ML.MAV_CMD_COMPONENT_ARM_DISARM, params, timeout_s)

    def take_off(self, alt_m: float, timeout_s: float = 3.0) -> int | None:
        """MAV_CMD_NAV_TAKEOFF to alt_m above home; the autopilot's take-off target replaces the one in force."""
        self.echo.restart(self.now())
        return self._command(ML.MAV_CMD_NAV_TAKEOFF, (0, 0, 0, 0, 0, 0, alt_m), timeout_s)

    def set_message_interval(self, msg_id: int, hz: float, timeout_s: float = 3.0) -> int | None:
        """MAV_CMD_SET_MESSAGE_INTERVAL: msg_id streamed at hz on this link."""
        return self._command(ML.MAV_CMD_SET_MESSAGE_INTERVAL, (msg_id, 1e6 / hz), timeout_s)

    def set_mode(self, name: str) -> None:
        """SET_MODE (unacknowledged: the HEARTBEAT shows it, ensure_mode waits for that)."""
        self.echo.restart(self.now())  # the autopilot's target starts again with the mode
        c = self.connection
        c.mav.set_mode_send(c.target_system, ML.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED, self.dialect.mode_number(name))

    def ensure_mode(self, name: str, timeout_s: float = 3.0, resend_s: float = 1.0) -> bool:
        """Sends the mode every resend_s until the HEARTBEAT shows it or timeout_s pass (Copter acknowledges a mode
        set before it is ready, then starts in STABILIZE: only the heartbeat tells)."""
        deadline = self.now() + timeout_s
        while True:
            self.set_mode(name)
            if self.wait_until(lambda: self.in_mode(name), resend_s) or self.now() >= deadline:
                break
        return self.in_mode(name)

    def get_param(self, name: str, timeout_s: float = 3.0) -> float | None:
        """A parameter's value; None when the autopilot does not answer."""
        self.params.pop(name, None)
        c = self.connection
        c.mav.param_request_read_send(c.target_system, c.target_component, name.encode(), -1)
        self.wait_until(lambda: name in self.params, timeout_s)
        return self.params.get(name)

    def set_param(self, name: str, value: float, timeout_s: float = 3.0) -> float | None:
        """Sets a parameter and returns the value the autopilot sent back (None: no answer)."""
        self.params.pop(name, None)
        self.setting_param = name
        c = self.connection
        c.mav.param_set_send(c.target_system, c.target_component, name.encode(), value, ML.MAV_PARAM_TYPE_REAL32)
        self.wait_until(lambda: name in self.params, timeout_s)
        self.setting_param = None
        return self.params.get(name)

    # ---- setpoints (SET_POSITION_TARGET_LOCAL_NED; never acknowledged: the SetpointEcho watches them) ----------
    def _target(self, mask: int, pos: np.ndarray, vel: np.ndarray, acc: np.ndarray) -> None:
        now = self.now()
        c = self.connection
        sent = (pos[0], pos[1], pos[2] + self.datum_down_m)
        c.mav.set_position_target_local_ned_send(int(now * 1000) & 0xFFFFFFFF, c.target_system, c.target_component,
                                                 ML.MAV_FRAME_LOCAL_NED, mask, *sent, *vel, *acc, 0, 0)
        self.echo.sent(now, mask, pos, vel, acc)

    def send_velocity(self, vel: np.ndarray, acc: np.ndarray) -> None:
        self._target(VEL_ACCEL_MASK, np.zeros(3), vel, acc)

    def send_position(self, pos: np.ndarray, vel: np.ndarray, acc: np.ndarray) -> None:
        self._target(POS_VEL_ACCEL_MASK, pos, vel, acc)

    def hold(self, pos: np.ndarray) -> None:
        """Brake and hold a position (zero velocity and acceleration)."""
        self._target(POS_VEL_ACCEL_MASK, pos, np.zeros(3), np.zeros(3))


__all__ = ["ARDUCOPTER", "DIALECTS", "PX4", "BridgeError", "Clock", "Dialect", "Link", "Telemetry", "dialect_for",
           "px4_mode"]
