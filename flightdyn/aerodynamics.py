"""Aerodynamic models: the loads that drive the rigid body (:mod:`flightdyn.rigidbody`).

Each model is a callable ``loads(x, alpha1, de, ih, da, dr, CTx)`` returning two lists of six numbers, ``X, Y, Z,
L, M, N`` in body axes (N and N m): the loads without the :math:`\\dot\\alpha` terms, and the loads per unit
:math:`\\dot\\alpha` (rad/s).  ``x`` holds the states of ``flightdyn.rigidbody.STATES`` (``u, v, w, p, q, r`` first;
the altitude ``x[11]`` is read only with ``density="isa"``), ``alpha1`` is the angle between the body reference line
and the states' body x axis, and the controls are absolute settings (rad; ``CTx`` the thrust coefficient).
"""

from __future__ import annotations

import math
from collections.abc import Callable

from .aircraft import Aircraft
from .derivatives import dimensional_derivatives, stability_inertia

__all__ = ["Loads", "coefficient_model", "derivative_model", "MODELS", "DENSITIES"]

#: ``loads(x, alpha1, de, ih, da, dr, CTx) -> (loads, loads_per_alphadot)``
Loads = Callable[..., tuple[list, list]]


def coefficient_model(ac: Aircraft, density: str = "constant") -> Loads:
    """The coefficient form: loads from :math:`C_L, C_D, C_{T_x}, C_y, C_l, C_m, C_n` at the actual speed.

    Parameters
    ----------
    ac : Aircraft
    density : {"constant", "isa"}
        ``"constant"``: the data's density :math:`\\rho_1 = 2\\bar q_1/U_1^2` at every height; ``"isa"``:
        :math:`\\rho(h) = \\rho_1\\,\\rho_{ISA}(h)/\\rho_{ISA}(h_1)`, thrust included (it is a coefficient times
        :math:`\\bar q S`).

    Returns
    -------
    Loads

    Raises
    ------
    ValueError
        For an unknown ``density``.

    Notes
    -----
    With :math:`V = |\\mathbf v|`, :math:`\\hat u = (V - U_1)/U_1`, :math:`\\alpha = \\operatorname{atan2}(w, u)`,
    :math:`\\beta = \\arcsin(v/V)`, :math:`\\hat q = q\\bar c/2V`, :math:`\\hat p, \\hat r = (p, r)\\,b/2V`,
    :math:`\\hat{\\dot\\alpha} = \\dot\\alpha\\bar c/2V`:

    .. math::
        C_L &= C_{L_0} + C_{L_\\alpha}(\\alpha_1 + \\alpha) + C_{L_u}\\hat u + C_{L_q}\\hat q
            + C_{L_{\\dot\\alpha}}\\hat{\\dot\\alpha} + C_{L_{\\delta_e}}\\delta_e + C_{L_{i_h}} i_h\\\\
        C_D &= C_{D_0} + C_{D_\\alpha}(\\alpha_1 + \\alpha) + C_{D_u}\\hat u + C_{D_{\\delta_e}}\\delta_e
            + C_{D_{i_h}} i_h\\\\
        C_m &= C_{m_0} + C_{m_\\alpha}(\\alpha_1 + \\alpha) + C_{m_u}\\hat u + C_{m_q}\\hat q
            + C_{m_{\\dot\\alpha}}\\hat{\\dot\\alpha} + C_{m_{\\delta_e}}\\delta_e + C_{m_{i_h}} i_h
            + C_{m_{T_1}} + C_{m_{T_u}}\\hat u + C_{m_{T_\\alpha}}\\alpha\\\\
        C_{T_x} &= C_{T_{x,\\mathrm{set}}} + C_{T_{x_u}}\\hat u

    and :math:`C_y, C_l, C_n` linear in :math:`\\beta, \\hat p, \\hat r, \\delta_a, \\delta_r` (with
    :math:`C_{n_\\beta} + C_{n_{T_\\beta}}`).  Forces are :math:`\\bar q S` times the coefficients,
    :math:`\\bar q = \\tfrac12\\rho V^2`; :math:`X = \\bar q S(C_L\\sin\\alpha - C_D\\cos\\alpha + C_{T_x})`,
    :math:`Z = -\\bar q S(C_L\\cos\\alpha + C_D\\sin\\alpha)`; side force along :math:`y`, thrust along :math:`x`.
    """
    if density not in DENSITIES:
        raise ValueError(f"density must be one of {', '.join(DENSITIES)}, not {density!r}")
    S, cbar, b, U1, rho1 = ac.S, ac.cbar, ac.b, ac.V, 2.0 * ac.qbar / ac.V**2
    if density == "isa":
        from .atmosphere import isa

        h1, rho_isa1 = ac.h, isa(ac.h)["rho"]

        def rho_at(h):
            return rho1 * isa(h)["rho"] / rho_isa1 if h != h1 else rho1
    else:
        rho_at = None
    CL0, CLa, CLu, CLq, CLad, CLde, CLih = ac.CL0, ac.CLalpha, ac.CLu, ac.CLq, ac.CLalphadot, ac.CLde, ac.CLih
    CD0, CDa, CDu, CDde, CDih, CTxu = ac.CD0, ac.CDalpha, ac.CDu, ac.CDde, ac.CDih, ac.CTxu
    Cyb, Cyp, Cyr, Cyda, Cydr = ac.Cybeta, ac.Cyp, ac.Cyr, ac.Cyda, ac.Cydr
    Cm0, Cma, Cmu, Cmq, Cmad, Cmde, Cmih = ac.Cm0, ac.Cmalpha, ac.Cmu, ac.Cmq, ac.Cmalphadot, ac.Cmde, ac.Cmih
    CmT1, CmTu, CmTa = ac.CmT1, ac.CmTu, ac.CmTalpha
    Clb, Clp, Clr, Clda, Cldr = ac.Clbeta, ac.Clp, ac.Clr, ac.Clda, ac.Cldr
    Cnb, Cnp, Cnr, Cnda, Cndr = ac.Cnbeta + ac.CnTbeta, ac.Cnp, ac.Cnr, ac.Cnda, ac.Cndr
    sqrt, atan2, asin, sin, cos = math.sqrt, math.atan2, math.asin, math.sin, math.cos

    def loads(x, alpha1, de, ih, da, dr, CTx):
        u, v, w, p, q, r = x[0], x[1], x[2], x[3], x[4], x[5]
        V2 = u * u + v * v + w * w
        V = sqrt(V2)
        alpha, beta, uhat = atan2(w, u), asin(v / V), (V - U1) / U1
        rho = rho1 if rho_at is None else rho_at(x[11])
        qS = 0.5 * rho * V2 * S
        kc, kb = cbar / (2.0 * V), b / (2.0 * V)
        ab, ca, sa = alpha1 + alpha, cos(alpha), sin(alpha)
        CL = CL0 + CLa * ab + CLu * uhat + CLq * q * kc + CLde * de + CLih * ih
        CD = CD0 + CDa * ab + CDu * uhat + CDde * de + CDih * ih
        CT = CTx + CTxu * uhat
        CY = Cyb * beta + (Cyp * p + Cyr * r) * kb + Cyda * da + Cydr * dr
        Cm = Cm0 + Cma * ab + Cmu * uhat + Cmq * q * kc + Cmde * de + Cmih * ih + CmT1 + CmTu * uhat + CmTa * alpha
        Cl = Clb * beta + (Clp * p + Clr * r) * kb + Clda * da + Cldr * dr
        Cn = Cnb * beta + (Cnp * p + Cnr * r) * kb + Cnda * da + Cndr * dr
        # the alphadot lift, like all lift, perpendicular to the velocity
        dL = qS * CLad * kc
        X, Z = qS * (CL * sa - CD * ca + CT), -qS * (CL * ca + CD * sa)
        return (
            [X, qS * CY, Z, qS * b * Cl, qS * cbar * Cm, qS * b * Cn],
            [dL * sa, 0.0, -dL * ca, 0.0, qS * cbar * Cmad * kc, 0.0],
        )

    return loads


