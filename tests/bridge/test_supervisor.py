"""The supervisor's failsafes without a link (bridge/supervisor.py): one ordered list, the first verdict that is not
"continue" decides, and each verdict ends in the one hand-back or the one end. The flights that trip each failsafe
on firmware_sim are test_failsafes.py's."""

from __future__ import annotations

from types import SimpleNamespace
from typing import Any

import numpy as np

import landguide as lg
from landguide.bridge.link import ARDUCOPTER, PX4, Telemetry
from landguide.bridge.options import FlyOptions
from landguide.bridge.supervisor import CONTINUE, WAIT, Action, Supervisor


class FakeLink:
    """What the supervisor reads of the link: the mode, the arming, the telemetry, the echo, the parameters."""

    def __init__(self) -> None:
        self.guided, self.armed, self.mode_name = True, True, "GUIDED"
        self.uav = Telemetry(np.array([0.0, 0.0, -10.0]), np.zeros(3), 0.0)
        self.echo = SimpleNamespace(foreign="", reports=1, stats=lambda: {})
        self.foreign_param = ""
        self.stale_why = ""
        self.modes_set: list[str] = []
        self.texts: list[str] = []
        self.t = 100.0
        self.restarts = 0
        self.dialect = ARDUCOPTER
        self.keepalive: Any = None  # a take-off's stream (PX4's OFFBOARD), ended by the engagement and the hand-back

    def now(self) -> float:
        return self.t

    def stale(self, t: float, link_lost_s: float, stale_uav_s: float) -> str:
        return self.stale_why

    def ensure_mode(self, name: str, timeout_s: float) -> bool:
        self.modes_set.append(name)
        self.guided, self.mode_name = False, name
        return True

    def send_position(self, pos: np.ndarray, vel: np.ndarray, acc: np.ndarray) -> None:
        self.modes_set.append("hold")


def supervisor() -> tuple[Supervisor, FakeLink, list[dict[str, Any]]]:
    link = FakeLink()
    events: list[dict[str, Any]] = []
    record = SimpleNamespace(event=lambda t, kind, text, **_: events.append({"kind": kind, "text": text}), rows=[],
                             name="test")
    controller = SimpleNamespace(state=lg.LandingState.Approach, estimator=SimpleNamespace(rejected=0, gated=0,
                                                                                         resets=0,
                                                                                         divergence_restarts=0,
                                                                                         relative_used=0,
                                                                                         at=lambda t: None),
                                 go_arounds=0, reseeds=0, resume=lambda m: None)
    target = SimpleNamespace(name="fake", rejected=0, last_error="")
    sup = Supervisor(FlyOptions(timeout_s=50.0), link, controller, record, target,  # type: ignore[arg-type]
                     note=lambda text: None)
    sup.engage(90.0, link.uav.pos)
    return sup, link, events


def test_the_failsafes_go_in_order_and_the_first_decides() -> None:
    sup, link, _ = supervisor()
    assert sup.check(100.0) == CONTINUE
    link.stale_why = "link lost (no HEARTBEAT)"
    assert sup.check(100.0) == WAIT  # the setpoints stop; the guidance waits for the link
    link.guided, link.mode_name = False, "LOITER"  # a pilot's mode change comes before the stale link: released
    verdict = sup.check(100.0)
    assert verdict.action is Action.END and verdict.reason == "control released: mode changed to LOITER"
    assert not sup.in_control


def test_a_hand_back_brakes_when_asked_and_says_what_it_did() -> None:
    sup, link, events = supervisor()
    verdict = sup.check(141.0)  # past timeout_s since the engagement
    assert verdict.action is Action.HAND_BACK and not verdict.brake
    link.uav = Telemetry(np.array([5000.0, 0.0, -10.0]), np.zeros(3), 0.0)
    assert sup.check(100.0).reason == "geofence"
    result = sup.conclude(sup.check(100.0))
    assert result.reason == "geofence: braked and handed back in LOITER" and not result.landed
    assert link.modes_set == ["LOITER"]  # the brake was refused outside the fence; the hand-back went out
    assert sup.not_sent == 1 and sup.last_refusal == "position outside the geofence"
    assert [e["kind"] for e in events] == ["hand_back"] and not sup.in_control


def test_a_hand_back_on_px4_is_in_its_own_mode() -> None:
    sup, link, events = supervisor()
    link.dialect = PX4
    link.keepalive = lambda: None
    sup.o.hand_back = "BRAKE"
    result = sup.conclude(sup.check(141.0))  # the time limit
    assert result.reason == "time limit 50 s: handed back in AUTO.LOITER", result.reason
    assert link.modes_set == ["AUTO.LOITER"] and link.keepalive is None


def test_telemetry_back_in_time_resumes() -> None:
    sup, link, events = supervisor()
    link.stale_why = "stale UAV telemetry (no LOCAL_POSITION_NED)"
    assert sup.check(100.0) == WAIT and events[-1]["kind"] == "stale_uav"
    link.stale_why = ""
    assert sup.check(101.0) == CONTINUE and events[-1]["kind"] == "resume" and sup.lost_since is None
