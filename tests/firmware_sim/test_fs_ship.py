"""The ground vehicle: a second system (sysid 17, surface boat) routed as ArduPilot routes, with its motion."""

from __future__ import annotations

import math


def ship_messages(sim, seconds, sysid=17):
    got = sim.collect(seconds, tick=lambda t: sim.heartbeat(), tick_s=1.0)
    return [(t, m) for t, m in got if m.get_srcSystem() == sysid]


def test_ship_identity_rates_and_velocity(sim, consts):
    sim.heartbeat()
    sim.sleep(1.0)
    t0 = sim.t()
    msgs = ship_messages(sim, 8.0)
    span = sim.t() - t0
    hbs = [m for _, m in msgs if m.get_type() == "HEARTBEAT"]
    assert hbs, "no HEARTBEAT from sysid 17"
    assert all(h.type == 11 for h in hbs), {h.type for h in hbs}
    assert abs(len(hbs) - span) <= 0.2 * span + 1, f"{len(hbs)} ship heartbeats in {span:.1f} s"
    gpi = [m for _, m in msgs if m.get_type() == "GLOBAL_POSITION_INT"]
    assert abs(len(gpi) / span - 5.0) <= 0.6, f"ship GLOBAL_POSITION_INT at {len(gpi) / span:.2f} Hz"
    att = [m for _, m in msgs if m.get_type() == "ATTITUDE"]
    assert att, "no ATTITUDE from the ship"
    # default: 3 m/s on a 1000 m diameter circle -> yaw rate 3/500 rad/s
    assert all(0.003 < abs(a.yawspeed) < 0.012 for a in att), [round(a.yawspeed, 4) for a in att[:5]]
    a, b = gpi[0], gpi[-1]
    dt = (b.time_boot_ms - a.time_boot_ms) / 1000.0
    assert dt > 4.0
    dn, de = consts.ne_offset_m(a.lat / 1e7, a.lon / 1e7, b.lat / 1e7, b.lon / 1e7)
    vn = sum(m.vx for m in gpi) / len(gpi) / 100.0
    ve = sum(m.vy for m in gpi) / len(gpi) / 100.0
    assert math.hypot(dn / dt - vn, de / dt - ve) < 0.3, \
        f"position change {dn / dt:.2f},{de / dt:.2f} m/s vs reported {vn:.2f},{ve:.2f}"
    assert abs(math.hypot(vn, ve) - 3.0) < 0.3, f"ship speed {math.hypot(vn, ve):.2f} m/s"
    for m in gpi:
        course = math.degrees(math.atan2(m.vy, m.vx)) % 360
        assert abs(math.remainder(m.hdg / 100.0 - course, 360)) < 5.0, (m.hdg, course)
    st = sim.state()
    assert len(st["ship_pos_ned"]) == 3


def test_listen_only_client_gets_no_ship_messages(fsim):
    sim = fsim()
    got = sim.collect(4.0)               # never sends anything
    vehicle_hb = [m for _, m in got if m.get_srcSystem() == 1 and m.get_type() == "HEARTBEAT"]
    ship = [m for _, m in got if m.get_srcSystem() == 17]
    assert len(vehicle_hb) >= 2, "the listening client should still get the vehicle's heartbeats"
    assert not ship, f"{len(ship)} ship messages reached a link that never sent anything"
    sim.heartbeat()
    m = sim.wait("GLOBAL_POSITION_INT", 3.0, src=17)
    assert m is not None, "no ship message after the client sent a HEARTBEAT"


def test_ship_sysid_and_rate_options(fsim):
    sim = fsim("--ship-sysid", "42", "--ship-rate-hz", "10")
    sim.heartbeat()
    sim.sleep(1.0)
    t0 = sim.t()
    got = sim.collect(5.0, tick=lambda t: sim.heartbeat(), tick_s=1.0)
    span = sim.t() - t0
    assert not [m for _, m in got if m.get_srcSystem() == 17]
    hbs = [m for _, m in got if m.get_srcSystem() == 42 and m.get_type() == "HEARTBEAT"]
    assert hbs and all(h.type == 11 for h in hbs)
    n = sum(1 for _, m in got if m.get_srcSystem() == 42 and m.get_type() == "GLOBAL_POSITION_INT")
    assert abs(n / span - 10.0) <= 1.2, f"--ship-rate-hz 10 gave {n / span:.2f} Hz"


def test_target_scenario_stationary(fsim, consts):
    sim = fsim("--target", "paper-sitl-stationary")
    sim.heartbeat()
    msgs = [m for _, m in ship_messages(sim, 4.0) if m.get_type() == "GLOBAL_POSITION_INT"]
    assert len(msgs) >= 10
    assert all(math.hypot(m.vx, m.vy) < 10 for m in msgs), "a stationary target moves"
    dn, de = consts.ne_offset_m(msgs[0].lat / 1e7, msgs[0].lon / 1e7, msgs[-1].lat / 1e7, msgs[-1].lon / 1e7)
    assert math.hypot(dn, de) < 0.2


def test_target_scenario_straight_moves(fsim, consts):
    sim = fsim("--target", "paper-sitl-straight")
    sim.heartbeat()
    msgs = [m for _, m in ship_messages(sim, 4.0) if m.get_type() == "GLOBAL_POSITION_INT"]
    assert len(msgs) >= 10
    speeds = [math.hypot(m.vx, m.vy) / 100 for m in msgs]
    assert min(speeds) > 0.3, "the straight-line target should move"
    hdgs = [m.hdg for m in msgs]
    assert max(hdgs) - min(hdgs) < 100, "a straight-line target keeps its heading"


def test_follow_target_option(fsim):
    sim = fsim("--follow-target")
    sim.heartbeat()
    m = sim.wait("FOLLOW_TARGET", 3.0, src=17)
    assert m is not None, "no FOLLOW_TARGET from the ship with --follow-target"
    assert m.lat != 0 or m.lon != 0


def test_no_follow_target_by_default(sim):
    sim.heartbeat()
    got = ship_messages(sim, 3.0)
    assert got, "ship messages expected"
    assert not [m for _, m in got if m.get_type() == "FOLLOW_TARGET"]
