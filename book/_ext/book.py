"""What the book's chapters need more than once: numbers in the prose, tables, equations and figures.

Chapters hide the cells that call these (``remove-input``), so a reader sees
the prose, the equations, the tables and the figures they produce.  Each
helper returns an IPython display object (or glues a value for the prose
with :func:`glue`, myst-nb's format), so the chapters compute every number they print:

* :func:`glue`, :func:`number`, :func:`numbers`: glue values for ``{glue:text}`name:.3f```;
* :func:`figure`: glue a matplotlib figure for a numbered ``{glue:figure}``;
* :func:`table`, :func:`modes_table`, :func:`data_table`,
  :func:`derivatives_table`, :func:`matrix`: Markdown and LaTeX tables;
* :func:`equations`, :func:`textbook`: SymPy equations in the order a
  textbook prints them;
* :func:`erratum`: one entry of :mod:`_ext.errata` with its printed and
  derived equations;
* :func:`phasors`, :func:`phasor_plot`: mode shapes as phasors;
* :func:`style`: the figures' look.

IPython and matplotlib are imported on use (they are the book's
dependencies, not the package's).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence

import numpy as np

from flightdyn.aircraft import LATEX, SCHEMA, AircraftData
from flightdyn.modes import ADDED, MODES, Mode
from flightdyn.notation import TEXT, subscript_latex

__all__ = [
    "style",
    "number",
    "numbers",
    "bound",
    "below",
    "rounded",
    "GLUE_DIGITS",
    "figure",
    "table",
    "fmt",
    "modes_table",
    "data_table",
    "derivatives_table",
    "matrix",
    "textbook",
    "equations",
    "erratum",
    "phasors",
    "phasor_plot",
    "ENGLISH_UNITS",
    "PLOT_UNITS",
    "plot_states",
    "response_values",
]

#: Roskam's English unit of each dimensional data key (for the data tables).
ENGLISH_UNITS = {
    "S": "ft**2",
    "cbar": "ft",
    "b": "ft",
    "m": "lb",
    "Ixx": "slug*ft**2",
    "Iyy": "slug*ft**2",
    "Izz": "slug*ft**2",
    "Ixz": "slug*ft**2",
    "h": "ft",
    "V": "ft/s",
    "qbar": "lbf/ft**2",
}
_SI_TEXT = {"m**2": "m²", "m": "m", "kg": "kg", "kg*m**2": "kg m²", "m/s": "m/s", "Pa": "N/m²"}
_ANGLES = {"alpha", "gamma", "de_min", "de_max", "ih_min", "ih_max", "da_max", "dr_max", "alpha_max"}


def style() -> None:
    """The book's figure style: PNG at a size that fits the text column, readable labels, light grids."""
    import matplotlib as mpl

    mpl.rcParams.update(
        {
            "figure.figsize": (7.0, 4.0),
            "figure.dpi": 100,
            "savefig.dpi": 100,
            "font.size": 10,
            "axes.titlesize": 10.5,
            "axes.labelsize": 10,
            "legend.fontsize": 9,
            "axes.grid": True,
            "grid.alpha": 0.3,
            "axes.spines.top": False,
            "axes.spines.right": False,
            "lines.linewidth": 1.6,
            "figure.constrained_layout.use": True,
        }
    )
    try:  # the inline backend: PNG only (SVG embeds dates and ids, which are not reproducible)
        from matplotlib_inline.backend_inline import set_matplotlib_formats

        set_matplotlib_formats("png")
    except ImportError:  # pragma: no cover - not in a notebook
        pass


#: Significant figures a glued number is stored with: more than any format of the prose prints,
#: few enough that rounding noise of 1e-12 (another CPU, BLAS kernel or patch release) leaves the
#: stored text unchanged unless the value sits on a rounding boundary.
GLUE_DIGITS = 8
#: Decimal places a glued number of 1e-6 or more is stored with at most: the prose prints five at
#: most, and the eighth figure of a small number (0.00033514627) sits at 1e-11, where a difference
#: of nearly equal numbers carries the rounding noise of the arithmetic that made it.
GLUE_DECIMALS = 9


