"""Static stability and trim: neutral and manoeuvre points, trim at any speed, lateral trim, engine out, and the centre
of gravity moved.

Steady-flight balances from the data's coefficients and derivatives (stability axes, per rad). The functions take an
:class:`~flightdyn.aircraft.Aircraft`; most accept arrays of speeds, sideslips, turn rates or centre-of-gravity
positions and return arrays of their shape.

Conventions
-----------
* Chordwise positions are fractions of :math:`\\bar c` aft of the leading edge of the mean aerodynamic chord, like the
  data's ``cg``; :math:`\\Delta x` = (new - old cg)/:math:`\\bar c`, positive aft, along the stability x axis of the
  data's flight condition.
* The force whose moment moves with the centre of gravity is the normal force,
  :math:`C_{N_\\alpha} = C_{L_\\alpha} + C_{D_1}`, :math:`C_{N_X} = C_{L_X}` for the other variables.
* Trim is steady straight flight at the data's altitude, weight, air density and flight-path angle :math:`\\gamma_1`,
  wings level, trimmed by ``"ih"`` (stabiliser, elevator at zero) or ``"de"`` (elevator, stabiliser at zero).
* The data's ``[limits]`` (``de_min``/``de_max``, ``ih_min``/``ih_max``, ``da_max``, ``dr_max``, ``alpha_max``;
  infinite when absent) decide feasibility: :func:`trim` raises :class:`TrimError`, results carry a ``feasible`` mask.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field

import numpy as np

from .aircraft import AircraftData

__all__ = [
    "SURFACES", "default_surface", "TrimError", "TrimLimitError", "TrimWarning", "SANITY", "MACH_VALIDITY",
    "normal_force_slope", "neutral_point", "static_margin", "relative_density", "manoeuvre_point", "elevator_per_g",
    "pull_up", "TrimPoint", "trim", "speed_stability",
    "Sideslip", "sideslip_per_beta", "steady_sideslip", "crosswind", "max_crosswind", "Turn", "coordinated_turn",
    "cg_transfer", "loading",
    "VMCA_BANK_MAX", "PropulsionError", "EngineOut", "critical_engine", "asymmetric_yawing_moment", "engine_out",
    "zero_sideslip_bank", "MinimumControlSpeed", "vmca",
    "downwash_gradient", "tail_buildup", "stick_free_neutral_point", "stick_force_per_speed", "drag_polar",
    "thrust_required", "minimum_drag_speed", "munk_fuselage", "stick_force_per_g",
]  # fmt: skip

#: The surfaces that can trim in pitch: the stabiliser and the elevator.
SURFACES = ("ih", "de")
_NAMES = {"ih": "the stabiliser", "de": "the elevator"}


class TrimError(ValueError):
    """No steady flight: beyond the data's limits or :data:`SANITY`, a drag coefficient of 0 or less, a surface that
    cannot trim, or no root found by :class:`flightdyn.nonlinear.NonlinearModel`."""


#: The earlier name of :class:`TrimError`, kept for code written against it.
TrimLimitError = TrimError


class TrimWarning(UserWarning):
    """A single-speed trim more than :data:`MACH_VALIDITY` off the data's Mach number (arrays of speeds do not warn)."""


#: Bounds on every trim, even without ``[limits]``: largest angle of attack and trimming-surface deflection (deg), CL.
SANITY = {"alpha_deg": 30.0, "deflection_deg": 35.0, "CL": 3.5}
#: Largest difference from the data's Mach number before a single-speed :func:`trim` warns.
MACH_VALIDITY = 0.15


def _out(x, kind=float):
    """``kind(x)`` for a scalar, else an array."""
    return kind(x) if np.ndim(x) == 0 else np.asarray(x)


def default_surface(ac: AircraftData) -> str:
    """The surface that trims in pitch: ``"ih"`` if ``Cmih`` is non-zero, else ``"de"``.

    >>> import flightdyn as fd
    >>> default_surface(fd.load("b747-200-cruise")), default_surface(fd.load("cessna-182-cruise"))
    ('ih', 'de')
    """
    return "ih" if ac.Cmih != 0.0 else "de"


def _surface(surface: str, ac: AircraftData | None = None) -> str:
    if surface is None and ac is not None:
        return default_surface(ac)
    if surface not in SURFACES:
        raise ValueError(f"surface must be 'ih' (stabiliser) or 'de' (elevator), not {surface!r}")
    return surface


def _density(ac: AircraftData):
    """The data's air density :math:`\\rho = 2\\bar q/U_1^2`."""
    return 2.0 * ac.qbar / ac.V**2


def _control(ac: AircraftData, s: str) -> tuple:
    """``(CL, Cm, CD)`` derivatives of the pitch surface ``s``."""
    return tuple(getattr(ac, c + s) for c in ("CL", "Cm", "CD"))


def _solve(a, b, c, d, r1, r2):
    """``(x, y)`` of :math:`ax + by = r_1`, :math:`cx + dy = r_2` (Cramer's rule)."""
    det = a * d - b * c
    return (r1 * d - b * r2) / det, (a * r2 - c * r1) / det


def _weight_coefficient(ac: AircraftData, qbar=None):
    """:math:`W\\cos\\gamma_1/(\\bar q S)`."""
    return ac.m * ac.g * np.cos(ac.gamma) / ((ac.qbar if qbar is None else qbar) * ac.S)


def normal_force_slope(ac: AircraftData):
    """The normal-force slope :math:`C_{N_\\alpha} = C_{L_\\alpha} + C_{D_1}`, per rad."""
    return ac.CLalpha + ac.CD1


def neutral_point(ac: AircraftData):
    """The stick-fixed neutral point, fraction of :math:`\\bar c` aft of the leading edge.

    :math:`x_{np} = x_{cg} - (C_{m_\\alpha} + C_{m_{T_\\alpha}})/(C_{L_\\alpha} + C_{D_1})`: where the pitch stiffness,
    transferred as in :func:`cg_transfer`, vanishes (rigid, stick fixed).

    >>> import flightdyn as fd
    >>> round(neutral_point(fd.load("b747-200-cruise")), 4)
    0.476
    """
    return ac.cg - (ac.Cmalpha + ac.CmTalpha) / normal_force_slope(ac)


def static_margin(ac: AircraftData):
    """Stick-fixed static margin :math:`x_{np} - x_{cg}`, fraction of :math:`\\bar c` (positive: stable)."""
    return neutral_point(ac) - ac.cg


def relative_density(ac: AircraftData):
    """Longitudinal relative density :math:`\\mu = 2m/(\\rho S\\bar c)`, :math:`\\rho = 2\\bar q/U_1^2`."""
    return 2.0 * ac.m / (_density(ac) * ac.S * ac.cbar)


def manoeuvre_point(ac: AircraftData):
    """The stick-fixed manoeuvre point, fraction of :math:`\\bar c`: where :func:`elevator_per_g` is zero.

    :math:`x_m = x_{np} - C_{m_q,np}/2\\mu`, with the pitch damping about the neutral point
    :math:`C_{m_q,np} = C_{m_q} - (C_{m_\\alpha} + C_{m_{T_\\alpha}})C_{L_q}/C_{N_\\alpha}` and :math:`\\mu` of
    :func:`relative_density`.
    """
    cmq_np = ac.Cmq - (ac.Cmalpha + ac.CmTalpha) * ac.CLq / normal_force_slope(ac)
    return neutral_point(ac) - cmq_np / (2.0 * relative_density(ac))


def _pitch_matrix(ac: AircraftData, surface: str):
    """Rows (normal force, pitching moment), columns (alpha, surface) of the steady balance."""
    CLd, Cmd, _ = _control(ac, _surface(surface))
    return normal_force_slope(ac), CLd, ac.Cmalpha + ac.CmTalpha, Cmd


