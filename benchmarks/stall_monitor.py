"""The machine's own floor for a real-time loop: a bare sleep loop at a rate, in its own process, recording every
wake-up late by more than a threshold, on the system-wide monotonic clock (so another process's late cycles can be
matched to the same stalls).

    python benchmarks/stall_monitor.py --seconds 600 --rate 60 --out stalls.json

It runs until --seconds have passed or it is sent SIGTERM/SIGINT, then writes {"rate_hz", "cycles", "stalls":
[[deadline_monotonic_s, late_s], ...]} (stdout, or --out). A shared or virtual machine stalls every process at once
now and then (seen here: 19-21 ms in two such loops at the same instant); a cycle the bridge misses inside such a stall
is the machine's, not the loop's.
"""

from __future__ import annotations

import argparse
import json
import pathlib
import signal
import sys
import time


def overlapping(stall: tuple[float, float], stalls: list[tuple[float, float]]) -> bool:
    """Whether a late wake-up (deadline, late) overlaps any of stalls in time."""
    start, late = stall
    return any(s < start + late and start < s + lt for s, lt in stalls)


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--seconds", type=float, default=600.0)
    p.add_argument("--rate", type=float, default=60.0)
    p.add_argument("--threshold-ms", type=float, default=4.0, help="record wake-ups later than this (default 4)")
    p.add_argument("--out", default=None)
    a = p.parse_args()
    stop = False

    def on_signal(*_: object) -> None:
        nonlocal stop
        stop = True

    signal.signal(signal.SIGTERM, on_signal)
    signal.signal(signal.SIGINT, on_signal)
    period, threshold = 1.0 / a.rate, a.threshold_ms / 1000.0
    end = time.monotonic() + a.seconds
    deadline = time.monotonic() + period
    stalls: list[tuple[float, float]] = []
    cycles = 0
    print("stall_monitor: running", flush=True)
    while not stop and deadline < end:
        time.sleep(max(0.0, deadline - time.monotonic()))
        late = time.monotonic() - deadline
        cycles += 1
        if late > threshold:
            stalls.append((round(deadline, 6), round(late, 6)))
        deadline += period
        if deadline < time.monotonic():  # skip what was missed, as the bridge does
            deadline = time.monotonic() + period
    text = json.dumps({"rate_hz": a.rate, "cycles": cycles, "stalls": stalls})
    if a.out:
        pathlib.Path(a.out).write_text(text + "\n")
    else:
        print(text, flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
