"""Fixtures of the bridge's tests: firmware_sim as a separate process (the bridge talks to it over MAVLink only),
its control channel for faults and the true state, and a flight helper that runs the real Bridge against it.

Times: firmware_sim and the bridge run `speedup` times faster than the wall clock; fault times are simulated
seconds from firmware_sim's boot. Every process started is stopped at the end of the test.
"""

from __future__ import annotations

import contextlib
import json
import os
import pathlib
import socket
import subprocess
import sys
import threading
import time
from dataclasses import dataclass
from typing import Any, Callable, Iterator

os.environ.setdefault("MAVLINK20", "1")

import pytest  # noqa: E402
from pymavlink import mavutil  # noqa: E402

import landguide as lg  # noqa: E402
from landguide import params, scenarios  # noqa: E402
from landguide.bridge.fly import Bridge, FlightResult  # noqa: E402
from landguide.bridge.options import FlyOptions  # noqa: E402
from landguide.cli import stop_process  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]
SPEEDUP = 3.0


class FirmwareSim:
    """python -m firmware_sim on free ports: its link URL for the bridge, and the control channel."""

    def __init__(self, args: list[str], transport: str = "tcp", speedup: float = SPEEDUP) -> None:
        self.speedup = speedup
        link = {"tcp": ["--tcp", "127.0.0.1:0"], "udp": ["--udp", "127.0.0.1:0"],
                "serial": ["--serial", "pty", "--baud", "921600"]}[transport]
        self.transport = transport
        self.cmd = [sys.executable, "-m", "firmware_sim", *link, "--control", "127.0.0.1:0", "--speedup",
                    f"{speedup:g}", "--ekf-delay-s", "2", "--duration-s", "600", *args]
        self._start()

    def _start(self) -> None:
        self.proc = subprocess.Popen(self.cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        self.lines: list[str] = []
        found: dict[str, str] = {}
        self.tcp_urls: list[str] = []  # every TCP link's URL (--tcp repeated: a ground station's beside the bridge's)
        deadline = time.monotonic() + 20
        assert self.proc.stdout is not None
        while "control" not in found and time.monotonic() < deadline:  # the links are printed before it
            line = self.proc.stdout.readline()
            if not line:
                break
            self.lines.append(line.rstrip())
            if line.startswith("firmware_sim: "):
                kind, _, rest = line[len("firmware_sim: "):].strip().partition(":")
                found.setdefault(kind, rest)  # the first link of a kind is the bridge's
                if kind == "tcp":
                    self.tcp_urls.append("tcp:" + rest)
        if "control" not in found:
            self.stop()
            raise RuntimeError("firmware_sim did not start:\n" + "\n".join(self.lines))
        self._drain = threading.Thread(target=self._read, daemon=True)
        self._drain.start()
        self.links = found
        host, _, port = found["control"].rpartition(":")
        self.ctl = socket.create_connection((host, int(port)), timeout=10)
        self.ctl_file = self.ctl.makefile("r")
        self.lock = threading.Lock()
        if self.transport == "tcp":
            self.url = "tcp:" + found["tcp"]
        elif self.transport == "udp":
            self.url = "udpout:" + found["udp"]
        else:
            self.url = found["serial"] + ",921600"

    def kill_and_restart(self, down_s: float) -> None:
        """kill -9, then the same simulator again on the same TCP port down_s (wall) later: an autopilot that
        reboots, as its link sees it. The new one boots on the ground, disarmed."""
        assert self.transport == "tcp"
        self.proc.kill()
        self.proc.wait()
        self._drain.join(timeout=5)
        assert self.proc.stdout is not None
        self.proc.stdout.close()
        self.ctl_file.close()
        self.ctl.close()
        time.sleep(down_s)
        i = self.cmd.index("--tcp")
        self.cmd[i + 1] = self.url[len("tcp:"):]
        self._start()

    def _read(self) -> None:
        assert self.proc.stdout is not None
        for line in self.proc.stdout:
            self.lines.append(line.rstrip())

    def control(self, **request: Any) -> dict[str, Any]:
        with self.lock:
            self.ctl.sendall((json.dumps(request) + "\n").encode())
            answer = json.loads(self.ctl_file.readline())
        assert answer.get("ok"), answer
        return answer

    def state(self) -> dict[str, Any]:
        return self.control(cmd="state")

    def at(self, t_s: float, action: Callable[[], Any]) -> threading.Thread:
        """Runs action once firmware_sim's simulated clock passes t_s (in a thread)."""
        def run() -> None:
            deadline = time.monotonic() + 300
            while time.monotonic() < deadline and self.proc.poll() is None:
                try:
                    if self.state()["t_s"] >= t_s:
                        action()
                        return
                except (OSError, ValueError, AssertionError):
                    return
                time.sleep(0.02)
        thread = threading.Thread(target=run, daemon=True)
        thread.start()
        return thread

    def stop(self) -> None:
        if getattr(self, "ctl", None) is not None:
            self.ctl_file.close()
            self.ctl.close()
        stop_process(self.proc)
        if self.proc.stdout is not None:
            self.proc.stdout.close()


class LinkProxy:
    """A MAVLink router's place between the bridge and firmware_sim's TCP link: forwards both ways (again after
    either side closes: an autopilot that restarts, a TCP reset), and puts in what an injector makes, every period_s
    (wall), toward the bridge or the autopilot: another system's messages, malformed or truncated frames. url is
    what the bridge connects to; stop() ends it."""

    def __init__(self, upstream_url: str) -> None:
        host, _, port = upstream_url[len("tcp:"):].rpartition(":")
        self.upstream = (host, int(port))
        self.server = socket.create_server(("127.0.0.1", 0))
        self.server.settimeout(0.2)
        self.url = f"tcp:127.0.0.1:{self.server.getsockname()[1]}"
        self.injectors: list[tuple[Callable[[], bytes], float, str, list[float]]] = []
        self.lock = threading.Lock()
        self.injected = 0  # bytes put in
        self.running = True
        self.thread = threading.Thread(target=self._run, daemon=True)
        self.thread.start()

    def inject(self, make: Callable[[], bytes], period_s: float, toward: str = "bridge") -> None:
        """From now on, make()'s bytes every period_s toward "bridge" or "autopilot"."""
        assert toward in ("bridge", "autopilot")
        with self.lock:
            self.injectors.append((make, period_s, toward, [time.monotonic()]))

    def _run(self) -> None:
        while self.running:
            try:
                bridge, _ = self.server.accept()
            except (socket.timeout, OSError):
                continue
            with bridge, contextlib.suppress(OSError):  # either end closing ends this session
                sim = self._connect_upstream()
                if sim is None:
                    continue
                with sim:
                    self._forward(bridge, sim)

    def _connect_upstream(self) -> socket.socket | None:
        deadline = time.monotonic() + 10.0
        while self.running and time.monotonic() < deadline:
            try:
                return socket.create_connection(self.upstream, timeout=1.0)
            except OSError:
                time.sleep(0.1)
        return None

    def _forward(self, bridge: socket.socket, sim: socket.socket) -> None:
        import select

        while self.running:
            now, due = time.monotonic(), []
            with self.lock:
                for make, period, toward, next_at in self.injectors:
                    if now >= next_at[0]:
                        next_at[0] += period
                        due.append((make, toward))
            for make, toward in due:
                data = make()
                (bridge if toward == "bridge" else sim).sendall(data)
                self.injected += len(data)
            readable, _, _ = select.select([bridge, sim], [], [], 0.01)
            for src in readable:
                data = src.recv(65536)
                if not data:
                    return
                (sim if src is bridge else bridge).sendall(data)

    def stop(self) -> None:
        self.running = False
        self.thread.join(timeout=5)
        self.server.close()


def _mavlink_from(sysid: int, component: int = 1) -> Any:
    """A MAVLink2 encoder of another system's messages: .heartbeat_send(...) and the rest; .buf() takes what it made."""
    out = bytearray()

    class Sink:
        def write(self, data: bytes) -> None:
            out.extend(data)

    mav = mavutil.mavlink.MAVLink(Sink(), srcSystem=sysid, srcComponent=component)

    def buf() -> bytes:
        data = bytes(out)
        out.clear()
        return data

    mav.buf = buf
    return mav


class ShipUdpFeed:
    """firmware_sim's ship truth as a rover's computer would send it: UDP JSON fixes at 5 Hz simulated to a
    UdpJsonTarget's port. With hostile_from_k (a fix count), from then on: every 25th fix a bad fix (300 m off, or at
    1e308 m) and a hostile datagram (integers too long for a float or for Python, JSON nested too deep, junk), and
    every 7th a second sender's fix 15 m off (from 127.0.0.2). attach(sim) starts it; stop() ends it."""

    HOSTILE = [b'{"north_m": 1' + b"0" * 400 + b', "east_m": 0}', b'{"north_m": 1' + b"0" * 5000 + b', "east_m": 0}',
               b"[" * 30000, b"\xff\xfe junk"]

    def __init__(self, port: int, speedup: float = SPEEDUP, hostile_from_k: int | None = 25) -> None:
        self.port, self.speedup, self.hostile_from_k = port, speedup, hostile_from_k
        self.sim: FirmwareSim | None = None
        self.stopping = threading.Event()
        self.thread = threading.Thread(target=self._run, daemon=True)

    def attach(self, sim: FirmwareSim) -> None:
        self.sim = sim
        self.thread.start()

    def stop(self) -> None:
        self.stopping.set()
        if self.thread.is_alive():
            self.thread.join(timeout=2)

    def _run(self) -> None:
        assert self.sim is not None
        with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as out, \
                socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as spoof:
            spoof.bind(("127.0.0.2", 0))
            k = 0
            while not self.stopping.is_set():
                try:
                    st = self.sim.state()
                except Exception:  # noqa: BLE001 - firmware_sim gone at the end
                    return
                n, e, _ = st["ship_pos_ned"]
                vn, ve, _ = st["ship_vel_ned"]
                fix = {"north_m": n, "east_m": e, "vel_north_mps": vn, "vel_east_mps": ve,
                       "heading_rad": st["ship_heading_rad"]}
                k += 1
                hostile = self.hostile_from_k is not None and k > self.hostile_from_k
                if hostile and k % 25 == 0:
                    bad = [dict(fix, north_m=n + 300.0), dict(fix, north_m=1e308)][(k // 25) % 2]
                    out.sendto(json.dumps(bad).encode(), ("127.0.0.1", self.port))
                    out.sendto(self.HOSTILE[(k // 25) % len(self.HOSTILE)], ("127.0.0.1", self.port))
                elif hostile and k % 7 == 0:
                    spoof.sendto(json.dumps(dict(fix, north_m=n + 15.0)).encode(), ("127.0.0.1", self.port))
                else:
                    out.sendto(json.dumps(fix).encode(), ("127.0.0.1", self.port))
                time.sleep(0.2 / self.speedup)


class GroundStation:
    """A ground station on another of firmware_sim's links (its second --tcp): heartbeats as a GCS (sysid 255), and
    keeps what the bridge (sysid 1, component 191) sends it through the autopilot's routing: the STATUSTEXT texts,
    MAVLink2 chunks joined, with their severities, and the NAMED_VALUE_FLOAT values by name. attach(sim) starts it."""

    def __init__(self, link_index: int = 1, bridge: tuple[int, int] = (1, 191)) -> None:
        self.link_index, self.bridge = link_index, bridge
        self.texts: list[tuple[int, str]] = []
        self.values: dict[str, list[float]] = {}
        self.stopping = threading.Event()
        self.thread = threading.Thread(target=self._run, daemon=True)
        self.url = ""
        self._chunks: dict[int, list[str]] = {}

    def attach(self, sim: FirmwareSim) -> None:
        self.url = sim.tcp_urls[self.link_index]
        self.thread.start()

    def stop(self) -> None:
        self.stopping.set()
        if self.thread.is_alive():
            self.thread.join(timeout=2)

    def _take(self, msg: Any) -> None:
        if (msg.get_srcSystem(), msg.get_srcComponent()) != self.bridge:
            return
        if msg.get_type() == "NAMED_VALUE_FLOAT":
            self.values.setdefault(msg.name, []).append(msg.value)
        elif msg.get_type() == "STATUSTEXT":
            if msg.id == 0:
                self.texts.append((msg.severity, msg.text))
                return
            parts = self._chunks.setdefault(msg.id, [])
            parts.append(msg.text)
            if len(msg.text) < 50:  # its NUL: the last chunk
                self.texts.append((msg.severity, "".join(self._chunks.pop(msg.id))))

    def _run(self) -> None:
        conn = mavutil.mavlink_connection(self.url, source_system=255, source_component=190, retries=5)
        next_hb = 0.0
        try:
            while not self.stopping.is_set():
                if time.monotonic() >= next_hb:
                    conn.mav.heartbeat_send(mavutil.mavlink.MAV_TYPE_GCS, mavutil.mavlink.MAV_AUTOPILOT_INVALID,
                                            0, 0, 0)
                    next_hb = time.monotonic() + 0.3
                try:
                    msg = conn.recv_match(blocking=True, timeout=0.05)
                except OSError:
                    return
                if msg is not None and msg.get_type() != "BAD_DATA":
                    self._take(msg)
        finally:
            conn.close()


@pytest.fixture
def ground_station() -> Iterator[GroundStation]:
    """A GroundStation on firmware_sim's second TCP link (give the simulator "--tcp", "127.0.0.1:0"; attach it in
    on_start); stopped at the end of the test."""
    station = GroundStation()
    yield station
    station.stop()


@dataclass
class Flight:
    result: FlightResult
    sim: FirmwareSim
    record: pathlib.Path
    final_state: dict[str, Any]

    @property
    def summary(self) -> dict[str, Any]:
        return self.result.summary

    def events(self, kind: str) -> list[dict[str, Any]]:
        return [e for e in self.summary["events"] if e["kind"] == kind]

    def tlog(self) -> list[Any]:
        """Every message of the session's tlog, in order, each with its _timestamp."""
        log = mavutil.mavlink_connection(str(self.record / "session.tlog"))
        messages = []
        while (msg := log.recv_match()) is not None:
            messages.append(msg)
        log.close()
        return messages


@pytest.fixture
def ship_udp_feed() -> Iterator[Callable[..., ShipUdpFeed]]:
    """ship_udp_feed(port, hostile_from_k=25): a ShipUdpFeed to that port (attach it to a firmware_sim: on_start);
    stopped at the end of the test."""
    feeds: list[ShipUdpFeed] = []

    def make(port: int, hostile_from_k: int | None = 25) -> ShipUdpFeed:
        feeds.append(ShipUdpFeed(port, SPEEDUP, hostile_from_k))
        return feeds[-1]

    yield make
    for feed in feeds:
        feed.stop()


@pytest.fixture
def mavlink_from() -> Callable[..., Any]:
    """mavlink_from(sysid, component=1): an encoder of another system's MAVLink2 messages (its .buf() takes them)."""
    return _mavlink_from


@pytest.fixture
def link_proxy() -> Iterator[Callable[..., LinkProxy]]:
    """link_proxy(sim): a LinkProxy in front of sim's TCP link (stopped after the test)."""
    started: list[LinkProxy] = []

    def start(sim: FirmwareSim) -> LinkProxy:
        proxy = LinkProxy(sim.url)
        started.append(proxy)
        return proxy

    yield start
    for proxy in started:
        proxy.stop()


@pytest.fixture
def firmware_sim() -> Iterator[Callable[..., FirmwareSim]]:
    started: list[FirmwareSim] = []

    def start(*args: str, transport: str = "tcp", speedup: float = SPEEDUP) -> FirmwareSim:
        sim = FirmwareSim(list(args), transport, speedup)
        started.append(sim)
        return sim

    yield start
    for sim in started:
        sim.stop()


@pytest.fixture
def fly(firmware_sim: Callable[..., FirmwareSim], tmp_path: pathlib.Path) -> Callable[..., Flight]:
    """fly(target="paper-sitl-straight", sim_args=[...], faults=[(t_s, request)], guidance=..., landing={...},
    **options): a take-off to 20 m and a landing on the scenario's vehicle 20 m north of home, with its guidance
    configuration (or guidance), the landing's defaults with landing's keys over them (a scenario's [landing] table:
    {"retries": 1, "final_approach": {"track_kd": 0}}), and the FlyOptions given; via(sim) gives the URL the bridge
    connects to (a LinkProxy in front of the simulator); on_bridge(bridge) is called before it flies."""

    def run(target: str = "paper-sitl-straight", sim_args: tuple[str, ...] = (), transport: str = "tcp",
            faults: tuple[tuple[float, dict[str, Any]], ...] = (), speedup: float = SPEEDUP,
            source: Any = None, on_start: Callable[[FirmwareSim], Any] | None = None,
            via: Callable[[FirmwareSim], str] | None = None, on_bridge: Callable[[Bridge], Any] | None = None,
            guidance: lg.GuidanceConfig | None = None, landing: dict[str, Any] | None = None,
            **options: Any) -> Flight:
        args = list(sim_args)
        if "--no-ship" not in args:
            args = ["--target", target, "--target-offset-m", "20,0", *args]
        sim = firmware_sim(*args, transport=transport, speedup=speedup)
        if on_start is not None:
            on_start(sim)
        for t_s, request in faults:
            sim.at(t_s, lambda request=request: sim.control(**request))
        record = tmp_path / "record"
        config = lg.LandingConfig(guidance=guidance or scenarios.builtin(target).config.guidance)
        params.set_fields(config, landing or {}, "landing", skip=("guidance",))
        o = FlyOptions(connect=via(sim) if via is not None else sim.url, speedup=speedup, takeoff=20.0, landing=config, record=str(record),
                       figures=False)
        for key, value in options.items():
            assert hasattr(o, key), f"FlyOptions has no {key}"
            setattr(o, key, value)
        bridge = Bridge(o, target=source)
        if on_bridge is not None:
            on_bridge(bridge)
        try:
            result = bridge.fly()
        finally:
            bridge.close()
        return Flight(result, sim, record, sim.state())

    return run
