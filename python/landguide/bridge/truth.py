"""The simulator's truth, where the autopilot is a simulator: ArduPilot SITL's SIM_STATE (the simulated vehicle's own
position and velocity, not the EKF's) and the ground vehicle's own reports (SITL's ship sends its true position).

The bridge flies on what a real vehicle has, its EKF and the vehicle's telemetry; the truth only judges the flight
afterwards, so the touchdown figures in summary.json come twice, estimated (what the bridge saw) and true. Samples
are kept and interpolated after the flight: the ship's 5 Hz fixes are bracketed on both sides (a chord of a 23 m
circle at 3 m/s errs by 4 mm), which a real-time extrapolation could not do.

SIM_STATE has no time stamp. SITL sends it just before the LOCAL_POSITION_NED of the same loop when both are asked for
at one rate, so the bridge gives it that message's time_boot_ms (else its reception time: late by up to a cycle).

Heights: the UAV's reference point rests 0.10 m above the ground in SITL (SIM_STATE alt on the deck), so once the UAV
has landed the deck's true height is where the UAV came to rest; before that, the deck's reported altitude.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from landguide.bridge.targets import LocalFrame


class Truth:
    """SIM_STATE of the autopilot and GLOBAL_POSITION_INT of the deck's system, as (time, NED position, velocity)."""

    def __init__(self, deck_sysid: int) -> None:
        self.deck_sysid = deck_sysid
        self.uav: list[tuple[float, ...]] = []   # t_s, n, e, d, vn, ve, vd
        self.deck: list[tuple[float, ...]] = []  # t_s, n, e, d, vn, ve, cos(heading), sin(heading)
        self.alt0_m: float | None = None         # the local origin's altitude (from the first UAV pair)

    def set_origin_alt(self, alt_amsl_m: float, down_m: float) -> None:
        if self.alt0_m is None:
            self.alt0_m = alt_amsl_m + down_m

    def offer_sim_state(self, msg: Any, t_s: float, frame: LocalFrame | None) -> None:
        if frame is None or self.alt0_m is None:
            return
        values = (msg.lat_int, msg.lon_int, msg.alt, msg.vn, msg.ve, msg.vd)
        if not all(math.isfinite(v) for v in values) or (msg.lat_int == 0 and msg.lon_int == 0):
            return
        n, e = frame.to_local(msg.lat_int / 1e7, msg.lon_int / 1e7)
        self.uav.append((t_s, n, e, self.alt0_m - float(msg.alt), float(msg.vn), float(msg.ve), float(msg.vd)))

    def offer_deck(self, msg: Any, t_s: float, frame: LocalFrame | None) -> None:
        if frame is None or self.alt0_m is None:
            return
        n, e = frame.to_local(msg.lat / 1e7, msg.lon / 1e7)
        vn, ve = msg.vx / 100.0, msg.vy / 100.0
        heading = math.radians(msg.hdg / 100.0) if msg.hdg != 65535 else math.atan2(ve, vn)
        self.deck.append((t_s, n, e, self.alt0_m - msg.alt / 1000.0, vn, ve, math.cos(heading), math.sin(heading)))

    def _at(self, samples: list[tuple[float, ...]], t_s: float) -> np.ndarray | None:
        a = np.asarray(samples)
        if len(a) < 2 or not a[0, 0] <= t_s <= a[-1, 0] + 0.25:
            return None
        return np.array([np.interp(t_s, a[:, 0], a[:, k]) for k in range(1, a.shape[1])])

    def at(self, t_s: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, float] | None:
        """The true UAV position and velocity, the deck's (NED; its vertical speed 0) and its heading at t_s."""
        uav, deck = self._at(self.uav, t_s), self._at(self.deck, t_s)
        if uav is None or deck is None:
            return None
        return uav[:3], uav[3:], deck[:3], np.array([deck[3], deck[4], 0.0]), math.atan2(deck[6], deck[5])

    def touchdown(self, t_s: float, zeta_des: float, est_uav_pos: np.ndarray,
                  deck_down_m: float | None = None, est_deck_pos: np.ndarray | None = None) -> dict[str, float] | None:
        """The touchdown figures at t_s on the truth (the same names as the estimated ones, under 'true');
        deck_down_m: the deck's true height (NED down) when known better than its report (see the module's text);
        est_uav_pos, est_deck_pos: what the bridge had, for the estimates' errors (the deck's horizontal)."""
        state = self.at(t_s)
        if state is None:
            return None
        p, v, dp, dv, alpha_t = state
        if deck_down_m is not None:
            dp = np.array([dp[0], dp[1], deck_down_m])
        rel_v = v - dv
        r_xy = math.hypot(dp[0] - p[0], dp[1] - p[1])
        psi = math.atan2(dp[1] - p[1], dp[0] - p[0])  # the LOS bearing, UAV to deck
        r_z = float(p[2] - dp[2])                      # the deck's height minus the UAV's (negative above it)
        deck_error = {} if est_deck_pos is None else {
            "deck_position_error_m": float(math.hypot(est_deck_pos[0] - dp[0], est_deck_pos[1] - dp[1]))}
        return {
            **deck_error,
            "r_xy_m": r_xy, "r_z_m": r_z,
            "relative_speed_mps": float(np.linalg.norm(rel_v)), "relative_vertical_speed_mps": float(abs(rel_v[2])),
            "zeta_error_rad": math.remainder(psi - alpha_t - zeta_des, 2 * math.pi),
            "theta_rad": math.atan2(-r_z, r_xy),
            "uav_position_error_m": float(np.linalg.norm(est_uav_pos - p)),  # the EKF's, against the truth
        }

    def on_deck(self, t_s: float) -> tuple[float, float] | None:
        """The UAV's true horizontal distance from the deck's centre at t_s, and its true height (NED down)."""
        state = self.at(t_s)
        if state is None:
            return None
        p, _, dp, _, _ = state
        return math.hypot(p[0] - dp[0], p[1] - dp[1]), float(p[2])
