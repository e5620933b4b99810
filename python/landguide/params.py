"""Parameters, declared once.

Every config's parameters are declared in one table in the core (a row per field: name, type, unit, range,
default, one line of doc; ``lg.LandingConfig.table()``), and the bridge's own options in one table of its own
(``landguide.bridge.options``). Everything else is made from those tables here: a config's fields set from a
scenario's TOML table by name, the command-line flags of ``simulate``, ``montecarlo`` and ``fly`` (a flag is the
scenario key it sets: ``--landing.final_approach.track_kd 0.25``), and the parameter reference
(``docs/reference/parameters.md``, ``python -m landguide.params``). No layer keeps a copy of a name, a unit, a range
or a default.

Precedence, for every verb: a flag on the command line over the scenario file over the table's default.
"""

from __future__ import annotations

import argparse
import math
import re
import sys
from dataclasses import dataclass
from typing import Any, Iterator, Mapping

import landguide as lg

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - exercised on Python < 3.11 only
    import tomli as tomllib


class ParamError(ValueError):
    """A value that cannot be set: ``key`` is its dotted key (``"landing.final_approach.track_kd"``)."""

    def __init__(self, message: str, key: str) -> None:
        super().__init__(f"{key}: {message}")
        self.key = key
        self.message = message


def kebab(name: str) -> str:
    """An enum value's name as a scenario or a flag writes it: ``ConstantTurn`` -> ``constant-turn``."""
    return re.sub(r"(?<!^)(?=[A-Z])", "-", name).lower()


def choice_names(param: lg.Param) -> list[str]:
    """A choice's values as a scenario writes them."""
    return [kebab(c.name) for c in param.choices]


def walk(table: lg.ParamTable, prefix: str = "") -> Iterator[tuple[str, lg.Param]]:
    """Every parameter of a table and its sub-tables, as (dotted path, Param), in declaration order; the fields a
    table sets itself in its sub-configs (its owned ones) are left out: they are not its parameters."""
    owned = set(table.owned)
    for p in table.params:
        yield prefix + p.name, p
    for name, sub, _doc in table.subs:
        for path, p in walk(sub):
            if f"{name}.{path}" not in owned:
                yield f"{prefix}{name}.{path}", p


def sub_table(table: lg.ParamTable, name: str) -> lg.ParamTable | None:
    return next((sub for sub_name, sub, _doc in table.subs if sub_name == name), None)


# ---- values ----------------------------------------------------------------------------------------------------
_NAMES = {"pi": math.pi}
MAX_EXPRESSION_CHARS = 200  # an expression is a number written out ("-pi/3", "sqrt(2)/2"), not a program


def number(value: Any, key: str, infinite_ok: bool = False) -> float:
    """A float from a TOML number or an expression string such as "-pi/3" (numbers, pi, sqrt(), + - * / **); finite,
    or +inf where the range allows it ("inf: none"); else ParamError(key)."""
    import ast
    import operator

    binary = {ast.Add: operator.add, ast.Sub: operator.sub, ast.Mult: operator.mul, ast.Div: operator.truediv,
              ast.Pow: operator.pow}

    def evaluate(node: ast.AST) -> float:
        if isinstance(node, ast.Expression):
            return evaluate(node.body)
        if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)) and not isinstance(node.value, bool):
            return float(node.value)
        if isinstance(node, ast.Name) and node.id in _NAMES:
            return _NAMES[node.id]
        if isinstance(node, ast.Name) and node.id == "inf" and infinite_ok:
            return math.inf
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
            v = evaluate(node.operand)
            return -v if isinstance(node.op, ast.USub) else v
        if isinstance(node, ast.BinOp) and type(node.op) in binary:
            result = binary[type(node.op)](evaluate(node.left), evaluate(node.right))
            if isinstance(result, complex):  # a negative number to a fractional power, e.g. (-8)**(1/3)
                raise ValueError("the result is not a real number")
            return float(result)
        if (isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id == "sqrt"
                and len(node.args) == 1 and not node.keywords):
            return math.sqrt(evaluate(node.args[0]))
        raise ValueError("only numbers, pi, sqrt() and + - * / ** are allowed")

    if isinstance(value, bool):
        raise ParamError(f"expected a number, got {value!r}", key)
    if isinstance(value, (int, float)):
        try:
            result = float(value)
        except OverflowError:  # an integer of hundreds of digits
            raise ParamError(f"must be finite, got an integer of {len(str(value))} digits", key) from None
    elif isinstance(value, str):
        if len(value) > MAX_EXPRESSION_CHARS:
            raise ParamError(f"an expression of {len(value)} characters; at most {MAX_EXPRESSION_CHARS}", key)
        try:
            result = evaluate(ast.parse(value, mode="eval"))
        except (SyntaxError, ValueError, ZeroDivisionError, OverflowError, RecursionError, MemoryError) as err:
            shown = value if len(value) <= 60 else value[:60] + "..."
            raise ParamError(f"cannot read {shown!r} as a number ({type(err).__name__}: {str(err)[:80]})",
                            key) from None
    else:
        raise ParamError(f"expected a number, got {type(value).__name__} {str(value)[:60]!r}", key)
    if math.isnan(result) or (math.isinf(result) and not (infinite_ok and result > 0)):
        raise ParamError(f"must be finite{' (or inf: none)' if infinite_ok else ''}, got {value!r}", key)
    return result


