"""A real ground vehicle: ArduCopter SITL (instance 2, no ship) lands, flown by the bridge, on ArduRover SITL
(instance 1, MAV_SYSID 2) driving a rounded rectangle at 3 m/s, the deck being the rover's reported position on a
link of its own (`--target mavlink:URL --target-sysid 2`).

Table 3's start: the copter takes off to 20 m; the rover, armed meanwhile, starts 20 m north of it and begins to drive
(east, then left turns of 90 deg at 10 deg/s every 20 s) once the copter is above 18 m. Judged on the bridge's
touchdown figures (relative speed within 0.3 m/s, vertical too, approach azimuth and elevation within 5 deg of
zeta_des = pi/2, theta_des = pi/4, no go-around) and on both simulators' truth (SIM_STATE): where the copter touched
its ground within 0.5 m of where the rover's centre was at that moment (the copter's ground is not the rover's deck:
it does not ride on, it slides to a stop and the rover drives away, so the distance after the disarm says nothing).

Both SITLs and the 60 Hz bridge share the machine: LANDGUIDE_SITL_ROVER_SPEEDUP (default 3) sets the speedup;
LANDGUIDE_SITL_RECORD a folder to keep the flight's record in (summary.json, cycles.csv, session.tlog, rover.json);
LANDGUIDE_SITL_FLY_OPTIONS a JSON object of FlyOptions fields to try, its "landing" a [landing] table
(`{"landing": {"final_approach": {"track_kd": 0}}}`).
"""

from __future__ import annotations

import json
import math
import os
import pathlib
import statistics
import sys
import time
from typing import Any

import numpy as np
import pytest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sitl_process  # noqa: E402
from rover import ROUNDED_RECTANGLE, WEAVE, Rover, Sample, Truth, ne_m  # noqa: E402

import landguide as lg  # noqa: E402
from landguide import params, scenarios  # noqa: E402
from landguide.bridge.fly import Bridge  # noqa: E402
from landguide.bridge.options import FlyOptions  # noqa: E402
from landguide.bridge.targets import MavlinkTarget  # noqa: E402

WHY_NOT = sitl_process.missing("arducopter") or sitl_process.missing("ardurover")
pytestmark = pytest.mark.skipif(bool(WHY_NOT), reason=f"ArduPilot SITL not available: {WHY_NOT}")

# two SITLs and the bridge on 2 cores: 3 holds the 60 Hz loop, 5 misses cycles
SPEEDUP = float(os.environ.get("LANDGUIDE_SITL_ROVER_SPEEDUP", "3"))
ROVER_INSTANCE, COPTER_INSTANCE = 1, 2  # 0 and 3 are others' (the ship needs 0)
MAX_SPEED_MPS = 0.3
MAX_VERTICAL_SPEED_MPS = 0.3
# The 5 deg. Measured on the rectangle (azimuth at the box, deg): with ArduCopter's own position loop stacked
# on the bridge's (GUID_OPTIONS 0), -6.5 to +10.0 in five flights; with it off (set_guid_no_pos_xy, as here), -3.3
# to +5.3 in nine; with the fitted BootClock +2.1 to +5.2 in five, -0.3 to +3.3 in seven (2026-12-17), the integral
# loop still unwinding the last turn's offset at the box and ringing with the autopilot's lag. With final_track_kd
# 0.5/s (the default since 2026-12-17): +1.1 to +2.9 in four, elevation -3.0 to -1.4; with final_track_ki 1.2/s too,
# -1.8 to +2.9 in ten, but that integral ran away on firmware_sim's demo weave (README), so it stays at 0.6/s.
MAX_ANGLE_RAD = math.radians(5.0)
MAX_OFFSET_M = 0.5


def percentiles(values: list[float] | np.ndarray) -> dict[str, float] | None:
    if len(values) == 0:
        return None
    v = np.asarray(values, dtype=float)
    return {"p50": round(float(np.percentile(v, 50)), 4), "p95": round(float(np.percentile(v, 95)), 4),
            "max": round(float(np.max(np.abs(v))), 4)}


