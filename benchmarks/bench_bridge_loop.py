"""The bridge's loop in real time (speedup 1) for a long run: period p50/p99/max, missed cycles, telemetry-to-setpoint
latency and CPU share of one core, from the flight record's loop_timing.

firmware_sim runs beside it (its own process, as an autopilot would be) with a stationary ground vehicle far away, so
the guidance runs its whole pipeline (telemetry in, estimator, law, integrator, setpoint out) for the full duration;
the flight ends on its time limit. benchmarks/stall_monitor.py runs beside both, a bare sleep loop at the same rate:
the machine's own stalls, so that each missed cycle of the bridge's is told apart as the machine's or the loop's.

    python benchmarks/bench_bridge_loop.py --minutes 10 --out benchmarks/results/bridge_loop.json
    python benchmarks/bench_bridge_loop.py --minutes 2 --load 2 --realtime-priority 10   # under contention, FIFO
"""

from __future__ import annotations

import argparse
import json
import os
import pathlib
import platform
import signal
import subprocess
import sys
import tempfile
import time

import landguide as lg
from landguide import scenarios
from landguide.bridge.fly import Bridge
from landguide.bridge.options import FlyOptions
from landguide.cli import stop_process

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))
from stall_monitor import overlapping  # noqa: E402


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--minutes", type=float, default=10.0)
    p.add_argument("--rate", type=float, default=60.0)
    p.add_argument("--realtime-priority", type=int, default=0, help="FlyOptions.realtime_priority (0: normal)")
    p.add_argument("--load", type=int, default=0, help="busy processes run beside the bridge (contention)")
    p.add_argument("--out", default=None, help="write the figures as JSON here")
    a = p.parse_args()
    handle, stalls_file = tempfile.mkstemp(suffix=".json")
    os.close(handle)
    monitor = subprocess.Popen([sys.executable, str(ROOT / "benchmarks" / "stall_monitor.py"), "--rate", str(a.rate),
                                "--seconds", str(a.minutes * 60.0 + 120.0), "--out", stalls_file])
    sim = subprocess.Popen([sys.executable, "-m", "firmware_sim", "--tcp", "127.0.0.1:0", "--ekf-delay-s", "2",
                            "--target", "paper-sitl-stationary", "--target-offset-m", "4000,0"],
                           cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    load = [subprocess.Popen([sys.executable, "-c", "while True: pass"]) for _ in range(a.load)]
    try:
        assert sim.stdout is not None
        url = sim.stdout.readline().strip().split(": ", 1)[1]
        with tempfile.TemporaryDirectory() as record:
            config = scenarios.builtin("paper-sitl-stationary").config.guidance
            config.theta_des = 0.005  # level with the far vehicle: the UAV stays low for the whole run
            o = FlyOptions(connect=url, takeoff=20.0, rate_hz=a.rate, timeout_s=a.minutes * 60.0,
                           fence_radius_m=10_000.0, landing=lg.LandingConfig(guidance=config), record=record,
                           figures=False,
                           realtime_priority=a.realtime_priority)
            bridge = Bridge(o)
            try:
                result = bridge.fly()
            finally:
                bridge.close()
    finally:
        for busy in load:
            busy.kill()
            busy.wait()
        stop_process(sim)
        if sim.stdout is not None:
            sim.stdout.close()
        monitor.send_signal(signal.SIGTERM)
        monitor.wait()
    machine = json.loads(pathlib.Path(stalls_file).read_text())
    pathlib.Path(stalls_file).unlink()
    stalls = [tuple(s) for s in machine["stalls"]]
    missed = bridge.record.timing.missed
    timing = result.summary["loop_timing"]
    out = {"date": time.strftime("%Y-%m-%d"), "machine": f"{platform.machine()} {platform.processor()} "
           f"{platform.system()} {platform.release()}, python {platform.python_version()}",
           "minutes": a.minutes, "rate_hz": a.rate, "load_processes": a.load, "reason": result.reason, **timing,
           "machine_floor": {"cycles": machine["cycles"],
                             "missed_cycles": sum(late > 1.0 / a.rate for _, late in stalls),
                             "late_max_ms": 1e3 * max((late for _, late in stalls), default=0.0)},
           "missed_cycles_in_machine_stalls": sum(overlapping(m, stalls) for m in missed),
           "missed_cycles_of_the_loop": sum(not overlapping(m, stalls) for m in missed)}
    print(json.dumps(out, indent=2))
    if a.out:
        pathlib.Path(a.out).parent.mkdir(parents=True, exist_ok=True)
        pathlib.Path(a.out).write_text(json.dumps(out, indent=2) + "\n")
    if not result.reason.startswith("time limit"):  # the loop must have run the whole time (it measures that)
        print(f"bench_bridge_loop: the flight ended before its time limit: {result.reason}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
