"""Scenarios: an engagement as plain data (a TOML file a user can copy and edit), validated with clear errors.

A scenario file has up to five tables; every key is optional and defaults to the core's default, and every key
has the core's own name, so an error from the core names the key to fix::

    name = "my-case"
    description = "..."
    [guidance]      # GuidanceConfig: scheme ("one-phase" | "two-phase"), tuning ("fixed" | "multistage"),
                    # theta_des, zeta_des, xi (rad), r_switch_m, n, m,
                    # and the sub-tables [guidance.gains], [guidance.gains_phase2] (k_a .. k_3),
                    # [guidance.multistage] (with [guidance.multistage.factors]), [guidance.limits], [guidance.guards]
    [initial]       # r_xy0_m, r_z0_m (vehicle height minus UAV height), psi0_rad, v_p0_mps, alpha_p0_rad, gamma0_rad
    [target]        # kind ("stationary" | "straight" | "constant-turn" | "sinusoidal-turn" |
                    # "constant-acceleration" | "schedule"), speed_mps, heading_rad, turn_rate_rads, amplitude_rads,
                    # omega_rads, accel_mps2, speed_max_mps, segments = [{duration_s, accel_mps2, turn_rate_rads}, ...]
    [simulation]    # control_period_s, substeps, t_max_s, touchdown_r_xy_m, touchdown_r_z_m

Numbers may be written as expressions of pi and sqrt, as the paper writes them: ``psi0_rad = "-pi/3"``,
``r_z0_m = "-100*sqrt(3)"``. Units are in the key names (m, m/s, rad, rad/s, s); a key in other units (say
``theta_des_deg``) is an unknown key, and the error says which keys the table knows.
"""

from __future__ import annotations

import ast
import math
import operator
import pathlib
import sys
from dataclasses import dataclass, field
from importlib import resources
from typing import Any, Callable, Mapping

import landguide as lg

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


SCHEMES = {"one-phase": lg.Scheme.OnePhase, "two-phase": lg.Scheme.TwoPhase}
TUNINGS = {"fixed": lg.Tuning.Fixed, "multistage": lg.Tuning.MultiStage}
MOTION_KINDS = {
    "stationary": lg.MotionKind.Stationary,
    "straight": lg.MotionKind.Straight,
    "constant-turn": lg.MotionKind.ConstantTurn,
    "sinusoidal-turn": lg.MotionKind.SinusoidalTurn,
    "constant-acceleration": lg.MotionKind.ConstantAcceleration,
    "schedule": lg.MotionKind.Schedule,
}

_GAIN_KEYS = ("k_a", "k_b", "k_c", "k_1", "k_2", "k_3")
_FACTOR_KEYS = ("c", "kb_over_ka", "kc_over_ka", "k1_margin", "k_min")
_MULTISTAGE_KEYS = ("stage_shrink_ratio", "stage_regrow_m", "r_xy_floor_m", "final_kb_over_ka", "final_kc_over_ka")
_LIMIT_KEYS = ("v_p_dot_max", "alpha_p_dot_max", "gamma_dot_max", "v_p_min", "cos_gamma_min")
_GUARD_KEYS = ("r_xy_min_m", "v_p_min_mps", "cos_gamma_min", "rcond_min")
_GUIDANCE_KEYS = ("theta_des", "zeta_des", "xi", "r_switch_m")
INITIAL_KEYS = ("r_xy0_m", "r_z0_m", "psi0_rad", "v_p0_mps", "alpha_p0_rad", "gamma0_rad")
TARGET_KEYS = ("speed_mps", "heading_rad", "turn_rate_rads", "amplitude_rads", "omega_rads", "accel_mps2",
                "speed_max_mps")
_SEGMENT_KEYS = ("duration_s", "accel_mps2", "turn_rate_rads")
_SIMULATION_KEYS = ("control_period_s", "t_max_s", "touchdown_r_xy_m", "touchdown_r_z_m")
# The autopilot model's run (model = "autopilot": LandingSim): its links, their noise and latency, its seed
LINK_KEYS = ("physics_dt_s", "fix_rate_hz", "fix_latency_s", "fix_pos_sigma_m", "fix_vel_sigma_mps",
             "fix_heading_sigma_rad", "uav_rate_hz", "uav_latency_s", "uav_pos_sigma_m", "uav_vel_sigma_mps")
MODELS = ("point-mass", "autopilot")

# Where each field the core's validation names lives in a scenario file.
_CORE_FIELD_TO_KEY: dict[str, str] = {
    **{k: f"initial.{k}" for k in INITIAL_KEYS},
    **{k: f"simulation.{k}" for k in _SIMULATION_KEYS + ("substeps",)},
}

