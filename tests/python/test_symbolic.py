"""Symbolic re-derivation of the matrix form A U = B and tests of the numpy reference.

The sliding variables (Eqs. Sdefn, Sdefn2i, Sdefn2ii) are differentiated with sympy along the
kinematics (Eqs. Rxydot, Rzdot, psidot), the controls U = (V_p', alpha_p', gamma') (Eq. input_vector)
and the sliding dynamics S_dot = -diag(k) S^{n/m} (Eq. Sdotdefn) are substituted, and A (the
coefficients of U, row 3 multiplied through by R_xy) and B (the rest, moved to the right side) are
extracted and compared with ``landguide.reference.matrices``.

``symbolic_matrices(surface)`` returns a numpy-callable
``f(state, gains, theta_des, zeta_des, xi, n, m) -> (A, B)`` so that other tests can check any
implementation against the same derivation.
"""

from __future__ import annotations

import functools

import numpy as np
import pytest
import sympy as sp

from landguide import reference

SURFACES = ("one_phase", "phase1", "phase2")
STATE_NAMES = ("r_xy", "r_z", "psi", "v_p", "alpha_p", "gamma", "v_t", "alpha_t",
               "v_t_dot", "alpha_t_dot", "alpha_t_ddot")
GAIN_NAMES = ("k_a", "k_b", "k_c", "k_1", "k_2", "k_3")

# Test inputs for Algorithm 1 (the paper's values, Section IV): N = (10, pi/2, pi/2), M1 = 0.1, M2 = 0.15.
LIMITS = {"v_p_dot_max": 10.0, "alpha_p_dot_max": np.pi / 2, "gamma_dot_max": np.pi / 2,
          "v_p_min": 0.1, "cos_gamma_min": 0.15, "turn_around": False}


# ---------------------------------------------------------------------------------------------
# Symbolic derivation
# ---------------------------------------------------------------------------------------------


def _wrap(x):
    """Test-local wrap to (-pi, pi] (independent of the module under test)."""
    x = np.asarray(x, dtype=np.float64)
    y = np.arctan2(np.sin(x), np.cos(x))
    return np.where(y <= -np.pi + 1e-15, np.pi, y)


@functools.lru_cache(maxsize=None)
def derive_matrices(surface):
    """Derive S, A and B symbolically for one surface.

    Returns ``(syms, S, A, B)`` with ``syms`` a dict of the sympy symbols used; ``S`` (3-vector) is
    a function of the state symbols, the gains k_a, k_b, k_c, theta_des and the wrapped angle error
    ``e``; ``A`` (3x3) of the state symbols and theta_des; ``B`` (3-vector) additionally of the gains
    and ``q1, q2, q3`` = S_i^{n/m}.
    """
    if surface not in SURFACES:
        raise ValueError(surface)
    t = sp.Symbol("t", real=True)
    R_xy, R_z, psi, V_p, alpha_p, gamma, V_t, alpha_t = (
        sp.Function(name)(t) for name in ("R_xy", "R_z", "psi", "V_p", "alpha_p", "gamma", "V_t", "alpha_t"))
    # E(t): the wrapped angle error of S3; its derivative is that of the unwrapped error (a.e.).
    E = sp.Function("E")(t)

    s = {name: sp.Symbol(name, real=True) for name in STATE_NAMES}
    k = {name: sp.Symbol(name, positive=True) for name in GAIN_NAMES}
    theta_des = sp.Symbol("theta_des", real=True)
    e = sp.Symbol("e", real=True)
    U = sp.symbols("U1 U2 U3", real=True)
    q = sp.symbols("q1 q2 q3", real=True)

    # Kinematics, Eqs. (Rxydot), (Rzdot), (psidot)
    R_xy_dot = V_t * sp.cos(alpha_t - psi) - V_p * sp.cos(gamma) * sp.cos(alpha_p - psi)
    R_z_dot = -V_p * sp.sin(gamma)
    psi_dot = (V_t * sp.sin(alpha_t - psi) - V_p * sp.cos(gamma) * sp.sin(alpha_p - psi)) / R_xy

    tan_td = sp.tan(theta_des)
    S1 = R_xy_dot + k["k_a"] * R_xy
    S2 = R_z_dot + tan_td * R_xy_dot + k["k_b"] * (R_z + tan_td * R_xy)
    if surface == "phase1":  # Eq. (Sdefn2i)
        S3 = psi_dot + k["k_c"] * E
        E_dot = psi_dot
    else:  # Eq. (Sdefn) = Eq. (Sdefn2ii)
        S3 = (psi_dot - sp.diff(alpha_t, t)) + k["k_c"] * E
        E_dot = psi_dot - sp.diff(alpha_t, t)
    S_t = [S1, S2, S3]

    deriv_subs = {
        sp.Derivative(alpha_t, (t, 2)): s["alpha_t_ddot"],
        sp.Derivative(R_xy, t): R_xy_dot,
        sp.Derivative(R_z, t): R_z_dot,
        sp.Derivative(psi, t): psi_dot,
        sp.Derivative(V_p, t): U[0],  # Eq. (input_vector)
        sp.Derivative(alpha_p, t): U[1],
        sp.Derivative(gamma, t): U[2],
        sp.Derivative(V_t, t): s["v_t_dot"],
        sp.Derivative(alpha_t, t): s["alpha_t_dot"],
    }
    func_subs = {R_xy: s["r_xy"], R_z: s["r_z"], psi: s["psi"], V_p: s["v_p"], alpha_p: s["alpha_p"],
                 gamma: s["gamma"], V_t: s["v_t"], alpha_t: s["alpha_t"], E: e}

    def to_symbols(expr):
        expr = expr.xreplace({sp.Derivative(E, t): E_dot})
        expr = expr.xreplace(deriv_subs)
        return expr.xreplace(func_subs)

    S = [to_symbols(x) for x in S_t]
    kk = (k["k_1"], k["k_2"], k["k_3"])
    rows = []
    for i in range(3):
        # Eq. (Sdotdefn): S_i_dot + k_i S_i^{n/m} = 0
        row = to_symbols(sp.diff(S_t[i], t)) + kk[i] * q[i]
        if i == 2:
            row = row * s["r_xy"]  # row 3 multiplied through by R_xy
        rows.append(sp.expand(row))
    A = sp.Matrix(3, 3, lambda i, j: sp.simplify(sp.diff(rows[i], U[j])))
    B = sp.Matrix([sp.expand(-rows[i].subs({U[0]: 0, U[1]: 0, U[2]: 0})) for i in range(3)])
    # the rows are affine in U: nothing of U left over
    for i in range(3):
        assert sp.simplify(rows[i] - (A[i, :] * sp.Matrix(U))[0] + B[i]) == 0
    syms = {"state": s, "gains": k, "theta_des": theta_des, "e": e, "U": U, "q": q}
    return syms, sp.Matrix(S), A, B


