"""The record of a flight, written whatever way the flight ends:

- ``session.tlog``: every MAVLink message received and sent, each after its 8-byte big-endian microsecond timestamp
  (the format MAVProxy writes and MAVExplorer, mavlogdump.py and pymavlink's mavutil read);
- ``cycles.csv``: one row per guidance cycle (states, commands, phase, stage, timing);
- ``summary.json``: the fields of ``landguide simulate --json`` from the flight, plus the loop's timing statistics,
  the events (failsafes, go-arounds, warnings) and the target source's counts;
- ``figures/``: the simulator's figures (landguide.figures) drawn from the flight.

A full disk (or a file-size limit) never ends a flight: the file that failed stops, a warning says so at once, the
landing flies on, and what can still be written is (summary.json lists what was not, ``record_errors``).
"""

from __future__ import annotations

import csv
import json
import math
import pathlib
import struct
import time
from dataclasses import dataclass, field
from types import SimpleNamespace
from typing import Any, Callable

import numpy as np

import landguide as lg

CYCLE_COLUMNS = (
    ["t_s", "mode", "state", "uav_north_m", "uav_east_m", "uav_down_m", "uav_vn_mps", "uav_ve_mps", "uav_vd_mps",
     "ref_north_m", "ref_east_m", "ref_down_m", "target_north_m", "target_east_m", "target_age_s"]
    + list(lg.STATE_FIELDS)
    + ["r_xy_dot_mps", "r_z_dot_mps", "psi_dot_rads", "theta_rad", "r_m",
       "meas_r_xy_m", "meas_r_z_m", "meas_psi_rad",
       "v_p_dot_mps2", "alpha_p_dot_rads", "gamma_dot_rads", "v_p_dot_raw", "alpha_p_dot_raw", "gamma_dot_raw",
       "s1", "s2", "s3", "k_a", "k_b", "k_c", "k_1", "k_2", "k_3", "phase", "stage", "status", "flags",
       "sp_vn_mps", "sp_ve_mps", "sp_vd_mps", "sp_an_mps2", "sp_ae_mps2", "sp_ad_mps2", "sent",
       "period_wall_s", "late_wall_s", "telemetry_to_setpoint_wall_s",
       # the final approach, in the deck's frame (x forward, y right, z down): the line's point minus the UAV (the
       # tracking error its integral loop flies out) and that loop's integral; NaN before the final approach
       "final_err_x_m", "final_err_y_m", "final_err_z_m", "final_int_x_m", "final_int_y_m", "final_int_z_m",
       # the relative fixes (camera, RTK baseline): used by the estimator so far, refused by their sources so far,
       # the estimated bias of the deck's receiver against the UAV's, and the newest relative fix's age (NaN: none)
       "relative_used", "relative_refused", "bias_north_m", "bias_east_m", "relative_age_s"]
)
_INT_COLUMNS = {"mode", "state", "phase", "stage", "status", "flags", "sent", "relative_used", "relative_refused"}


def _ms(values: list[float] | np.ndarray, q: float | None = None) -> float | None:
    """The q-th percentile (None: the maximum) of seconds, in ms; None when there are none."""
    if not len(values):
        return None
    return 1e3 * float(np.max(values) if q is None else np.percentile(values, q))


