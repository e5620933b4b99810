"""The flight's record (tlog, cycles.csv, summary.json, figures) and the target sources other than MAVLink: the
in-process scenario vehicle and the UDP JSON feed, each flown to touchdown against firmware_sim."""

from __future__ import annotations

import csv
import json
import math
import resource
import socket
import subprocess
import sys
import threading
import time

import pytest

import landguide as lg
from landguide import scenarios, sim
from landguide.bridge.record import CYCLE_COLUMNS
from landguide.bridge.targets import LocalFrame, ScenarioTarget, UdpJsonTarget, target_source


def test_the_record_of_a_landing(fly) -> None:  # type: ignore[no-untyped-def]
    flight = fly("paper-sitl-stationary", figures=True)
    assert flight.result.landed, flight.result.reason
    s = json.loads((flight.record / "summary.json").read_text())
    # The fields of `landguide simulate --json`, plus the loop's timing and the events.
    simulated = sim.summary_dict(sim.simulate(scenarios.builtin("paper-sitl-stationary"), record=False))
    assert set(simulated) - {"guidance_status"} <= set(s), set(simulated) - set(s)
    for key in ("period_p50_ms", "period_p99_ms", "period_max_ms", "missed_cycles", "telemetry_to_setpoint_p99_ms",
                "cpu_share_of_one_core"):
        assert key in s["loop_timing"]
    with open(flight.record / "cycles.csv") as f:
        rows = list(csv.reader(f))
    assert tuple(rows[0]) == tuple(CYCLE_COLUMNS) and len(rows) - 1 == s["steps"] > 300
    assert {p.name for p in (flight.record / "figures").iterdir()} >= {"trajectory.png", "commands.png",
                                                                      "sliding.png"}
    # The tlog: what the autopilot sent and what we sent, readable by pymavlink (MAVExplorer reads the same).
    messages = flight.tlog()
    ours = [m for m in messages if m.get_srcSystem() == 1 and m.get_srcComponent() == 191]
    theirs = [m for m in messages if m.get_srcComponent() == 1]
    assert {"HEARTBEAT", "SET_POSITION_TARGET_LOCAL_NED", "COMMAND_LONG"} <= {m.get_type() for m in ours}
    assert {"HEARTBEAT", "LOCAL_POSITION_NED", "COMMAND_ACK"} <= {m.get_type() for m in theirs}
    sent = sum(1 for m in ours if m.get_type() == "SET_POSITION_TARGET_LOCAL_NED")
    assert sent >= sum(1 for r in rows[1:] if r[CYCLE_COLUMNS.index("sent")] == "1")
    stamps = [m._timestamp for m in messages]
    assert stamps == sorted(stamps)


def test_a_full_disk_does_not_end_the_landing(firmware_sim, tmp_path) -> None:  # type: ignore[no-untyped-def]
    """Issue 23, row 3: under `prlimit --fsize=150000` the tlog's EFBIG aborted the landing, and a second OSError from
    closing the record gave a traceback and no summary. A logging failure must not end a landing: it flies on, says
    so, and writes what can be written (each file here may hold 150 kB: the summary and figures fit, the tlog and
    cycles.csv do not)."""
    limit = 150_000

    def small_files() -> None:
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))

    sim = firmware_sim("--target", "paper-sitl-stationary", "--target-offset-m", "20,0")
    out = subprocess.run([sys.executable, "-m", "landguide.cli", "fly", "--connect", sim.url, "--takeoff", "20",
                          "--speedup", "3", "--scenario", "paper-sitl-stationary", "--record", str(tmp_path / "f"),
                          "--quiet"], capture_output=True, text=True, timeout=300, preexec_fn=small_files)
    assert out.returncode == 0, out.stdout + out.stderr
    assert "Traceback" not in out.stderr, out.stderr
    assert out.stdout.startswith("landed: touchdown"), out.stdout
    assert "record incomplete: session.tlog" in out.stdout and "cycles.csv" in out.stdout, out.stdout
    s = json.loads((tmp_path / "f" / "summary.json").read_text())
    assert s["landed"]
    errors = s["record_errors"]
    assert [e.split(":")[0] for e in errors] == ["session.tlog", "cycles.csv"], errors
    assert any(e["kind"] == "warning" and e["text"].startswith("session.tlog") for e in s["events"]), s["events"]
    assert (tmp_path / "f" / "session.tlog").stat().st_size <= limit


