"""Transfer functions of the linear models in factored form, and approximations of their zeros.

:func:`factors` gives :math:`G(s) = k\\prod_i (s - z_i)/\\prod_j (s - p_j)` for the pairs of :data:`PAIRS`: the
zeros are the invariant zeros (:func:`control.zeros`) and :math:`k` the first non-zero Markov parameter
:math:`CA^{r-1}B` (:math:`r` the relative degree).  The ``*_zeros`` functions are low-order approximations of the
zeros, 1/s, for level flight; the lateral ones use the primed derivatives
(:func:`flightdyn.derivatives.primed_derivatives`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .aircraft import AircraftData
from .derivatives import dimensional_derivatives, primed_derivatives
from .linear import lateral

__all__ = [
    "PAIRS", "Factors", "system", "factors", "theta_zeros", "u_zeros", "alpha_zeros", "hdot_zeros", "phi_zeros",
    "beta_zeros", "r_zeros", "APPROXIMATIONS", "approximate_zeros",
]  # fmt: skip

#: The transfer functions: key -> (group, output, input, description).  ``h/de`` is ``hdot/de`` divided by ``s``.
PAIRS = {
    "theta/de": ("longitudinal", "theta", "de", "pitch attitude to elevator"),
    "u/de": ("longitudinal", "u", "de", "speed to elevator"),
    "alpha/de": ("longitudinal", "alpha", "de", "angle of attack to elevator"),
    "h/de": ("longitudinal", "hdot", "de", "height to elevator"),
    "phi/da": ("lateral", "phi", "da", "bank angle to aileron"),
    "beta/dr": ("lateral", "beta", "dr", "sideslip to rudder"),
    "r/dr": ("lateral", "r", "dr", "yaw rate to rudder"),
}


@dataclass(frozen=True)
class Factors:
    """A transfer function in factored form, :math:`k\\prod(s - z_i)/\\prod(s - p_j)`.

    Attributes
    ----------
    key : str
        The key of :data:`PAIRS`.
    gain : float
        :math:`k`, the numerator's leading coefficient over the monic characteristic polynomial (output per input
        times s^(n-m)).
    zeros, poles : numpy.ndarray
        Sorted by real part, then imaginary part.
    """

    key: str
    gain: float
    zeros: np.ndarray
    poles: np.ndarray

    @property
    def numerator(self) -> np.ndarray:
        """The numerator's coefficients, highest power first."""
        return self.gain * np.real_if_close(np.poly(self.zeros)) if len(self.zeros) else np.array([self.gain])

    @property
    def denominator(self) -> np.ndarray:
        """The characteristic polynomial's coefficients, highest power first (monic)."""
        return np.real_if_close(np.poly(self.poles))

    def tf(self):
        """As a :class:`control.TransferFunction`."""
        import control

        return control.tf(np.real(self.numerator), np.real(self.denominator))

    def __call__(self, s):
        """:math:`G(s)` at complex ``s`` (an array or a number)."""
        s = np.asarray(s, dtype=complex)
        num = self.gain * np.prod([s - z for z in self.zeros], axis=0) if len(self.zeros) else self.gain
        return num / np.prod([s - p for p in self.poles], axis=0)


def system(ac: AircraftData, group: str):
    """The state-space model of ``group`` the transfer functions are taken from.

    ``"longitudinal"``: :func:`flightdyn.augmentation.longitudinal_with_thrust` (outputs ``u, alpha, q, theta, hdot``;
    inputs ``de, ih, CTx``); ``"lateral"``: :func:`flightdyn.lateral <flightdyn.linear.lateral>`.  Anything else
    raises ``ValueError``.
    """
    if group == "longitudinal":
        from .augmentation import longitudinal_with_thrust

        return longitudinal_with_thrust(ac)
    if group == "lateral":
        return lateral(ac)
    raise ValueError(f"group must be 'longitudinal' or 'lateral', not {group!r}")


def _sorted(z) -> np.ndarray:
    z = np.asarray(z, dtype=complex)
    return z[np.lexsort((z.imag, z.real))] if z.size else z


def factors(ac: AircraftData, key: str) -> Factors:
    """Gain, zeros and poles of the transfer function ``key`` of :data:`PAIRS` (``ValueError`` if none).

    Examples
    --------
    >>> import flightdyn as fd
    >>> f = factors(fd.load(), "theta/de")
    >>> len(f.zeros), len(f.poles)
    (2, 4)
    """
    import control

    if key not in PAIRS:
        raise ValueError(f"unknown transfer function {key!r}: expected one of {', '.join(PAIRS)}")
    group, out, inp, _ = PAIRS[key]
    sub = system(ac, group)[[out], [inp]]
    A = np.asarray(sub.A, dtype=float)
    b = np.asarray(sub.B, dtype=float)[:, 0]
    c = np.asarray(sub.C, dtype=float)[0]
    scale = float(np.linalg.norm(c)) * float(np.linalg.norm(b))
    gain, v = 0.0, b.copy()
    for k in range(A.shape[0]):
        m = float(c @ v)
        if abs(m) > 1e-12 * scale * max(1.0, float(np.linalg.norm(A))) ** k:
            gain = m
            break
        v = A @ v
    zeros = _sorted(control.zeros(sub))
    poles = _sorted(np.linalg.eigvals(A))
    if key == "h/de":
        poles = _sorted(np.append(poles, 0.0))
    return Factors(key, gain, zeros, poles)


