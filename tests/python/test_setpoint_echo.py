"""bridge/echo.py's rules, report by report: the bridge's own setpoints as ArduCopter reports them are never another
commander, anyone else's are (twice within 3 s), and GUID_TIMEOUT's zero is told from a rival's zero by when our last
setpoint was seen. The reports here are built as ArduCopter builds them (GCS_MAVLINK_Copter::
send_position_target_local_ned: a type_mask per sub-mode, the targets moved on between setpoints); the same rules on
real SITL and firmware_sim are in tests/sitl/test_ship_landing.py and tests/bridge/test_failsafes.py."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from landguide.bridge.echo import POS_ECHO, POS_VEL_ACCEL_ECHO, VEL_ACCEL_ECHO, SetpointEcho, echo_mask

VEL_ACCEL_SENT = 0b110000000111  # what the bridge sends (fly.VEL_ACCEL_MASK)
POS_VEL_ACCEL_SENT = 0b110000000000
VELOCITY_ONLY_SENT = 0x0DC7  # a typical other commander's


def report(t_ms: float, mask: int, pos=(0.0, 0.0, 0.0), vel=(0.0, 0.0, 0.0), acc=(0.0, 0.0, 0.0)):  # type: ignore
    return SimpleNamespace(time_boot_ms=int(t_ms), type_mask=mask, x=pos[0], y=pos[1], z=pos[2], vx=vel[0],
                           vy=vel[1], vz=vel[2], afx=acc[0], afy=acc[1], afz=acc[2])


def offer(echo: SetpointEcho, t_s: float, msg) -> None:  # type: ignore[no-untyped-def]
    echo.offer(t_s, t_s - 0.005, msg)  # received 5 ms after it was sent


def test_masks_are_reported_per_sub_mode() -> None:
    assert echo_mask(VEL_ACCEL_SENT) == VEL_ACCEL_ECHO == 0x0C07
    assert echo_mask(VELOCITY_ONLY_SENT) == VEL_ACCEL_ECHO  # velocity-only is Copter's VelAccel too
    assert echo_mask(POS_VEL_ACCEL_SENT) == POS_VEL_ACCEL_ECHO == 0x0C00
    assert echo_mask(0x0DF8) == POS_ECHO


def stream(echo: SetpointEcho, t0: float, t1: float, rate_hz: float = 60.0, report_hz: float = 13.0,
           rival_at: set[int] = frozenset()) -> None:  # type: ignore[assignment]
    """The bridge's 60 Hz stream (a turning acceleration) and Copter's reports of it, moved on by the time since;
    rival_at: report indices that show a rival's velocity-only setpoint instead."""
    n = int((t1 - t0) * rate_hz)
    last = None
    k_report = 0
    next_report = t0 + 1.0 / report_hz
    for i in range(n):
        t = t0 + i / rate_hz
        vel = np.array([2.0 + np.sin(t), np.cos(t), -0.5])
        acc = np.array([np.cos(t), -np.sin(t), 0.1])
        echo.sent(t, VEL_ACCEL_SENT, np.zeros(3), vel, acc)
        last = (t, vel, acc)
        while next_report < t + 1.0 / rate_hz:
            tau = next_report - last[0] + 0.003
            if k_report in rival_at:
                offer(echo, next_report + 0.004, report(next_report * 1e3, VEL_ACCEL_ECHO, vel=(1.0, 0.0, 0.0)))
            else:
                v = last[1] + last[2] * tau
                offer(echo, next_report + 0.004, report(next_report * 1e3, VEL_ACCEL_ECHO, vel=v, acc=last[2]))
            k_report += 1
            next_report += 1.0 / report_hz


def test_the_bridges_own_stream_is_explained() -> None:
    echo = SetpointEcho(guid_timeout_s=0.5)
    stream(echo, 10.0, 40.0)
    assert echo.foreign == "" and echo.mismatches == 0
    assert echo.matched == echo.reports > 380


def test_one_odd_report_is_not_enough_two_within_3_s_are() -> None:
    echo = SetpointEcho(guid_timeout_s=0.5)
    stream(echo, 10.0, 20.0, rival_at={20})
    assert echo.mismatches == 1 and echo.foreign == ""
    stream(echo, 20.0, 30.0, rival_at={10})  # 10 s after the first: the first has left the window
    assert echo.mismatches == 2 and echo.foreign == ""
    stream(echo, 30.0, 40.0, rival_at={5, 30})  # 25 reports (about 2 s) apart
    assert echo.foreign.startswith("another component is sending GUIDED setpoints: the autopilot flies a target "
                                   "none of the bridge's setpoints explains (type_mask 0x0C07, velocity "
                                   "[1.0, 0.0, 0.0] m/s"), echo.foreign


