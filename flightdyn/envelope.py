"""Flight conditions, and MIL-F-8785C levels over grids of loadings.

:data:`CONDITIONS` names bundled data sets with their flight-phase category; :func:`level_map`
sweeps one over centre of gravity and mass and rates every case (``flightdyn.handling.levels``).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from types import MappingProxyType

import numpy as np

from . import handling as hq
from .aircraft import Aircraft
from .equilibrium import loading
from .sweep import SweepResult, batch_aircraft, sweep

__all__ = [
    "Condition", "CONDITIONS", "LEVEL_MODES", "UNRATED_CODE", "LevelMap", "sweep_levels", "level_map",
]  # fmt: skip


@dataclass(frozen=True)
class Condition:
    """A flight condition: data set name, short label, flight-phase category and its description."""

    name: str
    label: str
    category: str
    phase: str


#: Three bundled data sets (approach, cruise, high cruise) as flight conditions, by data set name, in order of altitude.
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
#: The modes a map rates (:data:`flightdyn.handling.LEVEL_MODES`).
LEVEL_MODES = hq.LEVEL_MODES
#: The code of a mode a clause does not rate (:data:`flightdyn.handling.UNRATED`) in the integer maps.
UNRATED_CODE = 0


def sweep_levels(res: SweepResult, nalpha, category: str, klass: str = "III") -> dict[str, np.ndarray]:
    """The MIL-F-8785C level of each mode in every case of a sweep.

    Each case's modes (:meth:`~flightdyn.sweep.SweepResult.modes_at`) are rated by :func:`flightdyn.handling.levels`.

    Parameters
    ----------
    res : SweepResult
    nalpha : array_like
        Load factor per angle of attack of every case, g/rad (:func:`flightdyn.handling.n_alpha`).
    category : {"A", "B", "C"}
    klass : {"I", "II-L", "II-C", "III", "IV"}
        The airplane's class (:func:`flightdyn.handling.aircraft_class`); Class III by default.

    Returns
    -------
    dict of str to numpy.ndarray
        ``LEVEL_MODES`` -> integer levels of the sweep's shape: 1-3 the level, 4 fails Level 3,
        :data:`UNRATED_CODE` not rated.
    """
    klass = hq.aircraft_class(klass)
    nal = np.broadcast_to(np.asarray(nalpha, dtype=float), res.shape).reshape(-1)
    out = {name: np.empty(len(res), dtype=int) for name in LEVEL_MODES}
    for i in range(len(res)):
        for name, level in hq.levels(res.modes_at(i, shapes=hq.SHAPES_READ), nal[i], category, klass).items():
            out[name][i] = UNRATED_CODE if level == hq.UNRATED else level
    return {k: v.reshape(res.shape) for k, v in out.items()}


@dataclass(frozen=True)
class LevelMap:
    """The modes and levels of one flight condition over a grid of loadings.

    Attributes
    ----------
    condition : Condition
    aircraft : Aircraft
        The data set at its own loading.
    cg, m : numpy.ndarray
        Centre-of-gravity positions, fraction of :math:`\\bar c` (first axis of the grid); masses, kg (second axis).
    result : SweepResult
        The sweep, shape ``(len(cg), len(m))``.
    levels, changes : dict
        :func:`sweep_levels`; the data changes of every case (:func:`flightdyn.equilibrium.loading`).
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
    cg, m : sequence of float
        Centre-of-gravity positions, fraction of :math:`\\bar c`; masses, kg.
    category : {"A", "B", "C"}, optional
        The flight-phase category; by default the condition's.

    Returns
    -------
    LevelMap
        Rated in the data's airplane class (``[aircraft] class``; Class III when none is named).

    Raises
    ------
    ValueError
        If ``name`` is not in ``CONDITIONS`` and ``category`` is not given.
    """
    from . import load

    cond = CONDITIONS.get(name)
    if category is None and cond is None:
        raise ValueError(f"{name!r} is not one of the conditions {', '.join(CONDITIONS)}: give the category")
    category = cond.category if category is None else category
    cond = cond or Condition(name, name, category, "")
    ac = load(name)
    cg, m = np.asarray(cg, dtype=float), np.asarray(m, dtype=float)
    changes = loading(ac, cg=cg[:, None], m=m[None, :])
    res = sweep(ac, **changes)
    batch = batch_aircraft(ac, **changes)
    klass = hq.aircraft_class(getattr(ac, "aircraft_class", ""))
    return LevelMap(cond, ac, cg, m, res, sweep_levels(res, hq.n_alpha(batch), category, klass), changes)