def theta_zeros(ac: AircraftData) -> np.ndarray:
    """Approximate zeros of :math:`\\theta/\\delta_e`, ``[-1/T_theta2, -1/T_theta1]``, 1/s.

    .. math::
        -\\frac{1}{T_{\\theta_2}} = \\frac{Z_\\alpha}{U_1}, \\qquad
        -\\frac{1}{T_{\\theta_1}} = X_u + X_{T_u} - \\frac{X_\\alpha Z_u}{Z_\\alpha} .
    """
    d = dimensional_derivatives(ac)
    return np.array([d["Zalpha"] / ac.V, d["Xu"] + d["XTu"] - d["Xalpha"] * d["Zu"] / d["Zalpha"]])


def u_zeros(ac: AircraftData) -> np.ndarray:
    """Approximate zero of :math:`u/\\delta_e`, :math:`gZ_\\alpha/(U_1(g - X_\\alpha))`, 1/s (one element); the fast
    zero from :math:`Z_{\\delta_e}` is left out."""
    d = dimensional_derivatives(ac)
    return np.array([ac.g * d["Zalpha"] / (ac.V * (ac.g - d["Xalpha"]))])


def alpha_zeros(ac: AircraftData) -> np.ndarray:
    """Approximate zeros of :math:`\\alpha/\\delta_e`, 1/s (three): the roots of
    :math:`s^2 - (X_u + X_{T_u})s - gZ_u/U_1` and :math:`-U_1M_{\\delta_e}/Z_{\\delta_e}`."""
    d = dimensional_derivatives(ac)
    pair = np.roots([1.0, -(d["Xu"] + d["XTu"]), -ac.g * d["Zu"] / ac.V])
    return _sorted(np.append(pair, -ac.V * d["Mde"] / d["Zde"]))


def hdot_zeros(ac: AircraftData) -> np.ndarray:
    """Approximate zeros of :math:`\\dot h/\\delta_e` (and :math:`h/\\delta_e`), 1/s (two): the roots of
    :math:`s^2 - (M_q + M_{\\dot\\alpha})s - M_\\alpha + Z_\\alpha M_{\\delta_e}/Z_{\\delta_e}` (short-period
    approximation); one is positive when the constant term is negative."""
    d = dimensional_derivatives(ac)
    return _sorted(np.roots([1.0, -(d["Mq"] + d["Malphadot"]), -d["Malpha"] + d["Zalpha"] * d["Mde"] / d["Zde"]]))


def phi_zeros(ac: AircraftData) -> np.ndarray:
    """Approximate zeros of :math:`\\phi/\\delta_a`, 1/s (two): the roots of
    :math:`s^2 - (N'_r + Y_\\beta/U_1 - \\kappa L'_r)s + N'_\\beta - \\kappa L'_\\beta`,
    :math:`\\kappa = N'_{\\delta_a}/L'_{\\delta_a}`."""
    p = primed_derivatives(ac)
    d = dimensional_derivatives(ac)
    kappa = p["Nda"] / p["Lda"]
    return _sorted(np.roots([1.0, -(p["Nr"] + d["Ybeta"] / ac.V - kappa * p["Lr"]), p["Nbeta"] - kappa * p["Lbeta"]]))


def beta_zeros(ac: AircraftData) -> np.ndarray:
    """Approximate zeros of :math:`\\beta/\\delta_r`, 1/s: the roots of :math:`s^2 - L'_p s - gL'_r/U_1`, and
    :math:`U_1N'_{\\delta_r}/Y_{\\delta_r}` when :math:`Y_{\\delta_r} \\ne 0` (two or three zeros)."""
    p = primed_derivatives(ac)
    d = dimensional_derivatives(ac)
    pair = np.roots([1.0, -p["Lp"], -ac.g * p["Lr"] / ac.V])
    fast = [ac.V * p["Ndr"] / d["Ydr"]] if d["Ydr"] else []
    return _sorted(np.append(pair, fast))


def r_zeros(ac: AircraftData) -> np.ndarray:
    """Approximate zeros of :math:`r/\\delta_r`, 1/s (three): the roots of
    :math:`s^2 - (Y_\\beta/U_1)s + gL'_\\beta/(U_1L'_p)`, and :math:`L'_p`."""
    p = primed_derivatives(ac)
    d = dimensional_derivatives(ac)
    pair = np.roots([1.0, -d["Ybeta"] / ac.V, ac.g * p["Lbeta"] / (ac.V * p["Lp"])])
    return _sorted(np.append(pair, p["Lp"]))


#: The approximation of each transfer function's zeros.
APPROXIMATIONS = dict(zip(PAIRS, (theta_zeros, u_zeros, alpha_zeros, hdot_zeros, phi_zeros, beta_zeros, r_zeros)))


def approximate_zeros(ac: AircraftData, key: str) -> np.ndarray:
    """The approximate zeros of the transfer function ``key`` (``APPROXIMATIONS``), sorted."""
    if key not in APPROXIMATIONS:
        raise ValueError(f"unknown transfer function {key!r}: expected one of {', '.join(APPROXIMATIONS)}")
    return _sorted(APPROXIMATIONS[key](ac))
