"""Checks of legal but suspicious aircraft data.

:func:`check` returns a list of :class:`Finding`, each stating the numbers it is based on:
``"warning"`` (worth a look) or ``"error"`` (the data are almost certainly corrupted).  Data that
cannot be loaded raise :class:`~flightdyn.aircraft.DataError` instead.  The checks:

* ISA: ``V`` against ``mach * a(h)`` (1 %), ``qbar`` against ``rho(h) V^2/2`` (0.5 %);
* steady state: ``CL1`` against ``m g cos(gamma)/(qbar S)`` (2 %); ``CL0 + CLalpha alpha`` and ``CD0 + CDalpha alpha``
  against ``CL1`` and ``CD1`` when ``CL0``/``CD0`` are given (5 %); in level flight ``CTx1`` against ``CD1`` (5 %)
  and ``CTxu/CTx1`` within -3.5 to 0; ``cg`` within the chord; ``|alpha|`` up to 15 deg;
* ``-Cmde/CLde`` against ``-Cmih/CLih``, the tail arm (25 %);
* signs and ranges of the coefficients (:data:`RANGES`);
* ``[propulsion]`` and ``[stations]``: asymmetric engines, thrust-to-weight outside 0.05 to 1.5,
  windmilling drag above a live engine's thrust, the pilot's seat not ahead of the last row;
* a short-period, Dutch roll or roll mode with a root of non-negative real part (an error if the
  modes cannot be computed);
* a run of four or more values (at least three distinct non-zero) repeated in the coefficient tables (error).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .aircraft import SCHEMA, SECTION_OF, Aircraft
from .atmosphere import GAMMA_AIR, isa

__all__ = ["Finding", "RANGES", "check"]

DEG = math.pi / 180


@dataclass(frozen=True)
class Finding:
    """One result of :func:`check`.

    Attributes
    ----------
    severity : {"warning", "error"}
    code : str
        Short identifier, e.g. ``"range"``, ``"isa-qbar"``, ``"repeated-run"``.
    fields : tuple of str
        The ``section.key`` entries concerned.
    message : str
        A sentence with the numbers.
    """

    severity: str
    code: str
    fields: tuple[str, ...]
    message: str

    def as_dict(self) -> dict:
        return {"severity": self.severity, "code": self.code, "fields": list(self.fields), "message": self.message}

    def __str__(self) -> str:
        return f"{self.severity}: [{self.code}] {', '.join(self.fields)}: {self.message}"


#: key -> (low, high, what the sign means).  Per radian where applicable.  Wide bands that catch a
#: wrong sign, a factor of ten or degrees taken for radians; not design limits.
RANGES: dict[str, tuple[float, float, str]] = {
    "CLalpha": (1.5, 8.0, "lift-curve slope must be positive"),
    "CLalphadot": (-3.0, 15.0, ""),
    "CLq": (-3.0, 20.0, ""),
    "CDalpha": (0.0, 2.0, "drag grows with angle of attack"),
    "CD0": (0.0, 0.1, "drag is positive"),
    "CL0": (-0.5, 1.2, ""),
    "Cmalpha": (-5.0, -1e-6, "negative for static longitudinal stability"),
    "Cmalphadot": (-25.0, 3.0, ""),
    "Cmq": (-80.0, -1e-6, "negative: pitch damping"),
    "CDu": (-0.5, 0.5, ""),
    "CLu": (-0.5, 1.0, ""),
    "Cmu": (-0.5, 0.5, ""),
    "CTxu": (-1.0, 0.2, ""),
    "CmTu": (-0.5, 0.5, ""),
    "CmTalpha": (-1.0, 1.0, ""),
    "Clbeta": (-0.6, 0.05, "negative: stable dihedral effect"),
    "Clp": (-1.0, -1e-6, "negative: roll damping"),
    "Clr": (-0.1, 0.8, "usually positive"),
    "Cybeta": (-2.0, 0.0, "negative: side force opposes sideslip"),
    "Cyp": (-1.0, 1.0, ""),
    "Cyr": (-1.0, 1.5, ""),
    "Cnbeta": (1e-6, 0.6, "positive: weathercock stability"),
    "CnTbeta": (-0.1, 0.1, ""),
    "Cnp": (-0.5, 0.3, ""),
    "Cnr": (-1.5, -1e-6, "negative: yaw damping"),
    "CLde": (0.0, 1.5, "positive: trailing edge down adds lift"),
    "Cmde": (-6.0, 0.0, "negative for a tail aft of the centre of gravity"),
    "CLih": (0.0, 3.0, ""),
    "Cmih": (-10.0, 0.0, "negative for a tail aft of the centre of gravity"),
    "CDde": (-0.2, 0.5, ""),
    "CDih": (-0.2, 0.5, ""),
    "Clda": (-0.5, 0.5, ""),
    "Cldr": (-0.1, 0.1, ""),
    "Cyda": (-0.3, 0.3, ""),
    "Cydr": (-0.6, 0.6, ""),
    "Cnda": (-0.1, 0.1, ""),
    "Cndr": (-0.5, 0.5, ""),
    "CL1": (0.0, 2.0, ""),
    "CD1": (0.0, 0.3, ""),
    "CTx1": (0.0, 0.5, ""),
}


def _f(key: str) -> str:
    return f"{SECTION_OF[key]}.{key}"


def _rel(a: float, b: float) -> float:
    return abs(a - b) / max(abs(b), 1e-300)


# Ratios of a wrong to a right lift coefficient that a unit mistake produces: plain numbers are SI.
_UNIT_FACTORS = (
    (1 / 0.45359237, "the mass was given in kg where the number was in lb (or the reverse)"),
    (0.3048**-2, "the area was given in m^2 where the number was in ft^2 (or the reverse)"),
    (
        4.4482216152605 / 0.3048**2,
        "the dynamic pressure was given in Pa where the number was in lbf/ft^2 (or the reverse)",
    ),
    (9.80665, "a weight in N (or lbf) was given as the mass"),
)


def _unit_hint(ratio: float) -> str:
    """A note when a ratio is close to a unit factor (or its inverse): plain numbers are SI."""
    for factor, what in _UNIT_FACTORS:
        for f in (factor, 1 / factor):
            if abs(ratio / f - 1) < 0.03:
                return (
                    f"; the ratio {ratio:.4g} is close to {f:.4g}: perhaps {what}. Plain numbers are read "
                    'in SI units; write the unit with the number, e.g. "636636 lb" or "5500 ft**2"'
                )
    return ""


def check(ac: Aircraft) -> list[Finding]:
    """Run every check on an aircraft; return the findings (possibly an empty list).

    Examples
    --------
    >>> import flightdyn as fd
    >>> [f.code for f in check(fd.load("b747-200-cruise-as-printed")) if f.severity == "error"]
    ['repeated-run']
    """
    out: list[Finding] = []
    v = ac.values

    def warn(code: str, keys, message: str) -> None:  # keys: data keys or ``section.key`` fields
        out.append(Finding("warning", code, tuple(k if "." in k else _f(k) for k in keys), message))

    # --- standard atmosphere -------------------------------------------------
    try:
        atm = isa(v["h"])
    except ValueError as exc:
        warn("isa-range", ("h",), f"{exc}; atmosphere checks skipped")
    else:
        Vm = v["mach"] * atm["a"]
        if _rel(v["V"], Vm) > 0.01:
            warn(
                "isa-speed",
                ("V", "mach", "h"),
                f"V = {v['V']:.2f} m/s but mach x a(h) = {v['mach']:.3f} x {atm['a']:.2f} = {Vm:.2f} m/s in the ISA at "
                f"{v['h']:.0f} m ({100 * (v['V'] / Vm - 1):+.2f} %, tolerance 1 %)",
            )
        q_isa = 0.5 * atm["rho"] * v["V"] ** 2
        if _rel(v["qbar"], q_isa) > 0.005:
            q_mach = 0.5 * GAMMA_AIR * atm["p"] * v["mach"] ** 2
            warn(
                "isa-qbar",
                ("qbar", "V", "h"),
                f"qbar = {v['qbar']:.0f} N/m^2 but rho(h) V^2/2 = {q_isa:.0f} N/m^2 "
                f"({100 * (v['qbar'] / q_isa - 1):+.2f} %, tolerance 0.5 %; gamma p M^2/2 = {q_mach:.0f} N/m^2)",
            )

    # --- steady state ----------------------------------------------------------
    cl_w = ac.m * ac.g * math.cos(v["gamma"]) / (v["qbar"] * v["S"])
    if _rel(v["CL1"], cl_w) > 0.02:
        warn(
            "lift-weight",
            ("CL1", "m", "qbar", "S"),
            f"CL1 = {v['CL1']:.4g} but m g cos(gamma)/(qbar S) = {cl_w:.4g} "
            f"({100 * (v['CL1'] / cl_w - 1):+.1f} %, tolerance 2 %)" + _unit_hint(v["CL1"] / cl_w),
        )
    for c0, ca, c1, name in (("CL0", "CLalpha", "CL1", "lift"), ("CD0", "CDalpha", "CD1", "drag")):
        if c0 in ac.defaults:
            continue
        lin = v[c0] + v[ca] * v["alpha"]
        if _rel(lin, v[c1]) > 0.05:
            warn(
                f"{name}-polar",
                (c0, ca, c1, "alpha"),
                f"{c0} + {ca} alpha = {v[c0]:.4g} + {v[ca]:.4g} x {v['alpha']:.4g} = {lin:.4g} but {c1} = {v[c1]:.4g} "
                f"({100 * (lin / v[c1] - 1) if v[c1] else math.inf:+.1f} %, tolerance 5 %)",
            )
    level = abs(v["gamma"]) < 1e-9
    if level and v["CD1"] > 0 and _rel(v["CTx1"], v["CD1"]) > 0.05:
        warn(
            "thrust-drag",
            ("CTx1", "CD1"),
            f"in level steady flight thrust balances drag, but CTx1 = {v['CTx1']:.4g} and CD1 = {v['CD1']:.4g}",
        )
    if level and v["CTx1"] > 0:
        ratio = v["CTxu"] / v["CTx1"]
        if not -3.5 <= ratio <= 0.0:
            warn(
                "thrust-speed",
                ("CTxu", "CTx1"),
                f"CTxu = {v['CTxu']:.4g} is {ratio:.3g} CTx1; a jet's nearly constant thrust gives about -2 CTx1 "
                f"({-2 * v['CTx1']:.4g}), a propeller's constant power -3 CTx1 (accepted: -3.5 to 0 CTx1)",
            )
    if v["CLde"] and v["CLih"]:
        arm_e, arm_h = -v["Cmde"] / v["CLde"], -v["Cmih"] / v["CLih"]
        if arm_h and _rel(arm_e, arm_h) > 0.25:
            warn(
                "tail-arm",
                ("Cmde", "CLde", "Cmih", "CLih"),
                f"the elevator acts through -Cmde/CLde = {arm_e:.3g} chords and the stabiliser through "
                f"-Cmih/CLih = {arm_h:.3g} chords; both act on the same tail (tolerance 25 %)",
            )
    if not 0.0 <= v["cg"] <= 1.0:  # beyond [-1, 2] the loader refuses the value
        warn("cg", ("cg",), f"cg = {v['cg']:.4g} cbar lies outside the mean aerodynamic chord [0, 1]")
    if abs(v["alpha"]) > 15 * DEG:
        warn("alpha", ("alpha",), f"alpha = {v['alpha'] / DEG:.1f} deg: linear aerodynamics are doubtful above ~15 deg")

    # --- signs and ranges ------------------------------------------------------
    for key, (lo, hi, why) in RANGES.items():
        x = v[key]
        if lo <= x <= hi:
            continue
        bounds = f"[{lo:g}, {hi:g}]".replace("-1e-06]", "0)").replace("[1e-06", "(0")
        msg = f"{key} = {x:.4g} is outside the typical range {bounds}" + (f" ({why})" if why else "")
        per_deg = x * 180 / math.pi
        if lo <= per_deg <= hi and x != 0 and key not in ("CD0", "CL0", "CL1", "CD1", "CTx1"):
            msg += f"; if it was given per degree, per radian it is {per_deg:.4g}"
        warn("range", (key,), msg)

    # --- the optional sections: legal, but unusual for an airplane -------------
    prop = ac.propulsion
    if prop:
        ys = prop["engine_y"]
        if abs(sum(ys)) > 0.01 * max(abs(y) for y in ys) and any(ys):
            warn(
                "engines-asymmetric",
                ("propulsion.engine_y",),
                f"the engines' spanwise positions add up to {sum(ys):.3g} m, not 0: with every engine running "
                "their thrust would yaw the airplane",
            )
        tw = len(ys) * prop["thrust_max"] / (ac.m * ac.g)
        if not 0.05 <= tw <= 1.5:
            warn(
                "thrust-weight",
                ("propulsion.thrust_max", "m"),
                f"the engines' thrust over the weight is {tw:.3g}, outside 0.05 to 1.5 (thrust_max is the "
                "thrust of one engine, N)",
            )
        if prop["windmill_drag"] > prop["thrust_max"]:
            warn(
                "windmill-drag",
                ("propulsion.windmill_drag", "propulsion.thrust_max"),
                f"a failed engine's drag ({prop['windmill_drag']:.4g} N) exceeds a live engine's thrust "
                f"({prop['thrust_max']:.4g} N)",
            )
    st = ac.stations
    if st and st["pilot_x"] <= st["aft_x"]:
        warn(
            "stations",
            ("stations.pilot_x", "stations.aft_x"),
            f"the pilot's seat (x = {st['pilot_x']:.3g} m) is not ahead of the last row (x = {st['aft_x']:.3g} "
            "m): x is positive forward",
        )

    # --- repeated runs across the coefficient tables ---------------------------
    out.extend(_repeated_runs(v))
    out.extend(_unstable_modes(ac))
    return out


# Modes no level of MIL-F-8785C allows to diverge: the clause, and the data to look at.
_NO_DIVERGENCE = {
    "short-period": ("clause 3.2.2.1.2 (zeta_sp >= 0.15 even at Level 3)", ("Cmalpha", "Cmq", "cg")),
    "dutch-roll": ("clause 3.3.1.1 (zeta_d >= 0 even at Level 3)", ("Cnbeta", "Cnr", "Clbeta")),
    "roll": ("clause 3.3.1.2 (a time constant of at most 10 s even at Level 3)", ("Clp", "Clbeta")),
}


def _unstable_modes(ac: Aircraft) -> list[Finding]:
    """A warning for each mode that diverges where the specification allows no divergence."""
    from .modes import modes

    try:
        found = modes(ac)
    except (ValueError, ArithmeticError, np.linalg.LinAlgError) as exc:
        return [Finding("error", "modes", (), f"the modes cannot be computed from these data: {exc}")]
    out = []
    for name, (clause, keys) in _NO_DIVERGENCE.items():
        m = found["longitudinal" if name == "short-period" else "lateral"].get(name)
        worst = -math.inf if m is None else max(z.real for z in m.eigenvalues)
        if worst >= 0:
            doubles = f", doubling in {math.log(2) / worst:.3g} s" if worst > 0 else ""
            message = (
                f"the {name} diverges (root {worst:+.4g} 1/s{doubles}), which no level of MIL-F-8785C "
                f"allows: {clause}; look at {', '.join(keys)}"
            )
            out.append(Finding("warning", "unstable-mode", tuple(_f(k) for k in keys), message))
    return out


def _repeated_runs(v, min_len: int = 4) -> list[Finding]:
    """Find maximal runs of equal values occurring twice in the coefficient tables (data values ``v``)."""
    seq: list[tuple[str, str, float]] = []
    end: list[int] = []  # end[k]: the end of the table of seq[k] (a run stays within its table)
    for s in ("steady", "longitudinal", "lateral", "control"):
        seq += [(s, k, v[k]) for k in SCHEMA[s]]
        end += [len(seq)] * len(SCHEMA[s])
    vals = [x for _, _, x in seq]
    found: list[Finding] = []
    covered: set[int] = set()
    for j in range(len(seq)):
        if j in covered:
            continue
        best = None
        for i in range(j):
            L = 0
            while i + L < min(j, end[i]) and j + L < end[j] and vals[i + L] == vals[j + L]:
                L += 1
            if L >= min_len and len({x for x in vals[j : j + L] if x != 0}) >= 3 and (best is None or L > best[1]):
                best = (i, L)
        if best is None:
            continue
        i, L = best
        covered.update(range(j, j + L))
        first = f"{seq[i][0]}.{seq[i][1]}..{seq[i + L - 1][0]}.{seq[i + L - 1][1]}"
        second = f"{seq[j][0]}.{seq[j][1]}..{seq[j + L - 1][0]}.{seq[j + L - 1][1]}"
        shown = ", ".join(f"{x:g}" for x in vals[j : j + L])
        if L == len(SCHEMA[seq[j][0]]):
            second = f"all of [{seq[j][0]}], {second},"
        message = (
            f"the {L} values of {second} ({shown}) repeat {first} value for value: a table copied over another; "
            f"the chance that {L} independent coefficients coincide is negligible"
        )
        found.append(Finding("error", "repeated-run", tuple(f"{s}.{k}" for s, k, _ in seq[j : j + L]), message))
    return found
