"""Independent numpy reference of the landing guidance law (the project's parity oracle).

Written directly from the paper "Terminal-Angle-Constrained Guidance based on Sliding Mode
Control for UAV Soft Landing on Ground Vehicles" (Modali, Ghosh, Sujit) and the project's
reading notes (``NOTES.md``). It shares no code with the C++ core.

Conventions (NOTES, "Conventions that the paper leaves open"):

* x North, y East, z Up; ``alpha`` (heading) and ``psi`` (LOS azimuth) are bearings from North
  toward East; ``gamma > 0`` is climbing.
* ``r_z`` is the target's height minus the UAV's (negative when the UAV is above), so that
  ``theta = atan2(-r_z, r_xy)`` is positive for a UAV above its target.
* Angle differences inside the sliding variables are wrapped to (-pi, pi].
* ``(S)^{n/m}`` with n, m odd is the real odd root ``sign(S) |S|^{n/m}``.

Every function is vectorized: the state fields, gains and angles may be scalars or numpy arrays of
any broadcastable shape; vectors come back with a trailing axis of 3, matrices with trailing 3x3.
All arithmetic is float64. The law is written once, against an array namespace ``xp``: numpy for arrays, and
for a single state (every input a number) the same functions from ``math`` on Python floats, which is ten times
faster than numpy on scalars and gives the same results to the last digit or two. No parameter has a default
value: the constants live in the core's configuration and the caller always passes them.
"""

from __future__ import annotations

import math
from typing import Mapping

import numpy as np

__all__ = [
    "FIELDS",
    "GAIN_FIELDS",
    "SURFACES",
    "GUARD_SPEED",
    "GUARD_FLIGHT_PATH",
    "CLAMP_V_P_DOT",
    "CLAMP_ALPHA_P_DOT",
    "CLAMP_GAMMA_DOT",
    "TURN_AROUND",
    "LIMIT_FIELDS",
    "wrap_angle",
    "odd_power",
    "kinematics",
    "sliding_variables",
    "matrices",
    "solve",
    "algorithm1",
    "law",
    "select_gains",
    "ReferenceGuidance",
]

#: Engagement state fields (Section II-B, Eqs. Rxydot-input_vector).
FIELDS = (
    "r_xy",
    "r_z",
    "psi",
    "v_p",
    "alpha_p",
    "gamma",
    "v_t",
    "alpha_t",
    "v_t_dot",
    "alpha_t_dot",
    "alpha_t_ddot",
)

#: Tuning parameters of Eqs. Sdefn (k_a, k_b, k_c) and Sdotdefn (k_1, k_2, k_3).
GAIN_FIELDS = ("k_a", "k_b", "k_c", "k_1", "k_2", "k_3")

#: Sliding surfaces: Eq. Sdefn (one-phase), Eq. Sdefn2i (phase 1), Eq. Sdefn2ii (phase 2).
SURFACES = ("one_phase", "phase1", "phase2")

#: Keys of the ``limits`` mapping of Algorithm 1: N1, N2, N3, M1, M2.
LIMIT_FIELDS = ("v_p_dot_max", "alpha_p_dot_max", "gamma_dot_max", "v_p_min", "cos_gamma_min", "turn_around")

# Algorithm 1 flag bits.
GUARD_SPEED = 1  #: V_p < M1 and V_p_dot' < 0 -> V_p_dot' = 0
GUARD_FLIGHT_PATH = 2  #: cos(gamma) < M2 and gamma_dot' * gamma > 0 -> gamma_dot' = 0
CLAMP_V_P_DOT = 4  #: |V_p_dot'| > N1, clamped
CLAMP_ALPHA_P_DOT = 8  #: |alpha_p_dot'| > N2, clamped
CLAMP_GAMMA_DOT = 16  #: |gamma_dot'| > N3, clamped
TURN_AROUND = 128  #: V_p <= M1, slowing, heading away from the LOS -> alpha_p_dot = +-N2 toward it (landguide)

_TWO_PI = 2.0 * np.pi


# ---------------------------------------------------------------------------------------------
# Helpers: one law for scalars and arrays
# ---------------------------------------------------------------------------------------------
#
# The law is written once against an array namespace ``xp`` (cos, sin, where, ...). On arrays it is numpy. On a
# single state it is _ScalarMath, the same functions on Python floats from ``math``: a numpy ufunc on a scalar costs
# about 1 us of dispatch, and the law makes about a hundred of them. Only the 3x3 solve stays numpy's (LAPACK).


def _scalar_sign(x):
    return 1.0 if x > 0.0 else (-1.0 if x < 0.0 else x)  # sign(0) = 0, sign(nan) = nan, as np.sign


