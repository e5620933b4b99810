"""A MAVLink connection that its transport cannot crash: a TCP reset, an autopilot that restarts, a serial device
that goes away. pymavlink's own reconnection (autoreconnect) blocks for seconds inside a read or a write and raises
when the peer is not back yet (ConnectionRefusedError from a send: issue 23, row 2); here it is off, and instead:

- a read or a write that fails keeps the error and the link counts as down: reads return nothing, writes are dropped
  (the supervisor sees no HEARTBEAT and treats it as a lost link: setpoints stop, the autopilot's GUID_TIMEOUT
  brakes the vehicle);
- poll(), once a drain, tries to open the transport again, every REOPEN_EVERY_S at most, each attempt bounded by
  REOPEN_TIMEOUT_S, so the loop never waits on it;
- each change (down, back) is said once through on_change.
"""

from __future__ import annotations

import math
import os
import socket
import time
from typing import Any, Callable

os.environ.setdefault("MAVLINK20", "1")
from pymavlink import mavutil  # noqa: E402

REOPEN_EVERY_S = 0.5  # wall seconds between attempts to open a failed transport again
REOPEN_TIMEOUT_S = 0.2  # wall seconds one TCP connect may take (a peer on the same machine answers in microseconds)


class BridgeError(RuntimeError):
    """The flight cannot start or go on (no heartbeat, arming refused, a parameter not confirmed, ...)."""


def open_connection(url: str, what: str, **kwargs: Any) -> Any:
    """pymavlink's connection for url, without its blocking reconnection; BridgeError names what it is for (the
    flag) when it cannot be opened."""
    try:
        return mavutil.mavlink_connection(url, autoreconnect=False, **kwargs)
    except (OSError, ValueError) as err:  # serial's SerialException is an OSError
        raise BridgeError(f"cannot open {what} {url}: {err}") from None


class GuardedTransport:
    """Wraps a pymavlink connection's reads and writes (see the module's text)."""

    def __init__(self, connection: Any, name: str, on_change: Callable[[str], None] = lambda text: None) -> None:
        self.connection = connection
        self.name = name
        self.on_change = on_change
        self.error = ""  # why the transport is down ('' when it is up)
        self.down_since_wall = math.nan
        self.next_attempt_wall = -math.inf
        self.reopened = 0
        recv, write = connection.recv, connection.write

        def guarded_recv(n: int | None = None) -> bytes:
            if self.error:
                return b""
            try:
                return recv(n)
            except OSError as err:
                self.failed(err)
                return b""

        def guarded_write(buf: bytes) -> None:
            if not self.error:
                try:
                    write(buf)
                except OSError as err:
                    self.failed(err)

        connection.recv, connection.write = guarded_recv, guarded_write
        if isinstance(connection, mavutil.mavtcp):  # its EOF and reset would reconnect (or not) in place
            connection.handle_eof = lambda: self.failed(ConnectionError("the peer closed the connection"))
            connection.handle_disconnect = lambda: None  # the OSError that follows it is failed()'s

    def failed(self, err: BaseException) -> None:
        if self.error:
            return
        self.error = str(err) or type(err).__name__
        self.down_since_wall = time.monotonic()
        self.next_attempt_wall = self.down_since_wall + REOPEN_EVERY_S
        self.on_change(f"{self.name}: {self.error}: reopening it every {REOPEN_EVERY_S:g} s")

    def poll(self) -> None:
        """Once a drain: a failed transport opened again when an attempt is due."""
        wall = time.monotonic()
        if not self.error or wall < self.next_attempt_wall:
            return
        self.next_attempt_wall = wall + REOPEN_EVERY_S
        if not self._reopen():
            return
        down_s = wall - self.down_since_wall
        self.error, self.reopened = "", self.reopened + 1
        self.on_change(f"{self.name} open again after {down_s:.1f} s (wall)")

    def _reopen(self) -> bool:
        c = self.connection
        if isinstance(c, mavutil.mavtcp):
            try:
                sock = socket.create_connection(c.destination_addr, timeout=REOPEN_TIMEOUT_S)
            except OSError:
                return False
            sock.setblocking(False)
            sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
            old, c.port, c.fd = c.port, sock, sock.fileno()
            if old is not None:
                old.close()
            return True
        if isinstance(c, mavutil.mavserial):
            try:
                return bool(c.reset())  # opens the device again (a USB flight controller back after its reboot)
            except OSError:
                return False
        return True  # a datagram socket stays open: the next read tells


__all__ = ["REOPEN_EVERY_S", "BridgeError", "GuardedTransport", "open_connection"]
