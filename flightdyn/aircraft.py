"""Aircraft data: the schema, loading from TOML, units and validation.

A data set is one airplane at one flight condition: geometry, mass and inertia, the flight
condition, the steady-state coefficients and the dimensionless stability and control derivatives,
all in stability axes except, optionally, the inertias.  A value in a data file is one of

* a plain number, in SI units (angles in radians, derivatives per radian);
* a string with one number and its units, ``"5500 ft**2"``, ``"2.5 deg"``, ``"0.0768 1/deg"``,
  converted by :mod:`pint` (a unit of the wrong dimension, or a comma in the number, is an error);
* an inline table ``{ value = <number or string>, source = "..." }``.

Bad data raise :class:`DataError`, naming the file, the field (``section.key``), the value as
written and what was expected.
"""

from __future__ import annotations

import difflib
import functools
import json
import math
import re
import stat
import tomllib
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from importlib import resources
from pathlib import Path
from types import MappingProxyType
from typing import Any, Generic, TypeVar

import numpy as np

from .atmosphere import G0
from .notation import data_latex

__all__ = [
    "Aircraft", "AircraftData", "LATEX", "unit_registry", "physical_violations", "principal_inertias", "DataError",
    "SCHEMA", "SECTION_OF", "OPTIONAL_DEFAULTS", "SHAPE_KEYS", "STATION_KEYS", "PROPULSION_KEYS", "MAX_FILE_BYTES",
    "bundled", "load", "loads", "from_dict",
]  # fmt: skip

#: Largest data file read, bytes: a data set is a few kilobytes.
MAX_FILE_BYTES = 1_000_000


class DataError(ValueError):
    """An aircraft data file that cannot be used.

    Parameters
    ----------
    source : str
        The file (or ``"<string>"``) the data came from.
    field : str or None
        ``section.key`` of the offending entry, or ``None`` for file-level problems.
    value : object
        The offending value as written (a string is shown in double quotes), or ``_MISSING``.
    expected : str
        What was expected instead.
    """

    def __init__(self, source: str, field: str | None, value: Any, expected: str):
        self.source, self.field, self.value, self.expected = source, field, value, expected
        where = f"{source}: {field}" if field else source
        shown = "" if value is _MISSING else f" = {_shown(value)}"
        super().__init__(f"{where}{shown}: {expected}")


class _Missing:
    def __repr__(self) -> str:
        return "<missing>"


_MISSING: Any = _Missing()


def _shown(value: Any) -> str:
    """A value as the user wrote it: strings in TOML's double quotes, numbers as they are."""
    if isinstance(value, str):
        return json.dumps(value, ensure_ascii=False)
    if isinstance(value, _SI):
        return f"{value.value:.6g} {value.unit}" if value.unit else f"{value.value:.6g}"
    return repr(value)


@dataclass(frozen=True)
class _SI:
    """An SI number with its unit, for messages about values that were not written by hand."""

    value: float
    unit: str


# Schema: section -> key -> (SI unit, description); "" is dimensionless (angles in rad, derivatives per rad).
_LEN, _AREA, _MASS, _INERTIA = "m", "m**2", "kg", "kg*m**2"
_SPEED, _PRESSURE, _ANGLE = "m/s", "Pa", ""

