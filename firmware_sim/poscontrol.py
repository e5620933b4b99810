"""ArduCopter's position controller, ported: the jerk-limited kinematic shaping of AP_Math/control.cpp and the
AC_PosControl loops (libraries/AC_AttitudeControl/AC_PosControl.cpp) at ArduPilot 4.8.0-dev (64a9c787), the version
of the SITL binaries firmware_sim is compared with (tests/sitl/conformance.py).

Shaping: a GUIDED target (position, velocity, acceleration) is not followed as sent; AC_PosControl keeps a *desired*
trajectory (pos/vel/accel_desired) that it moves toward the target with square-root controllers under the speed,
acceleration (WPNAV_ACCEL, WPNAV_ACCEL_Z) and jerk (PSC_JERK_XY, PSC_JERK_Z) limits, and advances by its own velocity
and acceleration each loop. Control: P on position (PSC_POSXY_P, PSC_POSZ_P) to a velocity correction, PID on velocity
(PSC_VELXY_P/I/D, filters 5 Hz; PSC_VELZ_P) to an acceleration correction, plus the desired acceleration as
feed-forward; the horizontal total limited by the lean angle (ANGLE_MAX). Offsets, terrain and EKF resets are left
out. The names follow the C++ (NE = horizontal, D = down, NED frame, m, m/s, m/s^2); 2-vectors are (x, y) float
pairs for speed: firmware_sim runs this 100 times a simulated second at up to 10x real time.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

G = 9.80665
Vec2 = tuple[float, float]
ZERO2: Vec2 = (0.0, 0.0)

POSCONTROL_RELAX_TC = 0.16            # s: decays the acceleration target by ~95 % in 0.5 s
POSCONTROL_OVERSPEED_GAIN_U = 2.0
POSCONTROL_STOPPING_DIST_UP_MAX_M = 3.0
POSCONTROL_STOPPING_DIST_DOWN_MAX_M = 2.0


# ---- AP_Math/control.cpp ---------------------------------------------------------------------------------------------
def _limit(x: float, y: float, m: float) -> tuple[float, float, bool]:
    n = math.hypot(x, y)
    if m >= 0 and n > m and n > 0:
        s = m / n
        return x * s, y * s, True
    return x, y, False


def _clamp(x: float, lo: float, hi: float) -> float:
    return lo if x < lo else hi if x > hi else x


def sqrt_controller(error: float, p: float, second_ord_lim: float, dt: float) -> float:
    """Piecewise linear / square-root controller: p * error near zero, sqrt(2 a |error|) beyond a / p^2."""
    if second_ord_lim <= 0.0:
        rate = error * p
    elif p == 0.0:
        rate = math.copysign(math.sqrt(2.0 * second_ord_lim * abs(error)), error) if error != 0 else 0.0
    else:
        linear_dist = second_ord_lim / (p * p)
        if error > linear_dist:
            rate = math.sqrt(2.0 * second_ord_lim * (error - linear_dist / 2.0))
        elif error < -linear_dist:
            rate = -math.sqrt(2.0 * second_ord_lim * (-error - linear_dist / 2.0))
        else:
            rate = error * p
    if dt > 0.0:
        bound = abs(error) / dt
        return _clamp(rate, -bound, bound)
    return rate


def sqrt_controller2(ex: float, ey: float, p: float, second_ord_lim: float, dt: float) -> Vec2:
    n = math.hypot(ex, ey)
    if n <= 0.0:
        return ZERO2
    c = sqrt_controller(n, p, second_ord_lim, dt) / n
    return ex * c, ey * c


def inv_sqrt_controller(output: float, p: float, d_max: float) -> float:
    if d_max > 0 and p == 0:
        return output * output / (2.0 * d_max)
    if d_max <= 0 and p != 0:
        return output / p
    if d_max <= 0 and p == 0:
        return 0.0
    linear_velocity = d_max / p
    if abs(output) < linear_velocity:
        return output / p
    linear_dist = d_max / (p * p)
    stopping_dist = linear_dist * 0.5 + output * output / (2.0 * d_max)
    return stopping_dist if output > 0 else -stopping_dist


def sqrt_controller_accel(error: float, rate_cmd: float, rate_state: float, p: float, second_ord_lim: float) -> float:
    """The rate of change of sqrt_controller's output for the closing rate rate_state."""
    if not rate_cmd * rate_state > 0:
        return 0.0
    if second_ord_lim <= 0:
        return -p * rate_state
    if p <= 0:
        return 0.0 if rate_cmd == 0 else -(second_ord_lim / abs(rate_cmd)) * rate_state
    if abs(error) <= second_ord_lim / (p * p):
        return -p * rate_state
    if rate_cmd == 0:
        return 0.0
    return -(second_ord_lim / abs(rate_cmd)) * rate_state


def stopping_distance(velocity: float, p: float, accel_max: float) -> float:
    return inv_sqrt_controller(velocity, p, accel_max)


