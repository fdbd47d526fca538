"""The book's 3-D recordings: the package's modes and responses, and the chapters' comparisons.

:data:`RECORDINGS` is the book's registry, in the book's order: the modes and
control responses of :data:`flightdyn.recordings.RECORDINGS` (which any
airplane has, and ``flightdyn animate`` writes), then the side-by-side
comparisons the chapters show (the nonlinear and the linear airplane, two
flight conditions, the yaw damper in and out, an engine failure, turbulence),
built with :func:`flightdyn.recordings.comparison_scene`.  A comparison that
compares flight conditions loads its own bundled data sets.

Adding a recording to the book is one entry here and one ``{rerun}``
directive in a chapter (``_ext.rerun_directive``); the asset build
(``_ext.rerun_assets``) writes every entry's ``.rrd`` and still.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from types import MappingProxyType

import numpy as np
from scipy.integrate import cumulative_trapezoid

from flightdyn.aircraft import Aircraft
from flightdyn.airframe import draw, fuselage_length
from flightdyn.linear import LATERAL_STATES, LONGITUDINAL_STATES, lateral
from flightdyn.recordings import (
    GHOST,
    PAIR_COLOURS,
    TWIN,
    VIEWER_RATE,
    Plot,
    Recording,
    Scene,
    comparison_positions,
    comparison_scene,
    find_mode,
    magnification_text,
    mode_summary,
    playback_samples,
)
from flightdyn.recordings import RECORDINGS as _AIRPLANE_RECORDINGS
from flightdyn.recordings import scene as airplane_scene

__all__ = [
    "RECORDINGS",
    "NAMES",
    "COMPARISONS",
    "scene",
    "turbulence_histories",
    "engine_failure",
    "still",
]


def _scene(rec: Recording, ac: Aircraft, t, histories, description: str, **kw) -> Scene:
    """:func:`flightdyn.recordings.comparison_scene` with the recording's name, title and playing speed."""
    return comparison_scene(
        ac,
        t,
        histories,
        name=rec.name,
        title=f"{rec.title} ({rec.playing})",
        description=description,
        speedup=rec.speedup,
        **kw,
    )


def _side_by_side(rec: Recording, model, t, histories: dict, description: str) -> Scene:
    """Two airplanes about one nonlinear model's trim, the second drawn 60 m to the right, the frame
    following the first; bank, heading and yaw rate plotted."""
    labels = list(histories)
    return _scene(
        rec,
        model.trim.data_at_trim,
        t,
        histories,
        description,
        follow=labels[0],
        stations={labels[1]: (0.0, 60.0, 0.0)},
        series=(
            ("phi", "Bank φ (deg)", 6, math.degrees(1)),
            ("psi", "Heading ψ (deg)", 8, math.degrees(1)),
            ("r", "Yaw rate r (deg/s)", 5, math.degrees(1)),
        ),
        steady=(0.0, float(model.trim.state[7]), 0.0),
    )


def _release_scene(ac: Aircraft, rec: Recording, phi_deg: float) -> Scene:
    from flightdyn import nonlinear as nl

    model = nl.NonlinearModel(ac)
    t = np.linspace(0.0, rec.duration, int(round(rec.duration * 50.0)) + 1)
    rel = nl.release(model, t, phi=math.radians(phi_deg))
    pos = comparison_positions(rel.histories(), "linear")
    gap = np.linalg.norm(pos["nonlinear"] - pos["linear"], axis=1)
    k = int(np.argmax(gap))
    nl_h, lin_h = rel.nonlinear.x[11], rel.linear_states[11]
    description = (
        f"## {rec.title}\n\n"
        f"Both airplanes start from trim at {rel.nonlinear.x[11, 0]:.0f} m and {model.U1:.1f} m/s, "
        f"banked {phi_deg:g}° right, controls fixed. **Solid**: the nonlinear model (flightdyn.nonlinear). "
        "**Orange**: the linear model (lateral, with the heading), its position carried through the exact "
        "kinematics.\n\n"
        "Earth axes N, E, D. The frame moves along the linear airplane's ground track at the trim "
        "altitude: the orange airplane stays over the origin and shows only its own (small) change of "
        "height; the solid one is drawn at its true offset from it. Largest distance between the two: "
        f"{gap[k]:.0f} m at t = {rel.t[k]:.0f} s. Lowest altitude: {nl_h.min():.0f} m (nonlinear), "
        f"{lin_h.min():.0f} m (linear).\n\n"
        f"{rec.duration:g} s of flight, {rec.playing}; the plots are in true seconds."
    )
    return _scene(
        rec,
        model.trim.data_at_trim,
        rel.t,
        rel.histories(),
        description,
        follow="linear",
        steady=(0.0, float(model.trim.state[7]), 0.0),
    )


