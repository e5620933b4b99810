"""Landings on firmware_sim with GNSS as it is: a Gauss-Markov bias on the copter's reported position and on the
deck's reports (1.5 m per axis each, a minute's time constant: two standalone receivers), so the deck's absolute
fixes are off by their difference in the UAV's frame, and a relative source fused with them (the core's camera
model's LANDING_TARGET, or an RTK moving baseline), the bias between the receivers estimated. Judged on firmware_sim's
truth: the UAV at rest on the deck within 0.25 m of its centre (the campaign holds the issue's p95 of 0.15 m,
tests/python/test_gnss_campaign.py; one flight is held to the tail: p99 0.135 m there). And a ground station on another link of the autopilot
receives the landing's STATUSTEXT and NAMED_VALUE_FLOAT, routed by it; the relative fix lost in the final approach
gives the RelativeFixLost go-around."""

from __future__ import annotations

import math
import socket
import threading
import time

import numpy as np
from pymavlink import mavutil

import landguide as lg

TARGET = "paper-sitl-straight"
SEED = ("--seed", "3")  # a draw whose biases differ by more than a metre (asserted: the test tests something)
# GNSS as it is (the scenario landing-circle-gnss's receivers): a wandering 1.5 m bias each (Gauss-Markov, 60 s,
# carrier-smoothed over 10 s), the deck's fixes with 0.2 m of white noise, the UAV's telemetry its EKF's
BIASES = ("--gnss.bias_sigma_m", "1.5", "--gnss.smoothing_tau_s", "10", "--ship_gnss.bias_sigma_m", "1.5",
          "--ship_gnss.smoothing_tau_s", "10", "--ship_gnss.white_sigma_m", "0.2", *SEED)
# beta's sigma 1.5 * sqrt(2), the receivers' relative error; the deck's fixes' own noise; the deck's motion noise
# between the core's defaults (a rover's sharp turns: the 25 Hz fixes' noise flew into the line, LostLine) and the
# ship scenario's 0.02 (too stiff to follow the deck in the UAV's frame, which wanders with the UAV's receiver:
# 0.23 m off at contact)
LANDING = {"estimator": {"bias_sigma_m": 2.1, "pos_sigma_m": 0.2, "accel_noise": 0.05, "turn_snap_noise": 0.05,
                         "drift_sigma_mps": 0.057, "drift_tau_s": 10.0}}  # u: the scenario's, the UAV frame's drift
MAX_OFFSET_M = 0.25


def free_udp_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def contact_offset(flight) -> float:  # type: ignore[no-untyped-def]
    """The UAV's true distance from the deck's centre, at rest on it after the disarm (firmware_sim's truth)."""
    state = flight.final_state
    assert not state["armed"] and state["on_ground"], state
    return math.dist(state["pos_ned"][:2], state["ship_pos_ned"][:2])


def true_bias(flight) -> np.ndarray:  # type: ignore[no-untyped-def]
    """beta, the deck receiver's error minus the UAV's (NE), at the end."""
    s = flight.final_state
    return np.array(s["ship_gnss_error_ned"][:2]) - np.array(s["gnss_error_ned"][:2])


def assert_relative_landing(flight, source_kind: str) -> None:  # type: ignore[no-untyped-def]
    s = flight.summary
    assert flight.result.landed, (flight.result.reason, s["events"])
    beta = true_bias(flight)
    assert np.linalg.norm(beta) > 1.0, beta  # without the relative fixes the deck would be that far off
    offset = contact_offset(flight)
    print(f"contact offset with {source_kind}: {offset:.3f} m (|beta| {np.linalg.norm(beta):.3f} m, estimated "
          f"{math.hypot(s['relative']['bias_north_m'], s['relative']['bias_east_m']):.3f} m)")
    assert offset < MAX_OFFSET_M, (offset, beta, s["relative"])
    rel = s["relative"]
    assert rel["used"] > 20, rel
    (source,) = rel["sources"]
    assert source["source"].startswith(source_kind) and source["fixes"] >= rel["used"]
    # the estimated bias, the filter's beta, near the truth's at the end (the truth's own read carries the deck's
    # 0.2 m of white noise): beta wanders 0.4 m/sqrt(s) and is seen through the deck's 5 Hz noisy fixes, so the
    # estimate lags it by up to a metre (measured 0.3-1.0 m), against a beta of 2-4 m
    assert math.hypot(rel["bias_north_m"] - beta[0], rel["bias_east_m"] - beta[1]) < 0.4 * np.linalg.norm(beta), \
        (rel, beta)


# The camera: the core's Camera on a gimbal (its axis held down, so the deck stays in its 60-degree cone through the
# final approach's tilts; it then reports in MAV_FRAME_LOCAL_FRD), a nested marker seen down to 0.3 m (the model's
# default 1 m left the last metres to the absolute fixes, whose receiver's bias wanders 0.3 m/sqrt(s): 0.38 m off);
# its fixes' 1-sigma for the estimator 5 cm + 2 cm/m, more than its 1 cm + 0.5 cm/m of pixel noise since the
# attitude and the timing add theirs (at that, 25 Hz of fixes flew their noise into the line: LostLine)
CAMERA = ("--camera", "autopilot", "--camera.stabilised", "true", "--camera.min_range_m", "0.3")
CAMERA_OPTIONS = {"landing_target": "link", "landing_target_sigma_m": 0.05, "landing_target_sigma_per_m": 0.02}


