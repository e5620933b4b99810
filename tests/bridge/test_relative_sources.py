"""The relative sources (bridge/relative.py) on MAVLink messages as a camera, an IR beacon or an RTK pair sends them:
each frame the autopilots accept turned into the deck's position (the UAV's measured position at the fix's time plus
the vector), and every bad message refused and counted by name, never a fix."""

from __future__ import annotations

import math
import os

import numpy as np
import pytest

os.environ.setdefault("MAVLINK20", "1")
from pymavlink.dialects.v20 import ardupilotmega as mavlink2  # noqa: E402

from landguide.bridge.relative import LandingTargetSource, RtkBaselineSource, UavHistory, body_to_ned  # noqa: E402
from landguide.bridge.targets import TargetFix  # noqa: E402

ML = mavlink2
Q = [1.0, 0.0, 0.0, 0.0]


class Uav:
    """The UAV's measured history: moving north at 3 m/s from (10, 5, -8), level, yawed 90 deg, from t = 0 to 5 s."""

    def __init__(self, roll: float = 0.0, pitch: float = 0.0, yaw: float = math.pi / 2) -> None:
        self.history = UavHistory()
        for k in range(251):
            t = 0.02 * k
            self.history.add_position(t, np.array([10.0 + 3.0 * t, 5.0, -8.0]), np.array([3.0, 0.0, 0.0]))
            self.history.add_attitude(t, roll, pitch, yaw)

    @staticmethod
    def at(t: float) -> np.ndarray:
        return np.array([10.0 + 3.0 * t, 5.0, -8.0])


def message(make: str, *fields: object, src: tuple[int, int] = (1, 100)) -> object:
    """A message as received: encoded by a sender with src's sysid/compid, parsed again."""
    sender = ML.MAVLink(None, srcSystem=src[0], srcComponent=src[1])
    buf = getattr(sender, f"{make}_encode")(*fields).pack(sender)
    return ML.MAVLink(None).decode(bytearray(buf))


def landing_target(frame: int, *, angles: tuple[float, float] = (0.0, 0.0), distance: float = 0.0,
                   xyz: tuple[float, float, float] | None = None, time_usec: int = 0, src: tuple[int, int] = (1, 100)
                   ) -> object:
    x, y, z = xyz or (0.0, 0.0, 0.0)
    return message("landing_target", time_usec, 0, frame, angles[0], angles[1], distance, 0.0, 0.0, x, y, z, Q,
                   ML.LANDING_TARGET_TYPE_VISION_FIDUCIAL, 1 if xyz is not None else 0, src=src)


def camera(uav: Uav, **kw: object) -> LandingTargetSource:
    source = LandingTargetSource(latency_s=0.1, **kw)  # type: ignore[arg-type]
    source.attach(uav)
    return source


def one_fix(source: LandingTargetSource | RtkBaselineSource, msg: object, now_s: float = 3.0) -> TargetFix:
    source.offer(msg, now_s, None)
    fixes = source.poll(now_s, None)
    assert len(fixes) == 1, (source.refused, source.last_error)
    return fixes[0]


def test_angles_in_body_frd_are_arducopters_convention_rotated_by_the_attitude() -> None:
    """The vector (-tan(angle_y), tan(angle_x), 1) in the body frame, times the distance, rotated by ATTITUDE at the
    fix's time (received 3.0 s, 0.1 s of latency: the UAV's position at 2.9 s)."""
    uav = Uav(roll=0.1, pitch=-0.05)
    source = camera(uav)
    body = np.array([2.0, -1.0, 8.0])  # forward, left, down
    ax, ay = math.atan2(body[1], body[2]), math.atan2(-body[0], body[2])
    fix = one_fix(source, landing_target(ML.MAV_FRAME_BODY_FRD, angles=(ax, ay), distance=float(np.linalg.norm(body))))
    deck = Uav.at(2.9) + body_to_ned(0.1, -0.05, math.pi / 2) @ body
    assert fix.relative and fix.age_s == pytest.approx(0.1)
    assert (fix.north_m, fix.east_m) == pytest.approx((deck[0], deck[1]), abs=1e-6)
    assert fix.pos_sigma_m == pytest.approx(0.01 + 0.005 * np.linalg.norm(body))


