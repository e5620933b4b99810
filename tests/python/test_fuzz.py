"""Property-based fuzzing (Hypothesis) of what reads untrusted text: the scenario parser (a TOML file, its values
and its expressions) and the UDP target feed's JSON parser. Issue 11: whatever comes in, the result is a value or
the parser's own named error, never another exception.

    LANDGUIDE_FUZZ_EXAMPLES=20000 python -m pytest tests/python/test_fuzz.py   # a long run, on demand

CI runs each property with a few hundred examples (derandomized, so a run replays; no example database is kept).
"""

from __future__ import annotations

import copy
import json
import math
import os
import pathlib
import sys
import tempfile

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from landguide import scenarios
from landguide.bridge.targets import UDP_FIELDS, UdpJsonTarget
from landguide.scenarios import ScenarioError

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

EXAMPLES = int(os.environ.get("LANDGUIDE_FUZZ_EXAMPLES", "300"))
FUZZ = settings(max_examples=EXAMPLES, deadline=None, database=None, derandomize=True,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])

# Values as TOML can hold them, and worse: huge integers, non-finite floats, strings that look like expressions,
# nested lists and tables.
EXPRESSION_TEXT = st.text(alphabet="0123456789.+-*/()^e pisqrt_", max_size=80)
SCALARS = st.one_of(st.integers(), st.integers(min_value=10 ** 300, max_value=10 ** 320),
                    st.floats(allow_nan=True, allow_infinity=True), st.booleans(), st.text(max_size=30),
                    EXPRESSION_TEXT, st.sampled_from(["pi/2", "-pi", "sqrt(2)", "(-8)**(1/3)", "1e400", "9**9**9",
                                                      "two-phase", "fixed", "schedule", "straight"]))
VALUES = st.recursive(SCALARS, lambda inner: st.one_of(st.lists(inner, max_size=4),
                                                       st.dictionaries(st.text(max_size=12), inner, max_size=4)),
                      max_leaves=12)
BASE = tomllib.loads(scenarios.builtin_text("paper-sitl-circle"))
KEYS = ["name", "description", "wind_mps", "guidance", "initial", "target", "simulation", "guidance.scheme",
        "guidance.tuning", "guidance.n", "guidance.m", "guidance.theta_des", "guidance.zeta_des", "guidance.xi",
        "guidance.r_switch_m", "guidance.gains", "guidance.gains.k_a", "guidance.limits",
        "guidance.limits.v_p_dot_max", "guidance.limits.turn_around", "guidance.multistage",
        "guidance.multistage.factors.c", "guidance.guards.rcond_min", "initial.r_xy0_m", "initial.gamma0_rad",
        "target.kind", "target.speed_mps", "target.turn_rate_rads", "target.segments", "simulation.control_period_s",
        "simulation.t_max_s", "simulation.substeps"]


def _set(data: dict, dotted: str, value: object) -> None:
    *tables, key = dotted.split(".")
    for name in tables:
        data = data.setdefault(name, {}) if isinstance(data.get(name, {}), dict) else {}
    data[key] = value


@FUZZ
@given(st.lists(st.tuples(st.sampled_from(KEYS), VALUES), min_size=1, max_size=4))
def test_scenario_values_give_a_scenario_or_a_named_error(edits: list[tuple[str, object]]) -> None:
    data = copy.deepcopy(BASE)
    for key, value in edits:
        _set(data, key, value)
    try:
        scenarios.from_dict(data, source="fuzz.toml")
    except ScenarioError as err:
        assert isinstance(err.field, str) and err.field and str(err).startswith("fuzz.toml: ")


@FUZZ
@given(st.one_of(st.binary(max_size=400), st.text(max_size=400).map(str.encode),
                 st.builds(lambda k, v: f"[guidance]\n{k} = {v}\n".encode(), st.sampled_from(["theta_des", "n", "scheme"]),
                           st.text(max_size=60))))
def test_scenario_files_give_a_scenario_or_a_named_error(content: bytes) -> None:
    with tempfile.TemporaryDirectory() as tmp:
        path = pathlib.Path(tmp) / "fuzz.toml"
        path.write_bytes(content)
        try:
            scenarios.load(path)
        except ScenarioError as err:
            assert err.field and str(path) in str(err)


@FUZZ
@given(EXPRESSION_TEXT)
def test_expressions_give_a_finite_number_or_a_named_error(text: str) -> None:
    try:
        value = scenarios.number(text, "guidance.theta_des", "fuzz.toml")
    except ScenarioError as err:
        assert err.field == "guidance.theta_des"
    else:
        assert math.isfinite(value)


JSON_VALUES = st.recursive(st.one_of(st.none(), st.booleans(), st.floats(allow_nan=False), st.integers(),
                                     st.integers(min_value=10 ** 300, max_value=10 ** 330), st.text(max_size=20)),
                           lambda inner: st.one_of(st.lists(inner, max_size=4),
                                                   st.dictionaries(st.text(max_size=12), inner, max_size=4)),
                           max_leaves=10)
FIX_OBJECTS = st.dictionaries(st.one_of(st.sampled_from(sorted(UDP_FIELDS)), st.text(max_size=12)), JSON_VALUES,
                              max_size=8)


@pytest.fixture(scope="module")
def udp() -> UdpJsonTarget:
    source = UdpJsonTarget("127.0.0.1", 0)
    yield source
    source.close()


def _check_datagram(source: UdpJsonTarget, data: bytes) -> None:
    rejected = source.rejected
    fix = source.parse(data, 1.0, None)
    if fix is None:
        assert source.rejected == rejected + 1 and source.last_error
    else:
        assert all(math.isfinite(v) for v in (fix.north_m, fix.east_m)), fix
        assert fix.vel_ne_mps is None or all(math.isfinite(v) for v in fix.vel_ne_mps)
        assert fix.heading_rad is None or math.isfinite(fix.heading_rad)
        assert fix.age_s is None or 0.0 <= fix.age_s <= 5.0


@FUZZ
@given(FIX_OBJECTS)
def test_udp_json_objects_give_a_finite_fix_or_a_counted_rejection(udp: UdpJsonTarget, obj: dict) -> None:
    _check_datagram(udp, json.dumps(obj).encode())


@FUZZ
@given(st.one_of(st.binary(max_size=300), st.text(max_size=300).map(str.encode),
                 st.integers(min_value=1, max_value=40000).map(lambda n: b"[" * n),
                 st.integers(min_value=300, max_value=6000).map(lambda n: b'{"north_m": ' + b"7" * n + b', "east_m": 1}')))
def test_udp_datagrams_give_a_finite_fix_or_a_counted_rejection(udp: UdpJsonTarget, data: bytes) -> None:
    _check_datagram(udp, data)