def _lambdify_list(args, exprs):
    fns = [sp.lambdify(args, x, modules="numpy") for x in exprs]

    def call(*values):
        out = [np.asarray(f(*values), dtype=np.float64) for f in fns]
        return np.stack(np.broadcast_arrays(*out), axis=-1)

    return call


@functools.lru_cache(maxsize=None)
def _numeric(surface):
    syms, S, A, B = derive_matrices(surface)
    st = [syms["state"][n] for n in STATE_NAMES]
    gs = [syms["gains"][n] for n in GAIN_NAMES]
    args_s = st + gs + [syms["theta_des"], syms["e"]]
    args_b = args_s + list(syms["q"])
    f_s = _lambdify_list(args_s, list(S))
    f_a = _lambdify_list(st + [syms["theta_des"]], [A[i, j] for i in range(3) for j in range(3)])
    f_b = _lambdify_list(args_b, list(B))
    return f_s, f_a, f_b


def _inputs(surface, state, gains, theta_des, zeta_des, xi):
    st = [np.asarray(state[n], dtype=np.float64) for n in STATE_NAMES]
    gs = [np.asarray(gains[n], dtype=np.float64) for n in GAIN_NAMES]
    psi = np.asarray(state["psi"], dtype=np.float64)
    if surface == "phase1":
        e = _wrap(psi - np.asarray(xi, dtype=np.float64))
    else:
        e = _wrap(psi - np.asarray(state["alpha_t"], dtype=np.float64) - np.asarray(zeta_des, dtype=np.float64))
    return st, gs, np.asarray(theta_des, dtype=np.float64), e


def symbolic_sliding(surface):
    """Numpy-callable ``f(state, gains, theta_des, zeta_des, xi) -> S[..., 3]`` from the derivation."""
    f_s, _, _ = _numeric(surface)

    def f(state, gains, theta_des, zeta_des, xi):
        st, gs, td, e = _inputs(surface, state, gains, theta_des, zeta_des, xi)
        return f_s(*st, *gs, td, e)

    return f


def symbolic_matrices(surface):
    """Numpy-callable ``f(state, gains, theta_des, zeta_des, xi, n, m) -> (A[..., 3, 3], B[..., 3])``."""
    f_s, f_a, f_b = _numeric(surface)

    def f(state, gains, theta_des, zeta_des, xi, n, m):
        st, gs, td, e = _inputs(surface, state, gains, theta_des, zeta_des, xi)
        S = f_s(*st, *gs, td, e)
        Q = np.sign(S) * np.abs(S) ** (float(n) / float(m))  # real odd root of Eq. (Sdotdefn)
        A = f_a(*st, td)
        A = A.reshape(A.shape[:-1] + (3, 3))
        B = f_b(*st, *gs, td, e, Q[..., 0], Q[..., 1], Q[..., 2])
        shape = np.broadcast_shapes(A.shape[:-2], B.shape[:-1])
        return np.broadcast_to(A, shape + (3, 3)), np.broadcast_to(B, shape + (3,))

    return f


# ---------------------------------------------------------------------------------------------
# Random inputs
# ---------------------------------------------------------------------------------------------


def _angle(rng, size):
    return -rng.uniform(-np.pi, np.pi, size)  # (-pi, pi]