def test_positions_in_each_accepted_frame() -> None:
    uav = Uav()
    source = camera(uav)
    at = Uav.at(2.9)
    # BODY_FRD x/y/z: yawed 90 deg, forward is east
    fix = one_fix(source, landing_target(ML.MAV_FRAME_BODY_FRD, xyz=(2.0, 1.0, 8.0), distance=8.3))
    assert (fix.north_m, fix.east_m) == pytest.approx((at[0] - 1.0, at[1] + 2.0), abs=1e-9)
    # LOCAL_FRD: yaw only (ArduPilot: rotate_xy by the delayed yaw)
    fix = one_fix(source, landing_target(ML.MAV_FRAME_LOCAL_FRD, xyz=(2.0, 1.0, 8.0), distance=8.3))
    assert (fix.north_m, fix.east_m) == pytest.approx((at[0] - 1.0, at[1] + 2.0), abs=1e-9)
    # LOCAL_OFFSET_NED: a NED vector
    fix = one_fix(source, landing_target(ML.MAV_FRAME_LOCAL_OFFSET_NED, xyz=(2.0, 1.0, 8.0), distance=8.3))
    assert (fix.north_m, fix.east_m) == pytest.approx((at[0] + 2.0, at[1] + 1.0), abs=1e-9)
    # LOCAL_NED (PX4's): the deck's position in the local frame, as sent
    fix = one_fix(source, landing_target(ML.MAV_FRAME_LOCAL_NED, xyz=(31.0, -4.0, 0.0), distance=9.0))
    assert (fix.north_m, fix.east_m) == (31.0, -4.0) and fix.relative
    assert not source.refused


def test_time_usec_puts_the_fix_on_the_senders_clock() -> None:
    """A camera stamping its messages: the fix's time from its stamps (the least delay seen), not its reception."""
    uav = Uav()
    source = camera(uav)
    for k in range(5):  # stamps 1.0..1.4 s of the camera's clock, received 2.0 s later (one of them 0.3 s late)
        sent = 1.0 + 0.1 * k
        msg = landing_target(ML.MAV_FRAME_LOCAL_OFFSET_NED, xyz=(1.0, 0.0, 5.0), distance=5.1,
                             time_usec=int(sent * 1e6))
        source.offer(msg, sent + 2.0 + (0.3 if k == 3 else 0.0), None)
    fixes = source.poll(4.0, None)
    assert [f.time_s for f in fixes] == pytest.approx([3.0, 3.1, 3.2, 3.3, 3.4], abs=1e-3)


BAD = [
    ("not_finite", dict(frame=ML.MAV_FRAME_BODY_FRD, angles=(math.nan, 0.0), distance=5.0)),
    ("not_finite", dict(frame=ML.MAV_FRAME_BODY_FRD, xyz=(1.0, math.inf, 5.0), distance=5.0)),
    ("frame", dict(frame=ML.MAV_FRAME_GLOBAL, xyz=(1.0, 0.0, 5.0), distance=5.0)),
    ("frame", dict(frame=ML.MAV_FRAME_BODY_NED, angles=(0.1, 0.0), distance=5.0)),
    ("frame", dict(frame=ML.MAV_FRAME_LOCAL_NED, angles=(0.1, 0.0), distance=5.0)),
    ("range", dict(frame=ML.MAV_FRAME_BODY_FRD, angles=(0.1, 0.0), distance=1e6)),
    ("range", dict(frame=ML.MAV_FRAME_LOCAL_OFFSET_NED, xyz=(3e5, 0.0, 5.0), distance=5.0)),
    ("range", dict(frame=ML.MAV_FRAME_LOCAL_NED, xyz=(1e9, 0.0, 0.0), distance=5.0)),
    ("no_distance", dict(frame=ML.MAV_FRAME_BODY_FRD, angles=(0.1, 0.0), distance=0.0)),
    ("angle", dict(frame=ML.MAV_FRAME_BODY_FRD, angles=(2.0, 0.0), distance=5.0)),
]


