"""Natural modes: their registry, the rules that name the roots, and the figures of each mode.

:data:`MODES` holds each mode's name, group, title and reference state; :data:`ADDED` the roots a
closed loop adds.  For a root :math:`\\lambda = \\sigma \\pm i\\omega_d` the figures are
:math:`\\omega_n = |\\lambda|`, :math:`\\zeta = -\\sigma/\\omega_n` and :math:`T = 2\\pi/\\omega_d` for
oscillatory roots, :math:`\\tau = 1/|\\lambda|` for real roots, and for both the time to half
(:math:`\\sigma < 0`) or double (:math:`\\sigma > 0`) amplitude :math:`\\ln 2/|\\sigma|`.

Naming rules (:func:`identify`, for one matrix or a stack):

* Longitudinal: of two complex pairs the faster is the short period; otherwise the eigenvectors
  decide, the short period being the more angle-of-attack-like motion (ranked by :math:`|\\alpha|/(|u|/U_1)`).
* Lateral: one complex pair is the Dutch roll, the faster real root the roll subsidence, the slower
  the spiral.  Of two complex pairs the one with the larger :math:`|\\beta|/|\\phi|` is the Dutch roll,
  the other ``"roll-spiral"`` (``roll`` and ``spiral`` then absent); with no complex pair the two
  most sideslip-like real roots are a split Dutch roll.
* A pair split into two real roots has ``kind = "real-pair"`` and the figures of its less stable root.
* Extra states of a closed loop: the roots whose motion lies mostly in the added states
  (participation factors) are named after them (:data:`ADDED`); :func:`follow` instead names each
  root of one closed loop by following it from the open loop.
"""

from __future__ import annotations

import math
import sys
import types
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from types import MappingProxyType

import numpy as np

from .aircraft import AircraftData
from .linear import LATERAL_STATES, LONGITUDINAL_STATES, lateral_matrices, longitudinal_matrices

__all__ = [
    "ModeInfo", "MODES", "ADDED", "GROUPS", "CLASSICAL", "LN2", "REFERENCE_STATE", "Mode", "Identification", "figures",
    "mode_figures", "mode_of", "follow", "identify", "longitudinal_modes", "lateral_modes", "modes",
    "modes_from_matrix", "modes_json",
]  # fmt: skip

LN2 = math.log(2.0)


@dataclass(frozen=True)
class ModeInfo:
    """A mode's name, group, title and reference state.

    Attributes
    ----------
    name : str
        The key: ``"short-period"``, ``"dutch-roll"``, ...
    group : {"longitudinal", "lateral"}
    title, reference, motion : str
        Display title (``"Short period"``); the state the mode's eigenvector is normalised to
        (component = 1); one line describing the motion.
    """

    name: str
    group: str
    title: str
    reference: str
    motion: str


_ROWS = (  # name, group, title, reference, motion
    ("short-period", "longitudinal", "Short period", "theta", "a quick pitching oscillation at nearly constant speed"),
    (
        "phugoid",
        "longitudinal",
        "Phugoid",
        "theta",
        "a slow exchange of speed and height at nearly constant angle of attack",
    ),
    ("dutch-roll", "lateral", "Dutch roll", "beta", "a yawing and rolling oscillation with sideslip"),
    ("roll", "lateral", "Roll subsidence", "phi", "the roll rate settling to what the aileron commands"),
    ("spiral", "lateral", "Spiral", "phi", "a slow return to, or departure from, wings level in a turning descent"),
    (
        "roll-spiral",
        "lateral",
        "Roll-spiral oscillation",
        "phi",
        "a coupled roll and spiral: a slow rolling oscillation (roll and spiral roots merged)",
    ),
)
#: The registry of the natural modes, in display order.
MODES: Mapping[str, ModeInfo] = MappingProxyType({row[0]: ModeInfo(*row) for row in _ROWS})
#: Roots a closed loop adds, by the name of the added state that carries them.
ADDED: Mapping[str, str] = MappingProxyType(
    {"washout": "Washout filter", "actuator": "Actuator", "engine": "Engine lag", "integrator": "Integrator"}
)
#: The classical modes of each group (``roll-spiral`` replaces roll and spiral when they merge).
GROUPS: Mapping[str, tuple[str, ...]] = MappingProxyType(
    {"longitudinal": ("short-period", "phugoid"), "lateral": ("dutch-roll", "roll", "spiral")}
)
#: The five classical modes, in display order.
CLASSICAL = GROUPS["longitudinal"] + GROUPS["lateral"]
#: Reference state of each mode's shape (from :data:`MODES`).
REFERENCE_STATE: Mapping[str, str] = MappingProxyType({k: m.reference for k, m in MODES.items()})
_STATES = {"longitudinal": LONGITUDINAL_STATES, "lateral": LATERAL_STATES[:4]}