def contact(copter: Truth, after_wall_s: float) -> Sample | None:
    """The copter's truth when it touched its ground: the first sample after after_wall_s back at the height it
    took off from (SITL's copter then slides to a stop over about 0.15 s: its rest is not where it touched)."""
    ground = copter.samples[0].alt_m
    for s in copter.samples:
        if s.wall_s > after_wall_s and s.alt_m - ground < 0.02:
            return s
    return None


def rover_figures(rover: Rover, bridge: Bridge, target: MavlinkTarget) -> dict[str, Any]:
    """The rover as reported and as the bridge's estimator saw it, against the truth."""
    drive = rover.drive
    reports = [r for r in rover.reports if r.wall_s > drive.start_wall_s]
    lat0, lon0 = rover.samples[0].lat_deg, rover.samples[0].lon_deg
    along, across, slip = [], [], []
    for r in reports:
        speed = math.hypot(*r.vel_ne)
        if speed < 1.0:
            continue
        n, e = ne_m(r.lat_deg, r.lon_deg, lat0, lon0)
        tn, te = ne_m(*rover.at(r.wall_s), lat0, lon0)
        un, ue = r.vel_ne[0] / speed, r.vel_ne[1] / speed
        along.append((n - tn) * un + (e - te) * ue)  # > 0: the EKF's report is ahead of the truth of its instant
        across.append(-(n - tn) * ue + (e - te) * un)
        if r.hdg_rad is not None:
            slip.append(math.degrees(math.remainder(r.hdg_rad - math.atan2(r.vel_ne[1], r.vel_ne[0]), 2 * math.pi)))
    out: dict[str, Any] = {
        "drive": {k: v for k, v in vars(drive).items() if k != "refusals"},
        "report_ahead_of_truth_m": percentiles(along),
        "report_ahead_s_p50": round(statistics.median(along) / rover.speed_mps, 4) if along else None,
        "report_across_track_m": percentiles(across),
        "hdg_minus_course_deg": percentiles(slip),
        "rover_clock_ratio": rover.clock_ratio(drive.start_wall_s),
        "bridge_link": {"rate_seen_hz": target.rate_seen_hz, "rate_requests": target.rate_requests,
                        "rate_ack": target.rate_ack, "boot_clock_offset_s": target.clock.offset_s},
    }
    # The estimator's deck against the truth at each cycle's time, in the copter's local frame.
    rows = bridge.record.table()
    if len(rows) and bridge.link.frame is not None:
        from landguide.bridge.record import CYCLE_COLUMNS

        col = {n: i for i, n in enumerate(CYCLE_COLUMNS)}
        err, v_err, a_err, w_est = [], [], [], []
        truth_w = []
        ages = rows[:, col["target_age_s"]]
        for row in rows[::6]:
            wall = bridge.clock.wall(bridge.start_s + row[col["t_s"]])
            if wall > rover.samples[-1].wall_s:
                break
            tn, te = bridge.link.frame.to_local(*rover.at(wall))
            err.append(math.hypot(row[col["target_north_m"]] - tn, row[col["target_east_m"]] - te))
            near = min(rover.samples, key=lambda s: abs(s.wall_s - wall))
            speed = math.hypot(*near.vel_ned[:2])
            v_err.append(row[col["v_t"]] - speed)
            if speed > 1.0:
                a_err.append(math.degrees(math.remainder(row[col["alpha_t"]] - math.atan2(near.vel_ned[1],
                                                                                          near.vel_ned[0]),
                                                         2 * math.pi)))
            w_est.append(math.degrees(row[col["alpha_t_dot"]]))
        # the truth's turn rate: the course's rate over 0.4 s windows
        s = rover.samples
        for a, b in zip(s, s[10:]):
            if a.wall_s > drive.start_wall_s and math.hypot(*a.vel_ned[:2]) > 1:
                dc = math.remainder(math.atan2(b.vel_ned[1], b.vel_ned[0]) - math.atan2(a.vel_ned[1], a.vel_ned[0]),
                                    2 * math.pi)
                truth_w.append(math.degrees(dc) / ((b.wall_s - a.wall_s) * rover.speedup))
        out["estimator"] = {"position_error_m": percentiles(err), "v_t_error_mps": percentiles(v_err),
                            "alpha_t_error_deg": percentiles(a_err), "alpha_t_dot_deg_s": percentiles(w_est),
                            "truth_turn_rate_deg_s": percentiles(truth_w), "target_age_s": percentiles(ages)}
    return out


