"""Stability augmentation: feedback loops closed around the linear models.

The loops (:func:`yaw_damper`, :func:`pitch_damper`, :func:`autothrottle`, :func:`attitude_hold`)
are python-control systems with named signals.  Every gain is positive when the loop damps or
holds, with the data's signs (:math:`C_{n_{\\delta_r}} < 0`, :math:`C_{m_{\\delta_e}} < 0`).  The thrust increment
:math:`\\Delta C_{T_x} = \\Delta T/\\bar q_1 S` acts along the stability x axis through the centre of
gravity (:func:`longitudinal_with_thrust`).  A loop built without a gain uses the gain its
``design_*`` function finds for that airplane (found once per data set and kept).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import control
import numpy as np

from .aircraft import AircraftData
from .linear import LATERAL_STATES, LONGITUDINAL_STATES, lateral, longitudinal, longitudinal_matrices
from .modes import Mode, lateral_modes, longitudinal_modes, modes_from_matrix

__all__ = [
    "RUDDER_ACTUATOR_TAU", "ELEVATOR_ACTUATOR_TAU", "WASHOUT_TAU", "ENGINE_TAU", "DUTCH_ROLL_ZETA_TARGET",
    "SHORT_PERIOD_ZETA_TARGET", "PHUGOID_ZETA_TARGET", "ATTITUDE_SP_ZETA_FLOOR", "SEARCH_STEP", "PILOT_BANK_GAINS",
    "Design", "DesignError", "Margins", "lag", "longitudinal_with_thrust", "yaw_damper", "pitch_damper", "autothrottle",
    "attitude_hold", "yaw_damper_loop", "pitch_damper_loop", "autothrottle_loop", "attitude_loop", "margins",
    "closed_loop_modes", "augmented_modes", "design_yaw_damper", "design_pitch_damper", "design_autothrottle",
    "design_attitude_hold", "smallest_gain", "turn_entry", "coordinated_lateral", "time_to_bank",
]  # fmt: skip

#: Rudder actuator time constant, s (Franklin, Powell & Emami-Naeini's 747 yaw damper, 10/(s + 10)).
RUDDER_ACTUATOR_TAU = 0.1
#: Elevator actuator time constant, s (Etkin & Reid, *Dynamics of Flight*, Sec. 8.5).
ELEVATOR_ACTUATOR_TAU = 0.1
#: Washout time constant of the yaw damper, s (Franklin, Powell & Emami-Naeini's s/(s + 1/3)).
WASHOUT_TAU = 3.0
#: Engine (thrust) lag, s (Etkin & Reid, Sec. 8.5).
ENGINE_TAU = 3.5

#: Dutch-roll damping ratio :func:`design_yaw_damper` aims for.
DUTCH_ROLL_ZETA_TARGET = 0.3
#: Short-period damping ratio :func:`design_pitch_damper` aims for.
SHORT_PERIOD_ZETA_TARGET = 0.7
#: Phugoid damping ratio :func:`design_autothrottle` aims for.
PHUGOID_ZETA_TARGET = 0.3
#: Least short-period damping ratio :func:`design_attitude_hold` keeps.
ATTITUDE_SP_ZETA_FLOOR = 0.5
#: Step of the scan that brackets a design gain before the bisection (same unit as the gain).
SEARCH_STEP = 0.01
#: ``(k_phi, k_p)`` of the pilot holding a bank angle, ``da = k_phi (phi_cmd - phi) - k_p p``
#: (rad/rad, rad/(rad/s)); used by ``turn_entry``.
PILOT_BANK_GAINS = (3.0, 3.0)


class DesignError(ValueError):
    """No gain within the searched range meets the design target."""


@dataclass(frozen=True)
class Design:
    """A gain found by a design search.

    Attributes
    ----------
    loop : str
        ``"yaw damper"``, ``"pitch damper"``, ``"autothrottle"`` or ``"attitude hold"``.
    gain : float
        The gain found, in ``unit``.
    unit, target, search, aircraft : str
        The gain's unit; what it was searched for and how, in words; the data set's name.
    achieved : float
        The damping ratio the target is stated on, at ``gain``.
    parameters, modes : dict
        The loop's other values (time constants, inner gains); the closed loop's modes at ``gain``
        (:func:`closed_loop_modes`).
    """

    loop: str
    gain: float
    unit: str
    target: str
    achieved: float
    search: str
    aircraft: str
    parameters: dict = field(default_factory=dict)
    modes: dict = field(default_factory=dict, repr=False)


@dataclass(frozen=True)
class Margins:
    """Stability margins of a broken loop, as ``margins`` returns them.

    Attributes
    ----------
    gain, phase : float
        Gain margin, a factor > 1 (``inf`` if there is no phase crossover with :math:`|L| < 1`); phase margin, deg
        (``inf`` if the loop gain never crosses 1).
    w_gain, w_phase : float
        Frequency of the phase crossover where ``gain`` is read, and of the gain crossover where
        ``phase`` is read, rad/s; NaN if none.
    """

    gain: float
    phase: float
    w_gain: float
    w_phase: float

    @property
    def gain_db(self) -> float:
        """The gain margin in dB."""
        return 20.0 * math.log10(self.gain) if math.isfinite(self.gain) and self.gain > 0 else math.inf


# ---- Building blocks ----
def _time_constant(value, name: str) -> float:
    try:
        tau = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a time constant in s (0: none), not {value!r}") from None
    if not math.isfinite(tau) or tau < 0:
        raise ValueError(f"{name} must be a time constant >= 0 s (0: none), not {value!r}")
    return tau


def _gain(value, name: str) -> float:
    try:
        k = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number, not {value!r}") from None
    if not math.isfinite(k):
        raise ValueError(f"{name} must be a finite number, not {value!r}")
    return k


def _loop_gain(gain, which: str, ac: AircraftData, name: str = "gain") -> float:
    """``gain`` checked, or if None the gain that ``_design(which, ac)`` finds."""
    return _design(which, ac).gain if gain is None else _gain(gain, name)


def _static(k, inp, out: str, name: str):
    """``out = k inp``, no state; ``k`` a number, or a row of gains for a list of inputs."""
    row = np.atleast_2d(k)
    return control.ss(
        np.zeros((0, 0)), np.zeros((0, row.shape[1])), np.zeros((1, 0)), row, inputs=inp, outputs=out, name=name
    )


def lag(tau: float, inp: str, out: str, state: str, name: str):
    """A first-order lag, ``out = inp / (1 + tau s)``, as a named block for ``control.interconnect``.

    Parameters
    ----------
    tau : float
        Time constant, s; 0 gives a unit gain (no state).
    inp, out, state, name : str
        The input, output and state labels and the system's name.

    Returns
    -------
    control.StateSpace
    """
    if tau == 0:
        return _static(1.0, inp, out, name)
    return control.ss(
        [[-1.0 / tau]], [[1.0 / tau]], [[1.0]], [[0.0]], inputs=inp, outputs=out, states=[state], name=name
    )


def _washout(k: float, tau: float, inp: str, out: str, name: str):
    """``out = k tau s / (1 + tau s) inp`` = ``k (inp - x)``, ``x' = (inp - x)/tau``; ``k inp`` for ``tau = 0``."""
    if tau == 0:
        return _static(k, inp, out, name)
    return control.ss(
        [[-1.0 / tau]], [[1.0 / tau]], [[-k]], [[k]], inputs=inp, outputs=out, states=["washout"], name=name
    )


