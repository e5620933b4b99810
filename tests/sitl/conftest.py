"""Fixtures of the SITL suite: real ArduCopter SITL (../shared/ardupilot/sitl/, or $LANDGUIDE_SITL_DIR) with its
simulated ship as the ground vehicle, flown by the real Bridge over MAVLink, one SITL process per flight (ship.py).
$LANDGUIDE_SITL_SPEEDUP sets the speedup (default 5: this 2-core machine holds it, the bridge's loop included).
"""

from __future__ import annotations

import pathlib
import sys
from typing import Any, Callable

import pytest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from ship import ShipFlight, fly_ship  # noqa: E402
from sitl_process import SITL_DIR_ENV, missing  # noqa: E402


def require_sitl(vehicle: str = "arducopter") -> None:
    why = missing(vehicle)
    if why:
        pytest.skip(f"ArduPilot SITL not available: {why}; point {SITL_DIR_ENV} at a folder with the binaries")


@pytest.fixture
def ship_flight(tmp_path: pathlib.Path) -> Callable[..., ShipFlight]:
    """ship_flight(psize_m=200, speed_mps=3, zeta_des=pi/2, theta_des=pi/4, **options): see ship.fly_ship."""
    require_sitl()

    def run(**kwargs: Any) -> ShipFlight:
        return fly_ship(tmp_path / "record", **kwargs)

    return run
