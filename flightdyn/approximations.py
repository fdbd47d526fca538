"""Low-order approximations of the natural modes, in closed form.

All use the dimensional derivatives of :func:`flightdyn.derivatives.dimensional_derivatives` (SI units) about level
flight and return :class:`~flightdyn.modes.Mode` objects with an empty ``shape``.  The lateral ones use the primed
derivatives (:func:`flightdyn.derivatives.primed_derivatives`).
"""

from __future__ import annotations

import math

from .aircraft import Aircraft
from .derivatives import dimensional_derivatives, primed_derivatives
from .modes import Mode, mode_of

__all__ = [
    "quadratic_mode", "short_period", "phugoid_lanchester", "phugoid_2dof", "phugoid_3dof", "roll_subsidence", "spiral",
    "spiral_criterion", "dutch_roll", "relative_errors",
]  # fmt: skip


def quadratic_mode(name: str, a1: float, a0: float) -> Mode:
    """The mode whose characteristic polynomial is ``s**2 + a1 s + a0``.

    Real roots give ``kind = "real-pair"`` with the figures of the less stable root.
    """
    disc = a1 * a1 - 4.0 * a0
    if disc < 0:
        lam = complex(-a1 / 2.0, math.sqrt(-disc) / 2.0)
        return mode_of(name, (lam, lam.conjugate()), "oscillatory")
    r = math.sqrt(disc)
    return mode_of(name, (complex((-a1 + r) / 2.0), complex((-a1 - r) / 2.0)), "real-pair")


def short_period(ac: Aircraft, simplified: bool = False) -> Mode:
    """Short-period approximation: angle of attack and pitch rate at constant speed.

    .. math::
        s^2 - \\Big(M_q + \\frac{Z_\\alpha + M_{\\dot\\alpha}(U_1 + Z_q)}{U_1 - Z_{\\dot\\alpha}}\\Big)s
        + \\frac{Z_\\alpha M_q - M_\\alpha (U_1 + Z_q)}{U_1 - Z_{\\dot\\alpha}} = 0,

    with :math:`M_\\alpha` including :math:`M_{T_\\alpha}`.

    Parameters
    ----------
    ac : Aircraft
    simplified : bool
        If true, set ``Z_alphadot = Z_q = 0``: ``wn^2 = Z_alpha M_q / U1 - M_alpha``,
        ``2 zeta wn = -(M_q + M_alphadot + Z_alpha / U1)``.

    Returns
    -------
    Mode
    """
    d = dimensional_derivatives(ac)
    U = ac.V
    Za, Ma, Mq, Mad = d["Zalpha"], d["Malpha"] + d["MTalpha"], d["Mq"], d["Malphadot"]
    Zad, Zq = (0.0, 0.0) if simplified else (d["Zalphadot"], d["Zq"])
    den = U - Zad
    return quadratic_mode("short-period", -(Mq + (Za + Mad * (U + Zq)) / den), (Za * Mq - Ma * (U + Zq)) / den)


def phugoid_lanchester(ac: Aircraft) -> Mode:
    """Lanchester's phugoid: ``wn = sqrt(2) g / U1``, ``zeta = CD1 / (sqrt(2) CL1)``."""
    wn = math.sqrt(2.0) * ac.g / ac.V
    zeta = ac.CD1 / (math.sqrt(2.0) * ac.CL1)
    return quadratic_mode("phugoid", 2.0 * zeta * wn, wn * wn)


def phugoid_2dof(ac: Aircraft) -> Mode:
    """Two-degree-of-freedom phugoid: speed and pitch attitude at constant alpha.

    .. math::
        s^2 - (X_u + X_{T_u}) s - \\frac{g Z_u}{U_1} = 0 .
    """
    d = dimensional_derivatives(ac)
    return quadratic_mode("phugoid", -(d["Xu"] + d["XTu"]), -ac.g * d["Zu"] / ac.V)


