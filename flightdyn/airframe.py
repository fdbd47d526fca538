"""The airplane's drawing, to the data's scale, for the 3-D recordings and still pictures.

The span is the data's ``b`` and the wing's mean aerodynamic chord its ``cbar``, with the quarter chord at the
origin (the centre of gravity); the rest comes from the data's optional ``[shape]`` section (:func:`shape`).  Axes
are geometric body axes: x forward, y right, z down, metres.
"""

from __future__ import annotations

import math

import numpy as np

from .aircraft import AircraftData

__all__ = [
    "FUSELAGE_LENGTH", "B747", "shape", "fuselage_length", "airframe", "triangles", "shade", "draw", "three_view",
]  # fmt: skip

#: Fuselage length of the 747-200 drawing, m: other drawings' details scale by their fuselage length over this.
FUSELAGE_LENGTH = 70.6
#: The 747-200's ``[shape]`` (as in the bundled 747 files), whose proportions other drawings' details scale from.
B747 = {
    "fuselage_length": FUSELAGE_LENGTH,
    "fuselage_diameter": 6.5,
    "sweep": 37.5,
    "dihedral": 7.0,
    "taper": 0.25,
    "wing": "low",
    "tail_sweep": 35.0,
    "tail_span": 22.1,
    "fin_height": 10.0,
    "fin_sweep": 45.0,
    "engines": (0.40, 0.71),
    "upper_deck": True,
}


def shape(ac: AircraftData) -> dict:
    """The drawing's parameters: the data's ``[shape]`` (:data:`flightdyn.aircraft.SHAPE_KEYS`), the rest generic.

    Defaults: fuselage 0.9 ``b`` long and 0.1 of its length in diameter; low, unswept wing of taper 0.5 and 3°
    dihedral; tail span 0.35 ``b``, tail sweep the wing's; fin 0.14 of the fuselage length high, 35° sweep; no
    engines, no upper deck.
    """
    given = dict(getattr(ac, "shape", {}) or {})
    length = given.get("fuselage_length", 0.9 * ac.b)
    out = {
        "fuselage_length": length,
        "fuselage_diameter": 0.1 * length,
        "sweep": 0.0,
        "dihedral": 3.0,
        "taper": 0.5,
        "wing": "low",
        "tail_span": 0.35 * ac.b,
        "fin_height": 0.14 * length,
        "fin_sweep": 35.0,
        "engines": (),
        "upper_deck": False,
    }
    out.update(given)
    if "tail_sweep" not in given:
        out["tail_sweep"] = out["sweep"]
    return out


def fuselage_length(ac: AircraftData) -> float:
    """The length of the fuselage drawn for ``ac``, m (:func:`shape`)."""
    return float(shape(ac)["fuselage_length"])


