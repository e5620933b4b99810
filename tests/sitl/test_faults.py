"""Issue 23's faults where real ArduCopter SITL can show them: the bridge stopped by SIGTERM mid-landing (a companion
computer's service manager), and SITL's own GPS glitch (SIM_GPS1_GLTCH_X: the simulated receiver's latitude offset,
in degrees; the EKF sees it as a GPS receiver would give it)."""

from __future__ import annotations

import json
import pathlib
import re
import signal
import subprocess
import sys
import time

import pytest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from conftest import require_sitl  # noqa: E402
from ship import SPEEDUP, ShipStarter  # noqa: E402
from sitl_process import Sitl  # noqa: E402

BRAKE = 17
GLITCH_LAT_DEG = 30.0 / 111_320.0  # 30 m north


def test_sigterm_mid_landing_brakes_hands_back_and_writes_the_record(tmp_path: pathlib.Path) -> None:
    """`landguide fly` as a service runs it, stopped with SIGTERM 7 s into the landing: it brakes, hands back (BRAKE:
    SITL has no RC) and writes the record; ArduCopter is in BRAKE, armed, in the air."""
    require_sitl()
    sitl = Sitl("arducopter", instance=0, speedup=SPEEDUP,
                params={"SIM_SHIP_ENABLE": 1, "SIM_SHIP_SPEED": 0, "SIM_SHIP_PSIZE": 200, "SIM_SHIP_OFS_X": 20})
    starter = ShipStarter(sitl.url_serial2, 3.0)
    record = tmp_path / "flight"
    try:
        starter.start()
        fly = subprocess.Popen([sys.executable, "-m", "landguide.cli", "fly", "--connect", sitl.url, "--takeoff", "20",
                                "--speedup", f"{SPEEDUP:g}", "--set-guid-timeout", "0.5", "--hand-back", "BRAKE",
                                "--record", str(record), "--no-figures", "--quiet"],
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        try:
            deadline = time.monotonic() + 300
            while time.monotonic() < deadline and starter.started_at is None and fly.poll() is None:
                time.sleep(0.1)
            assert starter.started_at is not None, "the copter never climbed to 18 m"
            time.sleep(7.0 / SPEEDUP)  # the ship starts as the copter passes 18 m; the guidance engages at 20 m
            fly.send_signal(signal.SIGTERM)
            output, _ = fly.communicate(timeout=60)
        finally:
            if fly.poll() is None:
                fly.kill()
                fly.wait()
        assert fly.returncode == 1, output
        summary = json.loads((record / "summary.json").read_text())
        assert summary["reason"] == "stopped by SIGTERM: braked and handed back in BRAKE", summary["reason"]
        for name in ("session.tlog", "cycles.csv"):
            assert (record / name).stat().st_size > 0, name
        assert summary["steps"] > 60, summary["steps"]  # it had been flying the landing
        time.sleep(2.0 / SPEEDUP)
        assert starter.mode == BRAKE and starter.armed, (starter.mode, starter.armed)
        assert starter.pos_ned is not None and -starter.pos_ned[2] > 3.0, starter.pos_ned
    finally:
        starter.stop_event.set()
        starter.join(timeout=5)
        sitl.stop()


def test_a_gps_glitch_is_caught_not_flown(ship_flight) -> None:  # type: ignore[no-untyped-def]
    """SITL's GPS jumps 30 m north 7 s after the ship starts, mid-approach. ArduCopter's EKF takes the jump (its
    LOCAL_POSITION_NED moves 29.7 m in one report, 2026-12-22): the controller's PositionJump brakes and hands back
    within the cycle, rather than chasing a deck that seems to have moved 30 m."""
    flight = ship_flight(psize_m=200.0, speed_mps=3.0, rewrite=(7.0 / SPEEDUP, "SIM_GPS1_GLTCH_X", GLITCH_LAT_DEG))
    events = [(e["t_s"], e["kind"], e["text"]) for e in flight.summary["events"] if e["kind"] not in ("note", "param")]
    assert not flight.result.landed, events
    jumped = re.match(r"the UAV's measured position jumped ([0-9.]+) m", flight.result.reason)
    assert jumped and 20.0 < float(jumped.group(1)) < 40.0, (flight.result.reason, events)
    assert flight.result.reason.endswith("braked and handed back in BRAKE"), flight.result.reason
    abort = next(t for t, kind, _ in events if kind == "abort")
    hand_back = next(t for t, kind, _ in events if kind == "hand_back")
    assert 0.0 <= hand_back - abort < 1.0, events
