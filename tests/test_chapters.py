"""The chapters keep the rules of CONTRIBUTING.md ("How a chapter reads").

Read from the notebooks' sources, without running them: the aircraft named
once, at the top; no visible code cell longer than 12 lines or wider than the
text column; every figure named, captioned and cited by number in its
chapter; no helper function defined in two notebooks; no Markdown line that a
list marker breaks out of a formula; the source called "the thesis".
"""

from __future__ import annotations

import json
import re
from collections import defaultdict
from pathlib import Path

import pytest

from conftest import ROOT, toc_chapters, toc_root

HIDDEN = {"remove-cell", "remove-input", "hide-input"}
MAX_LINES, MAX_WIDTH = 12, 90
# the bundled data sets, quoted: "b747-200-cruise", ...
NAMES = sorted((p.stem for p in (ROOT / "flightdyn" / "data").glob("*.toml")), key=len, reverse=True)
DATA_SET = re.compile(r"[\"'](" + "|".join(map(re.escape, NAMES)) + r")[\"']")
FIGURE = re.compile(r"^```\{(glue:figure|figure|rerun)\}[^\n]*\n((?::[^\n]*\n)*)(.*?)^```", re.M | re.S)


#: Chapters about the bundled 747 data only: the comparison of its three flight conditions, the thesis's
#: errata.  Every other chapter that loads data runs for the airplane its AIRCRAFT names.
ABOUT_THE_747 = {"envelope", "errata", "turbulence", "engine_out", "statics"}


def chapter_files() -> list[Path]:
    return [toc_root()] + [path for path, _ in toc_chapters()]


NOTEBOOKS = [p for p in chapter_files() if p.suffix == ".ipynb"]


def cells(path: Path, kind: str) -> list[tuple[str, set[str]]]:
    nb = json.loads(path.read_text(encoding="utf-8"))
    return [
        ("".join(c["source"]), set(c.get("metadata", {}).get("tags", [])))
        for c in nb["cells"]
        if c["cell_type"] == kind
    ]


def markdown(path: Path) -> str:
    if path.suffix == ".md":
        return path.read_text(encoding="utf-8")
    return "\n\n".join(src for src, _ in cells(path, "markdown"))


def test_the_toc_lists_every_chapter():
    listed = set(chapter_files())
    on_disk = {p for p in (ROOT / "book").iterdir() if p.suffix in (".ipynb", ".md")}
    assert on_disk == listed, on_disk ^ listed


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_the_aircraft_is_named_once_at_the_top(path):
    code = cells(path, "code")
    loads = [src for src, _ in code if "fd.load(" in src]
    if not loads:
        return  # a chapter of symbols only (the linearisation)
    first, tags = code[0]
    if path.stem in ABOUT_THE_747:
        # the bundled 747 data sets only, named at the top; the chapter says so in its opening
        everywhere = "\n".join(src for src, _ in code)
        assert not re.search(r"\bAIRCRAFT\b", everywhere), f"{path.name}: AIRCRAFT in a chapter about the 747"
        assert DATA_SET.search(first) and tags & HIDDEN, f"{path.name}: no data set named in a hidden first cell"
        assert "747" in cells(path, "markdown")[0][0], f"{path.name}: the opening does not say it is about the 747"
        return
    assert re.search(r'^AIRCRAFT = "[\w.-]+"$', first, re.M), f"{path.name}: no AIRCRAFT constant in the first cell"
    assert tags & HIDDEN, f"{path.name}: the first cell (imports, the constant) is visible"
    everywhere = "\n".join(src for src, _ in code)
    assert len(re.findall(r"^AIRCRAFT\s*=", everywhere, re.M)) == 1, f"{path.name}: AIRCRAFT assigned twice"
    name = re.search(r'^AIRCRAFT = "([\w.-]+)"$', first, re.M).group(1)
    # every data set the chapter uses is named in the first cell (AIRCRAFT, APPROACH, ...)
    top = set(DATA_SET.findall(first))
    later = set(DATA_SET.findall("\n".join(src for src, _ in code[1:])))
    assert later <= top, f"{path.name}: data sets named below the first cell: {sorted(later - top)}"
    if not re.search(r"^CONDITIONS\s*=", first, re.M):
        # a chapter of one airplane refers to it as AIRCRAFT; a chapter that compares the flight
        # conditions (CONDITIONS at the top) keys its results by their names
        again = [src for src, _ in code[1:] if f'"{name}"' in src]
        assert not again, f"{path.name}: {name!r} is spelled out again instead of AIRCRAFT: {again[0][:80]}"
    uses = len(re.findall(r"\bAIRCRAFT\b", everywhere)) - 1
    assert uses, f"{path.name}: the chapter never uses AIRCRAFT"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_visible_code_is_short_and_fits_the_column(path):
    for src, tags in cells(path, "code"):
        if tags & HIDDEN:
            continue
        lines = src.splitlines()
        assert len(lines) <= MAX_LINES, f"{path.name}: a visible cell of {len(lines)} lines: {src[:80]}"
        wide = [line for line in lines if len(line) > MAX_WIDTH]
        assert not wide, f"{path.name}: visible code wider than {MAX_WIDTH} characters: {wide[0]}"