#: Every data key, by section: ``SCHEMA[section][key] == (SI unit, description)``.
SCHEMA: Mapping[str, Mapping[str, tuple[str, str]]] = MappingProxyType(
    {
        "geometry": {
            "S": (_AREA, "wing reference area"),
            "cbar": (_LEN, "mean aerodynamic chord"),
            "b": (_LEN, "wing span"),
        },
        "mass": {
            "m": (_MASS, "mass"),
            "Ixx": (_INERTIA, "rolling moment of inertia"),
            "Iyy": (_INERTIA, "pitching moment of inertia"),
            "Izz": (_INERTIA, "yawing moment of inertia"),
            "Ixz": (_INERTIA, "product of inertia, integral of x z dm"),
        },
        "flight_condition": {
            "h": (_LEN, "altitude"),
            "mach": ("", "Mach number"),
            "V": (_SPEED, "true airspeed U1"),
            "qbar": (_PRESSURE, "dynamic pressure"),
            "alpha": (_ANGLE, "steady angle of attack alpha1 (body x-axis to stability x-axis)"),
            "gamma": (_ANGLE, "steady flight-path angle gamma1 (= theta1 in stability axes)"),
            "cg": ("", "centre-of-gravity position, fraction of cbar aft of the leading edge"),
        },
        "steady": {
            "CL1": ("", "steady lift coefficient"),
            "CD1": ("", "steady drag coefficient"),
            "CTx1": ("", "steady thrust coefficient along x"),
            "Cm1": ("", "steady pitching-moment coefficient (aerodynamic)"),
            "CmT1": ("", "steady pitching-moment coefficient due to thrust"),
        },
        "longitudinal": {
            "CD0": ("", "drag coefficient at zero angle of attack"),
            "CDu": ("", "speed derivative of drag, dCD/d(u/U1)"),
            "CDalpha": ("", "dCD/dalpha, per rad"),
            "CTxu": ("", "speed derivative of thrust, dCTx/d(u/U1)"),
            "CL0": ("", "lift coefficient at zero angle of attack"),
            "CLu": ("", "speed derivative of lift, dCL/d(u/U1)"),
            "CLalpha": ("", "lift-curve slope, per rad"),
            "CLalphadot": ("", "dCL/d(alphadot cbar/2U1), per rad"),
            "CLq": ("", "dCL/d(q cbar/2U1), per rad"),
            "Cm0": ("", "pitching-moment coefficient at zero angle of attack"),
            "Cmu": ("", "speed derivative of pitching moment, dCm/d(u/U1)"),
            "Cmalpha": ("", "dCm/dalpha, per rad"),
            "Cmalphadot": ("", "dCm/d(alphadot cbar/2U1), per rad"),
            "Cmq": ("", "dCm/d(q cbar/2U1), per rad"),
            "CmTu": ("", "speed derivative of thrust pitching moment"),
            "CmTalpha": ("", "angle-of-attack derivative of thrust pitching moment, per rad"),
        },
        "lateral": {
            "Clbeta": ("", "dihedral effect, per rad"),
            "Clp": ("", "roll damping, per rad"),
            "Clr": ("", "rolling moment due to yaw rate, per rad"),
            "Cybeta": ("", "side force due to sideslip, per rad"),
            "Cyp": ("", "side force due to roll rate, per rad"),
            "Cyr": ("", "side force due to yaw rate, per rad"),
            "Cnbeta": ("", "weathercock stability, per rad"),
            "CnTbeta": ("", "thrust yawing moment due to sideslip, per rad"),
            "Cnp": ("", "yawing moment due to roll rate, per rad"),
            "Cnr": ("", "yaw damping, per rad"),
        },
        "control": {
            "CDde": ("", "drag due to elevator, per rad"),
            "CLde": ("", "lift due to elevator, per rad"),
            "Cmde": ("", "pitching moment due to elevator, per rad"),
            "CDih": ("", "drag due to stabiliser incidence, per rad"),
            "CLih": ("", "lift due to stabiliser incidence, per rad"),
            "Cmih": ("", "pitching moment due to stabiliser incidence, per rad"),
            "Clda": ("", "rolling moment due to aileron, per rad"),
            "Cldr": ("", "rolling moment due to rudder, per rad"),
            "Cyda": ("", "side force due to aileron, per rad"),
            "Cydr": ("", "side force due to rudder, per rad"),
            "Cnda": ("", "yawing moment due to aileron, per rad"),
            "Cndr": ("", "yawing moment due to rudder, per rad"),
        },
        "limits": {
            "de_min": ("", "elevator travel, trailing edge up (negative), rad"),
            "de_max": ("", "elevator travel, trailing edge down, rad"),
            "ih_min": ("", "stabiliser travel, trailing edge up (nose-up trim, negative), rad"),
            "ih_max": ("", "stabiliser travel, trailing edge down, rad"),
            "da_max": ("", "aileron travel either way, rad"),
            "dr_max": ("", "rudder travel either way, rad"),
            "alpha_max": ("", "largest angle of attack of the reference line for which the linear lift holds, rad"),
        },
    }
)

#: The section of every numeric data key: ``SECTION_OF["CLalpha"] == "longitudinal"``.
SECTION_OF: Mapping[str, str] = MappingProxyType({k: s for s, keys in SCHEMA.items() for k in keys})
_KEYS = tuple(SECTION_OF)

#: LaTeX symbol of every data key (:func:`flightdyn.notation.data_latex`).
LATEX: Mapping[str, str] = MappingProxyType({k: data_latex(k) for k in _KEYS})


#: Keys that may be omitted, with the value used instead.
OPTIONAL_DEFAULTS: Mapping[str, float] = MappingProxyType(
    {"gamma": 0.0, "cg": 0.25}  # level flight, quarter chord
    | dict.fromkeys(("CD0", "CL0", "Cm0", "Cm1", "CmT1", "CmTu", "CmTalpha", "CnTbeta"), 0.0)
    # no trimmable stabiliser: it has no effect (trim with the elevator)
    | dict.fromkeys(("CDih", "CLih", "Cmih"), 0.0)
    # no stated limit: unlimited travel
    | {"de_min": -math.inf, "de_max": math.inf, "ih_min": -math.inf, "ih_max": math.inf}
    | dict.fromkeys(("da_max", "dr_max", "alpha_max"), math.inf)
)

