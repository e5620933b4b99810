"""One landing on ArduCopter SITL's ship, as the SITL tests and benchmarks/sitl_landings.py fly it: one SITL process
(instance 0: the ship simulator connects to 5762 whatever the instance), a second client on SERIAL2 (5763) that starts
the ship once the copter is up (SIM_SHIP_SPEED over PARAM_SET), and the real Bridge over MAVLink on SERIAL0, from
Table 3's start: the ship 20 m north of the copter (SIM_SHIP_OFS_X), the copter taken off to 20 m by the bridge.
"""

from __future__ import annotations

import math
import os
import pathlib
import sys
import threading
import time
from dataclasses import dataclass
from typing import Any

os.environ.setdefault("MAVLINK20", "1")

from pymavlink import mavutil  # noqa: E402

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from sitl_process import Sitl  # noqa: E402

import landguide as lg  # noqa: E402
from landguide.bridge.fly import Bridge, FlightResult  # noqa: E402
from landguide.bridge.options import FlyOptions  # noqa: E402

ML = mavutil.mavlink
SPEEDUP = float(os.environ.get("LANDGUIDE_SITL_SPEEDUP", "5"))


class ShipStarter(threading.Thread):
    """On SERIAL2: once the copter is above start_alt_m, sets SIM_SHIP_SPEED (the ship then ramps up at 3 m/s^2);
    then, as a second commander, with rewrite=(after_s, name, value) sets that parameter after_s (wall) later, with
    stream=(after_s, (vn, ve, vd)) streams velocity-only setpoints (type_mask 0x0DC7) at 10 Hz of vehicle time from
    after_s (wall) on."""

    def __init__(self, url: str, speed_mps: float, start_alt_m: float = 18.0,
                 rewrite: tuple[float, str, float] | None = None,
                 stream: tuple[float, tuple[float, float, float]] | None = None, hook: Any = None) -> None:
        super().__init__(daemon=True)
        self.hook = hook  # sensors.SitlSensors (or None): sees this link's messages, sends on it
        self.url, self.speed_mps, self.start_alt_m, self.rewrite = url, speed_mps, start_alt_m, rewrite
        self.stream = stream
        self.streamed_from: float | None = None  # time.time() of the first streamed setpoint (the tlog's clock)
        self.started_at: float | None = None
        self.mode, self.armed = -1, False  # the copter's, from its HEARTBEAT on this link
        self.pos_ned: tuple[float, float, float] | None = None  # its LOCAL_POSITION_NED
        self.stop_event = threading.Event()
        self.error = ""

    def run(self) -> None:
        try:
            m = mavutil.mavlink_connection(self.url, source_system=250, source_component=190)
        except OSError as e:
            self.error = str(e)
            return
        try:
            next_hb = next_setpoint = 0.0
            asked = False
            while not self.stop_event.is_set():
                if time.monotonic() >= next_hb:  # ArduPilot talks to a link only after it has heard from it
                    m.mav.heartbeat_send(ML.MAV_TYPE_GCS, ML.MAV_AUTOPILOT_INVALID, 0, 0, 0)
                    next_hb = time.monotonic() + 1.0 / SPEEDUP
                    if not asked:
                        m.mav.command_long_send(1, 1, ML.MAV_CMD_SET_MESSAGE_INTERVAL, 0,
                                                ML.MAVLINK_MSG_ID_LOCAL_POSITION_NED, 2e5, 0, 0, 0, 0, 0)
                if self.rewrite is not None and self.started_at is not None and \
                        time.monotonic() > self.started_at + self.rewrite[0]:
                    m.mav.param_set_send(1, 1, self.rewrite[1].encode(), self.rewrite[2], ML.MAV_PARAM_TYPE_REAL32)
                    self.rewrite = None
                if self.stream is not None and self.started_at is not None and \
                        time.monotonic() > self.started_at + self.stream[0] and time.monotonic() >= next_setpoint:
                    if self.streamed_from is None:
                        self.streamed_from = time.time()
                    m.mav.set_position_target_local_ned_send(0, 1, 1, ML.MAV_FRAME_LOCAL_NED, 0x0DC7, 0, 0, 0,
                                                             *self.stream[1], 0, 0, 0, 0, 0)
                    next_setpoint = time.monotonic() + 0.1 / SPEEDUP
                wait_s = 0.2 if self.stream is None else 0.02 / SPEEDUP
                types = ["LOCAL_POSITION_NED", "COMMAND_ACK", "HEARTBEAT"]
                if self.hook is not None:
                    self.hook.tick(m)
                    wait_s = min(wait_s, self.hook.wait_s)
                    types += self.hook.types
                msg = m.recv_match(type=types, blocking=True, timeout=wait_s)
                if msg is None:
                    continue
                if self.hook is not None:
                    self.hook.offer(m, msg)
                    if msg.get_type() in self.hook.types and msg.get_type() != "HEARTBEAT":
                        continue
                if msg.get_type() == "HEARTBEAT":
                    if msg.get_srcSystem() == 1 and msg.get_srcComponent() == 1:
                        self.mode = int(msg.custom_mode)
                        self.armed = bool(msg.base_mode & ML.MAV_MODE_FLAG_SAFETY_ARMED)
                    continue
                if msg.get_type() == "COMMAND_ACK":
                    asked = asked or msg.command == ML.MAV_CMD_SET_MESSAGE_INTERVAL
                    continue
                self.pos_ned = (msg.x, msg.y, msg.z)
                if self.started_at is None and -msg.z > self.start_alt_m:
                    m.mav.param_set_send(1, 1, b"SIM_SHIP_SPEED", self.speed_mps, ML.MAV_PARAM_TYPE_REAL32)
                    self.started_at = time.monotonic()
        finally:
            m.close()