#: The two flight conditions of the envelope chapter's Dutch-roll comparison, and the starting sideslip.
DUTCH_ROLL_PAIR = ("b747-200-approach", "b747-200-cruise-high")
DUTCH_ROLL_PAIR_BETA_DEG = 5.0


def _dutch_roll_pair_scene(ac: Aircraft, rec: Recording) -> Scene:
    """The Dutch roll on approach and at 40,000 ft, side by side, from the same sideslip.

    Each airplane flies its own linear lateral model (with the heading) from
    the real part of its Dutch-roll eigenvector, scaled to the same initial
    sideslip; the two are drawn 90 m apart, each on its own steady flight
    path (the scene shows the attitudes; the sideways drift, a few metres,
    is left out).  ``ac`` is not used: the scene loads the two data sets of
    :data:`DUTCH_ROLL_PAIR`.
    """
    import control

    from flightdyn.aircraft import load

    t = np.linspace(0.0, rec.duration, int(round(rec.duration * VIEWER_RATE / rec.speedup)) + 1)
    histories, drawn, lines = {}, {}, []
    for name, east, where in zip(DUTCH_ROLL_PAIR, (-45.0, 45.0), ("approach, sea level", "high cruise, 40,000 ft")):
        data = load(name)
        dr = find_mode(data, "dutch-roll")
        start = dr.initial_state(math.radians(DUTCH_ROLL_PAIR_BETA_DEG))
        x0 = [start.get(s, 0.0) for s in LATERAL_STATES]
        z = control.initial_response(lateral(data, heading=True), T=t, X0=x0).states
        beta, p, r, phi, psi = (np.asarray(z[i]) for i in range(5))
        x = np.zeros((12, len(t)))
        x[0], x[1] = data.V * np.cos(beta), data.V * np.sin(beta)
        x[3], x[5], x[6], x[7], x[8] = p, r, phi, data.theta1, psi
        x[10] = east
        label = f"{where}, M {data.mach:.3g}"
        histories[label], drawn[label] = x, data
        ratio = abs(dr.shape["phi"] / dr.shape["beta"])
        lines.append(
            f"**{label}** ({data.name}): {mode_summary(dr)}; |φ/β| = {ratio:.2f}; "
            f"largest bank {math.degrees(np.max(np.abs(phi))):.1f}°."
        )
    description = (
        f"## {rec.title}\n\n"
        f"Both airplanes start on their Dutch-roll eigenvector with a sideslip of {DUTCH_ROLL_PAIR_BETA_DEG:g}°, "
        "controls fixed; each flies its own linear lateral model. **Solid**: on approach. **Orange**: at "
        "40,000 ft. Drawn 90 m apart, each on its own steady flight path (the drift sideways, a few metres, "
        "is not drawn).\n\n" + "\n\n".join(lines) + f"\n\n{rec.duration:g} s of flight, {rec.playing}; "
        "the plots are in true seconds."
    )
    # the frame does not follow anyone's track: both are drawn about their own steady paths
    return _scene(
        rec,
        drawn[next(iter(drawn))],
        t,
        histories,
        description,
        aircraft=drawn,
        series=(
            ("phi", "Bank φ (deg)", 6, math.degrees(1)),
            ("psi", "Heading ψ (deg)", 8, math.degrees(1)),
        ),
    )


