"""Issue 24: campaigns in SITL's wind. An envelope draws the autopilot model's wind ([autopilot]: SIM_WIND_SPD,
SIM_WIND_DIR, SIM_WIND_TURB as sim_wind_*), the built-in landing-circle-wind (0-10 m/s from any direction, turbulence
0-3 m/s) among them; the drawn wind is the one flown; and landing-circle lands in the mean wind. The whole envelope's
figures (its turbulence above 1.5 m/s costs the azimuth at the box) are BENCHMARKS.md's "Wind (issue 24)"."""

from __future__ import annotations

import math
import pathlib

import pytest

import landguide as lg
from landguide import montecarlo, scenarios, sim


def test_the_wind_envelope_draws_the_autopilot_s_wind_and_it_is_flown() -> None:
    base = scenarios.builtin("landing-circle")
    envelope = montecarlo.load_envelope("landing-circle-wind")
    assert envelope.ranges["autopilot"] == {"sim_wind_spd_mps": (0.0, 10.0), "sim_wind_dir_rad": (-math.pi, math.pi),
                                            "sim_wind_turb_mps": (0.0, 3.0)}
    drawn = [montecarlo.draw(base.data, envelope, 5, run) for run in range(40)]
    speeds = [d["autopilot"]["sim_wind_spd_mps"] for d in drawn]
    assert 0.0 <= min(speeds) < 2.0 and 8.0 < max(speeds) <= 10.0
    data = next(d for d in drawn if d["autopilot"]["sim_wind_spd_mps"] > 7.0 and d["autopilot"]["sim_wind_turb_mps"] > 2.0)
    scenario = scenarios.from_dict(data)
    assert scenario.autopilot.sim_wind_spd_mps == data["autopilot"]["sim_wind_spd_mps"]
    windy = sim.landing_summary_dict(sim.simulate_landing(scenario, record=False))
    still = dict(data, autopilot={})
    calm = sim.landing_summary_dict(sim.simulate_landing(scenarios.from_dict(still), record=False))
    assert windy["landed"] and calm["landed"]
    assert abs(windy["time_s"] - calm["time_s"]) > 0.1 or abs(windy["zeta_error_rad"] - calm["zeta_error_rad"]) > 1e-3


def test_an_envelope_s_autopilot_keys_are_checked_by_name(tmp_path: pathlib.Path) -> None:
    path = tmp_path / "env.toml"
    path.write_text("[autopilot]\nsim_wind_gust_mps = [0, 3]\n")
    with pytest.raises(scenarios.ScenarioError, match="autopilot.sim_wind_gust_mps"):
        montecarlo.load_envelope(path)
    path.write_text("[autopilot]\nsim_wind_spd_mps = [0, 300]\n")  # drawn past its range: refused at the campaign's start
    with pytest.raises(scenarios.ScenarioError, match="autopilot.sim_wind_spd_mps"):
        montecarlo.run_campaign(scenarios.builtin("landing-circle"), 2, 1, montecarlo.load_envelope(path),
                                progress=False)


@pytest.mark.full
def test_the_circle_s_campaign_lands_in_sitl_s_mean_wind() -> None:
    """landing-circle-wind with its turbulence held to 0-1 m/s (the mean wind 0-10 m/s from any direction as drawn):
    within 0.5 m/s, 5 deg and 0.5 m on the truth. 150 runs, seed 3: 2 miss (98.7 %), both on the envelope's
    tightest circles (0.35-0.39 rad/s at 3.7-4.2 m/s) against 6.5-6.9 m/s of wind: the range grew after the phase
    switch, the copter at its lean limit (ANGLE_MAX 30 deg holds 9.6 m/s of airspeed); one then lost its line."""
    envelope = montecarlo.load_envelope("landing-circle-wind")
    envelope.ranges["autopilot"]["sim_wind_turb_mps"] = (0.0, 1.0)
    campaign = montecarlo.run_campaign(scenarios.builtin("landing-circle"), 150, 3, envelope, progress=False, jobs=2)
    assert campaign.failure_count <= 3, campaign.report()["failures"]