def shape_accel(accel_desired: float, accel: float, jerk_max: float, dt: float) -> float:
    if dt > 0:
        step = jerk_max * dt
        accel += _clamp(accel_desired - accel, -step, step)
    return accel


def shape_accel_xy(accel_desired: Vec2, accel: Vec2, jerk_max: float, dt: float) -> Vec2:
    if dt <= 0:
        return accel
    dx, dy, _ = _limit(accel_desired[0] - accel[0], accel_desired[1] - accel[1], jerk_max * dt)
    return accel[0] + dx, accel[1] + dy


def limit_accel_xy(vel: Vec2, accel: Vec2, accel_max: float) -> tuple[Vec2, bool]:
    """Limits accel to accel_max giving the cross-track component priority; (accel, limited)."""
    if accel_max <= 0:
        return accel, False
    ax, ay = accel
    if ax * ax + ay * ay <= accel_max * accel_max:
        return accel, False
    vn = math.hypot(*vel)
    if vn == 0:
        x, y, _ = _limit(ax, ay, accel_max)
        return (x, y), True
    ux, uy = vel[0] / vn, vel[1] / vn
    a_dir = ux * ax + uy * ay
    cx, cy = ax - ux * a_dir, ay - uy * a_dir
    cx, cy, limited = _limit(cx, cy, accel_max)
    if limited:
        a_dir = 0.0
    else:
        m = math.sqrt(max(accel_max * accel_max - (cx * cx + cy * cy), 0.0))
        a_dir = _clamp(a_dir, -m, m)
    return (cx + ux * a_dir, cy + uy * a_dir), True


def limit_accel_corner_xy(vel: Vec2, accel: Vec2, accel_max: float) -> Vec2:
    """Limits accel to accel_max: braking along the velocity first, else the cross-track component first."""
    if accel_max <= 0:
        return accel
    vn = math.hypot(*vel)
    if vn == 0:
        x, y, _ = _limit(accel[0], accel[1], accel_max)
        return x, y
    ax, ay, _ = _limit(accel[0], accel[1], 2.0 * accel_max)
    ux, uy = vel[0] / vn, vel[1] / vn
    a_dir = ax * ux + ay * uy
    dx, dy = ux * a_dir, uy * a_dir
    cx, cy = ax - dx, ay - dy
    if a_dir > 0:
        cross = min(math.hypot(cx, cy), accel_max)
        along_max = math.sqrt(max(accel_max * accel_max - cross * cross, 0.0))
        cx, cy, _ = _limit(cx, cy, accel_max)
        dx, dy, _ = _limit(dx, dy, along_max)
        return cx + dx, cy + dy
    a_dir = max(a_dir, -accel_max)
    dx, dy = ux * a_dir, uy * a_dir
    cross_max = math.sqrt(max(accel_max * accel_max - a_dir * a_dir, 0.0))
    cx, cy, _ = _limit(cx, cy, cross_max)
    return cx + dx, cy + dy


def shape_vel_accel(vel_desired: float, accel_desired: float, vel: float, accel: float, accel_min: float,
                    accel_max: float, jerk_max: float, dt: float, limit_total_accel: bool) -> float:
    vel_error = vel_desired - vel
    kpa = jerk_max / accel_max if vel_error > 0 else jerk_max / -accel_min
    accel_target = _clamp(sqrt_controller(vel_error, kpa, jerk_max, dt), accel_min, accel_max)
    accel_target += accel_desired
    if limit_total_accel:
        accel_target = _clamp(accel_target, accel_min, accel_max)
    return shape_accel(accel_target, accel, jerk_max, dt)


def shape_vel_accel_xy(vel_desired: Vec2, accel_desired: Vec2, vel: Vec2, accel: Vec2, accel_max: float,
                       jerk_max: float, dt: float, limit_total_accel: bool) -> Vec2:
    kpa = jerk_max / accel_max
    tx, ty = sqrt_controller2(vel_desired[0] - vel[0], vel_desired[1] - vel[1], kpa, jerk_max, dt)
    tx, ty = limit_accel_corner_xy(vel, (tx, ty), accel_max)
    tx, ty = tx + accel_desired[0], ty + accel_desired[1]
    if limit_total_accel:
        tx, ty, _ = _limit(tx, ty, accel_max)
    return shape_accel_xy((tx, ty), accel, jerk_max, dt)


def shape_pos_vel_accel(pos_desired: float, vel_desired: float, accel_desired: float, pos: float, vel: float,
                        accel: float, vel_min: float, vel_max: float, accel_min: float, accel_max: float,
                        jerk_max: float, dt: float, limit_total: bool) -> float:
    pos_error = pos_desired - pos
    accel_lim = -accel_min if pos_error > 0 else accel_max
    k_v = jerk_max / accel_lim
    vel_corr = vel - vel_desired
    cmd = sqrt_controller(pos_error, k_v, accel_lim, dt)
    cmd += sqrt_controller_accel(pos_error, cmd, vel_corr, k_v, accel_lim) / k_v
    if vel_min < 0:
        cmd = max(cmd, vel_min)
    if vel_max > 0:
        cmd = min(cmd, vel_max)
    vel_target = vel_desired + cmd
    if limit_total:
        if vel_min < 0:
            vel_target = max(vel_target, vel_min)
        if vel_max > 0:
            vel_target = min(vel_target, vel_max)
    accel_target = _clamp((vel_target - vel) * k_v, accel_min, accel_max) + accel_desired
    if limit_total:
        accel_target = _clamp(accel_target, accel_min, accel_max)
    return shape_accel(accel_target, accel, jerk_max, dt)


