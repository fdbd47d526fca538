"""Flying-qualities levels of MIL-F-8785C: airplane Classes I to IV, flight-phase Categories A, B and C.

Classes (section 1.3.1): **I** small, light; **II** medium weight (``II-L`` land-based, ``II-C``
carrier-based); **III** large, heavy; **IV** high manoeuvrability.  Categories: **A** non-terminal,
rapid manoeuvring or precise tracking; **B** non-terminal, gradual manoeuvres (climb, cruise,
descent); **C** terminal (take-off, approach, landing).  Level 1 is clearly adequate, Level 2
adequate with more workload, Level 3 safely controllable.

The ``level_*`` functions return the best level whose limits a figure meets, ``4``
(:data:`FAILS`) if it fails Level 3, or :data:`UNRATED` for a mode the clause does not cover.
:func:`requirements` gives the limits of a class and category; :func:`assess` rates an airplane,
:func:`assess_modes` any named modes (a closed loop's included), ``levels`` one level per mode.
Not coded: the Category C short-period frequency floor (Figure 3) for Classes I, II-C and IV (rated
by the CAP alone), Class IV's roll performance, and Table VI's Class IV row for air-to-air combat
and ground attack.

The limits are read at import from ``LIMITS_FILE`` (``flightdyn/data/standards/mil-f-8785c.toml``),
each with its clause and sources (:attr:`Requirement.verified` is False where fewer than two
transcriptions agree); a missing or malformed value raises :class:`ValueError` naming the file and field.
"""

from __future__ import annotations

import functools
import itertools
import math
from dataclasses import dataclass, field
from importlib import resources

from .aircraft import AircraftData
from .modes import Mode, modes

__all__ = [
    "Requirement", "Assessment", "CATEGORIES", "CLASSES", "aircraft_class", "requirements", "roll_performance_limits",
    "REQUIREMENTS", "REQUIREMENTS_BY_CATEGORY", "ROLL_PERFORMANCE", "n_alpha", "cap", "CAP_UNIT",
    "level_short_period_damping", "level_short_period_frequency", "level_phugoid", "level_dutch_roll", "level_roll",
    "level_spiral", "level_roll_spiral", "level_roll_performance", "dutch_roll_phi_beta", "dutch_roll_zeta_wn_minimum",
    "PHI_BETA_THRESHOLD", "assess", "assess_modes", "LEVEL_MODES", "SHAPES_READ", "levels", "FAILS", "UNRATED",
]  # fmt: skip

#: The value returned when even the Level 3 limits are not met.
FAILS = 4
#: The value returned when no level can be given (a clause that does not cover the mode).
UNRATED = "unrated"
#: The unit of the control anticipation parameter.
CAP_UNIT = "(rad/s)^2 per (g/rad)"
#: The flight-phase categories.
CATEGORIES = ("A", "B", "C")
#: The airplane classes (section 1.3.1); ``"II"`` is read as ``"II-L"``, land-based.
CLASSES = ("I", "II-L", "II-C", "III", "IV")


def aircraft_class(text: str | None, default: str = "III") -> str:
    """The class named by ``text`` (``"I"``, ``"II"``, ``"II-L"``, ``"II-C"``, ``"III"``, ``"IV"``, any case).

    ``None`` or ``""`` gives ``default``; anything else is a :class:`ValueError`.

    >>> aircraft_class("ii"), aircraft_class(None)
    ('II-L', 'III')
    """
    if text in CLASSES:
        return text
    if text is None or text == "":
        return default
    name = str(text).strip().upper()
    name = "II-L" if name == "II" else name
    if name not in CLASSES:
        raise ValueError(f"airplane class must be one of I, II (II-L, II-C), III, IV, not {text!r}")
    return name


@dataclass(frozen=True)
class Requirement:
    """The limits of one clause for one class in one category.

    Attributes
    ----------
    key : str
        Short name, e.g. ``"short-period-damping"``.
    clause : str
        Paragraph, table or figure of MIL-F-8785C.
    quantity : str
        What is limited, in words, with its unit.
    levels : dict
        Level (1, 2, 3) -> ``(low, high)``; ``None`` for no bound on that side.  A missing level
        is stated on another quantity (the phugoid's Level 3); an empty dict permits no level.
    verified : bool
        False where fewer than two transcriptions agree on the limits.
    sources : str
        The transcriptions the limits were taken from, and any disagreement.
    category, aircraft_class : str
    """

    key: str
    clause: str
    quantity: str
    levels: dict
    verified: bool = True
    sources: str = ""
    category: str = "B"
    aircraft_class: str = "III"

    def limits_text(self, level: int) -> str:
        """The limits of one level in words: ``"0.3 to 2"``, ``">= 0.08"``, ``"<= 1.4"``."""
        lo, hi = self.levels[level]
        if lo is not None and hi is not None:
            return f"{lo:g} to {hi:g}"
        return f">= {lo:g}" if lo is not None else f"<= {hi:g}" if hi is not None else "no limit"

    @functools.cached_property
    def texts(self) -> dict:
        """Level -> :meth:`limits_text`, for every level the requirement states."""
        return {lv: self.limits_text(lv) for lv in sorted(self.levels)}


