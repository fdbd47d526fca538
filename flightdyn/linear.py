"""Linear state-space models of small-perturbation flight.

Stability axes about straight, wings-level steady flight at speed :math:`U_1` and pitch attitude
:math:`\\theta_1 = \\gamma_1`, with the derivatives of :mod:`flightdyn.derivatives`, in descriptor form
:math:`E\\dot x = A' x + B' u`; :math:`A = E^{-1}A'`, :math:`B = E^{-1}B'`.

Longitudinal, :math:`x = [u, \\alpha, q, \\theta]`, :math:`u = [\\delta_e, i_h]`:

.. math::
    \\dot u &= (X_u + X_{T_u})u + X_\\alpha\\alpha - g\\cos\\theta_1\\,\\theta + X_{\\delta_e}\\delta_e\\\\
    (U_1 - Z_{\\dot\\alpha})\\dot\\alpha &= Z_u u + Z_\\alpha\\alpha + (Z_q + U_1) q
        - g\\sin\\theta_1\\,\\theta + Z_{\\delta_e}\\delta_e\\\\
    \\dot q - M_{\\dot\\alpha}\\dot\\alpha &= (M_u + M_{T_u})u + (M_\\alpha + M_{T_\\alpha})\\alpha
        + M_q q + M_{\\delta_e}\\delta_e\\\\
    \\dot\\theta &= q

Lateral-directional, :math:`x = [\\beta, p, r, \\phi]` (and :math:`\\psi`), :math:`u = [\\delta_a, \\delta_r]`, with
:math:`A_1 = I_{xz}/I_{xx}` and :math:`B_1 = I_{xz}/I_{zz}` in stability axes:

.. math::
    U_1\\dot\\beta &= Y_\\beta\\beta + Y_p p + (Y_r - U_1) r + g\\cos\\theta_1\\,\\phi + Y_\\delta\\delta\\\\
    \\dot p - A_1\\dot r &= L_\\beta\\beta + L_p p + L_r r + L_\\delta\\delta\\\\
    \\dot r - B_1\\dot p &= (N_\\beta + N_{T_\\beta})\\beta + N_p p + N_r r + N_\\delta\\delta\\\\
    \\dot\\phi &= p + r\\tan\\theta_1, \\qquad \\dot\\psi = r/\\cos\\theta_1

SI units: u in m/s, angles and controls in rad, rates in rad/s.
"""

from __future__ import annotations

import numpy as np

from .aircraft import AircraftData
from .derivatives import dimensional_derivatives, stability_inertia

__all__ = [
    "LONGITUDINAL_STATES", "LONGITUDINAL_INPUTS", "LATERAL_STATES", "LATERAL_INPUTS", "STATE_UNITS",
    "longitudinal_descriptor", "lateral_descriptor", "longitudinal_matrices", "lateral_matrices", "longitudinal",
    "lateral",
]  # fmt: skip

LONGITUDINAL_STATES = ("u", "alpha", "q", "theta")
LONGITUDINAL_INPUTS = ("de", "ih")
LATERAL_STATES = ("beta", "p", "r", "phi", "psi")
LATERAL_INPUTS = ("da", "dr")
STATE_UNITS = {
    "u": "m/s", "alpha": "rad", "q": "rad/s", "theta": "rad", "beta": "rad", "p": "rad/s", "r": "rad/s", "phi": "rad",
    "psi": "rad", "de": "rad", "ih": "rad", "da": "rad", "dr": "rad",
}  # fmt: skip


def _matrix(rows) -> np.ndarray:
    """A matrix from rows of numbers or arrays (broadcast): shape ``broadcast_shape + (n_rows, n_cols)``."""
    entries = np.broadcast_arrays(*(np.asarray(e, dtype=float) for row in rows for e in row))
    return np.stack(entries, axis=-1).reshape(entries[0].shape + (len(rows), len(rows[0])))