def random_states(rng, size):
    return {
        "r_xy": rng.uniform(0.5, 200.0, size),
        "r_z": rng.uniform(-200.0, 5.0, size),
        "psi": _angle(rng, size),
        "v_p": rng.uniform(0.5, 15.0, size),
        "alpha_p": _angle(rng, size),
        "gamma": rng.uniform(-1.2, 1.2, size),
        "v_t": rng.uniform(0.0, 10.0, size),
        "alpha_t": _angle(rng, size),
        "v_t_dot": rng.uniform(-2.0, 2.0, size),
        "alpha_t_dot": rng.uniform(-0.6, 0.6, size),
        "alpha_t_ddot": rng.uniform(-0.5, 0.5, size),
    }


def random_gains(rng, size):
    return {name: rng.uniform(0.01, 1.0, size) for name in GAIN_NAMES}


def _assert_close(actual, expected, rtol):
    """|actual - expected| <= rtol * (|expected| + scale), scale = max |expected| of the sample's
    vector/matrix, so cancellation down to tiny entries does not need 1e-10 relative accuracy."""
    actual = np.asarray(actual)
    expected = np.asarray(expected)
    assert actual.shape == expected.shape
    assert np.all(np.isfinite(actual)) and np.all(np.isfinite(expected))
    axes = tuple(range(expected.ndim - (2 if expected.shape[-2:] == (3, 3) else 1), expected.ndim))
    scale = np.max(np.abs(expected), axis=axes, keepdims=True)
    err = np.abs(actual - expected)
    bound = rtol * (np.abs(expected) + scale)
    worst = np.max(err / np.maximum(bound, 1e-300))
    assert np.all(err <= bound), f"max error / bound = {worst}"


N_SAMPLES = 200


# ---------------------------------------------------------------------------------------------
# Symbolic parity
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("surface", SURFACES)
@pytest.mark.parametrize("nm", [(3, 5), (1, 3)])
def test_matrices_match_symbolic_derivation(surface, nm):
    n, m = nm
    rng = np.random.default_rng(20240611 + SURFACES.index(surface) + 10 * n)
    state = random_states(rng, N_SAMPLES)
    gains = random_gains(rng, N_SAMPLES)
    theta_des = rng.uniform(0.1, 1.4, N_SAMPLES)
    zeta_des = _angle(rng, N_SAMPLES)
    xi = _angle(rng, N_SAMPLES)
    A_ref, B_ref = reference.matrices(state, gains, surface, theta_des, zeta_des, xi, n, m)
    A_sym, B_sym = symbolic_matrices(surface)(state, gains, theta_des, zeta_des, xi, n, m)
    assert A_ref.shape == (N_SAMPLES, 3, 3) and B_ref.shape == (N_SAMPLES, 3)
    _assert_close(A_ref, A_sym, 1e-10)
    _assert_close(B_ref, B_sym, 1e-10)


@pytest.mark.parametrize("surface", SURFACES)
def test_sliding_variables_match_symbolic(surface):
    rng = np.random.default_rng(7 + SURFACES.index(surface))
    state = random_states(rng, N_SAMPLES)
    gains = random_gains(rng, N_SAMPLES)
    theta_des = rng.uniform(0.1, 1.4, N_SAMPLES)
    # angle errors far outside (-pi, pi] before wrapping
    zeta_des = rng.uniform(-3 * np.pi, 3 * np.pi, N_SAMPLES)
    xi = rng.uniform(-3 * np.pi, 3 * np.pi, N_SAMPLES)
    S_ref = reference.sliding_variables(state, gains, surface, theta_des, zeta_des, xi)
    S_sym = symbolic_sliding(surface)(state, gains, theta_des, zeta_des, xi)
    _assert_close(S_ref, S_sym, 1e-10)


def test_surfaces_differ_only_in_s3():
    """The derivations are not trivially equal: phase1 drops the target-heading terms."""
    rng = np.random.default_rng(11)
    state = random_states(rng, 50)
    gains = random_gains(rng, 50)
    args = (0.7, 0.3, -0.4, 3, 5)
    _, B_one = symbolic_matrices("one_phase")(state, gains, *args)
    _, B_p1 = symbolic_matrices("phase1")(state, gains, *args)
    _, B_p2 = symbolic_matrices("phase2")(state, gains, *args)
    np.testing.assert_allclose(B_one, B_p2, rtol=1e-13)
    np.testing.assert_allclose(B_one[:, :2], B_p1[:, :2], rtol=1e-13)
    assert np.min(np.abs(B_one[:, 2] - B_p1[:, 2])) > 0.0


@pytest.mark.parametrize("surface", SURFACES)
def test_det_A_is_vp2_cos_gamma(surface):
    syms, _, A, _ = derive_matrices(surface)
    s = syms["state"]
    assert sp.simplify(A.det() - s["v_p"] ** 2 * sp.cos(s["gamma"])) == 0
    # A does not contain R_xy after row 3 is multiplied through by R_xy (NOTES)
    assert s["r_xy"] not in A.free_symbols