_STRING_KEYS = {
    "aircraft": {"name": True, "source": True, "description": False, "conventions": False, "class": False},
    "mass": {"axes": True},
}
_AXES = ("body", "stability")
#: The optional ``[shape]`` section: the drawing of the 3-D view (flightdyn.airframe), not data of
#: the dynamics.  key -> (kind, what it is); lengths in m (or with units), angles in deg.
SHAPE_KEYS: Mapping[str, tuple[str, str]] = MappingProxyType(
    {
        "fuselage_length": ("length", "overall length of the fuselage"),
        "fuselage_diameter": ("length", "diameter of the fuselage"),
        "sweep": ("angle", "quarter-chord sweep of the wing (deg)"),
        "dihedral": ("angle", "dihedral of the wing (deg)"),
        "taper": ("fraction", "tip chord over root chord of the wing"),
        "wing": ("choice", '"low" or "high": where the wing meets the fuselage'),
        "tail_span": ("length", "span of the horizontal tail"),
        "tail_sweep": ("angle", "quarter-chord sweep of the horizontal tail (deg)"),
        "fin_height": ("length", "height of the fin above the fuselage"),
        "fin_sweep": ("angle", "leading-edge sweep of the fin (deg)"),
        "engines": ("list", "spanwise stations of the wing's engines, fractions of the semispan (each side)"),
        "upper_deck": ("flag", "a hump on the forward fuselage (the 747's upper deck)"),
    }
)
#: The optional ``[stations]`` section: points of the cabin where the accelerations a person feels are
#: computed (flightdyn.turbulence).  key -> what it is; lengths in m (or with units), body axes with
#: the origin at the centre of gravity, x forward, z down.
STATION_KEYS: Mapping[str, str] = MappingProxyType(
    {
        "pilot_x": "the pilot's seat: distance ahead of the centre of gravity",
        "pilot_z": "the pilot's seat: distance below the centre of gravity (negative: above)",
        "aft_x": "the last row of the cabin: distance ahead of the centre of gravity (negative: behind)",
        "aft_z": "the last row of the cabin: distance below the centre of gravity (negative: above)",
    }
)
#: The optional ``[propulsion]`` section: the engines, for the asymmetric thrust of an engine failure
#: (flightdyn.equilibrium.engine_out, vmca).  key -> what it is.
PROPULSION_KEYS: Mapping[str, str] = MappingProxyType(
    {
        "engine_y": "spanwise position of each engine, from the left (engine 1) to the right, m (right positive)",
        "engine_x": "position of each engine ahead of the centre of gravity, m (optional)",
        "thrust_max": "maximum take-off thrust of one engine at the data's flight condition, N",
        "windmill_drag": "drag of a failed, windmilling engine at the data's flight condition, N (default 0)",
    }
)
#: The airplane classes of MIL-F-8785C (section 1.3.1) that ``[aircraft] class`` may name.
AIRCRAFT_CLASSES = ("I", "II", "II-L", "II-C", "III", "IV")
_SECTIONS = ("aircraft", *SCHEMA, "shape", "stations", "propulsion")
_POSITIVE = ("S", "cbar", "b", "m", "Ixx", "Iyy", "Izz", "V", "qbar", "mach")
#: key -> (low, high, what the value is): values outside are refused at load time
#: (:func:`flightdyn.check.check` warns about the merely unusual).
_PLAUSIBLE = {
    "S": (1e-3, 1e4, "a wing area in m^2"),
    "cbar": (1e-2, 100.0, "a mean aerodynamic chord in m"),
    "b": (1e-2, 1000.0, "a wing span in m"),
    "m": (1e-2, 1e7, "a mass in kg"),
    "Ixx": (1e-8, 1e11, "a moment of inertia in kg m^2"),
    "Iyy": (1e-8, 1e11, "a moment of inertia in kg m^2"),
    "Izz": (1e-8, 1e11, "a moment of inertia in kg m^2"),
    "Ixz": (-1e11, 1e11, "a product of inertia in kg m^2"),
    "h": (-1000.0, 100_000.0, "an altitude in m"),
    "V": (0.1, 5000.0, "a true airspeed in m/s"),
    "qbar": (1e-3, 1e7, "a dynamic pressure in Pa"),
    "mach": (0.0, 10.0, "a Mach number"),
    "cg": (-1.0, 2.0, "a fraction of cbar aft of the wing's leading edge (0.25 = quarter chord)"),
}
#: The largest magnitude of a dimensionless coefficient or derivative (per radian) any airplane has.
COEFFICIENT_BOUND = 1000.0
#: Keys that are angles (plain numbers in radians, or "... deg").
ANGLE_KEYS = frozenset({"alpha", "gamma", "de_min", "de_max", "ih_min", "ih_max", "da_max", "dr_max", "alpha_max"})
#: Keys that are derivatives per angle (plain numbers per radian, or "... 1/deg").
PER_ANGLE_KEYS = frozenset(
    k for section, keys in SCHEMA.items() if section != "limits" for k, (_u, d) in keys.items() if "per rad" in d
)
_COEFFICIENTS = tuple(k for s in ("steady", "longitudinal", "lateral", "control") for k in SCHEMA[s])
_LIMITS = tuple(SCHEMA["limits"])


T = TypeVar("T")


@dataclass(frozen=True, kw_only=True)
class AircraftData(Generic[T]):
    """The numeric data of an airplane at a flight condition: one field per key of :data:`SCHEMA`, SI.

    :class:`Aircraft` holds numbers (``AircraftData[float]``), :class:`flightdyn.sweep.BatchAircraft`
    arrays of cases (``AircraftData[numpy.ndarray]``).
    """

    __annotations__.update(dict.fromkeys(_KEYS, "T"))  # one field per data key, in the order of SCHEMA
    #: The axes of the inertias ``Ixx, Izz, Ixz``: ``"body"`` or ``"stability"``.
    axes: str = "stability"

    @property
    def g(self) -> float:
        """Standard gravity, m/s² (9.80665)."""
        return G0

    @property
    def theta1(self) -> T:
        """Steady pitch attitude in stability axes, rad: equal to the flight-path angle."""
        return self.gamma

    @property
    def values(self) -> Mapping[str, T]:
        """Every data key and its value, in the order of :data:`SCHEMA`."""
        return MappingProxyType({k: getattr(self, k) for k in _KEYS})

    def __getitem__(self, key: str) -> T:
        if "." in key:
            section, _, key = key.partition(".")
            if SECTION_OF.get(key) != section:
                raise KeyError(f"{section}.{key}")
        if key not in SECTION_OF:
            raise KeyError(key)
        return getattr(self, key)