def _scalar_maximum(a, b):
    return a if (a >= b or a != a) else b  # nan propagates, as np.maximum


def _scalar_clip(x, lo, hi):
    return lo if x < lo else (hi if x > hi else x)  # nan propagates, as np.clip


class _ScalarMath:
    """The numpy functions the law uses, for Python floats."""

    cos = staticmethod(math.cos)
    sin = staticmethod(math.sin)
    tan = staticmethod(math.tan)
    arctan2 = staticmethod(math.atan2)
    hypot = staticmethod(math.hypot)
    abs = staticmethod(abs)
    sign = staticmethod(_scalar_sign)
    maximum = staticmethod(_scalar_maximum)
    clip = staticmethod(_scalar_clip)

    @staticmethod
    def where(cond, a, b):
        return a if cond else b


def _f64(x):
    """float64: a numpy scalar for a scalar (numpy's arithmetic on one is far cheaper than on a 0-d array), else
    an array."""
    a = np.asarray(x, dtype=np.float64)
    return a[()] if a.ndim == 0 else a


def _to(xp, x):
    """x as the namespace's number: a Python float for _ScalarMath, a float64 array (or numpy scalar) for numpy."""
    return float(x) if xp is _ScalarMath else _f64(x)


_PYTHON_NUMBERS = frozenset((float, int, bool))
_SCALAR_TYPES = _PYTHON_NUMBERS | {np.float64, np.float32, np.int64, np.int32, np.bool_}


def _namespace(*groups):
    """_ScalarMath when every value in the given mappings and sequences is a number (not an array, not even 0-d),
    else numpy."""
    types = set()
    for group in groups:
        types.update(map(type, group.values() if isinstance(group, Mapping) else group))
    return _ScalarMath if types <= _SCALAR_TYPES else np


def _state(state: Mapping, needed, xp) -> dict:
    """The state fields in the namespace's numbers; with numpy, broadcast against each other.

    All FIELDS present in ``state`` take part; the fields in ``needed`` must be present. Keys that are not FIELDS
    are ignored.
    """
    missing = [f for f in needed if f not in state]
    if missing:
        raise KeyError(f"state is missing field(s) {missing}")
    names = [f for f in FIELDS if f in state]
    if xp is _ScalarMath:
        return {f: float(state[f]) for f in names}
    values = [_f64(state[f]) for f in names]
    if all(np.ndim(v) == 0 for v in values):
        return dict(zip(names, values))
    return dict(zip(names, np.broadcast_arrays(*values)))


def _gains(gains: Mapping, needed, xp) -> dict:
    missing = [g for g in needed if g not in gains]
    if missing:
        raise KeyError(f"gains are missing field(s) {missing}")
    return {g: _to(xp, gains[g]) for g in needed}


def _check_surface(surface: str) -> None:
    if surface not in SURFACES:
        raise ValueError(f"surface must be one of {SURFACES}, got {surface!r}")


def _vector(parts):
    """[..., 3] from three same-batch parts (numbers or arrays)."""
    if all(np.ndim(p) == 0 for p in parts):
        return np.array(parts, dtype=np.float64)
    return np.stack(np.broadcast_arrays(*parts), axis=-1)


def _matrix(rows):
    """[..., 3, 3] from three rows of three parts."""
    parts = [p for row in rows for p in row]
    if all(np.ndim(p) == 0 for p in parts):
        return np.array(rows, dtype=np.float64)
    return np.stack(np.broadcast_arrays(*parts), axis=-1).reshape(np.broadcast_shapes(*map(np.shape, parts)) + (3, 3))


# ---------------------------------------------------------------------------------------------
# Elementary functions
# ---------------------------------------------------------------------------------------------


def _wrap(xp, x):
    y = np.pi - (np.pi - x) % _TWO_PI  # % is np.mod on arrays and the same floored modulo on floats
    # The modulo may round up to exactly 2*pi for arguments just below a multiple of 2*pi, which would give -pi:
    # fold that back onto +pi.
    return xp.where(y <= -np.pi, y + _TWO_PI, y)


def wrap_angle(x):
    """Wrap an angle to (-pi, pi] (Section II-A: "the (-pi, pi] rad convention of angles").

    +pi stays +pi and -pi maps to +pi.
    """
    xp = _namespace((x,))
    return _f64(_wrap(xp, _to(xp, x)))


def _odd_power(xp, s, n, m):
    return xp.sign(s) * xp.abs(s) ** (n / m)


def odd_power(s, n, m):
    """Real odd root ``(S)^{n/m} = sign(S) |S|^{n/m}`` of Eq. Sdotdefn (n, m odd, 0 < n < m)."""
    xp = _namespace((s, n, m))
    return _f64(_odd_power(xp, _to(xp, s), _to(xp, n), _to(xp, m)))


