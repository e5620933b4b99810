"""Benchmarks of the engagement simulator and the Monte-Carlo campaigns (issue: simulator).

Measures, in one run: simulated seconds per wall second for one engagement (recorded and not), the wall time of
1,000 two-phase engagements of the paper's kind (250 of each of paper-2phase-{stationary,straight,circle,sinusoid}
drawn in the default envelope) on all cores, and a 1,000-run campaign around each software-in-the-loop case with its
success rate and touchdown figures. Prints Markdown; writes JSON with --json. Never asserts a time.

    python benchmarks/bench_sim.py --json benchmarks/results/sim.json
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import subprocess
import sys
import time

import landguide as lg
from landguide import montecarlo, scenarios, sim


def one_engagement(name: str, record: bool, repeats: int = 7) -> dict:
    walls = []
    for _ in range(repeats):
        scenario = scenarios.builtin(name)
        start = time.perf_counter()
        run = sim.simulate(scenario, record=record)
        walls.append(time.perf_counter() - start)
    wall = statistics.median(walls)
    return {"scenario": name, "record": record, "simulated_s": run.summary.time_s, "steps": run.summary.steps,
            "wall_s": wall, "sim_s_per_wall_s": run.summary.time_s / wall, "us_per_step": 1e6 * wall / run.summary.steps}


def thousand_two_phase(jobs: int | None, each: int = 250, repeats: int = 3) -> dict:
    walls, landed = [], 0
    names = [f"paper-2phase-{k}" for k in ("stationary", "straight", "circle", "sinusoid")]
    for _ in range(repeats):
        start = time.perf_counter()
        landed = 0
        for i, name in enumerate(names):
            campaign = montecarlo.run_campaign(scenarios.builtin(name), runs=each, seed=100 + i, jobs=jobs,
                                               progress=False)
            landed += int(campaign.landed.sum())
        walls.append(time.perf_counter() - start)
    return {"runs": each * len(names), "wall_s_median": statistics.median(walls), "wall_s_all": walls, "landed": landed,
            "jobs": jobs or os.cpu_count()}


def sitl_campaigns(runs: int) -> list[dict]:
    out = []
    for kind in ("stationary", "straight", "circle", "sinusoid"):
        name = f"paper-sitl-{kind}"
        start = time.perf_counter()
        campaign = montecarlo.run_campaign(scenarios.builtin(name), runs=runs, seed=1, progress=False)
        wall = time.perf_counter() - start
        report = campaign.report()
        td = report["touchdown"]
        out.append({"scenario": name, "runs": runs, "wall_s": wall, "success_rate": report["success_rate"],
                    "touchdown_rate": report["touchdown_rate"], "reasons": report["reasons"],
                    "relative_speed_p50": td["relative_speed_mps"]["p50"],
                    "relative_speed_p95": td["relative_speed_mps"]["p95"],
                    "zeta_error_deg_p95": td["zeta_error_rad"]["p95"] * 57.29577951308232,
                    "theta_error_deg_p95": td["theta_error_rad"]["p95"] * 57.29577951308232,
                    "v_p_max_p95": report["peaks"]["v_p_max_mps"]["p95"]})
    return out


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", help="write the figures here")
    parser.add_argument("--jobs", type=int, default=None, help="threads (default: all cores)")
    parser.add_argument("--campaign-runs", type=int, default=1000)
    parser.add_argument("--smoke", action="store_true",
                        help="a check that it runs, for CI: 10 runs a campaign, one repeat; exit 1 if under 80 %% of "
                             "the two-phase engagements or 90 %% of a SITL case's land")
    args = parser.parse_args()
    each, repeats = (10, 1) if args.smoke else (250, 3)
    if args.smoke:
        args.campaign_runs = 10
    results = {
        "date": time.strftime("%Y-%m-%d %H:%M:%S %Z"),
        "machine": {"nproc": os.cpu_count(), "python": platform.python_version(), "landguide": lg.__version__,
                    "cpu": subprocess.run(["sh", "-c", "lscpu | sed -n 's/^Model name: *//p'"], capture_output=True,
                                          text=True).stdout.strip()},
        "one_engagement": [one_engagement("paper-2phase-circle", False, repeats),
                           one_engagement("paper-2phase-circle", True, repeats),
                           one_engagement("paper-sitl-circle", False, repeats)],
        "thousand_two_phase": thousand_two_phase(args.jobs, each, repeats),
        "sitl_campaigns": sitl_campaigns(args.campaign_runs),
    }
    print("| measurement | figure |\n|---|---|")
    for e in results["one_engagement"]:
        print(f"| one engagement, {e['scenario']}{' (recorded)' if e['record'] else ''} | "
              f"{e['sim_s_per_wall_s']:,.0f} simulated s per wall s ({e['steps']} steps, {e['us_per_step']:.2f} us "
              f"per step) |")
    k = results["thousand_two_phase"]
    print(f"| {k['runs']:,} two-phase engagements (paper's Table 2 kind, default envelope), {k['jobs']} threads | "
          f"{k['wall_s_median']:.2f} s wall (median of 3; {k['landed']} landed) |")
    print("\n| campaign (seed 1) | runs | success | touchdown | rel. speed p50 / p95 (m/s) | azimuth / elevation "
          "error p95 (deg) | peak speed p95 (m/s) | wall (s) |\n|---|---|---|---|---|---|---|---|")
    for c in results["sitl_campaigns"]:
        print(f"| {c['scenario']} | {c['runs']} | {100 * c['success_rate']:.1f} % | {100 * c['touchdown_rate']:.1f} % "
              f"| {c['relative_speed_p50']:.3f} / {c['relative_speed_p95']:.3f} | {c['zeta_error_deg_p95']:.2f} / "
              f"{c['theta_error_deg_p95']:.2f} | {c['v_p_max_p95']:.2f} | {c['wall_s']:.1f} |")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(results, f, indent=2)
    if args.smoke:  # it ran; and what it ran still lands (the full run: 919 of 1,000, every SITL case 100 %)
        failed = [c["scenario"] for c in results["sitl_campaigns"] if c["success_rate"] < 0.9]
        if k["landed"] < 0.8 * k["runs"] or failed:
            print(f"bench_sim --smoke: {k['landed']} of {k['runs']} two-phase engagements landed; campaigns under "
                  f"90 %: {failed}", file=sys.stderr)
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
