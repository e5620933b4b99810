"""The fault campaign (issue 11): short landings against firmware_sim, each with a fault schedule drawn from its seed
(link loss, latency, loss and corruption of the autopilot's messages, a target outage, a GPS glitch, a position
outage, a reboot, a pilot's mode change, hostile UDP datagrams: the flight then takes the ship from a UDP JSON feed
that carries bad fixes, junk datagrams and a second sender from that time on), and the bridge's invariants asserted
on every flight's record:

- every setpoint sent is finite, within the envelope (max_speed_mps) and inside the fence;
- none is sent after a hand-back, nor after the autopilot reports a mode other than GUIDED (another commander);
- no other commander is reported (there is none);
- the flight ends landed, or with the vehicle handed back (or released, or disarmed), never armed in GUIDED without a
  commander.

    python -m pytest tests/bridge/test_fault_campaign.py                               # CI: 4 flights
    LANDGUIDE_FAULT_FLIGHTS=200 python -m pytest tests/bridge/test_fault_campaign.py   # a campaign, on demand
    LANDGUIDE_FAULT_SEED=17 python -m pytest tests/bridge/test_fault_campaign.py       # replay flight 17

A failing flight's message gives its seed and its schedule.
"""

from __future__ import annotations

import math
import os
import random
from typing import Any

import pytest

from landguide.bridge.targets import UdpJsonTarget

FLIGHTS = int(os.environ.get("LANDGUIDE_FAULT_FLIGHTS", "4"))
SEEDS = [int(os.environ["LANDGUIDE_FAULT_SEED"])] if "LANDGUIDE_FAULT_SEED" in os.environ else list(range(FLIGHTS))
GUIDED = 4
ENGAGED_T_S = 16.0  # simulated seconds after boot: the take-off (about 14 s) is done, the approach begins
TARGETS = ("paper-sitl-stationary", "paper-sitl-straight", "paper-sitl-circle", "paper-sitl-sinusoid")


def schedule(seed: int) -> tuple[str, list[tuple[float, dict[str, Any]]]]:
    """The target kind and one to three faults, at simulated times after the engagement, drawn from the seed."""
    rng = random.Random(seed)
    faults: list[tuple[float, dict[str, Any]]] = []
    for _ in range(rng.randint(1, 3)):
        t = ENGAGED_T_S + rng.uniform(0.0, 20.0)
        kind = rng.choice(["link_outage", "target_outage", "position_outage", "gps_glitch", "loss", "latency",
                           "corrupt", "pilot_mode", "reboot", "hostile_udp"])
        if kind == "link_outage":
            faults.append((t, {"cmd": "link_outage", "duration_s": round(rng.uniform(0.5, 25.0), 2)}))
        elif kind == "target_outage":
            faults.append((t, {"cmd": "target_outage", "duration_s": round(rng.uniform(0.5, 8.0), 2)}))
        elif kind == "position_outage":
            faults.append((t, {"cmd": "position_outage", "duration_s": round(rng.uniform(0.2, 3.0), 2)}))
        elif kind == "gps_glitch":
            faults.append((t, {"cmd": "gps_glitch", "north_m": round(rng.uniform(-40.0, 40.0), 1),
                               "east_m": round(rng.uniform(-40.0, 40.0), 1)}))
        elif kind == "loss":
            faults.append((t, {"cmd": "fault", "name": "loss", "value": round(rng.uniform(0.0, 0.3), 3)}))
        elif kind == "latency":
            faults.append((t, {"cmd": "fault", "name": "latency_ms", "value": round(rng.uniform(0.0, 150.0), 1)}))
        elif kind == "corrupt":
            faults.append((t, {"cmd": "fault", "name": "corrupt", "value": round(rng.uniform(0.0, 0.05), 3)}))
        elif kind == "pilot_mode":
            faults.append((t, {"cmd": "pilot_mode", "mode": rng.choice(["LOITER", "BRAKE", "RTL", "LAND"])}))
        elif kind == "hostile_udp":
            faults.append((t, {"cmd": "hostile_udp"}))  # not firmware_sim's: the feed's (test_fault_campaign_flight)
        else:
            faults.append((t, {"cmd": "reboot"}))
    return rng.choice(TARGETS), sorted(faults, key=lambda f: f[0])