#: The file of the limits, inside the package: each limit with its clause, table or figure and its sources.
LIMITS_FILE = "data/standards/mil-f-8785c.toml"
#: The requirements of :func:`requirements`, by key, in their order (``"dutch-roll"`` holds three).
_LAYOUT = (
    *("short-period-damping", "short-period-frequency", "phugoid-zeta", "phugoid-t2"),
    ("dutch-roll", {"zeta": "dutch-roll-zeta", "zeta_wn": "dutch-roll-zeta-wn", "wn": "dutch-roll-wn"}),
    *("roll", "spiral", "roll-spiral"),
)
#: Requirements that apply to some categories and classes only.
_OPTIONAL = ("short-period-wn",)
#: The keys of every requirement in the file.
_REQUIREMENT_KEYS = (*(k for e in _LAYOUT for k in ((e,) if isinstance(e, str) else e[1].values())), *_OPTIONAL)
_SPEED_RANGES = ("L", "M", "H")
_TEXT_FIELDS = {"clause": str, "quantity": str, "sources": str, "verified": bool}
_REQUIRED = object()


class _Bad(ValueError):
    """A value of ``LIMITS_FILE`` missing or malformed: the message names the file and the field."""

    def __init__(self, path: tuple, what: str):
        field = f"[{path[0]}]" + "".join(f"[{k}]" if isinstance(k, int) else f".{k}" for k in path[1:])
        super().__init__(f"flightdyn/{LIMITS_FILE}: {field}: {what}")


def _at(raw: dict, *path, kind: type = dict, default=_REQUIRED):
    """``raw[path[0]][path[1]]...``, checked to be a ``kind`` (``float``: a finite number, ``int``: a whole one)."""
    node = raw
    for i, key in enumerate(path):
        if isinstance(key, int) and isinstance(node, list) and key < len(node):
            node = node[key]
        elif isinstance(node, dict) and key in node:
            node = node[key]
        elif default is not _REQUIRED and i == len(path) - 1:
            return default
        else:
            raise _Bad(path[: i + 1], "missing")
    if kind in (float, int):
        if isinstance(node, bool) or not isinstance(node, (int, float)) or not math.isfinite(node):
            raise _Bad(path, f"expected a finite number, got {node!r}")
        if kind is int and node != int(node):
            raise _Bad(path, f"expected a whole number, got {node!r}")
        return kind(node)
    if not isinstance(node, kind):
        raise _Bad(path, f"expected a {kind.__name__}, got {node!r}")
    return node


def _bounds(raw: dict, *path) -> tuple:
    spec = _at(raw, *path)
    if set(spec) - {"min", "max"}:
        raise _Bad(path, f"expected 'min' and/or 'max', got {', '.join(map(repr, spec))}")
    lo, hi = (_at(raw, *path, k, kind=float, default=None) for k in ("min", "max"))
    if lo is not None and hi is not None and lo > hi:
        raise _Bad(path, f"min {lo:g} > max {hi:g}")
    return lo, hi


def _sources(text: str, path: tuple, names: dict) -> str:
    """``text`` with the names of ``LIMITS_FILE``'s ``[transcriptions]`` (``{AVL}``...) spelt out."""
    try:
        return text.format(**names)
    except (KeyError, IndexError, ValueError) as exc:
        raise _Bad(path, f"{exc} is not one of [transcriptions]") from None


