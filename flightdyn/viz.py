"""Rerun recordings: the scenes of :mod:`flightdyn.recordings` logged for rerun's viewer.

A recording shows the airplanes (:mod:`flightdyn.airframe`, to the data's scale) in earth axes (north-east-down), a
fading trail of the nose and wing tips and time plots, in a fixed viewer layout (a rerun blueprint).  Time-varying
data are on the duration timeline ``time``, simulated seconds; the blueprint's playback speed is the scene's
``speedup``.
"""

from __future__ import annotations

import contextlib
import os
import stat
import sys
import tempfile
from pathlib import Path

import numpy as np

from .aircraft import Aircraft
from .airframe import airframe, fuselage_length
from .recordings import GHOST, PAIR_COLOURS, TWIN, Scene, comparison_scene, scene

__all__ = [
    "AIRCRAFT_ENTITY", "log", "recording", "comparison_recording", "save", "write_file", "recording_bytes", "show",
]  # fmt: skip

#: Entity path of the airplane of a mode or response recording (its attitude and position).
AIRCRAFT_ENTITY = "world/aircraft"
_TRAIL_BANDS = 3  # bright, dimmer, dimmest


def _nanoseconds(t: np.ndarray) -> np.ndarray:
    """Seconds as exact integer nanoseconds (rerun's duration unit), rounded."""
    return np.round(np.asarray(t) * 1e9).astype(np.int64).astype("timedelta64[ns]")


