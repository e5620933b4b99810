"""The ``landguide`` command line.

``landguide command``: the guidance command for one engagement state given on the command line.
``landguide params``: the parameter reference (every scenario key and flag, from the tables).
``landguide scenarios``: the built-in scenarios (``--show NAME`` prints one to copy and edit).
``landguide simulate``: one engagement, with its JSON summary, CSV trajectory and figures.
``landguide montecarlo``: a randomized campaign around a scenario, in parallel, with its report and histograms.
``landguide fly``: the landing on an autopilot over MAVLink (ArduPilot SITL, a flight controller, firmware_sim).
``landguide demo``: firmware_sim with a manoeuvring ground vehicle, the landing against it, and its record.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import math
import os
import pathlib
import subprocess
import sys
from typing import Any, Callable, Iterator, Sequence

import landguide as lg
from landguide import params

# (flag, EngagementState field, unit, help)
# `landguide command`: the state's keys that have no meaningful default
_STATE_REQUIRED = ("r_xy", "r_z", "v_p")


def _finite_float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"expected a finite number, got {text!r}")
    return value


MAX_RUNS = 10_000_000  # a campaign past this is a typo, not a study (run it in parts, each with its own seed)


def _int_in(lo: int, hi: int | None) -> Callable[[str], int]:
    """An argparse type: an integer within [lo, hi]."""
    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected an integer, got {text!r}") from None
        if value < lo or (hi is not None and value > hi):
            raise argparse.ArgumentTypeError(f"must be {lo} or more{'' if hi is None else f' and at most {hi:,}'}, "
                                             f"got {value}")
        return value
    return parse


class OutputError(Exception):
    """An output path that cannot be written: named before anything runs, so no partial result is left behind; or
    one that failed as it was written (a full disk, /dev/full, a file system that refuses), named then."""


@contextlib.contextmanager
def _writing(flag: str, path: str) -> Iterator[None]:
    """An output's write: its OSError becomes one line naming the flag and the path (exit 2), before any result is
    printed."""
    try:
        yield
    except OSError as err:
        raise OutputError(f"{flag} {path}: cannot be written ({err.strerror or err})") from None


def _writable(path: str | None, is_dir: bool, what: str) -> None:
    """Creates the folder an output goes into (or the output folder itself) and checks that it can be written."""
    if path is None:
        return
    target = pathlib.Path(path)
    folder = target if is_dir else target.parent
    try:
        if is_dir and target.exists() and not target.is_dir():
            raise OutputError(f"{what} {path}: exists and is not a folder")
        if not is_dir and target.is_dir():
            raise OutputError(f"{what} {path}: is a folder, not a file")
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        raise OutputError(f"{what} {path}: cannot create {folder} ({err.strerror or err})") from None
    if not os.access(folder, os.W_OK | os.X_OK) or (not is_dir and target.exists() and not os.access(target, os.W_OK)):
        raise OutputError(f"{what} {path}: not writable")


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="landguide",
        description="Terminal-angle-constrained sliding-mode guidance for landing a UAV on a moving vehicle.")
    parser.add_argument("--version", action="version", version=f"landguide {lg.__version__}")
    sub = parser.add_subparsers(dest="verb", required=True)

    cmd = sub.add_parser(
        "command", help="print the guidance command for one engagement state",
        description="Steps a fresh Guidance once at the given state and prints the command. Angles in rad; "
                    "bearings from North toward East; the paper's x North, y East, z Up.")
    params.add_flags(cmd, [params.Section("state", lg.EngagementState.table()),
                           params.Section("guidance", lg.GuidanceConfig.table())], scenario=False)
    cmd.add_argument("--json", action="store_true", help="print JSON instead of text")

    sub.add_parser("params", help="print the parameter reference: every scenario key and flag, from the tables",
                   description="Prints docs/reference/parameters.md: each parameter's key, unit, range, default and "
                               "doc, as the core's tables and the bridge's declare them.")

    lst = sub.add_parser("scenarios", help="list the built-in scenarios",
                         description="Lists the built-in scenarios (the paper's Tables 1-3).")
    lst.add_argument("--show", metavar="NAME", help="print the TOML of one built-in scenario, to copy and edit")

    sim = sub.add_parser("simulate", usage="landguide simulate (--scenario NAME | --scenario-file FILE) [--json FILE] "
                                           "[--csv FILE] [--plot DIR] [--KEY VALUE ...]", help="fly one engagement: the point mass, or the whole landing "
                                          "(--simulation.model)",
                         description="Runs one scenario to touchdown (or a time limit, a guidance error, or below "
                                     "the deck) and prints its summary.")
    _scenario_args(sim)
    sim.add_argument("--json", metavar="FILE", help="write the JSON summary here")
    sim.add_argument("--csv", metavar="FILE", help="write the trajectory at every control step here")
    sim.add_argument("--plot", metavar="DIR", help="write the figures (PNG) into this folder")

    mc = sub.add_parser("montecarlo", usage="landguide montecarlo (--scenario NAME | --scenario-file FILE) [--runs N] "
                                            "[--seed S] [--out DIR] [...] [--KEY VALUE ...]", help="run a randomized campaign around a scenario",
                        description="Draws runs inside an envelope (default: around the scenario's start), runs them "
                                    "in parallel and reports success rate, touchdown errors, peak commands and "
                                    "failures (each written as a scenario file that replays exactly).")
    _scenario_args(mc)
    mc.add_argument("--runs", type=_int_in(1, MAX_RUNS), default=1000,
                    help=f"number of runs (default 1000; 1 to {MAX_RUNS:,})")
    mc.add_argument("--seed", type=_int_in(0, None), default=1, help="campaign seed, >= 0 (default 1)")
    mc.add_argument("--envelope", metavar="FILE", help="TOML envelope of the randomized keys")
    mc.add_argument("--out", metavar="DIR", default="montecarlo", help="output folder (default ./montecarlo)")
    mc.add_argument("--jobs", type=_int_in(1, 4096), default=None, help="parallel runs, >= 1 (default: all cores)")
    mc.add_argument("--backend", choices=("threads", "dask"), default="threads",
                    help="threads on this machine (default), or a Dask cluster")
    mc.add_argument("--dask-address", metavar="URL", help="scheduler address for --backend dask (default: local)")
    from landguide.montecarlo import Tolerances

    params.add_option_flags(mc, Tolerances, "success: what a run must meet")
    mc.add_argument("--no-progress", action="store_true", help="no progress bar")

    fly = sub.add_parser("fly", usage="landguide fly --connect URL (--takeoff M | --engage) [--scenario NAME] "
                                      "[--OPTION VALUE ...] [--guidance.KEY VALUE ...] [--landing.KEY VALUE ...]",
                         help="fly the landing on an autopilot over MAVLink",
                         description="Connects (pymavlink connection strings), takes off in GUIDED (--takeoff) or "
                                     "engages a vehicle already flying in GUIDED (--engage), flies the guidance at "
                                     "60 Hz as GUIDED setpoints onto the ground vehicle and finishes on its deck. "
                                     "Writes session.tlog, cycles.csv, summary.json and figures/ into --record.")
    _fly_args(fly)

    demo = sub.add_parser("demo", usage="landguide demo [--speedup X] [--record DIR] [--OPTION VALUE ...] "
                                        "[--landing.KEY VALUE ...]", help="the whole loop without an autopilot: firmware_sim, a manoeuvring vehicle, "
                                       "a landing and its record",
                          description="Starts firmware_sim (python -m firmware_sim) with the ground vehicle driving "
                                      "a scenario's target 20 m north of home, takes off to 20 m, flies the landing "
                                      "and writes the record; firmware_sim is stopped at the end.")
    demo.add_argument("--firmware-sim-args", default="", help="extra firmware_sim flags, e.g. '--wind 2,0 "
                                                              "--gps-noise-m 0.02'")
    _fly_args(demo, demo=True)
    return parser


# The demo flies firmware_sim's own vehicle from a fixed start: these options are its, not the user's.
_DEMO_FIXED = ("connect", "target", "target_sysid", "target_offset_m", "target_rate_hz", "takeoff", "engage",
               "signing_key", "set_guid_timeout", "set_guid_no_pos_xy", "source_system", "source_component")


def _fly_args(p: argparse.ArgumentParser, demo: bool = False) -> None:
    from landguide import params, scenarios
    from landguide.bridge.options import FlyOptions

    if demo:
        p.add_argument("--scenario", default="paper-sitl-sinusoid",
                       help="the vehicle's motion and the landing (default paper-sitl-sinusoid)")
    else:
        p.add_argument("--scenario", default="paper-sitl-circle",
                       help="the landing ([guidance] and [landing]) of this scenario (built-in name or TOML file; "
                            "default paper-sitl-circle: two-phase, multi-stage); with --target scenario its vehicle "
                            "too")
    params.add_option_flags(p, FlyOptions, "the bridge (the link, the take-off, the failsafes, the record)",
                            skip=_DEMO_FIXED if demo else ())
    p.set_defaults(record="demo" if demo else "flight")
    p.add_argument("--quiet", action="store_true", help="no live status line")
    params.add_flags(p, [s for s in scenarios.sections() if s.key in ("guidance", "landing")])


def _scenario_args(p: argparse.ArgumentParser) -> None:
    from landguide import params, scenarios

    group = p.add_mutually_exclusive_group(required=True)
    group.add_argument("--scenario", metavar="NAME", help="a built-in scenario (see `landguide scenarios`)")
    group.add_argument("--scenario-file", metavar="FILE", help="a scenario TOML file")
    sim = p.add_argument_group("[simulation] model and seed")
    sim.add_argument("--simulation.model", dest=params.FLAG_PREFIX + "simulation.model",
                     choices=scenarios.MODELS, default=None,
                     help="point-mass: the paper's (its figures and claims); autopilot: the whole landing, the "
                          "LandingController against ArduCopter's GUIDED (default: the scenario's)")
    sim.add_argument("--simulation.seed", dest=params.FLAG_PREFIX + "simulation.seed", metavar="N", default=None,
                     help="the autopilot model's noise seed (default: the scenario's, else 1)")
    params.add_flags(p, scenarios.sections())


def _load_scenario(args: argparse.Namespace):  # type: ignore[no-untyped-def]
    """The scenario of --scenario or --scenario-file, with the flags' keys over its own (the command line wins)."""
    from landguide import params, scenarios

    file = getattr(args, "scenario_file", None)
    scenario = scenarios.load(file) if file else scenarios.builtin_or_file(args.scenario)
    over = params.overrides(args)
    if not over:
        return scenario
    return scenarios.from_dict(params.merged(scenario.data, over), source=f"{scenario.source} + command line")


