"""Scenarios: an engagement as plain data (a TOML file a user can copy and edit), validated with clear errors.

A scenario file has up to six tables, and every key in them is a parameter of the core's, by the core's own name
(``docs/reference/parameters.md`` lists them all, from the tables they are declared in)::

    name = "my-case"
    description = "..."
    [guidance]      # GuidanceConfig: scheme ("one-phase" | "two-phase"), tuning ("fixed" | "multi-stage"),
                    # theta_des, zeta_des, ... and its sub-tables [guidance.multistage], [guidance.limits], ...
    [initial]       # InitialConditions: r_xy0_m, r_z0_m (vehicle height minus UAV height), psi0_rad, v_p0_mps, ...
    [target]        # TargetMotion: kind ("stationary" | "straight" | "constant-turn" | ...), speed_mps, ...,
                    # segments = [{duration_s, accel_mps2, turn_rate_rads}, ...]
    [simulation]    # model ("point-mass" | "autopilot"), and that model's own keys: SimConfig's (control_period_s,
                    # t_max_s, ...) or LandingSimConfig's (seed, fix_rate_hz, uav_latency_s, ...)
    [landing]       # LandingConfig (the whole landing, as `landguide fly` flies it), sub-tables [landing.estimator] ...
    [autopilot]     # AutopilotConfig: the autopilot model's ArduCopter parameters

Numbers may be written as expressions of pi and sqrt, as the paper writes them: ``psi0_rad = "-pi/3"``,
``r_z0_m = "-100*sqrt(3)"``. Units are in the key names (m, m/s, rad, rad/s, s); a key in other units (say
``theta_des_deg``) is an unknown key, and the error says which keys the table knows.
"""

from __future__ import annotations

import math
import pathlib
import sys
from dataclasses import dataclass, field
from importlib import resources
from typing import Any, Mapping

import landguide as lg
from landguide import params
from landguide.params import ParamError, Section

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - exercised on Python < 3.11 only
    import tomli as tomllib


class ScenarioError(ValueError):
    """A scenario that cannot be flown: ``field`` is the dotted key (e.g. ``"guidance.limits.v_p_dot_max"``)."""

    def __init__(self, message: str, field: str, source: str = "") -> None:
        where = f"{source}: " if source else ""
        super().__init__(f"{where}{field}: {message}")
        self.field = field
        self.source = source


MODELS = ("point-mass", "autopilot")
TOP_KEYS = ("name", "description", "guidance", "initial", "target", "simulation", "landing", "autopilot")
# [simulation]'s keys beyond the models' tables: which model, and the autopilot model's noise seed
SIMULATION_KEYS = ("model", "seed")


def sections() -> list[Section]:
    """The scenario's tables and the core tables they set, in the file's order ([simulation] twice: the point mass's
    own keys, then the autopilot model's)."""
    return [Section("guidance", lg.GuidanceConfig.table()), Section("initial", lg.InitialConditions.table()),
            Section("target", lg.TargetMotion.table()),
            Section("simulation", lg.SimConfig.table(), own_only=True),
            Section("simulation", lg.LandingSimConfig.table(), skip=("controller", "autopilot", "target")),
            Section("landing", lg.LandingConfig.table(), skip=("guidance",)),
            Section("autopilot", lg.AutopilotConfig.table())]


def number(value: Any, key: str, source: str = "") -> float:
    """A finite float from a TOML number or an expression string such as "-pi/3"; else ScenarioError(key)."""
    try:
        return params.number(value, key)
    except ParamError as err:
        raise ScenarioError(err.message, err.key, source) from None


@dataclass
class Scenario:
    """A validated engagement: its name, its description, the point-mass simulator's config, the landing's (the
    controller's, from [landing]; the autopilot model's run, from [simulation] and [autopilot]), which model
    `simulate` flies, and the data it came from."""

    name: str
    description: str
    config: lg.SimConfig
    data: dict[str, Any] = field(default_factory=dict)
    source: str = ""
    model: str = "point-mass"
    landing: lg.LandingConfig = field(default_factory=lg.LandingConfig)
    landing_sim: lg.LandingSimConfig = field(default_factory=lg.LandingSimConfig)  # its start and seed set

    @property
    def autopilot(self) -> lg.AutopilotConfig:
        return self.landing_sim.autopilot


def _table(data: Mapping[str, Any], key: str) -> dict[str, Any]:
    table = data.get(key, {})
    if not isinstance(table, dict):
        raise ParamError(f"expected a table, got {str(table)[:60]!r}", key)
    return table


