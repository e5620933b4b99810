"""Pre-arm refusal during the EKF delay, arming after it, disarming, NAV_TAKEOFF refusals and a takeoff."""

from __future__ import annotations


def test_prearm_refused_then_arms_after_ekf_delay(fsim, ml, consts):
    sim = fsim(ekf_delay=12.0)
    sim.heartbeat_of()
    assert sim.set_mode(consts.GUIDED), "GUIDED is accepted while disarmed"
    for _ in range(2):                      # early, and again later but still inside the delay
        start = len(sim.log)
        assert sim.t() < 10.0
        r = sim.command(ml.MAV_CMD_COMPONENT_ARM_DISARM, 1)
        assert r == consts.FAILED, f"arming during the EKF delay -> {r}"
        sim.sleep(1.0)
        texts = [m.text for m in sim.logged(start, "STATUSTEXT")]
        assert any(t.startswith(("Arm: ", "PreArm: ")) for t in texts), texts
        assert not sim.armed()
        if sim.t() < 6.0:
            sim.sleep(6.0 - sim.t())
    assert sim.t() < 11.0
    sim.sleep(12.3 - sim.t())
    r = sim.command(ml.MAV_CMD_COMPONENT_ARM_DISARM, 1)
    assert r == consts.ACCEPTED, f"arming after the EKF delay -> {r}"
    assert sim.wait("HEARTBEAT", 3, cond=lambda h: h.base_mode & ml.MAV_MODE_FLAG_SAFETY_ARMED) is not None
    assert sim.state()["armed"] is True


def test_disarm_on_ground(sim, ml, consts):
    assert sim.set_mode(consts.GUIDED)
    sim.arm()
    r = sim.command(ml.MAV_CMD_COMPONENT_ARM_DISARM, 0)
    assert r == consts.ACCEPTED
    assert sim.wait("HEARTBEAT", 3, cond=lambda h: not h.base_mode & ml.MAV_MODE_FLAG_SAFETY_ARMED) is not None
    assert sim.state()["armed"] is False


def test_local_position_not_sent_before_ekf(fsim, consts):
    sim = fsim(ekf_delay=6.0)
    sim.heartbeat_of()
    sim.request(32, 10)
    t = sim.t()
    assert t < 5.0
    early = [m for _, m in sim.collect(5.5 - t) if m.get_type() == "LOCAL_POSITION_NED"]
    assert early == [], f"{len(early)} LOCAL_POSITION_NED before the EKF delay"
    assert sim.wait("LOCAL_POSITION_NED", 4.0) is not None, "no LOCAL_POSITION_NED after the EKF delay"


def test_takeoff_refused_when_disarmed(sim, ml, consts):
    assert sim.set_mode(consts.GUIDED)
    sim.wait_ekf()
    r = sim.command(ml.MAV_CMD_NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, 10)
    assert r is not None and r != consts.ACCEPTED, f"NAV_TAKEOFF disarmed -> {r}"
    sim.sleep(2.0)
    st = sim.state()
    assert st["on_ground"] is True and abs(st["pos_ned"][2]) < 0.5 and st["armed"] is False


def test_takeoff_refused_outside_guided(sim, ml, consts):
    sim.wait_ekf()
    assert sim.mode() == consts.STABILIZE
    sim.arm()
    r = sim.command(ml.MAV_CMD_NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, 10)
    assert r is not None and r != consts.ACCEPTED, f"NAV_TAKEOFF in STABILIZE -> {r}"
    sim.sleep(2.0)
    st = sim.state()
    assert abs(st["pos_ned"][2]) < 0.5, st


def test_takeoff_reaches_altitude(sim, ml, consts):
    assert sim.set_mode(consts.GUIDED)
    sim.arm()
    sim.request(32, 20)
    sim.request(245, 2)
    t0 = sim.t()
    r = sim.command(ml.MAV_CMD_NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, 10)
    assert r == consts.ACCEPTED
    p = sim.wait("LOCAL_POSITION_NED", 20.0, cond=lambda p: -p.z > 9.5)
    assert p is not None, "9.5 m not reached within 20 simulated s"
    dt = sim.t() - t0
    assert 3.0 < dt < 16.0, f"9.5 m after {dt:.1f} simulated s (SITL: about 8.5 s)"
    sim.sleep(3.0)
    p = sim.must("LOCAL_POSITION_NED")
    assert 9.4 < -p.z < 10.6 and abs(p.vz) < 0.3, (p.z, p.vz)
    es = sim.must("EXTENDED_SYS_STATE", 3)
    assert es.landed_state == 2, f"landed_state {es.landed_state}, expected IN_AIR (2)"
    assert sim.state()["on_ground"] is False
