"""firmware_sim's sensors, computed from its truth with the core's sensor models (landguide's GnssError, Camera and
RtkBaseline: the same LandingSim and the SITL tests fly, so every layer flies one sensor):

- GNSS errors: a Gauss-Markov bias (and white noise) on the copter's reported position (its EKF's, so GUIDED
  position setpoints, in that frame, are flown to the setpoint less the error) and on the ship's reports;
- a downward camera: LANDING_TARGET from the camera's component (sysid 1, MAV_COMP_ID_CAMERA) of the true vector
  copter -> deck, as angles + distance or x/y/z in BODY_FRD (the attitude the ATTITUDE messages report) or, as PX4
  takes it, the deck's position in LOCAL_NED (the reported position plus the measured vector);
- an RTK moving baseline: GPS_RTK (NED, mm; the base antenna on the deck, so the baseline runs deck -> copter).

Each is delivered latency_s after it was taken (its time_usec / time_last_baseline_ms: when taken, on the boot
clock). The camera and the RTK send either on the autopilot's links, as ArduPilot routes a component on another
port (to each link that has spoken), or on a UDP port of their own (replies to the last sender).
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass, field
from typing import Any, Callable

import numpy as np
from pymavlink.dialects.v20 import ardupilotmega as mavlink2

import landguide as lg
from firmware_sim.links import UdpLink

CAMERA_FORMATS = ("angles", "body_frd", "local_ned")
MAV_COMP_ID_CAMERA = 100
MAV_COMP_ID_GPS = 220
VISION = mavlink2.LANDING_TARGET_TYPE_VISION_FIDUCIAL


def body_to_ned(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """Body FRD to NED, ZYX Euler angles (as MAVLink's ATTITUDE)."""
    cr, sr, cp, sp, cy, sy = math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch), math.cos(yaw), \
        math.sin(yaw)
    return np.array([[cp * cy, sr * sp * cy - cr * sy, cr * sp * cy + sr * sy],
                     [cp * sy, sr * sp * sy + cr * cy, cr * sp * sy - sr * cy],
                     [-sp, sr * cp, cr * cp]])


@dataclass
class SensorConfig:
    gnss: lg.GnssErrorConfig | None = None       # the copter's reported position
    ship_gnss: lg.GnssErrorConfig | None = None  # the ship's reports
    camera: lg.CameraConfig | None = None
    camera_where: str = "autopilot"              # or udp:HOST:PORT
    camera_format: str = "angles"
    rtk: lg.RtkBaselineConfig | None = None
    rtk_where: str = "udp:127.0.0.1:0"           # or autopilot
    off: dict[str, bool] = field(default_factory=dict)  # a sensor switched off (control channel)


class OwnLink:
    """A sensor's UDP port of its own: its encoder, and what it hears (only to learn the peer's address)."""

    def __init__(self, where: str, sysid: int, compid: int) -> None:
        host, _, port = where[len("udp:"):].rpartition(":")
        if not host or not port.isdigit():
            raise ValueError(f"expected udp:HOST:PORT, got {where!r}")
        self.link = UdpLink(host, int(port))
        self.mav = mavlink2.MAVLink(self.link, srcSystem=sysid, srcComponent=compid)

    def poll(self) -> None:
        self.link.poll()