def _row(raw: dict, key: str, i: int, names: dict) -> dict:
    """Row ``i`` of requirement ``key``, checked, over its requirement's fields (``sources`` expanded)."""
    path = (key, "rows", i)
    row = {k: _at(raw, key, k, kind=kind) for k, kind in _TEXT_FIELDS.items() if k in raw[key]}
    row.update({k: _at(raw, *path, k, kind=kind) for k, kind in _TEXT_FIELDS.items() if k in _at(raw, *path)})
    for k in ("clause", "quantity", "sources"):
        if k not in row:
            raise _Bad(path, f"missing {k!r} (in the row or in [{key}])")
    row["sources"] = _sources(row["sources"], (*path, "sources"), names)
    for k, allowed in (("categories", CATEGORIES), ("classes", CLASSES)):
        row[k] = tuple(_at(raw, *path, k, kind=list, default=list(allowed)))
        if set(row[k]) - set(allowed):
            raise _Bad((*path, k), f"expected some of {', '.join(allowed)}, got {', '.join(map(str, row[k]))}")
    levels = _at(raw, *path, "levels")
    if set(levels) - {"1", "2", "3"}:
        raise _Bad((*path, "levels"), f"expected levels 1, 2, 3, got {', '.join(levels)}")
    row["levels"] = {int(lv): _bounds(raw, *path, "levels", lv) for lv in sorted(levels)}
    return row


def _parse(text: str) -> dict:
    """The limits in ``LIMITS_FILE``'s text, every field the rules use checked."""
    import tomllib

    try:
        raw = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise _Bad(("TOML",), str(exc)) from None
    names = _at(raw, "transcriptions")
    requirements = {}
    for key in _REQUIREMENT_KEYS:
        rows = [_row(raw, key, i, names) for i in range(len(_at(raw, key, "rows", kind=list)))]
        for cat, klass in itertools.product(CATEGORIES if key not in _OPTIONAL else (), CLASSES):
            if _match(rows, cat, klass) is None:
                raise _Bad((key, "rows"), f"no row for Category {cat}, Class {klass}")
        requirements[key] = rows
    pb, ixf, ixa = "dutch-roll-phi-beta", "roll-performance-ixf", "roll-performance-ixa"

    def ixa_times(*path) -> tuple:
        if len(_at(raw, *path, "times", kind=list)) != 3:
            raise _Bad((*path, "times"), "expected the times of Levels 1, 2 and 3")
        return (_at(raw, *path, "bank", kind=int), *(_at(raw, *path, "times", j, kind=float) for j in range(3)))

    ixa_table = {klass: {cat: ixa_times(ixa, klass, cat) for cat in CATEGORIES} for klass in ("I", "II-L", "II-C")}
    return {
        "requirements": requirements,
        "phi-beta": {
            "clause": _at(raw, pb, "clause", kind=str),
            "threshold": _at(raw, pb, "threshold", kind=float),
            "slope": {lv: _at(raw, pb, "slope", str(lv), kind=float) for lv in (1, 2, 3)},
        },
        "ixf": {
            "clause": _at(raw, ixf, "clause", kind=str),
            "sources": _sources(_at(raw, ixf, "sources", kind=str), (ixf, "sources"), names),
            "bank": _at(raw, ixf, "bank", kind=int),
            "times": {
                cat: {lv: {r: _at(raw, ixf, cat, str(lv), r, kind=float) for r in _SPEED_RANGES} for lv in (1, 2, 3)}
                for cat in CATEGORIES
            },
        },
        "ixa": {
            "clause": _at(raw, ixa, "clause", kind=str),
            "sources": _sources(_at(raw, ixa, "sources", kind=str), (ixa, "sources"), names),
            "times": ixa_table,
        },
    }


def _match(rows: list, cat: str, klass: str) -> dict | None:
    """The first row that covers a category and class, or None."""
    return next((r for r in rows if cat in r["categories"] and klass in r["classes"]), None)


@functools.cache
def _table() -> dict:
    """``LIMITS_FILE``, read and checked once."""
    return _parse((resources.files("flightdyn") / LIMITS_FILE).read_text(encoding="utf-8"))


def _requirement(key: str, cat: str, klass: str) -> Requirement | None:
    row = _match(_table()["requirements"][key], cat, klass)
    if row is None:
        return None
    return Requirement(
        key, row["clause"], row["quantity"], dict(row["levels"]), row.get("verified", True), row["sources"], cat, klass
    )


def _category(cat: str, klass: str = "III") -> dict:
    """The requirements of one flight-phase category for one airplane class, from ``LIMITS_FILE``."""
    req = {}
    for entry in _LAYOUT:
        if isinstance(entry, str):
            req[entry] = _requirement(entry, cat, klass)
        else:
            req[entry[0]] = {name: _requirement(key, cat, klass) for name, key in entry[1].items()}
    return req | {key: r for key in _OPTIONAL if (r := _requirement(key, cat, klass)) is not None}


