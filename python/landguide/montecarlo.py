"""Monte-Carlo campaigns: a scenario's start and its vehicle's motion randomized inside an envelope, run in parallel.

Run i of a campaign with seed S draws from numpy.random.default_rng([S, i]), so a run is the same on every machine
and backend; each failure is written as a scenario file that ``landguide simulate --scenario-file`` replays
exactly. Runs go to a thread pool on all cores (the core's simulator releases the GIL), or to a Dask cluster
(``backend="dask"``, optional: ``pip install "dask[distributed]"``) to scale past one machine.

An envelope file is TOML with the tables [initial], [target] and (the autopilot model's runs) [autopilot] of a
scenario; each key is ``[low, high]`` (drawn uniformly) or a single value (fixed); ``target.kind`` may be a list of
kinds to choose from; a built-in envelope (envelopes/NAME.toml in the package, e.g. landing-circle-wind: SITL's wind
0-10 m/s from any direction, turbulence 0-3 m/s) is named without its path::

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
import heapq
import json
import math
import os
import pathlib
import sys
from dataclasses import dataclass, field
from typing import Any, Callable, Mapping

import numpy as np

import landguide as lg
from landguide import params, scenarios
from landguide.params import option
from landguide.scenarios import ScenarioError, number
from landguide.sim import landing_summary_dict, simulate, simulate_landing, summary_dict

# The keys an envelope may draw: a scenario's initial conditions and its vehicle's motion (the numbers of their tables,
# but the speed ceiling).
_INITIAL_KEYS = tuple(p.name for p in lg.InitialConditions.table().params)
_TARGET_KEYS = tuple(p.name for p in lg.TargetMotion.table().params
                     if p.type == lg.ParamType.Real and p.name != "speed_max_mps")
_KIND = next(p for p in lg.TargetMotion.table().params if p.name == "kind")
# ... and the autopilot model's numbers (the wind: sim_wind_spd_mps, sim_wind_dir_rad, sim_wind_turb_mps, ...)
_AUTOPILOT_KEYS = tuple(p.name for p in lg.AutopilotConfig.table().params if p.type == lg.ParamType.Real)
_TABLES = ("initial", "target", "autopilot")


@dataclass
class Envelope:
    """Ranges to draw from: {table: {key: (low, high)}}, and the vehicle kinds to choose among."""

    ranges: dict[str, dict[str, tuple[float, float]]]
    kinds: list[str] = field(default_factory=list)


def default_envelope(base: scenarios.Scenario) -> Envelope:
    """Around a scenario: range, height, speeds within x0.5-1.5 of its values, bearing and headings all round."""
    c = base.config.initial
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
    t = base.config.target
    if t.kind != lg.MotionKind.Stationary:
        ranges["target"]["speed_mps"] = (0.5 * t.speed_mps, 1.5 * t.speed_mps)
        ranges["target"]["heading_rad"] = (-math.pi, math.pi)
    for key in ("turn_rate_rads", "amplitude_rads", "omega_rads", "accel_mps2"):
        value = getattr(t, key)
        if value != 0.0:
            ranges["target"][key] = tuple(sorted((0.5 * value, 1.5 * value)))  # type: ignore[assignment]
    return Envelope(ranges=ranges)


def builtin_envelopes() -> list[str]:
    return sorted(p.name[:-5] for p in (scenarios.resources.files("landguide") / "envelopes").iterdir()
                  if p.name.endswith(".toml"))


def load_envelope(path: str | pathlib.Path) -> Envelope:
    """Reads an envelope file, or a built-in envelope by name; errors name the key."""
    if isinstance(path, str) and not path.endswith(".toml") and path in builtin_envelopes():
        path = pathlib.Path(str(scenarios.resources.files("landguide") / "envelopes" / f"{path}.toml"))
    source = str(path)
    try:
        text = pathlib.Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as err:
        raise ScenarioError(f"cannot read it ({getattr(err, 'strerror', None) or err})", "file", source) from None
    try:
        data = scenarios.tomllib.loads(text)
    except (scenarios.tomllib.TOMLDecodeError, RecursionError) as err:
        raise ScenarioError(f"not valid TOML ({str(err)[:120]})", "file", source) from None
    unknown = sorted(set(data) - set(_TABLES))
    if unknown:
        raise ScenarioError("unknown table; an envelope has [initial], [target] and [autopilot]", unknown[0], source)
    allowed = {"initial": _INITIAL_KEYS, "target": _TARGET_KEYS + ("kind",), "autopilot": _AUTOPILOT_KEYS}
    ranges: dict[str, dict[str, tuple[float, float]]] = {"initial": {}, "target": {}, "autopilot": {}}
    kinds: list[str] = []
    for table, keys in allowed.items():
        for key, value in data.get(table, {}).items():
            where = f"{table}.{key}"
            if key not in keys:
                raise ScenarioError(f"unknown key; [{table}] knows {', '.join(keys)}", where, source)
            if key == "kind":
                kinds = [value] if isinstance(value, str) else list(value)
                for kind in kinds:
                    if kind not in params.choice_names(_KIND):
                        raise ScenarioError(f"unknown kind {kind!r}; the kinds are "
                                            f"{', '.join(params.choice_names(_KIND))}", where, source)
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
    for table in _TABLES:
        if table == "autopilot" and not envelope.ranges.get(table):
            continue  # left as the scenario has it (absent or not)
        section = dict(data.get(table, {}))
        for key, (low, high) in sorted(envelope.ranges.get(table, {}).items()):
            section[key] = float(rng.uniform(low, high)) if high > low else float(low)
        data[table] = section
    if envelope.kinds:
        data["target"]["kind"] = envelope.kinds[int(rng.integers(len(envelope.kinds)))]
    if data.get("simulation", {}).get("model") == "autopilot":  # the run's own noise, replayed by its file
        data["simulation"] = {**data["simulation"], "seed": int(rng.integers(2 ** 31))}
    return data


def run_one(data: Mapping[str, Any]) -> dict[str, Any]:
    """Runs one drawn scenario without recording, in its model; returns its JSON summary (picklable: for any
    backend). The autopilot model's run is LandingSim's, its noise seeded by the run (simulation.seed)."""
    scenario = scenarios.from_dict(data)
    if scenario.model == "autopilot":
        return landing_summary_dict(simulate_landing(scenario, record=False))
    return summary_dict(simulate(scenario, record=False))


def run_drawn(base: Mapping[str, Any], envelope: Envelope, seed: int, run: int) -> dict[str, Any]:
    """Draws run `run` of campaign `seed` and runs it: the worker's whole job, so nothing is drawn up front."""
    return run_one(draw(base, envelope, seed, run))