@dataclass(frozen=True, kw_only=True)
class Aircraft(AircraftData[float]):
    """One airplane at one flight condition, in SI units.

    Every data key of :data:`SCHEMA` is a field (``ac.CLalpha``), also reached as
    ``ac["section.key"]`` or ``ac["key"]``.  Immutable: use :meth:`replace`.  ``str(ac)`` is one
    line; :meth:`table` lists every value with its source.

    Attributes
    ----------
    name, source, description, conventions : str
        From the ``[aircraft]`` section (``description`` and ``conventions`` ``""`` if not given).
    aircraft_class : str
        Its ``class``, the airplane class of MIL-F-8785C (``"I"`` to ``"IV"``, ``"II-L"``,
        ``"II-C"``) as written; ``""`` if not given.
    shape : Mapping
        The ``[shape]`` section (:data:`SHAPE_KEYS`, SI and degrees) for the 3-D view; empty if not given.
    stations : Mapping
        The ``[stations]`` section (:data:`STATION_KEYS`, m, body axes from the centre of gravity,
        x forward, z down); empty if not given.
    propulsion : Mapping
        The ``[propulsion]`` section (:data:`PROPULSION_KEYS`): ``engine_y`` and ``engine_x`` as tuples (m),
        ``thrust_max`` and ``windmill_drag`` (N); empty if not given.
    station_sources, propulsion_sources : Mapping
        ``key -> source`` for the entries of ``[stations]`` and ``[propulsion]`` that carried a ``source``.
    axes : {"body", "stability"}
        The axes in which the inertias ``Ixx, Izz, Ixz`` are given.
    provenance : Mapping[str, str]
        ``key -> source`` for the values whose entry carried a ``source``.
    defaults : frozenset of str
        The optional keys that were absent and took their default.
    written : Mapping[str, object]
        ``key -> value`` as written in the file (before unit conversion).
    path : str
        Where the data were read from.
    """

    name: str
    source: str
    provenance: Mapping[str, str] = field(default_factory=dict)
    path: str = "<dict>"
    description: str = ""
    conventions: str = ""
    aircraft_class: str = ""
    shape: Mapping[str, Any] = field(default_factory=dict, compare=False)
    stations: Mapping[str, float] = field(default_factory=dict, compare=False)
    station_sources: Mapping[str, str] = field(default_factory=dict, repr=False, compare=False)
    propulsion: Mapping[str, Any] = field(default_factory=dict, compare=False)
    propulsion_sources: Mapping[str, str] = field(default_factory=dict, repr=False, compare=False)
    defaults: frozenset = frozenset()
    written: Mapping[str, Any] = field(default_factory=dict, repr=False, compare=False)

    def __getattr__(self, key: str) -> float:
        # only reached for names that are not fields
        if key.startswith("__"):
            raise AttributeError(key)
        raise AttributeError(f"'Aircraft' has no attribute or data key '{key}'{_suggest(key, _KEYS)}")

    def __repr__(self) -> str:
        return f"Aircraft({self.name!r}, path={self.path!r})"

    def __str__(self) -> str:
        return (
            f"{self.name}: h {self.h:,.0f} m, M {self.mach:.3g}, U1 {self.V:.1f} m/s, "
            f"qbar {self.qbar:,.0f} Pa, alpha1 {math.degrees(self.alpha):.2f} deg ({self.path})"
        )

    def table(self) -> str:
        """Every value, SI, with its unit and source: one line per key, by section."""
        lines = [f"{self.name} ({self.path})", f"source: {self.source}"]
        for section, keys in SCHEMA.items():
            lines.append(f"[{section}]")
            for key, (unit, _) in keys.items():
                src = "default" if key in self.defaults else self.provenance.get(key, "")
                lines.append(f"  {key:<11} {getattr(self, key):>16.6g} {unit or '-':<8} {src}")
        return "\n".join(lines)

    def replace(self, **changes: float | str) -> Aircraft:
        """Return a validated copy with some data keys (SI numbers) or string fields (``axes``, ``name``...) changed.

        Examples
        --------
        >>> import flightdyn as fd
        >>> ac = fd.load("b747-200-cruise")
        >>> ac.replace(Cmalpha=-0.5).Cmalpha
        -0.5
        """
        kw: dict[str, Any] = {}
        for key, val in changes.items():
            if key in SECTION_OF:
                kw[key] = float(val)
            elif key in ("axes", "name", "source", "description", "conventions", "aircraft_class"):
                kw[key] = val
            else:
                raise KeyError(f"unknown data key '{key}'{_suggest(key, _KEYS)}")
        kw["defaults"] = self.defaults - set(changes)
        kw["written"] = MappingProxyType({k: v for k, v in self.written.items() if k not in changes})
        new = replace(self, **kw)
        _validate(new, self.path)
        return new

    def as_dict(self) -> dict[str, dict[str, float | str]]:
        """The data as nested ``section -> key -> value`` (SI), schema order."""
        out: dict[str, dict[str, float | str]] = {"aircraft": {"name": self.name, "source": self.source}}
        for section, keys in SCHEMA.items():
            out[section] = {k: getattr(self, k) for k in keys}
        out["mass"]["axes"] = self.axes
        return out


_UREG = None


def unit_registry():
    """The pint unit registry the data files' units are read with, created on first use.

    >>> round(unit_registry().Quantity(1.0, "ft").to("m").magnitude, 12)
    0.3048
    """
    global _UREG
    if _UREG is None:
        import pint

        _UREG = pint.UnitRegistry(autoconvert_offset_to_baseunit=True)
    return _UREG


def _suggest(name: str, options) -> str:
    near = difflib.get_close_matches(name, list(options), n=1, cutoff=0.5)
    if not near:
        near = [o for o in options if o.lower() == name.lower()]
    return f" (did you mean '{near[0]}'?)" if near else ""


# One number, then (optionally) units: "5500 ft**2", "-0.97e6 slug*ft**2", "0.0768 1/deg".
_NUMBER = r"[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?"
_QUANTITY = re.compile(rf"^\s*(?P<number>{_NUMBER})(?P<unit>.*?)\s*$")
# What a unit expression may contain: names, spaces, * / ( ), and integer exponents.
_UNIT_TOKENS = re.compile(r"^(?:\s*1\s*/)?(?:[A-Za-z_°µ\s*/()]|\*\*\s*-?\d+|\^\s*-?\d+)*$")


