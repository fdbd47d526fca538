"""MIL-F-8785C levels (Class III, Category B) against boundaries written out by hand."""

import math
import re
from importlib import resources

import numpy as np
import pytest

import flightdyn as fd
from flightdyn import handling as hq

# The Category B limits as listed in the clause-by-clause transcriptions (see
# flightdyn.handling), typed here independently of the module's table.
SP_ZETA = [(0.30, 2.0), (0.20, 2.0), (0.15, math.inf)]
CAP_B = [(0.085, 3.6), (0.038, 10.0)]
DR = [(0.08, 0.15, 0.4), (0.02, 0.05, 0.4), (0.0, -math.inf, 0.4)]
TAU_R = [1.4, 3.0, 10.0]
SPIRAL_T2 = [20.0, 8.0, 4.0]


def hand_level_sp_zeta(z):
    return next((i + 1 for i, (lo, hi) in enumerate(SP_ZETA) if lo <= z <= hi), 4)


def hand_level_dr(zeta, wn):
    return next((i + 1 for i, (z, zw, w) in enumerate(DR) if zeta >= z and zeta * wn >= zw and wn >= w), 4)


def hand_level_max(x, limits):
    return next((i + 1 for i, lim in enumerate(limits) if x <= lim), 4)


def hand_level_min(x, limits):
    return next((i + 1 for i, lim in enumerate(limits) if x >= lim), 4)


def test_n_alpha_from_roskam_english_values(b747):
    # n/alpha = qbar S CLalpha / W, with W in lbf: 287.2 * 5500 * 4.4 / 636636
    assert hq.n_alpha(b747) == pytest.approx(287.2 * 5500 * 4.4 / 636636, rel=1e-9)


@pytest.mark.parametrize("zeta", [0.1, 0.149, 0.15, 0.19, 0.2, 0.25, 0.3, 0.7, 1.3, 2.0, 2.01, 3.0])
def test_short_period_damping_boundaries(zeta):
    assert hq.level_short_period_damping(zeta) == hand_level_sp_zeta(zeta)


# Figure 2 (Category B): Level 3 is CAP >= 0.038 with no upper bound.
@pytest.mark.parametrize(
    "cap, level",
    [
        (0.03, hq.FAILS),
        (0.038, 2),
        (0.06, 2),
        (0.085, 1),
        (1.0, 1),
        (3.6, 1),
        (3.7, 2),
        (10.0, 2),
        (12.0, 3),
        (0.001, hq.FAILS),
        (1e3, 3),
    ],
)
def test_cap_boundaries(cap, level):
    nalpha = 10.0
    wn = math.sqrt(cap * nalpha)
    assert hq.level_short_period_frequency(wn, nalpha) == level


@pytest.mark.parametrize(
    "zeta, wn", [(0.1, 2.0), (0.1, 1.0), (0.08, 1.875), (0.05, 2.0), (0.03, 1.0), (0.01, 1.0), (-0.01, 1.0), (0.5, 0.3)]
)
def test_dutch_roll_boundaries(zeta, wn):
    assert hq.level_dutch_roll(zeta, wn) == hand_level_dr(zeta, wn)


@pytest.mark.parametrize("tau", [0.5, 1.4, 1.5, 3.0, 5.0, 10.0, 11.0])
def test_roll_boundaries(tau):
    assert hq.level_roll(tau) == hand_level_max(tau, TAU_R)


@pytest.mark.parametrize("t2", [2.0, 4.0, 6.0, 8.0, 15.0, 20.0, 100.0])
def test_spiral_boundaries(t2):
    assert hq.level_spiral(t2) == hand_level_min(t2, SPIRAL_T2)
    assert hq.level_spiral(None) == 1


def test_phugoid_boundaries():
    assert hq.level_phugoid(0.05) == 1
    assert hq.level_phugoid(0.04) == 1
    assert hq.level_phugoid(0.03) == 2
    assert hq.level_phugoid(-0.01, t_double=60.0) == 3
    assert hq.level_phugoid(-0.05, t_double=30.0) == 4