def test_det_A_numeric_and_solve():
    rng = np.random.default_rng(3)
    state = random_states(rng, N_SAMPLES)
    gains = random_gains(rng, N_SAMPLES)
    A, B = reference.matrices(state, gains, "one_phase", 0.8, 0.2, 0.0, 3, 5)
    np.testing.assert_allclose(np.linalg.det(A), state["v_p"] ** 2 * np.cos(state["gamma"]), rtol=1e-9)
    U = reference.solve(A, B)
    assert U.shape == (N_SAMPLES, 3)
    np.testing.assert_allclose(np.einsum("...ij,...j->...i", A, U), B, rtol=1e-8, atol=1e-8 * np.abs(B).max())


def test_broadcasting_shapes():
    rng = np.random.default_rng(5)
    state = random_states(rng, (4, 6))
    state["v_t"] = 3.0  # scalar field broadcast against the batch
    gains = {name: 0.2 for name in GAIN_NAMES}
    A, B = reference.matrices(state, gains, "phase2", 0.7, 0.5, 0.0, 3, 5)
    assert A.shape == (4, 6, 3, 3) and B.shape == (4, 6, 3)
    A1, B1 = reference.matrices({k: np.asarray(v)[..., 2, 3] if np.ndim(v) else v for k, v in state.items()},
                                gains, "phase2", 0.7, 0.5, 0.0, 3, 5)
    assert A1.shape == (3, 3) and B1.shape == (3,)
    np.testing.assert_allclose(A1, A[2, 3], rtol=1e-15)
    np.testing.assert_allclose(B1, B[2, 3], rtol=1e-15)
    out = reference.law(state, gains, "phase2", 0.7, 0.5, 0.0, 3, 5, LIMITS)
    assert out["u"].shape == (4, 6, 3) and out["flags"].shape == (4, 6)
    assert out["sliding"].shape == (4, 6, 3) and out["r_xy_dot"].shape == (4, 6)
    np.testing.assert_allclose(out["u_raw"], reference.solve(A, B), rtol=1e-14)


def test_kinematics_values():
    st = {"r_xy": 100.0, "r_z": -100.0 * np.sqrt(3.0), "psi": -np.pi / 3, "v_p": 5.0, "alpha_p": -np.pi / 3,
          "gamma": 0.0, "v_t": 3.0, "alpha_t": 0.0}
    k = reference.kinematics(st)
    assert k["theta"] == pytest.approx(np.pi / 3, rel=1e-14)
    assert k["r"] == pytest.approx(200.0, rel=1e-14)
    # UAV flies straight along the LOS: R_xy_dot = V_t cos(pi/3) - V_p
    assert k["r_xy_dot"] == pytest.approx(3.0 * 0.5 - 5.0, rel=1e-14)
    assert k["r_z_dot"] == pytest.approx(0.0, abs=1e-15)
    assert k["psi_dot"] == pytest.approx(3.0 * np.sin(np.pi / 3) / 100.0, rel=1e-14)
    # climbing UAV: R_z_dot = -V_p sin(gamma) < 0
    k2 = reference.kinematics({**st, "gamma": 0.3})
    assert k2["r_z_dot"] == pytest.approx(-5.0 * np.sin(0.3), rel=1e-14)


# ---------------------------------------------------------------------------------------------
# wrap_angle and odd_power
# ---------------------------------------------------------------------------------------------


def test_wrap_angle_edges():
    pi = np.pi
    assert reference.wrap_angle(pi) == pi
    assert reference.wrap_angle(-pi) == pi
    assert reference.wrap_angle(0.0) == 0.0
    assert reference.wrap_angle(3 * pi) == pytest.approx(pi, abs=1e-12)
    assert reference.wrap_angle(-3 * pi) == pytest.approx(pi, abs=1e-12)
    assert reference.wrap_angle(2 * pi) == pytest.approx(0.0, abs=1e-15)
    assert reference.wrap_angle(1.0) == pytest.approx(1.0, abs=1e-15)
    assert reference.wrap_angle(-1.0) == pytest.approx(-1.0, abs=1e-15)
    assert reference.wrap_angle(pi + 0.5) == pytest.approx(-pi + 0.5, abs=1e-15)
    assert reference.wrap_angle(-pi - 0.5) == pytest.approx(pi - 0.5, abs=1e-15)
    assert reference.wrap_angle(pi + 1e-9) == pytest.approx(-pi + 1e-9, abs=1e-15)
    assert reference.wrap_angle(-pi + 1e-9) == pytest.approx(-pi + 1e-9, abs=1e-15)
    # one ulp above pi: either end of the interval is within rounding, but never -pi itself
    w = reference.wrap_angle(np.nextafter(pi, 4.0))
    assert -pi < w <= pi and abs(abs(w) - pi) < 1e-12
    for x in (np.nextafter(-pi, 0.0), np.nextafter(2 * pi, 0.0), np.nextafter(-2 * pi, 0.0), -1e-300):
        w = reference.wrap_angle(x)
        assert -pi < w <= pi


