"""The real world's sensors on ArduCopter SITL, test-side, from SITL's own truth on the SERIAL2 link (the ShipStarter's
hook): the same models LandingSim and firmware_sim fly (landguide's GnssError and Camera), so every layer flies one
sensor.

- The copter's GNSS error: SITL's GPS has no horizontal noise of its own (SIM_GPS.cpp: SIM_GPS1_NOISE is an altitude
  sine), so a Gauss-Markov wander (lg.GnssError) is put on it as SIM_GPS1_GLTCH_X/Y, which SIM_GPS.cpp adds to the
  receiver's latitude and longitude in degrees, set by PARAM_SET every 0.5 s of vehicle time. ArduCopter's EKF fuses
  it as it would a receiver's error: the copter's LOCAL_POSITION_NED, and so the bridge's UAV, carries it.
- The deck's reports perturbed: the ship's GLOBAL_POSITION_INT (its truth: SIM_Ship.cpp) with a receiver error of
  its own (lg.GnssError), relayed as sysid 17 with its HEARTBEAT and ATTITUDE to a UDP port the bridge's target
  listens on (`--target mavlink:udpin:...`): the deck's telemetry radio. The bridge's truth keeps the ship's own
  reports on the autopilot's link.
- A downward camera (lg.Camera) of the true vector copter -> ship: SIM_STATE (the simulated copter, its attitude too,
  at 50 Hz) and the ship's report brought to the same moment along its velocity; sent latency_s after the frame as
  LANDING_TARGET (MAV_FRAME_BODY_FRD x/y/z, position_valid, time_usec 0: the bridge dates it by its reception less
  its latency) to a UDP port of the bridge's (`--landing-target udpin:...`).
- The ground station: the link is one, so its STATUSTEXT and NAMED_VALUE_FLOAT from the bridge (sysid 1, component
  191, routed by ArduPilot) are kept.

Vehicle time here is the wall clock times the speedup from the hook's start (SIM_STATE has no stamp; SITL runs
locked to the wall clock at its speedup).
"""

from __future__ import annotations

import math
import os
import socket
import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np

os.environ.setdefault("MAVLINK20", "1")
from pymavlink import mavutil  # noqa: E402

import landguide as lg  # noqa: E402
from firmware_sim.sensors import body_to_ned  # noqa: E402  (the sensor side's, apart from the bridge's)

ML = mavutil.mavlink
M_PER_DEG_LAT = 111_319.49  # a degree of latitude on SIM_GPS's sphere, m (its offsets are degrees)
SHIP_SYSID = 17


def free_udp_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