def longitudinal_with_thrust(ac: AircraftData):
    """The longitudinal model with a third input, the thrust-coefficient increment ``CTx``.

    States ``u, alpha, q, theta``; inputs ``de, ih`` (rad) and ``CTx``
    (:math:`\\Delta C_{T_x} = \\Delta T/\\bar q_1 S`); outputs the states and ``hdot``,
    :math:`U_1\\cos\\theta_1(\\theta - \\alpha) + u\\sin\\theta_1`, m/s.  The column of ``CTx``
    in B is :math:`[\\bar q_1 S/m, 0, 0, 0]`.
    """
    A, B = longitudinal_matrices(ac)
    bT = np.array([[ac.qbar * ac.S / ac.m], [0.0], [0.0], [0.0]])
    th = ac.theta1
    C = np.vstack([np.eye(4), [[math.sin(th), -ac.V * math.cos(th), 0.0, ac.V * math.cos(th)]]])
    labels = dict(states=list(LONGITUDINAL_STATES), inputs=["de", "ih", "CTx"], outputs=[*LONGITUDINAL_STATES, "hdot"])
    return control.ss(A, np.hstack([B, bT]), C, np.zeros((5, 3)), **labels, name="longitudinal")


def _close(blocks, inputs, outputs, name, check_unused=True):
    states = [s for sys in blocks for s in sys.state_labels]
    io = dict(inplist=list(inputs), outlist=list(outputs), inputs=list(inputs), outputs=list(outputs))
    return control.interconnect(blocks, check_unused=check_unused, states=states, name=name, **io)


