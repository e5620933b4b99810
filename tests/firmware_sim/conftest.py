"""Fixtures of the firmware_sim conformance suite.

`fsim` is a factory: `sim = fsim("--seed", "3", speedup=8)` starts `python -m firmware_sim` on free ports (port 0),
reads the ports it prints, opens a pymavlink connection and the control channel, and returns a `Sim` helper. Every
process it started is killed at the end of the test; its output is attached to the report of a failing test.

Times: helpers take *simulated* seconds (firmware_sim runs `speedup` times faster than wall time) and measure them
with the control channel's `t_s`; every wait also has a wall-clock cap, so nothing blocks for ever.
"""

from __future__ import annotations

import json
import math
import os
import pathlib
import socket
import subprocess
import sys
import threading
import time
from typing import Any, Callable, Iterable, Iterator, Optional

os.environ.setdefault("MAVLINK20", "1")

import pytest  # noqa: E402
from pymavlink import mavutil  # noqa: E402

ML = mavutil.mavlink
REPO = pathlib.Path(__file__).resolve().parents[2]          # the clone holding firmware_sim/ and tests/
GUIDED_FLIGHT = pathlib.Path(__file__).resolve().parents[3] / "shared" / "ardupilot" / "guided_flight.py"

# MAV_RESULT
ACCEPTED, TEMPORARILY_REJECTED, DENIED, UNSUPPORTED, FAILED = 0, 1, 2, 3, 4
# ArduCopter custom modes
STABILIZE, ALT_HOLD, GUIDED, LOITER, RTL, LAND, BRAKE = 0, 2, 4, 5, 6, 9, 17
# SET_POSITION_TARGET type masks
MASK_VEL = 3527          # velocity only (yaw and yaw rate ignored)
MASK_VEL_YAWRATE = 1479  # velocity + yaw rate
MASK_VEL_YAW = 2503      # velocity + yaw
MASK_POS = 3576          # position only
MASK_POS_VEL = 3520      # position + velocity
VEHICLE_SYSID = 1
SHIP_SYSID = 17
EARTH_R = 6378137.0

DEFAULT_SPEEDUP = 8.0
DEFAULT_EKF_DELAY = 1.0


class SimError(AssertionError):
    """A helper could not do what it was asked (timeout, missing line, dead process)."""


def ne_offset_m(lat0: float, lon0: float, lat1: float, lon1: float) -> tuple[float, float]:
    """North and east offset (m) from (lat0, lon0) to (lat1, lon1), degrees; flat earth."""
    dn = math.radians(lat1 - lat0) * EARTH_R
    de = math.radians(lon1 - lon0) * EARTH_R * math.cos(math.radians(lat0))
    return dn, de


class Control:
    """The JSON-lines control channel."""

    def __init__(self, host: str, port: int, timeout: float = 10.0) -> None:
        self.sock = socket.create_connection((host, port), timeout=timeout)
        self.sock.settimeout(timeout)
        self.buf = b""

    def call(self, **req: Any) -> dict[str, Any]:
        self.sock.sendall((json.dumps(req) + "\n").encode())
        while b"\n" not in self.buf:
            chunk = self.sock.recv(65536)
            if not chunk:
                raise SimError(f"control channel closed while waiting for the answer to {req}")
            self.buf += chunk
        line, self.buf = self.buf.split(b"\n", 1)
        ans = json.loads(line)
        if not isinstance(ans, dict):
            raise SimError(f"control answer to {req} is not an object: {ans!r}")
        return ans

    def ok(self, **req: Any) -> dict[str, Any]:
        ans = self.call(**req)
        if ans.get("ok") is not True:
            raise SimError(f"control request {req} not ok: {ans}")
        return ans

    def close(self) -> None:
        self.sock.close()


class _PtyLink(mavutil.mavfile):  # type: ignore[misc]
    """A serial device opened without pyserial (os.open + termios raw), for when pyserial is not installed."""

    def __init__(self, device: str, source_system: int = 255, source_component: int = 0) -> None:
        import termios
        import tty
        self.port_fd = os.open(device, os.O_RDWR | os.O_NOCTTY | os.O_NONBLOCK)
        tty.setraw(self.port_fd, termios.TCSANOW)
        mavutil.mavfile.__init__(self, self.port_fd, device, source_system=source_system,
                                 source_component=source_component)

    def recv(self, n: Optional[int] = None) -> bytes:
        if n is None:
            n = self.mav.bytes_needed()
        try:
            return os.read(self.port_fd, max(n, 1))
        except BlockingIOError:
            return b""

    def write(self, buf: bytes) -> int:
        return os.write(self.port_fd, bytes(buf))

    def close(self) -> None:
        os.close(self.port_fd)


