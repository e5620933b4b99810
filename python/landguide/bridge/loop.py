"""The guidance loop: cycles on a deadline (rate_hz on the bridge's clock; under SCHED_FIFO at realtime_priority when
asked), each one: take the link's messages, keep our HEARTBEAT, the supervisor's failsafes, one step of the core's
LandingController on the UAV's newest telemetry, what its output asks of the autopilot (a setpoint, LAND, the
disarm on contact, the hand-back when it has given up), and one row of the record; the live status line.
"""

from __future__ import annotations

import math
import os
import time
from typing import Any, TextIO

import numpy as np

import landguide as lg
from landguide.bridge.gcs import SEVERITY, GroundStation
from landguide.bridge.link import BridgeError, Clock, Link
from landguide.bridge.options import FlyOptions
from landguide.bridge.record import CYCLE_COLUMNS, FlightRecord
from landguide.bridge.supervisor import CONTINUE, Action, FlightResult, Supervisor, Verdict, end, hand_back


def event_kind(reason: lg.LandingReason) -> str:
    """The record's event kind of a transition: its kind in the core's transition table (go_around, retry, hold,
    resume, abort), and for the landing's own steps the state it enters (final_approach, finish, done)."""
    rule = lg.transition_rule(reason)
    name = rule.state.name if rule.kind == lg.TransitionKind.Landing else rule.kind.name
    return "".join(f"_{c.lower()}" if c.isupper() and i else c.lower() for i, c in enumerate(name))


def enter_realtime(priority: int, record: FlightRecord) -> tuple[int, Any] | None:
    """This thread under SCHED_FIFO at priority (0: left alone); returns the scheduler to restore, or None."""
    if not priority:
        return None
    previous = (os.sched_getscheduler(0), os.sched_getparam(0))
    try:
        os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(priority))
    except PermissionError as e:
        raise BridgeError(f"realtime_priority {priority}: SCHED_FIFO refused ({e.strerror}); run as root or give "
                          "the Python binary CAP_SYS_NICE, or leave it at 0") from None
    record.timing.scheduler = f"SCHED_FIFO {priority}"
    return previous


def leave_realtime(previous: tuple[int, Any] | None) -> None:
    if previous is not None:
        os.sched_setscheduler(0, *previous)


class Deadline:
    """Deadline scheduling on the monotonic clock (simulated seconds at a speedup); a cycle late by more than a
    period skips the missed cycles, it does not bunch them."""

    def __init__(self, clock: Clock, rate_hz: float, record: FlightRecord) -> None:
        self.clock = clock
        self.period_s = 1.0 / rate_hz
        self.record = record
        self.next_cycle_s = 0.0

    def start(self, t: float) -> None:
        self.next_cycle_s = t

    def wait(self) -> tuple[float, float]:
        """The cycle's time, and how late it woke (wall seconds)."""
        clock = self.clock
        clock.sleep(self.next_cycle_s - clock.now())
        wall = time.monotonic()
        t = clock.now()
        late_s = (t - self.next_cycle_s) / clock.speedup
        self.next_cycle_s += self.period_s
        if self.next_cycle_s < t:
            self.next_cycle_s = t + self.period_s
        self.record.timing.tick(wall, late_s)
        return t, late_s


class StatusLine:
    """The live one-line status, four times a second (wall clock), and the notes beside it."""

    def __init__(self, stream: TextIO | None, speedup: float, zeta_des: float) -> None:
        self.stream = stream
        self.speedup = speedup
        self.zeta_des = zeta_des
        self.last_wall = -math.inf

    def show(self, elapsed: float, what: str, meas: lg.EngagementState | None, periods: list[float]) -> None:
        if self.stream is None or time.monotonic() - self.last_wall < 0.25:
            return
        self.last_wall = time.monotonic()
        line = f"t {elapsed:6.1f} s  {what:18s}"
        if meas is not None:
            line += (f"  r_xy {meas.r_xy:6.2f} m  h {-meas.r_z:5.2f} m  zeta err "
                     f"{math.degrees(lg.wrap_angle(meas.psi - meas.alpha_t - self.zeta_des)):6.1f} deg  "
                     f"theta {math.degrees(math.atan2(-meas.r_z, meas.r_xy)):5.1f} deg")
        if periods:
            line += f"  loop {1.0 / max(float(np.mean(periods)), 1e-9) / self.speedup:5.1f} Hz"
        end_ = "\r" if getattr(self.stream, "isatty", lambda: False)() else "\n"
        print(line, end=end_, file=self.stream, flush=True)

    def note(self, text: str) -> None:
        if self.stream is not None:
            print(f"landguide fly: {text}", file=self.stream, flush=True)