def _params(args: argparse.Namespace) -> int:
    from landguide import params

    sys.stdout.write(params.reference_markdown())
    return 0


def _scenarios(args: argparse.Namespace) -> int:
    from landguide import scenarios

    if args.show:
        print(scenarios.builtin_text(args.show), end="")
        return 0
    for name in scenarios.builtin_names():
        print(f"{name:26s} {scenarios.builtin(name).description}")
    return 0


def _simulate(args: argparse.Namespace) -> int:
    from landguide import sim

    scenario = _load_scenario(args)
    _writable(args.json, False, "--json")
    _writable(args.csv, False, "--csv")
    _writable(args.plot, True, "--plot")
    record = bool(args.csv or args.plot)
    if scenario.model == "autopilot":
        return _simulate_landing(args, scenario, record)
    try:
        run = sim.simulate(scenario, record=record)  # the Simulator checks the recording's bound before it runs
    except lg.ConfigError as err:
        if record:
            raise OutputError(f"--csv/--plot record every control period: simulation.{err.field}: {err}") from None
        raise
    summary = sim.summary_dict(run)
    if args.json:
        with _writing("--json", args.json):
            sim.write_json(run, args.json)
    if args.csv:
        with _writing("--csv", args.csv):
            sim.write_csv(run, args.csv)
    if args.plot:
        from landguide import figures

        with _writing("--plot", args.plot):
            figures.plot_run(run, args.plot)
    print(f"{summary['scenario']}: {summary['reason']} at t = {summary['time_s']:.2f} s")
    print(f"  r_xy {summary['r_xy_m']:.3f} m, r_z {summary['r_z_m']:+.3f} m, relative speed "
          f"{summary['relative_speed_mps']:.3f} m/s (vertical {summary['relative_vertical_speed_mps']:.3f})")
    print(f"  azimuth error {math.degrees(summary['zeta_error_rad']):+.2f} deg, elevation error "
          f"{math.degrees(summary['theta_error_rad']):+.2f} deg, heading error "
          f"{math.degrees(summary['alpha_error_rad']):+.2f} deg")
    print(f"  peak speed {summary['v_p_max_mps']:.2f} m/s, peak |commands| {summary['v_p_dot_abs_max_mps2']:.2f} "
          f"m/s^2, {summary['alpha_p_dot_abs_max_rads']:.2f} rad/s, {summary['gamma_dot_abs_max_rads']:.2f} rad/s")
    return 0 if run.landed else 1