def airframe(ac: AircraftData, length: float | None = None) -> dict:
    """The airplane's drawing in geometric body axes (x forward, y right, z down), m.

    The nose is 0.45 of the fuselage length ahead of the centre of gravity.

    Parameters
    ----------
    ac : AircraftData
        Span ``b``, chord ``cbar`` and :func:`shape`.
    length : float, optional
        Fuselage length, m, instead of the shape's.

    Returns
    -------
    dict
        ``"capsules"``: arrays ``lengths, radii, translations, quaternions`` (capsule axes along +z rotated onto x;
        translations the aft cap's centre) and ``colors``; ``"mesh"``: ``positions, normals, colors`` of the wing
        and tail slabs (triangle list); ``"tips"``: ``(3, 3)`` nose, left and right wing tip.
    """
    from scipy.spatial.transform import Rotation

    sh = shape(ac)
    length = float(sh["fuselage_length"] if length is None else length)
    k = length / FUSELAGE_LENGTH  # the 747's details scaled to this fuselage
    semi = ac.b / 2
    taper, sweep, dihedral = sh["taper"], math.radians(sh["sweep"]), math.radians(sh["dihedral"])
    root = 1.5 * ac.cbar * (1 + taper) / (1 + taper + taper**2)  # MAC of a trapezoid = cbar
    tip = taper * root
    y_mac = semi / 3 * (1 + 2 * taper) / (1 + taper)
    qc_root = y_mac * math.tan(sweep)  # quarter chord of the MAC at x = 0
    radius, nose = sh["fuselage_diameter"] / 2, 0.45 * length
    # low wing: root below the fuselage axis (the 747's 1.6 m of its 3.25 m radius); high: on top
    z_wing = 1.6 / 3.25 * radius if sh["wing"] == "low" else -0.9 * radius
    tail_end = nose - length

    def wing_panel(side, semispan, root_c, tip_c, sweep_qc, x_qc_root, z0, dih):
        """Corners (LE root, LE tip, TE tip, TE root) of a panel; x aft is -x."""
        le_root = np.asarray([x_qc_root + root_c / 4, 0.0, z0], float)
        x_tip_qc = x_qc_root - semispan * math.tan(sweep_qc)
        le_tip = np.asarray([x_tip_qc + tip_c / 4, side * semispan, z0 - semispan * math.tan(dih)], float)
        return np.array([le_root, le_tip, le_tip - [tip_c, 0, 0], le_root - [root_c, 0, 0]])

    panels = []
    grey, tailc = (205, 210, 220, 255), (40, 80, 170, 255)
    tail_semi, tail_sweep = sh["tail_span"] / 2, math.radians(sh["tail_sweep"])
    kt = sh["tail_span"] / 22.1  # the tail's chords scale with its span (the 747's: 22.1 m, chords 7.5 and 2.2 m)
    for side in (-1, 1):
        panels.append((wing_panel(side, semi, root, tip, sweep, qc_root, z_wing, dihedral), 0.9 * k, grey))
        ht = wing_panel(side, tail_semi, 7.5 * kt, 2.2 * kt, tail_sweep, tail_end + 9.0 * k, -1.0 * k, dihedral)
        panels.append((ht, 0.4 * k, grey))
    fin_root_le, fin_root, fin_tip, fin_h = tail_end + 14.5 * k, 11.5 * k, 3.8 * k, sh["fin_height"]
    fin_tip_le = fin_root_le - fin_h * math.tan(math.radians(sh["fin_sweep"]))
    z_root, z_top = -radius + 0.5 * k, -radius - fin_h
    fin_x = (fin_root_le, fin_tip_le, fin_tip_le - fin_tip, fin_root_le - fin_root)  # LE root, LE tip, TE tip, TE root
    fin = np.array([[x, 0, z] for x, z in zip(fin_x, (z_root, z_top, z_top, z_root))])
    panels.append((fin, 0.5 * k, tailc))
    # each panel a closed, flat-shaded slab (±thickness/2) on its planar quad, as a triangle list
    pos, nrm, col = [], [], []
    for quad, thick, c in panels:
        n = np.cross(quad[1] - quad[0], quad[3] - quad[0])
        n = n / np.linalg.norm(n)
        top, bottom = quad + 0.5 * thick * n, quad - 0.5 * thick * n
        sides = [np.array([top[(i + 1) % 4], top[i], bottom[i], bottom[(i + 1) % 4]]) for i in range(4)]
        for f in [top, bottom[::-1], *sides]:
            fn = np.cross(f[1] - f[0], f[2] - f[0])
            norm = np.linalg.norm(fn)
            fn = fn / norm if norm > 0 else n
            for tri in ((0, 1, 2), (0, 2, 3)):
                pos.extend(f[list(tri)])
                nrm.extend([fn] * 3)
                col.extend([c] * 3)

    # Capsules: fuselage, the upper deck, the engines.  A capsule's axis is +z; a quarter turn about y puts it along
    # +x, so translations are the aft cap's centre.
    along_x = Rotation.from_euler("y", 90, degrees=True).as_quat()
    caps = [(length - 2 * radius, radius, [tail_end + radius, 0, 0], (235, 238, 242, 255))]
    if sh["upper_deck"]:
        caps.append((18.0 * k, 2.4 * k, [nose - 27.0 * k, 0, -1.4 * k], (235, 238, 242, 255)))
    for frac in sorted([-f for f in sh["engines"]] + list(sh["engines"])):
        y = frac * semi
        x_le = qc_root - abs(y) * math.tan(sweep) + (root - (1 - taper) * root * abs(y) / semi) / 4
        z = z_wing - abs(y) * math.tan(dihedral) + 2.0 * k
        caps.append((3.8 * k, 1.25 * k, [x_le - 3.5 * k, y, z], (90, 95, 105, 255)))
    x_tip, z_tip = qc_root - semi * math.tan(sweep) - 0.75 * tip / 2, z_wing - semi * math.tan(dihedral)
    return {
        "capsules": {
            "lengths": np.array([c[0] for c in caps]),
            "radii": np.array([c[1] for c in caps]),
            "translations": np.array([c[2] for c in caps], float),
            "quaternions": np.tile(along_x, (len(caps), 1)),
            "colors": np.array([c[3] for c in caps], np.uint8),
        },
        "mesh": {"positions": np.array(pos), "normals": np.array(nrm), "colors": np.array(col).astype(np.uint8)},
        "tips": np.array([[nose, 0.0, 0.0], [x_tip, -semi, z_tip], [x_tip, semi, z_tip]]),
    }