def pull_up(ac: AircraftData, load_factor, surface: str = "de") -> dict:
    """The steady pull-up at constant speed: angle of attack and surface increments from straight flight.

    Solves :math:`C_{N_\\alpha}\\Delta\\alpha + C_{L_\\delta}\\Delta\\delta = (n-1)C_W - C_{L_q}\\hat q` and
    :math:`(C_{m_\\alpha} + C_{m_{T_\\alpha}})\\Delta\\alpha + C_{m_\\delta}\\Delta\\delta = -C_{m_q}\\hat q`, for the
    pitch rate :math:`q = g(n - 1)/U_1`, :math:`\\hat q = q\\bar c/2U_1` and :math:`C_W = W\\cos\\gamma_1/\\bar q S`.

    Parameters
    ----------
    ac : Aircraft
    load_factor : float or array_like
        :math:`n`, in g.
    surface : {"de", "ih"}
        The surface that moves; the other stays.

    Returns
    -------
    dict
        ``"alpha"`` and ``"deflection"`` (increments, rad), ``"q"`` (rad/s).
    """
    n = np.asarray(load_factor, dtype=float)
    matrix = _pitch_matrix(ac, surface)
    q = ac.g * (n - 1.0) / ac.V
    qhat = q * ac.cbar / (2.0 * ac.V)
    alpha, deflection = _solve(*matrix, (n - 1.0) * _weight_coefficient(ac) - ac.CLq * qhat, -ac.Cmq * qhat)
    return {"alpha": alpha, "deflection": deflection, "q": q}


def elevator_per_g(ac: AircraftData, surface: str = "de"):
    """Surface angle per g of a steady pull-up (:func:`pull_up`), rad per g; negative is trailing edge up."""
    return pull_up(ac, 2.0, surface)["deflection"]


@dataclass(frozen=True)
class TrimPoint:
    """Steady straight flight at one speed or at an array of speeds (then every field is an array).

    Attributes
    ----------
    aircraft : str
        The data set's name.
    surface : {"ih", "de"}
        The surface that trims (the other is at zero).
    speed, qbar, mach : float or numpy.ndarray
        True airspeed (m/s); dynamic pressure (Pa) and Mach number at the data's density and temperature.
    alpha, deflection : float or numpy.ndarray
        Angle of attack of the reference line the data's :math:`C_{L_0}, C_{m_0}` refer to, and the trimming surface
        (positive trailing edge down), rad.
    CL, CD : float or numpy.ndarray
        Lift and drag coefficients.
    CTx, thrust : float or numpy.ndarray
        Thrust coefficient :math:`T/\\bar q S` and thrust, N.
    feasible : bool or numpy.ndarray
        Trimmable within the data's limits and :data:`SANITY` (:attr:`violations` says why not).
    violations : tuple of str
        What the limits forbid at the single speed, or at the first infeasible one of an array.
    Cm : float or numpy.ndarray
        Aerodynamic pitching-moment coefficient (balancing the thrust's moment).
    residual : float
        Largest acceleration left by the nonlinear model's root-finder, m/s² or rad/s² (0 from :func:`trim`).
    data : Aircraft
        The aircraft as given (not compared, not shown).
    """

    aircraft: str
    surface: str
    speed: float | np.ndarray
    alpha: float | np.ndarray
    deflection: float | np.ndarray
    CL: float | np.ndarray
    CD: float | np.ndarray
    CTx: float | np.ndarray
    thrust: float | np.ndarray
    qbar: float | np.ndarray
    mach: float | np.ndarray
    feasible: bool | np.ndarray = True
    violations: tuple = field(default=())
    Cm: float | np.ndarray = 0.0
    residual: float = 0.0
    data: AircraftData | None = field(default=None, repr=False, compare=False)

    @property
    def ih(self):
        """Stabiliser incidence, rad (zero when the elevator trims)."""
        return self.deflection if self.surface == "ih" else 0.0 * self.deflection

    @property
    def de(self):
        """Elevator deflection, rad (zero when the stabiliser trims)."""
        return self.deflection if self.surface == "de" else 0.0 * self.deflection

    def _single(self, what: str):
        if np.ndim(self.speed) or self.data is None:
            raise ValueError(f"TrimPoint.{what} is defined for a trim at one speed, made from its data")
        return self.data

    @property
    def state(self) -> np.ndarray:
        """The 12 states of :data:`flightdyn.rigidbody.STATES` at this trim (single speed only).

        Stability axes: :math:`u = V`, :math:`v = w = 0`, :math:`\\theta = \\gamma_1`, wings level, heading north, at
        the origin and the data's altitude.
        """
        ac = self._single("state")
        x = np.zeros(12)
        x[0], x[7], x[11] = float(self.speed), ac.gamma, ac.h
        return x

    @property
    def data_at_trim(self):
        """The data with this trim's steady values, an :class:`~flightdyn.aircraft.Aircraft` (single speed only).

        ``alpha``, ``CL1``, ``CD1``, ``CTx1``, ``Cm1`` of the trim; at another speed also ``V``, ``qbar``, ``mach``
        and the speed derivatives referred to it.
        """
        ac = self._single("data_at_trim")
        alpha1, speed, CL, CD, CTx, Cm = map(float, (self.alpha, self.speed, self.CL, self.CD, self.CTx, self.Cm))
        ratio = speed / ac.V
        changes = dict(alpha=alpha1, CL1=CL, CD1=CD, CTx1=CTx, Cm1=Cm)
        if ratio != 1.0:  # the data's speed derivatives are d(C)/d(u/U1): refer them to the new speed
            derivatives = {k: getattr(ac, k) * ratio for k in ("CDu", "CLu", "Cmu", "CTxu", "CmTu")}
            changes.update(V=speed, mach=ac.mach * ratio, qbar=ac.qbar * ratio**2, **derivatives)
        return ac.replace(**changes)

    def as_dict(self) -> dict:
        """The JSON form of ``flightdyn trim --json`` (single speed): SI units, angles in radians."""
        s = self.surface
        out = {"aircraft": self.aircraft, "speed": float(self.speed), "surface": s, "alpha": float(self.alpha)}
        out.update({s: float(self.deflection), "CL": float(self.CL), "CTx": float(self.CTx)})
        units = {"speed": "m/s", "alpha": "rad", s: "rad", "CL": "-", "CTx": "-", "thrust": "N"}
        return out | {"thrust": float(self.thrust), "units": units}