@dataclass
class SitlSensors:
    """The hook (see the module's text). gnss / deck_gnss: the copter's and the deck's receiver errors (None: none);
    camera: the camera (None: none). Before the flight: `target_url` and `camera_url` for the bridge's options."""

    speedup: float
    gnss: lg.GnssErrorConfig | None = None
    deck_gnss: lg.GnssErrorConfig | None = None
    camera: lg.CameraConfig | None = None
    seed: int = 1
    gnss_period_s: float = 0.5  # vehicle time between SIM_GPS1_GLTCH updates
    gnss_ramp_s: float = 20.0  # the copter's error faded in over this (on the ground: SITL arms after ~40 s), so that
    # the EKF is not handed its first draw (metres) as one step
    types: list[str] = field(default_factory=lambda: ["SIM_STATE", "GLOBAL_POSITION_INT", "ATTITUDE", "HEARTBEAT",
                                                      "STATUSTEXT", "NAMED_VALUE_FLOAT"])

    def __post_init__(self) -> None:
        self.wait_s = 0.002
        self.t0 = time.monotonic()
        self.seen_sim_state = False
        self.next_ask = 0.0  # monotonic time of the next SET_MESSAGE_INTERVAL for SIM_STATE
        self.lat0: float | None = None  # the ship's first latitude (the GLTCH longitude scale), deg
        self.uav_error = lg.GnssError(self.gnss, self.seed) if self.gnss is not None else None
        self.deck_error = lg.GnssError(self.deck_gnss, self.seed + 1) if self.deck_gnss is not None else None
        self.cam = lg.Camera(self.camera, self.seed + 2) if self.camera is not None else None
        self.next_gnss_s = 0.0
        self.ship: tuple[float, Any] | None = None  # (vehicle time received, its GLOBAL_POSITION_INT)
        self.outbox: list[tuple[float, Any]] = []   # (vehicle time due, LANDING_TARGET fields)
        self.target_url = self.camera_url = ""
        self.relay = self.camera_link = None
        if self.deck_error is not None:
            port = free_udp_port()
            self.target_url = f"mavlink:udpin:127.0.0.1:{port}"
            self.relay = mavutil.mavlink_connection(f"udpout:127.0.0.1:{port}", source_system=SHIP_SYSID,
                                                    source_component=1)
        if self.cam is not None:
            port = free_udp_port()
            self.camera_url = f"udpin:127.0.0.1:{port}"
            self.camera_link = mavutil.mavlink_connection(f"udpout:127.0.0.1:{port}", source_system=1,
                                                          source_component=ML.MAV_COMP_ID_CAMERA)
        # what happened, for the test
        self.glitches: list[tuple[float, float, float]] = []   # (t, north m, east m) put on SITL's GPS
        self.deck_errors: list[tuple[float, float, float]] = []  # (t, north m, east m) on the relayed reports
        self.frames = {status.name: 0 for status in lg.SensorStatus.__members__.values()}
        self.landing_targets = 0
        self.frame_log: list[tuple[float, str, float, float]] = []  # (t, status, range m, off nadir deg) per frame
        self.statustexts: list[tuple[int, int, str]] = []  # (sysid, compid, text)
        self.named_values: dict[str, int] = {}
        self.errors_at_done: tuple[np.ndarray, np.ndarray] | None = None  # (copter's, deck's) at the bridge's Done

    def now(self) -> float:
        """Vehicle time since the hook began, s."""
        return (time.monotonic() - self.t0) * self.speedup

    # -- the ShipStarter's calls
    def tick(self, m: Any) -> None:
        t = self.now()
        if not self.seen_sim_state and self.cam is not None and time.monotonic() >= self.next_ask:
            # asked until seen: SITL boots only once the bridge connects, and drops what came before
            m.mav.command_long_send(1, 1, ML.MAV_CMD_SET_MESSAGE_INTERVAL, 0, ML.MAVLINK_MSG_ID_SIM_STATE, 2e4, 0, 0,
                                    0, 0, 0)
            self.next_ask = time.monotonic() + 1.0
        if self.uav_error is not None and t >= self.next_gnss_s and self.lat0 is not None:
            self.next_gnss_s = t + self.gnss_period_s
            e = np.asarray(self.uav_error.sample(t)) * min(1.0, t / self.gnss_ramp_s)
            self.glitches.append((t, float(e[0]), float(e[1])))
            lon_scale = M_PER_DEG_LAT * math.cos(math.radians(self.lat0))
            m.mav.param_set_send(1, 1, b"SIM_GPS1_GLTCH_X", e[0] / M_PER_DEG_LAT, ML.MAV_PARAM_TYPE_REAL32)
            m.mav.param_set_send(1, 1, b"SIM_GPS1_GLTCH_Y", e[1] / lon_scale, ML.MAV_PARAM_TYPE_REAL32)
        while self.outbox and self.outbox[0][0] <= t:
            _, fields = self.outbox.pop(0)
            assert self.camera_link is not None
            self.camera_link.mav.landing_target_send(*fields)
            self.landing_targets += 1

    def offer(self, m: Any, msg: Any) -> None:
        kind, src = msg.get_type(), msg.get_srcSystem()
        if kind == "STATUSTEXT" and src == 1 and msg.get_srcComponent() != 1:
            self.statustexts.append((src, msg.get_srcComponent(), msg.text))
            if "Done" in msg.text and self.errors_at_done is None:
                self.errors_at_done = (np.array(self.glitches[-1][1:]) if self.glitches else np.zeros(2),
                                       np.array(self.deck_errors[-1][1:]) if self.deck_errors else np.zeros(2))
        elif kind == "NAMED_VALUE_FLOAT" and src == 1:
            self.named_values[msg.name] = self.named_values.get(msg.name, 0) + 1
        elif src == SHIP_SYSID:
            self.ship_message(msg)
        elif kind == "SIM_STATE" and src == 1 and self.cam is not None:
            self.seen_sim_state = True
            self.frame(msg)

    def ship_message(self, msg: Any) -> None:
        if msg.get_type() == "GLOBAL_POSITION_INT":
            self.lat0 = msg.lat / 1e7 if self.lat0 is None else self.lat0
            self.ship = (self.now(), msg)
        if self.relay is None or msg.get_type() not in ("GLOBAL_POSITION_INT", "HEARTBEAT", "ATTITUDE"):
            return
        if msg.get_type() == "GLOBAL_POSITION_INT":
            assert self.deck_error is not None
            e = np.asarray(self.deck_error.sample(self.now()))
            self.deck_errors.append((self.now(), float(e[0]), float(e[1])))
            lat = msg.lat / 1e7 + e[0] / M_PER_DEG_LAT
            lon = msg.lon / 1e7 + e[1] / (M_PER_DEG_LAT * math.cos(math.radians(msg.lat / 1e7)))
            self.relay.mav.global_position_int_send(msg.time_boot_ms, int(round(lat * 1e7)), int(round(lon * 1e7)),
                                                    msg.alt, msg.relative_alt, msg.vx, msg.vy, msg.vz, msg.hdg)
        else:
            self.relay.mav.send(msg)

    def frame(self, sim: Any) -> None:
        """A camera frame now: the true vector copter -> ship from SIM_STATE and the ship's last report."""
        if self.ship is None or self.cam is None:
            return
        t = self.now()
        t_ship, ship = self.ship
        if sim.lat_int == 0 and sim.lon_int == 0:
            return
        lat_c, lon_c = sim.lat_int / 1e7, sim.lon_int / 1e7
        dt = t - t_ship
        ship_n = (ship.lat / 1e7 - lat_c) * M_PER_DEG_LAT + ship.vx / 100.0 * dt
        ship_e = (ship.lon / 1e7 - lon_c) * M_PER_DEG_LAT * math.cos(math.radians(lat_c)) + ship.vy / 100.0 * dt
        ship_d = -(ship.alt / 1000.0) - (-sim.alt)
        rel = np.array([ship_n, ship_e, ship_d])
        rot = body_to_ned(sim.roll, sim.pitch, sim.yaw)
        m = self.cam.sample(t, rel, rot[:, 2])
        self.frames[self.cam.last_status.name] += 1
        if self.cam.last_status != lg.SensorStatus.NotDue:
            self.frame_log.append((t, self.cam.last_status.name, float(np.linalg.norm(rel)),
                                   math.degrees(math.atan2(math.hypot(rel[0], rel[1]), rel[2]))))
        if m is None:
            return
        body = rot.T @ np.asarray(m.rel_ned_m)
        distance = float(np.linalg.norm(body))
        fields = (0, 0, ML.MAV_FRAME_BODY_FRD, 0.0, 0.0, distance, 0.0, 0.0, float(body[0]), float(body[1]),
                  float(body[2]), [1.0, 0.0, 0.0, 0.0], ML.LANDING_TARGET_TYPE_VISION_FIDUCIAL, 1)
        self.outbox.append((m.received_s, fields))

    def close(self) -> None:
        for link in (self.relay, self.camera_link):
            if link is not None:
                link.close()
