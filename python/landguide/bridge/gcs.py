"""What a ground station on the link sees of the landing: STATUSTEXT at each transition (its state and reason) and
the key figures as NAMED_VALUE_FLOAT, with the bridge's own sysid/compid.

The bridge sends them on the autopilot's link; ArduPilot forwards a message without a target (STATUSTEXT,
NAMED_VALUE_FLOAT) from a component to every other link it has learnt a route on (GCS_MAVLink/MAVLink_routing.cpp,
MAVLink_routing::forward: broadcast_system), and logs both (GCS_Common.cpp: handle_statustext, handle_named_value
as NVAL), so QGroundControl or Mission Planner on the autopilot's telemetry shows them. A text longer than 50
characters goes in MAVLink2 chunks: one id, chunk_seq from 0, the last chunk shorter than 50 (its NUL ends it).
"""

from __future__ import annotations

import math
import os
from typing import Any

os.environ.setdefault("MAVLINK20", "1")
from pymavlink import mavutil  # noqa: E402

import landguide as lg  # noqa: E402

ML = mavutil.mavlink
TEXT_LEN = 50  # STATUSTEXT's text field
NAME_LEN = 10  # NAMED_VALUE_FLOAT's name field

# The severities: the landing's own steps NOTICE; a go-around, a hold, a retry WARNING; an abort CRITICAL.
SEVERITY = {lg.TransitionKind.Landing: ML.MAV_SEVERITY_NOTICE, lg.TransitionKind.Abort: ML.MAV_SEVERITY_CRITICAL}

# NAMED_VALUE_FLOAT names (at most 10 characters) and what they carry
VALUES = {"lg_rxy": "the horizontal range to the deck, m", "lg_h": "the height above the deck, m",
          "lg_vrel": "the speed relative to the deck, m/s", "lg_zetaerr": "the approach azimuth's error, deg",
          "lg_theterr": "the approach elevation's error, deg", "lg_state": "the landing's state (LandingState)",
          "lg_biasN": "the estimated deck-minus-UAV receiver bias, north, m", "lg_biasE": "... east, m"}


def chunks(text: str) -> list[str]:
    """The text in STATUSTEXT chunks of at most 50 characters; when it needs several, the last is shorter than 50
    (an empty one after a text of a multiple of 50), since a GCS takes a chunk without NUL to be continued."""
    data = text.encode("utf-8", "replace")
    if len(data) <= TEXT_LEN:
        return [data.decode("utf-8", "ignore")]
    parts = [data[i:i + TEXT_LEN] for i in range(0, len(data), TEXT_LEN)]
    if len(parts[-1]) == TEXT_LEN:
        parts.append(b"")
    return [p.decode("utf-8", "ignore") for p in parts]


class GroundStation:
    """The bridge's messages to a ground station on the link (see the module's text)."""

    def __init__(self, connection: Any, text: bool = True, values_hz: float = 4.0, zeta_des: float = 0.0,
                 theta_des: float = 0.0) -> None:
        self.connection = connection
        self.text = text
        self.period_s = 1.0 / values_hz if values_hz > 0 else math.inf
        self.zeta_des, self.theta_des = zeta_des, theta_des
        self.next_values_s = -math.inf
        self.next_id = 1  # the chunked texts' id (0 is a single chunk's)
        self.texts_sent = 0
        self.values_sent = 0

    def statustext(self, severity: int, text: str) -> None:
        if not self.text:
            return
        parts = chunks(text)
        text_id = 0
        if len(parts) > 1:
            text_id, self.next_id = self.next_id, self.next_id % 65535 + 1
        for seq, part in enumerate(parts):
            self.connection.mav.statustext_send(severity, part.encode("utf-8"), text_id, seq)
        self.texts_sent += 1

    def transition(self, tr: Any) -> None:
        """One of the controller's transitions: 'landguide: STATE (REASON): text'."""
        kind = lg.transition_rule(tr.reason).kind
        severity = SEVERITY.get(kind, ML.MAV_SEVERITY_WARNING)
        self.statustext(severity, f"landguide: {tr.state.name} ({tr.reason.name}): {tr.text}")

    def values(self, t_s: float, boot_ms: int, out: Any, uav_vel_ned: Any) -> None:
        """The key figures, every period_s of the bridge's clock."""
        if t_s < self.next_values_s:
            return
        self.next_values_s = max(self.next_values_s + self.period_s, t_s)
        meas, deck = out.measured, out.deck
        figures = {"lg_rxy": meas.r_xy, "lg_h": -meas.r_z, "lg_state": float(int(out.state))}
        rel = (uav_vel_ned[0] - deck.v_t * math.cos(deck.alpha_t), uav_vel_ned[1] - deck.v_t * math.sin(deck.alpha_t),
               uav_vel_ned[2])
        figures["lg_vrel"] = math.sqrt(sum(v * v for v in rel))
        figures["lg_zetaerr"] = math.degrees(lg.wrap_angle(meas.psi - meas.alpha_t - self.zeta_des))
        figures["lg_theterr"] = math.degrees(math.atan2(-meas.r_z, meas.r_xy) - self.theta_des)
        if math.isfinite(deck.relative_age_s):  # with relative fixes: the estimated bias between the receivers
            figures["lg_biasN"], figures["lg_biasE"] = deck.bias_north_m, deck.bias_east_m
        for name, value in figures.items():
            if math.isfinite(value):
                self.connection.mav.named_value_float_send(boot_ms & 0xFFFFFFFF, name.encode(), float(value))
        self.values_sent += 1


__all__ = ["GroundStation", "VALUES", "chunks"]
