"""HEARTBEAT identity and rate, mode numbers, SET_MODE / DO_SET_MODE, a bad mode, an unknown command."""

from __future__ import annotations

import math

import pytest


def test_heartbeat_identity(sim, ml):
    hb = sim.heartbeat_of()
    assert hb.get_srcSystem() == 1 and hb.get_srcComponent() == 1
    assert hb.type == ml.MAV_TYPE_QUADROTOR == 2
    assert hb.autopilot == ml.MAV_AUTOPILOT_ARDUPILOTMEGA == 3
    assert hb.custom_mode == 0, "boots in STABILIZE"
    assert hb.base_mode & ml.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED
    assert not hb.base_mode & ml.MAV_MODE_FLAG_SAFETY_ARMED


def test_heartbeat_is_1hz_simulated(sim):
    sim.heartbeat_of()
    t0 = sim.t()
    got = sim.collect(6.0)
    hbs = [t for t, m in got if m.get_type() == "HEARTBEAT" and m.get_srcSystem() == 1]
    span = sim.t() - t0
    assert 0.8 * span - 1 <= len(hbs) <= 1.2 * span + 1, f"{len(hbs)} heartbeats in {span:.1f} simulated s"


@pytest.mark.parametrize("mode", [2, 4, 5, 6, 9, 17, 0])
def test_set_mode_message(sim, mode):
    if mode == 0:
        assert sim.set_mode(4)
    assert sim.set_mode(mode), f"SET_MODE {mode} not reflected in HEARTBEAT.custom_mode"
    st = sim.state()
    assert st["mode"] == mode


def test_do_set_mode_command(sim, ml, consts):
    r = sim.command(ml.MAV_CMD_DO_SET_MODE, ml.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED, consts.GUIDED)
    assert r == consts.ACCEPTED
    assert sim.wait("HEARTBEAT", 3, cond=lambda h: h.custom_mode == consts.GUIDED) is not None
    r = sim.command(ml.MAV_CMD_DO_SET_MODE, ml.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED, consts.LOITER)
    assert r == consts.ACCEPTED
    assert sim.wait("HEARTBEAT", 3, cond=lambda h: h.custom_mode == consts.LOITER) is not None


@pytest.mark.parametrize("bad", [1, 99, 1234])
def test_do_set_mode_unknown_mode_refused(sim, ml, consts, bad):
    assert sim.set_mode(consts.GUIDED)
    r = sim.command(ml.MAV_CMD_DO_SET_MODE, ml.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED, bad)
    assert r in (consts.DENIED, consts.FAILED), f"DO_SET_MODE {bad} -> {r}"
    sim.sleep(1.5)
    assert sim.mode() == consts.GUIDED, "mode changed by an unknown mode number"


def test_set_mode_message_unknown_mode_ignored(sim, consts):
    assert sim.set_mode(consts.GUIDED)
    start = len(sim.log)
    sim.send_set_mode(99)
    sim.sleep(2.0)
    assert sim.mode() == consts.GUIDED
    # ArduPilot answers SET_MODE with a COMMAND_ACK for command 11; if one comes it must be a refusal
    acks = [a for a in sim.logged(start, "COMMAND_ACK") if a.command == 11]
    assert all(a.result in (consts.DENIED, consts.FAILED) for a in acks), [a.result for a in acks]


@pytest.mark.parametrize("cmd", [31999, 42424])
def test_unknown_command_unsupported(sim, consts, cmd):
    r = sim.command(cmd, 1, 2, 3)
    assert r == consts.UNSUPPORTED, f"command {cmd} -> {r}"


def test_non_finite_integer_parameters_answered_as_sitl_does(sim, ml, consts):
    """Issue 11, row 5: a NaN or an infinity where Copter reads an integer ended firmware_sim. Each is answered as
    ArduCopter SITL answered it (measured 2026-12-17; firmware_sim/server.py, c_uint32), and the simulator goes on."""
    nan, inf = math.nan, math.inf
    assert sim.set_mode(consts.GUIDED)
    for cmd, params, want in [
            (ml.MAV_CMD_REQUEST_MESSAGE, (nan,), consts.ACCEPTED),             # message id 0: a HEARTBEAT
            (ml.MAV_CMD_SET_MESSAGE_INTERVAL, (nan, 100000), consts.ACCEPTED),
            (ml.MAV_CMD_SET_MESSAGE_INTERVAL, (33, inf), consts.ACCEPTED),      # INT32_MIN us: the stream stops
            (ml.MAV_CMD_PREFLIGHT_REBOOT_SHUTDOWN, (nan,), consts.UNSUPPORTED),
            (ml.MAV_CMD_COMPONENT_ARM_DISARM, (nan,), consts.UNSUPPORTED),
            (ml.MAV_CMD_NAV_TAKEOFF, (0, 0, 0, 0, 0, 0, inf), consts.FAILED),
            (ml.MAV_CMD_DO_SET_MODE, (ml.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED, nan), consts.ACCEPTED)]:  # mode 0
        assert sim.command(cmd, *params) == want, (cmd, params)
    assert sim.wait("HEARTBEAT", 3, cond=lambda h: h.custom_mode == consts.STABILIZE) is not None
    assert sim.state()["ok"]
