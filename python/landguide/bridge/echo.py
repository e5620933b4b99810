"""Whose setpoints is the autopilot flying? Another component streaming GUIDED setpoints would fight the bridge for
the vehicle, and no parameter changes to show it: ArduCopter's POSITION_TARGET_LOCAL_NED does.

ArduCopter reports the GUIDED target in force (GCS_MAVLINK_Copter::send_position_target_local_ned), in NED, with a
type_mask per sub-mode rather than the one sent: VelAccel (0x0C07) velocity and acceleration, PosVelAccel (0x0C00)
all three, Pos and TakeOff (0x0DF8) the position only (zero during a take-off). Between setpoints the targets move on
by themselves (AC_PosControl::input_vel_accel_NE and input_pos_vel_accel_NE take them by reference): the acceleration
stays what was sent, the velocity gains acceleration x time, the position velocity x time. After GUID_TIMEOUT
without a setpoint the velocity and acceleration are zeroed (ModeGuided::velaccel_control_run).

So, once the bridge streams, every report must be one of its recent setpoints moved on for at most the time since it
was sent: the same acceleration (exactly), the velocity within |a| (tau + VEL_SLACK_S) (tau: the time since it was
sent) and the position within |v| tau + |a| tau^2 / 2 of it. A report none of them explains, and that is not the timeout's zero (which needs
GUID_TIMEOUT without a setpoint of ours arriving), is someone else's setpoint.

Before the bridge sends, the reports must be one target moving on by itself: a change no time explains (a new
acceleration, a velocity that jumped, a position target that moved), or a velocity target that outlives
GUID_TIMEOUT, is someone's stream. The bridge's own mode changes and take-off begin the watch again (Copter
re-initialises the target for them).

Limits: an autopilot that does not send POSITION_TARGET_LOCAL_NED (PX4 sends it from its own trajectory) gives
nothing to judge, and the bridge says so; ArduCopter's fence or proximity avoidance (AC_Avoid::adjust_velocity) trims
the velocity target near a fence, which this would take for another commander.
"""

from __future__ import annotations

import collections
import math
from typing import Any

import numpy as np

# ArduCopter's type_mask per GUIDED sub-mode, as it reports it (bits: 0-2 position, 3-5 velocity, 6-8 acceleration
# ignored, 10 yaw, 11 yaw rate)
POS_VEL_ACCEL_ECHO = 0x0C00
VEL_ACCEL_ECHO = 0x0C07
POS_ECHO = 0x0DF8
ACCEL_ECHO = 0x0C3F
VEL_SLACK_S = 0.15      # time beyond tau the velocity may have moved on
VEL_TOL_MPS = 0.02      # float32 and cm/s rounding, with room
POS_TOL_M = 0.05
ACC_TOL_MPS2 = 1e-3     # float32 through Copter's cm/s^2 and back
ARRIVAL_S = 0.25        # a report sent this soon after our first setpoint may still show the target before it
MISMATCHES = 2          # reports none of our setpoints explains, within MISMATCH_WINDOW_S: another commander
MISMATCH_WINDOW_S = 3.0
RING = 1024             # setpoints kept: 17 s at 60 Hz, beyond any window_s


def echo_mask(sent_mask: int) -> int:
    """The type_mask ArduCopter reports for a setpoint sent with sent_mask (its GUIDED sub-mode's)."""
    uses_pos = (sent_mask & 0b111) != 0b111
    uses_vel = (sent_mask & 0b111000) != 0b111000
    uses_acc = (sent_mask & 0b111000000) != 0b111000000
    if uses_pos and uses_vel:
        return POS_VEL_ACCEL_ECHO
    if uses_vel:
        return VEL_ACCEL_ECHO
    if uses_acc:
        return ACCEL_ECHO
    return POS_ECHO


