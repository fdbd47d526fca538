"""The nonlinear six-degree-of-freedom equations of motion: trimmed, integrated and linearised.

A rigid airplane over a flat, non-rotating earth with uniform gravity, in still air of constant density (or,
with ``density="isa"``, the standard atmosphere's density at each height).  The equations of motion are
:mod:`flightdyn.rigidbody`'s; the aerodynamic model (:mod:`flightdyn.aerodynamics`) is the coefficient form
(default) or the dimensional derivatives about the data's steady state (``aerodynamics="derivatives"``).  The
:math:`\\dot\\alpha` terms are solved exactly.

Body axes are the stability axes of the trim: x along the steady velocity, :math:`\\alpha_1` below the reference
line of :math:`C_{L_0}, C_{m_0}`; :math:`\\alpha, \\beta` are measured from them (zero at trim).  Inertias are
:func:`flightdyn.derivatives.stability_inertia`'s.  Linearised about the trim (:meth:`NonlinearModel.linearize`),
the model is :mod:`flightdyn.linear`'s for ``trim.data_at_trim``.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import root

from .aerodynamics import DENSITIES, MODELS
from .aircraft import Aircraft
from .derivatives import stability_inertia
from .equilibrium import SURFACES, TrimError, TrimPoint
from .linear import LATERAL_INPUTS, LATERAL_STATES, LONGITUDINAL_INPUTS, LONGITUDINAL_STATES
from .rigidbody import STATES, RigidBody, earth_velocity

__all__ = [
    "STATES", "STATE_UNITS", "CONTROLS", "PERTURBATIONS", "NonlinearModel", "Simulation", "Release", "simulate",
    "jacobian", "mode_initial_state", "linear_release", "release", "to_perturbations", "from_perturbations",
    "states_from_perturbations",
]  # fmt: skip

STATE_UNITS = dict(zip(STATES, ["m/s"] * 3 + ["rad/s"] * 3 + ["rad"] * 3 + ["m"] * 3))
#: Control increments from trim a ``controls`` function may return (rad; CTx dimensionless; N, an
#: added yawing moment, N m).
CONTROLS = ("de", "ih", "da", "dr", "CTx", "N")
#: The linear model's states, as functions of the nonlinear state (see :func:`to_perturbations`).
PERTURBATIONS = LONGITUDINAL_STATES + LATERAL_STATES


class NonlinearModel:
    """The 6-DOF equations for one aircraft, about its trim.

    Parameters
    ----------
    ac : Aircraft
    trim_point : flightdyn.equilibrium.TrimPoint, optional
        A trim computed before; by default the model's own (see ``trim``).
    aerodynamics : {"coefficients", "derivatives"}
        The aerodynamic model (:mod:`flightdyn.aerodynamics`).
    surface : {"de", "ih"}
        The surface that trims in pitch (the other stays at 0).
    speed : float, optional
        Trim speed, m/s (default: the data's ``V``, or the ``trim_point``'s), at the data's altitude, weight and
        density; coefficient aerodynamics only.
    density : {"constant", "isa"}
        The data's density everywhere, or the standard atmosphere's at each height (coefficient aerodynamics
        only; :func:`flightdyn.aerodynamics.coefficient_model`).  The trim is the same.

    Attributes
    ----------
    trim : flightdyn.equilibrium.TrimPoint
        Steady straight flight at ``speed`` and the data's flight-path angle, wings level: angle of attack,
        trimming surface and thrust from :func:`scipy.optimize.root` (``residual`` is what is left).  With
        ``aerodynamics="derivatives"``, the data's own steady state (``surface`` is not used).
    U1 : float
        Trim speed, m/s: the trim's (``speed``, the ``trim_point``'s, or the data's ``V``).
    alpha1 : float
        Trim angle of attack, rad.
    rho : float
        Air density, kg/m³: :math:`2\\bar q/V^2` of the data.
    inertia : dict
        ``Ixx, Iyy, Izz, Ixz`` in the trim stability axes, kg m².
    body : RigidBody
        Mass, inertia and gravity with the equations of motion.

    Raises
    ------
    ValueError
        For an unknown ``aerodynamics``, ``density`` or ``surface``, ``density="isa"`` or a ``speed`` with
        derivative aerodynamics, or a ``speed`` that is not the ``trim_point``'s.
    flightdyn.equilibrium.TrimError
        If the root-finder finds no steady flight.
    """

    def __init__(
        self,
        ac: Aircraft,
        trim_point: TrimPoint | None = None,
        *,
        aerodynamics: str = "coefficients",
        surface: str = "de",
        speed: float | None = None,
        density: str = "constant",
    ):
        for what, value, allowed in (("aerodynamics", aerodynamics, MODELS), ("density", density, DENSITIES)):
            if value not in allowed:
                raise ValueError(f"{what} must be one of {', '.join(allowed)}, not {value!r}")
        if density != "constant" and aerodynamics != "coefficients":
            raise ValueError("a varying density needs aerodynamics='coefficients'")
        if surface not in SURFACES:
            raise ValueError(f"surface must be one of {', '.join(SURFACES)}, not {surface!r}")
        if speed is not None and aerodynamics == "derivatives":
            raise ValueError(
                "speed is for aerodynamics='coefficients': the derivative model flies about the data's "
                f"steady state, at V = {ac.V:g} m/s"
            )
        if trim_point is not None and speed is not None and not math.isclose(speed, trim_point.speed, rel_tol=1e-12):
            raise ValueError(f"speed {speed:g} m/s is not the trim_point's speed, {trim_point.speed:g} m/s")
        self.data = ac
        self.aerodynamics = aerodynamics
        self.U1 = float(ac.V if speed is None else speed) if trim_point is None else float(trim_point.speed)
        self.rho = 2.0 * ac.qbar / ac.V**2
        self.g = ac.g
        self.density = density
        self._loads = MODELS[aerodynamics](ac, density=density) if density != "constant" else MODELS[aerodynamics](ac)
        self._set_alpha(ac.alpha)
        if trim_point is None:
            trim_point = _data_trim(self) if aerodynamics == "derivatives" else _solve_trim(self, surface, self.U1)
        self.trim = trim_point
        # the thrust setting: the trim's thrust coefficient less the part the speed derivative adds
        self._CTx = float(trim_point.CTx) - ac.CTxu * (float(trim_point.speed) - ac.V) / ac.V
        self._set_alpha(float(self.trim.alpha))

    def _set_alpha(self, alpha1: float) -> None:
        """Set the trim angle of attack, and with it the stability axes and inertias."""
        self.alpha1 = alpha1
        axes = self.data if self.aerodynamics == "derivatives" else self.data.replace(alpha=alpha1)
        self.inertia = stability_inertia(axes)
        self.body = RigidBody(self.data.m, self.inertia, self.g)

    # -- the equations ---------------------------------------------------
    def accelerations(self, x, de: float, ih: float, da: float, dr: float, CTx: float, N: float = 0.0):
        """Time derivative of the state for absolute control settings.

        Parameters
        ----------
        x : sequence of float
            The 12 states of :data:`~flightdyn.rigidbody.STATES` (SI).
        de, ih, da, dr : float
            Elevator, stabiliser, aileron and rudder deflections, rad.
        CTx : float
            Thrust-setting coefficient (coefficient aerodynamics: thrust
            :math:`= \\bar q S(C_{T_x} + C_{T_{x_u}}\\hat u)`; derivative aerodynamics: it adds
            :math:`\\bar q_1 S(C_{T_x} - C_{T_{x_1}})` to the force :math:`X`).
        N : float
            A yawing moment added to the aerodynamic one, N m, positive nose right (e.g.
            :func:`flightdyn.equilibrium.asymmetric_yawing_moment`).

        Returns
        -------
        xdot : list of float
            The 12 derivatives.
        alphadot : float
            The rate of change of angle of attack, rad/s.
        """
        x = x.tolist() if isinstance(x, np.ndarray) else x
        loads, per_alphadot = self._loads(x, self.alpha1, de, ih, da, dr, CTx)
        if N:
            loads = [*loads[:5], loads[5] + N]
        return self.body.rates(x, loads, per_alphadot)

    def rhs(self, t: float, x, controls: Callable | None = None) -> list:
        """``dx/dt`` at time ``t`` for :func:`scipy.integrate.solve_ivp`.

        ``controls(t)``, if given, returns increments from trim keyed by :data:`CONTROLS`.
        """
        tr = self.trim
        if controls is None:
            return self.accelerations(x, tr.de, tr.ih, 0.0, 0.0, self._CTx, 0.0)[0]
        c = controls(t)
        de, ih, da, dr, ctx = (s + c.get(k, 0.0) for s, k in zip((tr.de, tr.ih, 0.0, 0.0, self._CTx), CONTROLS))
        return self.accelerations(x, de, ih, da, dr, ctx, c.get("N", 0.0))[0]

    # -- the linearisation -----------------------------------------------
    def _perturbation_rates(self, z, c) -> np.ndarray:
        """d/dt of the 9 perturbations (PERTURBATIONS) at perturbation ``z`` and control increments ``c``."""
        x = from_perturbations(self, **dict(zip(PERTURBATIONS, z)))
        tr = self.trim
        f, adot = self.accelerations(x, tr.de + c[0], tr.ih + c[1], c[2], c[3], self._CTx)
        u, v, w = x[0], x[1], x[2]
        V = math.sqrt(u * u + v * v + w * w)
        Vdot = (u * f[0] + v * f[1] + w * f[2]) / V
        betadot = (V * f[1] - v * Vdot) / (V * math.sqrt(V * V - v * v))
        return np.array([Vdot, adot, f[4], f[7], betadot, f[3], f[5], f[6], f[8]])

    def jacobians(self, step: float = 1e-6) -> tuple[np.ndarray, np.ndarray]:
        """Central-difference Jacobians of the perturbation rates at trim.

        Returns ``(J_x, J_u)``: 9 x 9 in the states of :data:`PERTURBATIONS` and 9 x 4 in the controls
        ``de, ih, da, dr``.  Steps: ``step * U1`` for ``u``, ``step`` (rad, rad/s) for the others.
        """
        rates = self._perturbation_rates
        h = np.array([step * self.U1] + [step] * 8)
        Jx, Ju = np.empty((9, 9)), np.empty((9, 4))
        for j in range(9):
            dz = np.zeros(9)
            dz[j] = h[j]
            Jx[:, j] = (rates(dz, np.zeros(4)) - rates(-dz, np.zeros(4))) / (2 * h[j])
        for j in range(4):
            dc = np.zeros(4)
            dc[j] = step
            Ju[:, j] = (rates(np.zeros(9), dc) - rates(np.zeros(9), -dc)) / (2 * step)
        return Jx, Ju

    def linearize(self, step: float = 1e-6, heading: bool = False) -> dict:
        """The linearisation at trim as python-control systems (finite differences).

        Parameters
        ----------
        step : float
            Step of the central differences, relative for ``u`` (see :meth:`jacobians`).
        heading : bool
            Include the heading ψ as a fifth lateral state, as ``flightdyn.lateral(ac, heading=True)``.

        Returns
        -------
        dict
            ``{"longitudinal": StateSpace, "lateral": StateSpace}`` with the signals of
            :func:`flightdyn.longitudinal <flightdyn.linear.longitudinal>` and
            :func:`flightdyn.lateral <flightdyn.linear.lateral>`: states ``u, alpha, q, theta``, inputs ``de, ih``;
            states ``beta, p, r, phi`` [``psi``], inputs ``da, dr``.  The coupling blocks are left out
            (:func:`jacobian` returns them).

        Examples
        --------
        >>> import flightdyn as fd
        >>> from flightdyn.nonlinear import NonlinearModel
        >>> sys = NonlinearModel(fd.load(), aerodynamics="derivatives").linearize()
        >>> sys["lateral"].state_labels, sys["lateral"].input_labels
        (['beta', 'p', 'r', 'phi'], ['da', 'dr'])
        """
        from .linear import _ss

        Jx, Ju = self.jacobians(step)
        sets = (
            ("longitudinal", [0, 1, 2, 3], [0, 1], LONGITUDINAL_STATES, LONGITUDINAL_INPUTS),
            ("lateral", [4, 5, 6, 7, 8][: 5 if heading else 4], [2, 3], LATERAL_STATES, LATERAL_INPUTS),
        )
        return {
            name: _ss(Jx[np.ix_(rows, rows)], Ju[np.ix_(rows, cols)], states[: len(rows)], inputs, name)
            for name, rows, cols, states, inputs in sets
        }


def _level_state(speed: float, ac: Aircraft) -> np.ndarray:
    """The state of wings-level flight at ``speed`` on the data's flight path and altitude."""
    x = np.zeros(12)
    x[0], x[7], x[11] = speed, ac.gamma, ac.h
    return x