def shape_pos_vel_accel_xy(pos_desired: Vec2, vel_desired: Vec2, accel_desired: Vec2, pos: Vec2, vel: Vec2,
                           accel: Vec2, vel_max: float, accel_max: float, jerk_max: float, dt: float,
                           limit_total: bool) -> Vec2:
    k_v = jerk_max / accel_max
    ex, ey = pos_desired[0] - pos[0], pos_desired[1] - pos[1]
    n = math.hypot(ex, ey)
    cx = cy = 0.0
    if n > 0:
        proj = ((vel[0] - vel_desired[0]) * ex + (vel[1] - vel_desired[1]) * ey) / n
        c = sqrt_controller(n, k_v, accel_max, dt)
        c += sqrt_controller_accel(n, c, proj, k_v, accel_max) / k_v
        if vel_max > 0:
            c = _clamp(c, -vel_max, vel_max)
        cx, cy = ex * c / n, ey * c / n
    vtx, vty = vel_desired[0] + cx, vel_desired[1] + cy
    if limit_total and vel_max > 0:
        vtx, vty, _ = _limit(vtx, vty, vel_max)
    ax, ay = limit_accel_corner_xy(vel, ((vtx - vel[0]) * k_v, (vty - vel[1]) * k_v), accel_max)
    ax, ay = ax + accel_desired[0], ay + accel_desired[1]
    if limit_total:
        ax, ay, _ = _limit(ax, ay, accel_max)
    return shape_accel_xy((ax, ay), accel, jerk_max, dt)


def update_vel_accel(vel: float, accel: float, dt: float, limit: float, vel_error: float) -> float:
    delta = accel * dt
    if delta * limit > 0 and vel_error * limit > 0:
        delta = _clamp(delta, -abs(vel), abs(vel)) if vel * limit < 0 else 0.0
    return vel + delta


def update_pos_vel_accel(pos: float, vel: float, accel: float, dt: float, limit: float, pos_error: float,
                         vel_error: float) -> tuple[float, float]:
    delta = vel * dt + accel * 0.5 * dt * dt
    if delta * limit > 0 and pos_error * limit > 0:
        delta = 0.0
    return pos + delta, update_vel_accel(vel, accel, dt, limit, vel_error)


def update_vel_accel_xy(vel: Vec2, accel: Vec2, dt: float, limit: Vec2, vel_error: Vec2) -> Vec2:
    dx, dy = accel[0] * dt, accel[1] * dt
    if limit != ZERO2 and (dx, dy) != ZERO2:
        if (dx * limit[0] + dy * limit[1] > 0 and vel_error[0] * limit[0] + vel_error[1] * limit[1] > 0
                and not vel[0] * limit[0] + vel[1] * limit[1] < 0):
            dx = dy = 0.0
    return vel[0] + dx, vel[1] + dy


def update_pos_vel_accel_xy(pos: Vec2, vel: Vec2, accel: Vec2, dt: float, limit: Vec2, pos_error: Vec2,
                            vel_error: Vec2) -> tuple[Vec2, Vec2]:
    half = 0.5 * dt * dt
    dx, dy = vel[0] * dt + accel[0] * half, vel[1] * dt + accel[1] * half
    if limit != ZERO2 and dx * limit[0] + dy * limit[1] > 0 and pos_error[0] * limit[0] + pos_error[1] * limit[1] > 0:
        dx = dy = 0.0
    return (pos[0] + dx, pos[1] + dy), update_vel_accel_xy(vel, accel, dt, limit, vel_error)


def kinematic_limit(direction: tuple[float, float, float], max_xy: float, max_z_neg: float,
                    max_z_pos: float) -> float:
    """The largest magnitude along direction within a horizontal and separate up/down limits."""
    dxy = math.hypot(direction[0], direction[1])
    dz = direction[2]
    if max_xy == 0 or max_z_pos == 0 or max_z_neg == 0:
        return 0.0
    max_xy, max_z_pos, max_z_neg = abs(max_xy), abs(max_z_pos), abs(max_z_neg)
    length = math.hypot(dxy, dz)
    if length <= 0:
        return 0.0
    dxy, dz = dxy / length, dz / length
    if dxy == 0:
        return max_z_pos if dz > 0 else max_z_neg
    if dz == 0:
        return max_xy
    slope = dz / dxy
    if slope > 0:
        return max_xy / dxy if abs(slope) < max_z_pos / max_xy else abs(max_z_pos / dz)
    return max_xy / dxy if abs(slope) < max_z_neg / max_xy else abs(max_z_neg / dz)


