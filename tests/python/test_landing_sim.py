"""The simulator's autopilot model (a scenario's simulation.model = "autopilot": LandingSim, the core's
LandingController against ArduCopter's GUIDED as firmware_sim has it): the landing-* built-ins land softly on the
truth; `landguide simulate` shows the controller's transitions in its output, JSON, CSV and figures; the scenario's
[landing] and [autopilot] tables are the core's configs by name, and bad ones are refused by name; a Monte-Carlo run
replays from its seed; the bridge takes the same [landing] table. Its C++ side is tests/cpp/test_landing_sim.cpp's;
its agreement with the bridge on firmware_sim, tests/bridge/test_agreement.py's."""

from __future__ import annotations

import json
import math
import pathlib

import pytest

import landguide as lg
from landguide import cli, montecarlo, scenarios, sim


@pytest.mark.parametrize("name", ["landing-stationary", "landing-straight", "landing-circle"])
def test_the_landing_builtins_land_softly_on_the_truth(name: str) -> None:
    run = sim.simulate_landing(scenarios.builtin(name), record=False)
    s = sim.landing_summary_dict(run)
    assert run.landed and s["reason"] == "Landed" and s["controller_reason"] == "Contact", s["transitions"]
    assert s["relative_speed_mps"] < 0.3
    assert abs(s["zeta_error_rad"]) < math.radians(5) and abs(s["theta_error_rad"]) < math.radians(5)
    assert s["contact_offset_m"] < 0.5
    assert [t["state"] for t in s["transitions"]] == ["Approach", "FinalApproach", "Finish", "Done"]
    assert set(s["controller"]) >= {"zeta_error_rad", "theta_rad", "relative_speed_mps"}  # its own, measured


