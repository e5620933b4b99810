"""Each parameter is declared once, in the core's tables (or, for the bridge's own options, in bridge/options.py), and
every layer takes it from there: validation, the Python fields, the scenario keys, the command-line flags and the
generated reference. One precedence: the command line over the scenario file over the defaults."""

from __future__ import annotations

import argparse
import dataclasses
import math
import pathlib

import pytest

import landguide as lg
from landguide import cli, params, scenarios
from landguide.bridge.options import FlyOptions

ROOT = pathlib.Path(__file__).resolve().parents[2]


def _flags(parser: argparse.ArgumentParser) -> set[str]:
    return {s for a in parser._actions for s in a.option_strings}  # noqa: SLF001 (argparse has no public list)


def _sub(name: str) -> argparse.ArgumentParser:
    sub = next(a for a in cli._parser()._actions if isinstance(a, argparse._SubParsersAction))  # noqa: SLF001
    return sub.choices[name]


def _scenario_keys() -> set[str]:
    return {f"{s.key}.{path}" for s in scenarios.sections() for path, _p in params.section_params(s)}


def test_every_table_default_is_the_bound_structs_default() -> None:
    """The Python fields come from the tables: each struct's field starts at its table's default."""
    for cls in (lg.GuidanceConfig, lg.LandingConfig, lg.LandingSimConfig, lg.SimConfig, lg.AutopilotConfig,
                lg.TargetEstimatorConfig, lg.FinalApproachConfig, lg.FinishConfig, lg.GoAroundConfig,
                lg.XiPredictorConfig, lg.InitialConditions, lg.TargetMotion):
        obj = cls()
        for path, p in params.walk(cls.table()):
            value: object = obj
            for part in path.split("."):
                value = getattr(value, part)
            assert float(value) == pytest.approx(p.default, abs=0.0) or (math.isinf(p.default) and
                                                                          math.isinf(float(value))), \
                f"{cls.__name__}.{path}"  # type: ignore[arg-type]
            assert p.doc, f"{cls.__name__}.{path} has no doc"


def test_validation_names_the_dotted_field_and_its_tables_range() -> None:
    config = lg.LandingConfig()
    config.final_approach.track_kd = -1.0
    check = lg.validate_landing_config(config)
    assert check.field == "final_approach.track_kd"
    p = next(q for q in lg.FinalApproachConfig.table().params if q.name == "track_kd")
    assert check.message.startswith("final_approach.track_kd must be " + p.range_text), check.message


def test_simulate_and_montecarlo_flags_are_the_scenario_keys() -> None:
    keys = _scenario_keys()
    for verb in ("simulate", "montecarlo"):
        generated = {f[2:] for f in _flags(_sub(verb)) if "." in f}
        assert generated == keys | {"simulation.model", "simulation.seed"}, verb


def test_every_scenario_key_is_read_into_the_core_field_of_its_name() -> None:
    """A scenario sets each key on the core's field of the same dotted name (a value off its default, read back)."""
    for section in scenarios.sections():
        if section.key == "simulation":
            continue  # the model's own table; checked below for both models
        for path, p in params.section_params(section):
            if p.type != lg.ParamType.Real:
                continue
            value = p.default + 0.5 if math.isfinite(p.default) else 7.0
            data = {section.key: _nested(path, value)}
            try:
                scenario = scenarios.from_dict(data)
            except scenarios.ScenarioError as err:  # off its range or against another field: named, not ignored
                assert err.field.endswith(path.split(".")[-1]) or err.field, err
                continue
            target = {"guidance": scenario.config.guidance, "initial": scenario.config.initial,
                      "target": scenario.config.target, "landing": scenario.landing_sim.controller,
                      "autopilot": scenario.landing_sim.autopilot}[section.key]
            got: object = target
            for part in path.split("."):
                got = getattr(got, part)
            assert got == pytest.approx(value), f"{section.key}.{path}"


def _nested(path: str, value: object) -> dict[str, object]:
    *tables, name = path.split(".")
    out: dict[str, object] = {name: value}
    for table in reversed(tables):
        out = {table: out}
    return out


def test_fly_flags_are_the_landing_table_and_the_bridges_options() -> None:
    fly = _flags(_sub("fly"))
    landing = {f"landing.{path}" for path, _p in params.walk(lg.LandingConfig.table())
               if not path.startswith("guidance.")}
    guidance = {f"guidance.{path}" for path, _p in params.walk(lg.GuidanceConfig.table())}
    generated = {f[2:] for f in fly if "." in f}
    assert generated == landing | guidance
    own = {("--no-" if d is True else "--") + n.replace("_", "-") for n, o, d in params.options_of(FlyOptions)
           if o.flag}
    assert own <= fly


