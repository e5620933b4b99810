"""LAND mode and MAV_CMD_NAV_LAND: descend, detect the landing, disarm; EXTENDED_SYS_STATE.landed_state."""

from __future__ import annotations

import pytest

SPEEDUP = 10.0


@pytest.mark.parametrize("how", ["mode", "command"])
def test_land_lands_and_disarms(fsim, ml, consts, how):
    sim = fsim(speedup=SPEEDUP)
    sim.takeoff(6.0)
    sim.request(245, 5)
    sim.request(32, 10)
    es = sim.must("EXTENDED_SYS_STATE", 2)
    assert es.landed_state == ml.MAV_LANDED_STATE_IN_AIR
    start = len(sim.log)
    t0 = sim.t()
    if how == "mode":
        assert sim.set_mode(consts.LAND)
    else:
        assert sim.command(ml.MAV_CMD_NAV_LAND) == consts.ACCEPTED
    hb = sim.wait("HEARTBEAT", 60.0, cond=lambda h: not h.base_mode & ml.MAV_MODE_FLAG_SAFETY_ARMED)
    assert hb is not None, f"not disarmed within 60 s of LAND: {sim.state()}"
    dt = sim.t() - t0
    assert 4.0 < dt < 45.0, f"landed and disarmed {dt:.1f} s after LAND from 6 m"
    sim.sleep(1.0)
    states = [m.landed_state for m in sim.logged(start, "EXTENDED_SYS_STATE")]
    assert states and states[-1] == ml.MAV_LANDED_STATE_ON_GROUND, states[-5:]
    assert ml.MAV_LANDED_STATE_IN_AIR in states or ml.MAV_LANDED_STATE_LANDING in states
    zs = [m.z for m in sim.logged(start, "LOCAL_POSITION_NED")]
    assert zs[0] < -5.0 and abs(zs[-1]) < 0.5, "descended to the ground"
    st = sim.state()
    assert st["on_ground"] is True and st["armed"] is False
