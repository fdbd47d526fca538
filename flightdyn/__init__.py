"""flightdyn: small-perturbation flight dynamics of rigid aircraft.

* :mod:`flightdyn.aircraft`: the data model, TOML loading and validation;
* :mod:`flightdyn.atmosphere`, :mod:`flightdyn.notation`: the standard atmosphere, the keys' symbols;
* :mod:`flightdyn.derivatives`, :mod:`flightdyn.linear`, :mod:`flightdyn.modes`: dimensional derivatives, state-space
  models, the modes;
* :mod:`flightdyn.check`: warnings for suspicious data;
* :mod:`flightdyn.derivation`: the linearised equations of motion derived with SymPy;
* :mod:`flightdyn.approximations`, :mod:`flightdyn.handling`, :mod:`flightdyn.envelope`: mode approximations,
  MIL-F-8785C levels, level maps over flight conditions;
* :mod:`flightdyn.equilibrium`: static stability, trim, steady sideslips and turns;
* :mod:`flightdyn.sweep`: modes of many parameter sets at once;
* :mod:`flightdyn.transfer`, :mod:`flightdyn.augmentation`: transfer functions, augmentation loops;
* :mod:`flightdyn.rigidbody`, :mod:`flightdyn.aerodynamics`, :mod:`flightdyn.nonlinear`: the nonlinear 6-DOF model,
  its trim, simulation and linearisation;
* :mod:`flightdyn.turbulence`: Dryden gusts and RMS response;
* :mod:`flightdyn.airframe`, :mod:`flightdyn.recordings`, :mod:`flightdyn.viz`: 3-D recordings for Rerun (``viz``
  needs rerun-sdk).

``import flightdyn`` loads the modules of the first three items; the others are imported on first attribute access
(``fd.handling``).

Examples
--------
>>> import flightdyn as fd
>>> ac = fd.load("b747-200-cruise")
>>> round(fd.modes(ac)["longitudinal"]["short-period"].zeta, 3)
0.468
"""

from . import modes  # the module, callable as its function: fd.modes(ac)
from .aircraft import Aircraft, DataError, bundled, from_dict, load, loads
from .derivatives import dimensional_derivatives, stability_inertia
from .linear import lateral, lateral_matrices, longitudinal, longitudinal_matrices
from .modes import Mode, lateral_modes, longitudinal_modes

__version__ = "0.1.0"

# Loaded on first access (SciPy and SymPy are slow to import).
_LAZY = {
    "nonlinear": ("nonlinear", None), "sweep": ("sweep", None), "rigidbody": ("rigidbody", None),
    "aerodynamics": ("aerodynamics", None), "airframe": ("airframe", None), "recordings": ("recordings", None),
    "derivation": ("derivation", None), "approximations": ("approximations", None), "handling": ("handling", None),
    "equilibrium": ("equilibrium", None), "envelope": ("envelope", None), "augmentation": ("augmentation", None),
    "transfer": ("transfer", None), "check": ("check", None), "viz": ("viz", None), "turbulence": ("turbulence", None),
    "NonlinearModel": ("nonlinear", "NonlinearModel"), "simulate": ("nonlinear", "simulate"),
    "trim": ("equilibrium", "trim"),
}  # fmt: skip


def __getattr__(name):
    if name in _LAZY:
        import importlib

        module_name, attr = _LAZY[name]
        module = importlib.import_module(f".{module_name}", __name__)
        value = globals()[name] = module if attr is None else getattr(module, attr)
        return value
    raise AttributeError(f"module 'flightdyn' has no attribute '{name}'")


__all__ = [
    "Aircraft", "DataError", "Mode", "NonlinearModel", "bundled", "dimensional_derivatives", "from_dict", "lateral",
    "lateral_matrices", "lateral_modes", "load", "loads", "longitudinal", "longitudinal_matrices", "longitudinal_modes",
    "modes", "nonlinear", "simulate", "equilibrium", "envelope", "augmentation", "transfer", "derivation",
    "approximations", "handling", "check", "viz", "rigidbody", "aerodynamics", "airframe", "recordings",
    "stability_inertia", "sweep", "trim", "turbulence",
]  # fmt: skip