_UNPARSED = "cannot parse this as a quantity with units: expected one number followed by its units"
# The kind of unit a dimensionless key takes, by the power of the angle in it (pint takes radians for
# dimensionless, so "-0.358 deg" would otherwise pass for a derivative).
_ANGLE_POWER_KINDS = {
    1: 'an angle (a plain number of radians, or "... deg")',
    -1: 'a derivative per angle (a plain number per radian, or "... 1/deg")',
    0: "a pure number (a coefficient or a fraction), written without a unit",
}


def _to_si(raw: Any, si: str, src: str, fld: str) -> float:
    """Convert one raw value (number or unit string) to a float in SI."""
    fail = functools.partial(DataError, src, fld, raw)
    if isinstance(raw, bool) or not isinstance(raw, (int, float, str)):
        raise fail(f"expected a number or a string with units, got {type(raw).__name__}")
    value = raw
    if isinstance(raw, str):
        text = raw.strip()
        if not text:
            raise fail("expected a number or a string with units, got an empty string")
        if "," in text:
            digits = re.sub(r"[^0-9,]", "", text)
            hint = digits.replace(",", ".") if re.fullmatch(r"\d+,\d+", digits) else ""
            example = f"write {hint} if the comma is a decimal mark, " if hint else ""
            raise fail(
                "a comma in a number is ambiguous (decimal mark or thousands "
                f"separator?): {example}with a point as the decimal mark and no thousands separator"
            )
        match = _QUANTITY.match(text)
        if match is None:
            raise fail(_UNPARSED + ', e.g. "5500 ft**2" or "2.5 deg"')
        unit = match.group("unit").strip()
        if not _UNIT_TOKENS.match(unit) or re.search(r"[A-Za-z_)]\s+\d|\d\s+\d", unit):
            raise fail(_UNPARSED + ' (unit names, *, /, ** and integer powers), e.g. "0.0768 1/deg"')
        value = float(match.group("number"))
        if unit:  # else a bare number written as a string: SI
            ureg = unit_registry()
            try:
                q = ureg.Quantity(value, unit)
            except Exception as exc:  # pint raises many kinds of errors
                raise fail(
                    f"cannot parse this as a quantity with units ({type(exc).__name__}: unknown unit in '{unit}')"
                ) from None
            want = si or "dimensionless"
            try:
                if q.dimensionality != ureg.Quantity(1.0, want).dimensionality:
                    wanted = f"units of {want}" if si else "a dimensionless quantity (angles in rad or deg)"
                    raise fail(f"expected {wanted}, got units of {q.dimensionality}")
                if not si:  # the unit must be the kind the key is
                    key = fld.partition(".")[2]
                    power = int(round(dict(q.to_root_units().units._units).get("radian", 0)))
                    kind = 1 if key in ANGLE_KEYS else -1 if key in PER_ANGLE_KEYS else 0
                    if power != kind:
                        hint = f' (did you mean "{q.magnitude:g} 1/{unit}"?)' if kind == -1 and power == 1 else ""
                        raise fail(f"expected {_ANGLE_POWER_KINDS[kind]}, not {unit}{hint}")
                value = q.to(want).magnitude
            except DataError:
                raise
            except Exception as exc:
                raise fail(f"cannot convert to {want} ({type(exc).__name__})") from None
    try:
        value = float(value)
    except (TypeError, ValueError, OverflowError):
        raise fail("expected a real number") from None
    if not math.isfinite(value):
        raise fail("expected a finite number, not NaN or infinity")
    return value


def principal_inertias(Ixx, Iyy, Izz, Ixz) -> np.ndarray:
    """Principal moments of inertia, ascending (last axis), for scalars or arrays.

    The tensor is :math:`[[I_{xx}, 0, -I_{xz}], [0, I_{yy}, 0], [-I_{xz}, 0, I_{zz}]]`
    with :math:`I_{xz} = \\int xz\\,dm`.
    """
    ixx, iyy, izz, ixz = np.broadcast_arrays(*(np.asarray(x, dtype=float) for x in (Ixx, Iyy, Izz, Ixz)))
    zero = np.zeros_like(ixx)
    tensor = np.stack(
        [np.stack([ixx, zero, -ixz], -1), np.stack([zero, iyy, zero], -1), np.stack([-ixz, zero, izz], -1)], -2
    )
    return np.linalg.eigvalsh(tensor)


