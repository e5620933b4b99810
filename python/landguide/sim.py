"""Running engagements: one scenario through the core's simulator, its JSON summary and its CSV trajectory.

Two models (a scenario's simulation.model):
- "point-mass": the paper's (Simulator): the UAV's speed, heading and flight-path angle integrate the law's commands;
  the paper's figures and claims (tests/python/test_claims.py) are this model's;
- "autopilot": the whole landing (LandingSim): the core's LandingController, as the bridge flies it, against the
  AutopilotModel (ArduCopter's GUIDED as firmware_sim has it), the vehicle's fixes at 5 Hz with noise and latency,
  the UAV's telemetry at 50 Hz; the touchdown judged on the truth at the box and at contact."""

from __future__ import annotations

import json
import math
import pathlib
from dataclasses import dataclass
from typing import Any

import numpy as np

import landguide as lg
from landguide.scenarios import Scenario

# Columns of the CSV trajectory, one row per control period.
CSV_COLUMNS = (
    ["t_s", "uav_north_m", "uav_east_m", "uav_down_m", "target_north_m", "target_east_m"]
    + [f"{name}" for name in lg.STATE_FIELDS]
    + ["r_xy_dot_mps", "r_z_dot_mps", "psi_dot_rads", "theta_rad", "r_m"]
    + ["v_p_dot_mps2", "alpha_p_dot_rads", "gamma_dot_rads", "v_p_dot_raw", "alpha_p_dot_raw", "gamma_dot_raw"]
    + ["s1", "s2", "s3", "k_a", "k_b", "k_c", "k_1", "k_2", "k_3", "phase", "stage", "status", "flags"]
)


@dataclass
class Run:
    """One engagement: the scenario, the simulator's summary and (when recorded) its trajectory arrays."""

    scenario: Scenario
    summary: lg.Summary
    records: dict[str, np.ndarray]

    @property
    def landed(self) -> bool:
        return self.summary.reason == lg.StopReason.Touchdown


@dataclass
class LandingRun:
    """One landing of the autopilot model: the scenario, LandingSim's result and (when recorded) arrays per control
    period: t_s, uav_ned_m (truth), target_ned_m, state (LandingState), kind (SetpointKind), vel_sp_ned, acc_sp_ned,
    measured (r_xy, r_z, psi)."""

    scenario: Scenario
    result: lg.LandingSimResult
    records: dict[str, np.ndarray]

    @property
    def landed(self) -> bool:
        return bool(self.result.landed)


def simulate_landing(scenario: Scenario, record: bool = True) -> LandingRun:
    """Flies a scenario's whole landing against the autopilot model (LandingSim) to its stop."""
    sim = lg.LandingSim(scenario.landing_sim)
    if not record:
        sim.run()
        return LandingRun(scenario=scenario, result=sim.result, records={})
    rows: list[list[float]] = []
    stop = lg.LandingSimStop.Running
    while stop == lg.LandingSimStop.Running:  # every cycle, the last (Done, Aborted) too
        stop = sim.step()
        out, target = sim.output, sim.target_state
        m = out.measured
        rows.append([sim.time_s, *sim.uav_pos_ned, target.north_m, target.east_m, int(out.state), int(out.kind),
                     *out.vel_ned, *out.acc_ned, m.r_xy, m.r_z, m.psi])
    table = np.array(rows, dtype=float)
    records = {"t_s": table[:, 0], "uav_ned_m": table[:, 1:4], "target_ned_m": np.column_stack(
        [table[:, 4:6], np.zeros(len(table))]), "state": table[:, 6].astype(int), "kind": table[:, 7].astype(int),
        "vel_sp_ned": table[:, 8:11], "acc_sp_ned": table[:, 11:14], "measured": table[:, 14:17]}
    return LandingRun(scenario=scenario, result=sim.result, records=records)


