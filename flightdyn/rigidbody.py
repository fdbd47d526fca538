"""The rigid-body equations of motion of :func:`flightdyn.derivation.newton_euler`, compiled.

The loads are inputs, split into a part without the :math:`\\dot\\alpha` terms and a part per unit
:math:`\\dot\\alpha` (:mod:`flightdyn.aerodynamics`); :math:`\\dot\\alpha = (U\\dot W - W\\dot U)/(U^2 + W^2)` is
eliminated symbolically, so the rates are explicit.  The compiled functions are built with SymPy on first use (about
a second) and cached.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from functools import lru_cache

import numpy as np

__all__ = ["STATES", "LOADS", "RigidBody", "equations", "earth_velocity"]

#: The 12 states: body velocities (m/s), body rates (rad/s), 3-2-1 Euler angles (rad) and the
#: position in earth axes (north, east in m; altitude h in m, up).
STATES = ("u", "v", "w", "p", "q", "r", "phi", "theta", "psi", "north", "east", "h")
#: The loads: forces X, Y, Z (N) and moments L, M, N (N m) in body axes, aerodynamic plus thrust.
LOADS = ("X", "Y", "Z", "L", "M", "N")


@lru_cache(maxsize=1)
def equations() -> dict:
    """The equations of ``newton_euler`` as SymPy expressions ready to compile.

    Returns
    -------
    dict
        ``"state"``: the symbols :math:`U, V, W, P, Q, R, \\Phi, \\Theta, \\Psi`; ``"loads"``,
        ``"loads_alphadot"``: six symbols each (the loads without the :math:`\\dot\\alpha` terms, and per unit
        :math:`\\dot\\alpha`); ``"params"``: :math:`m, g, I_{xx}, I_{yy}, I_{zz}, I_{xz}`; ``"rates"``: the twelve
        state rates (the last three are north, east and altitude rates) with :math:`\\dot\\alpha` eliminated;
        ``"alphadot"``: :math:`\\dot\\alpha` itself.
    """
    import sympy as sp

    from . import derivation as dv

    s = dv.SYMBOLS
    ne = dv.newton_euler()
    state = [s.U, s.V, s.W, s.P, s.Q, s.R, s.Phi, s.Theta, s.Psi]
    loads = sp.symbols("X_0 Y_0 Z_0 L_0 M_0 N_0", real=True)
    per_ad = sp.symbols("X_a Y_a Z_a L_a M_a N_a", real=True)
    ad = sp.Symbol("alphadot_", real=True)
    total = {load: loads[i] + per_ad[i] * ad for i, load in enumerate((s.XA, s.YA, s.ZA, s.LA, s.MA, s.NA))}
    total.update(dict.fromkeys((s.XT, s.YT, s.ZT, s.LT, s.MT, s.NT), 0))
    rates = [ne[k].rhs.xreplace(total) for k in dv.SOLVED_KEYS]
    # alphadot = (U Wdot - W Udot)/(U^2 + W^2), with Udot, Wdot linear in alphadot: solve.
    implicit = ad * (s.U**2 + s.W**2) - (s.U * rates[2] - s.W * rates[0])
    alphadot = -implicit.xreplace({ad: 0}) / sp.diff(implicit, ad)
    rates = [r.xreplace({ad: alphadot}) for r in rates]
    north, east, down = ne.extra["earth_velocity"]
    return {
        "state": state,
        "loads": list(loads),
        "loads_alphadot": list(per_ad),
        "params": [s.m, s.g, s.Ixx, s.Iyy, s.Izz, s.Ixz],
        "rates": rates + [north, east, -down],
        "alphadot": alphadot,
    }


@lru_cache(maxsize=1)
def _compiled() -> Callable:
    import sympy as sp

    e = equations()
    args = [e[k] for k in ("state", "loads", "loads_alphadot", "params")]
    return sp.lambdify(args, e["rates"] + [e["alphadot"]], modules="math", cse=True)


@lru_cache(maxsize=1)
def _compiled_navigation() -> Callable:
    from sympy import lambdify

    return lambdify([equations()["state"]], equations()["rates"][9:], modules="numpy", cse=True)


def earth_velocity(u, v, w, phi, theta, psi):
    """The body velocity resolved in the earth axes: (north, east, climb) rates, m/s.

    Velocities in m/s, angles in rad; the arguments may be arrays of one shape (a whole history).
    """
    z = np.zeros_like(np.asarray(u, dtype=float))
    out = _compiled_navigation()([u, v, w, z, z, z, phi, theta, psi])
    return tuple(np.broadcast_to(np.asarray(c, dtype=float), np.shape(z)) for c in out)


class RigidBody:
    """Mass, inertia and gravity of one airplane, and the equations of motion for them.

    Parameters
    ----------
    m : float
        Mass, kg.
    inertia : mapping
        ``Ixx, Iyy, Izz, Ixz`` in the body axes the states use, kg m² (:math:`I_{xz} = \\int xz\\,dm`).
    g : float
        Gravity, m/s².
    """

    def __init__(self, m: float, inertia, g: float):
        self.m, self.g = float(m), float(g)
        self.inertia = {k: float(inertia[k]) for k in ("Ixx", "Iyy", "Izz", "Ixz")}
        self._params = [self.m, self.g, *self.inertia.values()]
        self._f = _compiled()

    def rates(
        self, x: Sequence[float], loads: Sequence[float], loads_alphadot: Sequence[float] = (0.0,) * 6
    ) -> tuple[list, float]:
        """The 12 state rates and the rate of change of angle of attack.

        Parameters
        ----------
        x : sequence of float
            The states of :data:`STATES` (at least the first nine).
        loads : sequence of 6 float
            :data:`LOADS` without the :math:`\\dot\\alpha` terms.
        loads_alphadot : sequence of 6 float
            The loads per unit :math:`\\dot\\alpha` (rad/s), e.g. the :math:`C_{L_{\\dot\\alpha}}` lift and
            :math:`C_{m_{\\dot\\alpha}}` moment.

        Returns
        -------
        rates : list of 12 float
        alphadot : float
            rad/s.
        """
        out = self._f(list(x[:9]), list(loads), list(loads_alphadot), self._params)
        return out[:12], out[12]