def open_serial(device: str, baud: int = 57600, **kw: Any) -> Any:
    """pymavlink's serial connection (needs pyserial), or the raw-pty fallback when pyserial is missing."""
    try:
        import serial  # noqa: F401
    except ImportError:
        return _PtyLink(device, **kw)
    return mavutil.mavlink_connection(device, baud=baud, **kw)


class Sim:
    """One running firmware_sim: process, MAVLink connection, control channel, helpers."""

    def __init__(self, args: list[str], speedup: float, ekf_delay: Optional[float], transport: str,
                 duration_s: float) -> None:
        self.speedup = float(speedup)
        self.ekf_delay = float(ekf_delay) if ekf_delay is not None else 5.0
        self.transport = transport
        self.lines: list[str] = []
        self._lines_lock = threading.Lock()
        self.mav: Any = None
        self.ctl: Optional[Control] = None
        self.log: list[tuple[float, float, Any]] = []     # (wall, estimated sim time, message)
        self.eof = False
        self._tq: Optional[tuple[float, float]] = None   # (wall, t_s) of the last control query
        cmd = [sys.executable, "-m", "firmware_sim"]
        if transport == "tcp":
            cmd += ["--tcp", "127.0.0.1:0"]
        elif transport == "udp":
            cmd += ["--udp", "127.0.0.1:0"]
        elif transport == "serial":
            cmd += ["--serial", "pty"]
        else:
            raise ValueError(transport)
        cmd += ["--control", "127.0.0.1:0", "--speedup", f"{speedup:g}", "--duration-s", f"{duration_s:g}"]
        if ekf_delay is not None:
            cmd += ["--ekf-delay-s", f"{ekf_delay:g}"]
        cmd += args
        self.cmd = cmd
        env = dict(os.environ, PYTHONUNBUFFERED="1", MAVLINK20="1")
        self.proc = subprocess.Popen(cmd, cwd=REPO, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                                     stderr=subprocess.PIPE, env=env)
        self._readers = [threading.Thread(target=self._read, args=(self.proc.stdout, ""), daemon=True),
                         threading.Thread(target=self._read, args=(self.proc.stderr, "[stderr] "), daemon=True)]
        for r in self._readers:
            r.start()
        self.link_url = ""

    def start(self, connect: bool) -> None:
        self.link_url = self._wait_line(self.transport + ":")
        ctl = self._wait_line("control:")
        host, port = ctl.rsplit(":", 1)
        self.ctl = Control(host, int(port))
        if connect:
            self.mav = self.connect()

    # ----- process and output
    def _read(self, stream: Any, prefix: str) -> None:
        for raw in iter(stream.readline, b""):
            with self._lines_lock:
                self.lines.append(prefix + raw.decode(errors="replace").rstrip("\n"))

    def output(self) -> str:
        with self._lines_lock:
            text = "\n".join(self.lines)
        rc = self.proc.poll()
        return f"$ {' '.join(self.cmd)}\n{text}\n[returncode: {rc}]"

    def _wait_line(self, key: str, timeout: float = 20.0) -> str:
        """The value after 'firmware_sim: KEY' on stdout, e.g. key 'tcp:' -> '127.0.0.1:40123'."""
        deadline = time.monotonic() + timeout
        tag = "firmware_sim: " + key
        while time.monotonic() < deadline:
            with self._lines_lock:
                for line in self.lines:
                    i = line.find(tag)
                    if i >= 0 and not line.startswith("[stderr]"):
                        return line[i + len(tag):].strip().split()[0]
            if self.proc.poll() is not None:
                time.sleep(0.2)
                raise SimError(f"firmware_sim exited before printing '{tag}...'\n{self.output()}")
            time.sleep(0.02)
        raise SimError(f"firmware_sim did not print '{tag}...' within {timeout} s\n{self.output()}")

    def port(self) -> int:
        return int(self.link_url.rsplit(":", 1)[1])

    def connect(self, source_system: int = 255, source_component: int = 190) -> Any:
        """A new pymavlink connection to the vehicle link (the caller closes it, or it becomes self.mav)."""
        if self.transport == "tcp":
            conn = mavutil.mavlink_connection("tcp:" + self.link_url, source_system=source_system,
                                              source_component=source_component, retries=3)
        elif self.transport == "udp":
            conn = mavutil.mavlink_connection("udpout:" + self.link_url, source_system=source_system,
                                              source_component=source_component)
        else:
            conn = open_serial(self.link_url, 57600, source_system=source_system,
                               source_component=source_component)

        def on_eof() -> None:
            self.eof = True
        conn.handle_eof = on_eof
        conn.handle_disconnect = on_eof
        return conn

    def reconnect(self) -> None:
        if self.mav is not None:
            self.mav.close()
        self.eof = False
        self.mav = self.connect()

    def close(self) -> None:
        for closer in (lambda: self.mav and self.mav.close(), lambda: self.ctl and self.ctl.close()):
            try:
                closer()
            except OSError:
                pass
        if self.proc.poll() is None:
            self.proc.kill()
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            pass
        for r in self._readers:
            r.join(timeout=5)
        for s in (self.proc.stdout, self.proc.stderr):
            if s is not None:
                s.close()

    # ----- simulated time
    def state(self) -> dict[str, Any]:
        assert self.ctl is not None
        st = self.ctl.ok(cmd="state")
        self._tq = (time.monotonic(), float(st["t_s"]))
        return st

    def t(self) -> float:
        """Simulated time now (s), from the control channel."""
        return float(self.state()["t_s"])

    def t_est(self) -> float:
        """Simulated time, re-queried every 10 ms of wall time and extrapolated in between."""
        now = time.monotonic()
        if self._tq is None or now - self._tq[0] > 0.01:
            return self.t()
        return self._tq[1] + (now - self._tq[0]) * self.speedup

    def wall_cap(self, sim_s: float) -> float:
        return sim_s / self.speedup * 4.0 + 5.0

    def check_alive(self) -> None:
        if self.proc.poll() is not None:
            raise SimError(f"firmware_sim died\n{self.output()}")

    # ----- receiving
    def recv(self, timeout: float = 0.01, conn: Any = None) -> Any:
        """One message (or None after `timeout` wall seconds); logged with its estimated simulated time."""
        c = conn if conn is not None else self.mav
        msg = c.recv_match(blocking=True, timeout=timeout)
        if msg is None:
            if self.eof:
                time.sleep(timeout)
            return None
        if conn is None:
            self.log.append((time.monotonic(), self.t_est(), msg))
        return msg

    def run(self, sim_s: float, tick: Optional[Callable[[float], None]] = None, tick_s: float = 0.1,
            until: Optional[Callable[[Any], bool]] = None, conn: Any = None) -> Any:
        """Pump messages for `sim_s` simulated seconds; call tick(t) every `tick_s` simulated seconds; return the
        first message for which until(msg) holds (None when the time runs out)."""
        t0 = self.t()
        cap = time.monotonic() + self.wall_cap(sim_s)
        next_tick = t0
        while True:
            now = self.t_est()
            if now >= t0 + sim_s:
                return None
            if time.monotonic() > cap:
                self.check_alive()
                raise SimError(f"{sim_s} simulated s did not pass within {self.wall_cap(sim_s):.1f} wall s")
            if tick is not None and now >= next_tick:
                tick(now)
                next_tick += tick_s
                if next_tick < now:
                    next_tick = now + tick_s
            msg = self.recv(0.002 if tick is not None else 0.01, conn=conn)
            if msg is not None and until is not None and until(msg):
                return msg

    def sleep(self, sim_s: float) -> None:
        self.run(sim_s)

    def collect(self, sim_s: float, tick: Optional[Callable[[float], None]] = None, tick_s: float = 0.1,
                conn: Any = None) -> list[tuple[float, Any]]:
        """(estimated sim time, message) of everything received over `sim_s` simulated seconds."""
        out: list[tuple[float, Any]] = []

        def keep(m: Any) -> bool:
            out.append((self.t_est(), m))
            return False
        self.run(sim_s, tick=tick, tick_s=tick_s, until=keep, conn=conn)
        return out

    def wait(self, msg_type: str | Iterable[str], timeout: float = 5.0, cond: Optional[Callable[[Any], bool]] = None,
             src: Optional[int] = VEHICLE_SYSID, conn: Any = None) -> Any:
        """The next message of `msg_type` (from system `src`, None = any) with cond(msg); None after `timeout`
        simulated seconds."""
        types = {msg_type} if isinstance(msg_type, str) else set(msg_type)

        def match(m: Any) -> bool:
            return (m.get_type() in types and (src is None or m.get_srcSystem() == src)
                    and (cond is None or bool(cond(m))))
        return self.run(timeout, until=match, conn=conn)

    def must(self, msg_type: str | Iterable[str], timeout: float = 5.0, cond: Optional[Callable[[Any], bool]] = None,
             src: Optional[int] = VEHICLE_SYSID, what: str = "") -> Any:
        m = self.wait(msg_type, timeout, cond, src)
        if m is None:
            raise SimError(f"no {msg_type} {what} within {timeout} simulated s")
        return m

    # ----- sending
    def heartbeat(self, conn: Any = None) -> None:
        (conn or self.mav).mav.heartbeat_send(ML.MAV_TYPE_GCS, ML.MAV_AUTOPILOT_INVALID, 0, 0, 0)

    def send_command(self, cmd: int, *params: float, conn: Any = None) -> None:
        p = [float(x) for x in params] + [0.0] * (7 - len(params))
        (conn or self.mav).mav.command_long_send(VEHICLE_SYSID, 1, cmd, 0, *p)

    def command(self, cmd: int, *params: float, timeout: float = 3.0) -> Optional[int]:
        """COMMAND_LONG; the result of its COMMAND_ACK, or None when none comes within `timeout` simulated s."""
        self.send_command(cmd, *params)
        ack = self.wait("COMMAND_ACK", timeout, cond=lambda a: a.command == cmd)
        return None if ack is None else int(ack.result)

    def request(self, msgid: int, hz: float, tries: int = 1) -> None:
        """SET_MESSAGE_INTERVAL (rate in simulated Hz; hz <= 0 disables), ACK 0 asserted; `tries` > 1 resends
        when no ACK comes (a lossy link)."""
        interval = 1e6 / hz if hz > 0 else -1
        r = None
        for _ in range(tries):
            r = self.command(ML.MAV_CMD_SET_MESSAGE_INTERVAL, msgid, interval, timeout=3.0 if tries == 1 else 1.0)
            if r is not None:
                break
        assert r == ACCEPTED, f"SET_MESSAGE_INTERVAL({msgid}, {interval}) -> {r}"

    def logged(self, start: int, msg_type: str, src: Optional[int] = VEHICLE_SYSID) -> list[Any]:
        """Messages of `msg_type` logged since log index `start`."""
        return [m for _, _, m in self.log[start:]
                if m.get_type() == msg_type and (src is None or m.get_srcSystem() == src)]

    def heartbeat_of(self, timeout: float = 3.0) -> Any:
        return self.must("HEARTBEAT", timeout, what="from the vehicle")

    def mode(self) -> int:
        return int(self.heartbeat_of().custom_mode)

    def armed(self) -> bool:
        return bool(self.heartbeat_of().base_mode & ML.MAV_MODE_FLAG_SAFETY_ARMED)

    def send_set_mode(self, n: int) -> None:
        self.mav.mav.set_mode_send(VEHICLE_SYSID, ML.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED, n)

    def set_mode(self, n: int, timeout: float = 4.0) -> bool:
        """SET_MODE; True once a HEARTBEAT reports custom_mode n."""
        self.send_set_mode(n)
        return self.wait("HEARTBEAT", timeout, cond=lambda h: h.custom_mode == n) is not None

    def wait_ekf(self, margin: float = 0.3) -> None:
        t = self.t()
        if t < self.ekf_delay + margin:
            self.sleep(self.ekf_delay + margin - t)

    def arm(self, timeout: float = 5.0) -> None:
        """Wait out the EKF delay, arm (retrying a refusal for `timeout` simulated s), wait for the armed flag."""
        self.wait_ekf()
        t0 = self.t()
        results = []
        while True:
            r = self.command(ML.MAV_CMD_COMPONENT_ARM_DISARM, 1)
            results.append(r)
            if r == ACCEPTED:
                break
            if self.t() - t0 > timeout:
                raise SimError(f"arming refused: results {results}")
            self.sleep(0.5)
        hb = self.wait("HEARTBEAT", 3.0, cond=lambda h: h.base_mode & ML.MAV_MODE_FLAG_SAFETY_ARMED)
        if hb is None:
            raise SimError("ARM acknowledged but no armed HEARTBEAT")

    def takeoff(self, alt: float = 10.0, timeout: float = 25.0) -> None:
        """GUIDED, arm, NAV_TAKEOFF to `alt`; returns once the control channel's altitude is within 0.3 m."""
        assert self.set_mode(GUIDED), "GUIDED not entered"
        self.arm()
        r = self.command(ML.MAV_CMD_NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, alt)
        assert r == ACCEPTED, f"NAV_TAKEOFF -> {r}"
        t0 = self.t()
        while -self.state()["pos_ned"][2] < alt - 0.3:
            if self.t() - t0 > timeout:
                raise SimError(f"takeoff to {alt} m not reached: {self.state()}")
            self.run(0.2)
        self.run(1.0)

    def setpoint(self, frame: int, mask: int, pos: tuple[float, float, float] = (0, 0, 0),
                 vel: tuple[float, float, float] = (0, 0, 0), acc: tuple[float, float, float] = (0, 0, 0),
                 yaw: float = 0.0, yaw_rate: float = 0.0, conn: Any = None) -> None:
        (conn or self.mav).mav.set_position_target_local_ned_send(
            0, VEHICLE_SYSID, 1, frame, mask, *pos, *vel, *acc, yaw, yaw_rate)

    def speed_h(self) -> float:
        v = self.state()["vel_ned"]
        return math.hypot(v[0], v[1])