#: The yaw-damper comparisons: the starting sideslip of the Dutch roll pair, deg, and the turn's bank, deg.
YAW_DAMPER_BETA_DEG = 3.0
TURN_BANK_DEG = 20.0


def _closed_loop_pair(ac: Aircraft, rec: Recording, t, perturbations: dict, lines: list[str], what: str) -> Scene:
    """Two linear closed loops' perturbation histories flown side by side (60 m apart) in a comparison scene."""
    from flightdyn import nonlinear as nl

    model = nl.NonlinearModel(ac)
    histories = {label: nl.states_from_perturbations(model, t, pert) for label, pert in perturbations.items()}
    labels = list(histories)
    description = (
        f"## {rec.title}\n\n{what} **Solid**: {labels[0]}. **Orange**: {labels[1]}. Both fly the linear "
        "lateral model of the same data set, their positions carried through the exact kinematics; the "
        "orange airplane is drawn 60 m to the right of where it is, so that the two can be seen side by "
        "side. The frame follows the solid airplane's ground track.\n\n"
        + "\n\n".join(lines)
        + f"\n\n{rec.duration:g} s of flight, {rec.playing}; the plots are in true seconds."
    )
    return _side_by_side(rec, model, t, histories, description)


def _yaw_damper_gain(ac: Aircraft) -> float:
    """The yaw-damper gain designed for the airplane given (flightdyn.augmentation.design_yaw_damper)."""
    from flightdyn import augmentation as au

    return au.design_yaw_damper(ac).gain


def _damped_dutch_roll_scene(ac: Aircraft, rec: Recording) -> Scene:
    """The bare and the yaw-damped airplane released from the same sideslip (flightdyn.augmentation)."""
    import control

    from flightdyn import augmentation as au

    t = np.linspace(0.0, rec.duration, int(round(rec.duration * 50.0)) + 1)
    beta0 = math.radians(YAW_DAMPER_BETA_DEG)
    gain = _yaw_damper_gain(ac)
    pert, lines = {}, []
    for label, sys in (
        ("bare airplane", lateral(ac, heading=True)),
        ("yaw damper", au.yaw_damper(ac, gain, heading=True)),
    ):
        x0 = np.zeros(sys.nstates)
        x0[0] = beta0
        z = control.initial_response(sys, T=t, X0=x0).states
        pert[label] = {s: np.asarray(z[i]) for i, s in enumerate(LATERAL_STATES)}
        dr = au.closed_loop_modes(sys, ac)["dutch-roll"]
        lines.append(
            f"**{label}**: Dutch roll {mode_summary(dr)}; largest bank {math.degrees(np.max(np.abs(z[3]))):.1f}°."
        )
    what = (
        f"Both airplanes start from trim with {YAW_DAMPER_BETA_DEG:g}° of sideslip, ailerons fixed. The yaw "
        f"damper feeds yaw rate back to the rudder, K = {gain:.3g} rad/(rad/s), through a "
        f"{au.WASHOUT_TAU:g} s washout and a {au.RUDDER_ACTUATOR_TAU:g} s actuator."
    )
    return _closed_loop_pair(ac, rec, t, pert, lines, what)