def rounded(value, digits: int = GLUE_DIGITS) -> float:
    """``value`` as a float rounded to ``digits`` significant figures (what :func:`number` stores).

    >>> rounded(1.5231752845442836), rounded(205.13039999999998), rounded(-3)
    (1.5231753, 205.1304, -3.0)
    """
    x = float(value)
    if not math.isfinite(x):
        raise ValueError(f"a glued number must be finite, not {value!r}")
    return float(f"{x:.{digits}g}")


#: The prefix of a glued output's mime types (myst-nb's ``GLUE_PREFIX``): hidden in the notebook,
#: pasted by the ``{glue}`` roles and directives.
GLUE_PREFIX = "application/papermill.record/"


def glue(name: str, value, display: bool = False) -> None:
    """Store ``value`` under ``name`` for myst-nb's ``{glue}`` roles and directives.

    The output myst-nb's own ``glue`` writes (its mime bundle under
    :data:`GLUE_PREFIX`, ``scrapbook`` metadata), without importing myst-nb, whose
    import (nbformat, jsonschema) costs a kernel two seconds.
    """
    from IPython.core.formatters import format_display_data
    from IPython.display import display as show

    bundle, metadata = format_display_data(value)
    prefix = "" if display else GLUE_PREFIX
    metadata["scrapbook"] = {"name": name, "mime_prefix": prefix}
    show({prefix + k: v for k, v in bundle.items()}, raw=True, metadata=metadata)


def number(name: str, value, digits: int = GLUE_DIGITS, decimals: int | None = None) -> None:
    """Glue one number for the prose: ``{glue:text}`name:.3f```.

    The value is stored as a float rounded to ``digits`` significant figures
    (:data:`GLUE_DIGITS`) and, from 1e-6 up, to :data:`GLUE_DECIMALS` decimal
    places, so that its text in the notebook is a number, the format is chosen
    where it is used, and the stored output does not depend on the last digits
    of the machine's arithmetic.  A value that carries the
    noise of an integration or a fit (relative 1e-9 or more) is glued with
    fewer digits (``digits=4``), still more than the prose prints.  A residual
    that is rounding noise (a difference of 1e-15) is not a number to glue:
    use :func:`bound`.  A difference that may be zero (a change of 0 %
    computed as 1e-10 %) is rounded to ``decimals`` places instead.
    """
    x = rounded(value, digits)
    if abs(x) >= 1e-6:  # smaller numbers print as 8.5e-06: their significant figures are what counts
        x = round(x, GLUE_DECIMALS) + 0.0
    if decimals is not None:
        x = round(x, decimals) + 0.0  # + 0.0: no "-0.0"
    if x != 0.0 and abs(x) < NOISE:
        raise ValueError(
            f"glue {name!r}: {x!r} is rounding noise, not a number another machine reproduces: "
            "glue the exact value (0), a rounded one (decimals=...), or a bound (book.bound)"
        )
    glue(name, x, display=False)


#: Below this magnitude a glued number is taken for rounding noise and refused by :func:`number`:
#: the smallest physical quantity the book prints is many orders of magnitude larger.
NOISE = 1e-12


def numbers(digits: int = GLUE_DIGITS, **values) -> None:
    """Glue several numbers: ``numbers(sp_wn=1.24, ...)`` glues ``sp-wn`` (underscores become dashes)."""
    for key, value in values.items():
        number(key.replace("_", "-"), value, digits)


def bound(name: str, value, limit: float) -> None:
    """Glue ``limit`` as the bound that ``value`` (a residual, an error) is checked to stay below.

    Rounding noise differs from machine to machine in every digit, so the prose
    states the bound (``agree to better than {glue:text}`name:.0e```), and the
    notebook fails here if the residual ever exceeds it.
    """
    x = float(value)
    if not (math.isfinite(x) and abs(x) < limit):
        raise AssertionError(f"{name}: {value!r} is not below the stated bound {limit:g}")
    glue(name, rounded(limit), display=False)  # a stated bound, however small, is not noise