def test_assess_the_747(b747):
    m = fd.modes(b747)
    sp, ph = m["longitudinal"]["short-period"], m["longitudinal"]["phugoid"]
    dr, roll, spiral = (m["lateral"][k] for k in ("dutch-roll", "roll", "spiral"))
    got = {(a.mode, a.quantity): a.level for a in hq.assess(b747)}
    cap = sp.wn**2 / (287.2 * 5500 * 4.4 / 636636)
    assert got[("short-period", "zeta_sp")] == hand_level_sp_zeta(sp.zeta) == 1
    assert got[("short-period", "wn_sp^2/(n/alpha)")] == (1 if 0.085 <= cap <= 3.6 else 2) == 1
    assert got[("phugoid", "zeta_p")] == (1 if ph.zeta >= 0.04 else 2) == 2
    assert max(v for (mode, _), v in got.items() if mode == "dutch-roll") == hand_level_dr(dr.zeta, dr.wn) == 2
    assert got[("roll", "tau_R")] == hand_level_max(roll.tau, TAU_R) == 1
    assert spiral.stable and got[("spiral", "T2")] == 1


def test_assess_the_corrupted_tables(b747_printed):
    got = {(a.mode, a.quantity): a.level for a in hq.assess(b747_printed)}
    # The pasted Table 7 gives an unstable Dutch roll and spiral and a sluggish roll.
    assert max(v for (mode, _), v in got.items() if mode == "dutch-roll") == hq.FAILS
    assert got[("roll", "tau_R")] == 3
    assert got[("spiral", "T2")] == 3


def test_limits_agreed_by_several_transcriptions_are_verified(b747):
    flags = {a.quantity: a.verified for a in hq.assess(b747)}
    assert flags["wn_sp^2/(n/alpha)"] is True and flags["zeta_sp"] is True
    # Category C's Level 2 CAP bound and wn floor rest on fewer sources: flagged
    flags_c = {a.quantity: a.verified for a in hq.assess(b747, category="C")}
    assert flags_c["wn_sp^2/(n/alpha)"] is False and flags_c["wn_sp"] is False


# Table IV, Figures 1 and 3, Table VI and Table VIII for Categories A and C, typed here.
SP_ZETA_AC = [(0.35, 1.30), (0.25, 2.0), (0.15, math.inf)]
DR_A = [(0.19, 0.35, 0.4), (0.02, 0.05, 0.4), (0.0, -math.inf, 0.4)]
DR_C = [(0.08, 0.10, 0.4), (0.02, 0.05, 0.4), (0.0, -math.inf, 0.4)]


@pytest.mark.parametrize("zeta", [0.2, 0.3, 0.35, 1.2, 1.31, 2.1])
def test_categories_a_and_c_short_period_damping(zeta):
    want = next((i + 1 for i, (lo, hi) in enumerate(SP_ZETA_AC) if lo <= zeta <= hi), 4)
    assert hq.level_short_period_damping(zeta, "A") == hq.level_short_period_damping(zeta, "C") == want


@pytest.mark.parametrize("zeta, wn", [(0.2, 2.0), (0.1, 1.2), (0.09, 1.0), (0.19, 1.5), (0.05, 1.5)])
def test_categories_a_and_c_dutch_roll(zeta, wn):
    def hand(table):
        return next((i + 1 for i, (z, zw, w) in enumerate(table) if zeta >= z and zeta * wn >= zw and wn >= w), 4)

    assert hq.level_dutch_roll(zeta, wn, category="A") == hand(DR_A)
    assert hq.level_dutch_roll(zeta, wn, category="C") == hand(DR_C)


def test_spiral_category_c_allows_a_faster_divergence():
    assert hq.level_spiral(15.0, "B") == 2 and hq.level_spiral(15.0, "C") == 1


