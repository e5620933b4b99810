"""Issue 24's campaigns, small (BENCHMARKS.md has them at 1000 runs): GNSS as it is (both receivers' wandering
biases) moves the contact metres off the deck's centre; the downward camera's relative fixes, with the estimator's
bias model, bring it back to centimetres when the UAV's own frame holds still (its receiver's bias off), and land
nearly every run with both biases on (its frame's drift still spreads the contact: BENCHMARKS.md)."""

from __future__ import annotations

import numpy as np

from landguide import montecarlo, params, scenarios


def _campaign(name: str, runs: int, over: dict | None = None) -> montecarlo.Campaign:  # type: ignore[type-arg]
    base = scenarios.builtin(name)
    scenario = scenarios.from_dict(params.merged(base.data, over or {})) if over else base
    return montecarlo.run_campaign(scenario, runs, 1, progress=False, jobs=2, max_speed_mps=0.3)


def _offsets(c: montecarlo.Campaign) -> np.ndarray:
    assert c.summaries is not None
    return np.array([s["contact_offset_m"] for s in c.summaries if s["contact_offset_m"] is not None])


def test_gnss_biases_without_a_relative_fix_land_metres_off_centre() -> None:
    c = _campaign("landing-circle-gnss", 40)
    assert c.failure_count == 40  # none within 0.5 m, 0.3 m/s and 5 deg (1000 runs: BENCHMARKS.md)
    assert np.percentile(_offsets(c), 50) > 1.0


def test_the_camera_brings_the_contact_to_the_centre() -> None:
    # the deck's receiver's bias estimated through the camera's fixes (the UAV's receiver exact: its frame still)
    c = _campaign("landing-circle-camera", 60, {"simulation": {"uav_gnss": {"bias_sigma_m": 0.0}}})
    offsets = _offsets(c)
    assert c.landed_count == 60 and len(offsets) == 60
    assert np.percentile(offsets, 95) < 0.2 and c.failure_count <= 12
    assert c.summaries is not None and all(s["relative_used"] > 100 for s in c.summaries)
    # both biases: the camera still lands nearly every run on the deck, within a metre
    both = _campaign("landing-circle-camera", 40)
    assert both.landed_count >= 36 and np.percentile(_offsets(both), 50) < 1.0
