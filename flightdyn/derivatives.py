"""Dimensional stability and control derivatives, in stability axes.

Each is the linear or angular acceleration per unit change of one motion or control variable: the coefficients of an
:class:`~flightdyn.aircraft.Aircraft` times dynamic pressure, area and lengths, over the mass or the stability-axis
moment of inertia (:func:`stability_inertia`).  Formulas of Roskam, Part I, Tables 5.1 and 5.4.
"""

from __future__ import annotations

from collections.abc import Mapping
from types import MappingProxyType

import numpy as np

from .aircraft import AircraftData
from .notation import derivative_latex

__all__ = [
    "UNITS", "LATEX", "LONGITUDINAL", "LATERAL", "stability_inertia", "inertia_rotation", "dimensional_derivatives",
    "primed_derivatives",
]  # fmt: skip

#: SI units of every dimensional derivative (states u [m/s], alpha, beta [rad], p, q, r [rad/s], controls [rad]).
UNITS: Mapping[str, str] = MappingProxyType({
    "Xu": "1/s", "XTu": "1/s", "Xalpha": "m/s^2", "Xde": "m/s^2", "Xih": "m/s^2",
    "Zu": "1/s", "Zalpha": "m/s^2", "Zalphadot": "m/s", "Zq": "m/s", "Zde": "m/s^2", "Zih": "m/s^2",
    "Mu": "1/(m s)", "MTu": "1/(m s)", "Malpha": "1/s^2", "MTalpha": "1/s^2", "Malphadot": "1/s", "Mq": "1/s",
    "Mde": "1/s^2", "Mih": "1/s^2",
    "Ybeta": "m/s^2", "Yp": "m/s", "Yr": "m/s", "Yda": "m/s^2", "Ydr": "m/s^2",
    "Lbeta": "1/s^2", "Lp": "1/s", "Lr": "1/s", "Lda": "1/s^2", "Ldr": "1/s^2",
    "Nbeta": "1/s^2", "NTbeta": "1/s^2", "Np": "1/s", "Nr": "1/s", "Nda": "1/s^2", "Ndr": "1/s^2",
})  # fmt: skip
#: LaTeX symbol of every dimensional derivative: ``XTu`` -> ``X_{T_u}`` (:func:`flightdyn.notation.derivative_latex`).
LATEX: Mapping[str, str] = MappingProxyType({k: derivative_latex(k) for k in UNITS})
LONGITUDINAL = tuple(k for k in UNITS if k[0] in "XZM")
LATERAL = tuple(k for k in UNITS if k[0] in "YLN")


def inertia_rotation(Ixx: float, Izz: float, Ixz: float, angle: float) -> tuple[float, float, float]:
    """Rotate the x-z inertias about the y axis, the new x axis ``angle`` (rad) below the old one.

    With ``Ixz`` the product :math:`\\int xz\\,dm` and :math:`\\alpha` = ``angle``,

    .. math::
        I_{xx}' = I_{xx}\\cos^2\\alpha + I_{zz}\\sin^2\\alpha - I_{xz}\\sin 2\\alpha,\\quad
        I_{zz}' = I_{xx}\\sin^2\\alpha + I_{zz}\\cos^2\\alpha + I_{xz}\\sin 2\\alpha,\\quad
        I_{xz}' = \\tfrac12 (I_{xx} - I_{zz})\\sin 2\\alpha + I_{xz}\\cos 2\\alpha .

    ``Iyy`` is unchanged.  Returns ``(Ixx', Izz', Ixz')``; the arguments may be arrays (they broadcast).
    """
    c, s = np.cos(angle), np.sin(angle)
    s2, c2 = np.sin(2 * angle), np.cos(2 * angle)
    return (
        Ixx * c * c + Izz * s * s - Ixz * s2,
        Ixx * s * s + Izz * c * c + Ixz * s2,
        0.5 * (Ixx - Izz) * s2 + Ixz * c2,
    )


def stability_inertia(ac: AircraftData) -> dict[str, float]:
    """Moments and product of inertia in stability axes, kg m².

    If the data give body-axis inertias (``mass.axes = "body"``) they are rotated through the steady angle of attack
    ``alpha``; otherwise they are returned as given.
    """
    ixx, izz, ixz = ac.Ixx, ac.Izz, ac.Ixz
    if ac.axes == "body":
        ixx, izz, ixz = inertia_rotation(ixx, izz, ixz, ac.alpha)
    return {"Ixx": ixx, "Iyy": ac.Iyy, "Izz": izz, "Ixz": ixz}


