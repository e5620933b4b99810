"""The bridge (in progress) flies a landing against firmware_sim over TCP: take off, engage, 60 Hz velocity setpoints
with feed-forward, touch down on a moving ground vehicle. The approach-angle tolerances of the bridge issue are not
met yet (see the issue note); this asserts what the bridge does today: a soft touchdown on the moving deck."""

from __future__ import annotations

import math
import pathlib
import socket
import subprocess
import sys

import landguide as lg
from landguide.bridge.fly import Bridge, FlyOptions

ROOT = pathlib.Path(__file__).resolve().parents[2]


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def test_lands_softly_on_a_moving_vehicle(tmp_path: pathlib.Path) -> None:
    port = free_port()
    sim = subprocess.Popen([sys.executable, "-m", "firmware_sim", "--tcp", f"127.0.0.1:{port}", "--speedup", "3",
                            "--ekf-delay-s", "2", "--target", "paper-sitl-straight", "--target-offset-m", "20,0",
                            "--duration-s", "120"], cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    try:
        assert sim.stdout is not None and "tcp:" in sim.stdout.readline().decode()
        options = FlyOptions(connect=f"tcp:127.0.0.1:{port}", speedup=3, takeoff_alt_m=20.0,
                             config=lg.GuidanceConfig(zeta_des=math.pi / 2), record_dir=str(tmp_path))
        bridge = Bridge(options)
        try:
            result = bridge.fly()
        finally:
            bridge.close()
    finally:
        sim.kill()
        sim.wait()
        if sim.stdout is not None:
            sim.stdout.close()
    assert result.landed, result.reason
    assert result.summary["relative_speed_mps"] < 0.3
    assert abs(result.summary["theta_rad"] - math.pi / 4) < math.radians(10)
    assert (tmp_path / "summary.json").is_file() and (tmp_path / "cycles.csv").stat().st_size > 10_000
