"""Across the envelope: the three flight conditions, and flying-qualities levels over stacks of cases.

:data:`CONDITIONS` names the bundled data sets of Roskam's Airplane J with the
MIL-F-8785C flight-phase category that applies to each (C for the approach,
B for cruise).  :func:`level_map` sweeps one of them over a grid of
centre-of-gravity positions and weights (:func:`flightdyn.equilibrium.loading`
and :func:`flightdyn.sweep.sweep`) and rates every case with the level
functions of :mod:`flightdyn.handling`, the same rules ``flightdyn handling``
applies to one airplane.  :func:`interactive_roots` draws the result as a
Bokeh figure for the HTML book: choose the condition, drag the centre of
gravity and the weight, and the roots and their levels move (all cases are
precomputed; the page needs no kernel and no network).
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from types import MappingProxyType

import numpy as np

from . import handling as hq
from .aircraft import Aircraft
from .equilibrium import loading
from .modes import MODES
from .sweep import SweepResult, batch_aircraft, sweep

__all__ = [
    "Condition",
    "CONDITIONS",
    "LEVEL_MODES",
    "UNRATED_CODE",
    "LevelMap",
    "sweep_levels",
    "level_map",
    "LEVEL_COLOURS",
    "interactive_roots",
]


@dataclass(frozen=True)
class Condition:
    """One flight condition of the book: its data set, short label and flight-phase category."""

    name: str
    label: str
    category: str
    phase: str


#: The three flight conditions of Airplane J, in order of altitude.
CONDITIONS: Mapping[str, Condition] = MappingProxyType(
    {
        c.name: c
        for c in (
            Condition("b747-200-approach", "approach", "C", "approach and landing (terminal, precise flight path)"),
            Condition("b747-200-cruise", "cruise", "B", "cruise (non-terminal, gradual manoeuvres)"),
            Condition("b747-200-cruise-high", "high cruise", "B", "cruise (non-terminal, gradual manoeuvres)"),
        )
    }
)
#: The modes a map rates, in the book's order (a coupled roll-spiral pair rates both roll and spiral).
LEVEL_MODES = ("short-period", "phugoid", "dutch-roll", "roll", "spiral")
#: The code of a mode a clause does not rate (:data:`flightdyn.handling.UNRATED`) in the integer maps.
UNRATED_CODE = 0
#: Colours of Levels 1, 2, 3, fails (4) and unrated (0).
LEVEL_COLOURS = {1: "#2e8b57", 2: "#e0a526", 3: "#d2561e", 4: "#8b1a1a", 0: "#8c8c8c"}


def _code(level) -> int:
    return UNRATED_CODE if level == hq.UNRATED else int(level)


def _nan_to_none(x: float):
    return None if x is None or not math.isfinite(x) else float(x)


def _phi_beta(res: SweepResult) -> np.ndarray:
    """``wn_d^2 |phi/beta|_d`` of every case's Dutch roll (NaN where it is not an oscillation)."""
    A = res.A["lateral"].reshape(-1, 4, 4)
    lam = res["dutch-roll"].eigenvalue.reshape(-1)
    vals, vecs = np.linalg.eig(A)
    idx = np.argmin(np.abs(vals - lam[:, None]), axis=1)
    v = vecs[np.arange(len(idx)), :, idx]
    ratio = np.abs(v[:, 3]) / np.abs(v[:, 0])
    out = np.abs(lam) ** 2 * ratio
    osc = res["dutch-roll"].kind.reshape(-1) == "oscillatory"
    return np.where(osc, out, np.nan).reshape(res.shape)