def test_wrap_angle_array():
    rng = np.random.default_rng(2)
    x = rng.uniform(-50.0, 50.0, (30, 7))
    w = reference.wrap_angle(x)
    assert w.shape == x.shape
    assert np.all(w > -np.pi) and np.all(w <= np.pi)
    turns = (x - w) / (2 * np.pi)
    np.testing.assert_allclose(turns, np.round(turns), atol=1e-12)
    np.testing.assert_array_equal(reference.wrap_angle(np.array([np.pi, -np.pi])), [np.pi, np.pi])


def test_odd_power():
    assert reference.odd_power(8.0, 1, 3) == pytest.approx(2.0, rel=1e-14)
    assert reference.odd_power(-8.0, 1, 3) == pytest.approx(-2.0, rel=1e-14)
    assert reference.odd_power(-32.0, 3, 5) == pytest.approx(-8.0, rel=1e-14)
    assert reference.odd_power(32.0, 3, 5) == pytest.approx(8.0, rel=1e-14)
    assert reference.odd_power(0.0, 3, 5) == 0.0
    s = np.linspace(-5, 5, 41)
    p = reference.odd_power(s, 3, 5)
    assert p.shape == s.shape
    np.testing.assert_array_equal(np.sign(p), np.sign(s))
    np.testing.assert_allclose(p ** 5, s ** 3, rtol=1e-13, atol=1e-12)  # (s^{3/5})^5 = s^3 (real odd root)
    np.testing.assert_allclose(reference.odd_power(s, 1, 3), np.cbrt(s), rtol=1e-14)


# ---------------------------------------------------------------------------------------------
# Algorithm 1
# ---------------------------------------------------------------------------------------------


def _alg(u, v_p=5.0, gamma=0.0):
    u, flags = reference.algorithm1(np.array(u, dtype=float), v_p, gamma, LIMITS, 0.0)
    return u, int(flags)


def test_algorithm1_pass_through():
    u, f = _alg([1.0, -0.5, 0.2])
    np.testing.assert_array_equal(u, [1.0, -0.5, 0.2])
    assert f == 0


def test_algorithm1_speed_guard():
    u, f = _alg([-2.0, 0.1, 0.1], v_p=0.05)
    np.testing.assert_array_equal(u, [0.0, 0.1, 0.1])
    assert f == reference.GUARD_SPEED == 1
    # not when accelerating, nor when fast enough, nor at exactly M1
    assert _alg([2.0, 0.1, 0.1], v_p=0.05) == (pytest.approx([2.0, 0.1, 0.1]), 0)
    u, f = _alg([-2.0, 0.1, 0.1], v_p=0.1)
    assert u[0] == -2.0 and f == 0


def test_algorithm1_flight_path_guard():
    g = 1.5  # cos(1.5) = 0.0707 < 0.15
    u, f = _alg([0.0, 0.0, 0.3], gamma=g)
    np.testing.assert_array_equal(u, [0.0, 0.0, 0.0])
    assert f == reference.GUARD_FLIGHT_PATH == 2
    u, f = _alg([0.0, 0.0, -0.3], gamma=-g)  # diving steeper
    assert u[2] == 0.0 and f == 2
    u, f = _alg([0.0, 0.0, -0.3], gamma=g)  # pulling back toward level is allowed
    assert u[2] == -0.3 and f == 0
    u, f = _alg([0.0, 0.0, 0.3], gamma=1.0)  # cos(1.0) = 0.54 >= M2
    assert u[2] == 0.3 and f == 0


def test_algorithm1_symmetric_clamps():
    u, f = _alg([25.0, 0.0, 0.0])
    assert u[0] == 10.0 and f == reference.CLAMP_V_P_DOT == 4
    u, f = _alg([-25.0, 0.0, 0.0])
    assert u[0] == -10.0 and f == 4  # the printed max([N1, x]) would give +10
    u, f = _alg([0.0, 3.0, 0.0])
    assert u[1] == pytest.approx(np.pi / 2) and f == reference.CLAMP_ALPHA_P_DOT == 8
    u, f = _alg([0.0, -3.0, 0.0])
    assert u[1] == pytest.approx(-np.pi / 2) and f == 8
    u, f = _alg([0.0, 0.0, 2.0])
    assert u[2] == pytest.approx(np.pi / 2) and f == reference.CLAMP_GAMMA_DOT == 16
    u, f = _alg([0.0, 0.0, -2.0])
    assert u[2] == pytest.approx(-np.pi / 2) and f == 16
    # exactly at the bound: not clipped, not flagged
    u, f = _alg([10.0, -np.pi / 2, np.pi / 2])
    np.testing.assert_array_equal(u, [10.0, -np.pi / 2, np.pi / 2])
    assert f == 0