def test_lands_on_an_in_process_scenario_vehicle(fly) -> None:  # type: ignore[no-untyped-def]
    # firmware_sim has no ship: the ground vehicle lives in the bridge (landguide's motion model, 10 Hz reports).
    source = ScenarioTarget.from_scenario("paper-sitl-straight", offset_ne_m=(20.0, 0.0), rate_hz=10.0)
    flight = fly("paper-sitl-straight", sim_args=("--no-ship",), source=source)
    assert flight.result.landed, flight.result.reason
    assert flight.summary["target_source"].startswith("scenario paper-sitl-straight")
    assert flight.summary["relative_speed_mps"] < 0.5


def test_lands_on_a_udp_json_feed_through_hostile_datagrams(fly, ship_udp_feed) -> None:  # type: ignore
    """The ship's truth as a rover's computer would send it, and among its fixes (issue 11, rows 1 and 11) a fix
    300 m away, one at 1e308 m, integers too long for a float or for Python, JSON nested too deep, and a second
    sender's fixes 15 m off: the landing goes on; each is rejected, counted and the second sender named."""
    source = UdpJsonTarget("127.0.0.1", 0)
    feed = ship_udp_feed(source.port)  # firmware_sim's local frame is home-centred like the feed
    flight = fly("paper-sitl-circle", source=source, on_start=feed.attach)
    feed.stop()
    assert flight.result.landed, flight.result.reason
    s = flight.summary
    assert s["target_source"].startswith("udp json")
    assert s["target_gated"] >= 2, s  # the 300 m fixes, not flown (the 1e308 m ones are out of range, not gated)
    # Once engaged the hostile fixes never restart the estimate. Before it (the take-off drains the feed between its
    # own waits, not at the loop's 60 Hz) a drain late on a loaded machine stamps a burst of fixes late, and the
    # gate may refuse them for its reset time: seen once in a full CI run, never alone.
    events = s["events"]
    engaged = next(i for i, e in enumerate(events) if e["kind"] == "engage")
    restarts = [i for i, e in enumerate(events) if e["text"].startswith("target estimator restarted")]
    assert all(i < engaged for i in restarts) and s["target_estimator_resets"] <= 1, events
    assert s["target_foreign_senders"] == ["127.0.0.2"], s
    assert s["target_rejected"] >= s["target_gated"] + 4, s
    assert s["relative_speed_mps"] < 0.5, s


def test_udp_json_fixes_name_the_bad_field() -> None:
    source = UdpJsonTarget("127.0.0.1", 0)
    frame = LocalFrame(-35.0, 149.0)
    try:
        assert source.parse(b'{"north_m": 1, "east_m": 2}', 0.0, None) is not None
        fix = source.parse(b'{"lat_deg": -35.0001, "lon_deg": 149.0, "age_s": 0.2}', 1.0, frame)
        assert fix is not None and fix.north_m == pytest.approx(-11.13, abs=0.01) and fix.age_s == 0.2
        for data, field in [(b"not json", "not JSON"), (b"[1, 2]", "not a JSON object"),
                            (b'{"north_m": 1}', "east_m"), (b'{"north_m": "x", "east_m": 0}', "north_m"),
                            (b'{"north_m": NaN, "east_m": 0}', "north_m"),
                            (b'{"north_m": 0, "east_m": 0, "vel_north_mps": 1}', "vel_east_mps"),
                            (b'{"lat_deg": 95, "lon_deg": 0}', "lat_deg"), (b'{"speed": 3}', "speed"), (b"{}", "north_m/east_m"),
                            (b'{"north_m": 0, "east_m": 0, "age_s": -1}', "age_s")]:
            assert source.parse(data, 0.0, frame) is None
            assert field in source.last_error, (data, source.last_error)
        assert source.parse(b'{"lat_deg": -35, "lon_deg": 149}', 0.0, None) is None  # no frame yet
        assert source.rejected == 11
    finally:
        source.close()