def integer(value: Any, key: str) -> int:
    if isinstance(value, bool) or not isinstance(value, int):
        raise ParamError(f"expected an integer, got {str(value)[:60]!r}", key)
    if not -2 ** 31 <= value < 2 ** 31:  # the core's int
        raise ParamError(f"out of range: an integer of {len(str(abs(value)))} digits", key)
    return value


def value_of(param: lg.Param, value: Any, key: str) -> Any:
    """A scenario's (or a flag's) value for a parameter, of the parameter's type: a number (or an expression of
    pi), an integer, true or false, or a choice's name (``"two-phase"``)."""
    kind = param.type
    if kind == lg.ParamType.Real:
        return number(value, key, param.range.infinite_ok)
    if kind == lg.ParamType.Integer:
        return integer(value, key)
    if kind == lg.ParamType.Boolean:
        if not isinstance(value, bool):
            raise ParamError(f"expected true or false, got {str(value)[:60]!r}", key)
        return value
    names = choice_names(param)
    if not isinstance(value, str) or value not in names:
        raise ParamError(f"expected one of {', '.join(repr(n) for n in names)}, got {str(value)[:60]!r}", key)
    enum = getattr(lg, param.choice_type)
    return enum(param.choices[names.index(value)].value)


def written(param: lg.Param, value: Any) -> Any:
    """A field's value as a scenario file writes it (the inverse of value_of)."""
    if param.type == lg.ParamType.Choice:
        return kebab(param.choices[[c.value for c in param.choices].index(int(value))].name)
    if param.type == lg.ParamType.Real:
        return float(value)
    return value


def set_fields(obj: Any, data: Mapping[str, Any], key: str, skip: tuple[str, ...] = ()) -> None:
    """A TOML table's keys onto a core struct by its table: each key a parameter (of its type) or a sub-table (onto
    the sub-config it names). An unknown key, a field the struct sets itself, or a value of the wrong type is a
    ParamError naming the dotted key. key is the table's own dotted key ("landing")."""
    table = type(obj).table()
    params = {p.name: p for p in table.params}
    subs = {name for name, _sub, _doc in table.subs} - set(skip)
    owned = set(table.owned)
    for name, value in data.items():
        where = f"{key}.{name}" if key else name
        if name in params:
            if isinstance(value, dict):
                raise ParamError("expected a value, not a table", where)
            setattr(obj, name, value_of(params[name], value, where))
        elif name in subs:
            if not isinstance(value, dict):
                raise ParamError("expected a table", where)
            sub = getattr(obj, name)
            mine = {o.split(".", 1)[1] for o in owned if o.startswith(name + ".")}
            for inner in value:
                if inner in mine:
                    raise ParamError(f"set by {table.type_name} itself (from its guidance, its touchdown box)",
                                    f"{where}.{inner}")
            set_fields(sub, value, where)
            setattr(obj, name, sub)
        else:
            known = [p.name for p in table.params] + sorted(subs)
            raise ParamError(f"unknown key; [{key}] knows {', '.join(known)} (units are in the names: m, m/s, rad, "
                            "rad/s, s)", where)