@dataclass
class LoopTiming:
    """Wall-clock timing of the guidance loop: periods between cycle starts, lateness against each deadline,
    telemetry age at the setpoint's send, CPU time."""

    nominal_period_s: float
    periods_s: list[float] = field(default_factory=list)
    starts_s: list[float] = field(default_factory=list)  # each cycle's start, time.monotonic
    late_s: list[float] = field(default_factory=list)
    telemetry_to_setpoint_s: list[float] = field(default_factory=list)
    missed: list[tuple[float, float]] = field(default_factory=list)  # (deadline on time.monotonic, late), wall s
    scheduler: str = "normal"  # or "SCHED_FIFO N" (FlyOptions.realtime_priority)
    cpu_start_s: float = field(default_factory=time.process_time)
    wall_start_s: float = field(default_factory=time.monotonic)

    def tick(self, wall_s: float, late_s: float) -> None:
        """One cycle began at wall_s (time.monotonic), late_s after its deadline."""
        if self.starts_s:
            self.periods_s.append(wall_s - self.starts_s[-1])
        self.starts_s.append(wall_s)
        self.late_s.append(max(late_s, 0.0))
        if late_s > self.nominal_period_s:
            self.missed.append((wall_s - late_s, late_s))

    def stats(self) -> dict[str, Any]:
        wall = time.monotonic() - self.wall_start_s
        periods = np.asarray(self.periods_s)
        late = np.asarray(self.late_s)
        return {
            "cycles": len(self.late_s),
            "scheduler": self.scheduler,
            "nominal_period_ms": self.nominal_period_s * 1e3,
            "period_p50_ms": _ms(periods, 50),
            "period_p99_ms": _ms(periods, 99),
            "period_max_ms": _ms(periods),
            "period_error_p99_ms": _ms(np.abs(periods - self.nominal_period_s), 99),
            "late_p99_ms": _ms(late, 99),
            "late_max_ms": _ms(late),
            "missed_cycles": len(self.missed),
            # when (s after the record opened) and by how much (ms) each missed cycle was late: the first 100
            "missed_at": [[round(d - self.wall_start_s, 3), round(1e3 * lt, 2)] for d, lt in self.missed[:100]],
            "telemetry_to_setpoint_p50_ms": _ms(self.telemetry_to_setpoint_s, 50),
            "telemetry_to_setpoint_p99_ms": _ms(self.telemetry_to_setpoint_s, 99),
            "cpu_share_of_one_core": (time.process_time() - self.cpu_start_s) / wall if wall > 0 else None,
        }


class GuardedFile:
    """A record's binary file that a write error (ENOSPC, EFBIG, EIO) cannot end a flight through: the first error is
    kept and reported (on_error), the file closed, and later writes dropped."""

    def __init__(self, path: pathlib.Path, on_error: Callable[[str], None]) -> None:
        self.path = path
        self.on_error = on_error
        self.error = ""
        self.file: Any = None
        try:
            self.file = open(path, "wb")
        except OSError as err:
            self._fail(err)

    @property
    def closed(self) -> bool:
        return self.file is None

    def write(self, data: bytes) -> None:
        if self.file is not None:
            try:
                self.file.write(data)
            except OSError as err:
                self._fail(err)

    def flush(self) -> None:
        if self.file is not None:
            try:
                self.file.flush()
            except OSError as err:
                self._fail(err)

    def close(self) -> None:
        if self.file is not None:
            try:
                self.file.close()
            except OSError as err:
                self._fail(err)
            self.file = None

    def _fail(self, err: OSError) -> None:
        self.error = f"{self.path.name}: {err.strerror or err}"
        if self.file is not None:
            try:
                self.file.close()
            except OSError:
                pass  # the error that counts is the first, kept above
            self.file = None
        self.on_error(self.error)