_BINARY = {ast.Add: operator.add, ast.Sub: operator.sub, ast.Mult: operator.mul, ast.Div: operator.truediv,
           ast.Pow: operator.pow}
_NAMES = {"pi": math.pi}
MAX_EXPRESSION_CHARS = 200  # an expression is a number written out ("-pi/3", "sqrt(2)/2"), not a program
_FUNCTIONS: dict[str, Callable[[float], float]] = {"sqrt": math.sqrt}


def _evaluate(node: ast.AST) -> float:
    if isinstance(node, ast.Expression):
        return _evaluate(node.body)
    if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)) and not isinstance(node.value, bool):
        return float(node.value)
    if isinstance(node, ast.Name) and node.id in _NAMES:
        return _NAMES[node.id]
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
        value = _evaluate(node.operand)
        return -value if isinstance(node.op, ast.USub) else value
    if isinstance(node, ast.BinOp) and type(node.op) in _BINARY:
        result = _BINARY[type(node.op)](_evaluate(node.left), _evaluate(node.right))
        if isinstance(result, complex):  # a negative number to a fractional power, e.g. (-8)**(1/3)
            raise ValueError("the result is not a real number")
        return float(result)
    if (isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id in _FUNCTIONS
            and len(node.args) == 1 and not node.keywords):
        return _FUNCTIONS[node.func.id](_evaluate(node.args[0]))
    raise ValueError("only numbers, pi, sqrt() and + - * / ** are allowed")


def number(value: Any, key: str, source: str = "") -> float:
    """A finite float from a TOML number or an expression string such as "-pi/3"; else ScenarioError(key)."""
    if isinstance(value, bool):
        raise ScenarioError(f"expected a number, got {value!r}", key, source)
    if isinstance(value, (int, float)):
        try:
            result = float(value)
        except OverflowError:  # an integer of hundreds of digits
            raise ScenarioError(f"must be finite, got an integer of {len(str(value))} digits", key, source) from None
    elif isinstance(value, str):
        if len(value) > MAX_EXPRESSION_CHARS:
            raise ScenarioError(f"an expression of {len(value)} characters; at most {MAX_EXPRESSION_CHARS}", key,
                                source)
        try:
            result = _evaluate(ast.parse(value, mode="eval"))
        except (SyntaxError, ValueError, ZeroDivisionError, OverflowError, RecursionError, MemoryError) as err:
            shown = value if len(value) <= 60 else value[:60] + "..."
            raise ScenarioError(f"cannot read {shown!r} as a number ({type(err).__name__}: {str(err)[:80]})", key,
                                source) from None
    else:
        raise ScenarioError(f"expected a number, got {type(value).__name__} {value!r}", key, source)
    if not math.isfinite(result):
        raise ScenarioError(f"must be finite, got {value!r}", key, source)
    return result


def _integer(value: Any, key: str, source: str) -> int:
    if isinstance(value, bool) or not isinstance(value, int):
        raise ScenarioError(f"expected an integer, got {str(value)[:60]!r}", key, source)
    if not -2 ** 31 <= value < 2 ** 31:  # the core's int
        raise ScenarioError(f"out of range: an integer of {len(str(abs(value)))} digits", key, source)
    return value


def _table(data: Mapping[str, Any], key: str, allowed: tuple[str, ...], source: str) -> dict[str, Any]:
    table = data.get(key.rsplit(".", 1)[-1], {})
    if not isinstance(table, dict):
        raise ScenarioError(f"expected a table, got {table!r}", key, source)
    unknown = sorted(set(table) - set(allowed))
    if unknown:
        raise ScenarioError(f"unknown key {unknown[0]!r}; this table knows {', '.join(allowed)} (units are in the "
                            f"names: m, m/s, rad, rad/s, s)", f"{key}.{unknown[0]}", source)
    return table


def _choice(value: Any, key: str, options: Mapping[str, Any], source: str) -> Any:
    if not isinstance(value, str) or value not in options:
        raise ScenarioError(f"expected one of {', '.join(repr(o) for o in options)}, got {str(value)[:60]!r}", key,
                            source)
    return options[value]


def _set_numbers(obj: Any, table: Mapping[str, Any], keys: tuple[str, ...], prefix: str, source: str) -> None:
    for key in keys:
        if key in table:
            setattr(obj, key, number(table[key], f"{prefix}.{key}", source))


