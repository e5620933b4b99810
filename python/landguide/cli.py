"""The ``landguide`` command line.

``landguide command``: the guidance command for one engagement state given on the command line.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from typing import Sequence

import landguide as lg

# (flag, EngagementState field, unit, help)
_STATE_ARGS = (
    ("--r-xy", "r_xy", "m", "horizontal range UAV -> target"),
    ("--r-z", "r_z", "m", "target height minus UAV height (negative: UAV above)"),
    ("--psi", "psi", "rad", "LOS azimuth UAV -> target, bearing from North"),
    ("--v-p", "v_p", "m/s", "UAV speed"),
    ("--alpha-p", "alpha_p", "rad", "UAV heading, bearing from North"),
    ("--gamma", "gamma", "rad", "UAV flight-path angle, positive climbing"),
    ("--v-t", "v_t", "m/s", "target speed"),
    ("--alpha-t", "alpha_t", "rad", "target heading, bearing from North"),
    ("--v-t-dot", "v_t_dot", "m/s^2", "target speed rate"),
    ("--alpha-t-dot", "alpha_t_dot", "rad/s", "target heading rate"),
    ("--alpha-t-ddot", "alpha_t_ddot", "rad/s^2", "target heading acceleration"),
)


def _finite_float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"expected a finite number, got {text!r}")
    return value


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
    for flag, field, unit, text in _STATE_ARGS:
        required = field in ("r_xy", "r_z", "v_p")
        cmd.add_argument(flag, dest=field, type=_finite_float, required=required,
                         default=None if required else 0.0, help=f"{text}, {unit}")
    cmd.add_argument("--scheme", choices=("one-phase", "two-phase"), default="two-phase",
                     help="sliding surfaces: Section III (one-phase) or Section V (two-phase, default)")
    cmd.add_argument("--theta-des", type=_finite_float, default=math.pi / 4,
                     help="desired LOS elevation at touchdown, rad (default pi/4)")
    cmd.add_argument("--zeta-des", type=_finite_float, default=0.0,
                     help="desired psi - alpha_t at touchdown, rad (default 0: from behind the vehicle)")
    cmd.add_argument("--xi", type=_finite_float, default=0.0, help="phase-1 LOS azimuth, rad (default 0)")
    cmd.add_argument("--r-switch", type=_finite_float, default=7.5, help="phase switch range, m (default 7.5)")
    cmd.add_argument("--json", action="store_true", help="print JSON instead of text")
    return parser


def _command(args: argparse.Namespace) -> int:
    state = lg.EngagementState(**{field: getattr(args, field) for _, field, _, _ in _STATE_ARGS})
    config = lg.GuidanceConfig(
        scheme=lg.Scheme.OnePhase if args.scheme == "one-phase" else lg.Scheme.TwoPhase,
        theta_des=args.theta_des, zeta_des=args.zeta_des, xi=args.xi, r_switch_m=args.r_switch)
    try:
        guidance = lg.Guidance(config)
    except lg.ConfigError as err:
        print(f"landguide: invalid config: {err}", file=sys.stderr)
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


def main(argv: Sequence[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    if args.verb == "command":
        return _command(args)
    raise AssertionError(f"unhandled verb {args.verb}")  # argparse's required=True rules this out


if __name__ == "__main__":
    sys.exit(main())