@pytest.fixture
def fsim(request: pytest.FixtureRequest) -> Iterator[Callable[..., Sim]]:
    """Factory: fsim(*extra_args, speedup=8, ekf_delay=1, transport='tcp', connect=True, duration_s=...) -> Sim."""
    sims: list[Sim] = []
    request.node.stash[_SIMS] = sims

    def start(*args: str, speedup: float = DEFAULT_SPEEDUP, ekf_delay: Optional[float] = DEFAULT_EKF_DELAY,
              transport: str = "tcp", connect: bool = True, duration_s: float = 120.0) -> Sim:
        s = Sim([str(a) for a in args], speedup, ekf_delay, transport, duration_s)
        sims.append(s)
        s.start(connect)     # on failure the process is still killed at teardown
        return s

    yield start
    for s in sims:
        s.close()


_SIMS = pytest.StashKey[list]()


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item: pytest.Item, call: pytest.CallInfo[None]) -> Iterator[None]:
    outcome = yield
    report = outcome.get_result()
    if report.when == "call" and report.failed:
        for i, s in enumerate(item.stash.get(_SIMS, [])):
            report.sections.append((f"firmware_sim #{i} output", s.output()[-20000:]))
            types: dict[str, int] = {}
            for _, _, m in s.log:
                k = f"{m.get_type()}@{m.get_srcSystem()}"
                types[k] = types.get(k, 0) + 1
            report.sections.append((f"firmware_sim #{i} messages received", json.dumps(types, sort_keys=True)))


