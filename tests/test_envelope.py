"""The level maps over (cg, weight) and the interactive figure's page (flightdyn.envelope).

The levels of a sweep are checked case by case against ``flightdyn.handling.assess`` on the single
airplane of that case (a separate path: the modes and their eigenvectors of ``flightdyn.modes``).
The figure's HTML is checked for what the static book needs: no CDN, reproducible output, every
case stored.
"""

from __future__ import annotations

import json
import math
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import flightdyn as fd
from flightdyn import envelope as ev
from flightdyn import equilibrium as eq
from flightdyn import handling as hq

LB = 0.45359237


def _worst_by_mode(ac, category):
    worst = {}
    for a in hq.assess(ac, category):
        level = ev.UNRATED_CODE if a.level == hq.UNRATED else a.level
        worst[a.mode] = max(worst.get(a.mode, 0), level)
    if "roll-spiral" in worst:
        worst["roll"] = worst["spiral"] = worst.pop("roll-spiral")
    return worst


@pytest.mark.parametrize("name", list(ev.CONDITIONS))
def test_level_map_matches_the_assessment_of_each_case(name):
    top = 630_000 if "approach" in name else 833_000
    lm = ev.level_map(name, np.linspace(0.05, 0.45, 9), np.linspace(400_000, top, 4) * LB)
    assert lm.result.shape == (9, 4) and set(lm.levels) == set(ev.LEVEL_MODES)
    for i in range(9):
        for j in range(4):
            case = lm.aircraft.replace(**{k: float(v[i, j]) for k, v in lm.changes.items()})
            mine = {k: int(v[i, j]) for k, v in lm.levels.items()}
            assert mine == _worst_by_mode(case, lm.condition.category), (name, i, j)


def test_level_map_reaches_the_far_cases():
    # far aft of the neutral point the short period splits and diverges: fails
    lm = ev.level_map("b747-200-cruise", [0.25, 0.6], [fd.load("b747-200-cruise").m])
    assert lm.levels["short-period"][1, 0] == hq.FAILS
    assert lm.worst[1, 0] == hq.FAILS and lm.worst[0, 0] in (1, 2)


def test_each_map_rates_its_condition_in_its_category():
    """A condition's map at the data's own loading gives, mode by mode, the worst level that
    `flightdyn.handling.assess` gives with the condition's category (the approach terminal, C; the
    cruises B), and a data set that is not a condition needs its category named."""
    from flightdyn import handling as hq

    for name, cond in ev.CONDITIONS.items():
        ac = fd.load(name)
        assert cond.category == ("C" if "approach" in ac.name else "B")
        lm = ev.level_map(name, [ac.cg], [ac.m])
        worst = {}
        for a in hq.assess(ac, cond.category):
            if a.level != hq.UNRATED:
                worst[a.mode] = max(worst.get(a.mode, 0), a.level)
        assert {k: int(v[0, 0]) for k, v in lm.levels.items()} == worst
    with pytest.raises(ValueError, match="give the category"):
        ev.level_map("b747-200-cruise-as-printed", [0.25], [3e5])


_SCRIPT = f"""
import sys
sys.path.insert(0, {str(Path(__file__).resolve().parents[1] / "book")!r})  # the book's layer
import numpy as np
from flightdyn import envelope as ev
from _ext.interactive import interactive_roots
maps = [ev.level_map(n, [0.2, 0.25, 0.3], np.array([4.0e5, 5.0e5, 6.0e5]) * 0.45359237) for n in ev.CONDITIONS]
print(interactive_roots(maps))
"""


@pytest.fixture(scope="module")
def page():
    runs = [
        subprocess.run([sys.executable, "-c", _SCRIPT], capture_output=True, text=True, timeout=120, check=True).stdout
        for _ in range(2)
    ]
    assert runs[0] == runs[1], "the figure's HTML differs between two fresh processes"
    return runs[0]


@pytest.mark.slow
def test_interactive_page_loads_bokeh_from_the_build_not_a_cdn(page):
    import bokeh

    sources = re.findall(r'<script src="([^"]+)"', page)
    assert sources == [
        f"../interactive/bokeh-{bokeh.__version__}/{f}" for f in ("bokeh.min.js", "bokeh-widgets.min.js")
    ]
    assert "http://" not in page and "https://" not in page.replace("https://bokeh", "")
    assert "cdn.bokeh.org" not in page and "require" not in page.split("application/json")[0]