#: The requirements of each class and flight-phase category: ``REQUIREMENTS_BY_CLASS["I"]["C"]``.
REQUIREMENTS_BY_CLASS: dict[str, dict[str, dict]] = {k: {c: _category(c, k) for c in CATEGORIES} for k in CLASSES}
#: The Class III requirements of each flight-phase category.
REQUIREMENTS_BY_CATEGORY: dict[str, dict] = REQUIREMENTS_BY_CLASS["III"]
#: The Class III requirements of Category B.
REQUIREMENTS = REQUIREMENTS_BY_CATEGORY["B"]
#: Clause 3.3.1.1: above this value of ``wn_d^2 |phi/beta|_d``, (rad/s)^2, the minimum
#: ``zeta_d wn_d`` is raised (:func:`dutch_roll_zeta_wn_minimum`).
PHI_BETA_THRESHOLD = _table()["phi-beta"]["threshold"]
#: Clause 3.3.4.2, Table IXf: Class III, time to achieve a 30° bank angle change, s, by category,
#: level and speed range ("L" below 1.8 V_min, "M", "H" above 0.7 V_max).
ROLL_PERFORMANCE = {cat: {lv: dict(t) for lv, t in by_lv.items()} for cat, by_lv in _table()["ixf"]["times"].items()}
#: Clause 3.3.4.2, Table IXa: Classes I and II, by class and category: ``(bank angle change, deg,
#: time of Levels 1, 2, 3, s)``.
ROLL_PERFORMANCE_IXA = {k: dict(v) for k, v in _table()["ixa"]["times"].items()}


def roll_performance_limits(category: str = "B", klass: str = "III", speed_range: str = "M"):
    """The roll-performance requirement of clause 3.3.4.2: ``(bank angle change, deg, {level: time, s})``.

    Class III: Table IXf (:data:`ROLL_PERFORMANCE`, by ``speed_range``); Classes I and II: Table IXa
    (``speed_range`` ignored); Class IV: :class:`ValueError`.

    >>> roll_performance_limits("B", "I")
    (60, {1: 1.7, 2: 2.5, 3: 3.4})
    """
    klass = aircraft_class(klass)
    requirements(category, klass)
    if klass == "III":
        return _table()["ixf"]["bank"], {lv: ROLL_PERFORMANCE[category][lv][speed_range] for lv in (1, 2, 3)}
    if klass in ROLL_PERFORMANCE_IXA:
        bank, *times = ROLL_PERFORMANCE_IXA[klass][category]
        return bank, dict(zip((1, 2, 3), times))
    raise ValueError(f"roll performance of Class {klass} (Tables IXb to IXe) is not coded")


def requirements(category: str = "B", klass: str = "III") -> dict:
    """The requirements of a flight-phase category for an airplane class (``REQUIREMENTS_BY_CLASS``)."""
    if category not in CATEGORIES:
        raise ValueError(f"flight-phase category must be one of {', '.join(CATEGORIES)}, not {category!r}")
    return REQUIREMENTS_BY_CLASS[aircraft_class(klass)][category]


def _within(x: float, bounds: tuple) -> bool:
    lo, hi = bounds
    return (lo is None or x >= lo) and (hi is None or x <= hi)


def _level(x: float, req: Requirement) -> int | str:
    """Best level of ``req`` that ``x`` meets; :data:`FAILS` beyond the last (Level 3) limit."""
    given = sorted(req.levels)
    if not given:  # a clause that permits no level (a coupled roll-spiral mode in Category A)
        return FAILS
    return next((lv for lv in given if _within(x, req.levels[lv])), FAILS if given[-1] == 3 else UNRATED)


def _floor_level(wn: float, floor: Requirement) -> int:
    """The level of ``wn`` against the short-period frequency floor (Level 3 has none)."""
    return next((lv for lv in sorted(floor.levels) if _within(wn, floor.levels[lv])), 3)


def n_alpha(ac: AircraftData) -> float:
    """Normal-load factor per angle of attack, ``n/alpha = qbar S CLalpha / (m g)``, g per rad."""
    return ac.qbar * ac.S * ac.CLalpha / (ac.m * ac.g)


def cap(wn_sp: float, nalpha: float) -> float:
    """Control anticipation parameter ``wn_sp**2 / (n/alpha)``, :data:`CAP_UNIT`; NaN unless ``nalpha > 0``."""
    return wn_sp * wn_sp / nalpha if nalpha > 0 else math.nan


def level_short_period_damping(zeta: float, category: str = "B", klass: str = "III") -> int:
    """Level of a short-period damping ratio (clause 3.2.2.1.2, Table IV).

    >>> level_short_period_damping(0.5), level_short_period_damping(0.25)
    (1, 2)
    """
    return _level(zeta, requirements(category, klass)["short-period-damping"])


