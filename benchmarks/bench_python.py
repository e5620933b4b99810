#!/usr/bin/env python3
"""landguide benchmarks from Python, in one run (medians of repeats; the machine may be shared and noisy).

Measures

  (a) one ``Guidance.step(state)`` call through the bindings (default config and fixed gains), and
      ``Guidance.step(state, cmd)`` writing the caller's Command, ns per call (timed as statements, as ``python -m
      timeit`` does, with no lambda around the call);
  (b) one ``landguide.evaluate_law(state, params)`` call, ns per call;
  (c) one reference step: ``reference.law(...)`` on one scalar state (and ``ReferenceGuidance.step``), ns per call;
  (d) batch throughput of ``landguide.evaluate_law_batch(states (N, 11), params)``, states/s on one core;
  (e) the reference vectorized over the same N states, states/s, for comparison;

and, when given the path of the C++ benchmark binary (``--cpp-bench``), runs it in the same run, before and
after the Python part, so that the ratio "reference step / C++ step" compares figures taken a minute apart on the
same machine (the ratios use the mean of the two C++ medians; their spread shows the machine's drift). The
per-call figures (a)-(c) are timed in interleaved rounds, as are (d) and (e), so that a burst of load on a shared
machine hits them alike. Writes every figure to a JSON file (``--json``) and prints a Markdown table. Nothing
here asserts a time: benchmarks measure.

Usage::

    python benchmarks/bench_python.py --cpp-bench build/bench/benchmarks/bench_step \\
        --json benchmarks/results/core.json
"""

from __future__ import annotations

import argparse
import datetime as _dt
import gc
import hashlib
import json
import os
import platform
import statistics
import subprocess
import sys
import time
import timeit
from pathlib import Path

# One core: numpy's BLAS (used by the reference's batched solve) must not start worker threads that spin on the
# other core and steal time from whatever is timed next. Set before numpy is imported; an explicit setting wins.
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import numpy as np  # noqa: E402

import landguide as lg  # noqa: E402
from landguide import reference as ref  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
# The paper's Table 1 and 2 gains, and the reference guidance for the core's default or fixed-gain config.
from check_bench import G1, G2, limits_dict, mirror  # noqa: E402

# Algorithm 1's constants for the reference: the core's defaults (the paper's Section IV values), field by field.
LIMITS = limits_dict(lg.Limits())

# Targets (BENCHMARKS.md). Reported as met / not met; never asserted.
TARGET_CPP_STEP_NS = {"step_default_track": 120.0, "step_default_random": 200.0}
TARGET_PY_STEP_NS = 400.0
TARGET_BATCH_STATES_PER_S = 8.0e6
TARGET_REF_LAW_NS = 30_000.0


# ---------------------------------------------------------------------------------------------------------------
# States


def random_states(n: int, seed: int) -> np.ndarray:
    """(n, 11) states in STATE_FIELDS order over the envelope of bench_step.cpp (same ranges, other numbers)."""
    rng = np.random.default_rng(seed)
    cols = {
        "r_xy": rng.uniform(1.0, 100.0, n),
        "r_z": rng.uniform(-100.0, -1.0, n),
        "psi": rng.uniform(-np.pi, np.pi, n),
        "v_p": rng.uniform(1.0, 10.0, n),
        "alpha_p": rng.uniform(-np.pi, np.pi, n),
        "gamma": rng.uniform(-np.pi / 3, np.pi / 3, n),
        "v_t": rng.uniform(0.0, 5.0, n),
        "alpha_t": rng.uniform(-np.pi, np.pi, n),
        "v_t_dot": rng.uniform(-0.5, 0.5, n),
        "alpha_t_dot": rng.uniform(-0.1, 0.1, n),
        "alpha_t_ddot": rng.uniform(-0.02, 0.02, n),
    }
    return np.ascontiguousarray(np.stack([cols[f] for f in lg.STATE_FIELDS], axis=1))


def fixed_config() -> "lg.GuidanceConfig":
    return lg.GuidanceConfig(tuning=lg.Tuning.Fixed, gains=lg.Gains(**G1), gains_phase2=lg.Gains(**G2))