class GuidanceLoop:
    """The landing, cycle by cycle (see the module's text)."""

    def __init__(self, options: FlyOptions, link: Link, controller: lg.LandingController, supervisor: Supervisor,
                 record: FlightRecord, status: StatusLine, gcs: GroundStation | None = None) -> None:
        self.o = options
        self.gcs = gcs
        self.link = link
        self.controller = controller
        self.supervisor = supervisor
        self.record = record
        self.status = status
        self.deadline = Deadline(link.clock, options.rate_hz, record)
        self.refusing = False  # the controller refused its setpoint last cycle
        self.sent = False  # the last cycle's setpoint went out

    def run(self, target_name: str) -> FlightResult:
        link, sup = self.link, self.supervisor
        assert link.uav.pos is not None
        t = link.now()
        missing = sup.estimate_missing(t)
        if missing:  # the vehicle's fixes stopped after the wait for them (a link outage): no landing to start
            raise BridgeError(f"no estimate of the vehicle to engage on ({missing})")
        self.controller.engage(link.uav.measurement(t))
        sup.engage(self.controller.start_s, link.uav.pos)
        self.deadline.start(self.controller.start_s)
        link.next_heartbeat_s = self.controller.start_s
        self.record.event(0.0, "engage", f"guidance engaged on {target_name}", state="Approach", reason="Engaged")
        if self.gcs is not None:
            self.gcs.statustext(SEVERITY[lg.TransitionKind.Landing], f"landguide: Approach (Engaged): on {target_name}")
        while True:
            _, late_s = self.deadline.wait()
            link.drain()
            # The cycle's time is read after its messages, never before: a report stamped after the cycle's time (the
            # bridge held up between waking and draining) would have its age clamped to 0 and look like a jump.
            t = link.now()
            link.keep_heartbeat(t)
            verdict = sup.check(t)
            if verdict.action is Action.WAIT:
                continue
            if verdict.action is not Action.CONTINUE:
                return sup.conclude(verdict)
            out = self.controller.step(link.uav.measurement(t))
            self.note_events(out)
            if self.gcs is not None:
                self.gcs.values(t, int(1000 * sup.elapsed(t)), out, link.uav.vel)
            verdict = self.act(out, t)
            if verdict.action is not Action.CONTINUE:
                return sup.conclude(verdict)
            self.record_cycle(out, late_s)
            self.status.show(sup.elapsed(t), out.state.name if out.state != lg.LandingState.Approach else
                             f"phase {out.command.phase} stage {out.command.stage}", out.measured,
                             self.record.timing.periods_s[-60:])

    def act(self, out: lg.LandingOutput, t: float) -> Verdict:
        """What the controller's output asks of the autopilot: a setpoint, LAND, the disarm on contact, or braking and
        handing back when it has given up."""
        sup = self.supervisor
        state = out.state
        if state == lg.LandingState.Finish and self.o.finish_mode == "land" and out.transitioned:
            sup.summary = self.controller.summary.as_dict()
            sup.begin_land(t)
            return CONTINUE
        if state == lg.LandingState.Finish:
            sup.summary = self.controller.summary.as_dict()
        if state == lg.LandingState.Done:
            # Contact: the autopilot's own landing detector would take seconds while the deck moves; disarm now.
            self.link.disarm(force=True)
            sup.in_control = False
            self.record.event(out.elapsed_s, "disarm", "contact with the deck: disarmed")
            return end("touchdown: disarmed on the deck", landed=True, summary=True)
        if state == lg.LandingState.Aborted:
            return hand_back(out.text, brake=True)
        kind = out.kind
        if kind == lg.SetpointKind.Velocity:
            sent = sup.send(None, out.vel_ned, out.acc_ned)
        elif kind == lg.SetpointKind.PositionVelocity:
            sent = sup.send(out.pos_ned, out.vel_ned, out.acc_ned)
        elif kind == lg.SetpointKind.Brake:
            sent = sup.hold(out.pos_ned)
        else:
            sent = False
        if sent:
            self.record.timing.telemetry_to_setpoint_s.append(time.monotonic() - self.link.uav.wall_s)
        elif kind != lg.SetpointKind.Brake:
            # The bridge's own wall refused what the controller offered (not in control, the fence): brake, hand back.
            return hand_back(sup.last_refusal, brake=True)
        self.sent = sent
        return CONTINUE

    def note_events(self, out: lg.LandingOutput) -> None:
        """The controller's transitions and events into the record, each with its reason."""
        elapsed = out.elapsed_s
        for tr in out.transitions:
            self.record.event(elapsed, event_kind(tr.reason), tr.text, state=tr.state.name, reason=tr.reason.name)
            if self.gcs is not None:
                self.gcs.transition(tr)
        if out.events & int(lg.LandingEvent.Reseeded):
            self.record.event(elapsed, "reseed", f"reference more than {self.o.landing.reseed_m:g} m from the "
                                                 "measured position: re-seeded")
        if out.events & int(lg.LandingEvent.FinalHold):
            self.hold_event(elapsed, out.line)
        refused = bool(out.events & int(lg.LandingEvent.Refused))
        if refused and not self.refusing:
            what = out.command.status.name if out.refusal == lg.Refusal.Law else f"setpoint refused: " \
                                                                                  f"{out.refusal.name}"
            self.record.event(elapsed, "refused", f"{what}: braking")
        self.refusing = refused

    def hold_event(self, elapsed: float, line: lg.LineSetpoint) -> None:
        """The final approach's hold gate (landing.final_approach.hold_*), recorded when it changes."""
        held_s = self.controller.final_approach.hold.held_s
        text = {lg.HoldEvent.Holding: f"{100 * line.across_m:.1f} cm across the line {line.to_box_m:.2f} m before "
                                      "the box: holding",
                lg.HoldEvent.OnLineAgain: f"on the line ({100 * line.across_m:.1f} cm across it): closing again",
                lg.HoldEvent.HeldTooLong: f"held {held_s:.1f} s, the most allowed: closing again",
                lg.HoldEvent.InsideHoldMin: f"{line.to_box_m:.2f} m before the box, inside hold_min_m: closing "
                                            "again"}.get(line.hold)
        if text is not None:
            self.record.event(elapsed, "final_hold", text)

    def relative_columns(self, deck: lg.TargetEstimate) -> list[float]:
        """The relative fixes' columns of cycles.csv (record.CYCLE_COLUMNS' last five)."""
        self.supervisor.last_deck = deck
        refused = sum(sum(source.refused.values()) for source in self.supervisor.relative)
        age = deck.relative_age_s
        return [self.controller.estimator.relative_used, refused, deck.bias_north_m, deck.bias_east_m,
                age if math.isfinite(age) else math.nan]

    def record_cycle(self, out: lg.LandingOutput, late_s: float) -> None:
        """One row of cycles.csv."""
        uav = self.link.uav
        assert uav.pos is not None
        cmd, kin, meas, deck, line = out.command, out.command.kinematics, out.measured, out.deck, out.line
        state = out.law_state
        nan3 = [math.nan] * 3
        timing = self.record.timing
        row = [out.elapsed_s, self.link.mode, int(out.state), *uav.pos, *uav.vel, *out.reference_pos_ned,
               deck.north_m, deck.east_m, out.target_age_s, *[getattr(state, n) for n in lg.STATE_FIELDS],
               kin.r_xy_dot, kin.r_z_dot, kin.psi_dot, kin.theta, kin.r, meas.r_xy, meas.r_z, meas.psi,
               *cmd.u, *cmd.u_raw, *cmd.sliding,
               cmd.gains.k_a, cmd.gains.k_b, cmd.gains.k_c, cmd.gains.k_1, cmd.gains.k_2, cmd.gains.k_3,
               cmd.phase, cmd.stage, int(cmd.status), int(cmd.flags), *out.vel_ned, *out.acc_ned, int(self.sent),
               timing.periods_s[-1] if timing.periods_s else math.nan, max(late_s, 0.0),
               time.monotonic() - uav.wall_s,
               *(line.err_deck if out.has_line else nan3), *(line.integral_deck if out.has_line else nan3),
               *self.relative_columns(deck)]
        assert len(row) == len(CYCLE_COLUMNS)
        self.record.cycle(row)


__all__ = ["Deadline", "GuidanceLoop", "StatusLine", "enter_realtime", "event_kind", "leave_realtime"]
