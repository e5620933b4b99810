"""`landguide demo` (the README's main job) and `landguide fly` as a user runs them, Ctrl-C included, and one
real-time flight at speedup 1 asserting the loop's rate and jitter."""

from __future__ import annotations

import json
import math
import pathlib
import signal
import subprocess
import sys
import time

from landguide import scenarios
from landguide.bridge.fly import Bridge, FlyOptions

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "benchmarks"))
from stall_monitor import overlapping  # noqa: E402

CLI = [sys.executable, "-m", "landguide.cli"]


def test_demo_lands_and_writes_the_record(tmp_path) -> None:  # type: ignore[no-untyped-def]
    out = subprocess.run([*CLI, "demo", "--speedup", "3", "--record", str(tmp_path / "demo"), "--quiet"],
                         capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stdout + out.stderr
    assert out.stdout.startswith("landed: touchdown")
    s = json.loads((tmp_path / "demo" / "summary.json").read_text())
    assert s["landed"] and s["target_source"] == "mavlink sysid 17"
    for name in ("session.tlog", "cycles.csv", "figures/trajectory.png"):
        assert (tmp_path / "demo" / name).is_file(), name


def test_fly_needs_takeoff_or_engage_and_names_bad_flags() -> None:
    for args, text in ((["--connect", "tcp:127.0.0.1:1"], "--takeoff ALT_M or --engage"),
                       (["--connect", "tcp:127.0.0.1:1", "--takeoff", "5", "--target", "mqtt:x"], "--target"),
                       (["--connect", "tcp:127.0.0.1:1", "--takeoff", "5", "--signing-key", "zz"], "--signing-key"),
                       (["--connect", "tcp:127.0.0.1:1", "--takeoff", "500"], "takeoff_alt_m")):
        out = subprocess.run([*CLI, "fly", *args], capture_output=True, text=True, timeout=60)
        assert out.returncode == 2 and text in out.stderr, (args, out.stderr)


def test_ctrl_c_brakes_and_hands_back(firmware_sim, tmp_path) -> None:  # type: ignore[no-untyped-def]
    sim = firmware_sim("--target", "paper-sitl-straight", "--target-offset-m", "20,0")
    fly = subprocess.Popen([*CLI, "fly", "--connect", sim.url, "--takeoff", "20", "--speedup", "3",
                            "--scenario", "paper-sitl-straight", "--record", str(tmp_path / "f"), "--quiet",
                            "--no-figures"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and sim.state()["t_s"] < 25.0:  # take-off done, guidance flying
            time.sleep(0.1)
        assert sim.state()["mode_name"] == "GUIDED"
        fly.send_signal(signal.SIGINT)
        output, _ = fly.communicate(timeout=30)
    finally:
        if fly.poll() is None:
            fly.kill()
            fly.wait()
    assert fly.returncode == 1, output
    s = json.loads((tmp_path / "f" / "summary.json").read_text())
    assert "interrupted" in s["reason"] and s["events"][-1]["kind"] == "hand_back"
    time.sleep(0.5)
    state = sim.state()
    assert state["mode_name"] == "LOITER" and state["armed"] and -state["pos_ned"][2] > 3.0


def test_real_time_loop_rate_and_jitter(firmware_sim, tmp_path) -> None:  # type: ignore[no-untyped-def]
    """Speedup 1: the loop holds 60 Hz with a p99 period error under 2 ms, and no cycle is late by a whole period
    unless the machine itself stalled then. A bare sleep loop runs beside the flight in its own process
    (benchmarks/stall_monitor.py); a missed cycle of the bridge's must fall inside one of its stalls (this machine
    stalls every process at once now and then: 4 missed cycles in 5 minutes for the bare loop alone)."""
    stalls_file = tmp_path / "stalls.json"
    monitor = subprocess.Popen([sys.executable, str(ROOT / "benchmarks" / "stall_monitor.py"), "--seconds", "120",
                                "--out", str(stalls_file)], stdout=subprocess.PIPE, text=True)
    try:
        assert monitor.stdout is not None and monitor.stdout.readline().startswith("stall_monitor: running")
        sim = firmware_sim("--target", "paper-sitl-stationary", "--target-offset-m", "20,0", speedup=1.0)
        config = scenarios.builtin("paper-sitl-stationary").config.guidance
        o = FlyOptions(connect=sim.url, takeoff_alt_m=8.0, config=config, record_dir=str(tmp_path / "record"),
                       figures=False, timeout_s=20.0)
        bridge = Bridge(o)
        try:
            result = bridge.fly()
        finally:
            bridge.close()
    finally:
        monitor.send_signal(signal.SIGTERM)
        monitor.wait(timeout=10)
        assert monitor.stdout is not None
        monitor.stdout.close()
    machine_stalls = [tuple(s) for s in json.loads(stalls_file.read_text())["stalls"]]
    t = result.summary["loop_timing"]
    assert t["cycles"] > 900, result.reason
    assert math.isclose(t["period_p50_ms"], 1000 / 60, abs_tol=0.5)
    assert t["period_error_p99_ms"] < 2.0
    own_misses = [m for m in bridge.record.timing.missed if not overlapping(m, machine_stalls)]
    assert not own_misses, (own_misses, machine_stalls)
    assert t["missed_cycles"] <= 3, t["missed_at"]  # a machine that stalls more than this is no test of the loop
    assert t["cpu_share_of_one_core"] < 0.25
