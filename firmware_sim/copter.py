"""The simulated multirotor: ArduCopter's modes, arming, takeoff, landing and GUIDED setpoints, over a point-mass
model whose velocity controller tracks its target with acceleration, jerk, tilt and climb-rate limits like
ArduCopter's position controller. Frame: NED from home, m and m/s; down is positive.

What it models and how (README of firmware_sim): velocity loop first order with tau = 1 / PSC_VEL_P (0.625 s) plus
feed-forward and an integrator (for wind), horizontal acceleration within min(WPNAV_ACCEL x 2, g tan(ANGLE_MAX)),
jerk within PSC_JERK_XY, climb within WPNAV_SPEED_UP, descent within WPNAV_SPEED_DN (LAND_SPEED below 10 m in LAND),
ground contact (a landed vehicle on the deck rides with it). Not modelled: attitude dynamics, motors, battery, RC.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

G = 9.80665

# Copter custom modes (ArduCopter's numbering).
STABILIZE, ALT_HOLD, GUIDED, LOITER, RTL, LAND, BRAKE = 0, 2, 4, 5, 6, 9, 17
MODES = {STABILIZE: "STABILIZE", ALT_HOLD: "ALT_HOLD", GUIDED: "GUIDED", LOITER: "LOITER", RTL: "RTL", LAND: "LAND",
         BRAKE: "BRAKE"}

# MAV_LANDED_STATE
LANDED_ON_GROUND, LANDED_IN_AIR, LANDED_TAKEOFF, LANDED_LANDING = 1, 2, 3, 4

# SET_POSITION_TARGET_LOCAL_NED type_mask bits (1 = ignore).
IGNORE_POS = 0b000000000111
IGNORE_VEL = 0b000000111000
IGNORE_ACC = 0b000111000000
FORCE_SET = 0b001000000000
IGNORE_YAW = 0b010000000000
IGNORE_YAW_RATE = 0b100000000000

DEFAULT_PARAMS: dict[str, float] = {
    "GUID_TIMEOUT": 3.0,       # s: a velocity/acceleration target is dropped to a stop after this
    "WPNAV_SPEED": 1000.0,     # cm/s: horizontal speed limit for position targets
    "WPNAV_SPEED_UP": 250.0,   # cm/s
    "WPNAV_SPEED_DN": 150.0,   # cm/s
    "WPNAV_ACCEL": 250.0,      # cm/s^2: horizontal acceleration of position targets (x2 for velocity control)
    "WPNAV_ACCEL_Z": 100.0,    # cm/s^2
    "PSC_VEL_P": 1.6,          # 1/s: velocity-loop gain (90 % of a step in about 1.4 s)
    "PSC_JERK_XY": 10.0,       # m/s^3
    "ANGLE_MAX": 3000.0,       # centidegrees: the tilt limit
    "LAND_SPEED": 50.0,        # cm/s: final descent in LAND
    "LAND_ALT_LOW": 1000.0,    # cm: below it LAND descends at LAND_SPEED
    "RTL_ALT": 1500.0,         # cm
    "WP_YAW_BEHAVIOR": 2.0,    # 2: face the direction of travel when the setpoint ignores yaw
    "DISARM_DELAY": 2.0,       # s: automatic disarm after landing
    "EK3_DRAG_MCOEF": 0.3,     # 1/s: EKF3's rotor momentum-drag coefficient, set as for this airframe (SIM_DRAG_MCOEF)
    "SIM_SPEEDUP": 1.0,
    "SIM_DRAG_MCOEF": 0.3,     # 1/s: the airframe's linear drag, 0.3 (wind - v); the velocity loop's I term holds it
    "SIM_WIND_SPD": 0.0,       # m/s
    "SIM_WIND_DIR": 0.0,       # deg, the direction the wind comes from
    "SIM_GPS_NOISE": 0.0,      # m, 1-sigma of the reported position's random walk
    "SIM_SHIP_ENABLE": 1.0,
    "SIM_SHIP_SPEED": 3.0,     # m/s (the default ground vehicle)
    "SIM_SHIP_PSIZE": 1000.0,  # m, diameter of its circle
    "SIM_SHIP_SYSID": 17.0,
    "SIM_SHIP_DSIZE": 10.0,    # m, deck size
}


@dataclass
class Target:
    """The GUIDED target in force (NED): what POSITION_TARGET_LOCAL_NED echoes."""

    frame: int = 1
    type_mask: int = IGNORE_VEL | IGNORE_ACC | IGNORE_YAW_RATE
    pos: np.ndarray = field(default_factory=lambda: np.zeros(3))
    vel: np.ndarray = field(default_factory=lambda: np.zeros(3))
    acc: np.ndarray = field(default_factory=lambda: np.zeros(3))
    yaw: float = 0.0
    yaw_rate: float = 0.0
    received_s: float = 0.0

    @property
    def uses_pos(self) -> bool:
        return (self.type_mask & IGNORE_POS) != IGNORE_POS

    @property
    def uses_vel(self) -> bool:
        return (self.type_mask & IGNORE_VEL) != IGNORE_VEL

    @property
    def uses_acc(self) -> bool:
        return (self.type_mask & IGNORE_ACC) != IGNORE_ACC


class Copter:
    """The vehicle's state and its controllers; step(dt) advances it."""

    def __init__(self, params: dict[str, float], rng: np.random.Generator) -> None:
        self.params = params
        self.rng = rng
        self.reset()

    def reset(self) -> None:
        self.t_s = 0.0
        self.pos = np.zeros(3)
        self.vel = np.zeros(3)
        self.acc = np.zeros(3)
        self.vel_integral = np.zeros(3)
        self.yaw = 0.0
        self.yaw_rate = 0.0
        self.armed = False
        self.mode = STABILIZE
        self.on_ground = True
        self.landed_state = LANDED_ON_GROUND
        self.target = Target()
        self.guided_braking = False
        self.track_down = 0.0
        self.takeoff_alt_m: float | None = None
        self.hold_pos = np.zeros(3)
        self.landed_since_s: float | None = None
        self.rtl_phase = ""
        self.deck_vel = np.zeros(3)
        self.events: list[str] = []  # STATUSTEXTs to send

    # ---- commands -------------------------------------------------------------------------------------------
    def set_mode(self, mode: int) -> bool:
        if mode not in MODES:
            return False
        if mode != self.mode:
            self.mode = mode
            self.hold_pos = self.pos.copy()
            self.target = Target(pos=self.pos.copy(), received_s=self.t_s)
            self.takeoff_alt_m = None
            self.guided_braking = False
            self.rtl_phase = "climb" if mode == RTL else ""
        return True

    def arm(self) -> None:
        self.armed = True
        self.hold_pos = self.pos.copy()
        self.target = Target(pos=self.pos.copy(), received_s=self.t_s)
        self.landed_since_s = None

    def disarm(self) -> None:
        self.armed = False
        self.takeoff_alt_m = None

    def takeoff(self, alt_m: float) -> None:
        self.takeoff_alt_m = alt_m
        self.target = Target(pos=np.array([self.pos[0], self.pos[1], -alt_m]), received_s=self.t_s)
        self.guided_braking = False
        self.landed_state = LANDED_TAKEOFF
        self.on_ground = False

    def set_target(self, target: Target) -> None:
        if not (target.uses_vel and self.target.uses_vel and not self.guided_braking):
            self.track_down = self.pos[2]  # a new velocity leg starts from where the vehicle is
        self.target = target
        self.takeoff_alt_m = None
        self.guided_braking = False

    # ---- control ---------------------------------------------------------------------------------------------
    def _limits(self) -> tuple[float, float, float, float]:
        p = self.params
        tilt_accel = G * math.tan(math.radians(p["ANGLE_MAX"] / 100.0))
        accel_xy = min(2.0 * p["WPNAV_ACCEL"] / 100.0, tilt_accel)
        return accel_xy, p["WPNAV_SPEED_UP"] / 100.0, p["WPNAV_SPEED_DN"] / 100.0, p["WPNAV_SPEED"] / 100.0

    def _position_velocity(self, pos_target: np.ndarray, speed_xy: float, speed_up: float, speed_dn: float,
                           accel_xy: float) -> np.ndarray:
        """A square-root controller toward a position (ArduCopter's shape): v = sqrt(2 a e) far away, kp e near."""
        err = pos_target - self.pos
        v = np.zeros(3)
        dist = math.hypot(err[0], err[1])
        if dist > 1e-9:
            kp = 1.0
            linear = accel_xy / kp ** 2
            speed = kp * dist if dist < linear else math.sqrt(2.0 * accel_xy * (dist - linear / 2))
            v[:2] = err[:2] / dist * min(speed, speed_xy)
        v[2] = float(np.clip(1.0 * err[2], -speed_up, speed_dn))
        return v

    def _desired(self, dt: float) -> tuple[np.ndarray, np.ndarray]:
        """(velocity target, acceleration feed-forward) for the mode in force."""
        accel_xy, up, dn, speed_xy = self._limits()
        zero = np.zeros(3)
        if not self.armed:
            return zero, zero
        if self.mode == LAND:
            v = self._position_velocity(np.array([self.hold_pos[0], self.hold_pos[1], self.pos[2]]), speed_xy, up,
                                        dn, accel_xy)
            low = -self.pos[2] < self.params["LAND_ALT_LOW"] / 100.0
            v[2] = self.params["LAND_SPEED"] / 100.0 if low else dn
            return v, zero
        if self.mode == RTL:
            rtl_alt = self.params["RTL_ALT"] / 100.0
            if self.rtl_phase == "climb":
                if -self.pos[2] >= rtl_alt - 0.2:
                    self.rtl_phase = "return"
                return self._position_velocity(np.array([self.pos[0], self.pos[1], min(self.pos[2], -rtl_alt)]),
                                               speed_xy, up, dn, accel_xy), zero
            if self.rtl_phase == "return":
                if math.hypot(self.pos[0], self.pos[1]) < 1.0:
                    self.rtl_phase = "land"
                    self.hold_pos = np.array([0.0, 0.0, self.pos[2]])
                return self._position_velocity(np.array([0.0, 0.0, min(self.pos[2], -rtl_alt)]), speed_xy, up, dn,
                                               accel_xy), zero
            v = self._position_velocity(np.array([0.0, 0.0, self.pos[2]]), speed_xy, up, dn, accel_xy)
            low = -self.pos[2] < self.params["LAND_ALT_LOW"] / 100.0
            v[2] = self.params["LAND_SPEED"] / 100.0 if low else dn
            return v, zero
        if self.mode == GUIDED:
            t = self.target
            if self.takeoff_alt_m is not None:
                return self._position_velocity(t.pos, speed_xy, up, dn, accel_xy), zero
            if self.guided_braking:
                # After GUID_TIMEOUT: brake to a hover and hold where the vehicle stops (the echoed target).
                v = self._brake_then_hold(accel_xy, speed_xy, up, dn)
                t.pos = self.hold_pos.copy()
                return v, zero
            stale = (self.t_s - t.received_s) > self.params["GUID_TIMEOUT"]
            if (t.uses_vel or t.uses_acc) and not t.uses_pos and stale:
                # GUID_TIMEOUT: the velocity/acceleration target is dropped (silently, as Copter).
                self.target = Target(pos=self.pos.copy(), received_s=self.t_s)
                self.hold_pos = self.pos.copy()
                self.guided_braking = True
                return self._brake_then_hold(accel_xy, speed_xy, up, dn), zero
            if t.uses_pos and (t.uses_vel or t.uses_acc) and stale:
                # Copter's pos-vel-accel controller after GUID_TIMEOUT: velocity and acceleration zeroed, the
                # position target held (mode_guided.cpp, posvelaccel_control_run).
                t.vel, t.acc = np.zeros(3), np.zeros(3)
            v = np.zeros(3)
            if t.uses_pos:
                v = self._position_velocity(t.pos, speed_xy, up, dn, accel_xy)
            if t.uses_vel and t.uses_pos:
                v = v + t.vel
            elif t.uses_vel:
                # As Copter's position controller, a velocity target moves a position target along with it: the
                # altitude is held (horizontally the velocity loop alone, so a step does not overshoot).
                self.track_down += t.vel[2] * dt
                v = t.vel.copy()
                v[2] += float(np.clip(1.0 * (self.track_down - self.pos[2]), -1.0, 1.0))
            a = t.acc.copy() if t.uses_acc else np.zeros(3)
            if t.uses_acc and not t.uses_vel and not t.uses_pos:
                v = self.vel.copy()  # acceleration only: no velocity error, the feed-forward acts alone
            # As Copter between updates, the target moves on along its own velocity and acceleration
            # (AC_PosControl::input_pos_vel_accel_xy/_z advance the guided targets they are given by reference).
            if t.uses_pos and t.uses_vel:
                t.pos = t.pos + t.vel * dt + 0.5 * a * dt * dt
            if t.uses_vel:
                t.vel = t.vel + a * dt
            return v, a
        # STABILIZE, ALT_HOLD, LOITER, BRAKE without a pilot: stop and hold where the mode began.
        return self._brake_then_hold(accel_xy, speed_xy, up, dn), zero

    def _brake_then_hold(self, accel_xy: float, speed_xy: float, up: float, dn: float) -> np.ndarray:
        if np.linalg.norm(self.vel[:2]) > 0.3:
            self.hold_pos = self.pos.copy()
            return np.zeros(3)
        return self._position_velocity(self.hold_pos, speed_xy, up, dn, accel_xy)

    def step(self, dt: float, wind_ned: np.ndarray, deck_vel_ned: np.ndarray | None, ground_d: float = 0.0) -> None:
        """Advances dt seconds. deck_vel_ned: the deck's velocity when the vehicle is over the deck, else None."""
        self.t_s += dt
        accel_xy, up, dn, _ = self._limits()
        v_des, a_ff = self._desired(dt)
        v_des[2] = float(np.clip(v_des[2], -up, dn))
        ground = deck_vel_ned if deck_vel_ned is not None else np.zeros(3)

        if not self.armed or (self.on_ground and v_des[2] >= 0.0 and self.takeoff_alt_m is None):
            # On the ground: motors idle or at rest; the vehicle moves with what it stands on.
            self.vel = ground.copy()
            self.acc = np.zeros(3)
            self.vel_integral = np.zeros(3)
            self.pos = self.pos + self.vel * dt
            self.pos[2] = ground_d
            self._landed_logic(dt)
            return

        # Velocity loop: P + I (the I term absorbs wind) + feed-forward, then tilt, acceleration and jerk limits.
        kp = self.params["PSC_VEL_P"]
        err = v_des - self.vel
        self.vel_integral = np.clip(self.vel_integral + err * dt * 0.5, -3.0, 3.0)
        a_cmd = a_ff + kp * err + self.vel_integral
        horizontal = math.hypot(a_cmd[0], a_cmd[1])
        if horizontal > accel_xy:
            a_cmd[:2] *= accel_xy / horizontal
        a_cmd[2] = float(np.clip(a_cmd[2], -5.0, 5.0))
        jerk = self.params["PSC_JERK_XY"]
        da = np.clip(a_cmd - self.acc, -jerk * dt, jerk * dt)
        da[2] = a_cmd[2] - self.acc[2]  # vertical thrust responds at once
        self.acc = self.acc + da
        drag = self.params["SIM_DRAG_MCOEF"] * (wind_ned - self.vel)  # the velocity loop's I term holds it off
        drag[2] = 0.0
        self.vel = self.vel + (self.acc + drag) * dt
        self.pos = self.pos + self.vel * dt
        # Yaw: face the direction of travel (WP_YAW_BEHAVIOR 2) unless the target gives yaw or a yaw rate.
        t = self.target
        speed_xy = math.hypot(self.vel[0], self.vel[1])
        if self.mode == GUIDED and not (t.type_mask & IGNORE_YAW):
            yaw_err = math.remainder(t.yaw - self.yaw, 2 * math.pi)
            self.yaw_rate = float(np.clip(2.0 * yaw_err, -math.radians(90), math.radians(90)))
        elif self.mode == GUIDED and not (t.type_mask & IGNORE_YAW_RATE):
            self.yaw_rate = t.yaw_rate
        elif speed_xy > 1.0 and self.params["WP_YAW_BEHAVIOR"] >= 1:
            yaw_err = math.remainder(math.atan2(self.vel[1], self.vel[0]) - self.yaw, 2 * math.pi)
            self.yaw_rate = float(np.clip(2.0 * yaw_err, -math.radians(90), math.radians(90)))
        else:
            self.yaw_rate = 0.0
        self.yaw = math.remainder(self.yaw + self.yaw_rate * dt, 2 * math.pi)

        if self.pos[2] >= ground_d and self.vel[2] >= 0.0:  # ground contact
            if not self.on_ground:
                self.events.append(f"SIM Hit ground at {self.vel[2]:.1f} m/s")
            self.pos[2] = ground_d
            self.vel = ground.copy()
            self.on_ground = True
        elif self.pos[2] < ground_d - 0.05:
            self.on_ground = False
        if self.takeoff_alt_m is not None and -self.pos[2] >= self.takeoff_alt_m - 0.1:
            self.hold_pos = np.array([self.pos[0], self.pos[1], -self.takeoff_alt_m])
            self.target = Target(pos=self.hold_pos.copy(), received_s=self.t_s)
            self.takeoff_alt_m = None
        self._landed_logic(dt)

    def _landed_logic(self, dt: float) -> None:
        if self.on_ground:
            self.landed_state = LANDED_ON_GROUND
            if self.armed and self.mode in (LAND, RTL):
                self.landed_since_s = self.t_s if self.landed_since_s is None else self.landed_since_s
                if self.t_s - self.landed_since_s >= self.params["DISARM_DELAY"]:
                    self.disarm()
                    self.events.append("Disarming motors")
            else:
                self.landed_since_s = None
        else:
            self.landed_since_s = None
            if self.takeoff_alt_m is not None:
                self.landed_state = LANDED_TAKEOFF
            elif self.mode == LAND or (self.mode == RTL and self.rtl_phase == "land"):
                self.landed_state = LANDED_LANDING
            else:
                self.landed_state = LANDED_IN_AIR