def trim(
    ac: AircraftData, speed=None, surface: str | None = None, *, speed_derivatives: bool = True, check: bool = True
) -> TrimPoint:
    """Steady straight flight at a speed, at the data's altitude and weight, in closed form.

    With :math:`\\hat u = (V - U_1)/U_1` and :math:`\\bar q = \\tfrac12\\rho V^2`, solves
    :math:`C_{L_\\alpha}\\alpha + C_{L_\\delta}\\delta = W\\cos\\gamma_1/\\bar q S - C_{L_0} - C_{L_u}\\hat u` and
    :math:`C_{m_\\alpha}\\alpha + C_{m_\\delta}\\delta = -C_{m_0} - C_{m_{T_1}} - (C_{m_u} + C_{m_{T_u}})\\hat u`, then
    :math:`C_D = C_{D_0} + C_{D_\\alpha}\\alpha + C_{D_\\delta}\\delta + C_{D_u}\\hat u`,
    :math:`C_{T_x} = C_D + W\\sin\\gamma_1/\\bar q S`, :math:`T = C_{T_x}\\bar q S`.

    Parameters
    ----------
    ac : Aircraft
    speed : float or array_like, optional
        True airspeed, m/s; the data's ``V`` by default.
    surface : {"ih", "de"}, optional
        Trim with the stabiliser (elevator at zero) or elevator (stabiliser at zero); default :func:`default_surface`.
    speed_derivatives : bool
        Keep :math:`C_{L_u}, C_{D_u}, C_{m_u}, C_{m_{T_u}}` (default); ``False`` sets them to zero.
    check : bool
        Raise :class:`TrimError` for an infeasible speed (default); with ``False`` see ``feasible``.

    Returns
    -------
    TrimPoint

    Raises
    ------
    TrimError
        With ``check``, if a speed exceeds the data's limits or :data:`SANITY`, needs a drag coefficient of 0 or less,
        or the surface cannot trim.
    ValueError
        For a speed that is not a positive number, or an unknown surface.

    Warns
    -----
    TrimWarning
        For a single speed whose Mach number differs from the data's by more than :data:`MACH_VALIDITY`.

    Examples
    --------
    >>> import math, flightdyn as fd
    >>> t = trim(fd.load("b747-200-cruise"))
    >>> round(math.degrees(t.alpha), 2), round(math.degrees(t.ih), 2)
    (2.67, -0.99)
    """
    s = _surface(surface, ac)
    V = np.asarray(ac.V if speed is None else speed, dtype=float)
    if not np.all(np.isfinite(V)) or np.any(V <= 0):
        bad = V[~(np.isfinite(V) & (V > 0))].ravel()[0] if V.ndim else V
        raise ValueError(f"speed must be a positive number of m/s, not {float(bad):g}")
    k = 1.0 if speed_derivatives else 0.0
    uhat = (V - ac.V) / ac.V
    q = 0.5 * _density(ac) * V**2
    CW = _weight_coefficient(ac, q)
    CLd, Cmd, CDd = _control(ac, s)
    r1 = CW - ac.CL0 - k * ac.CLu * uhat
    r2 = -ac.Cm0 - ac.CmT1 - k * (ac.Cmu + ac.CmTu) * uhat
    det = ac.CLalpha * Cmd - CLd * ac.Cmalpha
    with np.errstate(divide="ignore", invalid="ignore"):
        solved = np.broadcast_arrays(*_solve(ac.CLalpha, CLd, ac.Cmalpha, Cmd, r1, r2))
    alpha, delta = (np.where(np.abs(det) > 0, x, np.nan) for x in solved)
    CD = ac.CD0 + ac.CDalpha * alpha + CDd * delta + k * ac.CDu * uhat
    CT = CD + ac.m * ac.g * np.sin(ac.gamma) / (q * ac.S)
    Cm = -ac.CmT1 - k * ac.CmTu * uhat + 0.0 * alpha  # the aerodynamic moment balances the thrust's
    low, high = getattr(ac, f"{s}_min"), getattr(ac, f"{s}_max")
    singular = np.broadcast_to(~(np.abs(det) > 0), np.shape(alpha))
    sane = ~singular
    moment = f"Cm{s}"
    why = (
        "the data give no stabiliser (CLih = Cmih = 0): trim with the elevator (surface 'de')"
        if s == "ih" and ac.CLih == 0.0 and ac.Cmih == 0.0
        else f"{_NAMES[s]} cannot trim: CLalpha {moment} - CL{s} Cmalpha = 0 (the surface changes no pitching moment "
        f"independently of the lift; {moment} = {getattr(ac, moment):g})"
    )
    alpha_max, s_min, s_max = (math.degrees(float(x)) for x in (ac.alpha_max, low, high))
    masks = [  # the first five are the data-independent reasons (a singular system, SANITY)
        singular,
        sane & ~(np.abs(alpha) <= math.radians(SANITY["alpha_deg"])),
        sane & ~(np.abs(delta) <= math.radians(SANITY["deflection_deg"])),
        sane & ~(np.asarray(CW) <= SANITY["CL"]),
        sane & ~(np.asarray(CD) > 0),
        alpha > ac.alpha_max,
        delta < low,
        delta > high,
    ]
    bad = np.any(masks, axis=0)
    violations: tuple = ()
    if np.any(bad):
        shape = np.shape(bad)
        i = np.unravel_index(int(np.argmax(bad)), shape) if np.ndim(bad) else ()
        hit = [np.broadcast_to(np.asarray(mask), shape)[i] for mask in masks]
        if any(hit[:5]):  # a sanity reason hides the data's own limits
            hit[5:] = [False] * 3
        a, d = math.degrees(float(alpha[i])), math.degrees(float(delta[i]))
        cl, cd = float(np.broadcast_to(CW, shape)[i]), float(np.broadcast_to(CD, shape)[i])
        texts = [
            why,
            f"alpha would be {a:.1f} deg, beyond {SANITY['alpha_deg']:g} deg, where no airplane's lift is linear "
            "(steady flight impossible)",
            f"{s} would be {d:.1f} deg, beyond {SANITY['deflection_deg']:g} deg, more than any trimming surface moves",
            f"the lift coefficient would be {cl:.2f}, above {SANITY['CL']:g}, more than any wing trims at (the speed "
            "is too low for the weight)",
            f"the drag coefficient would be {cd:.4f}: no airplane has negative drag, so the linear drag polar of the "
            "data does not hold this far from their flight condition",
            f"alpha would be {a:.2f} deg, above alpha_max = {alpha_max:g} deg",
            f"{s} would be {d:.2f} deg, beyond {s}_min = {s_min:g} deg",
            f"{s} would be {d:.2f} deg, beyond {s}_max = {s_max:g} deg",
        ]
        violations = tuple(text for text, h in zip(texts, hit) if h)
        if check:
            where = f"{ac.name} cannot be trimmed with {_NAMES[s]} at {float(V[i]):.1f} m/s: "
            raise TrimError(where + "; ".join(violations))
    mach = ac.mach * V / ac.V
    if np.ndim(V) == 0 and np.abs(mach - ac.mach) > MACH_VALIDITY:  # single speeds only
        worst = float(mach)
        far = (
            f"{ac.name}: trim at Mach {worst:.2f}, far from the data's Mach {ac.mach:.3g} (more than {MACH_VALIDITY:g} "
            "away): the derivatives hold near one Mach number, so this trim is an extrapolation"
        )
        far += "; beyond Mach 1 it is meaningless" if worst >= 1 > ac.mach else ""
        warnings.warn(far, TrimWarning, stacklevel=2)
    data = (V, alpha, delta, CW, CD, CT, CT * q * ac.S, q, mach)
    return TrimPoint(getattr(ac, "name", ""), s, *map(_out, data), _out(~bad, bool), violations, _out(Cm), data=ac)


def speed_stability(
    ac: AircraftData, surface: str | None = None, speed=None, *, speed_derivatives: bool = True
) -> dict:
    """The slopes with speed of :func:`trim`'s curves, at constant altitude and weight.

    Arguments as :func:`trim`, but ``surface`` comes before ``speed``.  A positive ``"deflection"`` slope (trailing
    edge down to fly faster) is speed stability.

    Returns
    -------
    dict
        ``"alpha"`` and ``"deflection"`` (rad per m/s), ``"CTx"`` (per m/s) and ``"thrust"`` (N per m/s) at ``speed``.
    """
    s = _surface(surface, ac)
    t = trim(ac, speed, s, speed_derivatives=speed_derivatives, check=False)
    k = 1.0 if speed_derivatives else 0.0
    V = np.asarray(t.speed)
    CLd, Cmd, CDd = _control(ac, s)
    r1, r2 = -2.0 * t.CL / V - k * ac.CLu / ac.V, -k * (ac.Cmu + ac.CmTu) / ac.V
    da, dd = _solve(ac.CLalpha, CLd, ac.Cmalpha, Cmd, r1, r2)
    dCD = ac.CDalpha * da + CDd * dd + k * ac.CDu / ac.V
    climb = ac.m * ac.g * np.sin(ac.gamma) / (t.qbar * ac.S)
    dCT = dCD - 2.0 * climb / V
    dT = t.qbar * ac.S * dCT + t.CTx * _density(ac) * V * ac.S
    return {"alpha": da, "deflection": dd, "CTx": dCT, "thrust": dT}