def test_phi_beta_rule_raises_the_minimum_damping():
    # X = wn^2 |phi/beta| = 40: Level 1 minimum zeta wn 0.15 + 0.014 * 20 = 0.43 (Category B)
    assert hq.dutch_roll_zeta_wn_minimum(1, 40.0) == pytest.approx(0.43)
    assert hq.level_dutch_roll(0.3, 1.0, phi_beta=10.0) == 1
    assert hq.level_dutch_roll(0.3, 1.0, phi_beta=40.0) == 2  # 0.3 < 0.43; Level 2: 0.05 + 0.009*20 = 0.23


def test_cap_floor_in_category_a():
    # a CAP inside Figure 1's Level 1 band but wn_sp below its 1.0 rad/s floor is Level 2
    nalpha = 3.0
    assert hq.level_short_period_frequency(0.9, nalpha, "A") == 2
    assert hq.level_short_period_frequency(1.1, nalpha, "A") == 1


@pytest.mark.parametrize(
    "t30, cat, rng, level",
    [
        (1.9, "B", "M", 1),
        (2.1, "B", "M", 2),
        (2.1, "B", "L", 1),
        (4.5, "B", "M", 3),
        (5.5, "B", "H", 4),
        (2.5, "C", "M", 1),
        (5.9, "C", "L", 3),
    ],
)
def test_roll_performance_table_ixf(t30, cat, rng, level):
    assert hq.level_roll_performance(t30, cat, rng) == level


def test_cap_unit_is_written_one_way(b747):
    a = next(a for a in hq.assess(b747) if a.quantity == "wn_sp^2/(n/alpha)")
    assert a.unit == hq.CAP_UNIT
    assert hq.CAP_UNIT in hq.REQUIREMENTS["short-period-frequency"].quantity


def test_phugoid_damping_and_time_to_double_are_separate_requirements():
    zeta, t2 = hq.REQUIREMENTS["phugoid-zeta"], hq.REQUIREMENTS["phugoid-t2"]
    assert set(zeta.levels) == {1, 2} and "damping ratio" in zeta.quantity
    assert set(t2.levels) == {3} and t2.quantity.endswith("s (Level 3)") and t2.levels[3] == (55.0, None)
    assert zeta.clause == t2.clause == "3.2.1.2"


def test_unstable_phugoid_is_rated_on_its_time_to_double(b747):
    # No thrust-speed term: the phugoid diverges slowly (see the errata chapter, D2).
    ac = b747.replace(CTxu=0.0)
    ph = fd.longitudinal_modes(ac)["phugoid"]
    sigma = ph.eigenvalue.real
    assert sigma > 0
    a = next(a for a in hq.assess(ac) if a.mode == "phugoid")
    assert a.quantity == "T2" and a.unit == "s" and a.requirement == "phugoid-t2"
    assert a.value == pytest.approx(math.log(2) / sigma, rel=1e-12)
    assert a.level == (3 if math.log(2) / sigma >= 55.0 else 4) == 3


def _modes_in(assessments):
    return {a.mode for a in assessments}


def test_short_period_split_by_an_unstable_static_margin_fails(b747):
    ac = b747.replace(Cmalpha=+0.2)
    sp = fd.longitudinal_modes(ac)["short-period"]
    assert sp.kind == "real-pair" and sp.eigenvalue.real > 0
    got = [a for a in hq.assess(ac) if a.mode == "short-period"]
    assert got, "the split short period must not be dropped"
    damping = next(a for a in got if a.requirement == "short-period-damping")
    assert damping.level == hq.FAILS and damping.clause.startswith("3.2.2.1.2")
    assert damping.value == pytest.approx(math.log(2) / max(z.real for z in sp.eigenvalues), rel=1e-12)
    assert "divergent" in damping.note and "time-to-double" in damping.note
    cap = next(a for a in got if a.requirement == "short-period-frequency")
    assert cap.level == hq.FAILS and "no natural frequency" in cap.note