def physical_violations(values: Mapping[str, Any]):
    """The checks that make data unusable, on scalars or on arrays of cases.

    Yields ``(field, bad, expected)`` for each check that fails anywhere: ``field`` is
    ``section.key``, ``bad`` a boolean array (the cases that fail), ``expected`` a sentence.
    """
    for key in _KEYS:
        x = np.asarray(values[key], dtype=float)
        bad = np.isnan(x) if key in _LIMITS else ~np.isfinite(x)
        if np.any(bad):
            yield f"{SECTION_OF[key]}.{key}", bad, "expected a finite number, not NaN or infinity"
    for key in _POSITIVE:
        bad = ~(np.asarray(values[key]) > 0)
        if np.any(bad):
            yield f"{SECTION_OF[key]}.{key}", bad, "expected a positive value"
    for key, (low, high, what) in _PLAUSIBLE.items():
        x = np.asarray(values[key])
        bad = ~((x >= low) & (x <= high))
        if np.any(bad):
            yield (
                f"{SECTION_OF[key]}.{key}",
                bad,
                f"no airplane has this value: expected {what}, between {low:g} and {high:g}",
            )
    for key in _COEFFICIENTS:
        bad = ~(np.abs(np.asarray(values[key])) <= COEFFICIENT_BOUND)
        if np.any(bad):
            yield (
                f"{SECTION_OF[key]}.{key}",
                bad,
                f"no airplane has this value: expected a coefficient of magnitude at most {COEFFICIENT_BOUND:g} "
                "(per radian for a derivative)",
            )
    for key in ("alpha", "gamma"):
        bad = ~(np.abs(np.asarray(values[key])) < math.pi / 2)
        if np.any(bad):
            yield (
                f"flight_condition.{key}",
                bad,
                "expected an angle between -90 and 90 deg (radians if a plain number)",
            )
    for key in _LIMITS:
        x = np.asarray(values[key], dtype=float)
        bad = np.isfinite(x) & ~(np.abs(x) <= math.pi / 2)
        if np.any(bad):
            yield f"limits.{key}", bad, "expected an angle between -90 and 90 deg (radians if a plain number)"
    for low, high in (("de_min", "de_max"), ("ih_min", "ih_max")):
        bad = ~((np.asarray(values[low]) <= 0) & (np.asarray(values[high]) >= 0))
        if np.any(bad):
            yield f"limits.{low}", bad, f"expected {low} <= 0 <= {high}: the travel includes the neutral position"
    for key in ("da_max", "dr_max"):
        bad = ~(np.asarray(values[key]) > 0)
        if np.any(bad):
            yield f"limits.{key}", bad, "expected a positive travel"
    bad = ~(np.asarray(values["alpha_max"]) > np.asarray(values["alpha"]))
    if np.any(bad):
        yield "limits.alpha_max", bad, "expected an angle above the steady angle of attack alpha"
    # a rigid body: positive definite inertia tensor, principal moments with I1 + I2 >= I3
    ixx, iyy, izz, ixz = (np.asarray(values[k], dtype=float) for k in ("Ixx", "Iyy", "Izz", "Ixz"))
    principal = principal_inertias(ixx, iyy, izz, ixz)
    bad = (ixx * izz - ixz * ixz <= 0) | (principal[..., 0] <= 0)
    if np.any(bad):
        yield (
            "mass.Ixz",
            bad,
            "no rigid body has this inertia tensor: need Ixz^2 < Ixx*Izz so that the tensor is positive definite",
        )
        return
    bad = principal[..., 0] + principal[..., 1] < principal[..., 2] * (1 - 1e-9)
    if np.any(bad):
        yield (
            "mass",
            bad,
            "no rigid body has these inertias: the two smaller principal moments must add up "
            "to at least the largest (triangle inequality)",
        )


def _hint(key: str, value: float, written: Any) -> str:
    """A likely cause of an impossible value, or ''."""
    if key in ("cg", "mach"):
        low, high, _ = _PLAUSIBLE[key]
        if low <= value / 100 <= high:
            return f"; did you mean {value / 100:g} (not a percentage)?"
    if key in ANGLE_KEYS and not isinstance(written, str) and abs(value) < 360:
        return f'; plain numbers are radians: for degrees write "{value:g} deg"'
    return ""


def _validate(ac: AircraftData[float], src: str) -> None:
    """Raise :class:`DataError` for the first failed check of :func:`physical_violations`."""
    if ac.axes not in _AXES:
        raise DataError(src, "mass.axes", ac.axes, 'expected "body" or "stability"' + _suggest(ac.axes, _AXES))
    written = getattr(ac, "written", {})
    values = ac.values
    for fld, _bad, expected in physical_violations(values):
        key = fld.partition(".")[2]
        if fld == "mass":
            p = principal_inertias(ac.Ixx, ac.Iyy, ac.Izz, ac.Ixz)
            expected += f" (principal moments {p[0]:.6g}, {p[1]:.6g}, {p[2]:.6g} kg m^2)"
            raise DataError(src, fld, _MISSING, expected)
        raw = written.get(key, _SI(values[key], SCHEMA[SECTION_OF[key]][key][0]))
        if fld == "mass.Ixz":
            expected = expected.replace("Ixx*Izz", f"Ixx*Izz = {ac.Ixx * ac.Izz:.6g} (kg m^2)^2")
        raise DataError(src, fld, raw, expected + _hint(key, values[key], raw))


def _entry(raw: Any, source: str, fld: str, key: str, sources: dict[str, str] | None) -> Any:
    """The value of a data entry, plain or ``{ value = ..., source = "..." }``; its source goes into ``sources``."""
    if isinstance(raw, Mapping):
        if "value" not in raw or set(raw) - {"value", "source"}:
            raise DataError(source, fld, dict(raw), 'expected an inline table { value = ..., source = "..." }')
        if "source" in raw and sources is not None:  # None: a [shape] entry, whose source is not read
            if not isinstance(raw["source"], str):
                raise DataError(source, fld + ".source", raw["source"], "expected a string")
            sources[key] = raw["source"]
        return raw["value"]
    return raw


def _entries(table: Mapping[str, Any], section: str, keys: Mapping[str, Any], source: str, sources):
    """``(key, field, value)`` of each entry of an optional section, refusing unknown keys."""
    for key, raw in table.items():
        fld = f"{section}.{key}"
        if key not in keys:
            raise DataError(source, fld, raw, f"unknown key{_suggest(key, tuple(keys))}")
        yield key, fld, _entry(raw, source, fld, key, sources)


