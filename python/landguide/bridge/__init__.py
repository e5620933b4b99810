"""The MAVLink bridge (in progress): what flies the guidance on an autopilot. So far: the target estimator."""

from landguide.bridge.estimator import FiniteDifferenceEstimator, TargetEstimate, TargetEstimator

__all__ = ["FiniteDifferenceEstimator", "TargetEstimate", "TargetEstimator"]