def _turn_entry_scene(ac: Aircraft, rec: Recording) -> Scene:
    """A turn entered with the yaw damper on, with and without its washout (flightdyn.augmentation.turn_entry)."""
    from flightdyn import augmentation as au

    t = np.linspace(0.0, rec.duration, int(round(rec.duration * 50.0)) + 1)
    gain = _yaw_damper_gain(ac)
    pert, lines = {}, []
    for label, tau in ((f"washout {au.WASHOUT_TAU:g} s", au.WASHOUT_TAU), ("no washout", 0.0)):
        h = au.turn_entry(ac, t, bank=math.radians(TURN_BANK_DEG), gain=gain, washout=tau)
        pert[label] = {s: h[s] for s in LATERAL_STATES}
        lines.append(
            f"**{label}**: after {rec.duration:g} s bank {math.degrees(h['phi'][-1]):.1f}°, yaw rate "
            f"{math.degrees(h['r'][-1]):.2f}°/s, sideslip {math.degrees(h['beta'][-1]):.2f}°, rudder "
            f"{math.degrees(h['dr'][-1]):.2f}°."
        )
    k_phi, k_p = au.PILOT_BANK_GAINS
    what = (
        f"A pilot rolls into a {TURN_BANK_DEG:g}° bank (a command ramped over 5 s, flown with the aileron, "
        f"δa = {k_phi:g}(φc − φ) − {k_p:g}p) and keeps the feet off the pedals; the yaw damper (K = "
        f"{gain:.3g} rad/(rad/s)) works the rudder. Without the washout it opposes the steady "
        "yaw rate of the turn."
    )
    return _closed_loop_pair(ac, rec, t, pert, lines, what)


#: The turbulence recording: its intensity, the seed of the noise, the seconds flown before it starts.
TURBULENCE_INTENSITY = "moderate"
TURBULENCE_SEED = 747
TURBULENCE_LEAD_IN = 120.0


def turbulence_histories(ac: Aircraft, duration: float, dt: float = 0.02) -> dict[str, dict[str, np.ndarray]]:
    """The bare and the yaw-damped airplane flying through the same seeded turbulence.

    Both are driven by the same noise sequence (:data:`TURBULENCE_SEED`), in
    :data:`TURBULENCE_INTENSITY` turbulence (:func:`flightdyn.turbulence.turbulence_model`),
    from rest :data:`TURBULENCE_LEAD_IN` s before the record starts, so that
    the record is stationary.  Returns ``label -> output -> history`` with
    ``t`` (s, from 0), the states (``psi`` integrated from ``r``) and the
    accelerations.
    """
    from flightdyn import turbulence as tb

    out = {}
    for label, yd in (("bare airplane", False), ("yaw damper", True)):
        sys = tb.turbulence_model(ac, TURBULENCE_INTENSITY, yaw_damper=yd)
        t, y = tb.simulate(sys, TURBULENCE_LEAD_IN + duration, dt, seed=TURBULENCE_SEED)
        keep = t >= TURBULENCE_LEAD_IN - dt / 2
        h = {k: v[keep] for k, v in y.items()}
        h["t"] = t[keep] - t[keep][0]
        h["psi"] = cumulative_trapezoid(h["r"] / math.cos(ac.theta1), h["t"], initial=0.0)
        out[label] = h
    return out


