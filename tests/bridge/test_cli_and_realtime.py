"""`landguide demo` (the README's main job) and `landguide fly` as a user runs them, Ctrl-C included, and one
real-time flight at speedup 1 asserting the loop's rate and jitter."""

from __future__ import annotations

import json
import math
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

import landguide as lg
from landguide import scenarios
from landguide.bridge.fly import Bridge
from landguide.bridge.options import FlyOptions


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
    for args, text in ((["--connect", "tcp:127.0.0.1:1"], "--takeoff M or --engage"),
                       (["--connect", "tcp:127.0.0.1:1", "--takeoff", "5", "--target", "mqtt:x"], "--target"),
                       (["--connect", "tcp:127.0.0.1:1", "--takeoff", "5", "--signing-key", "zz"], "signing_key: "),
                       (["--connect", "tcp:127.0.0.1:1", "--takeoff", "500"], "takeoff: must be at most"),
                       # issue 23, rows 5 and 9: tracebacks and rc 1 before, or a silent hang
                       (["--connect", "tcp:127.0.0.1:1", "--takeoff", "5", "--target", "mavlink:tcp:127.0.0.1:1"],
                        "cannot open --target mavlink: tcp:127.0.0.1:1: "),
                       (["--connect", "tcp:127.0.0.1:1", "--takeoff", "5", "--target", "mavlink:/dev/nonexist"],
                        "cannot open --target mavlink: /dev/nonexist: "),
                       (["--connect", "tcp:127.0.0.1:1", "--takeoff", "5", "--landing.retries",
                         "99999999999999999999"], "landing.retries: "),
                       (["--connect", "tcp:127.0.0.1:1", "--takeoff", "5", "--speedup", "1e-300"],
                        "speedup: must be within"),
                       (["--connect", "tcp:127.0.0.1:1", "--takeoff", "5", "--autopilot-sysid", "256"],
                        "autopilot_sysid: "),
                       (["--connect", "/dev/nonexist", "--takeoff", "5"], "cannot open --connect /dev/nonexist: ")):
        out = subprocess.run([*CLI, "fly", *args], capture_output=True, text=True, timeout=60)
        assert out.returncode == 2 and text in out.stderr, (args, out.stderr)
        assert "Traceback" not in out.stderr and len(out.stderr.strip().splitlines()) == 1, (args, out.stderr)


