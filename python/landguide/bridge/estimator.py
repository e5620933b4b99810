"""The ground vehicle's state for the law: the core's EKF (``landguide.TargetEstimator``, numpy twin in
``landguide.reference_estimator``), and the paper's finite differences as the baseline it is measured against."""

from __future__ import annotations

import math

from landguide._core import FixVerdict, TargetEstimate, TargetEstimator, TargetEstimatorConfig

__all__ = ["FiniteDifferenceEstimator", "FixVerdict", "TargetEstimate", "TargetEstimator", "TargetEstimatorConfig"]


class FiniteDifferenceEstimator:
    """The paper's estimate (Section VI: "simple euler methods"): rates by differencing successive headings and
    speeds, held between measurements, latency not compensated. Kept as the baseline the filter is measured against."""

    def __init__(self) -> None:
        self.last: tuple[float, float, float, float, float] | None = None  # t, n, e, v, alpha
        self.alpha_dot = 0.0
        self.alpha_ddot = 0.0
        self.v_dot = 0.0

    def update(self, received_s: float, north_m: float, east_m: float, vel_ne_mps: tuple[float, float],
               heading_rad: float) -> None:
        v = math.hypot(*vel_ne_mps)
        if self.last is not None:
            dt = received_s - self.last[0]
            if dt > 0:
                alpha_dot = math.remainder(heading_rad - self.last[4], 2 * math.pi) / dt
                self.alpha_ddot = (alpha_dot - self.alpha_dot) / dt
                self.alpha_dot = alpha_dot
                self.v_dot = (v - self.last[3]) / dt
        self.last = (received_s, north_m, east_m, v, heading_rad)

    def at(self, t_s: float) -> TargetEstimate:
        if self.last is None:
            raise RuntimeError("no measurement yet")
        t, n, e, v, alpha = self.last
        return TargetEstimate(t_s=t_s, north_m=n, east_m=e, v_t=v, alpha_t=alpha, v_t_dot=self.v_dot,
                              alpha_t_dot=self.alpha_dot, alpha_t_ddot=self.alpha_ddot, age_s=t_s - t)
