"""`landguide demo` (the README's main job) and `landguide fly` as a user runs them, Ctrl-C included, and one
real-time flight at speedup 1 asserting the loop's rate and jitter."""

from __future__ import annotations

import json
import math
import os
import pathlib
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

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
    """Speedup 1, under SCHED_FIFO where allowed (FlyOptions.realtime_priority, as a companion computer would run
    it): the loop holds 60 Hz and its own jitter is small, no cycle late by a whole period and a p99 period error
    under 2 ms, leaving out what the machine itself did. A bare sleep loop runs beside the flight in its own process
    (benchmarks/stall_monitor.py) and records every wake-up of its own more than 1 ms late; a period of the bridge's
    that overlaps one of those is the machine's, not the loop's (this machine stalls every process at once now and
    then: 4 missed cycles in 5 minutes for the bare loop alone; a CI run under the normal scheduler saw a 2.5 ms p99
    over all periods)."""
    priority = 10 if os.geteuid() == 0 else 0
    stalls_file = tmp_path / "stalls.json"
    monitor = subprocess.Popen([sys.executable, str(ROOT / "benchmarks" / "stall_monitor.py"), "--seconds", "120",
                                "--threshold-ms", "1", "--out", str(stalls_file)], stdout=subprocess.PIPE, text=True)
    try:
        assert monitor.stdout is not None and monitor.stdout.readline().startswith("stall_monitor: running")
        sim = firmware_sim("--target", "paper-sitl-stationary", "--target-offset-m", "20,0", speedup=1.0)
        config = scenarios.builtin("paper-sitl-stationary").config.guidance
        o = FlyOptions(connect=sim.url, takeoff_alt_m=8.0, config=config, record_dir=str(tmp_path / "record"),
                       figures=False, timeout_s=20.0, realtime_priority=priority)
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
    assert os.sched_getscheduler(0) == os.SCHED_OTHER  # the flight's end restored the normal scheduler
    machine_stalls = [tuple(s) for s in json.loads(stalls_file.read_text())["stalls"]]
    t = result.summary["loop_timing"]
    assert t["scheduler"] == (f"SCHED_FIFO {priority}" if priority else "normal")
    assert t["cycles"] > 900, result.reason
    assert math.isclose(t["period_p50_ms"], 1000 / 60, abs_tol=0.5)
    timing = bridge.record.timing
    own_periods = [p for p, a, b in zip(timing.periods_s, timing.starts_s, timing.starts_s[1:])
                   if not overlapping((a, b - a), machine_stalls)]
    assert len(own_periods) > 0.8 * len(timing.periods_s), len(machine_stalls)  # else no test of the loop
    own_error_p99_ms = 1e3 * float(np.percentile(np.abs(np.asarray(own_periods) - timing.nominal_period_s), 99))
    assert own_error_p99_ms < 2.0, (own_error_p99_ms, t["period_error_p99_ms"], len(machine_stalls))
    own_misses = [m for m in timing.missed if not overlapping(m, machine_stalls)]
    assert not own_misses, (own_misses, machine_stalls)
    assert t["missed_cycles"] <= 3, t["missed_at"]  # a machine that stalls more than this is no test of the loop
    assert t["cpu_share_of_one_core"] < 0.25


def test_realtime_priority_out_of_range_or_refused_is_named(firmware_sim, tmp_path, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    for bad in (-1, 100, 1.5, "10"):
        with pytest.raises(ValueError, match="realtime_priority"):
            FlyOptions(realtime_priority=bad).check()  # type: ignore[arg-type]

    def refuse(*_: object) -> None:  # what Linux answers a process without CAP_SYS_NICE
        raise PermissionError(1, "Operation not permitted")

    monkeypatch.setattr(os, "sched_setscheduler", refuse)
    sim = firmware_sim("--target", "paper-sitl-stationary", "--target-offset-m", "20,0")
    bridge = Bridge(FlyOptions(connect=sim.url, takeoff_alt_m=8.0, record_dir=str(tmp_path / "r"), figures=False,
                               realtime_priority=10))
    try:
        result = bridge.fly()
    finally:
        bridge.close()
    assert not result.landed and "realtime_priority 10: SCHED_FIFO refused" in result.reason
    assert sim.state()["armed"] is False  # refused before anything was commanded