# ---- The loops ----
def yaw_damper(
    ac: AircraftData,
    gain: float | None = None,
    washout: float = WASHOUT_TAU,
    actuator: float = RUDDER_ACTUATOR_TAU,
    *,
    heading: bool = False,
):
    """The lateral model with a yaw damper: yaw rate, washed out, fed back to the rudder.

    .. math::
        \\delta_{r,cmd} = \\delta_{r,pilot} + K_r \\frac{\\tau_w s}{1 + \\tau_w s} r, \\qquad
        \\delta_r = \\frac{\\delta_{r,cmd}}{1 + \\tau_a s}

    Parameters
    ----------
    ac : Aircraft
    gain : float, optional
        :math:`K_r`, rad of rudder per rad/s of yaw rate; positive damps.  Default: the gain
        :func:`design_yaw_damper` finds for ``ac``.
    washout, actuator : float
        :math:`\\tau_w` and :math:`\\tau_a`, s; 0 for no washout (``r`` fed back itself) or an ideal actuator.
    heading : bool
        Include the heading ψ (a fifth airplane state, after φ).

    Returns
    -------
    control.StateSpace
        States ``beta, p, r, phi`` (``psi``), ``washout`` and ``actuator:rudder`` (those present);
        inputs ``da`` and ``dr_pilot`` (rad); outputs the airplane's states, ``dr`` (the rudder
        deflection) and ``dr_yd`` (the damper's command), rad.
    """
    K, tw, ta = _loop_gain(gain, "yaw", ac), _time_constant(washout, "washout"), _time_constant(actuator, "actuator")
    plane = lateral(ac, heading=heading)
    damper = _washout(K, tw, "r", "dr_yd", "damper")
    servo = lag(ta, "dr_cmd", "dr", "actuator:rudder", "actuator")
    junction = control.summing_junction(inputs=["dr_pilot", "dr_yd"], output="dr_cmd", name="sum")
    outputs = [*plane.state_labels, "dr", "dr_yd"]
    return _close([plane, damper, servo, junction], ["da", "dr_pilot"], outputs, "yaw damper")


def pitch_damper(ac: AircraftData, gain: float | None = None, actuator: float = ELEVATOR_ACTUATOR_TAU):
    """The longitudinal model with a pitch damper: pitch rate fed back to the elevator.

    :math:`\\delta_{e,cmd} = \\delta_{e,pilot} + K_q q`, :math:`\\delta_e = \\delta_{e,cmd}/(1 + \\tau_a s)`.

    Parameters
    ----------
    ac : Aircraft
    gain : float, optional
        :math:`K_q`, rad of elevator per rad/s of pitch rate; positive damps.  Default: the gain
        :func:`design_pitch_damper` finds for ``ac``.
    actuator : float
        Elevator actuator time constant, s (0: ideal).

    Returns
    -------
    control.StateSpace
        States ``u, alpha, q, theta`` (and ``actuator:elevator``); inputs ``de_pilot`` (rad) and
        ``CTx`` (thrust-coefficient increment); outputs the states, ``hdot`` (m/s) and ``de`` (rad).
    """
    K, ta = _loop_gain(gain, "pitch", ac), _time_constant(actuator, "actuator")
    plane = longitudinal_with_thrust(ac)
    servo = lag(ta, "de_cmd", "de", "actuator:elevator", "actuator")
    fb = _static(K, "q", "de_pd", "damper")
    junction = control.summing_junction(inputs=["de_pilot", "de_pd"], output="de_cmd", name="sum")
    ih = _static(0.0, "CTx", "ih", "stabiliser")  # the stabiliser stays at trim
    blocks = [plane, servo, fb, junction, ih]
    return _close(blocks, ["de_pilot", "CTx"], [*LONGITUDINAL_STATES, "hdot", "de"], "pitch damper")


def autothrottle(ac: AircraftData, gain: float | None = None, engine: float = ENGINE_TAU):
    """The longitudinal model with an autothrottle: speed fed back to thrust through the engine lag.

    :math:`\\Delta C_{T_x,cmd} = \\Delta C_{T_x,pilot} - K_u u/U_1`,
    :math:`\\Delta C_{T_x} = \\Delta C_{T_x,cmd}/(1 + \\tau_e s)`.

    Parameters
    ----------
    ac : Aircraft
    gain : float, optional
        :math:`K_u`, thrust coefficient per unit of :math:`u/U_1` (the unit of :math:`C_{T_{x_u}}`); positive takes
        thrust off above trim speed.  Default: the gain :func:`design_autothrottle` finds for ``ac``.
    engine : float
        Engine lag, s (0: thrust follows the command at once).

    Returns
    -------
    control.StateSpace
        States ``u, alpha, q, theta`` (and ``engine``); inputs ``de`` (rad) and ``throttle`` (the
        pilot's thrust-coefficient increment); outputs the states, ``hdot`` (m/s) and ``CTx`` (the
        thrust-coefficient increment).
    """
    K, te = _loop_gain(gain, "throttle", ac), _time_constant(engine, "engine")
    plane = longitudinal_with_thrust(ac)
    motor = lag(te, "CTx_cmd", "CTx", "engine", "engine")
    fb = _static(-K / ac.V, "u", "CTx_at", "autothrottle")
    junction = control.summing_junction(inputs=["throttle", "CTx_at"], output="CTx_cmd", name="sum")
    ih = _static(0.0, "de", "ih", "stabiliser")
    blocks = [plane, motor, fb, junction, ih]
    return _close(blocks, ["de", "throttle"], [*LONGITUDINAL_STATES, "hdot", "CTx"], "autothrottle")