def test_udp_json_hostile_datagrams_are_rejected_and_counted() -> None:
    """Issue 11, row 1: a datagram Python's json cannot hold as numbers (a 400-digit integer overflows a float, a
    5,000-digit one passes the interpreter's digit limit, 30,000 nested arrays its recursion limit) is one rejected
    datagram, not an exception out of the flight's loop; a key that is not a field is named."""
    source = UdpJsonTarget("127.0.0.1", 0)
    try:
        hostile = [(b'{"north_m": 1' + b"0" * 400 + b', "east_m": 0}', "north_m"),
                   (b'{"north_m": 1' + b"0" * 5000 + b', "east_m": 0}', "not JSON"),
                   (b'{"north_m": ' + b"[" * 30000 + b"]" * 30000 + b', "east_m": 0}', "not JSON"),
                   (b"[" * 30000, "not JSON"),
                   (b'{"north_m": 1e400, "east_m": 0}', "north_m"),
                   (b'{"north_m": -' + b"-" * 100000 + b'1, "east_m": 0}', "not JSON"),
                   (bytes(range(256)) * 4, "not JSON"),
                   (b'{"north_m": 1, "east_m": 2, "nort_m": 3}', "nort_m"),
                   (b'{"north_m": 1, "east_m": 2, "heading_rad": {"a": 1}}', "heading_rad")]
        for data, field in hostile:
            assert source.parse(data, 0.0, None) is None
            assert field in source.last_error, (data[:40], source.last_error)
        assert source.rejected == len(hostile)
        assert source.parse(b'{"north_m": 1e308, "east_m": 0}', 0.0, None) is not None  # finite: the estimator's gate
    finally:
        source.close()


def test_udp_json_listens_on_localhost_and_takes_one_sender() -> None:
    """Issue 11, row 11: the feed binds 127.0.0.1 unless told otherwise, and feeds the estimator from one sender
    only (the one given, else the first whose fix parses): a second stream's datagrams are rejected and counted."""
    good = json.dumps({"north_m": 1.0, "east_m": 2.0}).encode()
    source = target_source("udp:0")
    assert isinstance(source, UdpJsonTarget)
    try:
        assert source.sock.getsockname()[0] == "127.0.0.1"
        with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as first, \
                socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as second:
            first.bind(("127.0.0.1", 0))
            second.bind(("127.0.0.2", 0))  # another address on the loopback (Linux routes all of 127/8 there)
            first.sendto(b"junk", ("127.0.0.1", source.port))  # a bad datagram does not make its sender the one
            second.sendto(good, ("127.0.0.1", source.port))
            first.sendto(good, ("127.0.0.1", source.port))
            second.sendto(good, ("127.0.0.1", source.port))
            time.sleep(0.05)
            fixes = source.poll(0.0, None)
        assert len(fixes) == 2 and source.sender == "127.0.0.2"
        assert source.foreign == 1 and source.foreign_senders == {"127.0.0.1"}
        assert "not the sender 127.0.0.2" in source.last_error
    finally:
        source.close()
    pinned = target_source("udp:127.0.0.1:0@10.0.0.9")
    try:
        assert isinstance(pinned, UdpJsonTarget) and pinned.sender == "10.0.0.9"
        assert pinned.accept(good, "127.0.0.1", 0.0, None) is None and pinned.foreign == 1
        assert pinned.accept(good, "10.0.0.9", 0.0, None) is not None
    finally:
        pinned.close()
    for bad in ("udp:0@", "udp:0@not-an-address", "udp:99999", "udp:203.0.113.1:0"):
        with pytest.raises(ValueError, match="--target udp"):
            target_source(bad).close()


def test_scenario_target_follows_the_core_motion_model() -> None:
    source = ScenarioTarget.from_scenario("paper-sitl-circle", offset_ne_m=(5.0, -3.0), rate_hz=5.0)
    fixes = source.poll(100.0, None) + source.poll(110.0, None)
    assert len(fixes) == pytest.approx(50, abs=1)
    motion = scenarios.builtin("paper-sitl-circle").config.target
    state = lg.target_initial(motion, 5.0, -3.0)
    for _ in range(1000):
        state = lg.advance_target(motion, state, 0.0, 0.01)  # a constant turn: time-invariant
    assert fixes[-1].north_m == pytest.approx(state.north_m, abs=1e-6)
    assert fixes[-1].heading_rad == pytest.approx(state.heading_rad, abs=1e-9)


def test_target_source_specs() -> None:
    assert target_source("mavlink").name == "mavlink sysid 17"
    assert target_source("scenario:paper-sitl-sinusoid").name == "scenario paper-sitl-sinusoid"
    udp = target_source("udp:127.0.0.1:0")
    udp.close()
    for bad in ("mqtt:x", "udp:", "udp:host:port", "scenario:"):
        with pytest.raises(ValueError, match="--target"):
            target_source(bad)
    with pytest.raises(ValueError, match="target.speed_mps"):
        ScenarioTarget(lg.TargetMotion(kind=lg.MotionKind.Straight, speed_mps=-1.0))
    assert math.isfinite(LocalFrame.from_pair(-35.0, 149.0, 10.0, 20.0).lat0_deg)
