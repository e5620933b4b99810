"""The type stub of landguide._core is generated, not hand-written: it matches a fresh pybind11-stubgen run, and
a typed use of the public API passes `mypy --strict` against it, and the bridge passes mypy."""

from __future__ import annotations

import importlib.util
import pathlib
import subprocess
import sys

import pytest

import landguide

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.mark.full
def test_committed_stub_matches_a_fresh_generation() -> None:
    spec = importlib.util.spec_from_file_location("generate_stubs", ROOT / "python" / "tools" / "generate_stubs.py")
    assert spec is not None and spec.loader is not None
    tool = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(tool)
    committed = (ROOT / "python" / "landguide" / "_core.pyi").read_text()
    assert tool.generate() == committed, "stale stub: run python python/tools/generate_stubs.py"


def test_installed_package_ships_the_stub_and_py_typed() -> None:
    package = pathlib.Path(landguide.__file__).parent
    assert (package / "py.typed").is_file()
    assert (package / "_core.pyi").is_file()


@pytest.mark.full
def test_typed_usage_passes_mypy_strict() -> None:
    result = subprocess.run([sys.executable, "-m", "mypy", "--strict", "--no-incremental",
                             str(ROOT / "tests" / "python" / "typed_usage.py")],
                            capture_output=True, text=True, cwd=ROOT / "tests")
    assert result.returncode == 0, result.stdout + result.stderr


@pytest.mark.full
def test_the_bridge_passes_mypy() -> None:
    # pymavlink ships no types: its imports are Any; everything else is checked.
    result = subprocess.run([sys.executable, "-m", "mypy", "--no-incremental", "--ignore-missing-imports",
                             str(ROOT / "python" / "landguide" / "bridge")],
                            capture_output=True, text=True, cwd=ROOT / "tests")
    assert result.returncode == 0, result.stdout + result.stderr