@pytest.mark.parametrize("path", chapter_files(), ids=lambda p: p.stem)
def test_every_figure_is_named_captioned_and_cited(path):
    text = markdown(path)
    for kind, options, body in FIGURE.findall(text):
        name = re.search(r"^:name: (\S+)$", options, re.M)
        assert name, f"{path.name}: a {kind} without :name:"
        name = name.group(1)
        assert body.strip(), f"{path.name}: {name} has no caption"
        cited = re.search(r"\{numref\}`(?:[^`<]*<)?" + re.escape(name) + r">?`", text)
        assert cited, f"{path.name}: {name} is never cited by number ({{numref}})"


def test_no_function_is_defined_in_two_notebooks():
    where = defaultdict(set)
    for path in NOTEBOOKS:
        for src, _ in cells(path, "code"):
            for name in re.findall(r"^\s*def (\w+)", src, re.M):
                where[name].add(path.name)
    twice = {name: sorted(files) for name, files in where.items() if len(files) > 1}
    assert not twice, f"defined in more than one notebook (belongs in book/_ext/book.py): {twice}"


def _math_broken_by_a_list_marker(text: str) -> list[str]:
    """Lines that start a list item (CommonMark: '- ', '+ ', '* ', '1. ' interrupt a paragraph)
    while a ``$`` formula of the paragraph is still open: the formula is cut in two."""
    bad = []
    paragraph: list[str] = []
    for line in text.split("\n"):
        if not line.strip():
            paragraph = []
            continue
        starts_item = re.match(r"\s*([-+*]|1[.)])\s", line)
        opened = sum(len(re.findall(r"(?<![\\$])\$(?!\$)", p)) for p in paragraph) % 2 == 1
        if starts_item and paragraph and opened:
            bad.append(f"{paragraph[-1][-50:]} / {line[:50]}")
        paragraph.append(line)
    return bad


def test_the_math_checker_sees_a_broken_formula():
    assert _math_broken_by_a_list_marker("The term $(a\n- b)c$ is left.")
    assert not _math_broken_by_a_list_marker("The term $(a -\nb)c$ is left.\n\n- a list item")


@pytest.mark.parametrize("path", chapter_files(), ids=lambda p: p.stem)
def test_no_formula_is_broken_by_a_list_marker(path):
    bad = _math_broken_by_a_list_marker(markdown(path))
    assert not bad, f"{path.name}: a line starting with a list marker inside $...$: {bad}"


def test_the_source_is_called_the_thesis():
    """Never "the seed" in the book, the package or its data files."""
    places = [*ROOT.glob("book/*.ipynb"), *ROOT.glob("book/*.md"), *ROOT.glob("flightdyn/**/*.py")]
    places += [*ROOT.glob("flightdyn/data/*.toml"), ROOT / "README.md"]
    # the seed of a random-number generator (the turbulence's noise) is another seed: its phrases are allowed
    rng = re.compile(r"\b(?:same|fixed|its own|the noise's) seed\b|\bseed\s*[=:)]|\bseed of the noise\b", re.I)
    found = [p.name for p in places if re.search(r"\bseed\b", rng.sub("", p.read_text(encoding="utf-8")), re.I)]
    assert not found, found


# ---------------------------------------------------------------------------
# What is stored is what a reader is told: no output depends on the last digits
# of the machine's arithmetic (another CPU, BLAS kernel or patch release).
# ---------------------------------------------------------------------------
#: A decimal number as it appears in an output's text (not inside a word or an identifier).
DECIMAL = re.compile(r"(?<![\w.])[-+]?(\d*)\.(\d+)(?:[eE][-+]?\d+)?(?![\w.])")
GLUE_DIGITS = 8


