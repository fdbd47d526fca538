"""The thesis's Appendix C as printed, transcribed into SymPy, and its errata.

Every displayed equation of Appendix C is here, in the symbols of
:mod:`flightdyn.derivation`, written as printed (``tg`` is ``tan``; the
thesis's :math:`(V_{TAS})_s` and :math:`V_{TAS}` are kept apart, as printed).
:func:`comparisons` sets each beside its derived counterpart and says
whether they agree; :data:`ERRATA` lists the disagreements, each with its
cause.

Equation keys are ``"section.name"``; the sections follow the text:
``nonlinear`` (the perturbed nonlinear equations), ``small_angle`` (the
approximations and identities), ``linear`` (the linearised translational,
rotational and kinematic sets), ``wings_level`` (the same after the
wings-level assumption), ``substitution`` (the substitutions stated in the
prose of the last part) and ``longitudinal`` / ``lateral`` (the final sets
with the dimensional derivatives).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp

from flightdyn import derivation as dv
from flightdyn.derivation import DERIVATIVE_SYMBOLS as D
from flightdyn.derivation import SYMBOLS as S

from .errata import ERRATA as _ALL_ERRATA
from .errata import Erratum
from .errata import erratum as _erratum

__all__ = [
    "PrintedEquation",
    "Comparison",
    "Erratum",
    "printed_equations",
    "printed_substitutions",
    "printed_wings_level",
    "derived_counterpart",
    "compare",
    "comparisons",
    "ERRATA",
    "erratum",
    "printed_model",
    "model_with",
]


@dataclass(frozen=True)
class PrintedEquation:
    """One displayed equation of Appendix C.

    Attributes
    ----------
    key : str
        ``"section.name"``.
    section : str
    description : str
        Which equation this is, in words.
    equation : sympy.Eq
        As printed (relation written as ``Eq`` even where the text has ≈).
    """

    key: str
    section: str
    description: str
    equation: sp.Eq


def _e(lhs, rhs):
    return sp.Eq(lhs, rhs, evaluate=False)


def _printed() -> list:
    s, d = S, D
    m, g = s.m, s.g
    Ixx, Iyy, Izz, Ixz = s.Ixx, s.Iyy, s.Izz, s.Ixz
    Us, Vs, Ws, Ps, Qs, Rs = s.Us, s.Vs, s.Ws, s.Ps, s.Qs, s.Rs
    phs, ths = s.phis, s.thetas
    u, v, w, p, q, r = s.u, s.v, s.w, s.p, s.q, s.r
    ph, th = s.phi, s.theta
    sin, cos, tg = sp.sin, sp.cos, sp.tan
    out = []

    def add(section, name, description, lhs, rhs):
        out.append(PrintedEquation(f"{section}.{name}", section, description, _e(lhs, rhs)))

    # -- the nonlinear equations after the steady + perturbed substitution --
    sec = "nonlinear"
    add(
        sec,
        "udot",
        "x force equation",
        s.udot,
        (1 / m) * (s.XAs + s.xA + s.XTs + s.xT) - (Ws + w) * (Qs + q) + (Vs + v) * (Rs + r) - g * sin(ths + th),
    )
    add(
        sec,
        "vdot",
        "y force equation",
        s.vdot,
        (1 / m) * (s.YAs + s.yA + s.YTs + s.yT)
        - (Us + u) * (Rs + r)
        + (Ws + w) * (Ps + p)
        + g * cos(ths + th) * sin(phs + ph),
    )
    add(
        sec,
        "wdot",
        "z force equation",
        s.wdot,
        (1 / m) * (s.ZAs + s.zA + s.ZTs + s.zT)
        - (Vs + v) * (Ps + p)
        + (Us + u) * (Qs + q)
        + g * cos(ths + th) * cos(phs + ph),
    )
    L = s.LAs + s.lA + s.LTs + s.lT
    M = s.MAs + s.mA + s.MTs + s.mT
    N = s.NAs + s.nA + s.NTs + s.nT
    det = Ixx * Izz - Ixz**2
    add(
        sec,
        "pdot",
        "rolling moment equation, solved for the roll acceleration",
        s.pdot,
        (1 / det)
        * (
            Izz * (L - (Qs + q) * (Rs + r) * (Izz - Iyy) + Ixz * (Ps + p) * (Qs + q))
            + Ixz * (N - (Ps + p) * (Qs + q) * (Iyy - Ixx) - Ixz * (Qs + q) * (Rs + r))
        ),
    )
    add(
        sec,
        "qdot",
        "pitching moment equation",
        s.qdot,
        (1 / Iyy) * (M - (Rs + r) * (Ps + p) * (Ixx - Izz) - Ixz * ((Ps + p) ** 2 - (Rs + r) ** 2)),
    )
    add(
        sec,
        "rdot",
        "yawing moment equation, solved for the yaw acceleration",
        s.rdot,
        (1 / det)
        * (
            Ixz * (L - (Rs + r) * (Qs + q) * (Izz - Iyy) + Ixz * (Ps + p) * (Qs + q))
            + Ixx * (N - (Ps + p) * (Qs + q) * (Iyy - Ixx) - Ixz * (Qs + q) * (Rs + r))
        ),
    )
    add(
        sec,
        "phidot",
        "bank-angle kinematics",
        s.phidot,
        (Ps + p) + (Qs + q) * sin(phs + ph) * tg(ths + th) + (Rs + r) * cos(phs + ph) * tg(ths + th),
    )
    add(sec, "thetadot", "pitch-angle kinematics", s.thetadot, (Qs + q) * cos(phs + ph) - (Rs + r) * sin(phs + ph))
    add(
        sec,
        "psidot",
        "heading kinematics",
        s.psidot,
        (Qs + q) * sin(phs + ph) / cos(ths + th) + (Rs + r) * cos(phs + ph) / cos(ths + th),
    )

    # -- small-angle approximations and identities --
    sec = "small_angle"
    a, a_s = s.varphi, s.varphis
    add(sec, "cos_approx", "approximation of the cosine", cos(a), sp.Integer(1))
    add(sec, "sin_approx", "approximation of the sine", sin(a), a)
    add(sec, "tg_approx", "approximation of the tangent", tg(a), a)
    add(sec, "sin", "identity for the sine", sin(a_s + a), sin(a_s) + a * cos(a_s))
    add(sec, "cos", "identity for the cosine", cos(a_s + a), cos(a_s) - a * sin(a_s))
    add(sec, "tg", "identity for the tangent", tg(a_s + a), (tg(a_s) + a) / (1 - tg(a_s) * a))

    # -- linearised sets --
    sec = "linear"
    add(sec, "X", "translational, x", m * (s.udot - Vs * r - Rs * v + Ws * q), -m * g * th * cos(ths) + s.xA + s.xT)
    add(
        sec,
        "Y",
        "translational, y",
        m * (s.vdot + Us * r + Rs * u - Ws * p - Ps * w),
        -m * g * th * sin(phs) * sin(ths) + m * g * ph * cos(phs) * cos(ths) + s.yA + s.yT,
    )
    add(
        sec,
        "Z",
        "translational, z",
        m * (s.wdot - Us * q - Qs * u + Vs * p + Ps * v),
        -m * g * th * cos(phs) * sin(ths) - m * g * ph * sin(phs) * cos(ths) + s.zA + s.zT,
    )
    add(
        sec,
        "L",
        "rotational, roll",
        Ixx * s.pdot - Ixz * s.rdot - Ixz * (Ps * q + Qs * p) + (Izz - Iyy) * (Rs * q + Qs * r),
        s.lA + s.lT,
    )
    add(
        sec,
        "M",
        "rotational, pitch",
        Iyy * s.qdot + (Ixx - Izz) * (Ps * r + Rs * p) + Ixz * (2 * Ps * p + 2 * Rs * r),
        s.mA + s.mT,
    )
    add(
        sec,
        "N",
        "rotational, yaw",
        Izz * s.rdot - Ixz * s.pdot + (Iyy - Ixx) * (Ps * q + Qs * p) + Ixz * (Qs * r + Rs * q),
        s.nA + s.nT,
    )
    add(sec, "p", "kinematic, roll rate", p, s.phidot - s.psidot * th * cos(ths) - s.psidot * sin(ths))
    add(
        sec,
        "q",
        "kinematic, pitch rate",
        q,
        -s.thetadots * ph * sin(phs)
        + s.thetadot * cos(phs)
        + s.psidots * ph * cos(ths) * cos(phs)
        - s.psidots * th * sin(ths) * sin(phs)
        + s.psidot * cos(ths) * sin(phs),
    )
    add(
        sec,
        "r",
        "kinematic, yaw rate",
        r,
        -s.psidots * ph * cos(ths) * sin(phs)
        - s.psidots * th * sin(ths) * cos(phs)
        + s.psidot * cos(ths) * cos(phs)
        - s.thetadots * ph * cos(phs)
        - s.thetadot * sin(phs),
    )

    # -- wings-level steady flight --
    sec = "wings_level"
    add(sec, "X", "translational, x", m * (s.udot + Ws * q), -m * g * th * cos(ths) + s.xA + s.xT)
    add(sec, "Y", "translational, y", m * (s.vdot + Us * r - Ws * p), m * g * ph * cos(ths) + s.yA + s.yT)
    add(sec, "Z", "translational, z", m * (s.wdot - Us * q), -m * g * th * sin(ths) + s.zA + s.zT)
    add(sec, "L", "rotational, roll", Ixx * s.pdot - Ixz * s.rdot, s.lA + s.lT)
    add(sec, "M", "rotational, pitch", Iyy * s.qdot, s.mA + s.mT)
    add(sec, "N", "rotational, yaw", Izz * s.rdot - Ixz * s.pdot, s.nA + s.nT)
    add(sec, "p", "kinematic, roll rate", p, s.phidot - s.psidot * sin(ths))
    add(sec, "q", "kinematic, pitch rate", q, s.thetadot)
    add(sec, "r", "kinematic, yaw rate", r, s.psidot * cos(ths))

    # -- substitutions stated in the prose of the last part --
    sec = "substitution"
    add(sec, "w", "vertical velocity in terms of the angle of attack", w, s.VTASs * s.alpha)
    add(sec, "U_s", "steady speed", Us, s.VTASs)
    add(sec, "v", "side velocity in terms of the sideslip angle", v, s.VTAS * s.beta)

    # -- the final sets --
    sec = "longitudinal"
    add(
        sec,
        "X",
        "x force",
        s.udot,
        -g * th * cos(ths) + d["Xu"] * u + d["XTu"] * u + d["Xalpha"] * s.alpha + d["Xde"] * s.de,
    )
    add(
        sec,
        "Z",
        "z force",
        s.VTAS * s.alphadot - s.VTASs * q,
        -g * th * sin(ths)
        + d["Zu"] * u
        + d["Zalpha"] * s.alpha
        + d["Zalphadot"] * s.alphadot
        + d["Zq"] * q
        + d["Zde"] * s.de,
    )
    add(
        sec,
        "M",
        "pitching moment",
        Iyy * s.qdot,
        d["Mu"] * u
        + d["MTu"] * u
        + d["Malpha"] * s.alpha
        + d["MTalpha"] * s.alpha
        + d["Malphadot"] * s.alphadot
        + d["Mq"] * q
        + d["Mde"] * s.de,
    )
    add(sec, "q", "pitch kinematics", q, s.thetadot)
    sec = "lateral"
    add(
        sec,
        "Y",
        "side force",
        s.betadot * s.VTASs + s.VTASs * r,
        g * ph * cos(ths) + d["Ybeta"] * s.beta + d["Yp"] * p + d["Yr"] * r + d["Yda"] * s.da + d["Ydr"] * s.dr,
    )
    add(
        sec,
        "L",
        "rolling moment",
        Ixx * s.pdot - Ixz * s.rdot,
        d["Lbeta"] * s.beta + d["Lp"] * p + d["Lr"] * r + d["Lda"] * s.da + d["Ldr"] * s.dr,
    )
    add(
        sec,
        "N",
        "yawing moment",
        Izz * s.rdot - Ixz * s.pdot,
        d["Nbeta"] * s.beta + d["Np"] * p + d["Nr"] * r + d["Nda"] * s.da + d["Ndr"] * s.dr,
    )
    add(sec, "p", "roll kinematics", p, s.phidot - s.psidot * sin(ths))
    add(sec, "r", "yaw kinematics", r, s.psidot * cos(ths))
    return out


@lru_cache(maxsize=1)
def printed_equations() -> dict:
    """Every displayed equation of Appendix C: key -> :class:`PrintedEquation`."""
    return {pe.key: pe for pe in _printed()}


def printed_substitutions() -> dict:
    """The printed table of steady + perturbed substitutions (21 entries)."""
    s = S
    out = {}
    for big, small in zip("UVWPQR", "uvwpqr"):
        out[getattr(s, big)] = getattr(s, big + "s") + getattr(s, small)
    for big, small in (("Phi", "phi"), ("Theta", "theta"), ("Psi", "psi")):
        out[getattr(s, big)] = getattr(s, small + "s") + getattr(s, small)
    for f in "XYZLMN":
        for k in "AT":
            out[getattr(s, f + k)] = getattr(s, f + k + "s") + getattr(s, f.lower() + k)
    return out


def printed_wings_level() -> dict:
    """The printed wings-level assumption: the steady values set to zero."""
    s = S
    return {x: 0 for x in (s.Vs, s.phis, s.Ps, s.Qs, s.Rs, s.phidots, s.thetadots, s.psidots)}


# --------------------------------------------------------------------------
# Derived counterparts and comparisons
# --------------------------------------------------------------------------
_SOLVED = {
    "udot": "Udot",
    "vdot": "Vdot",
    "wdot": "Wdot",
    "pdot": "Pdot",
    "qdot": "Qdot",
    "rdot": "Rdot",
    "phidot": "Phidot",
    "thetadot": "Thetadot",
    "psidot": "Psidot",
}
#: The rate each final equation is written for (used to compare up to a factor).
_LEAD = {
    "longitudinal.X": S.udot,
    "longitudinal.Z": S.alphadot,
    "longitudinal.M": S.qdot,
    "longitudinal.q": S.thetadot,
    "lateral.Y": S.betadot,
    "lateral.L": S.pdot,
    "lateral.N": S.rdot,
    "lateral.p": S.phidot,
    "lateral.r": S.psidot,
}


def derived_counterpart(key: str) -> sp.Eq:
    """The derived equation that a printed one should equal.

    The forms match the printed ones: solved for the rate for ``nonlinear``,
    Newton–Euler form for ``linear`` and ``wings_level``, the final sets
    divided by the mass or the inertia (Appendix B's derivatives are).
    """
    d = dv.derive()
    section, name = key.split(".")
    if section == "nonlinear":
        return d.perturbed[_SOLVED[name]]
    if section == "small_angle":
        a = S.varphi
        if name.endswith("_approx"):
            f = {"cos": sp.cos, "sin": sp.sin, "tg": sp.tan}[name[:-7]]
            return _e(f(a), dv.linearise_expr(f(a), 0) + dv.linearise_expr(f(a), 1))
        return d.small_angle.extra["identities"][{"tg": "tan"}.get(name, name)]
    if section == "linear":
        return d.linear[name]
    if section == "wings_level":
        return d.wings_level[name]
    if section == "substitution":
        return d.wind_axes[name]
    if section in ("longitudinal", "lateral"):
        if name in ("p", "q", "r"):
            return d.stability_axes[name]
        return d.final[name]
    raise KeyError(key)


@dataclass(frozen=True)
class Comparison:
    """A printed equation beside the derived one.

    Attributes
    ----------
    key : str
    printed, derived : sympy.Eq
    difference : sympy.Expr
        ``residual(printed) - residual(derived)``, tidied, with
        :math:`(V_{TAS})_s` replaced by :math:`U_s` (the text's own
        substitution); zero if they agree.
    agree : bool
        The residuals are equal, or (final sets) proportional: equal after
        scaling by the ratio of the coefficients of the equation's rate.
    printed_consistent, derived_consistent : bool
        Every term of the equation has the same SI unit.
    """

    key: str
    printed: sp.Eq
    derived: sp.Eq
    difference: sp.Expr
    agree: bool
    printed_consistent: bool
    derived_consistent: bool


def _to_us(eq):
    return _e(eq.lhs.xreplace({S.VTASs: S.Us}), eq.rhs.xreplace({S.VTASs: S.Us}))


def compare(key: str) -> Comparison:
    """Compare one printed equation with its derived counterpart."""
    pe = printed_equations()[key]
    printed = pe.equation
    derived = derived_counterpart(key)
    p_us, d_us = (printed, derived) if pe.section == "substitution" else (_to_us(printed), _to_us(derived))
    rp, rd = dv.residual(p_us), dv.residual(d_us)
    diff = sp.expand(rp - rd)
    agree = dv.is_zero(diff)
    lead = _LEAD.get(key)
    if not agree and lead is not None:
        cp, cd = sp.expand(rp).coeff(lead), sp.expand(rd).coeff(lead)
        if cd != 0 and cp != 0:
            agree = dv.is_zero(rp - (cp / cd) * rd)
    if agree:
        diff = sp.Integer(0)
    else:
        diff = dv.tidy(diff) if not diff.has(sp.sin, sp.cos, sp.tan) else sp.trigsimp(diff)
    return Comparison(
        key, printed, derived, diff, agree, dv.dimensionally_consistent(printed), dv.dimensionally_consistent(derived)
    )


@lru_cache(maxsize=1)
def comparisons() -> dict:
    """:func:`compare` for every printed equation, in the order of the text."""
    return {key: compare(key) for key in printed_equations()}


# --------------------------------------------------------------------------
# Errata
# --------------------------------------------------------------------------
#: The errata of Appendix C (the ``E`` entries of :data:`_ext.errata.ERRATA`).
ERRATA = tuple(e for e in _ALL_ERRATA if e.id.startswith("E"))


def erratum(eid: str) -> Erratum:
    """The erratum with this ID (any of :data:`_ext.errata.ERRATA`)."""
    return _erratum(eid)


# --------------------------------------------------------------------------
# Models built from printed equations
# --------------------------------------------------------------------------
_SETS = {
    "longitudinal": (
        ("X", "Z", "M", "theta"),
        (S.u, S.alpha, S.q, S.theta),
        (S.de, S.ih),
        ("u", "alpha", "q", "theta"),
        ("de", "ih"),
    ),
    "lateral": (
        ("Y", "L", "N", "phi", "psi"),
        (S.beta, S.p, S.r, S.phi, S.psi),
        (S.da, S.dr),
        ("beta", "p", "r", "phi", "psi"),
        ("da", "dr"),
    ),
}
_PRINTED_SET = {
    "longitudinal": {"X": "X", "Z": "Z", "M": "M", "theta": "q"},
    "lateral": {"Y": "Y", "L": "L", "N": "N", "phi": "p", "psi": "r"},
}


def model_with(set_name: str, replacements: dict) -> dv.StateSpaceForm:
    """The derived final set with some equations replaced.

    Parameters
    ----------
    set_name : {"longitudinal", "lateral"}
    replacements : dict
        Equation key of ``derive().final`` (``"X", "Z", "M", "theta"`` or
        ``"Y", "L", "N", "phi", "psi"``) -> ``sympy.Eq``.

    Returns
    -------
    StateSpaceForm
        With :math:`V_{TAS}` and :math:`(V_{TAS})_s` read as :math:`U_s`.
    """
    keys, states, inputs, snames, inames = _SETS[set_name]
    final = dv.derive().final
    eqs = {}
    for k in keys:
        e = replacements.get(k, final[k])
        eqs[k] = _e(e.lhs.xreplace({S.VTAS: S.Us, S.VTASs: S.Us}), e.rhs.xreplace({S.VTAS: S.Us, S.VTASs: S.Us}))
    return dv.descriptor_form(set_name, eqs, states, inputs, snames, inames)


def printed_model(set_name: str) -> dv.StateSpaceForm:
    """The state-space form of a final set exactly as printed (every equation
    of the set replaced by its transcription)."""
    pe = printed_equations()
    return model_with(set_name, {k: pe[f"{set_name}.{v}"].equation for k, v in _PRINTED_SET[set_name].items()})