def _trig(xp, st) -> tuple:
    """cos and sin of gamma, of alpha_p - psi (the UAV's heading from the LOS) and of alpha_t - psi (the vehicle's)."""
    gamma, ap, at = st["gamma"], st["alpha_p"] - st["psi"], st["alpha_t"] - st["psi"]
    return xp.cos(gamma), xp.sin(gamma), xp.cos(ap), xp.sin(ap), xp.cos(at), xp.sin(at)


def _kinematics(xp, st, trig) -> dict:
    cg, sg, cp, sp, ct, stt = trig
    r_xy, r_z, v_p, v_t = st["r_xy"], st["r_z"], st["v_p"], st["v_t"]
    return {
        "r_xy_dot": v_t * ct - v_p * cg * cp,  # Eq. (Rxydot): V_t cos(alpha_t - psi) - V_p cos(gamma) cos(alpha_p - psi)
        "r_z_dot": -v_p * sg,  # Eq. (Rzdot): -V_p sin(gamma)
        # Eq. (psidot): (V_t sin(alpha_t - psi) - V_p cos(gamma) sin(alpha_p - psi)) / R_xy
        "psi_dot": (v_t * stt - v_p * cg * sp) / r_xy,
        "theta": xp.arctan2(-r_z, r_xy),  # theta = atan(-R_z / R_xy)
        "r": xp.hypot(r_xy, r_z),  # R = sqrt(R_xy^2 + R_z^2)
    }


def _batch_shape(xp, *groups):
    if xp is _ScalarMath:
        return ()
    return np.broadcast_shapes(*(np.shape(v) for group in groups for v in group))


def _shaped(x, shape):
    """x broadcast to shape, as a new array, or a numpy scalar when shape is ()."""
    return np.float64(x) if shape == () else np.broadcast_to(x, shape).copy()


def kinematics(state: Mapping) -> dict:
    """Engagement kinematics.

    Returns a dict with

    * ``r_xy_dot`` -- Eq. (Rxydot): V_t cos(alpha_t - psi) - V_p cos(gamma) cos(alpha_p - psi)
    * ``r_z_dot``  -- Eq. (Rzdot):  -V_p sin(gamma)
    * ``psi_dot``  -- Eq. (psidot): (V_t sin(alpha_t - psi) - V_p cos(gamma) sin(alpha_p - psi)) / R_xy
    * ``theta``    -- Section II-B: theta = atan(-R_z / R_xy), computed as atan2(-r_z, r_xy)
    * ``r``        -- Section II-B: R = sqrt(R_xy^2 + R_z^2)
    """
    needed = ("r_xy", "r_z", "psi", "v_p", "alpha_p", "gamma", "v_t", "alpha_t")
    xp = _namespace([state[f] for f in FIELDS if f in state])
    st = _state(state, needed, xp)
    shape = _batch_shape(xp, st.values())
    return {k: _shaped(v, shape) for k, v in _kinematics(xp, st, _trig(xp, st)).items()}


# ---------------------------------------------------------------------------------------------
# Sliding variables and the matrix form A U = B
# ---------------------------------------------------------------------------------------------


def _sliding_parts(xp, st, kin, g, surface, tan_td, zeta_des, xi):
    """S1, S2, S3 (Eqs. Sdefn, Sdefn2i, Sdefn2ii)."""
    # S1 = R_xy_dot + k_a R_xy
    s1 = kin["r_xy_dot"] + g["k_a"] * st["r_xy"]
    # S2 = R_z_dot + tan(theta_des) R_xy_dot + k_b (R_z + tan(theta_des) R_xy)
    s2 = kin["r_z_dot"] + tan_td * kin["r_xy_dot"] + g["k_b"] * (st["r_z"] + tan_td * st["r_xy"])
    if surface == "phase1":
        # Eq. (Sdefn2i): S3 = psi_dot + k_c (psi - xi), angle error wrapped
        s3 = kin["psi_dot"] + g["k_c"] * _wrap(xp, st["psi"] - xi)
    else:
        # Eq. (Sdefn) / Eq. (Sdefn2ii): S3 = (psi_dot - alpha_t_dot) + k_c (psi - (alpha_t + zeta_des)),
        # angle error wrapped
        s3 = (kin["psi_dot"] - st["alpha_t_dot"]) + g["k_c"] * _wrap(xp, st["psi"] - st["alpha_t"] - zeta_des)
    return s1, s2, s3


