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


class _Events:
    def __init__(self) -> None:
        self.events: list[str] = []

    def event(self, t_s: float, kind: str, text: str) -> None:
        self.events.append(text)


class _GateHost:
    """What Bridge._hold_gate reads of the bridge: its options, its record and its clock."""

    def __init__(self) -> None:
        from landguide.bridge.fly import FlyOptions
        self.o = FlyOptions(final_hold_m=0.6)  # off by default; its window is final_hold_m .. final_hold_min_m
        self.record = _Events()
        self.start_s = 0.0

    def now(self) -> float:
        return 1.0


def _final(err: np.ndarray, s_past_box_m: float) -> dict:  # type: ignore[type-arg]
    u = np.array([-math.cos(math.pi / 4), 0.0, -math.sin(math.pi / 4)])  # from behind, 45 deg up
    return {"u": u, "s": 0.42 + s_past_box_m, "s_box": 0.42, "err": err, "closing": 1.0, "holding": False,
            "held_s": 0.0}


def test_final_hold_waits_for_the_uav_on_its_line_and_only_there() -> None:
    from landguide.bridge.fly import Bridge
    host, dt = _GateHost(), 1.0 / 60.0
    across = np.array([0.0, 0.04, 0.0])   # 4 cm to the side of the line
    # Far from the box, in its last final_hold_min_m, or off only along the line (which changes when the box is
    # reached, not its angles): no hold.
    for final in (_final(across, 1.0), _final(across, 0.1), _final(0.04 * _final(across, 0.45)["u"], 0.45)):
        for _ in range(60):
            Bridge._hold_gate(host, final, dt)  # type: ignore[arg-type]
        assert final["closing"] == 1.0 and not final["holding"]
    # Near the box and 4 cm across: the closing eases out over final_hold_ease_s and stays out.
    final = _final(across, 0.45)
    steps = int(round(host.o.final_hold_ease_s / dt))
    for _ in range(steps // 2):
        Bridge._hold_gate(host, final, dt)  # type: ignore[arg-type]
    assert final["holding"] and 0.4 < final["closing"] < 0.6
    for _ in range(steps):
        Bridge._hold_gate(host, final, dt)  # type: ignore[arg-type]
    assert final["closing"] == 0.0
    # 2 cm across: still over two thirds of final_hold_err_m (hysteresis), so still held; 1 cm: closing again.
    final["err"] = np.array([0.0, 0.02, 0.0])
    Bridge._hold_gate(host, final, dt)  # type: ignore[arg-type]
    assert final["holding"]
    final["err"] = np.array([0.0, 0.01, 0.0])
    for _ in range(2 * steps):
        Bridge._hold_gate(host, final, dt)  # type: ignore[arg-type]
    assert not final["holding"] and final["closing"] == 1.0
    # A UAV that never comes onto the line is held final_hold_max_s in all, then the approach goes on and says so.
    final["err"] = across
    for _ in range(int((host.o.final_hold_max_s + 2 * host.o.final_hold_ease_s) / dt) + 2):
        Bridge._hold_gate(host, final, dt)  # type: ignore[arg-type]
    assert final["closing"] == 1.0 and final["held_s"] >= host.o.final_hold_max_s
    assert any("the most allowed" in e for e in host.record.events), host.record.events
    # A hold that eases past final_hold_min_m is let go: the approach never stops for good inside it.
    final = _final(across, 0.31)
    Bridge._hold_gate(host, final, dt)  # type: ignore[arg-type]
    assert final["holding"]
    final["s"] = final["s_box"] + 0.29
    for _ in range(2 * steps):
        Bridge._hold_gate(host, final, dt)  # type: ignore[arg-type]
    assert not final["holding"] and final["closing"] == 1.0


class _FinalHost(_GateHost):
    """What Bridge.final_start and final_step read of the bridge: the UAV's measured state besides the gate's."""
    from landguide.bridge.fly import Bridge as _B
    final_start, final_step, _line_point, _hold_gate = _B.final_start, _B.final_step, _B._line_point, _B._hold_gate
    _deck_frame, _line_speed = _B.__dict__["_deck_frame"], _B.__dict__["_line_speed"]
    _approach_bearing = _B.__dict__["_approach_bearing"]

    def __init__(self, kd: float) -> None:
        from landguide.bridge.fly import FlyOptions
        super().__init__()
        self.o = FlyOptions(final_track_kd=kd)
        self.uav_pos = self.uav_pos_c = np.array([-2.0, -1.0, -2.2])
        self.uav_vel = np.array([3.0, 0.4, 0.2])


def test_final_track_kd_opposes_the_uavs_velocity_off_its_line() -> None:
    from landguide.bridge.estimator import TargetEstimate
    est = TargetEstimate(t_s=0.0, north_m=0.0, east_m=0.0, v_t=3.0, alpha_t=0.3, v_t_dot=0.0,
                         alpha_t_dot=-0.17, alpha_t_ddot=0.0, age_s=0.0)
    import copy
    sent = {}
    for kd in (0.0, 0.5):
        host = _FinalHost(kd)
        final = host.final_start(est)  # type: ignore[arg-type]
        again = copy.deepcopy(final)
        pos, vel, acc = host.final_step(final, est, 1.0 / 60.0)  # type: ignore[arg-type]
        host.uav_vel = host.uav_vel + np.array([0.2, -0.1, 0.05])  # the same cycle, the UAV faster than before
        pos2, vel2, acc2 = host.final_step(again, est, 1.0 / 60.0)  # type: ignore[arg-type]
        sent[kd] = vel, vel2
        np.testing.assert_allclose(pos, pos2, atol=1e-12)
        np.testing.assert_allclose(acc, acc2, atol=1e-12)
    # Without damping the velocity sent does not depend on the UAV's velocity within a cycle; with it, kd times the
    # change is taken off.
    np.testing.assert_allclose(sent[0.0][1] - sent[0.0][0], 0.0, atol=1e-12)
    np.testing.assert_allclose(sent[0.5][1] - sent[0.5][0], -0.5 * np.array([0.2, -0.1, 0.05]), atol=1e-12)
