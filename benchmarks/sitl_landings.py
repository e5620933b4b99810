"""SITL landings for BENCHMARKS.md: the bridge on real ArduCopter SITL's ship, each case of tests/sitl/
test_ship_landing.py (or the ones named) flown N times, one SITL process per flight.

    python benchmarks/sitl_landings.py                         # every case once, the 200 m circle five times
    python benchmarks/sitl_landings.py --case circle-23m-zeta-pi/2 --runs 3

Per flight: time to the disarm, the touchdown figures at the box (estimated, and on SITL's truth), tracking errors
(the velocity sent against the one measured a cycle later; the final approach's distance from its line's point),
go-arounds and the loop's timing. Writes benchmarks/results/sitl_landings.json and prints a Markdown table.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import pathlib
import platform
import sys
import tempfile
import time

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests" / "sitl"))
from ship import SPEEDUP, fly_ship  # noqa: E402
from sitl_process import missing  # noqa: E402
from test_ship_landing import CASES  # noqa: E402


def tracking(record: pathlib.Path) -> dict[str, float | None]:
    rows = list(csv.DictReader(open(record / "cycles.csv")))

    def col(name: str) -> np.ndarray:
        return np.array([float(r[name]) for r in rows])

    sent = np.c_[col("sp_vn_mps"), col("sp_ve_mps"), col("sp_vd_mps")]
    meas = np.c_[col("uav_vn_mps"), col("uav_ve_mps"), col("uav_vd_mps")]
    dv = np.linalg.norm(sent[:-1] - meas[1:], axis=1)
    dv = dv[np.isfinite(dv)]
    line = np.linalg.norm(np.c_[col("final_err_x_m"), col("final_err_y_m"), col("final_err_z_m")], axis=1)
    line = line[np.isfinite(line)]

    def pct(v: np.ndarray, q: float) -> float | None:
        return float(np.percentile(v, q)) if len(v) else None

    return {"velocity_error_p50_mps": pct(dv, 50), "velocity_error_p95_mps": pct(dv, 95),
            "line_error_p50_m": pct(line, 50), "line_error_p95_m": pct(line, 95)}


def one(case: str, speedup: float) -> dict[str, object]:
    psize, speed, zeta, theta = CASES[case]
    with tempfile.TemporaryDirectory() as tmp:
        record = pathlib.Path(tmp) / "record"
        wall = time.monotonic()
        flight = fly_ship(record, psize_m=psize, speed_mps=speed, zeta_des=zeta, theta_des=theta, speedup=speedup)
        wall = time.monotonic() - wall
        s = flight.summary
        out: dict[str, object] = {
            "case": case, "landed": flight.result.landed, "reason": flight.result.reason, "wall_s": wall,
            "time_s": s.get("time_s"), "go_arounds": s.get("go_arounds"), "theta_des": theta,
            "estimated": {k: s.get(k) for k in ("relative_speed_mps", "relative_vertical_speed_mps", "zeta_error_rad",
                                                "theta_rad", "r_xy_m", "r_z_m")},
            "true": s.get("true", {}), "loop_timing": s.get("loop_timing", {}),
        }
        if (record / "cycles.csv").is_file():
            out["tracking"] = tracking(record)
        return out


def fmt(v: object, scale: float = 1.0, digits: int = 2) -> str:
    return "-" if not isinstance(v, (int, float)) or not math.isfinite(v) else f"{v * scale:.{digits}f}"


def table(flights: list[dict[str, object]]) -> str:
    lines = ["| case | landed | time s | rel. speed est / true m/s | vertical m/s | azimuth err est / true deg | "
             "elevation err est / true deg | on deck m | velocity err p50/p95 m/s | line err p50/p95 cm | "
             "go-arounds | p99 period err ms / missed |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    deg = 180 / math.pi
    for f in flights:
        e, t, tr, lt = f["estimated"], f["true"], f.get("tracking", {}), f["loop_timing"]  # type: ignore[index]
        th = f["theta_des"]
        lines.append(
            f"| {f['case']} | {'yes' if f['landed'] else 'NO: ' + str(f['reason'])} | {fmt(f['time_s'], digits=1)} | "
            f"{fmt(e['relative_speed_mps'])} / {fmt(t.get('relative_speed_mps'))} | "  # type: ignore[union-attr]
            f"{fmt(e['relative_vertical_speed_mps'])} | "
            f"{fmt(e['zeta_error_rad'], deg, 1)} / {fmt(t.get('zeta_error_rad'), deg, 1)} | "
            f"{fmt((e['theta_rad'] or math.nan) - th, deg, 1)} / {fmt(t.get('theta_rad', math.nan) - th, deg, 1)} | "
            f"{fmt(t.get('deck_offset_after_disarm_m'))} | "
            f"{fmt(tr.get('velocity_error_p50_mps'))}/{fmt(tr.get('velocity_error_p95_mps'))} | "
            f"{fmt(tr.get('line_error_p50_m'), 100, 1)}/{fmt(tr.get('line_error_p95_m'), 100, 1)} | "
            f"{f['go_arounds']} | {fmt(lt.get('period_error_p99_ms'))} / {lt.get('missed_cycles')} |")
    return "\n".join(lines)


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--case", action="append", choices=list(CASES), help="a case (repeatable; default: all)")
    p.add_argument("--runs", type=int, default=1, help="flights per case (default 1; the 200 m circle: 5)")
    p.add_argument("--speedup", type=float, default=SPEEDUP)
    p.add_argument("--out", type=pathlib.Path, default=ROOT / "benchmarks" / "results" / "sitl_landings.json")
    args = p.parse_args()
    why = missing("arducopter")
    if why:
        print(f"sitl_landings: {why}", file=sys.stderr)
        return 2
    cases = args.case or list(CASES)
    flights = []
    for case in cases:
        runs = args.runs if args.case or case != "circle-200m-zeta-pi/2" else max(args.runs, 5)
        for _ in range(runs):
            flights.append(one(case, args.speedup))
            print(table(flights[-1:]).splitlines()[-1], flush=True)
    args.out.write_text(json.dumps({"date": time.strftime("%Y-%m-%d"), "machine": platform.platform(),
                                    "cpus": __import__("os").cpu_count(), "speedup": args.speedup,
                                    "flights": flights}, indent=2, default=float) + "\n")
    print("\n" + table(flights))
    return 0 if all(f["landed"] for f in flights) else 1


if __name__ == "__main__":
    sys.exit(main())
