"""The linearised equations of motion derived in SymPy, from Newton–Euler to the state-space form.

Each step after the first takes the previous step's ``Step``; steps 1 to 5 return a ``Step`` of unevaluated
``sympy.Eq``, step 6 a dict:

1. :func:`newton_euler`: the rigid-body equations in body axes (:math:`I_{xy} = I_{yz} = 0`), with the Euler-angle
   kinematics, solved for the rates;
2. :func:`perturb`: every variable as steady value plus perturbation;
3. :func:`small_angle`: :math:`\\cos\\varphi\\approx 1`, :math:`\\sin\\varphi\\approx\\varphi`,
   :math:`\\tan\\varphi\\approx\\varphi` for the perturbation angles;
4. :func:`linearise`: the first-order part in the perturbations;
5. ``wings_level``, ``stability_axes``: straight, wings-level steady flight, :math:`W_s = 0`;
6. :func:`state_space`: forces and moments by the dimensional derivatives, :math:`w = U_s\\alpha`,
   :math:`v = U_s\\beta`; :math:`E\\dot x = A'x + B'u` and :math:`\\dot x = Ax + Bu`.

:func:`derive` runs all the steps (cached); :func:`evaluate` puts the numbers of an
:class:`~flightdyn.aircraft.Aircraft` into any result.  :mod:`flightdyn.rigidbody` compiles the step-1 equations for
the nonlinear model.  All symbols are in :data:`SYMBOLS`; the dimensional derivatives, by their
:mod:`flightdyn.derivatives` key, in :data:`DERIVATIVE_SYMBOLS`.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field, replace
from functools import cached_property, lru_cache
from types import SimpleNamespace

import numpy as np
import sympy as sp

from .aircraft import Aircraft
from .derivatives import UNITS, dimensional_derivatives, stability_inertia
from .notation import derivative_latex

__all__ = [
    "SYMBOLS", "DERIVATIVE_SYMBOLS", "Step", "StateSpaceForm", "Derivation", "newton_euler", "perturb", "small_angle",
    "small_angle_expr", "linearise", "linearise_expr", "tidy", "wings_level", "stability_axes", "wind_axes",
    "force_model", "state_space", "descriptor_form", "derive", "numeric_values", "evaluate", "residual", "is_zero",
    "unit_of", "term_units", "dimensionally_consistent",
]  # fmt: skip


def _sym(name: str, **assumptions) -> sp.Symbol:
    return sp.Symbol(name, real=True, **assumptions)


def _eq(lhs, rhs) -> sp.Eq:
    return sp.Eq(lhs, rhs, evaluate=False)


# ---- Symbols ----
#: The perturbation velocities, rates and angles, by their ``SYMBOLS`` names.
_MOTION = ("u", "v", "w", "p", "q", "r", "phi", "theta", "psi")


def _make_symbols() -> SimpleNamespace:
    s = SimpleNamespace()

    def dot(n):  # \dot{u}, \dot{\Phi}: a Greek name with its backslash
        return _sym(rf"\dot{{{n}}}" if len(n) == 1 else rf"\dot{{\{n}}}")

    def forces(names, suffix, fmt):  # aerodynamic (A) and thrust (T); a moment (L) in calligraphic type
        for f in names:
            for k in "AT":
                setattr(s, f + k + suffix, _sym(fmt.format(rf"\mathcal{{{f}}}" if f in "LMN" else f, k)))

    s.m, s.g = _sym("m", positive=True), _sym("g", positive=True)
    s.Ixx, s.Iyy, s.Izz = (_sym(f"I_{{{a}}}", positive=True) for a in ("xx", "yy", "zz"))
    s.Ixz, s.A1, s.B1, s.eps = _sym("I_{xz}"), _sym("A_1"), _sym("B_1"), _sym(r"\varepsilon")
    # total motion variables and their rates, forces and moments
    s.U, s.V, s.W, s.P, s.Q, s.R = (_sym(n) for n in "UVWPQR")
    s.Phi, s.Theta, s.Psi = _sym("Phi"), _sym("Theta"), _sym("Psi")
    for n in ("U", "V", "W", "P", "Q", "R", "Phi", "Theta", "Psi"):
        setattr(s, n + "dot", dot(n))
    forces("XYZLMN", "", "{}_{}")
    # steady values
    for n in ("U", "V", "W", "P", "Q", "R", "phi", "theta", "psi"):
        setattr(s, n + "s", _sym(f"{n}_s"))
        if len(n) > 1:
            setattr(s, n + "dots", _sym(rf"\dot{{\{n}}}_s"))
    forces("XYZLMN", "s", "({}_{{{}}})_s")
    # perturbations
    for n in _MOTION:
        setattr(s, n, _sym(n))
        setattr(s, n + "dot", dot(n))
    forces("xyzlmn", "", "{}_{}")
    # wind angles, controls, speed; a generic angle for the small-angle identities
    s.alpha, s.beta, s.alphadot, s.betadot = _sym("alpha"), _sym("beta"), dot("alpha"), dot("beta")
    s.de, s.ih, s.da, s.dr = _sym("delta_e"), _sym("i_h"), _sym("delta_a"), _sym("delta_r")
    s.VTAS, s.VTASs, s.dVTAS = _sym("V_{TAS}"), _sym("(V_{TAS})_s"), _sym(r"\Delta V_{TAS}")
    s.varphi, s.varphis = _sym(r"\varphi"), _sym(r"\varphi_s")
    return s


#: Every symbol of the derivation, by a short Python name (``SYMBOLS.Ixz``, ``SYMBOLS.phidots`` for
#: :math:`\dot\phi_s`, ``SYMBOLS.XAs`` for :math:`(X_A)_s`, ``SYMBOLS.xA`` for :math:`x_A`, ...).
SYMBOLS = _make_symbols()
_S = SYMBOLS

#: The dimensional derivatives as symbols, keyed as in :data:`flightdyn.derivatives.UNITS`
#: (``"Zalphadot"`` -> :math:`Z_{\dot\alpha}`, named by :func:`flightdyn.notation.derivative_latex`).
DERIVATIVE_SYMBOLS: Mapping[str, sp.Symbol] = {key: _sym(derivative_latex(key)) for key in UNITS}
_D = DERIVATIVE_SYMBOLS

#: Perturbation variables (the quantities multiplied by epsilon in step 4).
PERTURBATIONS = tuple(
    [getattr(_S, n) for n in _MOTION]
    + [getattr(_S, n + "dot") for n in _MOTION]
    + [getattr(_S, f + k) for f in "xyzlmn" for k in "AT"]
    + [_S.alpha, _S.beta, _S.alphadot, _S.betadot, _S.de, _S.ih, _S.da, _S.dr, _S.dVTAS, _S.varphi]
)

#: Equation keys: the Newton–Euler forms and the solved forms.
NEWTON_KEYS = ("X", "Y", "Z", "L", "M", "N")
SOLVED_KEYS = ("Udot", "Vdot", "Wdot", "Pdot", "Qdot", "Rdot", "Phidot", "Thetadot", "Psidot")


@dataclass(frozen=True)
class Step:
    """One step of the derivation.

    Attributes
    ----------
    name : str
        Short identifier (``"newton_euler"``, ``"perturbed"``, ...).
    equations : dict
        Key -> ``sympy.Eq``: ``"X", "Y", "Z"`` (forces), ``"L", "M", "N"`` (moments), ``"p", "q", "r"`` (body rates
        from the Euler-angle rates) and the solved forms ``"Udot"`` ... ``"Psidot"``, where present.
    steady : dict
        From step 4 on, the equations the steady state satisfies, by the same keys; else empty.
    extra : dict
        Anything else the step produced (vectors, substitution tables).
    """

    name: str
    equations: dict
    steady: dict = field(default_factory=dict)
    extra: dict = field(default_factory=dict)

    def __getitem__(self, key: str) -> sp.Eq:
        return self.equations[key]

    def map(self, func: Callable[[sp.Expr], sp.Expr], name: str) -> Step:
        """A new step with ``func`` applied to both sides of every equation."""
        return Step(name, {k: _eq(func(e.lhs), func(e.rhs)) for k, e in self.equations.items()})


# ---- Step 1: Newton–Euler ----
@lru_cache(maxsize=1)
def newton_euler() -> Step:
    """Step 1: the nonlinear equations of motion in body axes (cached).

    Returns
    -------
    Step
        ``equations``: ``X, Y, Z`` as :math:`m(\\dot U + QW - RV) = X_A + X_T - mg\\sin\\Theta`, ...; ``L, M, N`` as
        :math:`I_{xx}\\dot P - I_{xz}\\dot R + \\dots = \\mathcal L_A + \\mathcal L_T`, ...; ``p, q, r`` as
        :math:`P = \\dot\\Phi - \\dot\\Psi\\sin\\Theta`, ...; and ``Udot`` ... ``Psidot`` solved for the rates.
        ``extra``: ``velocity, omega, inertia, gravity, force, moment, kinematic, kinematic_inverse`` and
        ``earth_velocity`` (the body velocity in earth axes, north, east, down).  Earth to body axes is
        :math:`R_1(\\Phi) R_2(\\Theta) R_3(\\Psi)`.
    """
    s = _S
    vel, om = sp.Matrix([s.U, s.V, s.W]), sp.Matrix([s.P, s.Q, s.R])
    veldot, omdot = sp.Matrix([s.Udot, s.Vdot, s.Wdot]), sp.Matrix([s.Pdot, s.Qdot, s.Rdot])
    inertia = sp.Matrix([[s.Ixx, 0, -s.Ixz], [0, s.Iyy, 0], [-s.Ixz, 0, s.Izz]])
    # R_1, R_2, R_3: the rotations of the axes, SymPy's rot_axis1 to rot_axis3
    earth_to_body = sp.rot_axis1(s.Phi) * sp.rot_axis2(s.Theta) * sp.rot_axis3(s.Psi)
    gravity = earth_to_body * sp.Matrix([0, 0, s.g])
    force = sp.Matrix([s.XA + s.XT, s.YA + s.YT, s.ZA + s.ZT])
    moment = sp.Matrix([s.LA + s.LT, s.MA + s.MT, s.NA + s.NT])

    trans_lhs, trans_rhs = s.m * (veldot + om.cross(vel)), force + s.m * gravity
    gyro = om.cross(inertia * om)
    rot_lhs = inertia * omdot + gyro
    eqs = {k: _eq(sp.expand(trans_lhs[i]), trans_rhs[i]) for i, k in enumerate("XYZ")}
    for i, k in enumerate("LMN"):
        eqs[k] = _eq(sp.collect(sp.expand(rot_lhs[i]), [s.Pdot, s.Qdot, s.Rdot]), moment[i])

    # body rates from the Euler-angle rates, and the inverse
    eul = sp.Matrix([s.Phidot, s.Thetadot, s.Psidot])
    om_euler = sp.Matrix([s.Phidot, 0, 0]) + sp.rot_axis1(s.Phi) * sp.Matrix([0, s.Thetadot, 0])
    om_euler += sp.rot_axis1(s.Phi) * sp.rot_axis2(s.Theta) * sp.Matrix([0, 0, s.Psidot])
    for i, k in enumerate("pqr"):
        eqs[k] = _eq(om[i], om_euler[i])
    kin = om_euler.jacobian(eul)
    # inverse by the adjugate; sin/cos of Theta written as tan
    det = sp.trigsimp(kin.det())
    kin_inv = (kin.adjugate() / det).applyfunc(
        lambda e: sp.trigsimp(e).subs(sp.sin(s.Theta), sp.tan(s.Theta) * sp.cos(s.Theta))
    )

    # solved forms
    for i, k in enumerate(("Udot", "Vdot", "Wdot")):
        eqs[k] = _eq(veldot[i], force[i] / s.m + gravity[i] - om.cross(vel)[i])
    rhs = moment - gyro
    block = sp.Matrix([[s.Ixx, -s.Ixz], [-s.Ixz, s.Izz]])
    det = sp.expand(block.det())
    lr = block.adjugate() * sp.Matrix([rhs[0], rhs[2]])
    eqs["Pdot"] = _eq(s.Pdot, sp.Mul(sp.Pow(det, -1), lr[0], evaluate=False))
    eqs["Qdot"] = _eq(s.Qdot, rhs[1] / s.Iyy)
    eqs["Rdot"] = _eq(s.Rdot, sp.Mul(sp.Pow(det, -1), lr[1], evaluate=False))
    euler_rates = kin_inv * om
    for i, k in enumerate(("Phidot", "Thetadot", "Psidot")):
        eqs[k] = _eq(eul[i], sp.expand(euler_rates[i]))
    extra = dict(velocity=vel, omega=om, inertia=inertia, gravity=gravity, force=force, moment=moment, kinematic=kin)
    extra.update(kinematic_inverse=kin_inv, earth_velocity=(earth_to_body.T * vel).applyfunc(sp.expand))
    return Step("newton_euler", eqs, extra=extra)


# ---- Step 2: steady + perturbed ----
def perturbation_substitutions() -> dict:
    """The substitutions of step 2, total = steady + perturbation: :math:`U = U_s + u`, :math:`\\dot U = \\dot u`,
    :math:`\\Phi = \\phi_s + \\phi`, :math:`\\dot\\Phi = \\dot\\phi_s + \\dot\\phi`, forces and moments likewise."""
    s = _S
    sub = {}
    for big, small in zip("UVWPQR", "uvwpqr"):
        sub[getattr(s, big)] = getattr(s, big + "s") + getattr(s, small)
        sub[getattr(s, big + "dot")] = getattr(s, small + "dot")
    for big, small in zip(("Phi", "Theta", "Psi"), ("phi", "theta", "psi")):
        sub[getattr(s, big)] = getattr(s, small + "s") + getattr(s, small)
        sub[getattr(s, big + "dot")] = getattr(s, small + "dots") + getattr(s, small + "dot")
    for f in "XYZLMN":
        for k in "AT":
            sub[getattr(s, f + k)] = getattr(s, f + k + "s") + getattr(s, f.lower() + k)
    return sub


def perturb(step: Step) -> Step:
    """Step 2: write every variable of ``step`` as steady value plus perturbation."""
    sub = perturbation_substitutions()
    return replace(step.map(lambda e: e.xreplace(sub), "perturbed"), extra={"substitutions": sub})


# ---- Step 3: small angles ----
_ANGLES = (_S.phi, _S.theta, _S.psi, _S.varphi, _S.alpha, _S.beta)


def small_angle_expr(expr: sp.Expr, angles=_ANGLES) -> sp.Expr:
    """Expand the trigonometric functions of ``steady + perturbation`` and apply :math:`\\cos\\varphi\\approx 1`,
    :math:`\\sin\\varphi\\approx\\varphi`, :math:`\\tan\\varphi\\approx\\varphi` to the perturbation angles."""
    angles = tuple(angles)

    def has_angle(e):
        trig = isinstance(e, (sp.sin, sp.cos, sp.tan))
        return trig and e.args[0].is_Add and any(a in e.args[0].free_symbols for a in angles)

    expr = expr.replace(has_angle, sp.expand_trig)
    approx = {f(a): v for a in angles for f, v in ((sp.sin, a), (sp.cos, sp.Integer(1)), (sp.tan, a))}
    return expr.xreplace(approx)


def small_angle(step: Step) -> Step:
    """Step 3: the small-angle approximations of the perturbations; ``extra["identities"]`` holds the three
    identities applied to a generic angle :math:`\\varphi_s + \\varphi`."""
    out = step.map(small_angle_expr, "small_angle")
    a = _S.varphis + _S.varphi
    identities = {f.__name__: _eq(f(a), small_angle_expr(f(a))) for f in (sp.sin, sp.cos, sp.tan)}
    return replace(out, extra={"identities": identities})


# ---- Step 4: linearisation with a bookkeeping parameter ----
_EPS_SUB = {x: _S.eps * x for x in PERTURBATIONS}

#: Variables by which linear equations are collected for display.
_COLLECT = [getattr(_S, n + "dot") for n in (*_MOTION, "alpha", "beta")] + [
    getattr(_S, n) for n in (*_MOTION, "alpha", "beta", "de", "ih", "da", "dr")
]


def tidy(expr: sp.Expr) -> sp.Expr:
    """A linear expression collected by the motion variables, each coefficient tidied (``1 + tan²`` as ``1/cos²``)."""
    out = []
    for var, coeff in sp.collect(sp.expand(expr), _COLLECT, evaluate=False).items():
        for t in coeff.atoms(sp.tan):  # 1 + tan**2 from linearising tan: 1/cos**2
            coeff = sp.expand(coeff.subs(t**2, 1 / sp.cos(t.args[0]) ** 2 - 1))
        out.append(sp.factor_terms(coeff) * var)
    return sp.Add(*out)


def linearise_expr(expr: sp.Expr, order: int = 1) -> sp.Expr:
    """The ``order``-th power of epsilon in ``expr`` with every perturbation multiplied by epsilon (``order=0``: the
    steady part)."""
    scaled = expr.xreplace(_EPS_SUB)
    if order == 0:
        return scaled.subs(_S.eps, 0)
    return sp.diff(scaled, _S.eps, order).subs(_S.eps, 0) / math.factorial(order)


def linearise(step: Step) -> Step:
    """Step 4: the first-order part of every equation (``equations``); the zeroth-order part, which the steady state
    satisfies, goes to ``steady``."""
    eqs, steady = {}, {}
    for k, e in step.equations.items():
        steady[k] = _eq(linearise_expr(e.lhs, 0), linearise_expr(e.rhs, 0))
        eqs[k] = _eq(tidy(linearise_expr(e.lhs)), tidy(linearise_expr(e.rhs)))
    return Step("linear", eqs, steady=steady)


# ---- Step 5: wings-level straight flight, stability axes ----
#: Straight, wings-level steady flight.
WINGS_LEVEL = {_S.Vs: 0, _S.phis: 0, _S.Ps: 0, _S.Qs: 0, _S.Rs: 0, _S.phidots: 0, _S.thetadots: 0, _S.psidots: 0}
#: Stability axes: x along the steady velocity.
STABILITY_AXES = {_S.Ws: 0}

LONGITUDINAL_VARIABLES = frozenset(
    [_S.u, _S.w, _S.q, _S.theta, _S.udot, _S.wdot, _S.qdot, _S.thetadot, _S.xA, _S.xT, _S.zA, _S.zT, _S.mA, _S.mT]
)
LATERAL_VARIABLES = frozenset(
    getattr(_S, n) for n in "v p r phi psi vdot pdot rdot phidot psidot yA yT lA lT nA nT".split()
)


def _substituted(step: Step, sub: dict, name: str) -> Step:
    """``step`` with ``sub`` in every equation (tidied) and every steady equation."""
    out = step.map(lambda e: tidy(e.xreplace(sub)), name)
    return replace(out, steady={k: _eq(e.lhs.xreplace(sub), e.rhs.xreplace(sub)) for k, e in step.steady.items()})


def wings_level(step: Step) -> Step:
    """Step 5a: straight, wings-level steady flight (``WINGS_LEVEL``)."""
    return _substituted(step, WINGS_LEVEL, "wings_level")


def stability_axes(step: Step) -> Step:
    """Step 5b: stability axes, :math:`W_s = 0` (``STABILITY_AXES``)."""
    return _substituted(step, STABILITY_AXES, "stability_axes")


# ---- Step 6: dimensional derivatives and the state-space form ----
def wind_axes() -> dict:
    """Linearised stability-axis velocity components in terms of speed, α and β.

    Returns the equations ``{"U_s", "u", "v", "w"}``: :math:`U_s = (V_{TAS})_s`, :math:`u = \\Delta V_{TAS}`,
    :math:`v = (V_{TAS})_s\\beta`, :math:`w = (V_{TAS})_s\\alpha`.
    """
    s = _S
    vt, cb = s.VTASs + s.dVTAS, sp.cos(s.beta)
    comps = {"u": vt * sp.cos(s.alpha) * cb, "v": vt * sp.sin(s.beta), "w": vt * sp.sin(s.alpha) * cb}
    out = {"U_s": _eq(s.Us, linearise_expr(comps["u"], 0))}
    return out | {k: _eq(getattr(s, k), linearise_expr(c, 1)) for k, c in comps.items()}


def force_model() -> dict:
    """Perturbation symbol -> its expression in the dimensional derivatives.

    Force derivatives are per unit mass, moment derivatives per unit inertia of their axis:
    :math:`x_A = m(X_u u + X_\\alpha\\alpha + \\dots)`, :math:`l_A = I_{xx}(L_\\beta\\beta + \\dots)`;
    :math:`x_T = mX_{T_u}u`, :math:`m_T = I_{yy}(M_{T_u}u + M_{T_\\alpha}\\alpha)`,
    :math:`n_T = I_{zz}N_{T_\\beta}\\beta`, the other thrust terms zero.
    """
    s, d = _S, _D

    def lin(prefix, terms):  # the derivatives prefix + key that the data have, times their variables
        return sp.Add(*[d[prefix + key] * getattr(s, key) for key in terms if prefix + key in d])

    lon, lat = ("u", "alpha", "alphadot", "q", "de", "ih"), ("beta", "p", "r", "da", "dr")
    return {
        s.xA: s.m * lin("X", lon),
        s.zA: s.m * lin("Z", lon),
        s.mA: s.Iyy * lin("M", lon),
        s.xT: s.m * d["XTu"] * s.u,
        s.zT: sp.Integer(0),
        s.mT: s.Iyy * (d["MTu"] * s.u + d["MTalpha"] * s.alpha),
        s.yA: s.m * lin("Y", lat),
        s.lA: s.Ixx * lin("L", lat),
        s.nA: s.Izz * lin("N", lat),
        s.yT: sp.Integer(0),
        s.lT: sp.Integer(0),
        s.nT: s.Izz * d["NTbeta"] * s.beta,
    }


@dataclass(frozen=True)
class StateSpaceForm:
    """One set of linear equations and its state-space matrices.

    Attributes
    ----------
    name : str
        ``"longitudinal"`` or ``"lateral"``.
    equations : dict
        Key -> ``sympy.Eq``, the scalar equations in the order of the states.
    states, inputs : tuple of sympy.Symbol
    state_names, input_names : tuple of str
        The names used by :mod:`flightdyn.linear` (``"alpha"``, ``"de"``, ...).
    E, A_prime, B_prime : sympy.ImmutableMatrix
        The descriptor form :math:`E\\dot x = A'x + B'u`.
    A, B : sympy.ImmutableMatrix
        :math:`A = E^{-1}A'`, :math:`B = E^{-1}B'`.
    """

    name: str
    equations: dict
    states: tuple
    inputs: tuple
    state_names: tuple
    input_names: tuple
    E: sp.ImmutableMatrix
    A_prime: sp.ImmutableMatrix
    B_prime: sp.ImmutableMatrix
    A: sp.ImmutableMatrix
    B: sp.ImmutableMatrix

    @property
    def rates(self) -> tuple:
        """The symbols of the state derivatives, in state order."""
        return tuple(_RATE[x] for x in self.states)

    def drop(self, state: str) -> StateSpaceForm:
        """The same model without ``state`` (e.g. ``"psi"``); ``ValueError`` if another state depends on it."""
        i = self.state_names.index(state)
        keep = [k for k in range(len(self.states)) if k != i]
        if any(self.A[k, i] != 0 for k in keep):
            raise ValueError(f"other states depend on {state}: it cannot be dropped")
        key = list(self.equations)[i]
        equations = {k: v for k, v in self.equations.items() if k != key}
        states, names = (tuple(x[k] for k in keep) for x in (self.states, self.state_names))
        mats = {}
        for m in ("E", "A_prime", "B_prime", "A", "B"):  # B and B_prime keep all their columns (the inputs)
            M = getattr(self, m)
            mats[m] = sp.ImmutableMatrix(M.extract(keep, list(range(M.shape[1])) if m[0] == "B" else keep))
        return replace(self, equations=equations, states=states, state_names=names, **mats)


_RATE = {getattr(_S, n): getattr(_S, n + "dot") for n in ("u", "alpha", "q", "theta", "beta", "p", "r", "phi", "psi")}


def _grouped(e):
    """A sum of fractions, terms with the same denominator combined."""
    groups: dict = {}
    for term in sp.Add.make_args(sp.expand(e)):
        num, den = sp.fraction(term)
        groups.setdefault(den, []).append(num)
    return sp.Add(*[sp.factor_terms(sp.Add(*nums)) / den for den, nums in groups.items()])


def _one_fraction(e):
    """One fraction with a denominator of positive leading sign."""
    num, den = sp.fraction(sp.cancel(sp.together(e)))
    if sp.expand(den).as_coeff_Add()[0] < 0:
        num, den = -num, -den
    num, den = sp.factor_terms(sp.expand(num)), sp.expand(den)
    return num if den == 1 else num / den


def descriptor_form(name, equations, states, inputs, state_names, input_names, tidy=None):
    """Build a :class:`StateSpaceForm` from linear equations.

    Parameters
    ----------
    name : str
    equations : dict
        Key -> ``sympy.Eq``, one per state, linear in the states, their rates and the inputs.
    states, inputs : sequence of sympy.Symbol
    state_names, input_names : sequence of str
    tidy : callable, optional
        Applied to each entry of A and B (default: like denominators combined).

    Returns
    -------
    StateSpaceForm
        :math:`E` is the Jacobian of ``lhs - rhs`` by the rates, :math:`A'` and :math:`B'` minus its Jacobians by the
        states and inputs.

    Raises
    ------
    ValueError
        If the equations are not linear in the states, their rates and the inputs, or if :math:`E` is singular (the
        rates cannot be solved for).
    """
    tidy = tidy or _grouped
    rates = [_RATE[x] for x in states]
    res = sp.Matrix([residual(e) for e in equations.values()])
    E, Ap, Bp = res.jacobian(rates), -res.jacobian(states), -res.jacobian(inputs)
    check = sp.expand(res - (E * sp.Matrix(rates) - Ap * sp.Matrix(states) - Bp * sp.Matrix(inputs)))
    if any(c != 0 for c in check):
        raise ValueError(f"{name}: the equations are not linear in the states and inputs")
    Einv = E.inv()
    A, B = (Einv * Ap).applyfunc(tidy), (Einv * Bp).applyfunc(tidy)
    matrices = map(sp.ImmutableMatrix, (E, Ap, Bp, A, B))
    return StateSpaceForm(name, equations, *map(tuple, (states, inputs, state_names, input_names)), *matrices)


def state_space(step: Step) -> dict:
    """Step 6: the perturbed forces by the derivatives; the state-space forms.

    Parameters
    ----------
    step : Step
        The result of :func:`stability_axes` (wings level, :math:`W_s = 0`).

    Returns
    -------
    dict
        ``"equations"``: the scalar equations (forces divided by :math:`m`, moments by the inertia of their axis,
        :math:`A_1 = I_{xz}/I_{xx}`, :math:`B_1 = I_{xz}/I_{zz}`, kinematics solved for the Euler rates);
        ``"longitudinal"``, ``"lateral"``: :class:`StateSpaceForm` (the lateral one with the heading ψ);
        ``"substitutions"``; ``"wind_axes"`` (``wind_axes``).
    """
    s = _S
    wind = wind_axes()
    sub = force_model() | {getattr(s, k): wind[k].rhs.subs(s.VTASs, s.Us) for k in "wv"}
    sub |= {s.wdot: s.Us * s.alphadot, s.vdot: s.Us * s.betadot}
    eqs = {}
    norm = {"X": s.m, "Y": s.m, "Z": s.m, "L": s.Ixx, "M": s.Iyy, "N": s.Izz}
    ixz = {"L": s.A1 * s.Ixx, "N": s.B1 * s.Izz}
    for k in NEWTON_KEYS:
        lhs, rhs = (sp.expand(side.xreplace(sub) / norm[k]) for side in (step[k].lhs, step[k].rhs))
        if k in ixz:
            lhs, rhs = lhs.subs(s.Ixz, ixz[k]), rhs.subs(s.Ixz, ixz[k])
        eqs[k] = _eq(tidy(lhs), tidy(rhs))
    # kinematics solved for the Euler rates
    kin = sp.solve([residual(step[k]) for k in "pqr"], [s.phidot, s.thetadot, s.psidot], dict=True)[0]
    for k, var in (("theta", s.thetadot), ("phi", s.phidot), ("psi", s.psidot)):
        eqs[k] = _eq(var, tidy(sp.expand(sp.trigsimp(kin[var]))))

    def form(name, keys, states, inputs, tidy):
        symbols = [tuple(getattr(s, n) for n in names) for names in (states, inputs)]
        return descriptor_form(name, {k: eqs[k] for k in keys}, *symbols, states, inputs, tidy)

    lon = form("longitudinal", ("X", "Z", "M", "theta"), ("u", "alpha", "q", "theta"), ("de", "ih"), _grouped)
    lat = form("lateral", ("Y", "L", "N", "phi", "psi"), ("beta", "p", "r", "phi", "psi"), ("da", "dr"), _one_fraction)
    return {"equations": eqs, "longitudinal": lon, "lateral": lat, "substitutions": sub, "wind_axes": wind}


# ---- The whole derivation ----
@dataclass(frozen=True)
class Derivation:
    """The result of :func:`derive`: every step and the two state-space forms.

    Attributes
    ----------
    newton_euler, perturbed, small_angle, linear, wings_level, stability_axes : Step
        Steps 1 to 5.
    final : dict
        Key -> ``sympy.Eq``: the linear equations with the derivatives (step 6).
    longitudinal : StateSpaceForm
        States :math:`[u, \\alpha, q, \\theta]`, inputs :math:`[\\delta_e, i_h]`.
    lateral : StateSpaceForm
        States :math:`[\\beta, p, r, \\phi, \\psi]`, inputs :math:`[\\delta_a, \\delta_r]`; ``lateral.drop("psi")``
        the four-state model.
    force_model, wind_axes : dict
        The substitutions of step 6.
    """

    newton_euler: Step
    perturbed: Step
    small_angle: Step
    linear: Step
    wings_level: Step
    stability_axes: Step
    final: dict
    longitudinal: StateSpaceForm
    lateral: StateSpaceForm
    force_model: dict
    wind_axes: dict

    @cached_property
    def direct_linear(self) -> Step:
        """Step 4 applied to step 2 without step 3 (equal to ``linear``), computed on first use."""
        return linearise(self.perturbed)

    @property
    def steps(self) -> tuple:
        """Steps 1 to 5 in order."""
        return (self.newton_euler, self.perturbed, self.small_angle, self.linear, self.wings_level, self.stability_axes)


@lru_cache(maxsize=1)
def derive() -> Derivation:
    """Run the whole derivation (cached: later calls return the same object).

    Returns
    -------
    Derivation

    Examples
    --------
    >>> from flightdyn.derivation import derive, SYMBOLS as s
    >>> d = derive()
    >>> d.longitudinal.A[0, 3]
    -g*cos(theta_s)
    """
    steps = [newton_euler()]
    for f in (perturb, small_angle, linearise, wings_level, stability_axes):
        steps.append(f(steps[-1]))
    ss = state_space(steps[-1])
    return Derivation(*steps, ss["equations"], ss["longitudinal"], ss["lateral"], force_model(), ss["wind_axes"])


# ---- Comparing equations ----
def residual(eq: sp.Eq) -> sp.Expr:
    """``lhs - rhs`` of an equation."""
    return eq.lhs - eq.rhs


def is_zero(expr: sp.Expr) -> bool:
    """True if ``expr`` simplifies to zero (rational, then trigonometric).

    Zero is only concluded symbolically; a numerical test at sample points rules out non-zero first.
    """
    expr = sp.expand(expr)
    if expr == 0:
        return True
    # clearly non-zero at one of two fixed sample points: not zero (a value near zero proves nothing)
    syms = sorted(expr.free_symbols, key=lambda x: x.name)
    for k in range(2):
        point = {x: sp.Rational(3 + 2 * k, 7) + sp.Rational(i % 11, 13) for i, x in enumerate(syms)}
        try:
            value = complex(expr.xreplace(point).evalf(30))
        except (TypeError, ValueError, ZeroDivisionError):
            break
        if value != value or abs(value) == float("inf"):
            break
        if abs(value) > 1e-20:
            return False
    expr = expr.replace(sp.tan, lambda a: sp.sin(a) / sp.cos(a))
    num = sp.expand(sp.numer(sp.together(expr)))
    if num != 0:
        num = sp.expand(sp.expand_trig(num))
    return num == 0 or sp.simplify(num) == 0


# ---- Dimensions ----
def _units() -> dict:
    s = _S
    kg, m_, sec = sp.symbols("kg m s", positive=True)
    speed, acc, rate, rate_dot = m_ / sec, m_ / sec**2, 1 / sec, 1 / sec**2
    force, moment, inertia = kg * m_ / sec**2, kg * m_**2 / sec**2, kg * m_**2
    u = {s.m: kg, s.g: acc, s.Ixx: inertia, s.Iyy: inertia, s.Izz: inertia, s.Ixz: inertia}
    u |= {s.A1: 1, s.B1: 1, s.eps: 1, s.VTAS: speed, s.VTASs: speed, s.dVTAS: speed}
    for names, unit, unit_dot in (("UVW", speed, acc), ("PQR", rate, rate_dot)):
        for n in names:
            u[getattr(s, n)] = u[getattr(s, n + "s")] = u[getattr(s, n.lower())] = unit
            u[getattr(s, n + "dot")] = u[getattr(s, n.lower() + "dot")] = unit_dot
    for big, small in (("Phi", "phi"), ("Theta", "theta"), ("Psi", "psi")):
        u[getattr(s, big)] = u[getattr(s, small)] = u[getattr(s, small + "s")] = 1
        u[getattr(s, big + "dot")] = u[getattr(s, small + "dot")] = u[getattr(s, small + "dots")] = rate
    for names, unit in (("XYZ", force), ("LMN", moment)):
        for f in names:
            for k in "AT":
                u[getattr(s, f + k)] = u[getattr(s, f + k + "s")] = u[getattr(s, f.lower() + k)] = unit
    u |= dict.fromkeys((s.alpha, s.beta, s.de, s.ih, s.da, s.dr, s.varphi, s.varphis), 1)
    u[s.alphadot] = u[s.betadot] = rate
    loc = {"m": m_, "s": sec}
    return u | {_D[k]: sp.sympify(t.replace("^", "**").replace(" ", "*"), locals=loc) for k, t in UNITS.items()}


_UNITS = _units()


def _unit(expr: sp.Expr):
    """``(unit, consistent)`` of an expression, recursively."""
    if expr.is_Number:
        return sp.Integer(1), True
    if expr.is_Symbol:
        if expr not in _UNITS:
            raise KeyError(f"no unit known for {expr}")
        return sp.sympify(_UNITS[expr]), True
    if isinstance(expr, sp.Function):  # sin, cos, tan of angles
        return sp.Integer(1), all(_unit(a)[1] and _unit(a)[0] == 1 for a in expr.args)
    if expr.is_Pow:
        u, ok = _unit(expr.base)
        return u**expr.exp, ok and _unit(expr.exp)[0] == 1
    if expr.is_Mul:
        u, ok = sp.Integer(1), True
        for f in expr.args:
            fu, fok = _unit(f)
            u, ok = u * fu, ok and fok
        return u, ok
    if expr.is_Add:
        units = [_unit(a) for a in expr.args]
        first = units[0][0]
        return first, all(o for _, o in units) and all(u / first == 1 for u, _ in units)
    raise TypeError(f"cannot find the unit of {expr!r}")


def unit_of(term: sp.Expr) -> sp.Expr:
    """SI unit of a term, as a monomial in the symbols ``kg, m, s``.

    Numbers and functions (sin, cos, tan) count as 1; a sum inside a term has the unit of its first addend (see
    :func:`dimensionally_consistent`).
    """
    return _unit(term)[0]


def term_units(eq: sp.Eq) -> list:
    """``(term, unit)`` for every term of ``lhs - rhs`` (expanded)."""
    return [(t, unit_of(t)) for t in sp.Add.make_args(sp.expand(residual(eq))) if t != 0]


def dimensionally_consistent(eq: sp.Eq) -> bool:
    """True if every term of the equation has the same SI unit, and so has every addend of every sum inside a term
    (a denominator, say)."""
    found = [_unit(t) for t in sp.Add.make_args(sp.expand(residual(eq))) if t != 0]
    return all(ok for _, ok in found) and len({str(u) for u, _ in found}) <= 1


# ---- Numbers ----
def numeric_values(aircraft: Aircraft) -> dict:
    """Symbol -> float for one aircraft (SI; inertias in stability axes).

    :math:`U_s = (V_{TAS})_s = V_{TAS}` the speed ``V``, :math:`\\theta_s` the flight-path angle ``gamma``,
    :math:`W_s = 0`, :math:`A_1 = I_{xz}/I_{xx}`, :math:`B_1 = I_{xz}/I_{zz}`; the derivatives from
    :func:`flightdyn.derivatives.dimensional_derivatives`.
    """
    s = _S
    d = dimensional_derivatives(aircraft)
    inertia = stability_inertia(aircraft)
    return {
        **{_D[k]: float(v) for k, v in d.items()},
        s.m: float(aircraft.m),
        s.g: float(aircraft.g),
        **dict.fromkeys((s.Us, s.VTASs, s.VTAS), float(aircraft.V)),
        s.Ws: 0.0,
        s.thetas: float(aircraft.theta1),
        **{getattr(s, k): float(inertia[k]) for k in ("Ixx", "Iyy", "Izz", "Ixz")},
        s.A1: float(inertia["Ixz"] / inertia["Ixx"]),
        s.B1: float(inertia["Ixz"] / inertia["Izz"]),
    }


@lru_cache(maxsize=64)
def _lambdified(matrix: sp.ImmutableMatrix):
    syms = sorted(matrix.free_symbols, key=lambda x: x.name)
    return syms, sp.lambdify(syms, matrix.tolist(), modules="math")


def evaluate(obj, aircraft: Aircraft):
    """Put the numbers of ``aircraft`` into a result of the derivation.

    Parameters
    ----------
    obj : sympy Matrix or expression, StateSpaceForm or Derivation
    aircraft : Aircraft

    Returns
    -------
    numpy.ndarray, float, SimpleNamespace or dict
        A matrix gives an array, an expression a float; a :class:`StateSpaceForm` a namespace with arrays
        ``E, A_prime, B_prime, A, B`` and the names ``states, inputs``; a :class:`Derivation`
        ``{"longitudinal": ..., "lateral": ...}`` of such namespaces.

    Raises
    ------
    ValueError
        If a symbol has no value (e.g. a steady rate of the steps before ``wings_level``).
    """
    if isinstance(obj, Derivation):
        return {"longitudinal": evaluate(obj.longitudinal, aircraft), "lateral": evaluate(obj.lateral, aircraft)}
    if isinstance(obj, StateSpaceForm):
        arrays = {k: evaluate(getattr(obj, k), aircraft) for k in ("E", "A_prime", "B_prime", "A", "B")}
        return SimpleNamespace(**arrays, states=obj.state_names, inputs=obj.input_names)
    vals = numeric_values(aircraft)
    if isinstance(obj, sp.MatrixBase):
        syms, f = _lambdified(sp.ImmutableMatrix(obj))
        missing = [x for x in syms if x not in vals]
        if missing:
            raise ValueError(f"no value for {missing}")
        return np.array(f(*[vals[x] for x in syms]), dtype=float)
    expr = sp.sympify(obj)
    missing = [x for x in expr.free_symbols if x not in vals]
    if missing:
        raise ValueError(f"no value for {sorted(missing, key=str)}")
    return float(expr.xreplace({k: sp.Float(v, 17) for k, v in vals.items()}))