def sweep_levels(res: SweepResult, nalpha, category: str) -> dict[str, np.ndarray]:
    """The MIL-F-8785C level of each mode in every case of a sweep (integer arrays of the sweep's shape).

    Each mode gets the worst level of its clauses, as ``flightdyn handling``
    lists them (:func:`flightdyn.handling.assess_modes`): the short period its
    damping and its frequency (CAP, and the floor on :math:`\\omega_n` in
    Categories A and C); the phugoid its damping or time to double; the Dutch
    roll :math:`\\zeta`, :math:`\\zeta\\omega_n` with the
    :math:`\\phi/\\beta` rule and :math:`\\omega_n`; roll and spiral their
    time constant and time to double (a coupled roll-spiral pair its
    :math:`\\zeta\\omega_n`, for both).  Codes: 1-3 the level, 4 fails Level 3,
    0 not rated (a Dutch roll split into two stable real roots).

    Parameters
    ----------
    res : SweepResult
    nalpha : array_like
        Load factor per angle of attack of every case, g/rad (:func:`flightdyn.handling.n_alpha`).
    category : {"A", "B", "C"}
    """
    shape = res.shape
    n = int(np.prod(shape, dtype=int))
    nal = np.broadcast_to(np.asarray(nalpha, dtype=float), shape).reshape(-1)
    phib = _phi_beta(res).reshape(-1)
    flat = {
        name: {k: getattr(res[name], k).reshape(-1) for k in ("kind", "wn", "zeta", "t_double", "tau")}
        for name in MODES
    }
    lon = res.eigenvalues["longitudinal"].reshape(-1, 4)
    lat_rs = res["roll-spiral"]
    rs_zw = (lat_rs.zeta * lat_rs.wn).reshape(-1)
    out = {name: np.empty(n, dtype=int) for name in LEVEL_MODES}
    for i in range(n):
        sp = flat["short-period"]
        if sp["kind"][i] == "oscillatory":
            wn, zeta = sp["wn"][i], sp["zeta"][i]
        else:  # two real roots
            r1, r2 = sorted(lon[i, :2].real, reverse=True)
            wn = math.sqrt(r1 * r2) if r1 < 0 else math.nan
            zeta = -(r1 + r2) / (2 * wn) if r1 < 0 else math.nan
        if math.isnan(wn):
            out["short-period"][i] = hq.FAILS
        else:
            out["short-period"][i] = max(
                hq.level_short_period_damping(zeta, category), hq.level_short_period_frequency(wn, nal[i], category)
            )
        ph = flat["phugoid"]
        zeta_p = _nan_to_none(ph["zeta"][i]) if ph["kind"][i] == "oscillatory" else None
        out["phugoid"][i] = _code(hq.level_phugoid(zeta_p, _nan_to_none(ph["t_double"][i]), category))
        dr = flat["dutch-roll"]
        if dr["kind"][i] == "oscillatory":
            out["dutch-roll"][i] = hq.level_dutch_roll(dr["zeta"][i], dr["wn"][i], phib[i], category)
        else:
            out["dutch-roll"][i] = hq.FAILS if math.isfinite(dr["t_double"][i]) else UNRATED_CODE
        if flat["roll"]["kind"][i] == "real":
            divergent = math.isfinite(flat["roll"]["t_double"][i])  # a roll that diverges fails 3.3.1.2
            out["roll"][i] = hq.FAILS if divergent else hq.level_roll(flat["roll"]["tau"][i], category)
            out["spiral"][i] = hq.level_spiral(_nan_to_none(flat["spiral"]["t_double"][i]), category)
        else:
            level = hq.level_roll_spiral(rs_zw[i], category)
            out["roll"][i] = out["spiral"][i] = level
    return {k: v.reshape(shape) for k, v in out.items()}


