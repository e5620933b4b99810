"""The bridge's failsafes, in one ordered list, each returning one Verdict; the one path that hands the vehicle back
and the one path that ends a flight.

Checked each cycle before the controller runs, in this order (the first that does not say "continue" decides):
1. LAND flying (--finish land): the bridge commands nothing and waits for the disarm;
2. the mode and the arming: a mode changed by anyone else, a disarm, or an autopilot that restarted releases control
   at once and for good;
3. another commander (a watched parameter changed by another system, setpoints not the bridge's): hand back;
4. the link and the UAV's telemetry: stale, the setpoints stop (the autopilot's GUID_TIMEOUT stops the vehicle); back
   within reconnect_timeout_s, the landing resumes; not, the guidance ends, and the vehicle is handed back if the
   link returns within hand_back_window_s;
5. the time limit: hand back;
6. the geofence: brake and hand back.
The controller's own supervisors (a position jump in the telemetry, stale fixes, the runaways, the setpoint
envelope) end in its Aborted state, which the loop turns into a Verdict too (brake and hand back); Ctrl-C and a flight that cannot start are the Bridge's (fly.py), through the same
hand-back and end.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass
from typing import Any, Callable

import numpy as np

import landguide as lg
from landguide.bridge.link import Link
from landguide.bridge.options import FlyOptions
from landguide.bridge.record import FlightRecord
from landguide.bridge.targets import TargetSource

LAND_CONFIRM_S = 3.0  # --finish land: how long the HEARTBEAT may take to show LAND (SET_MODE re-sent each second)
LAND_TIMEOUT_S = 120.0  # --finish land: the touchdown within this
HAND_BACK_CONFIRM_S = 3.0  # SET_MODE re-sent each second until the HEARTBEAT shows the mode, this long at most


class Action(enum.Enum):
    CONTINUE = "continue"  # fly this cycle
    WAIT = "wait"          # send nothing this cycle (the link is stale; LAND is flying)
    HAND_BACK = "hand back"  # (brake, then) hand the vehicle back; the flight ends
    END = "end"            # the flight ends with nothing to hand back (landed, released, the link gone)


@dataclass(frozen=True)
class Verdict:
    """What a check says: its action and, when the flight ends, why (the flight's reason)."""

    action: Action
    reason: str = ""
    landed: bool = False
    brake: bool = False     # HAND_BACK: a hold at the UAV's position first
    joiner: str = ": "      # HAND_BACK: between the reason and what the hand-back did
    summary: bool = False   # END: with the touchdown summary


CONTINUE = Verdict(Action.CONTINUE)
WAIT = Verdict(Action.WAIT)


def hand_back(reason: str, brake: bool = False, joiner: str = ": ") -> Verdict:
    return Verdict(Action.HAND_BACK, reason, brake=brake, joiner=joiner)


def end(reason: str, landed: bool = False, summary: bool = False) -> Verdict:
    return Verdict(Action.END, reason, landed=landed, summary=summary)


@dataclass
class FlightResult:
    landed: bool
    reason: str
    time_s: float
    summary: dict[str, Any]


class Supervisor:
    """Who has the vehicle (in_control: the guidance; took_vehicle: the bridge's take-off), the failsafes (check), the
    bridge's own wall for setpoints (send: control and the fence; the envelope is the controller's), the hand-back
    and the end."""

    def __init__(self, options: FlyOptions, link: Link, controller: lg.LandingController, record: FlightRecord,
                 target: TargetSource, note: Callable[[str], None]) -> None:
        self.o = options
        self.link = link
        self.controller = controller
        self.record = record
        self.target = target
        self.relative: list[Any] = []  # the relative sources (bridge/relative.py), set by the Bridge
        self.last_deck: Any = None  # the deck's estimate of the last cycle (its bias, with relative fixes)
        self.note = note
        self.in_control = False
        self.took_vehicle = False  # armed by the bridge's take-off, and not yet handed back or disarmed
        self.start_s = 0.0  # when the guidance engaged (the record's and the summary's times start there)
        self.summary: dict[str, Any] = {}  # the touchdown's, from the box on
        self.fence_centre = np.zeros(2)
        self.lost_since: float | None = None  # the link or the telemetry stale since
        self.land_since_s: float | None = None  # --finish land: when LAND was asked for
        self.land_sent_s = math.nan  # when SET_MODE LAND was last sent
        self.land_shown = False  # the HEARTBEAT has shown LAND
        self.echo_missing_noted = False
        self.not_sent = 0
        self.last_refusal = ""
        self.restarts_at_engage = 0
        self.checks: tuple[Callable[[float], Verdict], ...] = (
            self.land_flying, self.mode_and_arming, self.another_commander, self.link_and_telemetry,
            self.time_limit, self.fence)

    def elapsed(self, t: float | None = None) -> float:
        """Seconds since the guidance engaged (0 before)."""
        return (self.link.now() if t is None else t) - self.start_s if self.start_s else 0.0

    # ---- the guidance ----------------------------------------------------------------------------------------------
    def engage(self, t: float, pos_ned: np.ndarray) -> None:
        """The guidance holds the vehicle from here (only what happens under it counts)."""
        self.fence_centre = pos_ned[:2].copy()
        self.in_control, self.took_vehicle = True, False
        self.link.keepalive = None  # the take-off's stream: the guidance's setpoints from here
        self.restarts_at_engage = self.link.restarts
        self.lost_since = self.land_since_s = None
        self.land_shown = self.echo_missing_noted = False
        self.start_s = t

    def check(self, t: float) -> Verdict:
        """The failsafes in order: the first verdict that is not CONTINUE."""
        for check in self.checks:
            verdict = check(t)
            if verdict.action is not Action.CONTINUE:
                return verdict
        return CONTINUE

    def land_flying(self, t: float) -> Verdict:
        """--finish land: LAND is our own mode change; wait for the autopilot's touchdown and disarm."""
        if self.land_since_s is None:
            return CONTINUE
        link, land = self.link, self.link.dialect.land
        if not link.armed:
            return end("touchdown in LAND mode: disarmed", landed=True, summary=True)
        if link.guided and not self.land_shown:
            # The HEARTBEAT (1 Hz) has not shown LAND yet: the mode change is ours, still on its way.
            if t - self.land_since_s > LAND_CONFIRM_S:
                self.in_control = True  # GUIDED still: ours to hand back
                return hand_back(f"LAND not shown on the HEARTBEAT within {LAND_CONFIRM_S:g} s")
            if t - self.land_sent_s >= 1.0:
                link.set_mode(land)
                self.land_sent_s = t
            return WAIT
        if not link.in_mode(land):
            return end(f"LAND left for {link.mode_name} by another system")
        self.land_shown = True
        if t - self.land_since_s > LAND_TIMEOUT_S:
            return end(f"LAND did not touch down within {LAND_TIMEOUT_S:g} s")
        return WAIT

    def begin_land(self, t: float) -> None:
        """--finish land at the box: LAND asked for, and control with it."""
        self.link.set_mode(self.link.dialect.land)
        self.in_control = False
        self.land_since_s = self.land_sent_s = t

    def mode_and_arming(self, t: float) -> Verdict:
        """Anyone else's mode change, or a disarm, ends our control for good."""
        link = self.link
        finishing = self.controller.state == lg.LandingState.Finish
        if link.restarts > self.restarts_at_engage:  # a rebooted autopilot: nothing of the flight is left to fly
            self.in_control = False
            state = f"{link.mode_name}{'' if link.armed else ', disarmed'}"
            self.record.event(self.elapsed(t), "release", f"the autopilot restarted ({state})")
            return end(f"control released: the autopilot restarted (it reports {state})")
        if not link.guided:
            self.in_control = False
            if finishing and not link.armed:
                return end("touchdown: disarmed on the deck", landed=True, summary=True)
            state = f"{link.mode_name}{'' if link.armed else ' (disarmed)'}"
            self.record.event(self.elapsed(t), "release", f"mode changed to {state} by another system")
            return end(f"control released: mode changed to {state}")
        if not link.armed:
            self.in_control = False
            return end("disarmed" + (" on the deck" if finishing else ""), landed=finishing, summary=finishing)
        return CONTINUE

    def another_commander(self, t: float) -> Verdict:
        """Another commander on this autopilot (a parameter it set, or setpoints not ours): two would fight."""
        elapsed = self.elapsed(t)
        link = self.link
        foreign = link.foreign_param or link.echo.foreign
        if foreign:
            self.record.event(elapsed, "foreign_commander", foreign)
            return hand_back(f"{foreign} while the bridge flew (another commander?)" if link.foreign_param else foreign)
        if not link.echo.reports and elapsed > 3.0 and not self.echo_missing_noted:
            self.note("no POSITION_TARGET_LOCAL_NED from the autopilot: another component's setpoints cannot be seen"
                      if link.dialect.setpoint_echo else f"{link.dialect.name} reports its position controller's "
                      "input, not the setpoint in force: another component's setpoints cannot be seen")
            self.echo_missing_noted = True
        return CONTINUE

    def link_and_telemetry(self, t: float) -> Verdict:
        """The link or the UAV's telemetry stale: no setpoints (the autopilot's GUID_TIMEOUT stops the vehicle); after
        reconnect_timeout_s the guidance is over, and the vehicle is handed back if the link returns. Back in time: a
        new engagement from where the vehicle is."""
        o, link = self.o, self.link
        why = link.stale(t, o.link_lost_s, o.stale_uav_s)
        if not why and self.lost_since is not None:  # back: the landing resumes once the vehicle's estimate is too
            missing = self.estimate_missing(t)
            why = f"UAV telemetry back, no estimate of the vehicle yet ({missing})" if missing else ""
        if not why:
            if self.lost_since is not None:
                self.controller.resume(link.uav.measurement(t))
                self.record.event(self.elapsed(t), "resume", f"UAV telemetry back after {t - self.lost_since:.2f} s",
                                  state="Approach", reason="Resumed")
                self.lost_since = None
            return CONTINUE
        if self.lost_since is None:
            self.lost_since = t
            self.record.event(self.elapsed(t), "stale_uav", f"{why}: setpoints stopped")
        if t - self.lost_since <= o.reconnect_timeout_s:
            return WAIT
        lost = f"link lost for {o.reconnect_timeout_s:g} s"
        self.record.event(self.elapsed(t), "link_lost", f"no link for {o.reconnect_timeout_s:g} s: guidance ended; "
                                                        f"handing back if the link returns within "
                                                        f"{o.hand_back_window_s:g} s")
        heard = link.heartbeat_time
        if link.wait_until(lambda: link.heartbeat_time > heard, o.hand_back_window_s):
            if link.guided and link.armed:
                return hand_back(f"{lost}: guidance ended; the link came back", joiner=", ")
            self.in_control = False
            return end(f"{lost}: guidance ended; the link came back with the vehicle in {link.mode_name}"
                       f"{'' if link.armed else ' (disarmed)'}: nothing to hand back")
        self.in_control = False
        return end(f"{lost}: setpoints stopped, the autopilot's GUID_TIMEOUT brakes the vehicle; the link did not come "
                   f"back within {o.hand_back_window_s:g} s to hand it back")

    def estimate_missing(self, t: float) -> str:
        """Why the controller has no estimate of the vehicle at t ('' when it has one): an engagement or a resumption
        needs it (after an outage past the estimator's max_prediction_s, until the vehicle's next fix)."""
        try:
            self.controller.estimator.at(t)
        except RuntimeError as err:
            return str(err)
        return ""

    def time_limit(self, t: float) -> Verdict:
        if t - self.start_s > self.o.timeout_s:
            return hand_back(f"time limit {self.o.timeout_s:g} s")
        return CONTINUE

    def fence(self, t: float) -> Verdict:
        pos = self.link.uav.pos
        return hand_back("geofence", brake=True) if pos is not None and not self.inside_fence(pos) else CONTINUE

    def inside_fence(self, pos_ned: np.ndarray) -> bool:
        return (math.hypot(pos_ned[0] - self.fence_centre[0], pos_ned[1] - self.fence_centre[1])
                <= self.o.fence_radius_m and -pos_ned[2] <= self.o.fence_alt_max_m)

    # ---- setpoints: the bridge's own wall (the envelope is the controller's: LandingController's offer) ----------
    def refusal(self, pos_ned: np.ndarray | None) -> str:
        """Why a setpoint may not be sent ('' when it may): not in control, a non-finite position, or one outside the
        fence."""
        if not self.in_control:
            return "not in control"
        if pos_ned is not None and not np.all(np.isfinite(pos_ned)):
            return "non-finite position"
        if pos_ned is not None and not self.inside_fence(pos_ned):
            return "position outside the geofence"
        return ""

    def send(self, pos_ned: np.ndarray | None, vel_ned: np.ndarray, accel_ned: np.ndarray) -> bool:
        """One setpoint (velocity + acceleration, or with a position), unless refused (False: not sent)."""
        why = self.refusal(pos_ned)
        if why:
            self.not_sent += 1
            self.last_refusal = why
            return False
        if pos_ned is None:
            self.link.send_velocity(vel_ned, accel_ned)
        else:
            self.link.send_position(pos_ned, vel_ned, accel_ned)
        return True

    def hold(self, pos_ned: np.ndarray) -> bool:
        """Brake and hold a position (zero velocity and acceleration)."""
        return self.send(pos_ned, np.zeros(3), np.zeros(3))

    # ---- the one hand-back, the one end ---------------------------------------------------------------------------
    def give_back(self, verdict: Verdict) -> str:
        """The hand-back: a brake first when asked (a hold where the UAV is), then hand_back mode whenever the bridge
        has the vehicle (its take-off or the guidance): SET_MODE, sent again each second until the HEARTBEAT shows it
        or HAND_BACK_CONFIRM_S pass. Returns the flight's reason: the verdict's and what the hand-back did, in words
        that tell the truth (confirmed or not)."""
        self.link.keepalive = None  # a take-off's stream ends with it
        braked = ""
        if verdict.brake and self.link.uav.pos is not None:
            self.hold(self.link.uav.pos)
            braked = "braked and "
        mode = self.hand_back_mode
        if not (self.in_control or self.took_vehicle):
            confirmed = True
        else:
            confirmed = self.link.ensure_mode(mode, HAND_BACK_CONFIRM_S)
            if not confirmed and self.link.now() - self.link.heartbeat_time > HAND_BACK_CONFIRM_S:
                confirmed = self.hand_back_when_the_link_returns(mode)
            self.record.event(self.elapsed(), "hand_back", f"{verdict.reason}: {self.handed_back(confirmed)}")
            self.in_control = self.took_vehicle = False
        return f"{verdict.reason}{verdict.joiner}{braked}{self.handed_back(confirmed)}"

    def hand_back_when_the_link_returns(self, mode: str) -> bool:
        """The hand-back could not reach the vehicle (no HEARTBEAT while it was tried): left so, the vehicle would stay
        in GUIDED with nobody commanding it; so it is tried again whenever the link returns within
        hand_back_window_s, and nothing else is sent meanwhile."""
        link, window_s = self.link, self.o.hand_back_window_s
        self.note(f"hand-back to {mode} not confirmed: no HEARTBEAT; trying again when the link returns (for up to "
                  f"{window_s:g} s)")
        deadline = link.now() + window_s
        while link.now() < deadline:
            heard = link.heartbeat_time
            if not link.wait_until(lambda: link.heartbeat_time > heard, deadline - link.now()):
                return False
            if link.in_mode(mode):
                return True  # the first SET_MODE got through; its HEARTBEAT came late
            if not (link.guided and link.armed):
                return False  # someone else has it now (or it is down): the reason says what it reports
            if link.ensure_mode(mode, HAND_BACK_CONFIRM_S):
                return True
        return False

    @property
    def hand_back_mode(self) -> str:
        """--hand-back as the autopilot's mode."""
        return self.link.dialect.hand_back_mode(self.o.hand_back)

    def handed_back(self, confirmed: bool) -> str:
        if confirmed:
            return f"handed back in {self.hand_back_mode}"
        return (f"hand-back to {self.hand_back_mode} NOT confirmed (the vehicle reports "
                f"{self.link.mode_name}{'' if self.link.armed else ', disarmed'})")

    def conclude(self, verdict: Verdict) -> FlightResult:
        """The flight's end on a verdict: handed back when it says so; nothing is commanded after."""
        if verdict.action is Action.HAND_BACK:
            return self._result(False, self.give_back(verdict), {})
        self.in_control = False
        self.link.keepalive = None
        return self._result(verdict.landed, verdict.reason, self.summary if verdict.summary else {})

    def relative_summary(self) -> dict[str, Any]:
        """The relative sources' counts (fixes made, refused by reason) and the estimator's relative fixes used and
        its bias at the end."""
        estimator = self.controller.estimator
        out: dict[str, Any] = {"sources": [source.stats() for source in self.relative]}
        out["used"] = estimator.relative_used
        if self.last_deck is not None:
            out.update(bias_north_m=self.last_deck.bias_north_m, bias_east_m=self.last_deck.bias_east_m)
        out["refused"] = sum(sum(source.refused.values()) for source in self.relative)
        return out

    def _result(self, landed: bool, reason: str, summary: dict[str, Any]) -> FlightResult:
        """The flight's result: its reason and the summary the record writes."""
        elapsed = self.elapsed()
        estimator = self.controller.estimator
        link = self.link
        out = {"scenario": self.record.name, "landed": landed, "reason": reason, "time_s": elapsed,
               **summary, "steps": len(self.record.rows), "go_arounds": self.controller.go_arounds,
               "reseeds": self.controller.reseeds, "setpoints_not_sent": self.not_sent,
               "target_source": self.target.name, "target_rejected": self.target.rejected + estimator.rejected,
               "target_last_error": self.target.last_error, "target_gated": estimator.gated,
               "target_estimator_resets": estimator.resets,
               "target_estimator_divergence_restarts": estimator.divergence_restarts,
               "target_foreign_senders": sorted(getattr(self.target, "foreign_senders", ())),
               "setpoint_echo": link.echo.stats(),
               "relative": self.relative_summary(),
               "autopilot_texts": link.texts[-20:]}
        return FlightResult(landed=landed, reason=reason, time_s=elapsed, summary=out)


__all__ = ["CONTINUE", "WAIT", "Action", "FlightResult", "Supervisor", "Verdict", "end", "hand_back"]
