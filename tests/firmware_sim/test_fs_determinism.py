"""Two runs with the same seed and the same scripted input (at the same simulated times) fly the same
trajectory.

The script sends its input when it sees the simulated time cross a mark, so an input lands late by however long the
client was held up, times the speedup. This machine stalls every process for 20-40 ms now and then: at speedup 4 that
was 0.16 s of simulated time, and one run in many differed by 0.53 m. At speedup 1 the same stall shifts an input by
20-40 ms, under 0.1 m at the script's 2.2 m/s."""

from __future__ import annotations

import bisect
import math

SPEEDUP = 1.0
END_S = 20.0


def scripted_run(fsim, ml, consts, seed):
    sim = fsim("--seed", str(seed), "--wind", "3,-2", "--gps-noise-m", "0.5", speedup=SPEEDUP, ekf_delay=1.0)
    done = set()
    samples = []
    next_sp = 12.0
    while True:
        st = sim.state()
        t = float(st["t_s"])
        samples.append((t, st["pos_ned"], st["vel_ned"], st["ship_pos_ned"]))
        if t >= END_S:
            break
        if t >= 1.5 and "mode" not in done:
            done.add("mode")
            sim.send_set_mode(consts.GUIDED)
        if t >= 2.0 and "arm" not in done:
            done.add("arm")
            sim.send_command(ml.MAV_CMD_COMPONENT_ARM_DISARM, 1)
        if t >= 3.0 and "takeoff" not in done:
            done.add("takeoff")
            sim.send_command(ml.MAV_CMD_NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, 8)
        if 12.0 <= t < 16.0 and t >= next_sp:
            next_sp += 0.1
            sim.setpoint(1, consts.MASK_VEL, vel=(2.0, 1.0, 0.0))
        sim.recv(0.0005)
    return samples


def interp(samples, t, k):
    ts = [s[0] for s in samples]
    i = bisect.bisect_left(ts, t)
    if i <= 0 or i >= len(ts):
        return None
    (t0, *a), (t1, *b) = samples[i - 1], samples[i]
    f = (t - t0) / (t1 - t0) if t1 > t0 else 0.0
    return [x + f * (y - x) for x, y in zip(a[k], b[k])]


def test_same_seed_same_trajectory(fsim, ml, consts):
    a = scripted_run(fsim, ml, consts, 7)
    b = scripted_run(fsim, ml, consts, 7)
    alt = max(-s[1][2] for s in a)
    north = a[-1][1][0] - a[0][1][0]
    assert alt > 7.0 and north > 5.0, f"the script did not fly (alt {alt:.1f}, north {north:.1f})"
    worst = {0: 0.0, 1: 0.0, 2: 0.0}
    for t, *va in a:
        if not 1.0 <= t <= END_S - 0.2:
            continue
        for k in worst:
            vb = interp(b, t, k)
            if vb is not None:
                worst[k] = max(worst[k], math.dist(va[k], vb))
    print("largest differences (pos m, vel m/s, ship m):", worst)
    assert worst[0] < 0.3, f"positions differ by up to {worst[0]:.3f} m between two runs with seed 7"
    assert worst[1] < 0.5, f"velocities differ by up to {worst[1]:.3f} m/s"
    assert worst[2] < 0.05, f"ship positions differ by up to {worst[2]:.3f} m"