def below(value, limit: float) -> str:
    """Table text for a residual checked to stay below ``limit``: ``"< 1e-10"``.

    >>> below(4.3e-12, 1e-10)
    '< 1e-10'
    """
    x = float(value)
    if not (math.isfinite(x) and abs(x) < limit):
        raise AssertionError(f"{value!r} is not below the stated bound {limit:g}")
    return f"< {limit:.0e}"


def figure(name: str, fig) -> None:
    """Glue a matplotlib figure for a ``{glue:figure}`` directive (numbered and captioned there) and close it."""
    import matplotlib.pyplot as plt

    glue(name, fig, display=False)
    plt.close(fig)


def fmt(x, digits: int = 4, thousands: bool = False) -> str:
    """A number in a table: ``digits`` significant figures; large ones with thousands separators."""
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "–"
    if isinstance(x, complex):
        sign = "+" if x.imag >= 0 else "−"
        return f"{fmt(x.real, digits)} {sign} {fmt(abs(x.imag), digits)} i"
    if math.isinf(x):
        return "∞" if x > 0 else "−∞"
    if thousands or abs(x) >= 1e5:
        return f"{x:,.0f}"
    return f"{x:.{digits}g}"


def table(header: Sequence[str], rows: Iterable[Sequence], align: str | None = None):
    """A Markdown table from a header and rows of strings (or numbers, formatted by :func:`fmt`).

    ``align`` is one character per column, ``"l"``, ``"r"`` or ``"c"``.
    """
    from IPython.display import Markdown

    rows = [[c if isinstance(c, str) else fmt(c) for c in row] for row in rows]
    marks = {"l": ":---", "r": "---:", "c": ":---:"}
    rule = [marks[a] for a in align] if align else ["---"] * len(header)
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join(rule) + "|"]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return Markdown("\n".join(lines))


_FIGURE_HEADS = {
    "eigenvalue": "eigenvalue, 1/s",
    "wn": "ωn, rad/s",
    "zeta": "ζ",
    "period": "period, s",
    "t_half": "t½, s",
    "t_double": "t₂, s",
    "tau": "τ, s",
}


def modes_table(
    found: Mapping[str, Mapping[str, Mode | None]] | Mapping[str, Mode | None],
    figures: Sequence[str] = ("eigenvalue", "wn", "zeta", "period", "t_half", "tau"),
    digits: int = 4,
):
    """The modes and their figures as a Markdown table, one row per mode (both roots of a split pair).

    ``found`` is :func:`flightdyn.modes.modes`'s ``{"longitudinal": ..., "lateral": ...}``, one group of
    it, or any mapping of names to modes (a closed loop's).
    """
    flat: dict[str, Mode | None] = {}
    if all(isinstance(v, Mapping) for v in found.values()):
        for group in found.values():
            flat.update(group)
    else:
        flat.update(found)
    rows = []
    for name, m in flat.items():
        title = MODES[name].title if name in MODES else ADDED.get(name, name)
        if m is None:
            continue
        cells = [title]
        for f in figures:
            if f == "eigenvalue":
                if m.kind == "real-pair":
                    cells.append(", ".join(fmt(z.real, digits) for z in m.eigenvalues))
                elif m.kind == "oscillatory":
                    cells.append(f"{fmt(m.eigenvalue.real, digits)} ± {fmt(abs(m.eigenvalue.imag), digits)} i")
                else:
                    cells.append(fmt(m.eigenvalue.real, digits))
            else:
                cells.append(fmt(getattr(m, f), digits))
        rows.append(cells)
    return table(["mode"] + [_FIGURE_HEADS[f] for f in figures], rows, "l" + "r" * len(figures))


def _english(key: str, value: float) -> str:
    from flightdyn.aircraft import unit_registry

    if key in _ANGLES:
        return f"{math.degrees(value):.4g}°"
    if key not in ENGLISH_UNITS:
        return "(same)"
    unit = next(u for s, keys in SCHEMA.items() for k, (u, _) in keys.items() if k == key)
    q = unit_registry().Quantity(value, unit).to(ENGLISH_UNITS[key])
    text = ENGLISH_UNITS[key].replace("**2", "²").replace("*", " ")
    return f"{fmt(q.magnitude, 6)} {text}"


