"""Checks what bench_step computed against the pure-numpy reference (landguide.reference), state by state, so a
benchmark that has stopped computing the law (or computes another one) fails in CI instead of timing it.

    build/bench/benchmarks/bench_step --smoke --check /tmp/bench_check.json
    python benchmarks/check_bench.py /tmp/bench_check.json

Each case of bench_step is re-run on the states it wrote, with the configuration bench_step uses (the core's default
GuidanceConfig; the fixed gains of the paper's Tables 1 and 2; evaluate_law on the one-phase surface with Table 1's
gains; select_gains on the phase-1 surface with the default factors and a 3 m floor). Commands and gains must agree
to 1e-9 relative (the parity tests' tolerance), statuses, phases and stages exactly. Exit 1 names the first
mismatch of each case; nothing is timed.
"""

from __future__ import annotations

import argparse
import json
import sys

import numpy as np

import landguide as lg
from landguide import reference as ref

RTOL = 1e-9
G1 = {"k_a": 0.015, "k_b": 0.045, "k_c": 0.03, "k_1": 0.0914, "k_2": 0.1297, "k_3": 0.0169}  # Table 1
G2 = {"k_a": 0.2, "k_b": 0.6, "k_c": 0.4, "k_1": 0.3542, "k_2": 0.1231, "k_3": 0.2828}      # Table 2
N_STATE = len(lg.STATE_FIELDS)


def limits_dict(limits: lg.Limits) -> dict[str, float]:
    return {k: getattr(limits, k) for k in ref.LIMIT_FIELDS}


def mirror(fixed: bool) -> ref.ReferenceGuidance:
    """The reference guidance for bench_step's GuidanceConfig{} (multi-stage) or fixed_config() (Tables 1, 2)."""
    c = lg.GuidanceConfig()
    rule = c.multistage
    return ref.ReferenceGuidance(
        two_phase=c.scheme == lg.Scheme.TwoPhase, multistage=not fixed, theta_des=c.theta_des,
        zeta_des=c.zeta_des, xi=c.xi, r_switch=c.r_switch_m, n=c.n, m=c.m, limits=limits_dict(c.limits),
        gains=G1, gains_phase2=G2, c=rule.factors.c, kb_over_ka=rule.factors.kb_over_ka,
        kc_over_ka=rule.factors.kc_over_ka, k1_margin=rule.factors.k1_margin, k_min=rule.factors.k_min,
        stage_shrink_ratio=rule.stage_shrink_ratio, stage_regrow_m=rule.stage_regrow_m,
        r_xy_floor=rule.r_xy_floor_m, final_kb_over_ka=rule.final_kb_over_ka,
        final_kc_over_ka=rule.final_kc_over_ka)


def close(got: np.ndarray, want: np.ndarray) -> bool:
    return bool(np.max(np.abs(got - want)) <= RTOL * max(1.0, float(np.max(np.abs(want)))))


def check_guidance(name: str, case: dict) -> list[str]:
    guidance = mirror(fixed="fixed" in name)
    reset_every = case["reset_every"]
    for i, row in enumerate(case["rows"]):
        if i == 0 or (reset_every and i % reset_every == 0):
            guidance.reset()
        state = dict(zip(lg.STATE_FIELDS, row[:N_STATE]))
        status, u, phase, stage = row[N_STATE], np.array(row[N_STATE + 1:N_STATE + 4]), *row[N_STATE + 4:]
        want = guidance.step(state)
        if status != int(lg.Result.Ok):
            return [f"{name}[{i}]: status {status}, the reference computed a command"]
        if (phase, stage) != (want["phase"], want["stage"]):
            return [f"{name}[{i}]: phase, stage {(phase, stage)}, reference {(want['phase'], want['stage'])}"]
        if not close(u, want["u"]):
            return [f"{name}[{i}]: u {u.tolist()}, reference {want['u'].tolist()}"]
    return []


def check_law(case: dict) -> list[str]:
    p = lg.LawParams()
    rows = np.array(case["rows"])
    states = {k: rows[:, i] for i, k in enumerate(lg.STATE_FIELDS)}
    want = ref.law(states, G1, "one_phase", p.theta_des, p.zeta_des, p.xi, p.n, p.m, limits_dict(p.limits))["u"]
    for i, row in enumerate(rows):
        if int(row[N_STATE]) != int(lg.Result.Ok):
            return [f"evaluate_law_random[{i}]: status {int(row[N_STATE])}"]
        if not close(row[N_STATE + 1:N_STATE + 4], want[i]):
            return [f"evaluate_law_random[{i}]: u {row[N_STATE + 1:].tolist()}, reference {want[i].tolist()}"]
    return []


def check_select_gains(case: dict) -> list[str]:
    p, f = lg.LawParams(), lg.GainFactors()
    rows = np.array(case["rows"])
    states = {k: rows[:, i] for i, k in enumerate(lg.STATE_FIELDS)}
    want = ref.select_gains(states, "phase1", p.theta_des, p.zeta_des, p.xi, p.n, p.m, f.c, f.kb_over_ka,
                            f.kc_over_ka, f.k1_margin, f.k_min, 3.0)
    want_rows = np.stack([want[k] for k in ref.GAIN_FIELDS], axis=1)
    for i, row in enumerate(rows):
        if not close(row[N_STATE:], want_rows[i]):
            return [f"select_gains_random[{i}]: gains {row[N_STATE:].tolist()}, reference {want_rows[i].tolist()}"]
    return []


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("check", help="the JSON bench_step --check wrote")
    args = ap.parse_args(argv)
    with open(args.check) as fh:
        cases = json.load(fh)["cases"]
    expected = {"step_default_random", "step_default_track", "step_fixed_random", "step_fixed_track",
                "evaluate_law_random", "select_gains_random"}
    problems = [f"case {name} missing" for name in sorted(expected - set(cases))]
    for name, case in cases.items():
        if not case["rows"]:
            problems.append(f"{name}: no rows")
        elif name.startswith("step_"):
            problems += check_guidance(name, case)
        elif name == "evaluate_law_random":
            problems += check_law(case)
        elif name == "select_gains_random":
            problems += check_select_gains(case)
        else:
            problems.append(f"{name}: a case this check does not know")
    for line in problems:
        print(f"check_bench: {line}", file=sys.stderr)
    rows = sum(len(c["rows"]) for c in cases.values())
    print(f"check_bench: {len(cases)} cases, {rows} rows " + ("agree with the reference" if not problems else
                                                               f"{len(problems)} mismatches"))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