@dataclass
class Scenario:
    """A validated engagement: its name, its description, the point-mass simulator's config, the landing's (the
    controller's, from [landing]; the autopilot model's, from [autopilot]), which model `simulate` flies, and the
    data it came from."""

    name: str
    description: str
    config: lg.SimConfig
    data: dict[str, Any] = field(default_factory=dict)
    source: str = ""
    model: str = "point-mass"
    landing: lg.LandingConfig = field(default_factory=lg.LandingConfig)
    autopilot: lg.AutopilotConfig = field(default_factory=lg.AutopilotConfig)
    links: dict[str, float] = field(default_factory=dict)  # LINK_KEYS given in [simulation]
    seed: int = 1  # the autopilot model's noise


def fields_of(obj: Any) -> list[str]:
    """The data fields of a bound core struct (its read-write attributes)."""
    return sorted(n for n in dir(obj) if not n.startswith("_") and not callable(getattr(obj, n)))


def set_fields(obj: Any, table: Mapping[str, Any], prefix: str, source: str = "", skip: tuple[str, ...] = ()) -> None:
    """Every key of a TOML table onto the core struct obj by the field's name: a number, an integer or a boolean by
    the field's own type, a sub-table onto the struct it names. Unknown keys are errors naming the key."""
    for key, value in table.items():
        where = f"{prefix}.{key}"
        known = [f for f in fields_of(obj) if f not in skip]
        if key not in known:
            raise ScenarioError(f"unknown key; {prefix} knows {', '.join(known)}", where, source)
        current = getattr(obj, key)
        if isinstance(value, dict):
            if isinstance(current, (bool, int, float)):
                raise ScenarioError("expected a value, not a table", where, source)
            set_fields(current, value, where, source)
            setattr(obj, key, current)
        elif isinstance(current, bool):
            if not isinstance(value, bool):
                raise ScenarioError(f"expected true or false, got {str(value)[:60]!r}", where, source)
            setattr(obj, key, value)
        elif isinstance(current, int):
            setattr(obj, key, _integer(value, where, source))
        elif isinstance(current, float):
            setattr(obj, key, number(value, where, source))
        else:
            raise ScenarioError(f"expected a table of {key}'s fields", where, source)


