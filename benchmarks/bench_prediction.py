"""How far ahead the core's TargetEstimator predicts a deck that weaves, reverses its turn, speeds up and brakes
(issue 25's table: today's EKF, the column a deck model that predicts a weave is to beat).

Each deck is a motion of the core (lg.TargetMotion, as a scenario's [target] table) flown for 60 s; its position
fixes (with velocity and heading, as a ship's or a rover's GLOBAL_POSITION_INT gives them) come at 5 Hz, 0.1 s late,
with white noise on each. After each fix the estimator predicts the deck `horizon` seconds past its reception, and
the prediction is held against the truth then: the position error's RMS and p95 over the run, past a 10 s start.

    python benchmarks/bench_prediction.py --json benchmarks/results/prediction.json
"""

from __future__ import annotations

import argparse
import json
import math
import platform
import time

import numpy as np

import landguide as lg
from landguide import scenarios

HORIZONS_S = (0.5, 1.0, 2.0, 4.0)
FIX_RATE_HZ, FIX_LATENCY_S, DURATION_S, SETTLE_S, DT_S = 5.0, 0.1, 60.0, 10.0, 0.01
# The estimator's two tunings in the tree: the core's defaults (the bridge's, for the SITL rover's sharp turns) and
# the landing scenarios' (a steady deck).
TUNINGS = {"core defaults (0.5, 1.0)": {}, "landing scenarios' (0.02, 0.01)": {"accel_noise": 0.02,
                                                                                "turn_snap_noise": 0.01}}
NOISE_M = {"1 cm (the scenarios')": 0.01, "0.2 m (a GNSS receiver's)": 0.2}


def decks() -> dict[str, lg.TargetMotion]:
    """The decks of issue 25, as scenario [target] tables."""
    sinusoid = scenarios.builtin("landing-sinusoid").config.target  # the paper's Table 3: (pi/6) sin(pi t / 4), 3 m/s
    tables = {
        "reversing S-curve (5 m/s, +-0.3 rad/s for 10 s each)": {
            "kind": "schedule", "speed_mps": 5.0,
            "segments": [{"duration_s": 10.0, "turn_rate_rads": s * 0.3} for s in (1, -1, 1, -1, 1, -1)]},
        "sinusoidal turn +-0.3 rad/s, 20 s period (the SITL rover's)": {
            "kind": "sinusoidal-turn", "speed_mps": 3.0, "amplitude_rads": 0.3, "omega_rads": 2 * math.pi / 20},
        "truck from rest at 2 m/s^2 to 10 m/s": {
            "kind": "schedule", "speed_mps": 0.0, "speed_max_mps": 10.0,
            "segments": [{"duration_s": 5.0}, {"duration_s": 5.0, "accel_mps2": 2.0}]},
        "truck braking from 10 m/s to a stop at 2.5 m/s^2": {
            "kind": "schedule", "speed_mps": 10.0,
            "segments": [{"duration_s": 20.0}, {"duration_s": 4.0, "accel_mps2": -2.5}]},
    }
    out = {"the paper's sinusoid (3 m/s, (pi/6) sin(pi t / 4))": sinusoid}
    for name, table in tables.items():
        out[name] = scenarios.from_dict({"target": table}).config.target
    return out


def truth(motion: lg.TargetMotion) -> np.ndarray:
    """(t, north, east, speed, heading) every DT_S over DURATION_S + the longest horizon."""
    state = lg.target_initial(motion)
    rows = []
    steps = int(round((DURATION_S + max(HORIZONS_S) + 1.0) / DT_S))
    for k in range(steps + 1):
        t = k * DT_S
        rows.append((t, state.north_m, state.east_m, state.speed_mps, state.heading_rad))
        state = lg.advance_target(motion, state, t, DT_S)
    return np.array(rows)


def prediction_errors(track: np.ndarray, tuning: dict, noise_m: float, seed: int) -> dict[float, np.ndarray]:
    rng = np.random.default_rng(seed)
    estimator = lg.TargetEstimator(lg.TargetEstimatorConfig(pos_sigma_m=max(noise_m, 0.01),
                                                            vel_sigma_mps=max(noise_m, 0.01), **tuning))
    every = int(round(1.0 / FIX_RATE_HZ / DT_S))
    errors: dict[float, list[float]] = {h: [] for h in HORIZONS_S}
    for k in range(0, int(round(DURATION_S / DT_S)) + 1, every):
        t, n, e, v, heading = track[k]
        noisy = rng.normal(0.0, noise_m, 4)
        speed_noise = noisy[2:]
        estimator.update(t + FIX_LATENCY_S, n + noisy[0], e + noisy[1],
                         (v * math.cos(heading) + speed_noise[0], v * math.sin(heading) + speed_noise[1]),
                         heading + rng.normal(0.0, 0.02), FIX_LATENCY_S)
        if t < SETTLE_S:
            continue
        for h in HORIZONS_S:
            at = t + FIX_LATENCY_S + h
            est = estimator.at(at)
            j = int(round(at / DT_S))
            errors[h].append(math.hypot(est.north_m - track[j, 1], est.east_m - track[j, 2]))
    return {h: np.array(v) for h, v in errors.items()}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", help="write the figures here")
    parser.add_argument("--seeds", type=int, default=5, help="noise draws per case (pooled)")
    args = parser.parse_args()
    start = time.perf_counter()
    rows = []
    for deck_name, motion in decks().items():
        track = truth(motion)
        for tuning_name, tuning in TUNINGS.items():
            for noise_name, noise in NOISE_M.items():
                pooled = {h: np.concatenate([prediction_errors(track, tuning, noise, seed)[h]
                                             for seed in range(args.seeds)]) for h in HORIZONS_S}
                rows.append({"deck": deck_name, "tuning": tuning_name, "noise": noise_name,
                             **{f"rms_{h:g}s_m": float(np.sqrt(np.mean(pooled[h] ** 2))) for h in HORIZONS_S},
                             **{f"p95_{h:g}s_m": float(np.percentile(pooled[h], 95)) for h in HORIZONS_S}})
    print(f"| deck | estimator tuning | fix noise | " + " | ".join(f"{h:g} s RMS / p95 (m)" for h in HORIZONS_S)
          + " |")
    print("|---|---|---|" + "---|" * len(HORIZONS_S))
    for r in rows:
        cells = " | ".join(f"{r[f'rms_{h:g}s_m']:.2f} / {r[f'p95_{h:g}s_m']:.2f}" for h in HORIZONS_S)
        print(f"| {r['deck']} | {r['tuning']} | {r['noise']} | {cells} |")
    wall = time.perf_counter() - start
    print(f"\n{len(rows)} cases, {args.seeds} noise draws each, in {wall:.1f} s")
    if args.json:
        with open(args.json, "w", encoding="utf-8") as f:
            json.dump({"date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()), "machine": platform.processor()
                       or platform.machine(), "horizons_s": HORIZONS_S, "fix_rate_hz": FIX_RATE_HZ,
                       "fix_latency_s": FIX_LATENCY_S, "rows": rows}, f, indent=1)


if __name__ == "__main__":
    main()