def attitude_hold(
    ac: AircraftData, gain: float | None = None, rate_gain: float | None = None, actuator: float = ELEVATOR_ACTUATOR_TAU
):
    """The longitudinal model holding a pitch attitude with the elevator.

    :math:`\\delta_{e,cmd} = K_\\theta(\\theta - \\theta_{ref}) + K_q q` through the elevator actuator.

    Parameters
    ----------
    ac : Aircraft
    gain : float, optional
        :math:`K_\\theta`, rad of elevator per rad of pitch-attitude error; positive holds.
        Default: the gain :func:`design_attitude_hold` finds for ``ac``.
    rate_gain : float, optional
        :math:`K_q`, as :func:`pitch_damper`; default: the gain :func:`design_pitch_damper` finds for ``ac``.
    actuator : float
        Elevator actuator time constant, s.

    Returns
    -------
    control.StateSpace
        States ``u, alpha, q, theta`` (and ``actuator:elevator``); inputs ``theta_ref`` (rad) and
        ``CTx``; outputs the states, ``hdot`` and ``de``.
    """
    Kth, Kq = _loop_gain(gain, "attitude", ac), _loop_gain(rate_gain, "pitch", ac, "rate_gain")
    ta = _time_constant(actuator, "actuator")
    plane = longitudinal_with_thrust(ac)
    servo = lag(ta, "de_cmd", "de", "actuator:elevator", "actuator")
    law = _static([[Kth, -Kth, Kq]], ["theta", "theta_ref", "q"], "de_cmd", "law")
    ih = _static(0.0, "CTx", "ih", "stabiliser")
    return _close([plane, servo, law, ih], ["theta_ref", "CTx"], [*LONGITUDINAL_STATES, "hdot", "de"], "attitude hold")


# ---- Open loops (for root loci and margins) ----
def _negated(sys, inp: str, out: str, name: str):
    return control.ss(sys.A, sys.B, -sys.C, -sys.D, states=sys.state_labels, inputs=inp, outputs=out, name=name)


def _broken_loop(parts, command: str, feedback: str, name: str):
    """The loop of ``parts`` from ``command`` to ``feedback``, negated: ``1 + L = 0`` closes it."""
    chain = _close(parts, [command], [feedback], "chain", check_unused=False)
    return _negated(chain, command, "loop", name)


def yaw_damper_loop(
    ac: AircraftData, gain: float | None = None, washout: float = WASHOUT_TAU, actuator: float = RUDDER_ACTUATOR_TAU
):
    """The yaw damper's loop broken at the rudder command: :math:`L(s) = -K_r W(s) A(s) G_{r\\delta_r}(s)`.

    The closed loop is :math:`1 + L(s) = 0` (the convention of :func:`control.margin` and
    :func:`control.root_locus_map`; ``gain=1`` gives the root locus in the gain).  Input
    ``dr_cmd``, output ``loop``; the ailerons fixed.
    """
    K, tw, ta = _loop_gain(gain, "yaw", ac), _time_constant(washout, "washout"), _time_constant(actuator, "actuator")
    plane = lateral(ac)
    servo = lag(ta, "dr_cmd", "dr", "actuator:rudder", "actuator")
    damper = _washout(K, tw, "r", "dr_yd", "damper")
    ailerons = _static(0.0, "dr_cmd", "da", "ailerons")  # fixed at trim
    return _broken_loop([servo, plane, damper, ailerons], "dr_cmd", "dr_yd", "yaw damper loop")


def pitch_damper_loop(ac: AircraftData, gain: float | None = None, actuator: float = ELEVATOR_ACTUATOR_TAU):
    """The pitch damper's loop broken at the elevator command, :math:`L = -K_q A(s) G_{q\\delta_e}(s)`."""
    K, ta = _loop_gain(gain, "pitch", ac), _time_constant(actuator, "actuator")
    plane = longitudinal(ac)
    servo = lag(ta, "de_cmd", "de", "actuator:elevator", "actuator")
    ih = _static(0.0, "de_cmd", "ih", "stabiliser")
    fb = _static(K, "q", "de_pd", "damper")
    return _broken_loop([plane, servo, ih, fb], "de_cmd", "de_pd", "pitch damper loop")


def autothrottle_loop(ac: AircraftData, gain: float | None = None, engine: float = ENGINE_TAU):
    """The autothrottle's loop broken at the thrust command, :math:`L = (K_u/U_1) E(s) G_{u\\,C_{T_x}}(s)`."""
    K, te = _loop_gain(gain, "throttle", ac), _time_constant(engine, "engine")
    plane = longitudinal_with_thrust(ac)
    motor = lag(te, "CTx_cmd", "CTx", "engine", "engine")
    zero_de = _static(0.0, "CTx_cmd", "de", "elevator")
    zero_ih = _static(0.0, "CTx_cmd", "ih", "stabiliser")
    fb = _static(-K / ac.V, "u", "CTx_at", "autothrottle")
    return _broken_loop([plane, motor, zero_de, zero_ih, fb], "CTx_cmd", "CTx_at", "autothrottle loop")