def _data_trim(model: NonlinearModel) -> TrimPoint:
    """The data's own steady state, as a TrimPoint."""
    ac = model.data
    q = ac.qbar
    f = model.accelerations(_level_state(ac.V, ac), 0.0, 0.0, 0.0, 0.0, ac.CTx1)[0]
    return TrimPoint(
        aircraft=ac.name,
        surface="de",
        speed=float(ac.V),
        alpha=float(ac.alpha),
        deflection=0.0,
        CL=float(ac.CL1),
        CD=float(ac.CD1),
        CTx=float(ac.CTx1),
        thrust=float(ac.CTx1 * q * ac.S),
        qbar=float(q),
        mach=float(ac.mach),
        Cm=float(ac.Cm1),
        residual=float(max(abs(f[i]) for i in range(6))),
        data=ac,
    )


def _solve_trim(model: NonlinearModel, surface: str, speed: float) -> TrimPoint:
    """Find alpha, the trimming surface and thrust for steady straight flight at ``speed``, gamma."""
    ac = model.data
    gamma = ac.gamma
    x = _level_state(speed, ac)
    by_elevator = surface == "de"

    def settings(z):
        alpha1, pitch, ctx = z
        return alpha1, (pitch if by_elevator else 0.0), (0.0 if by_elevator else pitch), ctx

    def rates(alpha1, de, ih, ctx):
        model._set_alpha(alpha1)
        return model.accelerations(x, de, ih, 0.0, 0.0, ctx)[0]

    def residual(z):
        f = rates(*settings(z))
        return [f[0] / model.g, f[2] / model.g, f[4] * ac.cbar / model.g]

    # initial guess: lift = weight on the data's lift slope, no surface, thrust = drag
    q = 0.5 * model.rho * speed**2
    cl = ac.m * ac.g * math.cos(gamma) / (q * ac.S)
    alpha0 = ac.alpha + (cl - ac.CL1) / ac.CLalpha
    guess = [alpha0, 0.0, ac.CD1 + math.sin(gamma) * ac.m * ac.g / (q * ac.S)]
    sol = root(residual, guess, method="hybr", options={"xtol": 1e-13})
    # judged by the residual, not sol.success (hybr may report no progress at round-off)
    if not np.all(np.isfinite(sol.x)) or max(abs(r) for r in residual(sol.x)) > 1e-10:
        raise TrimError(
            f"no steady straight flight found for {ac.name} at {speed:.1f} m/s with {surface} trimming ({sol.message})"
        )
    alpha1, de, ih, ctx = (float(z) for z in settings(sol.x))
    f = rates(alpha1, de, ih, ctx)
    uhat = (speed - ac.V) / ac.V
    CL = ac.CL0 + ac.CLalpha * alpha1 + ac.CLde * de + ac.CLih * ih + ac.CLu * uhat
    CD = ac.CD0 + ac.CDalpha * alpha1 + ac.CDde * de + ac.CDih * ih + ac.CDu * uhat
    Cm = ac.Cm0 + ac.Cmalpha * alpha1 + ac.Cmde * de + ac.Cmih * ih + ac.Cmu * uhat
    CTx = ctx + ac.CTxu * uhat
    return TrimPoint(
        aircraft=ac.name,
        surface=surface,
        speed=float(speed),
        alpha=alpha1,
        deflection=de if by_elevator else ih,
        CL=CL,
        CD=CD,
        CTx=CTx,
        thrust=CTx * q * ac.S,
        qbar=q,
        mach=ac.mach * speed / ac.V,
        Cm=Cm,
        residual=float(max(abs(f[i]) for i in range(6))),
        data=ac,
    )