def log(sc: Scene, aircraft_name: str):
    """Log a scene into a new, buffered rerun recording.

    Parameters
    ----------
    sc : Scene
    aircraft_name : str
        For the recording's name and id (``AIRCRAFT/NAME``).

    Returns
    -------
    rerun.RecordingStream
        Application id ``flightdyn-NAME``; its default and active blueprint is the viewer layout.  Write it with
        ``recording_bytes`` and :func:`write_file`, or show it with :func:`show`.

    Notes
    -----
    Entities: ``world`` (north-east-down) and ``world/earth_axes``; ``world/LABEL`` (translation and attitude
    quaternion per sample, body stability axes to earth; a mode or response recording's airplane is
    :data:`AIRCRAFT_ENTITY`, its twin ``world/steady``); ``world/LABEL/airframe`` (the drawing, pitched up by α1);
    ``world/LABEL/axes`` (body axes, when only one airplane is drawn solid); ``world/trail/LABEL/*``;
    ``states/VIEW/SERIES`` (scalars); ``about`` (the description).
    """
    import rerun as rr
    import rerun.blueprint as rrb
    from scipy.spatial.transform import Rotation

    rec = rr.RecordingStream(f"flightdyn-{sc.name}", recording_id=f"{aircraft_name}/{sc.name}")
    rec.send_recording_name(f"{aircraft_name}: {sc.title.split(' (')[0]}")
    time = [rr.TimeColumn("time", duration=_nanoseconds(sc.t))]
    centre, extent = sc.extent()
    everywhere = np.concatenate([b.position for b in sc.bodies])
    low, high = everywhere.min(axis=0), everywhere.max(axis=0)
    rec.log("world", rr.ViewCoordinates.RIGHT_HAND_Z_DOWN, static=True)
    earth_axes = rr.Arrows3D(
        vectors=np.eye(3) * 0.3 * extent,
        origins=[[low[0], low[1], high[2] + 0.15 * extent]] * 3,
        radii=rr.Radius.ui_points(2.0),
        labels=["N", "E", "D"],
        show_labels=True,
        colors=[(220, 60, 60), (60, 180, 60), (60, 100, 230)],
    )
    rec.log("world/earth_axes", earth_axes, static=True)
    solid = [b for b in sc.bodies if b.style == "solid"]
    few = len(sc.bodies) <= 2
    for i, body in enumerate(sc.bodies):
        drawing = airframe(body.aircraft)
        to_datum = Rotation.from_euler("y", body.aircraft.alpha)  # stability axes -> fuselage datum
        label = rr.escape_entity_path_part(body.label)
        entity = f"world/{label}"
        caps, mesh = drawing["capsules"], drawing["mesh"]
        colour = {"solid": None, "ghost": GHOST, "twin": TWIN}[body.style]
        cap_colours = caps["colors"] if colour is None else np.tile(colour, (len(caps["colors"]), 1))
        mesh_colours = mesh["colors"] if colour is None else np.tile(colour, (len(mesh["colors"]), 1))
        capsules = rr.Capsules3D(
            **{k: caps[k] for k in ("lengths", "radii", "translations", "quaternions")},
            colors=np.asarray(cap_colours, np.uint8),
            fill_mode="solid",
        )
        wings_tail = rr.Mesh3D(
            vertex_positions=mesh["positions"].astype(np.float32),
            vertex_normals=mesh["normals"].astype(np.float32),
            vertex_colors=np.asarray(mesh_colours, np.uint8),
        )
        rec.log(f"{entity}/airframe", rr.Transform3D(quaternion=to_datum.as_quat()), static=True)
        rec.log(f"{entity}/airframe/fuselage_engines", capsules, static=True)
        rec.log(f"{entity}/airframe/wings_tail", wings_tail, static=True)
        attitude = Rotation.from_euler("ZYX", body.euler)
        motion = rr.Transform3D.columns(translation=body.position, quaternion=attitude.as_quat())
        rec.send_columns(entity, indexes=time, columns=motion)
        if len(solid) == 1 and body is solid[0]:
            span = 0.6 * max(fuselage_length(body.aircraft), body.aircraft.b)
            body_axes = rr.Arrows3D(
                vectors=np.eye(3) * np.array([[0.55], [0.5], [0.35]]) * span,
                radii=0.35,
                show_labels=True,
                labels=["x", "y", "z"],
                colors=[(255, 150, 150), (150, 230, 150), (150, 180, 255)],
            )
            rec.log(f"{entity}/axes", body_axes, static=True)
        if not body.trail:
            continue
        # The fading trail of the nose and tips: entity k holds the segments stamped k bands later, fainter.
        tips = to_datum.apply(drawing["tips"])
        path = body.position[:, None, :] + np.stack([attitude.apply(p) for p in tips], axis=1)
        trail_colour = (255, 190, 40) if few and body.style == "solid" else PAIR_COLOURS[i % len(PAIR_COLOURS)]
        t, band, points, step = sc.t, sc.trail_band, path.shape[1], 2 if few else 4
        idx = np.arange(step, len(t), step)
        segments = np.stack([path[idx - step], path[idx]], axis=2).astype(np.float32)  # (k, points, 2, 3)
        for k in range(_TRAIL_BANDS):
            stamp = t[idx] + k * band
            keep = stamp <= t[-1] + 1e-9
            if not keep.any():
                continue
            alpha = int(255 * (1 - k / _TRAIL_BANDS) ** 1.5)
            radius = rr.Radius.ui_points(2.5 - 0.5 * k)
            style = rr.LineStrips3D.from_fields(colors=[(*trail_colour, alpha)] * points, radii=[radius] * points)
            rec.log(f"world/trail/{label}/{k}", style, static=True)
            strips = segments[keep].reshape(-1, 2, 3)
            rec.send_columns(
                f"world/trail/{label}/{k}",
                indexes=[rr.TimeColumn("time", duration=_nanoseconds(stamp[keep]))],
                columns=rr.LineStrips3D.columns(strips=list(strips)).partition([points] * int(keep.sum())),
            )
    for plot in sc.plots:
        for name, legend, values, colour in plot.series:
            entity = f"states/{plot.key}/{rr.escape_entity_path_part(name)}"
            rec.log(entity, rr.SeriesLines(names=legend, colors=[colour], widths=1.5), static=True)
            rec.send_columns(entity, indexes=time, columns=rr.Scalars.columns(scalars=np.asarray(values)))
    rec.log("about", rr.TextDocument(sc.description, media_type=rr.MediaType.MARKDOWN), static=True)
    # the blueprint: the 3D view (the last trail band shown), the time plots, About
    series = [rrb.TimeSeriesView(origin=f"states/{p.key}", name=p.title) for p in sc.plots]
    c, cursor = np.asarray(centre, float), rrb.TimeRangeBoundary.cursor_relative
    spatial = rrb.Spatial3DView(
        origin="world",
        name=sc.title,
        time_ranges=rrb.VisibleTimeRange("time", start=cursor(seconds=-sc.trail_band), end=cursor()),
        eye_controls=rrb.EyeControls3D(
            position=list(c + np.array([-1.6, -2.0, -1.0]) * extent), look_target=list(c), eye_up=[0.0, 0.0, -1.0]
        ),
    )
    layout = rrb.Blueprint(
        rrb.Horizontal(
            spatial,
            rrb.Vertical(
                *series, rrb.TextDocumentView(origin="about", name="About"), row_shares=[1.0] * len(series) + [0.9]
            ),
            column_shares=[3, 2],
        ),
        rrb.TimePanel(
            timeline="time", playback_speed=sc.speedup, play_state="playing", loop_mode="all", state="collapsed"
        ),
        rrb.BlueprintPanel(state="collapsed"),
        rrb.SelectionPanel(state="collapsed"),
        rrb.TopPanel(state="collapsed"),
        auto_views=False,
    )
    rec.send_blueprint(layout, make_active=True, make_default=True)
    return rec


def recording(ac: Aircraft, name: str):
    """The rerun recording of one entry of :data:`flightdyn.recordings.RECORDINGS` (buffered in memory).

    Raises
    ------
    ValueError
        If ``name`` is unknown or the aircraft has no such mode.
    """
    return log(scene(ac, name), ac.name)