def attitude_loop(
    ac: AircraftData, gain: float | None = None, rate_gain: float | None = None, actuator: float = ELEVATOR_ACTUATOR_TAU
):
    """The attitude hold's outer loop broken at the pitch damper's command, the damper closed.

    :math:`L = -K_\\theta\\,\\theta/\\delta_{e,pilot}` of :func:`pitch_damper` with gain ``rate_gain``; ``1 + L = 0``
    is the characteristic equation of :func:`attitude_hold`.  Input ``de_pilot``, output ``loop``.
    """
    Kth = _loop_gain(gain, "attitude", ac)
    sub = pitch_damper(ac, rate_gain, actuator)[["theta"], ["de_pilot"]]
    return _negated(sub * Kth, "de_pilot", "loop", "attitude loop")


def margins(loop) -> Margins:
    """Gain and phase margins of a loop :math:`L(s)` whose closed loop is :math:`1 + L = 0`.

    From every crossover :func:`control.stability_margins` finds: the gain margin is the least
    :math:`1/|L|` over :math:`\\omega > 0` where the phase is :math:`\\pm 180°` and :math:`|L| < 1`
    (``inf`` if none); the phase margin the least :math:`180° - |\\angle L(j\\omega_c)|` where
    :math:`|L| = 1`, the phase taken in [-180°, 180°) (``inf`` if none).

    Examples
    --------
    >>> import control
    >>> m = margins(control.tf([2.0], [1.0, 2.0, 1.0]))  # 2/(s+1)^2: |L| = 1 at 1 rad/s, phase -90 deg
    >>> m.gain, round(m.phase, 2)
    (inf, 90.0)
    """
    gm, pm, _, wpc, wgc, _ = control.stability_margins(loop, returnall=True)
    pairs = zip(np.atleast_1d(gm), np.atleast_1d(wpc))
    raises = [(float(g), float(w)) for g, w in pairs if w > 1e-9 and 1.0 < g < 1e9]  # |L| < 1e-9: round-off
    g, wg = min(raises) if raises else (math.inf, math.nan)
    pairs = zip(np.atleast_1d(pm), np.atleast_1d(wgc))
    phases = [(180.0 - abs(((float(p) - 180.0 + 180.0) % 360.0) - 180.0), float(w)) for p, w in pairs]
    ph, wp = min(phases) if phases else (math.inf, math.nan)
    return Margins(g, ph, wg, wp)


# ---- Modes of a closed loop ----
def closed_loop_modes(sys, ac: AircraftData) -> dict[str, Mode | None]:
    """The modes of a closed loop, named as the bare airplane's, and the roots the loop adds.

    Parameters
    ----------
    sys : control.StateSpace
        A system of this module, or any whose first states are the airplane's in the order of
        :mod:`flightdyn.linear` and whose other states are named after
        :data:`flightdyn.modes.ADDED`.  A heading ``psi`` is dropped (it must not feed back).
    ac : Aircraft
        For the reference speed (longitudinal naming).

    Returns
    -------
    dict
        As :func:`flightdyn.modes.modes_from_matrix`: the classical modes, then ``"washout"``, ``"actuator"``,
        ``"engine"`` (those present), each root named by the root-locus branch it lies on
        (:func:`flightdyn.modes.follow`); a complex pair formed by two branches is named as there, with
        ``Mode.merged`` naming the other branch.

    Raises
    ------
    ValueError
        If the first states are not the airplane's, or the heading feeds back.
    """
    states = list(sys.state_labels)
    A = np.asarray(sys.A, dtype=float)
    if "psi" in states:
        i = states.index("psi")
        if np.any(A[:, i]):
            raise ValueError("closed_loop_modes: the heading psi feeds back; its root is not a mode")
        keep = [j for j in range(len(states)) if j != i]
        A, states = A[np.ix_(keep, keep)], [states[j] for j in keep]
    if states[:4] == list(LONGITUDINAL_STATES):
        return modes_from_matrix("longitudinal", A, U1=float(ac.V), states=states, closed_loop=True)
    if states[:4] != list(LATERAL_STATES[:4]):
        raise ValueError(f"closed_loop_modes: the first states must be the airplane's, not {states[:4]}")
    out = modes_from_matrix("lateral", A, states=states, closed_loop=True)
    if out.get("roll-spiral", 0) is None:
        out.pop("roll-spiral")
    return out