def longitudinal_descriptor(ac: AircraftData) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Longitudinal equations as ``(E, A', B')`` with ``E xdot = A' x + B' u``.

    For a :class:`~flightdyn.sweep.BatchAircraft` the matrices are stacked, shape ``(..., 4, 4)`` and ``(..., 4, 2)``.
    """
    d = dimensional_derivatives(ac)
    U, g, th = ac.V, ac.g, ac.theta1
    E = _matrix(
        [
            [1.0, 0.0, 0.0, 0.0],
            [0.0, U - d["Zalphadot"], 0.0, 0.0],
            [0.0, -d["Malphadot"], 1.0, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ]
    )
    Ap = _matrix(
        [
            [d["Xu"] + d["XTu"], d["Xalpha"], 0.0, -g * np.cos(th)],
            [d["Zu"], d["Zalpha"], d["Zq"] + U, -g * np.sin(th)],
            [d["Mu"] + d["MTu"], d["Malpha"] + d["MTalpha"], d["Mq"], 0.0],
            [0.0, 0.0, 1.0, 0.0],
        ]
    )
    Bp = _matrix([[d[k + "de"], d[k + "ih"]] for k in "XZM"] + [[0.0, 0.0]])
    return E, Ap, Bp


def lateral_descriptor(ac: AircraftData, heading: bool = False) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Lateral-directional equations as ``(E, A', B')``; ``heading`` adds ψ.

    Accepts arrays as :func:`longitudinal_descriptor` does.
    """
    d = dimensional_derivatives(ac)
    inertia = stability_inertia(ac)
    A1, B1 = inertia["Ixz"] / inertia["Ixx"], inertia["Ixz"] / inertia["Izz"]
    U, g, th = ac.V, ac.g, ac.theta1
    E = _matrix(
        [
            [U, 0.0, 0.0, 0.0, 0.0],
            [0.0, 1.0, -A1, 0.0, 0.0],
            [0.0, -B1, 1.0, 0.0, 0.0],
            [0.0, 0.0, 0.0, 1.0, 0.0],
            [0.0, 0.0, 0.0, 0.0, 1.0],
        ]
    )
    Ap = _matrix(
        [
            [d["Ybeta"], d["Yp"], d["Yr"] - U, g * np.cos(th), 0.0],
            [d["Lbeta"], d["Lp"], d["Lr"], 0.0, 0.0],
            [d["Nbeta"] + d["NTbeta"], d["Np"], d["Nr"], 0.0, 0.0],
            [0.0, 1.0, np.tan(th), 0.0, 0.0],
            [0.0, 0.0, 1.0 / np.cos(th), 0.0, 0.0],
        ]
    )
    Bp = _matrix([[d[k + "da"], d[k + "dr"]] for k in "YLN"] + [[0.0, 0.0], [0.0, 0.0]])
    n = 5 if heading else 4
    return E[..., :n, :n], Ap[..., :n, :n], Bp[..., :n, :]


def longitudinal_matrices(ac: AircraftData) -> tuple[np.ndarray, np.ndarray]:
    """State and input matrices ``(A, B)`` of the longitudinal model.

    States ``[u, alpha, q, theta]`` (m/s, rad, rad/s, rad); inputs ``[de, ih]`` (rad).
    """
    E, Ap, Bp = longitudinal_descriptor(ac)
    return np.linalg.solve(E, Ap), np.linalg.solve(E, Bp)


def lateral_matrices(ac: AircraftData, heading: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """State and input matrices ``(A, B)`` of the lateral-directional model.

    States ``[beta, p, r, phi]`` (rad, rad/s, rad/s, rad), plus ``psi`` (rad) if ``heading``; inputs ``[da, dr]``
    (rad).
    """
    E, Ap, Bp = lateral_descriptor(ac, heading)
    return np.linalg.solve(E, Ap), np.linalg.solve(E, Bp)


def _ss(A, B, states, inputs, name):
    import control

    n, m = len(states), len(inputs)
    return control.ss(
        A, B, np.eye(n), np.zeros((n, m)), states=list(states), inputs=list(inputs), outputs=list(states), name=name
    )


def longitudinal(ac: AircraftData):
    """Longitudinal model as a :class:`control.StateSpace` with named signals; outputs are the states.

    Examples
    --------
    >>> import flightdyn as fd
    >>> sys = fd.longitudinal(fd.load())
    >>> sys.state_labels
    ['u', 'alpha', 'q', 'theta']
    """
    A, B = longitudinal_matrices(ac)
    return _ss(A, B, LONGITUDINAL_STATES, LONGITUDINAL_INPUTS, "longitudinal")


def lateral(ac: AircraftData, heading: bool = False):
    """Lateral-directional model as a :class:`control.StateSpace`; outputs are the states.

    ``heading=True`` adds the heading ψ as a fifth state (and a zero eigenvalue).
    """
    A, B = lateral_matrices(ac, heading)
    states = LATERAL_STATES if heading else LATERAL_STATES[:4]
    return _ss(A, B, states, LATERAL_INPUTS, "lateral")
