"""The paper's figures for any run (Sections IV-VI): one PNG per figure, units on every axis, switch instants dotted.

trajectory.png (3-D paths of UAV and vehicle), ranges.png (R, R_xy, R_z and their rates), commands.png (the three
commands), uav_state.png (speed, heading, flight-path angle and the LOS angles against their targets),
sliding.png (S1, S2, S3), gains.png (the gains in force).
"""

from __future__ import annotations

import math
import pathlib
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import landguide as lg  # noqa: E402
from landguide.sim import Run  # noqa: E402

_COL = {name: i for i, name in enumerate(lg.STATE_FIELDS)}


def _switches(ax: plt.Axes, run: Run) -> None:
    s = run.summary
    if s.phase_switch_time_s >= 0:
        ax.axvline(s.phase_switch_time_s, color="k", linestyle=":", linewidth=1.0, label="phase 1 to 2")
    for i, t in enumerate(s.stage_switch_times_s):
        ax.axvline(t, color="tab:gray", linestyle=":", linewidth=0.8, label="new stage" if i == 0 else None)


def _finish(fig: plt.Figure, axes: list[plt.Axes], run: Run, title: str, path: pathlib.Path) -> pathlib.Path:
    for ax in axes:
        _switches(ax, run)
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize=8)
    axes[-1].set_xlabel("time (s)")
    fig.suptitle(f"{run.scenario.name}: {title}")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_run(run: Run, out_dir: str | pathlib.Path) -> list[pathlib.Path]:
    """Writes the figures of a recorded run into out_dir; returns their paths."""
    r = run.records
    if not r or len(r["t_s"]) == 0:
        raise ValueError("plot_run needs a recorded run with at least one sample")
    out = pathlib.Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    t = r["t_s"]
    st = r["state"]
    kin = r["kinematics"]
    guidance = run.scenario.config.guidance
    paths = []

    fig = plt.figure(figsize=(7, 6))
    ax3 = fig.add_subplot(projection="3d")
    uav, tgt = r["uav_ned_m"], r["target_ned_m"]
    ax3.plot(uav[:, 1], uav[:, 0], -uav[:, 2], label="UAV")
    ax3.plot(tgt[:, 1], tgt[:, 0], -tgt[:, 2], label="ground vehicle")
    ax3.scatter([uav[0, 1]], [uav[0, 0]], [-uav[0, 2]], marker="o", label="UAV start")
    ax3.set_xlabel("East (m)")
    ax3.set_ylabel("North (m)")
    ax3.set_zlabel("Up (m)")
    ax3.legend(fontsize=8)
    fig.suptitle(f"{run.scenario.name}: trajectories")
    fig.tight_layout()
    fig.savefig(out / "trajectory.png", dpi=110)
    plt.close(fig)
    paths.append(out / "trajectory.png")

    fig, axes = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    axes[0].plot(t, kin[:, 4], label="R")
    axes[0].plot(t, st[:, _COL["r_xy"]], label="R_xy")
    axes[0].plot(t, st[:, _COL["r_z"]], label="R_z")
    axes[0].set_ylabel("range (m)")
    r_dot = np.where(kin[:, 4] > 0, (st[:, 0] * kin[:, 0] + st[:, 1] * kin[:, 1]) / np.maximum(kin[:, 4], 1e-12), 0)
    axes[1].plot(t, r_dot, label="dR/dt")
    axes[1].plot(t, kin[:, 0], label="dR_xy/dt")
    axes[1].plot(t, kin[:, 1], label="dR_z/dt")
    axes[1].set_ylabel("range rate (m/s)")
    paths.append(_finish(fig, list(axes), run, "distance to the vehicle", out / "ranges.png"))

    fig, axes = plt.subplots(3, 1, figsize=(8, 7), sharex=True)
    for ax, j, label, unit in zip(axes, range(3), ("dV_p/dt", "dalpha_p/dt", "dgamma/dt"),
                                  ("m/s^2", "rad/s", "rad/s")):
        ax.plot(t, r["u"][:, j], label=f"{label} commanded")
        ax.plot(t, r["u_raw"][:, j], alpha=0.4, linewidth=0.8, label=f"{label} before Algorithm 1")
        ax.set_ylabel(f"{label} ({unit})")
    paths.append(_finish(fig, list(axes), run, "guidance commands", out / "commands.png"))

    fig, axes = plt.subplots(4, 1, figsize=(8, 9), sharex=True)
    axes[0].plot(t, st[:, _COL["v_p"]], label="V_p")
    axes[0].plot(t, st[:, _COL["v_t"]], label="V_t")
    axes[0].set_ylabel("speed (m/s)")
    axes[1].plot(t, st[:, _COL["alpha_p"]], label="alpha_p")
    axes[1].plot(t, np.angle(np.exp(1j * st[:, _COL["alpha_t"]])), label="alpha_t")
    axes[1].plot(t, st[:, _COL["gamma"]], label="gamma")
    axes[1].set_ylabel("angle (rad)")
    zeta = np.angle(np.exp(1j * (st[:, _COL["psi"]] - st[:, _COL["alpha_t"]])))
    axes[2].plot(t, zeta, label="psi - alpha_t")
    axes[2].axhline(math.remainder(guidance.zeta_des, 2 * math.pi), color="tab:red", linestyle="--",
                    label="zeta_des")
    axes[2].set_ylabel("azimuth (rad)")
    axes[3].plot(t, kin[:, 3], label="theta")
    axes[3].axhline(guidance.theta_des, color="tab:red", linestyle="--", label="theta_des")
    axes[3].set_ylabel("elevation (rad)")
    paths.append(_finish(fig, list(axes), run, "UAV speed and angles", out / "uav_state.png"))

    fig, axes = plt.subplots(3, 1, figsize=(8, 7), sharex=True)
    for ax, j, unit in zip(axes, range(3), ("m/s", "m/s", "rad/s")):
        ax.plot(t, r["sliding"][:, j], label=f"S{j + 1}")
        ax.set_ylabel(f"S{j + 1} ({unit})")
    paths.append(_finish(fig, list(axes), run, "sliding variables", out / "sliding.png"))

    fig, axes = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    for j, name in enumerate(("k_a", "k_b", "k_c")):
        axes[0].plot(t, r["gains"][:, j], label=name)
    axes[0].set_ylabel("surface gains (1/s)")
    for j, name in enumerate(("k_1", "k_2", "k_3"), start=3):
        axes[1].plot(t, r["gains"][:, j], label=name)
    axes[1].set_ylabel("reaching gains")
    paths.append(_finish(fig, list(axes), run, "guidance gains in force", out / "gains.png"))
    return paths