def _simulate_landing(args: argparse.Namespace, scenario: Any, record: bool) -> int:
    """`landguide simulate` in the autopilot model: the whole landing (LandingSim), its transitions and its
    touchdown on the truth."""
    from landguide import sim

    run = sim.simulate_landing(scenario, record=record)
    summary = sim.landing_summary_dict(run)
    if args.json:
        path = pathlib.Path(args.json)
        path.parent.mkdir(parents=True, exist_ok=True)
        with _writing("--json", args.json):
            path.write_text(json.dumps(summary, indent=2) + "\n")
    if args.csv:
        with _writing("--csv", args.csv):
            sim.write_landing_csv(run, args.csv)
    if args.plot:
        from landguide import figures

        with _writing("--plot", args.plot):
            figures.plot_landing(run, args.plot)
    print(f"{summary['scenario']} (autopilot model): {summary['reason']} at t = {summary['time_s']:.2f} s, "
          f"{summary['go_arounds']} go-around(s)")
    for tr in summary["transitions"]:
        print(f"  {tr['t_s']:7.2f} s  {tr['state']:13s} {tr['text']}")
    if summary["relative_speed_mps"] is not None:
        print(f"  at the box (truth): relative speed {summary['relative_speed_mps']:.3f} m/s, azimuth error "
              f"{math.degrees(summary['zeta_error_rad']):+.2f} deg, elevation error "
              f"{math.degrees(summary['theta_error_rad']):+.2f} deg")
    if summary["contact_offset_m"] is not None:
        print(f"  contact {summary['contact_offset_m']:.3f} m from the deck's centre")
    return 0 if run.landed else 1


