"""Independent numpy reference of the target estimator (the parity oracle of ``landguide.TargetEstimator``, which
the bridge flies; ``cpp/src/target_estimator.cpp``). It shares no code with the C++ core.

The ground vehicle's state for the law, from what its telemetry gives: position, maybe velocity and heading, at
10 Hz or less, late by a latency. The model it assumes (constant acceleration along the path, constant turn-rate
jerk: the speed's rate and the turn rate's second derivative random walks): the vehicle moves on the ground plane
with speed v and heading alpha,

    n' = v cos(alpha),  e' = v sin(alpha),  v' = a,  alpha' = omega,  omega' = omega_dot,  omega_dot' = omega_ddot,
    a' = w_a,  omega_ddot' = w_w           (w_a, w_w white noise)
    n' = ... + u_n,  e' = ... + u_e        (the UAV's frame drifting: u)
    beta' = -beta / bias_tau_s - u + w_b   (a first-order Gauss-Markov pair, steady sigma bias_sigma_m)
    u' = -u / drift_tau_s + w_u            (a first-order Gauss-Markov pair, steady sigma drift_sigma_mps)

The position is the deck's in the UAV's measured frame: a relative fix (a camera, an IR beacon, an RTK moving
baseline: the vector UAV->deck added to the UAV's measured position) measures it as it is, an absolute fix (the deck's
own GNSS) measures it plus beta, the deck receiver's error less the UAV's. Relative fixes estimate beta; the absolute
fixes, which still give the velocity and heading, go on corrected by it (bias_sigma_m 0: no beta, the filter as it was).
The UAV's frame moves as its receiver's error does (u, that error's rate): the deck moves in it at its velocity plus
u, which the deck's velocity fixes (the world's) do not carry and the relative fixes do (drift_sigma_mps 0: no u).

so it carries the law's v_t, alpha_t, v_t_dot = a, alpha_t_dot = omega and alpha_t_ddot = omega_dot, which the paper
got from finite differences (its Section VI names that as the source of its tracking errors). The turn-jerk state
is what lets alpha_t_ddot follow a weaving vehicle (the paper's sinusoid) at 5 Hz without lagging it: with
omega_dot a random walk instead, the final approach's feed-forward on the sinusoid erred by twice as much (0.17 vs
0.13 m/s^2 RMS, 1.4 m from the deck centre, noiseless fixes; 0.45 vs 0.25 m/s^2 with 5 cm of noise). An extended Kalman
filter updates the state with each measurement at the time it was taken (receive time minus the latency), and
``at(t)`` predicts it to the moment the guidance runs: the latency is compensated, not inherited. A fix taken up to
reorder_window_s before the newest (sources of different latencies deliver them out of the order taken) is put in
its place: the filter goes back to before the first fix taken after it (each of the last REPLAY_FIXES fixes is kept
with the filter before it) and takes it and the rest again, so that it ends as the in-order filter would.

``update`` returns the name of the core's ``FixVerdict`` ("Used", "Started", "Restarted", "Gated", "NonFinite",
"OutOfOrder", "PositionOutOfRange", "VelocityOutOfRange", "HeadingOutOfRange", "SigmaOutOfRange"); ``at`` returns a
``TargetEstimate``
with the core's fields.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

N_STATE = 12  # n, e, v, alpha, omega, a, omega_dot, omega_ddot, beta_n, beta_e, u_n, u_e
BIAS = 8  # beta's first index
DRIFT = 10  # u's

# A fix beyond these is no vehicle's and is refused before it can overflow the filter (the core's bounds, which
# tests/python/test_estimator.py holds these to): 10,000 km is no local frame; 1000 m/s is ArduCopter's own bound on
# a velocity; an unwrapped heading counts turns, and at 1e6 rad a double still resolves 1e-10 rad (at 1e300 its
# remainder modulo 2 pi is noise).
MAX_FIX_POSITION_M = 1e7
MAX_FIX_SPEED_MPS = 1e3
MAX_FIX_HEADING_RAD = 1e6
MAX_FIX_SIGMA_M = 1e6  # a fix's own pos_sigma_m
STATE_ENVELOPE = 1e9  # a state component past this is a diverged filter: it restarts
MAX_RK4_STEP_S = 0.05  # the prediction's step (the core's kMaxRk4Step_s)
REPLAY_FIXES = 16  # the fixes kept for a replay, each with the filter before it (the core's kReplayFixes)
# What a fix changes, and a replay restores.
_FILTER = ("x", "p", "t_s", "last_measurement_s", "last_relative_s", "gated_since_s", "gated", "resets",
           "gap_restarts", "divergence_restarts", "relative_used")


@dataclass(frozen=True)
class TargetEstimate:
    """The vehicle's state at one time, in the law's variables (NED position, m; m/s; rad; rad/s; rad/s^2): the
    fields of the core's ``TargetEstimate``."""

    t_s: float
    north_m: float
    east_m: float
    v_t: float
    alpha_t: float
    v_t_dot: float
    alpha_t_dot: float
    alpha_t_ddot: float
    age_s: float  # time since the newest measurement was taken
    bias_north_m: float  # beta: the deck's absolute fixes less its position
    bias_east_m: float
    drift_north_mps: float  # u: the UAV's frame's drift
    drift_east_mps: float
    relative_age_s: float  # time since the newest relative fix used was taken (inf: none)