# ---------------------------------------------------------------------------------------------------------------
# Timing


def _calibrate(timer: timeit.Timer, min_time_s: float) -> int:
    """Calls per timeit repeat so that one repeat takes at least min_time_s."""
    number = 1
    while True:
        t = timer.timeit(number)
        if t >= min_time_s or number >= 10_000_000:
            return number
        number = max(number * 2, int(number * min_time_s / max(t, 1e-9) * 1.1))


def interleaved_per_call(fns: dict, repeats: int, min_time_s: float, namespace: dict | None = None) -> dict:
    """ns per call of each fn(), or of each statement (a string, run in `namespace`, so no lambda's call is timed
    with it): `repeats` rounds, each timing `number` calls of every fn in turn (timeit, garbage collector off while
    timing), so a burst of load on the machine hits every fn alike. Median and min over the rounds."""
    timers = {k: timeit.Timer(f, globals=namespace) for k, f in fns.items()}
    numbers = {k: _calibrate(t, min_time_s) for k, t in timers.items()}
    runs: dict = {k: [] for k in fns}
    for _ in range(repeats):
        for k, t in timers.items():
            runs[k].append(t.timeit(numbers[k]) / numbers[k] * 1e9)
    return {k: {"median_ns": statistics.median(v), "min_ns": min(v), "max_ns": max(v), "repeats": repeats,
                "number": numbers[k], "runs_ns": v} for k, v in runs.items()}


def interleaved_throughput(fns: dict, n: int, repeats: dict) -> dict:
    """States per second of each fn() over n states, in rounds (each fn once per round while it has repeats
    left): median of the wall times; the process's CPU time over wall time beside it (1.0: one core, busy)."""
    walls: dict = {k: [] for k in fns}
    cpus: dict = {k: [] for k in fns}
    for i in range(max(repeats.values())):
        for k, fn in fns.items():
            if i >= repeats[k]:
                continue
            gc.collect()
            c0, t0 = time.process_time(), time.perf_counter()
            out = fn()
            t1, c1 = time.perf_counter(), time.process_time()
            del out
            walls[k].append(t1 - t0)
            cpus[k].append(c1 - c0)
    res = {}
    for k in fns:
        med = statistics.median(walls[k])
        res[k] = {"median_s": med, "min_s": min(walls[k]), "max_s": max(walls[k]), "states_per_s": n / med,
                  "best_states_per_s": n / min(walls[k]), "cpu_over_wall": statistics.median(cpus[k]) / med,
                  "repeats": repeats[k], "n": n, "runs_s": walls[k]}
    return res


# ---------------------------------------------------------------------------------------------------------------
# Environment


def _sh(cmd: list[str]) -> str:
    try:
        return subprocess.run(cmd, capture_output=True, text=True, check=False, timeout=30).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return ""


def load_snapshot() -> dict:
    """1-minute load average and the cumulative CPU jiffies (incl. steal) of /proc/stat, to judge the run's noise."""
    snap: dict = {"time": time.time()}
    try:
        snap["loadavg_1m"] = float(Path("/proc/loadavg").read_text().split()[0])
        f = Path("/proc/stat").read_text().splitlines()[0].split()[1:]
        vals = [int(x) for x in f]
        snap["jiffies_total"] = sum(vals[:8])
        snap["jiffies_idle"] = vals[3] + vals[4]
        snap["jiffies_steal"] = vals[7] if len(vals) > 7 else 0
    except (OSError, ValueError, IndexError):
        pass
    return snap


def load_summary(a: dict, b: dict) -> dict:
    """Machine-wide busy and steal fractions between two snapshots (all CPUs, every process)."""
    out = {"loadavg_1m_start": a.get("loadavg_1m"), "loadavg_1m_end": b.get("loadavg_1m")}
    if "jiffies_total" in a and "jiffies_total" in b:
        tot = max(b["jiffies_total"] - a["jiffies_total"], 1)
        out["busy_fraction"] = 1.0 - (b["jiffies_idle"] - a["jiffies_idle"]) / tot
        out["steal_fraction"] = (b["jiffies_steal"] - a["jiffies_steal"]) / tot
    return out


