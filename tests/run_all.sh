#!/usr/bin/env bash
# Sets up and runs every test of landguide from a fresh clone: the GoogleTest suite (strict build, then ASan+UBSan),
# the core built with -fno-exceptions -fno-rtti, the install check, pytest against the installed package, and
# firmware_sim's conformance suite (which flies the stock guided_flight.py against it in real time), the SITL
# tests (where the binaries are), the docs site built strictly, and every benchmark run small, its results checked
# against the reference (benchmarks/check_bench.py). CI runs this.
#
#   bash tests/run_all.sh --quick   the everyday loop: the strict build and GoogleTest, the Python unit tests and
#                                   parity (pytest -m "not full"), one firmware_sim landing; it keeps .venv-test and
#                                   the builds between runs (incremental), so only its first run builds everything
#
# Installs what it needs: Debian's libgtest-dev and libeigen3-dev (apt-get, as root or with sudo), and a virtual
# environment .venv-test (fresh in the full run) with the package and its test extras from PyPI.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
jobs=$(nproc 2>/dev/null || echo 2)
step() { printf '\n=== %s\n' "$*"; }
quick=0
case "${1:-}" in
  --quick) quick=1 ;;
  "") ;;
  *) echo "usage: bash tests/run_all.sh [--quick]" >&2; exit 2 ;;
esac

step "system packages (GoogleTest, Eigen, a C++ compiler)"
need=()
for pkg in libgtest-dev libgmock-dev libeigen3-dev g++; do
  dpkg -s "$pkg" >/dev/null 2>&1 || need+=("$pkg")
done
if [ ${#need[@]} -gt 0 ]; then
  sudo=""; [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${need[@]}"
fi

if [ "$quick" -eq 1 ]; then
  step "virtual environment .venv-test (kept), landguide[test] rebuilt incrementally in build/wheel"
  [ -x .venv-test/bin/python ] || python3 -m venv .venv-test
  # shellcheck disable=SC1091
  . .venv-test/bin/activate
  python -m pip install -q --upgrade pip
  python -m pip install -q cmake ninja "scikit-build-core>=0.10" "pybind11>=2.12" "cmeel-eigen>=3.4"
  python -m pip install -q --no-build-isolation -Cbuild-dir=build/wheel ".[test]"
else
  step "fresh virtual environment .venv-test with landguide[test]"
  rm -rf .venv-test
  python3 -m venv .venv-test
  # shellcheck disable=SC1091
  . .venv-test/bin/activate
  python -m pip install -q --upgrade pip
  python -m pip install -q cmake ninja
  python -m pip install -q ".[test]"
fi

step "C++: strict build (-Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror) and GoogleTest"
cmake -S . -B build/test -G Ninja -DLANDGUIDE_BUILD_TESTS=ON -DLANDGUIDE_BUILD_BENCHMARKS=ON -DLANDGUIDE_STRICT=ON \
  -DCMAKE_BUILD_TYPE=Release
cmake --build build/test -j "$jobs"
ctest --test-dir build/test --output-on-failure -j "$jobs"

if [ "$quick" -eq 1 ]; then
  step "Python: the unit tests and parity (pytest -m 'not full'), one firmware_sim landing"
  python -m pytest tests/python -q -m "not full"
  python -m pytest -q "tests/bridge/test_fly_firmware_sim.py::test_lands_over_udp"
  exit 0
fi

step "C++: AddressSanitizer + UndefinedBehaviorSanitizer"
cmake -S . -B build/asan -G Ninja -DLANDGUIDE_BUILD_TESTS=ON -DLANDGUIDE_SANITIZE=ON -DCMAKE_BUILD_TYPE=Debug
cmake --build build/asan -j "$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build/asan --output-on-failure -j "$jobs"

step "C++: the core with -fno-exceptions -fno-rtti (companion-computer build)"
cmake -S . -B build/embedded -G Ninja -DLANDGUIDE_EMBEDDED=ON -DLANDGUIDE_STRICT=ON -DCMAKE_BUILD_TYPE=Release
cmake --build build/embedded -j "$jobs"

step "Python: pytest against the installed package, and firmware_sim's conformance suite"
python -m pytest tests/python tests/firmware_sim tests/bridge tests/sitl -q

step "docs: the site built strictly (mkdocs: a warning or a broken link fails; tests/python/test_params.py holds the parameter reference to the tables)"
mkdocs build --strict -d build/docs

step "benchmarks: each run small (built above in the strict build); what they compute checked, no time judged"
build/test/benchmarks/bench_step --smoke --check build/test/bench_check.json >/dev/null
python benchmarks/check_bench.py build/test/bench_check.json
python benchmarks/bench_python.py --smoke --cpp-bench build/test/benchmarks/bench_step --cpp-args=--smoke >/dev/null
python benchmarks/bench_sim.py --smoke >/dev/null
python benchmarks/bench_prediction.py --seeds 1 >/dev/null
python benchmarks/bench_bridge_loop.py --minutes 0.1 >/dev/null
if python -c "import sys; sys.path.insert(0, 'tests/sitl'); import sitl_process; sys.exit(bool(sitl_process.missing('arducopter')))"; then
  python benchmarks/sitl_landings.py --case stationary-zeta-pi/2 --out build/test/sitl_landings.json >/dev/null
else
  echo "sitl_landings.py not run: no ArduCopter SITL (LANDGUIDE_SITL_DIR)"
fi