def level_short_period_frequency(wn_sp: float, nalpha: float, category: str = "B", klass: str = "III") -> int:
    """Level of the short-period frequency (clause 3.2.2.1.1): the worse of its CAP's level and,
    where the category and class have one, the floor on ``wn_sp``, rad/s.  ``nalpha`` in g/rad
    (``n_alpha``).
    """
    req = requirements(category, klass)
    level = _level(cap(wn_sp, nalpha), req["short-period-frequency"])
    if "short-period-wn" in req and level != FAILS:
        level = max(level, _floor_level(wn_sp, req["short-period-wn"]))
    return level


def level_phugoid(zeta: float | None, t_double: float | None = None, category: str = "B", klass: str = "III") -> int:
    """Level of the phugoid (clause 3.2.1.2; the same in every category).

    Parameters
    ----------
    zeta : float or None
        Damping ratio (``None`` if the phugoid is not oscillatory).
    t_double : float or None
        Time to double amplitude, s, for an unstable phugoid.

    Levels 1 and 2 are stated on ``zeta``, Level 3 on ``t_double``; ``zeta`` and ``t_double``
    both ``None`` (two stable real roots) is Level 1.
    """
    req = requirements(category, klass)
    if zeta is not None and (level := _level(zeta, req["phugoid-zeta"])) != UNRATED:
        return level
    if t_double is None:
        return 1 if zeta is None else FAILS
    return _level(t_double, req["phugoid-t2"])


#: The modes whose eigenvector shape the rules read: the Dutch roll's ``|phi/beta|`` (clause 3.3.1.1).
SHAPES_READ = ("dutch-roll",)


def dutch_roll_phi_beta(dr: Mode) -> float:
    """``wn_d^2 |phi/beta|_d``, (rad/s)^2, of a Dutch-roll mode (amplitudes of its eigenvector, rad)."""
    return dr.wn**2 * abs(dr.shape["phi"] / dr.shape["beta"])


#: Clause 3.3.1.1: level -> increase of the minimum zeta_d wn_d per (rad/s)^2 above the threshold.
PHI_BETA_SLOPE = dict(_table()["phi-beta"]["slope"])


def dutch_roll_zeta_wn_minimum(level: int, phi_beta: float = 0.0, category: str = "B", klass: str = "III") -> float:
    """The minimum ``zeta_d wn_d``, rad/s, of ``level``, raised when ``phi_beta`` (``wn_d^2 |phi/beta|_d``,
    ``dutch_roll_phi_beta``) exceeds :data:`PHI_BETA_THRESHOLD` (clause 3.3.1.1).

    >>> round(dutch_roll_zeta_wn_minimum(1, 30.0), 3)   # 0.15 + 0.014 * 10
    0.29
    """
    base = requirements(category, klass)["dutch-roll"]["zeta_wn"].levels[level][0] or 0.0
    return base + PHI_BETA_SLOPE[level] * max(0.0, phi_beta - PHI_BETA_THRESHOLD)


def level_dutch_roll(zeta: float, wn: float, phi_beta: float = 0.0, category: str = "B", klass: str = "III") -> int:
    """Level of the Dutch roll (clause 3.3.1.1, Table VI): the best level whose minima of ``zeta``,
    ``wn`` (rad/s) and ``zeta wn`` (``dutch_roll_zeta_wn_minimum``) are all met.

    >>> level_dutch_roll(0.1, 1.0)   # zeta wn = 0.1 < 0.15: Level 2
    2
    """
    reqs = requirements(category, klass)["dutch-roll"]
    for level in (1, 2, 3):
        if zeta >= reqs["zeta"].levels[level][0] and wn >= reqs["wn"].levels[level][0]:
            if zeta * wn >= dutch_roll_zeta_wn_minimum(level, phi_beta, category, klass):
                return level
    return FAILS


def level_roll(tau: float, category: str = "B", klass: str = "III") -> int:
    """Level of the roll-mode time constant, s (clause 3.3.1.2, Table VII)."""
    return _level(tau, requirements(category, klass)["roll"])


def level_spiral(t_double: float | None, category: str = "B", klass: str = "III") -> int:
    """Level of a spiral's time to double, s (clause 3.3.1.3, Table VIII); ``None`` (stable) is Level 1."""
    return 1 if t_double is None else _level(t_double, requirements(category, klass)["spiral"])