# ---- Figures ----
_FIGURES = ("wn", "zeta", "period", "t_half", "t_double", "tau")


def figures(eigenvalue) -> dict[str, np.ndarray]:
    """The figures of roots, elementwise: NaN where a figure does not apply.

    Parameters
    ----------
    eigenvalue : complex or array of complex
        Roots (NaN for an absent mode).

    Returns
    -------
    dict
        ``wn, zeta, period`` (oscillatory roots), ``tau`` (real roots), ``t_half`` (decaying) and ``t_double``
        (growing), arrays of the shape of ``eigenvalue``.
    """
    lam = np.asarray(eigenvalue, dtype=complex)
    sigma, omega = lam.real, np.abs(lam.imag)
    with np.errstate(divide="ignore", invalid="ignore"):
        osc = omega > 0
        wn = np.where(osc, np.abs(lam), np.nan)
        return {
            "wn": wn,
            "zeta": np.where(osc, -sigma / wn, np.nan),
            "period": np.where(osc, 2 * np.pi / omega, np.nan),
            "t_half": np.where(sigma < 0, LN2 / -sigma, np.nan),
            "t_double": np.where(sigma > 0, LN2 / sigma, np.nan),
            "tau": np.where((omega == 0) & (sigma != 0), 1.0 / np.abs(sigma), np.nan),
        }


def mode_figures(eigenvalue: complex) -> dict:
    """Figures of one eigenvalue: wn, zeta, period, t_half, t_double, tau (``None`` where not applicable).

    >>> f = mode_figures(complex(-0.5, 1.0))
    >>> round(f["zeta"], 4), round(f["period"], 4)
    (0.4472, 6.2832)
    """
    return {k: (None if np.isnan(v) else float(v)) for k, v in figures(complex(eigenvalue)).items()}


# ---- Identification: one set of rules, for one matrix or a stack ----
@dataclass(frozen=True)
class Identification:
    """The names of the roots of a stack of state matrices.

    Attributes
    ----------
    eigenvalues : numpy.ndarray
        Shape ``(n, k)``: all roots of each matrix.
    groups : Mapping[str, numpy.ndarray]
        Mode or added-root name -> indices into ``eigenvalues``, shape ``(n, 2)``; a real mode has
        ``-1`` in the second column, an absent mode ``-1`` in both.
    kinds : Mapping[str, numpy.ndarray]
        Name -> ``"oscillatory"``, ``"real"``, ``"real-pair"`` or ``""`` (absent), shape ``(n,)``.
    vectors : numpy.ndarray or None
        The right eigenvectors ``(n, k, k)`` when given to ``identify`` or when ``k > 4``, else ``None``.
    """

    eigenvalues: np.ndarray
    groups: Mapping[str, np.ndarray]
    kinds: Mapping[str, np.ndarray]
    vectors: np.ndarray | None = None

    def representative(self, name: str) -> np.ndarray:
        """The mode's representative root, shape ``(n,)``: the upper member of a complex pair,
        the less stable root of a split pair, the root of a real mode; NaN where absent."""
        idx, kind, vals = self.groups[name], self.kinds[name], self.eigenvalues
        rows = np.arange(len(vals))
        first, second = (np.where(idx[:, c] >= 0, vals[rows, np.maximum(idx[:, c], 0)], np.nan) for c in (0, 1))
        upper = np.where(first.imag >= second.imag, first, second)
        upper = upper.real + 1j * np.abs(upper.imag)
        split = np.fmax(first.real, second.real) + 0j
        out = np.where(kind == "oscillatory", upper, np.where(kind == "real-pair", split, first.real + 0j))
        return np.where(kind == "", complex(np.nan, np.nan), out)


def _complex_mask(vals: np.ndarray) -> np.ndarray:
    """Which roots count as complex: imaginary part above 1e-9 of the largest root of the case."""
    scale = np.maximum(np.max(np.abs(vals), axis=-1, keepdims=True), 1e-300)
    return np.abs(vals.imag) > 1e-9 * scale


def _conjugate_of(vals: np.ndarray, upper: np.ndarray, cplx: np.ndarray) -> np.ndarray:
    """For each row, the index of the lower member of the pair whose upper member is ``upper``."""
    target = np.conj(vals[np.arange(len(vals)), upper])
    dist = np.where(cplx & (vals.imag < 0), np.abs(vals - target[:, None]), np.inf)
    return np.argmin(dist, axis=-1)