def sliding_variables(state: Mapping, gains: Mapping, surface: str, theta_des, zeta_des, xi):
    """Sliding variables S = (S1, S2, S3), shape [..., 3].

    ``one_phase`` and ``phase2``: Eq. (Sdefn) = Eq. (Sdefn2ii); ``phase1``: Eq. (Sdefn2i).
    Only k_a, k_b, k_c are used.
    """
    _check_surface(surface)
    needed = ["r_xy", "r_z", "psi", "v_p", "alpha_p", "gamma", "v_t", "alpha_t"]
    if surface != "phase1":
        needed.append("alpha_t_dot")
    names = ("k_a", "k_b", "k_c")
    xp = _namespace([state[f] for f in FIELDS if f in state], [gains[k] for k in names if k in gains],
                    (theta_des, zeta_des, xi))
    st = _state(state, needed, xp)
    g = _gains(gains, names, xp)
    tan_td = xp.tan(_to(xp, theta_des))
    kin = _kinematics(xp, st, _trig(xp, st))
    return _vector(_sliding_parts(xp, st, kin, g, surface, tan_td, _to(xp, zeta_des), _to(xp, xi)))


def _assemble(xp, st, g, surface, theta_des, zeta_des, xi, n, m):
    """Common work of matrices() and law(): kinematics, S, A, B (in the namespace's numbers)."""
    trig = _trig(xp, st)
    kin = _kinematics(xp, st, trig)
    tan_td = xp.tan(theta_des)
    s1, s2, s3 = _sliding_parts(xp, st, kin, g, surface, tan_td, zeta_des, xi)

    r_xy, v_p, v_t = st["r_xy"], st["v_p"], st["v_t"]
    v_t_dot, alpha_t_dot, alpha_t_ddot = st["v_t_dot"], st["alpha_t_dot"], st["alpha_t_ddot"]
    r_xy_dot, psi_dot = kin["r_xy_dot"], kin["psi_dot"]

    # cos, sin of gamma; of alpha_p - psi (pursuer heading relative to LOS); of alpha_t - psi (target heading)
    cg, sg, cp, sp, ct, stt = trig

    # Eq. (matrixformAp)
    ap1 = (-cp * cg, v_p * sp * cg, v_p * cp * sg)
    ap2 = (-sg, 0.0 * sg, -v_p * cg)
    ap3 = (-sp * cg, -v_p * cp * cg, v_p * sp * sg)
    # Eq. (matrixformA): A = L A_p, L unit lower-triangular with tan(theta_des) at (2, 1): row 2 of A is row 2 of
    # A_p plus tan(theta_des) times row 1
    a = (ap1, (ap2[0] + tan_td * ap1[0], ap2[1] + tan_td * ap1[1], ap2[2] + tan_td * ap1[2]), ap3)

    # Eq. (Sdotdefn): S_dot = -diag(k_1, k_2, k_3) (S)^{n/m}
    q1, q2, q3 = _odd_power(xp, s1, n, m), _odd_power(xp, s2, n, m), _odd_power(xp, s3, n, m)

    # Eq. (matrixformB), row 1: the part of R_xy_ddot that does not contain U, moved to the right
    common = v_p * sp * cg * psi_dot - v_t_dot * ct + v_t * stt * (alpha_t_dot - psi_dot)
    b1 = -g["k_1"] * q1 + common - g["k_a"] * r_xy_dot
    # Eq. (matrixformB), row 2
    b2 = tan_td * (common - g["k_b"] * r_xy_dot) - g["k_2"] * q2 + g["k_b"] * v_p * sg
    # Eq. (matrixformB), row 3: the S3 equation multiplied through by R_xy.
    # Terms from differentiating R_xy psi_dot (Eq. psidot); the alpha_t_dot here is the target's
    # real motion and stays in every surface.
    b3_kin = (
        r_xy_dot * psi_dot
        - v_p * cp * cg * psi_dot
        - v_t * ct * (alpha_t_dot - psi_dot)
        - v_t_dot * stt
    )
    if surface == "phase1":
        # Eq. (Sdefn2i): S3 = psi_dot + k_c (psi - xi), so S3_dot = psi_ddot + k_c psi_dot; the
        # alpha_t_dot inside k_c R_xy (psi_dot - alpha_t_dot) and the alpha_t_ddot R_xy term drop
        # out (NOTES, "What holds").
        b3 = -r_xy * g["k_3"] * q3 - g["k_c"] * r_xy * psi_dot + b3_kin
    else:
        # Eq. (Sdefn) / (Sdefn2ii)
        b3 = (
            -r_xy * g["k_3"] * q3
            - g["k_c"] * r_xy * (psi_dot - alpha_t_dot)
            + alpha_t_ddot * r_xy
            + b3_kin
        )
    return (s1, s2, s3), a, (b1, b2, b3), kin


def _require(mapping: Mapping, keys, what: str) -> None:
    missing = [k for k in keys if k not in mapping]
    if missing:
        raise KeyError(f"{what} missing field(s) {missing}")


