"""The stock pymavlink flight /work/shared/ardupilot/guided_flight.py, unchanged, against firmware_sim at
speedup 1 (it uses wall time)."""

from __future__ import annotations

import json
import pathlib
import subprocess
import sys

import pytest

SCRIPT = pathlib.Path(__file__).resolve().parents[3] / "shared" / "ardupilot" / "guided_flight.py"


def test_stock_guided_flight(fsim):
    if not SCRIPT.is_file():
        pytest.skip(f"{SCRIPT} not present (the stock flight lives outside the repository)")
    sim = fsim(speedup=1.0, ekf_delay=None, connect=False, duration_s=200.0)
    proc = subprocess.run([sys.executable, str(SCRIPT), "tcp:" + sim.link_url], capture_output=True, text=True,
                          timeout=170, cwd=pathlib.Path(__file__).resolve().parents[2])
    lines = [ln for ln in proc.stdout.splitlines() if ln.startswith("{")]
    assert lines, f"no JSON line; rc {proc.returncode}\nstdout:\n{proc.stdout}\nstderr:\n{proc.stderr}"
    res = json.loads(lines[-1])
    failed = [k for k, v in res.get("checks", {}).items() if v is not True]
    assert proc.returncode == 0 and res.get("checks") and not failed, \
        f"rc {proc.returncode}, failed checks {failed}: {res}\nstderr:\n{proc.stderr[-3000:]}"
    assert res["mav_type"] == 2 and res["autopilot"] == 3