def data_table(
    ac: AircraftData,
    sections: Sequence[str],
    compare: AircraftData | None = None,
    compare_label: str = "thesis",
    sources: bool = True,
    flag: float = 2e-4,
):
    """The data of some sections: symbol, SI value, English value, (a second data set,) source.

    A value that differs from ``compare`` by more than ``flag`` (relative) is marked **≠**.
    """
    header = ["", "SI", "English"] + ([compare_label] if compare is not None else []) + (["source"] if sources else [])
    rows = []
    for section in sections:
        for key, (unit, _) in SCHEMA[section].items():
            value = ac[key]
            if math.isinf(value):
                continue
            row = [
                f"${LATEX[key]}$",
                f"{fmt(value, 6)} {_SI_TEXT.get(unit, 'rad' if key in _ANGLES else '')}".strip(),
                _english(key, value),
            ]
            if compare is not None:
                other = compare[key]
                if key in getattr(compare, "defaults", frozenset()):
                    row.append("–")
                else:
                    same = math.isclose(value, other, rel_tol=flag, abs_tol=1e-9)
                    row.append(f"{other:,.10g}" + ("" if same else " **≠**"))
            if sources:
                row.append(getattr(ac, "provenance", {}).get(key, ""))
            rows.append(row)
    return table(header, rows)


def derivatives_table(ac: AircraftData, keys: Sequence[str] | None = None, digits: int = 4):
    """Dimensional derivatives: symbol, value, SI unit."""
    from flightdyn.derivatives import LATEX as DLATEX
    from flightdyn.derivatives import UNITS, dimensional_derivatives

    d = dimensional_derivatives(ac)
    keys = list(keys) if keys is not None else list(d)
    return table(
        ["derivative", "value", "unit"], [[f"${DLATEX[k]}$", fmt(d[k], digits), UNITS[k]] for k in keys], "lrl"
    )


def matrix(
    M, rows: Sequence[str] | None = None, cols: Sequence[str] | None = None, digits: int = 4, name: str | None = None
):
    """A matrix as LaTeX (``IPython.display.Math``), with its row and column labels (state names).

    Labels are state or input names (``alpha``, ``de``), printed as their symbols.
    """
    from IPython.display import Math

    M = np.asarray(M, dtype=float)

    def cell(x):
        if x == 0:
            return "0"
        text = f"{x:.{digits}g}"
        if "e" in text:
            mant, exp = text.split("e")
            return rf"{mant}\times10^{{{int(exp)}}}"
        return text

    if rows is None and cols is None:
        out = r"\begin{bmatrix}" + r" \\ ".join(" & ".join(cell(x) for x in row) for row in M) + r"\end{bmatrix}"
    else:
        rows = list(rows) if rows is not None else [""] * M.shape[0]
        cols = list(cols) if cols is not None else [""] * M.shape[1]
        head = " & " + " & ".join(subscript_latex(c) for c in cols)
        body = r" \\ ".join(subscript_latex(r) + " & " + " & ".join(cell(x) for x in row) for r, row in zip(rows, M))
        out = r"\left[\begin{array}{c|" + "r" * M.shape[1] + "}" + head + r" \\ \hline " + body + r"\end{array}\right]"
    if name:
        out = f"{name} = " + out
    return Math(out)


def _is_rate(term) -> bool:
    return any(r"\dot" in s.name for s in term.free_symbols)


