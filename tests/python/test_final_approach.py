"""The flight fixed to the deck, in the core, which the bridge flies: the final approach (FinalApproach, a line in
the turning deck's frame), the finish (Finish) and the go-around (go_around_step). Their feed-forward velocities and
accelerations are the derivatives of their positions (finite differences, on a moving, turning deck); a line flown
as told arrives at the desired angles at the box speed; the hold gate waits only where it should; the damping
opposes the UAV's velocity off its line; the finish goes down to the deck's centre along the approach's line; a
go-around flown as told reaches its retry point on the approach's line within its speed."""

from __future__ import annotations

import math

import numpy as np
import pytest

import landguide as lg


def test_turning_frame_velocity_and_acceleration_are_the_positions_derivatives() -> None:
    rng = np.random.default_rng(0)
    for _ in range(20):
        heading, w, w_dot = rng.uniform(-math.pi, math.pi), rng.uniform(-1, 1), rng.uniform(-1, 1)
        q, q_dot, q_ddot = rng.normal(size=(3, 2))

        def ned(t: float) -> np.ndarray:  # the point in NED at time t (heading and q along their Taylor series)
            a = heading + w * t + 0.5 * w_dot * t * t
            rot_t = np.array([[math.cos(a), -math.sin(a)], [math.sin(a), math.cos(a)]])
            return rot_t @ (q + q_dot * t + 0.5 * q_ddot * t * t)

        pos, vel, acc = lg.turning_frame_to_ned(heading, w, w_dot, q, q_dot, q_ddot)
        h = 1e-4
        np.testing.assert_allclose(pos, ned(0.0), atol=1e-12)
        np.testing.assert_allclose(vel, (ned(h) - ned(-h)) / (2 * h), atol=1e-7)
        np.testing.assert_allclose(acc, (ned(h) - 2 * ned(0.0) + ned(-h)) / (h * h), atol=1e-5)


def deck_at(d0: dict[str, float], t: float) -> lg.TargetEstimate:
    """The deck of estimate d0 moved on by t along its own rates (speed rate, turn rate and its rate constant)."""
    w, wd, v, vd = d0["alpha_t_dot"], d0["alpha_t_ddot"], d0["v_t"], d0["v_t_dot"]
    # position: integrate (v + vd s)(cos, sin)(alpha + w s + wd s^2 / 2) over [0, t] by Simpson's rule, finely
    s = np.linspace(0.0, t, 401) if t != 0 else np.zeros(1)
    a = d0["alpha_t"] + w * s + 0.5 * wd * s * s
    speed = v + vd * s
    n = e = 0.0
    if t != 0:
        weights = np.ones_like(s)
        weights[1:-1:2], weights[2:-1:2] = 4, 2
        n = float((weights * speed * np.cos(a)).sum() * (s[1] - s[0]) / 3)
        e = float((weights * speed * np.sin(a)).sum() * (s[1] - s[0]) / 3)
    return lg.TargetEstimate(north_m=d0["north_m"] + n, east_m=d0["east_m"] + e, v_t=v + vd * t,
                             alpha_t=d0["alpha_t"] + w * t + 0.5 * wd * t * t, v_t_dot=vd, alpha_t_dot=w + wd * t,
                             alpha_t_ddot=wd)