def augmented_modes(ac: AircraftData, *, longitudinal=None, lateral=None) -> dict[str, dict[str, Mode | None]]:
    """All modes, ``{"longitudinal": ..., "lateral": ...}``, with closed loops where given.

    ``longitudinal`` and ``lateral`` are closed-loop systems of this module, or ``None`` for the
    bare airplane's modes.  The result suits :func:`flightdyn.handling.assess_modes`.
    """
    return {
        "longitudinal": longitudinal_modes(ac) if longitudinal is None else closed_loop_modes(longitudinal, ac),
        "lateral": lateral_modes(ac) if lateral is None else closed_loop_modes(lateral, ac),
    }


# ---- Design searches ----
def smallest_gain(figure: Callable[[float], float], target: float, *, step: float = SEARCH_STEP, upper: float = 10.0):
    """The smallest gain ``k`` in ``[0, upper]`` with ``figure(k) >= target``.

    A scan in steps of ``step`` brackets the first crossing, :func:`scipy.optimize.brentq` refines
    it (to 1e-10).  ``figure`` may return NaN where it does not apply (not reached).

    Raises
    ------
    DesignError
        If no gain up to ``upper`` reaches the target.

    Examples
    --------
    >>> round(smallest_gain(lambda k: k * k, 2.0), 6)   # sqrt(2)
    1.414214
    """
    from scipy.optimize import brentq

    def reached(k):
        v = figure(k)
        return v is not None and math.isfinite(v) and v >= target

    if reached(0.0):
        return 0.0
    lo = 0.0
    for i in range(1, int(math.ceil(upper / step)) + 1):
        hi = min(i * step, upper)
        if reached(hi):
            if not math.isfinite(figure(lo)):
                return hi  # the figure is undefined just below: the scan's point is the answer
            return float(brentq(lambda k: figure(k) - target, lo, hi, xtol=1e-10))
        lo = hi
    raise DesignError(f"no gain from 0 to {upper:g} reaches {target:g}")


def _zeta(m: Mode | None) -> float:
    """Damping ratio of an oscillatory pair, or of the quadratic of a stable split pair (>= 1)."""
    if m is not None and m.kind == "oscillatory":
        return float(m.zeta)
    if m is not None and m.kind == "real-pair":
        r1, r2 = (z.real for z in m.eigenvalues)
        if r1 < 0 and r2 < 0:
            return -(r1 + r2) / (2.0 * math.sqrt(r1 * r2))
    return math.nan


# Per loop: the gain's unit, the mode whose damping ratio is searched and its name in the target.
_SEARCHED = {
    "yaw damper": ("rad/(rad/s)", "dutch-roll", "Dutch-roll"),
    "pitch damper": ("rad/(rad/s)", "short-period", "short-period"),
    "autothrottle": ("CTx per (u/U1)", "phugoid", "phugoid"),
    "attitude hold": ("rad/rad", "short-period", "short-period"),
}


def _design_search(loop, build, target, ac, parameters, condition="", decreasing=False) -> Design:
    """The smallest gain of ``build(k)`` (a closed loop, affine in ``k``) that reaches ``target``."""
    zero, one = build(0.0), build(1.0)
    A0 = np.asarray(zero.A, dtype=float)
    dA = np.asarray(one.A, dtype=float) - A0
    unit, mode, label = _SEARCHED[loop]
    sign = -1.0 if decreasing else 1.0

    def modes_at(k):
        return closed_loop_modes(control.ss(A0 + k * dA, zero.B, zero.C, zero.D, states=zero.state_labels), ac)

    def figure(k):
        return sign * _zeta(modes_at(k).get(mode))

    text = f"{label} zeta >= {target:g}{condition}"
    k = smallest_gain(figure, sign * target)
    search = f"scan of the gain in steps of {SEARCH_STEP:g} from 0, then bisection (brentq)"
    return Design(loop, k, unit, text, sign * figure(k), search, ac.name, parameters, modes_at(k))


def design_yaw_damper(
    ac: AircraftData,
    target: float = DUTCH_ROLL_ZETA_TARGET,
    washout: float = WASHOUT_TAU,
    actuator: float = RUDDER_ACTUATOR_TAU,
    category: str = "B",
    klass: str | None = None,
) -> Design:
    """The smallest yaw-damper gain that gives a Dutch-roll damping ratio of ``target``.

    Searched by :func:`smallest_gain` on :func:`yaw_damper` (``washout``, ``actuator``, s).  At the
    gain found the roll and spiral modes must be Level 1 of MIL-F-8785C in flight phase
    ``category`` and class ``klass`` (default the data's, Class III if they name none).

    Raises
    ------
    DesignError
        If no gain up to 10 reaches the target, or there roll and spiral are not separate real roots or not Level 1.
    """
    from .handling import aircraft_class, level_roll, level_spiral

    klass = aircraft_class(getattr(ac, "aircraft_class", "") if klass is None else klass)
    parameters = {"washout": washout, "actuator": actuator}
    condition = f", roll and spiral Level 1 (Category {category})"
    d = _design_search("yaw damper", lambda k: yaw_damper(ac, k, washout, actuator), target, ac, parameters, condition)
    roll, spiral = d.modes.get("roll"), d.modes.get("spiral")
    where = f"Class {klass}, Category {category}"
    if roll is None or spiral is None or roll.tau is None:  # the loop has joined the roll root to another
        raise DesignError(f"yaw damper: at K = {d.gain:.4g} the roll mode is no longer a real root ({where})")
    if level_roll(roll.tau, category, klass) != 1:
        raise DesignError(f"yaw damper: at K = {d.gain:.4g} the roll mode is not Level 1 ({where})")
    if level_spiral(spiral.t_double, category, klass) != 1:
        raise DesignError(f"yaw damper: at K = {d.gain:.4g} the spiral is not Level 1 ({where})")
    return d