def level_roll_spiral(zeta_wn: float, category: str = "B", klass: str = "III") -> int:
    """Level of a coupled roll-spiral oscillation by its ``zeta_RS wn_RS``, rad/s (clause 3.3.1.4);
    Category A: always :data:`FAILS`.

    >>> level_roll_spiral(0.6, "B"), level_roll_spiral(0.6, "A")
    (1, 4)
    """
    return _level(zeta_wn, requirements(category, klass)["roll-spiral"])


def level_roll_performance(t30: float, category: str = "B", speed_range: str = "M", klass: str = "III") -> int:
    """Level of ``t30``, the time to bank through the angle of :func:`roll_performance_limits`, s.

    ``speed_range``: ``"L"``, ``"M"`` or ``"H"`` (Class III only, ``ROLL_PERFORMANCE``).
    """
    _bank, times = roll_performance_limits(category, klass, speed_range)
    return next((level for level in (1, 2, 3) if t30 <= times[level]), FAILS)


@dataclass(frozen=True)
class Assessment:
    """One figure of one mode against its requirement.

    Attributes
    ----------
    mode, quantity, unit, clause, category : str
    value : float
    level : int or str
        1, 2, 3, :data:`FAILS` or :data:`UNRATED`.
    limits : str
        The Level 1 limits in words.
    verified : bool
        The ``verified`` flag of the requirement used.
    note : str
        How the mode is rated when that is not plain (a split pair, a raised minimum), else empty.
    requirement : str
        Key of the :class:`Requirement` used, empty if none.
    levels : dict
        Level -> the limits of that level in words.
    """

    mode: str
    quantity: str
    value: float
    unit: str
    level: int | str
    clause: str
    limits: str
    verified: bool = True
    note: str = ""
    requirement: str = ""
    levels: dict = field(default_factory=dict)
    category: str = "B"

    def as_dict(self) -> dict:
        """The JSON form of ``flightdyn handling --json``."""
        out = {k: getattr(self, k) for k in ("mode", "quantity", "value", "unit", "level", "clause", "limits")}
        out["value"] = None if self.value is None or not math.isfinite(self.value) else float(self.value)
        out["limits"] = {str(k): v for k, v in self.levels.items()}
        return out | {"verified": self.verified, "note": self.note, "category": self.category}


def _rated(mode, quantity, value, unit, level, req: Requirement, note="", levels=None) -> Assessment:
    levels = dict(req.texts) if levels is None else levels
    first = levels[1] if 1 in levels else (req.limits_text(min(req.levels)) if req.levels else "not permitted")
    return Assessment(
        mode, quantity, value, unit, level, req.clause, first, req.verified, note, req.key, levels, req.category
    )


def _short_period(sp: Mode, nalpha: float, category: str, klass: str) -> list[Assessment]:
    R = requirements(category, klass)
    rz, rf = R["short-period-damping"], R["short-period-frequency"]
    rate = functools.partial(_rated, "short-period")
    note = ""
    if sp.kind == "real-pair":
        r1, r2 = sorted((z.real for z in sp.eigenvalues), reverse=True)
        if r1 >= 0:
            why = (
                "split into two real roots, one divergent: clause 3.2.2.1.2 gives only damping-ratio "
                f"limits (Level 3: zeta_sp >= {rz.levels[3][0]:g}) and no time-to-double allowance, "
                "so an aperiodic divergence fails it"
            )
            t2 = sp.t_double if sp.t_double is not None else math.inf
            no_wn = "fails: the divergent pair has no natural frequency"
            return [
                rate("T2 (real root)", t2, "s", FAILS, rz, why),
                rate("wn_sp^2/(n/alpha)", math.nan, CAP_UNIT, FAILS, rf, no_wn),
            ]
        # Two stable real roots: the quadratic (s - r1)(s - r2) = s^2 + 2 zeta wn s + wn^2, zeta >= 1.
        wn = math.sqrt(r1 * r2)
        zeta, note = -(r1 + r2) / (2 * wn), "two stable real roots: zeta and wn of (s - r1)(s - r2)"
    else:
        wn, zeta = sp.wn, sp.zeta
    c = cap(wn, nalpha)
    cap_level, cap_note = _level(c, rf), note
    if math.isnan(c):
        cap_level = FAILS
        cap_note = (
            f"fails: n/alpha = {nalpha:.3g} g/rad, so the load factor does not follow the angle of attack "
            "(CLalpha <= 0) and the CAP is undefined"
        )
    out = [
        rate("zeta_sp", zeta, "-", _level(zeta, rz), rz, note),
        rate("wn_sp^2/(n/alpha)", c, CAP_UNIT, cap_level, rf, cap_note),
    ]
    if "short-period-wn" in R:
        floor = R["short-period-wn"]
        out.append(rate("wn_sp", wn, "rad/s", _floor_level(wn, floor), floor, note, {**floor.texts, 3: "no floor"}))
    return out


