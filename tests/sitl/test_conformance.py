"""firmware_sim agrees with ArduCopter SITL: tests/sitl/conformance.py flies the same GUIDED manoeuvres on both (SITL
instance 3, no ship; firmware_sim on a free port) and each of the issue's criteria is one test: every 90 % rise time of
a velocity step within 0.3 s of SITL's, every trajectory tracking p95 within 30 % of SITL's, the take-off within 1 s,
the GUID_TIMEOUT stop within 0.3 s. The figures are simulated seconds (the vehicles' time_boot_ms), not the machine's.

Skipped when the SITL binaries are missing (tests/sitl/sitl_process.py: $LANDGUIDE_SITL_DIR or
../shared/ardupilot/sitl). $LANDGUIDE_CONFORMANCE_SPEEDUP sets both simulators' speedup (default 3). About 75 s wall:
SITL's arming alone waits ~42 simulated s.
"""

from __future__ import annotations

import os
import pathlib
import sys
from typing import Any

import pytest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import conformance  # noqa: E402
import sitl_process  # noqa: E402

SPEEDUP = float(os.environ.get("LANDGUIDE_CONFORMANCE_SPEEDUP", "3"))
JUDGED = [c for c in conformance.CRITERIA if c.kind]


@pytest.fixture(scope="module")
def flights() -> dict[str, Any]:
    why = sitl_process.missing("arducopter")
    if why:
        pytest.skip(f"ArduPilot SITL not available: {why}")
    sitl = conformance.run_sitl(SPEEDUP)
    fs = conformance.run_firmware_sim(SPEEDUP)
    sitl.pop("trace", None)
    fs.pop("trace", None)
    rows = conformance.compare(sitl, fs)
    print(conformance.table(rows))
    return {"sitl": sitl, "firmware_sim": fs, "rows": {r["key"]: r for r in rows}, "table": conformance.table(rows)}


@pytest.mark.parametrize("criterion", JUDGED, ids=[c.key for c in JUDGED])
def test_firmware_sim_agrees_with_sitl(flights: dict[str, Any], criterion: conformance.Criterion) -> None:
    row = flights["rows"][criterion.key]
    assert row["sitl"] is not None, f"SITL gave no figure for {criterion.label}"
    assert row["firmware_sim"] is not None, f"firmware_sim gave no figure for {criterion.label}"
    assert row["ok"], (f"{criterion.label}: SITL {row['sitl']}, firmware_sim {row['firmware_sim']} "
                       f"(criterion: {row['criterion']})\n{flights['table']}")


def test_the_flight_is_the_same_on_both(flights: dict[str, Any]) -> None:
    """Both flights flew what the comparison assumes: 10 m reached and held, LOCAL_POSITION_NED at 50 Hz."""
    for who in ("sitl", "firmware_sim"):
        f = flights[who]
        assert abs(f["takeoff_alt_m"] - conformance.TAKEOFF_ALT_M) < 0.5, (who, f["takeoff_alt_m"])
        assert f["lpn_rate_hz"] == pytest.approx(50.0, abs=2.0), (who, f["lpn_rate_hz"])
        assert f["step_north_alt_dev_m"] < 0.5, (who, f["step_north_alt_dev_m"])
