"""Parameter sweeps: the natural modes of many variations of one airplane at once.

:func:`sweep` evaluates the formulas of :mod:`flightdyn.derivatives` and :mod:`flightdyn.linear` on
arrays of cases and names the roots with the rules of :mod:`flightdyn.modes`.

Examples
--------
>>> import numpy as np
>>> import flightdyn as fd
>>> from flightdyn.sweep import sweep
>>> res = sweep(fd.load(), Cmalpha=np.linspace(-1.5, -0.5, 5))
>>> res.shape
(5,)
>>> bool(np.all(res["short-period"].wn > 0))
True

Changes broadcast together, so a grid is two orthogonal vectors:

>>> grid = sweep(fd.load(), static_margin=np.linspace(0.05, 0.3, 4)[:, None],
...              qbar=np.array([10e3, 14e3, 18e3]))
>>> grid.shape
(4, 3)
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import cached_property
from types import MappingProxyType

import numpy as np

from .aircraft import Aircraft, AircraftData, physical_violations
from .linear import LATERAL_STATES, LONGITUDINAL_STATES, lateral_descriptor, longitudinal_descriptor
from .modes import _FIGURES, MODES, Identification, Mode, _named, figures, identify

__all__ = [
    "PSEUDO_KEYS", "MODE_NAMES", "ModeSweep", "SweepResult", "BatchAircraft", "batch_aircraft", "static_margin",
    "sweep",
]  # fmt: skip

#: Mode names reported by :func:`sweep`: those of :data:`flightdyn.modes.MODES`
#: (``"roll-spiral"`` present only where the roll and spiral roots form a complex pair).
MODE_NAMES = tuple(MODES)

#: Keywords of :func:`sweep` that are not data keys, with what they set.
PSEUDO_KEYS: Mapping[str, str] = MappingProxyType(
    {"static_margin": "Cmalpha = -CLalpha * static_margin (fraction of cbar; positive = stable)"}
)


def static_margin(ac: AircraftData) -> float:
    """Static margin implied by the data, :math:`-C_{m_\\alpha}/C_{L_\\alpha}` (fraction of c̄; positive = stable).

    Parameters
    ----------
    ac : Aircraft

    Returns
    -------
    float
    """
    return -ac.Cmalpha / ac.CLalpha


@dataclass(frozen=True, kw_only=True)
class BatchAircraft(AircraftData[np.ndarray]):
    """An aircraft whose values are arrays of one shape: a stack of cases.

    The data keys of :class:`~flightdyn.aircraft.AircraftData`, each an array of :attr:`shape`
    (``theta1`` too; ``g`` a float, ``axes`` shared); not the names, sources and sections of
    :class:`~flightdyn.aircraft.Aircraft`.  Build it with :func:`batch_aircraft`.

    Attributes
    ----------
    shape : tuple of int
        The shape of the stack of cases.
    """

    shape: tuple = ()

    def case(self, ac: Aircraft, index) -> Aircraft:
        """The single :class:`~flightdyn.aircraft.Aircraft` of one case, ``ac.replace(...)`` (for checks)."""
        return ac.replace(**{k: float(v[index]) for k, v in self.values.items() if v[index] != getattr(ac, k)})


def batch_aircraft(ac: Aircraft, **changes) -> BatchAircraft:
    """Broadcast changes to the data of ``ac`` into a :class:`BatchAircraft`.

    Parameters
    ----------
    ac : Aircraft
        The base airplane; keys not changed keep its values.
    **changes : array_like
        Data keys (SI units, as :meth:`~flightdyn.aircraft.Aircraft.replace`) or the pseudo-keys
        of :data:`PSEUDO_KEYS`; all broadcast together.

    Returns
    -------
    BatchAircraft

    Raises
    ------
    KeyError
        For an unknown key.
    ValueError
        If a case fails the checks of :meth:`~flightdyn.aircraft.Aircraft.replace`, or if ``static_margin``
        and ``Cmalpha`` are both given.
    """
    changes = dict(changes)
    sm = changes.pop("static_margin", None)
    if sm is not None and "Cmalpha" in changes:
        raise ValueError("give static_margin or Cmalpha, not both")
    base = ac.values
    for key in changes:
        if key not in base:
            raise KeyError(f"unknown data key '{key}' (pseudo-keys: {', '.join(PSEUDO_KEYS)})")
    arrays = {k: np.asarray(v, dtype=float) for k, v in changes.items()}
    if sm is not None:
        arrays["static_margin"] = np.asarray(sm, dtype=float)
    shape = np.broadcast_shapes(*(a.shape for a in arrays.values())) if arrays else ()
    values = {k: np.broadcast_to(np.asarray(arrays.get(k, v), dtype=float), shape) for k, v in base.items()}
    if sm is not None:
        values["Cmalpha"] = np.broadcast_to(-values["CLalpha"] * arrays["static_margin"], shape)
    for fld, bad, expected in physical_violations(values):  # the checks of Aircraft.replace, on every case
        n = int(np.count_nonzero(bad))
        first = tuple(np.argwhere(np.broadcast_to(bad, np.shape(bad)))[0].tolist()) if np.ndim(bad) else ()
        key = fld.partition(".")[2]
        shown = f" ({key} = {float(np.broadcast_to(values[key], np.shape(bad))[first]):g})" if key in values else ""
        raise ValueError(f"sweep: {fld}: {expected}; {n} case(s) fail, the first at index {first}{shown}")
    return BatchAircraft(shape=tuple(shape), axes=ac.axes, **values)


@dataclass(frozen=True)
class ModeSweep:
    """One mode over all cases of a sweep (SI: rad/s and s).

    Arrays have the shape of the sweep; NaN where a figure does not apply (``None`` in
    :class:`~flightdyn.modes.Mode`) or the mode is absent (``kind == ""``).

    Attributes
    ----------
    name : str
    eigenvalue : numpy.ndarray of complex
        The representative root, as in :class:`~flightdyn.modes.Mode`.
    kind : numpy.ndarray of str
        ``"oscillatory"``, ``"real"``, ``"real-pair"`` or ``""`` (absent).
    wn, zeta, period, t_half, t_double, tau : numpy.ndarray of float
    """

    name: str
    eigenvalue: np.ndarray
    kind: np.ndarray
    wn: np.ndarray
    zeta: np.ndarray
    period: np.ndarray
    t_half: np.ndarray
    t_double: np.ndarray
    tau: np.ndarray

    @property
    def present(self) -> np.ndarray:
        """Boolean array: where the mode exists."""
        return self.kind != ""

    @property
    def stable(self) -> np.ndarray:
        """Boolean array: where the mode decays (False where absent)."""
        return np.where(self.present, self.eigenvalue.real < 0, False)


@dataclass(frozen=True)
class SweepResult:
    """What :func:`sweep` returns.

    Attributes
    ----------
    shape : tuple of int
        Broadcast shape of the changes.
    parameters : Mapping[str, numpy.ndarray]
        The changes as given (pseudo-keys included), broadcast to ``shape``.
    modes : Mapping[str, ModeSweep]
        One entry per name of :data:`MODE_NAMES`; also ``result["short-period"]``.
    eigenvalues : Mapping[str, numpy.ndarray]
        ``"longitudinal"`` and ``"lateral"``: all four roots of each case, shape ``shape + (4,)``;
        longitudinal: short-period roots first, then the phugoid's; lateral: by decreasing magnitude.
    A : Mapping[str, numpy.ndarray]
        The state matrices, shape ``shape + (4, 4)`` (states as in :mod:`flightdyn.linear`, without
        the heading).
    identification : Mapping[str, Identification]
        ``"longitudinal"`` and ``"lateral"``: the named roots of the flattened stack.
    """

    shape: tuple
    parameters: Mapping[str, np.ndarray]
    modes: Mapping[str, ModeSweep]
    eigenvalues: Mapping[str, np.ndarray]
    A: Mapping[str, np.ndarray] = field(repr=False)
    identification: Mapping[str, Identification] = field(repr=False)

    def __getitem__(self, name: str) -> ModeSweep:
        return self.modes[name]

    def __len__(self) -> int:
        return int(np.prod(self.shape, dtype=int))

    def modes_at(self, index, shapes=None) -> dict[str, dict[str, Mode | None]]:
        """The modes of one case, as :func:`flightdyn.modes.modes` gives them for that airplane.

        Parameters
        ----------
        index : int or tuple of int
            A flat index, or an index into ``shape``.
        shapes : collection of str, optional
            The modes whose eigenvector shape to compute; all by default.  The others have an empty
            ``shape`` and ``reference``.

        Returns
        -------
        dict
            ``{"longitudinal": {...}, "lateral": {...}}`` of :class:`~flightdyn.modes.Mode`, named by the
            sweep's identification.
        """
        i = int(np.ravel_multi_index(index, self.shape)) if isinstance(index, tuple) else int(index)

        def at(d):
            return {k: v[i] for k, v in d.items()}

        out = {}
        for group, (states, kinds, members, vals, vecs, reps, figs) in self._cases.items():
            found = _named(group, at(kinds), at(members), vals[i], vecs[i], states, at(reps), at(figs), shapes=shapes)
            if group == "lateral" and found.get("roll-spiral") is None:
                found.pop("roll-spiral", None)
            out[group] = found
        return out

    @cached_property
    def _cases(self) -> dict:
        """Per group, as lists over the cases: the states, kinds, root indices, roots, matched
        eigenvectors, representative roots and figures of every name."""
        out = {}
        for group, states in (("longitudinal", LONGITUDINAL_STATES), ("lateral", LATERAL_STATES[:4])):
            ident = self.identification[group]
            vals = ident.eigenvalues
            w, V = np.linalg.eig(self.A[group].reshape(-1, 4, 4))
            order = np.argmin(np.abs(w[:, None, :] - vals[:, :, None]), axis=-1)
            vecs = np.take_along_axis(V, order[:, None, :], -1)
            kinds = {k: v.tolist() for k, v in ident.kinds.items()}
            members = {k: [[j for j in row if j >= 0] for row in v.tolist()] for k, v in ident.groups.items()}
            reps = {k: self.modes[k].eigenvalue.reshape(-1).tolist() for k in kinds}
            # NaN: the figure does not apply
            columns = {
                k: [[None if x != x else x for x in getattr(self.modes[k], f).reshape(-1).tolist()] for f in _FIGURES]
                for k in kinds
            }
            figs = {k: [dict(zip(_FIGURES, row)) for row in zip(*cols)] for k, cols in columns.items()}
            out[group] = (states, kinds, members, vals.tolist(), vecs, reps, figs)
        return out


def sweep(ac: Aircraft, **changes) -> SweepResult:
    """Natural modes of many variations of ``ac`` at once.

    Parameters
    ----------
    ac : Aircraft
        The base airplane.
    **changes : array_like
        Data keys of ``ac`` (``Cmalpha=np.linspace(-1.5, -0.3, 1000)``, ``qbar=...``), in SI units as for
        :meth:`~flightdyn.aircraft.Aircraft.replace`, or pseudo-keys (:data:`PSEUDO_KEYS`); all broadcast
        together, scalars allowed.

    Returns
    -------
    SweepResult

    Raises
    ------
    KeyError, ValueError
        As :func:`batch_aircraft`.

    Notes
    -----
    Case ``i`` gives the same modes as ``flightdyn.modes.modes(ac.replace(**{k: v[i] ...}))``.  A
    change touches only its own key: changing ``qbar`` does not re-trim the airplane (``CL1`` stays),
    and ``cg`` is not used by the linear model; to move the centre of gravity pass
    :func:`flightdyn.equilibrium.cg_transfer`'s (or :func:`flightdyn.equilibrium.loading`'s) changes.
    """
    batch = batch_aircraft(ac, **changes)
    shape = batch.shape
    # A = E^-1 A' as in flightdyn.linear (the input matrices are not needed here)
    A_lon = np.linalg.solve(*longitudinal_descriptor(batch)[:2]).reshape(-1, 4, 4)
    A_lat = np.linalg.solve(*lateral_descriptor(batch)[:2]).reshape(-1, 4, 4)
    U1 = np.broadcast_to(np.asarray(batch.V, dtype=float), shape).reshape(-1)
    lon = identify("longitudinal", A_lon, U1=U1)
    lat = identify("lateral", A_lat)
    modes = {}
    for name in MODE_NAMES:
        ident = lon if MODES[name].group == "longitudinal" else lat
        lam = ident.representative(name)
        figs = {k: v.reshape(shape) for k, v in figures(lam).items()}
        modes[name] = ModeSweep(name=name, eigenvalue=lam.reshape(shape), kind=ident.kinds[name].reshape(shape), **figs)
    rows = np.arange(len(U1))[:, None]
    lon_vals = np.concatenate([lon.eigenvalues[rows, lon.groups[k]] for k in ("short-period", "phugoid")], -1)
    lat_vals = np.take_along_axis(lat.eigenvalues, np.argsort(-np.abs(lat.eigenvalues), -1, kind="stable"), -1)
    params = {k: np.broadcast_to(np.asarray(v, dtype=float), shape) for k, v in changes.items()}
    return SweepResult(
        shape=shape,
        parameters=MappingProxyType(params),
        modes=MappingProxyType(modes),
        eigenvalues=MappingProxyType(
            {"longitudinal": lon_vals.reshape(shape + (4,)), "lateral": lat_vals.reshape(shape + (4,))}
        ),
        A=MappingProxyType({"longitudinal": A_lon.reshape(shape + (4, 4)), "lateral": A_lat.reshape(shape + (4, 4))}),
        identification=MappingProxyType({"longitudinal": lon, "lateral": lat}),
    )