def _shape(table: Mapping[str, Any], source: str) -> dict[str, Any]:
    """The ``[shape]`` section checked and in SI (lengths) and degrees (angles)."""
    out: dict[str, Any] = {}
    for key, fld, raw in _entries(table, "shape", SHAPE_KEYS, source, None):
        kind = SHAPE_KEYS[key][0]
        out[key] = raw  # a choice or a flag: as written
        if kind == "length":
            out[key] = _to_si(raw, "m", source, fld)
            if not 0 < out[key] < 1000:
                raise DataError(source, fld, raw, "a length in m, more than 0 and less than 1000")
        elif kind in ("angle", "fraction"):
            deg = kind == "angle"
            if isinstance(raw, bool) or not isinstance(raw, (int, float)) or not math.isfinite(raw):
                raise DataError(source, fld, raw, "a plain number" + (" of degrees" if deg else ""))
            out[key] = x = float(raw)
            lo, hi = (-60.0, 75.0) if deg else (0.0, 1.0)
            if not (lo <= x <= hi) or (not deg and x == 0):
                raise DataError(source, fld, raw, f"a number from {lo:g} to {hi:g}" + (" deg" if deg else ""))
        elif kind == "choice" and raw not in ("low", "high"):
            raise DataError(source, fld, raw, '"low" or "high"')
        elif kind == "flag" and not isinstance(raw, bool):
            raise DataError(source, fld, raw, "true or false")
        elif kind == "list":  # of stations
            if not isinstance(raw, list) or not all(
                isinstance(v, (int, float)) and not isinstance(v, bool) and 0 < v <= 1 for v in raw
            ):
                raise DataError(source, fld, raw, "a list of fractions of the semispan, each more than 0 and at most 1")
            out[key] = tuple(float(v) for v in raw)
    return out


def _stations(table: Mapping[str, Any], source: str) -> tuple[dict[str, float], dict[str, str]]:
    """The ``[stations]`` section checked and in m, and the sources given; all four keys or none."""
    out: dict[str, float] = {}
    sources: dict[str, str] = {}
    for key, fld, raw in _entries(table, "stations", STATION_KEYS, source, sources):
        out[key] = _to_si(raw, "m", source, fld)
        if not abs(out[key]) < 500:
            raise DataError(source, fld, raw, "a length in m from the centre of gravity, less than 500 m either way")
    missing = [k for k in STATION_KEYS if k not in out]
    if out and missing:
        needed = "required when [stations] is given: " + ", ".join(STATION_KEYS)
        raise DataError(source, f"stations.{missing[0]}", _MISSING, needed)
    return out, sources


def _propulsion(table: Mapping[str, Any], source: str) -> tuple[dict[str, Any], dict[str, str]]:
    """The ``[propulsion]`` section checked and in SI, and the sources given."""
    out: dict[str, Any] = {}
    sources: dict[str, str] = {}
    if not table:
        return out, sources
    for key, fld, raw in _entries(table, "propulsion", PROPULSION_KEYS, source, sources):
        if key in ("engine_y", "engine_x"):
            if not isinstance(raw, list) or not raw:
                raise DataError(source, fld, raw, "a list with one length per engine")
            out[key] = tuple(_to_si(v, "m", source, f"{fld}[{i}]") for i, v in enumerate(raw))
            for i, v in enumerate(out[key]):
                if not abs(v) < 500:
                    raise DataError(source, f"{fld}[{i}]", raw[i], "a length in m, less than 500 m either way")
        else:
            out[key] = x = _to_si(raw, "N", source, fld)
            if not ((x > 0 if key == "thrust_max" else x >= 0) and x < 1e7):
                expected = "a positive thrust in N" if key == "thrust_max" else "a drag in N, 0 or more"
                raise DataError(source, fld, raw, expected + ", less than 10 MN")
    for key in ("engine_y", "thrust_max"):
        if key not in out:
            raise DataError(source, f"propulsion.{key}", _MISSING, "required when [propulsion] is given")
    ys = out["engine_y"]
    if list(ys) != sorted(ys):
        expected = "engine 1 first: the list in order from left to right"
        raise DataError(source, "propulsion.engine_y", table["engine_y"], expected)
    if "engine_x" in out and len(out["engine_x"]) != len(ys):
        expected = f"one position per engine: {len(ys)}, as engine_y has"
        raise DataError(source, "propulsion.engine_x", table["engine_x"], expected)
    out.setdefault("windmill_drag", 0.0)
    return out, sources