def landing_summary_dict(run: LandingRun) -> dict[str, Any]:
    """The JSON summary of a landing: the touchdown on the truth (at the box and at contact) under the point mass's
    names, the controller's own figures (on its measurements) under "controller", and every transition."""
    r = run.result
    s = r.summary.as_dict() if r.summary.valid else {}
    theta_des = run.scenario.landing.guidance.theta_des
    out: dict[str, Any] = {
        "scenario": run.scenario.name, "model": "autopilot", "landed": run.landed, "reason": r.stop.name,
        "controller_state": r.state.name, "controller_reason": r.reason.name, "time_s": r.time_s,
        "r_xy_m": r.box_r_xy_m if r.box_valid else None,
        "r_z_m": -r.box_height_m if r.box_valid else None,
        "r_xy_dot_mps": s.get("r_xy_dot_mps"), "r_z_dot_mps": s.get("r_z_dot_mps"),
        "relative_speed_mps": r.box_relative_speed_mps if r.box_valid else None,
        "relative_vertical_speed_mps": r.box_relative_vertical_speed_mps if r.box_valid else None,
        "v_p_mps": s.get("v_p_mps"), "v_t_mps": s.get("v_t_mps"),
        "zeta_error_rad": r.box_zeta_error_rad if r.box_valid else None,
        "theta_rad": r.box_theta_rad if r.box_valid else None,
        "theta_error_rad": r.box_theta_rad - theta_des if r.box_valid else None,
        "alpha_error_rad": s.get("alpha_error_rad"), "gamma_rad": s.get("gamma_rad"),
        "v_p_max_mps": s.get("v_p_max_mps", 0.0), "v_p_dot_abs_max_mps2": s.get("v_p_dot_abs_max_mps2", 0.0),
        "alpha_p_dot_abs_max_rads": s.get("alpha_p_dot_abs_max_rads", 0.0),
        "gamma_dot_abs_max_rads": s.get("gamma_dot_abs_max_rads", 0.0),
        "phase_switch_time_s": s.get("phase_switch_time_s"), "stage_switch_times_s": s.get("stage_switch_times_s", []),
        "contact_offset_m": r.contact_offset_m if r.contact_valid else None,
        "contact_relative_speed_mps": r.contact_relative_speed_mps if r.contact_valid else None,
        "go_arounds": r.go_arounds, "reseeds": r.reseeds, "steps": r.control_steps,
        "relative_fixes": r.relative_fixes, "relative_used": r.relative_used,
        "bias_est_ne_m": [r.bias_est_north_m, r.bias_est_east_m], "bias_true_ne_m": [r.bias_true_north_m, r.bias_true_east_m],
        "controller": s,
        "transitions": [{"t_s": t, "state": state.name, "reason": reason.name, "text": text}
                        for t, state, reason, text in r.transitions],
    }
    return {k: (None if isinstance(v, float) and not math.isfinite(v) else v) for k, v in out.items()}


def simulate(scenario: Scenario, record: bool = True) -> Run:
    """Runs a scenario in the point-mass model to its stop (touchdown, time limit, guidance error or below the
    deck)."""
    config = scenario.config
    config.record = record
    simulator = lg.Simulator(config)
    simulator.run()
    return Run(scenario=scenario, summary=simulator.summary, records=simulator.records() if record else {})


def summary_dict(run: Run) -> dict[str, Any]:
    """The JSON summary: touchdown, final relative state, approach-angle errors, peaks and switch times."""
    s = run.summary
    final = s.final_state
    kin = s.final_kinematics
    guidance = run.scenario.config.guidance
    uav_velocity = lg.velocity_ned(lg.VelocitySetpoint(v_p=final.v_p, alpha_p=final.alpha_p, gamma=final.gamma))
    target_velocity = np.array([final.v_t * math.cos(final.alpha_t), final.v_t * math.sin(final.alpha_t), 0.0])
    relative = uav_velocity - target_velocity
    out: dict[str, Any] = {
        "scenario": run.scenario.name,
        "landed": run.landed,
        "reason": s.reason.name,
        "guidance_status": s.guidance_status.name,
        "time_s": s.time_s,
        "r_xy_m": final.r_xy,
        "r_z_m": final.r_z,
        "r_xy_dot_mps": kin.r_xy_dot,
        "r_z_dot_mps": kin.r_z_dot,
        "relative_speed_mps": float(np.linalg.norm(relative)),
        "relative_vertical_speed_mps": float(abs(relative[2])),
        "v_p_mps": final.v_p,
        "v_t_mps": final.v_t,
        "zeta_error_rad": s.zeta_error_rad,
        "theta_rad": kin.theta,
        "theta_error_rad": kin.theta - guidance.theta_des,
        "alpha_error_rad": s.alpha_error_rad,
        "gamma_rad": final.gamma,
        "v_p_max_mps": s.v_p_max_mps,
        "v_p_dot_abs_max_mps2": s.v_p_dot_abs_max,
        "alpha_p_dot_abs_max_rads": s.alpha_p_dot_abs_max,
        "gamma_dot_abs_max_rads": s.gamma_dot_abs_max,
        "phase_switch_time_s": None if s.phase_switch_time_s < 0 else s.phase_switch_time_s,
        "stage_switch_times_s": list(s.stage_switch_times_s),
        "steps": s.steps,
    }
    return {k: (None if isinstance(v, float) and not math.isfinite(v) else v) for k, v in out.items()}


def write_json(run: Run, path: str | pathlib.Path) -> None:
    path = pathlib.Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(summary_dict(run), indent=2) + "\n")


def trajectory_table(run: Run) -> np.ndarray:
    """The trajectory as one (N, len(CSV_COLUMNS)) array, in CSV_COLUMNS order."""
    r = run.records
    if not r:
        raise ValueError("the run was not recorded (simulate(..., record=True))")
    return np.column_stack([
        r["t_s"], r["uav_ned_m"], r["target_ned_m"][:, :2], r["state"], r["kinematics"], r["u"], r["u_raw"],
        r["sliding"], r["gains"], r["phase"], r["stage"], r["status"], r["flags"],
    ])