def lowpass_alpha(dt: float, hz: float) -> float:
    if hz <= 0 or dt <= 0:
        return 1.0
    rc = 1.0 / (2 * math.pi * hz)
    return dt / (dt + rc)


# ---- AC_PID: AC_P_2D, AC_P_1D, AC_PID_2D, AC_PID_Basic ---------------------------------------------------------------
@dataclass
class P2D:
    kp: float
    error_max: float = 0.0
    d1_max: float = 0.0
    error: Vec2 = ZERO2

    def set_limits(self, output_max: float, d_out_max: float, d2_out_max: float = 0.0) -> None:
        self.d1_max = d_out_max if d_out_max > 0 else 0.0
        if d2_out_max > 0 and self.kp > 0:
            self.d1_max = min(self.d1_max, d2_out_max / self.kp)
        self.error_max = inv_sqrt_controller(output_max, self.kp, self.d1_max) if output_max > 0 and self.kp > 0 \
            else 0.0

    def update_all(self, target: Vec2, measurement: Vec2) -> tuple[Vec2, Vec2]:
        """(output, target): the target is pulled in when the error exceeds error_max."""
        ex, ey = target[0] - measurement[0], target[1] - measurement[1]
        if self.error_max > 0:
            ex, ey, limited = _limit(ex, ey, self.error_max)
            if limited:
                target = (measurement[0] + ex, measurement[1] + ey)
        self.error = (ex, ey)
        return sqrt_controller2(ex, ey, self.kp, self.d1_max, 0.0), target


@dataclass
class P1D:
    kp: float
    error_min: float = 0.0
    error_max: float = 0.0
    d1_max: float = 0.0
    error: float = 0.0

    def set_limits(self, output_min: float, output_max: float, d_out_max: float, d2_out_max: float = 0.0) -> None:
        self.d1_max = d_out_max if d_out_max > 0 else 0.0
        if d2_out_max > 0 and self.kp > 0:
            self.d1_max = min(self.d1_max, d2_out_max / self.kp)
        self.error_min = inv_sqrt_controller(output_min, self.kp, self.d1_max) if output_min < 0 and self.kp > 0 \
            else 0.0
        self.error_max = inv_sqrt_controller(output_max, self.kp, self.d1_max) if output_max > 0 and self.kp > 0 \
            else 0.0

    def update_all(self, target: float, measurement: float) -> tuple[float, float]:
        e = target - measurement
        if self.error_min < 0 and e < self.error_min:
            e = self.error_min
            target = measurement + e
        elif self.error_max > 0 and e > self.error_max:
            e = self.error_max
            target = measurement + e
        self.error = e
        return sqrt_controller(e, self.kp, self.d1_max, 0.0), target


@dataclass
class PID2D:
    kp: float
    ki: float
    kd: float
    kff: float
    imax: float
    filt_e_hz: float
    filt_d_hz: float
    error: Vec2 = ZERO2
    derivative: Vec2 = ZERO2
    integrator: Vec2 = ZERO2
    reset_filter: bool = True

    def update_all(self, target: Vec2, measurement: Vec2, dt: float, limit: Vec2) -> Vec2:
        raw = (target[0] - measurement[0], target[1] - measurement[1])
        if self.reset_filter:
            self.reset_filter = False
            self.error = raw
            self.derivative = ZERO2
        else:
            last = self.error
            a = lowpass_alpha(dt, self.filt_e_hz)
            self.error = (last[0] + (raw[0] - last[0]) * a, last[1] + (raw[1] - last[1]) * a)
            if dt > 0:
                b = lowpass_alpha(dt, self.filt_d_hz)
                d = ((self.error[0] - last[0]) / dt, (self.error[1] - last[1]) / dt)
                self.derivative = (self.derivative[0] + (d[0] - self.derivative[0]) * b,
                                   self.derivative[1] + (d[1] - self.derivative[1]) * b)
        # integrator: not grown in the direction of the limit vector
        dix, diy = self.error[0] * self.ki * dt, self.error[1] * self.ki * dt
        old = math.hypot(*self.integrator)
        ix, iy = self.integrator[0] + dix, self.integrator[1] + diy
        if dix * limit[0] + diy * limit[1] > 0:
            ix, iy, _ = _limit(ix, iy, old)
        ix, iy, _ = _limit(ix, iy, self.imax)
        self.integrator = (ix, iy)
        return (self.error[0] * self.kp + ix + self.derivative[0] * self.kd + target[0] * self.kff,
                self.error[1] * self.kp + iy + self.derivative[1] * self.kd + target[1] * self.kff)

    def set_integrator(self, i: Vec2) -> None:
        x, y, _ = _limit(i[0], i[1], self.imax)
        self.integrator = (x, y)

    def reset_i(self) -> None:
        self.integrator = ZERO2


