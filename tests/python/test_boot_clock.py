"""BootClock: a MAVLink system's time_boot_ms on the bridge's clock, so that a message read a cycle late keeps the
time it was sent."""

from __future__ import annotations

import numpy as np

from landguide.bridge.targets import BootClock


def test_messages_read_late_keep_their_send_time() -> None:
    # Sent at about 50 Hz, 1-4 ms on the link, read only at the next 60 Hz cycle: reception times are late by up to 20 ms.
    rng = np.random.default_rng(0)
    clock = BootClock()
    offset_s, delay_s = 1000.0, 0.001  # the bridge's clock reads 1000 s when the system's reads 0
    errors, read_late = [], []
    for k in range(1000):
        sent = 0.02 * k + rng.uniform(0.0, 0.002)  # the autopilot's scheduler: its 50 Hz is not exact
        arrival = offset_s + sent + delay_s + rng.uniform(0.0, 0.003)
        read = (np.floor(arrival * 60.0) + 1.0) / 60.0  # the next cycle's drain
        stamped = clock.local(sent * 1000.0, read)
        assert stamped <= read
        errors.append(stamped - (offset_s + sent))
        read_late.append(read - (offset_s + sent))
    # Once one message has come in just before a cycle: the link's delay plus what the offset may creep up (100 ppm
    # since the least delay was last seen, for clock drift) stays in, a millisecond or two.
    settled = np.array(errors[100:])
    assert np.all(settled >= 0.0) and settled.max() < delay_s + 0.002, (settled.min(), settled.max())
    assert max(read_late) > 0.015  # what stamping by the reading cycle would have cost


def test_clock_drift_is_followed_and_a_reboot_restarts_it() -> None:
    clock = BootClock(drift_per_s=1e-4)
    # The system's clock runs 50 ppm slow: the offset grows 50 us a second; the least delay would lag it for ever.
    for k in range(6000):
        sent = 0.1 * k
        received = 10.0 + sent * (1 + 5e-5) + 0.002
        stamped = clock.local(sent * 1000.0, received)
    assert abs(stamped - (received - 0.002)) < 0.002
    # A reboot: time_boot_ms starts again from 0, the offset with it.
    stamped = clock.local(100.0, received + 1.0)
    assert abs(stamped - (received + 1.0)) < 1e-9
    stamped = clock.local(120.0, received + 1.02)
    assert abs(stamped - (received + 1.02)) < 1e-9


def test_a_stamp_that_does_not_advance_gives_the_reception_time() -> None:
    clock = BootClock()
    assert clock.local(0.0, 5.0) == 5.0
    assert clock.local(0.0, 5.2) == 5.2  # a sender that always stamps 0: its fixes still move on in time
    assert clock.local(0.0, 5.4) == 5.4


def _stamp_errors(rate_hz: float, rate_error: float, seed: int, duration_s: float = 60.0) -> np.ndarray:
    """A system whose clock runs rate_error ahead of the bridge's, sending at rate_hz over a 0-4 ms link, read at the
    next 60 Hz cycle: the stamps' errors against the true send times, after the first 10 s."""
    rng = np.random.default_rng(seed)
    clock = BootClock()
    errors = []
    for k in range(int(duration_s * rate_hz)):
        sent = k / rate_hz
        true_local = 100.0 + sent * (1.0 - rate_error)
        read = (np.floor((true_local + rng.uniform(0.0, 0.004)) * 60.0) + 1.0) / 60.0
        stamped = clock.local(sent * 1000.0, read)
        assert stamped <= read
        errors.append(stamped - true_local)
    return np.array(errors[int(10 * rate_hz):])


def test_a_clock_running_fast_or_slow_is_stamped_within_a_few_ms() -> None:
    # SITL at 5x ran 3.5e-3 ahead of its nominal speed; a loaded machine runs it behind. The least delay alone followed
    # neither: the ship's 5 Hz fixes were stamped 9 ms late (p95 17 ms) on a clock running ahead, and 100 ms early on
    # one running behind (its allowance for drift is 1e-4). The fitted envelope holds both within a few ms, at 50 Hz
    # (the UAV's LOCAL_POSITION_NED) and at 5 Hz (the ship's reports) alike, so the two stamps agree.
    for rate_error in (3.5e-3, -3.5e-3, 2e-2):
        for rate_hz, seed in ((50.0, 1), (5.0, 2)):
            errors = _stamp_errors(rate_hz, rate_error, seed)
            assert np.percentile(np.abs(errors), 95) < 0.005, (rate_error, rate_hz, np.percentile(errors, [5, 50, 95]))


def test_one_burst_of_early_messages_does_not_move_the_stamps() -> None:
    # SITL at a speedup runs in bursts: for a moment its messages came 15 ms sooner than the envelope says. Lowered
    # onto that one bin, the line moved the UAV's stamps 15 ms for the 20 s window (7 cm at 5 m/s against a deck
    # whose 5 Hz fixes missed the burst); moved max_step_s a refit, they move 2 ms.
    rng = np.random.default_rng(3)
    clock = BootClock()
    errors = []
    for k in range(50 * 60):
        sent = k / 50.0
        true_local = 100.0 + sent
        early = 0.015 if 30.0 <= sent < 30.1 else 0.0
        read = (np.floor((true_local - early + rng.uniform(0.0, 0.004)) * 60.0) + 1.0) / 60.0
        errors.append((sent, clock.local(sent * 1000.0, read) - true_local))
    e = np.array(errors)
    before = e[(e[:, 0] > 20.0) & (e[:, 0] < 30.0), 1]
    after = e[(e[:, 0] > 31.5) & (e[:, 0] < 50.0), 1]
    assert abs(np.median(after) - np.median(before)) < 0.0025, (np.median(before), np.median(after))