@dataclass(frozen=True)
class Sideslip:
    """Steady straight flight with sideslip (arrays like ``beta``).

    Attributes
    ----------
    beta, da, dr, phi : float or numpy.ndarray
        Sideslip (positive: wind from the right), aileron, rudder and bank (positive right wing down), rad.
    feasible : bool or numpy.ndarray
        Aileron and rudder within ``da_max`` and ``dr_max``, and a bank that balances the side force
        (:math:`|\\sin\\phi| < 1`).
    """

    beta: float | np.ndarray
    da: float | np.ndarray
    dr: float | np.ndarray
    phi: float | np.ndarray
    feasible: bool | np.ndarray = True


def sideslip_per_beta(ac: AircraftData) -> dict:
    """Aileron, rudder and bank per radian of steady straight sideslip (small angles).

    From zero rolling and yawing moment (:math:`C_{n_\\beta} + C_{n_{T_\\beta}}`) and the side force balancing
    :math:`W\\phi\\cos\\theta_1`.

    Returns
    -------
    dict
        ``"da"``, ``"dr"``, ``"phi"``: rad per rad of sideslip.
    """
    Clb, Cnb = ac.Clbeta, ac.Cnbeta + ac.CnTbeta
    det = ac.Clda * ac.Cndr - ac.Cldr * ac.Cnda
    da = (-Clb * ac.Cndr + Cnb * ac.Cldr) / det
    dr = (-Cnb * ac.Clda + Clb * ac.Cnda) / det
    side = ac.Cybeta + ac.Cyda * da + ac.Cydr * dr
    phi = -side / (_weight_coefficient(ac) / np.cos(ac.gamma) * np.cos(ac.theta1))
    return {"da": da, "dr": dr, "phi": phi}


def steady_sideslip(ac: AircraftData, beta) -> Sideslip:
    """Steady straight sideslip at ``beta`` (rad, array_like): the aileron, rudder and bank it needs.

    Aileron and rudder are linear in ``beta`` (:func:`sideslip_per_beta`); the bank is
    :math:`\\sin\\phi = -C_y/(C_W\\cos\\theta_1)`, :math:`C_W = W/\\bar q S`.
    """
    b = np.asarray(beta, dtype=float)
    g = sideslip_per_beta(ac)
    da, dr = g["da"] * b, g["dr"] * b
    side = ac.Cybeta * b + ac.Cyda * da + ac.Cydr * dr
    sin_phi = -side / (ac.m * ac.g / (ac.qbar * ac.S) * np.cos(ac.theta1))
    phi = np.arcsin(np.clip(sin_phi, -1.0, 1.0))
    ok = (np.abs(da) <= ac.da_max) & (np.abs(dr) <= ac.dr_max) & (np.abs(sin_phi) < 1.0)
    return Sideslip(_out(b), _out(da), _out(dr), _out(phi), _out(ok, bool))


def crosswind(ac: AircraftData, wind) -> Sideslip:
    """The wing-low sideslip that holds nose and track along the runway in a crosswind.

    ``wind`` is the crosswind, m/s (array_like), positive from the right; the result is :func:`steady_sideslip` at
    :math:`\\beta = \\arcsin(V_w/U_1)`.

    Raises
    ------
    ValueError
        If ``|wind|`` is not below the data's airspeed.
    """
    w = np.asarray(wind, dtype=float)
    if np.any(np.abs(w) >= ac.V):
        raise ValueError(f"wind must be slower than the airspeed {ac.V:.1f} m/s, not {float(np.max(np.abs(w))):g}")
    return steady_sideslip(ac, np.arcsin(w / ac.V))


def max_crosswind(ac: AircraftData) -> dict:
    """The largest crosswind a steady sideslip can hold within ``da_max`` and ``dr_max``, m/s.

    Returns
    -------
    dict
        ``"wind"`` (m/s), ``"beta"`` (rad), ``"limit"``: ``"aileron"`` or ``"rudder"``, the control that runs out first.
    """
    g = sideslip_per_beta(ac)
    by_da, by_dr = (getattr(ac, f"{c}_max") / abs(g[c]) if g[c] != 0 else math.inf for c in ("da", "dr"))
    beta = min(by_da, by_dr, math.pi / 2)
    return {"wind": ac.V * math.sin(beta), "beta": beta, "limit": "aileron" if by_da <= by_dr else "rudder"}


@dataclass(frozen=True)
class Turn:
    """A steady, level, coordinated turn (arrays like ``rate``).

    Attributes
    ----------
    rate, phi : float or numpy.ndarray
        Turn rate :math:`\\dot\\psi`, rad/s (positive: to the right), and bank angle, rad.
    load_factor : float or numpy.ndarray
        :math:`n = 1/\\cos\\phi`, g.
    p, q, r : float or numpy.ndarray
        Body rates in the stability axes, rad/s.
    beta, da, dr : float or numpy.ndarray
        The sideslip left in the turn (small), aileron and rudder, rad.
    alpha, deflection : float or numpy.ndarray
        Increments of angle of attack and of the pitch surface from straight flight at the same speed, rad.
    surface : str
        The pitch surface that moves in the turn.
    feasible : bool or numpy.ndarray
        Aileron, rudder and pitch surface within the data's limits, and the angle of attack below ``alpha_max``,
        counting the straight-flight :func:`trim` with :func:`default_surface`.
    """

    rate: float | np.ndarray
    phi: float | np.ndarray
    load_factor: float | np.ndarray
    p: float | np.ndarray
    q: float | np.ndarray
    r: float | np.ndarray
    beta: float | np.ndarray
    da: float | np.ndarray
    dr: float | np.ndarray
    alpha: float | np.ndarray
    deflection: float | np.ndarray
    surface: str = "de"
    feasible: bool | np.ndarray = True


def _lateral_matrix(ac: AircraftData) -> np.ndarray:
    """Rows (side force, rolling, yawing moment), columns (beta, da, dr) of the steady lateral balance."""
    return np.array(
        [[ac.Cybeta, ac.Cyda, ac.Cydr], [ac.Clbeta, ac.Clda, ac.Cldr], [ac.Cnbeta + ac.CnTbeta, ac.Cnda, ac.Cndr]]
    )


