"""The bridge's flight: connect, take off (or engage a vehicle already flying in GUIDED), fly the landing at 60 Hz
as GUIDED setpoints, finish on the deck, and keep the aircraft safe whatever happens on the way.

The landing itself is the core's LandingController (approach, final approach, finish, go-around, hold, each
transition with its reason; its parameters are FlyOptions.landing, the core's LandingConfig): the bridge feeds it the
vehicle's fixes and the UAV's telemetry and sends what it returns. The bridge is in layers, each its own module:
- link.py: the MAVLink link and its typed calls (arm, take-off, modes, parameters, setpoints), the autopilot's
  dialect (ArduCopter's or PX4's mode numbers, parameter names and ways) in one place;
- supervisor.py: the failsafes in one ordered list, each returning a Verdict; the one hand-back and the one end;
- loop.py: the deadline loop, one controller step a cycle, what its output asks of the autopilot, and the record;
- this module: the wiring, the start (the autopilot's parameters, the take-off or the engagement), the stop signals
  (Ctrl-C, SIGTERM, SIGHUP), and the touchdown judged again on a simulator's truth (landguide.bridge.truth; summary
  'true'; nothing flies on it).
"""

from __future__ import annotations

import math
import signal
import threading
from types import FrameType
from typing import Any, Callable

import numpy as np

import landguide as lg
from landguide.bridge.link import ML, BridgeError, Clock, Link, dialect_for
from landguide.bridge.loop import GuidanceLoop, StatusLine, enter_realtime, event_kind, leave_realtime
from landguide.bridge.options import FlyOptions
from landguide.bridge.record import FlightRecord
from landguide.bridge.supervisor import FlightResult, Supervisor, end, hand_back
from landguide.bridge.gcs import SEVERITY, GroundStation
from landguide.bridge.relative import RelativeSource, relative_sources
from landguide.bridge.targets import TargetFix, TargetSource

# POSITION_TARGET_LOCAL_NED's rate (bridge/echo.py): 13 Hz beats against the 10, 20 and 50 Hz another commander would
# likely stream at; at 10 Hz a 10 Hz stream's setpoints were seen by every report or by none, as their phases fell
ECHO_HZ = 13
STREAM_FIRST_S = 1.0  # PX4: setpoints streamed this long before OFFBOARD is asked for (it refuses it without them)
CLIMB_MPS = 2.0  # PX4: the bridge's own climb (OFFBOARD setpoints), its rate
ENGAGE_WATCH_S = 1.0  # a vehicle the bridge did not take off: its GUIDED target watched this long before engaging
STREAMS_HZ = ((ML.MAVLINK_MSG_ID_LOCAL_POSITION_NED, 50), (ML.MAVLINK_MSG_ID_GLOBAL_POSITION_INT, 10),
              (ML.MAVLINK_MSG_ID_POSITION_TARGET_LOCAL_NED, ECHO_HZ))


class Stopped(BaseException):
    """A signal asked the bridge to stop (not an Exception: nothing on the way catches it but Bridge.fly)."""

    def __init__(self, signame: str) -> None:
        super().__init__(signame)
        self.signame = signame

    @property
    def reason(self) -> str:
        return "interrupted (Ctrl-C)" if self.signame == "SIGINT" else f"stopped by {self.signame}"


class StopSignals:
    """While a flight runs, SIGINT, SIGTERM and SIGHUP (a service manager's stop, a closed terminal) stop it as
    Ctrl-C does: the first raises Stopped where the bridge is; a later one, while it brakes, hands back and writes
    the record, is noted and ignored, since cutting those short leaves the vehicle in GUIDED with nobody commanding
    it. Installed only on the main thread (Python delivers signals there alone)."""

    SIGNALS = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP)

    def __init__(self, note: Callable[[str], None]) -> None:
        self.note = note
        self.first: str | None = None
        self.stopping = False  # from the first signal on, or once the flight ends: no more raising
        self.previous: dict[int, Any] = {}

    def __enter__(self) -> StopSignals:
        if threading.current_thread() is threading.main_thread():
            self.previous = {s: signal.signal(s, self.handle) for s in self.SIGNALS}
        return self

    def __exit__(self, *exc: object) -> None:
        for s, handler in self.previous.items():
            signal.signal(s, handler)

    def handle(self, signum: int, _frame: FrameType | None) -> None:
        name = signal.Signals(signum).name
        if self.stopping:
            self.note(f"{name} while stopping: ignored (the hand-back and the record go on)")
            return
        self.stopping, self.first = True, name
        raise Stopped(name)

    def hold(self) -> None:
        """From here on (the flight is ending) a signal is noted, not raised."""
        self.stopping = True