# The per-run figures a report and its histograms are made of, kept as one float64 column each (90 bytes a run with
# the landed flag and the reason); the touchdown's and the peaks'.
_TOUCHDOWN_KEYS = ("relative_speed_mps", "r_xy_dot_mps", "r_z_dot_mps", "zeta_error_rad", "theta_error_rad",
                   "alpha_error_rad", "time_s", "contact_offset_m")
_PEAK_KEYS = ("v_p_max_mps", "v_p_dot_abs_max_mps2", "alpha_p_dot_abs_max_rads", "gamma_dot_abs_max_rads")
MAX_FAILURE_FILES = 1000  # failures/run_NNNNN.toml written for the first this many failures (the report counts all)
# The percentiles and histograms come from every run up to this many, beyond it from every k-th run (runs are
# independent draws, so that is a uniform sample of them): at most 90 MB whatever --runs is. Counts, rates, maxima
# and the failures are exact over every run.
SAMPLE_RUNS = 1_000_000


@dataclass(frozen=True)
class Tolerances:
    """What a run must meet to count as a success (the campaign's flags: --max-speed-mps, ...)."""

    max_speed_mps: float = option(0.5, "m/s", "success: touchdown relative speed at most this", low=0.0,
                                  low_open=True, aliases=("--max-speed",))
    max_angle_deg: float = option(5.0, "deg", "success: azimuth and elevation errors at most this", low=0.0,
                                  high=180.0, low_open=True)
    max_offset_m: float = option(0.5, "m", "success (the autopilot model): contact at most this from the deck's "
                                           "centre", low=0.0, low_open=True, aliases=("--max-offset",))


