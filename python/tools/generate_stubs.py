"""Generates python/landguide/_core.pyi from the installed compiled module with pybind11-stubgen.

Run after changing python/bindings/core.cpp (tests/python/test_stubs.py fails until the stub matches):
    python python/tools/generate_stubs.py
"""

from __future__ import annotations

import pathlib
import subprocess
import sys
import tempfile

STUB = pathlib.Path(__file__).resolve().parents[1] / "landguide" / "_core.pyi"
ENUMS = "Surface|Scheme|Tuning|Result|CommandFlag|MotionKind|WindProfile|StopReason|FixVerdict:landguide._core"


def generate() -> str:
    """The stub text pybind11-stubgen writes for the installed landguide._core."""
    with tempfile.TemporaryDirectory() as out:
        subprocess.run([sys.executable, "-m", "pybind11_stubgen", "landguide._core", "-o", out,
                        "--enum-class-locations", ENUMS, "--exit-code"], check=True, capture_output=True, text=True)
        return (pathlib.Path(out) / "landguide" / "_core.pyi").read_text()


if __name__ == "__main__":
    STUB.write_text(generate())
    print(f"wrote {STUB}")
