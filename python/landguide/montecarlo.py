"""Monte-Carlo campaigns: a scenario's start and its vehicle's motion randomized inside an envelope, run in parallel.

Run i of a campaign with seed S draws from numpy.random.default_rng([S, i]), so a run is the same on every machine
and backend; each failure is written as a scenario file that ``landguide simulate --scenario-file`` replays
exactly. Runs go to a thread pool on all cores (the core's simulator releases the GIL), or to a Dask cluster
(``backend="dask"``, optional: ``pip install "dask[distributed]"``) to scale past one machine.

An envelope file is TOML with the tables [initial] and [target] of a scenario; each key is ``[low, high]`` (drawn
uniformly) or a single value (fixed); ``target.kind`` may be a list of kinds to choose from::

    [initial]
    r_xy0_m = [15.0, 30.0]
    psi0_rad = ["-pi", "pi"]
    [target]
    kind = ["straight", "constant-turn"]
    speed_mps = [1.0, 5.0]
"""

from __future__ import annotations

import concurrent.futures
import copy
import json
import math
import os
import pathlib
import sys
from dataclasses import dataclass, field
from typing import Any, Callable, Iterable, Mapping

import numpy as np

import landguide as lg
from landguide import scenarios
from landguide.scenarios import ScenarioError, number
from landguide.sim import simulate, summary_dict

# The keys an envelope may draw: a scenario's initial conditions and its vehicle's motion (not its speed ceiling).
_INITIAL_KEYS = scenarios.INITIAL_KEYS
_TARGET_KEYS = tuple(k for k in scenarios.TARGET_KEYS if k != "speed_max_mps")


@dataclass
class Envelope:
    """Ranges to draw from: {table: {key: (low, high)}}, and the vehicle kinds to choose among."""

    ranges: dict[str, dict[str, tuple[float, float]]]
    kinds: list[str] = field(default_factory=list)


def default_envelope(base: scenarios.Scenario) -> Envelope:
    """Around a scenario: range, height, speeds within x0.5-1.5 of its values, bearing and headings all round."""
    c = base.config
    ranges: dict[str, dict[str, tuple[float, float]]] = {
        "initial": {
            "r_xy0_m": (0.5 * c.r_xy0_m, 1.5 * c.r_xy0_m),
            "r_z0_m": (1.5 * c.r_z0_m, 0.5 * c.r_z0_m) if c.r_z0_m < 0 else (c.r_z0_m, c.r_z0_m),
            "psi0_rad": (-math.pi, math.pi),
            "v_p0_mps": (0.5 * c.v_p0_mps, 1.5 * c.v_p0_mps),
            "alpha_p0_rad": (-math.pi, math.pi),
        },
        "target": {},
    }
    t = c.target
    if t.kind != lg.MotionKind.Stationary:
        ranges["target"]["speed_mps"] = (0.5 * t.speed_mps, 1.5 * t.speed_mps)
        ranges["target"]["heading_rad"] = (-math.pi, math.pi)
    for key in ("turn_rate_rads", "amplitude_rads", "omega_rads", "accel_mps2"):
        value = getattr(t, key)
        if value != 0.0:
            ranges["target"][key] = tuple(sorted((0.5 * value, 1.5 * value)))  # type: ignore[assignment]
    return Envelope(ranges=ranges)


def load_envelope(path: str | pathlib.Path) -> Envelope:
    """Reads an envelope file; errors name the key."""
    source = str(path)
    try:
        text = pathlib.Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as err:
        raise ScenarioError(f"cannot read it ({getattr(err, 'strerror', None) or err})", "file", source) from None
    try:
        data = scenarios.tomllib.loads(text)
    except (scenarios.tomllib.TOMLDecodeError, RecursionError) as err:
        raise ScenarioError(f"not valid TOML ({str(err)[:120]})", "file", source) from None
    unknown = sorted(set(data) - {"initial", "target"})
    if unknown:
        raise ScenarioError("unknown table; an envelope has [initial] and [target]", unknown[0], source)
    allowed = {"initial": _INITIAL_KEYS, "target": _TARGET_KEYS + ("kind",)}
    ranges: dict[str, dict[str, tuple[float, float]]] = {"initial": {}, "target": {}}
    kinds: list[str] = []
    for table, keys in allowed.items():
        for key, value in data.get(table, {}).items():
            where = f"{table}.{key}"
            if key not in keys:
                raise ScenarioError(f"unknown key; [{table}] knows {', '.join(keys)}", where, source)
            if key == "kind":
                kinds = [value] if isinstance(value, str) else list(value)
                for kind in kinds:
                    if kind not in scenarios.MOTION_KINDS:
                        raise ScenarioError(f"unknown kind {kind!r}", where, source)
                continue
            if isinstance(value, list):
                if len(value) != 2:
                    raise ScenarioError("a range is [low, high]", where, source)
                low, high = number(value[0], where, source), number(value[1], where, source)
                if low > high:
                    raise ScenarioError(f"low {low} exceeds high {high}", where, source)
            else:
                low = high = number(value, where, source)
            ranges[table][key] = (low, high)
    return Envelope(ranges=ranges, kinds=kinds)


