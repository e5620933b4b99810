"""The simulated multirotor: ArduCopter's modes, arming, take-off, landing and GUIDED setpoints, flown by a port of
ArduCopter's position controller (firmware_sim/poscontrol.py: AC_PosControl with AP_Math/control.cpp's jerk-limited
shaping) over a point-mass airframe that tilts to accelerate. Frame: NED from home, m and m/s; down is positive.

What it models and how (docs/firmware_sim.md), each 10 ms step:
- the flight mode gives AC_PosControl its targets as ArduCopter's modes do (mode_guided.cpp: take-off through
  _AutoTakeoff::run, position targets through input_pos_NED_m, position+velocity(+acceleration) through
  input_pos_vel_accel_NE_m/_D_m, velocity(+acceleration) through input_vel_accel_NE_m/_D_m, acceleration through
  input_accel_NE_m/_D_m; GUID_TIMEOUT zeroes the velocity and acceleration targets; LAND, RTL and the pilot modes
  without a pilot likewise), and the controllers (P on position, PID on velocity, lean-angle limit) give an
  acceleration target;
- the airframe: the tilt follows the horizontal acceleration target through AC_AttitudeControl's command model
  (attitude_command_model: ATC_INPUT_TC, ATC_ACCEL_R_MAX) and a short rate-loop lag (SIM_ATT_TC); the vertical
  acceleration target goes through AC_PosControl's acceleration PID (PSC_ACCZ_P/I) to a throttle, and the thrust
  follows it (SIM_THR_TC) on a thrust curve with SITL's hover throttle and expo; the drag of SITL's copter frame
  acts on the air-relative velocity: rotor momentum drag SIM_DRAG_MCOEF (wind - v) and body drag
  0.5 rho |v| v / SIM_DRAG_BCOEF; the wind is SITL's (Wind: SIM_WIND_SPD, _DIR, _DIR_Z, _TURB, _T, _TC);
- take-off as Copter's: motors spool up (MOT_SPOOL_TIME), the throttle slews up (TKOFF_SLEW_TIME) until the vehicle
  lifts, then the climb is shaped to the take-off altitude (WPNAV_SPEED_UP, WPNAV_ACCEL_Z, PSC_JERK_Z);
- ground contact (a landed vehicle on the deck rides with it).
Not modelled: motors, battery, RC, the EKF's filtering (the controllers see the true state).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from firmware_sim.poscontrol import G, ZERO2, PosControl, shape_pos_vel_accel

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

DT_S = 0.01  # the physics and control step (server.PHYSICS_DT_S)
ARMING_DELAY_S = 2.0  # ArduCopter's ARMING_DELAY_SEC: the motors start this long after arming

DEFAULT_PARAMS: dict[str, float] = {
    "GUID_TIMEOUT": 3.0,       # s: a velocity/acceleration target is dropped to a stop after this
    "GUID_OPTIONS": 0.0,       # bit 4: no horizontal position correction of velocity and acceleration targets;
                               # bit 5: no horizontal velocity correction either (mode_guided.cpp)
    "WPNAV_SPEED": 1000.0,     # cm/s: horizontal speed limit of position targets (4.8: WPNAV_SPD, m/s)
    "WPNAV_SPEED_UP": 250.0,   # cm/s
    "WPNAV_SPEED_DN": 150.0,   # cm/s
    "WPNAV_ACCEL": 250.0,      # cm/s^2: horizontal acceleration of the shaped trajectory (4.8: WPNAV_ACC 2.5 m/s^2)
    "WPNAV_ACCEL_Z": 100.0,    # cm/s^2: vertical acceleration of the shaped trajectory
    "PSC_POSXY_P": 1.0,        # 1/s: horizontal position P (4.8: PSC_NE_POS_P)
    "PSC_VELXY_P": 2.0,        # 1/s: horizontal velocity PID (4.8: PSC_NE_VEL_P/I/D/IMAX)
    "PSC_VELXY_I": 1.0,
    "PSC_VELXY_D": 0.25,
    "PSC_VELXY_IMAX": 1000.0,  # cm/s^2
    "PSC_POSZ_P": 1.0,         # 1/s: vertical position P (4.8: PSC_D_POS_P)
    "PSC_VELZ_P": 5.0,         # 1/s: vertical velocity P (4.8: PSC_D_VEL_P)
    "PSC_ACCZ_P": 0.5,         # the vertical acceleration loop, throttle per 10 m/s^2 (4.8: PSC_D_ACC_P 0.05)
    "PSC_ACCZ_I": 1.0,         # (4.8: PSC_D_ACC_I 0.1)
    "PSC_JERK_XY": 5.0,        # m/s^3: jerk of the horizontal shaping (4.8: PSC_JERK_NE)
    "PSC_JERK_Z": 5.0,         # m/s^3: jerk of the vertical shaping (4.8: PSC_JERK_D)
    "ANGLE_MAX": 3000.0,       # centidegrees: the lean-angle limit
    "ATC_INPUT_TC": 0.15,      # s: the attitude command model's time constant
    "ATC_ACCEL_R_MAX": 110000.0,  # centidegrees/s^2: the attitude command model's angular acceleration limit
    "MOT_SPOOL_TIME": 0.5,     # s: motors from idle to flight at take-off
    "TKOFF_SLEW_TIME": 2.0,    # s: throttle slew from 0 to 1 on the ground at take-off
    "MOT_THST_HOVER": 0.39,    # the hover throttle (SITL's copter)
    "LAND_SPEED": 50.0,        # cm/s: final descent in LAND
    "LAND_ALT_LOW": 1000.0,    # cm: below it LAND descends at LAND_SPEED
    "RTL_ALT": 1500.0,         # cm
    "WP_YAW_BEHAVIOR": 2.0,    # 2: face the direction of travel when the setpoint ignores yaw
    "DISARM_DELAY": 2.0,       # s: automatic disarm after landing
    "EK3_DRAG_MCOEF": 0.0,     # 1/s: EKF3's drag coefficients, 0 (unset) as in a stock ArduCopter and SITL
    "EK3_DRAG_BCOEF_X": 0.0,   # kg/m^2 (SITL suggests 0.209 and 17.2 for its airframe at start-up)
    "EK3_DRAG_BCOEF_Y": 0.0,
    "SIM_SPEEDUP": 1.0,
    "SIM_DRAG_MCOEF": 0.25,    # 1/s: the rotors' momentum drag, 0.25 (wind - v): SITL's copter's at hover thrust
    "SIM_DRAG_BCOEF": 17.2,    # kg/m^2: the body drag's ballistic coefficient, 0.5 rho v^2 / B (SITL's copter's)
    "SIM_ATT_TC": 0.02,        # s: the tilt's lag behind the attitude target (rate loop, motors)
    "SIM_THR_TC": 0.05,        # s: the motors' thrust lag behind the throttle
    "SIM_WIND_SPD": 0.0,       # m/s: the mean wind (SITL's SIM_*: SITL.cpp, SIMState.cpp update_simulated_wind)
    "SIM_WIND_DIR": 180.0,     # deg, the direction the wind comes FROM (SITL's default 180)
    "SIM_WIND_DIR_Z": 0.0,     # deg, its elevation (90: a pure updraft)
    "SIM_WIND_TURB": 0.0,      # m/s: the turbulence's standard deviation (SIM_Aircraft.cpp update_wind)
    "SIM_WIND_TC": 5.0,        # s: a changed SIM_WIND_SPD/DIR/DIR_Z slews in with this time constant
    "SIM_WIND_T": 0.0,         # the profile with height: 0 square law below SIM_WIND_T_ALT, 1 none, 2 linear
    "SIM_WIND_T_ALT": 60.0,    # m: full strength at and above this height
    "SIM_WIND_T_COEF": 0.01,   # linear profile: + (height - SIM_WIND_T_ALT) x this, m/s
    "SIM_RATE_HZ": 1200.0,     # Hz: SITL's physics rate, at which the turbulence's filter runs
    "SIM_GPS_NOISE": 0.0,      # m, 1-sigma of the reported position's random walk
    "SIM_SHIP_ENABLE": 1.0,
    "SIM_SHIP_SPEED": 3.0,     # m/s (the default ground vehicle)
    "SIM_SHIP_PSIZE": 1000.0,  # m, diameter of its circle
    "SIM_SHIP_SYSID": 17.0,
    "SIM_SHIP_DSIZE": 10.0,    # m, deck size
}

# thrust slope at the hover throttle with SITL's MOT_THST_EXPO 0.65: d(thrust)/d(throttle) / thrust(hover), per g
_EXPO = 0.65


def _v3(a: np.ndarray) -> tuple[float, float, float]:
    return float(a[0]), float(a[1]), float(a[2])


def _lift_accel(throttle: float, hover: float) -> float:
    """Upward acceleration (m/s^2, above gravity) at a throttle, for a thrust curve (1-e) t + e t^2 scaled so that
    the hover throttle holds 1 g."""
    def thrust(t: float) -> float:
        return (1 - _EXPO) * t + _EXPO * t * t
    return G * (thrust(throttle) / thrust(hover) - 1.0)


class Wind:
    """SITL's wind, as the C++ AutopilotModel has it (its twin, draw for draw): the mean wind SIM_WIND_SPD from
    SIM_WIND_DIR / SIM_WIND_DIR_Z on SIM_WIND_T's profile with height (SIMState.cpp update_simulated_wind; a changed
    parameter slews in with SIM_WIND_TC as there), and SIM_WIND_TURB's turbulence (SIM_Aircraft.cpp update_wind):
    once a SITL physics step (SIM_RATE_HZ) a new azimuth and an IIR y = 0.98 y + 0.02 x 10 SIM_WIND_TURB N(0, 1) on
    the horizontal and the vertical speed. The draws: SplitMix64 and SITL's polar Box-Muller (Aircraft::rand_normal),
    seeded with the simulator's seed (SITL's own rand() stream is unseeded and shared with its sensors)."""

    IIR = 0.98
    MASK = (1 << 64) - 1

    def __init__(self, params: dict[str, float], seed: int = 0) -> None:
        self.params = params
        self.state = seed & self.MASK
        self.cached: float | None = None
        self.turb_h = self.turb_v = 0.0
        self.active = (params["SIM_WIND_SPD"], params["SIM_WIND_DIR"], params["SIM_WIND_DIR_Z"])

    def uniform(self) -> float:
        self.state = (self.state + 0x9E3779B97F4A7C15) & self.MASK
        z = self.state
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & self.MASK
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & self.MASK
        z ^= z >> 31
        return float(z >> 11) * (1.0 / 9007199254740992.0)

    def normal(self) -> float:
        if self.cached is not None:
            n, self.cached = self.cached, None
            return n
        while True:
            x = 2.0 * self.uniform() - 1.0
            y = 2.0 * self.uniform() - 1.0
            r = x * x + y * y
            if not (r == 0.0 or r > 1.0):
                break
        d = math.sqrt(-2.0 * math.log(r) / r)
        self.cached = y * d
        return x * d

    def slew(self, dt: float) -> None:
        """SIMState::update_simulated_wind's low-pass of the parameters towards their set values."""
        p = self.params
        alpha = dt / (dt + max(p["SIM_WIND_TC"], 0.1) / (2 * math.pi))  # calc_lowpass_alpha_dt(dt, 1 / tc)
        spd, direction, dir_z = self.active
        spd += (p["SIM_WIND_SPD"] - spd) * alpha
        direction += math.remainder(p["SIM_WIND_DIR"] - direction, 360.0) * alpha
        dir_z += (p["SIM_WIND_DIR_Z"] - dir_z) * alpha
        self.active = (spd, math.remainder(direction, 360.0), dir_z)

    def mean(self, height_m: float) -> tuple[float, float, float]:
        """The mean wind at a height above home, where it blows to, NED m/s."""
        p = self.params
        spd, direction, dir_z = self.active
        h = max(height_m, 0.0)
        kind, alt = int(p["SIM_WIND_T"]), p["SIM_WIND_T_ALT"]
        if kind == 0:
            if h < alt:
                spd *= math.sqrt(h / alt)
        elif kind == 2:
            spd += (h - alt) * p["SIM_WIND_T_COEF"]
        spd = max(spd, 0.0)
        d, z = math.radians(direction), math.radians(dir_z)
        return (-spd * (math.cos(d) * math.cos(z)), -spd * (math.sin(d) * math.cos(z)), -spd * math.sin(z))

    def drag(self, vel: np.ndarray, height_m: float, dt: float, turbulent: bool = True) -> np.ndarray:
        """The drag over a step of dt: on the mean wind, or averaged over the turbulence's physics steps."""
        p = self.params
        mean = self.mean(height_m)
        turb = 10.0 * p["SIM_WIND_TURB"]
        if not (turb > 0.0 and turbulent):
            return _drag(p, vel, mean)
        n = max(1, round(dt * p["SIM_RATE_HZ"]))
        total = np.zeros(3)
        for _ in range(n):
            azimuth = 2.0 * math.pi * self.uniform()
            self.turb_h = self.turb_h * self.IIR + turb * self.normal() * (1.0 - self.IIR)
            self.turb_v = self.turb_v * self.IIR + turb * self.normal() * (1.0 - self.IIR)
            total = total + _drag(p, vel, (mean[0] - math.cos(azimuth) * self.turb_h,
                                           mean[1] - math.sin(azimuth) * self.turb_h, mean[2] - self.turb_v))
        return total / n