def _turbulence_scene(ac: Aircraft, rec: Recording) -> Scene:
    """The bare and the yaw-damped airplane side by side in the same turbulence (flightdyn.turbulence)."""
    from dataclasses import replace

    from flightdyn import nonlinear as nl

    histories = turbulence_histories(ac, rec.duration)
    t = histories["bare airplane"]["t"]
    pert, lines = {}, []
    for label, h in histories.items():
        pert[label] = {s: h[s] for s in (*LONGITUDINAL_STATES, *LATERAL_STATES)}
        lines.append(
            f"**{label}**: RMS over the record: lateral acceleration in the last row "
            f"{np.sqrt(np.mean(h['ny_aft'] ** 2)):.3f} g, bank {math.degrees(np.sqrt(np.mean(h['phi'] ** 2))):.2f}°."
        )
    what = (
        f"Both airplanes fly through the same {TURBULENCE_INTENSITY} turbulence (the Dryden model of MIL-F-8785C, "
        f"the same random history, the noise's seed {TURBULENCE_SEED}), controls fixed; the orange one has the "
        f"yaw damper (K = {_yaw_damper_gain(ac):.3g} rad/(rad/s), {_washout_text()})."
    )
    model = nl.NonlinearModel(ac)
    states = {label: nl.states_from_perturbations(model, t, p) for label, p in pert.items()}
    labels = list(states)
    sc = _scene(
        rec,
        model.trim.data_at_trim,
        t,
        states,
        (
            f"## {rec.title}\n\n{what} **Solid**: {labels[0]}. **Orange**: {labels[1]}, drawn 60 m to the "
            "right of where it is. Both fly the linear models; the frame follows the solid airplane's ground "
            "track.\n\n" + "\n\n".join(lines) + f"\n\n{rec.duration:g} s of flight, {rec.playing}."
        ),
        follow=labels[0],
        stations={labels[1]: (0.0, 60.0, 0.0)},
        series=(
            ("phi", "Bank φ (deg)", 6, math.degrees(1)),
            ("psi", "Heading ψ (deg)", 8, math.degrees(1)),
        ),
        steady=(0.0, float(model.trim.state[7]), 0.0),
    )
    idx = playback_samples(t, rec.speedup)
    ny = Plot(
        "ny_aft",
        "Lateral acceleration, last row (g)",
        tuple(
            (label.replace(" ", "_"), label, histories[label]["ny_aft"][idx], PAIR_COLOURS[i])
            for i, label in enumerate(labels)
        ),
    )
    return replace(sc, plots=(*sc.plots, ny))


def _washout_text() -> str:
    from flightdyn import augmentation as au

    return f"{au.WASHOUT_TAU:g} s washout, {au.RUDDER_ACTUATOR_TAU:g} s actuator"


#: The engine-failure recording: the data set it flies, when the engine fails (s), the pilot's
#: delay and the time the controls take to reach their new settings (s).
ENGINE_FAILURE_DATA = ("b747-200-approach",)
ENGINE_FAILURE_TIME = 1.0
PILOT_DELAY = 1.0
PILOT_RAMP = 2.0


def engine_failure(ac: Aircraft, duration: float, dt: float = 0.02) -> dict:
    """The critical engine failing at the airplane's trim thrust, without and with the pilot's rudder.

    The nonlinear model (:class:`flightdyn.nonlinear.NonlinearModel`) flies
    from trim; at :data:`ENGINE_FAILURE_TIME` the critical engine's thrust
    (the trim thrust shared equally by the engines) is lost and it drags with
    its windmilling drag: the thrust coefficient falls by both, and the
    asymmetric yawing moment of :func:`flightdyn.equilibrium.asymmetric_yawing_moment`
    appears.  The first airplane keeps its controls fixed; in the second the
    pilot, after :data:`PILOT_DELAY`, moves rudder (and aileron, if that trim needs any) over
    :data:`PILOT_RAMP` s to the lateral trim of that asymmetry at the bank that
    needs no sideslip (:func:`flightdyn.equilibrium.engine_out`,
    :func:`~flightdyn.equilibrium.zero_sideslip_bank`).

    Returns
    -------
    dict
        ``"t"`` (s), ``"histories"`` (label -> 12-state history), ``"trim"``
        (the :class:`~flightdyn.equilibrium.EngineOut` the pilot flies to),
        ``"yawing_moment"`` (N m), ``"thrust_lost"`` (N), ``"model"``.
    """
    from flightdyn import equilibrium as eq
    from flightdyn import nonlinear as nl

    model = nl.NonlinearModel(ac)
    engine = eq.critical_engine(ac)  # a PropulsionError that says what is missing, for data without engines
    prop = ac.propulsion
    per_engine = model.trim.thrust / len(prop["engine_y"])
    N = eq.asymmetric_yawing_moment(ac, engine, ac.V, per_engine)
    lost = per_engine + prop["windmill_drag"]
    dctx = -lost / (ac.qbar * ac.S)
    bank = eq.zero_sideslip_bank(ac, engine, thrust=per_engine)
    target = eq.engine_out(ac, engine, bank=bank, thrust=per_engine)
    t = np.linspace(0.0, duration, int(round(duration / dt)) + 1)

    def fixed(time):
        return {"CTx": dctx, "N": N} if time >= ENGINE_FAILURE_TIME else {}

    def pilot(time):
        c = fixed(time)
        k = min(max((time - ENGINE_FAILURE_TIME - PILOT_DELAY) / PILOT_RAMP, 0.0), 1.0)
        if k > 0:
            c = {**c, "da": k * target.da, "dr": k * target.dr}
        return c

    histories = {}
    for label, controls in (("controls fixed", fixed), ("pilot's rudder", pilot)):
        sim = nl.simulate(model, model.trim.state, t[-1], t_eval=t, controls=controls, max_step=0.05)
        histories[label] = sim.x
    return {"t": t, "histories": histories, "trim": target, "yawing_moment": N, "thrust_lost": lost, "model": model}