def test_algorithm1_combined_and_batched():
    u_raw = np.array([[-25.0, 3.0, 2.0], [-1.0, 0.0, 0.5], [1.0, 1.0, 1.0]])
    v_p = np.array([0.05, 0.05, 5.0])
    gamma = np.array([0.0, 1.5, 0.0])
    keep = u_raw.copy()
    u, flags = reference.algorithm1(u_raw, v_p, gamma, LIMITS, 0.0)
    np.testing.assert_array_equal(u_raw, keep)  # input untouched
    assert np.issubdtype(flags.dtype, np.integer) and flags.shape == (3,)
    np.testing.assert_array_equal(flags, [1 | 8 | 16, 1 | 2, 0])
    np.testing.assert_allclose(u, [[0.0, np.pi / 2, np.pi / 2], [0.0, 0.0, 0.0], [1.0, 1.0, 1.0]])


# ---------------------------------------------------------------------------------------------
# Gain selection (Section III-D)
# ---------------------------------------------------------------------------------------------


def _expected_gains(state, surface, theta_des, zeta_des, xi, n, m, c, kbr, kcr, margin, k_min, floor):
    r0 = np.asarray(state["r_xy"], dtype=float)
    k_a = c / np.maximum(r0, floor)
    g = {"k_a": k_a, "k_b": kbr * k_a, "k_c": kcr * k_a, "k_1": 0.0, "k_2": 0.0, "k_3": 0.0}
    S0 = symbolic_sliding(surface)(state, g, theta_des, zeta_des, xi)
    r_xy_dot0 = (state["v_t"] * np.cos(state["alpha_t"] - state["psi"])
                 - state["v_p"] * np.cos(state["gamma"]) * np.cos(state["alpha_p"] - state["psi"]))
    t_r1 = r0 / (np.abs(r_xy_dot0) + k_a * r0)  # Eq. (tR1)
    out = dict(g)
    for i in range(3):
        out[f"k_{i + 1}"] = np.maximum(margin * m / (m - n) * np.abs(S0[..., i]) ** ((m - n) / m) / t_r1, k_min)
    return out, S0, t_r1


@pytest.mark.parametrize("surface", SURFACES)
def test_select_gains_closed_form(surface):
    rng = np.random.default_rng(99 + SURFACES.index(surface))
    state = random_states(rng, N_SAMPLES)
    args = (surface, 0.7, 1.2, 0.0, 3, 5)
    got = reference.select_gains(state, *args, 1.5, 3.0, 2.0, 1.3, 1e-6, 0.0)
    exp, S0, t_r1 = _expected_gains(state, *args, 1.5, 3.0, 2.0, 1.3, 1e-6, 0.0)
    assert set(got) == set(GAIN_NAMES)
    for name in GAIN_NAMES:
        _assert_close(got[name], np.broadcast_to(exp[name], (N_SAMPLES,)), 1e-10)
    np.testing.assert_allclose(got["k_a"], 1.5 / state["r_xy"], rtol=1e-14)
    # equal convergence times: k_2/k_1 = (|S20|/|S10|)^((m-n)/m), and t_reach_i = t_R1 / margin
    big = np.abs(S0[:, 0]) > 1e-3
    np.testing.assert_allclose((got["k_2"] / got["k_1"])[big],
                               ((np.abs(S0[:, 1]) / np.abs(S0[:, 0])) ** 0.4)[big], rtol=1e-9)
    t_reach = 5 / 2 * np.abs(S0) ** 0.4 / np.stack([got["k_1"], got["k_2"], got["k_3"]], axis=-1)
    ok = np.abs(S0) ** 0.4 * 2.5 / t_r1[:, None] * 1.3 > 1e-6  # not floored
    np.testing.assert_allclose(t_reach[ok], np.broadcast_to((t_r1 / 1.3)[:, None], ok.shape)[ok], rtol=1e-9)


def test_select_gains_floors():
    st = {"r_xy": 2.0, "r_z": -2.0, "psi": 0.1, "v_p": 2.0, "alpha_p": 0.1 + np.pi, "gamma": 0.0,
          "v_t": 0.0, "alpha_t": 0.0, "v_t_dot": 0.0, "alpha_t_dot": 0.0, "alpha_t_ddot": 0.0}
    # r_xy0 below the re-tuning floor: k_a = c / floor
    g = reference.select_gains(st, "phase2", np.pi / 4, np.pi, 0.0, 3, 5, 1.5, 4.0, 5.0, 1.0, 0.01, 3.0)
    assert float(g["k_a"]) == pytest.approx(0.5, rel=1e-15)
    assert float(g["k_b"]) == pytest.approx(2.0, rel=1e-15)
    assert float(g["k_c"]) == pytest.approx(2.5, rel=1e-15)
    # large k_min floors all of k_1, k_2, k_3
    g = reference.select_gains(st, "phase2", np.pi / 4, np.pi, 0.0, 3, 5, 1.5, 4.0, 5.0, 1.0, 100.0, 3.0)
    for name in ("k_1", "k_2", "k_3"):
        assert float(g[name]) == 100.0
    # S30 = 0 exactly (psi = alpha_t + zeta, psi_dot = alpha_t_dot = 0 when V_t = 0 and the UAV flies
    # along the LOS): k_3 is the floor k_min, k_1 and k_2 are not
    st0 = dict(st, psi=np.pi, alpha_p=np.pi)  # UAV flies toward the target along the LOS
    g = reference.select_gains(st0, "phase2", np.pi / 4, np.pi, 0.0, 3, 5, 1.5, 4.0, 5.0, 1.0, 0.01, 3.0)
    s = reference.sliding_variables(st0, g, "phase2", np.pi / 4, np.pi, 0.0)
    assert abs(float(s[2])) < 1e-12
    assert float(g["k_3"]) == 0.01
    assert float(g["k_1"]) > 0.01 and float(g["k_2"]) > 0.01


