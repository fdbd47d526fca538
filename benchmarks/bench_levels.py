"""Time the MIL-F-8785C level maps of the three 747 conditions (flightdyn.envelope.level_map).

The grids are the envelope chapter's: 81 centre-of-gravity positions from 0.05 to 0.45 of the
mean chord times 40 masses from 400,000 lb to the condition's heaviest, 3 x 3,240 cases.  Each
map sweeps the cases (flightdyn.sweep.sweep) and rates each case's modes with
flightdyn.handling.levels.  Prints the best of ``--repeat`` runs of all three maps, after one
warm-up call.

Usage: python benchmarks/bench_levels.py [--repeat R]
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from flightdyn import envelope as ev

LB = 0.45359237  # kg per lb
HEAVIEST_LB = {"b747-200-approach": 630_000, "b747-200-cruise": 833_000, "b747-200-cruise-high": 833_000}


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args(argv)
    cg = np.linspace(0.05, 0.45, 81)
    ev.level_map("b747-200-cruise", cg[:3], LB * np.linspace(400_000, 833_000, 3))  # warm-up
    best = float("inf")
    for _ in range(args.repeat):
        start = time.perf_counter()
        for name, heaviest in HEAVIEST_LB.items():
            ev.level_map(name, cg, LB * np.linspace(400_000, heaviest, 40))
        best = min(best, time.perf_counter() - start)
    print(f"three level maps, 3 x {cg.size * 40:,} cases, best of {args.repeat}: {best:.3f} s")


if __name__ == "__main__":
    main()