@dataclass(frozen=True)
class LevelMap:
    """The modes and levels of one flight condition over a grid of loadings.

    Attributes
    ----------
    condition : Condition
    aircraft : Aircraft
        The data set at its own loading.
    cg : numpy.ndarray
        Centre-of-gravity positions, fraction of :math:`\\bar c` (first axis of the grid).
    m : numpy.ndarray
        Masses, kg (second axis).
    result : SweepResult
        The sweep, shape ``(len(cg), len(m))``.
    levels : dict of str to numpy.ndarray
        :func:`sweep_levels`.
    changes : dict of str to numpy.ndarray
        The data changes of every case (:func:`flightdyn.equilibrium.loading`).
    """

    condition: Condition
    aircraft: Aircraft
    cg: np.ndarray
    m: np.ndarray
    result: SweepResult
    levels: dict
    changes: dict

    @property
    def worst(self) -> np.ndarray:
        """The worst level of all modes in each case (unrated modes left out)."""
        return np.max(np.stack(list(self.levels.values())), axis=0)


def level_map(name: str, cg: Sequence[float], m: Sequence[float], category: str | None = None) -> LevelMap:
    """Sweep a flight condition over centre of gravity (rows) and mass (columns), and rate every case.

    Parameters
    ----------
    name : str
        A key of :data:`CONDITIONS` (or any data set, then ``category`` is needed).
    cg : sequence of float
        Centre-of-gravity positions, fraction of :math:`\\bar c`.
    m : sequence of float
        Masses, kg.
    category : {"A", "B", "C"}, optional
        The flight-phase category; by default the condition's.
    """
    from . import load

    cond = CONDITIONS.get(name)
    if category is None:
        if cond is None:
            raise ValueError(f"{name!r} is not one of the conditions {', '.join(CONDITIONS)}: give the category")
        category = cond.category
    if cond is None:
        cond = Condition(name, name, category, "")
    ac = load(name)
    cg = np.asarray(cg, dtype=float)
    m = np.asarray(m, dtype=float)
    changes = loading(ac, cg=cg[:, None], m=m[None, :])
    res = sweep(ac, **changes)
    batch = batch_aircraft(ac, **changes)
    levels = sweep_levels(res, hq.n_alpha(batch), category)
    return LevelMap(cond, ac, cg, m, res, levels, changes)


# --------------------------------------------------------------------------
# The interactive figure (Bokeh, imported on use)
# --------------------------------------------------------------------------
#: The modes of the interactive figure's table, in order (their index is what the page stores).
_TABLE_MODES = ("short-period", "phugoid", "dutch-roll", "roll", "spiral", "roll-spiral")
_LEVEL_TEXT = {1: "Level 1", 2: "Level 2", 3: "Level 3", 4: "fails Level 3", 0: "not rated"}
# kinds of a row: 0 oscillatory (wn, zeta), 1 real and stable (tau), 2 real and unstable (t2),
# 3 and 4 the same for a pair split into two real roots
_KIND_CODE = {"oscillatory": 0, "real": 1, "real-pair": 3}


def _lateral_roots(res: SweepResult, i: int, j: int) -> list[tuple[str, complex]]:
    """The four lateral roots of one case, each named by the mode whose root it is.

    The sweep names one root per mode (:attr:`flightdyn.sweep.ModeSweep.eigenvalue`);
    a root that matches none of them is the second root of a Dutch roll split
    into two real roots.
    """
    named = []
    for name in ("dutch-roll", "roll", "spiral", "roll-spiral"):
        ms = res[name]
        if ms.kind[i, j] == "":
            continue
        z = complex(ms.eigenvalue[i, j])
        named += [(name, z)] + ([(name, z.conjugate())] if ms.kind[i, j] == "oscillatory" else [])
    out = []
    for z in res.eigenvalues["lateral"][i, j]:
        z = complex(z)
        best = min(named, key=lambda nz: abs(z - nz[1]))
        out.append((best[0] if abs(z - best[1]) <= 1e-6 * max(1.0, abs(z)) else "dutch-roll", z))
    return out


def _r4(x: float) -> float:
    return float(f"{x:.4g}")