def _longitudinal(vals, vecs_for, U1, n):
    cplx = _complex_mask(vals)
    ncpx = cplx.sum(-1)
    by_size = np.argsort(-np.abs(vals), axis=-1, kind="stable")
    sp, ph = by_size[:, :2].copy(), by_size[:, 2:].copy()
    need = np.flatnonzero(ncpx != 4)
    if need.size:
        vecs = vecs_for(need)
        iu, ia = LONGITUDINAL_STATES.index("u"), LONGITUDINAL_STATES.index("alpha")
        score = np.abs(vecs[:, ia, :]) / (np.abs(vecs[:, iu, :]) / U1[need, None] + 1e-300)
        complex_first = np.argsort(~cplx[need], axis=-1, kind="stable")
        pair, real = complex_first[:, :2], complex_first[:, 2:]
        pair_is_sp = np.take_along_axis(score, pair[:, :1], -1)[:, 0] > np.take_along_axis(score, real, -1).max(-1)
        ranked = np.argsort(-score, axis=-1, kind="stable")
        two = (ncpx[need] == 2)[:, None]
        sp[need] = np.where(two, np.where(pair_is_sp[:, None], pair, real), ranked[:, :2])
        ph[need] = np.where(two, np.where(pair_is_sp[:, None], real, pair), ranked[:, 2:])
    groups, rows = {"short-period": sp, "phugoid": ph}, np.arange(n)
    kinds = {
        name: np.where(cplx[rows, idx[:, 0]], "oscillatory", "real-pair").astype("<U11") for name, idx in groups.items()
    }
    return groups, kinds


def _lateral(vals, vecs_for, n):
    cplx = _complex_mask(vals)
    upper = cplx & (vals.imag > 0)
    npairs = upper.sum(-1)
    groups = {k: np.full((n, 2), -1) for k in ("dutch-roll", "roll", "spiral", "roll-spiral")}
    kinds = {k: np.full(n, "", dtype="<U11") for k in groups}

    one = np.flatnonzero(npairs == 1)  # the usual case: the pair is the Dutch roll
    if one.size:
        v, c = vals[one], cplx[one]
        up = np.argmax(upper[one], axis=-1)
        groups["dutch-roll"][one] = np.column_stack([up, _conjugate_of(v, up, c)])
        kinds["dutch-roll"][one] = "oscillatory"
        real = np.argsort(c, axis=-1, kind="stable")[:, :2]  # the two real roots
        order = np.argsort(-np.abs(np.take_along_axis(v, real, -1)), axis=-1, kind="stable")
        real = np.take_along_axis(real, order, -1)  # faster first
        groups["roll"][one, 0], groups["spiral"][one, 0] = real[:, 0], real[:, 1]
        kinds["roll"][one] = kinds["spiral"][one] = "real"

    other = np.flatnonzero(npairs != 1)  # the eigenvectors decide
    if other.size:
        vecs = vecs_for(other)
        ib, iphi = LATERAL_STATES.index("beta"), LATERAL_STATES.index("phi")
        ratio = np.abs(vecs[:, ib, :]) / np.maximum(np.abs(vecs[:, iphi, :]), 1e-300)
        for j, i in enumerate(other):
            v, c = vals[i], cplx[i]
            if npairs[i] == 2:
                ups = sorted(np.flatnonzero(upper[i]), key=lambda k: -ratio[j, k])
                for name, k in zip(("dutch-roll", "roll-spiral"), ups):
                    groups[name][i] = [k, _conjugate_of(v[None], np.array([k]), c[None])[0]]
                    kinds[name][i] = "oscillatory"
            else:
                real = sorted(range(4), key=lambda k: -ratio[j, k])
                groups["dutch-roll"][i] = real[:2]
                kinds["dutch-roll"][i] = "real-pair"
                groups["roll"][i, 0], groups["spiral"][i, 0] = sorted(real[2:], key=lambda k: -abs(v[k]))
                kinds["roll"][i] = kinds["spiral"][i] = "real"
    return groups, kinds


def _participation(vecs: np.ndarray) -> np.ndarray:
    """Participation factors ``|w_ki v_ki|`` (state k in root i), normalised per root; shape ``(n, k, k)``."""
    left = np.linalg.inv(vecs)  # rows are the left eigenvectors
    p = np.abs(np.swapaxes(left, -1, -2) * vecs)
    return p / p.sum(axis=-2, keepdims=True)


def _added_key(s: str, extra: Sequence[str]) -> str:
    return s.split(":")[0] if list(extra).count(s) == 1 else s


def _check_added(extra: Sequence[str], caller: str) -> None:
    for s in extra:
        if s.split(":")[0] not in ADDED:
            raise ValueError(f"{caller}: unknown added state '{s}'; expected one of {', '.join(ADDED)}")