def _law_inputs(state, gains, surface, theta_des, zeta_des, xi, n, m, limits=None):
    """The namespace and the law's inputs in its numbers: state, gains, limits (N1, N2, N3, M1, M2 and
    turn_around; empty without ``limits``) and (theta_des, zeta_des, xi, n, m). Python numbers are read in place."""
    _check_surface(surface)
    numbers = (theta_des, zeta_des, xi, n, m)
    limit_values = map(limits.__getitem__, LIMIT_FIELDS) if limits is not None else ()
    try:
        types = set(map(type, (*map(state.__getitem__, FIELDS), *map(gains.__getitem__, GAIN_FIELDS), *numbers,
                               *limit_values)))
    except KeyError:
        _require(state, FIELDS, "state is")
        _require(gains, GAIN_FIELDS, "gains are")
        _require(limits or {}, LIMIT_FIELDS if limits is not None else (), "limits are")
        raise
    if types <= _PYTHON_NUMBERS:
        return _ScalarMath, state, gains, limits if limits is not None else {}, numbers
    if types <= _SCALAR_TYPES:  # numpy scalars: Python floats
        lim = {} if limits is None else {k: float(limits[k]) for k in LIMIT_FIELDS}
        return (_ScalarMath, {k: float(state[k]) for k in FIELDS}, {k: float(gains[k]) for k in GAIN_FIELDS}, lim,
                tuple(map(float, numbers)))
    lim = {} if limits is None else {k: (bool(limits[k]) if k == "turn_around" else _f64(limits[k]))
                                     for k in LIMIT_FIELDS}
    return np, _state(state, FIELDS, np), _gains(gains, GAIN_FIELDS, np), lim, tuple(map(_f64, numbers))


def _as_arrays(xp, s, a, b, kin):
    """S [..., 3], A [..., 3, 3], B [..., 3] and the kinematics brought to one common batch shape, as numpy."""
    if xp is _ScalarMath:  # one array cut into S, B and A (one numpy call, not three); the kinematics stay floats
        v = np.array((*s, *b, *a[0], *a[1], *a[2]), dtype=np.float64)
        return v[0:3], v[6:15].reshape(3, 3), v[3:6], kin
    shape = _batch_shape(xp, s, b, [x for row in a for x in row], kin.values())
    s = np.broadcast_to(_vector(s), shape + (3,)).copy()
    a = np.broadcast_to(_matrix(a), shape + (3, 3)).copy()
    b = np.broadcast_to(_vector(b), shape + (3,)).copy()
    return s, a, b, {k: _shaped(v, shape) for k, v in kin.items()}


def matrices(state: Mapping, gains: Mapping, surface: str, theta_des, zeta_des, xi, n, m):
    """A [..., 3, 3] and B [..., 3] of ``A U = B`` (Eqs. matrixformA, matrixformAp, matrixformB).

    Row 3 is the S3 equation multiplied through by R_xy (NOTES). For ``phase1`` the S3 of
    Eq. (Sdefn2i) is used, which removes the target-heading terms from B3 (NOTES).
    """
    xp, st, g, _, args = _law_inputs(state, gains, surface, theta_des, zeta_des, xi, n, m)
    _, a, b, _ = _as_arrays(xp, *_assemble(xp, st, g, surface, *args))
    return a, b


def solve(A, B):
    """U = A^{-1} B (Eq. input), batched; U = (V_p_dot, alpha_p_dot, gamma_dot) (Eq. input_vector)."""
    A = _f64(A)
    B = _f64(B)
    return np.linalg.solve(A, B[..., None])[..., 0]


# ---------------------------------------------------------------------------------------------
# Algorithm 1
# ---------------------------------------------------------------------------------------------


