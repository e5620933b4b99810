"""The bridge's turning-frame kinematics (the final approach and the finish fly points fixed in the deck's frame):
the feed-forward velocity and acceleration are the derivatives of the position, checked by finite differences."""

from __future__ import annotations

import math

import numpy as np

from landguide.bridge.fly import _turning_frame_to_ned


def test_turning_frame_velocity_and_acceleration_are_the_positions_derivatives() -> None:
    rng = np.random.default_rng(0)
    for _ in range(20):
        heading, w, w_dot = rng.uniform(-math.pi, math.pi), rng.uniform(-1, 1), rng.uniform(-1, 1)
        q, q_dot, q_ddot = rng.normal(size=(3, 2))

        def ned(t: float) -> np.ndarray:  # the point in NED at time t (heading and q along their Taylor series)
            a = heading + w * t + 0.5 * w_dot * t * t
            rot_t = np.array([[math.cos(a), -math.sin(a)], [math.sin(a), math.cos(a)]])
            return rot_t @ (q + q_dot * t + 0.5 * q_ddot * t * t)

        rot = np.array([[math.cos(heading), -math.sin(heading)], [math.sin(heading), math.cos(heading)]])
        pos, vel, acc = _turning_frame_to_ned(rot, w, w_dot, q, q_dot, q_ddot)
        h = 1e-4
        np.testing.assert_allclose(pos, ned(0.0), atol=1e-12)
        np.testing.assert_allclose(vel, (ned(h) - ned(-h)) / (2 * h), atol=1e-7)
        np.testing.assert_allclose(acc, (ned(h) - 2 * ned(0.0) + ned(-h)) / (h * h), atol=1e-5)