def test_a_report_with_our_acceleration_but_a_velocity_no_time_explains_is_not_ours() -> None:
    echo = SetpointEcho(guid_timeout_s=0.5)
    echo.sent(9.0, VEL_ACCEL_SENT, np.zeros(3), np.zeros(3), np.zeros(3))  # streaming for a second already
    echo.sent(10.0, VEL_ACCEL_SENT, np.zeros(3), np.array([1.0, 0.0, 0.0]), np.array([0.5, 0.0, 0.0]))
    # 0.1 s on: 1.05 m/s is explained; 1.5 m/s would need a second at 0.5 m/s^2
    offer(echo, 10.1, report(10095, VEL_ACCEL_ECHO, vel=(1.05, 0.0, 0.0), acc=(0.5, 0.0, 0.0)))
    assert echo.matched == 1
    offer(echo, 10.2, report(10195, VEL_ACCEL_ECHO, vel=(1.5, 0.0, 0.0), acc=(0.5, 0.0, 0.0)))
    assert echo.mismatches == 1


def test_a_position_hold_is_judged_on_its_position() -> None:
    echo = SetpointEcho(guid_timeout_s=0.5)
    hold = np.array([5.0, -3.0, -20.0])
    echo.sent(9.0, VEL_ACCEL_SENT, np.zeros(3), np.zeros(3), np.zeros(3))  # streaming for a second already
    echo.sent(10.0, POS_VEL_ACCEL_SENT, hold, np.zeros(3), np.zeros(3))
    offer(echo, 10.1, report(10095, POS_VEL_ACCEL_ECHO, pos=tuple(hold)))
    assert echo.matched == 1
    offer(echo, 10.2, report(10195, POS_VEL_ACCEL_ECHO, pos=(6.0, -3.0, -20.0)))  # someone moved it 1 m
    assert echo.mismatches == 1


def test_guid_timeouts_zero_is_the_link_a_zero_right_after_our_setpoint_is_a_rival() -> None:
    echo = SetpointEcho(guid_timeout_s=0.5)
    stream(echo, 10.0, 12.0)
    # Our setpoints stop arriving (an uplink loss): after GUID_TIMEOUT Copter reports zero targets.
    offer(echo, 12.6, report(12595, VEL_ACCEL_ECHO))
    assert echo.timeouts == 1 and echo.mismatches == 0
    stream(echo, 13.0, 14.0)
    # A zero 0.1 s after a report that showed our setpoint: no timeout explains it.
    offer(echo, 14.05, report(14045, VEL_ACCEL_ECHO))
    assert echo.timeouts == 1 and echo.mismatches == 1


def test_before_our_first_setpoint_a_target_moving_by_itself_is_no_one_a_changed_one_is() -> None:
    # An old velocity target moving on by itself, then timing out: nothing to say.
    echo = SetpointEcho(guid_timeout_s=3.0)
    t = 3.0
    for k in range(10):  # a velocity target with an acceleration, moving on by itself
        offer(echo, t + 0.077 * k, report((t + 0.077 * k) * 1e3, VEL_ACCEL_ECHO,
                                          vel=(1.0 + 0.2 * 0.077 * k, 0.0, 0.0), acc=(0.2, 0.0, 0.0)))
    offer(echo, 4.0, report(4000, VEL_ACCEL_ECHO))  # GUID_TIMEOUT's zero
    assert echo.mismatches == 0 and echo.foreign == ""
    # A new acceleration twice within 3 s, with no setpoint of ours: someone streams.
    offer(echo, 4.1, report(4100, VEL_ACCEL_ECHO, vel=(0.5, 0.0, 0.0), acc=(0.3, 0.0, 0.0)))
    offer(echo, 4.2, report(4200, VEL_ACCEL_ECHO, vel=(0.5, 0.1, 0.0), acc=(-0.3, 0.0, 0.0)))
    assert echo.foreign == ("another component is sending GUIDED setpoints: the GUIDED target changed before the "
                            "bridge sent a setpoint: its acceleration target changed"), echo.foreign


def test_before_our_first_setpoint_a_velocity_kept_beyond_guid_timeout_is_fed_by_someone() -> None:
    echo = SetpointEcho(guid_timeout_s=3.0)
    for k in range(60):  # 0.5 m/s north, unchanged, for 4.6 s
        offer(echo, 1.0 + 0.077 * k, report((1.0 + 0.077 * k) * 1e3, VEL_ACCEL_ECHO, vel=(0.5, 0.0, 0.0)))
    assert echo.foreign.endswith("a velocity target kept beyond GUID_TIMEOUT (3 s)"), echo.foreign


