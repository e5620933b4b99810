#!/usr/bin/env python3
"""Generates the C++ parity vectors in tests/cpp/data/ from the independent numpy reference.

    python tests/cpp/generate_vectors.py [--seed 20240611] [--count 500] [--law-count 240]

Writes plain CSV (a header line, then %.17g numbers):
  law_vectors.csv          random states and parameters -> kinematics, S, A, B, u_raw, u, flags
  gain_vectors.csv         select_gains at random start states and factors
  guidance_configs.csv     one row per engagement sequence: the config
  guidance_sequences.csv   per step of every sequence: state, phase, stage, gains in force, u_raw, u, flags

The reference (python/landguide/reference.py) is loaded from the source tree by path, so the compiled core is
never imported: the vectors come from the oracle alone. A law row is ~1.2 KB, hence the smaller default
--law-count (each file stays under ~300 KB).
"""

from __future__ import annotations

import argparse
import importlib.util
import math
import pathlib
import sys

import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
REFERENCE = HERE.parent.parent / "python" / "landguide" / "reference.py"


def load_reference():
    spec = importlib.util.spec_from_file_location("landguide_reference", REFERENCE)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


ref = load_reference()

FIELDS = list(ref.FIELDS)
GAINS = list(ref.GAIN_FIELDS)
LIMITS = list(ref.LIMIT_FIELDS)
PAPER_LIMITS = dict(v_p_dot_max=10.0, alpha_p_dot_max=math.pi / 2, gamma_dot_max=math.pi / 2, v_p_min=0.1,
                    cos_gamma_min=0.15, turn_around=1)
NM = [(3, 5), (1, 3), (5, 7), (3, 7)]
FLAG_PHASE_SWITCHED = 1 << 5  # landguide::kFlagPhaseSwitched
FLAG_STAGE_SWITCHED = 1 << 6  # landguide::kFlagStageSwitched


def write_csv(path: pathlib.Path, header, rows) -> None:
    with path.open("w") as f:
        f.write(",".join(header) + "\n")
        for row in rows:
            f.write(",".join("%.17g" % float(v) for v in row) + "\n")
    print(f"{path.name}: {len(rows)} rows, {path.stat().st_size // 1024} KB")


def log_uniform(rng, lo, hi):
    return float(math.exp(rng.uniform(math.log(lo), math.log(hi))))


def random_state(rng, kind="envelope"):
    s = dict(
        r_xy=rng.uniform(0.5, 200.0), r_z=rng.uniform(-200.0, 5.0), psi=rng.uniform(-math.pi, math.pi),
        v_p=rng.uniform(0.2, 15.0), alpha_p=rng.uniform(-math.pi, math.pi), gamma=rng.uniform(-1.2, 1.2),
        v_t=rng.uniform(0.0, 10.0), alpha_t=rng.uniform(-math.pi, math.pi), v_t_dot=rng.uniform(-2.0, 2.0),
        alpha_t_dot=rng.uniform(-0.6, 0.6), alpha_t_ddot=rng.uniform(-0.5, 0.5))
    if kind == "slow":  # below M1: the speed guard can act
        s["v_p"] = rng.uniform(0.02, 0.095)
    elif kind == "steep":  # cos(gamma) < M2 = 0.15: the flight-path guard can act
        s["gamma"] = rng.choice([-1.0, 1.0]) * rng.uniform(1.43, 1.47)
    elif kind == "close":  # short range, fast: large commands, clamps
        s["r_xy"] = rng.uniform(0.5, 3.0)
        s["v_p"] = rng.uniform(8.0, 15.0)
    return s


def random_gains(rng, large=False):
    k_a = log_uniform(rng, 0.01, 2.0)
    g = dict(k_a=k_a, k_b=k_a * rng.uniform(1.1, 5.0), k_c=k_a * rng.uniform(1.1, 5.0))
    for k in ("k_1", "k_2", "k_3"):
        g[k] = log_uniform(rng, 0.01, 5.0) * (20.0 if large else 1.0)
    return g