def identify(group: str, A, *, U1=None, states: Sequence[str] | None = None, vals=None, vecs=None) -> Identification:
    """Name the roots of one state matrix, or of a stack of them (rules in the module summary).

    Parameters
    ----------
    group : {"longitudinal", "lateral"}
    A : array_like
        State matrices, shape ``(k, k)`` or ``(n, k, k)``.  The first four states are the
        airplane's, in the order of :mod:`flightdyn.linear` (``u, alpha, q, theta`` or
        ``beta, p, r, phi``); any further states (a closed loop's) are named by ``states``.
    U1 : float or array_like
        Reference speed, m/s, per case; required for ``"longitudinal"``.
    states : sequence of str, optional
        Names of all ``k`` states, required when ``k > 4``; the added ones must be keys of
        :data:`ADDED`, optionally with a suffix after a colon (``"actuator:rudder"``).
    vals, vecs : array_like, optional
        Precomputed eigenvalues ``(n, k)`` and eigenvectors ``(n, k, k)`` (``vecs`` needs ``vals``;
        for ``k > 4`` give both or neither).  Otherwise computed: the eigenvectors for every case
        if ``k > 4``, else only for the cases whose naming needs them.

    Returns
    -------
    Identification

    Raises
    ------
    ValueError
        For an unknown ``group``, a missing ``U1`` (longitudinal), or, when ``k > 4``, a wrong
        number of ``states`` or an unknown added state.
    """
    A = np.asarray(A, dtype=float)
    A = A[None] if A.ndim == 2 else A.reshape((-1,) + A.shape[-2:])
    n, k = A.shape[0], A.shape[-1]
    if vecs is not None:
        vals, vecs = np.asarray(vals).reshape(n, k), np.asarray(vecs).reshape(n, k, k)
    elif vals is None:
        vals, vecs = np.linalg.eig(A) if k > 4 else (np.linalg.eigvals(A), None)
    vals = np.asarray(vals, dtype=complex).reshape(n, k)
    added_groups: dict[str, np.ndarray] = {}
    added_kinds: dict[str, np.ndarray] = {}
    plane = np.tile(np.arange(k), (n, 1))  # indices of the airplane's roots among all
    if k > 4:
        names = list(states) if states is not None else []
        if len(names) != k:
            raise ValueError(f"identify: {k} states need {k} names, got {names}")
        extra = names[4:]
        _check_added(extra, "identify")
        part = _participation(vecs)[:, 4:, :]  # (n, extra states, roots)
        share = part.sum(axis=1)  # added-state share of each root
        plane = np.empty((n, 4), dtype=int)
        added_groups = {_added_key(s, extra): np.full((n, 2), -1) for s in extra}
        for i in range(n):
            chosen = list(np.argsort(-share[i], kind="stable")[: k - 4])
            plane[i] = [j for j in range(k) if j not in chosen]
            for j in chosen:
                key = extra[int(np.argmax(part[i, :, j]))].split(":")[0]
                slot = added_groups.setdefault(key, np.full((n, 2), -1))
                slot[i, 0 if slot[i, 0] < 0 else 1] = j
        rows, cplx = np.arange(n), _complex_mask(vals)
        for key, idx in added_groups.items():
            pair = np.where(cplx[rows, np.maximum(idx[:, 0], 0)], "oscillatory", "real-pair")
            added_kinds[key] = np.where(idx[:, 0] < 0, "", np.where(idx[:, 1] >= 0, pair, "real")).astype("<U11")
    sub_vals = np.take_along_axis(vals, plane, -1)
    if vecs is not None:
        sub_vecs = np.take_along_axis(vecs[:, :4, :], plane[:, None, :], -1)

    def vecs_for(rows):
        return np.linalg.eig(A[rows])[1] if vecs is None else sub_vecs[rows]

    if group == "longitudinal":
        if U1 is None:
            raise ValueError("identify: the longitudinal rules need U1")
        groups, kinds = _longitudinal(sub_vals, vecs_for, np.broadcast_to(np.asarray(U1, dtype=float), (n,)), n)
    elif group == "lateral":
        groups, kinds = _lateral(sub_vals, vecs_for, n)
    else:
        raise ValueError(f"identify: group must be 'longitudinal' or 'lateral', not {group!r}")
    groups = {
        name: np.where(idx >= 0, np.take_along_axis(plane, np.maximum(idx, 0), -1), -1) for name, idx in groups.items()
    }
    groups, kinds = MappingProxyType(groups | added_groups), MappingProxyType(kinds | added_kinds)
    return Identification(eigenvalues=vals, groups=groups, kinds=kinds, vectors=vecs)