def _phugoid(ph: Mode, category: str, klass: str) -> Assessment:
    R = requirements(category, klass)
    rz, rt = R["phugoid-zeta"], R["phugoid-t2"]
    level = level_phugoid(ph.zeta, ph.t_double, category, klass)
    levels = {1: rz.limits_text(1), 2: rz.limits_text(2), 3: "T2 " + rt.limits_text(3) + " s"}
    if ph.t_double is not None and (ph.zeta is None or ph.zeta < 0):
        note = "unstable: Level 3 is stated on the time to double"
        return _rated("phugoid", "T2", ph.t_double, "s", level, rt, note, levels)
    note = "two stable real roots: no oscillation" if ph.zeta is None else ""
    return _rated("phugoid", "zeta_p", ph.zeta if ph.zeta is not None else math.nan, "-", level, rz, note, levels)


def _dutch_roll(dr: Mode, category: str, klass: str) -> list[Assessment]:
    reqs = requirements(category, klass)["dutch-roll"]
    rz, rate = reqs["zeta"], functools.partial(_rated, "dutch-roll")
    if dr.kind == "real-pair":
        r1, _ = sorted((z.real for z in dr.eigenvalues), reverse=True)
        if r1 >= 0:
            t2 = dr.t_double if dr.t_double is not None else math.inf
            why = (
                "split into two real roots, one divergent: clause 3.3.1.1 needs zeta_d >= "
                f"{rz.levels[3][0]:g} for Level 3 and, unlike clause 3.3.1.3 for the spiral, "
                "gives no time-to-double allowance"
            )
            return [rate("T2 (real root)", t2, "s", FAILS, rz, why)]
        why = (
            "not rated: split into two stable real roots; clause 3.3.1.1 limits the damping and "
            "frequency of an oscillation and states nothing for a non-oscillatory pair"
        )
        return [rate("real roots", r1, "1/s", UNRATED, rz, why)]
    x = dutch_roll_phi_beta(dr)
    minima = {lv: dutch_roll_zeta_wn_minimum(lv, x, category, klass) for lv in (1, 2, 3)}
    zw = dr.zeta * dr.wn
    level = next((lv for lv in (1, 2, 3) if zw >= minima[lv]), FAILS)
    texts = {lv: f">= {minima[lv]:.3g}" for lv in (1, 2, 3)}
    note = ""
    if x > PHI_BETA_THRESHOLD:
        note = (
            f"wn_d^2 |phi/beta|_d = {x:.3g} (rad/s)^2 > {PHI_BETA_THRESHOLD:g}: the minima are raised by "
            "0.014, 0.009, 0.005 per (rad/s)^2 above 20"
        )
    return [
        rate("zeta_d", dr.zeta, "-", _level(dr.zeta, rz), rz),
        rate("zeta_d wn_d", zw, "rad/s", level, reqs["zeta_wn"], note, texts),
        rate("wn_d", dr.wn, "rad/s", _level(dr.wn, reqs["wn"]), reqs["wn"]),
    ]