def _algorithm1(xp, u, v_p, gamma, lim, heading_err):
    """Algorithm 1 on the three components u = (V_p_dot', alpha_p_dot', gamma_dot'); returns (u, flags)."""
    n1, n2, n3, m1, m2 = lim["v_p_dot_max"], lim["alpha_p_dot_max"], lim["gamma_dot_max"], lim["v_p_min"], \
        lim["cos_gamma_min"]
    u0, u1, u2 = u

    # turn-around: V_p <= M1, V_p_dot' < 0, heading away from the LOS -> alpha_p_dot = +-N2 toward the LOS
    turn = bool(lim["turn_around"]) & (v_p <= m1) & (u0 < 0.0) & (xp.cos(heading_err) < 0.0)
    toward = xp.where(_wrap(xp, -heading_err) >= 0.0, n2, -n2)
    u1 = xp.where(turn, toward, u1)
    flags = xp.where(turn, TURN_AROUND, 0)

    # if V_p < M1 and V_p_dot' < 0: V_p_dot' = 0
    guard_speed = (v_p < m1) & (u0 < 0.0)
    u0 = xp.where(guard_speed, 0.0, u0)
    flags = flags | xp.where(guard_speed, GUARD_SPEED, 0)

    # if cos(gamma) < M2 and gamma_dot' gamma > 0: gamma_dot' = 0
    guard_fp = (xp.cos(gamma) < m2) & (u2 * gamma > 0.0)
    u2 = xp.where(guard_fp, 0.0, u2)
    flags = flags | xp.where(guard_fp, GUARD_FLIGHT_PATH, 0)

    # symmetric clamps u_i in [-N_i, N_i]; flagged when |u_i| > N_i strictly
    flags = (flags | xp.where(xp.abs(u0) > n1, CLAMP_V_P_DOT, 0) | xp.where(xp.abs(u1) > n2, CLAMP_ALPHA_P_DOT, 0)
             | xp.where(xp.abs(u2) > n3, CLAMP_GAMMA_DOT, 0))
    return (xp.clip(u0, -n1, n1), xp.clip(u1, -n2, n2), xp.clip(u2, -n3, n3)), flags


def _limits(limits: Mapping, xp) -> dict:
    missing = [k for k in LIMIT_FIELDS if k not in limits]
    if missing:
        raise KeyError(f"limits are missing key(s) {missing}")
    out = {k: _to(xp, limits[k]) for k in LIMIT_FIELDS[:5]}
    out["turn_around"] = bool(limits["turn_around"])
    return out


def algorithm1(u_raw, v_p, gamma, limits: Mapping, alpha_p_minus_psi):
    """Algorithm 1 (Landing Guidance Command Summary), vectorized, with landguide's turn-around.

    ``limits`` has keys v_p_dot_max (N1), alpha_p_dot_max (N2), gamma_dot_max (N3),
    v_p_min (M1), cos_gamma_min (M2) and turn_around (bool). Returns ``(u, flags)``; ``flags`` is an
    integer array, the bitwise OR of GUARD_SPEED, GUARD_FLIGHT_PATH, CLAMP_V_P_DOT, CLAMP_ALPHA_P_DOT,
    CLAMP_GAMMA_DOT and TURN_AROUND.

    Turn-around (landguide's, not the paper's): when V_p <= M1 and V_p_dot' < 0 while the UAV heads away
    from the LOS (cos(alpha_p - psi) < 0), the law is asking to reverse the velocity through zero speed, which the
    polar command (V_p >= 0) cannot; alpha_p_dot is then set to +-N2 toward the LOS (+N2 when exactly
    opposite), instead of leaving the UAV stalled at M1 flying away.

    The printed ``max([N_i, x])`` is read as the symmetric clamp to [-N_i, N_i], and the printed
    ``alpha_p`` in the second clamp as alpha_p_dot' (NOTES, "What does not hold as printed").
    """
    lim = _limits(limits, np)
    u_raw = _f64(u_raw)
    if u_raw.shape[-1:] != (3,):
        raise ValueError("u_raw must have a trailing axis of length 3")
    v_p, gamma, heading_err = _f64(v_p), _f64(gamma), _f64(alpha_p_minus_psi)
    shape = np.broadcast_shapes(u_raw.shape[:-1], v_p.shape, gamma.shape, heading_err.shape,
                                *(np.shape(lim[k]) for k in LIMIT_FIELDS[:5]))
    u_raw = np.broadcast_to(u_raw, shape + (3,))
    u, flags = _algorithm1(np, (u_raw[..., 0], u_raw[..., 1], u_raw[..., 2]), v_p, gamma, lim, heading_err)
    return np.broadcast_to(_vector(u), shape + (3,)).copy(), np.broadcast_to(np.asarray(flags, np.int64), shape).copy()


def law(state: Mapping, gains: Mapping, surface: str, theta_des, zeta_des, xi, n, m, limits: Mapping) -> dict:
    """The guidance law: S (Eq. Sdefn / Sdefn2i / Sdefn2ii), A U = B (Eqs. matrixformA-B),
    U = A^{-1} B (Eq. input), then Algorithm 1.

    Returns a dict with keys ``u_raw``, ``u``, ``flags``, ``sliding``, ``A``, ``B`` (numpy arrays; ``flags`` an
    integer array, or np.int64 for one state) and the keys of :func:`kinematics` (arrays, or floats for one state).
    """
    xp, st, g, lim, args = _law_inputs(state, gains, surface, theta_des, zeta_des, xi, n, m, limits)
    s, a, b, kin = _as_arrays(xp, *_assemble(xp, st, g, surface, *args))
    u_raw = solve(a, b) if xp is np else np.linalg.solve(a, b)  # Eq. (input)
    if xp is _ScalarMath:
        u_parts, flags = _algorithm1(xp, u_raw.tolist(), st["v_p"], st["gamma"], lim, st["alpha_p"] - st["psi"])
        u, flags = np.array(u_parts), np.int64(flags)
    else:
        u, flags = algorithm1(u_raw, st["v_p"], st["gamma"], limits, st["alpha_p"] - st["psi"])
    out = {"u_raw": u_raw, "u": u, "flags": flags, "sliding": s, "A": a, "B": b}
    out.update(kin)
    return out