def from_dict(data: Mapping[str, Any], source: str = "") -> Scenario:
    """Builds and validates a Scenario from parsed TOML data; raises ScenarioError naming the key."""
    top = ("name", "description", "guidance", "initial", "target", "simulation", "landing", "autopilot")
    unknown = sorted(set(data) - set(top))
    if unknown:
        raise ScenarioError(f"unknown key; a scenario knows {', '.join(top)}", unknown[0], source)
    name = data.get("name", pathlib.Path(source).stem if source else "scenario")
    description = data.get("description", "")
    if not isinstance(name, str) or not isinstance(description, str):
        raise ScenarioError("name and description must be strings", "name", source)

    g = _table(data, "guidance", ("scheme", "tuning", "n", "m", "gains", "gains_phase2", "multistage", "limits",
                                  "guards") + _GUIDANCE_KEYS, source)
    guidance = lg.GuidanceConfig()
    if "scheme" in g:
        guidance.scheme = _choice(g["scheme"], "guidance.scheme", SCHEMES, source)
    if "tuning" in g:
        guidance.tuning = _choice(g["tuning"], "guidance.tuning", TUNINGS, source)
    _set_numbers(guidance, g, _GUIDANCE_KEYS, "guidance", source)
    for key in ("n", "m"):
        if key in g:
            setattr(guidance, key, _integer(g[key], f"guidance.{key}", source))
    for key in ("gains", "gains_phase2"):
        gains = lg.Gains()
        _set_numbers(gains, _table(g, f"guidance.{key}", _GAIN_KEYS, source), _GAIN_KEYS, f"guidance.{key}", source)
        setattr(guidance, key, gains)
    ms_table = _table(g, "guidance.multistage", _MULTISTAGE_KEYS + ("factors",), source)
    rule = lg.MultiStageRule()
    _set_numbers(rule, ms_table, _MULTISTAGE_KEYS, "guidance.multistage", source)
    factors = lg.GainFactors()
    _set_numbers(factors, _table(ms_table, "guidance.multistage.factors", _FACTOR_KEYS, source), _FACTOR_KEYS,
                 "guidance.multistage.factors", source)
    rule.factors = factors
    guidance.multistage = rule
    limits_table = _table(g, "guidance.limits", _LIMIT_KEYS + ("turn_around",), source)
    limits = lg.Limits()
    _set_numbers(limits, limits_table, _LIMIT_KEYS, "guidance.limits", source)
    if "turn_around" in limits_table:
        if not isinstance(limits_table["turn_around"], bool):
            raise ScenarioError("expected true or false", "guidance.limits.turn_around", source)
        limits.turn_around = limits_table["turn_around"]
    guidance.limits = limits
    guards = lg.SingularityGuards()
    _set_numbers(guards, _table(g, "guidance.guards", _GUARD_KEYS, source), _GUARD_KEYS, "guidance.guards", source)
    guidance.guards = guards

    config = lg.SimConfig(guidance=guidance)
    _set_numbers(config, _table(data, "initial", INITIAL_KEYS, source), INITIAL_KEYS, "initial", source)
    sim_table = _table(data, "simulation", _SIMULATION_KEYS + ("substeps", "model", "seed") + LINK_KEYS, source)
    _set_numbers(config, sim_table, _SIMULATION_KEYS, "simulation", source)
    if "substeps" in sim_table:
        config.substeps = _integer(sim_table["substeps"], "simulation.substeps", source)
    model = _choice(sim_table.get("model", "point-mass"), "simulation.model", {m: m for m in MODELS}, source)
    links = {key: number(sim_table[key], f"simulation.{key}", source) for key in LINK_KEYS if key in sim_table}
    seed = _integer(sim_table.get("seed", 1), "simulation.seed", source)
    if model == "point-mass":
        for key in LINK_KEYS + ("seed",):
            if key in sim_table:
                raise ScenarioError("only the autopilot model has links and noise (simulation.model = "
                                    "\"autopilot\")", f"simulation.{key}", source)
    if seed < 0:
        raise ScenarioError(f"must be >= 0, got {seed}", "simulation.seed", source)

    t = _table(data, "target", ("kind", "segments") + TARGET_KEYS, source)
    kind = _choice(t.get("kind", "stationary"), "target.kind", MOTION_KINDS, source)
    motion_args = {key: number(t[key], f"target.{key}", source) for key in TARGET_KEYS if key in t}
    segments = []
    raw_segments = t.get("segments", [])
    if not isinstance(raw_segments, list):
        raise ScenarioError("expected a list of tables", "target.segments", source)
    for i, seg in enumerate(raw_segments):
        where = f"target.segments[{i}]"
        if not isinstance(seg, dict):
            raise ScenarioError("expected a table {duration_s, accel_mps2, turn_rate_rads}", where, source)
        unknown = sorted(set(seg) - set(_SEGMENT_KEYS))
        if unknown:
            raise ScenarioError(f"unknown key; a segment knows {', '.join(_SEGMENT_KEYS)}", f"{where}.{unknown[0]}",
                                source)
        if "duration_s" not in seg:
            raise ScenarioError("a segment needs duration_s", f"{where}.duration_s", source)
        segments.append(lg.MotionSegment(**{k: number(v, f"{where}.{k}", source) for k, v in seg.items()}))
    if len(segments) > 32:
        raise ScenarioError("at most 32 segments", "target.segments", source)
    config.target = lg.TargetMotion(kind=kind, segments=segments, **motion_args)

    config.record = False  # what is recorded is the run's choice (sim.simulate), checked by the simulator then
    check = lg.validate_sim_config(config)
    if check.code != lg.Result.Ok:
        raise ScenarioError(check.message, _scenario_key(check.field, check.message), source)
    landing = landing_config(guidance, data.get("landing", {}), source)
    autopilot = lg.AutopilotConfig()
    set_fields(autopilot, _table(data, "autopilot", tuple(fields_of(autopilot)), source), "autopilot", source)
    check = lg.validate_autopilot_config(autopilot)
    if check.code != lg.Result.Ok:
        raise ScenarioError(check.message, f"autopilot.{check.field}", source)
    return Scenario(name=name, description=description, config=config, data=dict(data), source=source, model=model,
                    landing=landing, autopilot=autopilot, links=links, seed=seed)


def landing_config(guidance: lg.GuidanceConfig, table: Any, source: str = "",
                   base: lg.LandingConfig | None = None) -> lg.LandingConfig:
    """The landing controller's config: base (default: the core's defaults, which are the bridge's) with the
    guidance and a scenario's [landing] table (the core's field names; sub-tables final_approach, finish, go_around,
    xi, estimator); validated, ScenarioError naming the key."""
    if not isinstance(table, dict):
        raise ScenarioError("expected a table", "landing", source)
    landing = base if base is not None else lg.LandingConfig()
    landing.guidance = guidance
    set_fields(landing, table, "landing", source, skip=("guidance",))
    check = lg.validate_landing_config(landing)
    if check.code != lg.Result.Ok:
        raise ScenarioError(check.message, f"landing.{check.field}", source)
    return landing


def _scenario_key(core_field: str, message: str) -> str:
    if core_field == "target":
        return message.split(" ", 1)[0]  # the core writes "target.<field> ..."
    return _CORE_FIELD_TO_KEY.get(core_field, f"guidance.{core_field}")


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
