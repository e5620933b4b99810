"""The bridge's options: the link's, the clock's, the take-off's, the failsafes on the link and the record's, each
declared once here (its name, default, unit, range and doc; `landguide.params.option`), and the landing it flies,
which is the core's one LandingConfig (its parameters declared in the core's tables). The command line's flags of
`landguide fly` are made from this table (--name, - for _) and from the core's (--landing.KEY, --guidance.KEY)."""

from __future__ import annotations

import copy
import math
import os
from dataclasses import dataclass, field, fields
from typing import Any, TextIO

import landguide as lg
from landguide.params import ParamError, check_option, core_option, option, options_of

# The modes the vehicle may be handed back in (ArduCopter's names; each dialect maps them to its own modes).
HAND_BACK_MODES = ("LOITER", "BRAKE", "RTL", "LAND")


@dataclass
class FlyOptions:
    """What `landguide fly` is told: the link's own options, and the landing (the core's LandingConfig)."""

    # the link
    connect: str = option("tcp:127.0.0.1:5760", doc="the autopilot's link: a pymavlink connection string "
                                                    "(tcp:HOST:PORT, udpin:0.0.0.0:14550, /dev/ttyACM0,921600)")
    autopilot: str = option("auto", doc="the autopilot's dialect: auto (PX4 when its HEARTBEAT says "
                                        "MAV_AUTOPILOT_PX4, else ArduPilot), ardupilot, px4",
                            choices=("auto", "ardupilot", "px4"))
    autopilot_sysid: int = option(0, doc="the autopilot to fly, by MAVLink system id (0: the one that answers; two "
                                         "that answer are refused by name)", low=0, high=255)
    source_system: int = option(1, doc="the bridge's MAVLink system id", low=1, high=255)
    source_component: int = option(191, doc="its component id (191: an onboard computer)", low=1, high=255)
    signing_key: str | None = option(None, doc="MAVLink2 signing key, 64 hex digits", kind="hex")
    rate_hz: float = option(60.0, "Hz", "the guidance loop's rate", low=0.0, high=1000.0, low_open=True)
    speedup: float = option(1.0, "", "the autopilot simulator's speedup (firmware_sim, SITL): the bridge's clock runs "
                                     "as fast", low=0.01, high=1000.0)
    realtime_priority: int = option(0, "", "the loop under Linux SCHED_FIFO at this priority (0: the normal "
                                           "scheduler; needs root or CAP_SYS_NICE)", low=0, high=99)
    # the ground vehicle
    target: str = option("mavlink", doc="the ground vehicle: mavlink (a system on this link), mavlink:URL (on a "
                                        "second link), scenario:NAME (simulated in-process), udp:[HOST:]PORT[@SENDER] "
                                        "(JSON datagrams)")
    target_sysid: int = option(17, doc="the vehicle's MAVLink system id (17: SITL's ship)", low=1, high=255)
    target_offset_m: tuple[float, float] = option((20.0, 0.0), "m", "scenario target: its start N,E from the local "
                                                                    "origin", kind="pair")
    target_rate_hz: float = option(10.0, "Hz", "scenario target: its report rate", low=0.0, high=100.0,
                                   low_open=True)
    # the relative sources (bridge/relative.py): each '' (none), 'link' (on the autopilot's link) or a URL of its own
    landing_target: str = option("", doc="LANDING_TARGET of a camera or IR beacon, a relative fix: link (another "
                                         "component's on the autopilot's link, e.g. MAV_COMP_ID_CAMERA, routed by "
                                         "the autopilot) or a pymavlink URL of its own (udpout:HOST:PORT)")
    landing_target_sysid: int = option(0, doc="LANDING_TARGET only from this system (0: any)", low=0, high=255)
    landing_target_compid: int = option(0, doc="LANDING_TARGET only from this component (0: any but the "
                                               "autopilot's, whose own is its estimate, not a measurement)",
                                        low=0, high=255)
    # a camera's noise and latency: the simulated camera's (lg.CameraConfig) unless told
    landing_target_sigma_m: float = core_option(lg.CameraConfig, "noise_sigma_m",
                                                "LANDING_TARGET's 1-sigma position error at zero range")
    landing_target_sigma_per_m: float = core_option(lg.CameraConfig, "noise_per_m",
                                                    "... and its growth with the target's distance")
    landing_target_latency_s: float = core_option(lg.CameraConfig, "latency_s",
                                                  "the camera's latency, frame to message (ArduPilot's PLND_LAG): a "
                                                  "LANDING_TARGET is that much older than sent")
    rtk: str = option("", doc="GPS_RTK / GPS2_RTK moving baseline (NED) of an RTK receiver pair, deck and UAV, a "
                              "relative fix: link (on the autopilot's link) or a pymavlink URL of its own")
    rtk_sysid: int = option(0, doc="GPS_RTK only from this system (0: any)", low=0, high=255)
    rtk_base: str = option("deck", doc="where the moving base antenna is (the baseline runs from it to the rover's)",
                           choices=("deck", "uav"))
    rtk_sigma_m: float = core_option(lg.RtkBaselineConfig, "sigma_m", "the baseline's 1-sigma when GPS_RTK's "
                                                                      "accuracy is 0")
    rtk_latency_s: float = core_option(lg.RtkBaselineConfig, "latency_s", "the RTK pair's latency, epoch to message: a "
                                                                          "GPS_RTK is that much older than sent")
    rtk_fixed_only: bool = option(True, doc="refuse a baseline with more than one integer ambiguity hypothesis "
                                            "(a float solution)")
    relative_max_range_m: float = option(100.0, "m", "a relative fix farther than this is refused", low=0.0,
                                         high=10000.0, low_open=True)
    # the ground station on the link
    gcs_text: bool = option(True, doc="STATUSTEXT to the ground station at each transition (state and reason)")
    gcs_values_hz: float = option(4.0, "Hz", "NAMED_VALUE_FLOAT key figures to the ground station at this rate "
                                             "(0: none)", low=0.0, high=50.0)
    # the flight
    takeoff: float | None = option(None, "m", "GUIDED, arm and take off to this height first", low=1.0,
                                   high=1000.0)
    engage: bool = option(False, doc="engage a vehicle already flying in GUIDED, where it is")
    finish_mode: str = option("disarm", doc="disarm: match the deck and disarm on contact; land: switch to LAND at "
                                            "the box", choices=("disarm", "land"))
    hand_back: str = option("LOITER", doc="the mode control is handed back in (PX4: LOITER and BRAKE are "
                                          "AUTO.LOITER, RTL AUTO.RTL, LAND AUTO.LAND)", choices=HAND_BACK_MODES)
    autopilot_reach: bool = core_option(lg.LandingSimConfig, "autopilot_reach")
    set_guid_timeout: float | None = option(None, "s", "consent to set GUID_TIMEOUT (PX4: COM_OF_LOSS_T) to this for "
                                                       "the flight (checked and reported otherwise)", low=0.1,
                                            high=5.0)
    set_guid_no_pos_xy: bool = option(False, doc="consent to set GUID_OPTIONS bit 4 (Do not stabilize PositionXY) for "
                                                 "the flight, restored after")
    arm_timeout_s: float = option(120.0, "s", "--takeoff: keep trying to arm this long", low=0.0, low_open=True)
    timeout_s: float = option(300.0, "s", "the guidance's time limit", low=0.0, low_open=True)
    # the failsafes on the link
    stale_uav_s: float = option(0.5, "s", "no LOCAL_POSITION_NED for this long: stop commanding", low=0.0,
                                low_open=True)
    link_lost_s: float = option(3.0, "s", "no HEARTBEAT for this long: the link is lost", low=0.0, low_open=True)
    reconnect_timeout_s: float = option(15.0, "s", "no UAV data back within this: the guidance ends ...", low=0.0,
                                        low_open=True)
    hand_back_window_s: float = option(120.0, "s", "... and the vehicle is handed back if the link returns within "
                                                   "this (so is one whose hand-back found the link down)", low=0.0,
                                       low_open=True)
    fence_radius_m: float = option(1000.0, "m", "the geofence, horizontally around where the guidance engaged",
                                   low=0.0, low_open=True)
    fence_alt_max_m: float = option(100.0, "m", "the geofence's ceiling above the local origin", low=0.0,
                                    low_open=True)
    # the record
    record: str | None = option(None, doc="the flight's record goes into this folder (session.tlog, cycles.csv, "
                                          "summary.json, figures/)")
    figures: bool = option(True, doc="draw the record's figures")
    # the landing itself: the core's, declared in its tables (--landing.KEY, --guidance.KEY)
    landing: lg.LandingConfig = field(default_factory=lg.LandingConfig)
    status: TextIO | None = field(default=None)  # the live one-line status (sys.stderr from the command line)

    def check(self) -> None:
        """Raises ValueError naming the first option out of its range, or the landing's first bad field."""
        try:
            for name, meta, _default in options_of(FlyOptions):
                check_option(name, meta, getattr(self, name))
            for f in fields(FlyOptions):  # an int option's value is an integer
                value = getattr(self, f.name)
                if f.type == "int" and (isinstance(value, bool) or not isinstance(value, int)):
                    raise ParamError(f"must be an integer, got {value!r}", f.name)
            if self.takeoff is not None and not self.takeoff <= self.fence_alt_max_m:
                raise ParamError(f"must be at most fence_alt_max_m ({self.fence_alt_max_m:g} m), got {self.takeoff}",
                                 "takeoff")
            if self.takeoff is not None and self.engage:
                raise ParamError("takeoff and engage exclude each other", "engage")
            if self.realtime_priority and not hasattr(os, "sched_setscheduler"):
                raise ParamError("needs Linux's SCHED_FIFO, which this system does not have", "realtime_priority")
            if self.signing_key is not None and len(self.signing_key_bytes()) != 32:
                raise ParamError("must be 32 bytes (64 hex digits)", "signing_key")
            north, east = self.target_offset_m
            if not (math.isfinite(north) and math.isfinite(east)):
                raise ParamError(f"must be finite, got {self.target_offset_m}", "target_offset_m")
        except ParamError as err:
            raise ValueError(str(err)) from None
        check = lg.validate_landing_config(self.landing)
        if check.code != lg.Result.Ok:
            where = check.field if check.field.startswith("guidance.") else f"landing.{check.field}"
            raise ValueError(f"{where}: {check.message}")

    def signing_key_bytes(self) -> bytes:
        """The signing key as bytes (ValueError for hex that is not)."""
        try:
            return bytes.fromhex(self.signing_key or "")
        except ValueError:
            raise ValueError("signing_key: must be 64 hex digits") from None

    def landing_config(self) -> lg.LandingConfig:
        """The landing the bridge flies: the options' LandingConfig, its integration step the loop's period."""
        config = copy.copy(self.landing)
        config.control_period_s = 1.0 / self.rate_hz
        return config


def describe(options: FlyOptions) -> dict[str, Any]:
    """The options as the record writes them (the landing's by its table)."""
    from landguide import params

    out: dict[str, Any] = {name: getattr(options, name) for name, _meta, _default in options_of(FlyOptions)
                           if name != "signing_key"}
    out["landing"] = params.as_dict(options.landing)
    return out


__all__ = ["HAND_BACK_MODES", "FlyOptions", "describe"]