_PARAMETER_NAMES = {
    "m",
    "g",
    "I_{xx}",
    "I_{yy}",
    "I_{zz}",
    "I_{xz}",
    "A_1",
    "B_1",
    "A_{1}",
    "B_{1}",
    "U_s",
    "U_{s}",
    "(V_{TAS})_s",
    "V_{TAS}",
    "theta_s",
    "phi_s",
}
# The order in which a textbook writes the motion variables: rates, then states, then controls.
_ORDER = [
    r"\dot{U}",
    r"\dot{V}",
    r"\dot{W}",
    r"\dot{P}",
    r"\dot{Q}",
    r"\dot{R}",
    r"\dot{u}",
    r"\dot{v}",
    r"\dot{w}",
    r"\dot{\alpha}",
    r"\dot{\beta}",
    r"\dot{p}",
    r"\dot{q}",
    r"\dot{r}",
    r"\dot{\phi}",
    r"\dot{\theta}",
    r"\dot{\psi}",
    "U",
    "V",
    "W",
    "P",
    "Q",
    "R",
    "u",
    "v",
    "w",
    "alpha",
    "beta",
    "p",
    "q",
    "r",
    "phi",
    "theta",
    "psi",
    "delta_e",
    "i_h",
    "delta_a",
    "delta_r",
]


def _is_parameter(symbol) -> bool:
    name = symbol.name
    return name in _PARAMETER_NAMES or (len(name) > 2 and name[0] in "XYZLMN" and name[1:3] == "_{")


def _order_key(term):
    """Rates first, then the other terms; positive before negative in each; then the variables' order."""
    import sympy as sp

    names = {s.name for s in term.free_symbols}
    first = min((i for i, n in enumerate(_ORDER) if n in names), default=len(_ORDER))
    return (not _is_rate(term), term.could_extract_minus_sign(), first, sp.default_sort_key(term))


def _is_coefficient(f) -> bool:
    """Numbers, parameters and expressions of parameters only (``I_zz - I_yy``, ``cos(theta_s)``)."""
    if f.is_number:
        return True
    return bool(f.free_symbols) and all(_is_parameter(s) for s in f.free_symbols)


def _split(term):
    """A product as (coefficient: numbers and parameters, the rest)."""
    import sympy as sp

    coeff, rest = [], []
    for f in sp.Mul.make_args(term):
        (coeff if _is_coefficient(f) else rest).append(f)
    return sp.Mul(*coeff), sp.Mul(*rest)


def textbook(expr):
    """A SymPy expression arranged as a textbook prints it: common factors out, the terms of each
    motion variable collected with their coefficient first, rates first.

    ``Q W m - R V m + U_dot m`` becomes ``m (U_dot + Q W - R V)`` and ``Q R I_zz - Q R I_yy + ...``
    becomes ``... + (I_zz - I_yy) Q R``; the result is an unevaluated expression, to print with
    ``sympy.latex(..., order="none")``.
    """
    import sympy as sp

    def arrange(e):
        if isinstance(e, sp.Add):
            groups: dict = {}
            for t in e.args:
                coeff, rest = _split(t)
                groups.setdefault(rest, []).append(coeff)
            terms = []
            for rest, coeffs in groups.items():
                c = sp.Add(*coeffs)
                if rest == 1:
                    terms.append(c)
                elif c == 1:
                    terms.append(arrange(rest))
                elif c == -1:
                    terms.append(sp.Mul(-1, *sp.Mul.make_args(arrange(rest)), evaluate=False))
                elif isinstance(c, sp.Add):
                    lead = c.args[0] if c.could_extract_minus_sign() else None
                    if lead is not None and all(a.could_extract_minus_sign() for a in c.args):
                        terms.append(
                            sp.Mul(
                                -1,
                                sp.Add(*[-a for a in c.args], evaluate=False),
                                *sp.Mul.make_args(arrange(rest)),
                                evaluate=False,
                            )
                        )
                    else:
                        ordered = sorted(
                            c.args, key=lambda a: (a.could_extract_minus_sign(), len(str(a)), sp.default_sort_key(a))
                        )
                        terms.append(
                            sp.Mul(sp.Add(*ordered, evaluate=False), *sp.Mul.make_args(arrange(rest)), evaluate=False)
                        )
                else:
                    terms.append(sp.Mul(*sp.Mul.make_args(c), *sp.Mul.make_args(arrange(rest)), evaluate=False))
            terms.sort(key=_order_key)
            return sp.Add(*terms, evaluate=False)
        if isinstance(e, sp.Mul):
            coeff, rest = _split(e)
            inner = [arrange(f) for f in sp.Mul.make_args(rest)]
            return (
                sp.Mul(*(sp.Mul.make_args(coeff) + tuple(inner)), evaluate=False)
                if coeff != 1
                else (sp.Mul(*inner, evaluate=False) if len(inner) > 1 else inner[0])
            )
        return e

    return arrange(sp.factor_terms(expr))