def as_dict(obj: Any, skip: tuple[str, ...] = ()) -> dict[str, Any]:
    """A core struct's parameters as a nested dict of the values a scenario file writes, by its table."""
    table = type(obj).table()
    out: dict[str, Any] = {p.name: written(p, getattr(obj, p.name)) for p in table.params}
    for name, _sub, _doc in table.subs:
        if name not in skip:
            out[name] = as_dict(getattr(obj, name))
    return out


def cli_value(text: str) -> Any:
    """A flag's text as a scenario value: a TOML scalar when it reads as one (0.25, true, 3), else the text itself
    (an expression "pi/4", a choice "two-phase")."""
    try:
        return tomllib.loads(f"v = {text}")["v"]
    except tomllib.TOMLDecodeError:
        return text


# ---- the command line -------------------------------------------------------------------------------------------
FLAG_PREFIX = "param:"  # the argparse dest of a generated flag: "param:" + its dotted key


@dataclass(frozen=True)
class Section:
    """A scenario table made from a core table: its key ([landing]), the table, and the sub-configs it leaves to
    other sections (the landing's guidance is the scenario's [guidance])."""

    key: str
    table: lg.ParamTable
    skip: tuple[str, ...] = ()
    own_only: bool = False  # only the table's own parameters (its sub-configs are other sections)


def metavar(param: lg.Param) -> str:
    if param.type == lg.ParamType.Choice:
        return "{" + ",".join(choice_names(param)) + "}"
    if param.type == lg.ParamType.Boolean:
        return "{true,false}"
    if param.type == lg.ParamType.Integer:
        return "N"
    return param.unit or "VALUE"


def help_text(param: lg.Param) -> str:
    """The reference's words for a parameter: doc (unit; range; default)."""
    detail = [param.unit] if param.unit else []
    if param.type in (lg.ParamType.Real, lg.ParamType.Integer):
        detail.append(param.range_text)
    default = param.default_text if param.type != lg.ParamType.Choice else kebab(param.default_text)
    detail.append(f"default {default}")
    return f"{param.doc} ({'; '.join(detail)})".replace("%", "%%")


def section_params(section: Section) -> Iterator[tuple[str, lg.Param]]:
    if section.own_only:
        yield from ((p.name, p) for p in section.table.params)
        return
    for path, p in walk(section.table):
        if path.split(".", 1)[0] not in section.skip:
            yield path, p


def add_flags(parser: argparse.ArgumentParser, sections: list[Section], scenario: bool = True) -> None:
    """One flag per parameter of each section, named by its scenario key, in a group per section (scenario: the
    flags are a scenario file's keys, over the file)."""
    added: set[str] = set()
    for section in sections:
        over = f": the scenario's [{section.key}] keys, over the scenario file" if scenario else ""
        group = parser.add_argument_group(f"[{section.key}] {section.table.type_name}", section.table.doc + over)
        for path, param in section_params(section):
            key = f"{section.key}.{path}"
            if key in added:  # [simulation] t_max_s: the point mass's and the autopilot model's
                continue
            added.add(key)
            group.add_argument(f"--{key}", dest=FLAG_PREFIX + key, metavar=metavar(param), default=None,
                               help=help_text(param))


def overrides(args: argparse.Namespace) -> dict[str, Any]:
    """The generated flags given on the command line, as scenario data ({"landing": {"final_approach": {...}}})."""
    data: dict[str, Any] = {}
    for dest, text in vars(args).items():
        if not dest.startswith(FLAG_PREFIX) or text is None:
            continue
        *tables, name = dest[len(FLAG_PREFIX):].split(".")
        node = data
        for table in tables:
            node = node.setdefault(table, {})
        node[name] = cli_value(text)
    return data


def merged(base: Mapping[str, Any], over: Mapping[str, Any]) -> dict[str, Any]:
    """Scenario data with another's keys over it, table by table."""
    out = dict(base)
    for key, value in over.items():
        out[key] = merged(out.get(key, {}), value) if isinstance(value, dict) else value
    return out