def design_pitch_damper(
    ac: AircraftData, target: float = SHORT_PERIOD_ZETA_TARGET, actuator: float = ELEVATOR_ACTUATOR_TAU
) -> Design:
    """The smallest pitch-damper gain that gives a short-period damping ratio of ``target``."""
    return _design_search("pitch damper", lambda k: pitch_damper(ac, k, actuator), target, ac, {"actuator": actuator})


def design_autothrottle(ac: AircraftData, target: float = PHUGOID_ZETA_TARGET, engine: float = ENGINE_TAU) -> Design:
    """The smallest autothrottle gain that gives a phugoid damping ratio of ``target``."""
    return _design_search("autothrottle", lambda k: autothrottle(ac, k, engine), target, ac, {"engine": engine})


def design_attitude_hold(
    ac: AircraftData,
    floor: float = ATTITUDE_SP_ZETA_FLOOR,
    rate_gain: float | None = None,
    actuator: float = ELEVATOR_ACTUATOR_TAU,
) -> Design:
    """The pitch-attitude gain at which the short-period damping ratio has fallen to ``floor``.

    The smallest :math:`K_\\theta` at which :math:`\\zeta_{sp} \\le` ``floor``, with the pitch damper
    ``rate_gain`` as inner loop (default the gain :func:`design_pitch_damper` finds for ``ac``).
    """
    Kq = _loop_gain(rate_gain, "pitch", ac, "rate_gain")
    parameters, condition = {"rate_gain": Kq, "actuator": actuator}, f" with the pitch damper (K_q = {Kq:.4g})"
    return _design_search(
        "attitude hold", lambda k: attitude_hold(ac, k, Kq, actuator), floor, ac, parameters, condition, decreasing=True
    )


_DESIGNS: dict = {}  # (loop, data set's name, values) -> Design


def _design(which: str, ac: AircraftData) -> Design:
    """The design of loop ``which`` for ``ac``: :func:`design_yaw_damper` ... (found once per data set)."""
    values = getattr(ac, "values", None)
    key = (which, getattr(ac, "name", ""), tuple(values.items())) if values is not None else None
    if key is not None and key in _DESIGNS:
        return _DESIGNS[key]
    found = {
        "yaw": design_yaw_damper,
        "pitch": design_pitch_damper,
        "throttle": design_autothrottle,
        "attitude": design_attitude_hold,
    }[which](ac)
    if key is not None:
        if len(_DESIGNS) >= 64:
            _DESIGNS.clear()
        _DESIGNS[key] = found
    return found


# ---- Responses: turn entry and time to bank ----
def turn_entry(
    ac: AircraftData,
    t,
    *,
    bank: float = math.radians(20.0),
    ramp: float = 5.0,
    damper: bool = True,
    gain: float | None = None,
    washout: float = WASHOUT_TAU,
    actuator: float = RUDDER_ACTUATOR_TAU,
    pilot: tuple[float, float] = PILOT_BANK_GAINS,
) -> dict[str, np.ndarray]:
    """A turn entered and held by a pilot who flies the bank angle with the aileron, feet off the pedals.

    Parameters
    ----------
    ac : Aircraft
    t : array_like
        Times, s.
    bank, ramp : float
        The bank command, rad, ramped from 0 over ``ramp`` s from ``t = 0`` (``ramp <= 0``: a step).
    damper : bool
        Rudder from :func:`yaw_damper` (``gain``, ``washout``, ``actuator`` as there), or fixed at trim if False.
    pilot : tuple of float
        ``(k_phi, k_p)``: :math:`\\delta_a = k_\\phi(\\phi_{cmd} - \\phi) - k_p p`.

    Returns
    -------
    dict
        ``t`` and, over it, ``beta, p, r, phi, psi, da, dr, phi_cmd`` (rad, rad/s).
    """
    t = np.asarray(t, dtype=float)
    k_phi, k_p = (_gain(k, "pilot gain") for k in pilot)
    if damper:  # the pedals held at zero feed the damper's pilot input, or the rudder itself
        plane, pedals = yaw_damper(ac, gain, washout, actuator, heading=True), "dr_pilot"
    else:
        plane, pedals = lateral(ac, heading=True), "dr"
    pilot = _static([[k_phi, -k_phi, -k_p]], ["phi_cmd", "phi", "p"], "da", "pilot")
    outputs = ["beta", "p", "r", "phi", "psi", "da", "dr"]
    sys = _close([plane, pilot, _static(0.0, "phi_cmd", pedals, "pedals")], ["phi_cmd"], outputs, "turn", False)
    cmd = bank * np.clip(t / ramp, 0.0, 1.0) if ramp > 0 else np.full_like(t, bank)
    y = control.forced_response(sys, T=t, U=cmd).outputs
    return {"t": t, "phi_cmd": cmd} | {name: np.asarray(y[i]) for i, name in enumerate(outputs)}