def _f(x: np.ndarray) -> np.ndarray:
    v, alpha = x[2], x[3]
    return np.array([v * math.cos(alpha), v * math.sin(alpha), x[5], x[4], x[6], 0.0, x[7], 0.0, 0.0, 0.0, 0.0, 0.0])


def _linear(dt: float, bias_tau_s: float, drift_tau_s: float) -> tuple[float, float, float, float]:
    """The exact transition over dt of n' += u, beta' = -beta / bias_tau_s - u, u' = -u / drift_tau_s: beta from beta,
    u from u, beta from u, n from u."""
    a, b = 1.0 / bias_tau_s, 1.0 / drift_tau_s
    bias_decay, drift_decay = math.exp(-a * dt), math.exp(-b * dt)
    bias_from_drift = -(drift_decay - bias_decay) / (a - b) if abs(a - b) > 1e-12 else -dt * bias_decay
    return bias_decay, drift_decay, bias_from_drift, (1.0 - drift_decay) / b


def _propagate(x: np.ndarray, dt: float, bias_tau_s: float = 60.0, drift_tau_s: float = 5.0) -> np.ndarray:
    """RK4 of the motion over dt (split so that no step exceeds 0.05 s); then beta and u, exactly (_linear)."""
    bias_decay, drift_decay, bias_from_drift, pos_from_drift = _linear(dt, bias_tau_s, drift_tau_s)
    drift = x[DRIFT:].copy()
    steps = max(1, int(math.ceil(abs(dt) / MAX_RK4_STEP_S)))
    h = dt / steps
    for _ in range(steps):
        k1 = _f(x)
        k2 = _f(x + h / 2 * k1)
        k3 = _f(x + h / 2 * k2)
        k4 = _f(x + h * k3)
        x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    x = x.copy()
    x[:2] += pos_from_drift * drift
    x[BIAS:DRIFT] = bias_decay * x[BIAS:DRIFT] + bias_from_drift * drift
    x[DRIFT:] = drift_decay * drift
    return x


def _jacobian(x: np.ndarray) -> np.ndarray:
    v, alpha = x[2], x[3]
    j = np.zeros((N_STATE, N_STATE))
    j[0, 2], j[0, 3] = math.cos(alpha), -v * math.sin(alpha)
    j[1, 2], j[1, 3] = math.sin(alpha), v * math.cos(alpha)
    j[2, 5] = 1.0
    j[3, 4] = 1.0
    j[4, 6] = 1.0
    j[6, 7] = 1.0
    return j


# Innovation gate: chi-square quantiles at a false-rejection probability of 1e-6 (2 degrees of freedom: -2 ln p; one:
# the square of the normal quantile), for the position pair, the velocity pair and the heading.
GATE_CHI2 = {2: -2.0 * math.log(1e-6), 1: 4.8916 ** 2}


def _sane(x: np.ndarray, p: np.ndarray) -> bool:
    """A state and covariance the filter can go on from: finite, the state within STATE_ENVELOPE."""
    return bool(np.isfinite(x).all() and np.isfinite(p).all() and np.abs(x).max() <= STATE_ENVELOPE)