# ---------------------------------------------------------------------------------------------
# Section III-D: selection of the tuning parameters
# ---------------------------------------------------------------------------------------------


def select_gains(state: Mapping, surface: str, theta_des, zeta_des, xi, n, m, c, kb_over_ka, kc_over_ka,
                 k1_margin, k_min, r_xy_floor) -> dict:
    """Gains from the selection criteria of Section III-D at a stage's start state.

    * k_a = c / max(R_xy0, r_xy_floor), k_b = kb_over_ka k_a, k_c = kc_over_ka k_a
      (Table 1: k_a = 1.5 / R_xy0, k_b = 3 k_a, k_c = 2 k_a; the floor is the project's re-tuning floor)
    * t_R1 = R_xy0 / (|R_xy_dot0| + k_a R_xy0)                                      (Eq. tR1)
    * k_1 = margin m/(m-n) |S10|^((m-n)/m) / t_R1       (sufficient condition on k_1, t_reach1 <= t_R1)
    * k_2/k_1 = (|S20|/|S10|)^((m-n)/m), k_3/k_1 = (|S30|/|S10|)^((m-n)/m)  (equal convergence times),
      computed as k_i = margin m/(m-n) |S_i0|^((m-n)/m) / t_R1 (no division by S10)
    * k_i = max(k_i, k_min) for i = 1, 2, 3
    """
    _check_surface(surface)
    xp = _namespace([state[f] for f in FIELDS if f in state],
                    (theta_des, zeta_des, xi, n, m, c, kb_over_ka, kc_over_ka, k1_margin, k_min, r_xy_floor))
    needed = ["r_xy", "r_z", "psi", "v_p", "alpha_p", "gamma", "v_t", "alpha_t"]
    if surface != "phase1":
        needed.append("alpha_t_dot")
    st = _state(state, needed, xp)
    n, m, c, k1_margin, k_min, r_xy_floor = (_to(xp, v) for v in (n, m, c, k1_margin, k_min, r_xy_floor))
    r_xy0 = st["r_xy"]
    k_a = c / xp.maximum(r_xy0, r_xy_floor)
    k_b = _to(xp, kb_over_ka) * k_a
    k_c = _to(xp, kc_over_ka) * k_a
    kin = _kinematics(xp, st, _trig(xp, st))
    s0 = _sliding_parts(xp, st, kin, {"k_a": k_a, "k_b": k_b, "k_c": k_c}, surface, xp.tan(_to(xp, theta_des)),
                        _to(xp, zeta_des), _to(xp, xi))
    t_r1 = r_xy0 / (xp.abs(kin["r_xy_dot"]) + k_a * r_xy0)  # Eq. (tR1)
    expo = (m - n) / m
    factor = k1_margin * m / (m - n) / t_r1
    ks = [xp.maximum(factor * xp.abs(s0_i) ** expo, k_min) for s0_i in s0]
    if xp is _ScalarMath:
        return {name: np.float64(v) for name, v in zip(GAIN_FIELDS, (k_a, k_b, k_c, *ks))}
    out = np.broadcast_arrays(k_a, k_b, k_c, *ks)
    return {name: arr.copy() for name, arr in zip(GAIN_FIELDS, out)}


# ---------------------------------------------------------------------------------------------
# Stateful guidance: phases (Section V) and multi-stage re-tuning (Section VI)
# ---------------------------------------------------------------------------------------------


def _floats(d: Mapping) -> dict:
    return {k: float(v) for k, v in d.items()}


