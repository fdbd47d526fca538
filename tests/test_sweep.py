"""flightdyn.sweep: batched modes equal the per-case path of flightdyn.modes."""

import math

import numpy as np
import pytest

import flightdyn as fd
from flightdyn.sweep import MODE_NAMES, batch_aircraft, static_margin, sweep

FIGURES = ("wn", "zeta", "period", "t_half", "t_double", "tau")


def assert_case_matches(res, index, case_ac, tol=1e-10):
    """Sweep entry ``index`` against modes() of the single Aircraft ``case_ac``."""
    per_case = fd.modes(case_ac)
    flat = {**per_case["longitudinal"], **per_case["lateral"]}
    for name in MODE_NAMES:
        got = res[name]
        mode = flat.get(name)
        if mode is None:
            assert got.kind[index] == "", (name, index)
            assert np.isnan(got.eigenvalue[index].real)
            continue
        assert got.kind[index] == mode.kind, (name, index)
        lam = complex(got.eigenvalue[index])
        assert abs(lam - mode.eigenvalue) <= tol * max(1.0, abs(mode.eigenvalue)), (name, index)
        for fig in FIGURES:
            want, have = getattr(mode, fig), float(getattr(got, fig)[index])
            if want is None:
                assert math.isnan(have), (name, fig, index)
            else:
                assert have == pytest.approx(want, rel=tol, abs=0), (name, fig, index)


def test_scalar_sweep_is_the_base_aircraft(b747):
    res = sweep(b747)
    assert res.shape == ()
    assert_case_matches(res, (), b747)


def test_random_cases_equal_replace_and_modes(b747):
    rng = np.random.default_rng(20240611)
    n = 40
    scale = {
        "Cmalpha": (0.3, 1.7),
        "Cmq": (0.5, 1.5),
        "Cmalphadot": (0.5, 1.5),
        "m": (0.7, 1.3),
        "qbar": (0.6, 1.4),
        "Ixx": (0.97, 1.2),
        "Iyy": (0.97, 1.2),
        "Izz": (0.9, 1.0),
        "Ixz": (-1.0, 3.0),
        "Clbeta": (0.2, 2.0),
        "Cnbeta": (0.2, 2.0),
        "Clp": (0.5, 1.5),
        "Cnr": (0.5, 1.5),
        "V": (0.8, 1.2),
        "alpha": (0.0, 3.0),
        "gamma": (0.0, 0.0),
        "CLalpha": (0.8, 1.2),
        "CTxu": (0.0, 2.0),
    }
    changes = {k: b747[k] * rng.uniform(lo, hi, n) for k, (lo, hi) in scale.items()}
    changes["gamma"] = rng.uniform(-0.1, 0.1, n)  # climbs and descents: theta1 != 0
    res = sweep(b747, **changes)
    assert res.shape == (n,)
    for i in range(n):
        case = b747.replace(**{k: float(v[i]) for k, v in changes.items()})
        assert_case_matches(res, i, case)


def test_static_margin_pseudo_key(b747):
    sm = np.array([0.05, 0.15, 0.3])
    res = sweep(b747, static_margin=sm)
    for i, s in enumerate(sm):
        assert_case_matches(res, i, b747.replace(Cmalpha=-b747.CLalpha * s))
    assert static_margin(b747) == pytest.approx(1.0 / 4.4)
    with pytest.raises(ValueError):
        sweep(b747, static_margin=0.1, Cmalpha=-1.0)


@pytest.mark.parametrize(
    "grid, expect",
    [
        # stiff, heavily damped pitch: the short period splits into two real roots
        (
            dict(Cmalpha=np.linspace(-0.02, -2.0, 12)[:, None], Cmq=np.array([-20.5, -100.0])),
            {"short-period": "real-pair"},
        ),
        # weak roll damping and strong dihedral: roll and spiral merge into a pair
        (
            dict(Clbeta=np.linspace(-0.6, 0.05, 12)[:, None], Clp=np.linspace(-0.02, -0.6, 6)),
            {"roll-spiral": "oscillatory"},
        ),
        # weathercock instability: the Dutch roll splits into two real roots
        (
            dict(Cnbeta=np.linspace(-0.2, 0.3, 15)[:, None], Cnr=np.array([-0.28, -2.0])),
            {"dutch-roll": "real-pair", "roll-spiral": "oscillatory"},
        ),
    ],
)
def test_every_identification_branch(b747, grid, expect):
    res = sweep(b747, **grid)
    for name, kind in expect.items():
        assert np.any(res[name].kind == kind), (name, kind)  # the branch is exercised
    for index in np.ndindex(res.shape):
        case = b747.replace(**{k: float(v[index]) for k, v in res.parameters.items()})
        assert_case_matches(res, index, case)


