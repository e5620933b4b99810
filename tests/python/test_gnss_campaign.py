"""Issue 24's campaigns, small (BENCHMARKS.md has them at 10,000 runs): GNSS as it is (both receivers' wandering
biases, smoothed as real receivers' are) moves the contact metres off the deck's centre; the downward camera's
relative fixes, with the estimator's bias and frame-drift model, bring it to centimetres with both biases on."""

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
    assert c.failure_count == 40  # none within 0.5 m, 0.3 m/s and 5 deg (10,000 runs: BENCHMARKS.md)
    assert np.percentile(_offsets(c), 50) > 1.0


def test_the_camera_brings_the_contact_to_the_centre_with_both_biases() -> None:
    c = _campaign("landing-circle-camera", 200)
    offsets = _offsets(c)
    assert c.landed_count == 200 and len(offsets) == 200
    assert np.percentile(offsets, 95) < 0.15  # issue 24's target
    assert c.failure_count <= 10  # 96.5 % here; 97 % over 10,000 runs (BENCHMARKS.md), short of the 99 %
    assert c.summaries is not None and all(s["relative_used"] > 100 for s in c.summaries)


def test_the_frame_drift_model_is_what_holds_the_camera_fixes_together() -> None:
    # u off: the deck seen through the camera moves with the UAV frame's drift, which the velocity fixes do not carry
    c = _campaign("landing-circle-camera", 100, {"landing": {"estimator": {"drift_sigma_mps": 0.0}}})
    assert c.failure_count >= 50