@dataclass
class PIDBasic:
    kp: float
    ki: float
    kd: float
    kff: float
    imax: float
    filt_e_hz: float
    filt_d_hz: float
    error: float = 0.0
    derivative: float = 0.0
    integrator: float = 0.0
    reset_filter: bool = True

    def update_all(self, target: float, measurement: float, dt: float, limit_neg: bool = False,
                   limit_pos: bool = False) -> float:
        if self.reset_filter:
            self.reset_filter = False
            self.error = target - measurement
            self.derivative = 0.0
        else:
            last = self.error
            self.error += lowpass_alpha(dt, self.filt_e_hz) * ((target - measurement) - self.error)
            if dt > 0:
                self.derivative += lowpass_alpha(dt, self.filt_d_hz) * ((self.error - last) / dt - self.derivative)
        if self.ki != 0:
            if not ((limit_neg and self.error < 0) or (limit_pos and self.error > 0)):
                self.integrator = _clamp(self.integrator + self.error * self.ki * dt, -self.imax, self.imax)
        else:
            self.integrator = 0.0
        return self.error * self.kp + self.integrator + self.derivative * self.kd + target * self.kff


# ---- AC_PosControl ---------------------------------------------------------------------------------------------------
class PosControl:
    """AC_PosControl without offsets, terrain and EKF resets. The caller gives the estimate (update_estimates), runs
    one input_* per axis and then NE_update_controller / D_update_controller, as a flight mode does each loop; the
    outputs are accel_target (NE) and accel_target_d."""

    def __init__(self, params: dict[str, float], dt: float) -> None:
        self.params = params
        self.dt = dt
        p = params
        self.p_pos_ne = P2D(p["PSC_POSXY_P"])
        self.p_pos_d = P1D(p["PSC_POSZ_P"])
        self.pid_vel_ne = PID2D(p["PSC_VELXY_P"], p["PSC_VELXY_I"], p["PSC_VELXY_D"], 0.0, p["PSC_VELXY_IMAX"] / 100.0,
                                5.0, 5.0)
        self.pid_vel_d = PIDBasic(p["PSC_VELZ_P"], 0.0, 0.0, 0.0, 10.0, 5.0, 5.0)
        # the vertical acceleration loop: throttle per m/s^2 (4.8's PSC_D_ACC_P/I are 4.6's PSC_ACCZ_P/I x 0.1)
        self.pid_accel_d = PIDBasic(p["PSC_ACCZ_P"] * 0.1, p["PSC_ACCZ_I"] * 0.1, 0.0, 0.0, 0.8, 20.0, 0.0)
        self.throttle_in = 0.0   # the throttle sent to the motors (set by the take-off's slew on the ground)
        # limits (AC_PosControl's defaults until a mode sets them)
        self.vel_max_ne = 5.0
        self.accel_max_ne = 1.0
        self.jerk_max_ne = 5.0
        self.vel_max_up = 2.5
        self.vel_max_down = 1.5
        self.accel_max_d = 2.5
        self.jerk_max_d = 5.0
        # state
        self.pos_est: tuple[float, float, float] = (0.0, 0.0, 0.0)
        self.vel_est: tuple[float, float, float] = (0.0, 0.0, 0.0)
        self.accel_est: tuple[float, float, float] = (0.0, 0.0, 0.0)
        self.pos_desired_ne: Vec2 = ZERO2
        self.vel_desired_ne: Vec2 = ZERO2
        self.accel_desired_ne: Vec2 = ZERO2
        self.pos_target_ne: Vec2 = ZERO2
        self.vel_target_ne: Vec2 = ZERO2
        self.accel_target_ne: Vec2 = ZERO2
        self.pos_desired_d = 0.0
        self.vel_desired_d = 0.0
        self.accel_desired_d = 0.0
        self.pos_target_d = 0.0
        self.vel_target_d = 0.0
        self.accel_target_d = 0.0
        self.limit_ne: Vec2 = ZERO2
        self.limit_d = 0.0
        self.ne_active = False
        self.d_active = False
        self._ne_ran = False
        self._d_ran = False

    # ---- the loop
    def start_loop(self) -> None:
        """Once a loop, first: the gains from the parameters, and NE_is_active / D_is_active (the controllers ran
        or were initialised in the previous loop)."""
        p = self.params
        self.p_pos_ne.kp = p["PSC_POSXY_P"]
        self.p_pos_d.kp = p["PSC_POSZ_P"]
        v = self.pid_vel_ne
        v.kp, v.ki, v.kd, v.imax = p["PSC_VELXY_P"], p["PSC_VELXY_I"], p["PSC_VELXY_D"], p["PSC_VELXY_IMAX"] / 100.0
        self.pid_vel_d.kp = p["PSC_VELZ_P"]
        self.pid_accel_d.kp, self.pid_accel_d.ki = p["PSC_ACCZ_P"] * 0.1, p["PSC_ACCZ_I"] * 0.1
        self.ne_active, self.d_active = self._ne_ran, self._d_ran
        self._ne_ran = self._d_ran = False

    def update_estimates(self, pos: tuple[float, float, float], vel: tuple[float, float, float],
                         accel: tuple[float, float, float]) -> None:
        """The EKF's position, velocity and (for the initialisations) acceleration."""
        self.pos_est, self.vel_est, self.accel_est = pos, vel, accel

    def lean_angle_max_rad(self) -> float:
        return math.radians(self.params["ANGLE_MAX"] / 100.0)

    def accel_max_lean(self) -> float:
        return G * math.tan(self.lean_angle_max_rad())

    # ---- limits
    def NE_set_max_speed_accel(self, speed: float, accel: float) -> None:
        self.vel_max_ne = abs(speed)
        self.accel_max_ne = abs(accel)
        self.jerk_max_ne = self.params["PSC_JERK_XY"]

    def NE_set_correction_speed_accel(self, speed: float, accel: float) -> None:
        self.p_pos_ne.set_limits(speed, accel, 0.0)

    def D_set_max_speed_accel(self, speed_down: float, speed_up: float, accel: float) -> None:
        if speed_down != 0:
            self.vel_max_down = abs(speed_down)
        if speed_up != 0:
            self.vel_max_up = abs(speed_up)
        if accel != 0:
            self.accel_max_d = abs(accel)
        # not beyond what the vertical acceleration PID's 20 Hz filters pass
        self.jerk_max_d = min(self.params["PSC_JERK_Z"], min(G, self.accel_max_d) * (2 * math.pi * 20.0) / 5.0)

    def D_set_correction_speed_accel(self, speed_down: float, speed_up: float, accel: float) -> None:
        self.p_pos_d.set_limits(-abs(speed_down), abs(speed_up), abs(accel), 0.0)

    # ---- initialisation
    def NE_init_controller(self) -> None:
        """To the current position and velocity, the acceleration target kept (the lean angles), I term from it."""
        self.pos_target_ne = self.pos_desired_ne = (self.pos_est[0], self.pos_est[1])
        self.vel_target_ne = self.vel_desired_ne = (self.vel_est[0], self.vel_est[1])
        self.accel_desired_ne = ZERO2
        if not self.ne_active:
            self.accel_target_ne = (self.accel_est[0], self.accel_est[1])  # lean_angles_to_accel_NE_mss
        ax, ay, _ = _limit(*self.accel_target_ne, self.accel_max_lean())
        self.accel_target_ne = (ax, ay)
        self.pid_vel_ne.reset_filter = True
        kff = self.pid_vel_ne.kff
        self.pid_vel_ne.set_integrator((ax - self.vel_target_ne[0] * kff, ay - self.vel_target_ne[1] * kff))
        self.ne_active = self._ne_ran = True

    def NE_init_controller_stopping_point(self) -> None:
        self.NE_init_controller()
        self.pos_desired_ne = self.stopping_point_ne()
        self.pos_target_ne = self.pos_desired_ne
        self.vel_desired_ne = ZERO2
        self.accel_desired_ne = ZERO2

    def NE_stop_pos_stabilisation(self) -> None:
        """The position target moved to the current position: no position correction (GUID_OPTIONS bit 4)."""
        self.pos_target_ne = self.pos_desired_ne = (self.pos_est[0], self.pos_est[1])

    def NE_stop_vel_stabilisation(self) -> None:
        """Position and velocity targets to the current state, the velocity I term reset (GUID_OPTIONS bit 5)."""
        self.NE_stop_pos_stabilisation()
        self.vel_target_ne = self.vel_desired_ne = (self.vel_est[0], self.vel_est[1])
        self.pid_vel_ne.reset_filter = True
        self.pid_vel_ne.reset_i()

    def NE_relax_velocity_controller(self) -> None:
        decay = 1.0 - self.dt / (self.dt + POSCONTROL_RELAX_TC)
        self.accel_target_ne = (self.accel_target_ne[0] * decay, self.accel_target_ne[1] * decay)
        self.NE_init_controller()

    def D_init_controller(self) -> None:
        self.pos_target_d = self.pos_desired_d = self.pos_est[2]
        self.vel_target_d = self.vel_desired_d = self.vel_est[2]
        self.pid_vel_d.reset_filter = True
        self.pid_vel_d.integrator = 0.0
        self.accel_target_d = _clamp(self.accel_est[2], -self.accel_max_d, self.accel_max_d)
        self.accel_desired_d = self.accel_target_d
        # the acceleration PID's I term set to give the current throttle
        a = self.pid_accel_d
        a.reset_filter = True
        a.integrator = -(self.throttle_in - self.params["MOT_THST_HOVER"]) \
            - a.kp * (self.accel_target_d - self.accel_est[2])
        self.d_active = self._d_ran = True

    def D_init_controller_no_descent(self) -> None:
        self.D_init_controller()
        self.vel_target_d = min(0.0, self.vel_target_d)
        self.vel_desired_d = min(0.0, self.vel_desired_d)
        self.accel_target_d = min(0.0, self.accel_target_d)
        self.accel_desired_d = min(0.0, self.accel_desired_d)

    def D_init_controller_stopping_point(self) -> None:
        self.D_init_controller()
        self.pos_desired_d = self.stopping_point_d()
        self.pos_target_d = self.pos_desired_d
        self.vel_desired_d = 0.0
        self.accel_desired_d = 0.0

    def D_relax_controller(self) -> None:
        self.D_init_controller()

    def stopping_point_ne(self) -> Vec2:
        px, py = self.pos_est[0], self.pos_est[1]
        vx, vy = self.vel_est[0], self.vel_est[1]
        speed = math.hypot(vx, vy)
        if speed <= 0:
            return px, py
        dist = stopping_distance(min(speed, self.vel_max_ne), self.p_pos_ne.kp, self.accel_max_ne)
        if dist <= 0:
            return px, py
        t = dist / speed
        return px + vx * t, py + vy * t

    def stopping_point_d(self) -> float:
        if self.p_pos_d.kp <= 0 or self.accel_max_d <= 0:
            return self.pos_est[2]
        dist = stopping_distance(self.vel_est[2], self.p_pos_d.kp, self.accel_max_d)
        return self.pos_est[2] + _clamp(dist, -POSCONTROL_STOPPING_DIST_UP_MAX_M, POSCONTROL_STOPPING_DIST_DOWN_MAX_M)

    # ---- inputs (the shaping of the desired trajectory)
    def _advance_ne(self) -> None:
        self.pos_desired_ne, self.vel_desired_ne = update_pos_vel_accel_xy(
            self.pos_desired_ne, self.vel_desired_ne, self.accel_desired_ne, self.dt, self.limit_ne,
            self.p_pos_ne.error, self.pid_vel_ne.error)

    def _advance_d(self) -> None:
        self.pos_desired_d, self.vel_desired_d = update_pos_vel_accel(
            self.pos_desired_d, self.vel_desired_d, self.accel_desired_d, self.dt, self.limit_d, self.p_pos_d.error,
            self.pid_vel_d.error)

    def _overspeed_gain(self) -> float:
        if self.vel_desired_d > self.vel_max_down and self.vel_max_down != 0:
            return POSCONTROL_OVERSPEED_GAIN_U * self.vel_desired_d / self.vel_max_down
        if self.vel_desired_d < -self.vel_max_up and self.vel_max_up != 0:
            return -POSCONTROL_OVERSPEED_GAIN_U * self.vel_desired_d / self.vel_max_up
        return 1.0

    def input_accel_NE(self, accel: Vec2) -> None:
        self._advance_ne()
        self.accel_desired_ne = shape_accel_xy(accel, self.accel_desired_ne, self.jerk_max_ne, self.dt)

    def input_vel_accel_NE(self, vel: Vec2, accel: Vec2, limit_output: bool = True) -> Vec2:
        """Returns the velocity target advanced by accel (the caller's target is passed by reference in C++)."""
        self._advance_ne()
        self.accel_desired_ne = shape_vel_accel_xy(vel, accel, self.vel_desired_ne, self.accel_desired_ne,
                                                   self.accel_max_ne, self.jerk_max_ne, self.dt, limit_output)
        return update_vel_accel_xy(vel, accel, self.dt, ZERO2, ZERO2)

    def input_pos_vel_accel_NE(self, pos: Vec2, vel: Vec2, accel: Vec2, limit_output: bool = True
                               ) -> tuple[Vec2, Vec2]:
        """Returns the target's position and velocity advanced by its velocity and acceleration."""
        self._advance_ne()
        self.accel_desired_ne = shape_pos_vel_accel_xy(pos, vel, accel, self.pos_desired_ne, self.vel_desired_ne,
                                                       self.accel_desired_ne, self.vel_max_ne, self.accel_max_ne,
                                                       self.jerk_max_ne, self.dt, limit_output)
        return update_pos_vel_accel_xy(pos, vel, accel, self.dt, ZERO2, ZERO2, ZERO2)

    def input_accel_D(self, accel: float) -> None:
        jerk = self.jerk_max_d * self._overspeed_gain()
        self._advance_d()
        self.accel_desired_d = shape_accel(accel, self.accel_desired_d, jerk, self.dt)

    def input_vel_accel_D(self, vel: float, accel: float, limit_output: bool = True) -> float:
        gain = self._overspeed_gain()
        amax, jerk = self.accel_max_d * gain, self.jerk_max_d * gain
        self._advance_d()
        self.accel_desired_d = shape_vel_accel(vel, accel, self.vel_desired_d, self.accel_desired_d, -amax,
                                               _clamp(amax, 0.0, 7.5), jerk, self.dt, limit_output)
        return update_vel_accel(vel, accel, self.dt, 0.0, 0.0)

    def input_pos_vel_accel_D(self, pos: float, vel: float, accel: float, limit_output: bool = True
                              ) -> tuple[float, float]:
        gain = self._overspeed_gain()
        amax, jerk = self.accel_max_d * gain, self.jerk_max_d * gain
        self._advance_d()
        self.accel_desired_d = shape_pos_vel_accel(pos, vel, accel, self.pos_desired_d, self.vel_desired_d,
                                                   self.accel_desired_d, -self.vel_max_up, self.vel_max_down,
                                                   -amax, _clamp(amax, 0.0, 7.5), jerk, self.dt, limit_output)
        return update_pos_vel_accel(pos, vel, accel, self.dt, 0.0, 0.0, 0.0)

    def input_pos_NE(self, pos: Vec2) -> None:
        """A horizontal position target alone (shaped within the horizontal limits)."""
        self._advance_ne()
        self.accel_desired_ne = shape_pos_vel_accel_xy(pos, ZERO2, ZERO2, self.pos_desired_ne, self.vel_desired_ne,
                                                       self.accel_desired_ne, self.vel_max_ne, self.accel_max_ne,
                                                       self.jerk_max_ne, self.dt, False)

    def D_set_pos_target_from_climb_rate(self, climb_rate: float) -> None:
        self.input_vel_accel_D(-climb_rate, 0.0)

    def input_pos_NED(self, pos: tuple[float, float, float]) -> None:
        """A position target: travel straight to it within the speed limits (AC_PosControl::input_pos_NED_m)."""
        gain = self._overspeed_gain()
        amax_d, jerk_d = self.accel_max_d * gain, self.jerk_max_d * gain
        self._advance_ne()
        self._advance_d()
        dx, dy = pos[0] - self.pos_desired_ne[0], pos[1] - self.pos_desired_ne[1]
        dz = pos[2] - self.pos_desired_d
        n = math.sqrt(dx * dx + dy * dy + dz * dz)
        vel_max_ne = vel_max_d = 0.0
        if n > 0:
            u = (dx / n, dy / n, dz / n)
            vmax = kinematic_limit(u, self.vel_max_ne, self.vel_max_up, self.vel_max_down)
            vel_max_ne = vmax * math.hypot(u[0], u[1])
            vel_max_d = abs(vmax * u[2])
        self.accel_desired_ne = shape_pos_vel_accel_xy((pos[0], pos[1]), ZERO2, ZERO2, self.pos_desired_ne,
                                                       self.vel_desired_ne, self.accel_desired_ne, vel_max_ne,
                                                       self.accel_max_ne, self.jerk_max_ne, self.dt, False)
        self.accel_desired_d = shape_pos_vel_accel(pos[2], 0.0, 0.0, self.pos_desired_d, self.vel_desired_d,
                                                   self.accel_desired_d, -vel_max_d, vel_max_d, -amax_d,
                                                   _clamp(amax_d, 0.0, 7.5), jerk_d, self.dt, False)

    # ---- the controllers
    def NE_update_controller(self) -> Vec2:
        if not self.ne_active:
            self.NE_init_controller()
        self._ne_ran = True
        vel_corr, self.pos_target_ne = self.p_pos_ne.update_all(self.pos_desired_ne,
                                                                (self.pos_est[0], self.pos_est[1]))
        self.pos_desired_ne = self.pos_target_ne
        self.vel_target_ne = (vel_corr[0] + self.vel_desired_ne[0], vel_corr[1] + self.vel_desired_ne[1])
        ax, ay = self.pid_vel_ne.update_all(self.vel_target_ne, (self.vel_est[0], self.vel_est[1]), self.dt,
                                            self.limit_ne)
        ax, ay = ax + self.accel_desired_ne[0], ay + self.accel_desired_ne[1]
        unlimited = (ax, ay)
        (ax, ay), limited = limit_accel_xy(self.vel_desired_ne, (ax, ay), self.accel_max_lean())
        self.limit_ne = unlimited if limited else ZERO2
        self.accel_target_ne = (ax, ay)
        return self.accel_target_ne

    def D_update_controller(self) -> float:
        if not self.d_active:
            self.D_init_controller()
        self._d_ran = True
        vel_corr, self.pos_target_d = self.p_pos_d.update_all(self.pos_desired_d, self.pos_est[2])
        self.pos_desired_d = self.pos_target_d
        self.vel_target_d = vel_corr + self.vel_desired_d
        self.accel_target_d = self.pid_vel_d.update_all(self.vel_target_d, self.vel_est[2], self.dt) \
            + self.accel_desired_d
        # the acceleration controller: throttle = hover - PID(target - estimate), both down-positive
        hover = self.params["MOT_THST_HOVER"]
        a = self.pid_accel_d
        a.imax = max(a.imax, hover)
        thrust_d = a.update_all(self.accel_target_d, self.accel_est[2], self.dt)
        self.throttle_in = _clamp(hover - thrust_d, 0.0, 1.0)
        self.limit_d = 0.0
        return self.accel_target_d

    @property
    def pos_desired(self) -> tuple[float, float, float]:
        return self.pos_desired_ne[0], self.pos_desired_ne[1], self.pos_desired_d

    @property
    def vel_desired(self) -> tuple[float, float, float]:
        return self.vel_desired_ne[0], self.vel_desired_ne[1], self.vel_desired_d
