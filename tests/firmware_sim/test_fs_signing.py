"""MAVLink2 signing: unsigned commands have no effect and no ACK; signed ones work."""

from __future__ import annotations

KEY = bytes(range(1, 33))


def test_signing(fsim, ml, consts):
    sim = fsim("--signing-key", KEY.hex())
    sim.heartbeat_of(4.0)
    sim.wait_ekf()
    start = len(sim.log)
    sim.send_set_mode(consts.GUIDED)
    sim.send_command(ml.MAV_CMD_DO_SET_MODE, 1, consts.GUIDED)
    sim.send_command(ml.MAV_CMD_COMPONENT_ARM_DISARM, 1)
    sim.sleep(2.0)
    assert sim.logged(start, "COMMAND_ACK") == [], "unsigned commands must not be acknowledged"
    hb = sim.heartbeat_of()
    assert hb.custom_mode == consts.STABILIZE and not hb.base_mode & ml.MAV_MODE_FLAG_SAFETY_ARMED
    assert sim.state()["armed"] is False
    sim.mav.setup_signing(KEY, sign_outgoing=True)
    assert sim.set_mode(consts.GUIDED), "signed SET_MODE ignored"
    r = sim.command(ml.MAV_CMD_COMPONENT_ARM_DISARM, 1)
    assert r == consts.ACCEPTED, f"signed ARM -> {r}"
    assert sim.wait("HEARTBEAT", 3, cond=lambda h: h.base_mode & ml.MAV_MODE_FLAG_SAFETY_ARMED) is not None


def test_wrong_key_rejected(fsim, ml, consts):
    sim = fsim("--signing-key", KEY.hex())
    sim.heartbeat_of(4.0)
    sim.wait_ekf()
    sim.mav.setup_signing(bytes(32), sign_outgoing=True)
    start = len(sim.log)
    sim.send_command(ml.MAV_CMD_COMPONENT_ARM_DISARM, 1)
    sim.sleep(2.0)
    assert sim.logged(start, "COMMAND_ACK") == []
    assert sim.state()["armed"] is False