def _drag(params: dict[str, float], vel: np.ndarray, wind: tuple[float, float, float]) -> np.ndarray:
    """The drag, as SITL's multicopter frame has it, on the air-relative velocity: rotor momentum drag
    SIM_DRAG_MCOEF (1/s) times it, and a body drag 0.5 rho v^2 / SIM_DRAG_BCOEF (the ballistic coefficient, kg/m^2;
    0: none), horizontally on the airspeed's magnitude, vertically per axis (SIM_Frame.cpp drag_bf.z)."""
    air = (wind[0] - float(vel[0]), wind[1] - float(vel[1]), wind[2] - float(vel[2]))
    m = params["SIM_DRAG_MCOEF"]
    d = [m * air[0], m * air[1], m * air[2]]
    bcoef = params["SIM_DRAG_BCOEF"]
    if bcoef > 0:
        k = 0.5 * 1.225 / bcoef
        h = math.hypot(air[0], air[1])
        d = [d[0] + k * h * air[0], d[1] + k * h * air[1], d[2] + k * abs(air[2]) * air[2]]
    return np.array(d)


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

    def __init__(self, params: dict[str, float], rng: np.random.Generator, seed: int = 0) -> None:
        self.params = params
        self.rng = rng
        self.wind = Wind(params, seed)
        self.reset()

    def reset(self) -> None:
        self.t_s = 0.0
        self.pos = np.zeros(3)
        self.vel = np.zeros(3)
        self.acc = np.zeros(3)          # the thrust's acceleration (tilt horizontally, thrust - g vertically)
        self.drag = np.zeros(3)         # the drag's, over the last step (in the air)
        self.att = [0.0, 0.0]           # actual tilt, rad, about the N and E axes (tan(att) g = acceleration)
        self.att_target = [0.0, 0.0]    # the attitude controller's target tilt, its rate and acceleration
        self.att_rate = [0.0, 0.0]
        self.att_accel = [0.0, 0.0]
        self.yaw = 0.0
        self.yaw_rate = 0.0
        self.armed = False
        self.mode = STABILIZE
        self.on_ground = True
        self.landed_state = LANDED_ON_GROUND
        self.target = Target()
        self.submode = "velaccel"       # GUIDED: takeoff, pos, posvelaccel, velaccel, accel
        self.takeoff_alt_m: float | None = None   # the take-off altitude while a take-off is in progress
        self.takeoff_phase = ""         # spool, ground, climb
        self.takeoff_phase_s = 0.0
        self.throttle = 0.0
        self.armed_s = 0.0
        self.landed_since_s: float | None = None
        self.rtl_phase = ""
        self.psc = PosControl(self.params, DT_S)
        self.events: list[str] = []  # STATUSTEXTs to send

    # ---- commands -------------------------------------------------------------------------------------------
    def set_mode(self, mode: int) -> bool:
        if mode not in MODES:
            return False
        if mode != self.mode:
            self.mode = mode
            self.target = Target(pos=self.pos.copy(), received_s=self.t_s)
            self.takeoff_alt_m = None
            self.rtl_phase = "climb" if mode == RTL else ""
            self._start_controllers()
            self.submode = "velaccel"   # ModeGuided::init: velaccel with zero targets (hold)
        return True

    def arm(self) -> None:
        self.armed = True
        self.armed_s = self.t_s
        self.target = Target(pos=self.pos.copy(), received_s=self.t_s)
        self.submode = "velaccel"
        self.landed_since_s = None

    def disarm(self) -> None:
        self.armed = False
        self.takeoff_alt_m = None

    def takeoff(self, alt_m: float) -> None:
        """NAV_TAKEOFF in GUIDED (ModeGuided::do_user_takeoff_start_m, then _AutoTakeoff::run each loop)."""
        self.takeoff_alt_m = alt_m
        self.target = Target(pos=np.array([self.pos[0], self.pos[1], -alt_m]), received_s=self.t_s)
        self.submode = "takeoff"
        self.takeoff_phase = "spool"
        self.takeoff_phase_s = self.t_s
        self.throttle = 0.0
        self.landed_state = LANDED_TAKEOFF
        self._start_controllers()

    def set_target(self, target: Target) -> None:
        """A SET_POSITION_TARGET_LOCAL_NED in GUIDED (GCS_MAVLINK_Copter::handle_message_set_position_target_...):
        position+velocity(+acceleration), velocity(+acceleration), acceleration or position; a new kind of target
        restarts the controllers from the vehicle's state (ModeGuided::pva_control_start)."""
        if target.uses_pos and target.uses_vel:
            submode = "posvelaccel"
        elif target.uses_vel:
            submode = "velaccel"
        elif target.uses_acc:
            submode = "accel"
        else:
            submode = "pos"
        if submode != self.submode:
            self._start_controllers()
        self.submode = submode
        self.target = target
        self.takeoff_alt_m = None

    def reported_target(self) -> tuple[int, np.ndarray, np.ndarray, np.ndarray] | None:
        """POSITION_TARGET_LOCAL_NED's type_mask, position, velocity and acceleration, as ArduCopter reports its
        target (GCS_MAVLINK_Copter::send_position_target_local_ned): only in GUIDED; a type_mask per sub-mode, not
        the one sent; zero for what the sub-mode does not use, and a take-off's position zero (measured on SITL)."""
        if self.mode != GUIDED:
            return None
        t, zero = self.target, np.zeros(3)
        if self.submode == "posvelaccel":
            return IGNORE_YAW | IGNORE_YAW_RATE, t.pos.copy(), t.vel.copy(), t.acc.copy()
        if self.submode == "velaccel":
            return IGNORE_POS | IGNORE_YAW | IGNORE_YAW_RATE, zero, t.vel.copy(), t.acc.copy()
        if self.submode == "accel":
            return IGNORE_POS | IGNORE_VEL | IGNORE_YAW | IGNORE_YAW_RATE, zero, zero, t.acc.copy()
        only_pos = IGNORE_VEL | IGNORE_ACC | IGNORE_YAW | IGNORE_YAW_RATE
        return only_pos, (zero if self.submode == "takeoff" else t.pos.copy()), zero, zero

    # ---- control ---------------------------------------------------------------------------------------------
    def _start_controllers(self) -> None:
        """ModeGuided::pva_control_start: limits from WPNAV_*, both controllers from the current state."""
        p, psc = self.params, self.psc
        speed, accel = p["WPNAV_SPEED"] / 100.0, p["WPNAV_ACCEL"] / 100.0
        dn, up, accel_z = p["WPNAV_SPEED_DN"] / 100.0, p["WPNAV_SPEED_UP"] / 100.0, p["WPNAV_ACCEL_Z"] / 100.0
        psc.NE_set_max_speed_accel(speed, accel)
        psc.NE_set_correction_speed_accel(speed, accel)
        psc.D_set_max_speed_accel(dn, up, accel_z)
        psc.D_set_correction_speed_accel(dn, up, accel_z)
        psc.update_estimates(_v3(self.pos), _v3(self.vel), self._acc_est())
        psc.D_init_controller()
        psc.NE_init_controller()

    def _hold(self) -> None:
        """Zero velocity and acceleration targets: brake with the shaping's limits and hold where that stops."""
        self.psc.input_vel_accel_NE(ZERO2, ZERO2, False)
        self.psc.input_vel_accel_D(0.0, 0.0, False)

    def _land_descent(self, over: tuple[float, float] | None = None) -> None:
        """Mode LAND's controllers: hold horizontally (or go to `over`), descend at WPNAV_SPEED_DN above
        LAND_ALT_LOW, LAND_SPEED below."""
        p = self.params
        if over is None:
            self.psc.input_vel_accel_NE(ZERO2, ZERO2, False)
        else:
            self.psc.input_pos_NE(over)
        low = -self.pos[2] < p["LAND_ALT_LOW"] / 100.0
        speed = p["LAND_SPEED"] / 100.0 if low else p["WPNAV_SPEED_DN"] / 100.0
        self.psc.D_set_pos_target_from_climb_rate(-speed)

    def _guided(self) -> None:
        t, psc = self.target, self.psc
        timed_out = (self.t_s - t.received_s) > max(self.params["GUID_TIMEOUT"], 0.1)
        if self.submode == "takeoff":
            self._takeoff_climb()
            return
        if self.submode == "pos":
            psc.input_pos_NED((float(t.pos[0]), float(t.pos[1]), float(t.pos[2])))
            return
        if self.submode == "accel":
            if timed_out:
                t.vel, t.acc = np.zeros(3), np.zeros(3)
                self._hold()
            else:
                psc.input_accel_NE((float(t.acc[0]), float(t.acc[1])))
                self._guid_options_stabilisation()
                psc.input_accel_D(float(t.acc[2]))
            return
        if timed_out and (t.vel.any() or t.acc.any()):
            # GUID_TIMEOUT: velocity and acceleration targets zeroed, silently (posvelaccel/velaccel_control_run)
            t.vel, t.acc = np.zeros(3), np.zeros(3)
        if self.submode == "posvelaccel":
            # The targets are taken by reference and move on along their own velocity and acceleration.
            (px, py), (vx, vy) = psc.input_pos_vel_accel_NE((float(t.pos[0]), float(t.pos[1])),
                                                            (float(t.vel[0]), float(t.vel[1])),
                                                            (float(t.acc[0]), float(t.acc[1])), False)
            pz, vz = psc.input_pos_vel_accel_D(float(t.pos[2]), float(t.vel[2]), float(t.acc[2]), False)
            t.pos = np.array([px, py, pz])
            t.vel = np.array([vx, vy, vz])
            return
        # velaccel
        if self._guid_option(5):  # DoNotStabilizeVelocityXY: the velocity sent is replaced by the desired one
            t.vel[:2] = psc.vel_desired_ne
        vx, vy = psc.input_vel_accel_NE((float(t.vel[0]), float(t.vel[1])), (float(t.acc[0]), float(t.acc[1])),
                                        False)
        self._guid_options_stabilisation()
        vz = psc.input_vel_accel_D(float(t.vel[2]), float(t.acc[2]), False)
        t.vel = np.array([vx, vy, vz])

    def _guid_option(self, bit: int) -> bool:
        """Whether GUID_OPTIONS has this bit set (4: DoNotStabilizePositionXY, 5: DoNotStabilizeVelocityXY)."""
        return bool(int(self.params["GUID_OPTIONS"]) & (1 << bit))

    def _guid_options_stabilisation(self) -> None:
        """velaccel_control_run / accel_control_run after the input: GUID_OPTIONS bit 5 stops the horizontal
        position and velocity corrections, bit 4 the position correction alone."""
        if self._guid_option(5):
            self.psc.NE_stop_vel_stabilisation()
        elif self._guid_option(4):
            self.psc.NE_stop_pos_stabilisation()

    def _takeoff_climb(self) -> None:
        """_AutoTakeoff::run once airborne: hold horizontally, shape the climb to the take-off altitude."""
        psc = self.psc
        alt = -self.target.pos[2]
        psc.input_vel_accel_NE(ZERO2, ZERO2)
        psc.input_pos_vel_accel_D(-alt, 0.0, 0.0)
        if self.takeoff_alt_m is not None:
            up = psc.vel_max_up
            stop = 0.5 * (0.1 * up) ** 2 / psc.accel_max_d
            if -psc.pos_desired_d >= alt - stop and -psc.vel_desired_d < 0.1 * up:
                self.takeoff_alt_m = None    # complete; the controller goes on holding the altitude

    def _rtl(self) -> None:
        psc = self.psc
        rtl_alt = self.params["RTL_ALT"] / 100.0
        if self.rtl_phase == "climb":
            if -self.pos[2] >= rtl_alt - 0.2:
                self.rtl_phase = "return"
            psc.input_pos_NED((psc.pos_desired_ne[0], psc.pos_desired_ne[1], min(float(self.pos[2]), -rtl_alt)))
        elif self.rtl_phase == "return":
            if math.hypot(self.pos[0], self.pos[1]) < 1.0 and math.hypot(self.vel[0], self.vel[1]) < 0.5:
                self.rtl_phase = "land"
            psc.input_pos_NED((0.0, 0.0, psc.pos_desired_d if self.rtl_phase == "land" else -rtl_alt))
        else:
            self._land_descent(over=(0.0, 0.0))

    def _run_mode(self) -> tuple[tuple[float, float], float]:
        """The flight mode's targets, then the controllers: the acceleration target (NE, D)."""
        if self.mode == GUIDED:
            self._guided()
        elif self.mode == LAND:
            self._land_descent()
        elif self.mode == RTL:
            self._rtl()
        else:
            # STABILIZE, ALT_HOLD, LOITER, BRAKE without a pilot: stop and hold.
            self._hold()
        ne = self.psc.NE_update_controller()
        d = self.psc.D_update_controller()
        return ne, d

    # ---- the airframe ---------------------------------------------------------------------------------------
    def _tilt(self, accel_ne: tuple[float, float], dt: float) -> None:
        """The attitude follows the acceleration target: AC_AttitudeControl::attitude_command_model (shaped by
        ATC_INPUT_TC and ATC_ACCEL_R_MAX) to the attitude target, then the rate loop's lag SIM_ATT_TC."""
        p = self.params
        tc = max(p["ATC_INPUT_TC"], dt)
        accel_max = math.radians(p["ATC_ACCEL_R_MAX"] / 100.0)
        alpha = dt / (max(p["SIM_ATT_TC"], 0.0) + dt)
        for i in range(2):
            desired = math.atan2(accel_ne[i], G)
            self.att_accel[i] = shape_pos_vel_accel(desired - self.att_target[i], 0.0, 0.0, 0.0, self.att_rate[i],
                                                    self.att_accel[i], 0.0, 0.0, -accel_max, accel_max,
                                                    accel_max / tc, dt, True)
            self.att_rate[i] += self.att_accel[i] * dt
            self.att_target[i] += self.att_rate[i] * dt
            self.att[i] += (self.att_target[i] - self.att[i]) * alpha

    def _level(self) -> None:
        self.att = [0.0, 0.0]
        self.att_target = [0.0, 0.0]
        self.att_rate = [0.0, 0.0]
        self.att_accel = [0.0, 0.0]

    def _on_ground_step(self, dt: float, ground: np.ndarray, ground_d: float, thrust_up: float = 0.0) -> None:
        """Motors idle or at rest, or spooling for a take-off: the vehicle moves with what it stands on and the
        controllers start from there (make_safe_ground_handling)."""
        self.vel = ground.copy()
        self.acc = np.array([0.0, 0.0, -thrust_up])
        self.drag = np.zeros(3)
        self._level()
        self.psc.throttle_in = self.throttle
        self.pos = self.pos + self.vel * dt
        self.pos[2] = ground_d
        self.psc.update_estimates(_v3(self.pos), _v3(self.vel), (0.0, 0.0, -thrust_up))
        self.psc.NE_relax_velocity_controller()
        self.psc.D_init_controller()

    def _takeoff_ground(self, dt: float, ground: np.ndarray, ground_d: float) -> None:
        """NAV_TAKEOFF until the vehicle is flying: the motors start ARMING_DELAY_S after arming and spool up over
        MOT_SPOOL_TIME, then _AutoTakeoff::run raises the throttle at 1/TKOFF_SLEW_TIME until the vehicle climbs at
        a tenth of WPNAV_SPEED_UP (or the throttle reaches 0.9); above the hover throttle it already rises."""
        p = self.params
        if self.takeoff_phase == "spool":
            start = max(self.takeoff_phase_s, self.armed_s + ARMING_DELAY_S)
            if self.t_s - start >= p["MOT_SPOOL_TIME"]:
                self.takeoff_phase = "ground"
            self._on_ground_step(dt, ground, ground_d)
            self._landed_logic(dt)
            return
        self.throttle = min(self.throttle + dt / max(p["TKOFF_SLEW_TIME"], dt), 1.0)
        lift = _lift_accel(self.throttle, p["MOT_THST_HOVER"])
        climb = self.vel[2] - lift * dt
        if climb >= 0.0:  # not yet above the hover throttle
            self._on_ground_step(dt, ground, ground_d, max(lift, 0.0))
            self._landed_logic(dt)
            return
        self.on_ground = False
        self.vel = np.array([ground[0], ground[1], climb])
        self.pos = self.pos + self.vel * dt
        self.acc = np.array([0.0, 0.0, -lift])
        self.psc.throttle_in = self.throttle
        self.psc.update_estimates(_v3(self.pos), _v3(self.vel), self._acc_est())
        self.psc.NE_relax_velocity_controller()
        self.psc.D_init_controller()
        if -self.vel[2] >= 0.1 * self.psc.vel_max_up or self.throttle >= 0.9:
            self.takeoff_phase = "climb"   # land_complete cleared: the position controller takes over
        self._landed_logic(dt)

    def step(self, dt: float, deck_vel_ned: np.ndarray | None, ground_d: float = 0.0) -> None:
        """Advances dt seconds. deck_vel_ned: the deck's velocity when the vehicle is over the deck, else None."""
        self.t_s += dt
        self.wind.slew(dt)
        self.psc.start_loop()
        ground = deck_vel_ned if deck_vel_ned is not None else np.zeros(3)
        taking_off = self.armed and self.mode == GUIDED and self.submode == "takeoff" and self.takeoff_alt_m is not None

        if taking_off and self.takeoff_phase in ("spool", "ground"):
            self._takeoff_ground(dt, ground, ground_d)
            return
        if not self.armed or (self.on_ground and not taking_off):
            self.throttle = 0.0
            self._on_ground_step(dt, ground, ground_d)
            self._landed_logic(dt)
            return

        self.psc.update_estimates(_v3(self.pos), _v3(self.vel), self._acc_est())
        (an, ae), _ = self._run_mode()
        self._tilt((an, ae), dt)
        # the throttle (the acceleration controller's) through the motors' lag to thrust; tilt and angle boost
        # cancel, so the vertical acceleration is the thrust's above gravity
        self.throttle += (self.psc.throttle_in - self.throttle) * dt / (max(self.params["SIM_THR_TC"], 0.0) + dt)
        az = -_lift_accel(self.throttle, self.params["MOT_THST_HOVER"])
        self.acc = np.array([G * math.tan(self.att[0]), G * math.tan(self.att[1]), az])
        drag = self.drag = self.wind.drag(self.vel, -float(self.pos[2]), dt, turbulent=not self.on_ground)
        self.vel = self.vel + (self.acc + drag) * dt
        self.pos = self.pos + self.vel * dt
        self._yaw(dt)

        if self.pos[2] >= ground_d and self.vel[2] >= 0.0:  # ground contact
            if not self.on_ground:
                self.events.append(f"SIM Hit ground at {self.vel[2]:.1f} m/s")
            self.pos[2] = ground_d
            self.vel = ground.copy()
            self.on_ground = True
            self.acc = np.zeros(3)
            self.drag = np.zeros(3)
        elif self.pos[2] < ground_d - 0.05:
            self.on_ground = False
        self._landed_logic(dt)

    def _acc_est(self) -> tuple[float, float, float]:
        """The acceleration estimate the controllers see: horizontally the lean angles' (lean_angles_to_accel),
        vertically the IMU's, the thrust's and the drag's (the vertical acceleration PID's measurement)."""
        return float(self.acc[0]), float(self.acc[1]), float(self.acc[2] + self.drag[2])

    def _yaw(self, dt: float) -> None:
        """Face the direction of travel (WP_YAW_BEHAVIOR 2) unless the target gives yaw or a yaw rate."""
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

    def _landed_logic(self, dt: float) -> None:
        if self.on_ground:
            self.landed_state = LANDED_TAKEOFF if self.takeoff_alt_m is not None and self.armed else LANDED_ON_GROUND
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
