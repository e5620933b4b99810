"""Transports: a TCP server (one client at a time, reconnects accepted, as SITL's SERIAL0), UDP (replies to the last
sender) and a serial line (a device path, or a pseudo-terminal pair it creates) with the baud rate's byte budget.

Every link is non-blocking: poll() returns what arrived, write() queues bytes; nothing here waits.
"""

from __future__ import annotations

import errno
import os
import socket
import struct
import termios
import tty


class Link:
    """A byte pipe to one peer. `name` is what the simulator prints (tcp:HOST:PORT, udp:..., serial:DEVICE)."""

    name = "link"

    def fileno(self) -> int | None:
        return None

    def poll(self) -> bytes:
        return b""

    def write(self, data: bytes) -> None:
        raise NotImplementedError

    def flush(self, sim_dt_s: float) -> None:
        """Sends what the budget allows over sim_dt_s (serial) or everything queued (sockets)."""

    @property
    def connected(self) -> bool:
        return True

    def close(self) -> None:
        pass


class TcpServerLink(Link):
    def __init__(self, host: str, port: int) -> None:
        self._server = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
        self._server.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        self._server.bind((host, port))
        self._server.listen(1)
        self._server.setblocking(False)
        self._client: socket.socket | None = None
        self._out = bytearray()
        self.name = f"tcp:{host}:{self._server.getsockname()[1]}"
        self.new_client = False

    @property
    def connected(self) -> bool:
        return self._client is not None

    def poll(self) -> bytes:
        if self._client is None:
            try:
                client, _ = self._server.accept()
            except BlockingIOError:
                return b""
            client.setblocking(False)
            client.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
            self._client, self._out, self.new_client = client, bytearray(), True
        data = bytearray()
        while self._client is not None:
            try:
                chunk = self._client.recv(65536)
            except BlockingIOError:
                break
            except OSError:
                chunk = b""
            if not chunk:
                self._drop()
                break
            data += chunk
        return bytes(data)

    def write(self, data: bytes) -> None:
        if self._client is not None:
            self._out += data

    def flush(self, sim_dt_s: float) -> None:
        while self._client is not None and self._out:
            try:
                sent = self._client.send(self._out)
            except BlockingIOError:
                return
            except OSError:
                self._drop()
                return
            del self._out[:sent]

    def reset(self) -> None:
        """The client's connection reset (RST, as a dropped NAT entry or a restarting autopilot gives); the server
        keeps listening for the next."""
        if self._client is not None:
            self._client.setsockopt(socket.SOL_SOCKET, socket.SO_LINGER, struct.pack("ii", 1, 0))
        self._drop()

    def _drop(self) -> None:
        if self._client is not None:
            self._client.close()
        self._client = None
        self._out = bytearray()

    def close(self) -> None:
        self._drop()
        self._server.close()


class UdpLink(Link):
    """Listens on HOST:PORT and sends to the last address that sent something."""

    def __init__(self, host: str, port: int) -> None:
        self._sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self._sock.bind((host, port))
        self._sock.setblocking(False)
        self._peer: tuple[str, int] | None = None
        self.name = f"udp:{host}:{self._sock.getsockname()[1]}"

    @property
    def connected(self) -> bool:
        return self._peer is not None

    def poll(self) -> bytes:
        data = bytearray()
        while True:
            try:
                chunk, peer = self._sock.recvfrom(65536)
            except BlockingIOError:
                break
            self._peer = peer
            data += chunk
        return bytes(data)

    def write(self, data: bytes) -> None:
        if self._peer is not None:
            try:
                self._sock.sendto(data, self._peer)
            except OSError as err:
                if err.errno not in (errno.ECONNREFUSED, errno.EAGAIN):
                    raise

    def close(self) -> None:
        self._sock.close()


class SerialLink(Link):
    """A serial line: `device`, or "pty" for a pseudo-terminal pair whose other end (self.device) a client opens.
    Writes are held to baud / 10 bytes per simulated second (8N1), as a real UART would pace them."""

    def __init__(self, device: str, baud: int) -> None:
        if device == "pty":
            self._fd, slave = os.openpty()
            tty.setraw(slave)
            self.device = os.ttyname(slave)
            self._slave = slave  # kept open so the pty survives a client closing its end
        else:
            self._fd = os.open(device, os.O_RDWR | os.O_NOCTTY)
            tty.setraw(self._fd)
            self.device = device
            self._slave = None
        os.set_blocking(self._fd, False)
        attrs = termios.tcgetattr(self._fd)
        speed = getattr(termios, f"B{baud}", None)
        if speed is not None:
            attrs[4] = attrs[5] = speed
            termios.tcsetattr(self._fd, termios.TCSANOW, attrs)
        self._budget_bytes_per_s = baud / 10.0
        self._credit = 0.0
        self._out = bytearray()
        self.name = f"serial:{self.device}"
        self.dropped_bytes = 0

    def poll(self) -> bytes:
        try:
            return os.read(self._fd, 65536)
        except (BlockingIOError, OSError):
            return b""

    def write(self, data: bytes) -> None:
        # A UART cannot queue without bound: beyond a second of bytes the oldest are lost, as a radio drops them.
        self._out += data
        excess = len(self._out) - int(self._budget_bytes_per_s)
        if excess > 0:
            del self._out[:excess]
            self.dropped_bytes += excess

    def flush(self, sim_dt_s: float) -> None:
        self._credit = min(self._credit + self._budget_bytes_per_s * sim_dt_s, self._budget_bytes_per_s)
        n = min(int(self._credit), len(self._out))
        if n <= 0:
            return
        try:
            sent = os.write(self._fd, bytes(self._out[:n]))
        except (BlockingIOError, OSError):
            return
        del self._out[:sent]
        self._credit -= sent

    def close(self) -> None:
        os.close(self._fd)
        if self._slave is not None:
            os.close(self._slave)