class Sensors:
    """The sensors of one firmware_sim (see the module's text). server: its Server (truth, clock, peers)."""

    def __init__(self, config: SensorConfig, seed: int) -> None:
        self.config = config
        self.gnss = lg.GnssError(config.gnss, seed * 7 + 1) if config.gnss is not None else None
        self.ship_gnss = lg.GnssError(config.ship_gnss, seed * 7 + 2) if config.ship_gnss is not None else None
        self.camera = lg.Camera(config.camera, seed * 7 + 3) if config.camera is not None else None
        self.rtk = lg.RtkBaseline(config.rtk, seed * 7 + 4) if config.rtk is not None else None
        if config.camera_format not in CAMERA_FORMATS:
            raise ValueError(f"camera format must be one of {', '.join(CAMERA_FORMATS)}, got {config.camera_format!r}")
        self.gnss_error_ned = np.zeros(3)
        self.ship_error_ned = np.zeros(3)
        self.queue: deque[tuple[float, str, Callable[[Any], None]]] = deque()  # (due, sensor, send(mav))
        self.camera_link = (OwnLink(config.camera_where, 1, MAV_COMP_ID_CAMERA)
                            if self.camera is not None and config.camera_where.startswith("udp:") else None)
        self.rtk_link = (OwnLink(config.rtk_where, 1, MAV_COMP_ID_GPS)
                         if self.rtk is not None and config.rtk_where.startswith("udp:") else None)
        self.sent = {"camera": 0, "rtk": 0}

    def links(self) -> list[tuple[str, UdpLink]]:
        return [(name, own.link) for name, own in (("camera", self.camera_link), ("rtk", self.rtk_link))
                if own is not None]

    def switch(self, name: str, on: bool) -> None:
        if name not in ("camera", "rtk", "gnss", "ship_gnss"):
            raise ValueError(f"unknown sensor {name!r}: camera, rtk, gnss or ship_gnss")
        self.config.off[name] = not on

    def on(self, name: str) -> bool:
        return not self.config.off.get(name, False)

    def state(self) -> dict[str, Any]:
        out: dict[str, Any] = {"gnss_error_ned": self.gnss_error_ned.tolist(),
                               "ship_gnss_error_ned": self.ship_error_ned.tolist(), "sensors_sent": dict(self.sent),
                               "sensors_off": sorted(k for k, v in self.config.off.items() if v)}
        if self.camera is not None:
            out["camera_status"] = self.camera.last_status.name
        if self.rtk is not None:
            out["rtk_status"] = self.rtk.last_status.name
        return out

    # ---- each physics step -------------------------------------------------------------------------------------
    def step(self, server: Any) -> None:
        """Samples what is due at the server's time from its truth, and sends what has come due."""
        t = server.t_s
        if self.gnss is not None:
            self.gnss_error_ned = np.asarray(self.gnss.sample(t)) if self.on("gnss") else np.zeros(3)
        for own in (self.camera_link, self.rtk_link):
            if own is not None:
                own.poll()
        ship, copter = server.ship, server.copter
        if ship is not None and not server.rebooting:
            rel = ship.pos_ned - copter.pos  # the deck's reference point (at ground level) from the copter's centre
            if self.camera is not None and self.on("camera") and t >= self.camera.next_sample_s:
                roll, pitch, yaw = server.attitude()
                rot = body_to_ned(roll, pitch, yaw)
                m = self.camera.sample(t, rel, rot[:, 2])
                if m is not None:
                    self.queue.append((m.received_s, "camera", self._landing_target(server, m, rot)))
            if self.rtk is not None and self.on("rtk") and t >= self.rtk.next_sample_s:
                m = self.rtk.sample(t, rel)
                if m is not None:
                    self.queue.append((m.received_s, "rtk", self._gps_rtk(server, m)))
        while self.queue and self.queue[0][0] <= t:
            _, name, send = self.queue.popleft()
            if not self.on(name):  # switched off: what was still in flight is lost too
                continue
            own = self.camera_link if name == "camera" else self.rtk_link
            if own is not None:
                send(own.mav)
            else:  # routed by the autopilot to each link that has spoken, from the sensor's component
                for peer in server.peers:
                    if peer.heard:
                        send(peer.camera if name == "camera" else peer.vehicle)
            self.sent[name] += 1

    def ship_report_error(self, t_s: float) -> np.ndarray:
        """The ship's receiver's error for a report at t_s."""
        if self.ship_gnss is not None and self.on("ship_gnss"):
            self.ship_error_ned = np.asarray(self.ship_gnss.sample(t_s))
        else:
            self.ship_error_ned = np.zeros(3)
        return self.ship_error_ned

    # ---- the messages ------------------------------------------------------------------------------------------
    def _landing_target(self, server: Any, m: Any, rot: np.ndarray) -> Callable[[Any], None]:
        rel = np.asarray(m.rel_ned_m, dtype=float)
        time_usec = int(1e6 * (m.taken_s - server.boot_s))
        fmt = self.config.camera_format
        stabilised = self.camera is not None and self.camera.config.stabilised
        if stabilised:  # a gimbal holds it level: its axes are the yaw's alone (MAV_FRAME_LOCAL_FRD)
            rot = body_to_ned(0.0, 0.0, server.attitude()[2])
        frame = mavlink2.MAV_FRAME_LOCAL_FRD if stabilised else mavlink2.MAV_FRAME_BODY_FRD
        body = rot.T @ rel
        distance = float(np.linalg.norm(rel))
        q = [1.0, 0.0, 0.0, 0.0]
        if fmt == "local_ned":  # PX4's: the deck's position in the local frame, from the EKF's position
            pos, _ = server.reported()
            x, y, z = (float(v) for v in pos + rel)
            return lambda mav: mav.landing_target_send(time_usec, 0, mavlink2.MAV_FRAME_LOCAL_NED, 0.0, 0.0, distance,
                                                       0.0, 0.0, x, y, z, q, VISION, 1)
        if fmt == "body_frd":
            x, y, z = (float(v) for v in body)
            return lambda mav: mav.landing_target_send(time_usec, 0, frame, 0.0, 0.0, distance, 0.0, 0.0, x, y, z, q,
                                                       VISION, 1)
        # angles: ArduPilot's convention (AC_PrecLand_MAVLink: the unit vector (-tan(angle_y), tan(angle_x), 1))
        angle_x = math.atan2(body[1], body[2])
        angle_y = math.atan2(-body[0], body[2])
        return lambda mav: mav.landing_target_send(time_usec, 0, frame, angle_x, angle_y,
                                                   distance, 0.0, 0.0, 0.0, 0.0, 0.0, q, VISION, 0)

    def _gps_rtk(self, server: Any, m: Any) -> Callable[[Any], None]:
        baseline_mm = [int(round(-1000.0 * v)) for v in m.rel_ned_m]  # base on the deck: deck -> copter
        taken_ms = int(1000 * (m.taken_s - server.boot_s))
        accuracy_mm = int(round(1000.0 * m.sigma_m))
        rate = int(min(255, round(self.rtk.config.rate_hz))) if self.rtk is not None else 0
        return lambda mav: mav.gps_rtk_send(taken_ms, 0, 0, 0, 0, rate, 20, 1, *baseline_mm, accuracy_mm, 1)


__all__ = ["CAMERA_FORMATS", "SensorConfig", "Sensors", "body_to_ned"]