def _engine_failure_scene(ac: Aircraft, rec: Recording) -> Scene:
    """The engine failure on approach, without and with the pilot's rudder (:func:`engine_failure`)."""
    from flightdyn.aircraft import load

    data = load(ENGINE_FAILURE_DATA[0])
    run = engine_failure(data, rec.duration)
    t, hist, target = run["t"], run["histories"], run["trim"]
    labels = list(hist)
    lines = [
        f"**{label}**: after {rec.duration:g} s bank {math.degrees(x[6, -1]):.1f}°, heading "
        f"{math.degrees(x[8, -1]):.1f}°, height {x[11, -1] - x[11, 0]:+.0f} m."
        for label, x in hist.items()
    ]
    description = (
        f"## {rec.title}\n\nThe 747 on approach (sea level, M {data.mach:.3g}) loses its left outboard engine at "
        f"t = {ENGINE_FAILURE_TIME:g} s: {run['thrust_lost'] / 1e3:.0f} kN of thrust and drag, and a yawing moment of "
        f"{run['yawing_moment'] / 1e6:.2f} MN m. **Solid**: {labels[0]}. **Orange**: {labels[1]}, the pilot moving "
        f"the rudder to {math.degrees(target.dr):.1f}° and the aileron to {math.degrees(target.da):.1f}° from "
        f"{ENGINE_FAILURE_TIME + PILOT_DELAY:g} s to {ENGINE_FAILURE_TIME + PILOT_DELAY + PILOT_RAMP:g} s (the "
        f"steady trim at {math.degrees(target.phi):.1f}° of bank, without sideslip), drawn 60 m to the right of "
        "where it is. Both fly the "
        "nonlinear model.\n\n" + "\n\n".join(lines) + f"\n\n{rec.duration:g} s of flight, {rec.playing}."
    )
    return _side_by_side(rec, run["model"], t, hist, description)


#: Every recording of the book, by name, in the book's order: the airplane's modes and responses,
#: then the chapters' comparisons.
RECORDINGS: Mapping[str, Recording] = MappingProxyType(
    {
        **_AIRPLANE_RECORDINGS,
        **{
            r.name: r
            for r in (
                Recording(
                    "bank-release-30deg",
                    "Released in a 30° bank: nonlinear and linear",
                    "comparison",
                    120.0,
                    4.0,
                    build=lambda ac, rec: _release_scene(ac, rec, 30.0),
                ),
                Recording(
                    "dutch-roll-envelope",
                    "The Dutch roll on approach and at 40,000 ft",
                    "comparison",
                    30.0,
                    1.0,
                    build=_dutch_roll_pair_scene,
                ),
                Recording(
                    "dutch-roll-yaw-damper",
                    "The Dutch roll without and with the yaw damper",
                    "comparison",
                    30.0,
                    1.0,
                    build=_damped_dutch_roll_scene,
                ),
                Recording(
                    "turn-entry-washout",
                    "A turn entered with the yaw damper, with and without washout",
                    "comparison",
                    40.0,
                    2.0,
                    build=_turn_entry_scene,
                ),
                Recording(
                    "engine-failure",
                    "An engine failure on approach, without and with the rudder",
                    "comparison",
                    30.0,
                    1.0,
                    build=_engine_failure_scene,
                ),
                Recording(
                    "turbulence-yaw-damper",
                    "Moderate turbulence without and with the yaw damper",
                    "comparison",
                    60.0,
                    2.0,
                    build=_turbulence_scene,
                ),
            )
        },
    }
)
#: All names, in order: what the book's asset build writes.
NAMES = tuple(RECORDINGS)
#: The side-by-side comparisons.
COMPARISONS = tuple(k for k, r in RECORDINGS.items() if r.kind == "comparison")