# ---- Modes of one airplane ----
@dataclass(frozen=True)
class Mode:
    """One natural mode and its figures (SI: rad/s and s).

    Attributes
    ----------
    name : str
        A key of :data:`MODES` (or of :data:`ADDED` for a closed loop's added root).
    eigenvalue : complex
        The representative root: imaginary part non-negative; for a split pair the less stable root.
    kind : {"oscillatory", "real", "real-pair"}
    wn, zeta, period, t_half, t_double, tau : float or None
        Natural frequency (rad/s), damping ratio, damped period (s), time to half / double
        amplitude (s), time constant (s); ``None`` where the figure does not apply.
    shape : dict
        State name -> complex eigenvector component, normalised so that the ``reference`` state's
        component is 1 (empty for an approximation).
    reference : str
        The state ``shape`` is normalised to.
    eigenvalues : tuple of complex
        All the mode's roots (one for a real mode, the pair otherwise).
    merged : tuple of str
        In a closed loop, the other branches whose roots joined this mode's into one complex pair
        (:func:`follow`); empty otherwise.
    """

    name: str
    eigenvalue: complex
    kind: str
    wn: float | None
    zeta: float | None
    period: float | None
    t_half: float | None
    t_double: float | None
    tau: float | None
    shape: dict = field(default_factory=dict)
    reference: str = ""
    eigenvalues: tuple = ()
    merged: tuple = ()

    @property
    def title(self) -> str:
        """The mode's title from :data:`MODES` (or :data:`ADDED`)."""
        info = MODES.get(self.name)
        return info.title if info is not None else ADDED.get(self.name, self.name)

    @property
    def stable(self) -> bool:
        """True if the mode decays (every root has a negative real part)."""
        return all(complex(z).real < 0 for z in (self.eigenvalues or (self.eigenvalue,)))

    def initial_state(self, amplitude: float = 1.0) -> dict[str, float]:
        """Initial state along the mode, ``amplitude`` (rad for an angle) times the real part of ``shape``: from it
        the linear model moves in this mode alone (:meth:`response`)."""
        return {k: float(amplitude * complex(c).real) for k, c in self.shape.items()}

    def response(self, t, amplitude: float = 1.0) -> dict[str, np.ndarray]:
        """The linear model's motion from :meth:`initial_state`, ``amplitude Re(shape e^{lambda t})`` (``t`` in s):
        state name -> array of the shape of ``t``.  For a split pair only the representative root is used."""
        e = np.exp(complex(self.eigenvalue) * np.asarray(t, dtype=float))
        return {k: amplitude * (complex(c) * e).real for k, c in self.shape.items()}

    def as_dict(self) -> dict:
        """The JSON form: ``eigenvalue`` as ``[re, im]`` and the figures (``eigenvalues`` for a split pair)."""
        out = {"eigenvalue": [float(self.eigenvalue.real), float(self.eigenvalue.imag)]}
        out |= {key: None if (v := getattr(self, key)) is None else float(v) for key in _FIGURES}
        out["kind"] = self.kind
        if self.kind == "real-pair":
            out["eigenvalues"] = [[float(z.real), float(z.imag)] for z in self.eigenvalues]
        if self.merged:
            out["merged"] = list(self.merged)
        return out


_REAL_TOL = 1e6 * np.finfo(float).eps


def _shape(name: str, vec: np.ndarray, states: Sequence[str]) -> tuple[dict, str]:
    ref = REFERENCE_STATE.get(name, "")
    i = list(states).index(ref) if ref in states else -1
    size = np.abs(vec)
    if i < 0 or size[i] <= 1e-9 * float(size.max()):  # the reference state takes no part: use the largest component
        i = int(size.argmax())
        ref = states[i]
    return dict(zip(states, (vec / vec[i]).astype(complex).tolist())), ref


def mode_of(
    name: str,
    eigenvalues: Sequence[complex],
    kind: str,
    *,
    eigenvalue: complex | None = None,
    shape: dict | None = None,
    reference: str = "",
    merged: tuple = (),
    figures: Mapping | None = None,
) -> Mode:
    """A :class:`Mode` from its roots, with its figures: the one place a mode is built.

    Parameters
    ----------
    name : str
        A key of :data:`MODES` (or of :data:`ADDED`).
    eigenvalues : sequence of complex
        The mode's roots: one for a real mode, the pair otherwise.
    kind : {"oscillatory", "real", "real-pair"}
    eigenvalue : complex, optional
        The representative root (``Mode.eigenvalue``), whose figures the mode carries; by default the first of
        ``eigenvalues``.
    shape, reference, merged
        As the attributes of :class:`Mode` (empty by default: an approximation has no eigenvector).
    figures : Mapping, optional
        The representative root's figures if already computed (:func:`mode_figures`).

    >>> m = mode_of("roll", (complex(-0.5),), "real")
    >>> m.kind, m.tau, m.shape
    ('real', 2.0, {})
    """
    lam = complex(eigenvalues[0]) if eigenvalue is None else eigenvalue
    return Mode(
        name=name,
        eigenvalue=lam,
        kind=kind,
        shape={} if shape is None else shape,
        reference=reference,
        eigenvalues=tuple(eigenvalues),
        merged=merged,
        **(mode_figures(lam) if figures is None else figures),
    )