TOLERANCES = Tolerances()


@dataclass
class Campaign:
    """What a campaign came to: exact counts, rates, maxima and failures over every run; each sampled run's figures
    in columns (runs 0, stride, 2 stride, ...: every run unless there are more than sample_runs); its summaries
    unless they were streamed to a file (run_campaign's runs_path). A run's scenario is drawn again on demand
    (scenario_data)."""

    base_name: str
    base_data: dict[str, Any]
    envelope: Envelope
    seed: int
    runs: int
    max_speed_mps: float = TOLERANCES.max_speed_mps
    max_angle_rad: float = math.radians(TOLERANCES.max_angle_deg)
    max_offset_m: float = TOLERANCES.max_offset_m
    sample_runs: int = SAMPLE_RUNS
    summaries: list[dict[str, Any]] | None = None
    stride: int = field(init=False)
    columns: dict[str, np.ndarray] = field(init=False)
    landed: np.ndarray = field(init=False)  # the sampled runs'
    reason_counts: dict[str, int] = field(init=False, default_factory=dict)
    landed_count: int = field(init=False, default=0)
    failure_count: int = field(init=False, default=0)
    maxima: dict[str, float] = field(init=False, default_factory=dict)  # |value|: touchdowns' over the landed
    _failures: list[tuple[int, int, str, float]] = field(init=False, default_factory=list)  # heap of (-run, ...)

    def __post_init__(self) -> None:
        self.stride = max(1, math.ceil(self.runs / self.sample_runs))
        size = math.ceil(self.runs / self.stride)
        self.columns = {key: np.full(size, math.nan) for key in _TOUCHDOWN_KEYS + _PEAK_KEYS}
        self.landed = np.zeros(size, dtype=bool)

    def success(self, s: Mapping[str, Any]) -> bool:
        """A touchdown with relative speed and both approach-angle errors inside the tolerances (and, for the
        autopilot model, on the deck within max_offset_m of its centre)."""
        offset = s.get("contact_offset_m")
        return (bool(s["landed"]) and s["relative_speed_mps"] <= self.max_speed_mps
                and abs(s["zeta_error_rad"]) <= self.max_angle_rad and abs(s["theta_error_rad"]) <= self.max_angle_rad
                and (offset is None or offset <= self.max_offset_m))

    def add(self, run: int, s: Mapping[str, Any]) -> None:
        landed = bool(s["landed"])
        self.landed_count += landed
        self.reason_counts[s["reason"]] = self.reason_counts.get(s["reason"], 0) + 1
        for key in _PEAK_KEYS + (_TOUCHDOWN_KEYS if landed else ()):
            if s.get(key) is None:  # contact_offset_m: the autopilot model's alone
                continue
            value = abs(float(s[key]))
            if not value <= self.maxima.get(key, -math.inf):
                self.maxima[key] = value
        if not self.success(s):
            self.failure_count += 1
            speed = s["relative_speed_mps"]
            entry = (-run, run, str(s["reason"]), math.nan if speed is None else float(speed))
            if len(self._failures) < MAX_FAILURE_FILES:
                heapq.heappush(self._failures, entry)
            elif run < -self._failures[0][0]:
                heapq.heapreplace(self._failures, entry)
        if run % self.stride == 0:
            i = run // self.stride
            for key, column in self.columns.items():
                column[i] = math.nan if s.get(key) is None else s[key]
            self.landed[i] = landed

    def scenario_data(self, run: int) -> dict[str, Any]:
        return draw(self.base_data, self.envelope, self.seed, run)

    def failures(self) -> list[int]:
        """The failed runs' indices: the first MAX_FAILURE_FILES of them (failure_count counts every one)."""
        return sorted(entry[1] for entry in self._failures)

    def report(self) -> dict[str, Any]:
        runs = self.runs

        def stats(values: np.ndarray, key: str) -> dict[str, float] | None:
            v = np.abs(values[~np.isnan(values)])
            if v.size == 0:
                return None
            return {"p50": float(np.percentile(v, 50)), "p95": float(np.percentile(v, 95)),
                    "p99": float(np.percentile(v, 99)), "max": self.maxima[key]}

        failures = sorted((entry[1:] for entry in self._failures))
        return {
            "scenario": self.base_name,
            "seed": self.seed,
            "runs": runs,
            "success_rate": (runs - self.failure_count) / runs if runs else 0.0,
            "touchdown_rate": self.landed_count / runs if runs else 0.0,
            "tolerances": {"relative_speed_mps": self.max_speed_mps, "angle_rad": self.max_angle_rad},
            "reasons": dict(sorted(self.reason_counts.items())),
            "percentiles_from": {"runs": int(self.landed.size), "every": self.stride},
            "touchdown": {key: stats(self.columns[key][self.landed], key) for key in _TOUCHDOWN_KEYS},
            "peaks": {key: stats(self.columns[key], key) for key in _PEAK_KEYS},
            "failure_count": self.failure_count,
            "failures": [{"run": run, "seed": self.seed, "reason": reason, "relative_speed_mps": speed}
                         for run, reason, speed in failures],
        }


