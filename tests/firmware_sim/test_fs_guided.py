"""GUIDED setpoints: velocity steps (LOCAL_NED, BODY_NED), position targets, setpoints outside GUIDED, the
GUID_TIMEOUT stop, and the POSITION_TARGET_LOCAL_NED echo."""

from __future__ import annotations

import math

import pytest

SPEEDUP = 10.0


@pytest.fixture
def hover(fsim):
    """A copter hovering at 10 m in GUIDED, LOCAL_POSITION_NED at 50 Hz and ATTITUDE at 20 Hz."""
    sim = fsim(speedup=SPEEDUP)
    sim.takeoff(10.0)
    sim.request(32, 50)
    sim.request(30, 20)
    sim.sleep(0.5)
    return sim


def step_response(sim, frame, mask, vel, duration, yaw_rate=0.0):
    """Send `vel` at 10 Hz for `duration` simulated s; (t since first setpoint, LOCAL_POSITION_NED) samples."""
    first = []

    def tick(t):
        if not first:
            first.append(t)
        sim.setpoint(frame, mask, vel=vel, yaw_rate=yaw_rate)
    got = sim.collect(duration, tick=tick, tick_s=0.1)
    return [(t - first[0], m) for t, m in got if m.get_type() == "LOCAL_POSITION_NED"]


def test_velocity_step_local_ned(hover, consts):
    sim = hover
    p0 = sim.must("LOCAL_POSITION_NED")
    samples = step_response(sim, 1, consts.MASK_VEL, (2.0, 0.0, 0.0), 5.0)
    assert len(samples) > 100
    t90 = next((t for t, p in samples if p.vx >= 1.8), None)
    assert t90 is not None, f"never reached 1.8 m/s; last vx {samples[-1][1].vx:.2f}"
    assert 0.4 <= t90 <= 2.5, f"90 % of 2 m/s after {t90:.2f} simulated s (SITL 1.2-1.9 s)"
    p1 = samples[-1][1]
    assert 6.0 < p1.x - p0.x < 11.0, f"moved {p1.x - p0.x:.2f} m north in 5 s (SITL 8.3-8.4)"
    assert abs(p1.y - p0.y) < 1.0
    assert max(abs(p.z - p0.z) for _, p in samples) < 1.0, "altitude not held"
    assert 1.8 < p1.vx < 2.2 and abs(p1.vy) < 0.2
    st = sim.state()
    assert 1.7 < st["vel_ned"][0] < 2.3, st["vel_ned"]


def test_velocity_step_down_and_east(hover, consts):
    sim = hover
    samples = step_response(sim, 1, consts.MASK_VEL, (0.0, -1.5, 0.5), 4.0)
    p = samples[-1][1]
    assert -1.7 < p.vy < -1.3 and abs(p.vx) < 0.25, (p.vx, p.vy)
    assert 0.3 < p.vz < 0.7, f"vz {p.vz} for a 0.5 m/s descent"


def yaw_to(sim, consts, yaw, timeout=10.0):
    def tick(t):
        sim.setpoint(1, consts.MASK_VEL_YAW, vel=(0, 0, 0), yaw=yaw)
    a = sim.run(timeout, tick=tick, tick_s=0.1,
                until=lambda m: m.get_type() == "ATTITUDE" and m.get_srcSystem() == 1
                and abs(math.remainder(m.yaw - yaw, 2 * math.pi)) < math.radians(3))
    assert a is not None, "yaw target not reached"
    sim.run(1.0, tick=tick, tick_s=0.1)