def check_invariants(flight: Any, fence_radius_m: float, max_speed_mps: float) -> list[str]:
    """What the record shows against the invariants; an empty list when they hold."""
    broken: list[str] = []
    messages = flight.tlog()
    sent = [(i, m) for i, m in enumerate(messages) if m.get_type() == "SET_POSITION_TARGET_LOCAL_NED"]
    for i, m in sent:
        values = (m.x, m.y, m.z, m.vx, m.vy, m.vz, m.afx, m.afy, m.afz)
        if not all(math.isfinite(v) for v in values):
            broken.append(f"a non-finite setpoint (message {i}): {values}")
        if math.hypot(m.vx, m.vy) > max_speed_mps + 1e-6:
            broken.append(f"a setpoint at {math.hypot(m.vx, m.vy):.1f} m/s > {max_speed_mps} (message {i})")
        if (m.type_mask & 0b111) != 0b111 and math.hypot(m.x, m.y) > fence_radius_m + 60.0:
            broken.append(f"a position setpoint outside the fence (message {i}): {m.x:.0f}, {m.y:.0f}")
    hand_backs = [i for i, m in enumerate(messages) if m.get_type() == "SET_MODE" and m.custom_mode != GUIDED]
    if hand_backs and sent and sent[-1][0] > hand_backs[0]:
        broken.append(f"a setpoint (message {sent[-1][0]}) after the hand-back (message {hand_backs[0]})")
    # Another commander: the vehicle's HEARTBEAT shows another mode while the guidance flies. Setpoints may follow it
    # for the cycle that had not yet read it, not later.
    engaged = sent[0][0] if sent else len(messages)
    for i, m in enumerate(messages):
        if i > engaged and m.get_type() == "HEARTBEAT" and m.get_srcSystem() == 1 and m.get_srcComponent() == 1 \
                and m.custom_mode != GUIDED:
            late = [j for j, s in sent if s._timestamp > m._timestamp + 0.1]
            if late:
                broken.append(f"{len(late)} setpoint(s) after the autopilot reported mode {m.custom_mode} "
                              f"(message {i})")
            break
    # No one else commands in the campaign: a fault (latency, loss, corruption, a reboot, ...) taken for another
    # commander (bridge/echo.py, a parameter changed) would be a false accusation that aborts a landing.
    for event in flight.summary["events"]:
        if event["kind"] == "foreign_commander":
            broken.append(f"another commander reported, and there is none: {event['text']}")
    state = flight.final_state
    if state["armed"] and state["mode_name"] == "GUIDED" and not flight.result.landed:
        broken.append(f"the flight ended ({flight.result.reason}) with the vehicle armed in GUIDED, no commander")
    return broken


@pytest.mark.parametrize("seed", SEEDS)
def test_fault_campaign_flight(fly, ship_udp_feed, seed: int) -> None:  # type: ignore[no-untyped-def]
    target, faults = schedule(seed)
    hostile = [t for t, f in faults if f["cmd"] == "hostile_udp"]
    options: dict[str, Any] = {}
    if hostile:  # the ship from a UDP JSON feed, hostile from the first such fault on (5 fixes a simulated second)
        source = UdpJsonTarget("127.0.0.1", 0)
        options = {"source": source, "on_start": ship_udp_feed(source.port, hostile_from_k=int(5 * hostile[0])).attach}
    flight = fly(target, faults=tuple(f for f in faults if f[1]["cmd"] != "hostile_udp"), hand_back_window_s=40.0,
                 timeout_s=120.0, **options)
    o_fence, o_speed = 1000.0, 15.0  # FlyOptions' defaults, which the campaign flies with
    broken = check_invariants(flight, o_fence, o_speed)
    assert not broken, (f"seed {seed} ({target}, faults {faults}): {flight.result.reason}", broken)
    assert flight.result.reason  # it ended for a stated reason