def equations(eqs: Iterable, labels: Iterable[str] | None = None, arrange: bool = True):
    """Equations aligned at their equals signs (``IPython.display.Math``), in textbook order."""
    import sympy as sp
    from IPython.display import Math

    eqs = list(eqs)
    labels = list(labels) if labels is not None else [None] * len(eqs)
    rows = []
    for e, lab in zip(eqs, labels):
        lhs, rhs = (textbook(e.lhs), textbook(e.rhs)) if arrange else (e.lhs, e.rhs)
        row = sp.latex(lhs, order="none") + " &= " + sp.latex(rhs, order="none")
        if lab:
            row += r" && \text{" + lab + "}"
        rows.append(row)
    return Math(r"\begin{aligned}" + r" \\ ".join(rows) + r"\end{aligned}")


def erratum(eid: str):
    """One erratum for the errata page: its title, evidence, correction and effect, and for an Appendix C
    entry each printed equation beside the derived one and their difference.

    Returns a list of display objects.
    """
    import sympy as sp
    from IPython.display import Markdown

    from .errata import KINDS
    from .errata import erratum as find

    e = find(eid)
    out = [
        Markdown(
            f"**{e.where}** ({KINDS[e.kind].split(':')[0].lower().rstrip('s')}). {e.cause}\n\n"
            f"*Correction:* {e.correction} *Effect:* {e.effect}"
        )
    ]
    if e.keys:
        from . import appendix_c as apc

        printed = apc.printed_equations()
        comparisons = apc.comparisons()
        for key in e.keys:
            c = comparisons[key]
            out.append(
                Markdown(
                    f"`{key}`, {printed[key].description}"
                    + ("" if c.printed_consistent else ": **units inconsistent**")
                )
            )
            eqs, labs = [c.printed, c.derived], ["printed", "derived"]
            if c.difference != 0:
                eqs.append(sp.Eq(sp.Symbol(r"\text{printed} - \text{derived}"), c.difference, evaluate=False))
                labs.append("")
            out.append(equations(eqs, labs))
    return out


def phasors(
    mode: Mode, states: Sequence[str] | None = None, scale: Mapping[str, float] | None = None
) -> dict[str, tuple[float, float]]:
    """Amplitude and phase (deg, relative to the reference state) of each state in a mode's shape.

    ``scale`` divides states to make them comparable (``{"u": U1}`` for ``u/U1``).
    """
    scale = dict(scale or {})
    out = {}
    for s in states or list(mode.shape):
        z = complex(mode.shape[s]) / scale.get(s, 1.0)
        amp = abs(z)
        if amp == 0 or abs(z.imag) <= 1e-12 * amp:
            phase = 0.0 if z.real >= 0 else 180.0
        else:
            phase = math.degrees(math.atan2(z.imag, z.real))
        out[s] = (amp, phase)
    return out


