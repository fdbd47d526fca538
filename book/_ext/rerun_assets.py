"""Build the book's static rerun viewer: recordings, viewer files and loader.

Usage: PYTHONPATH=book python -m _ext.rerun_assets OUTDIR [--aircraft NAME_OR_TOML]

Writes, into ``OUTDIR/rerun/`` (emptied first):

* ``NAME.rrd`` and ``NAME.png`` for every recording of the registry
  :data:`_ext.recordings.RECORDINGS`: the recording and its still picture
  (:func:`_ext.recordings.still`, the airplane at its largest excursion);
* ``AIRCRAFT.NAME.rrd`` and ``.png`` for each ``{rerun} NAME`` directive of a
  chapter that names another airplane with ``:aircraft: AIRCRAFT``;
* ``widget.js``, ``widget.css`` and ``re_viewer_bg.wasm``, copied from the
  installed ``rerun_notebook`` package, whose version must equal rerun-sdk's
  (a viewer older than the SDK misreads its recordings);
* ``embed.js``, the loader that the pages import (``book/_ext/rerun_embed.js``, with
  the viewer's version written in);
* ``index.html``, a page with every recording, to test the viewer without the book.

``OUTDIR`` is meant for Sphinx's ``html_extra_path``, which copies its
contents to the HTML root: the book's pages (``book/NAME.html``) then reach
the folder as ``../rerun/``.  None of these files is committed.
"""

from __future__ import annotations

import argparse
import importlib.metadata
import importlib.util
import json
import re
import shutil
import sys
import time
from pathlib import Path

import flightdyn as fd
from flightdyn import viz

from . import recordings
from .rerun_directive import ASSET_FOLDER, markup

HERE = Path(__file__).resolve().parent
VIEWER_FILES = ("widget.js", "widget.css", "re_viewer_bg.wasm")


def viewer_dir() -> Path:
    """The ``static`` folder of the installed rerun_notebook (not imported)."""
    spec = importlib.util.find_spec("rerun_notebook")
    if spec is None or not spec.submodule_search_locations:
        raise SystemExit("build_rerun_assets: rerun-notebook is not installed")
    return Path(list(spec.submodule_search_locations)[0]) / "static"


def check_versions() -> str:
    sdk = importlib.metadata.version("rerun-sdk")
    nb = importlib.metadata.version("rerun-notebook")
    if sdk != nb:
        raise SystemExit(
            f"build_rerun_assets: rerun-sdk {sdk} and rerun-notebook {nb} differ; the viewer must be the SDK's version"
        )
    return sdk


def index_page(version: str) -> str:
    boxes = "\n".join(
        f"<h2>{name}</h2>\n" + "".join(markup(name, folder=".", still=f"{name}.png")) for name in recordings.NAMES
    )
    return (
        f'<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">'
        f"<title>flightdyn recordings (rerun {version})</title></head>\n<body>\n"
        f"<h1>flightdyn recordings, rerun viewer {version}</h1>\n{boxes}\n</body></html>\n"
    )


#: ```{rerun} NAME``` followed by its options, one of them ``:aircraft: OTHER``.
OTHER_AIRCRAFT = re.compile(r"```\{rerun\}\s+([\w.-]+)\s*\n((?::[^\n]*\n)*)")


def other_airplanes(book: Path = HERE.parent) -> list[tuple[str, str]]:
    """The (aircraft, recording) pairs that the chapters' directives fly with another airplane."""
    found = []
    for path in sorted(book.glob("*.ipynb")):
        cells = json.loads(path.read_text(encoding="utf-8"))["cells"]
        text = "\n".join("".join(c["source"]) for c in cells if c["cell_type"] == "markdown")
        for name, options in OTHER_AIRCRAFT.findall(text):
            hit = re.search(r"^:aircraft:\s*([\w.-]+)\s*$", options, re.M)
            if hit and (hit.group(1), name) not in found:
                found.append((hit.group(1), name))
    return found


def _write(ac, name: str, dest: Path, stem: str) -> Path:
    sc = recordings.scene(ac, name)
    rec = viz.log(sc, ac.name)
    rec.save(str(dest / f"{stem}.rrd"))
    rec.flush()
    rec.disconnect()
    recordings.still(sc, dest / f"{stem}.png")
    return dest / f"{stem}.rrd"


def build(outdir: Path, aircraft: str = "b747-200-cruise") -> dict:
    """Write the asset folder; return ``{file name: size in bytes}`` and the timing."""
    version = check_versions()
    dest = outdir / ASSET_FOLDER
    if dest.exists():
        shutil.rmtree(dest)
    dest.mkdir(parents=True)
    start = time.perf_counter()
    ac = fd.load(aircraft)
    paths = [_write(ac, name, dest, name) for name in recordings.NAMES]
    for other, name in other_airplanes():
        paths.append(_write(fd.load(other), name, dest, f"{other}.{name}"))
    elapsed = time.perf_counter() - start
    src = viewer_dir()
    for name in VIEWER_FILES:
        shutil.copy2(src / name, dest / name)
    loader = (HERE / "rerun_embed.js").read_text(encoding="utf-8").replace("__RERUN_VERSION__", version)
    (dest / "embed.js").write_text(loader, encoding="utf-8")
    (dest / "index.html").write_text(index_page(version), encoding="utf-8")
    sizes = {p.name: p.stat().st_size for p in sorted(dest.iterdir())}
    return {"sizes": sizes, "recordings": [p.name for p in paths], "seconds": elapsed}


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("outdir", type=Path)
    parser.add_argument("--aircraft", default="b747-200-cruise")
    args = parser.parse_args(argv)
    result = build(args.outdir, args.aircraft)
    for name, size in result["sizes"].items():
        print(f"{name:<24}{size / 1024:>10.0f} KiB")
    print(f"{len(result['recordings'])} recordings in {result['seconds']:.1f} s -> {args.outdir / ASSET_FOLDER}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