def test_velocity_step_body_ned_rotates_by_yaw(hover, consts):
    sim = hover
    yaw_to(sim, consts, math.pi / 2)
    att = sim.must("ATTITUDE")
    assert abs(math.remainder(att.yaw - math.pi / 2, 2 * math.pi)) < math.radians(5)
    samples = step_response(sim, 8, consts.MASK_VEL_YAWRATE, (2.0, 0.0, 0.0), 4.0)
    t90 = next((t for t, p in samples if p.vy >= 1.8), None)
    assert t90 is not None and t90 <= 2.5, f"forward at yaw 90 deg should be east; t90 {t90}"
    p = samples[-1][1]
    assert p.vy > 1.8 and abs(p.vx) < 0.3, f"BODY_NED forward at yaw 90 deg gave vn {p.vx:.2f}, ve {p.vy:.2f}"
    # right (body y) at yaw 90 deg is south
    samples = step_response(sim, 8, consts.MASK_VEL_YAWRATE, (0.0, 1.5, 0.0), 4.0)
    p = samples[-1][1]
    assert p.vx < -1.3 and abs(p.vy) < 0.3, f"BODY_NED right at yaw 90 deg gave vn {p.vx:.2f}, ve {p.vy:.2f}"


def test_position_target_local_ned(hover, consts):
    sim = hover
    p0 = sim.must("LOCAL_POSITION_NED")
    target = (p0.x + 12.0, p0.y - 6.0, -14.0)
    sim.run(25.0, tick=lambda t: sim.setpoint(1, consts.MASK_POS, pos=target), tick_s=1.0)
    p = sim.must("LOCAL_POSITION_NED")
    err = math.dist((p.x, p.y, p.z), target)
    assert err < 1.0, f"position target missed by {err:.2f} m: {p.x:.2f},{p.y:.2f},{p.z:.2f} vs {target}"
    assert math.hypot(p.vx, p.vy) < 0.4


def test_position_target_local_offset_ned(hover, consts):
    sim = hover
    p0 = sim.must("LOCAL_POSITION_NED")
    sim.setpoint(7, consts.MASK_POS, pos=(0.0, 8.0, 0.0))       # 8 m east of where it is
    sim.sleep(15.0)
    p = sim.must("LOCAL_POSITION_NED")
    assert abs(p.y - p0.y - 8.0) < 1.0 and abs(p.x - p0.x) < 1.0 and abs(p.z - p0.z) < 1.0, \
        (p.x - p0.x, p.y - p0.y, p.z - p0.z)


def test_position_target_body_offset_ned(hover, consts):
    sim = hover
    yaw_to(sim, consts, math.pi / 2)
    p0 = sim.must("LOCAL_POSITION_NED")
    sim.setpoint(9, consts.MASK_POS, pos=(6.0, 0.0, 0.0))       # 6 m ahead = east at yaw 90 deg
    sim.sleep(15.0)
    p = sim.must("LOCAL_POSITION_NED")
    assert abs(p.y - p0.y - 6.0) < 1.0 and abs(p.x - p0.x) < 1.0, (p.x - p0.x, p.y - p0.y)


@pytest.mark.parametrize("mode", [5, 17, 2])
def test_setpoints_ignored_outside_guided(hover, consts, mode):
    sim = hover
    assert sim.set_mode(mode)
    sim.sleep(1.0)
    p0 = sim.must("LOCAL_POSITION_NED")
    samples = step_response(sim, 1, consts.MASK_VEL, (2.0, 0.0, 0.0), 3.0)
    vmax = max(math.hypot(p.vx, p.vy) for _, p in samples)
    p1 = samples[-1][1]
    assert vmax < 0.4, f"moved at {vmax:.2f} m/s on setpoints in mode {mode}"
    assert math.hypot(p1.x - p0.x, p1.y - p0.y) < 1.0
    # back in GUIDED the same setpoints work
    assert sim.set_mode(consts.GUIDED)
    samples = step_response(sim, 1, consts.MASK_VEL, (2.0, 0.0, 0.0), 3.0)
    assert samples[-1][1].vx > 1.7