@dataclass
class ShipFlight:
    result: FlightResult
    record: pathlib.Path
    config: lg.GuidanceConfig
    speedup: float = SPEEDUP
    streamed_from: float | None = None  # ShipStarter.streamed_from
    hook: Any = None  # the ShipStarter's hook (sensors.SitlSensors), after the flight

    @property
    def summary(self) -> dict[str, Any]:
        return self.result.summary


def fly_ship(record: pathlib.Path, psize_m: float = 200.0, speed_mps: float = 3.0, zeta_des: float = math.pi / 2,
             theta_des: float = math.pi / 4, speedup: float = SPEEDUP,
             rewrite: tuple[float, str, float] | None = None,
             stream: tuple[float, tuple[float, float, float]] | None = None, hook: Any = None,
             sitl_params: dict[str, float] | None = None, **options: Any) -> ShipFlight:
    """One SITL, one take-off to 20 m and one landing on its ship; the flight's record under record (rewrite,
    stream, hook: see ShipStarter; sitl_params: more of SITL's parameters at boot)."""
    sitl = Sitl("arducopter", instance=0, speedup=speedup,
                params={"SIM_SHIP_ENABLE": 1, "SIM_SHIP_SPEED": 0, "SIM_SHIP_PSIZE": psize_m, "SIM_SHIP_OFS_X": 20,
                        **(sitl_params or {})})
    starter = ShipStarter(sitl.url_serial2, speed_mps, rewrite=rewrite, stream=stream, hook=hook)
    try:
        starter.start()
        config = lg.GuidanceConfig(zeta_des=zeta_des, theta_des=theta_des)
        o = FlyOptions(connect=sitl.url, speedup=speedup, takeoff=20.0, landing=lg.LandingConfig(guidance=config),
                       set_guid_timeout=0.5, record=str(record), figures=False,
                       hand_back="BRAKE")  # SITL has no RC: LOITER at zero throttle would descend
        for key, value in options.items():
            assert hasattr(o, key), f"FlyOptions has no {key}"
            setattr(o, key, value)
        bridge = Bridge(o)
        try:
            result = bridge.fly()
        finally:
            bridge.close()
        return ShipFlight(result, record, config, speedup, starter.streamed_from, hook)
    finally:
        if hook is not None:
            hook.close()
        starter.stop_event.set()
        starter.join(timeout=5)
        sitl.stop()