def triangles(ac: AircraftData) -> tuple[np.ndarray, np.ndarray]:
    """The whole drawing of :func:`airframe` as one triangle list, for pictures.

    Returns
    -------
    triangles : numpy.ndarray
        Shape ``(n, 3, 3)``, m, geometric body axes.
    colours : numpy.ndarray
        Shape ``(n, 4)``, RGBA in 0..1.
    """
    d = airframe(ac)
    mesh, caps = d["mesh"], d["capsules"]
    tris, cols = [mesh["positions"].reshape(-1, 3, 3)], [mesh["colors"][::3] / 255.0]
    theta, quarter = np.linspace(0.0, 2 * np.pi, 21), np.linspace(0, np.pi / 2, 5)
    for length, radius, aft, colour in zip(caps["lengths"], caps["radii"], caps["translations"], caps["colors"]):
        # the capsule along +x (20 segments, 4 rings a cap): its profile (x, r) from the aft pole to the front pole
        length, radius, t = float(length), float(radius), []
        aft_cap = [(-radius * math.cos(a), radius * math.sin(a)) for a in quarter]
        profile = np.array(aft_cap + [(length + radius * math.sin(a), radius * math.cos(a)) for a in quarter])
        for (x0, r0), (x1, r1) in zip(profile[:-1], profile[1:]):
            for a0, a1 in zip(theta[:-1], theta[1:]):
                p00, p01 = [x0, r0 * math.cos(a0), r0 * math.sin(a0)], [x0, r0 * math.cos(a1), r0 * math.sin(a1)]
                p10, p11 = [x1, r1 * math.cos(a0), r1 * math.sin(a0)], [x1, r1 * math.cos(a1), r1 * math.sin(a1)]
                t += [[p00, p10, p11], [p00, p11, p01]]
        t = np.asarray(t) + np.asarray(aft)
        tris.append(t)
        cols.append(np.tile(np.asarray(colour) / 255.0, (len(t), 1)))
    return np.concatenate(tris), np.concatenate(cols)


def shade(tris: np.ndarray, colours: np.ndarray, light=(-0.3, -0.5, -0.8)) -> np.ndarray:
    """Colours dimmed by the angle to a light (in the frame of ``tris``), for a solid look."""
    n = np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0])
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-12)
    light = np.asarray(light, float) / np.linalg.norm(light)
    k = 0.55 + 0.45 * np.abs(n @ light)
    out = colours.copy()
    out[:, :3] *= k[:, None]
    return out


def draw(
    ax,
    ac: AircraftData,
    rotation=None,
    offset=(0.0, 0.0, 0.0),
    *,
    alpha: float = 1.0,
    colour=None,
    pitch_datum: float | None = None,
) -> None:
    """Draw the airplane on a matplotlib 3-D axes (north, east, up).

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.Axes3D
    ac : AircraftData
    rotation : scipy.spatial.transform.Rotation, optional
        Body (stability) axes to earth axes (north, east, down).
    offset : sequence of 3 float
        Position in earth axes (north, east, down), m.
    alpha : float
        Opacity.
    colour : RGBA, optional
        One colour for the whole airplane (a ghost); by default the drawing's.
    pitch_datum : float, optional
        Angle of the drawing's datum above the x axis of ``rotation``'s body axes, rad (default ``ac.alpha``).
    """
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection
    from scipy.spatial.transform import Rotation

    tris, cols = triangles(ac)
    datum = Rotation.from_euler("y", ac.alpha if pitch_datum is None else pitch_datum)
    rot = datum if rotation is None else rotation * datum
    world = rot.apply(tris.reshape(-1, 3)).reshape(tris.shape) + np.asarray(offset, float)
    if colour is not None:
        cols = np.tile(np.asarray(colour, float), (len(tris), 1))
    cols = shade(world, cols)
    cols[:, 3] = alpha
    ned_to_plot = world[..., [0, 1, 2]] * [1.0, 1.0, -1.0]  # north, east, up
    ax.add_collection3d(Poly3DCollection(ned_to_plot, facecolors=cols, edgecolors="none", linewidths=0.0))