def _montecarlo(args: argparse.Namespace) -> int:
    from landguide import montecarlo

    params.check_options(montecarlo.Tolerances(args.max_speed_mps, args.max_angle_deg, args.max_offset_m))
    base = _load_scenario(args)
    envelope = montecarlo.load_envelope(args.envelope) if args.envelope else None
    _writable(args.out, True, "--out")
    if args.runs > montecarlo.SAMPLE_RUNS:
        every = math.ceil(args.runs / montecarlo.SAMPLE_RUNS)
        print(f"landguide montecarlo: {args.runs} runs: the percentiles and histograms from every {every}th run "
              f"(counts, rates, maxima and failures from all); their summaries stream to {args.out}/runs.jsonl",
              file=sys.stderr)
    with _writing("--out", args.out):  # runs.jsonl streams during the campaign
        campaign = montecarlo.run_campaign(base, args.runs, args.seed, envelope, jobs=args.jobs,
                                           backend=args.backend, dask_address=args.dask_address,
                                           progress=not args.no_progress, max_speed_mps=args.max_speed_mps,
                                           max_angle_rad=math.radians(args.max_angle_deg),
                                           max_offset_m=args.max_offset_m,
                                           runs_path=pathlib.Path(args.out) / "runs.jsonl")
        report = montecarlo.write_outputs(campaign, args.out)
    td = report["touchdown"]["relative_speed_mps"]
    print(f"{report['scenario']}: {report['runs']} runs, seed {report['seed']}: success "
          f"{100 * report['success_rate']:.1f} %, touchdown {100 * report['touchdown_rate']:.1f} %")
    if td:
        print(f"  touchdown relative speed p50 {td['p50']:.3f} / p95 {td['p95']:.3f} / max {td['max']:.3f} m/s")
    for failure in report["failures"][:10]:
        print(f"  run {failure['run']}: {failure['reason']}, replay: {failure['replay']}")
    if report["failure_count"] > 10:
        print(f"  ... {report['failure_count'] - 10} more in {args.out}/report.json")
    print(f"  report, runs and histograms in {args.out}/")
    return 0


