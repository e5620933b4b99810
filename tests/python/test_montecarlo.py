"""Monte-Carlo campaigns: reproducible draws, failures that replay exactly, the report and the histogram, the
thread pool and the Dask backend agreeing run for run."""

from __future__ import annotations

import json
import math
import pathlib

import numpy as np
import pytest

from landguide import cli, montecarlo, scenarios, sim


def test_draws_are_reproducible_and_inside_the_envelope() -> None:
    base = scenarios.builtin("paper-sitl-straight")
    envelope = montecarlo.default_envelope(base)
    a = montecarlo.draw(base.data, envelope, seed=7, run=3)
    assert a == montecarlo.draw(base.data, envelope, seed=7, run=3)
    assert a != montecarlo.draw(base.data, envelope, seed=7, run=4)
    assert 10.0 <= a["initial"]["r_xy0_m"] <= 30.0 and 1.5 <= a["target"]["speed_mps"] <= 4.5


def test_campaign_report_failures_replay_exactly(tmp_path: pathlib.Path) -> None:
    base = scenarios.builtin("paper-sitl-circle")
    campaign = montecarlo.run_campaign(base, runs=40, seed=11, progress=False, max_speed_mps=0.1)
    report = montecarlo.write_outputs(campaign, tmp_path)
    assert report["runs"] == 40 and 0.0 <= report["success_rate"] <= report["touchdown_rate"] <= 1.0
    assert sum(report["reasons"].values()) == 40
    assert (tmp_path / "histograms.png").stat().st_size > 20_000
    assert json.loads((tmp_path / "report.json").read_text())["seed"] == 11
    assert report["failures"], "a 0.1 m/s tolerance on this envelope leaves failures to replay"
    for failure in report["failures"][:3]:
        replay = sim.summary_dict(sim.simulate(scenarios.load(tmp_path / "failures" /
                                                              f"run_{failure['run']:05d}.toml"), record=False))
        assert replay == campaign.summaries[failure["run"]] | {"scenario": replay["scenario"]}


def test_envelope_file_and_its_errors(tmp_path: pathlib.Path) -> None:
    path = tmp_path / "env.toml"
    path.write_text('[initial]\nr_xy0_m = [10, 20]\npsi0_rad = ["-pi", "pi"]\n[target]\n'
                    'kind = ["straight", "constant-turn"]\nspeed_mps = [1, 3]\nturn_rate_rads = 0.05\n')
    envelope = montecarlo.load_envelope(path)
    assert envelope.ranges["initial"]["psi0_rad"] == (-math.pi, math.pi) and len(envelope.kinds) == 2
    path.write_text("[initial]\nr_xy0_m = [20, 10]\n")
    with pytest.raises(scenarios.ScenarioError, match="initial.r_xy0_m"):
        montecarlo.load_envelope(path)
    path.write_text("[initial]\naltitude_ft = [1, 2]\n")
    with pytest.raises(scenarios.ScenarioError, match="initial.altitude_ft"):
        montecarlo.load_envelope(path)


def test_dask_backend_agrees_with_the_thread_pool() -> None:
    pytest.importorskip("dask.distributed")
    base = scenarios.builtin("paper-sitl-straight")
    threads = montecarlo.run_campaign(base, runs=8, seed=5, progress=False)
    dask = montecarlo.run_campaign(base, runs=8, seed=5, progress=False, backend="dask", jobs=2)
    assert threads.summaries == dask.summaries