@pytest.fixture
def sim(fsim: Callable[..., Sim]) -> Sim:
    """A firmware_sim with default options (speedup 8, EKF delay 1 s), connected over TCP."""
    return fsim()


@pytest.fixture
def ml() -> Any:
    return ML


@pytest.fixture
def consts() -> Any:
    """The constants above, for test modules (importlib mode: test files cannot import conftest)."""
    import types
    return types.SimpleNamespace(
        ACCEPTED=ACCEPTED, TEMPORARILY_REJECTED=TEMPORARILY_REJECTED, DENIED=DENIED, UNSUPPORTED=UNSUPPORTED,
        FAILED=FAILED, STABILIZE=STABILIZE, ALT_HOLD=ALT_HOLD, GUIDED=GUIDED, LOITER=LOITER, RTL=RTL, LAND=LAND,
        BRAKE=BRAKE, MASK_VEL=MASK_VEL, MASK_VEL_YAWRATE=MASK_VEL_YAWRATE, MASK_VEL_YAW=MASK_VEL_YAW,
        MASK_POS=MASK_POS, MASK_POS_VEL=MASK_POS_VEL, SHIP_SYSID=SHIP_SYSID, VEHICLE_SYSID=VEHICLE_SYSID,
        GUIDED_FLIGHT=GUIDED_FLIGHT, REPO=REPO, ne_offset_m=ne_offset_m, open_serial=open_serial,
        SimError=SimError)