def environment() -> dict:
    model = ""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return {
        "date": _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds"),
        "python": sys.version.split()[0],
        "python_executable": sys.executable,
        "numpy": np.__version__,
        "landguide": lg.__version__,
        "landguide_path": str(Path(lg.__file__).parent),
        "platform": platform.platform(),
        "cpu_model": model,
        "nproc": os.cpu_count(),
        "affinity": sorted(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else None,
        "blas_threads": {v: os.environ.get(v) for v in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")},
    }


def staleness(repo: Path) -> dict:
    """Whether the installed landguide may lag the source tree this script sits in (a warning, not an error)."""
    installed = Path(lg.__file__).parent
    info: dict = {"repo": str(repo), "installed": str(installed), "python_files_differ": [], "core_older_than": []}
    src_py = repo / "python" / "landguide"
    if not src_py.is_dir():
        info["checked"] = False
        return info
    info["checked"] = True
    for f in sorted(src_py.glob("*.py")):
        g = installed / f.name
        if not g.exists() or hashlib.sha256(f.read_bytes()).digest() != hashlib.sha256(g.read_bytes()).digest():
            info["python_files_differ"].append(f.name)
    cores = sorted(installed.glob("_core*.so")) + sorted(installed.glob("_core*.pyd"))
    if cores:
        t_core = cores[0].stat().st_mtime
        for d in (repo / "cpp", repo / "python" / "bindings"):
            for f in d.rglob("*"):
                if f.is_file() and f.suffix in {".cpp", ".hpp", ".in", ".txt"} and f.stat().st_mtime > t_core:
                    info["core_older_than"].append(str(f.relative_to(repo)))
    info["stale"] = bool(info["python_files_differ"] or info["core_older_than"])
    return info


# ---------------------------------------------------------------------------------------------------------------
# C++ benchmark


def run_cpp(path: str, extra: list[str]) -> dict:
    proc = subprocess.run([path, *extra], capture_output=True, text=True, check=True)
    sys.stderr.write(proc.stderr)
    lines = [ln for ln in proc.stdout.splitlines() if ln.startswith("{")]
    return json.loads(lines[-1])


# ---------------------------------------------------------------------------------------------------------------


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--cpp-bench", help="path of the bench_step binary; run in the same run for the ratios")
    ap.add_argument("--cpp-args", default="", help="extra arguments for bench_step, e.g. '--pin 1'")
    ap.add_argument("--cpp-once", action="store_true",
                    help="run bench_step only before the Python part (default: before and after)")
    ap.add_argument("--json", help="write the results here")
    ap.add_argument("--n-batch", type=int, default=1_000_000, help="states of the batch benchmark (default 1e6)")
    ap.add_argument("--batch-repeats", type=int, default=7)
    ap.add_argument("--ref-batch-repeats", type=int, default=3)
    ap.add_argument("--repeats", type=int, default=15, help="timeit repeats of the per-call figures")
    ap.add_argument("--min-time", type=float, default=0.1, help="seconds per timeit repeat (at least)")
    ap.add_argument("--no-ref-batch", action="store_true", help="skip (e) the vectorized reference")
    ap.add_argument("--pin", type=int, default=None, help="pin this process (and bench_step) to one CPU")
    ap.add_argument("--seed", type=int, default=20240601)
    ap.add_argument("--smoke", action="store_true",
                    help="a check that it runs, for CI: tiny sizes, one repeat, and exit 1 unless the core's commands "
                         "agree with the reference to 1e-9 (nothing timed is judged)")
    args = ap.parse_args(argv)
    if args.smoke:
        args.n_batch, args.batch_repeats, args.ref_batch_repeats = 20_000, 1, 1
        args.repeats, args.min_time = 1, 1e-3

    if args.pin is not None and hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {args.pin})

    repo = Path(__file__).resolve().parent.parent
    snap0 = load_snapshot()
    env = environment()
    stale = staleness(repo)
    if stale.get("stale"):
        print(f"WARNING: the installed landguide ({stale['installed']}) may be stale against {repo}: "
              f"python files differ: {stale['python_files_differ']}, sources newer than _core: "
              f"{stale['core_older_than'][:5]}", file=sys.stderr)

    results: dict = {"environment": env, "staleness": stale, "python": {}, "cpp": None, "ratios": {}}
    py = results["python"]

    # --- C++ first (nothing of ours allocated yet).
    cpp = None
    extra = args.cpp_args.split()
    if args.cpp_bench:
        if args.pin is not None and "--pin" not in extra:
            extra += ["--pin", str(args.pin)]
        print(f"running {args.cpp_bench} {' '.join(extra)} ...", file=sys.stderr)
        cpp = run_cpp(args.cpp_bench, extra)
        results["cpp"] = cpp

    # --- Single states.
    states = random_states(4096, args.seed)
    s_arr = states[0].copy()
    s_arr[0], s_arr[1] = 30.0, -20.0  # a phase-1 state (r_xy > R_switch) for the stateful calls
    state = lg.EngagementState.from_array(s_arr)
    state_dict = {f: float(v) for f, v in zip(lg.STATE_FIELDS, s_arr)}
    params = lg.LawParams(surface=lg.Surface.OnePhase, gains=lg.Gains(**G1))
    th, ze, xi = np.pi / 4, 0.0, 0.0

    # (a) Guidance.step through the bindings. Same state each call: after the first step no new stage starts,
    # so this is the binding cost plus a non-re-tuning step. The loop variant walks 4096 random states.
    g_default = lg.Guidance()
    g_fixed = lg.Guidance(fixed_config())
    g_loop = lg.Guidance(fixed_config())
    state_objs = [lg.EngagementState.from_array(row) for row in states]
    loop_step = g_loop.step

    def step_loop():
        for x in state_objs:
            loop_step(x)

    # (c) the reference on one scalar state, and its guidance mirror.
    rg_fixed = mirror(fixed=True)
    rg_default = mirror(fixed=False)
    ref_out = ref.law(state_dict, G1, "one_phase", th, ze, xi, 3, 5, LIMITS)
    core_out = lg.evaluate_law(state, params)
    py["reference_law_vs_core_max_abs_du"] = float(np.max(np.abs(np.asarray(ref_out["u"]) - np.asarray(core_out.u))))

    # (d') evaluate_law_batch on 4096 states (480 KB of outputs, reused memory), beside (d) below.
    small = np.ascontiguousarray(states)

    # Statements, timed as `python -m timeit` would (no lambda around the call).
    cmd = lg.Command()  # the caller's Command that step(state, out) writes into
    namespace = dict(g_default=g_default, g_fixed=g_fixed, state=state, cmd=cmd, lg=lg, params=params, small=small,
                     step_loop=step_loop, ref=ref, state_dict=state_dict, G1=G1, th=th, ze=ze, xi=xi, LIMITS=LIMITS,
                     rg_fixed=rg_fixed, rg_default=rg_default)
    calls = {
        "call_floor": "g_default._call_floor(state)",  # the binding alone: step's call, no step
        "call_floor_out": "g_default._call_floor(state, cmd)",
        "step_default": "g_default.step(state)",
        "step_default_out": "g_default.step(state, cmd)",
        "step_fixed": "g_fixed.step(state)",
        "step_fixed_out": "g_fixed.step(state, cmd)",
        "step_fixed_loop_random": "step_loop()",
        "evaluate_law": "lg.evaluate_law(state, params)",
        "batch_4096": "lg.evaluate_law_batch(small, params)",
        "reference_law": "ref.law(state_dict, G1, 'one_phase', th, ze, xi, 3, 5, LIMITS)",
        "reference_guidance_step_fixed": "rg_fixed.step(state_dict)",
        "reference_guidance_step_default": "rg_default.step(state_dict)",
    }
    for stmt in calls.values():  # first calls: the stateful objects take their first stage here
        exec(stmt, namespace)
    print(f"timing (a), (b), (c) interleaved: {', '.join(calls)} ...", file=sys.stderr)
    py.update(interleaved_per_call(calls, args.repeats, args.min_time, namespace))
    for key in ("median_ns", "min_ns", "max_ns"):
        py["step_fixed_loop_random"][key] /= len(state_objs)
    py["step_fixed_loop_random"]["runs_ns"] = [v / len(state_objs) for v in py["step_fixed_loop_random"]["runs_ns"]]
    py["step_fixed_loop_random"]["items"] = len(state_objs)
    py["batch_4096"]["n"] = len(small)
    py["batch_4096"]["states_per_s"] = len(small) / (py["batch_4096"]["median_ns"] * 1e-9)

    # (d) batch throughput and (e) the vectorized reference, interleaved.
    n = args.n_batch
    big = random_states(n, args.seed + 7)
    cols = {f: big[:, j] for j, f in enumerate(lg.STATE_FIELDS)}
    lg.evaluate_law_batch(big[:1000], params)  # warm-up
    batch_fns = {"batch": lambda: lg.evaluate_law_batch(big, params)}
    reps = {"batch": args.batch_repeats}
    if not args.no_ref_batch:
        batch_fns["reference_batch"] = lambda: ref.law(cols, G1, "one_phase", th, ze, xi, 3, 5, LIMITS)
        reps["reference_batch"] = args.ref_batch_repeats
    print(f"timing (d), (e) interleaved, N = {n} ...", file=sys.stderr)
    py.update(interleaved_throughput(batch_fns, n, reps))
    core_batch = lg.evaluate_law_batch(big, params)
    ref_batch_scale = 1.0
    ok = core_batch["status"] == 0
    py["batch_ok_fraction"] = float(np.mean(ok))
    if not args.no_ref_batch:
        ref_big = ref.law(cols, G1, "one_phase", th, ze, xi, 3, 5, LIMITS)
        py["reference_batch_vs_core_max_abs_du"] = float(np.max(np.abs(ref_big["u"][ok] - core_batch["u"][ok])))
        ref_batch_scale = float(np.max(np.abs(ref_big["u"][ok])))
        del ref_big
    del big, cols, core_batch

    # --- C++ again: the spread of the two C++ runs brackets the drift of the machine during the Python part.
    if args.cpp_bench and not args.cpp_once:
        print(f"running {args.cpp_bench} again ...", file=sys.stderr)
        results["cpp_after"] = run_cpp(args.cpp_bench, extra)

    # --- Ratios (same run): the reference against the mean of the C++ medians before and after.
    r = results["ratios"]
    ref_ns = py["reference_law"]["median_ns"]
    if cpp is not None:
        def cpp_ns(case: str) -> float:
            vals = [cpp["cases"][case]["batch"]["median_ns"]]
            if results.get("cpp_after"):
                vals.append(results["cpp_after"]["cases"][case]["batch"]["median_ns"])
            return statistics.fmean(vals)

        r["cpp_median_ns_used"] = {k: cpp_ns(k) for k in cpp["cases"]}
        have = cpp["cases"]  # all six unless bench_step ran with --only
        for name, num, case in (
                ("reference_law_over_cpp_step_default_track", ref_ns, "step_default_track"),
                ("reference_law_over_cpp_step_default_random", ref_ns, "step_default_random"),
                ("reference_law_over_cpp_step_fixed_random", ref_ns, "step_fixed_random"),
                ("reference_law_over_cpp_evaluate_law", ref_ns, "evaluate_law_random"),
                ("reference_guidance_over_cpp_step_default_track", py["reference_guidance_step_default"]["median_ns"],
                 "step_default_track"),
                ("python_step_over_cpp_step_default_track", py["step_default"]["median_ns"], "step_default_track")):
            if case in have:
                r[name] = num / cpp_ns(case)
    if "reference_batch" in py:
        r["batch_over_reference_batch"] = py["batch"]["states_per_s"] / py["reference_batch"]["states_per_s"]

    env["load"] = load_summary(snap0, load_snapshot())
    results["markdown"] = markdown(results)
    print(results["markdown"])
    if args.json:
        out = Path(args.json)
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(json.dumps(results, indent=2) + "\n")
        print(f"wrote {out}", file=sys.stderr)
    if args.smoke:
        # What was timed computed the law: the core against the reference, one state and the whole batch.
        worst = max(py["reference_law_vs_core_max_abs_du"] / max(1.0, float(np.max(np.abs(ref_out["u"])))),
                    py.get("reference_batch_vs_core_max_abs_du", 0.0) / max(1.0, ref_batch_scale))
        if not (py["batch_ok_fraction"] > 0.99 and worst <= 1e-9):
            print(f"bench_python --smoke: the core disagrees with the reference (relative {worst:.3g}, batch Ok "
                  f"fraction {py['batch_ok_fraction']:.3f})", file=sys.stderr)
            return 1
        print(f"bench_python --smoke: the core agrees with the reference (relative {worst:.3g})", file=sys.stderr)
    return 0


def _met(ok: bool) -> str:
    return "yes" if ok else "**no**"


def markdown(res: dict) -> str:
    """The table: each figure with its floor (what it cannot do without, timed in the same run) and the ratio."""
    py, cpp, r = res["python"], res["cpp"], res["ratios"]
    rows = []
    law_floor = None
    if cpp is not None:
        c = cpp["cases"]
        oh = cpp["clock_overhead"]["median_ns"]
        if "floor_trig" in c and "floor_solve3" in c:
            trig, solve = c["floor_trig"]["batch"]["median_ns"], c["floor_solve3"]["batch"]["median_ns"]
            law_floor = trig + solve
        for key, label in (("step_default_track", "C++ `Guidance::step`, default config, approach tracks"),
                           ("step_default_random", "C++ `Guidance::step`, default config, random states"),
                           ("step_fixed_random", "C++ `Guidance::step`, fixed gains, random states"),
                           ("step_fixed_track", "C++ `Guidance::step`, fixed gains, approach tracks"),
                           ("evaluate_law_random", "C++ `evaluate_law`, random states"),
                           ("select_gains_random", "C++ `select_gains` (cost of a stage switch)")):
            if key not in c:
                continue
            b, k = c[key]["batch"], c[key]["call_net"]
            target = TARGET_CPP_STEP_NS.get(key)
            floor = "-"
            if law_floor is not None and key != "select_gains_random":
                floor = f"{law_floor:.0f} ns ({b['median_ns'] / law_floor:.2f}x)"
            rows.append((label, f"{b['median_ns']:.0f} ns (p99 {b['p99_ns']:.0f}; per call {k['median_ns']:.0f}, "
                                f"p99 {k['p99_ns']:.0f})", floor, f"<= {target:.0f} ns" if target else "-",
                         _met(b["median_ns"] <= target) if target else "-"))
        for key, label in (("floor_trig", "floor: the law's transcendental calls (3 sin+cos, atan2, hypot, 3 pow)"),
                           ("floor_solve3", "floor: the law's 3x3 solve (cofactor inverse, rcond, A^-1 B)"),
                           ("floor_lu3", "for comparison: Eigen PartialPivLU 3x3 solve")):
            if key in c:
                rows.append((label, f"{c[key]['batch']['median_ns']:.0f} ns", "-", "-", "-"))
        rows.append(("steady_clock::now() pair (subtracted from per-call)", f"{oh:.0f} ns", "-", "-", "-"))
        after = res.get("cpp_after")
        if after:
            a = after["cases"]
            parts = [f"{label} {a[key]['batch']['median_ns']:.0f} ns"
                     for key, label in (("step_default_track", "tracks"), ("step_default_random", "random"),
                                        ("evaluate_law_random", "evaluate_law")) if key in a]
            rows.append(("C++ rerun after the Python part (drift check)", ", ".join(parts), "-", "-", "-"))
    cpp_track = r.get("cpp_median_ns_used", {}).get("step_default_track")
    for floor_key, floor_label in (("call_floor", "`Guidance._call_floor(state)`"),
                                   ("call_floor_out", "`Guidance._call_floor(state, cmd)`")):
        if floor_key in py:
            rows.append((f"Python {floor_label}: the binding alone (step's call, no step)",
                         f"{py[floor_key]['median_ns']:.0f} ns", "-", "-", "-"))
    for key, floor_key, label in (
            ("step_default", "call_floor", "Python `Guidance.step(state)`, default config"),
            ("step_default_out", "call_floor_out", "Python `Guidance.step(state, cmd)` (writes the caller's `Command`), default config"),
            ("step_fixed", "call_floor", "Python `Guidance.step(state)`, fixed gains"),
            ("step_fixed_out", "call_floor_out", "Python `Guidance.step(state, cmd)`, fixed gains")):
        if key not in py:
            continue
        v = py[key]["median_ns"]
        floor = "-"
        if floor_key in py and law_floor:
            f = py[floor_key]["median_ns"] + law_floor
            floor = f"{f:.0f} ns = binding + law floor ({v / f:.2f}x)"
        rows.append((label, f"{v:.0f} ns (min {py[key]['min_ns']:.0f})", floor, f"<= {TARGET_PY_STEP_NS:.0f} ns",
                     _met(v <= TARGET_PY_STEP_NS)))
    v = py["step_fixed_loop_random"]["median_ns"]
    rows.append(("Python loop `for s in 4096 states: g.step(s)`, fixed gains", f"{v:.0f} ns per step", "-", "-", "-"))
    rows.append(("Python `evaluate_law(state, params)`", f"{py['evaluate_law']['median_ns']:.0f} ns", "-", "-", "-"))
    b = py["batch"]
    floor = "-"
    if law_floor:
        floor = f"{1e3 / law_floor:.2f} M states/s = 1 / law floor ({b['states_per_s'] * law_floor / 1e9:.2f}x)"
    rows.append((f"`evaluate_law_batch`, N = {b['n']:,}", f"{b['states_per_s'] / 1e6:.2f} M states/s "
                 f"({b['median_s'] * 1e3:.0f} ms; cpu/wall {b['cpu_over_wall']:.2f})", floor,
                 f">= {TARGET_BATCH_STATES_PER_S / 1e6:.0f} M states/s",
                 _met(b["states_per_s"] >= TARGET_BATCH_STATES_PER_S)))
    b4 = py["batch_4096"]
    rows.append((f"`evaluate_law_batch`, N = {b4['n']:,} (outputs stay in cache)",
                 f"{b4['states_per_s'] / 1e6:.2f} M states/s", "-", "-", "-"))
    v = py["reference_law"]["median_ns"]
    rows.append(("reference `law` on one scalar state", f"{v / 1e3:.0f} us",
                 f"C++ step x{v / cpp_track:,.0f}" if cpp_track else "-", f"<= {TARGET_REF_LAW_NS / 1e3:.0f} us",
                 _met(v <= TARGET_REF_LAW_NS)))
    rows.append(("reference `ReferenceGuidance.step`, default config",
                 f"{py['reference_guidance_step_default']['median_ns'] / 1e3:.0f} us", "-", "-", "-"))
    if "reference_batch" in py:
        rb = py["reference_batch"]
        rows.append((f"reference `law` vectorized, N = {rb['n']:,}", f"{rb['states_per_s'] / 1e6:.2f} M states/s", "-",
                     "-", "-"))
    if "batch_over_reference_batch" in r:
        rows.append(("batch / vectorized reference", f"{r['batch_over_reference_batch']:.1f}x", "-", "-", "-"))
    out = ["| measurement | median | floor (ratio) | target | met |", "|---|---|---|---|---|"]
    out += [f"| {a} | {b} | {c} | {d} | {e} |" for a, b, c, d, e in rows]
    load = res["environment"].get("load", {})
    if "busy_fraction" in load:
        out.append("")
        out.append(f"Machine during the run: {100 * load['busy_fraction']:.0f}% of all CPUs busy (every process, this "
                   f"one included), steal {100 * load['steal_fraction']:.1f}%, load average "
                   f"{load['loadavg_1m_start']:.2f} -> {load['loadavg_1m_end']:.2f}.")
    return "\n".join(out)


if __name__ == "__main__":
    sys.exit(main())