def comparison_recording(
    ac: Aircraft,
    t,
    histories: dict,
    *,
    name: str = "comparison",
    title: str | None = None,
    description: str = "",
    speedup: float = 1.0,
    follow: str | None = None,
    **kw,
):
    """Airplanes flying given 12-state histories side by side, as a rerun recording.

    The arguments are those of :func:`flightdyn.recordings.comparison_scene`; e.g. ``histories`` from
    :meth:`flightdyn.nonlinear.Release.histories`.  The time plots are, by default, ``states/VAR/LABEL`` for VAR in
    ``phi, theta, psi`` (deg) and ``h`` (m).
    """
    sc = comparison_scene(
        ac, t, histories, name=name, title=title, description=description, speedup=speedup, follow=follow, **kw
    )
    return log(sc, ac.name)


def recording_bytes(rec) -> bytes:
    """The ``.rrd`` bytes of a buffered recording (everything logged so far), and close it."""
    data = rec.binary_stream().read(flush=True)
    rec.disconnect()
    if not data:  # pragma: no cover - rerun always writes a header
        raise RuntimeError("rerun returned an empty recording")
    return bytes(data)


def write_file(path: str | os.PathLike, data: bytes) -> Path:
    """Write ``data`` to ``path`` atomically: into a temporary file in the same folder, then renamed.

    A failure leaves ``path`` as it was (or absent) and no temporary file.  Missing folders are created.  Returns
    ``path``.

    Raises
    ------
    IsADirectoryError
        If ``path`` is a folder.
    FileExistsError
        If ``path`` exists and is not a regular file (a device, FIFO or socket).
    """
    path = Path(path)
    with contextlib.suppress(FileNotFoundError):
        mode = path.stat().st_mode
        if stat.S_ISDIR(mode):
            raise IsADirectoryError(21, "is a folder, not a file", str(path))
        if not stat.S_ISREG(mode):
            raise FileExistsError(17, "is not a regular file (a device, FIFO or socket)", str(path))
    path.parent.mkdir(parents=True, exist_ok=True)
    fd_, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".part")
    try:
        umask = os.umask(0)
        os.umask(umask)
        os.fchmod(fd_, 0o666 & ~umask)
        with os.fdopen(fd_, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise
    return path


def save(ac: Aircraft, name: str, path: str | os.PathLike) -> Path:
    """Write recording ``name`` to an ``.rrd`` file (atomically, :func:`write_file`), replacing one there, and
    return its path."""
    return write_file(path, recording_bytes(recording(ac, name)))


def show(rec, ac: Aircraft | None = None, *, width: int | str = "auto", height: int = 560) -> None:
    """Show a recording in the notebook with rerun's viewer widget, offline.

    The viewer (about 23 MB) is inlined into the notebook (``RERUN_NOTEBOOK_ASSET=inline``).

    Parameters
    ----------
    rec : rerun.RecordingStream, str or path-like
        A recording from :func:`recording`, the name of one (as there), or the path of an ``.rrd`` file (a string or
        path ending in ``.rrd`` or holding a path separator).
    ac : Aircraft, optional
        The data set for a recording given by name (default: the bundled one).
    width, height : int or "auto"
        Size of the viewer, px.

    Raises
    ------
    RuntimeError
        If ``rerun_notebook`` was already imported with a different asset setting (the viewer would be fetched from
        the internet).
    FileNotFoundError
        For an ``.rrd`` path that does not exist.
    """
    is_file = isinstance(rec, (str, os.PathLike)) and (str(rec).endswith(".rrd") or os.path.sep in str(rec))
    if is_file and not Path(rec).is_file():  # before the viewer is loaded (seconds): a typo fails at once
        raise FileNotFoundError(f"no recording at {Path(rec)}")
    if "rerun_notebook" not in sys.modules:
        os.environ["RERUN_NOTEBOOK_ASSET"] = "inline"
    elif getattr(sys.modules["rerun_notebook"], "ASSET_ENV", None) != "inline":
        raise RuntimeError(
            "rerun_notebook was imported before flightdyn.viz.show with "
            "RERUN_NOTEBOOK_ASSET other than 'inline'; restart the kernel"
        )
    import rerun as rr
    from rerun.notebook import Viewer

    if is_file:
        stream = rr.RecordingStream("flightdyn", recording_id=Path(rec).stem)
        viewer = Viewer(width=width, height=height, recording=stream)
        stream.log_file_from_path(Path(rec))  # rerun's built-in loader for .rrd files
        viewer.display()
        return
    if isinstance(rec, str):
        from .aircraft import load

        rec = recording(ac if ac is not None else load(), rec)
    Viewer(width=width, height=height, recording=rec).display()