def _progress(total: int, enabled: bool) -> Any:
    if not enabled:
        return None
    from tqdm import tqdm

    return tqdm(total=total, unit="run", file=sys.stderr, dynamic_ncols=True)


def run_campaign(base: scenarios.Scenario, runs: int, seed: int, envelope: Envelope | None = None, *,
                 jobs: int | None = None, backend: str = "threads", dask_address: str | None = None,
                 progress: bool = True, max_speed_mps: float = TOLERANCES.max_speed_mps,
                 max_angle_rad: float = math.radians(TOLERANCES.max_angle_deg),
                 max_offset_m: float = TOLERANCES.max_offset_m,
                 on_result: Callable[[int, dict[str, Any]], None] | None = None,
                 runs_path: str | pathlib.Path | None = None, sample_runs: int = SAMPLE_RUNS) -> Campaign:
    """Runs `runs` randomized engagements around `base`; backends: "threads" (all cores) or "dask".

    Runs stream: each is drawn by its worker, at most 4 per worker are in flight, and each summary goes to
    runs_path as a JSON line ({"run": i, ...}, in the order they finish) when given, else into Campaign.summaries;
    what stays in memory is the sampled runs' columns (90 bytes each, at most sample_runs of them: Campaign)."""
    if runs < 1:
        raise ValueError(f"runs must be at least 1, got {runs}")
    envelope = envelope or default_envelope(base)
    scenarios.from_dict(draw(base.data, envelope, seed, 0))  # a bad envelope fails here, with its key, not in a worker
    campaign = Campaign(base_name=base.name, base_data=dict(base.data), envelope=envelope, seed=seed, runs=runs,
                        max_speed_mps=max_speed_mps, max_angle_rad=max_angle_rad, max_offset_m=max_offset_m,
                        sample_runs=sample_runs,
                        summaries=None if runs_path is not None else [{} for _ in range(runs)])
    workers = jobs or os.cpu_count() or 1
    window = 4 * workers
    bar = _progress(runs, progress)
    runs_file = open(runs_path, "w", encoding="utf-8") if runs_path is not None else None

    def done(i: int, summary: dict[str, Any]) -> None:
        campaign.add(i, summary)
        if runs_file is not None:
            runs_file.write(json.dumps({"run": i, **summary}) + "\n")
        elif campaign.summaries is not None:
            campaign.summaries[i] = summary
        if on_result is not None:
            on_result(i, summary)
        if bar is not None:
            bar.update(1)

    try:
        if backend == "threads":
            with concurrent.futures.ThreadPoolExecutor(max_workers=workers) as pool:
                pending: dict[concurrent.futures.Future[dict[str, Any]], int] = {}
                next_run = 0
                while pending or next_run < runs:
                    while next_run < runs and len(pending) < window:
                        pending[pool.submit(run_drawn, campaign.base_data, envelope, seed, next_run)] = next_run
                        next_run += 1
                    finished, _ = concurrent.futures.wait(pending, return_when=concurrent.futures.FIRST_COMPLETED)
                    for future in finished:
                        done(pending.pop(future), future.result())
        elif backend == "dask":
            try:
                from dask.distributed import Client, as_completed
            except ImportError as err:
                raise RuntimeError('the dask backend needs dask.distributed: pip install "dask[distributed]"') from err
            client = Client(dask_address) if dask_address else Client(processes=False, n_workers=1,
                                                                       threads_per_worker=workers)
            try:
                index: dict[Any, int] = {}  # by the future's key

                def submit(i: int) -> Any:
                    future = client.submit(run_drawn, campaign.base_data, envelope, seed, i, pure=False)
                    index[future.key] = i
                    return future

                next_run = min(window, runs)
                queue = as_completed([submit(i) for i in range(next_run)])
                for future in queue:
                    done(index.pop(future.key), future.result())
                    if next_run < runs:
                        queue.add(submit(next_run))
                        next_run += 1
            finally:
                client.close()
        else:
            raise ValueError(f"backend must be 'threads' or 'dask', got {backend!r}")
    finally:
        if bar is not None:
            bar.close()
        if runs_file is not None:
            runs_file.close()
    return campaign