def assess_modes(m: dict, nalpha: float, category: str = "B", klass: str = "III") -> list[Assessment]:
    """Every coded requirement applied to named modes: ``{"longitudinal": {...}, "lateral": {...}}``.

    Parameters
    ----------
    m : dict
        As returned by :func:`flightdyn.modes.modes`, or a closed loop's modes
        (roots that are not modes, such as a washout filter's, are ignored).
    nalpha : float
        Load factor per angle of attack, g per rad (:func:`n_alpha`).
    category : {"A", "B", "C"}
    klass : {"I", "II-L", "II-C", "III", "IV"}
        The airplane class (:func:`aircraft_class` reads ``"II"`` and any case).
    """
    klass = aircraft_class(klass)
    lon, lat = m["longitudinal"], m["lateral"]
    R = requirements(category, klass)
    out = [*_short_period(lon["short-period"], nalpha, category, klass), _phugoid(lon["phugoid"], category, klass)]
    if lat.get("dutch-roll") is not None:
        out += _dutch_roll(lat["dutch-roll"], category, klass)
    if (rs := lat.get("roll-spiral")) is not None:
        zw, req = rs.zeta * rs.wn, R["roll-spiral"]
        note, levels = "roll and spiral roots merged into an oscillation", None
        if not req.levels:  # Category A
            note += ": clause 3.3.1.4 permits no coupled roll-spiral mode in Category A"
            levels = {lv: "not permitted" for lv in (1, 2, 3)}
        out.append(_rated("roll-spiral", "zeta_RS wn_RS", zw, "rad/s", _level(zw, req), req, note, levels))
    if (roll := lat.get("roll")) is not None:
        if (lam := max(z.real for z in roll.eigenvalues)) >= 0:
            t2 = math.log(2) / lam if lam > 0 else math.inf
            note = (
                f"divergent: the roll root is {lam:+.3g} 1/s (bank and roll rate double in {t2:.3g} s); "
                f"clause 3.3.1.2 limits the time constant of a converging roll (Level 3: tau_R <= "
                f"{R['roll'].levels[3][1]:g} s) and allows no divergence"
            )
            quantity, value, level = "T2 (divergent)", t2, FAILS
        elif roll.tau is None and roll.zeta is not None and roll.zeta * roll.wn > 0:
            # a closed loop's filter root merged with the roll root (flightdyn.augmentation.closed_loop_modes)
            quantity, value = "tau_R (envelope)", 1.0 / (roll.zeta * roll.wn)
            level = _level(value, R["roll"])
            note = (
                "roll root merged with a closed loop's filter root into an oscillation: rated on the time "
                "constant of its envelope, 1/(zeta wn)"
            )
        else:
            quantity, value, level, note = "tau_R", roll.tau, _level(roll.tau, R["roll"]), ""
        out.append(_rated("roll", quantity, value, "s", level, R["roll"], note))
    if (spiral := lat.get("spiral")) is not None:
        if spiral.t_double is not None:
            out.append(_rated("spiral", "T2", spiral.t_double, "s", _level(spiral.t_double, R["spiral"]), R["spiral"]))
        else:  # a stable spiral: T2 infinite, Level 1
            half = f", halving in {spiral.t_half:.3g} s" if spiral.t_half else ""
            note = f"stable: the bank angle converges{half}, so it never doubles"
            out.append(_rated("spiral", "T2", math.inf, "s", 1, R["spiral"], note))
    return out


#: The modes :func:`levels` rates, in order (a coupled roll-spiral pair rates both roll and spiral).
LEVEL_MODES = ("short-period", "phugoid", "dutch-roll", "roll", "spiral")


def levels(m: dict, nalpha: float, category: str = "B", klass: str = "III") -> dict[str, int | str]:
    """The level of each mode: the worst level of its clauses in :func:`assess_modes`.

    Parameters
    ----------
    m, nalpha, category, klass
        As for :func:`assess_modes`.

    Returns
    -------
    dict
        Name of :data:`LEVEL_MODES` -> 1, 2, 3, :data:`FAILS`, or :data:`UNRATED` when no clause
        rates the mode (a Dutch roll split into two stable real roots).  A coupled roll-spiral
        pair's level is given to both roll and spiral.

    >>> import flightdyn as fd
    >>> ac = fd.load("b747-200-cruise")
    >>> levels(fd.modes(ac), n_alpha(ac))
    {'short-period': 1, 'phugoid': 2, 'dutch-roll': 2, 'roll': 1, 'spiral': 1}
    """
    out: dict[str, int | str] = {name: UNRATED for name in LEVEL_MODES}
    for a in assess_modes(m, nalpha, category, klass):
        for name in ("roll", "spiral") if a.mode == "roll-spiral" else (a.mode,):
            if a.level != UNRATED and (out[name] == UNRATED or a.level > out[name]):
                out[name] = a.level
    return out


def assess(ac: AircraftData, category: str = "B", klass: str | None = None) -> list[Assessment]:
    """Every requirement of a flight-phase category for the airplane's class applied to its modes.

    ``klass`` overrides the class of the data (``[aircraft] class``,
    :attr:`Aircraft.aircraft_class <flightdyn.aircraft.Aircraft.aircraft_class>`); Class III when the
    data name none.

    Returns
    -------
    list of Assessment
        Short-period damping, CAP (and frequency floor where there is one), phugoid, Dutch-roll
        ``zeta``, ``zeta wn`` and ``wn``, roll time constant (or coupled roll-spiral) and spiral; a
        short period or Dutch roll split into real roots says how it is rated.
    """
    if klass is None:
        klass = aircraft_class(getattr(ac, "aircraft_class", ""))
    return assess_modes(modes(ac), n_alpha(ac), category, klass)