def random_limits(rng, paper=False):
    """The paper's N, M1, M2 (always when paper=True, else half the time) or random ones; turn-around on or off."""
    if paper or rng.uniform() < 0.5:
        limits = dict(PAPER_LIMITS)
    else:
        limits = dict(v_p_dot_max=rng.uniform(2.0, 20.0), alpha_p_dot_max=rng.uniform(0.3, 3.0),
                      gamma_dot_max=rng.uniform(0.3, 3.0), v_p_min=rng.uniform(0.05, 0.5),
                      cos_gamma_min=rng.uniform(0.05, 0.3))
    limits["turn_around"] = int(rng.uniform() < 0.7)
    return limits


def angle_error_near_pi(state, surface, zeta_des, xi):
    """True when the wrapped angle error of S3 sits within 1e-9 of +-pi (rounding could pick either side)."""
    err = state["psi"] - xi if surface == "phase1" else state["psi"] - state["alpha_t"] - zeta_des
    return abs(abs(float(ref.wrap_angle(err))) - math.pi) < 1e-9


def ambiguous(u_raw, state, limits):
    """True when rounding could flip a guard, clamp or turn-around decision of Algorithm 1."""
    v_p, gamma = state["v_p"], state["gamma"]
    heading = state["alpha_p"] - state["psi"]
    if v_p <= limits["v_p_min"] and (abs(math.cos(heading)) < 1e-9 or abs(math.sin(heading)) < 1e-9):
        return True
    bounds = [limits["v_p_dot_max"], limits["alpha_p_dot_max"], limits["gamma_dot_max"]]
    if any(abs(abs(u_raw[i]) - bounds[i]) < 1e-7 * max(1.0, bounds[i]) for i in range(3)):
        return True
    if v_p < limits["v_p_min"] and abs(u_raw[0]) < 1e-7:
        return True
    if math.cos(gamma) < limits["cos_gamma_min"] and abs(u_raw[2]) < 1e-7:
        return True
    return abs(v_p - limits["v_p_min"]) < 1e-9 or abs(math.cos(gamma) - limits["cos_gamma_min"]) < 1e-9