def coordinated_turn(ac: AircraftData, rate, surface: str = "de") -> Turn:
    """The steady level coordinated turn (zero side force) at the data's speed.

    Bank :math:`\\tan\\phi = \\dot\\psi U_1/g`, :math:`n = 1/\\cos\\phi`; stability-axis rates
    :math:`p = -\\dot\\psi\\sin\\theta_1`, :math:`q = \\dot\\psi\\sin\\phi\\cos\\theta_1`,
    :math:`r = \\dot\\psi\\cos\\phi\\cos\\theta_1`.  Sideslip, aileron and rudder solve the linear side-force, rolling
    and yawing balances with the gyroscopic moments; the pitch increments are :func:`pull_up`'s balance with the
    turn's :math:`n`, :math:`q` and gyroscopic pitching moment.

    Parameters
    ----------
    ac : Aircraft
    rate : float or array_like
        Turn rate :math:`\\dot\\psi`, rad/s (positive: to the right).
    surface : {"de", "ih"}
        The pitch surface that moves in the turn.

    Returns
    -------
    Turn
    """
    from .derivatives import stability_inertia

    s = _surface(surface)
    w = np.asarray(rate, dtype=float)
    V, th = ac.V, ac.theta1
    phi = np.arctan(w * V / ac.g)
    n = 1.0 / np.cos(phi)
    p = -w * np.sin(th) * np.ones_like(phi)
    q = w * np.sin(phi) * np.cos(th)
    r = w * np.cos(phi) * np.cos(th)
    inertia = stability_inertia(ac)
    Ixx, Iyy, Izz, Ixz = (inertia[k] for k in ("Ixx", "Iyy", "Izz", "Ixz"))
    qSb = ac.qbar * ac.S * ac.b
    ph, rh = p * ac.b / (2 * V), r * ac.b / (2 * V)
    side = -ac.Cyp * ph - ac.Cyr * rh
    roll = -ac.Clp * ph - ac.Clr * rh + ((Izz - Iyy) * q * r - Ixz * p * q) / qSb
    yaw = -ac.Cnp * ph - ac.Cnr * rh + ((Iyy - Ixx) * p * q + Ixz * q * r) / qSb
    rhs = np.stack([side, roll, yaw], -1)
    beta, da, dr = np.moveaxis(np.linalg.solve(_lateral_matrix(ac), rhs[..., None])[..., 0], -1, 0)
    qhat = q * ac.cbar / (2 * V)
    r1 = (n - 1.0) * _weight_coefficient(ac) - ac.CLq * qhat
    r2 = -ac.Cmq * qhat + ((Ixx - Izz) * p * r + Ixz * (p * p - r * r)) / (ac.qbar * ac.S * ac.cbar)
    dalpha, ddelta = _solve(*_pitch_matrix(ac, s), r1, r2)
    # straight flight trims with the default surface; ``s`` adds the turn's increment
    holds = default_surface(ac)
    straight = trim(ac, surface=holds, check=False)
    low, high = getattr(ac, f"{s}_min"), getattr(ac, f"{s}_max")
    base = straight.deflection if s == holds else 0.0
    ok = (np.abs(da) <= ac.da_max) & (np.abs(dr) <= ac.dr_max) & (base + ddelta >= low) & (base + ddelta <= high)
    ok = ok & (straight.alpha + dalpha <= ac.alpha_max)
    return Turn(*map(_out, (w, phi, n, p, q, r, beta, da, dr, dalpha, ddelta)), s, _out(ok, bool))


def cg_transfer(ac: AircraftData, cg) -> dict:
    """The derivatives about a moved centre of gravity (array_like ``cg``, fraction of :math:`\\bar c`).

    Returns the changed data keys, broadcast with ``cg``, for ``ac.replace(**...)`` or
    ``flightdyn.sweep.sweep(ac, **...)``: ``cg``, ``Cm0``, ``Cm1``, ``Cmu``, ``Cmalpha``, ``Cmalphadot``, ``Cmq``,
    ``CLq``, ``Cmde``, ``Cmih``, ``Cnbeta``, ``Cnp``, ``Cnr``, ``Cyr``, ``Clr``, ``Cnda``, ``Cndr``.  The airplane is
    not re-trimmed (``Cm1`` is the moment about the new point at the old settings; :func:`loading` re-trims).

    With :math:`\\Delta x` = ``cg - ac.cg`` along the stability x axis and :math:`k = \\Delta x\\,\\bar c/b`: moments
    move as :math:`C_m' = C_m + \\Delta x\\,C_N`, :math:`C_n' = C_n + k\\,C_y`, and angles as
    :math:`\\alpha = \\alpha' - 2\\Delta x\\,\\hat q`, :math:`\\beta = \\beta' + 2k\\,\\hat r`.  The :math:`\\dot q`,
    :math:`\\dot r` terms and a drag due to pitch rate are neglected; inertias, thrust derivatives and the force
    derivatives not listed are unchanged.
    """
    x = np.asarray(cg, dtype=float)
    dx = x - ac.cg
    k = dx * ac.cbar / ac.b
    CNa = normal_force_slope(ac)
    return {
        "cg": x,
        "Cm0": ac.Cm0 + dx * (ac.CL0 - ac.CD1 * ac.alpha),
        "Cm1": ac.Cm1 + dx * ac.CL1,
        "Cmu": ac.Cmu + dx * ac.CLu,
        "Cmalpha": ac.Cmalpha + dx * CNa,
        "Cmalphadot": ac.Cmalphadot + dx * ac.CLalphadot,
        "Cmq": ac.Cmq - 2 * dx * ac.Cmalpha + dx * ac.CLq - 2 * dx * dx * CNa,
        "CLq": ac.CLq - 2 * dx * CNa,
        "Cmde": ac.Cmde + dx * ac.CLde,
        "Cmih": ac.Cmih + dx * ac.CLih,
        "Cnbeta": ac.Cnbeta + k * ac.Cybeta,
        "Cnp": ac.Cnp + k * ac.Cyp,
        "Cnr": ac.Cnr + 2 * k * ac.Cnbeta + k * ac.Cyr + 2 * k * k * ac.Cybeta,
        "Cyr": ac.Cyr + 2 * k * ac.Cybeta,
        "Clr": ac.Clr + 2 * k * ac.Clbeta,
        "Cnda": ac.Cnda + k * ac.Cyda,
        "Cndr": ac.Cndr + k * ac.Cydr,
    }


def loading(ac: AircraftData, cg=None, m=None, surface: str | None = None) -> dict:
    """The data at another centre of gravity and weight, re-trimmed at the data's speed and altitude.

    For ``ac.replace(**loading(...))`` (scalars) or ``flightdyn.sweep.sweep(ac, **loading(...))`` (arrays; ``cg`` and
    ``m`` broadcast together).  :func:`cg_transfer` to ``cg``; mass ``m`` with the inertias scaled by it (radii of
    gyration kept); then the increments of :math:`\\alpha_1` and the ``surface`` (default :func:`default_surface`) that
    carry the extra weight and bring the moment about the new point to zero; ``CD1`` from them, ``CTx1`` equal to the
    new drag plus the data's climb term scaled with the weight, ``CTxu`` scaled with ``CTx1``, ``Cm1 = 0``.  At the
    data's own ``cg`` and ``m`` data with ``Cm1 = 0`` come back unchanged.

    Parameters
    ----------
    ac : Aircraft
    cg, m : float or array_like, optional
        Centre of gravity, fraction of :math:`\\bar c`, and mass, kg; the data's by default.
    surface : {"ih", "de"}, optional
        The trimming surface.

    Returns
    -------
    dict
        Data keys to arrays of the broadcast shape.

    Raises
    ------
    ValueError
        If a mass is not positive.
    """
    s = _surface(surface, ac)
    changes = cg_transfer(ac, ac.cg if cg is None else cg)
    mass = np.asarray(ac.m if m is None else m, dtype=float)
    if np.any(~(mass > 0)):
        raise ValueError("m must be a positive mass, kg")
    ratio = mass / ac.m
    shape = np.broadcast_shapes(np.shape(changes["cg"]), np.shape(mass))
    CLd, _, CDd = _control(ac, s)
    dCL = _weight_coefficient(ac) * (ratio - 1.0)  # the extra weight's lift
    dalpha, ddelta = _solve(ac.CLalpha, CLd, changes["Cmalpha"], changes[f"Cm{s}"], dCL, -changes["Cm1"])
    CD1 = ac.CD1 + ac.CDalpha * dalpha + CDd * ddelta
    CTx1 = CD1 + (ac.CTx1 - ac.CD1) * ratio
    inertias = {k: getattr(ac, k) * ratio for k in ("Ixx", "Iyy", "Izz", "Ixz")}
    trimmed = {"alpha": ac.alpha + dalpha, "CL1": ac.CL1 + dCL, "CD1": CD1, "CTx1": CTx1}
    new = {**changes, "m": mass, **inertias, **trimmed, "CTxu": ac.CTxu * CTx1 / ac.CTx1}
    return {k: np.broadcast_to(v, shape) for k, v in new.items()} | {"Cm1": np.zeros(shape)}


#: The most bank towards the live engines the minimum control speed may use, rad (14 CFR 25.149(b)).
VMCA_BANK_MAX = math.radians(5.0)


class PropulsionError(ValueError):
    """A data set without the ``[propulsion]`` section an engine-failure question needs."""


