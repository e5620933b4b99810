"""ArduPilot SITL (ArduCopter, ArduRover) as a process for the tests and the conformance script.

The binaries are found through one setting, LANDGUIDE_SITL_DIR (a folder holding `arducopter`, `ardurover`,
`copter.parm`, `rover.parm`), by default `../shared/ardupilot/sitl/` beside the repository. Each instance runs in a
temporary working folder of its own (SITL writes eeprom.bin, logs/ and terrain/ there), with its own ports (`-I N`:
MAVLink on TCP 5760+10N, 5762+10N, 5763+10N), parameter files given by path and stored parameters wiped (`-w`).
SITL exits when its parent dies, so the process that starts it must live as long as the flight.
"""

from __future__ import annotations

import os
import pathlib
import shutil
import socket
import subprocess
import tempfile
import time
from typing import Mapping

from landguide.cli import stop_process

ROOT = pathlib.Path(__file__).resolve().parents[2]
SITL_DIR_ENV = "LANDGUIDE_SITL_DIR"
HOME = "12.97,80.04,0,0"  # lat, lon, alt (m), heading (deg): the ship and the rover share it


def sitl_dir() -> pathlib.Path:
    """The folder of SITL binaries: $LANDGUIDE_SITL_DIR, else ../shared/ardupilot/sitl beside the repository."""
    env = os.environ.get(SITL_DIR_ENV)
    return pathlib.Path(env) if env else ROOT.parent / "shared" / "ardupilot" / "sitl"


def missing(vehicle: str = "arducopter") -> str:
    """Why SITL cannot be run here ('' when it can)."""
    folder = sitl_dir()
    binary = folder / vehicle
    parm = folder / ("copter.parm" if vehicle == "arducopter" else "rover.parm")
    if not binary.is_file():
        return f"no {vehicle} SITL binary at {binary} (set {SITL_DIR_ENV} to a folder holding one)"
    if not parm.is_file():
        return f"no {parm.name} beside {binary}"
    return ""


def port_free(port: int) -> bool:
    with socket.socket() as s:
        s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        try:
            s.bind(("127.0.0.1", port))
        except OSError:
            return False
    return True


class Sitl:
    """One SITL instance: `Sitl("arducopter", instance=0, speedup=4, params={...})`, then connect to `url`
    (SERIAL0, for which boot waits), `url_serial2` for a second client; `stop()` ends it and removes its folder."""

    def __init__(self, vehicle: str = "arducopter", instance: int = 0, speedup: float = 1.0,
                 params: Mapping[str, float] | None = None, model: str | None = None, home: str = HOME) -> None:
        why = missing(vehicle)
        if why:
            raise FileNotFoundError(why)
        folder = sitl_dir()
        self.instance = instance
        self.speedup = speedup
        self.port = 5760 + 10 * instance
        for port in (self.port, self.port + 2, self.port + 3):
            if not port_free(port):
                raise RuntimeError(f"SITL instance {instance}: port {port} is in use")
        self.workdir = pathlib.Path(tempfile.mkdtemp(prefix=f"landguide-sitl-{vehicle}-{instance}-"))
        binary = folder / vehicle
        if not os.access(binary, os.X_OK):  # a copy that lost its run bit
            shutil.copy(binary, self.workdir / vehicle)
            binary = self.workdir / vehicle
            binary.chmod(0o755)
        defaults = [str((folder / ("copter.parm" if vehicle == "arducopter" else "rover.parm")).resolve())]
        if params:
            extra = self.workdir / "extra.parm"
            extra.write_text("".join(f"{k} {v:g}\n" for k, v in params.items()))
            defaults.append(str(extra))
        model = model or ("+" if vehicle == "arducopter" else "rover")
        self.cmd = [str(binary), "--model", model, "--speedup", f"{speedup:g}", f"-I{instance}", "--home", home,
                    "-w", "--defaults", ",".join(defaults)]
        self.log = open(self.workdir / "sitl.out", "w")
        self.proc = subprocess.Popen(self.cmd, cwd=self.workdir, stdout=self.log, stderr=subprocess.STDOUT)
        self._wait_listening()

    @property
    def url(self) -> str:
        return f"tcp:127.0.0.1:{self.port}"

    @property
    def url_serial2(self) -> str:
        return f"tcp:127.0.0.1:{self.port + 3}"

    def _wait_listening(self, timeout_s: float = 20.0) -> None:
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            if self.proc.poll() is not None:
                raise RuntimeError(f"SITL exited at start ({self.proc.returncode}):\n{self.output()}")
            if not port_free(self.port):
                return
            time.sleep(0.1)
        self.stop()
        raise RuntimeError(f"SITL did not listen on {self.port} within {timeout_s} s")

    def output(self) -> str:
        self.log.flush()
        return (self.workdir / "sitl.out").read_text(errors="replace")[-4000:]

    def stop(self) -> None:
        stop_process(self.proc)
        self.log.close()
        shutil.rmtree(self.workdir, ignore_errors=True)

    def __enter__(self) -> "Sitl":
        return self

    def __exit__(self, *exc: object) -> None:
        self.stop()