def phasor_plot(
    ax,
    mode: Mode,
    states: Sequence[str] | None = None,
    scale: Mapping[str, float] | None = None,
    labels: Mapping[str, str] | None = None,
    small: float = 0.06,
) -> None:
    """Draw a mode shape as phasors on a polar axes: length = amplitude per unit of the reference state,
    angle = phase lead.  An arrow shorter than ``small`` of the longest is drawn magnified by a power of ten
    (dashed, the factor in the legend), so that it can be seen.
    """
    pv = phasors(mode, states, scale)
    longest = max(a for a, _ in pv.values())
    labels = dict(labels or {})
    for i, (s, (amp, phase)) in enumerate(pv.items()):
        colour = f"C{i}" if s != mode.reference else "k"
        label = labels.get(s, TEXT.get(s, s))
        factor = 1.0
        if 0 < amp < small * longest:
            factor = 10 ** math.floor(math.log10(0.6 * longest / amp))
            label += f" (×{factor:g})"
        ax.annotate(
            "",
            xy=(math.radians(phase), amp * factor),
            xytext=(0, 0),
            arrowprops=dict(
                arrowstyle="-|>", color=colour, lw=1.8, ls="--" if factor > 1 else "-", shrinkA=0, shrinkB=0
            ),
        )
        ax.plot([], [], color=colour, lw=1.8, ls="--" if factor > 1 else "-", label=label)
    from matplotlib.ticker import MaxNLocator

    ax.set_rmax(1.12 * longest)
    ax.yaxis.set_major_locator(MaxNLocator(3))
    ax.set_rlabel_position(250)
    ax.tick_params(axis="y", labelsize=8)
    ax.grid(alpha=0.35)


#: Display name (:data:`flightdyn.notation.TEXT`), unit and factor from SI of each state and input
#: in the book's plots: the speed in m/s, the angles in degrees, the rates in degrees per second.
PLOT_UNITS = {
    k: (TEXT[k], "m/s", 1.0) if k == "u" else (TEXT[k], "deg/s" if k in ("p", "q", "r") else "deg", 180 / math.pi)
    for k in ("u", "alpha", "q", "theta", "beta", "p", "r", "phi", "psi", "de", "ih", "da", "dr")
}


def plot_states(ax, t, values: Mapping[str, np.ndarray], states: Sequence[str], title: str | None = None, **kw) -> None:
    """Plot states over time on one axes, in the book's units; the y label lists them with their unit.

    States of different units belong on different axes: call once per axes. ``values`` maps state names
    to SI arrays (a python-control response's ``outputs`` by label, or :meth:`flightdyn.modes.Mode.response`).
    """
    units = {PLOT_UNITS[s][1] for s in states}
    if len(units) > 1:
        raise ValueError(f"plot_states: {states} have different units {sorted(units)}; use one axes per unit")
    for s in states:
        name, unit, factor = PLOT_UNITS[s]
        ax.plot(t, factor * np.asarray(values[s]), label=name, **kw)
    ax.set_ylabel(", ".join(PLOT_UNITS[s][0] for s in states) + f", {units.pop()}")
    if title:
        ax.set_title(title)
    if len(states) > 1:
        ax.legend(loc="best", fontsize=8.5)


def response_values(response) -> dict[str, np.ndarray]:
    """A python-control time response's outputs (and inputs) by their labels."""
    out = {label: response.outputs[i] for i, label in enumerate(response.output_labels)}
    if response.inputs is not None and np.ndim(response.inputs) == 2:
        out.update({label: response.inputs[i] for i, label in enumerate(response.input_labels)})
    return out


# --------------------------------------------------------------------------
# The book's design gains
# --------------------------------------------------------------------------
#: The data set the book designs its loops on (and quotes their gains for everywhere).
DESIGN_AIRCRAFT = "b747-200-cruise"
_DESIGNS = {}


def gain(loop: str) -> float:
    """The gain the book designs ``loop`` with on :data:`DESIGN_AIRCRAFT` (found once).

    ``loop`` is ``"yaw_damper"``, ``"pitch_damper"``, ``"autothrottle"`` or
    ``"attitude_hold"``: :func:`flightdyn.augmentation.design_yaw_damper`
    and the others, each on the cruise 747.
    """
    if loop not in _DESIGNS:
        from flightdyn import augmentation as au
        from flightdyn.aircraft import load

        design = {
            "yaw_damper": au.design_yaw_damper,
            "pitch_damper": au.design_pitch_damper,
            "autothrottle": au.design_autothrottle,
            "attitude_hold": au.design_attitude_hold,
        }
        if loop not in design:
            raise ValueError(f"gain: no design for '{loop}': expected one of {', '.join(design)}")
        _DESIGNS[loop] = design[loop](load(DESIGN_AIRCRAFT)).gain
    return _DESIGNS[loop]