def _command(args: argparse.Namespace) -> int:
    from landguide.params import ParamError

    over = params.overrides(args)
    missing = [f"--state.{name}" for name in _STATE_REQUIRED if name not in over.get("state", {})]
    if missing:
        print(f"landguide command: give {', '.join(missing)}", file=sys.stderr)
        return 2
    state, config = lg.EngagementState(), lg.GuidanceConfig()
    try:
        params.set_fields(state, over["state"], "state")
        params.set_fields(config, over.get("guidance", {}), "guidance")
        guidance = lg.Guidance(config)
    except ParamError as err:
        print(f"landguide command: {err}", file=sys.stderr)
        return 2
    except lg.ConfigError as err:
        print(f"landguide: invalid config: guidance.{err}", file=sys.stderr)
        return 2
    cmd = guidance.step(state)
    gains = {k: getattr(cmd.gains, k) for k in ("k_a", "k_b", "k_c", "k_1", "k_2", "k_3")}
    result = {
        "status": cmd.status.name,
        "v_p_dot_mps2": cmd.v_p_dot,
        "alpha_p_dot_rads": cmd.alpha_p_dot,
        "gamma_dot_rads": cmd.gamma_dot,
        "sliding": [float(x) for x in cmd.sliding],
        "phase": cmd.phase,
        "stage": cmd.stage,
        "gains": gains,
        "flags": [flag.name for flag in lg.CommandFlag.__members__.values() if cmd.flags & int(flag)],
    }
    if args.json:
        print(json.dumps(result, indent=2))
    else:
        print(f"status       {cmd.status.name}: {lg.result_message(cmd.status)}")
        print(f"v_p_dot      {cmd.v_p_dot:+.6f} m/s^2")
        print(f"alpha_p_dot  {cmd.alpha_p_dot:+.6f} rad/s")
        print(f"gamma_dot    {cmd.gamma_dot:+.6f} rad/s")
        print("sliding      S1={:+.6f}  S2={:+.6f}  S3={:+.6f}".format(*cmd.sliding))
        print(f"phase        {cmd.phase}   stage {cmd.stage}")
        print("gains        " + "  ".join(f"{k}={v:.6g}" for k, v in gains.items()))
        if result["flags"]:
            print("flags        " + ", ".join(result["flags"]))
    return 0 if cmd.ok else 1


def _fly_options(args: argparse.Namespace, connect: str | None = None) -> Any:
    """FlyOptions from the fly or demo flags: the bridge's options from their flags, the landing from --scenario's
    [guidance] and [landing] with the --guidance.* and --landing.* flags over them. ValueError names the flag."""
    from landguide import params, scenarios
    from landguide.bridge.options import FlyOptions

    scenario = scenarios.builtin_or_file(args.scenario)
    over = params.overrides(args)
    if over:
        scenario = scenarios.from_dict(params.merged(scenario.data, over), source=f"{scenario.source} + command line")
    _writable(args.record, True, "--record")
    given = {name: getattr(args, name) for name, _meta, _default in params.options_of(FlyOptions)
             if hasattr(args, name)}
    options = FlyOptions(**given, landing=scenario.landing, status=None if args.quiet else sys.stderr)
    if connect is not None:  # the demo: firmware_sim's link, its own vehicle, the paper's start 20 m up
        options.connect, options.takeoff = connect, 20.0
    else:
        if args.takeoff is None and not args.engage:
            raise ValueError("give --takeoff M or --engage")
        if options.target in ("scenario", "scenario:"):
            options.target = f"scenario:{args.scenario}"
    return options