def _case(lm: LevelMap, i: int, j: int) -> list:
    """One case as the page stores it: ``[x, y, mode index of each root, rows]``.

    A row is ``[mode index, kind code, figure 1, figure 2, level]``: for an
    oscillation ``wn`` and ``zeta``, for a real root its time constant or
    time to double (kind 1/3 stable, 2/4 unstable; 3/4 a split pair).
    """
    res = lm.result
    lon = res.eigenvalues["longitudinal"][i, j]
    roots = [("short-period", complex(z)) for z in lon[:2]] + [("phugoid", complex(z)) for z in lon[2:]]
    roots += _lateral_roots(res, i, j)
    rows = []
    for name in _TABLE_MODES:
        ms = res[name]
        kind = str(ms.kind[i, j])
        if kind == "":
            continue
        code = _KIND_CODE[kind]
        if kind == "oscillatory":
            a, b = ms.wn[i, j], ms.zeta[i, j]
        elif ms.eigenvalue[i, j].real < 0:
            a, b = ms.tau[i, j], 0.0
        else:
            a, b, code = ms.t_double[i, j], 0.0, code + 1
        level = int(lm.levels["roll" if name == "roll-spiral" else name][i, j])
        rows.append([_TABLE_MODES.index(name), code, _r4(a), _r4(b), level])
    return [
        [_r4(z.real) for _, z in roots],
        [_r4(z.imag) for _, z in roots],
        [_TABLE_MODES.index(n) for n, _ in roots],
        rows,
    ]


_JS = """
if (window._flightdynEnvelope === undefined) {
  window._flightdynEnvelope = JSON.parse(document.getElementById(store).textContent);
}
const data = window._flightdynEnvelope;
const k = labels.indexOf(select.value);
const i = Math.max(0, Math.min(ncg - 1, Math.round((cg_slider.value - cg0) / dcg)));
const ms = masses[k];
const step = ms[1] - ms[0];
if (m_slider.start !== ms[0] || m_slider.end !== ms[nm - 1]) {
  const v = Math.max(ms[0], Math.min(ms[nm - 1], m_slider.value));
  m_slider.setv({start: ms[0], end: ms[nm - 1], step: step, value: v});
}
const j = Math.max(0, Math.min(nm - 1, Math.round((m_slider.value - ms[0]) / step)));
const c = data[k][i][j];
const level = {};
for (const r of c[3]) { level[r[0]] = r[4]; }
const lv = c[2].map((n) => level[n]);
src.data = {x: c[0], y: c[1], mode: c[2].map((n) => titles[n]), level: lv.map((v) => texts[v]),
            colour: lv.map((v) => colours[v])};
const cell = '<td style="padding:2px 10px;text-align:left">';
let html = '<table class="flightdyn-interactive-table" style="border-collapse:collapse">' +
  '<tr><th style="text-align:left;padding:2px 10px">mode</th>' +
  '<th style="text-align:left;padding:2px 10px">figures</th>' +
  '<th style="text-align:left;padding:2px 10px">' + heads[k] + '</th></tr>';
for (const r of c[3]) {
  let fig;
  if (r[1] === 0) { fig = '\\u03c9n ' + r[2] + ' rad/s, \\u03b6 ' + r[3]; }
  else if (r[1] % 2 === 1) { fig = '\\u03c4 ' + r[2] + ' s (stable)'; }
  else { fig = 't\\u2082 ' + r[2] + ' s (divergent)'; }
  if (r[1] >= 3) { fig += ', split into two real roots'; }
  html += '<tr>' + cell + titles[r[0]] + '</td>' + cell + fig + '</td>' +
    '<td style="padding:2px 10px;text-align:left;color:' + colours[r[4]] + ';font-weight:bold">' +
    texts[r[4]] + '</td></tr>';
}
table.text = html + '</table>';
"""