class Bridge:
    """One flight (fly()) over one link; close() after."""

    def __init__(self, options: FlyOptions, target: TargetSource | None = None) -> None:
        options.check()
        self.o = options
        if target is None:
            from landguide.bridge.targets import target_source

            target = target_source(options.target, sysid=options.target_sysid, offset_ne_m=options.target_offset_m,
                                   rate_hz=options.target_rate_hz)
        self.target = target
        self.clock = Clock(options.speedup)
        try:
            # the relative fixes' sources (camera, IR beacon, RTK baseline), each on its link or the autopilot's
            self.relative: list[RelativeSource] = relative_sources(options)
        except BaseException:
            target.close()
            raise
        try:
            self.link = Link(options.connect, self.clock, source_system=options.source_system,
                             source_component=options.source_component,
                             signing_key=None if options.signing_key is None else options.signing_key_bytes(),
                             deck_sysid=options.target_sysid)
        except BridgeError:
            target.close()
            for source in self.relative:
                source.close()
            raise
        self.link.listen(lambda msg, now: self.target.offer(msg, now, self.link.frame))
        for source in self.relative:
            source.attach(self.link)
            self.link.listen(self.offer_to(source))
        self.link.pollers.append(self.feed_target)
        # The landing (the core's): fixes go in from the start; engaged when the guidance begins.
        self.controller = lg.LandingController(options.landing_config())
        self.record = FlightRecord(options.record, 1.0 / (options.rate_hz * options.speedup),
                                   name=f"flight ({target.name})")
        self.status = StatusLine(options.status, options.speedup, options.landing.guidance.zeta_des)
        self.supervisor = Supervisor(options, self.link, self.controller, self.record, target, self.note)
        guidance = options.landing.guidance
        self.gcs = GroundStation(self.link.connection, options.gcs_text, options.gcs_values_hz, guidance.zeta_des,
                                 guidance.theta_des)
        self.supervisor.relative = self.relative
        self.loop = GuidanceLoop(options, self.link, self.controller, self.supervisor, self.record, self.status,
                                 self.gcs)
        self.record.on_error = self.record_failed
        self.link.on_transport = self.note
        self.record.attach(self.link.connection)
        self.restore_params: dict[str, float] = {}  # set for the flight only (Bridge.restore)
        self.foreign_reported = 0  # foreign senders on the target's feed, noted so far
        self.resets_reported = 0  # target estimator restarts, noted so far

    def add_fix(self, fix: TargetFix) -> None:
        self.controller.add_fix(fix.time_s, fix.north_m, fix.east_m, fix.vel_ne_mps, fix.heading_rad, fix.age_s,
                                relative=fix.relative, pos_sigma_m=fix.pos_sigma_m)

    def offer_to(self, source: RelativeSource) -> Callable[[Any, float], None]:
        """The autopilot link's listener that gives a relative source its messages."""
        return lambda msg, now: source.offer(msg, now, self.link.frame)

    def close(self) -> None:
        """Closes the link, the target source and the record's files."""
        self.record.close()
        self.target.close()
        for source in self.relative:
            source.close()
        self.link.close()

    @property
    def start_s(self) -> float:
        """When the guidance engaged, on the bridge's clock."""
        return self.supervisor.start_s

    def note(self, text: str) -> None:
        """A line for the live status stream and the record's events."""
        self.record.event(self.supervisor.elapsed(), "note", text)
        self.status.note(text)

    def record_failed(self, error: str) -> None:
        """A file of the record could not be written (a full disk): said at once; the landing flies on."""
        text = f"{error}: the record goes on without it, the landing flies on"
        self.record.event(self.supervisor.elapsed(), "warning", text)
        self.status.note(text)

    def feed_target(self) -> None:
        """After each drain: the target's fixes into the controller; its restarts and foreign senders noted once."""
        now = self.link.now()
        estimator = self.controller.estimator
        fixes = self.target.poll(now, self.link.frame)
        for source in self.relative:
            fixes += source.poll(now, self.link.frame)
        # A camera's 75 ms late frames and the deck's later reports interleave: the estimator puts a fix taken within
        # its reorder_window_s of the newest in its place (a replay); those of one drain go in by their time.
        latency = self.controller.config.estimator.latency_s
        fixes.sort(key=lambda fix: fix.time_s - (fix.age_s if fix.age_s is not None else latency))
        for fix in fixes:
            self.add_fix(fix)
        if estimator.resets > self.resets_reported:  # the fixes stayed gated: the estimate starts again
            self.note(f"target estimator restarted: its fixes failed the innovation gate for "
                      f"{estimator.reset_after_s:.1f} s (the vehicle, or its feed, moved)")
            self.resets_reported = estimator.resets
        foreign = getattr(self.target, "foreign_senders", ())
        if len(foreign) > self.foreign_reported:  # a second stream on the target's feed: recorded and said once each
            self.note(f"target datagrams from {', '.join(sorted(foreign))} rejected: not the sender of "
                      f"{self.target.name} (a second stream?)")
            self.foreign_reported = len(foreign)

    # ---- start -----------------------------------------------------------------------------------------------------
    def setup(self) -> None:
        """The link up, the streams asked for, GUID_TIMEOUT and GUID_OPTIONS checked (set with consent), the reach."""
        link = self.link
        for other in link.connect(self.o.autopilot_sysid):
            self.record.event(0.0, "warning", f"autopilot sysid {other} answers on {self.o.connect} too: ignored "
                                              f"(flying sysid {self.o.autopilot_sysid})")
            self.status.note(f"autopilot sysid {other} answers too: ignored")
        link.dialect = dialect_for(self.o.autopilot, link.autopilot_type)
        self.record.event(0.0, "param", f"autopilot dialect: {link.dialect.name} (--autopilot {self.o.autopilot}, "
                                        f"HEARTBEAT autopilot {link.autopilot_type})")
        streams: tuple[tuple[int, int], ...] = STREAMS_HZ
        if not link.dialect.setpoint_echo:  # nothing to judge in it (echo.py)
            streams = tuple(s for s in streams if s[0] != ML.MAVLINK_MSG_ID_POSITION_TARGET_LOCAL_NED)
        if any(source.needs_attitude for source in self.relative):  # a body frame's vector is rotated by it
            streams += ((ML.MAVLINK_MSG_ID_ATTITUDE, 50),)
        if self.relative and not self.o.landing.estimator.bias_sigma_m > 0:
            self.record.event(0.0, "warning", "a relative source with landing.estimator.bias_sigma_m 0: the deck's "
                                              "absolute fixes are taken to have no bias against the UAV's")
        for msg_id, hz in streams:
            result = link.set_message_interval(msg_id, hz)
            if result is None and link.autopilot_signs:
                raise BridgeError("the autopilot requires signing: its messages are signed and it answers no unsigned "
                                  "command (give its --signing-key)")
            if result != ML.MAV_RESULT_ACCEPTED:
                self.record.event(0.0, "warning", f"SET_MESSAGE_INTERVAL {msg_id} at {hz} Hz: result {result}")
        # A simulator's truth (SITL answers; a flight controller refuses, and nothing is lost): judges, never flies.
        link.set_message_interval(ML.MAVLINK_MSG_ID_SIM_STATE, 50, timeout_s=1.0)
        self.check_guid_timeout()
        self.check_guid_options()
        d = link.dialect
        if link.params.get(d.guid_timeout) is not None:
            link.echo.set_guid_timeout(link.params[d.guid_timeout])
        link.watch_params(tuple(name for name in (d.guid_timeout, d.guid_options) if name is not None))
        self.read_reach()

    def check_guid_timeout(self) -> None:
        """GUID_TIMEOUT is how long the autopilot keeps the last setpoint when the stream stops."""
        o, link, name = self.o, self.link, self.link.dialect.guid_timeout
        if o.set_guid_timeout is not None:
            value = link.set_param(name, o.set_guid_timeout)
            if value is None or abs(value - o.set_guid_timeout) > 1e-3:
                raise BridgeError(f"{name} not confirmed at {o.set_guid_timeout} s (read back {value})")
            self.record.event(0.0, "param", f"{name} set to {value:g} s")
            return
        value = link.get_param(name)
        if value is None:
            self.record.event(0.0, "warning", f"{name} could not be read")
        elif value > 1.0:
            self.record.event(0.0, "warning", f"{name} is {value:g} s: a lost stream keeps the last setpoint "
                                              "that long; --set-guid-timeout 0.5 suits a 60 Hz stream")

    def check_guid_options(self) -> None:
        """GUID_OPTIONS bit 4: whether ArduCopter adds a position loop of its own to the velocity setpoints (a second
        position loop stacked on the law's and the final approach's); set for the flight only with the user's consent
        (set_guid_no_pos_xy)."""
        link, d = self.link, self.link.dialect
        if d.guid_options is None:
            self.record.event(0.0, "param", f"{d.name} adds no position loop of its own to velocity setpoints")
            return
        value = link.get_param(d.guid_options)
        if value is None:
            if self.o.set_guid_no_pos_xy:
                raise BridgeError("GUID_OPTIONS could not be read, so its bit 4 was not set (--set-guid-no-pos-xy)")
            self.record.event(0.0, "warning", "GUID_OPTIONS could not be read")
            return
        bits, bit = int(value), d.guid_no_pos_xy
        if bits & bit:
            self.record.event(0.0, "param", f"GUID_OPTIONS is {bits}: bit 4 set, the bridge's is the only position "
                                            "loop")
            return
        if not self.o.set_guid_no_pos_xy:
            self.record.event(0.0, "param", f"GUID_OPTIONS is {bits}: bit 4 (Do not stabilize PositionXY) is clear, "
                                            "so ArduCopter's own position loop stacks with the bridge's; "
                                            "--set-guid-no-pos-xy sets it for the flight (better on a turning deck)")
            return
        confirmed = link.set_param(d.guid_options, float(bits | bit))
        if confirmed is None or int(confirmed) != bits | bit:
            raise BridgeError(f"GUID_OPTIONS not confirmed at {bits | bit} (read back {confirmed})")
        self.restore_params[d.guid_options] = float(bits)
        self.record.event(0.0, "param", f"GUID_OPTIONS set to {bits | bit} for the flight (bit 4: Do not "
                                        f"stabilize PositionXY); {bits} is restored after")

    def restore(self) -> None:
        """The parameters set for the flight only, back to the values they had."""
        t = self.supervisor.elapsed()
        for name, value in self.restore_params.items():
            back = self.link.set_param(name, value)
            if back is None or back != value:
                self.record.event(t, "warning", f"{name} not restored to {value:g} (read back {back}): set it by hand")
            else:
                self.record.event(t, "param", f"{name} restored to {value:g}")
        self.restore_params.clear()

    def read_reach(self) -> None:
        """The accelerations ArduCopter's GUIDED mode gives its own corrections (lg.autopilot_reach), from its
        parameters (the dialect's names, newest first): WP_ACC, WP_ACC_Z and the lean-angle limit."""
        if not self.o.autopilot_reach:
            return
        d = self.link.dialect

        def first(names_scales: tuple[tuple[str, float], ...]) -> float:
            for name, scale in names_scales:
                value = self.link.get_param(name, timeout_s=1.0)
                if value is not None and math.isfinite(value) and value > 0:
                    return value * scale
            return math.nan  # not known

        acc_xy, acc_z, angle_deg = first(d.wp_accel), first(d.wp_accel_z), first(d.angle_max_deg)
        reach = lg.autopilot_reach(acc_xy, acc_z, math.radians(angle_deg))
        self.controller.set_reach(reach.xy_mps2, reach.z_mps2)
        self.record.event(0.0, "param", f"the law's accelerations within {reach.xy_mps2:.2f} m/s^2 horizontally "
                                        f"and {reach.z_mps2:.2f} vertically (WP_ACC {_known(acc_xy)}, WP_ACC_Z "
                                        f"{_known(acc_z)}, lean limit {_known(angle_deg)} deg)")

    def take_off(self, alt_m: float) -> None:
        """GUIDED, arm, NAV_TAKEOFF, climb to alt_m, as ArduCopter needs it: GUIDED re-sent until the HEARTBEAT shows
        it, arming retried (with the autopilot's reason shown) while the EKF has no position yet, and the mode checked
        again before NAV_TAKEOFF. A refusal disarms a vehicle on the ground; a failure in the air hands it back.
        PX4 (its dialect's stream_first): a hold setpoint streamed from before OFFBOARD is asked for until the guidance
        takes over, and the climb is the bridge's own in OFFBOARD (take_off_climb)."""
        o, link, guided = self.o, self.link, self.link.dialect.guided
        deadline = link.now() + o.arm_timeout_s
        attempt, reason = 0, ""
        if link.dialect.ground_datum:
            self.set_ground_datum()
        if link.dialect.stream_first:
            self.stream_hold()
            link.wait_until(lambda: False, STREAM_FIRST_S)
        while True:
            n = len(link.texts)
            if not link.ensure_mode(guided):
                reason = f"the vehicle stays in {link.mode_name}, not {guided}"
            else:
                attempt += 1
                result = link.arm()
                if result == ML.MAV_RESULT_ACCEPTED and link.wait_until(lambda: link.armed, 2.0):
                    break
                why = link.texts_since(n) or f"COMMAND_ACK result {result}"
                if why != reason:  # say each new reason once, not every attempt
                    self.note(f"arming refused (attempt {attempt}): {why}; retrying")
                reason = why
            if link.now() > deadline:
                raise BridgeError(f"arming refused for {o.arm_timeout_s:g} s: {reason}")
            link.wait_until(lambda: False, 1.0)
        self.supervisor.took_vehicle = True  # armed by us: from here on a failure must not leave it armed on the ground
        self.record.event(0.0, "armed", f"armed after {attempt} attempt(s)")
        if not link.dialect.takeoff_command:
            self.take_off_climb(alt_m)
            return
        # Copter disarms an armed vehicle left on the ground (DISARM_DELAY): the take-off goes now or not at all.
        for attempt in range(3):
            n = len(link.texts)
            if not link.guided and not link.ensure_mode(guided):
                self.abort_take_off(f"mode changed to {link.mode_name} before the take-off")
            result = link.take_off(alt_m)
            if result == ML.MAV_RESULT_ACCEPTED:
                break
            reason = link.texts_since(n, ("Takeoff", "Arm", "PreArm", "Mode")) or f"COMMAND_ACK result {result}"
            self.note(f"take-off refused: {reason}")
            if not link.armed:
                raise BridgeError(f"take-off refused ({reason}) and the vehicle disarmed")
        else:
            self.abort_take_off(f"take-off refused: {reason}")
        self.record.event(0.0, "takeoff", f"taking off to {alt_m:g} m")
        climbing = link.wait_until(lambda: link.uav.pos is not None and -link.uav.pos[2] > alt_m - 0.3
                                   and abs(link.uav.vel[2]) < 0.3 or not link.guided or not link.armed, 90)
        if not link.guided or not link.armed:
            self.supervisor.took_vehicle = False
            raise BridgeError(f"mode changed to {link.mode_name}{'' if link.armed else ' (disarmed)'} during the "
                              "take-off: control released")
        if not climbing:
            self.abort_take_off(f"did not reach {alt_m:g} m within 90 s")

    def set_ground_datum(self, settle_s: float = 1.0) -> None:
        """Heights from the ground the UAV stands on (Dialect.ground_datum): its mean LOCAL_POSITION_NED down over
        settle_s before the take-off becomes the bridge's down 0 (a scenario vehicle's deck is there)."""
        link = self.link
        downs: list[float] = []
        last = [-math.inf]

        def sample() -> bool:
            if link.uav.pos is not None and link.uav.time_s > last[0]:
                downs.append(float(link.uav.pos[2]))
                last[0] = link.uav.time_s
            return False

        link.wait_until(sample, settle_s)
        if not downs or link.armed:
            self.record.event(0.0, "warning", "the ground's height not taken (no LOCAL_POSITION_NED, or armed): "
                                              "heights from the autopilot's local origin")
            return
        link.datum_down_m += sum(downs) / len(downs)
        self.record.event(0.0, "param", f"heights from the ground under the take-off: {link.dialect.name}'s local "
                                        f"down {link.datum_down_m:+.2f} m there")
        link.wait_until(lambda: link.uav.time_s > last[0], 1.0)  # a report in the new datum

    def stream_hold(self) -> None:
        """From now until the guidance engages, a setpoint to hold where the UAV is (as first seen) while the bridge
        waits (PX4 leaves OFFBOARD COM_OF_LOSS_T after the stream stops)."""
        link = self.link
        link.wait_until(lambda: link.uav.pos is not None, 10.0)
        if link.uav.pos is None:
            raise BridgeError("no LOCAL_POSITION_NED to hold before OFFBOARD")
        here = link.uav.pos.copy()
        self.record.event(0.0, "takeoff", f"holding at {here[0]:.2f}, {here[1]:.2f}, {here[2]:.2f} m (NED) before "
                                          f"{link.dialect.guided}")
        link.keepalive = lambda: link.hold(here)

    def take_off_climb(self, alt_m: float) -> None:
        """PX4: the climb to alt_m as OFFBOARD setpoints, a position rising at CLIMB_MPS with its velocity (PX4's
        own take-off handling spools the motors up and ramps the thrust); then a hold there until the guidance. Why not
        AUTO.TAKEOFF: OFFBOARD would have to be entered again in the air (a second switch, another stream to start),
        and NAV_TAKEOFF's altitude is above mean sea level on PX4 (above home on ArduPilot)."""
        link, clock = self.link, self.link.clock
        assert link.uav.pos is not None
        start = link.uav.pos.copy()
        top = np.array([start[0], start[1], -alt_m])
        t0 = clock.now()

        def climb() -> None:
            z = max(top[2], start[2] - CLIMB_MPS * (clock.now() - t0))
            vz = -CLIMB_MPS if z > top[2] else 0.0
            link.send_position(np.array([start[0], start[1], z]), np.array([0.0, 0.0, vz]), np.zeros(3))

        link.keepalive = climb
        self.record.event(0.0, "takeoff", f"climbing to {alt_m:g} m in {link.dialect.guided} at {CLIMB_MPS:g} m/s")
        climbing = link.wait_until(lambda: link.uav.pos is not None and -link.uav.pos[2] > alt_m - 0.3
                                   and abs(link.uav.vel[2]) < 0.3 or not link.guided or not link.armed,
                                   alt_m / CLIMB_MPS + 60)
        link.keepalive = lambda: link.hold(top)
        if not link.guided or not link.armed:
            link.keepalive = None
            self.supervisor.took_vehicle = False
            raise BridgeError(f"mode changed to {link.mode_name}{'' if link.armed else ' (disarmed)'} during the "
                              "take-off: control released")
        if not climbing:
            self.abort_take_off(f"did not reach {alt_m:g} m within {alt_m / CLIMB_MPS + 60:g} s")

    def refuse_a_flying_vehicle(self, airborne_m: float = 1.0) -> None:
        """--takeoff finds the vehicle armed and flying (a bridge restarted mid-flight by its service manager, or a
        pilot's flight): no take-off and no landing the bridge did not start. One in GUIDED has nobody commanding it
        now, so it is handed back; one in another mode is left as it is. --engage lands it from where it is."""
        link, sup = self.link, self.supervisor
        link.wait_until(lambda: link.uav.pos is not None, 2.0)  # no position yet: on the ground, its EKF starting
        if not (link.armed and link.uav.pos is not None and -link.uav.pos[2] > airborne_m):
            return
        why = f"the vehicle is already flying in {link.mode_name} ({-link.uav.pos[2]:.1f} m up): not taken off again"
        if not link.guided:
            raise BridgeError(f"{why}, and left in {link.mode_name}; --engage lands a vehicle flying in GUIDED")
        sup.in_control = True  # nobody's in GUIDED: handed back rather than left there
        raise BridgeError(sup.give_back(hand_back(f"{why}, nor its landing flown without --engage", joiner="; ")))

    def abort_take_off(self, why: str) -> None:
        """A take-off that cannot go on: disarm on the ground, hand back in the air; then raise."""
        link, sup = self.link, self.supervisor
        on_ground = link.uav.pos is None or -link.uav.pos[2] < 1.0
        if on_ground and link.armed:
            link.disarm()
            link.wait_until(lambda: not link.armed, 3.0)
            sup.took_vehicle = False
            raise BridgeError(f"{why}: {'disarmed' if not link.armed else 'disarm NOT confirmed'} on the ground")
        sup.in_control = True
        raise BridgeError(sup.give_back(hand_back(why)))

    def refuse_a_commanded_vehicle(self) -> None:
        """Engage no vehicle another component is streaming setpoints to (the link's SetpointEcho): one the bridge did
        not take off is watched for ENGAGE_WATCH_S first (and while it flies a velocity target, until GUID_TIMEOUT
        would have ended it), and left alone; one it took off is handed back."""
        link, sup, echo = self.link, self.supervisor, self.link.echo
        if not sup.took_vehicle:
            link.wait_until(lambda: bool(echo.foreign), ENGAGE_WATCH_S)
            if echo.moving_since is not None:  # a velocity target in force: stale (GUID_TIMEOUT ends it) or fed?
                link.wait_until(lambda: bool(echo.foreign) or echo.moving_since is None, echo.guid_timeout_s + 1.5)
        if not echo.foreign:
            return
        self.record.event(0.0, "foreign_commander", echo.foreign)
        if sup.took_vehicle:
            sup.in_control = True
            raise BridgeError(sup.give_back(hand_back(f"{echo.foreign}: not engaged", joiner="; ")))
        raise BridgeError(f"{echo.foreign}: not engaged, the vehicle left as it was")

    # ---- the flight ------------------------------------------------------------------------------------------------
    def fly(self) -> FlightResult:
        """The whole flight; the record is written however it ends."""
        with StopSignals(self.note) as signals:
            return self._fly(signals)

    def _fly(self, signals: StopSignals) -> FlightResult:
        result: FlightResult | None = None
        normal_scheduler: tuple[int, Any] | None = None
        link, sup = self.link, self.supervisor
        try:
            normal_scheduler = enter_realtime(self.o.realtime_priority, self.record)
            self.setup()
            if self.o.takeoff is not None:
                self.refuse_a_flying_vehicle()
                self.take_off(self.o.takeoff)
            elif self.o.engage:
                if not link.wait_until(lambda: link.guided and link.armed and link.uav.pos is not None, 10):
                    raise BridgeError("--engage: the vehicle is not armed and flying in GUIDED")
            if not link.wait_until(lambda: not sup.estimate_missing(link.now()) and link.uav.pos is not None, 20):
                raise BridgeError(f"no target ({self.target.name}: {self.target.last_error or 'nothing'}) or UAV "
                                  "telemetry within 20 s")
            self.refuse_a_commanded_vehicle()
            result = self.loop.run(self.target.name)
            self.judge_on_truth(result)
        except Stopped as stop:
            signals.hold()
            result = self.interrupted(stop.reason)
        except KeyboardInterrupt:  # off the main thread no handler is installed
            signals.hold()
            result = self.interrupted("interrupted (Ctrl-C)")
        except BridgeError as e:
            signals.hold()
            # after the bridge's take-off (or with the guidance), the vehicle is its own to hand back
            result = sup.conclude(hand_back(str(e)) if sup.took_vehicle or sup.in_control else end(str(e)))
        finally:
            signals.hold()
            if result is None:  # an unexpected exception: still hand back and record
                result = sup.conclude(hand_back("internal error (see the traceback)"))
            leave_realtime(normal_scheduler)
            self.restore()
            # the end, to the ground station too: a hand-back or an end that is not a landing is the bridge's abort
            self.gcs.statustext(SEVERITY[lg.TransitionKind.Landing if result.landed else lg.TransitionKind.Abort],
                                f"landguide: {result.reason}")
            result.summary = self.record.write(result.summary, self.o.landing.guidance, figures=self.o.figures)
            if self.o.status is not None:
                print(f"\nlandguide fly: {result.reason}", file=self.o.status)
        return result

    def interrupted(self, why: str) -> FlightResult:
        """Ctrl-C, SIGTERM or SIGHUP (why says which): whenever the bridge has the vehicle (its take-off or the
        guidance), disarm it on the ground or brake and hand it back; the reason says which was done, and whether the
        autopilot confirmed it."""
        link, sup = self.link, self.supervisor
        if not (sup.in_control or sup.took_vehicle) or link.uav.pos is None:
            return sup.conclude(end(f"{why}: the bridge did not have the vehicle"))
        if not link.guided:
            sup.in_control = sup.took_vehicle = False
            return sup.conclude(end(f"{why}: the vehicle was already in {link.mode_name}, not the bridge's"))
        if not sup.in_control and link.armed and -link.uav.pos[2] < 1.0:
            link.disarm(timeout_s=3.0)
            if link.wait_until(lambda: not link.armed, 2.0):
                sup.took_vehicle = False
                return sup.conclude(end(f"{why}: disarmed on the ground"))
            self.note(f"{why}: the autopilot refused to disarm (taking off): braking and handing back instead")
        sup.in_control = True
        for _ in range(2):  # and the verdict's own: three holds, one may be cut short
            sup.hold(link.uav.pos)
        return sup.conclude(hand_back(why, brake=True))

    def judge_on_truth(self, result: FlightResult, settle_s: float = 3.0) -> None:
        """The touchdown figures again on the simulator's truth (summary 'true'), and the UAV's distance from the
        deck's centre settle_s after the disarm, riding the deck: only where the autopilot sends SIM_STATE."""
        truth = self.link.truth
        if not truth.uav:
            return
        true: dict[str, Any] = {}
        rest = None
        zeta_des = self.o.landing.guidance.zeta_des
        if result.landed:
            self.link.wait_until(lambda: False, settle_s)
            rest = truth.on_deck(self.link.now() - 0.3)
        box, lc = self.controller.summary, self.controller
        if box.valid:
            true.update(truth.touchdown(box.box_t_s, zeta_des, box.box_uav_pos_ned, rest[1] if rest else None,
                                        box.box_deck_pos_ned) or {})
        if lc.has_at_1m:
            # The approach angles at 1 m on the truth too: there the autopilot's position error is degrees, not tens.
            at_1m = truth.touchdown(lc.at_1m_t_s, zeta_des, lc.at_1m_uav_pos_ned) or {}
            names = {"zeta_error_rad": "zeta_error_at_1m_rad", "theta_rad": "theta_at_1m_rad",
                     "uav_position_error_m": "uav_position_error_at_1m_m"}
            true.update({name: at_1m[key] for key, name in names.items() if key in at_1m})
        if rest is not None:
            true["deck_offset_after_disarm_m"] = rest[0]
        result.summary["true"] = true


def _known(value: float) -> str:
    return "not known" if math.isnan(value) else f"{value:g}"


__all__ = ["Bridge", "BridgeError", "FlightResult", "FlyOptions", "event_kind"]