def test_short_period_split_into_two_stable_roots_is_rated_as_overdamped(b747):
    # Very strong pitch damping and a small static margin: two stable real roots.
    ac = b747.replace(Cmq=-300.0, Cmalpha=-0.1)
    sp = fd.longitudinal_modes(ac)["short-period"]
    r1, r2 = (z.real for z in sp.eigenvalues)
    assert sp.kind == "real-pair" and r1 < 0 and r2 < 0
    # (s - r1)(s - r2) = s^2 + 2 zeta wn s + wn^2
    wn, zeta = math.sqrt(r1 * r2), -(r1 + r2) / (2 * math.sqrt(r1 * r2))
    got = {a.quantity: a for a in hq.assess(ac) if a.mode == "short-period"}
    assert got["zeta_sp"].value == pytest.approx(zeta, rel=1e-12) and zeta > 1
    assert got["zeta_sp"].level == hand_level_sp_zeta(zeta)
    nalpha = 287.2 * 5500 * 4.4 / 636636
    assert got["wn_sp^2/(n/alpha)"].value == pytest.approx(wn**2 / nalpha, rel=1e-9)


def test_dutch_roll_split_by_directional_instability_fails(b747):
    ac = b747.replace(Cnbeta=-0.2)
    dr = fd.lateral_modes(ac)["dutch-roll"]
    assert dr.kind == "real-pair" and dr.eigenvalue.real > 0
    got = [a for a in hq.assess(ac) if a.mode == "dutch-roll"]
    assert len(got) == 1 and got[0].level == hq.FAILS and got[0].clause.startswith("3.3.1.1")
    assert got[0].value == pytest.approx(dr.t_double) and "divergent" in got[0].note


def _mode(name, roots, kind, shape=None):
    from flightdyn.modes import mode_figures

    lam = max(roots, key=lambda z: z.real)
    return fd.Mode(
        name=name, eigenvalue=lam, kind=kind, shape=shape or {}, eigenvalues=tuple(roots), **mode_figures(lam)
    )


def test_dutch_roll_split_into_two_stable_roots_is_not_rated(b747):
    m = fd.modes(b747)
    m["lateral"] = {
        **m["lateral"],
        "dutch-roll": _mode("dutch-roll", (complex(-0.3), complex(-2.0)), "real-pair", {"beta": 1, "phi": 0.5}),
    }
    got = [a for a in hq.assess_modes(m, hq.n_alpha(b747)) if a.mode == "dutch-roll"]
    assert len(got) == 1 and got[0].level == hq.UNRATED
    assert got[0].note.startswith("not rated") and "3.3.1.1" in got[0].note


def test_coupled_roll_spiral_is_rated_by_clause_3_3_1_4(b747):
    ac = b747.replace(Clp=-0.02)  # roll and spiral merge (see test_model)
    rs = fd.lateral_modes(ac)["roll-spiral"]
    assert rs is not None
    got = [a for a in hq.assess(ac) if a.mode == "roll-spiral"]
    assert len(got) == 1 and got[0].clause == "3.3.1.4"
    zw = rs.zeta * rs.wn  # Levels: zeta wn >= 0.5, 0.3, 0.15 rad/s, typed here
    assert got[0].value == pytest.approx(zw)
    assert got[0].level == next((i + 1 for i, lim in enumerate((0.5, 0.3, 0.15)) if zw >= lim), hq.FAILS)


@pytest.mark.parametrize(
    "changes", [{}, {"Cmalpha": 0.2}, {"Cmq": -300.0, "Cmalpha": -0.1}, {"Cnbeta": -0.2}, {"Clp": -0.02}, {"CTxu": 0.0}]
)
def test_no_mode_is_dropped(b747, changes):
    ac = b747.replace(**changes)
    present = {k for group in fd.modes(ac).values() for k, v in group.items() if v is not None}
    assert _modes_in(hq.assess(ac)) == present


