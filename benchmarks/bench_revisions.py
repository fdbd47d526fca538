"""The benchmarks of this folder on two revisions of flightdyn, in one run: is the newer one slower?

Usage: .venv/bin/python benchmarks/bench_revisions.py [OLD [NEW]] [--rounds N]

OLD and NEW are git revisions (default: the commit before the library and the book were cut apart,
d6f0a73, and the working tree, ``.``).  Each revision is checked out into a temporary worktree
(the working tree is used as it is) and every benchmark runs as a subprocess with that checkout
first on ``PYTHONPATH``, the two revisions alternating for ``--rounds`` rounds, so that a change
in the machine's load falls on both.  The benchmark scripts are this checkout's, the same for
both.  Prints each benchmark's best time per revision and the ratio NEW / OLD (above 1: slower).
"""

from __future__ import annotations

import argparse
import os
import re
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(ROOT))
from flightdyn.recordings import NAMES  # noqa: E402  (this checkout's: the names both revisions record)

#: Benchmark -> (script and arguments, the regular expression of the time it prints, s).
BENCHMARKS = {
    "sweep (10,000 cases)": (["bench_sweep.py", "--loop-cases", "100"], r"^sweep \(all .*?: ([\d.]+) s"),
    "nonlinear (600 s, 50 Hz output)": (["bench_nonlinear.py"], r"^output at 50 Hz\s*: ([\d.]+) s wall"),
    # the recordings any airplane has (the book's comparisons were in the package before the cut)
    "recordings (modes, responses)": (["bench_recordings.py", "--only", ",".join(NAMES)], r"^all\s+([\d.]+)"),
    "level maps (3 x 3,240 cases)": (["bench_levels.py"], r"best of \d+: ([\d.]+) s"),
}


def _time(checkout: Path, script: list[str], pattern: str) -> float:
    env = dict(os.environ, PYTHONPATH=str(checkout), OPENBLAS_NUM_THREADS="1", MPLBACKEND="Agg")
    run = subprocess.run(
        [sys.executable, str(HERE / script[0]), *script[1:]],
        cwd=tempfile.gettempdir(),  # not the repository, whose editable install would shadow PYTHONPATH
        env=env,
        capture_output=True,
        text=True,
    )
    if run.returncode != 0:
        raise SystemExit(f"{script[0]} failed on {checkout}:\n{run.stderr[-2000:]}")
    found = re.search(pattern, run.stdout, re.M)
    if found is None:
        raise SystemExit(f"{script[0]} printed no time matching {pattern!r}:\n{run.stdout}")
    return float(found.group(1))


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("old", nargs="?", default="d6f0a73")
    ap.add_argument("new", nargs="?", default=".")
    ap.add_argument("--rounds", type=int, default=2)
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        checkouts = {}
        for label, rev in (("old", args.old), ("new", args.new)):
            if rev == ".":
                checkouts[label] = ROOT
                continue
            path = Path(tmp) / label
            subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "-q", "--detach", str(path), rev], check=True)
            checkouts[label] = path
        try:
            best = {name: {"old": float("inf"), "new": float("inf")} for name in BENCHMARKS}
            for _ in range(args.rounds):
                for name, (script, pattern) in BENCHMARKS.items():
                    for label in ("old", "new"):
                        best[name][label] = min(best[name][label], _time(checkouts[label], script, pattern))
        finally:
            for path in checkouts.values():
                if path != ROOT:
                    subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force", str(path)], check=False)
    print(f"old: {args.old}, new: {args.new}; best of {args.rounds} alternating rounds, s")
    print(f"{'benchmark':<34}{'old':>9}{'new':>9}{'new/old':>9}")
    for name, t in best.items():
        print(f"{name:<34}{t['old']:>9.3f}{t['new']:>9.3f}{t['new'] / t['old']:>9.2f}")


if __name__ == "__main__":
    main()