class SetpointEcho:
    """Judges each POSITION_TARGET_LOCAL_NED against the setpoints the bridge sent (see the module's text); foreign
    says why another commander is flying the vehicle ('' while none is seen). Times are the bridge's clock (s). A
    report is judged against the setpoints sent before it was received, tau counted to its reception: that can only
    allow more than the truth (its time_boot_ms on BootClock is too rough to order it against the send of the
    setpoint it shows)."""

    def __init__(self, guid_timeout_s: float, window_s: float = 3.0) -> None:
        self.guid_timeout_s = guid_timeout_s
        self.window_s = max(window_s, guid_timeout_s + 0.5)
        # The setpoints sent within window_s, as float32 made them, in a ring: time, reported mask, pos, vel, acc.
        self._t = np.full(RING, -1e18)  # never sent: older than any window
        self._mask = np.zeros(RING, dtype=np.int64)
        self._pva = np.zeros((RING, 3, 3))
        self._next = 0
        self.first_sent_s = math.inf
        self.restart_s = -math.inf
        self.last_matched_s = -math.inf  # when the newest setpoint a report showed was sent
        self.mismatch_times: collections.deque[float] = collections.deque()
        self.previous: tuple[float, Any] | None = None  # before our first setpoint: the last report (its time, it)
        self.moving_since: float | None = None  # before our first setpoint: a velocity target in force since
        self.foreign = ""
        self.reports = self.matched = self.timeouts = self.mismatches = 0
        self.worst_vel_excess_mps = -math.inf  # over the reports explained, the best fit's velocity excess over its
        # allowance at its largest (< 0: inside it)

    def set_guid_timeout(self, guid_timeout_s: float) -> None:
        """GUID_TIMEOUT as read (or set) at start-up."""
        self.guid_timeout_s = guid_timeout_s
        self.window_s = max(self.window_s, guid_timeout_s + 0.5)

    def restart(self, t_s: float) -> None:
        """The bridge changes the mode or takes off at t_s: the autopilot's target starts again (reports sent before
        ARRIVAL_S after it are not judged: the command may not have arrived). Before our first setpoint, what was
        seen until then no longer counts: a disarmed or landed Copter reports an old target unmoved and never timed
        out (its GUIDED run returns early), and a rival still streaming shows again against the new target."""
        self.previous, self.moving_since = None, None
        self.restart_s = t_s
        if self.first_sent_s == math.inf:
            self.foreign = ""
            self.mismatch_times.clear()

    def sent(self, t_s: float, mask: int, pos: np.ndarray, vel: np.ndarray, acc: np.ndarray) -> None:
        self.first_sent_s = min(self.first_sent_s, t_s)
        i = self._next % RING
        self._t[i], self._mask[i] = t_s, echo_mask(mask)
        self._pva[i] = np.asarray([pos, vel, acc], dtype=np.float32)
        self._next += 1

    def offer(self, t_s: float, sent_s: float, msg: Any) -> None:
        """One POSITION_TARGET_LOCAL_NED from the autopilot, received at t_s, sent at sent_s (BootClock)."""
        if self.foreign:
            return
        values = (msg.x, msg.y, msg.z, msg.vx, msg.vy, msg.vz, msg.afx, msg.afy, msg.afz)
        if not all(math.isfinite(v) for v in values):
            self._mismatch(t_s, "a non-finite target")
            return
        self.reports += 1
        mask = int(msg.type_mask)
        pos, vel, acc = np.array(values[:3]), np.array(values[3:6]), np.array(values[6:])
        if t_s < self.first_sent_s:
            self._before_ours(t_s, sent_s, msg, mask, pos, vel, acc)
            return
        if self._explained(t_s, mask, pos, vel, acc):
            self.matched += 1
            return
        if sent_s < self.first_sent_s + ARRIVAL_S:  # our first setpoint may not have arrived yet
            self._before_ours(t_s, sent_s, msg, mask, pos, vel, acc)
            return
        if mask in (VEL_ACCEL_ECHO, POS_VEL_ACCEL_ECHO) and not vel.any() and not acc.any() and \
                t_s - self.last_matched_s >= self.guid_timeout_s - 0.05:
            self.timeouts += 1  # GUID_TIMEOUT: none of our setpoints arrived for that long (the link, not a rival)
            return
        self._mismatch(t_s, f"the autopilot flies a target none of the bridge's setpoints explains (type_mask "
                            f"0x{mask:04X}, velocity {np.round(vel, 2).tolist()} m/s, acceleration "
                            f"{np.round(acc, 2).tolist()} m/s^2)")

    def _explained(self, t_s: float, mask: int, pos: np.ndarray, vel: np.ndarray, acc: np.ndarray) -> bool:
        """Whether one of our setpoints, sent before t_s and within window_s (or the last one sent: Copter keeps it,
        unmoved and never timed out, once disarmed or landed), moved on explains the report (the best fit's send time
        and velocity excess are kept)."""
        age = t_s - self._t
        sent_before = age >= 0.0
        ok = sent_before & (age <= self.window_s)
        if sent_before.any():
            ok[int(np.argmin(np.where(sent_before, age, math.inf)))] = True
        ok &= self._mask == mask
        p, v, a = self._pva[:, 0], self._pva[:, 1], self._pva[:, 2]
        ok &= np.max(np.abs(a - acc), axis=1) <= ACC_TOL_MPS2 * max(1.0, float(np.max(np.abs(acc))))
        if not ok.any():
            return False
        a_norm = np.linalg.norm(a, axis=1)
        t = age + VEL_SLACK_S
        excess = np.linalg.norm(vel - v, axis=1) - (a_norm * t + VEL_TOL_MPS)
        ok &= excess <= 0.0
        if mask == POS_VEL_ACCEL_ECHO:
            ok &= np.linalg.norm(pos - p, axis=1) <= np.linalg.norm(v, axis=1) * t + 0.5 * a_norm * t * t + POS_TOL_M
        if not ok.any():
            return False
        best = int(np.argmin(np.where(ok, excess, math.inf)))
        self.worst_vel_excess_mps = max(self.worst_vel_excess_mps, float(excess[best]))
        self.last_matched_s = max(self.last_matched_s, float(self._t[best]))
        return True

    def _before_ours(self, t_s: float, sent_s: float, msg: Any, mask: int, pos: np.ndarray, vel: np.ndarray,
                     acc: np.ndarray) -> None:
        """Before the bridge's first setpoint: one target moving on by itself, or someone is streaming."""
        previous, self.previous = self.previous, (t_s, msg)
        if sent_s < self.restart_s + ARRIVAL_S:
            previous = None  # the bridge's own mode change or take-off may be arriving
        moving = mask in (VEL_ACCEL_ECHO, POS_VEL_ACCEL_ECHO, ACCEL_ECHO) and (vel.any() or acc.any())
        if not moving:
            self.moving_since = None
        elif self.moving_since is None:
            self.moving_since = t_s
        if previous is None:
            return
        p = previous[1]
        dt = max((int(msg.time_boot_ms) - int(p.time_boot_ms)) / 1000.0, 0.0)
        p_pos, p_vel, p_acc = np.array([p.x, p.y, p.z]), np.array([p.vx, p.vy, p.vz]), np.array([p.afx, p.afy, p.afz])
        timed_out = not vel.any() and not acc.any()  # GUID_TIMEOUT zeroes a velocity target: no one's setpoint
        why = ""
        if int(p.type_mask) != mask:
            why = f"its type_mask changed from 0x{int(p.type_mask):04X} to 0x{mask:04X}"
        elif mask == POS_ECHO and float(np.linalg.norm(pos - p_pos)) > POS_TOL_M:
            why = "its position target moved"
        elif mask != POS_ECHO and not timed_out:
            if float(np.max(np.abs(acc - p_acc))) > ACC_TOL_MPS2 * max(1.0, float(np.max(np.abs(acc)))):
                why = "its acceleration target changed"
            elif float(np.linalg.norm(vel - p_vel - p_acc * dt)) > VEL_TOL_MPS + float(np.linalg.norm(p_acc)) * 0.05:
                why = "its velocity target jumped"
        if not why and self.moving_since is not None and t_s - self.moving_since > self.guid_timeout_s + 1.0:
            why = f"a velocity target kept beyond GUID_TIMEOUT ({self.guid_timeout_s:g} s)"
        if why:
            self._mismatch(t_s, f"the GUIDED target changed before the bridge sent a setpoint: {why}")

    def _mismatch(self, t_s: float, why: str) -> None:
        self.mismatches += 1
        self.mismatch_times.append(t_s)
        while self.mismatch_times and t_s - self.mismatch_times[0] > MISMATCH_WINDOW_S:
            self.mismatch_times.popleft()
        if len(self.mismatch_times) >= MISMATCHES:
            self.foreign = f"another component is sending GUIDED setpoints: {why}"

    def stats(self) -> dict[str, Any]:
        return {"reports": self.reports, "matched": self.matched, "timeouts": self.timeouts,
                "mismatches": self.mismatches,
                "worst_vel_excess_mps": None if self.worst_vel_excess_mps == -math.inf
                else round(self.worst_vel_excess_mps, 4)}