# ---------------------------------------------------------------------------------------------
# ReferenceGuidance state machine
# ---------------------------------------------------------------------------------------------

BASE = {"r_xy": 20.0, "r_z": -20.0, "psi": 0.0, "v_p": 5.0, "alpha_p": np.pi, "gamma": 0.0, "v_t": 3.0,
        "alpha_t": 0.3, "v_t_dot": 0.0, "alpha_t_dot": 0.1, "alpha_t_ddot": 0.0}
G1 = {"k_a": 0.015, "k_b": 0.045, "k_c": 0.03, "k_1": 0.0914, "k_2": 0.1297, "k_3": 0.0169}
G2 = {"k_a": 0.2, "k_b": 0.6, "k_c": 0.4, "k_1": 0.3542, "k_2": 0.1231, "k_3": 0.2828}
COMMON = dict(theta_des=np.pi / 4, zeta_des=np.pi / 2, xi=0.0, r_switch=7.5, n=3, m=5, limits=LIMITS)
MULTI = dict(c=1.5, kb_over_ka=3.0, kc_over_ka=2.0, k1_margin=1.0, k_min=0.01, stage_shrink_ratio=0.5,
             stage_regrow_m=5.0, r_xy_floor=3.0, final_kb_over_ka=6.0, final_kc_over_ka=8.0)


def _run(guid, ranges):
    return [guid.step(dict(BASE, r_xy=r)) for r in ranges]


def test_guidance_one_phase():
    g = reference.ReferenceGuidance(two_phase=False, multistage=False, gains=G1, **COMMON)
    outs = _run(g, [20.0, 5.0, 2.0])
    assert [o["phase"] for o in outs] == [0, 0, 0]
    assert not any(o["phase_switched"] or o["stage_switched"] for o in outs)
    assert [o["stage"] for o in outs] == [1, 1, 1]
    exp = reference.law(dict(BASE, r_xy=5.0), G1, "one_phase", np.pi / 4, np.pi / 2, 0.0, 3, 5, LIMITS)
    np.testing.assert_allclose(outs[1]["u"], exp["u"], rtol=1e-14)
    np.testing.assert_allclose(outs[1]["sliding"], exp["sliding"], rtol=1e-14)
    assert outs[1]["flags"] == int(exp["flags"])


def test_guidance_two_phase_one_way():
    g = reference.ReferenceGuidance(two_phase=True, multistage=False, gains=G1, gains_phase2=G2, **COMMON)
    ranges = [20.0, 10.0, 7.5, 7.0, 9.0, 30.0]
    outs = _run(g, ranges)
    assert [o["phase"] for o in outs] == [1, 1, 2, 2, 2, 2]
    assert [o["phase_switched"] for o in outs] == [False, False, True, False, False, False]
    assert [o["stage"] for o in outs] == [1] * 6
    assert outs[1]["gains"] == G1 and outs[2]["gains"] == G2 and outs[5]["gains"] == G2
    for o, r in zip(outs, ranges):
        surface = "phase1" if o["phase"] == 1 else "phase2"
        gains = G1 if o["phase"] == 1 else G2
        exp = reference.law(dict(BASE, r_xy=r), gains, surface, np.pi / 4, np.pi / 2, 0.0, 3, 5, LIMITS)
        np.testing.assert_allclose(o["u_raw"], exp["u_raw"], rtol=1e-14)
    # reset starts a new engagement; the first step may already be in phase 2, without a switch
    g.reset()
    outs = _run(g, [5.0, 8.0])
    assert [o["phase"] for o in outs] == [2, 2]
    assert [o["phase_switched"] for o in outs] == [False, False]


def _gains_at(r, surface, kbr=3.0, kcr=2.0):
    return {k: float(v) for k, v in reference.select_gains(
        dict(BASE, r_xy=r), surface, np.pi / 4, np.pi / 2, 0.0, 3, 5, 1.5, kbr, kcr, 1.0, 0.01, 3.0).items()}