@dataclass(frozen=True)
class EngineOut:
    """Steady straight flight with one engine failed (:func:`engine_out`).

    Attributes
    ----------
    engine : int
        The failed engine, numbered from the left (1) as in ``engine_y``.
    speed : float
        True airspeed, m/s, at the data's altitude.
    phi, beta, da, dr : float
        Bank (positive right wing down), sideslip, aileron and rudder, rad.
    thrust_live, arm : float
        The thrust of the live engines together, N, and the failed engine's distance from the plane of symmetry, m.
    yawing_moment : float
        Yawing moment of the live engines' thrust and the failed engine's windmilling drag, N m (positive nose right).
    feasible : bool
        Aileron and rudder within ``da_max`` and ``dr_max``.
    reason : str
        Why not feasible ("" when feasible).
    """

    engine: int
    speed: float
    phi: float
    beta: float
    da: float
    dr: float
    thrust_live: float
    arm: float
    yawing_moment: float
    feasible: bool
    reason: str

    def as_dict(self) -> dict:
        """The JSON of ``flightdyn trim --engine-out``: SI, rad."""
        keys = "engine speed beta phi da dr thrust_live arm yawing_moment feasible reason".split()
        return {k: getattr(self, k) for k in keys}


def _propulsion(ac: AircraftData) -> dict:
    prop = getattr(ac, "propulsion", None)
    if not prop:
        raise PropulsionError(
            f"{getattr(ac, 'path', '<data>')}: no [propulsion] section: an engine failure needs engine_y (the "
            "engines' spanwise positions, m) and thrust_max (the take-off thrust of one engine, N)"
        )
    return prop


def critical_engine(ac: AircraftData) -> int:
    """The critical engine: the one farthest from the plane of symmetry, 1-based (the lower number of a tie)."""
    ys = _propulsion(ac)["engine_y"]
    far = max(abs(y) for y in ys)
    return next(i + 1 for i, y in enumerate(ys) if abs(y) == far)


def _engine(ac: AircraftData, engine: int) -> int:
    n = len(_propulsion(ac)["engine_y"])
    if isinstance(engine, bool) or not isinstance(engine, (int, np.integer)) or not 1 <= engine <= n:
        raise ValueError(f"engine must be a number from 1 to {n} (1: the leftmost), not {engine!r}")
    if n < 2:
        raise ValueError("a single-engine airplane has no asymmetric thrust when its engine fails")
    return int(engine)


def asymmetric_yawing_moment(
    ac: AircraftData, engine: int, speed: float | None = None, thrust: float | None = None
) -> float:
    """Yawing moment of the thrust with ``engine`` failed, N m (positive nose right).

    :math:`N = -\\sum_i y_i F_i`, with :math:`F_i` = ``thrust`` (default ``thrust_max``, N) for each live engine and
    ``-windmill_drag`` scaled by :math:`(V/U_1)^2` for the failed one; ``speed`` :math:`V`, m/s, defaults to the data's.
    """
    prop = _propulsion(ac)
    k = _engine(ac, engine) - 1
    V = ac.V if speed is None else float(speed)
    drag = prop["windmill_drag"] * (V / ac.V) ** 2
    T = prop["thrust_max"] if thrust is None else float(thrust)
    N = 0.0
    for i, y in enumerate(prop["engine_y"]):
        N += -y * (-drag if i == k else T)
    return N


def _failure_speed(ac: AircraftData, speed) -> float:
    V = ac.V if speed is None else float(speed)
    if not (math.isfinite(V) and V > 0):
        raise ValueError(f"speed must be a positive true airspeed in m/s, not {speed!r}")
    return V


def _failure_thrust(prop: dict, thrust) -> float:
    T = prop["thrust_max"] if thrust is None else float(thrust)
    if not (math.isfinite(T) and T >= 0):
        raise ValueError(f"thrust must be a thrust in N, 0 or more, not {thrust!r}")
    return T


def engine_out(
    ac: AircraftData,
    engine: int | None = None,
    *,
    bank: float = 0.0,
    speed: float | None = None,
    thrust: float | None = None,
):
    """The lateral trim with one engine failed: sideslip, aileron and rudder at a given bank.

    Steady straight flight with no rates, at ``speed``, the data's altitude and density and the coefficients of the
    data's flight condition: zero rolling moment, the side force balancing :math:`W\\cos\\theta_1\\sin\\phi` and the
    yawing moment balancing :func:`asymmetric_yawing_moment`.

    Parameters
    ----------
    ac : Aircraft
        With a ``[propulsion]`` section.
    engine : int, optional
        The failed engine, 1 to n from the left; default :func:`critical_engine`.
    bank : float
        Bank angle, rad, positive right wing down (towards the live engines when engine 1 fails).
    speed, thrust : float, optional
        True airspeed, m/s, default the data's; the thrust of each live engine, N, default ``thrust_max``.

    Returns
    -------
    EngineOut

    Raises
    ------
    PropulsionError
        If the data have no ``[propulsion]`` section.
    ValueError
        For an unknown engine, a single-engine airplane, a speed that is not positive, a bank of 90° or more, or a
        negative thrust.
    """
    prop = _propulsion(ac)
    engine = critical_engine(ac) if engine is None else _engine(ac, engine)
    V = _failure_speed(ac, speed)
    phi = float(bank)
    if not (math.isfinite(phi) and abs(phi) < math.pi / 2):
        raise ValueError(f"bank must be an angle between -90 and 90 deg, not {bank!r} rad")
    qbar = ac.qbar * (V / ac.V) ** 2
    T = _failure_thrust(prop, thrust)
    NT = asymmetric_yawing_moment(ac, engine, V, T)
    CW = ac.m * ac.g / (qbar * ac.S)
    rhs = np.array([-CW * math.cos(ac.theta1) * math.sin(phi), 0.0, -NT / (qbar * ac.S * ac.b)])
    beta, da, dr = (float(v) for v in np.linalg.solve(_lateral_matrix(ac), rhs))
    reasons = [
        f"the {name} would need {math.degrees(x):.1f} deg, beyond its {math.degrees(x_max):.0f} deg"
        for name, x, x_max in (("rudder", dr, ac.dr_max), ("aileron", da, ac.da_max))
        if abs(x) > x_max
    ]
    live, arm = (len(prop["engine_y"]) - 1) * T, abs(prop["engine_y"][engine - 1])
    return EngineOut(engine, V, phi, beta, da, dr, live, arm, NT, not reasons, "; ".join(reasons))


def zero_sideslip_bank(
    ac: AircraftData, engine: int | None = None, *, speed: float | None = None, thrust: float | None = None
) -> float:
    """The bank, rad, at which straight flight with ``engine`` failed needs no sideslip.

    :func:`engine_out`'s balances with :math:`\\beta = 0`; ``engine``, ``speed`` and ``thrust`` as there.

    Raises
    ------
    PropulsionError
        If the data have no ``[propulsion]`` section.
    ValueError
        For an unknown engine, a single-engine airplane, a speed that is not a positive finite number, a thrust that
        is negative or not finite, or if no bank balances the controls' side force.
    """
    prop = _propulsion(ac)
    engine = critical_engine(ac) if engine is None else _engine(ac, engine)
    V = _failure_speed(ac, speed)
    qbar = ac.qbar * (V / ac.V) ** 2
    T = _failure_thrust(prop, thrust)
    NT = asymmetric_yawing_moment(ac, engine, V, T)
    CW = ac.m * ac.g / (qbar * ac.S)
    M = np.array([[CW * math.cos(ac.theta1), ac.Cyda, ac.Cydr], [0.0, ac.Clda, ac.Cldr], [0.0, ac.Cnda, ac.Cndr]])
    sin_phi = float(np.linalg.solve(M, [0.0, 0.0, -NT / (qbar * ac.S * ac.b)])[0])
    if abs(sin_phi) >= 1:
        raise ValueError("no bank gives zero sideslip: the weight cannot balance the controls' side force")
    return math.asin(sin_phi)