def _default_sigint() -> None:
    """In the child: SIGINT's default disposition, whatever the test runner's (a job started in the background
    by a non-interactive shell has SIGINT ignored, and Python then installs no KeyboardInterrupt handler)."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def _fly_and_interrupt(firmware_sim, tmp_path, ready, poll_s: float,  # type: ignore[no-untyped-def]
                       signals=((0.0, signal.SIGINT),)):
    """`landguide fly` with a take-off to 20 m over firmware_sim, the signals (each after its delay, wall s) once
    ready(sim state) holds (or after 120 s); returns the simulator, its state at the first signal and the flight's
    summary.json."""
    sim = firmware_sim("--target", "paper-sitl-straight", "--target-offset-m", "20,0")
    fly = subprocess.Popen([*CLI, "fly", "--connect", sim.url, "--takeoff", "20", "--speedup", "3",
                            "--scenario", "paper-sitl-straight", "--record", str(tmp_path / "f"), "--quiet",
                            "--no-figures"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                           preexec_fn=_default_sigint)
    try:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and not ready(sim.state()):
            time.sleep(poll_s)
        state = sim.state()
        assert state["mode_name"] == "GUIDED", state
        for delay_s, signum in signals:
            time.sleep(delay_s)
            fly.send_signal(signum)
        output, _ = fly.communicate(timeout=30)
    finally:
        if fly.poll() is None:
            fly.kill()
            fly.wait()
    assert fly.returncode == 1, output
    assert any(line.startswith("not landed: ") for line in output.splitlines()), output  # the result line
    for name in ("summary.json", "cycles.csv", "session.tlog"):
        assert (tmp_path / "f" / name).is_file(), name
    return sim, state, json.loads((tmp_path / "f" / "summary.json").read_text())


def test_ctrl_c_brakes_and_hands_back(firmware_sim, tmp_path) -> None:  # type: ignore[no-untyped-def]
    sim, _, s = _fly_and_interrupt(firmware_sim, tmp_path, lambda st: st["t_s"] >= 25.0, 0.1)  # guidance flying
    assert "interrupted" in s["reason"] and s["events"][-1]["kind"] == "hand_back"
    time.sleep(0.5)
    state = sim.state()
    assert state["mode_name"] == "LOITER" and state["armed"] and -state["pos_ned"][2] > 3.0


@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGHUP])
def test_sigterm_or_sighup_brakes_hands_back_and_writes_the_record(firmware_sim, tmp_path, signum) -> None:  # type: ignore[no-untyped-def]
    """Issue 23, row 1: a service manager stops the bridge with SIGTERM (a closed terminal sends SIGHUP). It died
    at once (rc -15), with no hand-back and no record, and the vehicle drifted on in GUIDED with nobody commanding
    it. Now it brakes, hands back and writes the record, as Ctrl-C does."""
    sim, _, s = _fly_and_interrupt(firmware_sim, tmp_path, lambda st: st["t_s"] >= 21.0, 0.1,
                                   signals=((0.0, signum),))  # about 7 s after the engagement
    name = signal.Signals(signum).name
    assert s["reason"] == f"stopped by {name}: braked and handed back in LOITER", s["reason"]
    assert s["events"][-1]["kind"] == "hand_back"
    time.sleep(0.5)
    state = sim.state()
    assert state["mode_name"] == "LOITER" and state["armed"] and -state["pos_ned"][2] > 3.0


def test_a_second_ctrl_c_does_not_cut_the_hand_back_short(firmware_sim, tmp_path) -> None:  # type: ignore[no-untyped-def]
    """Issue 23, row 10: two SIGINTs 0.2 s apart handed back, but the second one escaped the hand-back and
    summary.json said "internal error (see the traceback)" with no traceback, and no result line. The first stop
    decides; a later signal is noted and the hand-back and the record go on."""
    sim, _, s = _fly_and_interrupt(firmware_sim, tmp_path, lambda st: st["t_s"] >= 21.0, 0.1,
                                   signals=((0.0, signal.SIGINT), (0.2, signal.SIGINT)))
    assert s["reason"] == "interrupted (Ctrl-C): braked and handed back in LOITER", s["reason"]
    notes = [e["text"] for e in s["events"] if e["kind"] == "note"]
    assert any(text.startswith("SIGINT while stopping") for text in notes), notes
    state = sim.state()
    assert state["mode_name"] == "LOITER" and state["armed"], state


@pytest.mark.parametrize("restart_with", ["--takeoff", "--engage"])
def test_a_bridge_restarted_mid_flight_does_not_fly_blind(firmware_sim, tmp_path, restart_with) -> None:  # type: ignore[no-untyped-def]
    """Issue 23, the bridge as a service: it is killed (kill -9: a crash) 7 s into the landing, and its service
    manager starts it again with the same command line. The new bridge finds the vehicle armed and flying in GUIDED,
    nobody commanding it. With --takeoff it does not take off again nor fly a landing it did not start: it hands
    the vehicle back (LOITER) and says why. With --engage it engages it where it is, on fresh fixes, and lands."""
    sim = firmware_sim("--target", "paper-sitl-straight", "--target-offset-m", "20,0")
    base = [*CLI, "fly", "--connect", sim.url, "--speedup", "3", "--scenario", "paper-sitl-straight", "--quiet",
            "--no-figures"]
    first = subprocess.Popen([*base, "--takeoff", "20", "--record", str(tmp_path / "first")],
                             stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and sim.state()["t_s"] < 21.0:
            time.sleep(0.1)
        assert sim.state()["mode_name"] == "GUIDED"
    finally:
        first.kill()
        first.communicate(timeout=30)
    args = ["--takeoff", "20"] if restart_with == "--takeoff" else ["--engage"]
    second = subprocess.run([*base, *args, "--record", str(tmp_path / "second")], capture_output=True, text=True,
                            timeout=300)
    s = json.loads((tmp_path / "second" / "summary.json").read_text())
    state = sim.state()
    if restart_with == "--takeoff":
        assert second.returncode == 1, second.stdout + second.stderr
        assert s["reason"].startswith("the vehicle is already flying in GUIDED"), s["reason"]
        assert s["reason"].endswith("handed back in LOITER"), s["reason"]
        assert state["mode_name"] == "LOITER" and state["armed"] and -state["pos_ned"][2] > 3.0, state
        sent = [e for e in s["events"] if e["kind"] in ("takeoff", "engage", "armed")]
        assert not sent, sent
    else:
        assert second.returncode == 0, second.stdout + second.stderr
        assert s["landed"], s["reason"]


@pytest.mark.parametrize("at_height_m", [0.05, 4.0])
def test_ctrl_c_during_the_take_off_hands_back_and_says_so(firmware_sim, tmp_path, at_height_m) -> None:  # type: ignore[no-untyped-def]
    """Issue 11, row 3: Ctrl-C while the bridge's take-off climbs. The bridge armed the vehicle, so it hands it
    back (LOITER, confirmed on the HEARTBEAT), and the reason says what the vehicle is in. Just off the ground the
    bridge used to send a disarm, which the autopilot refuses once the take-off has begun, and to report "disarmed
    on the ground" while the vehicle climbed on in GUIDED."""
    sim, at_sigint, s = _fly_and_interrupt(firmware_sim, tmp_path,
                                           lambda st: -st["pos_ned"][2] >= at_height_m, 0.01)  # short of 20 m
    assert -at_sigint["pos_ned"][2] < 15.0, at_sigint
    assert s["reason"] == "interrupted (Ctrl-C): braked and handed back in LOITER", s["reason"]
    state = sim.state()
    assert state["mode_name"] == "LOITER" and state["armed"], state
    climb = state["vel_ned"][2]
    time.sleep(1.0)
    assert sim.state()["mode_name"] == "LOITER" and abs(climb) < 3.0


