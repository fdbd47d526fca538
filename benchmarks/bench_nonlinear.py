"""Time the nonlinear 6-DOF simulation against real time.

The 747 at cruise, disturbed along its phugoid eigenvector (1 deg of pitch
attitude) and flown for 600 s, with solve_ivp's DOP853 at the default
tolerances of ``flightdyn.nonlinear.simulate``: once with the solver's own
steps and once with output at 50 Hz (what a 3-D replay needs).  Each time is
the best of ``--repeat`` runs, trim included.

The equations of motion are compiled from the SymPy derivation on first use
(``flightdyn.rigidbody``); that one-time cost is timed and printed separately,
before the runs.

Usage: python benchmarks/bench_nonlinear.py [--duration S] [--repeat R]
"""

from __future__ import annotations

import argparse
import math
import time

import numpy as np

import flightdyn as fd
from flightdyn import nonlinear as nl


def run(ac, duration, t_eval):
    model = nl.NonlinearModel(ac)
    trimmed = getattr(model.trim, "data_at_trim", None) or model.trim.aircraft  # .aircraft in older revisions
    mode = fd.longitudinal_modes(trimmed)["phugoid"]
    x0 = nl.mode_initial_state(model, mode, math.radians(1.0))
    return nl.simulate(model, x0, duration, t_eval=t_eval)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=600.0)
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args(argv)
    ac = fd.load()
    t0 = time.perf_counter()
    nl.NonlinearModel(ac)
    print(f"first model (SymPy derivation compiled once per process): {time.perf_counter() - t0:.2f} s")
    print(f"747-200 cruise, phugoid disturbance (1 deg), {args.duration:.0f} s simulated, DOP853 rtol 1e-9")
    for label, t_eval in (
        ("solver steps", None),
        ("output at 50 Hz", np.linspace(0, args.duration, int(args.duration * 50) + 1)),
    ):
        times = []
        for _ in range(args.repeat):
            t0 = time.perf_counter()
            sim = run(ac, args.duration, t_eval)
            times.append(time.perf_counter() - t0)
        wall = min(times)
        print(
            f"{label:16s}: {wall:.3f} s wall, {sim.nfev} evaluations "
            f"({wall / sim.nfev * 1e6:.1f} us each), {args.duration / wall:.0f}x faster than real time"
        )


if __name__ == "__main__":
    main()
