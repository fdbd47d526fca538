"""The International Standard Atmosphere (ISO 2533:1975 / US Standard Atmosphere 1976), -610 m to 20 km.

Two layers: the troposphere (-6.5 K/km up to 11 km) and the isothermal lower stratosphere (216.65 K).  Altitudes
are geopotential.
"""

from __future__ import annotations

import math

__all__ = ["isa", "G0", "R_AIR", "GAMMA_AIR"]

#: Standard gravity, m/s².
G0 = 9.80665
#: Specific gas constant of dry air, J/(kg K) (US 1976).
R_AIR = 287.05287
#: Ratio of specific heats of air.
GAMMA_AIR = 1.4
_T0, _P0, _L = 288.15, 101325.0, -0.0065
_H11, _T11 = 11000.0, 216.65
_P11 = _P0 * (_T11 / _T0) ** (-G0 / (_L * R_AIR))


def isa(h: float) -> dict[str, float]:
    """Temperature, pressure, density and speed of sound at altitude ``h``.

    Parameters
    ----------
    h : float
        Geopotential altitude, m, between -610 and 20,000.

    Returns
    -------
    dict
        ``T`` (K), ``p`` (Pa), ``rho`` (kg/m³), ``a`` (m/s).

    Raises
    ------
    ValueError
        Outside the modelled range.
    """
    h = float(h)
    if not -610.0 <= h <= 20000.0:
        raise ValueError(f"altitude {h} m is outside the modelled ISA range -610 to 20,000 m")
    if h <= _H11:
        T = _T0 + _L * h
        p = _P0 * (T / _T0) ** (-G0 / (_L * R_AIR))
    else:
        T = _T11
        p = _P11 * math.exp(-G0 * (h - _H11) / (R_AIR * T))
    return {"T": T, "p": p, "rho": p / (R_AIR * T), "a": math.sqrt(GAMMA_AIR * R_AIR * T)}
