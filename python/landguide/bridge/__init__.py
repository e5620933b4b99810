"""The MAVLink bridge: what flies the guidance on an autopilot (``landguide.bridge.fly``). Here: the target
estimator it flies (the core's) and the paper's finite differences."""

from landguide.bridge.estimator import (FiniteDifferenceEstimator, FixVerdict, TargetEstimate, TargetEstimator,
                                        TargetEstimatorConfig)

__all__ = ["FiniteDifferenceEstimator", "FixVerdict", "TargetEstimate", "TargetEstimator", "TargetEstimatorConfig"]