def test_phi_beta_of_the_dutch_roll(b747):
    dr = fd.lateral_modes(b747)["dutch-roll"]
    # |phi/beta| from the eigenvector, written out: A v = lambda v with v normalised to beta = 1
    A, _ = fd.lateral_matrices(b747)
    vals, vecs = np.linalg.eig(A)
    k = int(np.argmin(abs(vals - dr.eigenvalue)))
    v = vecs[:, k] / vecs[0, k]
    assert hq.dutch_roll_phi_beta(dr) == pytest.approx(abs(vals[k]) ** 2 * abs(v[3]), rel=1e-9)
    # The 747 in cruise is far below the 20 (rad/s)^2 at which clause 3.3.1.1 raises the minimum
    assert hq.dutch_roll_phi_beta(dr) < hq.PHI_BETA_THRESHOLD
    assert all(a.note == "" for a in hq.assess(b747) if a.mode == "dutch-roll")


def test_raised_dutch_roll_minimum_applies_above_20(b747):
    m = fd.modes(b747)
    lam = complex(-0.2, 2.0)
    m["lateral"] = {
        **m["lateral"],
        "dutch-roll": _mode("dutch-roll", (lam, lam.conjugate()), "oscillatory", {"beta": 1, "phi": 3.0}),
    }
    # wn^2 |phi/beta| = 4.04 * 3 = 12.1 < 20: no flag; with phi/beta = 6: 24.2 > 20: flagged
    assert all(a.note == "" for a in hq.assess_modes(m, 10.0) if a.mode == "dutch-roll")
    m["lateral"]["dutch-roll"] = _mode("dutch-roll", (lam, lam.conjugate()), "oscillatory", {"beta": 1, "phi": 6.0})
    zw = next(a for a in hq.assess_modes(m, 10.0) if a.quantity == "zeta_d wn_d")
    x = 4.04 * 6.0  # wn^2 |phi/beta|
    assert "raised" in zw.note and zw.levels[1] == f">= {0.15 + 0.014 * (x - 20):.3g}"
    assert zw.level == (1 if 0.2 >= 0.15 + 0.014 * (x - 20) else 2)


def test_cap_below_level_3_fails_in_the_assessment(b747):
    # A very light pitch stiffness: the short period stays oscillatory but its CAP falls below 0.038.
    ac = b747.replace(Cmalpha=-0.05)
    sp = fd.longitudinal_modes(ac)["short-period"]
    cap = sp.wn**2 / (287.2 * 5500 * 4.4 / 636636)
    a = next(a for a in hq.assess(ac) if a.quantity == "wn_sp^2/(n/alpha)")
    assert sp.kind == "oscillatory" and cap < 0.038
    assert a.level == hq.FAILS


# ---------------------------------------------------------------------------
# The limits as data: flightdyn/data/standards/mil-f-8785c.toml
# ---------------------------------------------------------------------------
LIMITS_TEXT = (resources.files("flightdyn") / hq.LIMITS_FILE).read_text(encoding="utf-8")


def _every_requirement():
    for klass, by_cat in hq.REQUIREMENTS_BY_CLASS.items():
        for cat, reqs in by_cat.items():
            for r in reqs.values():
                for one in r.values() if isinstance(r, dict) else [r]:
                    assert (one.category, one.aircraft_class) == (cat, klass)
                    yield one


def test_the_limits_load_from_the_data_file_and_each_has_a_clause():
    table = hq._parse(LIMITS_TEXT)
    assert table == hq._table()
    clause = re.compile(r"^3(\.\d)+( \((Table [IVX]+[a-f]?|Figure \d)\))?$")
    used = list(_every_requirement())
    # ten requirements for each of 5 classes x 3 categories, and the frequency floor of Category A (every class)
    # and of Category C (Classes II-L and III)
    assert len(used) == 5 * 3 * 10 + 5 + 2
    for r in used:
        assert clause.match(r.clause), (r.key, r.clause)
        assert r.sources and r.quantity and r.levels is not None
        assert all(lv in (1, 2, 3) for lv in r.levels)
    for part in ("phi-beta", "ixf", "ixa"):
        assert clause.match(table[part]["clause"]), part
        assert "{" not in table[part].get("sources", ""), part
    assert {r.key for r in used} == set(table["requirements"])
    assert hq.PHI_BETA_THRESHOLD == table["phi-beta"]["threshold"]
    assert hq.PHI_BETA_SLOPE == table["phi-beta"]["slope"]


