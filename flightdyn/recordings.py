"""What the 3-D recordings show: one registry entry per recording, and the motions behind them.

A recording is a :class:`Scene`: airplanes with their attitude and position over time in earth
axes (north, east, down), and time plots.  :mod:`flightdyn.viz` logs a scene to rerun;
:func:`flightdyn.airframe.draw` draws one airplane at one sample's attitude and position on matplotlib 3-D axes.

:data:`RECORDINGS` holds the modes and control responses any airplane has.  A mode starts the
linear model on the real part of the mode's eigenvector, scaled to :data:`PEAK_ATTITUDE_DEG`, and
is drawn beside a faint twin on the steady path with its offsets from that path magnified; a
response starts from trim.  :func:`comparison_scene` builds a scene from given 12-state
histories.  Times are simulated seconds; :attr:`Recording.speedup` is the playback speed.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from types import MappingProxyType

import numpy as np
from scipy.integrate import cumulative_trapezoid

from .aircraft import Aircraft
from .airframe import FUSELAGE_LENGTH, fuselage_length
from .linear import LATERAL_STATES, LONGITUDINAL_STATES, lateral, longitudinal
from .modes import MODES, Mode, modes
from .notation import TEXT

__all__ = [
    "PEAK_ATTITUDE_DEG", "VIEWER_RATE", "GHOST", "TWIN", "Recording", "RECORDINGS", "NAMES", "MODE_RECORDINGS",
    "RESPONSES", "Motion", "Body", "Plot", "Scene", "motion", "scene", "comparison_scene", "comparison_positions",
    "magnification", "magnification_text", "mode_summary", "find_mode", "playback_samples",
]  # fmt: skip

#: The largest attitude angle (the magnitude of φ, θ or ψ) reached in a mode recording, deg.
PEAK_ATTITUDE_DEG = 10.0
#: Samples per second of played time: at speed-up k, one every k / VIEWER_RATE s of simulated time.
VIEWER_RATE = 50.0


@dataclass(frozen=True)
class Recording:
    """One entry of the registry.

    Attributes
    ----------
    name : str
        The registry key and file name (``NAME.rrd``).
    title : str
    kind : str
        ``"mode"`` or ``"response"`` (another registry may have its own kinds).
    duration : float
        Simulated time, s.
    speedup : float
        Playback speed: seconds of simulated time per second of viewing.
    mode : str
        For a mode recording: the key of :data:`flightdyn.modes.MODES`.
    control : tuple
        For a response: ``(input, amplitude in deg, shape, start s, width s)``.
    control_text : tuple of str
        For a response: the input in short form and in words.
    build : callable
        ``build(ac, recording) -> Scene``.
    still_time : float or None
        The time of the still picture, s (None: :meth:`Scene.frame_of_largest_excursion` chooses).
    """

    name: str
    title: str
    kind: str
    duration: float
    speedup: float
    mode: str = ""
    control: tuple = ()
    control_text: tuple = ("", "")
    build: Callable | None = field(default=None, repr=False)
    still_time: float | None = None

    @property
    def playing(self) -> str:
        """ "played in real time" or "played k× faster than real time"."""
        return _speed_text(self.speedup)


def _speed_text(speedup: float) -> str:
    return "played in real time" if speedup == 1 else f"played {speedup:g}× faster than real time"


# ---- Linear motions: a mode or a control response ----
@dataclass(frozen=True)
class Motion:
    """One simulated motion of the linear model: what a mode or response recording shows.

    Attributes
    ----------
    name : str
        A key of :data:`RECORDINGS`.
    title : str
        The mode or response and its figures, one line.
    description : str
        Markdown: what is shown, the scaling, the speed-up and the reference.
    t : numpy.ndarray
        Simulated time, s, from 0.
    states : dict
        The model's states over ``t`` in SI units (rad, rad/s, m/s): ``u, alpha, q, theta`` for the
        longitudinal motions, ``beta, p, r, phi, psi`` for the lateral ones.
    inputs : dict
        Control deflections over ``t``, rad (empty for the modes).
    x0 : dict
        The initial state.
    speedup : float
    scale : float
        For a mode, the factor on the real part of the normalised eigenvector that gives ``x0``
        (1.0 for a response).
    theta1, alpha1 : float
        The steady pitch attitude and angle of attack, rad.
    offsets : numpy.ndarray
        Shape ``(n, 3)``: the offset from the steady flight path (along it, sideways, down), m,
        true size: :math:`u\\cos\\theta_1`, :math:`U_1(\\psi\\cos\\theta_1 + \\beta)` and
        :math:`-U_1(\\theta - \\alpha)\\cos\\theta_1` integrated (trapezoidal rule).
    mode : Mode or None
        The mode of a mode recording.
    """

    name: str
    title: str
    description: str
    t: np.ndarray
    states: dict
    inputs: dict
    x0: dict
    speedup: float
    scale: float = 1.0
    theta1: float = 0.0
    alpha1: float = 0.0
    offsets: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)), repr=False)
    mode: Mode | None = None

    def euler(self) -> np.ndarray:
        """Euler angles ``(ψ, θ1 + θ, φ)`` over ``t``, rad, shape ``(n, 3)``: body (stability) axes
        to earth axes, yaw-pitch-roll order; a state the model lacks is zero."""
        psi, theta, phi = (self.states.get(s, np.zeros_like(self.t)) for s in ("psi", "theta", "phi"))
        return np.column_stack([psi, self.theta1 + theta, phi])

    def quaternions(self) -> np.ndarray:
        """Attitude quaternions ``(x, y, z, w)``, body (stability) axes to earth axes."""
        from scipy.spatial.transform import Rotation

        return Rotation.from_euler("ZYX", self.euler()).as_quat()


def mode_summary(mode: Mode) -> str:
    """The mode's figures in one line of text, to three significant digits.

    >>> import flightdyn as fd
    >>> mode_summary(find_mode(fd.load("b747-200-cruise"), "short-period"))
    'ωn 1.24 rad/s, ζ 0.468, T 5.73 s, t½ 1.19 s'
    """
    parts = [f"ωn {mode.wn:.3g} rad/s", f"ζ {mode.zeta:.3g}", f"T {mode.period:.3g} s"] if mode.wn is not None else []
    for label, value in (("τ", mode.tau), ("t½", mode.t_half), ("t2", mode.t_double)):
        if value is not None:
            parts.append(f"{label} {value:.3g} s")
    return ", ".join(parts)


def find_mode(ac: Aircraft, name: str) -> Mode:
    """The airplane's mode ``name`` (a key of :data:`flightdyn.modes.MODES`).

    Raises
    ------
    ValueError
        If the airplane has no such separate mode (a roll-spiral pair has neither).
    """
    found = modes(ac)[MODES[name].group].get(name)
    if found is None:
        raise ValueError(
            f"{ac.name} has no separate {name} mode (its roll and spiral roots may form an oscillatory pair)"
        )
    return found


def _input_signal(t: np.ndarray, shape: str, amplitude: float, start: float, width: float | None):
    on = (t >= start) if width is None else (t >= start) & (t < start + width)
    u = np.where(on, amplitude, 0.0)
    if shape == "doublet":
        u = u - np.where((t >= start + width) & (t < start + 2 * width), amplitude, 0.0)
    return u


def _offsets(ac: Aircraft, t: np.ndarray, states: dict, longitudinal_motion: bool) -> np.ndarray:
    """Offsets from the steady path, earth axes (along, sideways, down), m: linear kinematics."""
    zero = np.zeros_like(t)
    U, th1 = ac.V, ac.theta1
    if longitudinal_motion:
        along = cumulative_trapezoid(states["u"] * math.cos(th1), t, initial=0.0)
        down = -cumulative_trapezoid(U * (states["theta"] - states["alpha"]) * math.cos(th1), t, initial=0.0)
        return np.column_stack([along, zero, down])
    side = cumulative_trapezoid(U * (states["psi"] * math.cos(th1) + states["beta"]), t, initial=0.0)
    return np.column_stack([zero, side, zero])


def motion(ac: Aircraft, name: str, *, peak_deg: float = PEAK_ATTITUDE_DEG) -> Motion:
    """Simulate one mode or response recording's motion with the linear models.

    A mode starts at ``x0 = k Re(v)``, ``v`` the eigenvector normalised to the mode's reference
    state, the heading at 0.  The models are :func:`flightdyn.linear.longitudinal` and
    :func:`flightdyn.linear.lateral` with ``heading=True``.

    Parameters
    ----------
    ac : Aircraft
        The data set.
    name : str
        A mode (:data:`MODE_RECORDINGS`) or a control response (:data:`RESPONSES`).
    peak_deg : float, optional
        For a mode, the largest attitude angle (the magnitude of φ, θ or ψ) reached over the recording, deg.

    Returns
    -------
    Motion

    Raises
    ------
    ValueError
        If ``name`` is not a linear motion of the registry, or the aircraft has no such mode.
    """
    import control

    rec = _recording(RECORDINGS, name)
    duration, speedup = rec.duration, rec.speedup
    n = int(round(duration * VIEWER_RATE / speedup)) + 1
    t = np.linspace(0.0, duration, n)
    is_long = (MODES[rec.mode].group == "longitudinal") if rec.kind == "mode" else rec.control[0] in ("de", "ih")
    sys = longitudinal(ac) if is_long else lateral(ac, heading=True)
    states = list(LONGITUDINAL_STATES if is_long else LATERAL_STATES)
    attitude = [i for i, s in enumerate(states) if s in ("phi", "theta", "psi")]
    closing = f"{duration:g} s of flight, {rec.playing}; the plots are in true seconds."
    if rec.kind == "mode":
        mode, inputs = find_mode(ac, rec.mode), {}
        start = mode.initial_state(1.0)
        unit = np.array([start.get(s, 0.0) for s in states])
        first = control.initial_response(sys, T=t, X0=unit).states
        scale = math.radians(peak_deg) / float(np.max(np.abs(first[attitude])))
        x0 = scale * unit
        x = control.initial_response(sys, T=t, X0=x0).states
        ref = TEXT[mode.reference]
        title = f"{rec.title}: {mode_summary(mode)} ({rec.playing})"
        description = (
            f"## {rec.title}\n\n"
            f"Eigenvalue {mode.eigenvalue.real:.5f} ± {abs(mode.eigenvalue.imag):.5f}i 1/s; "
            f"{mode_summary(mode)}.\n\n"
            f"Starts on the real part of the eigenvector normalised to {ref} = 1, scaled by "
            f"{math.degrees(scale):.3g}° so that the largest attitude angle reached is {peak_deg:g}°; "
            f"{ref}(0) = {math.degrees(x0[states.index(mode.reference)]):.3g}°. The other states keep their "
            f"true amplitude ratios and phases.\n\n{closing}"
        )
    else:
        inp, amp_deg, shape, start_s, width = rec.control
        u_all = np.zeros((len(sys.input_labels), n))
        k = sys.input_labels.index(inp)
        u_all[k] = _input_signal(t, shape, math.radians(amp_deg), start_s, width)
        x0, scale, mode = np.zeros(len(states)), 1.0, None
        x = control.forced_response(sys, T=t, U=u_all, X0=x0).states
        inputs = {inp: u_all[k]}
        title = f"{rec.title}: {rec.control_text[0]} ({rec.playing})"
        description = f"## {rec.title}\n\nFrom trim, {rec.control_text[1]}. {closing}"
    histories = {s: np.asarray(x[i]) for i, s in enumerate(states)}
    x0_by_state, offsets = {s: float(x0[i]) for i, s in enumerate(states)}, _offsets(ac, t, histories, is_long)
    return Motion(
        name, title, description, t, histories, inputs, x0_by_state, speedup, scale, ac.theta1, ac.alpha, offsets, mode
    )


# ---- Scenes ----
@dataclass(frozen=True)
class Body:
    """One airplane of a scene.

    Attributes
    ----------
    label : str
        Entity name (``world/LABEL``) and legend.
    euler : numpy.ndarray
        ``(n, 3)``: ψ, θ, φ (rad), body (stability) axes to earth axes.
    position : numpy.ndarray
        ``(n, 3)``: where it is drawn, earth axes (north, east, down), m.
    style : {"solid", "ghost", "twin"}
        Drawn in its own colours, in :data:`GHOST` orange, or as a faint twin.
    aircraft : Aircraft
        For the drawing's scale and the angle of its datum (``alpha``).
    trail : bool
        Draw the fading trail of its nose and wing tips.
    """

    label: str
    euler: np.ndarray
    position: np.ndarray
    style: str
    aircraft: Aircraft
    trail: bool = True


@dataclass(frozen=True)
class Plot:
    """One time-plot view: ``states/KEY``, titled, with series ``(name, legend, values, colour)``."""

    key: str
    title: str
    series: tuple


@dataclass(frozen=True)
class Scene:
    """Everything a recording shows.

    Attributes
    ----------
    name, title, description : str
        The registry name, the 3-D view's title, Markdown for the About panel.
    t : numpy.ndarray
        Times of the samples shown, s.
    speedup : float
    bodies : tuple of Body
    plots : tuple of Plot
    trail_band : float
        Seconds of simulated time each band of the fading trail covers.
    steady : tuple
        The steady attitude (ψ, θ, φ), rad, that excursions are measured from.
    magnified : float
        The factor the offsets from the steady flight path are drawn at (1: true size).
    still_time : float or None
        The time the still picture shows, s (None: :meth:`frame_of_largest_excursion` chooses).
    """

    name: str
    title: str
    description: str
    t: np.ndarray
    speedup: float
    bodies: tuple
    plots: tuple
    trail_band: float = 1.0
    steady: tuple = (0.0, 0.0, 0.0)
    magnified: float = 1.0
    still_time: float | None = None

    def extent(self) -> tuple[np.ndarray, float]:
        """Centre and size of the region the airplanes fly through (for the camera), m."""
        everywhere = np.concatenate([b.position for b in self.bodies])
        low, high = everywhere.min(axis=0), everywhere.max(axis=0)
        first = self.bodies[0].aircraft
        return 0.5 * (low + high), 0.35 * float(np.linalg.norm(high - low)) + 0.6 * max(fuselage_length(first), first.b)

    def frame_of_largest_excursion(self) -> int:
        """Index of the sample the still picture shows: that nearest :attr:`still_time` if set.

        Otherwise the largest product, over the first body that is not a twin, of its attitude
        change from :attr:`steady` and its drawn distance from its start, each normalised to its
        maximum (the attitude alone if it stays in place).
        """
        if self.still_time is not None:
            return int(np.argmin(np.abs(self.t - self.still_time)))
        body = next(b for b in self.bodies if b.style != "twin")
        attitude = np.max(np.abs(body.euler - np.asarray(self.steady)), axis=1)
        distance = np.linalg.norm(body.position - body.position[0], axis=1)
        score = attitude / max(float(attitude.max()), 1e-12)
        if float(distance.max()) > 1e-6:
            score = score * distance / float(distance.max())
        return int(np.argmax(score))


_COLOURS = {  # roll red, pitch green, yaw blue
    **dict.fromkeys(("phi", "p", "da"), (230, 80, 60)),
    **dict.fromkeys(("theta", "q", "alpha", "de"), (60, 160, 80)),
    **dict.fromkeys(("psi", "r", "dr"), (60, 110, 230)),
    **dict.fromkeys(("beta", "y"), (200, 120, 30)),
    **dict.fromkeys(("u", "h"), (140, 70, 190)),
}
_VIEWS = {  # key -> (title, unit factor, state names)
    "attitude": ("Attitude φ, θ, ψ (deg)", math.degrees(1), ("phi", "theta", "psi")),
    "rates": ("Body rates p, q, r (deg/s)", math.degrees(1), ("p", "q", "r")),
    "flow": ("Angle of attack α, sideslip β (deg)", math.degrees(1), ("alpha", "beta")),
    "speed": ("Speed change u (m/s)", 1.0, ("u",)),
    "controls": ("Controls (deg)", math.degrees(1), ("de", "da", "dr")),
}
#: Colour of the second and later airplanes of a comparison (RGBA).
GHOST = (245, 140, 40, 255)
#: Colour of a mode recording's twin on the steady flight path (RGBA).
TWIN = (175, 190, 215, 255)
PAIR_COLOURS = ((40, 90, 200), (245, 140, 40), (150, 60, 180))


def magnification(largest: float, length: float = FUSELAGE_LENGTH) -> float:
    """A round factor (1, 2 or 5 times a power of ten) that draws an offset of ``largest`` m at
    about one airplane length."""
    if largest <= 0:
        return 1.0
    raw = length / largest
    exp = math.floor(math.log10(raw))
    mant = raw / 10**exp
    nice = 1 if mant < 2 else 2 if mant < 5 else 5
    return float(nice * 10**exp)


def magnification_text(k: float) -> str:
    """A magnification factor as text, as a mode scene's description prints it.

    >>> magnification_text(20), magnification_text(0.5)
    ('×20', '×0.5 (1/2 of true size)')
    """
    return f"×{k:g}" if k >= 1 else f"×{k:g} (1/{1 / k:g} of true size)"


def _motion_scene(ac: Aircraft, rec: Recording) -> Scene:
    m = motion(ac, rec.name)
    off = m.offsets
    k = magnification(float(np.max(np.abs(off))), fuselage_length(ac))
    zero = np.zeros_like(m.t)
    twin_euler = np.column_stack([zero, np.full_like(m.t, m.theta1), zero])
    twin = Body("steady", twin_euler, np.zeros((len(m.t), 3)), "twin", ac, trail=False)
    plane = Body("aircraft", m.euler(), k * off, "solid", ac)
    values = dict(m.states) | dict(m.inputs)
    plots = []
    for key, (title, factor, names) in _VIEWS.items():
        if present := [s for s in names if s in values]:
            plots.append(Plot(key, title, tuple((s, TEXT[s], factor * values[s], _COLOURS[s]) for s in present)))
    if "theta" in m.states:
        plots.append(Plot("path", "Height change Δh (m, true size)", (("h", "Δh", -off[:, 2], _COLOURS["h"]),)))
    else:
        plots.append(Plot("path", "Sideways offset Δy (m, true size)", (("y", "Δy", off[:, 1], _COLOURS["y"]),)))
    description = (
        m.description + "\n\nEarth axes: N (initial heading), E, D. Body axes: the model's stability "
        f"axes, fixed in the airplane; the fuselage datum is {math.degrees(ac.alpha):.3g}° (α1) above x. "
        "The faint twin flies the steady path; the airplane is drawn at its offset from that path "
        f"(along it, sideways and in height) magnified {magnification_text(k)}, so that the change of flight "
        "path shows; the trail is the path of its nose and wing tips."
    )
    bodies, trail_band, steady = (twin, plane), 1.0 * m.speedup, (0.0, m.theta1, 0.0)
    return Scene(
        rec.name, m.title, description, m.t, m.speedup, bodies, tuple(plots), trail_band, steady, k, rec.still_time
    )


def playback_samples(t: np.ndarray, speedup: float) -> np.ndarray:
    """Indices of the samples of ``t`` shown: about every ``speedup / VIEWER_RATE`` s of simulated time."""
    dt = float(np.median(np.diff(t)))
    step = max(1, int(round(speedup / VIEWER_RATE / dt)))
    idx = np.arange(0, len(t), step)
    return idx if idx[-1] == len(t) - 1 else np.append(idx, len(t) - 1)


def comparison_positions(histories: Mapping[str, np.ndarray], follow: str) -> dict[str, np.ndarray]:
    """Positions drawn by :func:`comparison_scene`: earth axes (N, E, D), m, shape ``(n, 3)`` each.

    North and east are relative to ``histories[follow]`` at the same time; down is the drop
    below its altitude at ``t = 0``.
    """
    ref = np.asarray(histories[follow], float)
    n0, e0, h0 = ref[9], ref[10], ref[11, 0]
    return {
        label: np.column_stack([x[9] - n0, x[10] - e0, h0 - x[11]])
        for label, x in ((k, np.asarray(v, float)) for k, v in histories.items())
    }


_PAIR_SERIES = (
    ("phi", "Bank φ (deg)", 6, math.degrees(1)),
    ("theta", "Pitch θ (deg)", 7, math.degrees(1)),
    ("psi", "Heading ψ (deg)", 8, math.degrees(1)),
    ("h", "Altitude h (m)", 11, 1.0),
)


def comparison_scene(
    ac: Aircraft,
    t,
    histories: Mapping[str, np.ndarray],
    *,
    name: str = "comparison",
    title: str | None = None,
    description: str = "",
    speedup: float = 1.0,
    follow: str | None = None,
    aircraft: Mapping[str, Aircraft] | None = None,
    stations: Mapping[str, tuple] | None = None,
    series=_PAIR_SERIES,
    steady=(0.0, 0.0, 0.0),
) -> Scene:
    """Airplanes flying given 12-state histories side by side.

    Parameters
    ----------
    ac : Aircraft
        The data set drawn; its ``alpha`` is the fuselage datum's angle above the stability x axis
        (e.g. ``trim.data_at_trim`` of :class:`flightdyn.nonlinear.NonlinearModel`).
    t : array_like
        Times, s, from 0, uniformly spaced.
    histories : dict
        Label -> ``(12, len(t))`` states in the order of :data:`flightdyn.rigidbody.STATES`; the
        first airplane is drawn in its own colours, the others in :data:`GHOST`.
    name, title, description : str
    speedup : float
        Playback speed: every k-th sample and the last are kept, k = ``speedup / VIEWER_RATE / Δt``
        rounded (at least 1).
    follow : str, optional
        The label the frame follows (:func:`comparison_positions`); default ``"linear"`` if
        present, else the first label.
    aircraft : dict, optional
        Label -> the data set drawn for that airplane (default ``ac`` for all).
    stations : dict, optional
        Label -> a fixed offset (north, east, down), m, added to where the airplane is drawn.
    series : tuple
        The time plots: ``(key, title, state row, factor)``.
    steady : tuple
        The steady attitude (ψ, θ, φ), rad (for :meth:`Scene.frame_of_largest_excursion`).

    Returns
    -------
    Scene

    Raises
    ------
    ValueError
        If a history is not of shape ``(12, len(t))``.
    """
    t = np.asarray(t, dtype=float)
    labels = list(histories)
    if follow is None:
        follow = "linear" if "linear" in histories else labels[0]
    hist = {k: np.asarray(v, dtype=float) for k, v in histories.items()}
    for k, x in hist.items():
        if x.shape != (12, len(t)):
            raise ValueError(f"history '{k}' has shape {x.shape}; expected (12, {len(t)})")
    idx = playback_samples(t, speedup)
    positions = comparison_positions(hist, follow)
    aircraft, stations = dict(aircraft or {}), dict(stations or {})
    bodies = []
    for i, label in enumerate(labels):
        x = hist[label][:, idx]
        pos = positions[label][idx] + np.asarray(stations.get(label, (0.0, 0.0, 0.0)), float)
        style = "solid" if i == 0 else "ghost"
        bodies.append(Body(label, np.column_stack([x[8], x[7], x[6]]), pos, style, aircraft.get(label, ac)))
    colours = {label: PAIR_COLOURS[i % len(PAIR_COLOURS)] for i, label in enumerate(labels)}
    plots = tuple(
        Plot(var, heading, tuple((label, label, factor * hist[label][row, idx], colours[label]) for label in labels))
        for var, heading, row, factor in series
    )
    if title is None:
        title = " and ".join(labels) + f" ({_speed_text(speedup)})"
    return Scene(name, title, description, t[idx], speedup, tuple(bodies), plots, 2.5 * speedup, tuple(steady))


# ---- The registry ----
def _mode(name: str, duration: float, speedup: float, still_time: float | None = None) -> Recording:
    return Recording(
        name, MODES[name].title, "mode", duration, speedup, mode=name, build=_motion_scene, still_time=still_time
    )


def _response(name, title, duration, speedup, control, short, words) -> Recording:
    return Recording(
        name, title, "response", duration, speedup, control=control, control_text=(short, words), build=_motion_scene
    )


#: The recordings any airplane has: its five modes and three control responses, by name.
RECORDINGS: Mapping[str, Recording] = MappingProxyType(
    {
        r.name: r
        for r in (
            _mode("short-period", 10.0, 1.0),
            _mode("phugoid", 200.0, 10.0),
            # the Dutch roll, started at zero heading, drifts to a new track: show its first bank instead
            _mode("dutch-roll", 20.0, 1.0, still_time=2.2),
            _mode("roll", 6.0, 1.0),
            _mode("spiral", 180.0, 10.0),
            _response(
                "elevator-step",
                "Elevator step",
                60.0,
                2.0,
                ("de", -1.0, "step", 1.0, None),
                "δe = −1° from t = 1 s",
                "a step of the elevator to δe = −1° (trailing edge up) at t = 1 s",
            ),
            _response(
                "aileron-pulse",
                "Aileron pulse",
                30.0,
                1.0,
                ("da", 10.0, "pulse", 1.0, 2.0),
                "δa = +10° from t = 1 s to 3 s",
                "an aileron pulse δa = +10° (positive: right-wing-down rolling moment) from t = 1 s to 3 s",
            ),
            _response(
                "rudder-doublet",
                "Rudder doublet",
                30.0,
                1.0,
                ("dr", 3.0, "doublet", 1.0, 2.0),
                "δr = +3° from t = 1 s to 3 s, −3° to 5 s",
                "a rudder doublet: δr = +3° (positive: trailing edge left) from t = 1 s to 3 s, then −3° to 5 s",
            ),
        )
    }
)
#: All names, in order: what ``flightdyn animate --all`` writes.
NAMES = tuple(RECORDINGS)
#: The mode recordings.
MODE_RECORDINGS = tuple(k for k, r in RECORDINGS.items() if r.kind == "mode")
#: The control responses.
RESPONSES = tuple(k for k, r in RECORDINGS.items() if r.kind == "response")


def scene(ac: Aircraft, name: str, registry: Mapping[str, Recording] | None = None) -> Scene:
    """The scene of recording ``name`` of ``registry`` (default :data:`RECORDINGS`): its ``build(ac, rec)``.

    Raises
    ------
    ValueError
        For a name not in the registry, or a mode the aircraft does not have.
    """
    rec = _recording(RECORDINGS if registry is None else registry, name)
    return rec.build(ac, rec)


def _recording(registry: Mapping[str, Recording], name: str) -> Recording:
    if name not in registry:
        raise ValueError(f"unknown recording '{name}': expected one of {', '.join(registry)}")
    return registry[name]