def test_broadcast_shape_and_matrices(b747):
    res = sweep(
        b747,
        m=np.array([2.5e5, 3e5])[:, None, None],
        qbar=np.linspace(1e4, 2e4, 3)[:, None],
        Cmq=np.array([-15.0, -20.0, -25.0, -30.0]),
    )
    assert res.shape == (2, 3, 4) and len(res) == 24
    assert res.A["longitudinal"].shape == (2, 3, 4, 4, 4)
    case = b747.replace(m=3e5, qbar=1.5e4, Cmq=-25.0)
    np.testing.assert_allclose(
        res.A["longitudinal"][1, 1, 2], fd.longitudinal_matrices(case)[0], rtol=1e-12, atol=1e-15
    )
    np.testing.assert_allclose(res.A["lateral"][1, 1, 2], fd.lateral_matrices(case)[0], rtol=1e-12, atol=1e-15)
    # the raw roots are the eigenvalues of each case's matrix (as a set)
    want = np.sort_complex(np.linalg.eigvals(fd.longitudinal_matrices(case)[0]))
    np.testing.assert_allclose(np.sort_complex(res.eigenvalues["longitudinal"][1, 1, 2]), want, rtol=1e-10)


def test_bad_values_are_refused(b747):
    with pytest.raises(KeyError):
        sweep(b747, Cmalfa=[-1.0])
    with pytest.raises(ValueError, match="positive"):
        sweep(b747, m=np.array([1e5, -1.0]))
    with pytest.raises(ValueError):
        sweep(b747, Ixz=np.array([0.0, 1e9]))
    with pytest.raises(ValueError):
        b747.replace(Ixz=1e9)  # the same case is refused by the per-case path


def test_batch_case_is_replace(b747):
    batch = batch_aircraft(b747, m=np.array([2.5e5, 3.0e5]), static_margin=0.2)
    case = batch.case(b747, 1)
    assert case == b747.replace(m=3.0e5, Cmalpha=-0.2 * b747.CLalpha)


def test_sweep_against_hand_typed_equations(b747):
    # Independent of flightdyn: Roskam's English-unit data, equations typed in tests/reference.py,
    # characteristic polynomial roots, for three values of Cm_alpha.
    from reference import longitudinal_roots, match

    cmas = np.array([-1.0, -0.5, -1.8])
    res = sweep(b747, Cmalpha=cmas)
    for k, cma in enumerate(cmas):
        assert match(res.eigenvalues["longitudinal"][k], longitudinal_roots(Cma=cma)) < 1e-8


@pytest.mark.parametrize(
    "grid",
    [
        dict(Cmalpha=np.linspace(-0.02, -2.0, 6)[:, None], Cmq=np.array([-20.5, -100.0])),  # split short period
        dict(Clbeta=np.linspace(-0.6, 0.05, 6)[:, None], Clp=np.linspace(-0.02, -0.6, 3)),  # roll-spiral pair
        dict(Cnbeta=np.linspace(-0.2, 0.3, 6)[:, None], Cnr=np.array([-0.28, -2.0])),  # split Dutch roll
    ],
)
def test_the_modes_of_one_case_are_those_of_that_airplane(b747, grid):
    """modes_at(i), built from the sweep's batched roots, against modes() of the replaced airplane:
    names, kinds, roots, figures and eigenvector shapes (a second path through numpy.linalg.eig)."""
    res = sweep(b747, **grid)
    for index in np.ndindex(res.shape):
        case = b747.replace(**{k: float(v[index]) for k, v in res.parameters.items()})
        want, got = fd.modes(case), res.modes_at(index)
        for group in ("longitudinal", "lateral"):
            assert list(got[group]) == list(want[group]), (index, group)
            for name, mode in want[group].items():
                have = got[group][name]
                if mode is None:
                    assert have is None
                    continue
                assert (have.kind, have.reference) == (mode.kind, mode.reference), (index, name)
                assert np.allclose(have.eigenvalues, mode.eigenvalues, rtol=1e-10, atol=0)
                for fig in FIGURES:
                    w, h = getattr(mode, fig), getattr(have, fig)
                    assert (w is None and h is None) or h == pytest.approx(w, rel=1e-10), (index, name, fig)
                for state, c in mode.shape.items():
                    assert have.shape[state] == pytest.approx(c, rel=1e-8, abs=1e-12), (index, name, state)