def draw(base: Mapping[str, Any], envelope: Envelope, seed: int, run: int) -> dict[str, Any]:
    """The scenario data of run `run` of campaign `seed`: base with the envelope's keys drawn."""
    rng = np.random.default_rng([seed, run])
    data = copy.deepcopy(dict(base))
    data["name"] = f"{data.get('name', 'scenario')}-mc{seed}-{run}"
    data["description"] = f"Monte-Carlo run {run} of seed {seed} around {base.get('name', 'a scenario')}"
    for table in ("initial", "target"):
        section = dict(data.get(table, {}))
        for key, (low, high) in sorted(envelope.ranges.get(table, {}).items()):
            section[key] = float(rng.uniform(low, high)) if high > low else float(low)
        data[table] = section
    if envelope.kinds:
        data["target"]["kind"] = envelope.kinds[int(rng.integers(len(envelope.kinds)))]
    return data


def run_one(data: Mapping[str, Any]) -> dict[str, Any]:
    """Runs one drawn scenario without recording; returns its JSON summary (picklable: for any backend)."""
    return summary_dict(simulate(scenarios.from_dict(data), record=False))


@dataclass
class Campaign:
    """What a campaign came to: one summary per run, in run order, and the drawn scenario data."""

    base_name: str
    seed: int
    summaries: list[dict[str, Any]]
    drawn: list[dict[str, Any]]
    max_speed_mps: float
    max_angle_rad: float

    def succeeded(self, s: Mapping[str, Any]) -> bool:
        """Touchdown with relative speed and both approach-angle errors inside the tolerances."""
        return bool(s["landed"] and s["relative_speed_mps"] <= self.max_speed_mps
                    and abs(s["zeta_error_rad"]) <= self.max_angle_rad
                    and abs(s["theta_error_rad"]) <= self.max_angle_rad)

    def failures(self) -> list[int]:
        return [i for i, s in enumerate(self.summaries) if not self.succeeded(s)]

    def report(self) -> dict[str, Any]:
        runs = len(self.summaries)
        landed = [s for s in self.summaries if s["landed"]]

        def stats(values: Iterable[float]) -> dict[str, float] | None:
            v = np.abs(np.asarray(list(values), dtype=float))
            if v.size == 0:
                return None
            return {"p50": float(np.percentile(v, 50)), "p95": float(np.percentile(v, 95)), "max": float(v.max())}

        reasons: dict[str, int] = {}
        for s in self.summaries:
            reasons[s["reason"]] = reasons.get(s["reason"], 0) + 1
        return {
            "scenario": self.base_name,
            "seed": self.seed,
            "runs": runs,
            "success_rate": (runs - len(self.failures())) / runs if runs else 0.0,
            "touchdown_rate": len(landed) / runs if runs else 0.0,
            "tolerances": {"relative_speed_mps": self.max_speed_mps, "angle_rad": self.max_angle_rad},
            "reasons": reasons,
            "touchdown": {key: stats(s[key] for s in landed) for key in (
                "relative_speed_mps", "r_xy_dot_mps", "r_z_dot_mps", "zeta_error_rad", "theta_error_rad",
                "alpha_error_rad", "time_s")},
            "peaks": {key: stats(s[key] for s in self.summaries) for key in (
                "v_p_max_mps", "v_p_dot_abs_max_mps2", "alpha_p_dot_abs_max_rads", "gamma_dot_abs_max_rads")},
            "failures": [{"run": i, "seed": self.seed, "reason": self.summaries[i]["reason"],
                          "relative_speed_mps": self.summaries[i]["relative_speed_mps"]} for i in self.failures()],
        }


def _progress(total: int, enabled: bool) -> Any:
    if not enabled:
        return None
    from tqdm import tqdm

    return tqdm(total=total, unit="run", file=sys.stderr, dynamic_ncols=True)