def test_cli_montecarlo(tmp_path: pathlib.Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert cli.main(["montecarlo", "--scenario", "paper-sitl-straight", "--runs", "16", "--seed", "2", "--out",
                     str(tmp_path), "--no-progress"]) == 0
    out = capsys.readouterr().out
    assert "16 runs, seed 2" in out and (tmp_path / "report.json").is_file()


def test_cli_montecarlo_tolerances_are_declared_once_and_checked(tmp_path: pathlib.Path,
                                                                  capsys: pytest.CaptureFixture[str]) -> None:
    assert cli.main(["montecarlo", "--scenario", "paper-sitl-straight", "--runs", "4", "--max-speed", "0.3",
                     "--max-offset-m", "0.2", "--out", str(tmp_path), "--no-progress"]) == 0
    report = json.loads((tmp_path / "report.json").read_text())
    assert report["tolerances"]["relative_speed_mps"] == 0.3
    assert montecarlo.Campaign.__dataclass_fields__["max_offset_m"].default == montecarlo.TOLERANCES.max_offset_m
    capsys.readouterr()
    assert cli.main(["montecarlo", "--scenario", "paper-sitl-straight", "--max-speed", "-1", "--out",
                     str(tmp_path)]) == 2
    assert "max_speed_mps: must be positive" in capsys.readouterr().err


def test_runs_stream_drawn_by_their_workers(tmp_path: pathlib.Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """Issue 11, row 10: --runs 10^12 drew every scenario up front, printed nothing and grew toward out-of-memory.
    Now each run is drawn by its worker, at most 4 a worker are in flight, the summaries stream to runs.jsonl, and
    the streamed campaign reports what the kept one does."""
    base = scenarios.builtin("paper-sitl-straight")
    draws: list[int] = []
    real_draw = montecarlo.draw

    def counting_draw(*args, **kwargs):  # type: ignore[no-untyped-def]
        draws.append(1)
        return real_draw(*args, **kwargs)

    monkeypatch.setattr(montecarlo, "draw", counting_draw)
    in_flight: list[int] = []
    results = [0]

    def on_result(i: int, summary: dict) -> None:  # type: ignore[type-arg]
        results[0] += 1
        in_flight.append(len(draws) - 1 - results[0])  # drawn (less the envelope's check) and not yet finished

    runs_path = tmp_path / "runs.jsonl"
    streamed = montecarlo.run_campaign(base, runs=60, seed=3, jobs=2, progress=False, on_result=on_result,
                                       runs_path=runs_path)
    assert max(in_flight) <= 4 * 2, in_flight
    assert streamed.summaries is None
    lines = [json.loads(line) for line in runs_path.read_text().splitlines()]
    assert sorted(line["run"] for line in lines) == list(range(60))
    kept = montecarlo.run_campaign(base, runs=60, seed=3, jobs=2, progress=False)
    assert kept.summaries is not None
    assert {line["run"]: {k: v for k, v in line.items() if k != "run"} for line in lines} == dict(
        enumerate(kept.summaries))
    assert streamed.report() == kept.report()
    report = montecarlo.write_outputs(streamed, tmp_path)
    assert report["failure_count"] == len(report["failures"]) == len(streamed.failures())
    assert len(runs_path.read_text().splitlines()) == 60  # write_outputs did not write it again


def test_memory_is_flat_in_the_run_count_and_counts_stay_exact(tmp_path: pathlib.Path) -> None:
    """Issue 11, row 10: what a campaign keeps in memory grew by 90 bytes a run. The percentiles and histograms now
    come from every run up to sample_runs (10^6 by default) and beyond from every k-th (the runs are independent
    draws, so that is a uniform sample); counts, rates, maxima and failures stay exact over every run. Here with
    sample_runs = 50: 300 runs keep the columns of 50 (runs 0, 6, 12, ...), and the report agrees with runs.jsonl."""
    base = scenarios.builtin("paper-sitl-straight")
    runs_path = tmp_path / "runs.jsonl"
    campaign = montecarlo.run_campaign(base, runs=300, seed=5, jobs=2, progress=False, runs_path=runs_path,
                                       sample_runs=50, max_angle_rad=math.radians(0.5))
    assert campaign.stride == 6 and all(column.size == 50 for column in campaign.columns.values())
    lines = sorted((json.loads(line) for line in runs_path.read_text().splitlines()), key=lambda line: line["run"])
    report = campaign.report()
    assert report["percentiles_from"] == {"runs": 50, "every": 6}
    landed = [line for line in lines if line["landed"]]
    assert report["touchdown_rate"] == len(landed) / 300
    for key in ("relative_speed_mps", "zeta_error_rad", "time_s"):
        assert report["touchdown"][key]["max"] == max(abs(line[key]) for line in landed)
        sampled = [abs(line[key]) for line in landed if line["run"] % 6 == 0]
        assert report["touchdown"][key]["p50"] == float(np.percentile(sampled, 50))
    assert report["peaks"]["v_p_max_mps"]["max"] == max(line["v_p_max_mps"] for line in lines)
    failed = [line["run"] for line in lines if not campaign.success(line)]
    assert failed, "a 0.5 deg tolerance fails some runs"
    assert report["failure_count"] == len(failed) and [f["run"] for f in report["failures"]] == failed
    reasons: dict[str, int] = {}
    for line in lines:
        reasons[line["reason"]] = reasons.get(line["reason"], 0) + 1
    assert report["reasons"] == reasons


def test_the_failures_kept_are_the_first_ones(monkeypatch: pytest.MonkeyPatch) -> None:
    """Past MAX_FAILURE_FILES failures the report lists the lowest-numbered ones, whatever order they finished in."""
    monkeypatch.setattr(montecarlo, "MAX_FAILURE_FILES", 3)
    campaign = montecarlo.Campaign(base_name="x", base_data={}, envelope=montecarlo.Envelope({}), seed=0,
                                   runs=10, max_speed_mps=0.3, max_angle_rad=0.1)
    failed = {"landed": False, "reason": "TimeLimit", **{k: 0.0 for k in montecarlo._TOUCHDOWN_KEYS},
              **{k: 1.0 for k in montecarlo._PEAK_KEYS}}
    for run in (9, 4, 7, 1, 8, 2):
        campaign.add(run, failed)
    assert campaign.failures() == [1, 2, 4] and campaign.failure_count == 6
