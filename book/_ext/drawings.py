"""The book's drawing of the axes and sign conventions on the airplane (the equations chapter)."""

from __future__ import annotations

import math

import numpy as np

from flightdyn.aircraft import AircraftData
from flightdyn.airframe import fuselage_length, shade, triangles

__all__ = ["conventions_figure"]


def _silhouette(ax, ac, view: str, angle: float = 0.0, offset=(0.0, 0.0), colour=(0.82, 0.85, 0.9, 1.0)):
    """Draw the airplane's projection on a 2-D axes, rotated by ``angle`` (rad, counter-clockwise)."""
    from matplotlib.collections import PolyCollection

    tris, cols = triangles(ac)
    i, j, si, sj, depth = {
        "side": (0, 2, 1.0, -1.0, -tris[..., 1]),
        "top": (1, 0, 1.0, 1.0, tris[..., 2]),
        "rear": (1, 2, 1.0, -1.0, tris[..., 0]),
    }[view]
    pts = np.stack([si * tris[..., i], sj * tris[..., j]], axis=-1)  # top view: x up the page, (y, x)
    c, s = math.cos(angle), math.sin(angle)
    pts = pts @ np.array([[c, s], [-s, c]]) + np.asarray(offset)
    order = np.argsort(-depth.mean(1), kind="stable")
    shaded = shade(tris, np.tile(colour, (len(tris), 1)))
    ax.add_collection(PolyCollection(pts[order], facecolors=shaded[order], edgecolors="none", zorder=1))


#: Label and note font sizes of the conventions figure, pt.
LABEL_SIZE, NOTE_SIZE = 11.5, 10.0


def _arrow(ax, start, direction, length, label, colour="k", offset=(0.0, 0.0), **kw):
    d = np.asarray(direction, float) / np.linalg.norm(direction)
    end = np.asarray(start, float) + length * d
    ax.annotate(
        "",
        xy=end,
        xytext=start,
        arrowprops=dict(arrowstyle="-|>", color=colour, lw=1.4, shrinkA=0, shrinkB=0),
        zorder=5,
    )
    kw = {"ha": "center", "va": "center", "fontsize": LABEL_SIZE, **kw}
    ax.text(end[0] + offset[0], end[1] + offset[1], label, color=colour, zorder=6, **kw)


def _arc(ax, centre, radius, a0, a1, label, colour="k", label_radius=None, arrow=True, label_at=None, **kw):
    """An arc from ``a0`` to ``a1`` (rad), labelled at its middle (``label_radius``) or at ``label_at``."""
    from matplotlib.patches import FancyArrowPatch

    t = np.linspace(a0, a1, 40)
    xy = np.column_stack([centre[0] + radius * np.cos(t), centre[1] + radius * np.sin(t)])
    ax.plot(xy[:-1, 0], xy[:-1, 1], color=colour, lw=1.2, zorder=4)
    if arrow:
        ax.add_patch(
            FancyArrowPatch(xy[-3], xy[-1], arrowstyle="-|>", mutation_scale=11, color=colour, lw=1.2, zorder=4)
        )
    tm = 0.5 * (a0 + a1)
    r = label_radius or radius * 1.18
    x, y = label_at if label_at is not None else (centre[0] + r * math.cos(tm), centre[1] + r * math.sin(tm))
    kw = {"ha": "center", "va": "center", "fontsize": LABEL_SIZE, **kw}
    ax.text(x, y, label, color=colour, zorder=6, **kw)