def stop_profile(sim, consts, after_s):
    """2 m/s north for 3 s, then nothing: (t since the last setpoint, horizontal speed) for `after_s` s."""
    sent = []

    def tick(t):
        sim.setpoint(1, consts.MASK_VEL, vel=(2.0, 0.0, 0.0))
        sent.append(sim.t())
    sim.run(3.0, tick=tick, tick_s=0.1)
    t_last = sent[-1]
    got = sim.collect(after_s)
    # Each sample at the simulated time firmware_sim stamped it (time_boot_ms; no reboot here, so it is t_s), not when
    # this client read it: a stall of the client's, times the speedup, would shift the reading by tenths of a second.
    return [(m.time_boot_ms / 1000.0 - t_last, math.hypot(m.vx, m.vy), m.vx) for _, m in got
            if m.get_type() == "LOCAL_POSITION_NED"]


def brake_time(prof):
    return next((t for t, v, _ in prof if t > 0 and v < 1.5), None)


def test_guid_timeout_keeps_velocity_then_stops(hover, consts):
    prof = stop_profile(hover, consts, 7.0)
    kept = [v for t, v, _ in prof if 0.3 < t < 2.5]
    assert kept and min(kept) > 1.7, f"velocity not kept before GUID_TIMEOUT: min {min(kept or [0]):.2f}"
    tb = brake_time(prof)
    assert tb is not None and 2.7 < tb < 4.5, f"braking began {tb} s after the last setpoint (GUID_TIMEOUT 3 s)"
    # ArduCopter brakes to a hover where it stops: it does not fly back to where the timeout struck
    back = min(vn for t, _, vn in prof if t > tb)
    assert back > -0.25, f"flew back south at {-back:.2f} m/s after braking (SITL: brakes to a hover)"
    late = [v for t, v, _ in prof if t > 6.5]
    assert late and max(late) < 0.3, f"still moving {max(late or [9]):.2f} m/s 6.5 s after the last setpoint"


def test_guid_timeout_param_takes_effect(hover, consts, ml):
    sim = hover
    sim.mav.mav.param_set_send(1, 1, b"GUID_TIMEOUT", 1.0, ml.MAV_PARAM_TYPE_REAL32)
    pv = sim.must("PARAM_VALUE", 3, cond=lambda p: p.param_id == "GUID_TIMEOUT")
    assert abs(pv.param_value - 1.0) < 1e-6
    prof = stop_profile(sim, consts, 5.0)
    tb = brake_time(prof)
    assert tb is not None and 0.7 < tb < 2.3, f"braking began {tb} s after the last setpoint (GUID_TIMEOUT 1 s)"
    late = [v for t, v, _ in prof if t > 4.5]
    assert late and max(late) < 0.3, f"still moving {max(late or [9]):.2f} m/s 4.5 s after the last setpoint"


def test_position_target_local_ned_echo(hover, consts):
    sim = hover
    sim.request(85, 10)

    def tick(t):
        sim.setpoint(1, consts.MASK_VEL, vel=(1.5, -0.5, 0.2))
    sim.run(1.5, tick=tick, tick_s=0.1)
    pt = sim.wait("POSITION_TARGET_LOCAL_NED", 1.0)
    assert pt is not None, "no POSITION_TARGET_LOCAL_NED after a 511 request"
    assert pt.coordinate_frame == 1
    assert abs(pt.vx - 1.5) < 0.05 and abs(pt.vy + 0.5) < 0.05 and abs(pt.vz - 0.2) < 0.05, (pt.vx, pt.vy, pt.vz)
    p = sim.must("LOCAL_POSITION_NED")
    target = (p.x + 3.0, p.y + 4.0, -11.0)
    sim.setpoint(1, consts.MASK_POS, pos=target)
    pt = sim.wait("POSITION_TARGET_LOCAL_NED", 2.0, cond=lambda m: abs(m.x - target[0]) < 0.1)
    assert pt is not None, "POSITION_TARGET_LOCAL_NED does not echo the position target"
    assert abs(pt.y - target[1]) < 0.1 and abs(pt.z - target[2]) < 0.1