def test_a_limit_missing_or_malformed_names_the_file_and_the_field():
    broken = {
        "[spiral]\nclause": ("[spiral]\nclausx", r"mil-f-8785c\.toml: \[spiral\]\.rows\[0\]: missing 'clause'"),
        "levels = { 1 = { max = 1.4 }": ("levels = { 1 = { max = 'x' }", r"\[roll\]\.rows\[2\]\.levels\.1\.max"),
        "slope = { 1 = 0.014,": ("slope = { 0 = 0.014,", r"\[dutch-roll-phi-beta\]\.slope\.1: missing"),
        'sources = "{AVL}, p. 27"': (
            'sources = "{AVX}, p. 27"',
            r"\[roll-performance-ixa\]\.sources: 'AVX' is not one",
        ),
        "0.35, max = 1.30": ("1.35, max = 1.30", r"short-period-damping\]\.rows\[0\]\.levels\.1: min 1\.35 > max 1\.3"),
        'categories = ["B", "C"]\nlevels = { 1 = { min = 0.5 }': (
            'categories = ["B"]\nlevels = { 1 = { min = 0.5 }',
            r"\[roll-spiral\]\.rows: no row for Category C, Class I$",
        ),
    }
    for old, (new, message) in broken.items():
        assert LIMITS_TEXT.count(old) == 1, old
        text = LIMITS_TEXT.replace(old, new)
        with pytest.raises(ValueError, match=message):
            hq._parse(text)


def test_the_levels_of_the_cruise_747_by_the_standard_s_numbers():
    """handling.levels against the limits typed here from MIL-F-8785C for Class III, Category B
    (not read from the package's data file): Dutch roll (Table VI) zeta >= 0.08, zeta wn >= 0.15,
    wn >= 0.4 for Level 1 and zeta >= 0.02, zeta wn >= 0.05 for Level 2; phugoid (3.2.1.2)
    zeta >= 0.04 for Level 1 and >= 0 for Level 2; short period (3.2.2.1.2, Figure 2) 0.30 <= zeta <= 2
    and 0.085 <= CAP <= 3.6; roll (Table VII) tau <= 1.4 s; a stable spiral meets Level 1."""
    ac = fd.load("b747-200-cruise")
    m = fd.modes(ac)
    sp, ph = m["longitudinal"]["short-period"], m["longitudinal"]["phugoid"]
    dr, roll, spiral = (m["lateral"][k] for k in ("dutch-roll", "roll", "spiral"))
    zw = dr.zeta * dr.wn
    want_dr = 1 if (dr.zeta >= 0.08 and zw >= 0.15 and dr.wn >= 0.4) else 2 if (dr.zeta >= 0.02 and zw >= 0.05) else 3
    want_ph = 1 if ph.zeta >= 0.04 else 2 if ph.zeta >= 0 else 3
    cap = sp.wn**2 / hq.n_alpha(ac)
    want_sp = 1 if (0.30 <= sp.zeta <= 2.0 and 0.085 <= cap <= 3.6) else 2
    want = {
        "short-period": want_sp,
        "phugoid": want_ph,
        "dutch-roll": want_dr,
        "roll": 1 if roll.tau <= 1.4 else 2,
        "spiral": 1 if spiral.t_double is None else 2,
    }
    assert hq.levels(m, hq.n_alpha(ac), "B", "III") == want
    assert want == {"short-period": 1, "phugoid": 2, "dutch-roll": 2, "roll": 1, "spiral": 1}