def conventions_figure(ac: AircraftData):
    """The axes and sign conventions drawn on the airplane (side, top and rear views; angles exaggerated).

    Returns
    -------
    matplotlib.figure.Figure
    """
    import matplotlib.pyplot as plt

    fig = plt.figure(figsize=(7.0, 7.6), layout="constrained")
    grid = fig.add_gridspec(2, 2, height_ratios=[1.0, 1.15])
    side, top, rear = fig.add_subplot(grid[0, :]), fig.add_subplot(grid[1, 0]), fig.add_subplot(grid[1, 1])
    L = fuselage_length(ac)
    blue, red, green, grey = "C0", "C3", "C2", "0.45"

    # (a) the plane of symmetry, seen from the right: horizon, body and stability x axes, alpha, gamma
    gamma, alpha = math.radians(10.0), math.radians(10.0)
    theta_b = gamma + alpha
    _silhouette(side, ac, "side", theta_b)
    side.plot([-0.66 * L, 0.84 * L], [0.0, 0.0], color=grey, lw=0.8, ls="--", zorder=0)
    side.text(0.84 * L, -0.03 * L, "horizon", color=grey, fontsize=NOTE_SIZE, ha="right", va="top")
    _arrow(side, (0, 0), (math.cos(theta_b), math.sin(theta_b)), 0.74 * L, "$x_B$", blue, (0.0, 0.03 * L), va="bottom")
    _arrow(side, (0, 0), (math.cos(gamma), math.sin(gamma)), 0.95 * L, "$x_S$, $V$", red, (0.02 * L, 0.0), ha="left")
    _arrow(side, (0, 0), (math.sin(gamma), -math.cos(gamma)), 0.30 * L, "$z_S$", red, (0.0, -0.02 * L), va="top")
    _arc(side, (0, 0), 0.58 * L, gamma, theta_b, r"$\alpha$", red, label_radius=0.66 * L)
    _arc(
        side,
        (0, 0),
        0.82 * L,
        0.0,
        gamma,
        r"$\gamma$ (= $\theta$ in stability axes)",
        green,
        label_at=(0.85 * L, 0.5 * 0.82 * L * math.sin(gamma)),
        ha="left",
    )
    _arc(side, (-0.3 * L, 0.3 * L), 0.05 * L, -0.5, 4.0, "$q > 0$", "k", label_at=(-0.23 * L, 0.3 * L), ha="left")
    tail = np.array([-0.5 * L * math.cos(theta_b), -0.5 * L * math.sin(theta_b)])
    _arrow(
        side,
        tail,
        (-math.sin(theta_b) * 0.3 - math.cos(theta_b), -math.cos(theta_b)),
        0.10 * L,
        r"$\delta_e, i_h > 0$: trailing edge down",
        "k",
        (-0.04 * L, -0.03 * L),
        va="top",
        ha="left",
        fontsize=NOTE_SIZE,
    )
    side.set_title(r"(a) plane of symmetry: $\alpha$, $\gamma$, $q$, $\delta_e$", loc="left")
    side.set_xlim(-0.68 * L, 1.42 * L)
    side.set_ylim(-0.4 * L, 0.38 * L)

    # (b) seen from above: north, heading psi, sideslip beta
    psi, beta = math.radians(25.0), math.radians(15.0)
    R = max(L, 1.18 * ac.b)  # the panel's scale: the fuselage's length, or the span's on a short airplane
    _silhouette(top, ac, "top", -psi)
    top.plot([0.0, 0.0], [-0.62 * R, 0.0], color=grey, lw=0.8, ls="--", zorder=0)
    _arrow(top, (0, 0), (0, 1), 0.78 * R, "north $x_E$", grey, (0.0, 0.02 * R), va="bottom")
    _arrow(
        top, (0, 0), (math.sin(psi), math.cos(psi)), 0.63 * R, "$x_B$", blue, (0.02 * R, -0.01 * R), ha="left", va="top"
    )
    _arrow(top, (0, 0), (math.sin(psi + beta), math.cos(psi + beta)), 0.88 * R, "$V$", red, (0.02 * R, 0.0), ha="left")
    _arrow(top, (0, 0), (math.cos(psi), -math.sin(psi)), 0.58 * R, "$y_B$", blue, (0.02 * R, 0.0), ha="left")
    _arc(top, (0, 0), 0.52 * R, math.pi / 2, math.pi / 2 - psi, r"$\psi$", green, label_radius=0.59 * R)
    _arc(top, (0, 0), 0.72 * R, math.pi / 2 - psi, math.pi / 2 - psi - beta, r"$\beta$", red, label_radius=0.79 * R)
    _arc(top, (-0.32 * R, 0.42 * R), 0.05 * R, 2.5, -2.0, "$r > 0$", "k", label_at=(-0.39 * R, 0.42 * R), ha="right")
    tail = -0.5 * L * np.array([math.sin(psi), math.cos(psi)])
    _arrow(
        top,
        tail,
        (-math.cos(psi), math.sin(psi)),
        0.1 * R,
        "$\\delta_r > 0$:\ntrailing edge left",
        "k",
        (0.0, -0.12 * R),
        va="top",
        fontsize=NOTE_SIZE,
    )
    top.set_title(r"(b) from above: $\psi$, $\beta$, $r$, $\delta_r$", loc="left")
    top.set_xlim(-0.68 * R, 0.78 * R)
    top.set_ylim(-0.78 * R, 0.9 * R)

    # (c) from behind: bank phi, positive roll rate and aileron
    b = ac.b
    phi = math.radians(30.0)
    _silhouette(rear, ac, "rear", -phi)
    rear.plot([-0.55 * b, 0.55 * b], [0.0, 0.0], color=grey, lw=0.8, ls="--", zorder=0)
    rear.plot([0.0, 0.0], [-0.5 * b, 0.45 * b], color=grey, lw=0.8, ls="--", zorder=0)
    _arrow(rear, (0, 0), (math.cos(phi), -math.sin(phi)), 0.64 * b, "$y_B$", blue, (0.0, -0.02 * b), va="top")
    _arrow(rear, (0, 0), (-math.sin(phi), -math.cos(phi)), 0.45 * b, "$z_B$", blue, (-0.02 * b, 0.0), ha="right")
    _arc(rear, (0, 0), 0.36 * b, -math.pi / 2, -math.pi / 2 - phi, r"$\phi$", green, label_radius=0.43 * b)
    _arc(rear, (0.32 * b, 0.3 * b), 0.06 * b, 2.6, 0.5, "$p > 0$", "k", label_at=(0.32 * b, 0.38 * b), va="bottom")
    tip = 0.47 * b * np.array([math.cos(phi), -math.sin(phi)])
    _arrow(
        rear,
        tip,
        (math.sin(phi), math.cos(phi)),
        0.12 * b,
        "$\\delta_a > 0$:\nright aileron\nup",
        "k",
        (0.03 * b, 0.0),
        ha="left",
        va="bottom",
        fontsize=NOTE_SIZE,
    )
    rear.set_title(r"(c) from behind: $\phi$, $p$, $\delta_a$", loc="left")
    rear.set_xlim(-0.6 * b, 0.9 * b)
    rear.set_ylim(-0.62 * b, 0.5 * b)

    for ax in (side, top, rear):
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
        ax.grid(False)
        for spine in ax.spines.values():
            spine.set_visible(False)
    return fig
