"""Parameters: PARAM_REQUEST_LIST, PARAM_REQUEST_READ (by name and index), PARAM_SET."""

from __future__ import annotations

import pytest

REQUIRED = ["GUID_TIMEOUT", "WPNAV_SPEED", "WPNAV_SPEED_UP", "WPNAV_SPEED_DN", "WPNAV_ACCEL", "LAND_SPEED",
            "ANGLE_MAX"]


def param_list(sim):
    sim.mav.mav.param_request_list_send(1, 1)
    seen, count = {}, None

    def keep(m):
        nonlocal count
        if m.get_type() == "PARAM_VALUE" and m.get_srcSystem() == 1:
            count = m.param_count
            seen[m.param_index] = (m.param_id, m.param_value)
        return count is not None and len(seen) >= count
    sim.run(15.0, until=keep)
    return count, seen


@pytest.fixture
def params(sim):
    count, seen = param_list(sim)
    assert count is not None, "no PARAM_VALUE after PARAM_REQUEST_LIST"
    assert sorted(seen) == list(range(count)), f"indices {sorted(seen)[:20]}... of {count}"
    return {name: value for name, value in seen.values()}


def test_param_list_complete(params):
    missing = [p for p in REQUIRED if p not in params]
    assert not missing, f"missing parameters: {missing}"
    assert any(p.startswith("SIM_") for p in params), "no SIM_ parameter"
    assert params["GUID_TIMEOUT"] == pytest.approx(3.0)
    assert 100 <= params["WPNAV_SPEED"] <= 5000, "WPNAV_SPEED is in cm/s"
    assert 10 <= params["LAND_SPEED"] <= 500, "LAND_SPEED is in cm/s"
    assert 1000 <= params["ANGLE_MAX"] <= 8000, "ANGLE_MAX is in centidegrees"


def test_param_read_by_name_and_index(sim, params):
    sim.mav.mav.param_request_read_send(1, 1, b"WPNAV_SPEED", -1)
    pv = sim.must("PARAM_VALUE", 3, cond=lambda p: p.param_id == "WPNAV_SPEED")
    assert pv.param_value == pytest.approx(params["WPNAV_SPEED"])
    idx = pv.param_index
    sim.mav.mav.param_request_read_send(1, 1, b"", idx)
    pv2 = sim.must("PARAM_VALUE", 3, cond=lambda p: p.param_index == idx)
    assert pv2.param_id == "WPNAV_SPEED"


def test_param_set_echoes_and_persists(sim, ml, params):
    old = params["WPNAV_SPEED"]
    new = 777.0 if old != 777.0 else 888.0
    sim.mav.mav.param_set_send(1, 1, b"WPNAV_SPEED", new, ml.MAV_PARAM_TYPE_REAL32)
    pv = sim.must("PARAM_VALUE", 3, cond=lambda p: p.param_id == "WPNAV_SPEED")
    assert pv.param_value == pytest.approx(new)
    sim.mav.mav.param_request_read_send(1, 1, b"WPNAV_SPEED", -1)
    pv = sim.must("PARAM_VALUE", 3, cond=lambda p: p.param_id == "WPNAV_SPEED")
    assert pv.param_value == pytest.approx(new)
    _, seen = param_list(sim)
    assert dict(seen.values())["WPNAV_SPEED"] == pytest.approx(new)