def significant_digits(digits_before: str, digits_after: str) -> int:
    """Significant figures of a decimal written as ``before.after`` (leading zeros do not count)."""
    return len((digits_before + digits_after).lstrip("0")) or 1


def too_precise(text: str) -> list[str]:
    """The decimals in ``text`` with more significant figures than :data:`GLUE_DIGITS`."""
    return [m.group(0) for m in DECIMAL.finditer(text) if significant_digits(m.group(1), m.group(2)) > GLUE_DIGITS]


def test_the_precision_check_sees_a_raw_float():
    assert too_precise("(0.6496688141911765, 0.29999999999742283)") == ["0.6496688141911765", "0.29999999999742283"]
    assert too_precise("array([-0.58108+1.09684j])  1.5231753  13,888.19  fig-1.2.3") == []
    assert too_precise('"thrust": 330278.2883673935') == ["330278.2883673935"]
    assert too_precise("1.779601933998755e-16") == ["1.779601933998755e-16"]


def output_texts(output: dict) -> list[tuple[str, str]]:
    """(mime type, text) of every textual part of a stored output."""
    if output["output_type"] == "stream":
        return [("stream", "".join(output["text"]))]
    return [
        (mime, "".join(v) if isinstance(v, list) else str(v))
        for mime, v in output.get("data", {}).items()
        if not mime.startswith("image/")
    ]


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_no_stored_output_holds_a_float_at_full_precision(path):
    """Glued numbers are stored rounded (``book.number``), residuals as bounds (``book.bound``), and
    a visible cell never ends in a raw float: every decimal in a stored output has at most
    GLUE_DIGITS significant figures, so that nbval, strict, compares what the book prints."""
    nb = json.loads(path.read_text(encoding="utf-8"))
    found = []
    for i, cell in enumerate(nb["cells"]):
        if cell["cell_type"] != "code":
            continue
        for output in cell.get("outputs", []):
            for mime, text in output_texts(output):
                if bad := too_precise(text):
                    found.append(f"cell {i} ({mime}): {', '.join(bad[:3])}")
    assert not found, f"{path.name}: outputs at full precision:\n  " + "\n  ".join(found)


def _book_layer():
    """The book's display helpers, book/_ext/book.py, imported as the chapters import them."""
    import sys

    if str(ROOT / "book") not in sys.path:
        sys.path.insert(0, str(ROOT / "book"))
    from _ext import book

    return book


def test_the_package_knows_nothing_of_the_book_s_layer():
    """No module of flightdyn imports the book's layer (book/_ext), names a chapter or a file of the
    book's build (an asset folder, a page's relative URL)."""
    chapters = [p.stem for p in (ROOT / "book").glob("*.ipynb")] + [p.stem for p in (ROOT / "book").glob("*.md")]
    assert "trim" in chapters and "api" in chapters
    for path in (ROOT / "flightdyn").glob("*.py"):
        text = path.read_text(encoding="utf-8")
        assert "_ext" not in text and "flightdyn.book" not in text and "from .book" not in text, path.name
        for stem in chapters:
            assert f"{stem}.ipynb" not in text and f"book/{stem}" not in text and f"{{doc}}`{stem}" not in text, (
                path.name,
                stem,
            )
        for build in ("_build/", "rerun_assets", '"../', "'../", "html_extra_path"):
            assert build not in text, (path.name, build)


def _flightdyn_imports(tree) -> tuple[set[str], list[str]]:
    """The names bound to flightdyn or its modules and members by a parsed piece of Python, and the
    private names it imports (``from flightdyn.x import _y``, on one line or many)."""
    import ast

    aliases, private = set(), []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            aliases |= {a.asname or a.name for a in node.names if a.name.split(".")[0] == "flightdyn"}
        elif isinstance(node, ast.ImportFrom) and (node.module or "").split(".")[0] == "flightdyn":
            for a in node.names:
                if a.name.startswith("_"):
                    private.append(f"{node.module}.{a.name}")
                aliases.add(a.asname or a.name)
    return aliases, private