# ---- options of Python's own layers (the bridge's) ---------------------------------------------------------------
@dataclass(frozen=True)
class Option:
    """A Python layer's own option, declared once beside its storage (a dataclass field's metadata): its unit, range
    or choices, and one line of doc; its name and default are the field's. The flag is --name with - for _ (a
    boolean whose default is true: --no-name). from_core takes the unit, range and doc of a core table's
    parameter of the same name (the bridge's autopilot_reach is LandingSimConfig's)."""

    unit: str = ""
    doc: str = ""
    low: float | None = None
    high: float | None = None
    low_open: bool = False
    high_open: bool = False
    choices: tuple[str, ...] = ()
    flag: bool = True
    kind: str = ""  # "" (the field's type), "hex" (bytes as hex digits), "pair" (two numbers "N,E")
    aliases: tuple[str, ...] = ()  # older flags that still work (--max-speed for --max-speed-mps)


def option(default: Any, unit: str = "", doc: str = "", low: float | None = None, high: float | None = None,
           low_open: bool = False, high_open: bool = False, choices: tuple[str, ...] = (), flag: bool = True,
           kind: str = "", aliases: tuple[str, ...] = ()) -> Any:
    """A dataclass field that is an option (see Option)."""
    import dataclasses

    meta = Option(unit, doc, low, high, low_open, high_open, choices, flag, kind, aliases)
    return dataclasses.field(default=default, metadata={"option": meta})


def core_option(core: Any, name: str, doc: str | None = None) -> Any:
    """An option that is a core table's parameter `name` (the bridge's autopilot_reach is LandingSimConfig's, its
    landing_target_latency_s CameraConfig's latency_s): its default, unit and range are the table's, written
    nowhere else; its doc the table's, unless `doc` says what the option does with it."""
    p = next((q for q in core.table().params if q.name == name), None)
    if p is None:
        raise KeyError(f"{core.__name__} has no parameter {name!r}")
    text = p.doc if doc is None else f"{doc} (default: {core.__name__}.{name})"
    if p.type == lg.ParamType.Boolean:
        return option(bool(p.default), p.unit, text)
    r = p.range
    low = None if math.isinf(r.min) else r.min
    high = None if math.isinf(r.max) else r.max
    default = int(p.default) if p.type == lg.ParamType.Integer else p.default
    return option(default, p.unit, text, low, high, r.min_open, r.max_open)


def options_of(cls: Any) -> list[tuple[str, Option, Any]]:
    """A dataclass's options: (name, Option, default)."""
    import dataclasses

    return [(f.name, f.metadata["option"], f.default) for f in dataclasses.fields(cls) if "option" in f.metadata]


def option_range_text(o: Option) -> str:
    if o.choices:
        return ", ".join(o.choices)
    if o.low is None and o.high is None:
        return ""
    if o.low is not None and o.high is not None:
        return f"within {'(' if o.low_open else '['}{o.low:g}, {o.high:g}{')' if o.high_open else ']'}"
    if o.low == 0 and o.low_open:
        return "positive and finite"
    return f"{'>' if o.low_open else '>='} {o.low:g}" if o.low is not None else f"<= {o.high:g}"


def check_option(name: str, o: Option, value: Any) -> None:
    """Raises ParamError naming an option whose value is not of its type, range or choices (None: not given)."""
    if value is None:
        return
    if o.choices:
        if value not in o.choices:
            raise ParamError(f"must be one of {', '.join(o.choices)}, got {value!r}", name)
        return
    if o.low is None and o.high is None:
        return
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ParamError(f"must be a finite number, got {value!r}", name)
    low_ok = o.low is None or (value > o.low if o.low_open else value >= o.low)
    high_ok = o.high is None or (value < o.high if o.high_open else value <= o.high)
    if not (low_ok and high_ok):
        raise ParamError(f"must be {option_range_text(o)}{' ' + o.unit if o.unit else ''}, got {value!r}", name)


def check_options(obj: Any) -> None:
    """Raises ParamError naming the first of a dataclass's options out of its range or choices."""
    for name, o, _default in options_of(type(obj)):
        check_option(name, o, getattr(obj, name))