def test_position_velocity_target_moves_on_between_updates(hover, consts):
    """As Copter's AC_PosControl::input_pos_vel_accel_xy/_z, which advance the guided targets they are given: one
    position + velocity + acceleration setpoint, then none (within GUID_TIMEOUT), and the target moves on along its
    velocity and acceleration, and the vehicle with it."""
    sim = hover
    sim.request(85, 20)
    p = sim.must("LOCAL_POSITION_NED")
    start = (p.x, p.y, p.z)
    mask_pos_vel_acc = consts.MASK_POS_VEL & ~0b000111000000  # the acceleration too
    sim.setpoint(1, mask_pos_vel_acc, pos=start, vel=(2.0, 0.0, 0.0), acc=(0.0, 0.5, 0.0))
    first = sim.wait("POSITION_TARGET_LOCAL_NED", 1.0)
    assert first is not None
    sim.run(2.0)
    last = sim.wait("POSITION_TARGET_LOCAL_NED", 1.0)
    assert last is not None
    dt = (last.time_boot_ms - first.time_boot_ms) / 1000.0
    assert dt > 1.5
    assert abs((last.x - first.x) - 2.0 * dt) < 0.1, (last.x - first.x, dt)
    assert abs((last.y - first.y) - (first.vy * dt + 0.25 * dt * dt)) < 0.1, (last.y - first.y, first.vy, dt)
    assert abs(last.vy - first.vy - 0.5 * dt) < 0.05 and abs(last.vx - 2.0) < 0.01, (last.vx, last.vy, first.vy)
    v = sim.state()["vel_ned"]
    assert v[0] > 1.5, v


def test_yaw_follows_travel_direction_when_ignored(hover, consts):
    sim = hover
    step_response(sim, 1, consts.MASK_VEL, (0.0, 2.0, 0.0), 6.0)
    att = sim.must("ATTITUDE")
    assert abs(math.remainder(att.yaw - math.pi / 2, 2 * math.pi)) < math.radians(15), \
        f"yaw {math.degrees(att.yaw):.0f} deg flying east with yaw ignored (SITL: faces the direction of travel)"


def test_yaw_rate_zero_holds_heading(hover, consts):
    sim = hover
    yaw0 = sim.must("ATTITUDE").yaw
    samples = step_response(sim, 1, consts.MASK_VEL_YAWRATE, (0.0, 2.0, 0.0), 6.0, yaw_rate=0.0)
    assert samples[-1][1].vy > 1.7
    att = sim.must("ATTITUDE")
    assert abs(math.remainder(att.yaw - yaw0, 2 * math.pi)) < math.radians(5), \
        f"heading moved from {math.degrees(yaw0):.0f} to {math.degrees(att.yaw):.0f} deg with yaw_rate 0"


def test_wind_is_rejected_in_hover(fsim, consts):
    sim = fsim("--wind", "4,0", speedup=SPEEDUP)
    sim.takeoff(10.0)
    sim.request(30, 10)
    sim.sleep(8.0)
    p0 = sim.state()["pos_ned"]
    sim.sleep(5.0)
    p1 = sim.state()["pos_ned"]
    assert math.dist(p0, p1) < 1.0, f"drifted {math.dist(p0, p1):.2f} m in 5 s of hover with 4 m/s wind"
    att = sim.must("ATTITUDE")
    assert abs(att.pitch) > math.radians(1.0), "a hover against a 4 m/s north wind needs some pitch"


def test_a_setpoint_past_copters_cm_floats_is_not_followed_and_a_fast_one_is(hover, consts):
    """Issue 11, row 14, measured on ArduCopter SITL (../shared, this build): a 3.4e38 m/s descent overflows the
    cm float Copter converts it to and is not followed (the copter held; firmware_sim flew it at 15.5 m/s); a finite
    30 m/s one is flown, down at up to 14.7 m/s (GUIDED's velocities are not held to WPNAV_SPEED_DN)."""
    sim = hover
    samples = step_response(sim, 1, consts.MASK_VEL, (0.0, 0.0, 3.4e38), 3.0)
    assert max(abs(p.vz) for _, p in samples) < 0.3
    samples = step_response(sim, 1, consts.MASK_VEL, (0.0, 0.0, 30.0), 2.4)
    # SITL from the first setpoint: 0.56 m/s down at 0.7 s, 1.44 at 1.5, 3.5 at 2.3, 8.9 at 3.1, 14.7 at 5.5;
    # firmware_sim 0.68 at 0.8, 1.52 at 1.6, 3.03 at 2.2, 3.93 at 2.4
    assert 2.5 < max(p.vz for _, p in samples) < 6.0