def write_truth(path: pathlib.Path, rover: Rover, copter: Truth, engage_wall: float, bridge: Bridge) -> None:
    """Both simulators' truth on the copter's local frame, at the copter's samples: t_s (simulated, from the
    engagement), copter north, east, height, velocity; the rover's north, east there."""
    frame = bridge.link.frame
    if frame is None or not copter.samples or not rover.samples:
        return
    ground = copter.samples[0].alt_m
    lines = ["t_s,copter_n,copter_e,copter_h,copter_vn,copter_ve,copter_vd,rover_n,rover_e"]
    for s in copter.samples:
        cn, ce = frame.to_local(s.lat_deg, s.lon_deg)
        rn, re = frame.to_local(*rover.at(s.wall_s))
        lines.append(f"{(s.wall_s - engage_wall) * rover.speedup:.3f},{cn:.3f},{ce:.3f},{s.alt_m - ground:.3f},"
                     f"{s.vel_ned[0]:.3f},{s.vel_ned[1]:.3f},{s.vel_ned[2]:.3f},{rn:.3f},{re:.3f}")
    path.write_text("\n".join(lines) + "\n")


# The route of the issue: straight legs and 90 deg turns at 10 deg/s. The weave (6 s legs alternating +-10 deg/s,
# rover.WEAVE) is not held to the touchdown figures yet: the deck frame's turn reversals every 6 s leave the final
# approach degrees off (measured before final_lead_s and set_guid_no_pos_xy: azimuth -17 to +10 deg, elevation up to
# 6 deg; with them, two flights: azimuth -8.1 and -3.3 deg, elevation +5.8 and +1.8 deg, 0.18 m/s; it lands).
# `LANDGUIDE_SITL_ROVER_ROUTES=rectangle,weave` flies it too.
ROUTES = {name: {"rectangle": ROUNDED_RECTANGLE, "weave": WEAVE}[name]
          for name in os.environ.get("LANDGUIDE_SITL_ROVER_ROUTES", "rectangle").split(",")}