@pytest.mark.parametrize(("name", "kw"), BAD, ids=[f"{n}-{i}" for i, (n, _) in enumerate(BAD)])
def test_bad_landing_targets_are_refused_by_name(name: str, kw: dict) -> None:  # type: ignore[type-arg]
    source = camera(Uav())
    source.offer(landing_target(**kw), 3.0, None)
    assert source.poll(3.0, None) == []
    assert source.refused == {name: 1} and source.last_error.startswith(name), source.last_error


def test_a_fix_without_the_uavs_state_at_its_time_is_refused() -> None:
    source = camera(Uav())
    source.offer(landing_target(ML.MAV_FRAME_BODY_FRD, angles=(0.1, 0.0), distance=5.0), 9.0, None)  # history to 5 s
    source.offer(landing_target(ML.MAV_FRAME_LOCAL_OFFSET_NED, xyz=(1.0, 0.0, 5.0), distance=5.1), 9.0, None)
    assert source.poll(9.0, None) == []
    assert source.refused == {"no_attitude": 1, "no_uav_position": 1}


def test_the_autopilots_own_landing_target_is_not_a_measurement() -> None:
    """PX4 streams its estimator's target as LANDING_TARGET from the autopilot: on the autopilot's link it is left
    alone unless that component is asked for."""
    source = camera(Uav())
    source.offer(landing_target(ML.MAV_FRAME_LOCAL_NED, xyz=(31.0, -4.0, 0.0), distance=9.0, src=(1, 1)), 3.0, None)
    assert source.poll(3.0, None) == [] and not source.refused
    other = camera(Uav(), compid=1)
    other.offer(landing_target(ML.MAV_FRAME_LOCAL_NED, xyz=(31.0, -4.0, 0.0), distance=9.0, src=(1, 1)), 3.0, None)
    assert len(other.poll(3.0, None)) == 1


def gps_rtk(baseline_mm: tuple[int, int, int], coords: int = 1, accuracy: int = 20, hypotheses: int = 1,
            time_ms: int = 0) -> object:
    return message("gps_rtk", time_ms, 0, 0, 0, 0, 5, 20, coords, *baseline_mm, accuracy, hypotheses, src=(1, 220))


def test_rtk_baseline_from_the_deck_base_to_the_uav_rover() -> None:
    uav = Uav()
    source = RtkBaselineSource(latency_s=0.1)
    source.attach(uav)
    fix = one_fix(source, gps_rtk((-12345, 6789, 8000)))  # deck -> UAV: the deck is 12.345 m north, 6.789 m west
    at = Uav.at(2.9)
    assert (fix.north_m, fix.east_m) == pytest.approx((at[0] + 12.345, at[1] - 6.789), abs=1e-9)
    assert fix.pos_sigma_m == pytest.approx(0.02) and fix.relative
    rover_on_deck = RtkBaselineSource(latency_s=0.1, base="uav")
    rover_on_deck.attach(uav)
    fix = one_fix(rover_on_deck, gps_rtk((-12345, 6789, 8000)))
    assert (fix.north_m, fix.east_m) == pytest.approx((at[0] - 12.345, at[1] + 6.789), abs=1e-9)


@pytest.mark.parametrize(("name", "kw"), [("coords", dict(coords=0)), ("float_solution", dict(hypotheses=4)),
                                          ("range", dict(baseline_mm=(2_000_000_000, 0, 0))),
                                          ("accuracy", dict(accuracy=5000))])
def test_bad_rtk_baselines_are_refused_by_name(name: str, kw: dict) -> None:  # type: ignore[type-arg]
    source = RtkBaselineSource()
    source.attach(Uav())
    source.offer(gps_rtk(**{"baseline_mm": (1000, 0, 0), **kw}), 3.0, None)
    assert source.poll(3.0, None) == []
    assert source.refused == {name: 1}, source.last_error