@dataclass(frozen=True)
class Simulation:
    """A time history of the nonlinear model.

    Attributes
    ----------
    t : numpy.ndarray
        Times, s.
    x : numpy.ndarray
        States, shape ``(12, len(t))``, in the order of :data:`~flightdyn.rigidbody.STATES`.
    model : NonlinearModel
    nfev : int
        Evaluations of the right-hand side.
    """

    t: np.ndarray
    x: np.ndarray
    model: NonlinearModel = field(repr=False)
    nfev: int = 0

    def __getitem__(self, name: str) -> np.ndarray:
        """A state by name (:data:`~flightdyn.rigidbody.STATES`); the linear model's are :meth:`perturbations`."""
        return self.x[STATES.index(name)]

    def perturbations(self) -> dict[str, np.ndarray]:
        """The linear model's states along the history (see :func:`to_perturbations`)."""
        return to_perturbations(self.model, self.x)


def to_perturbations(model: NonlinearModel, x) -> dict[str, np.ndarray]:
    """The states of the linear model for nonlinear states ``x``.

    ``u`` is :math:`V - U_1`, ``alpha`` = :math:`\\arctan(w/u)` and ``beta`` = :math:`\\arcsin(v/V)` from the trim
    stability axes, ``theta`` the change from the trim's pitch attitude; ``p, q, r, phi, psi`` as they are.

    Parameters
    ----------
    model : NonlinearModel
    x : array_like
        Shape ``(12,)`` or ``(12, n)``.

    Returns
    -------
    dict
        Name -> array, for every name in :data:`PERTURBATIONS`.
    """
    x = np.asarray(x, dtype=float)
    u, v, w = x[0], x[1], x[2]
    V = np.sqrt(u * u + v * v + w * w)
    lon = {"u": V - model.U1, "alpha": np.arctan2(w, u), "q": x[4], "theta": x[7] - model.trim.state[7]}
    return {**lon, "beta": np.arcsin(v / V), "p": x[3], "r": x[5], "phi": x[6], "psi": x[8]}