@pytest.mark.parametrize("restart", [True, False])
def test_the_bridges_own_mode_change_or_take_off_is_not_someone_elses(restart: bool) -> None:
    """A report sent before the bridge's take-off arrived, then the take-off's: the bridge restarts the watch when it
    commands, so the change is its own."""
    echo = SetpointEcho(guid_timeout_s=3.0)
    offer(echo, 1.0, report(1000, VEL_ACCEL_ECHO))
    if restart:
        echo.restart(1.02)
    for k in range(6):
        offer(echo, 1.05 + 0.077 * k, report((1.05 + 0.077 * k) * 1e3, POS_ECHO, pos=(0.0, 0.0, 0.0)))
    assert echo.mismatches == (0 if restart else 1)


def test_reports_before_our_first_setpoint_arrived_are_not_judged_against_it() -> None:
    echo = SetpointEcho(guid_timeout_s=3.0)
    offer(echo, 1.0, report(1000, POS_ECHO))
    echo.sent(1.10, VEL_ACCEL_SENT, np.zeros(3), np.array([1.0, 0, 0]), np.array([0.3, 0, 0]))
    offer(echo, 1.12, report(1115, POS_ECHO))  # sent before ours arrived
    offer(echo, 1.20, report(1195, VEL_ACCEL_ECHO, vel=(1.03, 0, 0), acc=(0.3, 0, 0)))
    assert echo.mismatches == 0 and echo.matched == 1


def test_a_non_finite_report_counts_against_the_autopilot_being_ours() -> None:
    echo = SetpointEcho(guid_timeout_s=3.0)
    offer(echo, 1.0, report(1000, VEL_ACCEL_ECHO, vel=(float("nan"), 0.0, 0.0)))
    assert echo.mismatches == 1


def test_the_last_setpoint_stays_ours_however_old_once_copter_stops_moving_it() -> None:
    """Disarmed on the deck, Copter's GUIDED run returns early: the last target is reported unmoved and never timed
    out (measured on SITL: the reports 3 s after the disarm still showed it)."""
    echo = SetpointEcho(guid_timeout_s=0.5)
    stream(echo, 10.0, 12.0)
    vel, acc = np.array([1.5, -2.5, 0.3]), np.array([0.66, 0.42, 0.0])
    echo.sent(12.5, VEL_ACCEL_SENT, np.zeros(3), vel, acc)
    for k in range(60):  # 10 s of reports of it
        offer(echo, 12.6 + k / 6, report((12.595 + k / 6) * 1e3, VEL_ACCEL_ECHO, vel=tuple(vel), acc=tuple(acc)))
    assert echo.mismatches == 0


def test_the_bridges_command_clears_what_a_disarmed_copter_showed_before_it() -> None:
    """Disarmed after an earlier GUIDED flight, Copter reports that flight's last velocity target unmoved and never
    timed out: before the bridge's own mode change or take-off it looks fed by someone. Once the bridge commands,
    only what follows counts."""
    echo = SetpointEcho(guid_timeout_s=3.0)
    for k in range(60):
        offer(echo, 1.0 + 0.077 * k, report((1.0 + 0.077 * k) * 1e3, VEL_ACCEL_ECHO, vel=(0.4, 0.1, 0.0),
                                            acc=(0.2, 0.0, 0.0)))
    assert echo.foreign  # unmoved while its acceleration says it should move on: as a rival would look
    echo.restart(6.0)  # the bridge's GUIDED and take-off
    for k in range(20):
        offer(echo, 6.3 + 0.077 * k, report((6.3 + 0.077 * k) * 1e3, POS_ECHO))
    assert echo.foreign == "" and echo.mismatches >= 2


def test_the_bridge_stamps_each_message_when_it_reads_it() -> None:
    """A fresh-clone run on a loaded machine: the loop was descheduled mid-drain for 0.27 s, and the reports that
    came in meanwhile (the target moved on for 0.8 simulated s by its acceleration) were stamped with the time the
    drain began, 17 ms after our last setpoint: judged against 17 ms, two were another commander's. Each message now
    gets the time it is read."""
    import time

    from landguide.bridge.link import Link

    class SlowLink:  # three messages, each read 50 ms after the one before
        left = 3

        def recv_match(self, blocking: bool) -> object | None:
            assert not blocking
            if not self.left:
                return None
            self.left -= 1
            time.sleep(0.05)
            return object()

    t0, stamps = time.monotonic(), []
    host = SimpleNamespace(connection=SlowLink(), now=lambda: time.monotonic() - t0, pollers=[],
                           transport=SimpleNamespace(reopened=0, poll=lambda: None),
                           handle=lambda msg, now: stamps.append((now, time.monotonic() - t0)))
    Link.drain(host)  # type: ignore[arg-type]
    assert len(stamps) == 3
    for stamp, handled in stamps:
        assert handled - 0.005 <= stamp <= handled  # read just now, not when the drain began
    assert stamps[2][0] - stamps[0][0] >= 0.09