def from_dict(data: Mapping[str, Any], source: str = "<dict>") -> Aircraft:
    """Build an :class:`Aircraft` from parsed TOML (nested mappings).

    Parameters
    ----------
    data : mapping
        ``section -> key -> value`` as in a data file.
    source : str
        Name used in error messages.

    Raises
    ------
    DataError
        On any missing, unknown, malformed or physically impossible entry.
    """
    if not isinstance(data, Mapping):
        raise DataError(source, None, _MISSING, "expected a table of sections")
    for section in data:
        if section not in _SECTIONS and section != "provenance":
            expected = f"unknown section{_suggest(str(section), _SECTIONS)}; expected one of "
            raise DataError(source, str(section), _MISSING, expected + ", ".join(f"[{s}]" for s in _SECTIONS))
        if not isinstance(data[section], Mapping):
            raise DataError(source, str(section), data[section], "expected a table [" + str(section) + "]")
    provenance: dict[str, str] = {}
    for key, text in data.get("provenance", {}).items():
        if key not in SECTION_OF:
            raise DataError(source, f"provenance.{key}", text, f"unknown data key{_suggest(key, _KEYS)}")
        if not isinstance(text, str):
            raise DataError(source, f"provenance.{key}", text, "expected a string")
        provenance[key] = text

    strings: dict[str, str] = {}  # the string fields of Aircraft
    for section, keys in _STRING_KEYS.items():
        table = data.get(section, {})
        for key, required in keys.items():
            if key in table:
                if not isinstance(table[key], str):
                    raise DataError(source, f"{section}.{key}", table[key], "expected a string")
                strings["aircraft_class" if key == "class" else key] = table[key]
            elif required:
                raise DataError(source, f"{section}.{key}", _MISSING, "required key is missing")
    for key, val in data["aircraft"].items():  # present: its required name was read above
        if key not in _STRING_KEYS["aircraft"]:
            raise DataError(source, f"aircraft.{key}", val, f"unknown key{_suggest(key, _STRING_KEYS['aircraft'])}")

    values: dict[str, float] = {}
    written: dict[str, Any] = {}
    defaulted: set[str] = set()
    for section, keys in SCHEMA.items():
        if section not in data and not all(k in OPTIONAL_DEFAULTS for k in keys):
            raise DataError(source, section, _MISSING, f"required section [{section}] is missing")
        table = data.get(section, {})
        allowed = set(keys) | set(_STRING_KEYS.get(section, {}))
        for key in table:
            if key not in allowed:
                wrong_section = SECTION_OF.get(key)
                hint = f" ('{key}' belongs in [{wrong_section}])" if wrong_section else _suggest(key, allowed)
                raise DataError(source, f"{section}.{key}", table[key], f"unknown key{hint}")
        for key, (si, _desc) in keys.items():
            fld = f"{section}.{key}"
            if key in table:
                written[key] = raw = _entry(table[key], source, fld, key, provenance)
                values[key] = _to_si(raw, si, source, fld)
            elif key in OPTIONAL_DEFAULTS:
                values[key] = OPTIONAL_DEFAULTS[key]
                defaulted.add(key)
            else:
                raise DataError(source, fld, _MISSING, "required key is missing")
    shape = _shape(data.get("shape", {}), source)
    stations, station_sources = _stations(data.get("stations", {}), source)
    propulsion, propulsion_sources = _propulsion(data.get("propulsion", {}), source)
    klass = strings.get("aircraft_class", "")
    if klass and klass not in AIRCRAFT_CLASSES:
        expected = "an airplane class of MIL-F-8785C: " + ", ".join(f'"{c}"' for c in AIRCRAFT_CLASSES)
        raise DataError(source, "aircraft.class", klass, expected)
    ac = Aircraft(
        **strings,  # axes checked by _validate
        provenance=MappingProxyType(provenance),
        path=source,
        shape=MappingProxyType(shape),
        stations=MappingProxyType(stations),
        station_sources=MappingProxyType(station_sources),
        propulsion=MappingProxyType(propulsion),
        propulsion_sources=MappingProxyType(propulsion_sources),
        defaults=frozenset(defaulted),
        written=MappingProxyType(written),
        **values,
    )
    _validate(ac, source)
    return ac


def loads(text: str, source: str = "<string>") -> Aircraft:
    """Parse TOML text into an :class:`Aircraft` (see :func:`load`)."""
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise DataError(source, None, _MISSING, f"not valid TOML: {exc}") from None
    return from_dict(data, source)


def bundled() -> list[str]:
    """Names of the data sets shipped in ``flightdyn/data``."""
    folder = resources.files("flightdyn") / "data"
    return sorted(p.name[:-5] for p in folder.iterdir() if p.name.endswith(".toml"))


def bundled_path(name: str) -> Path:
    """The file of a bundled data set (see :func:`bundled`)."""
    return Path(str(resources.files("flightdyn") / "data" / f"{name}.toml"))


def _read(path: Path, shown: str) -> str:
    """The text of a data file: a regular, UTF-8 file of at most :data:`MAX_FILE_BYTES`."""
    fail = functools.partial(DataError, shown, None, _MISSING)
    try:
        info = path.stat()
    except FileNotFoundError:
        raise fail("no such file") from None
    except OSError as exc:
        raise fail(f"cannot read the file ({exc.strerror})") from None
    if stat.S_ISDIR(info.st_mode):
        raise fail("is a directory, expected a TOML file")
    if not stat.S_ISREG(info.st_mode):
        raise fail("is not a regular file (a device, pipe or socket), expected a TOML file")
    if info.st_size > MAX_FILE_BYTES:
        raise fail(
            f"is {info.st_size:,} bytes; an aircraft data file is a few "
            f"kilobytes (at most {MAX_FILE_BYTES:,} bytes are read)"
        )
    try:
        with path.open("rb") as f:
            raw = f.read(MAX_FILE_BYTES + 1)
    except OSError as exc:
        raise fail(f"cannot read the file ({exc.strerror})") from None
    if len(raw) > MAX_FILE_BYTES:
        raise fail(f"is larger than {MAX_FILE_BYTES:,} bytes; an aircraft data file is a few kilobytes")
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError:
        raise fail("not a UTF-8 text file") from None


def load(name_or_path: str | Path = "b747-200-cruise") -> Aircraft:
    """Load an aircraft data set.

    Parameters
    ----------
    name_or_path : str or path-like
        The name of a bundled data set (see :func:`bundled`), such as
        ``"b747-200-cruise"``, or the path of a TOML file.

    Returns
    -------
    Aircraft

    Raises
    ------
    DataError
        If the file is missing, not a regular file, too large, unreadable, not TOML, or its data are bad.

    Examples
    --------
    >>> import flightdyn as fd
    >>> print(fd.load("b747-200-cruise"))  # doctest: +ELLIPSIS
    Boeing 747-200, cruise (20,000 ft, M 0.65): h 6,096 m, M 0.65, U1 205.1 m/s, ...
    """
    text_name = str(name_or_path)
    path = Path(text_name)
    if not path.suffix and not path.exists():
        candidate = bundled_path(text_name)
        if candidate.is_file():
            return loads(_read(candidate, f"{text_name}.toml"), source=f"{text_name}.toml")
        names = bundled()
        expected = f"no such file, and not a bundled data set; bundled: {', '.join(names)}{_suggest(text_name, names)}"
        raise DataError(text_name, None, _MISSING, expected)
    return loads(_read(path, text_name), source=text_name)