def _check_perturbations(pert) -> None:
    unknown = set(pert) - set(PERTURBATIONS)
    if unknown:
        raise KeyError(f"unknown perturbation(s) {sorted(unknown)}; expected {PERTURBATIONS}")


def from_perturbations(model: NonlinearModel, **pert: float) -> np.ndarray:
    """The nonlinear state with the given perturbations from trim (the inverse of :func:`to_perturbations`).

    Parameters
    ----------
    model : NonlinearModel
    **pert : float
        Any of :data:`PERTURBATIONS` (SI); the others are zero.

    Returns
    -------
    numpy.ndarray
        12 states; position at the trim state's.

    Raises
    ------
    KeyError
        For a name not in :data:`PERTURBATIONS`.
    """
    _check_perturbations(pert)
    g = {k: float(pert.get(k, 0.0)) for k in PERTURBATIONS}
    V = model.U1 + g["u"]
    x = np.array(model.trim.state, dtype=float)
    x[0] = V * math.cos(g["alpha"]) * math.cos(g["beta"])
    x[1] = V * math.sin(g["beta"])
    x[2] = V * math.sin(g["alpha"]) * math.cos(g["beta"])
    x[3], x[4], x[5] = g["p"], g["q"], g["r"]
    x[6], x[7], x[8] = g["phi"], model.trim.state[7] + g["theta"], g["psi"]
    return x