def _core_key(field_name: str, model: str) -> str:
    """Where a field named by the core's validation lives in a scenario file."""
    head, _, rest = field_name.partition(".")
    if head in ("guidance", "initial", "target"):
        return field_name
    if head == "controller":  # LandingSimConfig's
        return rest if rest.startswith("guidance.") else f"landing.{rest}"
    if head == "autopilot":
        return field_name
    return f"simulation.{field_name}"


def _start(initial: lg.InitialConditions) -> tuple[Any, Any]:
    """The UAV's NED position and velocity at the start: r_xy0_m from the vehicle (at the origin) along psi0_rad,
    -r_z0_m above it, flying at v_p0 on alpha_p0, gamma0."""
    import numpy as np

    pos = np.array([-initial.r_xy0_m * math.cos(initial.psi0_rad), -initial.r_xy0_m * math.sin(initial.psi0_rad),
                    initial.r_z0_m])
    sp = lg.VelocitySetpoint(v_p=initial.v_p0_mps, alpha_p=initial.alpha_p0_rad, gamma=initial.gamma0_rad)
    return pos, lg.velocity_ned(sp)


def from_dict(data: Mapping[str, Any], source: str = "") -> Scenario:
    """Builds and validates a Scenario from parsed TOML data; raises ScenarioError naming the key."""
    try:
        return _from_dict(data, source)
    except ParamError as err:
        raise ScenarioError(err.message, err.key, source) from None


def _from_dict(data: Mapping[str, Any], source: str) -> Scenario:
    unknown = sorted(set(data) - set(TOP_KEYS))
    if unknown:
        raise ParamError(f"unknown key; a scenario knows {', '.join(TOP_KEYS)}", unknown[0])
    name = data.get("name", pathlib.Path(source).stem if source else "scenario")
    description = data.get("description", "")
    if not isinstance(name, str) or not isinstance(description, str):
        raise ParamError("name and description must be strings", "name")

    guidance = lg.GuidanceConfig()
    params.set_fields(guidance, _table(data, "guidance"), "guidance")
    initial = lg.InitialConditions()
    params.set_fields(initial, _table(data, "initial"), "initial")
    target_table = dict(_table(data, "target"))
    raw_segments = target_table.pop("segments", [])
    target = lg.TargetMotion()
    params.set_fields(target, target_table, "target")
    if not isinstance(raw_segments, list):
        raise ParamError("expected a list of tables", "target.segments")
    if len(raw_segments) > 32:
        raise ParamError("at most 32 segments", "target.segments")
    segments = []
    for i, seg in enumerate(raw_segments):
        where = f"target.segments[{i}]"
        if not isinstance(seg, dict):
            raise ParamError("expected a table {duration_s, accel_mps2, turn_rate_rads}", where)
        if "duration_s" not in seg:
            raise ParamError("a segment needs duration_s", f"{where}.duration_s")
        segment = lg.MotionSegment()
        params.set_fields(segment, seg, where)
        segments.append(segment)
    target.segments = segments

    simulation = _table(data, "simulation")
    model = simulation.get("model", "point-mass")
    if model not in MODELS:
        raise ParamError(f"expected one of {', '.join(repr(m) for m in MODELS)}, got {str(model)[:60]!r}",
                         "simulation.model")
    seed = params.integer(simulation.get("seed", 1), "simulation.seed")
    if seed < 0:
        raise ParamError(f"must be >= 0, got {seed}", "simulation.seed")
    own = {k: v for k, v in simulation.items() if k not in SIMULATION_KEYS}
    point_mass_keys = {p.name for p in lg.SimConfig.table().params}
    autopilot_keys = {p.name for p in lg.LandingSimConfig.table().params}
    mine, theirs = (point_mass_keys, autopilot_keys) if model == "point-mass" else (autopilot_keys, point_mass_keys)
    for key in own:
        if key not in mine and key in theirs:
            raise ParamError(f"a key of the {'autopilot' if model == 'point-mass' else 'point-mass'} model's run, "
                             f"not this scenario's (simulation.model = \"{model}\")", f"simulation.{key}")
    if model == "point-mass" and "seed" in simulation:
        raise ParamError("only the autopilot model has noise (simulation.model = \"autopilot\")", "simulation.seed")

    config = lg.SimConfig(guidance=guidance, target=target, initial=initial, record=False)
    if model == "point-mass":
        params.set_fields(config, own, "simulation", skip=("guidance", "target", "initial"))
    check = lg.validate_sim_config(config)  # what is recorded is the run's choice (sim.simulate), checked then
    if check.code != lg.Result.Ok:
        raise ParamError(_message(check), _core_key(check.field, model))

    landing = lg.LandingConfig(guidance=guidance)
    params.set_fields(landing, _table(data, "landing"), "landing", skip=("guidance",))
    check = lg.validate_landing_config(landing)
    if check.code != lg.Result.Ok:
        field_name = check.field if check.field.startswith("guidance.") else f"landing.{check.field}"
        raise ParamError(_message(check), field_name)

    autopilot = lg.AutopilotConfig()
    params.set_fields(autopilot, _table(data, "autopilot"), "autopilot")
    uav_pos, uav_vel = _start(initial)
    landing_sim = lg.LandingSimConfig(controller=landing, autopilot=autopilot, target=target, uav_pos_ned=uav_pos,
                                      uav_vel_ned=uav_vel, seed=seed)
    if model == "autopilot":
        params.set_fields(landing_sim, own, "simulation", skip=("controller", "autopilot", "target"))
    check = lg.validate_landing_sim_config(landing_sim)
    if check.code != lg.Result.Ok:
        raise ParamError(_message(check), _core_key(check.field, model))
    return Scenario(name=name, description=description, config=config, data=dict(data), source=source, model=model,
                    landing=landing, landing_sim=landing_sim)