class FlightRecord:
    """Collects the flight and writes it into out_dir (None: nothing written, the summary is still built)."""

    def __init__(self, out_dir: str | pathlib.Path | None, nominal_period_s: float, name: str = "flight") -> None:
        self.out = pathlib.Path(out_dir) if out_dir else None
        self.name = name
        self.rows: list[list[float]] = []
        self.events: list[dict[str, Any]] = []
        self.timing = LoopTiming(nominal_period_s)
        self.tlog: GuardedFile | None = None
        self.errors: list[str] = []  # each file that could not be written, and why
        # called with each write error as it happens (the Bridge: a warning in the events and on the status line)
        self.on_error: Callable[[str], None] = lambda text: None
        self._t0_us = time.time_ns() // 1000
        if self.out is not None:
            self.out.mkdir(parents=True, exist_ok=True)

    def _failed(self, error: str) -> None:
        self.errors.append(error)
        self.on_error(error)

    # ---- the tlog ----------------------------------------------------------------------------------------------
    def attach(self, connection: Any) -> None:
        """Logs every message received (pymavlink's own logfile) and sent (a send callback) on a connection."""
        if self.out is None:
            return
        self.tlog = GuardedFile(self.out / "session.tlog", self._failed)
        connection.logfile = self.tlog  # pymavlink writes what it receives there (mavfile.setup_logfile's file)

        def sent(msg: Any) -> None:
            if self.tlog is not None:
                self.tlog.write(struct.pack(">Q", time.time_ns() // 1000) + msg.get_msgbuf())

        connection.mav.set_send_callback(sent)

    # ---- cycles and events -------------------------------------------------------------------------------------
    def event(self, t_s: float, kind: str, text: str, state: str | None = None, reason: str | None = None) -> None:
        """One event; the landing controller's transitions carry its new state and the reason (LandingReason)."""
        event: dict[str, Any] = {"t_s": round(t_s, 3), "kind": kind, "text": text}
        if state is not None:
            event.update(state=state, reason=reason)
        self.events.append(event)

    def cycle(self, row: list[float]) -> None:
        self.rows.append(row)

    def table(self) -> np.ndarray:
        return np.array(self.rows, dtype=float).reshape(-1, len(CYCLE_COLUMNS))

    # ---- writing -----------------------------------------------------------------------------------------------
    def write(self, summary: dict[str, Any], guidance: lg.GuidanceConfig, figures: bool = True) -> dict[str, Any]:
        """The files at the flight's end: cycles.csv, the figures, then summary.json, which lists any that failed
        (record_errors; the returned summary too, even when summary.json itself could not be written)."""
        summary = {**summary, "loop_timing": self.timing.stats(), "events": self.events}
        if self.out is None:
            return _finite_or_none({**summary, "record_errors": self.errors})
        if self.tlog is not None:
            self.tlog.flush()
        try:
            with open(self.out / "cycles.csv", "w", newline="") as f:
                writer = csv.writer(f)
                writer.writerow(CYCLE_COLUMNS)
                for row in self.rows:
                    writer.writerow([int(v) if name in _INT_COLUMNS else repr(float(v))
                                     for name, v in zip(CYCLE_COLUMNS, row)])
        except OSError as err:
            self.errors.append(f"cycles.csv: {err.strerror or err}")
        if figures and len(self.rows) >= 2:
            from landguide import figures as figs

            try:
                figs.plot_run(self.as_run(summary, guidance), self.out / "figures")
            except OSError as err:
                self.errors.append(f"figures: {err.strerror or err}")
        summary = _finite_or_none({**summary, "record_errors": list(self.errors)})
        try:
            (self.out / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
        except OSError as err:
            self.errors.append(f"summary.json: {err.strerror or err}")
            summary["record_errors"] = list(self.errors)
        return summary

    def as_run(self, summary: dict[str, Any], guidance: lg.GuidanceConfig) -> Any:
        """The flight as a landguide.sim.Run look-alike, so that landguide.figures draws it."""
        t = self.table()
        col = {name: i for i, name in enumerate(CYCLE_COLUMNS)}

        def cols(*names: str) -> np.ndarray:
            return t[:, [col[n] for n in names]]

        records = {
            "t_s": t[:, col["t_s"]],
            "uav_ned_m": cols("uav_north_m", "uav_east_m", "uav_down_m"),
            "target_ned_m": np.column_stack([cols("target_north_m", "target_east_m"), np.zeros(len(t))]),
            "state": cols(*lg.STATE_FIELDS),
            "kinematics": cols("r_xy_dot_mps", "r_z_dot_mps", "psi_dot_rads", "theta_rad", "r_m"),
            "u": cols("v_p_dot_mps2", "alpha_p_dot_rads", "gamma_dot_rads"),
            "u_raw": cols("v_p_dot_raw", "alpha_p_dot_raw", "gamma_dot_raw"),
            "sliding": cols("s1", "s2", "s3"),
            "gains": cols("k_a", "k_b", "k_c", "k_1", "k_2", "k_3"),
            "phase": t[:, col["phase"]], "stage": t[:, col["stage"]],
            "status": t[:, col["status"]], "flags": t[:, col["flags"]],
        }

        return SimpleNamespace(
            scenario=SimpleNamespace(name=self.name, config=SimpleNamespace(guidance=guidance)),
            summary=SimpleNamespace(phase_switch_time_s=summary.get("phase_switch_time_s") or -1.0,
                                    stage_switch_times_s=summary.get("stage_switch_times_s") or []),
            records=records)

    def close(self) -> None:
        if self.tlog is not None:
            self.tlog.close()


def _finite_or_none(value: Any) -> Any:
    """JSON has no NaN or infinity: they become null."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {k: _finite_or_none(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_finite_or_none(v) for v in value]
    return value
