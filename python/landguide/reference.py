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
All arithmetic is float64. No parameter has a default value: the constants live in the core's
configuration and the caller always passes them.
"""

from __future__ import annotations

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
# Helpers
# ---------------------------------------------------------------------------------------------


def _f64(x):
    """float64: a numpy scalar for a scalar (numpy's arithmetic on one is far cheaper than on a 0-d array), else
    an array."""
    a = np.asarray(x, dtype=np.float64)
    return a[()] if a.ndim == 0 else a


def _shaped(x, shape):
    """x broadcast to shape, as a new array, or a numpy scalar when shape is ()."""
    return np.float64(x) if shape == () else np.broadcast_to(x, shape).copy()


def _state_arrays(state: Mapping, needed) -> dict:
    """Float64 arrays of the state fields, broadcast against each other.

    All FIELDS present in ``state`` take part in the broadcast; the fields in ``needed`` must be
    present. Keys that are not FIELDS are ignored.
    """
    missing = [f for f in needed if f not in state]
    if missing:
        raise KeyError(f"state is missing field(s) {missing}")
    names = [f for f in FIELDS if f in state]
    values = [_f64(state[f]) for f in names]
    if all(np.ndim(v) == 0 for v in values):
        return dict(zip(names, values))
    return dict(zip(names, np.broadcast_arrays(*values)))


def _gain_arrays(gains: Mapping, needed) -> dict:
    missing = [g for g in needed if g not in gains]
    if missing:
        raise KeyError(f"gains are missing field(s) {missing}")
    return {g: _f64(gains[g]) for g in needed}


def _check_surface(surface: str) -> None:
    if surface not in SURFACES:
        raise ValueError(f"surface must be one of {SURFACES}, got {surface!r}")


def _stack(parts, axis=-1):
    if all(np.ndim(p) == 0 for p in parts):
        return np.array(parts, dtype=np.float64)
    return np.stack(np.broadcast_arrays(*parts), axis=axis)


# ---------------------------------------------------------------------------------------------
# Elementary functions
# ---------------------------------------------------------------------------------------------


def wrap_angle(x):
    """Wrap an angle to (-pi, pi] (Section II-A: "the (-pi, pi] rad convention of angles").

    +pi stays +pi and -pi maps to +pi.
    """
    x = _f64(x)
    y = np.pi - np.mod(np.pi - x, _TWO_PI)
    # np.mod may round up to exactly 2*pi for arguments just below a multiple of 2*pi, which
    # would give -pi: fold that back onto +pi.
    return _f64(np.where(y <= -np.pi, y + _TWO_PI, y))


def odd_power(s, n, m):
    """Real odd root ``(S)^{n/m} = sign(S) |S|^{n/m}`` of Eq. Sdotdefn (n, m odd, 0 < n < m)."""
    s = _f64(s)
    return np.sign(s) * np.abs(s) ** (_f64(n) / _f64(m))


def kinematics(state: Mapping) -> dict:
    """Engagement kinematics.

    Returns a dict with

    * ``r_xy_dot`` -- Eq. (Rxydot): V_t cos(alpha_t - psi) - V_p cos(gamma) cos(alpha_p - psi)
    * ``r_z_dot``  -- Eq. (Rzdot):  -V_p sin(gamma)
    * ``psi_dot``  -- Eq. (psidot): (V_t sin(alpha_t - psi) - V_p cos(gamma) sin(alpha_p - psi)) / R_xy
    * ``theta``    -- Section II-B: theta = atan(-R_z / R_xy), computed as atan2(-r_z, r_xy)
    * ``r``        -- Section II-B: R = sqrt(R_xy^2 + R_z^2)
    """
    st = _state_arrays(state, ("r_xy", "r_z", "psi", "v_p", "alpha_p", "gamma", "v_t", "alpha_t"))
    r_xy, r_z, psi = st["r_xy"], st["r_z"], st["psi"]
    v_p, alpha_p, gamma = st["v_p"], st["alpha_p"], st["gamma"]
    v_t, alpha_t = st["v_t"], st["alpha_t"]

    r_xy_dot = v_t * np.cos(alpha_t - psi) - v_p * np.cos(gamma) * np.cos(alpha_p - psi)  # Eq. (Rxydot)
    r_z_dot = -v_p * np.sin(gamma)  # Eq. (Rzdot)
    psi_dot = (v_t * np.sin(alpha_t - psi) - v_p * np.cos(gamma) * np.sin(alpha_p - psi)) / r_xy  # Eq. (psidot)
    theta = np.arctan2(-r_z, r_xy)  # theta = atan(-R_z / R_xy)
    r = np.hypot(r_xy, r_z)  # R = sqrt(R_xy^2 + R_z^2)
    shape = np.shape(r_xy)
    return {
        "r_xy_dot": _shaped(r_xy_dot, shape),
        "r_z_dot": _shaped(r_z_dot, shape),
        "psi_dot": _shaped(psi_dot, shape),
        "theta": _shaped(theta, shape),
        "r": _shaped(r, shape),
    }


# ---------------------------------------------------------------------------------------------
# Sliding variables and the matrix form A U = B
# ---------------------------------------------------------------------------------------------


def _sliding_parts(st, kin, g, surface, theta_des, zeta_des, xi):
    """S1, S2, S3 as separate arrays (Eqs. Sdefn, Sdefn2i, Sdefn2ii)."""
    tan_td = np.tan(_f64(theta_des))
    # S1 = R_xy_dot + k_a R_xy
    s1 = kin["r_xy_dot"] + g["k_a"] * st["r_xy"]
    # S2 = R_z_dot + tan(theta_des) R_xy_dot + k_b (R_z + tan(theta_des) R_xy)
    s2 = kin["r_z_dot"] + tan_td * kin["r_xy_dot"] + g["k_b"] * (st["r_z"] + tan_td * st["r_xy"])
    if surface == "phase1":
        # Eq. (Sdefn2i): S3 = psi_dot + k_c (psi - xi), angle error wrapped
        s3 = kin["psi_dot"] + g["k_c"] * wrap_angle(st["psi"] - _f64(xi))
    else:
        # Eq. (Sdefn) / Eq. (Sdefn2ii): S3 = (psi_dot - alpha_t_dot) + k_c (psi - (alpha_t + zeta_des)),
        # angle error wrapped
        s3 = (kin["psi_dot"] - st["alpha_t_dot"]) + g["k_c"] * wrap_angle(
            st["psi"] - st["alpha_t"] - _f64(zeta_des)
        )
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
    st = _state_arrays(state, needed)
    kin = kinematics(st)
    g = _gain_arrays(gains, ("k_a", "k_b", "k_c"))
    return _stack(_sliding_parts(st, kin, g, surface, theta_des, zeta_des, xi))


def _assemble(state, gains, surface, theta_des, zeta_des, xi, n, m):
    """Common work of matrices() and law(): kinematics, S, A, B."""
    _check_surface(surface)
    st = _state_arrays(state, FIELDS)
    g = _gain_arrays(gains, GAIN_FIELDS)
    kin = kinematics(st)
    s1, s2, s3 = _sliding_parts(st, kin, g, surface, theta_des, zeta_des, xi)

    r_xy = st["r_xy"]
    psi, v_p, alpha_p, gamma = st["psi"], st["v_p"], st["alpha_p"], st["gamma"]
    v_t, alpha_t = st["v_t"], st["alpha_t"]
    v_t_dot, alpha_t_dot, alpha_t_ddot = st["v_t_dot"], st["alpha_t_dot"], st["alpha_t_ddot"]
    r_xy_dot, psi_dot = kin["r_xy_dot"], kin["psi_dot"]
    tan_td = np.tan(_f64(theta_des))

    cg, sg = np.cos(gamma), np.sin(gamma)
    cp, sp = np.cos(alpha_p - psi), np.sin(alpha_p - psi)  # pursuer heading relative to LOS
    ct, stt = np.cos(alpha_t - psi), np.sin(alpha_t - psi)  # target heading relative to LOS

    # Eq. (matrixformAp)
    a_p = _stack(
        [
            _stack([-cp * cg, v_p * sp * cg, v_p * cp * sg]),
            _stack([-sg, np.zeros_like(sg), -v_p * cg]),
            _stack([-sp * cg, -v_p * cp * cg, v_p * sp * sg]),
        ],
        axis=-2,
    )
    # Eq. (matrixformA): A = L A_p with L unit lower-triangular
    one, zero = np.ones_like(tan_td), np.zeros_like(tan_td)
    lower = _stack(
        [
            _stack([one, zero, zero]),
            _stack([tan_td, one, zero]),
            _stack([zero, zero, one]),
        ],
        axis=-2,
    )
    a = np.matmul(lower, a_p)

    # Eq. (Sdotdefn): S_dot = -diag(k_1, k_2, k_3) (S)^{n/m}
    q1, q2, q3 = odd_power(s1, n, m), odd_power(s2, n, m), odd_power(s3, n, m)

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
    b = _stack([b1, b2, b3])
    s = _stack([s1, s2, s3])
    # Bring S, A and B to one common batch shape.
    shape = np.broadcast_shapes(a.shape[:-2], b.shape[:-1], s.shape[:-1])
    a = np.broadcast_to(a, shape + (3, 3)).copy()
    b = np.broadcast_to(b, shape + (3,)).copy()
    s = np.broadcast_to(s, shape + (3,)).copy()
    kin = {k: _shaped(v, shape) for k, v in kin.items()}
    return s, a, b, kin


def matrices(state: Mapping, gains: Mapping, surface: str, theta_des, zeta_des, xi, n, m):
    """A [..., 3, 3] and B [..., 3] of ``A U = B`` (Eqs. matrixformA, matrixformAp, matrixformB).

    Row 3 is the S3 equation multiplied through by R_xy (NOTES). For ``phase1`` the S3 of
    Eq. (Sdefn2i) is used, which removes the target-heading terms from B3 (NOTES).
    """
    _, a, b, _ = _assemble(state, gains, surface, theta_des, zeta_des, xi, n, m)
    return a, b


def solve(A, B):
    """U = A^{-1} B (Eq. input), batched; U = (V_p_dot, alpha_p_dot, gamma_dot) (Eq. input_vector)."""
    A = _f64(A)
    B = _f64(B)
    return np.linalg.solve(A, B[..., None])[..., 0]


# ---------------------------------------------------------------------------------------------
# Algorithm 1
# ---------------------------------------------------------------------------------------------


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
    missing = [k for k in LIMIT_FIELDS if k not in limits]
    if missing:
        raise KeyError(f"limits are missing key(s) {missing}")
    u_raw = _f64(u_raw)
    heading_err = _f64(alpha_p_minus_psi)
    if u_raw.shape[-1:] != (3,):
        raise ValueError("u_raw must have a trailing axis of length 3")
    v_p = _f64(v_p)
    gamma = _f64(gamma)
    n1, n2, n3 = (_f64(limits[k]) for k in ("v_p_dot_max", "alpha_p_dot_max", "gamma_dot_max"))
    m1, m2 = _f64(limits["v_p_min"]), _f64(limits["cos_gamma_min"])

    shape = np.broadcast_shapes(u_raw.shape[:-1], v_p.shape, gamma.shape, heading_err.shape,
                                n1.shape, n2.shape, n3.shape, m1.shape, m2.shape)
    u = np.broadcast_to(u_raw, shape + (3,)).copy()
    v_p = np.broadcast_to(v_p, shape)
    gamma = np.broadcast_to(gamma, shape)
    heading_err = np.broadcast_to(heading_err, shape)
    flags = np.zeros(shape, dtype=np.int64)

    # turn-around: V_p <= M1, V_p_dot' < 0, heading away from the LOS -> alpha_p_dot = +-N2 toward the LOS
    turn = bool(limits["turn_around"]) & (v_p <= m1) & (u[..., 0] < 0.0) & (np.cos(heading_err) < 0.0)
    toward = np.where(wrap_angle(-heading_err) >= 0.0, n2, -n2)
    u[..., 1] = np.where(turn, toward, u[..., 1])
    flags |= np.where(turn, TURN_AROUND, 0)

    # if V_p < M1 and V_p_dot' < 0: V_p_dot' = 0
    guard_speed = (v_p < m1) & (u[..., 0] < 0.0)
    u[..., 0] = np.where(guard_speed, 0.0, u[..., 0])
    flags |= np.where(guard_speed, GUARD_SPEED, 0)

    # if cos(gamma) < M2 and gamma_dot' gamma > 0: gamma_dot' = 0
    guard_fp = (np.cos(gamma) < m2) & (u[..., 2] * gamma > 0.0)
    u[..., 2] = np.where(guard_fp, 0.0, u[..., 2])
    flags |= np.where(guard_fp, GUARD_FLIGHT_PATH, 0)

    # symmetric clamps u_i in [-N_i, N_i]; flagged when |u_i| > N_i strictly
    for i, (n_i, bit) in enumerate(((n1, CLAMP_V_P_DOT), (n2, CLAMP_ALPHA_P_DOT), (n3, CLAMP_GAMMA_DOT))):
        clipped = np.abs(u[..., i]) > n_i
        u[..., i] = np.clip(u[..., i], -n_i, n_i)
        flags |= np.where(clipped, bit, 0)
    return u, flags


def law(state: Mapping, gains: Mapping, surface: str, theta_des, zeta_des, xi, n, m, limits: Mapping) -> dict:
    """The guidance law: S (Eq. Sdefn / Sdefn2i / Sdefn2ii), A U = B (Eqs. matrixformA-B),
    U = A^{-1} B (Eq. input), then Algorithm 1.

    Returns a dict with keys ``u_raw``, ``u``, ``flags``, ``sliding``, ``A``, ``B`` and the keys of
    :func:`kinematics`.
    """
    s, a, b, kin = _assemble(state, gains, surface, theta_des, zeta_des, xi, n, m)
    u_raw = solve(a, b)
    st = _state_arrays(state, FIELDS)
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
    st = _state_arrays(state, ("r_xy", "r_z", "psi", "v_p", "alpha_p", "gamma", "v_t", "alpha_t"))
    r_xy0 = st["r_xy"]
    n = _f64(n)
    m = _f64(m)
    k_a = _f64(c) / np.maximum(r_xy0, _f64(r_xy_floor))
    k_b = _f64(kb_over_ka) * k_a
    k_c = _f64(kc_over_ka) * k_a
    s0 = sliding_variables(st, {"k_a": k_a, "k_b": k_b, "k_c": k_c}, surface, theta_des, zeta_des, xi)
    r_xy_dot0 = kinematics(st)["r_xy_dot"]
    t_r1 = r_xy0 / (np.abs(r_xy_dot0) + k_a * r_xy0)  # Eq. (tR1)
    expo = (m - n) / m
    factor = _f64(k1_margin) * m / (m - n) / t_r1
    ks = [np.maximum(factor * np.abs(s0[..., i]) ** expo, _f64(k_min)) for i in range(3)]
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
            "u": np.array(out["u"], dtype=np.float64),
            "u_raw": np.array(out["u_raw"], dtype=np.float64),
            "sliding": np.array(out["sliding"], dtype=np.float64),
            "flags": int(out["flags"]),
            "phase": int(self.phase),
            "stage": int(self.stage),
            "gains": dict(gains),
            "phase_switched": phase_switched,
            "stage_switched": stage_switched,
            "surface": surface,
        }