def test_real_time_loop_keeps_its_rate_and_skips_what_it_missed(firmware_sim, tmp_path) -> None:  # type: ignore[no-untyped-def]
    """Speedup 1, under SCHED_FIFO where allowed (FlyOptions.realtime_priority, as a companion computer would run
    it). What the loop does, not how fast this machine is (issue 11: a p99 bound failed CI on a busy machine; the
    jitter figures are benchmarks/bench_bridge_loop.py's): it keeps its mean rate on the 60 Hz grid, a cycle stalled
    past its period (two are stalled here on purpose, 55 ms each) is counted as missed and skipped, never made up by
    a burst of cycles, and the flight reports its timing."""
    priority = 10 if os.geteuid() == 0 else 0
    sim = firmware_sim("--target", "paper-sitl-stationary", "--target-offset-m", "20,0", speedup=1.0)
    config = scenarios.builtin("paper-sitl-stationary").config.guidance
    o = FlyOptions(connect=sim.url, takeoff=8.0, landing=lg.LandingConfig(guidance=config),
                   record=str(tmp_path / "record"),
                   figures=False, timeout_s=20.0, realtime_priority=priority)
    bridge = Bridge(o)
    stall_at, stalled = (240, 480), []
    drain = bridge.link.drain

    def stalling_drain() -> None:  # the guidance loop's cycles are counted by its timing's starts
        n = len(bridge.record.timing.starts_s)
        if n in stall_at and n not in stalled:
            stalled.append(n)
            time.sleep(0.055)
        drain()

    bridge.link.drain = stalling_drain  # type: ignore[method-assign]
    try:
        result = bridge.fly()
    finally:
        bridge.close()
    assert os.sched_getscheduler(0) == os.SCHED_OTHER  # the flight's end restored the normal scheduler
    assert stalled == list(stall_at), result.reason
    t = result.summary["loop_timing"]
    for key in ("cycles", "period_p50_ms", "period_p99_ms", "period_error_p99_ms", "late_p99_ms", "missed_cycles",
                "missed_at", "telemetry_to_setpoint_p99_ms", "cpu_share_of_one_core"):
        assert key in t, key  # the flight reports its timing
    assert t["scheduler"] == (f"SCHED_FIFO {priority}" if priority else "normal")
    timing = bridge.record.timing
    period = timing.nominal_period_s
    starts = np.asarray(timing.starts_s)
    span_s = starts[-1] - starts[0]
    # The mean rate: never more cycles than deadlines, and at most a few percent of them missed.
    assert len(starts) - 1 <= span_s / period + 1
    assert len(starts) - 1 >= 0.9 * span_s / period, (len(starts), span_s)
    assert math.isclose(t["period_p50_ms"], 1e3 * period, abs_tol=0.5)
    # Each stall is a missed cycle (late by more than a period), and nothing made it up: no two cycles share a
    # period of the grid, so no window of two periods holds more than three cycle starts.
    late_ms = [late for _, late in t["missed_at"]]
    assert sum(late >= 30.0 for late in late_ms) >= 2, late_ms  # 55 ms less the period the stalled cycle had
    ahead = np.searchsorted(starts, starts + 2 * period - 1e-4) - np.arange(len(starts))
    assert int(ahead.max()) <= 3, int(ahead.max())
    # After a stall the cycle after the late one comes a period later, not at once.
    for n in stall_at:  # cycle n - 1 was stalled (its drain ran with n cycle starts recorded)
        assert timing.periods_s[n - 1] > 0.05, timing.periods_s[n - 2:n + 2]  # the stall itself
        assert timing.periods_s[n] > 0.5 * period, timing.periods_s[n - 2:n + 2]
    assert t["cpu_share_of_one_core"] < 0.5  # the loop sleeps between cycles; it does not spin


def test_realtime_priority_out_of_range_or_refused_is_named(firmware_sim, tmp_path, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    for bad in (-1, 100, 1.5, "10"):
        with pytest.raises(ValueError, match="realtime_priority"):
            FlyOptions(realtime_priority=bad).check()  # type: ignore[arg-type]

    def refuse(*_: object) -> None:  # what Linux answers a process without CAP_SYS_NICE
        raise PermissionError(1, "Operation not permitted")

    monkeypatch.setattr(os, "sched_setscheduler", refuse)
    sim = firmware_sim("--target", "paper-sitl-stationary", "--target-offset-m", "20,0")
    bridge = Bridge(FlyOptions(connect=sim.url, takeoff=8.0, record=str(tmp_path / "r"), figures=False,
                               realtime_priority=10))
    try:
        result = bridge.fly()
    finally:
        bridge.close()
    assert not result.landed and "realtime_priority 10: SCHED_FIFO refused" in result.reason
    assert sim.state()["armed"] is False  # refused before anything was commanded