class ReferenceGuidance:
    """Reference mirror of the core's guidance state machine.

    Phase (Section V-B): without ``two_phase`` always phase 0 (Eq. Sdefn). With ``two_phase``,
    phase 1 (Eq. Sdefn2i) while R_xy > r_switch, phase 2 (Eq. Sdefn2ii) from the first step with
    R_xy <= r_switch on; phase 2 is final.

    Gains: without ``multistage``, ``gains`` in phases 0 and 1 and ``gains_phase2`` in phase 2.
    With ``multistage`` (Section VI with the project's re-tuning floor), a new stage (gains from
    :func:`select_gains` at the current state) starts on the first step, when the phase switched,
    when R_xy >= r0 + stage_regrow_m, or, in a stage that is not final (r0 >= r_xy_floor), when
    R_xy <= stage_shrink_ratio r0 or R_xy < r_xy_floor. A stage started below r_xy_floor uses
    final_kb_over_ka / final_kc_over_ka.
    """

    def __init__(self, *, two_phase: bool, multistage: bool, theta_des, zeta_des, xi, r_switch, n, m, limits,
                 gains=None, gains_phase2=None,
                 c=None, kb_over_ka=None, kc_over_ka=None, k1_margin=None, k_min=None,
                 stage_shrink_ratio=None, stage_regrow_m=None, r_xy_floor=None,
                 final_kb_over_ka=None, final_kc_over_ka=None):
        self.two_phase = bool(two_phase)
        self.multistage = bool(multistage)
        self.theta_des = float(theta_des)
        self.zeta_des = float(zeta_des)
        self.xi = float(xi)
        self.r_switch = float(r_switch)
        self.n = n
        self.m = m
        self.limits = dict(limits)
        if self.multistage:
            params = dict(c=c, kb_over_ka=kb_over_ka, kc_over_ka=kc_over_ka, k1_margin=k1_margin, k_min=k_min,
                          stage_shrink_ratio=stage_shrink_ratio, stage_regrow_m=stage_regrow_m,
                          r_xy_floor=r_xy_floor, final_kb_over_ka=final_kb_over_ka,
                          final_kc_over_ka=final_kc_over_ka)
            missing = [k for k, v in params.items() if v is None]
            if missing:
                raise ValueError(f"multistage guidance needs {missing}")
            self.tuning = {k: float(v) for k, v in params.items()}
            self.gains = None
            self.gains_phase2 = None
        else:
            if gains is None:
                raise ValueError("guidance without multistage needs gains")
            if self.two_phase and gains_phase2 is None:
                raise ValueError("two-phase guidance without multistage needs gains_phase2")
            self.gains = _floats({k: gains[k] for k in GAIN_FIELDS})
            self.gains_phase2 = None if gains_phase2 is None else _floats({k: gains_phase2[k] for k in GAIN_FIELDS})
            self.tuning = None
        self.reset()

    def reset(self):
        """Start a new engagement."""
        self.phase = None
        self.stage = 0
        self.stage_r0 = None
        self.stage_gains = None
        self._first = True

    def _surface(self) -> str:
        return {0: "one_phase", 1: "phase1", 2: "phase2"}[self.phase]

    def step(self, state: Mapping) -> dict:
        st = {k: float(state[k]) for k in FIELDS}
        r_xy = st["r_xy"]
        first = self._first

        # 1. Phase (Section V-B, Eqs. Sdefn2i / Sdefn2ii)
        phase_switched = False
        if not self.two_phase:
            self.phase = 0
        elif first:
            self.phase = 1 if r_xy > self.r_switch else 2
        elif self.phase == 1 and r_xy <= self.r_switch:
            self.phase = 2
            phase_switched = True
        surface = self._surface()

        # 2./3. Gains
        stage_switched = False
        if not self.multistage:
            self.stage = 1
            gains = self.gains if self.phase in (0, 1) else self.gains_phase2
        else:
            t = self.tuning
            new_stage = first or phase_switched or r_xy >= self.stage_r0 + t["stage_regrow_m"]
            if not new_stage:
                final = self.stage_r0 < t["r_xy_floor"]
                if not final and (r_xy <= t["stage_shrink_ratio"] * self.stage_r0 or r_xy < t["r_xy_floor"]):
                    new_stage = True
            if new_stage:
                final_new = r_xy < t["r_xy_floor"]
                kb = t["final_kb_over_ka"] if final_new else t["kb_over_ka"]
                kc = t["final_kc_over_ka"] if final_new else t["kc_over_ka"]
                self.stage += 1
                self.stage_r0 = r_xy
                self.stage_gains = _floats(select_gains(
                    st, surface, self.theta_des, self.zeta_des, self.xi, self.n, self.m,
                    t["c"], kb, kc, t["k1_margin"], t["k_min"], t["r_xy_floor"]))
                stage_switched = not first
            gains = self.stage_gains

        self._first = False

        # 4. The law
        out = law(st, gains, surface, self.theta_des, self.zeta_des, self.xi, self.n, self.m, self.limits)
        return {
            "u": out["u"],
            "u_raw": out["u_raw"],
            "sliding": out["sliding"],
            "flags": int(out["flags"]),
            "phase": int(self.phase),
            "stage": int(self.stage),
            "gains": dict(gains),
            "phase_switched": phase_switched,
            "stage_switched": stage_switched,
            "surface": surface,
        }