@pytest.mark.parametrize("seed", range(10))
def test_line_velocity_and_acceleration_are_the_positions_derivatives(seed: int) -> None:
    """The line's point at s(t) on a deck moving, speeding up and turning at a changing rate: its velocity and
    acceleration (what the bridge feeds forward) against central differences of its position in time."""
    rng = np.random.default_rng(seed)
    d0 = dict(north_m=float(rng.normal(0, 10)), east_m=float(rng.normal(0, 10)), v_t=float(rng.uniform(1, 6)),
              alpha_t=float(rng.uniform(-3, 3)), v_t_dot=float(rng.normal(0, 0.3)),
              alpha_t_dot=float(rng.normal(0, 0.3)), alpha_t_ddot=float(rng.normal(0, 0.2)))
    config = lg.FinalApproachConfig(theta_des=float(rng.uniform(0.3, 1.3)), zeta_des=float(rng.uniform(-3, 3)),
                                    shape=float(rng.choice([1.0, 2.0, 3.0])))
    final = lg.FinalApproach(config)
    deck = deck_at(d0, 0.0)
    rot, deck_pos, deck_vel, _ = lg.deck_frame(deck)
    bearing = rot @ lg.approach_bearing(config.zeta_des)  # the UAV 2-4 m out on the approach's side, off the line
    uav = deck_pos + np.array([*(float(rng.uniform(2, 4)) * bearing + rng.normal(0, 0.5, 2)), -float(rng.uniform(1, 3))])
    final.start(deck, uav, deck_vel + rng.normal(0, 1, 3))
    s_mid = final.s_box + 0.5 * (final.s0 - final.s_box)
    k = (final.v0 - config.speed_mps) / (final.s0 - final.s_box)
    speed = config.speed_mps + k * (s_mid - final.s_box)  # v(s) along the line, ds/dt = -v(s): s(t) exactly

    def s_of(t: float) -> float:  # ds/dt = -(v_f + k (s - s_box))
        if k == 0.0:
            return s_mid - config.speed_mps * t
        return final.s_box + (s_mid - final.s_box + config.speed_mps / k) * math.exp(-k * t) - config.speed_mps / k

    def pos(t: float) -> np.ndarray:
        return final.line_point(deck_at(d0, t), s_of(t))[0]

    assert abs((s_of(1e-6) - s_of(-1e-6)) / 2e-6 + speed) < 1e-6
    _, vel, acc = final.line_point(deck, s_mid)
    h = 1e-3
    np.testing.assert_allclose(vel, (pos(h) - pos(-h)) / (2 * h), atol=2e-6)
    np.testing.assert_allclose(acc, (pos(h) - 2 * pos(0.0) + pos(-h)) / (h * h), atol=2e-4)


@pytest.mark.parametrize("turn_rads", [0.0, 0.17, -0.3])
def test_a_line_followed_perfectly_arrives_at_the_desired_angles(turn_rads: float) -> None:
    """A UAV that flies each setpoint as told (a perfect autopilot), from 1.2 m off the line on a moving, turning
    deck: at the box it is at the desired azimuth and elevation relative to the deck, closing at the box speed, and
    the integral loop has had next to nothing to do."""
    zeta, theta = 2.0, 0.6
    config = lg.FinalApproachConfig(theta_des=theta, zeta_des=zeta)
    final = lg.FinalApproach(config)
    d0 = dict(north_m=5.0, east_m=-3.0, v_t=3.0, alpha_t=0.4, v_t_dot=0.0, alpha_t_dot=turn_rads, alpha_t_ddot=0.0)
    deck = deck_at(d0, 0.0)
    rot, deck_pos, deck_vel, _ = lg.deck_frame(deck)
    bearing = rot @ lg.approach_bearing(zeta)
    uav = deck_pos + np.array([*(3.5 * bearing + 1.2 * np.array([-bearing[1], bearing[0]])), -2.5])
    final.start(deck, uav, deck_vel)
    dt, t = 1.0 / 60.0, 0.0
    line = None
    while final.s > final.s_box:
        t += dt
        deck = deck_at(d0, t)
        if line is not None:  # flown as told: last cycle's setpoint carried on by its velocity and acceleration
            uav, uav_vel = line.pos_ned + line.vel_ned * dt + 0.5 * line.acc_ned * dt * dt, line.vel_ned + line.acc_ned * dt
        else:
            uav_vel = deck_vel
        line = final.step(deck, uav, uav_vel, dt)
        assert t < 60.0
    rel = line.pos_ned - np.array([deck.north_m, deck.east_m, 0.0])
    r_xy = math.hypot(rel[0], rel[1])
    # What we get: both angles within 1.2e-7 rad, the closing speed within 3e-5 m/s, the integral under 1e-6 m.
    assert abs(lg.wrap_angle(math.atan2(-rel[1], -rel[0]) - deck.alpha_t - zeta)) < 1e-6  # psi - alpha_t
    assert abs(math.atan2(-rel[2], r_xy) - theta) < 1e-6
    assert r_xy <= config.touchdown_r_xy_m + 1e-9 and abs(rel[2]) <= config.touchdown_r_z_m + 1e-9
    rel_v = line.vel_ned - lg.deck_frame(deck)[2]
    closing = -(rel_v @ rel) / np.linalg.norm(rel)
    assert abs(closing - config.speed_mps) < 1e-4, closing
    assert np.linalg.norm(final.integral_deck) < 1e-5