class ReferenceTargetEstimator:
    """An EKF of the constant-turn-jerk model above.

    latency_s: how late measurements arrive (their age at reception); accel_noise, turn_snap_noise: the white
    noises' spectral densities (m/s^3, rad/s^4), the model's only tuning; pos_sigma_m, vel_sigma_mps,
    heading_sigma_rad: the measurements' 1-sigma noise.

    A fix whose innovation fails the gate is rejected (``gated`` counts them): its position, its velocity or its
    heading both beyond the chi-square quantile of 1e-6 (``GATE_CHI2``) and beyond a floor (gate_pos_m, gate_vel_mps,
    gate_heading_rad: what no manoeuvre between two fixes explains). A glitch is not flown. When the fixes stay
    gated for reset_after_s, the vehicle is elsewhere than the filter thinks (or the feed moved it for good): the
    filter starts again from the newest fix (``resets`` counts it) rather than stay blind. A fix taken more than
    max_prediction_s after the state's time restarts it too (``gap_restarts``), and ``at`` refuses to predict
    further than that: the model is not trusted across a longer gap. A fix with a position, velocity or heading no
    vehicle has (the MAX_FIX_* bounds) is refused by name, and a state or covariance that is no longer finite, or a
    state past STATE_ENVELOPE, restarts the filter from the fix (``divergence_restarts``).
    """

    def __init__(self, *, latency_s: float = 0.0, accel_noise: float = 0.5, turn_snap_noise: float = 1.0,
                 pos_sigma_m: float = 0.1, vel_sigma_mps: float = 0.1, heading_sigma_rad: float = 0.02,
                 gate_pos_m: float = 3.0, gate_vel_mps: float = 3.0, gate_heading_rad: float = 0.8,
                 reset_after_s: float = 2.0, max_prediction_s: float = 10.0, bias_sigma_m: float = 0.0,
                 bias_tau_s: float = 60.0, drift_sigma_mps: float = 0.0, drift_tau_s: float = 5.0,
                 relative_pos_sigma_m: float = 0.05, reorder_window_s: float = 0.5) -> None:
        for name, value in (("latency_s", latency_s), ("gate_pos_m", gate_pos_m), ("gate_vel_mps", gate_vel_mps),
                            ("gate_heading_rad", gate_heading_rad), ("reset_after_s", reset_after_s)):
            if not (math.isfinite(value) and value >= 0.0):
                raise ValueError(f"{name} must be finite and >= 0, got {value}")
        for name, value in (("accel_noise", accel_noise), ("turn_snap_noise", turn_snap_noise),
                            ("pos_sigma_m", pos_sigma_m), ("vel_sigma_mps", vel_sigma_mps),
                            ("heading_sigma_rad", heading_sigma_rad), ("relative_pos_sigma_m", relative_pos_sigma_m)):
            if not 0.0 <= value <= 1e6:
                raise ValueError(f"{name} must be within [0, 1e6], got {value}")
        if not 0.0 <= bias_sigma_m <= 1e3:
            raise ValueError(f"bias_sigma_m must be within [0, 1e3] m, got {bias_sigma_m}")
        if not 1.0 <= bias_tau_s <= 1e5:
            raise ValueError(f"bias_tau_s must be within [1, 1e5] s, got {bias_tau_s}")
        if not 0.0 <= drift_sigma_mps <= 1e3:
            raise ValueError(f"drift_sigma_mps must be within [0, 1e3] m/s, got {drift_sigma_mps}")
        if not 0.1 <= drift_tau_s <= 1e5:
            raise ValueError(f"drift_tau_s must be within [0.1, 1e5] s, got {drift_tau_s}")
        self.bias_sigma_m, self.bias_tau_s = bias_sigma_m, bias_tau_s
        self.drift_sigma_mps, self.drift_tau_s = drift_sigma_mps, drift_tau_s
        self.relative_sigma_m = max(relative_pos_sigma_m, 1e-3)
        self.relative_used = 0  # relative fixes used
        self.last_relative_s = -math.inf
        if not 0.0 < max_prediction_s <= 60.0:
            raise ValueError(f"max_prediction_s must be within (0, 60] s, got {max_prediction_s}")
        self.max_prediction_s = max_prediction_s
        if not 0.0 <= reorder_window_s <= 10.0:
            raise ValueError(f"reorder_window_s must be within [0, 10] s, got {reorder_window_s}")
        self.reorder_window_s = reorder_window_s
        self._kept: list[tuple[float, tuple, dict]] = []  # (taken, the fix, the filter before it), in the order taken
        self._dropped_taken_s = -math.inf  # when the newest fix dropped from _kept was taken
        self.reordered = 0  # fixes fused out of order (a replay each)
        self.gap_restarts = 0  # restarts after a gap past max_prediction_s
        self.divergence_restarts = 0  # restarts after the state or covariance went non-finite or left the envelope
        self.gate_floor = (gate_pos_m, gate_vel_mps, gate_heading_rad)
        self.reset_after_s = reset_after_s
        self.gated = 0  # fixes rejected by the innovation gate
        self.resets = 0  # restarts after reset_after_s of gated fixes
        self.gated_since_s: float | None = None  # when the current run of gated fixes began (taken time)
        self.latency_s = latency_s
        self.q = np.array([accel_noise, turn_snap_noise]) ** 2
        self.sigma = (max(pos_sigma_m, 1e-3), max(vel_sigma_mps, 1e-3), max(heading_sigma_rad, 1e-4))
        self.x: np.ndarray | None = None
        self.p = np.eye(N_STATE)
        self.t_s = -math.inf
        self.last_measurement_s = -math.inf
        self._refused = 0  # refused before the filter: NonFinite, the ranges, OutOfOrder

    @property
    def initialized(self) -> bool:
        return self.x is not None

    @property
    def rejected(self) -> int:
        """Fixes not used, for any reason (as the in-order filter's, after a replay)."""
        return self._refused + self.gated

    def _predicted(self, dt: float) -> tuple[np.ndarray, np.ndarray]:
        """The state and its covariance predicted dt ahead (nothing is changed), in the state's own RK4 steps (one
        first-order transition across a 0.2 s fix interval mis-states the turn-jerk chain's cross terms: the filter
        diverged on a straight 10 m/s run with 1 cm fixes, benchmarks/bench_prediction.py)."""
        assert self.x is not None
        if dt <= 0:
            return self.x, self.p
        steps = max(1, math.ceil(dt / MAX_RK4_STEP_S))
        h = dt / steps
        bias_decay, drift_decay, bias_from_drift, pos_from_drift = _linear(h, self.bias_tau_s, self.drift_tau_s)
        # beta's and u's noise: what keeps their steady variances at bias_sigma_m^2 and drift_sigma_mps^2.
        bias_q = self.bias_sigma_m ** 2 * (1.0 - bias_decay * bias_decay)
        drift_q = self.drift_sigma_mps ** 2 * (1.0 - drift_decay * drift_decay)
        x, p = self.x, self.p
        for _ in range(steps):
            f = np.eye(N_STATE) + _jacobian(x) * h  # the motion's first order, at the state before the step
            for i in range(2):  # beta's and u's, exact
                f[i, DRIFT + i] = pos_from_drift
                f[BIAS + i, BIAS + i] = bias_decay
                f[BIAS + i, DRIFT + i] = bias_from_drift
                f[DRIFT + i, DRIFT + i] = drift_decay
            with np.errstate(all="ignore"):  # an overflow is judged by the caller (_sane)
                p = f @ p @ f.T
            # White noise on a' and omega_ddot': the integrated (discrete) noise of random walks on a and omega_ddot.
            for index, density in ((5, self.q[0]), (7, self.q[1])):
                p[index, index] += density * h
            for i in range(2):
                p[BIAS + i, BIAS + i] += bias_q
                p[DRIFT + i, DRIFT + i] += drift_q
            with np.errstate(all="ignore"):
                x = _propagate(x, h, self.bias_tau_s, self.drift_tau_s)
        return x, p

    def _pos_sigma(self, relative: bool, pos_sigma_m: float | None) -> float:
        """A fix's position 1-sigma: its own, else the config's for its kind; floored."""
        if pos_sigma_m is not None:
            return max(pos_sigma_m, 1e-3)
        return self.relative_sigma_m if relative else self.sigma[0]

    def _measurement(self, x: np.ndarray, north_m: float, east_m: float, vel_ne_mps: tuple[float, float] | None,
                     heading_rad: float | None, relative: bool = False,
                     pos_sigma_m: float | None = None) -> list[tuple[np.ndarray, np.ndarray, float, float]]:
        """The fix against the state x, as blocks (residual, H, 1-sigma noise, gate floor): position (an absolute
        fix's plus beta), then velocity and heading where the fix has them."""
        v, a = x[2], x[3]
        bias = 0.0 if relative else 1.0
        h_pos = np.eye(2, N_STATE)
        h_pos[0, BIAS], h_pos[1, BIAS + 1] = bias, bias
        blocks = [(np.array([north_m - (x[0] + bias * x[BIAS]), east_m - (x[1] + bias * x[BIAS + 1])]), h_pos,
                   self._pos_sigma(relative, pos_sigma_m), self.gate_floor[0])]
        if vel_ne_mps is not None:
            h = np.zeros((2, N_STATE))
            h[0, 2], h[0, 3] = math.cos(a), -v * math.sin(a)
            h[1, 2], h[1, 3] = math.sin(a), v * math.cos(a)
            blocks.append((np.array([vel_ne_mps[0] - v * math.cos(a), vel_ne_mps[1] - v * math.sin(a)]), h,
                           self.sigma[1], self.gate_floor[1]))
        if heading_rad is not None:
            h = np.zeros((1, N_STATE))
            h[0, 3] = 1.0
            blocks.append((np.array([math.remainder(heading_rad - a, 2 * math.pi)]), h, self.sigma[2],
                           self.gate_floor[2]))
        return blocks

    def update(self, received_s: float, north_m: float, east_m: float, vel_ne_mps: tuple[float, float] | None = None,
               heading_rad: float | None = None, age_s: float | None = None, relative: bool = False,
               pos_sigma_m: float | None = None) -> str:
        """One measurement, received at received_s and taken age_s earlier (default: the latency_s given at
        construction); relative: the vector UAV->deck added to the UAV's measured position; pos_sigma_m: its own
        position 1-sigma. The verdict's name: "Used", "Started" or "Restarted" when used; "NonFinite", "OutOfOrder"
        (older than one already used by more than reorder_window_s, or than the fixes kept), "Gated", or "PositionOutOfRange", "VelocityOutOfRange", "HeadingOutOfRange",
        "SigmaOutOfRange" (beyond MAX_FIX_POSITION_M, MAX_FIX_SPEED_MPS, MAX_FIX_HEADING_RAD, MAX_FIX_SIGMA_M) when
        rejected."""
        values = [received_s, north_m, east_m] + (list(vel_ne_mps) if vel_ne_mps is not None else []) + \
            ([heading_rad] if heading_rad is not None else []) + ([pos_sigma_m] if pos_sigma_m is not None else [])
        if not all(math.isfinite(v) for v in values):
            self._refused += 1
            return "NonFinite"
        taken = received_s - (self.latency_s if age_s is None else age_s)
        if not math.isfinite(taken):
            self._refused += 1
            return "NonFinite"
        out_of_range = self._out_of_range(north_m, east_m, vel_ne_mps, heading_rad, pos_sigma_m)
        if out_of_range is not None:
            self._refused += 1
            return out_of_range
        fix = (north_m, east_m, vel_ne_mps, heading_rad, relative, pos_sigma_m)
        if taken < (self._kept[-1][0] if self._kept else self.t_s):
            return self._replay(taken, fix)
        return self._fuse(taken, fix)

    def _filter(self) -> dict:
        kept = {name: getattr(self, name) for name in _FILTER}
        kept.update(x=None if self.x is None else self.x.copy(), p=self.p.copy())
        return kept

    def _fuse(self, taken: float, fix: tuple) -> str:
        """The filter's step, the fix kept (with the filter before it) for a replay."""
        if self.reorder_window_s > 0.0:
            if len(self._kept) == REPLAY_FIXES:
                self._dropped_taken_s = self._kept.pop(0)[0]
            self._kept.append((taken, fix, self._filter()))
        return self._apply(taken, fix)

    def _replay(self, taken: float, fix: tuple) -> str:
        """A fix taken before the newest: put in its place, the later ones taken again; or OutOfOrder."""
        newest = self._kept[-1][0] if self._kept else self.t_s
        if not self._kept or newest - taken > self.reorder_window_s or taken < self._dropped_taken_s:
            self._refused += 1
            return "OutOfOrder"
        first = next(i for i, (t, _, _) in enumerate(self._kept) if t > taken)
        later = self._kept[first:]
        for name, value in later[0][2].items():
            setattr(self, name, value.copy() if isinstance(value, np.ndarray) else value)
        del self._kept[first:]
        self.reordered += 1
        verdict = self._fuse(taken, fix)
        for t, f, _ in later:
            self._fuse(t, f)
        return verdict

    def _apply(self, taken: float, fix: tuple) -> str:
        """The filter's step alone (taken >= t_s: update sends an older fix to _replay)."""
        relative = fix[4]
        verdict, restart, keep_bias = "Used", self.x is None, False
        if not restart and taken - self.t_s > self.max_prediction_s:
            self.gap_restarts += 1  # the model is not trusted across the gap: start again from this fix
            restart, keep_bias, verdict = True, True, "Restarted"  # beta kept: the receivers did not change
        if not restart and not _sane(*self._predicted(taken - self.t_s)):
            self.divergence_restarts += 1  # the prediction overflowed: nothing to judge the fix against
            restart, verdict = True, "Restarted"
        if not restart and self._gated(taken, *fix):
            if self.gated_since_s is None:
                self.gated_since_s = taken
            if taken - self.gated_since_s < self.reset_after_s:
                self.gated += 1
                return "Gated"
            self.resets += 1  # gated for reset_after_s: start again from this fix
            restart, keep_bias, verdict = True, True, "Restarted"
        self.gated_since_s = None
        if restart:
            self._start(taken, *fix, keep_bias=keep_bias)
            return verdict if verdict == "Restarted" else "Started"
        self.x, self.p = self._predicted(taken - self.t_s)
        self.t_s = taken
        x = self.x
        blocks = self._measurement(x, *fix)
        innovation = np.concatenate([residual for residual, _, _, _ in blocks])
        hm = np.vstack([h for _, h, _, _ in blocks])
        rm = np.diag(np.concatenate([np.full(len(residual), sigma ** 2) for residual, _, sigma, _ in blocks]))
        with np.errstate(all="ignore"):  # an ill-conditioned covariance overflows: judged below
            s = hm @ self.p @ hm.T + rm
            try:
                gain = self.p @ hm.T @ np.linalg.inv(s)
            except np.linalg.LinAlgError:  # singular (Eigen's inverse gives inf or NaN: the same restart)
                gain = np.full((N_STATE, len(innovation)), math.nan)
            self.x = x + gain @ innovation
            self.p = (np.eye(N_STATE) - gain @ hm) @ self.p
            self.p = 0.5 * (self.p + self.p.T)
        if math.isfinite(self.x[3]):  # (not finite: the restart below)
            self.x[3] = math.remainder(self.x[3], 2 * math.pi)  # v may go negative: a vehicle backing up
        self.last_measurement_s = taken
        if not _sane(self.x, self.p):  # the update overflowed: start again from the fix
            self.divergence_restarts += 1
            self._start(taken, *fix, keep_bias=False)
            return "Restarted"
        if relative:
            self.last_relative_s = taken
            self.relative_used += 1
        return verdict

    def _start(self, taken: float, north_m: float, east_m: float, vel_ne_mps: tuple[float, float] | None,
               heading_rad: float | None, relative: bool, pos_sigma_m: float | None, keep_bias: bool) -> None:
        """The filter from this fix alone; beta and u kept (predicted to the fix) across a restart for a gap or the
        gate, else their priors."""
        prior = np.array([self.bias_sigma_m, self.bias_sigma_m, self.drift_sigma_mps, self.drift_sigma_mps]) ** 2
        kept_x, kept_p = np.zeros(4), np.diag(prior)
        if keep_bias and self.x is not None and taken >= self.t_s and _sane(self.x, self.p):
            bias_decay, drift_decay, bias_from_drift, _ = _linear(taken - self.t_s, self.bias_tau_s, self.drift_tau_s)
            f = np.zeros((4, 4))
            q = np.zeros(4)
            for i in range(2):
                f[i, i], f[i, 2 + i], f[2 + i, 2 + i] = bias_decay, bias_from_drift, drift_decay
                q[i] = prior[i] * (1.0 - bias_decay * bias_decay)
                q[2 + i] = prior[2 + i] * (1.0 - drift_decay * drift_decay)
            x4 = f @ self.x[BIAS:]
            p4 = f @ self.p[BIAS:, BIAS:] @ f.T + np.diag(q)
            if np.isfinite(x4).all() and np.isfinite(p4).all() and np.abs(x4).max() <= STATE_ENVELOPE:
                kept_x, kept_p = x4, p4
        beta, p_beta = kept_x[:2], kept_p[:2, :2]
        speed, heading = 0.0, heading_rad if heading_rad is not None else 0.0
        if vel_ne_mps is not None:
            speed = math.hypot(*vel_ne_mps)
            if speed > 0.2:
                heading = math.atan2(vel_ne_mps[1], vel_ne_mps[0])
        # An absolute fix puts the position at the fix less beta: its variance has beta's in it, and the two correlate.
        bias = 0.0 if relative else 1.0
        self.x = np.concatenate([[north_m - bias * beta[0], east_m - bias * beta[1], speed, heading, 0.0, 0.0, 0.0,
                                  0.0], kept_x])
        s2 = self._pos_sigma(relative, pos_sigma_m) ** 2
        self.p = np.diag([s2, s2, 1.0, 0.5, 0.1, 0.5, 0.05, 0.1, 0.0, 0.0, 0.0, 0.0])
        self.p[BIAS:, BIAS:] = kept_p
        # the position is the fix less beta: its rows are beta's, negated
        self.p[:2, :2] += bias * p_beta
        self.p[:2, BIAS:] = -bias * kept_p[:2, :]
        self.p[BIAS:, :2] = -bias * kept_p[:, :2]
        self.t_s = self.last_measurement_s = taken
        if relative:
            self.last_relative_s = taken
            self.relative_used += 1

    @staticmethod
    def _out_of_range(north_m: float, east_m: float, vel_ne_mps: tuple[float, float] | None,
                      heading_rad: float | None, pos_sigma_m: float | None = None) -> str | None:
        """The verdict refusing a field no vehicle has, or None."""
        if abs(north_m) > MAX_FIX_POSITION_M or abs(east_m) > MAX_FIX_POSITION_M:
            return "PositionOutOfRange"
        if vel_ne_mps is not None and max(abs(vel_ne_mps[0]), abs(vel_ne_mps[1])) > MAX_FIX_SPEED_MPS:
            return "VelocityOutOfRange"
        if heading_rad is not None and abs(heading_rad) > MAX_FIX_HEADING_RAD:
            return "HeadingOutOfRange"
        if pos_sigma_m is not None and not 0.0 <= pos_sigma_m <= MAX_FIX_SIGMA_M:
            return "SigmaOutOfRange"
        return None

    def _gated(self, taken: float, north_m: float, east_m: float, vel_ne_mps: tuple[float, float] | None,
               heading_rad: float | None, relative: bool = False, pos_sigma_m: float | None = None) -> bool:
        """Whether the fix fails the innovation gate against the state predicted to its time (nothing is changed)."""
        x, p = self._predicted(taken - self.t_s)
        blocks = self._measurement(x, north_m, east_m, vel_ne_mps, heading_rad, relative, pos_sigma_m)
        for residual, h, sigma, floor in blocks:
            if not float(np.max(np.abs(residual))) > floor:
                continue
            with np.errstate(all="ignore"):  # a residual of 1e308 overflows: an inf (or nan) NIS is gated too
                s = h @ p @ h.T + sigma ** 2 * np.eye(len(residual))
                try:
                    nis = float(residual @ np.linalg.solve(s, residual))
                except np.linalg.LinAlgError:
                    nis = math.nan
            if not nis <= GATE_CHI2[len(residual)]:
                return True
        return False

    def at(self, t_s: float) -> TargetEstimate:
        """The state predicted to t_s (the moment the guidance runs). Raises RuntimeError before any measurement or
        past max_prediction_s, ValueError for a non-finite t_s."""
        if self.x is None:
            raise RuntimeError("no measurement yet")
        if not math.isfinite(t_s):
            raise ValueError(f"t_s must be finite, got {t_s}")
        if t_s - self.t_s > self.max_prediction_s:
            raise RuntimeError(f"the newest fix is older than max_prediction_s ({self.max_prediction_s:g} s)")
        x = _propagate(self.x, t_s - self.t_s, self.bias_tau_s, self.drift_tau_s) if t_s > self.t_s else self.x
        v, alpha, v_dot = float(x[2]), float(x[3]), float(x[5])
        if v < -0.05:  # clearly backing up: the law's v_t >= 0 along the direction of motion
            v, alpha, v_dot = -v, alpha + math.pi, -v_dot
        return TargetEstimate(t_s=t_s, north_m=float(x[0]), east_m=float(x[1]), v_t=max(v, 0.0),
                              alpha_t=math.remainder(alpha, 2 * math.pi), v_t_dot=v_dot,
                              alpha_t_dot=float(x[4]), alpha_t_ddot=float(x[6]),
                              age_s=t_s - self.last_measurement_s, bias_north_m=float(x[BIAS]),
                              bias_east_m=float(x[BIAS + 1]), drift_north_mps=float(x[DRIFT]),
                              drift_east_mps=float(x[DRIFT + 1]), relative_age_s=t_s - self.last_relative_s)