def dimensional_derivatives(ac: AircraftData) -> dict[str, float]:
    """All dimensional derivatives, SI units, stability axes.

    Parameters
    ----------
    ac : AircraftData
        An :class:`~flightdyn.aircraft.Aircraft`, or a :class:`~flightdyn.sweep.BatchAircraft` (then every value is an
        array over the cases).

    Returns
    -------
    dict
        Name -> value; units in :data:`UNITS`.  ``XTu``, ``MTu``, ``MTalpha`` and ``NTbeta`` are the thrust terms.
    """
    q, S, c, b, m, U = ac.qbar, ac.S, ac.cbar, ac.b, ac.m, ac.V
    inertia = stability_inertia(ac)
    Ixx, Iyy, Izz = inertia["Ixx"], inertia["Iyy"], inertia["Izz"]
    qS = q * S
    d = {
        # longitudinal
        "Xu": -qS * (ac.CDu + 2 * ac.CD1) / (m * U),
        "XTu": qS * (ac.CTxu + 2 * ac.CTx1) / (m * U),
        "Xalpha": -qS * (ac.CDalpha - ac.CL1) / m,
        "Xde": -qS * ac.CDde / m,
        "Xih": -qS * ac.CDih / m,
        "Zu": -qS * (ac.CLu + 2 * ac.CL1) / (m * U),
        "Zalpha": -qS * (ac.CLalpha + ac.CD1) / m,
        "Zalphadot": -qS * c * ac.CLalphadot / (2 * m * U),
        "Zq": -qS * c * ac.CLq / (2 * m * U),
        "Zde": -qS * ac.CLde / m,
        "Zih": -qS * ac.CLih / m,
        "Mu": qS * c * (ac.Cmu + 2 * ac.Cm1) / (Iyy * U),
        "MTu": qS * c * (ac.CmTu + 2 * ac.CmT1) / (Iyy * U),
        "Malpha": qS * c * ac.Cmalpha / Iyy,
        "MTalpha": qS * c * ac.CmTalpha / Iyy,
        "Malphadot": qS * c * c * ac.Cmalphadot / (2 * Iyy * U),
        "Mq": qS * c * c * ac.Cmq / (2 * Iyy * U),
        "Mde": qS * c * ac.Cmde / Iyy,
        "Mih": qS * c * ac.Cmih / Iyy,
        # lateral-directional
        "Ybeta": qS * ac.Cybeta / m,
        "Yp": qS * b * ac.Cyp / (2 * m * U),
        "Yr": qS * b * ac.Cyr / (2 * m * U),
        "Yda": qS * ac.Cyda / m,
        "Ydr": qS * ac.Cydr / m,
        "Lbeta": qS * b * ac.Clbeta / Ixx,
        "Lp": qS * b * b * ac.Clp / (2 * Ixx * U),
        "Lr": qS * b * b * ac.Clr / (2 * Ixx * U),
        "Lda": qS * b * ac.Clda / Ixx,
        "Ldr": qS * b * ac.Cldr / Ixx,
        "Nbeta": qS * b * ac.Cnbeta / Izz,
        "NTbeta": qS * b * ac.CnTbeta / Izz,
        "Np": qS * b * b * ac.Cnp / (2 * Izz * U),
        "Nr": qS * b * b * ac.Cnr / (2 * Izz * U),
        "Nda": qS * b * ac.Cnda / Izz,
        "Ndr": qS * b * ac.Cndr / Izz,
    }
    return {k: d[k] + 0.0 for k in UNITS}  # + 0.0 turns -0.0 into 0.0


def primed_derivatives(ac: AircraftData) -> dict[str, float]:
    """Rolling and yawing derivatives with the product of inertia folded in.

    With ``A1 = Ixz/Ixx`` and ``B1 = Ixz/Izz`` in stability axes, for each variable ``x``

    .. math::
        L_x' = \\frac{L_x + A_1 N_x}{1 - A_1 B_1},\\qquad
        N_x' = \\frac{N_x + B_1 L_x}{1 - A_1 B_1}.

    Returns
    -------
    dict
        ``"Lbeta", "Lp", "Lr", "Lda", "Ldr"`` and the ``N`` counterparts, primed, SI units; ``Nbeta`` includes the
        thrust term ``NTbeta``.
    """
    d = dimensional_derivatives(ac)
    inertia = stability_inertia(ac)
    A1, B1 = inertia["Ixz"] / inertia["Ixx"], inertia["Ixz"] / inertia["Izz"]
    den = 1.0 - A1 * B1
    out = {}
    for x in ("beta", "p", "r", "da", "dr"):
        L = d["L" + x]
        N = d["N" + x] + (d["NTbeta"] if x == "beta" else 0.0)
        out["L" + x] = (L + A1 * N) / den
        out["N" + x] = (N + B1 * L) / den
    return out