def test_simulate_shows_the_controller_s_states(tmp_path: pathlib.Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "out"
    assert cli.main(["simulate", "--scenario", "paper-sitl-straight", "--simulation.model", "autopilot", "--json",
                     str(out / "s.json"), "--csv", str(out / "t.csv"), "--plot", str(out / "fig")]) == 0
    text = capsys.readouterr().out
    assert "(autopilot model): Landed" in text and "FinalApproach" in text and "at the box (truth)" in text
    summary = json.loads((out / "s.json").read_text())
    assert summary["model"] == "autopilot" and summary["transitions"][-1]["reason"] == "Contact"
    header = (out / "t.csv").read_text().splitlines()[0].split(",")
    assert header == sim.LANDING_CSV_COLUMNS
    assert (out / "fig" / "landing_path.png").stat().st_size > 10_000
    assert (out / "fig" / "landing_states.png").stat().st_size > 10_000
    # the same scenario in the paper's point mass is the paper's engagement, unchanged
    assert cli.main(["simulate", "--scenario", "paper-sitl-straight"]) == 0
    assert "autopilot" not in capsys.readouterr().out


def _scenario(**tables: dict) -> scenarios.Scenario:  # type: ignore[type-arg]
    data = scenarios.builtin("landing-straight").data
    return scenarios.from_dict({**data, **{k: {**data.get(k, {}), **v} for k, v in tables.items()}})


def test_the_landing_and_autopilot_tables_are_the_core_s_configs_by_name() -> None:
    s = _scenario(landing={"retries": 3, "final_approach": {"speed_mps": 0.15}}, autopilot={"wp_accel_mps2": 2.0},
                  simulation={"fix_latency_s": 0.2, "seed": 7})
    assert s.landing.retries == 3 and s.landing.final_approach.speed_mps == 0.15
    assert s.autopilot.wp_accel_mps2 == 2.0
    c = s.landing_sim
    assert c.fix_latency_s == 0.2 and c.seed == 7 and c.controller.retries == 3
    assert c.uav_pos_ned[2] == s.config.initial.r_z0_m  # the point mass's start
    for tables, key in [({"landing": {"bogus_m": 1.0}}, "landing.bogus_m"),
                        ({"landing": {"reseed_m": -1.0}}, "landing.reseed_m"),
                        ({"landing": {"final_approach": {"shape": 0.5}}}, "landing.final_approach.shape"),
                        ({"landing": {"retries": 1.5}}, "landing.retries"),
                        ({"autopilot": {"wp_accel_mps2": 0.0}}, "autopilot.wp_accel_mps2"),
                        ({"simulation": {"model": "ideal"}}, "simulation.model")]:
        with pytest.raises(scenarios.ScenarioError) as err:
            _scenario(**tables)
        assert err.value.field == key, (key, str(err.value))
    point_mass = scenarios.builtin("paper-sitl-straight").data
    with pytest.raises(scenarios.ScenarioError, match="autopilot model") as err:
        scenarios.from_dict({**point_mass, "simulation": {"fix_latency_s": 0.2}})
    assert err.value.field == "simulation.fix_latency_s"


def test_a_monte_carlo_run_of_the_whole_landing_replays_from_its_seed() -> None:
    base = scenarios.builtin("landing-circle")
    envelope = montecarlo.default_envelope(base)
    first = montecarlo.run_drawn(base.data, envelope, 3, 5)
    again = montecarlo.run_drawn(base.data, envelope, 3, 5)
    other = montecarlo.run_drawn(base.data, envelope, 3, 6)
    assert first == again and first != other
    drawn = montecarlo.draw(base.data, envelope, 3, 5)
    assert drawn["simulation"]["model"] == "autopilot" and "seed" in drawn["simulation"]
    replayed = sim.landing_summary_dict(sim.simulate_landing(scenarios.from_dict(
        scenarios.tomllib.loads(scenarios.to_toml(drawn))), record=False))
    assert replayed["time_s"] == first["time_s"] and replayed["transitions"] == first["transitions"]


def test_a_go_around_on_a_tight_circle_retries_down_the_line_and_lands() -> None:
    """Run 132 of landing-circle's campaign 1: a 4.3 m/s deck turning at 22 deg/s. The first approach goes low and
    wide; the retry flies the final approach down the line from the retry point and lands within the touchdown
    figures. Flown again by the guidance from the retry point (retry_on_line false), it went low and wide again and
    gave up, as 2.3 % of the campaign's 10,000 runs did before the retry flew the line."""
    base = scenarios.builtin("landing-circle")
    drawn = montecarlo.draw(base.data, montecarlo.default_envelope(base), 1, 132)
    assert drawn["target"]["turn_rate_rads"] > math.radians(21) and drawn["target"]["speed_mps"] > 4.0
    run = sim.landing_summary_dict(sim.simulate_landing(scenarios.from_dict(drawn), record=False))
    S, R = lg.LandingState, lg.LandingReason
    assert [(t["state"], t["reason"]) for t in run["transitions"]] == [
        (S.Approach.name, R.Engaged.name), (S.GoAround.name, R.LowAndWide.name),
        (S.FinalApproach.name, R.Retry.name), (S.Finish.name, R.TouchdownBox.name), (S.Done.name, R.Contact.name)]
    assert run["landed"] and run["relative_speed_mps"] < 0.3 and run["contact_offset_m"] < 0.5
    assert abs(run["zeta_error_rad"]) < math.radians(5) and abs(run["theta_error_rad"]) < math.radians(5)
    drawn["landing"]["retry_on_line"] = False
    again = sim.landing_summary_dict(sim.simulate_landing(scenarios.from_dict(drawn), record=False))
    assert (again["reason"], again["controller_reason"]) == ("Aborted", R.RetriesUsedUp.name)


def test_the_circle_s_campaign_meets_the_touchdown_figures() -> None:
    """The issue's Monte-Carlo target on a sample: at least 99 % of landing-circle's envelope (paper-sitl-circle's,
    x0.5-1.5) within 0.3 m/s, 5 deg and 0.5 m on the truth (10,000 runs: BENCHMARKS.md). 400 runs, seed 7: 1 fails."""
    campaign = montecarlo.run_campaign(scenarios.builtin("landing-circle"), 400, 7, progress=False, jobs=2,
                                       max_speed_mps=0.3)
    assert campaign.failure_count <= 4, campaign.reason_counts


def test_a_campaign_judges_the_deck_offset_too() -> None:
    campaign = montecarlo.run_campaign(scenarios.builtin("landing-straight"), 4, 1, progress=False, jobs=2,
                                       max_offset_m=1e-6)
    assert campaign.landed_count == 4 and campaign.failure_count == 4  # every contact is more than 1 um off centre


def test_the_bridge_flies_the_scenario_s_landing_table() -> None:
    args = cli._parser().parse_args(["fly", "--takeoff", "10", "--scenario", "landing-straight",
                                     "--landing.retries", "3", "--landing.final_approach.speed_mps", "0.15"])
    o = cli._fly_options(args)
    config = lg.LandingController(o.landing_config()).config
    assert config.retries == 3 and config.final_approach.speed_mps == 0.15
    assert config.go_around_height_m == scenarios.builtin("landing-straight").landing.go_around_height_m
    with pytest.raises(scenarios.ScenarioError, match="landing.bogus"):
        _scenario(landing={"bogus": 1})