def states_from_perturbations(model: NonlinearModel, t, pert: Mapping[str, np.ndarray]) -> np.ndarray:
    """Full 12-state histories from histories of perturbations, e.g. a linear response.

    Each sample is mapped with :func:`from_perturbations`; the position is the trapezoidal integral over ``t``
    of the velocity in earth axes, from the trim state's.

    Parameters
    ----------
    model : NonlinearModel
    t : array_like
        Times, s, increasing.
    pert : mapping
        Name (:data:`PERTURBATIONS`) -> array over ``t``; missing ones are 0.

    Returns
    -------
    numpy.ndarray
        Shape ``(12, len(t))``, the order of :data:`~flightdyn.rigidbody.STATES`.
    """
    t = np.asarray(t, dtype=float)
    n = len(t)
    cols = {k: np.broadcast_to(np.asarray(v, dtype=float), (n,)) for k, v in pert.items()}
    x = np.empty((12, n))
    for i in range(n):
        x[:, i] = from_perturbations(model, **{k: v[i] for k, v in cols.items()})
    rates = earth_velocity(x[0], x[1], x[2], x[6], x[7], x[8])
    for k, rate in zip((9, 10, 11), rates):
        steps = 0.5 * (rate[1:] + rate[:-1]) * np.diff(t)
        x[k] = model.trim.state[k] + np.concatenate([[0.0], np.cumsum(steps)])
    return x


