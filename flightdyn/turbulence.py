"""Atmospheric turbulence: Dryden gusts, the airplane's response to them, and a discrete gust.

Gust inputs, in stability axes, enter through the derivatives as a motion of the airplane of the opposite
sign: ``ug`` (m/s, forward), ``vg`` (m/s, right), ``wg`` (m/s, down) and ``pg`` (rad/s).  Not modelled:
:math:`\\dot\\alpha_g`, the gust's travel from wing to tail, ``qg`` and ``rg``.

The spectra are MIL-F-8785C's Dryden forms (3.7.2.2), one-sided in ω (rad/s), with its scale lengths
(MIL-HDBK-1797 writes the v and w spectra with 2L and half the lengths).  The forming filters are driven
by unit-intensity white noise, :math:`E[n(t)n(t+\\tau)] = \\delta(\\tau)`.  Accelerations are
specific-force increments from trim, g, in stability axes: ``nz`` up, ``ny`` right (``with_accelerations``).
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import control
import numpy as np

from .aircraft import Aircraft
from .linear import LATERAL_STATES, LONGITUDINAL_STATES, lateral, lateral_descriptor, longitudinal_descriptor

__all__ = [
    "INTENSITIES", "GUSTS", "WIND_AT_20FT_KT", "POE_ALTITUDES_FT", "POE_SIGMA_FTS", "LOW_ALTITUDE_FT",
    "HIGH_ALTITUDE_FT", "DEFAULT_APPROACH_HEIGHT_FT", "Dryden", "TurbulenceError", "dryden", "gust_columns",
    "with_gusts", "with_accelerations", "ACCELERATIONS", "OUTPUTS", "gust_model", "select_outputs", "subsystem",
    "turbulence_model", "covariance", "rms", "rms_by_spectrum", "sampling_error", "simulate", "psd",
    "frequency_response", "one_minus_cosine", "gust_load", "pratt_walker", "PRATT_WALKER_UDE_FTS",
]  # fmt: skip

FT = 0.3048
KT = 1852.0 / 3600.0

#: Intensity levels and their probability of exceedance at medium and high altitude (MIL-F-8785C 3.7.2.3).
INTENSITIES = {"light": 1e-2, "moderate": 1e-3, "severe": 1e-5}
#: The gust inputs, in the order of the forming filters' outputs.
GUSTS = ("ug", "vg", "wg", "pg")
#: Wind speed at 20 ft per intensity, kt: the low-altitude σ_w = 0.1 W20 (MIL-F-8785C 3.7.2.3).
WIND_AT_20FT_KT = {"light": 15.0, "moderate": 30.0, "severe": 45.0}
#: MIL-F-8785C Fig. 7, the medium/high-altitude σ (ft/s, the same for u, v and w), as tabulated in
#: JSBSim's ``FGWinds.cpp``: altitudes (ft) ...
POE_ALTITUDES_FT = (
    500.0,
    1750.0,
    3750.0,
    7500.0,
    15000.0,
    25000.0,
    35000.0,
    45000.0,
    55000.0,
    65000.0,
    75000.0,
    80000.0,
)
#: ... and σ (ft/s) for the light (10⁻²), moderate (10⁻³) and severe (10⁻⁵) curves.
POE_SIGMA_FTS = {
    "light": (6.6, 6.9, 7.4, 6.7, 4.6, 2.7, 0.4, 0.0, 0.0, 0.0, 0.0, 0.0),
    "moderate": (8.6, 9.6, 10.6, 10.1, 8.0, 6.6, 5.0, 4.2, 2.7, 0.0, 0.0, 0.0),
    "severe": (15.6, 17.6, 23.0, 23.6, 22.1, 20.0, 16.0, 15.1, 12.1, 7.9, 6.2, 5.1),
}
#: Up to this height (ft) the low-altitude model applies; up to :data:`HIGH_ALTITUDE_FT` the two
#: are interpolated linearly.
LOW_ALTITUDE_FT = 1000.0
#: From this height (ft) the medium/high-altitude model applies alone.
HIGH_ALTITUDE_FT = 2000.0
#: The scale length L_u = L_v = L_w from 2000 ft, ft.
HIGH_ALTITUDE_SCALE_FT = 1750.0
#: The height above ground, ft, used when the data's altitude is below 10 ft.
DEFAULT_APPROACH_HEIGHT_FT = 500.0
#: The lowest height the low-altitude formulas are used at, ft.
LOWEST_HEIGHT_FT = 10.0


class TurbulenceError(ValueError):
    """A turbulence request the model cannot meet (an unstable airplane, a missing station)."""


def _ss(A, B, C, D, states, inputs, outputs, name):
    """``control.ss`` with its labels and name."""
    return control.ss(A, B, C, D, states=list(states), inputs=list(inputs), outputs=list(outputs), name=name)


@dataclass(frozen=True)
class Dryden:
    """The Dryden turbulence of MIL-F-8785C at one height, speed and intensity.

    Attributes
    ----------
    intensity : str
        ``"light"``, ``"moderate"`` or ``"severe"``.
    height, speed, span : float
        Height above ground, m; true airspeed, m/s; wing span, m (for the roll gust).
    L_u, L_v, L_w : float
        Scale lengths, m (MIL-F-8785C's convention).
    sigma_u, sigma_v, sigma_w : float
        Intensities (standard deviations of the gust velocities), m/s.
    regime : str
        ``"low altitude"``, ``"medium/high altitude"`` or ``"interpolated"``.
    """

    intensity: str
    height: float
    speed: float
    span: float
    L_u: float
    L_v: float
    L_w: float
    sigma_u: float
    sigma_v: float
    sigma_w: float
    regime: str

    @property
    def scale_lengths(self) -> dict[str, float]:
        """``{"u": L_u, "v": L_v, "w": L_w}``, m."""
        return {"u": self.L_u, "v": self.L_v, "w": self.L_w}

    @property
    def sigmas(self) -> dict[str, float]:
        """``{"u": σ_u, "v": σ_v, "w": σ_w}``, m/s."""
        return {"u": self.sigma_u, "v": self.sigma_v, "w": self.sigma_w}

    @property
    def sigma_p(self) -> float:
        """The standard deviation of the roll gust, rad/s (the root of the integral of :meth:`spectrum`)."""
        Lw, b = self.L_w, self.span
        return self.sigma_w * math.pi * math.sqrt(0.1 / (b * Lw)) * (math.pi * Lw / (4.0 * b)) ** (1.0 / 6.0)

    def spectrum(self, gust: str, omega) -> np.ndarray:
        """The one-sided power spectral density of a gust, (m/s)²/(rad/s) or (rad/s)²/(rad/s).

        ``gust`` is one of :data:`GUSTS`; ``omega`` in rad/s.  Its integral over ω > 0 is the variance.
        """
        w, U = np.asarray(omega, dtype=float), self.speed
        if gust == "ug":
            return self.sigma_u**2 * 2.0 * self.L_u / (math.pi * U) / (1.0 + (self.L_u * w / U) ** 2)
        if gust in ("vg", "wg"):
            L, s = (self.L_v, self.sigma_v) if gust == "vg" else (self.L_w, self.sigma_w)
            x = (L * w / U) ** 2
            return s**2 * L / (math.pi * U) * (1.0 + 3.0 * x) / (1.0 + x) ** 2
        if gust == "pg":
            Lw, b = self.L_w, self.span
            k = (math.pi * Lw / (4.0 * b)) ** (1.0 / 3.0)
            return self.sigma_w**2 / (U * Lw) * 0.8 * k / (1.0 + (4.0 * b * w / (math.pi * U)) ** 2)
        raise ValueError(f"unknown gust '{gust}': expected one of {', '.join(GUSTS)}")

    def filters(self):
        """The forming filters as one :class:`control.StateSpace`.

        Inputs ``white_u, white_v, white_w, white_p`` (unit-intensity white noise); outputs
        ``ug, vg, wg`` (m/s) and ``pg`` (rad/s), each with the PSD :math:`|H|^2/\\pi` = :meth:`spectrum`.
        """
        U = self.speed
        A, B, C = np.zeros((6, 6)), np.zeros((6, 4)), np.zeros((4, 6))
        # u: one state
        tu = self.L_u / U
        A[0, 0], B[0, 0], C[0, 0] = -1.0 / tu, 1.0 / tu, self.sigma_u * math.sqrt(2.0 * tu)
        # v and w: two states each, (1 + sqrt3 T s)/(1 + T s)^2 in controllable form
        for k, (row, L, s) in enumerate(((1, self.L_v, self.sigma_v), (3, self.L_w, self.sigma_w))):
            T = L / U
            gain = s * math.sqrt(T)
            A[row : row + 2, row : row + 2] = [[0.0, 1.0], [-1.0 / T**2, -2.0 / T]]
            B[row + 1, 1 + k] = 1.0
            C[1 + k, row : row + 2] = [gain / T**2, gain * math.sqrt(3.0) / T]
        # p: one state
        Lw, b = self.L_w, self.span
        tp = 4.0 * b / (math.pi * U)
        gp = self.sigma_w * math.sqrt(0.8 * math.pi / (U * Lw)) * (math.pi * Lw / (4.0 * b)) ** (1.0 / 6.0)
        A[5, 5], B[5, 3], C[3, 5] = -1.0 / tp, 1.0 / tp, gp
        states = [f"dryden:{s}" for s in ("u", "v1", "v2", "w1", "w2", "p")]
        return _ss(A, B, C, np.zeros((4, 4)), states, [f"white_{g}" for g in "uvwp"], GUSTS, "dryden")


def _poe_sigma(intensity: str, h_ft: float) -> float:
    """σ of MIL-F-8785C Fig. 7 at ``h_ft``, ft/s, interpolated linearly in the table (held at its ends)."""
    return float(np.interp(h_ft, POE_ALTITUDES_FT, POE_SIGMA_FTS[intensity]))


def dryden(ac: Aircraft, intensity: str = "moderate", height: float | None = None) -> Dryden:
    """The Dryden turbulence the airplane flies through.

    Parameters
    ----------
    ac : Aircraft
        For the true airspeed, the span and (unless ``height`` is given) the height.
    intensity : {"light", "moderate", "severe"}
    height : float, optional
        Height above ground, m, at least 10 ft.  Default: the data's altitude, or
        :data:`DEFAULT_APPROACH_HEIGHT_FT` where that is below 10 ft.

    Returns
    -------
    Dryden

    Raises
    ------
    ValueError
        For an unknown intensity or a ``height`` below 10 ft.

    Warns
    -----
    UserWarning
        When the default approach height replaces the data's altitude.
    """
    if intensity not in INTENSITIES:
        raise ValueError(f"unknown intensity '{intensity}': expected one of {', '.join(INTENSITIES)}")
    if height is None:
        h = ac.h
        if h / FT < LOWEST_HEIGHT_FT:
            h = DEFAULT_APPROACH_HEIGHT_FT * FT
            warnings.warn(
                f"{ac.name}: the data's altitude ({ac.h:g} m) is not a height above ground the turbulence model "
                f"can use; taking {DEFAULT_APPROACH_HEIGHT_FT:g} ft ({h:.1f} m), about 1.6 nautical miles out on a "
                "3 deg glide path (give the height to choose another)",
                stacklevel=2,
            )
    else:
        h = float(height)
        if not (math.isfinite(h) and h / FT >= LOWEST_HEIGHT_FT):
            raise ValueError(
                f"height must be a height above ground of at least {LOWEST_HEIGHT_FT:g} ft, not {height!r} m"
            )
    h_ft = h / FT
    w20 = WIND_AT_20FT_KT[intensity] * KT / FT  # ft/s
    # low altitude (MIL-F-8785C 3.7.2.1 and 3.7.2.3, Figs. 10 and 11)
    low_sw = 0.1 * w20
    if h_ft <= LOW_ALTITUDE_FT:
        d = 0.177 + 0.000823 * h_ft
        Lu = Lv = h_ft / d**1.2
        su = sv = low_sw / d**0.4
        Lw, sw, regime = h_ft, low_sw, "low altitude"
    elif h_ft >= HIGH_ALTITUDE_FT:
        Lu = Lv = Lw = HIGH_ALTITUDE_SCALE_FT
        su = sv = sw = _poe_sigma(intensity, h_ft)
        regime = "medium/high altitude"
    else:  # linear between the two models' values at 1000 and 2000 ft
        f = (h_ft - LOW_ALTITUDE_FT) / (HIGH_ALTITUDE_FT - LOW_ALTITUDE_FT)
        Lu = Lv = Lw = LOW_ALTITUDE_FT + f * (HIGH_ALTITUDE_SCALE_FT - LOW_ALTITUDE_FT)
        su = sv = sw = low_sw + f * (_poe_sigma(intensity, HIGH_ALTITUDE_FT) - low_sw)  # at 1000 ft σ_u = σ_w
        regime = "interpolated"
    return Dryden(intensity, h, float(ac.V), float(ac.b), Lu * FT, Lv * FT, Lw * FT, su * FT, sv * FT, sw * FT, regime)


# ---- The airplane with gust inputs ----
def gust_columns(ac: Aircraft) -> dict[str, tuple[tuple[str, ...], np.ndarray]]:
    """The gust columns of the input matrix, in the airplane's own states.

    Returns
    -------
    dict
        ``{"longitudinal": (states, G_lon), "lateral": (states, G_lat)}``, ``G_lon`` (4, 2) for
        ``ug, wg`` and ``G_lat`` (4, 2) for ``vg, pg``: :math:`\\dot x = Ax + Bu + G[u_g, w_g]^T`
        (and likewise).
    """
    E, Ap, _ = longitudinal_descriptor(ac)
    aero = Ap.copy()
    aero[3, :] = 0.0  # θ' = q is kinematic
    G_lon = np.linalg.solve(E, -np.column_stack([aero[:, 0], aero[:, 1] / ac.V]))
    E, Ap, _ = lateral_descriptor(ac)
    aero = Ap.copy()
    aero[3, :] = 0.0  # φ' = p + r tanθ1 is kinematic
    G_lat = np.linalg.solve(E, -np.column_stack([aero[:, 0] / ac.V, aero[:, 1]]))
    return {"longitudinal": (LONGITUDINAL_STATES, G_lon), "lateral": (LATERAL_STATES[:4], G_lat)}


def with_gusts(sys, ac: Aircraft):
    """A linear system of the airplane (bare or with loops) with the gust inputs added.

    ``sys`` is any :class:`control.StateSpace` whose states include the airplane's by name
    (``u, alpha, q, theta`` and/or ``beta, p, r, phi``); the gusts act on those states only.

    Returns
    -------
    control.StateSpace
        ``sys`` with the inputs ``ug, wg`` (if it has the longitudinal states) and ``vg, pg`` (if lateral) appended.

    Raises
    ------
    TurbulenceError
        If ``sys`` has neither set of states.
    """
    labels = list(sys.state_labels)
    cols, names = [], []
    for group, (states, G) in gust_columns(ac).items():
        if all(s in labels for s in states):
            block = np.zeros((sys.nstates, 2))
            block[[labels.index(s) for s in states]] = G
            cols.append(block)
            names += ["ug", "wg"] if group == "longitudinal" else ["vg", "pg"]
    if not cols:
        raise TurbulenceError("the system has neither the longitudinal nor the lateral states of the airplane")
    Bg = np.hstack(cols)
    B, D = np.hstack([sys.B, Bg]), np.hstack([sys.D, np.zeros((sys.noutputs, Bg.shape[1]))])
    return _ss(sys.A, B, sys.C, D, labels, [*sys.input_labels, *names], sys.output_labels, sys.name)


#: The acceleration outputs, g: normal (up) and lateral (right) at the centre of gravity and the
#: data's ``pilot`` and ``aft`` stations.
ACCELERATIONS = ("nz_cg", "nz_pilot", "nz_aft", "ny_cg", "ny_pilot", "ny_aft")
#: Every output of :func:`turbulence_model`, in order.
OUTPUTS = (*LONGITUDINAL_STATES, *LATERAL_STATES[:4], *ACCELERATIONS)


def _stations(ac: Aircraft) -> dict[str, tuple[float, float]]:
    """``{"cg": (0, 0), "pilot": (x, z), "aft": (x, z)}`` in stability axes, m."""
    st = getattr(ac, "stations", {}) or {}
    if not st:
        raise TurbulenceError(
            f"{ac.path}: no [stations] section: the accelerations at the pilot's seat and the last row need "
            "pilot_x, pilot_z, aft_x, aft_z (m from the centre of gravity, x forward, z down)"
        )
    ca, sa = math.cos(ac.alpha), math.sin(ac.alpha)
    out = {"cg": (0.0, 0.0)}
    for name in ("pilot", "aft"):
        xb, zb = st[f"{name}_x"], st[f"{name}_z"]
        # body -> stability axes: the stability x axis is below the body x axis by alpha1
        out[name] = (xb * ca + zb * sa, -xb * sa + zb * ca)
    return out


def with_accelerations(sys, ac: Aircraft):
    """``sys`` with the acceleration outputs of :data:`ACCELERATIONS` appended (those its states allow).

    At the centre of gravity and the data's ``[stations]`` (x forward, z down from it, rotated
    to stability axes), with direct feedthrough from the inputs:

    .. math::
        n_z = \\frac{U_1(q - \\dot\\alpha) + x\\dot q}{g} - \\theta\\sin\\theta_1, \\qquad
        n_y = \\frac{U_1(\\dot\\beta + r) + x\\dot r - z\\dot p}{g} - \\phi\\cos\\theta_1

    Raises
    ------
    TurbulenceError
        If the data have no ``[stations]`` section.
    """
    labels = list(sys.state_labels)
    A, B = np.asarray(sys.A), np.asarray(sys.B)
    U, g, th, stations = ac.V, ac.g, ac.theta1, _stations(ac)
    rows_c, rows_d, names = [], [], []

    def unit(s):
        return np.eye(sys.nstates)[labels.index(s)]

    if all(s in labels for s in LONGITUDINAL_STATES):
        ia, iq = labels.index("alpha"), labels.index("q")
        for where, (x, _z) in stations.items():
            rows_c.append((U * (unit("q") - A[ia]) + x * A[iq]) / g - math.sin(th) * unit("theta"))
            rows_d.append((-U * B[ia] + x * B[iq]) / g)
            names.append(f"nz_{where}")
    if all(s in labels for s in LATERAL_STATES[:4]):
        ib, ip, ir = labels.index("beta"), labels.index("p"), labels.index("r")
        for where, (x, z) in stations.items():
            rows_c.append((U * (A[ib] + unit("r")) + x * A[ir] - z * A[ip]) / g - math.cos(th) * unit("phi"))
            rows_d.append((U * B[ib] + x * B[ir] - z * B[ip]) / g)
            names.append(f"ny_{where}")
    C, D = np.vstack([sys.C, *rows_c]), np.vstack([sys.D, *rows_d])
    return _ss(A, B, C, D, labels, sys.input_labels, [*sys.output_labels, *names], sys.name)


def subsystem(sys, inputs, outputs, name=None):
    """``sys`` with only the named inputs and outputs (all states kept)."""
    ii = [list(sys.input_labels).index(s) for s in inputs]
    oo = [list(sys.output_labels).index(s) for s in outputs]
    B, C, D = np.asarray(sys.B)[:, ii], np.asarray(sys.C)[oo], np.asarray(sys.D)[np.ix_(oo, ii)]
    return _ss(sys.A, B, C, D, sys.state_labels, inputs, outputs, sys.name if name is None else name)


def select_outputs(sys, outputs):
    """``sys`` with only the named outputs (all inputs kept)."""
    return subsystem(sys, list(sys.input_labels), list(outputs), sys.name)


def _bank_hold(sys, gain: float):
    """``sys`` (with input ``da`` and state ``phi``) with the wings held level: δa = −K φ."""
    labels, inputs = list(sys.state_labels), list(sys.input_labels)
    K = np.zeros((sys.ninputs, sys.nstates))
    K[inputs.index("da"), labels.index("phi")] = -gain
    A = np.asarray(sys.A) + np.asarray(sys.B) @ K
    C = np.asarray(sys.C) + np.asarray(sys.D) @ K
    return _ss(A, sys.B, C, sys.D, labels, inputs, sys.output_labels, sys.name)


def gust_model(
    ac: Aircraft,
    *,
    yaw_damper: bool | float = False,
    pitch_damper: bool | float = False,
    wings_leveller: float = 0.0,
):
    """The airplane driven by the gusts: inputs ``ug, wg, vg, pg``, outputs :data:`OUTPUTS`.

    Parameters
    ----------
    ac : Aircraft
    yaw_damper, pitch_damper : bool or float
        Close the damper of :func:`flightdyn.augmentation.yaw_damper` / :func:`~flightdyn.augmentation.pitch_damper`:
        ``True`` with its default (designed) gain, a number for that gain.
    wings_leveller : float
        K, rad of aileron per rad of bank, fed back as δa = −Kφ (0: none); where the spiral is
        unstable the lateral outputs have a steady RMS only with one.

    Returns
    -------
    control.StateSpace
        The controls held at trim, the gusts as inputs.

    Raises
    ------
    TurbulenceError
        If the data have no ``[stations]`` section (``with_accelerations``).
    """
    from scipy.linalg import block_diag

    from . import augmentation as au
    from .linear import longitudinal

    def closed(bare, damper, gain):
        return bare(ac) if gain is False else damper(ac, None if gain is True else float(gain))

    lon = closed(longitudinal, au.pitch_damper, pitch_damper)
    lat = closed(lateral, au.yaw_damper, yaw_damper)
    if wings_leveller:
        lat = _bank_hold(lat, float(wings_leveller))
    lon, lat = (with_accelerations(with_gusts(part, ac), ac) for part in (lon, lat))
    lon = subsystem(lon, ("ug", "wg"), [*LONGITUDINAL_STATES, *(a for a in ACCELERATIONS if a.startswith("nz"))], "lon")
    lat = subsystem(lat, ("vg", "pg"), [*LATERAL_STATES[:4], *(a for a in ACCELERATIONS if a.startswith("ny"))], "lat")
    # the two halves side by side: block-diagonal matrices, labels in order
    matrices = (block_diag(*(np.asarray(getattr(p, m), dtype=float) for p in (lon, lat))) for m in "ABCD")
    labels = ([s for p in (lon, lat) for s in getattr(p, f"{kind}_labels")] for kind in ("state", "input", "output"))
    sys = _ss(*matrices, *labels, "airplane in gusts")
    return subsystem(sys, ["ug", "wg", "vg", "pg"], OUTPUTS, "airplane in gusts")


def turbulence_model(
    ac: Aircraft,
    intensity: str = "moderate",
    *,
    height: float | None = None,
    yaw_damper: bool | float = False,
    pitch_damper: bool | float = False,
    wings_leveller: float = 0.0,
    turbulence: Dryden | None = None,
):
    """The airplane and its forming filters as one system driven by unit white noise.

    Parameters
    ----------
    ac : Aircraft
    intensity : {"light", "moderate", "severe"}
    height : float, optional
        Height above ground, m (see :func:`dryden`).
    yaw_damper, pitch_damper, wings_leveller
        As :func:`gust_model`.
    turbulence : Dryden, optional
        The turbulence, in place of ``dryden(ac, intensity, height)``.

    Returns
    -------
    control.StateSpace
        Inputs ``white_u, white_v, white_w, white_p``; outputs :data:`OUTPUTS` (states in m/s, rad,
        rad/s; accelerations in g) and the gusts ``ug, vg, wg, pg``.

    Raises
    ------
    ValueError
        As :func:`dryden` and :func:`gust_model` (``TurbulenceError`` without ``[stations]``).
    """
    dr = turbulence if turbulence is not None else dryden(ac, intensity, height)
    plant = gust_model(ac, yaw_damper=yaw_damper, pitch_damper=pitch_damper, wings_leveller=wings_leveller)
    f = dr.filters()
    Cf = np.asarray(f.C)[[list(f.output_labels).index(s) for s in plant.input_labels]]
    n, nf = plant.nstates, f.nstates
    A = np.block([[np.asarray(plant.A), np.asarray(plant.B) @ Cf], [np.zeros((nf, n)), np.asarray(f.A)]])
    B = np.vstack([np.zeros((n, f.ninputs)), np.asarray(f.B)])
    C = np.vstack(
        [np.hstack([np.asarray(plant.C), np.asarray(plant.D) @ Cf]), np.hstack([np.zeros((4, n)), np.asarray(f.C)])]
    )
    states, outputs = [*plant.state_labels, *f.state_labels], [*plant.output_labels, *f.output_labels]
    return _ss(A, B, C, np.zeros((C.shape[0], f.ninputs)), states, f.input_labels, outputs, "airplane in turbulence")


# ---- Statistics ----
def covariance(sys) -> np.ndarray:
    """The steady-state covariance of the state under unit-intensity white noise: AP + PA' + BB' = 0.

    Raises
    ------
    TurbulenceError
        If a root has a non-negative real part: no steady state exists.
    """
    from scipy.linalg import solve_continuous_lyapunov

    bad = [complex(x) for x in np.linalg.eigvals(np.asarray(sys.A)) if x.real >= 0.0]
    if bad:
        roots = ", ".join(f"{z.real:+.4g}{z.imag:+.4g}j" for z in bad)
        raise TurbulenceError(
            f"the system has roots with a non-negative real part ({roots}): the response to turbulence grows "
            "without bound and has no steady RMS (where the spiral is unstable, hold the wings level)"
        )
    B = np.asarray(sys.B)
    return solve_continuous_lyapunov(np.asarray(sys.A), -B @ B.T)


def _reduced(sys):
    """``sys`` without the states its outputs do not depend on (so that an unrelated unstable root does not matter)."""
    A, B, C = np.asarray(sys.A), np.asarray(sys.B), np.asarray(sys.C)
    need = np.any(C != 0.0, axis=0)  # the states C reads, then every state those depend on
    while ((more := need | np.any(A[need] != 0.0, axis=0)) != need).any():
        need = more
    keep = np.flatnonzero(need)
    states = [sys.state_labels[i] for i in keep]
    return _ss(A[np.ix_(keep, keep)], B[keep], C[:, keep], sys.D, states, sys.input_labels, sys.output_labels, sys.name)


def rms(sys) -> dict[str, float]:
    """The RMS of every output of a system driven by unit-intensity white noise (Lyapunov equation).

    Only the states the outputs depend on are kept: with an unstable spiral the longitudinal
    outputs of :func:`turbulence_model`, selected alone (``select_outputs``), still have an RMS.

    Raises
    ------
    ValueError
        If an output has direct feedthrough from the noise.
    TurbulenceError
        If a root the outputs depend on is not stable.
    """
    if np.any(np.asarray(sys.D)):
        raise ValueError("the outputs have direct feedthrough from white noise: their variance is infinite")
    sys = _reduced(sys)
    P, C = covariance(sys), np.asarray(sys.C)
    var = np.einsum("ij,jk,ik->i", C, P, C)
    return {name: float(math.sqrt(max(v, 0.0))) for name, v in zip(sys.output_labels, var, strict=True)}


def sampling_error(sys, duration: float) -> dict[str, float]:
    """The relative standard error of an RMS estimated from a record of ``duration`` s.

    For Gaussian outputs and a long record of length T:
    :math:`\\frac{1}{2}\\sqrt{(4/T)\\int_0^\\infty R(\\tau)^2 d\\tau}/\\sigma^2`, R the output's
    autocovariance (unit-intensity white noise in, as for ``rms``).
    """
    from scipy.linalg import solve_continuous_lyapunov

    P, A, C = covariance(sys), np.asarray(sys.A), np.asarray(sys.C)
    out = {}
    for name, c in zip(sys.output_labels, C, strict=True):
        v = P @ c
        var = float(c @ v)
        X = solve_continuous_lyapunov(A, -np.outer(v, v))
        out[name] = 0.5 * math.sqrt(4.0 * max(float(c @ X @ c), 0.0) / duration) / var if var > 0 else 0.0
    return out


def frequency_response(sys, omega) -> np.ndarray:
    """``H[k, i, j]``: the response of output i to input j at ``omega[k]`` rad/s: C (jωI − A)⁻¹ B + D."""
    A, B, C, D = (np.asarray(m, dtype=float) for m in (sys.A, sys.B, sys.C, sys.D))
    w = np.asarray(omega, dtype=float)
    M = 1j * w[:, None, None] * np.eye(A.shape[0])[None] - A[None]
    X = np.linalg.solve(M, np.broadcast_to(B.astype(complex), (len(w), *B.shape)))
    return np.einsum("ik,wkj->wij", C, X) + D[None]


def psd(plant, turbulence: Dryden, omega) -> dict[str, np.ndarray]:
    """The one-sided PSD of every output of the gust model: Σ over the gusts of :math:`|H|^2 \\Phi_{gust}`.

    ``plant`` is a :func:`gust_model` (inputs the gusts, by name); the gusts
    are independent, as MIL-F-8785C treats them.
    """
    w = np.asarray(omega, dtype=float)
    H = frequency_response(plant, w)
    spectra = np.stack([turbulence.spectrum(g, w) for g in plant.input_labels], axis=1)  # (n, inputs)
    S = np.einsum("wij,wj->wi", np.abs(H) ** 2, spectra)
    return {name: S[:, i] for i, name in enumerate(plant.output_labels)}


def rms_by_spectrum(plant, turbulence: Dryden, omega=None) -> dict[str, float]:
    """The RMS of every output as the square root of the integral of its PSD (:func:`psd`).

    The integral is the trapezoidal rule on a logarithmic grid (default 10⁻⁶
    to 10⁵ rad/s, 24,001 points), in :math:`\\ln\\omega`.
    """
    w = np.geomspace(1e-6, 1e5, 24001) if omega is None else np.asarray(omega, dtype=float)
    S = psd(plant, turbulence, w)
    lnw = np.log(w)
    return {k: float(math.sqrt(np.trapezoid(v * w, lnw))) for k, v in S.items()}


def simulate(sys, duration: float, dt: float, seed: int):
    """A time history of ``sys`` driven by sampled white noise.

    The noise is held over each step with variance 1/dt (unit intensity), the system discretised
    exactly for a held input.  The record starts from rest.

    Parameters
    ----------
    sys : control.StateSpace
        Driven by unit-intensity white noise, e.g. :func:`turbulence_model`.
    duration, dt : float
        Length and step, s.
    seed : int
        The seed of the noise (numpy's default generator).

    Returns
    -------
    t : ndarray
        Times, s.
    y : dict of str to ndarray
        Every output.
    """
    from scipy.linalg import expm

    A, B, C = (np.asarray(m, dtype=float) for m in (sys.A, sys.B, sys.C))
    n, m = B.shape
    M = np.zeros((n + m, n + m))
    M[:n, :n], M[:n, n:] = A * dt, B * dt
    F = expm(M)
    Ad, Bd = F[:n, :n], F[:n, n:]
    steps = int(round(duration / dt))
    w = np.random.default_rng(seed).standard_normal((steps, m)) / math.sqrt(dt)
    x = np.zeros((steps + 1, n))
    for k in range(steps):
        x[k + 1] = Ad @ x[k] + Bd @ w[k]
    y = x @ C.T + np.vstack([w, np.zeros((1, m))]) @ np.asarray(sys.D, dtype=float).T
    t = np.arange(steps + 1) * dt
    return t, {name: y[:, i] for i, name in enumerate(sys.output_labels)}


# ---- A discrete gust ----
def one_minus_cosine(t, speed: float, gradient: float, amplitude: float) -> np.ndarray:
    """The 1-cosine gust met at ``t = 0``: :math:`\\frac{U_{ds}}{2}(1 - \\cos(\\pi s/H))` for ``0 ≤ s ≤ 2H``.

    ``s = speed·t`` is the distance flown into the gust, ``gradient`` H the
    distance to its peak (m), ``amplitude`` U_ds its peak velocity (m/s).
    """
    s = np.asarray(t, dtype=float) * speed
    inside = (s >= 0.0) & (s <= 2.0 * gradient)
    return np.where(inside, 0.5 * amplitude * (1.0 - np.cos(np.pi * s / gradient)), 0.0)


#: The derived gust velocity U_de of the Pratt–Walker rule, ft/s equivalent airspeed.
PRATT_WALKER_UDE_FTS = 50.0


def gust_load(ac: Aircraft, amplitude: float, gradient: float, *, duration: float = 20.0, dt: float = 0.01):
    """The incremental load factor of the linear model flying through a vertical 1-cosine gust.

    ``amplitude`` is the peak gust velocity, m/s true airspeed, up positive (``wg`` is its
    negative); ``gradient`` the distance to the peak, m.  Returns ``(t, nz_cg)``: times, s, and
    the normal load factor increment at the centre of gravity, g, controls fixed.
    """
    plant = subsystem(gust_model(ac), ("wg",), ("nz_cg",), "wg -> nz")
    t = np.arange(0.0, duration + dt / 2, dt)
    w = -one_minus_cosine(t, ac.V, gradient, amplitude)  # w is down in stability axes
    return t, np.asarray(control.forced_response(plant, T=t, U=w[None, :]).outputs).reshape(-1)


def pratt_walker(ac: Aircraft, ude: float = PRATT_WALKER_UDE_FTS * FT, chord: float | None = None) -> dict[str, float]:
    """The Pratt–Walker gust load formula: :math:`\\Delta n = \\rho_0 U_{de} V_e C_{L_\\alpha} K_g / (2W/S)`.

    ``ude`` is the derived gust velocity, m/s equivalent airspeed; ``chord`` c, m, defaults to
    S/b.  :math:`K_g = 0.88\\mu_g/(5.3 + \\mu_g)`, :math:`\\mu_g = 2(W/S)/(\\rho c C_{L_\\alpha} g)`.
    Returns ``dn``, ``Kg``, ``mu``, the true gust velocity ``u_true`` (m/s) and the unalleviated
    ``dn_sharp`` (:math:`K_g = 1`).
    """
    from .atmosphere import isa

    rho0 = isa(0.0)["rho"]
    rho = 2.0 * ac.qbar / ac.V**2
    ws = ac.m * ac.g / ac.S
    c = ac.S / ac.b if chord is None else float(chord)
    mu = 2.0 * ws / (rho * c * ac.CLalpha * ac.g)
    Kg = 0.88 * mu / (5.3 + mu)
    Ve = ac.V * math.sqrt(rho / rho0)
    sharp = rho0 * ude * Ve * ac.CLalpha / (2.0 * ws)
    return {"dn": Kg * sharp, "Kg": Kg, "mu": mu, "u_true": ude * math.sqrt(rho0 / rho), "dn_sharp": sharp}
