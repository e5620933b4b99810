"""The ground vehicle: any landguide motion model (the same implementation the simulator and the bridge use),
moving on the ground plane from an offset to home. Its deck is a square of deck_size_m at ground level."""

from __future__ import annotations

import math

import numpy as np

import landguide as lg


class GroundVehicle:
    def __init__(self, motion: lg.TargetMotion, offset_ned: tuple[float, float], deck_size_m: float = 10.0) -> None:
        self.motion = motion
        self.state = lg.target_initial(motion, offset_ned[0], offset_ned[1])
        self.deck_size_m = deck_size_m
        self.t_s = 0.0

    @classmethod
    def sitl_ship(cls, speed_mps: float = 3.0, circle_diameter_m: float = 1000.0,
                  offset_ned: tuple[float, float] = (30.0, 0.0), deck_size_m: float = 10.0) -> "GroundVehicle":
        """ArduPilot SITL's ship: constant speed on a circle (SIM_SHIP_SPEED, SIM_SHIP_PSIZE)."""
        motion = lg.TargetMotion(kind=lg.MotionKind.ConstantTurn, speed_mps=speed_mps,
                                 turn_rate_rads=speed_mps / (circle_diameter_m / 2.0))
        return cls(motion, offset_ned, deck_size_m)

    def advance(self, t_s: float, dt_s: float) -> None:
        self.state = lg.advance_target(self.motion, self.state, t_s, dt_s)
        self.t_s = t_s + dt_s

    @property
    def rates(self) -> lg.TargetRates:
        return lg.target_rates(self.motion, self.t_s, self.state.speed_mps)

    @property
    def heading_rad(self) -> float:
        return self.state.heading_rad

    @property
    def turn_rate_rads(self) -> float:
        return self.rates.alpha_t_dot

    @property
    def pos_ned(self) -> np.ndarray:
        return np.array([self.state.north_m, self.state.east_m, 0.0])

    @property
    def vel_ned(self) -> np.ndarray:
        v, a = self.state.speed_mps, self.state.heading_rad
        return np.array([v * math.cos(a), v * math.sin(a), 0.0])

    @property
    def accel_ned(self) -> np.ndarray:
        r = self.rates
        v, a = self.state.speed_mps, self.state.heading_rad
        return np.array([r.v_t_dot * math.cos(a) - v * r.alpha_t_dot * math.sin(a),
                         r.v_t_dot * math.sin(a) + v * r.alpha_t_dot * math.cos(a), 0.0])

    def over_deck(self, pos_ned: np.ndarray) -> bool:
        """Whether a point is within the deck's footprint (the deck turns with the vehicle) and near its level."""
        d = pos_ned[:2] - self.pos_ned[:2]
        c, s = math.cos(self.heading_rad), math.sin(self.heading_rad)
        along, across = c * d[0] + s * d[1], -s * d[0] + c * d[1]
        half = self.deck_size_m / 2.0
        return abs(along) <= half and abs(across) <= half and pos_ned[2] > -0.5
