"""Type-checked with `mypy --strict` by test_stubs.py: the public API as a typed user writes it."""

from __future__ import annotations

import math

import numpy as np

import landguide as lg


def first_command() -> float:
    config = lg.GuidanceConfig(scheme=lg.Scheme.TwoPhase, tuning=lg.Tuning.MultiStage, theta_des=math.pi / 4,
                               zeta_des=math.pi / 2, multistage=lg.MultiStageRule(r_xy_floor_m=3.0))
    guidance = lg.Guidance(config)
    state = lg.EngagementState(r_xy=20.0, r_z=-20.0, psi=0.0, v_p=5.0, alpha_p=math.pi, v_t=3.0)
    command: lg.Command = guidance.step(state)
    reused: lg.Command = guidance.step(state, lg.Command())
    if command.status != lg.Result.Ok or reused.status != lg.Result.Ok:
        raise RuntimeError(lg.result_message(command.status))
    setpoint = lg.integrate_rates(lg.VelocitySetpoint(v_p=5.0, alpha_p=math.pi), command.u, 1.0 / 60.0)
    velocity: np.ndarray = lg.velocity_ned(setpoint)
    return float(command.v_p_dot + velocity[0])


def batch_statuses(states: np.ndarray) -> np.ndarray:
    out = lg.evaluate_law_batch(states, lg.LawParams(gains=lg.Gains(k_a=0.2, k_b=0.6, k_c=0.4, k_1=0.3, k_2=0.2,
                                                                   k_3=0.1)))
    status: np.ndarray = out["status"]
    return status


def config_field(error: lg.ConfigError) -> str:
    return f"{error.field} ({error.code})"