def _control_use(ac: AircraftData, t: EngineOut) -> tuple[float, float]:
    return abs(t.dr) / ac.dr_max, abs(t.da) / ac.da_max


def _vmca_at(ac: AircraftData, engine: int, bank: float) -> tuple[float, str]:
    """The lowest speed at which the controls hold the failure at ``bank``, and the control at its limit."""
    from scipy.optimize import brentq

    def excess(V):
        return max(_control_use(ac, engine_out(ac, engine, bank=bank, speed=V))) - 1.0

    hi = ac.V
    while excess(hi) > 0:
        hi *= 2.0
        if hi > 20 * ac.V:
            raise ValueError("no speed up to 20 times the data's holds the failure within the control travel")
    lo = 0.01 * ac.V
    if excess(lo) <= 0:
        return lo, "none"
    V = brentq(excess, lo, hi, xtol=1e-9, rtol=1e-12)
    r, a = _control_use(ac, engine_out(ac, engine, bank=bank, speed=V))
    return V, "rudder" if r >= a else "aileron"


@dataclass(frozen=True)
class MinimumControlSpeed:
    """The minimum control speed in the air, V_MCA (:func:`vmca`).

    Attributes
    ----------
    vmca : float
        True airspeed, m/s, at the data's altitude.
    limiting : str
        ``"rudder"`` or ``"aileron"``, the control at its limit there; ``"none"`` if the controls hold the failure down
        to 1 % of the data's speed (then ``vmca`` is that speed).
    bank : float
        The bank used, rad, positive right wing down (towards the live engines).
    thrust, arm : float
        The maximum thrust of one engine, N, and the failed engine's spanwise distance from the plane of symmetry, m.
    engine : int
        The failed engine.
    trim : EngineOut
        The lateral trim at V_MCA.
    at_limit : tuple of str
        Every limit reached there: ``"rudder"``, ``"aileron"`` (within 10⁻⁶ of its travel) and ``"bank"``
        (:data:`VMCA_BANK_MAX`, when :func:`vmca` chose the bank).
    """

    vmca: float
    limiting: str
    bank: float
    thrust: float
    arm: float
    engine: int
    trim: EngineOut
    at_limit: tuple = ()

    def as_dict(self) -> dict:
        """The JSON of ``flightdyn vmc``: SI, rad."""
        own = {k: getattr(self, k) for k in ("vmca", "limiting", "bank", "thrust", "arm", "engine")}
        return own | {"at_limit": list(self.at_limit)} | {k: getattr(self.trim, k) for k in ("beta", "da", "dr")}


def vmca(ac: AircraftData, bank: float | None = None, engine: int | None = None) -> MinimumControlSpeed:
    """The minimum control speed in the air with an engine failed (14 CFR 25.149).

    The lowest speed at which :func:`engine_out` holds straight flight within ``dr_max`` and ``da_max``, the other
    engines at ``thrust_max``, at the data's ``cg``.  Pedal force is not modelled.

    Parameters
    ----------
    ac : Aircraft
        With a ``[propulsion]`` section and finite ``dr_max``, ``da_max``.
    bank : float, optional
        The bank, rad, towards the live engines (only its magnitude is used); default: the most favourable bank from 0
        to :data:`VMCA_BANK_MAX`.
    engine : int, optional
        Default :func:`critical_engine`.

    Returns
    -------
    MinimumControlSpeed

    Raises
    ------
    PropulsionError
        If the data have no ``[propulsion]`` section.
    ValueError
        Without finite ``dr_max`` and ``da_max``, for a bank of 90° or more, or if the controls hold the failure at
        none of 1, 2, 4, 8 and 16 times the data's speed.
    """
    from scipy.optimize import minimize_scalar

    prop = _propulsion(ac)
    engine = critical_engine(ac) if engine is None else _engine(ac, engine)
    if not (math.isfinite(ac.dr_max) and math.isfinite(ac.da_max)):
        raise ValueError("the minimum control speed needs the control travel: dr_max and da_max in [limits]")
    side = -1.0 if prop["engine_y"][engine - 1] > 0 else 1.0  # bank away from the failed engine
    if bank is None:
        ends = (0.0, VMCA_BANK_MAX)
        best = minimize_scalar(
            lambda b: _vmca_at(ac, engine, side * b)[0], bounds=ends, method="bounded", options={"xatol": 1e-11}
        )
        candidates = {b: _vmca_at(ac, engine, side * b) for b in (*ends, float(best.x))}
        b = min(candidates, key=lambda k: candidates[k][0])
    else:
        b = abs(float(bank))
        if not (math.isfinite(b) and b < math.pi / 2):
            raise ValueError(f"bank must be an angle between 0 and 90 deg, not {bank!r} rad")
    V, limiting = _vmca_at(ac, engine, side * b)
    t = engine_out(ac, engine, bank=side * b, speed=V)
    at_limit = tuple(name for name, use in zip(("rudder", "aileron"), _control_use(ac, t)) if use >= 1.0 - 1e-6)
    if bank is None and b >= VMCA_BANK_MAX - 1e-9:
        at_limit += ("bank",)
    arm = abs(prop["engine_y"][engine - 1])
    return MinimumControlSpeed(V, limiting, side * b, prop["thrust_max"], arm, engine, t, at_limit)


def downwash_gradient(wing_lift_slope: float, aspect_ratio: float) -> float:
    """Downwash gradient estimate :math:`d\\epsilon/d\\alpha = 2C_{L_{\\alpha,w}}/(\\pi A)` (lift slope per rad)."""
    return 2.0 * wing_lift_slope / (math.pi * aspect_ratio)


def tail_buildup(ac: AircraftData, tail_area: float, tail_arm: float, downwash: float) -> dict:
    """The horizontal tail's share of the pitch stiffness and of the neutral point.

    Takes :math:`C_{L_{i_h}} = \\eta\\,(S_t/S)\\,C_{L_{\\alpha,t}}` from the data, the tail's lift slope
    :math:`\\Delta C_{L_\\alpha} = C_{L_{i_h}}(1 - d\\epsilon/d\\alpha)` and
    :math:`\\Delta C_{m_\\alpha} = -\\eta V_H C_{L_{\\alpha,t}}(1 - d\\epsilon/d\\alpha)`,
    :math:`V_H = S_t l_t/S\\bar c`; the wing-body's aerodynamic centre is the one that makes the lift-weighted mean of
    the two centres the data's :func:`neutral_point`.

    Parameters
    ----------
    ac : Aircraft
    tail_area, tail_arm, downwash : float
        :math:`S_t`, m², :math:`l_t`, m (centre of gravity to the tail's aerodynamic centre), and
        :math:`d\\epsilon/d\\alpha`.

    Returns
    -------
    dict
        ``eta_CLa_t`` (:math:`\\eta C_{L_{\\alpha,t}}`, per rad, from ``CLih``), ``VH``, ``arm_data`` (:math:`l_t`
        implied by ``Cmih/CLih``, m), ``dCma_tail`` and ``dCLa_tail`` (per rad), ``CNa_wb`` (the rest of the
        normal-force slope), ``h_ac_t`` and ``h_ac_wb`` (the aerodynamic centres, fractions of :math:`\\bar c`),
        ``np_shift`` (:math:`h_n - h_{ac,wb}`, the tail's share of the neutral point) and ``Cma_wb`` (the wing-body's
        pitch stiffness about the centre of gravity).
    """
    eta_a = ac.CLih * ac.S / tail_area
    VH = tail_area * tail_arm / (ac.S * ac.cbar)
    dCLa = ac.CLih * (1.0 - downwash)
    CNa = normal_force_slope(ac)
    CNa_wb = CNa - dCLa
    hn = neutral_point(ac)
    h_t = ac.cg + tail_arm / ac.cbar
    h_wb = (CNa * hn - dCLa * h_t) / CNa_wb
    return {
        "eta_CLa_t": eta_a,
        "VH": VH,
        "arm_data": -ac.Cmih / ac.CLih * ac.cbar,
        "dCma_tail": -eta_a * VH * (1.0 - downwash),
        "dCLa_tail": dCLa,
        "CNa_wb": CNa_wb,
        "h_ac_t": h_t,
        "h_ac_wb": h_wb,
        "np_shift": hn - h_wb,
        "Cma_wb": CNa_wb * (ac.cg - h_wb),
    }


