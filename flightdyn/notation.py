"""Notation: LaTeX and plain-text symbols of the package's ASCII keys.

Coefficient keys (``CLalphadot``) and dimensional-derivative keys (``Zalphadot``) map to LaTeX
(:math:`C_{L_{\\dot\\alpha}}`, :math:`Z_{\\dot\\alpha}`); state and input names (``alpha``) to LaTeX
(:data:`SUBSCRIPTS`) or Unicode (:data:`TEXT`).

Examples
--------
>>> coefficient_latex("CLalphadot")
'C_{L_{\\\\dot{\\\\alpha}}}'
>>> derivative_latex("XTu")
'X_{T_{u}}'
>>> TEXT["beta"], TEXT["de"]
('β', 'δe')
"""

from __future__ import annotations

from collections.abc import Mapping
from types import MappingProxyType

__all__ = ["SUBSCRIPTS", "TEXT", "subscript_latex", "coefficient_latex", "derivative_latex", "data_latex"]

#: LaTeX of the variables that appear as subscripts (and as states and inputs).
SUBSCRIPTS: Mapping[str, str] = MappingProxyType({
    "u": "u", "alpha": r"\alpha", "alphadot": r"\dot{\alpha}", "q": "q", "theta": r"\theta",
    "beta": r"\beta", "p": "p", "r": "r", "phi": r"\phi", "psi": r"\psi",
    "de": r"\delta_e", "ih": "i_h", "da": r"\delta_a", "dr": r"\delta_r",
})  # fmt: skip

#: Plain-text (Unicode) symbols of the states and inputs, for figure labels and recordings.
TEXT: Mapping[str, str] = MappingProxyType({
    "u": "u", "alpha": "α", "alphadot": "α̇", "q": "q", "theta": "θ",
    "beta": "β", "p": "p", "r": "r", "phi": "φ", "psi": "ψ",
    "de": "δe", "ih": "iₕ", "da": "δa", "dr": "δr", "h": "h",
})  # fmt: skip


def subscript_latex(name: str) -> str:
    """LaTeX of a subscript variable: ``"alphadot"`` -> ``\\dot{\\alpha}``; unknown names as they are."""
    return SUBSCRIPTS.get(name, name)


def coefficient_latex(key: str) -> str:
    """LaTeX of a coefficient key: ``CLalpha`` -> ``C_{L_{\\alpha}}``, ``CmTu`` -> ``C_{m_{T_{u}}}``.

    Steady values and constants keep a plain subscript: ``CL1`` -> ``C_{L_{1}}``, ``CTx1`` -> ``C_{T_{x_{1}}}``.  A
    key that is not a coefficient is returned unchanged.
    """
    # the letters after the "C": force or moment, with the thrust forms
    heads = ("Tx", "mT", "nT", "L", "D", "m", "l", "y", "n")
    letters = next((h for h in heads if key.startswith(h, 1)), "") if key.startswith("C") else ""
    rest = key[1 + len(letters) :]
    if not letters or not rest:
        return key
    sub = subscript_latex(rest)
    if len(letters) == 2:  # C_{m_{T_{u}}}, C_{T_{x_{u}}}
        return f"C_{{{letters[0]}_{{{letters[1]}_{{{sub}}}}}}}"
    return f"C_{{{letters}_{{{sub}}}}}"


def derivative_latex(key: str) -> str:
    """LaTeX of a dimensional-derivative key: ``Malphadot`` -> ``M_{\\dot{\\alpha}}``, ``NTbeta`` ->
    ``N_{T_{\\beta}}``."""
    head, rest = key[0], key[1:]
    if rest.startswith("T") and len(rest) > 1:
        return f"{head}_{{T_{{{subscript_latex(rest[1:])}}}}}"
    return f"{head}_{{{subscript_latex(rest)}}}"


# Data keys that are not coefficients (flightdyn.aircraft.SCHEMA).
_DATA = {
    "cbar": r"\bar c", "Ixx": "I_{xx}", "Iyy": "I_{yy}", "Izz": "I_{zz}", "Ixz": "I_{xz}", "mach": "M", "V": "U_1",
    "qbar": r"\bar q", "alpha": r"\alpha_1", "gamma": r"\gamma_1", "cg": r"x_{cg}/\bar c",
    "de_min": r"\delta_{e_{min}}", "de_max": r"\delta_{e_{max}}", "ih_min": r"i_{h_{min}}", "ih_max": r"i_{h_{max}}",
    "da_max": r"\delta_{a_{max}}", "dr_max": r"\delta_{r_{max}}", "alpha_max": r"\alpha_{max}",
}  # fmt: skip


def data_latex(key: str) -> str:
    """LaTeX of a data key: ``"cbar"`` -> ``\\bar c``, ``"V"`` -> ``U_1``, a coefficient by :func:`coefficient_latex`;
    other keys (``S``, ``m``, ``h``) unchanged."""
    return _DATA.get(key) or coefficient_latex(key)