def simulate(
    model: NonlinearModel,
    x0,
    t_end: float,
    t_eval=None,
    controls: Callable | None = None,
    method: str = "DOP853",
    rtol: float = 1e-9,
    atol=None,
    max_step: float = np.inf,
) -> Simulation:
    """Integrate the nonlinear model with :func:`scipy.integrate.solve_ivp`.

    Parameters
    ----------
    model : NonlinearModel
    x0 : array_like
        Initial state (12, SI); e.g. ``model.trim.state`` or :func:`from_perturbations`.
    t_end : float
        Final time, s (the start is 0).
    t_eval : array_like, optional
        Output times; by default the solver's own steps.
    controls : callable, optional
        ``controls(t) -> {"de": ..., ...}``: increments from trim (:data:`CONTROLS`).
    method, rtol, atol, max_step
        Passed to :func:`~scipy.integrate.solve_ivp`.  Default ``atol``: 1e-9 of the trim speed for
        velocities, 1e-11 for rates and angles, 1e-6 m for positions.

    Returns
    -------
    Simulation

    Raises
    ------
    RuntimeError
        If the integration fails.
    """
    if atol is None:
        atol = np.array([1e-9 * model.U1] * 3 + [1e-11] * 6 + [1e-6] * 3)
    fun = model.rhs if controls is None else (lambda t, x: model.rhs(t, x, controls))
    options = dict(method=method, t_eval=t_eval, rtol=rtol, atol=atol, max_step=max_step)
    sol = solve_ivp(fun, (0.0, float(t_end)), np.asarray(x0, dtype=float), **options)
    if sol.status < 0:
        raise RuntimeError(f"integration failed: {sol.message}")
    return Simulation(t=sol.t, x=sol.y, model=model, nfev=int(sol.nfev))


def jacobian(model: NonlinearModel, step: float = 1e-6) -> dict[str, np.ndarray]:
    """The state Jacobian at trim as arrays, with the blocks that couple the two sets.

    States ``[u, alpha, q, theta]`` and ``[beta, p, r, phi]`` (:func:`to_perturbations`); ``step`` as
    :meth:`NonlinearModel.linearize`.

    Returns
    -------
    dict
        ``"longitudinal"`` and ``"lateral"`` (4 x 4), and ``"coupling"``: the 8 x 8 matrix of all perturbations
        but the heading.
    """
    J = model.jacobians(step)[0][:8, :8]
    return {"longitudinal": J[:4, :4], "lateral": J[4:, 4:], "coupling": J}