def _message(check: lg.ConfigCheck) -> str:
    """The core's message less its own field name (the error names the scenario's key)."""
    field_name = check.field
    return check.message[len(field_name) + 1:] if check.message.startswith(field_name + " ") else check.message


def load(path: str | pathlib.Path) -> Scenario:
    """Loads and validates a scenario file."""
    path = pathlib.Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except UnicodeDecodeError as err:
        raise ScenarioError(f"not a text file (UTF-8: {err.reason} at byte {err.start})", "file", str(path)) from None
    except OSError as err:
        raise ScenarioError(f"cannot read it ({err.strerror or err})", "file", str(path)) from None
    try:
        data = tomllib.loads(text)
    except (tomllib.TOMLDecodeError, RecursionError) as err:
        raise ScenarioError(f"not valid TOML ({type(err).__name__}: {str(err)[:120]})", "file", str(path)) from None
    return from_dict(data, source=str(path))


def _builtin_dir() -> Any:
    return resources.files("landguide") / "scenario_files"


def builtin_names() -> list[str]:
    """The built-in scenarios' names, in order."""
    return sorted(p.name[:-5] for p in _builtin_dir().iterdir() if p.name.endswith(".toml"))


def builtin(name: str) -> Scenario:
    """A built-in scenario by name (``landguide scenarios`` lists them)."""
    path = _builtin_dir() / f"{name}.toml"
    if not path.is_file():
        raise ScenarioError(f"no built-in scenario {name!r}; the built-ins are {', '.join(builtin_names())}",
                            "scenario")
    return from_dict(tomllib.loads(path.read_text()), source=f"{name}.toml")


def builtin_or_file(name_or_path: str) -> Scenario:
    """A built-in scenario by name, or a scenario file when the text ends in .toml."""
    return load(name_or_path) if name_or_path.endswith(".toml") else builtin(name_or_path)


def builtin_text(name: str) -> str:
    """The TOML text of a built-in scenario (to copy and edit)."""
    builtin(name)
    return (_builtin_dir() / f"{name}.toml").read_text()


def to_toml(data: Mapping[str, Any]) -> str:
    """Writes scenario data (as from_dict takes it) back as TOML, floats with repr() so a run replays exactly."""
    def scalar(v: Any) -> str:
        if isinstance(v, bool):
            return "true" if v else "false"
        if isinstance(v, (int, float)):
            return repr(v) if not isinstance(v, float) or math.isfinite(v) else ("nan" if v != v else
                                                                                   ("inf" if v > 0 else "-inf"))
        if isinstance(v, str):
            return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
        if isinstance(v, list):
            return "[" + ", ".join(scalar(x) for x in v) + "]"
        if isinstance(v, dict):
            return "{ " + ", ".join(f"{k} = {scalar(x)}" for k, x in v.items()) + " }"
        raise TypeError(f"cannot write {v!r} to TOML")

    lines: list[str] = []

    def table(prefix: str, d: Mapping[str, Any]) -> None:
        plain = {k: v for k, v in d.items() if not isinstance(v, dict)}
        nested = {k: v for k, v in d.items() if isinstance(v, dict)}
        if prefix:
            lines.append(f"\n[{prefix}]")
        for k, v in plain.items():
            lines.append(f"{k} = {scalar(v)}")
        for k, v in nested.items():
            table(f"{prefix}.{k}" if prefix else k, v)

    table("", data)
    return "\n".join(lines).lstrip("\n") + "\n"
