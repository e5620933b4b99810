#!/usr/bin/env bash
# Builds the C++ benchmark, runs it and the Python benchmarks in one run, writes benchmarks/results/core.json
# (every figure), benchmarks/results/core.md (the Markdown table) and benchmarks/results/machine.txt (lscpu, nproc,
# free -h, compiler, Python, date).
#
# Needs only a C++17 compiler and Python 3: where the active Python cannot import landguide, a virtual environment
# build/bench-venv gets it (`pip install .`, which brings Eigen as cmeel-eigen, and cmake and ninja); where no
# system Eigen is found, cmeel-eigen is installed into the Python that runs the build. Run from anywhere:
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
  VENV="${BENCH_VENV:-build/bench-venv}"
  echo "== 'import landguide' fails in $PYTHON: installing it into $VENV" >&2
  [[ -x "$VENV/bin/python" ]] || "$PYTHON" -m venv "$VENV"
  PYTHON="$ROOT/$VENV/bin/python"
  [[ "$VENV" = /* ]] && PYTHON="$VENV/bin/python"
  "$PYTHON" -m pip install -q --upgrade pip
  "$PYTHON" -m pip install -q cmake ninja cmeel-eigen .
fi
# bench_step's build finds Eigen as the package does (cmake/LandguideFindEigen.cmake): the system's, else cmeel-eigen.
if ! "$PYTHON" -m cmeel cmake >/dev/null 2>&1 && [[ ! -e /usr/include/eigen3/Eigen/Core ]]; then
  "$PYTHON" -m pip install -q cmeel-eigen
fi
if ! command -v cmake >/dev/null 2>&1; then
  "$PYTHON" -m pip install -q cmake ninja
  PATH="$(dirname "$PYTHON"):$PATH"
fi

echo "== configure and build bench_step (Release) in $BUILD_DIR" >&2
# Python_EXECUTABLE is only read when Eigen comes from cmeel-eigen (cmake/LandguideFindEigen.cmake); the configure
# log (with CMake's "not used" notice otherwise) is shown only on failure.
configure() {
  local log
  log="$(mktemp)"
  if ! cmake "$@" >"$log" 2>&1; then cat "$log" >&2; rm -f "$log"; exit 1; fi
  rm -f "$log"
}
configure -S . -B "$BUILD_DIR" -DLANDGUIDE_BUILD_BENCHMARKS=ON -DCMAKE_BUILD_TYPE=Release \
  -DPython_EXECUTABLE="$PYTHON"
cmake --build "$BUILD_DIR" --target bench_step --parallel "$JOBS"
BENCH="$BUILD_DIR/benchmarks/bench_step"

mkdir -p "$RESULTS"
{
  echo "date: $(date)"
  echo "command: benchmarks/run.sh $*"
  echo "nproc: $(nproc 2>/dev/null || echo '?')"
  CXX_USED="$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$BUILD_DIR/CMakeCache.txt" | head -n 1)"
  echo "compiler: ${CXX_USED:-?} ($("${CXX_USED:-c++}" --version 2>/dev/null | head -n 1))"
  echo "python: $("$PYTHON" -c 'import sys, numpy, landguide; print(sys.version.split()[0], "numpy", numpy.__version__, "landguide", landguide.__version__)')"
  echo "loadavg: $(cat /proc/loadavg 2>/dev/null || echo '?')"
  echo; lscpu 2>/dev/null || true
  echo; free -h 2>/dev/null || true
} >"$RESULTS/machine.txt"
echo "== run (C++ then Python, one run)" >&2
"$PYTHON" benchmarks/bench_python.py --cpp-bench "$BENCH" --json "$RESULTS/core.json" "$@" | tee "$RESULTS/core.md"

if [[ "${BENCH_NATIVE:-0}" == "1" ]]; then
  echo "== -march=native build of bench_step in $BUILD_DIR-native" >&2
  configure -S . -B "$BUILD_DIR-native" -DLANDGUIDE_BUILD_BENCHMARKS=ON -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CXX_FLAGS=-march=native -DPython_EXECUTABLE="$PYTHON"
  cmake --build "$BUILD_DIR-native" --target bench_step --parallel "$JOBS"
  "$BUILD_DIR-native/benchmarks/bench_step" --json "$RESULTS/core-native.json" >/dev/null
fi
echo "== wrote $RESULTS/core.json, $RESULTS/core.md and $RESULTS/machine.txt" >&2
