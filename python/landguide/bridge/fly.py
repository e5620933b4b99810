"""The bridge's flight: connect, take off (or engage a vehicle already flying in GUIDED), fly the landing at 60 Hz
as GUIDED setpoints, finish on the deck, and keep the aircraft safe whatever happens on the way.

The landing itself is the core's LandingController (approach, final approach, finish, go-around, hold, each
transition with its reason; README, "The landing controller"): the bridge feeds it the vehicle's fixes and the UAV's
telemetry and sends what it returns. What stays here is MAVLink's: the link, the clock and the deadline loop, the
failsafes that watch the link, the mode, the fence, LAND, the disarm and the hand-back, and the flight record.

How the law meets the autopilot (the README's "Flying it" section says why; the controller does each of these):
- The law reads the measured position and, as its velocity, the integrated setpoint (v_p, alpha_p, gamma) as in the
  paper's Section VI; its rates are first scaled down to the accelerations ArduCopter gives its own corrections
  (read_reach). The setpoint goes out as velocity + acceleration in SET_POSITION_TARGET_LOCAL_NED, one kind of
  setpoint from engagement to disarm: a GUIDED sub-mode switch re-initialises ArduCopter's position controller, and
  the UAV swung off the final approach's line at it on SITL (send_position=True sends the law's integrated path as
  position + velocity + acceleration throughout instead).
- Phase 1's xi is the bearing the touchdown will need when phase 2 begins (the core's XiPredictor), so phase 2
  swings little.
- The reference is seeded from the measured position and velocity (at least engage_speed_mps along the line of
  sight) at engagement, and re-seeded when the measured position is more than reseed_m from it (a gust, a limit the
  autopilot enforced), after a hold, and after a link loss.
- Touchdown, go-around and the approach angles are judged on the measured position and velocity.
- The final approach (below final_approach_m): a deck-fixed straight line at (zeta_des, theta_des) with the deck's
  motion fed forward, a pull toward the line's point (final_track_kp), a damping on the velocity error
  (final_track_kd) and an integral loop on the tracking error in the deck's frame (final_track_ki), since the
  autopilot's lag is degrees at the touchdown box (the README's bridge section).
- Where the autopilot is a simulator (SITL answers SIM_STATE), the touchdown is judged a second time on its truth
  (landguide.bridge.truth; summary 'true'). The truth only judges; nothing flies on it.

Failsafes: a mode change by anyone else releases control at once and for good; stale UAV telemetry or a lost link
stops the setpoints (the autopilot's GUID_TIMEOUT then stops the vehicle) and resumes when the link returns with the
vehicle still in GUIDED; stale target data holds position, then resumes or hands back; a non-finite or
out-of-envelope setpoint is never sent; the geofence and the low-and-wide rule go around or hand back; Ctrl-C
brakes and hands back.
"""

from __future__ import annotations

import math
import os
import re
import time
from dataclasses import dataclass
from typing import Any, Callable

import numpy as np

os.environ.setdefault("MAVLINK20", "1")
from pymavlink import mavutil  # noqa: E402

import landguide as lg  # noqa: E402
from landguide.bridge.echo import SetpointEcho  # noqa: E402
from landguide.bridge.options import FlyOptions  # noqa: E402
from landguide.bridge.record import CYCLE_COLUMNS, FlightRecord  # noqa: E402
from landguide.bridge.targets import BootClock, LocalFrame, TargetSource, onboard_heartbeat  # noqa: E402
from landguide.bridge.truth import Truth  # noqa: E402

ML = mavutil.mavlink
MODES = {"STABILIZE": 0, "ALT_HOLD": 2, "GUIDED": 4, "LOITER": 5, "RTL": 6, "LAND": 9, "BRAKE": 17}
MODE_NAMES = {v: k for k, v in MODES.items()}
GUIDED, LAND = MODES["GUIDED"], MODES["LAND"]
# SET_POSITION_TARGET type_mask: bits 0-2 ignore position, 3-5 velocity, 6-8 acceleration, 10 yaw, 11 yaw rate.
JUMP_GAP_MAX_S = 0.5  # position jumps are judged between reports at most this far apart (LOCAL_POSITION_NED at 50 Hz)
# POSITION_TARGET_LOCAL_NED's rate (bridge/echo.py): 13 Hz beats against the 10, 20 and 50 Hz another commander would
# likely stream at; at 10 Hz a 10 Hz stream's setpoints were seen by every report or by none, as their phases fell
ECHO_HZ = 13
ENGAGE_WATCH_S = 1.0  # a vehicle the bridge did not take off: its GUIDED target watched this long before engaging
LAND_CONFIRM_S = 3.0  # --finish land: how long the HEARTBEAT may take to show LAND (SET_MODE re-sent each second)
POS_VEL_ACCEL_MASK = 0b110000000000
VEL_ACCEL_MASK = 0b110000000111
GUID_NO_POS_XY = 1 << 4  # GUID_OPTIONS: Do not stabilize PositionXY (ArduCopter mode_guided.cpp, stabilizing_pos_NE)
FORCE_DISARM = 21196  # MAV_CMD_COMPONENT_ARM_DISARM param2: disarm even in flight (used on the deck only)


def event_kind(reason: lg.LandingReason) -> str:
    """The record's event kind of a transition: its kind in the core's transition table (go_around, retry, hold,
    resume, abort), and for the landing's own steps the state it enters (final_approach, finish, done)."""
    rule = lg.transition_rule(reason)
    name = rule.state.name if rule.kind == lg.TransitionKind.Landing else rule.kind.name
    return re.sub(r"(?<!^)(?=[A-Z])", "_", name).lower()


class BridgeError(RuntimeError):
    """The flight cannot start or go on (no heartbeat, arming refused, a parameter not confirmed, ...)."""


@dataclass
class FlightResult:
    landed: bool
    reason: str
    time_s: float
    summary: dict[str, Any]