def stick_free_neutral_point(
    ac: AircraftData, Cha: float, Chd: float, tail_area: float, tail_arm: float, downwash: float
) -> float:
    """The stick-free neutral point, fraction of :math:`\\bar c`, with assumed hinge moments.

    :func:`tail_buildup`'s lift-weighted mean with the tail's lift slope times
    :math:`f = 1 - \\tau C_{h_\\alpha}/C_{h_\\delta}`, :math:`\\tau = C_{L_{\\delta_e}}/C_{L_{i_h}}`.  ``Cha``, ``Chd``:
    the elevator's hinge-moment derivatives, per rad; the other arguments as :func:`tail_buildup`.
    """
    t = tail_buildup(ac, tail_area, tail_arm, downwash)
    tail = (1.0 - (ac.CLde / ac.CLih) * Cha / Chd) * t["dCLa_tail"]
    return (t["CNa_wb"] * t["h_ac_wb"] + tail * t["h_ac_t"]) / (t["CNa_wb"] + tail)


def _force_per_margin(ac: AircraftData, Chd, elevator_area, elevator_chord, gearing, eta) -> float:
    """:math:`G\\eta S_e c_e (W/S)(C_{h_\\delta}/C_{m_{\\delta_e}})`: stick force per unit margin, N."""
    return gearing * eta * elevator_area * elevator_chord * (ac.m * ac.g / ac.S) * (Chd / ac.Cmde)


def stick_force_per_speed(
    ac: AircraftData,
    Cha: float,
    Chd: float,
    tail_area: float,
    tail_arm: float,
    downwash: float,
    elevator_area: float,
    elevator_chord: float,
    gearing: float,
    eta: float = 0.9,
) -> float:
    """The stick-force gradient at the data's speed of a manual elevator trimmed to zero force, N per m/s.

    :math:`dF/dV = -(2/V_1) G\\eta S_e c_e (W/S)(C_{h_\\delta}/C_{m_{\\delta_e}})(h_n' - h)`, with :math:`h_n'` of
    :func:`stick_free_neutral_point` (same first six arguments).  ``elevator_area``, ``elevator_chord`` in m², m;
    ``gearing`` :math:`G`, rad of elevator per m of stick travel; ``eta`` the tail's dynamic-pressure ratio.
    """
    hn_free = stick_free_neutral_point(ac, Cha, Chd, tail_area, tail_arm, downwash)
    return -2.0 / ac.V * _force_per_margin(ac, Chd, elevator_area, elevator_chord, gearing, eta) * (hn_free - ac.cg)


def drag_polar(ac: AircraftData) -> dict:
    """The parabolic drag polar :math:`C_D = C_{D_0} + KC_L^2` through the data's trim point, with its slope.

    :math:`K = C_{D_\\alpha}/(2C_{L_\\alpha}C_{L_1})`, :math:`C_{D_0} = C_{D_1} - KC_{L_1}^2`.  Returns ``CD0``, ``K``,
    the span efficiency ``e`` = :math:`1/(\\pi A K)`, ``LD_max`` = :math:`1/(2\\sqrt{KC_{D_0}})` and ``CL_md`` =
    :math:`\\sqrt{C_{D_0}/K}` (least drag).
    """
    K = ac.CDalpha / (2.0 * ac.CLalpha * ac.CL1)
    CD0 = ac.CD1 - K * ac.CL1**2
    e = 1.0 / (math.pi * (ac.b**2 / ac.S) * K)
    return {"CD0": CD0, "K": K, "e": e, "LD_max": 1.0 / (2.0 * math.sqrt(K * CD0)), "CL_md": math.sqrt(CD0 / K)}


def thrust_required(ac: AircraftData, speed) -> np.ndarray:
    """The drag in steady level flight at ``speed`` (m/s, array_like), N: the polar of :func:`drag_polar` at the
    data's weight and air density."""
    V = np.asarray(speed, dtype=float)
    p = drag_polar(ac)
    qbar = 0.5 * _density(ac) * V**2
    CL = ac.m * ac.g / (qbar * ac.S)
    return _out(qbar * ac.S * (p["CD0"] + p["K"] * CL**2))


def minimum_drag_speed(ac: AircraftData) -> float:
    """The speed of least drag in level flight, m/s: where the lift coefficient is :func:`drag_polar`'s ``CL_md``."""
    return math.sqrt(2.0 * ac.m * ac.g / (_density(ac) * ac.S * drag_polar(ac)["CL_md"]))


def munk_fuselage(ac: AircraftData, length: float, diameter: float, fill: float = 0.8) -> dict:
    """Munk's slender-body estimate of a fuselage's pitch stiffness, per rad.

    :math:`\\Delta C_{m_\\alpha} = 2(k_2 - k_1)\\mathcal V/(S\\bar c)`, with the apparent-mass factors :math:`k_1, k_2`
    of a prolate spheroid of fineness ``length/diameter`` and :math:`\\mathcal V` ``fill`` times the volume of the
    cylinder of ``length`` and ``diameter`` (m).  No wing upwash or downwash.

    Returns ``k1``, ``k2``, ``volume`` (m³) and ``dCma`` (per rad, positive: destabilising).
    """
    f = length / diameter
    e = math.sqrt(1.0 - 1.0 / f**2)
    L = math.log((1.0 + e) / (1.0 - e))
    a0 = 2.0 * (1.0 - e**2) / e**3 * (0.5 * L - e)
    b0 = 1.0 / e**2 - (1.0 - e**2) / (2.0 * e**3) * L
    k1, k2 = a0 / (2.0 - a0), b0 / (2.0 - b0)
    vol = fill * math.pi * diameter**2 * length / 4.0
    return {"k1": k1, "k2": k2, "volume": vol, "dCma": 2.0 * (k2 - k1) * vol / (ac.S * ac.cbar)}


def stick_force_per_g(
    ac: AircraftData,
    Cha: float,
    Chd: float,
    tail_area: float,
    tail_arm: float,
    downwash: float,
    elevator_area: float,
    elevator_chord: float,
    gearing: float,
    eta: float = 0.9,
) -> float:
    """The pull per g of a manual elevator in a steady pull-up, N per g.

    :math:`dF/dn = G\\eta S_e c_e (W/S)(C_{h_\\delta}/C_{m_{\\delta_e}})(h_m' - h)`, with the stick-free manoeuvre point
    :math:`h_m' = h_n' - C'_{m_q,np}/2\\mu`, the tail's share of :math:`C_{m_q}` reduced by
    :func:`stick_free_neutral_point`'s factor :math:`f`.  Arguments as :func:`stick_force_per_speed`.
    """
    t = tail_buildup(ac, tail_area, tail_arm, downwash)
    f = 1.0 - (ac.CLde / ac.CLih) * Cha / Chd
    cmq_free = ac.Cmq - (1.0 - f) * (2.0 * t["dCma_tail"] / (1.0 - downwash) * tail_arm / ac.cbar)
    hn_free = stick_free_neutral_point(ac, Cha, Chd, tail_area, tail_arm, downwash)
    CNa = normal_force_slope(ac)
    cma_free = -CNa * (hn_free - ac.cg)
    cmq_np = cmq_free - cma_free * ac.CLq / CNa
    hm_free = hn_free - cmq_np / (2.0 * relative_density(ac))
    return _force_per_margin(ac, Chd, elevator_area, elevator_chord, gearing, eta) * (hm_free - ac.cg)