@pytest.mark.slow
def test_interactive_page_stores_every_case(page):
    data = re.search(r'<script type="application/json" id="([^"]+)-data">(.*?)</script>', page, re.S)
    store = json.loads(data.group(2))
    assert len(store) == 3 and all(len(c) == 3 and all(len(line) == 3 for line in c) for c in store)
    x, y, modes, rows = store[1][1][0]
    assert len(x) == len(y) == len(modes) == 8 and {r[0] for r in rows} >= {0, 1, 2}
    levels = {r[4] for c in store for line in c for case in line for r in case[3]}
    assert levels <= {0, 1, 2, 3, 4}
    assert 'Bokeh.embed.embed_item(item, "flightdyn-envelope-roots")' in page


# MIL-F-8785C, Level 1 least damping ratios, typed from the specification: clause 3.2.2.1.2 (Table
# IV: short period, Category B 0.30, Category C 0.35), 3.2.1.2 (phugoid 0.04), Table VI (Dutch
# roll, Class III, Categories B and C: 0.08).
LEVEL1_ZETA = {"B": (0.30, 0.08, 0.04), "C": (0.35, 0.08, 0.04)}


@pytest.mark.parametrize("category", ["B", "C"])
def test_the_interactive_figure_draws_the_level_1_damping_ratios(category):
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "book"))
    from _ext.interactive import zeta_boundaries

    lines, note = zeta_boundaries(category)
    for source, zeta in zip(lines, LEVEL1_ZETA[category]):
        for xs, ys in zip(source["xs"], source["ys"]):
            assert xs[0] == ys[0] == 0.0 and xs[1] < 0  # from the origin into the left half-plane
            assert -xs[1] / math.hypot(xs[1], ys[1]) == pytest.approx(zeta, rel=1e-5)  # stored at 6 figures
        assert sorted(np.sign([ys[1] for ys in source["ys"]])) == [-1.0, 1.0]  # both halves
        assert f"ζ {zeta:g}" in note
    assert f"Category {category}" in note


@pytest.mark.parametrize("klass", ["I", "III"])
def test_the_levels_of_a_sweep_are_those_of_the_airplane_s_class(klass):
    """A stack of cases is rated in the class given, as ``handling.assess`` rates one airplane.  On
    approach (Category C), with twice the yaw damping C_nr, the 747's Dutch roll is damped enough for
    either class (zeta wn 0.15 rad/s) but its frequency, 0.72 rad/s, is Level 1 only for Class III
    (Table VI: at least 0.4 rad/s; Class I needs 1.0), so the class decides its level."""
    from flightdyn.sweep import batch_aircraft, sweep

    base = fd.load("b747-200-approach")
    ac = base.replace(Cnr=2 * base.Cnr)
    dr = fd.lateral_modes(ac)["dutch-roll"]
    assert 0.4 < dr.wn < 1.0 and dr.zeta * dr.wn >= 0.15  # the case that tells the classes apart
    changes = eq.loading(ac, cg=np.array([[ac.cg]]), m=np.array([[ac.m]]))
    res = sweep(ac, **changes)
    levels = ev.sweep_levels(res, hq.n_alpha(batch_aircraft(ac, **changes)), "C", klass)
    worst = {}
    for a in hq.assess(ac, "C", klass=klass):
        if a.level != hq.UNRATED:
            worst[a.mode] = max(worst.get(a.mode, 0), a.level)
    assert {k: int(v[0, 0]) for k, v in levels.items()} == worst
    assert int(levels["dutch-roll"][0, 0]) == (1 if klass == "III" else 2)


def test_the_rules_read_no_shape_but_those_they_name():
    """A stack is rated with only handling.SHAPES_READ's eigenvectors: the levels are those of the
    modes with every shape, on a grid that splits the Dutch roll and merges roll and spiral."""
    from flightdyn.sweep import sweep

    ac = fd.load("b747-200-cruise")
    res = sweep(ac, Cnbeta=np.linspace(-0.2, 0.3, 6)[:, None], Clp=np.array([-0.02, -0.3]), Cnr=-0.28)
    kinds = {str(k) for name in ("dutch-roll", "roll-spiral") for k in res[name].kind.ravel()}
    assert {"real-pair", "oscillatory"} <= kinds  # the branches are exercised
    for i in range(len(res)):
        for category in ("A", "B", "C"):
            full = hq.levels(res.modes_at(i), 1.0, category)
            assert hq.levels(res.modes_at(i, shapes=hq.SHAPES_READ), 1.0, category) == full, (i, category)
