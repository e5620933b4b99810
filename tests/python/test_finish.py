"""The multi-stage rule's finish (NOTES, "What the multi-stage rule does near touchdown"), measured with the
study in examples/finish_study.py: 60 Hz guidance, an autopilot with a 0.6 s velocity lag, the paper's Table 3
start (20 m away, 20 m up), on the Table 3 targets and ArduPilot SITL's ship.

The rule as printed keeps the closing speed up to touchdown; the default MultiStageRule (re-tuning floor 3 m,
final stage k_b/k_a = 6, k_c/k_a = 8) lands softly and on the requested approach angles.
"""

from __future__ import annotations

import importlib.util
import pathlib

import pytest

import landguide as lg

STUDY = pathlib.Path(__file__).resolve().parents[2] / "examples" / "finish_study.py"


@pytest.fixture(scope="module")
def study():
    spec = importlib.util.spec_from_file_location("finish_study", STUDY)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.mark.parametrize("case_index", range(5))
def test_default_rule_lands_softly_on_the_requested_angles(study, case_index: int) -> None:
    case = study.CASES[case_index]
    run = study.fly(lg.MultiStageRule(), case)
    assert run["landed"] == 1.0, f"{case[0]}: no touchdown"
    assert run["rel_speed_mps"] < 0.3, f"{case[0]}: touchdown at {run['rel_speed_mps']:.2f} m/s relative"
    assert abs(run["zeta_err_deg"]) < 5.0
    assert abs(run["theta_err_deg"]) < 5.0
    assert run["v_max_mps"] < 7.0


def test_rule_as_printed_keeps_the_closing_speed_up(study) -> None:
    """What we get with the rule as printed: touchdown at well over 0.9 m/s relative speed on every target."""
    speeds = [study.fly(lg.MultiStageRule(r_xy_floor_m=0.0), case)["rel_speed_mps"] for case in study.CASES]
    assert min(speeds) > 0.9


def test_turn_around_recovers_a_start_flying_away_from_a_stationary_pad(study) -> None:
    """Table 3's stationary case starts flying directly away (alpha_p0 = pi, psi_0 = 0); the paper's Algorithm 1
    alone stalls at M1 still flying away, the turn-around lands."""
    stationary = study.CASES[0]
    assert study.fly(lg.MultiStageRule(), stationary)["landed"] == 1.0
    stalled = study.fly(lg.MultiStageRule(), stationary, limits=lg.Limits(turn_around=False), t_max_s=60.0)
    assert stalled["landed"] == 0.0
