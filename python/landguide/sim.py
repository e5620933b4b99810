"""Running engagements: one scenario through the core's simulator, its JSON summary and its CSV trajectory."""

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


def simulate(scenario: Scenario, record: bool = True) -> Run:
    """Runs a scenario to its stop (touchdown, time limit, guidance error or below the deck)."""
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
