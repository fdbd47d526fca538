"""flightdyn.nonlinear: trim, steadiness, linearisation and small-disturbance agreement."""

import math

import numpy as np
import pytest
from scipy.linalg import expm

import flightdyn as fd
from flightdyn import nonlinear as nl


@pytest.fixture(scope="module")
def model(b747):
    return nl.NonlinearModel(b747)


@pytest.fixture(scope="module")
def climbing():
    """A variant that exercises theta1 != 0 and a body-to-stability inertia rotation."""
    ac = fd.load("b747-200-cruise").replace(
        gamma=math.radians(4.0),
        Cm0=0.02,
        CmT1=-0.01,
        CmTu=0.004,
        CmTalpha=0.05,
        CnTbeta=0.01,
        CDu=0.01,
        Cyp=0.05,
        Cyr=0.2,
        CDde=0.01,
    )
    return nl.NonlinearModel(ac)


def test_trim_solves_the_hand_balance(b747, model):
    tr = model.trim
    w_over_qs = b747.m * b747.g / (b747.qbar * b747.S)
    # lift = weight and Cm = 0 are two linear equations in (alpha, de): solve them by hand
    M = np.array([[b747.CLalpha, b747.CLde], [b747.Cmalpha, b747.Cmde]])
    alpha, de = np.linalg.solve(M, [w_over_qs - b747.CL0, -b747.Cm0 - b747.CmT1])
    assert tr.alpha == pytest.approx(alpha, rel=1e-10)
    assert tr.de == pytest.approx(de, rel=1e-10)
    assert tr.CL == pytest.approx(w_over_qs, rel=1e-12)
    assert tr.CTx == pytest.approx(b747.CD0 + b747.CDalpha * alpha, rel=1e-10)  # thrust = drag
    assert tr.residual < 1e-12
    assert tr.data_at_trim.CL1 == tr.CL and tr.data_at_trim.alpha == tr.alpha


def test_climb_trim_balances_weight_component(climbing):
    ac, tr = climbing.data, climbing.trim
    w_over_qs = ac.m * ac.g / (ac.qbar * ac.S)
    assert tr.CL == pytest.approx(w_over_qs * math.cos(ac.gamma), rel=1e-10)
    assert tr.CTx - tr.CD == pytest.approx(w_over_qs * math.sin(ac.gamma), rel=1e-10)
    assert tr.residual < 1e-12


@pytest.mark.parametrize("which", ["model", "climbing"])
def test_starting_at_trim_it_stays_there(which, request):
    m = request.getfixturevalue(which)
    sim = nl.simulate(m, m.trim.state, 300.0, max_step=1.0)  # >= 300 steps, no giant leaps
    pert = sim.perturbations()
    assert max(np.max(np.abs(v)) for k, v in pert.items() if k != "u") < 1e-10
    assert np.max(np.abs(pert["u"])) < 1e-8
    # it climbs at V sin(gamma) and flies straight along its heading
    ac = m.data
    assert sim["h"][-1] - ac.h == pytest.approx(300 * ac.V * math.sin(ac.gamma), abs=1e-6)
    assert sim["north"][-1] == pytest.approx(300 * ac.V * math.cos(ac.gamma), rel=1e-12)


@pytest.mark.parametrize("which", ["model", "climbing"])
def test_finite_difference_jacobian_is_the_linear_model(which, request):
    m = request.getfixturevalue(which)
    J = nl.jacobian(m)
    for name, matrices in (("longitudinal", fd.longitudinal_matrices), ("lateral", fd.lateral_matrices)):
        A = matrices(m.trim.data_at_trim)[0]
        np.testing.assert_allclose(J[name], A, rtol=1e-6, atol=1e-6 * np.max(np.abs(A)))
    C = J["coupling"]
    assert np.max(np.abs(C[:4, 4:])) < 1e-9 and np.max(np.abs(C[4:, :4])) < 1e-9