def test_guidance_multistage_halving_and_regrowth():
    g = reference.ReferenceGuidance(two_phase=True, multistage=True, **dict(COMMON, r_switch=5.0), **MULTI)
    ranges = [20.0, 10.1, 10.0, 14.9, 15.0, 7.51, 7.5]
    outs = _run(g, ranges)
    assert [o["stage"] for o in outs] == [1, 1, 2, 2, 3, 3, 4]
    assert [o["stage_switched"] for o in outs] == [False, False, True, False, True, False, True]
    assert [o["phase"] for o in outs] == [1] * 7
    assert not any(o["phase_switched"] for o in outs)
    assert outs[0]["gains"] == pytest.approx(_gains_at(20.0, "phase1"), rel=1e-14)
    assert outs[1]["gains"] == outs[0]["gains"]  # unchanged within a stage
    assert outs[2]["gains"] == pytest.approx(_gains_at(10.0, "phase1"), rel=1e-14)
    assert outs[4]["gains"] == pytest.approx(_gains_at(15.0, "phase1"), rel=1e-14)  # regrown by 5 m
    assert outs[5]["gains"] == outs[4]["gains"]  # 7.51 > 0.5 * 15
    assert outs[6]["gains"] == pytest.approx(_gains_at(7.5, "phase1"), rel=1e-14)  # halved from 15
    exp = reference.law(dict(BASE, r_xy=14.9), outs[2]["gains"], "phase1", np.pi / 4, np.pi / 2, 0.0, 3, 5, LIMITS)
    np.testing.assert_allclose(outs[3]["u"], exp["u"], rtol=1e-14)


def test_guidance_multistage_phase_switch_and_final_stage():
    g = reference.ReferenceGuidance(two_phase=True, multistage=True, **COMMON, **MULTI)
    ranges = [20.0, 12.0, 7.5, 5.0, 3.7, 3.0, 2.99, 1.0, 0.3, 7.98, 7.99, 2.0]
    outs = _run(g, ranges)
    phases = [o["phase"] for o in outs]
    stages = [o["stage"] for o in outs]
    switched = [o["stage_switched"] for o in outs]
    assert phases == [1, 1, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2]
    assert [o["phase_switched"] for o in outs] == [False, False, True] + [False] * 9
    # 7.5: phase switch -> stage 2 (r0 = 7.5); 3.7 <= 3.75 halving -> stage 3 (r0 = 3.7);
    # 3.0: neither halved (1.85) nor below the floor; 2.99 < floor -> final stage 4 (r0 = 2.99);
    # 1.0, 0.3: no halving stage in a final stage; 7.98 < 2.99 + 5; 7.99 >= 2.99 + 5 -> stage 5 (not final);
    # 2.0 < floor -> final stage 6.
    assert stages == [1, 1, 2, 2, 3, 3, 4, 4, 4, 4, 5, 6]
    assert switched == [False, False, True, False, True, False, True, False, False, False, True, True]
    assert outs[2]["gains"] == pytest.approx(_gains_at(7.5, "phase2"), rel=1e-14)
    final = _gains_at(2.99, "phase2", kbr=6.0, kcr=8.0)
    assert outs[6]["gains"] == pytest.approx(final, rel=1e-14)
    assert outs[6]["gains"]["k_a"] == pytest.approx(1.5 / 3.0, rel=1e-14)  # floored k_a
    assert outs[6]["gains"]["k_b"] == pytest.approx(6.0 * 0.5, rel=1e-14)
    assert outs[6]["gains"]["k_c"] == pytest.approx(8.0 * 0.5, rel=1e-14)
    assert outs[8]["gains"] == outs[6]["gains"]
    assert outs[10]["gains"] == pytest.approx(_gains_at(7.99, "phase2"), rel=1e-14)
    assert outs[11]["gains"] == pytest.approx(_gains_at(2.0, "phase2", kbr=6.0, kcr=8.0), rel=1e-14)


def test_guidance_multistage_first_step_below_floor():
    g = reference.ReferenceGuidance(two_phase=True, multistage=True, **COMMON, **MULTI)
    outs = _run(g, [2.0, 0.9, 0.4])
    assert [o["stage"] for o in outs] == [1, 1, 1]
    assert [o["phase"] for o in outs] == [2, 2, 2]
    assert not any(o["stage_switched"] or o["phase_switched"] for o in outs)
    assert outs[0]["gains"] == pytest.approx(_gains_at(2.0, "phase2", kbr=6.0, kcr=8.0), rel=1e-14)


# ---------------------------------------------------------------------------------------------
# The compiled core against the same derivation
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("surface", SURFACES)
def test_core_matrices_match_symbolic_derivation(surface):
    import landguide as lg

    enum = {"one_phase": lg.Surface.OnePhase, "phase1": lg.Surface.Phase1, "phase2": lg.Surface.Phase2}[surface]
    rng = np.random.default_rng(4242)
    states = random_states(rng, N_SAMPLES)
    gains = random_gains(rng, 1)
    gains = {k: float(v[0]) for k, v in gains.items()}
    core_gains = lg.Gains(**gains)
    f = symbolic_matrices(surface)
    A_sym, B_sym = f(states, gains, 0.7, 1.1, -0.5, 3, 5)
    for i in range(N_SAMPLES):
        st = lg.EngagementState(**{k: float(states[k][i]) for k in STATE_NAMES})
        params = lg.LawParams(surface=enum, gains=core_gains, theta_des=0.7, zeta_des=1.1, xi=-0.5, n=3, m=5)
        A, B = lg.matrices(st, params)
        _assert_close(A, A_sym[i], 1e-10)
        _assert_close(B, B_sym[i], 1e-10)