def coordinated_lateral(ac: AircraftData):
    """The lateral model with the rudder holding the sideslip at zero: a perfectly coordinated airplane.

    Returns
    -------
    control.StateSpace
        States ``p, r, phi``; input ``da``; outputs ``p, r, phi, dr`` (the rudder that
        coordinates, rad, with a direct term from ``da``).

    Raises
    ------
    ValueError
        If the rudder has no side force (:math:`Y_{\\delta_r} = 0`).
    """
    plane = lateral(ac)
    A, B = np.asarray(plane.A, dtype=float), np.asarray(plane.B, dtype=float)
    ydr = B[0, 1]
    if ydr == 0.0:
        raise ValueError(
            f"coordinated_lateral: {ac.name} has no rudder side force (Cydr = 0); beta = 0 fixes no rudder"
        )
    keep = [1, 2, 3]  # p, r, phi
    row, b_da = A[0, keep], B[0, 0]
    # dr = -(row x + b_da da) / ydr
    Ac = A[np.ix_(keep, keep)] - np.outer(B[keep, 1], row) / ydr
    Bc = (B[keep, 0] - B[keep, 1] * b_da / ydr)[:, None]
    C = np.vstack([np.eye(3), -row[None, :] / ydr])
    D = np.array([[0.0], [0.0], [0.0], [-b_da / ydr]])
    return control.ss(
        Ac, Bc, C, D, states=["p", "r", "phi"], inputs=["da"], outputs=["p", "r", "phi", "dr"], name="coordinated"
    )


def time_to_bank(
    ac: AircraftData,
    bank: float = math.radians(30.0),
    aileron: float | None = None,
    *,
    system=None,
    t_end: float = 60.0,
) -> float:
    """Time for a step of full aileron to bank the linear model from wings level through ``bank``, s.

    The exact step response is sampled every 0.05 s and its first crossing of ``bank`` refined
    by :func:`scipy.optimize.brentq`.

    Parameters
    ----------
    ac : Aircraft
    bank, t_end : float
        The bank angle change, rad; the longest time searched, s.
    aileron : float, optional
        The aileron step, rad; default the data's travel ``ac.da_max``.
    system : control.StateSpace, optional
        A lateral system with input ``da`` and state ``phi`` (e.g. :func:`yaw_damper`,
        :func:`coordinated_lateral`); default the bare airplane with the rudder fixed.

    Returns
    -------
    float
        The time, s; ``inf`` if the bank is not reached by ``t_end``.

    Raises
    ------
    ValueError
        If ``aileron`` is not given and the data have no aileron travel.
    """
    from scipy.linalg import expm
    from scipy.optimize import brentq

    da = ac.da_max if aileron is None else _gain(aileron, "aileron")
    if not math.isfinite(da):
        raise ValueError(f"time_to_bank: {ac.name} has no aileron travel (limits.da_max); give aileron=")
    sys = lateral(ac) if system is None else system
    A = np.asarray(sys.A, dtype=float)
    b = np.asarray(sys.B, dtype=float)[:, list(sys.input_labels).index("da")] * da
    i = list(sys.state_labels).index("phi")
    n = A.shape[0]
    M = np.zeros((n + 1, n + 1))
    M[:n, :n], M[:n, n] = A, b
    target = abs(bank)
    sign = math.copysign(1.0, da) * math.copysign(1.0, bank)

    def phi(tk):
        return sign * expm(M * tk)[i, n] - target

    # the samples: one exponential for the step, then z(t + step) = e^(M step) z(t)
    step = 0.05
    E = expm(M * step)
    z = np.zeros(n + 1)
    z[n] = 1.0
    t0, f0 = 0.0, phi(0.0)
    for k in range(1, int(math.ceil(t_end / step)) + 1):
        z = E @ z
        t1, f1 = k * step, sign * z[i] - target
        if f1 >= 0.0 > f0:
            return float(brentq(phi, t0, t1, xtol=1e-9))
        t0, f0 = t1, f1
    return math.inf