@pytest.mark.parametrize("route", list(ROUTES))
def test_lands_on_a_driving_ardurover(tmp_path: pathlib.Path, route: str) -> None:
    wall0 = time.monotonic()
    keep = os.environ.get("LANDGUIDE_SITL_RECORD")
    record = pathlib.Path(keep) / route if keep else tmp_path / "flight"
    copter_truth: Truth | None = None

    def copter_up() -> bool:
        return (copter_truth is not None and len(copter_truth.samples) > 0
                and copter_truth.samples[-1].alt_m - copter_truth.samples[0].alt_m > 18.0)

    rover = Rover(speedup=SPEEDUP, instance=ROVER_INSTANCE, route=ROUTES[route], start=copter_up)
    copter = bridge = None
    try:
        copter = sitl_process.Sitl("arducopter", instance=COPTER_INSTANCE, speedup=SPEEDUP)
        config = scenarios.builtin("paper-sitl-circle").config.guidance
        config.zeta_des, config.theta_des = math.pi / 2, math.pi / 4
        tried = json.loads(os.environ.get("LANDGUIDE_SITL_FLY_OPTIONS", "{}"))
        landing = lg.LandingConfig(guidance=config)
        params.set_fields(landing, tried.pop("landing", {}), "landing", skip=("guidance",))
        options = FlyOptions(connect=copter.url, target=f"mavlink:{rover.target_url}", target_sysid=rover.sysid,
                             takeoff=20.0, speedup=SPEEDUP, set_guid_timeout=0.5, set_guid_no_pos_xy=True,
                             landing=landing, record=str(record), figures=False, timeout_s=240.0, **tried)
        bridge = Bridge(options)  # its link boots the copter (SITL waits for SERIAL0)
        copter_truth = Truth(copter.url_serial2, sysid=1, speedup=SPEEDUP, name="copter")
        result = bridge.fly()
        end_wall = time.monotonic()
        time.sleep(2.0 / SPEEDUP)  # the truth of the last moments
        rover.stop_driving()
        rover.check()
        copter_truth.check()
        rover.stop_reading()
        copter_truth.stop_reading()
        clocks = {"rover_link": rover.restamp(), "copter_link": copter_truth.restamp()}
        target = bridge.target
        assert isinstance(target, MavlinkTarget)
        s = result.summary
        # The truth: where the copter came to rest against where the rover's centre was when it touched down.
        engage_wall = bridge.clock.wall(bridge.start_s)
        figures: dict[str, Any] = {"speedup": SPEEDUP, "flight_wall_s": round(end_wall - wall0, 1),
                                   "copter_clock_ratio": copter_truth.clock_ratio(engage_wall),
                                   "truth_clocks": clocks,
                                   **rover_figures(rover, bridge, target)}
        touch = contact(copter_truth, engage_wall) if result.landed else None
        if touch is not None:
            lat0, lon0 = touch.lat_deg, touch.lon_deg
            figures["offset_at_contact_m"] = math.hypot(*ne_m(*rover.at(touch.wall_s), lat0, lon0))
            figures["copter_speed_at_contact_mps"] = math.hypot(*touch.vel_ned[:2])
            rest = copter_truth.samples[-1]
            figures["slide_after_contact_m"] = math.hypot(*ne_m(rest.lat_deg, rest.lon_deg, lat0, lon0))
            disarms = [w for w, armed in copter_truth.armed_changes if not armed and w > engage_wall]
            if disarms:
                figures["contact_to_disarm_s"] = (disarms[0] - touch.wall_s) * SPEEDUP
        figures["copter_texts"] = [[round((w - engage_wall) * SPEEDUP, 2), t] for w, t in copter_truth.texts
                                   if w > engage_wall][-10:]
        record.mkdir(parents=True, exist_ok=True)
        write_truth(record / "truth.csv", rover, copter_truth, engage_wall, bridge)
        (record / "rover.json").write_text(json.dumps(figures, indent=2, default=str) + "\n")
        print(json.dumps({k: s.get(k) for k in ("landed", "reason", "time_s", "relative_speed_mps",
                                                "relative_vertical_speed_mps", "zeta_error_rad", "theta_rad",
                                                "go_arounds", "loop_timing")}, indent=2))
        print(json.dumps(figures, indent=2, default=str))

        # The rover's telemetry on the bridge's link came at the rate asked for.
        assert target.rate_seen_hz >= 8.0, figures["bridge_link"]
        assert result.landed, (result.reason, s["events"])
        assert s["go_arounds"] == 0, s["events"]
        assert s["relative_speed_mps"] < MAX_SPEED_MPS, s["relative_speed_mps"]
        assert s["relative_vertical_speed_mps"] < MAX_VERTICAL_SPEED_MPS, s["relative_vertical_speed_mps"]
        assert abs(s["zeta_error_rad"]) < MAX_ANGLE_RAD, math.degrees(s["zeta_error_rad"])
        assert abs(s["theta_rad"] - config.theta_des) < MAX_ANGLE_RAD, math.degrees(s["theta_rad"])
        assert touch is not None, "no contact with the ground seen in the copter's truth"
        assert figures["offset_at_contact_m"] < MAX_OFFSET_M, figures["offset_at_contact_m"]
        assert s["setpoint_echo"]["mismatches"] == 0 and s["setpoint_echo"]["matched"] > 100, s["setpoint_echo"]
    finally:
        if bridge is not None:
            bridge.close()
        if copter_truth is not None:
            copter_truth.close()
        if copter is not None:
            copter.stop()
        rover.close()