def derivative_model(ac: Aircraft) -> Loads:
    """The loads of the dimensional derivatives, about the data's steady state.

    The steady loads :math:`X_1 = mg\\sin\\theta_1`, :math:`Z_1 = -mg\\cos\\theta_1` (no moments), plus the
    derivatives times the perturbations :math:`u = V - U_1`, :math:`\\alpha = \\operatorname{atan2}(w, u)`,
    :math:`\\beta = \\arcsin(v/V)`, the rates and the controls: forces are the mass, moments the stability-axis
    inertia, times the derivatives.  ``alpha1`` is ignored; ``CTx`` adds :math:`\\bar q_1 S(C_{T_x} - C_{T_{x_1}})`
    to :math:`X`.  The model's linearisation is exactly the linear model of ``flightdyn.linear``.
    """
    d, inertia = dimensional_derivatives(ac), stability_inertia(ac)
    m, g, U1, th1 = ac.m, ac.g, ac.V, ac.theta1
    Ixx, Iyy, Izz = inertia["Ixx"], inertia["Iyy"], inertia["Izz"]
    qS1, CTx1 = ac.qbar * ac.S, ac.CTx1
    X1, Z1 = m * g * math.sin(th1), -m * g * math.cos(th1)
    Xu, Xa, Xde, Xih = d["Xu"] + d["XTu"], d["Xalpha"], d["Xde"], d["Xih"]
    Zu, Za, Zad, Zq, Zde, Zih = d["Zu"], d["Zalpha"], d["Zalphadot"], d["Zq"], d["Zde"], d["Zih"]
    Mu, Ma, Mad, Mq = d["Mu"] + d["MTu"], d["Malpha"] + d["MTalpha"], d["Malphadot"], d["Mq"]
    Mde, Mih = d["Mde"], d["Mih"]
    Yb, Yp, Yr, Yda, Ydr = d["Ybeta"], d["Yp"], d["Yr"], d["Yda"], d["Ydr"]
    Lb, Lp, Lr, Lda, Ldr = d["Lbeta"], d["Lp"], d["Lr"], d["Lda"], d["Ldr"]
    Nb, Np, Nr, Nda, Ndr = d["Nbeta"] + d["NTbeta"], d["Np"], d["Nr"], d["Nda"], d["Ndr"]
    sqrt, atan2, asin = math.sqrt, math.atan2, math.asin

    def loads(x, alpha1, de, ih, da, dr, CTx):
        u, v, w, p, q, r = x[0], x[1], x[2], x[3], x[4], x[5]
        V = sqrt(u * u + v * v + w * w)
        du, alpha, beta = V - U1, atan2(w, u), asin(v / V)
        return (
            [
                X1 + m * (Xu * du + Xa * alpha + Xde * de + Xih * ih) + qS1 * (CTx - CTx1),
                m * (Yb * beta + Yp * p + Yr * r + Yda * da + Ydr * dr),
                Z1 + m * (Zu * du + Za * alpha + Zq * q + Zde * de + Zih * ih),
                Ixx * (Lb * beta + Lp * p + Lr * r + Lda * da + Ldr * dr),
                Iyy * (Mu * du + Ma * alpha + Mq * q + Mde * de + Mih * ih),
                Izz * (Nb * beta + Np * p + Nr * r + Nda * da + Ndr * dr),
            ],
            [0.0, 0.0, m * Zad, 0.0, Iyy * Mad, 0.0],
        )

    return loads


#: The models by name, as :class:`flightdyn.nonlinear.NonlinearModel` takes them.
MODELS = {"coefficients": coefficient_model, "derivatives": derivative_model}
#: The density models of :func:`coefficient_model`.
DENSITIES = ("constant", "isa")