def modes_from_matrix(
    group: str, A, *, U1: float | None = None, states: Sequence[str] | None = None, closed_loop: bool = False
) -> dict[str, Mode | None]:
    """The modes of one state matrix, named by :func:`identify` (or, for a closed loop, :func:`follow`).

    Parameters
    ----------
    group : {"longitudinal", "lateral"}
    A : array_like
        Shape ``(k, k)``; the first four states as in :mod:`flightdyn.linear`.
    U1 : float
        Reference speed, m/s (longitudinal).
    states : sequence of str, optional
        Names of the states (needed when ``k > 4``; by default those of :mod:`flightdyn.linear`).
    closed_loop : bool
        If ``k > 4``, name the roots with :func:`follow` instead of :func:`identify`.

    Returns
    -------
    dict
        Mode name -> :class:`Mode`, or ``None`` for a classical mode that is absent (``roll`` and
        ``spiral`` when they form a ``roll-spiral`` pair).  Order: the group's classical modes (and
        ``roll-spiral`` when present), then the added roots.
    """
    A = np.asarray(A, dtype=float)
    k = A.shape[-1]
    names = list(states) if states is not None else list(_STATES[group])
    if closed_loop and k > 4:
        ident, merged = follow(group, A, U1=U1, states=names)
        vals, vecs = ident.eigenvalues[0], ident.vectors[0]
    else:
        vals, vecs = np.linalg.eig(A)
        ident, merged = identify(group, A, U1=U1, states=names, vals=vals[None], vecs=vecs[None]), {}
    kinds = {name: str(ident.kinds[name][0]) for name in ident.groups}
    members = {name: [int(j) for j in idx[0] if j >= 0] for name, idx in ident.groups.items()}
    reps = {name: complex(ident.representative(name)[0]) for name in ident.groups}
    return _named(group, kinds, members, vals, vecs, names[:k], reps, merged=merged)


def _named(group, kinds, members, vals, vecs, names, reps, figs=None, merged=None, shapes=None):
    """The modes of one case: each name's kind, root indices ``members`` into ``vals`` (that case's
    roots; ``vecs`` its eigenvectors) and representative root ``reps``; ``figs`` if the figures are
    already computed; eigenvector shapes of the names in ``shapes`` only (all if None)."""
    merged = merged or {}
    out: dict[str, Mode | None] = {}
    for name, kind in kinds.items():
        if kind == "":
            if name in GROUPS[group]:
                out[name] = None
            continue
        members_, lam = members[name], reps[name]
        if kind == "real-pair":
            pair = tuple(sorted((complex(vals[j].real, 0.0) for j in members_), key=lambda z: -z.real))
            col = max(members_, key=lambda j: vals[j].real)
        elif kind == "oscillatory":
            col = max(members_, key=lambda j: vals[j].imag)
            pair = (complex(vals[col]), complex(vals[col]).conjugate())
        else:
            pair, col = (complex(lam.real, 0.0),), members_[0]
        shape, ref = {}, ""
        if shapes is None or name in shapes:
            vec = vecs[:, col]
            if kind != "oscillatory" and (np.abs(vec.imag) < _REAL_TOL).all():  # numpy.real_if_close, tol=1e6
                vec = vec.real
            shape, ref = _shape(name, vec, names)
        fig = None if figs is None else figs[name]
        out[name] = mode_of(
            name, pair, kind, eigenvalue=lam, shape=shape, reference=ref, merged=merged.get(name, ()), figures=fig
        )
    ordered = [m for m in MODES if MODES[m].group == group and m in out]
    return {**{m: out[m] for m in ordered}, **{m: v for m, v in out.items() if m not in ordered}}


def longitudinal_modes(ac: AircraftData) -> dict[str, Mode]:
    """Short period and phugoid of the longitudinal model."""
    A, _ = longitudinal_matrices(ac)
    return modes_from_matrix("longitudinal", A, U1=float(ac.V))  # type: ignore[return-value]


def lateral_modes(ac: AircraftData) -> dict[str, Mode | None]:
    """Dutch roll, roll subsidence and spiral (or a coupled roll-spiral pair)."""
    A, _ = lateral_matrices(ac)
    out = modes_from_matrix("lateral", A)
    if out.get("roll-spiral") is None:
        out.pop("roll-spiral", None)
    return out


