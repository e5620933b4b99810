#!/usr/bin/env bash
# Builds the C++ benchmark, runs it and the Python benchmarks in one run, writes benchmarks/results/core.json
# (every figure) and benchmarks/results/core.md (the Markdown table).
#
# Needs: cmake >= 3.18, a C++17 compiler, Eigen 3 (system package, or cmeel-eigen in $PYTHON), and landguide
# installed in the active Python (`pip install .`). Run from anywhere:
#
#   benchmarks/run.sh                    # build/bench, default settings
#   BUILD_DIR=/tmp/bench benchmarks/run.sh --pin 1
#   BENCH_NATIVE=1 benchmarks/run.sh     # also a -march=native build of bench_step (results/core-native.json)
#
# Arguments are passed to bench_python.py (see `python benchmarks/bench_python.py --help`). Figures depend on the
# machine and its load: quote medians and ratios from one run. Nothing here fails on a slow result.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

if [[ -z "${PYTHON:-}" ]]; then
  if command -v python >/dev/null 2>&1; then PYTHON=python; else PYTHON=python3; fi
fi
PYTHON="$(command -v "$PYTHON")"
BUILD_DIR="${BUILD_DIR:-build/bench}"
RESULTS="${RESULTS:-benchmarks/results}"
JOBS="$(nproc 2>/dev/null || echo 2)"

if ! "$PYTHON" -c "import landguide" >/dev/null 2>&1; then
  echo "run.sh: 'import landguide' fails in $PYTHON; install it first (pip install .)" >&2
  exit 1
fi

echo "== configure and build bench_step (Release) in $BUILD_DIR" >&2
cmake -S . -B "$BUILD_DIR" -DLANDGUIDE_BUILD_BENCHMARKS=ON -DCMAKE_BUILD_TYPE=Release \
  -DPython_EXECUTABLE="$PYTHON" >/dev/null
cmake --build "$BUILD_DIR" --target bench_step --parallel "$JOBS"
BENCH="$BUILD_DIR/benchmarks/bench_step"

mkdir -p "$RESULTS"
echo "== run (C++ then Python, one run)" >&2
"$PYTHON" benchmarks/bench_python.py --cpp-bench "$BENCH" --json "$RESULTS/core.json" "$@" | tee "$RESULTS/core.md"

if [[ "${BENCH_NATIVE:-0}" == "1" ]]; then
  echo "== -march=native build of bench_step in $BUILD_DIR-native" >&2
  cmake -S . -B "$BUILD_DIR-native" -DLANDGUIDE_BUILD_BENCHMARKS=ON -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CXX_FLAGS=-march=native -DPython_EXECUTABLE="$PYTHON" >/dev/null
  cmake --build "$BUILD_DIR-native" --target bench_step --parallel "$JOBS"
  "$BUILD_DIR-native/benchmarks/bench_step" --json "$RESULTS/core-native.json" >/dev/null
fi
echo "== wrote $RESULTS/core.json and $RESULTS/core.md" >&2