def scene(ac: Aircraft, name: str) -> Scene:
    """The scene of a recording of the book's registry (``ac`` flies it, unless it loads its own data):
    :func:`flightdyn.recordings.scene` on :data:`RECORDINGS`."""
    return airplane_scene(ac, name, RECORDINGS)


# --------------------------------------------------------------------------
# A still picture of a scene
# --------------------------------------------------------------------------
def still(sc: Scene, path=None, *, index: int | None = None, width: float = 8.0, height: float = 4.6):
    """Draw one frame of a scene with matplotlib: by default the largest excursion.

    Parameters
    ----------
    sc : Scene
    path : path-like, optional
        Write a PNG there (and close the figure).
    index : int, optional
        The sample to draw (default :meth:`Scene.frame_of_largest_excursion`).
    width, height : float
        Figure size, inches.

    Returns
    -------
    matplotlib.figure.Figure or pathlib.Path
        The figure, or ``path`` when one is given.
    """
    from pathlib import Path

    import matplotlib
    from scipy.spatial.transform import Rotation

    if path is not None:
        matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    k = sc.frame_of_largest_excursion() if index is None else index
    fig = plt.figure(figsize=(width, height))
    ax = fig.add_subplot(projection="3d", computed_zorder=False)
    here = np.array([b.position[k] for b in sc.bodies])
    centre = 0.5 * (here.min(axis=0) + here.max(axis=0))
    r = 0.5 * float(np.max(here.max(axis=0) - here.min(axis=0))) + 0.45 * max(
        fuselage_length(sc.bodies[0].aircraft), sc.bodies[0].aircraft.b
    )
    for body in sc.bodies:
        rot = Rotation.from_euler("ZYX", body.euler[k])
        if body.trail:
            tip = body.position[: k + 1]
            ax.plot(tip[:, 0], tip[:, 1], -tip[:, 2], color="0.55", lw=0.8)
        colour = None if body.style == "solid" else (np.asarray(GHOST if body.style == "ghost" else TWIN) / 255.0)
        draw(ax, body.aircraft, rot, body.position[k], alpha=0.35 if body.style == "twin" else 1.0, colour=colour)
    ax.set_xlim(centre[0] - r, centre[0] + r)
    ax.set_ylim(centre[1] - r, centre[1] + r)
    ax.set_zlim(-centre[2] - 0.5 * r, -centre[2] + 0.5 * r)
    ax.set_box_aspect((2, 2, 1))
    ax.view_init(elev=22, azim=-128)
    drawn = "m, as drawn" if sc.magnified != 1 else "m"
    ax.set_xlabel(f"north, {drawn}")
    ax.set_ylabel(f"east, {drawn}")
    ax.set_zlabel(f"up, {drawn}")
    title = f"{sc.title.split(' (')[0]}, t = {sc.t[k]:.1f} s"
    if sc.magnified != 1:
        title += f"\noffsets from the steady path (faint twin) drawn {magnification_text(sc.magnified)}"
    ax.set_title(title, fontsize=10)
    fig.subplots_adjust(left=0.0, right=1.0, bottom=0.02, top=0.88 if sc.magnified != 1 else 0.95)
    if path is None:
        return fig
    path = Path(path)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