def gate_step(hold: lg.FinalHold, config: lg.FinalApproachConfig, err: np.ndarray | None, to_box_m: float,
              dt: float) -> lg.HoldEvent:
    """The gate as the final approach calls it: the error across the line (u: from behind, 45 deg up)."""
    u = np.array([-math.cos(math.pi / 4), 0.0, -math.sin(math.pi / 4)])
    across = 0.0 if err is None else float(np.linalg.norm(err - (err @ u) * u))
    return hold.update(config, err is not None, across, to_box_m, dt)


def test_final_hold_waits_for_the_uav_on_its_line_and_only_there() -> None:
    config, dt = lg.FinalApproachConfig(hold_m=0.6), 1.0 / 60.0  # off by default; its window is hold_m .. hold_min_m
    across = np.array([0.0, 0.04, 0.0])   # 4 cm to the side of the line
    u = np.array([-math.cos(math.pi / 4), 0.0, -math.sin(math.pi / 4)])
    # Far from the box, in its last hold_min_m, before any error, or off only along the line (which changes when the
    # box is reached, not its angles): no hold.
    for err, to_box in ((across, 1.0), (across, 0.1), (None, 0.45), (0.04 * u, 0.45)):
        hold = lg.FinalHold()
        for _ in range(60):
            assert gate_step(hold, config, err, to_box, dt) == lg.HoldEvent.Unchanged
        assert hold.closing == 1.0 and not hold.holding
    # Near the box and 4 cm across: the closing eases out over hold_ease_s and stays out.
    hold = lg.FinalHold()
    steps = int(round(config.hold_ease_s / dt))
    events = [gate_step(hold, config, across, 0.45, dt) for _ in range(steps // 2)]
    assert events[0] == lg.HoldEvent.Holding and set(events[1:]) == {lg.HoldEvent.Unchanged}
    assert hold.holding and 0.4 < hold.closing < 0.6
    for _ in range(steps):
        gate_step(hold, config, across, 0.45, dt)
    assert hold.closing == 0.0
    # 2 cm across: still over two thirds of hold_err_m (hysteresis), so still held; 1 cm: closing again.
    gate_step(hold, config, np.array([0.0, 0.02, 0.0]), 0.45, dt)
    assert hold.holding
    assert gate_step(hold, config, np.array([0.0, 0.01, 0.0]), 0.45, dt) == lg.HoldEvent.OnLineAgain
    for _ in range(2 * steps):
        gate_step(hold, config, np.array([0.0, 0.01, 0.0]), 0.45, dt)
    assert not hold.holding and hold.closing == 1.0
    # A UAV that never comes onto the line is held hold_max_s in all, then the approach goes on and says so.
    events = [gate_step(hold, config, across, 0.45, dt)
              for _ in range(int((config.hold_max_s + 2 * config.hold_ease_s) / dt) + 2)]
    assert hold.closing == 1.0 and hold.held_s >= config.hold_max_s
    assert events.count(lg.HoldEvent.HeldTooLong) == 1
    # A hold that eases past hold_min_m is let go: the approach never stops for good inside it.
    hold = lg.FinalHold()
    gate_step(hold, config, across, 0.31, dt)
    assert hold.holding
    assert gate_step(hold, config, across, 0.29, dt) == lg.HoldEvent.InsideHoldMin
    for _ in range(2 * steps):
        gate_step(hold, config, across, 0.29, dt)
    assert not hold.holding and hold.closing == 1.0


def test_final_track_kd_opposes_the_uavs_velocity_off_its_line() -> None:
    est = lg.TargetEstimate(t_s=0.0, north_m=0.0, east_m=0.0, v_t=3.0, alpha_t=0.3, v_t_dot=0.0,
                            alpha_t_dot=-0.17, alpha_t_ddot=0.0, age_s=0.0)
    uav_pos, uav_vel, change = np.array([-2.0, -1.0, -2.2]), np.array([3.0, 0.4, 0.2]), np.array([0.2, -0.1, 0.05])
    sent = {}
    for kd in (0.0, 0.5):
        lines = []
        for vel in (uav_vel, uav_vel + change):  # the same cycle, the UAV faster the second time
            final = lg.FinalApproach(lg.FinalApproachConfig(track_kd=kd))
            final.start(est, uav_pos, uav_vel)
            lines.append(final.step(est, uav_pos, vel, 1.0 / 60.0))
        sent[kd] = lines[0].vel_ned, lines[1].vel_ned
        np.testing.assert_allclose(lines[0].pos_ned, lines[1].pos_ned, atol=1e-12)
        np.testing.assert_allclose(lines[0].acc_ned, lines[1].acc_ned, atol=1e-12)
    # Without damping the velocity sent does not depend on the UAV's velocity within a cycle; with it, kd times the
    # change is taken off.
    np.testing.assert_allclose(sent[0.0][1] - sent[0.0][0], 0.0, atol=1e-12)
    np.testing.assert_allclose(sent[0.5][1] - sent[0.5][0], -0.5 * change, atol=1e-12)


def test_bad_input_is_refused_naming_the_field() -> None:
    with pytest.raises(lg.ConfigError) as info:
        lg.FinalApproach(lg.FinalApproachConfig(shape=0.5))
    assert info.value.field == "shape"
    for field, bad in (("theta_des", 2.0), ("speed_mps", 0.0), ("track_ki", -1.0), ("lead_s", 1.5),
                       ("hold_err_m", 0.0), ("track_int_max_m", math.nan)):
        check = lg.validate_final_approach_config(lg.FinalApproachConfig(**{field: bad}))
        assert (check.code, check.field) == (lg.Result.ErrorInvalidConfig, field)
    final = lg.FinalApproach()
    est = lg.TargetEstimate(v_t=1.0)
    with pytest.raises(RuntimeError, match="before start"):
        final.step(est, np.zeros(3), np.zeros(3), 0.01)
    with pytest.raises(ValueError, match="non-finite"):
        final.start(est, np.array([math.nan, 0, -2]), np.zeros(3))
    final.start(est, np.array([-3.0, 0, -3]), np.zeros(3))
    with pytest.raises(ValueError, match="negative dt_s"):
        final.step(est, np.zeros(3), np.zeros(3), -0.01)
    from landguide.bridge.options import FlyOptions
    options = FlyOptions()
    options.landing.final_approach.shape = 0.2
    with pytest.raises(ValueError, match=r"^landing\.final_approach\.shape: "):
        options.check()
    options = FlyOptions()
    options.landing.final_approach.lead_s = 2.0
    with pytest.raises(ValueError, match=r"^landing\.final_approach\.lead_s: "):
        options.check()


def test_finish_goes_down_to_the_centre_and_its_rates_are_the_positions_derivatives() -> None:
    """From 25 cm up and (0.2, -0.1) m off the centre in the deck's frame, on a moving, turning deck: the offset
    shrinks in proportion to the height (so the UAV keeps on along its approach line), the setpoint goes on 0.5 m
    into the deck so that the UAV presses onto it, and the velocity and acceleration sent are the derivatives of the
    position sent."""
    d0 = dict(north_m=3.0, east_m=-2.0, v_t=3.0, alpha_t=0.7, v_t_dot=0.1, alpha_t_dot=0.2, alpha_t_ddot=-0.05)
    deck = deck_at(d0, 0.0)
    rot, deck_pos, _, _ = lg.deck_frame(deck)
    offset = np.array([0.2, -0.1])
    finish = lg.Finish(lg.FinishConfig(descent_mps=0.3))
    finish.start(deck, np.array([*(deck_pos[:2] + rot @ offset), -0.25]))
    np.testing.assert_allclose(finish.offset_deck, offset, atol=1e-12)
    h, points = 1e-3, []
    for k in range(1, 1400):
        deck = deck_at(d0, k * h)
        sp = finish.step(deck, h)
        rot, deck_pos, _, _ = lg.deck_frame(deck)
        off = rot.T @ (sp.pos_ned[:2] - deck_pos[:2])
        expected_down = min(-0.25 + 0.3 * k * h, 0.5)
        assert abs(sp.pos_ned[2] - expected_down) < 1e-12
        np.testing.assert_allclose(off, offset * (expected_down / -0.25 if expected_down < 0 else 0.0), atol=1e-12)
        points.append(sp)
    for k in (100, 500):  # shrinking, with the deck turning: central differences of the position sent
        before, now, after = points[k - 1], points[k], points[k + 1]
        np.testing.assert_allclose(now.vel_ned, (after.pos_ned - before.pos_ned) / (2 * h), atol=1e-5)
        np.testing.assert_allclose(now.acc_ned, (after.pos_ned - 2 * now.pos_ned + before.pos_ned) / (h * h),
                                   atol=2e-3)
    assert finish.contact(np.array([0.0, 0.0, -0.04]), np.array([3.0, 0.0, 0.1]))
    assert not finish.contact(np.array([0.0, 0.0, -0.06]), np.array([3.0, 0.0, 0.1]))  # still above
    assert not finish.contact(np.array([0.0, 0.0, -0.04]), np.array([3.0, 0.0, 0.3]))  # still coming down fast


@pytest.mark.parametrize("turn_rads", [0.0, 0.2])
def test_a_go_around_flown_as_told_reaches_its_retry_point_within_its_speed(turn_rads: float) -> None:
    """From 0.3 m above the deck's centre: the retry point is back_m out on the approach's bearing and back_m
    tan(theta_des) up; the UAV climbs first (its horizontal speed scaled down below 2 m), never goes faster than
    speed_mps relative to the point, and is within 1 m of it in bounded time."""
    config = lg.GoAroundConfig(theta_des=0.6, zeta_des=2.0, back_m=6.0, climb_m=5.0, speed_mps=3.0)
    d0 = dict(north_m=3.0, east_m=-2.0, v_t=3.0, alpha_t=0.7, v_t_dot=0.0, alpha_t_dot=turn_rads, alpha_t_ddot=0.0)
    deck = deck_at(d0, 0.0)
    rot, deck_pos, _, _ = lg.deck_frame(deck)
    point = lg.go_around_point(config, deck)
    np.testing.assert_allclose(point[:2] - deck_pos[:2], 6.0 * rot @ lg.approach_bearing(2.0), atol=1e-12)
    assert abs(-point[2] - 5.0) < 1e-12  # 6 tan(0.6) = 4.1 m, so climb_m
    steep = lg.go_around_point(lg.GoAroundConfig(theta_des=1.5, back_m=6.0), deck)
    assert abs(-steep[2] - 6.0 * math.tan(math.radians(80.0))) < 1e-9  # the elevation held to 80 deg
    uav = deck_pos + np.array([0.0, 0.0, -0.3])
    dt, t = 0.02, 0.0
    first = lg.go_around_step(config, deck, uav)
    assert not first[0] and first[1][2] == -1.5  # climbing at its most
    rel_first = first[1][:2] - lg.deck_frame(deck)[2][:2]
    assert np.linalg.norm(rel_first) <= 3.0 * 0.15 + 1e-9 + abs(turn_rads) * 6.0  # slowed while low
    while True:
        deck = deck_at(d0, t)
        reached, vel, _ = lg.go_around_step(config, deck, uav)
        if reached:
            break
        point_vel = (lg.go_around_point(config, deck_at(d0, t + 1e-4)) -
                     lg.go_around_point(config, deck_at(d0, t - 1e-4))) / 2e-4
        assert np.linalg.norm(vel[:2] - point_vel[:2]) <= 3.0 + 1e-6
        assert -1.5 <= vel[2] <= 1.0
        uav = uav + vel * dt
        t += dt
        assert t < 30.0
    assert np.linalg.norm(lg.go_around_point(config, deck) - uav) < 1.0


def test_the_retry_point_comes_in_on_a_tight_turn_to_what_the_autopilot_can_ride() -> None:
    """Riding at range r from a deck turning at w (w' its rate) asks r sqrt(w^4 + w'^2) more acceleration than the
    deck's: the retry point is held to where that is reach_share of the autopilot's reach, within
    [min_back_m, back_m], on the approach's line (its height r tan(theta_des), at least climb_m)."""
    config = lg.GoAroundConfig(theta_des=math.pi / 4, zeta_des=math.pi / 2, back_m=6.0, climb_m=3.0,
                               reach_share=0.25, min_back_m=2.5)
    d0 = dict(north_m=1.0, east_m=2.0, v_t=4.0, alpha_t=0.3, v_t_dot=0.0, alpha_t_dot=0.0, alpha_t_ddot=0.0)
    assert lg.go_around_range(config, deck_at(d0, 0.0), 2.5) == 6.0  # not turning
    tight = deck_at({**d0, "alpha_t_dot": 0.37}, 0.0)  # 21 deg/s
    assert lg.go_around_range(config, tight) == 6.0  # no reach given: back_m
    r = lg.go_around_range(config, tight, 2.5)
    assert r * 0.37**2 == pytest.approx(0.25 * 2.5) and 2.5 < r < 6.0
    changing = deck_at({**d0, "alpha_t_dot": 0.37, "alpha_t_ddot": 0.2}, 0.0)
    assert lg.go_around_range(config, changing, 2.5) * math.hypot(0.37**2, 0.2) == pytest.approx(0.625)
    assert lg.go_around_range(config, deck_at({**d0, "alpha_t_dot": 1.5}, 0.0), 2.5) == 2.5  # min_back_m
    rot, deck_pos, _, _ = lg.deck_frame(tight)
    point = lg.go_around_point(config, tight, 2.5)
    np.testing.assert_allclose(point[:2] - deck_pos[:2], r * rot @ lg.approach_bearing(math.pi / 2), atol=1e-12)
    assert -point[2] == pytest.approx(max(3.0, r))  # on the 45 deg line above climb_m
    # the flight to it goes to the nearer point
    reached, _, _ = lg.go_around_step(config, tight, point, 2.5)
    assert reached and not lg.go_around_step(config, tight, point)[0]  # 6 m out without the reach
    for field, kwargs in (("reach_share", dict(reach_share=0.0)), ("reach_share", dict(reach_share=1.5)),
                          ("min_back_m", dict(min_back_m=7.0)), ("min_back_m", dict(min_back_m=-1.0))):
        check = lg.validate_go_around_config(lg.GoAroundConfig(**kwargs))
        assert (check.code, check.field) == (lg.Result.ErrorInvalidConfig, field)
    with pytest.raises(ValueError, match="reach_xy_mps2"):
        lg.go_around_step(config, tight, point, 0.0)


def test_a_line_begun_at_rest_closes_at_its_least_speed() -> None:
    """A retry begins at rest relative to the deck: the line's closing speed where it begins is min_speed_mps, not
    the box's speed_mps (8 m at 0.2 m/s would take 40 s)."""
    deck = lg.TargetEstimate(north_m=0.0, east_m=0.0, v_t=3.0, alpha_t=0.0)
    config = lg.FinalApproachConfig(theta_des=math.pi / 4, zeta_des=0.0)
    start = np.array([-5.0, 0.0, -5.0])
    at_rest = np.array([3.0, 0.0, 0.0])  # the deck's velocity
    line = lg.FinalApproach(config)
    line.start(deck, start, at_rest)
    assert line.v0 == pytest.approx(config.speed_mps)
    line.start(deck, start, at_rest, min_speed_mps=1.0)
    assert line.v0 == pytest.approx(1.0)
    line.start(deck, start, at_rest + np.array([1.5, 0.0, 1.5]), min_speed_mps=1.0)  # closing faster already
    assert line.v0 == pytest.approx(1.5 * math.sqrt(2.0))
    for bad in (-0.1, math.nan, math.inf):
        with pytest.raises(ValueError, match="min_speed_mps"):
            line.start(deck, start, at_rest, min_speed_mps=bad)


def test_finish_and_go_around_refuse_bad_input_naming_the_field() -> None:
    with pytest.raises(lg.ConfigError) as info:
        lg.Finish(lg.FinishConfig(descent_mps=0.0))
    assert info.value.field == "descent_mps"
    check = lg.validate_go_around_config(lg.GoAroundConfig(back_m=math.nan))
    assert (check.code, check.field) == (lg.Result.ErrorInvalidConfig, "back_m")
    with pytest.raises(lg.ConfigError, match="theta_des"):
        lg.go_around_step(lg.GoAroundConfig(theta_des=2.0), lg.TargetEstimate(), np.zeros(3))
    with pytest.raises(ValueError, match="non-finite"):
        lg.go_around_step(lg.GoAroundConfig(), lg.TargetEstimate(), np.array([0.0, math.inf, -3.0]))
    finish = lg.Finish()
    with pytest.raises(RuntimeError, match="before start"):
        finish.step(lg.TargetEstimate(), 0.01)
    with pytest.raises(ValueError, match="non-finite"):
        finish.start(lg.TargetEstimate(alpha_t=math.nan), np.zeros(3))
