"""PX4 SITL with its built-in SIH physics as a process for the tests: the relocatable build in ../shared/px4/sitl/
(or $LANDGUIDE_PX4_DIR), one instance per process, real time only (SIH runs in lockstep at 1x).

The shared copy is read-only and its `bin/px4-*` command links arrived as small files holding the name `px4` (a copy
that lost its symlinks and run bits): each instance gets a folder of its own with `bin/` rebuilt (the binary copied,
the links made again) and a working directory (`-w`: parameters, dataman, eeprom); `etc/` is used where it is.
Ports for instance i (UDP, PX4 sends to 127.0.0.1): the onboard link listens on 14580+i and sends to 14540+i (the
bridge's `udpin:127.0.0.1:14540+i`); the SIH display link sends HIL_STATE_QUATERNION, the simulator's truth, to
19410+i. MAV_SYS_ID is i+1. PX4 keeps px4-sock-i and px4_lock-i in the system's temporary folder: one process per
instance number on a machine.
"""

from __future__ import annotations

import os
import pathlib
import shutil
import subprocess
import tempfile
import time

from landguide.cli import stop_process

ROOT = pathlib.Path(__file__).resolve().parents[2]
PX4_DIR_ENV = "LANDGUIDE_PX4_DIR"
PX4_INSTANCE = 7  # not 5 (the README's example) nor ArduPilot SITL's 0-2, so the suites do not collide
READY_TEXT = "Startup script returned successfully"


def px4_dir() -> pathlib.Path:
    """The PX4 SIH build: $LANDGUIDE_PX4_DIR, else ../shared/px4/sitl beside the repository."""
    env = os.environ.get(PX4_DIR_ENV)
    return pathlib.Path(env) if env else ROOT.parent / "shared" / "px4" / "sitl"


def missing() -> str:
    """Why PX4 SIH cannot be run here ('' when it can)."""
    folder = px4_dir()
    for part in ("bin/px4", "etc/init.d-posix/rcS"):
        if not (folder / part).is_file():
            return f"no {part} in {folder} (set {PX4_DIR_ENV} to a PX4 SITL build with SIH)"
    return ""


def _rebuild_bin(source: pathlib.Path, target: pathlib.Path) -> None:
    """bin/ with the px4 binary runnable and its px4-NAME command links (rcS runs them) as symlinks again."""
    target.mkdir(parents=True)
    shutil.copy(source / "px4", target / "px4")
    (target / "px4").chmod(0o755)
    for entry in source.iterdir():
        if entry.name == "px4":
            continue
        if entry.is_symlink() or (entry.stat().st_size < 16 and entry.read_text(errors="replace").strip() == "px4"):
            (target / entry.name).symlink_to("px4")
        else:
            shutil.copy(entry, target / entry.name)


class Px4Sih:
    """One PX4 SIH quad: `Px4Sih(instance=7, params={...})`, then connect to `url`; `truth_url` for the SIH display
    link's HIL_STATE_QUATERNION; `stop()` ends it (SIGTERM) and removes its folders."""

    def __init__(self, instance: int = PX4_INSTANCE, params: dict[str, float] | None = None,
                 boot_timeout_s: float = 30.0) -> None:
        why = missing()
        if why:
            raise FileNotFoundError(why)
        self.instance = instance
        folder = px4_dir()
        self.root = pathlib.Path(tempfile.mkdtemp(prefix=f"landguide-px4-{instance}-"))
        _rebuild_bin(folder / "bin", self.root / "bin")
        self.workdir = self.root / "work"
        self.workdir.mkdir()
        env = dict(os.environ, PX4_SIM_MODEL="sihsim_quadx", PX4_PARAM_SDLOG_BACKEND="0")
        for name, value in (params or {}).items():
            env[f"PX4_PARAM_{name}"] = f"{value:g}"
        self.cmd = [str(self.root / "bin" / "px4"), "-i", str(instance), "-d", "-w", str(self.workdir),
                    str(folder / "etc")]
        self.log_path = self.root / "px4.out"
        self.log = open(self.log_path, "w")
        self.proc = subprocess.Popen(self.cmd, cwd=self.workdir, stdout=self.log, stderr=subprocess.STDOUT, env=env,
                                     stdin=subprocess.DEVNULL)
        self._wait_ready(boot_timeout_s)

    @property
    def url(self) -> str:
        return f"udpin:127.0.0.1:{14540 + self.instance}"

    @property
    def truth_url(self) -> str:
        return f"udpin:127.0.0.1:{19410 + self.instance}"

    @property
    def sysid(self) -> int:
        return self.instance + 1

    def _wait_ready(self, timeout_s: float) -> None:
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            if self.proc.poll() is not None:
                out = self.output()
                self.stop()
                raise RuntimeError(f"PX4 exited at start ({self.proc.returncode}):\n{out}")
            if READY_TEXT in self.output():
                return
            time.sleep(0.1)
        out = self.output()
        self.stop()
        raise RuntimeError(f"PX4 did not finish its startup script within {timeout_s:g} s:\n{out}")

    def output(self) -> str:
        self.log.flush()
        return self.log_path.read_text(errors="replace")[-4000:]

    def stop(self) -> None:
        stop_process(self.proc)
        self.log.close()
        shutil.rmtree(self.root, ignore_errors=True)

    def __enter__(self) -> "Px4Sih":
        return self

    def __exit__(self, *exc: object) -> None:
        self.stop()