def _run_flight(options) -> int:  # type: ignore[no-untyped-def]
    from landguide.bridge.fly import Bridge, BridgeError

    try:
        bridge = Bridge(options)
    except (ValueError, BridgeError) as err:
        print(f"landguide: {err}", file=sys.stderr)
        return 2
    try:
        result = bridge.fly()
    finally:
        bridge.close()
    s = result.summary
    print(f"{'landed' if result.landed else 'not landed'}: {result.reason} after {result.time_s:.1f} s")
    if result.landed:
        print(f"  touchdown {s['relative_speed_mps']:.3f} m/s relative ({s['relative_vertical_speed_mps']:.3f} "
              f"vertical), azimuth error {math.degrees(s['zeta_error_rad']):+.2f} deg, elevation "
              f"{math.degrees(s['theta_rad']):.2f} deg")
    timing = s["loop_timing"]
    if timing["cycles"]:
        print(f"  loop: {timing['cycles']} cycles, period p50 {timing['period_p50_ms']:.2f} / p99 "
              f"{timing['period_p99_ms']:.2f} / max {timing['period_max_ms']:.2f} ms, missed "
              f"{timing['missed_cycles']}, CPU {100 * timing['cpu_share_of_one_core']:.1f} % of one core")
    if options.record:
        print(f"  record: {options.record}/ (session.tlog, cycles.csv, summary.json, figures/)")
    if s.get("record_errors"):
        print(f"  record incomplete: {'; '.join(s['record_errors'])}")
    return 0 if result.landed else 1


def _fly(args: argparse.Namespace) -> int:
    from landguide.scenarios import ScenarioError

    try:
        options = _fly_options(args)
    except (ValueError, ScenarioError) as err:
        print(f"landguide: {err}", file=sys.stderr)
        return 2
    return _run_flight(options)


def stop_process(proc: subprocess.Popen, timeout_s: float = 5.0) -> None:  # type: ignore[type-arg]
    """Ends a child process (the demo's firmware_sim, a test's simulator): SIGTERM, then SIGKILL if it is still
    there after timeout_s."""
    if proc.poll() is None:
        proc.terminate()
        try:
            proc.wait(timeout=timeout_s)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


def _demo(args: argparse.Namespace) -> int:
    import shlex

    from landguide.scenarios import ScenarioError

    sim_cmd = [sys.executable, "-m", "firmware_sim", "--tcp", "127.0.0.1:0", "--speedup", str(args.speedup),
               "--ekf-delay-s", "2", "--target", args.scenario, "--target-offset-m", "20,0",
               *shlex.split(args.firmware_sim_args)]
    sim = subprocess.Popen(sim_cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        assert sim.stdout is not None
        line = sim.stdout.readline().strip()
        if not line.startswith("firmware_sim: tcp:"):
            print(f"landguide demo: firmware_sim did not start: {line}{sim.stdout.read()}", file=sys.stderr)
            return 2
        connect = line.split(": ", 1)[1]
        print(f"landguide demo: firmware_sim on {connect}, ground vehicle: {args.scenario}", file=sys.stderr)
        try:
            options = _fly_options(args, connect)
        except (ValueError, ScenarioError) as err:
            print(f"landguide: {err}", file=sys.stderr)
            return 2
        return _run_flight(options)
    finally:
        stop_process(sim)
        if sim.stdout is not None:
            sim.stdout.close()


def main(argv: Sequence[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    from landguide.scenarios import ScenarioError

    verbs = {"command": _command, "params": _params, "scenarios": _scenarios, "simulate": _simulate,
             "montecarlo": _montecarlo, "fly": _fly, "demo": _demo}
    try:
        return verbs[args.verb](args)
    except (ScenarioError, lg.ConfigError, OutputError, params.ParamError) as err:
        print(f"landguide: {err}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:  # fly handles its own (it hands the vehicle back); the others have nothing to undo
        print(f"landguide {args.verb}: interrupted (Ctrl-C)", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