def plot_landing(run: Any, out_dir: str | pathlib.Path) -> list[pathlib.Path]:
    """The figures of a recorded landing of the autopilot model (sim.LandingRun): landing_path.png (the paths seen
    from above and the height, each coloured by the controller's state) and landing_states.png (the state, the
    range and the setpoint's speed against time, the transitions dotted)."""
    r = run.records
    if not r or len(r["t_s"]) == 0:
        raise ValueError("plot_landing needs a recorded landing with at least one sample")
    out = pathlib.Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    t, uav, deck, state = r["t_s"], r["uav_ned_m"], r["target_ned_m"], r["state"]
    names = {int(s): s.name for s in lg.LandingState.__members__.values()}
    colours = plt.get_cmap("tab10")
    paths = []

    fig, (top, side) = plt.subplots(1, 2, figsize=(11, 5))
    top.plot(deck[:, 1], deck[:, 0], color="k", linewidth=1.0, label="vehicle")
    for code in sorted(set(state.tolist())):
        mask = state == code
        top.scatter(uav[mask, 1], uav[mask, 0], s=2, color=colours(code), label=names.get(code, str(code)))
        side.scatter(t[mask], -uav[mask, 2], s=2, color=colours(code), label=names.get(code, str(code)))
    top.set_xlabel("east (m)")
    top.set_ylabel("north (m)")
    top.set_aspect("equal", adjustable="datalim")
    side.set_xlabel("time (s)")
    side.set_ylabel("UAV height above the deck (m)")
    for ax in (top, side):
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize=8, markerscale=4)
    fig.suptitle(f"{run.scenario.name}: the landing (autopilot model), by the controller's state")
    fig.tight_layout()
    paths.append(out / "landing_path.png")
    fig.savefig(paths[-1], dpi=110)
    plt.close(fig)

    fig, axes = plt.subplots(3, 1, figsize=(9, 8), sharex=True)
    axes[0].step(t, state, where="post")
    axes[0].set_yticks(sorted(names), [names[k] for k in sorted(names)])
    axes[0].set_ylabel("state")
    axes[1].plot(t, r["measured"][:, 0], label="r_xy (measured)")
    axes[1].plot(t, -r["measured"][:, 1], label="height (measured)")
    axes[1].set_ylabel("m")
    axes[2].plot(t, np.linalg.norm(r["vel_sp_ned"], axis=1), label="|velocity setpoint|")
    axes[2].set_ylabel("m/s")
    for t_s, _, _, _ in run.result.transitions:
        for ax in axes:
            ax.axvline(t_s, color="tab:gray", linestyle=":", linewidth=0.8)
    for ax in axes:
        ax.grid(True, alpha=0.3)
    for ax in axes[1:]:
        ax.legend(loc="best", fontsize=8)
    axes[-1].set_xlabel("time (s)")
    fig.suptitle(f"{run.scenario.name}: the controller's states and transitions")
    fig.tight_layout()
    paths.append(out / "landing_states.png")
    fig.savefig(paths[-1], dpi=110)
    plt.close(fig)
    return paths
