"""Benchmarks of the engagement simulator and the Monte-Carlo campaigns (issue: simulator).

Measures, in one run: simulated seconds per wall second for one engagement (recorded and not), the wall time of
1,000 two-phase engagements of the paper's kind (250 of each of paper-2phase-{stationary,straight,circle,sinusoid}
drawn in the default envelope) on all cores, and a 1,000-run campaign around each software-in-the-loop case with its
success rate and touchdown figures; and the whole landing (issue: the landing in the core): one landing of the
autopilot model (LandingSim, C++), a 10,000-run campaign of landing-circle (paper-sitl-circle's envelope, the
controller against the autopilot model, fixes with noise and latency) on all cores, and the LandingController's step
called from Python on a recorded landing's inputs. Prints Markdown; writes JSON with --json. Never asserts a time.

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


def one_landing(name: str, repeats: int = 7) -> dict:
    walls = []
    for _ in range(repeats):
        scenario = scenarios.builtin(name)
        start = time.perf_counter()
        run = sim.simulate_landing(scenario, record=False)
        walls.append(time.perf_counter() - start)
    wall = statistics.median(walls)
    r = run.result
    return {"scenario": name, "landed": bool(r.landed), "simulated_s": r.time_s, "steps": r.control_steps,
            "wall_ms": 1e3 * wall, "us_per_control_step": 1e6 * wall / max(r.control_steps, 1)}


def landing_campaign(name: str, runs: int, jobs: int | None) -> dict:
    """A campaign of whole landings (the issue's success: relative speed < 0.3 m/s, angles within 5 deg, within
    0.5 m of the deck's centre)."""
    start = time.perf_counter()
    campaign = montecarlo.run_campaign(scenarios.builtin(name), runs=runs, seed=1, progress=False, jobs=jobs,
                                       max_speed_mps=0.3, max_offset_m=0.5)
    wall = time.perf_counter() - start
    report = campaign.report()
    td = report["touchdown"]
    return {"scenario": name, "runs": runs, "jobs": jobs or os.cpu_count(), "wall_s": wall, "runs_per_s": runs / wall,
            "success_rate": report["success_rate"], "touchdown_rate": report["touchdown_rate"],
            "reasons": report["reasons"],
            "relative_speed_p95": td["relative_speed_mps"]["p95"] if td["relative_speed_mps"] else None,
            "zeta_error_deg_p95": td["zeta_error_rad"]["p95"] * 57.29577951308232 if td["zeta_error_rad"] else None}


def controller_step_python(repeats: int = 5) -> dict:
    """LandingController.step called from Python (with the cycle's add_fix), per call, on the inputs of one landing
    (a 3 m/s straight deck, 5 Hz fixes, a follower lagging its velocity setpoint 0.4 s) recorded first."""
    import numpy as np

    dt, inputs = 1.0 / 60.0, []
    lc = lg.LandingController()
    pos, vel = np.array([0.0, 0.0, -15.0]), np.zeros(3)
    lc.add_fix(0.0, 20.0, 0.0, (3.0, 0.0), 0.0)
    engage = lg.UavMeasurement(t_s=0.0, pos_ned=pos, vel_ned=vel)
    lc.engage(engage)
    for k in range(1, 60 * 200):
        t = k * dt
        fix = (t, 20.0 + 3.0 * t, 0.0, (3.0, 0.0), 0.0) if k % 12 == 0 else None
        if fix:
            lc.add_fix(*fix)
        m = lg.UavMeasurement(t_s=t, pos_ned=pos.copy(), vel_ned=vel.copy())
        inputs.append((fix, m))
        out = lc.step(m)
        if out.state in (lg.LandingState.Done, lg.LandingState.Aborted):
            break
        brake = out.kind == lg.SetpointKind.Brake
        vel_sp = 0.5 * (out.pos_ned - pos) if brake else out.vel_ned
        acc = (np.zeros(3) if brake else out.acc_ned) + (vel_sp - vel) / 0.4
        pos, vel = pos + vel * dt + 0.5 * acc * dt * dt, vel + acc * dt
    per_call = []
    for _ in range(repeats):
        lc = lg.LandingController()
        lc.add_fix(0.0, 20.0, 0.0, (3.0, 0.0), 0.0)
        lc.engage(engage)
        start = time.perf_counter()
        for fix, m in inputs:
            if fix:
                lc.add_fix(*fix)
            lc.step(m)
        per_call.append((time.perf_counter() - start) / len(inputs))
    return {"steps": len(inputs), "final_state": lc.state.name, "us_per_call_median": 1e6 * statistics.median(per_call)}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", help="write the figures here")
    parser.add_argument("--jobs", type=int, default=None, help="threads (default: all cores)")
    parser.add_argument("--campaign-runs", type=int, default=1000)
    parser.add_argument("--landing-runs", type=int, default=10000, help="the whole landing's campaign (default 10,000)")
    parser.add_argument("--smoke", action="store_true",
                        help="a check that it runs, for CI: 10 runs a campaign, one repeat; exit 1 if under 80 %% of "
                             "the two-phase engagements or 90 %% of a SITL case's land")
    args = parser.parse_args()
    each, repeats = (10, 1) if args.smoke else (250, 3)
    if args.smoke:
        args.campaign_runs = 10
        args.landing_runs = 20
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
        "one_landing": one_landing("landing-circle", repeats),
        "landing_campaign": landing_campaign("landing-circle", args.landing_runs, args.jobs),
        "controller_step_python": controller_step_python(1 if args.smoke else 5),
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
    o, c, p = results["one_landing"], results["landing_campaign"], results["controller_step_python"]
    print(f"\n| the whole landing (autopilot model) | figure |\n|---|---|\n"
          f"| one landing, {o['scenario']} ({o['simulated_s']:.1f} s simulated, {o['steps']} control steps) | "
          f"{o['wall_ms']:.1f} ms wall ({o['us_per_control_step']:.2f} us per control step, autopilot at 100 Hz "
          f"included) |\n"
          f"| {c['runs']:,} runs of {c['scenario']}, {c['jobs']} threads | {c['wall_s']:.1f} s wall "
          f"({c['runs_per_s']:.0f} runs/s); success {100 * c['success_rate']:.1f} %, touchdown "
          f"{100 * c['touchdown_rate']:.1f} % |\n"
          f"| LandingController.step from Python ({p['steps']} steps of a landing, with add_fix) | "
          f"{p['us_per_call_median']:.2f} us per call (median of 5 replays) |")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(results, f, indent=2)
    if args.smoke:  # it ran; and what it ran still lands (the full run: 919 of 1,000, every SITL case 100 %)
        failed = [c["scenario"] for c in results["sitl_campaigns"] if c["success_rate"] < 0.9]
        if results["landing_campaign"]["touchdown_rate"] < 0.8:
            failed.append("landing-circle (autopilot model)")
        if k["landed"] < 0.8 * k["runs"] or failed:
            print(f"bench_sim --smoke: {k['landed']} of {k['runs']} two-phase engagements landed; campaigns under "
                  f"90 %: {failed}", file=sys.stderr)
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