WINDOWS = {"short-period": 12.0, "phugoid": 200.0, "dutch-roll": 20.0, "roll": 6.0, "spiral": 60.0}


def _mode_error(m, name, amp_deg):
    all_modes = fd.modes(m.trim.data_at_trim)
    mode = {**all_modes["longitudinal"], **all_modes["lateral"]}[name]
    amp = math.radians(amp_deg)
    t = np.linspace(0.0, WINDOWS[name], 401)
    sim = nl.simulate(m, nl.mode_initial_state(m, mode, amp), t[-1], t_eval=t)
    lin = mode.response(t, amp)
    ref = mode.reference
    return np.max(np.abs(sim.perturbations()[ref] - lin[ref])) / amp


@pytest.mark.parametrize("name", list(WINDOWS))
def test_small_disturbances_follow_the_linear_modes_and_large_ones_part(model, name):
    small = _mode_error(model, name, 0.1)
    large = _mode_error(model, name, 10.0)
    assert small < 1e-3  # < 0.1 % of the amplitude at 0.1 deg
    assert large > 10 * small  # the error grows faster than the amplitude


def test_elevator_step_matches_the_linear_step_response(model):
    A, B = fd.longitudinal_matrices(model.trim.data_at_trim)
    de = math.radians(0.01)
    t = np.linspace(0.0, 20.0, 41)
    sim = nl.simulate(model, model.trim.state, t[-1], t_eval=t, controls=lambda _t: {"de": de})
    # x(t) = A^-1 (e^{At} - I) B de, by matrix exponential
    lin = np.array([np.linalg.solve(A, (expm(A * tk) - np.eye(4)) @ B[:, 0] * de) for tk in t]).T
    pert = sim.perturbations()
    for i, key in enumerate(("u", "alpha", "q", "theta")):
        scale = np.max(np.abs(lin[i]))
        assert np.max(np.abs(pert[key] - lin[i])) < 1e-3 * scale, key


def test_perturbation_round_trip(model):
    pert = dict(u=3.0, alpha=0.05, q=0.01, theta=-0.02, beta=0.03, p=0.02, r=-0.01, phi=0.4, psi=1.0)
    back = nl.to_perturbations(model, nl.from_perturbations(model, **pert))
    for k, v in pert.items():
        assert back[k] == pytest.approx(v, rel=1e-12, abs=1e-15)
    with pytest.raises(KeyError):
        nl.from_perturbations(model, gamma=0.1)


def test_states_from_perturbations_reproduces_a_simulation(model):
    """The positions rebuilt from a simulation's own perturbations match its integrated ones."""
    t = np.linspace(0.0, 30.0, 3001)
    x0 = nl.from_perturbations(model, phi=math.radians(20.0), beta=0.01)
    sim = nl.simulate(model, x0, t[-1], t_eval=t)
    rebuilt = nl.states_from_perturbations(model, t, sim.perturbations())
    np.testing.assert_allclose(rebuilt[:9], sim.x[:9], rtol=1e-10, atol=1e-10)
    np.testing.assert_allclose(rebuilt[9:], sim.x[9:], atol=0.05)  # trapezoid error at 100 Hz, m


def test_release_flies_both_models_from_the_same_start(model):
    t = np.linspace(0.0, 20.0, 201)
    pert = {"theta": math.radians(2.0), "u": 3.0, "phi": math.radians(5.0), "beta": math.radians(1.0)}
    rel = nl.release(model, t, **pert)
    np.testing.assert_array_equal(rel.nonlinear.x[:, 0], nl.from_perturbations(model, **pert))
    # linear: eigen-decomposition of each block (not expm), from the same perturbations
    for states, A in (
        (fd.linear.LONGITUDINAL_STATES, fd.longitudinal_matrices(model.trim.data_at_trim)[0]),
        (fd.linear.LATERAL_STATES, fd.lateral_matrices(model.trim.data_at_trim, heading=True)[0]),
    ):
        lam, V = np.linalg.eig(A)
        c = np.linalg.solve(V, [pert.get(s, 0.0) for s in states])
        z = (V @ (c[:, None] * np.exp(np.outer(lam, t)))).real
        for s, row in zip(states, z):
            np.testing.assert_allclose(rel.linear[s], row, atol=1e-10 * max(1.0, np.max(np.abs(row))))
    h = rel.histories()
    assert set(h) == {"nonlinear", "linear"} and h["linear"].shape == h["nonlinear"].shape == (12, len(t))
    np.testing.assert_allclose(h["linear"], nl.states_from_perturbations(model, t, rel.linear))
    with pytest.raises(KeyError):
        nl.linear_release(model, t, gamma=0.1)