def modes(ac: AircraftData) -> dict[str, dict[str, Mode | None]]:
    """All modes: ``{"longitudinal": {...}, "lateral": {...}}``."""
    return {"longitudinal": longitudinal_modes(ac), "lateral": lateral_modes(ac)}


def modes_json(ac, found: dict | None = None) -> dict:
    """The ``flightdyn modes --json`` document for an aircraft (or for given modes, e.g. a closed loop's)."""
    m = modes(ac) if found is None else found
    return {"aircraft": ac.name} | {
        g: {k: (None if v is None else v.as_dict()) for k, v in m[g].items()} for g in ("longitudinal", "lateral")
    }


# ---- Roots of a closed loop, followed from the open loop ----
def _matched(prev: np.ndarray, new: np.ndarray, strict: bool = True) -> np.ndarray | None:
    """The index of the root of ``new`` that follows each root of ``prev`` (least total distance);
    if ``strict``, None when a root's nearest new root is ambiguous."""
    from scipy.optimize import linear_sum_assignment

    cost = np.abs(prev[:, None] - new[None, :])
    rows, cols = linear_sum_assignment(cost)
    order = cols[np.argsort(rows)]
    if not strict:
        return order
    moved = cost[np.arange(len(prev)), order]
    # each root must have moved much less than the distance to the next-nearest new root
    second = np.sort(cost, axis=1)[:, 1]
    ok = moved <= 0.5 * second + 1e-12 * max(1.0, float(np.max(np.abs(new))))
    return order if np.all(ok) else None


def follow(group: str, A, *, U1=None, states: Sequence[str]) -> tuple[Identification, dict[str, tuple[str, ...]]]:
    """Name the roots of a closed loop by following each one from the open loop.

    The coupling blocks between the first four (airplane) states and the added ones are scaled from
    0 to 1; at 0 the roots are named by :func:`identify` (airplane) and by their added state, and
    each root keeps its name along the path.

    Parameters
    ----------
    group : {"longitudinal", "lateral"}
    A : array_like
        The closed loop's state matrix, ``(k, k)`` with ``k > 4``.
    U1 : float
        Reference speed, m/s (longitudinal).
    states : sequence of str
        Names of the ``k`` states; the added ones keys of :data:`ADDED`.

    Returns
    -------
    Identification
        Of the closed loop (one case).
    merged : dict
        Name -> the names of the other branches whose roots joined its own into one complex pair.
        Such a pair takes the airplane mode's name (and the mode's other root, if left alone, the
        added state's); a roll and a spiral root make ``roll-spiral``.

    Raises
    ------
    ValueError
        If ``k <= 4``, ``states`` does not name ``k`` states, or an added state is not a key of :data:`ADDED`.
    """
    A = np.asarray(A, dtype=float)
    k = A.shape[0]
    names = list(states)
    if len(names) != k or k <= 4:
        raise ValueError(f"follow: a closed loop of {k} states needs {k} names (more than 4), got {names}")
    extra = names[4:]
    _check_added(extra, "follow")
    open_loop = A.copy()
    open_loop[:4, 4:] = 0.0
    open_loop[4:, :4] = 0.0
    bare = identify(group, A[:4, :4], U1=U1)
    # an absent mode has no root (index -1)
    plane = [(name, complex(bare.eigenvalues[0, j])) for name, idx in bare.groups.items() for j in idx[0] if j >= 0]
    va, wa = np.linalg.eig(A[4:, 4:])
    part = _participation(wa[None])[0]  # the added state each added root belongs to
    labels = [name for name, _ in plane]
    labels += [_added_key(extra[int(np.argmax(part[:, j]))], extra) for j in range(len(va))]
    coupling = A - open_loop
    now, t, dt = np.array([z for _, z in plane] + [complex(z) for z in va]), 0.0, 1.0 / 32
    met: set[frozenset] = set()  # branches that have formed one complex pair somewhere on the way
    while t < 1.0:
        step = min(dt, 1.0 - t)
        new = np.linalg.eigvals(open_loop + (t + step) * coupling)
        order = _matched(now, new, strict=step > 1e-6)  # below 1e-6 a double root: either order is the same pair
        if order is None:
            dt = step / 2
            continue
        now, t, dt = new[order], t + step, min(2 * step, 1.0 / 32)
        met |= _joined(now, labels)
    vals, vecs = np.linalg.eig(A)
    named = [labels[int(j)] for j in _matched(vals, now, strict=False)]  # in numpy's order of the roots
    named = _by_character(named, vals, _participation(vecs[None])[0], met, set(GROUPS[group]))
    return _grouped(group, vals, vecs, named, [_added_key(s, extra) for s in extra])