def run_campaign(base: scenarios.Scenario, runs: int, seed: int, envelope: Envelope | None = None, *,
                 jobs: int | None = None, backend: str = "threads", dask_address: str | None = None,
                 progress: bool = True, max_speed_mps: float = 0.5, max_angle_rad: float = math.radians(5.0),
                 on_result: Callable[[int, dict[str, Any]], None] | None = None) -> Campaign:
    """Runs `runs` randomized engagements around `base`; backends: "threads" (all cores) or "dask"."""
    if runs < 1:
        raise ValueError(f"runs must be at least 1, got {runs}")
    envelope = envelope or default_envelope(base)
    drawn = [draw(base.data, envelope, seed, i) for i in range(runs)]
    for data in drawn[:1]:
        scenarios.from_dict(data)  # a bad envelope fails here, with its key, not in a worker
    summaries: list[dict[str, Any] | None] = [None] * runs
    bar = _progress(runs, progress)

    def done(i: int, summary: dict[str, Any]) -> None:
        summaries[i] = summary
        if on_result is not None:
            on_result(i, summary)
        if bar is not None:
            bar.update(1)

    try:
        if backend == "threads":
            with concurrent.futures.ThreadPoolExecutor(max_workers=jobs or os.cpu_count() or 1) as pool:
                futures = {pool.submit(run_one, data): i for i, data in enumerate(drawn)}
                for future in concurrent.futures.as_completed(futures):
                    done(futures[future], future.result())
        elif backend == "dask":
            try:
                from dask.distributed import Client, as_completed
            except ImportError as err:
                raise RuntimeError('the dask backend needs dask.distributed: pip install "dask[distributed]"') from err
            client = Client(dask_address) if dask_address else Client(processes=False, n_workers=1,
                                                                       threads_per_worker=jobs or os.cpu_count() or 1)
            try:
                futures = client.map(run_one, drawn, pure=False)
                index = {f.key: i for i, f in enumerate(futures)}
                for future in as_completed(futures):
                    done(index[future.key], future.result())
            finally:
                client.close()
        else:
            raise ValueError(f"backend must be 'threads' or 'dask', got {backend!r}")
    finally:
        if bar is not None:
            bar.close()
    return Campaign(base_name=base.name, seed=seed, summaries=[s for s in summaries if s is not None],
                    drawn=drawn, max_speed_mps=max_speed_mps, max_angle_rad=max_angle_rad)


def write_outputs(campaign: Campaign, out_dir: str | pathlib.Path) -> dict[str, Any]:
    """Writes report.json, runs.json, histograms.png and failures/run_NNNNN.toml; returns the report."""
    out = pathlib.Path(out_dir)
    (out / "failures").mkdir(parents=True, exist_ok=True)
    report = campaign.report()
    for failure in report["failures"]:
        path = out / "failures" / f"run_{failure['run']:05d}.toml"
        path.write_text(scenarios.to_toml(campaign.drawn[failure["run"]]))
        failure["replay"] = f"landguide simulate --scenario-file {path}"
    (out / "report.json").write_text(json.dumps(report, indent=2) + "\n")
    (out / "runs.json").write_text(json.dumps(campaign.summaries) + "\n")
    plot_histograms(campaign, out / "histograms.png")
    return report


def plot_histograms(campaign: Campaign, path: str | pathlib.Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    landed = [s for s in campaign.summaries if s["landed"]]
    panels = [
        ("relative_speed_mps", 1.0, "touchdown relative speed (m/s)"),
        ("r_z_dot_mps", 1.0, "touchdown vertical rate (m/s)"),
        ("zeta_error_rad", 180 / math.pi, "azimuth error at touchdown (deg)"),
        ("theta_error_rad", 180 / math.pi, "elevation error at touchdown (deg)"),
        ("time_s", 1.0, "time to touchdown (s)"),
        ("v_p_max_mps", 1.0, "peak UAV speed (m/s)"),
    ]
    fig, axes = plt.subplots(2, 3, figsize=(12, 6.5))
    for ax, (key, scale, label) in zip(axes.flat, panels):
        source = campaign.summaries if key == "v_p_max_mps" else landed
        values = np.asarray([s[key] for s in source], dtype=float) * scale
        ax.hist(values, bins=30, color="tab:blue", alpha=0.8)
        ax.set_xlabel(label)
        ax.set_ylabel("runs")
        ax.grid(True, alpha=0.3)
    report = campaign.report()
    fig.suptitle(f"{campaign.base_name}: {report['runs']} runs, seed {campaign.seed}, "
                 f"success {100 * report['success_rate']:.1f} %, touchdown {100 * report['touchdown_rate']:.1f} %")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
