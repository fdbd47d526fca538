"""Time and size of the rerun recordings (flightdyn.viz), measured in one run.

Usage: python benchmarks/bench_recordings.py [--only NAME,NAME,...]

Prints, for each recording, the number of samples, the time to simulate and
write it and the size of the .rrd file, then the total; and, for one
recording, how much faster send_columns is than logging the same attitude
row by row.  Budget: each recording at most 1 MB.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import rerun as rr

import flightdyn as fd
from flightdyn import recordings, viz


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", help="comma-separated recording names (default: all of flightdyn.recordings.NAMES)")
    args = ap.parse_args(argv)
    names = args.only.split(",") if args.only else recordings.NAMES
    ac = fd.load("b747-200-cruise")
    with tempfile.TemporaryDirectory() as tmp:
        total_t, total_b = 0.0, 0
        print(f"{'recording':<16}{'samples':>8}{'time s':>9}{'size KiB':>10}")
        for name in names:
            start = time.perf_counter()
            m = recordings.motion(ac, name)
            path = viz.save(ac, name, Path(tmp) / f"{name}.rrd")
            elapsed = time.perf_counter() - start
            size = path.stat().st_size
            total_t, total_b = total_t + elapsed, total_b + size
            flag = "" if size <= 1_000_000 else "  over the 1 MB budget"
            print(f"{name:<16}{len(m.t):>8}{elapsed:>9.2f}{size / 1024:>10.0f}{flag}")
        print(f"{'all':<16}{'':>8}{total_t:>9.2f}{total_b / 1024:>10.0f}")

        # send_columns against one log call per time step, for the attitude alone.
        m = recordings.motion(ac, "dutch-roll")
        quat = m.quaternions()
        times = {}
        for how in ("columns", "rows"):
            rec = rr.RecordingStream(f"bench-{how}")
            rec.save(str(Path(tmp) / f"{how}.rrd"))
            start = time.perf_counter()
            if how == "columns":
                rec.send_columns(
                    "a", indexes=[rr.TimeColumn("time", duration=m.t)], columns=rr.Transform3D.columns(quaternion=quat)
                )
            else:
                for tk, q in zip(m.t, quat):
                    rec.set_time("time", duration=float(tk))
                    rec.log("a", rr.Transform3D(quaternion=q))
            rec.flush()
            times[how] = time.perf_counter() - start
        print(
            f"attitude of dutch-roll ({len(m.t)} samples): row by row / send_columns = "
            f"{times['rows'] / times['columns']:.0f}x"
        )


if __name__ == "__main__":
    main()