def _joined(roots: np.ndarray, labels: list[str]) -> set[frozenset]:
    """The pairs of differently named branches whose roots form one complex pair here."""
    scale = max(1.0, float(np.max(np.abs(roots))))
    out = set()
    for i, z in enumerate(roots):
        if z.imag > 1e-9 * scale:
            j = int(np.argmin(np.abs(roots - np.conj(z))))
            if labels[j] != labels[i]:
                out.add(frozenset((labels[i], labels[j])))
    return out


def _by_character(named: list[str], vals, part, met: set[frozenset], plane: set[str]) -> list[str]:
    """Swap names where an airplane mode's branch met an added root's: the root that moves the airplane more wins."""
    share = part[:4, :].sum(axis=0)  # the airplane's share of each root's motion
    real = np.abs(vals.imag) <= 1e-9 * max(1.0, float(np.max(np.abs(vals))))
    for j in np.argsort(-share, kind="stable"):
        j = int(j)
        if not real[j] or named[j] in plane or share[j] <= 0.5:
            continue
        swaps = []
        for x in plane:
            mine = [i for i, n in enumerate(named) if n == x]
            if len(mine) == 1 and any(x in pair and not pair <= plane for pair in met) and share[mine[0]] < share[j]:
                swaps.append((share[mine[0]], mine[0], x))
        if swaps:
            _, i, x = min(swaps)
            named[i], named[j] = named[j], x
    return named


def _grouped(group: str, vals: np.ndarray, vecs: np.ndarray, labels: list[str], added: list[str]):
    k = len(vals)
    cplx = np.abs(vals.imag) > 1e-9 * max(1.0, float(np.max(np.abs(vals))))
    units, used = [], set()
    for j in np.argsort(-vals.imag, kind="stable"):
        j = int(j)
        if j not in used:
            mates = (i for i in range(k) if i != j and i not in used)
            unit = (j, min(mates, key=lambda i: abs(vals[i] - np.conj(vals[j])))) if cplx[j] else (j,)
            units.append(unit)
            used.update(unit)
    plane = set(GROUPS[group]) | {"roll-spiral"}
    owner: dict[tuple, str] = {}
    merged: dict[str, tuple[str, ...]] = {}
    for u in units:
        tags = sorted({labels[i] for i in u}, key=lambda s: (s not in plane, s))
        owner[u] = "roll-spiral" if set(tags) == {"roll", "spiral"} else tags[0]  # the airplane's mode if one is
        if len(tags) > 1 and set(tags) != {"roll", "spiral"}:
            merged[tags[0]] = tuple(tags[1:])
    # an airplane mode whose other root was left alone: that root takes the added state's name
    for name, joined in merged.items():
        for u in units:
            if owner[u] == name and len(u) == 1 and labels[u[0]] == name:
                others = [j for j in joined if j not in owner.values()]
                if others:
                    owner[u] = others[0]
    present = (*GROUPS[group], *(("roll-spiral",) if group == "lateral" else ()))
    groups = {name: np.full((1, 2), -1) for name in present}
    kinds = {name: np.array([""], dtype="<U11") for name in present}
    for u in units:
        name = owner[u]
        slot = groups.setdefault(name, np.full((1, 2), -1))
        kinds.setdefault(name, np.array([""], dtype="<U11"))
        if slot[0, 0] < 0:
            slot[0, : len(u)] = u
            kinds[name][0] = "oscillatory" if len(u) == 2 else "real"
        elif len(u) == 1 and kinds[name][0] == "real":
            slot[0, 1] = u[0]
            kinds[name][0] = "real-pair"
        else:  # a third root under one name: keep it apart
            extra_name = f"{name}:{len(groups)}"
            groups[extra_name] = np.array([[u[0], u[1] if len(u) == 2 else -1]])
            kinds[extra_name] = np.array(["oscillatory" if len(u) == 2 else "real"], dtype="<U11")
    order = [*GROUPS[group], "roll-spiral", *dict.fromkeys(added)]  # the added roots in the order of their states
    groups = {n: groups[n] for n in order if n in groups} | {n: v for n, v in groups.items() if n not in order}
    ident = Identification(
        eigenvalues=vals[None], groups=MappingProxyType(groups), kinds=MappingProxyType(kinds), vectors=vecs[None]
    )
    return ident, merged


class _CallableModule(types.ModuleType):
    """This module, callable: ``flightdyn.modes(ac)`` is ``flightdyn.modes.modes(ac)``."""

    def __call__(self, ac: AircraftData) -> dict[str, dict[str, Mode | None]]:
        return modes(ac)


sys.modules[__name__].__class__ = _CallableModule