def write_csv(run: Run, path: str | pathlib.Path) -> None:
    """The trajectory at every control step, floats to 17 significant digits (they round-trip)."""
    table = trajectory_table(run)
    path = pathlib.Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    integer_columns = {"phase", "stage", "status", "flags"}
    fmt = ["%d" if name in integer_columns else "%.17g" for name in CSV_COLUMNS]
    np.savetxt(path, table, fmt=fmt, delimiter=",", header=",".join(CSV_COLUMNS), comments="")


LANDING_CSV_COLUMNS = ["t_s", "uav_north_m", "uav_east_m", "uav_down_m", "target_north_m", "target_east_m", "state",
                       "kind", "sp_vn_mps", "sp_ve_mps", "sp_vd_mps", "sp_an_mps2", "sp_ae_mps2", "sp_ad_mps2",
                       "meas_r_xy_m", "meas_r_z_m", "meas_psi_rad"]


def write_landing_csv(run: LandingRun, path: str | pathlib.Path) -> None:
    """A recorded landing at every control period: the truth, the controller's state and setpoint, what it measured."""
    r = run.records
    if not r:
        raise ValueError("the run was not recorded (simulate_landing(..., record=True))")
    table = np.column_stack([r["t_s"], r["uav_ned_m"], r["target_ned_m"][:, :2], r["state"], r["kind"],
                             r["vel_sp_ned"], r["acc_sp_ned"], r["measured"]])
    path = pathlib.Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fmt = ["%d" if name in ("state", "kind") else "%.17g" for name in LANDING_CSV_COLUMNS]
    np.savetxt(path, table, fmt=fmt, delimiter=",", header=",".join(LANDING_CSV_COLUMNS), comments="")


def engagement_from_record(record_dir: str | pathlib.Path) -> dict[str, Any]:
    """Where a flight of the bridge engaged, from its record's first cycle (cycles.csv): the UAV's measured position
    and velocity (NED), the vehicle's estimated position and heading (alpha_t), and the time (s)."""
    import csv

    with open(pathlib.Path(record_dir) / "cycles.csv", newline="") as f:
        first = next(csv.DictReader(f))
    return {"uav_pos_ned": np.array([float(first[k]) for k in ("uav_north_m", "uav_east_m", "uav_down_m")]),
            "uav_vel_ned": np.array([float(first[k]) for k in ("uav_vn_mps", "uav_ve_mps", "uav_vd_mps")]),
            "target_north_m": float(first["target_north_m"]), "target_east_m": float(first["target_east_m"]),
            "alpha_t": float(first["alpha_t"]), "t_s": float(first["t_s"])}


def landing_from_engagement(record_dir: str | pathlib.Path, controller: lg.LandingConfig, target: lg.TargetMotion,
                            seed: int = 1, autopilot: lg.AutopilotConfig | None = None) -> lg.LandingSimResult:
    """The autopilot model's landing from where a flight of the bridge engaged (engagement_from_record), with the
    landing it flew (controller), the vehicle's motion from there (target) and the autopilot (default: the model's
    defaults, still air; e.g. SITL's wind: sim_wind_*): the two flights' touchdowns can then be compared
    (tests/bridge/test_agreement.py, tests/sitl). The seed seeds the fixes' noise and the turbulence."""
    landing = landing_sim_from_engagement(record_dir, controller, target, seed, autopilot)
    landing.run()
    return landing.result


def landing_sim_from_engagement(record_dir: str | pathlib.Path, controller: lg.LandingConfig,
                                target: lg.TargetMotion, seed: int = 1,
                                autopilot: lg.AutopilotConfig | None = None) -> lg.LandingSim:
    """landing_from_engagement's LandingSim, not yet run (to step it)."""
    e = engagement_from_record(record_dir)
    config = lg.LandingSimConfig(controller=controller, target=target, uav_pos_ned=e["uav_pos_ned"],
                                 uav_vel_ned=e["uav_vel_ned"], target_north_m=e["target_north_m"],
                                 target_east_m=e["target_east_m"], seed=seed)
    if autopilot is not None:
        config.autopilot = autopilot
    check = lg.validate_landing_sim_config(config)
    if check.code != lg.Result.Ok:
        raise lg.ConfigError(check.message, int(check.code), check.field)
    return lg.LandingSim(config)


def touchdown_differences(flown: dict[str, Any], modelled: dict[str, Any]) -> dict[str, float]:
    """How two landings' touchdowns differ, each a summary of the controller's own figures at the box (the
    bridge's summary, TouchdownSummary.as_dict()): relative speed (m/s), azimuth and elevation errors (rad), and the
    time from engagement to the box, relative to the flown one's."""
    return {"relative_speed_mps": abs(modelled["relative_speed_mps"] - flown["relative_speed_mps"]),
            "zeta_error_rad": abs(lg.wrap_angle(modelled["zeta_error_rad"] - flown["zeta_error_rad"])),
            "theta_rad": abs(modelled["theta_rad"] - flown["theta_rad"]),
            "touchdown_time": abs(modelled["touchdown_time_s"] - flown["touchdown_time_s"]) / flown["touchdown_time_s"]}