def phugoid_3dof(ac: Aircraft) -> Mode:
    """Three-degree-of-freedom phugoid (u, alpha, theta) with the short period quasi-static.

    The mode of :math:`A s^2 + B s + C = 0` with
    :math:`A = Z_\\alpha M_q - U_1 M_\\alpha'`,
    :math:`B = -X_u' A + X_\\alpha (Z_u M_q - U_1 M_u')`,
    :math:`C = g (Z_u M_\\alpha' - Z_\\alpha M_u')`; primes include the thrust terms.
    """
    d = dimensional_derivatives(ac)
    U, g = ac.V, ac.g
    Xu, Xa, Zu, Za = d["Xu"] + d["XTu"], d["Xalpha"], d["Zu"], d["Zalpha"]
    Mu, Ma, Mq = d["Mu"] + d["MTu"], d["Malpha"] + d["MTalpha"], d["Mq"]
    A = Za * Mq - U * Ma
    B = -Xu * A + Xa * (Zu * Mq - U * Mu)
    C = g * (Zu * Ma - Za * Mu)
    return quadratic_mode("phugoid", B / A, C / A)


def roll_subsidence(ac: Aircraft) -> Mode:
    """Single-degree-of-freedom roll: ``p_dot = L_p' p``, so ``tau = -1 / L_p'``."""
    return mode_of("roll", (complex(primed_derivatives(ac)["Lp"]),), "real")


def spiral_criterion(ac: Aircraft) -> float:
    """``L_beta' N_r' - N_beta' L_r'`` in 1/s^3: positive means a stable spiral."""
    p = primed_derivatives(ac)
    return float(p["Lbeta"] * p["Nr"] - p["Nbeta"] * p["Lr"])


def spiral(ac: Aircraft) -> Mode:
    """Quasi-static spiral root (``beta_dot = p_dot = r_dot = 0``, ``p = phi_dot``).

    .. math::
        \\lambda_s = -\\frac{g (L_\\beta N_r - N_\\beta L_r)}
        {Y_\\beta (L_r N_p - L_p N_r) + (U_1 - Y_r)(L_\\beta N_p - L_p N_\\beta)
        + Y_p (L_\\beta N_r - N_\\beta L_r)}

    with primed ``L``, ``N``.
    """
    d = dimensional_derivatives(ac)
    p = primed_derivatives(ac)
    U, g = ac.V, ac.g
    Lb, Lp, Lr, Nb, Np, Nr = (p[k] for k in ("Lbeta", "Lp", "Lr", "Nbeta", "Np", "Nr"))
    crit = Lb * Nr - Nb * Lr
    den = d["Ybeta"] * (Lr * Np - Lp * Nr) + (U - d["Yr"]) * (Lb * Np - Lp * Nb) + d["Yp"] * crit
    return mode_of("spiral", (complex(-g * crit / den),), "real")


def dutch_roll(ac: Aircraft) -> Mode:
    """Two-degree-of-freedom Dutch roll: sideslip and yaw rate, no roll.

    .. math::
        s^2 - \\Big(\\frac{Y_\\beta}{U_1} + N_r'\\Big)s + N_\\beta'
        + \\frac{Y_\\beta N_r' - N_\\beta' Y_r}{U_1} = 0 .
    """
    d = dimensional_derivatives(ac)
    p = primed_derivatives(ac)
    U = ac.V
    Yb, Yr, Nb, Nr = d["Ybeta"], d["Yr"], p["Nbeta"], p["Nr"]
    return quadratic_mode("dutch-roll", -(Yb / U + Nr), Nb + (Yb * Nr - Nb * Yr) / U)


def relative_errors(approx: Mode, full: Mode) -> dict[str, float]:
    """Relative error ``approx/full - 1`` of each figure both modes have.

    Keys among ``wn, zeta, period, t_half, t_double, tau`` and ``"re"``, ``"im"`` (the parts of the eigenvalue, where
    non-zero in ``full``).
    """
    lam, ref = approx.eigenvalue, full.eigenvalue
    pairs = [(k, getattr(approx, k), getattr(full, k)) for k in ("wn", "zeta", "period", "t_half", "t_double", "tau")]
    pairs += [("re", lam.real, ref.real), ("im", lam.imag, ref.imag)]
    return {k: a / f - 1.0 for k, a, f in pairs if a is not None and f is not None and f != 0}