def write_outputs(campaign: Campaign, out_dir: str | pathlib.Path) -> dict[str, Any]:
    """Writes report.json, histograms.png, failures/run_NNNNN.toml (the first MAX_FAILURE_FILES) and, unless the
    campaign streamed them there already, runs.jsonl; returns the report."""
    out = pathlib.Path(out_dir)
    (out / "failures").mkdir(parents=True, exist_ok=True)
    report = campaign.report()
    for failure in report["failures"]:
        path = out / "failures" / f"run_{failure['run']:05d}.toml"
        path.write_text(scenarios.to_toml(campaign.scenario_data(failure["run"])))
        failure["replay"] = f"landguide simulate --scenario-file {path}"
    (out / "report.json").write_text(json.dumps(report, indent=2) + "\n")
    if campaign.summaries is not None:
        with open(out / "runs.jsonl", "w", encoding="utf-8") as f:
            for i, summary in enumerate(campaign.summaries):
                f.write(json.dumps({"run": i, **summary}) + "\n")
    plot_histograms(campaign, out / "histograms.png")
    return report


def plot_histograms(campaign: Campaign, path: str | pathlib.Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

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
        column = campaign.columns[key]
        values = (column if key == "v_p_max_mps" else column[campaign.landed]) * scale
        ax.hist(values, bins=30, color="tab:blue", alpha=0.8)
        ax.set_xlabel(label)
        ax.set_ylabel("runs")
        ax.grid(True, alpha=0.3)
    report = campaign.report()
    sampled = f" (histograms: every {campaign.stride}th run)" if campaign.stride > 1 else ""
    fig.suptitle(f"{campaign.base_name}: {report['runs']} runs, seed {campaign.seed}, "
                 f"success {100 * report['success_rate']:.1f} %, touchdown {100 * report['touchdown_rate']:.1f} %"
                 f"{sampled}")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