def law_vectors(rng, count):
    header = (FIELDS + GAINS + ["theta_des", "zeta_des", "xi", "surface", "n", "m"] + LIMITS
              + ["r_xy_dot", "r_z_dot", "psi_dot", "theta", "r", "S1", "S2", "S3"]
              + [f"A{i}{j}" for i in range(3) for j in range(3)] + ["B0", "B1", "B2"]
              + ["u_raw0", "u_raw1", "u_raw2", "u0", "u1", "u2", "flags"])
    # About a quarter of the rows are drawn where Algorithm 1's guards and clamps act.
    kinds = ["envelope"] * (count - 3 * (count // 8)) + ["slow", "steep", "close"] * (count // 8)
    rows = []
    seen_flags = 0
    for kind in kinds:
        while True:
            state = random_state(rng, kind)
            gains = random_gains(rng, large=(kind == "close" or rng.uniform() < 0.1))
            surface_id = int(rng.integers(0, 3))
            surface = ref.SURFACES[surface_id]
            theta_des = rng.uniform(0.1, 1.4)
            zeta_des = rng.uniform(-math.pi, math.pi)
            xi = rng.uniform(-math.pi, math.pi)
            n, m = NM[int(rng.integers(0, len(NM)))]
            limits = random_limits(rng, paper=kind in ("slow", "steep"))
            out = ref.law(state, gains, surface, theta_des, zeta_des, xi, n, m, limits)
            a = np.asarray(out["A"])
            if 1.0 / np.linalg.cond(a, 1) < 1e-10:  # the core refuses below rcond 1e-12: stay well clear
                continue
            if angle_error_near_pi(state, surface, zeta_des, xi):
                continue
            if ambiguous(out["u_raw"], state, limits):
                continue
            break
        seen_flags |= int(out["flags"])
        rows.append([state[f] for f in FIELDS] + [gains[g] for g in GAINS]
                    + [theta_des, zeta_des, xi, surface_id, n, m] + [limits[k] for k in LIMITS]
                    + [out[k] for k in ("r_xy_dot", "r_z_dot", "psi_dot", "theta", "r")]
                    + list(out["sliding"]) + list(a.reshape(9)) + list(out["B"])
                    + list(out["u_raw"]) + list(out["u"]) + [int(out["flags"])])
    assert seen_flags == 31 | ref.TURN_AROUND, f"not every Algorithm 1 branch is covered (flags seen {seen_flags:#x})"
    return header, rows


def gain_vectors(rng, count):
    factors = ["c", "kb_over_ka", "kc_over_ka", "k1_margin", "k_min", "r_xy_floor"]
    header = FIELDS + ["surface", "theta_des", "zeta_des", "xi", "n", "m"] + factors + GAINS
    rows = []
    for i in range(count):
        state = random_state(rng)
        surface_id = int(rng.integers(0, 3))
        theta_des, zeta_des, xi = rng.uniform(0.1, 1.4), rng.uniform(-math.pi, math.pi), rng.uniform(-math.pi, math.pi)
        n, m = NM[int(rng.integers(0, len(NM)))]
        f = dict(c=rng.uniform(0.5, 3.0), kb_over_ka=rng.uniform(1.1, 5.0), kc_over_ka=rng.uniform(1.1, 5.0),
                 k1_margin=rng.uniform(0.5, 3.0), k_min=log_uniform(rng, 1e-3, 2.0),
                 r_xy_floor=0.0 if i % 5 == 0 else rng.uniform(0.0, 20.0))
        if angle_error_near_pi(state, ref.SURFACES[surface_id], zeta_des, xi):
            continue
        g = ref.select_gains(state, ref.SURFACES[surface_id], theta_des, zeta_des, xi, n, m, **f)
        rows.append([state[k] for k in FIELDS] + [surface_id, theta_des, zeta_des, xi, n, m]
                    + [f[k] for k in factors] + [float(g[k]) for k in GAINS])
    return header, rows


CONFIG_HEADER = (["seq", "two_phase", "multistage", "theta_des", "zeta_des", "xi", "r_switch", "n", "m"] + LIMITS
                 + GAINS + [g + "_p2" for g in GAINS]
                 + ["c", "kb_over_ka", "kc_over_ka", "k1_margin", "k_min", "stage_shrink_ratio", "stage_regrow_m",
                    "r_xy_floor", "final_kb_over_ka", "final_kc_over_ka"])


def random_config(rng, seq, two_phase, multistage):
    n, m = NM[int(rng.integers(0, len(NM)))]
    c = dict(seq=seq, two_phase=int(two_phase), multistage=int(multistage), theta_des=rng.uniform(0.4, 1.1),
             zeta_des=rng.uniform(-math.pi, math.pi), xi=rng.uniform(-0.5, 0.5), r_switch=rng.uniform(6.0, 10.0),
             n=n, m=m)
    c.update(random_limits(rng, paper=True))
    g1, g2 = random_gains(rng), random_gains(rng)
    c.update(g1)
    c.update({k + "_p2": v for k, v in g2.items()})
    c.update(c=rng.uniform(1.0, 2.0), kb_over_ka=rng.uniform(2.0, 4.0), kc_over_ka=rng.uniform(1.5, 3.0),
             k1_margin=rng.uniform(1.0, 1.5), k_min=0.01, stage_shrink_ratio=0.5, stage_regrow_m=5.0,
             r_xy_floor=3.0, final_kb_over_ka=rng.uniform(1.5, 4.0), final_kc_over_ka=rng.uniform(1.5, 4.0))
    return c


def engagement_states(rng):
    """r_xy shrinking geometrically 60 -> 0.5 m with two regrowth bumps; the other fields smooth and random."""
    q = (0.5 / 60.0) ** (1.0 / 50.0)
    bump_at = [rng.uniform(8.0, 25.0), rng.uniform(1.0, 2.5)]  # ranges below which r_xy jumps up once
    r_values, r = [], 60.0
    while r > 0.5:
        r_values.append(r)
        r *= q
        if bump_at and r < bump_at[0]:
            r += rng.uniform(9.0, 13.0)
            bump_at.pop(0)
    phase = rng.uniform(0.0, 2.0 * math.pi, size=11)
    psi0, alpha_t0 = rng.uniform(-math.pi, math.pi), rng.uniform(-math.pi, math.pi)
    states = []
    for k, r_xy in enumerate(r_values):
        w = 0.1 * k
        psi = psi0 + 0.4 * math.sin(w + phase[0])
        states.append(dict(
            r_xy=r_xy, r_z=-r_xy * (0.8 + 0.3 * math.sin(w + phase[1])) - 0.5, psi=float(ref.wrap_angle(psi)),
            v_p=4.0 + 2.0 * math.sin(w + phase[2]),
            alpha_p=float(ref.wrap_angle(psi + 0.6 * math.sin(w + phase[3]))),
            gamma=-0.3 + 0.25 * math.sin(w + phase[4]), v_t=2.0 + 1.5 * math.sin(w + phase[5]),
            alpha_t=float(ref.wrap_angle(alpha_t0 + 0.5 * math.sin(w + phase[6]))),
            v_t_dot=0.5 * math.sin(w + phase[7]), alpha_t_dot=0.2 * math.sin(w + phase[8]),
            alpha_t_ddot=0.1 * math.sin(w + phase[9])))
    return states


def guidance_sequences(rng, per_combo):
    seq_header = (["seq", "step"] + FIELDS + ["phase", "stage"] + GAINS
                  + ["u_raw0", "u_raw1", "u_raw2", "u0", "u1", "u2", "flags"])
    configs, rows = [], []
    events = dict(phase_switch=0, stage_switch=0, regrow=0)
    seq = 0
    for two_phase in (False, True):
        for multistage in (False, True):
            for _ in range(per_combo):
                c = random_config(rng, seq, two_phase, multistage)
                configs.append(c)
                kw = dict(two_phase=two_phase, multistage=multistage, theta_des=c["theta_des"],
                          zeta_des=c["zeta_des"], xi=c["xi"], r_switch=c["r_switch"], n=c["n"], m=c["m"],
                          limits={k: c[k] for k in LIMITS})
                if multistage:
                    kw.update({k: c[k] for k in ("c", "kb_over_ka", "kc_over_ka", "k1_margin", "k_min",
                                                 "stage_shrink_ratio", "stage_regrow_m", "r_xy_floor",
                                                 "final_kb_over_ka", "final_kc_over_ka")})
                else:
                    kw.update(gains={k: c[k] for k in GAINS}, gains_phase2={k: c[k + "_p2"] for k in GAINS})
                guidance = ref.ReferenceGuidance(**kw)
                prev_r = None
                for step, state in enumerate(engagement_states(rng)):
                    out = guidance.step(state)
                    flags = (out["flags"] | (FLAG_PHASE_SWITCHED if out["phase_switched"] else 0)
                             | (FLAG_STAGE_SWITCHED if out["stage_switched"] else 0))
                    events["phase_switch"] += out["phase_switched"]
                    events["stage_switch"] += out["stage_switched"]
                    events["regrow"] += bool(out["stage_switched"] and prev_r is not None and state["r_xy"] > prev_r)
                    prev_r = state["r_xy"]
                    rows.append([seq, step] + [state[k] for k in FIELDS] + [out["phase"], out["stage"]]
                                + [out["gains"][k] for k in GAINS] + list(out["u_raw"]) + list(out["u"]) + [flags])
                seq += 1
    assert all(events.values()), f"sequences miss an event: {events}"
    print(f"guidance events: {events}")
    return CONFIG_HEADER, [[c[k] for k in CONFIG_HEADER] for c in configs], seq_header, rows


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--seed", type=int, default=20240611)
    parser.add_argument("--count", type=int, default=500, help="rows of gain_vectors.csv")
    parser.add_argument("--law-count", type=int, default=280, help="rows of law_vectors.csv")
    parser.add_argument("--sequences", type=int, default=2, help="sequences per (scheme, tuning) combination")
    parser.add_argument("--out", type=pathlib.Path, default=HERE / "data")
    args = parser.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    rng = np.random.default_rng(args.seed)
    write_csv(args.out / "law_vectors.csv", *law_vectors(rng, args.law_count))
    write_csv(args.out / "gain_vectors.csv", *gain_vectors(rng, args.count))
    config_header, configs, seq_header, seq_rows = guidance_sequences(rng, args.sequences)
    write_csv(args.out / "guidance_configs.csv", config_header, configs)
    write_csv(args.out / "guidance_sequences.csv", seq_header, seq_rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