class Bridge:
    def __init__(self, options: FlyOptions, target: TargetSource | None = None) -> None:
        options.check()
        self.o = options
        if target is None:
            from landguide.bridge.targets import target_source

            target = target_source(options.target, sysid=options.target_sysid, offset_ne_m=options.target_offset_m,
                                   rate_hz=options.target_rate_hz)
        self.target = target
        try:
            self.m = mavutil.mavlink_connection(options.connect, source_system=options.source_system,
                                                source_component=options.source_component, autoreconnect=True)
        except (OSError, ValueError) as e:
            target.close()
            raise BridgeError(f"cannot open --connect {options.connect}: {e}") from e
        if options.signing_key is not None:
            # Sign what we send; accept unsigned only for RADIO_STATUS (as ArduPilot does).
            self.m.setup_signing(options.signing_key_bytes(), sign_outgoing=True,
                                 allow_unsigned_callback=lambda _mav, msg_id: msg_id == ML.MAVLINK_MSG_ID_RADIO_STATUS)
        # The landing (the core's): the vehicle's estimator, the approach, the final approach, the finish, the
        # go-around and the hold. Fixes go in from the start; engaged when the guidance begins.
        self.controller = lg.LandingController(options.landing_config())
        self.record = FlightRecord(options.record, 1.0 / (options.rate_hz * options.speedup),
                                   name=f"flight ({target.name})")
        self.record.attach(self.m)
        self.t0 = time.monotonic()
        # The autopilot's state, from its telemetry (times in the bridge's clock, simulated seconds).
        self.uav_pos: np.ndarray | None = None
        self.uav_pos_c: np.ndarray | None = None  # uav_pos at the cycle's time (FlyOptions.uav_lead)
        self.uav_vel = np.zeros(3)
        self.uav_time = -math.inf  # when the newest LOCAL_POSITION_NED was sent (its time_boot_ms, BootClock)
        self.uav_wall = -math.inf  # the same on the wall clock (the telemetry-to-setpoint figure starts there)
        self.uav_clock = BootClock()
        self.truth = Truth(options.target_sysid)  # SITL's SIM_STATE and the deck's own reports, to judge by
        self.deck_clock = BootClock()
        self.sim_state: tuple[Any, float] | None = None  # a SIM_STATE waiting for the LOCAL_POSITION_NED's stamp
        self.heartbeat_time = -math.inf
        self.frame: LocalFrame | None = None
        self.mode = -1
        self.armed = False
        self.params: dict[str, float] = {}
        self.restore_params: dict[str, float] = {}  # set for the flight only (Bridge.restore)
        # GUID_TIMEOUT and GUID_OPTIONS as read (or set) at start-up: ArduPilot sends every link a PARAM_VALUE when
        # a parameter is set, so one changed by another system shows here (another commander: Bridge.foreign_param)
        self.watched_params: dict[str, float] = {}
        self.setting_param: str | None = None
        self.foreign_param = ""
        # Another component's GUIDED setpoints, seen in what the autopilot reports it flies (POSITION_TARGET_LOCAL_NED)
        self.echo = SetpointEcho(guid_timeout_s=3.0)  # ArduCopter's default GUID_TIMEOUT until read at setup
        self.acks: dict[int, int] = {}
        self.texts: list[str] = []
        # The flight.
        self.in_control = False
        self.took_vehicle = False  # armed by the bridge's take-off, and not yet handed back or disarmed
        self.start_s = 0.0
        self.summary: dict[str, Any] = {}
        self.not_sent = 0
        self.foreign_reported = 0  # foreign senders on the target's feed, noted so far
        self.position_jump: tuple[float, float] | None = None  # (time, m): the UAV's reported position jumped
        self.resets_reported = 0  # target estimator restarts, noted so far
        self.last_status_wall = -math.inf
        self.fence_centre = np.zeros(2)
        self.last_refusal = ""
        self.refusing = False  # the controller refused its setpoint last cycle
        self.sent = False  # the last cycle's setpoint went out

    def close(self) -> None:
        """Closes the link, the target source and the record's files."""
        self.record.close()
        self.target.close()
        self.m.close()

    # ---- time: simulated seconds when the autopilot runs faster than real time --------------------------------
    def now(self) -> float:
        return (time.monotonic() - self.t0) * self.o.speedup

    def sleep(self, sim_s: float) -> None:
        time.sleep(max(0.0, sim_s) / self.o.speedup)

    # ---- MAVLink -------------------------------------------------------------------------------------------------
    def drain(self) -> None:
        """Takes every message waiting, without blocking (the loop never waits on a receive), and the target's. Each
        message is stamped with the time it was read: one that arrived while the loop was descheduled mid-drain is
        never stamped earlier than it came (the setpoint watch would judge a target moved on for 0.8 s against 17 ms,
        as it did on a loaded machine)."""
        while (msg := self.m.recv_match(blocking=False)) is not None:
            self.handle(msg, self.now())
        now = self.now()
        for fix in self.target.poll(now, self.frame):
            self.controller.add_fix(fix.time_s, fix.north_m, fix.east_m, fix.vel_ne_mps, fix.heading_rad,
                                    fix.age_s)
        if self.controller.estimator.resets > self.resets_reported:  # the fixes stayed gated: the estimate starts again
            self.note(f"target estimator restarted: its fixes failed the innovation gate for "
                      f"{self.controller.estimator.reset_after_s:.1f} s (the vehicle, or its feed, moved)")
            self.resets_reported = self.controller.estimator.resets
        foreign = getattr(self.target, "foreign_senders", ())
        if len(foreign) > self.foreign_reported:  # a second stream on the target's feed: recorded and said once each
            self.note(f"target datagrams from {', '.join(sorted(foreign))} rejected: not the sender of "
                      f"{self.target.name} (a second stream?)")
            self.foreign_reported = len(foreign)

    def handle(self, msg: Any, now: float) -> None:
        kind = msg.get_type()
        if kind == "BAD_DATA":
            return
        self.target.offer(msg, now, self.frame)
        if kind == "GLOBAL_POSITION_INT" and msg.get_srcSystem() == self.truth.deck_sysid:
            self.truth.offer_deck(msg, self.deck_clock.local(msg.time_boot_ms, now), self.frame)
        if msg.get_srcSystem() != self.m.target_system or msg.get_srcComponent() != 1:
            return
        if self.sim_state is not None and kind != "LOCAL_POSITION_NED":  # no stamped partner: its reception time
            self.truth.offer_sim_state(self.sim_state[0], self.sim_state[1], self.frame)
            self.sim_state = None
        if kind == "HEARTBEAT":
            self.mode = int(msg.custom_mode)
            self.armed = bool(msg.base_mode & ML.MAV_MODE_FLAG_SAFETY_ARMED)
            self.heartbeat_time = now
        elif kind == "LOCAL_POSITION_NED":
            values = (msg.x, msg.y, msg.z, msg.vx, msg.vy, msg.vz)
            if all(math.isfinite(v) for v in values):
                pos, when = np.array(values[:3]), self.uav_clock.local(msg.time_boot_ms, now)
                gap = when - self.uav_time
                if self.uav_pos is not None and self.position_jump is None and 0.0 <= gap <= JUMP_GAP_MAX_S:
                    # Where the last report and its velocity put the UAV now, against where this report puts it
                    # (not across an outage: a vehicle that braked meanwhile is not where its old velocity says).
                    step = float(np.linalg.norm(pos - (self.uav_pos + self.uav_vel * gap)))
                    if step > self.o.landing.position_jump_m:
                        self.position_jump = (now, step)
                self.uav_pos = pos
                self.uav_vel = np.array(values[3:])
                self.uav_time = when
                self.uav_wall = self.t0 + self.uav_time / self.o.speedup
            if self.sim_state is not None:  # SITL sends SIM_STATE just before the LOCAL_POSITION_NED of its loop
                self.truth.offer_sim_state(self.sim_state[0], self.uav_clock.local(msg.time_boot_ms, now), self.frame)
                self.sim_state = None
        elif kind == "GLOBAL_POSITION_INT" and self.uav_pos is not None and self.frame is None:
            self.frame = LocalFrame.from_pair(msg.lat / 1e7, msg.lon / 1e7, self.uav_pos[0], self.uav_pos[1])
            self.truth.set_origin_alt(msg.alt / 1000.0, float(self.uav_pos[2]))
        elif kind == "SIM_STATE":
            self.sim_state = (msg, now)
        elif kind == "POSITION_TARGET_LOCAL_NED":
            self.echo.offer(now, self.uav_clock.stamp(msg.time_boot_ms, now), msg)
        elif kind == "COMMAND_ACK":
            self.acks[int(msg.command)] = int(msg.result)
        elif kind == "PARAM_VALUE":
            name, value = msg.param_id.rstrip("\x00"), float(msg.param_value)
            self.params[name] = value
            known = self.watched_params.get(name)
            if known is not None and name != self.setting_param and not self.foreign_param and \
                    not abs(value - known) <= 1e-6 * max(1.0, abs(known)):
                self.foreign_param = f"{name} changed from {known:g} to {value:g} by another system"
        elif kind == "STATUSTEXT":
            self.texts.append(msg.text)

    def heartbeat(self) -> None:
        onboard_heartbeat(self.m)

    def wait_until(self, condition: Callable[[], bool], timeout_s: float) -> bool:
        """Drains and heartbeats until condition() or timeout_s simulated seconds."""
        deadline = self.now() + timeout_s
        next_hb = -math.inf
        while self.now() < deadline:
            self.drain()
            if self.now() >= next_hb:
                self.heartbeat()
                next_hb = self.now() + 1.0
            if condition():
                return True
            time.sleep(0.005)
        return False

    def command(self, command: int, *params: float, timeout_s: float = 3.0) -> int | None:
        """COMMAND_LONG and its COMMAND_ACK's result (None: no answer)."""
        p = list(params) + [0.0] * (7 - len(params))
        self.m.mav.command_long_send(self.m.target_system, self.m.target_component, command, 0, *p)
        self.acks.pop(command, None)
        self.wait_until(lambda: command in self.acks, timeout_s)
        return self.acks.pop(command, None)

    def set_mode(self, name: str) -> None:
        self.echo.restart(self.now())  # the autopilot's target starts again with the mode
        self.m.mav.set_mode_send(self.m.target_system, ML.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED, MODES[name])

    def param(self, name: str, value: float | None = None, timeout_s: float = 3.0) -> float | None:
        """Reads (or sets, then reads back) a parameter; None when the autopilot does not answer."""
        self.params.pop(name, None)
        self.setting_param = name if value is not None else None
        if value is None:
            self.m.mav.param_request_read_send(self.m.target_system, self.m.target_component, name.encode(), -1)
        else:
            self.m.mav.param_set_send(self.m.target_system, self.m.target_component, name.encode(), value,
                                      ML.MAV_PARAM_TYPE_REAL32)
        self.wait_until(lambda: name in self.params, timeout_s)
        self.setting_param = None
        return self.params.get(name)

    def refusal(self, pos_ned: np.ndarray | None) -> str:
        """Why a setpoint may not be sent ('' when it may): the envelope of what is sent (finite, the speeds, the
        acceleration) is the controller's (LandingController's offer); here the bridge's own: control, the fence."""
        if not self.in_control:
            return "not in control"
        if pos_ned is not None and not np.all(np.isfinite(pos_ned)):
            return "non-finite position"
        if pos_ned is not None and not self.inside_fence(pos_ned):
            return "position outside the geofence"
        return ""

    def send(self, pos_ned: np.ndarray | None, vel_ned: np.ndarray, accel_ned: np.ndarray) -> bool:
        """One SET_POSITION_TARGET_LOCAL_NED, unless refused (False: not sent)."""
        why = self.refusal(pos_ned)
        if why:
            self.not_sent += 1
            self.last_refusal = why
            return False
        mask = POS_VEL_ACCEL_MASK if pos_ned is not None else VEL_ACCEL_MASK
        pos = pos_ned if pos_ned is not None else np.zeros(3)
        now = self.now()
        self.m.mav.set_position_target_local_ned_send(
            int(now * 1000) & 0xFFFFFFFF, self.m.target_system, self.m.target_component,
            ML.MAV_FRAME_LOCAL_NED, mask, *pos, *vel_ned, *accel_ned, 0, 0)
        self.echo.sent(now, mask, pos, vel_ned, accel_ned)
        return True

    def hold(self, pos_ned: np.ndarray) -> bool:
        """Brake and hold a position (zero velocity and acceleration)."""
        return self.send(pos_ned, np.zeros(3), np.zeros(3))

    # ---- start -----------------------------------------------------------------------------------------------------
    def setup(self) -> None:
        for _ in range(30):  # ours first: a UDP (udpout) peer learns where we are from what we send
            self.heartbeat()
            if self.m.wait_heartbeat(timeout=1.0) is not None and self.m.target_system != 0:
                break
        else:
            signing = self.m.mav.signing
            if signing.badsig_count > 0:
                raise BridgeError(f"heartbeats arrive on {self.o.connect} but fail the signature check "
                                  f"({signing.badsig_count} messages rejected): --signing-key is not the autopilot's")
            raise BridgeError(f"no heartbeat on {self.o.connect} within 30 s")
        self.heartbeat_time = self.now()
        self.heartbeat()  # ArduPilot routes other systems' messages only to links that have sent something
        # MAVLink2 signing: without a key the bridge still reads signed messages, but an autopilot that signs
        # ignores unsigned commands; the first one unanswered says so
        autopilot_signs = self.o.signing_key is None and self.m.mav.signing.sig_count > 0
        for msg_id, hz in ((ML.MAVLINK_MSG_ID_LOCAL_POSITION_NED, 50), (ML.MAVLINK_MSG_ID_GLOBAL_POSITION_INT, 10),
                           (ML.MAVLINK_MSG_ID_POSITION_TARGET_LOCAL_NED, ECHO_HZ)):
            result = self.command(ML.MAV_CMD_SET_MESSAGE_INTERVAL, msg_id, 1e6 / hz)
            if result is None and autopilot_signs:
                raise BridgeError("the autopilot requires signing: its messages are signed and it answers no unsigned "
                                  "command (give its --signing-key)")
            if result != ML.MAV_RESULT_ACCEPTED:
                self.record.event(0.0, "warning", f"SET_MESSAGE_INTERVAL {msg_id} at {hz} Hz: result {result}")
        # A simulator's truth (SITL answers; a flight controller refuses, and nothing is lost): judges, never flies.
        self.command(ML.MAV_CMD_SET_MESSAGE_INTERVAL, ML.MAVLINK_MSG_ID_SIM_STATE, 1e6 / 50, timeout_s=1.0)
        self.check_guid_timeout()
        self.check_guid_options()
        if self.params.get("GUID_TIMEOUT") is not None:
            self.echo.set_guid_timeout(self.params["GUID_TIMEOUT"])
        self.watched_params = {name: self.params[name] for name in ("GUID_TIMEOUT", "GUID_OPTIONS")
                               if name in self.params}
        self.read_reach()

    def check_guid_timeout(self) -> None:
        """GUID_TIMEOUT is how long the autopilot keeps the last setpoint when the stream stops."""
        o = self.o
        if o.set_guid_timeout is not None:
            value = self.param("GUID_TIMEOUT", o.set_guid_timeout)
            if value is None or abs(value - o.set_guid_timeout) > 1e-3:
                raise BridgeError(f"GUID_TIMEOUT not confirmed at {o.set_guid_timeout} s (read back {value})")
            self.record.event(0.0, "param", f"GUID_TIMEOUT set to {value:g} s")
            return
        value = self.param("GUID_TIMEOUT")
        if value is None:
            self.record.event(0.0, "warning", "GUID_TIMEOUT could not be read")
        elif value > 1.0:
            self.record.event(0.0, "warning", f"GUID_TIMEOUT is {value:g} s: a lost stream keeps the last setpoint "
                                              "that long; --set-guid-timeout 0.5 suits a 60 Hz stream")

    def check_guid_options(self) -> None:
        """GUID_OPTIONS bit 4: whether ArduCopter adds a position loop of its own to the velocity setpoints (see
        FlyOptions.set_guid_no_pos_xy); set for the flight only with the user's consent."""
        value = self.param("GUID_OPTIONS")
        if value is None:
            if self.o.set_guid_no_pos_xy:
                raise BridgeError("GUID_OPTIONS could not be read, so its bit 4 was not set (--set-guid-no-pos-xy)")
            self.record.event(0.0, "warning", "GUID_OPTIONS could not be read")
            return
        bits = int(value)
        if bits & GUID_NO_POS_XY:
            self.record.event(0.0, "param", f"GUID_OPTIONS is {bits}: bit 4 set, the bridge's is the only position "
                                            "loop")
            return
        if not self.o.set_guid_no_pos_xy:
            self.record.event(0.0, "param", f"GUID_OPTIONS is {bits}: bit 4 (Do not stabilize PositionXY) is clear, "
                                            "so ArduCopter's own position loop stacks with the bridge's; "
                                            "--set-guid-no-pos-xy sets it for the flight (better on a turning deck)")
            return
        confirmed = self.param("GUID_OPTIONS", float(bits | GUID_NO_POS_XY))
        if confirmed is None or int(confirmed) != bits | GUID_NO_POS_XY:
            raise BridgeError(f"GUID_OPTIONS not confirmed at {bits | GUID_NO_POS_XY} (read back {confirmed})")
        self.restore_params["GUID_OPTIONS"] = float(bits)
        self.record.event(0.0, "param", f"GUID_OPTIONS set to {bits | GUID_NO_POS_XY} for the flight (bit 4: Do not "
                                        f"stabilize PositionXY); {bits} is restored after")

    def restore(self) -> None:
        """The parameters set for the flight only, back to the values they had."""
        t = self.now() - self.start_s if self.start_s else 0.0
        for name, value in self.restore_params.items():
            back = self.param(name, value)
            if back is None or back != value:
                self.record.event(t, "warning", f"{name} not restored to {value:g} (read back {back}): set it by hand")
            else:
                self.record.event(t, "param", f"{name} restored to {value:g}")
        self.restore_params.clear()

    def read_reach(self) -> None:
        """The accelerations ArduCopter's GUIDED mode gives its own corrections (lg.autopilot_reach), from its
        parameters (4.8's names, else the older ones): WP_ACC (WPNAV_ACCEL, cm/s^2), WP_ACC_Z (WPNAV_ACCEL_Z) and
        ATC_ANGLE_MAX (ANGLE_MAX, cdeg)."""
        o = self.o
        if not o.autopilot_reach:
            return

        def first(*names_scales: tuple[str, float]) -> float | None:
            for name, scale in names_scales:
                value = self.param(name, timeout_s=1.0)
                if value is not None and math.isfinite(value) and value > 0:
                    return value * scale
            return None

        acc_xy = first(("WP_ACC", 1.0), ("WPNAV_ACCEL", 0.01))
        acc_z = first(("WP_ACC_Z", 1.0), ("WPNAV_ACCEL_Z", 0.01))
        angle = first(("ATC_ANGLE_MAX", 1.0), ("ANGLE_MAX", 0.01))
        nan = math.nan
        reach = lg.autopilot_reach(nan if acc_xy is None else acc_xy, nan if acc_z is None else acc_z,
                                   nan if angle is None else math.radians(angle))
        reach_xy, reach_z = reach.xy_mps2, reach.z_mps2
        self.controller.set_reach(reach_xy, reach_z)
        self.record.event(0.0, "param", f"the law's accelerations within {reach_xy:.2f} m/s^2 horizontally "
                                        f"and {reach_z:.2f} vertically (WP_ACC {acc_xy}, WP_ACC_Z {acc_z}, "
                                        f"lean limit {angle} deg)")

    def texts_since(self, n: int, prefixes: tuple[str, ...] = ("Arm", "PreArm")) -> str:
        """The autopilot's newest refusal text among those received after the n-th (e.g. 'Arm: Need Position
        Estimate'), '' when it gave none."""
        reasons = [t for t in self.texts[n:] if t.startswith(prefixes)]
        return reasons[-1] if reasons else ""

    def ensure_guided(self, timeout_s: float = 3.0) -> bool:
        """Sends GUIDED until the HEARTBEAT shows it (Copter acknowledges a mode set before it is ready, then starts
        in STABILIZE: only the heartbeat tells)."""
        deadline = self.now() + timeout_s
        while self.now() < deadline:
            self.set_mode("GUIDED")
            if self.wait_until(lambda: self.mode == GUIDED, 1.0):
                return True
        return self.mode == GUIDED

    def take_off(self, alt_m: float) -> None:
        """GUIDED, arm, NAV_TAKEOFF, climb to alt_m, as ArduCopter needs it: GUIDED re-sent until the HEARTBEAT shows
        it, arming retried (with the autopilot's reason shown) while the EKF has no position, which takes about
        42 s after boot, and the mode checked again before NAV_TAKEOFF. A refusal disarms a vehicle on the ground;
        a failure in the air hands it back."""
        o = self.o
        deadline = self.now() + o.arm_timeout_s
        attempt, reason = 0, ""
        while True:
            n = len(self.texts)
            if not self.ensure_guided():
                reason = f"the vehicle stays in {MODE_NAMES.get(self.mode, self.mode)}, not GUIDED"
            else:
                attempt += 1
                result = self.command(ML.MAV_CMD_COMPONENT_ARM_DISARM, 1)
                if result == ML.MAV_RESULT_ACCEPTED and self.wait_until(lambda: self.armed, 2.0):
                    break
                why = self.texts_since(n) or f"COMMAND_ACK result {result}"
                if why != reason:  # say each new reason once, not every attempt
                    self.note(f"arming refused (attempt {attempt}): {why}; retrying")
                reason = why
            if self.now() > deadline:
                raise BridgeError(f"arming refused for {o.arm_timeout_s:g} s: {reason}")
            self.wait_until(lambda: False, 1.0)
        self.took_vehicle = True  # armed by us: from here on a failure must not leave it armed on the ground
        self.record.event(0.0, "armed", f"armed after {attempt} attempt(s)")
        # Copter disarms an armed vehicle left on the ground for about 10 s: the take-off goes now or not at all.
        for attempt in range(3):
            n = len(self.texts)
            if self.mode != GUIDED and not self.ensure_guided():
                self.abort_take_off(f"mode changed to {MODE_NAMES.get(self.mode, self.mode)} before the take-off")
            self.echo.restart(self.now())  # Copter's take-off target replaces the one in force
            result = self.command(ML.MAV_CMD_NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, alt_m)
            if result == ML.MAV_RESULT_ACCEPTED:
                break
            reason = self.texts_since(n, ("Takeoff", "Arm", "PreArm", "Mode")) or f"COMMAND_ACK result {result}"
            self.note(f"take-off refused: {reason}")
            if not self.armed:
                raise BridgeError(f"take-off refused ({reason}) and the vehicle disarmed")
        else:
            self.abort_take_off(f"take-off refused: {reason}")
        self.record.event(0.0, "takeoff", f"taking off to {alt_m:g} m")
        climbing = self.wait_until(lambda: self.uav_pos is not None and -self.uav_pos[2] > alt_m - 0.3
                                   and abs(self.uav_vel[2]) < 0.3 or self.mode != GUIDED or not self.armed, 90)
        if self.mode != GUIDED or not self.armed:
            self.took_vehicle = False
            raise BridgeError(f"mode changed to {MODE_NAMES.get(self.mode, self.mode)}"
                              f"{'' if self.armed else ' (disarmed)'} during the take-off: control released")
        if not climbing:
            self.abort_take_off(f"did not reach {alt_m:g} m within 90 s")

    def abort_take_off(self, why: str) -> None:
        """A take-off that cannot go on: disarm on the ground, hand back in the air; then raise."""
        on_ground = self.uav_pos is None or -self.uav_pos[2] < 1.0
        if on_ground and self.armed:
            self.command(ML.MAV_CMD_COMPONENT_ARM_DISARM, 0)
            self.wait_until(lambda: not self.armed, 3.0)
            self.took_vehicle = False
            raise BridgeError(f"{why}: {'disarmed' if not self.armed else 'disarm NOT confirmed'} on the ground")
        self.in_control = True
        confirmed = self.hand_back(why)
        raise BridgeError(f"{why}: {self.handed_back(confirmed)}")

    def note(self, text: str) -> None:
        """A line for the live status stream and the record's events."""
        self.record.event(self.now() - self.start_s if self.start_s else 0.0, "note", text)
        if self.o.status is not None:
            print(f"landguide fly: {text}", file=self.o.status, flush=True)

    # ---- the flight ------------------------------------------------------------------------------------------------
    def fly(self) -> FlightResult:
        """The whole flight; the record is written however it ends."""
        result: FlightResult | None = None
        normal_scheduler: tuple[int, Any] | None = None
        try:
            normal_scheduler = self.enter_realtime()
            self.setup()
            if self.o.takeoff is not None:
                self.take_off(self.o.takeoff)
            elif self.o.engage:
                if not self.wait_until(lambda: self.mode == GUIDED and self.armed and self.uav_pos is not None, 10):
                    raise BridgeError("--engage: the vehicle is not armed and flying in GUIDED")
            if not self.wait_until(lambda: self.controller.estimator.initialized and self.uav_pos is not None, 20):
                raise BridgeError(f"no target ({self.target.name}: {self.target.last_error or 'nothing'}) or UAV "
                                  "telemetry within 20 s")
            self.refuse_a_commanded_vehicle()
            result = self.guide()
            self.judge_on_truth(result)
        except KeyboardInterrupt:
            result = self.interrupted()
        except BridgeError as e:
            result = self.end(False, str(e))
        finally:
            if result is None:  # an unexpected exception: still brake, hand back and record
                self.hand_back("internal error")
                result = self.end(False, "internal error (see the traceback)")
            if normal_scheduler is not None:
                os.sched_setscheduler(0, *normal_scheduler)
            self.restore()
            summary = self.record.write(result.summary, self.o.landing.guidance, figures=self.o.figures)
            result.summary = summary
            if self.o.status is not None:
                print(f"\nlandguide fly: {result.reason}", file=self.o.status)
        return result

    def refuse_a_commanded_vehicle(self) -> None:
        """Engage no vehicle another component is streaming setpoints to (Bridge.echo): one the bridge did not take
        off is watched for ENGAGE_WATCH_S first (and while it flies a velocity target, until GUID_TIMEOUT would have
        ended it), and left alone; one it took off is handed back."""
        if not self.took_vehicle:
            self.wait_until(lambda: bool(self.echo.foreign), ENGAGE_WATCH_S)
            if self.echo.moving_since is not None:  # a velocity target in force: stale (GUID_TIMEOUT ends it) or fed?
                self.wait_until(lambda: bool(self.echo.foreign) or self.echo.moving_since is None,
                                self.echo.guid_timeout_s + 1.5)
        if not self.echo.foreign:
            return
        self.record.event(0.0, "foreign_commander", self.echo.foreign)
        if self.took_vehicle:
            self.in_control = True
            confirmed = self.hand_back("another commander")
            raise BridgeError(f"{self.echo.foreign}: not engaged; {self.handed_back(confirmed)}")
        raise BridgeError(f"{self.echo.foreign}: not engaged, the vehicle left as it was")

    def enter_realtime(self) -> tuple[int, Any] | None:
        """FlyOptions.realtime_priority: this thread under SCHED_FIFO; returns the scheduler to restore, or None."""
        if not self.o.realtime_priority:
            return None
        previous = (os.sched_getscheduler(0), os.sched_getparam(0))
        try:
            os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(self.o.realtime_priority))
        except PermissionError as e:
            raise BridgeError(f"realtime_priority {self.o.realtime_priority}: SCHED_FIFO refused ({e.strerror}); "
                              "run as root or give the Python binary CAP_SYS_NICE, or leave it at 0") from None
        self.record.timing.scheduler = f"SCHED_FIFO {self.o.realtime_priority}"
        return previous

    def judge_on_truth(self, result: FlightResult, settle_s: float = 3.0) -> None:
        """The touchdown figures again on the simulator's truth (summary 'true'), and the UAV's distance from the
        deck's centre settle_s after the disarm, riding the deck: only where the autopilot sends SIM_STATE."""
        if not self.truth.uav:
            return
        true: dict[str, Any] = {}
        rest = None
        if result.landed:
            self.wait_until(lambda: False, settle_s)
            rest = self.truth.on_deck(self.now() - 0.3)
        box, lc = self.controller.summary, self.controller
        if box.valid:
            true.update(self.truth.touchdown(box.box_t_s, self.o.landing.guidance.zeta_des, box.box_uav_pos_ned,
                                             rest[1] if rest else None, box.box_deck_pos_ned) or {})
        if lc.has_at_1m:
            # The approach angles at 1 m on the truth too: there the autopilot's position error is degrees, not tens.
            at_1m = self.truth.touchdown(lc.at_1m_t_s, self.o.landing.guidance.zeta_des, lc.at_1m_uav_pos_ned) or {}
            names = {"zeta_error_rad": "zeta_error_at_1m_rad", "theta_rad": "theta_at_1m_rad",
                     "uav_position_error_m": "uav_position_error_at_1m_m"}
            true.update({name: at_1m[key] for key, name in names.items() if key in at_1m})
        if rest is not None:
            true["deck_offset_after_disarm_m"] = rest[0]
        result.summary["true"] = true

    def interrupted(self) -> FlightResult:
        """Ctrl-C: whenever the bridge has the vehicle (its take-off or the guidance), disarm it on the ground or
        brake and hand it back; the reason says which was done, and whether the autopilot confirmed it."""
        if not (self.in_control or self.took_vehicle) or self.uav_pos is None:
            return self.end(False, "interrupted (Ctrl-C): the bridge did not have the vehicle")
        if self.mode != GUIDED:
            self.in_control = self.took_vehicle = False
            return self.end(False, "interrupted (Ctrl-C): the vehicle was already in "
                                   f"{MODE_NAMES.get(self.mode, self.mode)}, not the bridge's")
        if not self.in_control and self.armed and -self.uav_pos[2] < 1.0:
            self.command(ML.MAV_CMD_COMPONENT_ARM_DISARM, 0)
            if self.wait_until(lambda: not self.armed, 2.0):
                self.took_vehicle = False
                return self.end(False, "interrupted (Ctrl-C): disarmed on the ground")
            self.note("Ctrl-C: the autopilot refused to disarm (taking off): braking and handing back instead")
        self.in_control = True
        for _ in range(3):
            self.hold(self.uav_pos)
        confirmed = self.hand_back("interrupted (Ctrl-C)")
        return self.end(False, f"interrupted (Ctrl-C): braked and {self.handed_back(confirmed)}")

    def hand_back(self, why: str, confirm_s: float = 3.0) -> bool:
        """Gives the vehicle to hand_back whenever the bridge has it (its take-off or the guidance): SET_MODE,
        sent again each second until the HEARTBEAT shows the mode or confirm_s (simulated) pass. True when the mode
        shows, or when the bridge had nothing to hand back; the record's event says which."""
        if not (self.in_control or self.took_vehicle):
            return True
        want = MODES[self.o.hand_back]
        deadline = self.now() + confirm_s
        while True:
            self.set_mode(self.o.hand_back)
            if self.wait_until(lambda: self.mode == want, 1.0) or self.now() >= deadline:
                break
        confirmed = self.mode == want
        self.record.event(self.now() - self.start_s, "hand_back",
                          f"{why}: {self.handed_back(confirmed)}")
        self.in_control = self.took_vehicle = False
        return confirmed

    def handed_back(self, confirmed: bool) -> str:
        """What a hand-back did, in words that tell the truth."""
        if confirmed:
            return f"handed back in {self.o.hand_back}"
        return (f"hand-back to {self.o.hand_back} NOT confirmed (the vehicle reports "
                f"{MODE_NAMES.get(self.mode, self.mode)}{'' if self.armed else ', disarmed'})")

    # ---- the landing: the core's LandingController, flown over MAVLink ----------------------------------------------
    def measurement(self, t: float) -> lg.UavMeasurement:
        """The UAV's newest telemetry for the controller at the cycle's time t (its age: FlyOptions.uav_lead)."""
        assert self.uav_pos is not None
        return lg.UavMeasurement(t_s=t, pos_ned=self.uav_pos, vel_ned=self.uav_vel, age_s=max(0.0, t - self.uav_time))

    def runaway(self, t: float) -> str:
        """Why the flight is running away in the telemetry ('' when it is not): the UAV's reported position jumped
        (FlyOptions.position_jump_m). The controller's own runaways (a re-seed storm, a growing range) abort it."""
        if self.position_jump is not None:
            return (f"the UAV's reported position jumped {self.position_jump[1]:.1f} m between two reports "
                    "(a GPS glitch or an EKF reset?)")
        return ""

    def inside_fence(self, pos_ned: np.ndarray) -> bool:
        return (math.hypot(pos_ned[0] - self.fence_centre[0], pos_ned[1] - self.fence_centre[1])
                <= self.o.fence_radius_m and -pos_ned[2] <= self.o.fence_alt_max_m)

    def guide(self) -> FlightResult:
        """The landing, cycle by cycle: each step below is one of the bridge's own (MAVLink's), and the landing itself
        is the core's LandingController (approach, final approach, finish, go-around, hold, with a reason for each
        transition)."""
        assert self.uav_pos is not None
        self.fence_centre = self.uav_pos[:2].copy()
        self.controller.engage(self.measurement(self.now()))
        self.in_control, self.took_vehicle = True, False  # the guidance holds the vehicle from here
        self.position_jump = None  # only what happens under the guidance counts
        self.start_s = self.next_cycle_s = self.next_heartbeat_s = self.controller.start_s
        self.lost_since: float | None = None
        self.land_since_s: float | None = None  # finish "land": when LAND was asked for
        self.land_sent_s = math.nan  # when SET_MODE LAND was last sent
        self.land_shown = False  # the HEARTBEAT has shown LAND
        self.echo_missing_noted = False
        self.record.event(0.0, "engage", f"guidance engaged on {self.target.name}", state="Approach", reason="Engaged")
        while True:
            t, late_s = self.wait_for_cycle()
            self.drain()
            self.keep_heartbeat(t)
            if self.land_since_s is not None:  # LAND is flying: the bridge watches it, commanding nothing
                ended = self.watch_land(t)
                if ended is not None:
                    return ended
                continue
            ended = self.released() or self.another_commander(t)
            if ended is not None:
                return ended
            if self.link_stale(t):
                ended = self.outage(t)
                if ended is not None:
                    return ended
                continue
            self.resume_after_outage(t)
            ended = self.time_limit(t) or self.runaway_or_fence(t)
            if ended is not None:
                return ended
            out = self.controller.step(self.measurement(t))
            self.note_events(out)
            ended = self.act(out, t)
            if ended is not None:
                return ended
            self.record_cycle(out, late_s)
            self.status(t, out.state.name if out.state != lg.LandingState.Approach else
                        f"phase {out.command.phase} stage {out.command.stage}", out.measured)

    def wait_for_cycle(self) -> tuple[float, float]:
        """Deadline scheduling on the monotonic clock (simulated seconds at a speedup): the cycle's time, and how late
        it woke (wall seconds). Late by more than a period: the missed cycles are skipped, not bunched."""
        period = 1.0 / self.o.rate_hz
        self.sleep(self.next_cycle_s - self.now())
        wall = time.monotonic()
        t = self.now()
        late_s = (t - self.next_cycle_s) / self.o.speedup
        self.next_cycle_s += period
        if self.next_cycle_s < t:
            self.next_cycle_s = t + period
        self.record.timing.tick(wall, late_s)
        return t, late_s

    def keep_heartbeat(self, t: float) -> None:
        if t >= self.next_heartbeat_s:
            self.heartbeat()
            self.next_heartbeat_s = t + 1.0

    def watch_land(self, t: float) -> FlightResult | None:
        """Finish "land": LAND is our own mode change; wait for the autopilot's touchdown and disarm."""
        assert self.land_since_s is not None
        if not self.armed:
            return self.end(True, "touchdown in LAND mode: disarmed", self.summary)
        if self.mode == GUIDED and not self.land_shown:
            # The HEARTBEAT (1 Hz) has not shown LAND yet: the mode change is ours, still on its way.
            if t - self.land_since_s > LAND_CONFIRM_S:
                self.in_control = True  # GUIDED still: ours to hand back
                confirmed = self.hand_back("LAND not confirmed")
                return self.end(False, f"LAND not shown on the HEARTBEAT within {LAND_CONFIRM_S:g} s: "
                                       f"{self.handed_back(confirmed)}")
            if t - self.land_sent_s >= 1.0:
                self.set_mode("LAND")
                self.land_sent_s = t
            return None
        if self.mode == LAND:
            self.land_shown = True
        else:
            return self.end(False, f"LAND left for {MODE_NAMES.get(self.mode, self.mode)} by another system")
        if t - self.land_since_s > 120.0:
            return self.end(False, "LAND did not touch down within 120 s")
        return None

    def released(self) -> FlightResult | None:
        """Anyone else's mode change, or a disarm, ends our control for good."""
        finishing = self.controller.state == lg.LandingState.Finish
        if self.mode != GUIDED:
            self.in_control = False
            name = MODE_NAMES.get(self.mode, str(self.mode))
            if finishing and not self.armed:
                return self.end(True, "touchdown: disarmed on the deck", self.summary)
            self.record.event(self.now() - self.start_s, "release", f"mode changed to {name} by another system")
            return self.end(False, f"control released: mode changed to {name}")
        if not self.armed:
            self.in_control = False
            return self.end(finishing, "disarmed" + (" on the deck" if finishing else ""),
                            self.summary if finishing else {})
        return None

    def another_commander(self, t: float) -> FlightResult | None:
        """Another commander on this autopilot (a parameter it set, or setpoints not ours): two would fight."""
        elapsed = t - self.start_s
        foreign = self.foreign_param or self.echo.foreign
        if foreign:
            self.record.event(elapsed, "foreign_commander", foreign)
            confirmed = self.hand_back("another commander")
            said = f"{foreign} while the bridge flew (another commander?)" if self.foreign_param else foreign
            return self.end(False, f"{said}: {self.handed_back(confirmed)}")
        if not self.echo.reports and elapsed > 3.0 and not self.echo_missing_noted:
            self.note("no POSITION_TARGET_LOCAL_NED from the autopilot: another component's setpoints cannot be seen")
            self.echo_missing_noted = True
        return None

    def link_stale(self, t: float) -> bool:
        return t - self.heartbeat_time > self.o.link_lost_s or t - self.uav_time > self.o.stale_uav_s

    def outage(self, t: float) -> FlightResult | None:
        """The link or the UAV's telemetry is stale: no setpoints (the autopilot's GUID_TIMEOUT stops the vehicle);
        after reconnect_timeout_s the guidance is over, and the vehicle is handed back if the link returns."""
        o = self.o
        if self.lost_since is None:
            self.lost_since = t
            what = "link lost (no HEARTBEAT)" if t - self.heartbeat_time > o.link_lost_s else \
                "stale UAV telemetry (no LOCAL_POSITION_NED)"
            self.record.event(t - self.start_s, "stale_uav", f"{what}: setpoints stopped")
        if t - self.lost_since <= o.reconnect_timeout_s:
            return None
        self.record.event(t - self.start_s, "link_lost", f"no link for {o.reconnect_timeout_s:g} s: guidance ended; "
                                                         f"handing back if the link returns within "
                                                         f"{o.hand_back_window_s:g} s")
        heard = self.heartbeat_time
        if self.wait_until(lambda: self.heartbeat_time > heard, o.hand_back_window_s):
            if self.mode == GUIDED and self.armed:
                confirmed = self.hand_back("link back after the guidance ended")
                return self.end(False, f"link lost for {o.reconnect_timeout_s:g} s: guidance ended; the link came "
                                       f"back, {self.handed_back(confirmed)}")
            self.in_control = False
            return self.end(False, f"link lost for {o.reconnect_timeout_s:g} s: guidance ended; the link came back "
                                   f"with the vehicle in {MODE_NAMES.get(self.mode, self.mode)}"
                                   f"{'' if self.armed else ' (disarmed)'}: nothing to hand back")
        self.in_control = False
        return self.end(False, f"link lost for {o.reconnect_timeout_s:g} s: setpoints stopped, the autopilot's "
                               "GUID_TIMEOUT brakes the vehicle; the link did not come back within "
                               f"{o.hand_back_window_s:g} s to hand it back")

    def resume_after_outage(self, t: float) -> None:
        """Telemetry back within reconnect_timeout_s: a new engagement from where the vehicle is."""
        if self.lost_since is None:
            return
        self.controller.resume(self.measurement(t))
        self.record.event(t - self.start_s, "resume", f"UAV telemetry back after {t - self.lost_since:.2f} s",
                          state="Approach", reason="Resumed")
        self.lost_since = None

    def time_limit(self, t: float) -> FlightResult | None:
        if t - self.start_s > self.o.timeout_s:
            confirmed = self.hand_back("time limit")
            return self.end(False, f"time limit {self.o.timeout_s:g} s: {self.handed_back(confirmed)}")
        return None

    def runaway_or_fence(self, t: float) -> FlightResult | None:
        """A position jump in the telemetry, or the UAV outside the geofence: brake and hand back."""
        assert self.uav_pos is not None
        why = self.runaway(t) or ("" if self.inside_fence(self.uav_pos) else "geofence")
        if not why:
            return None
        self.hold(self.uav_pos)
        confirmed = self.hand_back(why)
        return self.end(False, f"{why}: braked and {self.handed_back(confirmed)}")

    def note_events(self, out: lg.LandingOutput) -> None:
        """The controller's transitions and events into the record, each with its reason."""
        elapsed = out.elapsed_s
        for tr in out.transitions:
            self.record.event(elapsed, event_kind(tr.reason), tr.text, state=tr.state.name,
                              reason=tr.reason.name)
        if out.events & int(lg.LandingEvent.Reseeded):
            self.record.event(elapsed, "reseed", f"reference more than {self.o.landing.reseed_m:g} m from the measured "
                                                 "position: re-seeded")
        if out.events & int(lg.LandingEvent.FinalHold):
            self.hold_event(elapsed, out.line)
        if out.events & int(lg.LandingEvent.Refused) and not self.refusing:
            self.record.event(elapsed, "refused", f"{self.refusal_text(out)}: braking")
        self.refusing = bool(out.events & int(lg.LandingEvent.Refused))

    @staticmethod
    def refusal_text(out: lg.LandingOutput) -> str:
        return out.command.status.name if out.refusal == lg.Refusal.Law else f"setpoint refused: {out.refusal.name}"

    def act(self, out: lg.LandingOutput, t: float) -> FlightResult | None:
        """What the controller's output asks of the autopilot: a setpoint, LAND, the disarm on contact, or braking and
        handing back when it has given up."""
        o = self.o
        assert self.uav_pos is not None
        state = out.state
        if state == lg.LandingState.Finish and o.finish == "land" and out.transitioned:
            self.summary = self.controller.summary.as_dict()
            self.set_mode("LAND")
            self.in_control = False
            self.land_since_s = self.land_sent_s = t
            return None
        if state == lg.LandingState.Finish:
            self.summary = self.controller.summary.as_dict()
        if state == lg.LandingState.Done:
            # Contact: the autopilot's own landing detector would take seconds while the deck moves; disarm now.
            self.command(ML.MAV_CMD_COMPONENT_ARM_DISARM, 0, FORCE_DISARM)
            self.in_control = False
            self.record.event(out.elapsed_s, "disarm", "contact with the deck: disarmed")
            return self.end(True, "touchdown: disarmed on the deck", self.summary)
        if state == lg.LandingState.Aborted:
            self.hold(self.uav_pos)
            confirmed = self.hand_back(out.reason.name)
            return self.end(False, f"{out.text}: braked and {self.handed_back(confirmed)}")
        kind = out.kind
        if kind == lg.SetpointKind.Velocity:
            sent = self.send(None, out.vel_ned, out.acc_ned)
        elif kind == lg.SetpointKind.PositionVelocity:
            sent = self.send(out.pos_ned, out.vel_ned, out.acc_ned)
        elif kind == lg.SetpointKind.Brake:
            sent = self.hold(out.pos_ned)
        else:
            sent = False
        if sent:
            self.record.timing.telemetry_to_setpoint_s.append(time.monotonic() - self.uav_wall)
        elif kind != lg.SetpointKind.Brake:
            # The bridge's own wall refused what the controller offered (not in control, the fence): brake, hand back.
            self.hold(self.uav_pos)
            confirmed = self.hand_back(self.last_refusal)
            return self.end(False, f"{self.last_refusal}: braked and {self.handed_back(confirmed)}")
        self.sent = sent
        return None

    def record_cycle(self, out: lg.LandingOutput, late_s: float) -> None:
        """One row of cycles.csv."""
        assert self.uav_pos is not None
        cmd, kin, meas, deck, line = out.command, out.command.kinematics, out.measured, out.deck, out.line
        state = out.law_state
        nan3 = [math.nan] * 3
        row = [out.elapsed_s, self.mode, int(out.state), *self.uav_pos, *self.uav_vel, *out.reference_pos_ned,
               deck.north_m, deck.east_m, out.target_age_s, *[getattr(state, n) for n in lg.STATE_FIELDS],
               kin.r_xy_dot, kin.r_z_dot, kin.psi_dot, kin.theta, kin.r, meas.r_xy, meas.r_z, meas.psi,
               *cmd.u, *cmd.u_raw, *cmd.sliding,
               cmd.gains.k_a, cmd.gains.k_b, cmd.gains.k_c, cmd.gains.k_1, cmd.gains.k_2, cmd.gains.k_3,
               cmd.phase, cmd.stage, int(cmd.status), int(cmd.flags), *out.vel_ned, *out.acc_ned, int(self.sent),
               self.record.timing.periods_s[-1] if self.record.timing.periods_s else math.nan, max(late_s, 0.0),
               time.monotonic() - self.uav_wall,
               *(line.err_deck if out.has_line else nan3), *(line.integral_deck if out.has_line else nan3)]
        assert len(row) == len(CYCLE_COLUMNS)
        self.record.cycle(row)

    def hold_event(self, elapsed: float, line: lg.LineSetpoint) -> None:
        """The final approach's hold gate (FlyOptions.final_hold_*), recorded when it changes."""
        held_s = self.controller.final_approach.hold.held_s
        text = {lg.HoldEvent.Holding: f"{100 * line.across_m:.1f} cm across the line {line.to_box_m:.2f} m before "
                                      "the box: holding",
                lg.HoldEvent.OnLineAgain: f"on the line ({100 * line.across_m:.1f} cm across it): closing again",
                lg.HoldEvent.HeldTooLong: f"held {held_s:.1f} s, the most allowed: closing again",
                lg.HoldEvent.InsideHoldMin: f"{line.to_box_m:.2f} m before the box, inside final_hold_min_m: closing "
                                            "again"}.get(line.hold)
        if text is not None:
            self.record.event(elapsed, "final_hold", text)

    def end(self, landed: bool, reason: str, summary: dict[str, Any] | None = None) -> FlightResult:
        elapsed = self.now() - self.start_s if self.start_s else 0.0
        estimator = self.controller.estimator
        out = {"scenario": self.record.name, "landed": landed, "reason": reason, "time_s": elapsed,
               **(summary or {}), "steps": len(self.record.rows), "go_arounds": self.controller.go_arounds,
               "reseeds": self.controller.reseeds, "setpoints_not_sent": self.not_sent,
               "target_source": self.target.name, "target_rejected": self.target.rejected + estimator.rejected,
               "target_last_error": self.target.last_error, "target_gated": estimator.gated,
               "target_estimator_resets": estimator.resets,
               "target_foreign_senders": sorted(getattr(self.target, "foreign_senders", ())),
               "setpoint_echo": self.echo.stats(),
               "autopilot_texts": self.texts[-20:]}
        return FlightResult(landed=landed, reason=reason, time_s=elapsed, summary=out)

    def status(self, t: float, what: str, meas: lg.EngagementState | None) -> None:
        """The live one-line status, four times a second (wall clock)."""
        if self.o.status is None or time.monotonic() - self.last_status_wall < 0.25:
            return
        self.last_status_wall = time.monotonic()
        line = f"t {t - self.start_s:6.1f} s  {what:18s}"
        if meas is not None:
            line += (f"  r_xy {meas.r_xy:6.2f} m  h {-meas.r_z:5.2f} m  zeta err "
                     f"{math.degrees(lg.wrap_angle(meas.psi - meas.alpha_t - self.o.landing.guidance.zeta_des)):6.1f} deg  "
                     f"theta {math.degrees(math.atan2(-meas.r_z, meas.r_xy)):5.1f} deg")
        periods = self.record.timing.periods_s[-60:]
        if periods:
            line += f"  loop {1.0 / max(float(np.mean(periods)), 1e-9) / self.o.speedup:5.1f} Hz"
        end = "\r" if getattr(self.o.status, "isatty", lambda: False)() else "\n"
        print(line, end=end, file=self.o.status, flush=True)


__all__ = ["MODES", "Bridge", "BridgeError", "FlightResult", "FlyOptions"]