def add_option_flags(parser: argparse.ArgumentParser, cls: Any, title: str, skip: tuple[str, ...] = ()) -> None:
    """The flags of a dataclass's options (dest: the field's name), in one group."""
    group = parser.add_argument_group(title)
    for name, o, default in options_of(cls):
        if not o.flag or name in skip:
            continue
        flags = ["--" + name.replace("_", "-"), *o.aliases]
        words = f"{o.doc} ({'; '.join(x for x in (o.unit, option_range_text(o), f'default {default}') if x)})"
        words = words.replace("%", "%%")
        if isinstance(default, bool):
            if default:
                words = f"turns off: {o.doc}".replace("%", "%%")
                group.add_argument("--no-" + name.replace("_", "-"), dest=name, action="store_false", help=words)
            else:
                group.add_argument(*flags, dest=name, action="store_true", help=words)
        elif o.choices:
            words = f"{o.doc} (default {default})".replace("%", "%%")
            group.add_argument(*flags, dest=name, choices=o.choices, default=default, help=words)
        elif o.kind == "pair":
            group.add_argument(*flags, dest=name, type=_pair, default=default, metavar="N,E", help=words)
        else:
            kind: Any = int if isinstance(default, int) else float if isinstance(default, float) or o.unit else str
            shown = "N" if kind is int else o.unit or ("HEX" if o.kind == "hex" else "VALUE")
            group.add_argument(*flags, dest=name, type=kind, default=default, metavar=shown, help=words)


def _pair(text: str) -> tuple[float, float]:
    """Two numbers "N,E"."""
    north, _, east = text.partition(",")
    try:
        return float(north), float(east)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected N,E (two numbers), got {text!r}") from None


def option_rows(cls: Any) -> list[str]:
    rows = ["| option (flag) | unit | range | default | what it is |", "|---|---|---|---|---|"]
    for name, o, default in options_of(cls):
        flag = ("--no-" if default is True else "--") + name.replace("_", "-") if o.flag else "(Python only)"
        rows.append(f"| `{name}` (`{flag}`) | {o.unit} | {option_range_text(o)} | {default} | {o.doc} |")
    return rows


# ---- the reference ----------------------------------------------------------------------------------------------
def reference_rows(section: Section) -> list[str]:
    rows = ["| key | unit | range | default | what it is |", "|---|---|---|---|---|"]
    for path, p in section_params(section):
        if p.type == lg.ParamType.Choice:
            span = " \\| ".join(f"`{n}`" for n in choice_names(p))
            default = kebab(p.default_text)
        elif p.type == lg.ParamType.Boolean:
            span, default = "true, false", p.default_text
        else:
            span, default = p.range_text, p.default_text
        rows.append(f"| `{section.key}.{path}` | {p.unit or ''} | {span} | {default} | {p.doc} |")
    return rows


def reference_markdown() -> str:
    """docs/reference/parameters.md: every scenario key and flag, from the tables."""
    from landguide import scenarios
    from landguide.bridge import options

    out = ["# Parameter reference", "",
           "Generated from the core's tables and the bridge's (`python -m landguide.params > "
           "docs/reference/parameters.md`; a test holds this page to them). Each key is a scenario file's key and, "
           "written as `--key VALUE`, a flag of `landguide simulate`, `montecarlo` and (the `[guidance]` and "
           "`[landing]` keys) `fly`. The command line wins over the scenario file, the scenario file over the "
           "default.", ""]
    for section in scenarios.sections():
        title = f"[{section.key}]"
        if section.key == "simulation":  # twice: the two models' own keys
            title += " (point mass)" if section.table.type_name == "SimConfig" else " (autopilot model)"
        out += [f"## {title}", "", f"{section.table.doc}.", ""]
        if section.key == "simulation":
            out += ["Besides `model` (`point-mass` or `autopilot`) and `seed` (the autopilot model's noise), the "
                    "keys of the model the scenario flies: the point mass's first, then the autopilot model's.", ""]
        out += reference_rows(section) + [""]
    out += ["## The bridge's own options (`landguide fly`)", "",
            "The link, the clock, the take-off and the failsafes on the link: what the landing itself (the keys "
            "above) does not hold. Flags are the names with `-` for `_`.", "", *option_rows(options.FlyOptions), ""]
    out += ["## Transitions", "", "The landing controller's transition table (`lg.TRANSITIONS`): each reason, the "
            "state it leads to, and its kind.", "", "| reason | state | kind | when |", "|---|---|---|---|"]
    out += [f"| `{r.reason.name}` | `{r.state.name}` | {r.kind.name} | {r.doc} |" for r in lg.TRANSITIONS
            if r.reason != lg.LandingReason.None_]
    return "\n".join(out) + "\n"


if __name__ == "__main__":
    sys.stdout.write(reference_markdown())