def three_view(ac: AircraftData, fig=None):
    """A three-view of the drawing (top, side, front), the span, fuselage length and centre of gravity marked.

    Parameters
    ----------
    ac : AircraftData
    fig : matplotlib.figure.Figure, optional

    Returns
    -------
    matplotlib.figure.Figure
    """
    import matplotlib.pyplot as plt
    from matplotlib.collections import PolyCollection

    tris, cols = triangles(ac)
    if fig is None:
        fig = plt.figure(figsize=(9.0, 6.0), layout="constrained")
    grid = fig.add_gridspec(2, 2, width_ratios=[0.85, 1.15])
    top, side, front = fig.add_subplot(grid[:, 0]), fig.add_subplot(grid[0, 1]), fig.add_subplot(grid[1, 1])
    # (axes, plotted coordinates, signs, title, labels, depth along the line of sight: far first); the front view
    # plots y itself, on an inverted axis (below): the ticks read y, the right wing on the left
    x_label, y_label, up_label = "x (forward), m", "y (right wing), m", "height (up), m"
    y_from_ahead = y_label + "; increasing to the left"
    views = (
        (top, (1, 0), (1.0, 1.0), "top view", y_label, x_label, tris[..., 2]),
        (side, (0, 2), (1.0, -1.0), "side view (from the right)", x_label, up_label, -tris[..., 1]),
        (front, (1, 2), (1.0, -1.0), "front view (from ahead)", y_from_ahead, up_label, -tris[..., 0]),
    )
    shaded = shade(tris, cols)
    for ax, (i, j), (si, sj), title, xl, yl, depth in views:
        order = np.argsort(-depth.mean(1), kind="stable")  # painter's algorithm: farthest first
        polys, faces = np.stack([si * tris[order][..., i], sj * tris[order][..., j]], axis=-1), shaded[order]
        ax.add_collection(PolyCollection(polys, facecolors=faces, edgecolors=faces * [1, 1, 1, 0.3], linewidths=0.2))
        ax.autoscale_view()
        ax.set_aspect("equal")
        ax.set_title(title)
        ax.set_xlabel(xl)
        ax.set_ylabel(yl)
        ax.grid(alpha=0.25)
    front.invert_xaxis()  # seen from ahead the right wing (y > 0) is on the left
    semi, length = ac.b / 2, fuselage_length(ac)
    k = length / FUSELAGE_LENGTH  # the labels' offsets, set for the 747, scaled to this airplane
    nose, tail = 0.45 * length, 0.45 * length - length
    top.annotate("", xy=(-semi, tail - 4 * k), xytext=(semi, tail - 4 * k), arrowprops=dict(arrowstyle="<->", lw=0.8))
    top.text(0, tail - 6 * k, f"span b = {ac.b:.1f} m", ha="center", va="top")
    top.plot([0], [0], marker="+", color="k", ms=12, mew=1.5)
    cg = "centre of gravity\n(quarter chord of the MAC)"
    top.annotate(cg, xy=(0, 0), xytext=(6 * k, 8 * k), fontsize=8, arrowprops=dict(arrowstyle="-", lw=0.6))
    top.set_ylim(tail - 12 * k, nose + 4 * k)
    up = -tris[..., 2]  # height, up
    low = float(up.min()) - 0.06 * length
    side.annotate("", xy=(tail, low), xytext=(nose, low), arrowprops=dict(arrowstyle="<->", lw=0.8))
    side.text(0.5 * (nose + tail), low - 0.015 * length, f"fuselage {length:.1f} m", ha="center", va="top")
    side.set_ylim(low - 0.09 * length, float(up.max()) + 0.05 * length)
    return fig