def test_lands_on_the_cameras_landing_target_through_both_gnss_biases(  # type: ignore[no-untyped-def]
        fly, ground_station) -> None:
    """The camera (25 Hz, 75 ms late) sends angles + distance as another component on the autopilot's link (as
    routed from a camera on another port); the bridge turns them by the UAV's yaw (LOCAL_FRD). A ground station on
    the autopilot's second link sees the landing's texts and figures (routed by it)."""
    flight = fly(TARGET, sim_args=(*BIASES, *CAMERA, "--tcp", "127.0.0.1:0"), on_start=ground_station.attach,
                 landing=LANDING, **CAMERA_OPTIONS)
    assert_relative_landing(flight, "landing_target")
    # the ground station: a text per transition, with its state and reason, and the key figures (the flight's last
    # text, sent as it ended, given a moment to arrive)
    deadline = time.monotonic() + 3.0
    while time.monotonic() < deadline and not any(t.startswith("landguide: touchdown")
                                                   for _, t in ground_station.texts):
        time.sleep(0.05)
    texts = [text for _, text in ground_station.texts]
    assert any("Approach (Engaged)" in t for t in texts), texts
    for state in ("FinalApproach", "Finish", "Done"):
        assert any(t.startswith(f"landguide: {state} (") for t in texts), (state, texts)
    assert any(t.startswith("landguide: touchdown") for t in texts), texts
    assert any(len(t) > 50 for t in texts)  # sent in chunks, joined again
    assert all(sev == mavutil.mavlink.MAV_SEVERITY_NOTICE for sev, t in ground_station.texts if "FinalApproach" in t)
    assert {"lg_rxy", "lg_h", "lg_vrel", "lg_zetaerr", "lg_theterr", "lg_biasN", "lg_biasE"} <= set(
        ground_station.values), ground_station.values.keys()
    assert min(ground_station.values["lg_rxy"]) < 0.5 < max(ground_station.values["lg_rxy"])


def test_without_a_relative_source_the_biases_put_the_contact_off_the_centre(  # type: ignore[no-untyped-def]
        fly) -> None:
    """The same draw of the two biases without a relative source: the landing lands on the deck's reports, which are
    off by beta in the UAV's frame, so the contact is about |beta| from the centre: what the relative fixes remove."""
    flight = fly(TARGET, sim_args=BIASES)
    assert flight.result.landed, flight.result.reason
    beta = true_bias(flight)
    offset = contact_offset(flight)
    print(f"contact offset without a relative source: {offset:.3f} m (|beta| {np.linalg.norm(beta):.3f} m)")
    assert offset > 0.5 * np.linalg.norm(beta) > 0.5


def test_lands_on_the_rtk_baseline_through_both_gnss_biases(fly) -> None:  # type: ignore[no-untyped-def]
    """The core's RtkBaseline (5 Hz, 2 cm, 100 ms late) as GPS_RTK on a UDP port of its own, the base on the deck."""
    port = free_udp_port()
    flight = fly(TARGET, sim_args=(*BIASES, "--rtk", f"udp:127.0.0.1:{port}"), landing=LANDING,
                 rtk=f"udpout:127.0.0.1:{port}")
    assert_relative_landing(flight, "rtk")


def test_the_camera_lost_in_the_final_approach_goes_around(fly) -> None:  # type: ignore[no-untyped-def]
    """The camera switched off 0.3 s into the final approach (the UAV 3-4 m from the deck, beyond relative_blind_m):
    relative_timeout_s later the landing goes around, RelativeFixLost, and with no retry left it is handed back;
    it never lands on the biased absolute fixes alone."""
    switched: dict[str, float] = {}

    def watch(bridge) -> None:  # type: ignore[no-untyped-def]
        def run() -> None:
            deadline = time.monotonic() + 300
            while time.monotonic() < deadline and "t" not in switched:
                if bridge.controller.state == lg.LandingState.FinalApproach:
                    sim = watched["sim"]
                    time.sleep(0.3 / sim.speedup)  # type: ignore[attr-defined]
                    sim.control(cmd="sensor", name="camera", on=False)  # type: ignore[attr-defined]
                    switched["t"] = bridge.link.now()
                    return
                time.sleep(0.005)
        threading.Thread(target=run, daemon=True).start()

    watched: dict[str, object] = {}
    flight = fly(TARGET, sim_args=(*BIASES, *CAMERA), on_start=lambda sim: watched.update(sim=sim),
                 on_bridge=watch, landing={**LANDING, "retries": 0}, **CAMERA_OPTIONS)
    assert "t" in switched
    s = flight.summary
    assert not flight.result.landed, flight.result.reason
    go_arounds = [e for e in s["events"] if e["kind"] == "go_around"]
    assert go_arounds and go_arounds[0]["reason"] == "RelativeFixLost", s["events"]
    assert "handed back" in flight.result.reason and flight.final_state["armed"]
    assert flight.final_state["mode_name"] == "LOITER"