def mode_initial_state(model: NonlinearModel, mode, amplitude: float) -> np.ndarray:
    """A disturbance along a mode's eigenvector, as a nonlinear state.

    Parameters
    ----------
    model : NonlinearModel
    mode : flightdyn.modes.Mode
        A mode of ``trim.data_at_trim``.
    amplitude : float
        The initial value of the mode's reference state (rad for theta, beta, phi).

    Returns
    -------
    numpy.ndarray
        :func:`from_perturbations` of :meth:`flightdyn.modes.Mode.initial_state`.
    """
    return from_perturbations(model, **mode.initial_state(amplitude))


def linear_release(model: NonlinearModel, t, **pert: float) -> dict[str, np.ndarray]:
    """The linear model's free response from a disturbed trim (:func:`control.initial_response`).

    :func:`flightdyn.linear.longitudinal` and :func:`flightdyn.linear.lateral` (``heading=True``) of
    ``trim.data_at_trim``; a set whose initial state is zero stays zero.

    Parameters
    ----------
    model : NonlinearModel
    t : array_like
        Times, s.
    **pert : float
        The initial perturbations, any of :data:`PERTURBATIONS` (SI); the others are zero.

    Returns
    -------
    dict
        Name -> array over ``t``, for every name in :data:`PERTURBATIONS`.

    Raises
    ------
    KeyError
        For a name not in :data:`PERTURBATIONS`.
    """
    import control

    from .linear import lateral, longitudinal

    _check_perturbations(pert)
    t = np.asarray(t, dtype=float)
    out = {}
    for states, system in ((LONGITUDINAL_STATES, longitudinal), (LATERAL_STATES, lambda a: lateral(a, heading=True))):
        x0 = np.array([float(pert.get(s, 0.0)) for s in states])
        if np.any(x0):
            z = np.asarray(control.initial_response(system(model.trim.data_at_trim), T=t, X0=x0).states)
        else:
            z = np.zeros((len(states), len(t)))
        out.update(zip(states, z))
    return out


@dataclass(frozen=True)
class Release:
    """One release from a disturbed trim, flown by the nonlinear and by the linear model.

    Attributes
    ----------
    t : numpy.ndarray
        Times, s.
    nonlinear : Simulation
        The nonlinear model's history over ``t``.
    linear : dict[str, numpy.ndarray]
        The linear model's perturbations over ``t`` (:func:`linear_release`).
    linear_states : numpy.ndarray
        ``linear`` as 12-state histories, shape ``(12, len(t))`` (:func:`states_from_perturbations`).
    """

    t: np.ndarray
    nonlinear: Simulation
    linear: dict
    linear_states: np.ndarray = field(repr=False)

    def histories(self) -> dict[str, np.ndarray]:
        """``{"nonlinear": (12, n), "linear": (12, n)}``, both in the order of :data:`~flightdyn.rigidbody.STATES`."""
        return {"nonlinear": self.nonlinear.x, "linear": self.linear_states}


def release(model: NonlinearModel, t, **pert: float) -> Release:
    """Release the airplane from trim with the given perturbations; fly both models.

    :func:`simulate` (default tolerances) from :func:`from_perturbations` of ``pert``, and :func:`linear_release`;
    controls stay at trim.

    Parameters
    ----------
    model : NonlinearModel
    t : array_like
        Output times, s, from 0, increasing.
    **pert : float
        Initial perturbations (:data:`PERTURBATIONS`, SI).

    Returns
    -------
    Release

    Examples
    --------
    >>> import math, numpy as np, flightdyn as fd
    >>> from flightdyn import nonlinear as nl
    >>> model = nl.NonlinearModel(fd.load("b747-200-cruise"))
    >>> bank = nl.release(model, np.linspace(0.0, 10.0, 501), phi=math.radians(30.0))
    >>> bank.histories()["nonlinear"].shape
    (12, 501)
    """
    t = np.asarray(t, dtype=float)
    sim = simulate(model, from_perturbations(model, **pert), t[-1], t_eval=t)
    lin = linear_release(model, t, **pert)
    return Release(t=t, nonlinear=sim, linear=lin, linear_states=states_from_perturbations(model, t, lin))