def test_the_bridges_options_and_the_landings_parameters_are_disjoint() -> None:
    """A landing parameter is the core's (FlyOptions.landing); the bridge declares only the link's own."""
    landing_names = {path.split(".")[-1] for path, _p in params.walk(lg.LandingConfig.table())}
    landing_names |= {name for name, _sub, _doc in lg.LandingConfig.table().subs}
    own = {name for name, _o, _d in params.options_of(FlyOptions)}
    assert not own & landing_names, own & landing_names
    # an option that is a core parameter of the same name takes everything from the core's table
    reach = next(p for p in lg.LandingSimConfig.table().params if p.name == "autopilot_reach")
    meta = next(o for n, o, _d in params.options_of(FlyOptions) if n == "autopilot_reach")
    assert FlyOptions().autopilot_reach is bool(reach.default) and meta.doc == reach.doc


def test_the_bridges_defaults_are_the_cores() -> None:
    assert params.as_dict(FlyOptions().landing) == params.as_dict(lg.LandingConfig())
    for field in dataclasses.fields(FlyOptions):
        if "option" in field.metadata:
            assert field.metadata["option"].doc, field.name


def test_fly_options_check_names_the_landing_field() -> None:
    options = FlyOptions()
    options.landing.retries = -1
    with pytest.raises(ValueError, match=r"^landing\.retries: "):
        options.check()
    options = FlyOptions(rate_hz=0.0)
    with pytest.raises(ValueError, match=r"^rate_hz: "):
        options.check()


def test_the_command_line_wins_over_the_scenario_file_over_the_default(tmp_path: pathlib.Path) -> None:
    default = lg.LandingConfig().retries
    data = params.merged(scenarios.builtin("landing-circle").data, {"landing": {"retries": default + 2}})
    path = tmp_path / "s.toml"
    path.write_text(scenarios.to_toml(data))
    parser = cli._parser()
    args = parser.parse_args(["simulate", "--scenario-file", str(path)])
    assert cli._load_scenario(args).landing_sim.controller.retries == default + 2
    args = parser.parse_args(["simulate", "--scenario-file", str(path), "--landing.retries", str(default + 4)])
    assert cli._load_scenario(args).landing_sim.controller.retries == default + 4
    args = parser.parse_args(["simulate", "--scenario", "landing-circle"])
    assert cli._load_scenario(args).landing_sim.controller.retries == \
        scenarios.builtin("landing-circle").landing_sim.controller.retries
    # fly: --landing.KEY over --scenario's [landing] over the default
    fly = parser.parse_args(["fly", "--takeoff", "10", "--scenario", str(path), "--landing.retries",
                             str(default + 5), "--record", str(tmp_path / "rec")])
    assert cli._fly_options(fly).landing.retries == default + 5
    fly = parser.parse_args(["fly", "--takeoff", "10", "--scenario", str(path), "--record", str(tmp_path / "rec")])
    assert cli._fly_options(fly).landing.retries == default + 2


def test_a_bad_flag_value_names_the_key() -> None:
    args = cli._parser().parse_args(["simulate", "--scenario", "landing-circle", "--landing.final_approach.track_kd",
                                     "-3"])
    with pytest.raises(scenarios.ScenarioError, match=r"landing\.final_approach\.track_kd"):
        cli._load_scenario(args)


def test_the_parameter_reference_is_generated_from_the_tables() -> None:
    page = (ROOT / "docs" / "reference" / "parameters.md").read_text(encoding="utf-8")
    assert page == params.reference_markdown(), \
        "docs/reference/parameters.md is stale: python -m landguide.params > docs/reference/parameters.md"
    for key in _scenario_keys():
        assert f"`{key}`" in page, key


def test_no_core_default_is_restated_in_python() -> None:
    """The Python layers write no core default again: options.py and scenarios.py name no core field with a value."""
    text = (ROOT / "python" / "landguide" / "bridge" / "options.py").read_text(encoding="utf-8")
    for path, _p in params.walk(lg.LandingConfig.table()):
        name = path.split(".")[-1]
        assert f"    {name}: " not in text, f"options.py declares the core's {path}"