def test_a_setpoint_with_a_non_finite_yaw_it_uses_is_not_followed(hover, consts):
    """Issue 23, row 8: a velocity setpoint with yaw_rate = inf (not masked) and one with a NaN yaw used made the true
    yaw NaN and firmware_sim exit (ValueError). A setpoint with a yaw or yaw rate it uses not finite is not followed
    (Copter passes them on unchecked: ours), and the copter holds; a non-finite field the mask ignores is not read
    (Copter's handler reads only what the mask uses), and the setpoint is flown."""
    sim = hover
    yaw0 = sim.state()["yaw_rad"]
    for mask, bad in ((consts.MASK_VEL_YAWRATE, dict(yaw_rate=math.inf)), (consts.MASK_VEL_YAW, dict(yaw=math.nan)),
                      (consts.MASK_VEL_YAWRATE, dict(yaw_rate=-math.inf)), (consts.MASK_VEL_YAW, dict(yaw=math.inf))):
        sim.run(1.5, tick=lambda t, mask=mask, bad=bad: sim.setpoint(1, mask, vel=(0.0, 2.0, 0.0), **bad))
        st = sim.state()
        assert math.isfinite(st["yaw_rad"]) and abs(math.remainder(st["yaw_rad"] - yaw0, 2 * math.pi)) < 0.05, st
        assert math.hypot(*st["vel_ned"][:2]) < 0.3, (mask, bad, st)
    sim.run(3.0, tick=lambda t: sim.setpoint(1, consts.MASK_VEL, vel=(0.0, 2.0, 0.0), yaw=math.nan,
                                             yaw_rate=math.nan, pos=(math.nan, math.nan, math.nan)))
    st = sim.state()
    assert st["vel_ned"][1] > 1.5 and math.isfinite(st["yaw_rad"]), st
    sim.check_alive()


@pytest.mark.parametrize("vel", [(math.nan, 0.0, 0.0), (0.0, 1500.0, 0.0)], ids=["nan", "1500"])
def test_a_velocity_copter_finds_insane_stops_it(hover, consts, vel):
    """Issue 23, row 8, from Copter's handler (GCS_MAVLink_Copter.cpp, sane_vel_or_acc_vector): a used velocity
    with a NaN or a component beyond 1000 m/s re-initialises GUIDED, which stops the copter; firmware_sim ignored it
    and flew on along the last setpoint (and flew 1500 m/s as a fast one)."""
    sim = hover
    sim.run(4.0, tick=lambda t: sim.setpoint(1, consts.MASK_VEL, vel=(2.0, 0.0, 0.0)))
    assert sim.state()["vel_ned"][0] > 1.7
    # Braking from 2 m/s takes about a second; ignored, 2 m/s would hold until GUID_TIMEOUT (3 s). The wait runs on
    # the copter's own reports, so a loaded machine delaying the first insane setpoint doesn't fail it.
    slowed = sim.run(2.5, tick=lambda t: sim.setpoint(1, consts.MASK_VEL, vel=vel),
                     until=lambda m: (m.get_type() == "LOCAL_POSITION_NED" and m.get_srcSystem() == 1
                                      and math.hypot(m.vx, m.vy) < 1.0))
    assert slowed is not None, sim.state()  # still at speed 2.5 s on: the setpoint was obeyed or ignored
    sim.sleep(3.0)
    assert math.hypot(*sim.state()["vel_ned"][:2]) < 0.2