def _private_uses(source: str, aliases=()) -> list[str]:
    """The private flightdyn names a piece of Python imports or reads: a private import, or ``alias._y``
    where ``alias`` is flightdyn or one of its modules, imported here or named in ``aliases`` (a
    notebook's imports from its other cells)."""
    import ast

    tree = ast.parse(source)
    bound, found = _flightdyn_imports(tree)
    bound |= set(aliases)
    for node in ast.walk(tree):
        if isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name) and node.value.id in bound:
            if node.attr.startswith("_") and not node.attr.startswith("__"):
                found.append(f"{node.value.id}.{node.attr}")
    return found


def test_the_private_name_finder_sees_every_form():
    sample = (
        "import flightdyn as fd\nfrom flightdyn import equilibrium as eq\n"
        "from flightdyn.recordings import (\n    Scene,\n    _sampled,\n)\n"
        "x = fd._LAZY\ny = eq._solve(1)\nz = fd.__version__\nw = other._private\n"
    )
    assert _private_uses(sample) == ["flightdyn.recordings._sampled", "fd._LAZY", "eq._solve"]


def test_the_book_s_layer_uses_only_the_package_s_public_names():
    """book/_ext calls flightdyn as any user would: no private name imported or read."""
    for path in (ROOT / "book" / "_ext").glob("*.py"):
        assert not _private_uses(path.read_text(encoding="utf-8")), path.name


def _code_cells(path):
    """(source, shown) of each code cell of a notebook; ``shown`` is False for hidden or removed input."""
    for c in json.loads(path.read_text(encoding="utf-8"))["cells"]:
        if c["cell_type"] == "code":
            tags = set(c.get("metadata", {}).get("tags", []))
            yield "".join(c["source"]), not {"remove-input", "remove-cell", "hide-input"} & tags


def test_the_private_name_finder_knows_a_notebook_s_imports_from_another_cell():
    assert _private_uses("au._lag(1.0)") == []
    assert _private_uses("au._lag(1.0)", aliases={"au"}) == ["au._lag"]


def test_the_chapters_use_only_the_package_s_public_names():
    """Every code cell, hidden or not, calls flightdyn as any user would; what a reader sees and copies
    uses nothing of the book's layer either."""
    import ast

    for path in sorted((ROOT / "book").glob("*.ipynb")):
        cells = list(_code_cells(path))
        aliases = set().union(*(_flightdyn_imports(ast.parse(src))[0] for src, _ in cells))
        for source, shown in cells:
            assert not _private_uses(source, aliases), (path.name, source[:80])
            if shown:
                assert "_ext" not in source and "book." not in source, (path.name, source[:80])


def test_a_glued_number_that_is_rounding_noise_is_refused():
    # 5.8e-19 for a zero at the origin was stored on one machine and 0.0 on another (another BLAS kernel)
    from unittest import mock

    book = _book_layer()
    with mock.patch.object(book, "glue") as glued:
        with pytest.raises(ValueError, match="rounding noise"):
            book.number("zero", 5.7913812e-19)
        book.number("zero", 0.0)
        book.number("small", 2.5e-6)
        book.bound("residual", 3e-16, 1e-14)  # a stated bound may be tiny
    assert [c.args[:2] for c in glued.call_args_list] == [("zero", 0.0), ("small", 2.5e-6), ("residual", 1e-14)]


def test_the_printed_page_is_served_without_the_api_reference_s_sections():
    """The PDF's server hands the browser the single page without the API reference's docstrings
    (its introduction kept), so that they are neither laid out nor typeset before being cut."""
    import importlib

    cut = importlib.import_module("_ext.pdf").without_api_sections
    page = (
        '<body><section id="intro"><p>a</p></section>'
        '<section class="tex2jax_ignore mathjax_ignore" id="api-reference"><h1>API</h1><p>kept</p>'
        '<section id="top"><p>\\(x\\)</p><section id="deeper"></section></section>'
        '<section id="flightdyn-aircraft"><p>doc</p></section></section>'
        '<section id="errata"><p>after</p></section></body>'
    )
    assert cut(page) == (
        '<body><section id="intro"><p>a</p></section>'
        '<section class="tex2jax_ignore mathjax_ignore" id="api-reference"><h1>API</h1><p>kept</p></section>'
        '<section id="errata"><p>after</p></section></body>'
    )
    assert cut("<body><section id='x'></section></body>") == "<body><section id='x'></section></body>"
    unclosed = '<section id="api-reference"><section id="a">'
    assert cut(unclosed) == unclosed  # not a page Sphinx writes: left as it is
