"""python -m firmware_sim: start a simulated ArduCopter (GUIDED) with a ground vehicle."""

from __future__ import annotations

import argparse
import math
import sys

import numpy as np

import landguide as lg

from firmware_sim.links import SerialLink, TcpServerLink, UdpLink
from firmware_sim.sensors import CAMERA_FORMATS, SensorConfig
from firmware_sim.server import Config, Faults, Server, parse_pair
from firmware_sim.ship import GroundVehicle


def host_port(text: str) -> tuple[str, int]:
    host, _, port = text.rpartition(":")
    if not host or not port.isdigit():
        raise argparse.ArgumentTypeError(f"expected HOST:PORT, got {text!r}")
    return host, int(port)


# The numeric flags' ranges (the control channel's own: docs/firmware_sim.md); speedup and the rate must be > 0.
FLAG_BOUNDS = {"speedup": (1e-3, 1000.0), "ekf_delay_s": (0.0, 3600.0), "ship_rate_hz": (0.1, 100.0),
               "gps_noise_m": (0.0, 1000.0), "gps_latency_ms": (0.0, 3.6e6), "loss": (0.0, 1.0),
               "latency_ms": (0.0, 3.6e6), "corrupt": (0.0, 1.0), "duration_s": (0.0, 1e9),
               "wind_turb": (0.0, 20.0)}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m firmware_sim", description=__doc__)
    p.add_argument("--tcp", type=host_port, action="append", default=[],
                   help="TCP server HOST:PORT (default 127.0.0.1:5760 when no link given); repeatable, one link each "
                        "(SITL's SERIAL0, 1, 2: a ground station beside the bridge)")
    p.add_argument("--udp", type=host_port, help="UDP HOST:PORT to listen on (replies to the last sender)")
    p.add_argument("--serial", help="serial device, or 'pty' for a pseudo-terminal pair (its device is printed)")
    p.add_argument("--baud", type=int, default=57600, help="serial baud rate; its byte budget is enforced")
    p.add_argument("--speedup", type=float, default=1.0, help="simulated time per wall time (SITL's --speedup)")
    p.add_argument("--seed", type=int, default=0, help="seed of the noise and the faults")
    p.add_argument("--ekf-delay-s", type=float, default=5.0,
                   help="simulated seconds from boot until the EKF has a position and arming is allowed (SITL: ~42)")
    p.add_argument("--home", default="-35.363261,149.165230,584,353", help="LAT,LON,ALT_M,YAW_DEG of home")
    p.add_argument("--target", help="ground vehicle: a landguide scenario (built-in name or TOML file) whose target "
                                    "it drives; default: SITL's ship, 3 m/s on a 1000 m circle")
    p.add_argument("--target-offset-m", default="30,0", help="N,E start of the ground vehicle from home, m")
    p.add_argument("--no-ship", action="store_true", help="no ground vehicle")
    p.add_argument("--ship-sysid", type=int, default=17)
    p.add_argument("--ship-rate-hz", type=float, default=5.0, help="rate of its GLOBAL_POSITION_INT and ATTITUDE")
    p.add_argument("--follow-target", action="store_true", help="it also sends FOLLOW_TARGET")
    p.add_argument("--wind", default="0,0", help="wind N,E in m/s, where it blows to: SIM_WIND_SPD and SIM_WIND_DIR at "
                                               "boot (SITL's profile: full strength at SIM_WIND_T_ALT 60 m, less below)")
    p.add_argument("--wind-turb", type=float, default=0.0, help="SIM_WIND_TURB at boot, m/s: SITL's turbulence")
    p.add_argument("--gps-noise-m", type=float, default=0.0, help="1-sigma of the reported position's random walk")
    p.add_argument("--gps-latency-ms", type=float, default=0.0, help="age of the reported position")
    p.add_argument("--loss", type=float, default=0.0, help="fraction of outgoing messages dropped")
    p.add_argument("--latency-ms", type=float, default=0.0, help="added latency of outgoing messages")
    p.add_argument("--corrupt", type=float, default=0.0, help="fraction of outgoing messages with a byte flipped")
    p.add_argument("--link-outage", metavar="START,DURATION", action="append", default=[],
                   help="no traffic in or out from START for DURATION simulated seconds (repeatable)")
    p.add_argument("--target-outage", metavar="START,DURATION", action="append", default=[],
                   help="no ground-vehicle messages from START for DURATION simulated seconds (repeatable)")
    p.add_argument("--gps-glitch", metavar="T,NORTH,EAST", action="append", default=[],
                   help="at simulated time T the reported position jumps by NORTH,EAST m (repeatable)")
    p.add_argument("--reboot-at", metavar="T", type=float, action="append", default=[],
                   help="reboot at simulated time T (repeatable)")
    p.add_argument("--signing-key", help="MAVLink2 signing key, 64 hex digits: unsigned messages are then rejected")
    p.add_argument("--control", type=host_port, help="JSON-lines control channel HOST:PORT for tests")
    g = p.add_argument_group("sensors", "computed from the truth with the core's models (docs/firmware_sim.md)")
    g.add_argument("--camera", metavar="WHERE", help="a downward camera's LANDING_TARGET: 'autopilot' (from "
                                                     "component 100 on the autopilot's links, as routed) or "
                                                     "udp:HOST:PORT (a port of its own)")
    g.add_argument("--camera-format", choices=CAMERA_FORMATS, default="angles",
                   help="angles + distance or x/y/z in BODY_FRD (ArduPilot's), or the deck's position in LOCAL_NED "
                        "(PX4's)")
    g.add_argument("--rtk", metavar="WHERE", help="an RTK moving baseline's GPS_RTK (base on the deck): 'autopilot' "
                                                  "or udp:HOST:PORT")
    from landguide import params

    sections = [params.Section("gnss", lg.GnssErrorConfig.table()),
                params.Section("ship_gnss", lg.GnssErrorConfig.table()),
                params.Section("camera", lg.CameraConfig.table()), params.Section("rtk", lg.RtkBaselineConfig.table())]
    params.add_flags(p, sections, scenario=False)
    p.add_argument("--duration-s", type=float, help="exit after this many wall seconds")
    a = p.parse_args(argv)
    for name, (low, high) in FLAG_BOUNDS.items():  # refused by name: a NaN or an absurd value would fly on silently
        value = getattr(a, name)
        if value is not None and not (math.isfinite(value) and low <= value <= high):
            p.error(f"--{name.replace('_', '-')} must be within [{low:g}, {high:g}], got {value}")

    sensors = None
    given = params.overrides(a)
    if given or a.camera or a.rtk:
        configs: dict[str, object] = {"gnss": lg.GnssErrorConfig(), "ship_gnss": lg.GnssErrorConfig(),
                                      "camera": lg.CameraConfig(), "rtk": lg.RtkBaselineConfig()}
        try:
            for key, config in configs.items():
                params.set_fields(config, given.get(key, {}), key)
        except params.ParamError as err:
            p.error(str(err))
        validate = {"gnss": lg.validate_gnss_error_config, "ship_gnss": lg.validate_gnss_error_config,
                    "camera": lg.validate_camera_config, "rtk": lg.validate_rtk_baseline_config}
        for key, config in configs.items():
            check = validate[key](config)
            if check.code != lg.Result.Ok:
                p.error(f"--{key}.{check.field}: {check.message}")
        for flag, where in (("--camera", a.camera), ("--rtk", a.rtk)):
            if where is not None and where != "autopilot" and not where.startswith("udp:"):
                p.error(f"{flag} must be autopilot or udp:HOST:PORT, got {where!r}")
        sensors = SensorConfig(gnss=configs["gnss"], ship_gnss=configs["ship_gnss"],  # type: ignore[arg-type]
                               camera=configs["camera"] if a.camera else None,  # type: ignore[arg-type]
                               camera_where=a.camera or "autopilot", camera_format=a.camera_format,
                               rtk=configs["rtk"] if a.rtk else None,  # type: ignore[arg-type]
                               rtk_where=a.rtk or "autopilot")
    links = []
    for host, port in a.tcp or ([] if (a.udp or a.serial) else [("127.0.0.1", 5760)]):
        links.append(TcpServerLink(host, port))
    if a.udp:
        links.append(UdpLink(*a.udp))
    if a.serial:
        links.append(SerialLink(a.serial, a.baud))
    key = None
    if a.signing_key:
        try:
            key = bytes.fromhex(a.signing_key)
        except ValueError:
            key = b""
        if len(key) != 32:
            p.error("--signing-key must be 64 hex digits (32 bytes)")
    lat, lon, alt, yaw = (float(x) for x in a.home.split(","))
    ship = None
    if not a.no_ship:
        offset = parse_pair(a.target_offset_m, "--target-offset-m")
        if a.target:
            from landguide import scenarios

            scenario = scenarios.builtin_or_file(a.target)
            ship = GroundVehicle(scenario.config.target, offset)
        else:
            ship = GroundVehicle.sitl_ship(offset_ned=offset)
    wind = parse_pair(a.wind, "--wind")
    if not all(math.isfinite(w) and abs(w) <= 100.0 for w in wind):
        p.error(f"--wind must be two numbers N,E within [-100, 100] m/s, got {a.wind}")
    config = Config(links=links, speedup=a.speedup, seed=a.seed, ekf_delay_s=a.ekf_delay_s, home=(lat, lon, alt, yaw),
                    ground_vehicle=ship, ship_sysid=a.ship_sysid, ship_rate_hz=a.ship_rate_hz,
                    follow_target=a.follow_target, wind_ned=np.array([wind[0], wind[1], 0.0]),
                    wind_turb_mps=a.wind_turb,
                    gps_noise_m=a.gps_noise_m, gps_latency_ms=a.gps_latency_ms, signing_key=key, control=a.control,
                    duration_s=a.duration_s, faults=Faults(loss=a.loss, latency_ms=a.latency_ms, corrupt=a.corrupt),
                    sensors=sensors)
    for text in a.link_outage:
        start, duration = parse_pair(text, "--link-outage")
        config.scheduled.append((start, {"cmd": "link_outage", "duration_s": duration}))
    for text in a.target_outage:
        start, duration = parse_pair(text, "--target-outage")
        config.scheduled.append((start, {"cmd": "target_outage", "duration_s": duration}))
    for text in a.gps_glitch:
        try:
            t, north, east = (float(x) for x in text.split(","))
        except ValueError:
            p.error(f"--gps-glitch takes T,NORTH,EAST, got {text!r}")
        config.scheduled.append((t, {"cmd": "gps_glitch", "north_m": north, "east_m": east}))
    for t in a.reboot_at:
        config.scheduled.append((t, {"cmd": "reboot"}))
    config.scheduled.sort(key=lambda item: item[0])
    server = Server(config)
    try:
        server.run()
    except KeyboardInterrupt:
        pass
    finally:
        for link in links:
            link.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