def interactive_roots(
    maps: Sequence[LevelMap],
    *,
    element_id: str = "flightdyn-envelope-roots",
    js_folder: str = "../interactive",
    start: Mapping[str, int] | None = None,
) -> str:
    """The HTML of a Bokeh figure: pick the condition, drag cg and weight, watch the roots and levels.

    Every case of every map is stored in the page (4 significant digits, in a
    ``<script type="application/json">`` block); a ``CustomJS`` callback
    picks the case that the controls select and redraws the roots (coloured
    by the level of their mode) and the table of figures and levels.
    BokehJS is loaded from ``js_folder`` (the book's build copies the
    installed Bokeh's own files there, ``tools/build_interactive.py``): no
    CDN.  The output is reproducible: Bokeh's model ids count from a fixed
    start in a fresh process, and the document is embedded with
    :func:`bokeh.embed.json_item`, which has no random document id.

    Parameters
    ----------
    maps : sequence of LevelMap
        One per condition, all on the same cg grid and the same number of masses, evenly spaced
        (the mass grids may differ: the slider's range follows the condition).
    element_id : str
        The id of the ``div`` the figure is drawn into.
    js_folder : str
        URL of the folder holding ``bokeh-VERSION/bokeh.min.js`` and
        ``bokeh-widgets.min.js``, relative to the page.
    start : dict, optional
        The case shown first: ``{"condition": k, "cg": i, "m": j}`` (indices).

    Returns
    -------
    str
    """
    import bokeh
    from bokeh.embed import json_item
    from bokeh.layouts import column, row
    from bokeh.models import ColumnDataSource, CustomJS, Div, Select, Slider, Span
    from bokeh.plotting import figure

    cg = maps[0].cg
    nm = len(maps[0].m)
    for lm in maps:
        if not (np.array_equal(lm.cg, cg) and len(lm.m) == nm):
            raise ValueError("interactive_roots: every map must use the same cg grid and number of masses")
    store = [[[_case(lm, i, j) for j in range(nm)] for i in range(len(cg))] for lm in maps]
    s = dict(start or {})
    k0, i0, j0 = s.get("condition", 0), s.get("cg", len(cg) // 2), s.get("m", nm // 2)
    titles = [MODES[n].title for n in _TABLE_MODES]
    first = store[k0][i0][j0]
    level = {r[0]: r[4] for r in first[3]}
    src = ColumnDataSource(
        data={
            "x": first[0],
            "y": first[1],
            "mode": [titles[n] for n in first[2]],
            "level": [_LEVEL_TEXT[level[n]] for n in first[2]],
            "colour": [LEVEL_COLOURS[level[n]] for n in first[2]],
        }
    )
    tools = "pan,wheel_zoom,box_zoom,reset"
    tips = [("mode", "@mode"), ("root", "@x ± @y i"), ("level", "@level")]
    axes = dict(
        x_axis_label="real part, 1/s",
        y_axis_label="imaginary part, rad/s",
        tools=tools,
        tooltips=tips,
        toolbar_location="above",
    )
    wide = figure(width=315, height=300, title="All eight roots", x_range=(-1.6, 0.2), y_range=(-1.5, 1.5), **axes)
    near = figure(
        width=315,
        height=300,
        title="Near the origin: phugoid, spiral",
        x_range=(-0.08, 0.04),
        y_range=(-0.2, 0.2),
        **axes,
    )
    for fig in (wide, near):
        fig.scatter("x", "y", source=src, size=11, color="colour", line_color="black")
        fig.add_layout(Span(location=0, dimension="height", line_color="black", line_width=1))
        fig.add_layout(Span(location=0, dimension="width", line_color="black", line_width=1))
        fig.toolbar.logo = None
    labels = [f"{lm.condition.label} (Category {lm.condition.category})" for lm in maps]
    select = Select(title="Flight condition", value=labels[k0], options=labels, width=180)
    cg0, dcg = _r4(100 * cg[0]), _r4(100 * (cg[1] - cg[0]))
    cg_slider = Slider(
        title="Centre of gravity, % of the mean chord",
        start=cg0,
        end=_r4(100 * cg[-1]),
        step=dcg,
        value=_r4(100 * cg[i0]),
        width=215,
        format="0",
    )
    masses = [[_r4(x / 1000.0) for x in lm.m] for lm in maps]
    m_slider = Slider(
        title="Mass, t",
        format="0.0",
        start=masses[k0][0],
        end=masses[k0][-1],
        step=_r4(masses[k0][1] - masses[k0][0]),
        value=masses[k0][j0],
        width=215,
    )
    heads = [f"MIL-F-8785C level, Category {lm.condition.category}" for lm in maps]
    table = Div(text=_table_html(first, heads[k0], titles), width=630)
    legend = Div(
        text=" ".join(
            f'<span style="display:inline-block;width:0.9em;height:0.9em;border-radius:50%;'
            f'background:{LEVEL_COLOURS[k]};border:1px solid #000;vertical-align:middle"></span> {_LEVEL_TEXT[k]}'
            for k in (1, 2, 3, 4, 0)
        ),
        width=630,
    )
    callback = CustomJS(
        args=dict(
            src=src,
            select=select,
            cg_slider=cg_slider,
            m_slider=m_slider,
            table=table,
            labels=labels,
            store=f"{element_id}-data",
            ncg=len(cg),
            nm=nm,
            cg0=cg0,
            dcg=dcg,
            masses=masses,
            titles=titles,
            heads=heads,
            colours={str(k): v for k, v in LEVEL_COLOURS.items()},
            texts={str(k): v for k, v in _LEVEL_TEXT.items()},
        ),
        code=_JS,
    )
    for w in (select, cg_slider, m_slider):
        w.js_on_change("value", callback)
    layout = column(row(select, cg_slider, m_slider), row(wide, near), legend, table)
    item = json_item(layout, element_id)
    version = bokeh.__version__
    folder = f"{js_folder}/bokeh-{version}"
    payload = json.dumps(item, separators=(",", ":"))  # key order matters: a definition precedes its references
    data = json.dumps(store, separators=(",", ":")).replace("</", "<\\/")
    return (
        f'<div class="flightdyn-interactive" data-bokeh-version="{version}">'
        f'<script src="{folder}/bokeh.min.js"></script>'
        f'<script src="{folder}/bokeh-widgets.min.js"></script>'
        f'<script type="application/json" id="{element_id}-data">{data}</script>'
        f'<div id="{element_id}"></div>'
        '<p class="flightdyn-interactive-note" style="font-size:0.85em;opacity:0.8">'
        "This figure is interactive in the HTML book (it needs JavaScript, and no network).</p>"
        "<script>(function () {"
        f"var item = {payload};"
        "if (!window.Bokeh) { return; }"
        f"var box = document.getElementById({json.dumps(element_id)}).parentNode;"
        "var note = box.querySelector('.flightdyn-interactive-note');"
        "if (note) { note.style.display = 'none'; }"
        f"Bokeh.embed.embed_item(item, {json.dumps(element_id)});"
        "})();</script></div>"
    )


def _table_html(case: list, heading: str, titles: list) -> str:
    """The table of figures and levels of one case: the HTML the callback writes."""
    cell = '<td style="padding:2px 10px;text-align:left">'
    head = '<th style="text-align:left;padding:2px 10px">'
    out = (
        '<table class="flightdyn-interactive-table" style="border-collapse:collapse">'
        f"<tr>{head}mode</th>{head}figures</th>{head}{heading}</th></tr>"
    )
    for name, kind, a, b, level in case[3]:
        if kind == 0:
            fig = f"ωn {a:g} rad/s, ζ {b:g}"
        elif kind % 2 == 1:
            fig = f"τ {a:g} s (stable)"
        else:
            fig = f"t₂ {a:g} s (divergent)"
        if kind >= 3:
            fig += ", split into two real roots"
        out += (
            f"<tr>{cell}{titles[name]}</td>{cell}{fig}</td>"
            f'<td style="padding:2px 10px;text-align:left;color:{LEVEL_COLOURS[level]};font-weight:bold">'
            f"{_LEVEL_TEXT[level]}</td></tr>"
        )
    return out + "</table>"