def _phugoid_period(model, t_end=500.0):
    """Period of the phugoid from the zero crossings of theta after a 1-degree start, s."""
    ph = fd.longitudinal_modes(model.trim.data_at_trim)["phugoid"]
    t = np.linspace(0.0, t_end, 5001)
    sim = nl.simulate(model, nl.mode_initial_state(model, ph, math.radians(1.0)), t_end, t_eval=t)
    th = sim.perturbations()["theta"]
    i = np.flatnonzero(np.diff(np.sign(th)) != 0)
    zeros = t[i] - th[i] * (t[i + 1] - t[i]) / (th[i + 1] - th[i])
    return 2.0 * float(np.mean(np.diff(zeros))), ph


def test_standard_atmosphere_density_keeps_the_trim_and_stiffens_the_phugoid(b747, model):
    from flightdyn.atmosphere import isa

    thin = nl.NonlinearModel(b747, density="isa")
    assert thin.trim.alpha == pytest.approx(model.trim.alpha, abs=1e-12)
    np.testing.assert_allclose(thin.rhs(0.0, thin.trim.state)[:9], 0.0, atol=1e-9)  # only the position moves
    T_const, ph = _phugoid_period(model)
    T_isa, _ = _phugoid_period(thin)
    assert T_const == pytest.approx(ph.period, rel=2e-3)  # constant density: the linear model's phugoid
    # Lanchester with a density gradient, by hand: w^2 = w0^2 + g/H, H = T / (g/R + dT/dh) in the troposphere
    T = isa(b747.h)["T"]
    H = T / (9.80665 / 287.05287 - 0.0065)
    w = math.sqrt((2 * math.pi / ph.period) ** 2 + b747.g / H)
    assert T_isa == pytest.approx(2 * math.pi / w, rel=0.03)
    assert T_isa < 0.95 * T_const


def test_density_choice_is_checked(b747):
    with pytest.raises(ValueError, match="density must be one of constant, isa"):
        nl.NonlinearModel(b747, density="exponential")
    with pytest.raises(ValueError, match="needs aerodynamics='coefficients'"):
        nl.NonlinearModel(b747, aerodynamics="derivatives", density="isa")


def test_the_perturbations_are_about_the_trim_given():
    """A trim_point at another speed sets U1: at the trim itself every perturbation is zero."""
    import numpy as np

    from flightdyn.equilibrium import trim
    from flightdyn.nonlinear import NonlinearModel

    ac = fd.load("b747-200-cruise")
    t = trim(ac, speed=ac.V * 1.05, surface="de")
    model = NonlinearModel(ac, trim_point=t)
    assert model.U1 == t.speed
    x = model.trim.state
    assert max(abs(float(v)) for v in nl.to_perturbations(model, x).values()) < 1e-9 * ac.V
    with pytest.raises(ValueError, match="not the trim_point's speed"):
        NonlinearModel(ac, trim_point=t, speed=ac.V)
    with pytest.raises(ValueError, match="speed is for aerodynamics='coefficients'"):
        NonlinearModel(ac, aerodynamics="derivatives", speed=ac.V * 1.05)
    assert np.isfinite(NonlinearModel(ac, aerodynamics="derivatives").U1)
