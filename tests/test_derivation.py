"""Tests of the SymPy derivation of Appendix C and of its errata.

Numbers are checked against independent computations: a plain-numpy
Newton–Euler model, finite differences of the nonlinear equations, and
:mod:`flightdyn.linear` (written independently from Roskam's equations).
Each erratum of the errata page has a test named after its ID.
"""

import math

import numpy as np
import pytest
import sympy as sp

import flightdyn as fd
from flightdyn import derivation as dv
from flightdyn.derivation import DERIVATIVE_SYMBOLS as D
from flightdyn.derivation import SYMBOLS as S

from _ext import appendix_c as ac


@pytest.fixture(scope="module")
def d():
    return dv.derive()


@pytest.fixture(scope="module")
def comps():
    return ac.comparisons()


def rel_error(a, b):
    """Largest entry-wise error relative to the largest entry of ``b``."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    return float(np.max(np.abs(a - b)) / np.max(np.abs(b)))


# ---------------------------------------------------------------- API ----
def test_derive_is_cached_and_has_the_api(d):
    assert dv.derive() is d
    assert d.longitudinal.A.shape == (4, 4) and d.longitudinal.B.shape == (4, 2)
    assert d.lateral.A.shape == (5, 5) and d.lateral.B.shape == (5, 2)
    assert d.longitudinal.state_names == ("u", "alpha", "q", "theta")
    assert d.lateral.state_names == ("beta", "p", "r", "phi", "psi")
    four = d.lateral.drop("psi")
    assert four.A.shape == (4, 4) and four.state_names == ("beta", "p", "r", "phi")
    with pytest.raises(ValueError):
        d.lateral.drop("phi")  # beta depends on phi


def test_evaluate_reports_missing_symbols(b747, d):
    with pytest.raises(ValueError, match="no value"):
        dv.evaluate(d.linear["X"].lhs, b747)  # contains Q_s etc.


# ------------------------------------------------------------ step 1 -----
def _numpy_newton_euler(x, loads, params):
    """Independent: the rigid-body equations in plain numpy."""
    U, V, W, P, Q, R, Phi, Theta, Psi = x
    m, g, Ixx, Iyy, Izz, Ixz = params
    vel, om = np.array([U, V, W]), np.array([P, Q, R])
    I = np.array([[Ixx, 0, -Ixz], [0, Iyy, 0], [-Ixz, 0, Izz]])
    grav = g * np.array([-math.sin(Theta), math.sin(Phi) * math.cos(Theta), math.cos(Phi) * math.cos(Theta)])
    veldot = np.array(loads[:3]) / m + grav - np.cross(om, vel)
    omdot = np.linalg.solve(I, np.array(loads[3:]) - np.cross(om, I @ om))
    return veldot, omdot


def _dcm(phi, theta, psi):
    """Earth-to-body rotation matrix, built from elementary rotations."""
    c, s = math.cos, math.sin
    r1 = np.array([[1, 0, 0], [0, c(phi), s(phi)], [0, -s(phi), c(phi)]])
    r2 = np.array([[c(theta), 0, -s(theta)], [0, 1, 0], [s(theta), 0, c(theta)]])
    r3 = np.array([[c(psi), s(psi), 0], [-s(psi), c(psi), 0], [0, 0, 1]])
    return r1 @ r2 @ r3


def test_step1_solved_equations_match_numpy(d):
    rng = np.random.default_rng(1)
    ne = d.newton_euler
    names = ("U", "V", "W", "P", "Q", "R", "Phi", "Theta", "Psi")
    for _ in range(5):
        x = rng.normal(size=9) * [50, 10, 10, 0.3, 0.3, 0.3, 0.5, 0.5, 1.0] + [200, 0, 0, 0, 0, 0, 0, 0, 0]
        loads = rng.normal(size=6) * [1e5, 1e5, 1e6, 1e6, 1e6, 1e6]
        params = (2.9e5, 9.81, 2.5e7, 4.5e7, 6.7e7, rng.normal() * 2e6)
        sub = {getattr(S, n): v for n, v in zip(names, x)}
        sub.update(
            {
                S.XA: loads[0],
                S.YA: loads[1],
                S.ZA: loads[2],
                S.LA: loads[3],
                S.MA: loads[4],
                S.NA: loads[5],
                S.XT: 0,
                S.YT: 0,
                S.ZT: 0,
                S.LT: 0,
                S.MT: 0,
                S.NT: 0,
            }
        )
        sub.update(dict(zip((S.m, S.g, S.Ixx, S.Iyy, S.Izz, S.Ixz), params)))
        veldot, omdot = _numpy_newton_euler(x, loads, params)
        got = [float(ne[k].rhs.xreplace(sub)) for k in ("Udot", "Vdot", "Wdot", "Pdot", "Qdot", "Rdot")]
        np.testing.assert_allclose(got, np.concatenate([veldot, omdot]), rtol=1e-12, atol=1e-9)


def test_the_simulator_integrates_the_step1_equations():
    """flightdyn.rigidbody (what the simulator integrates) against the numpy Newton-Euler of this file
    and the rotation matrix built here: rates, alpha-dot loop and position rates."""
    from flightdyn.rigidbody import RigidBody, earth_velocity

    rng = np.random.default_rng(3)
    for _ in range(5):
        x = rng.normal(size=9) * [50, 10, 10, 0.3, 0.3, 0.3, 0.5, 0.5, 1.0] + [200, 0, 0, 0, 0, 0, 0, 0, 0]
        loads = rng.normal(size=6) * [1e5, 1e5, 1e6, 1e6, 1e6, 1e6]
        m, g, ixx, iyy, izz, ixz = 2.9e5, 9.81, 2.5e7, 4.5e7, 6.7e7, rng.normal() * 2e6
        body = RigidBody(m, {"Ixx": ixx, "Iyy": iyy, "Izz": izz, "Ixz": ixz}, g)
        rates, adot = body.rates(x, loads)
        veldot, omdot = _numpy_newton_euler(x, loads, (m, g, ixx, iyy, izz, ixz))
        np.testing.assert_allclose(rates[:6], np.concatenate([veldot, omdot]), rtol=1e-12, atol=1e-9)
        U, V, W = x[:3]
        assert adot == pytest.approx((U * veldot[2] - W * veldot[0]) / (U * U + W * W), rel=1e-12)
        ned = _dcm(*x[6:9]).T @ x[:3]
        np.testing.assert_allclose(rates[9:], [ned[0], ned[1], -ned[2]], rtol=1e-12, atol=1e-9)
        np.testing.assert_allclose(earth_velocity(*x[:3], *x[6:9]), [ned[0], ned[1], -ned[2]], rtol=1e-12)
        # loads that depend on alpha-dot: the loop solved exactly (a fixed point of the rates)
        per_adot = rng.normal(size=6) * [1e4, 0, 1e6, 0, 1e6, 0]
        rates2, adot2 = body.rates(x, loads, per_adot)
        veldot2, omdot2 = _numpy_newton_euler(x, loads + per_adot * adot2, (m, g, ixx, iyy, izz, ixz))
        np.testing.assert_allclose(rates2[:6], np.concatenate([veldot2, omdot2]), rtol=1e-10, atol=1e-9)
        assert adot2 == pytest.approx((U * veldot2[2] - W * veldot2[0]) / (U * U + W * W), rel=1e-10)


def test_step1_kinematics_match_the_rotation_matrix(d):
    """The Euler-rate equations make C(angles) move as dC/dt = -[omega x] C."""
    ne = d.newton_euler
    rng = np.random.default_rng(2)
    for _ in range(5):
        ang = rng.normal(size=3) * [0.6, 0.5, 1.0]
        om = rng.normal(size=3) * 0.3
        sub = {S.Phi: ang[0], S.Theta: ang[1], S.Psi: ang[2], S.P: om[0], S.Q: om[1], S.R: om[2]}
        rates = np.array([float(ne[k].rhs.xreplace(sub)) for k in ("Phidot", "Thetadot", "Psidot")])
        h = 1e-6
        Cdot = (_dcm(*(ang + h * rates)) - _dcm(*(ang - h * rates))) / (2 * h)
        skew = np.array([[0, -om[2], om[1]], [om[2], 0, -om[0]], [-om[1], om[0], 0]])
        np.testing.assert_allclose(Cdot, -skew @ _dcm(*ang), atol=1e-8)


# ---------------------------------------------------------- steps 2-5 ----
def test_step2_uses_the_printed_substitution_table():
    table = ac.printed_substitutions()
    derived = dv.perturbation_substitutions()
    assert len(table) == 21
    assert all(derived[k] == v for k, v in table.items())


def test_small_angle_step_does_not_change_the_first_order_result(d):
    for k, e in d.linear.equations.items():
        assert dv.is_zero(dv.residual(e) - dv.residual(d.direct_linear[k])), k


def test_linear_equations_are_linear_in_the_perturbations(d):
    for step in (d.linear, d.wings_level, d.stability_axes):
        for k, e in step.equations.items():
            scaled = dv.residual(e).xreplace({x: S.eps * x for x in dv.PERTURBATIONS})
            assert sp.simplify(sp.diff(scaled, S.eps, 2)) == 0, (step.name, k)
            assert scaled.subs(S.eps, 0) == 0 or dv.is_zero(scaled.subs(S.eps, 0)), (step.name, k)


def test_removed_steady_state_terms_are_the_steady_equations(d):
    """Transcribed by hand: what the steady state satisfies (step 4)."""
    st = d.linear.steady
    m, g = S.m, S.g
    expected_X = m * (S.Qs * S.Ws - S.Rs * S.Vs) - (S.XAs + S.XTs - m * g * sp.sin(S.thetas))
    assert dv.is_zero(dv.residual(st["X"]) - expected_X)
    expected_M = (S.Ixx - S.Izz) * S.Ps * S.Rs + S.Ixz * (S.Ps**2 - S.Rs**2) - (S.MAs + S.MTs)
    assert dv.is_zero(dv.residual(st["M"]) - expected_M)
    expected_p = S.Ps - (S.phidots - S.psidots * sp.sin(S.thetas))
    assert dv.is_zero(dv.residual(st["p"]) - expected_p)
    # wings level, stability axes: the steady state is a force balance
    sa = d.stability_axes.steady
    assert dv.is_zero(dv.residual(sa["X"]) + S.XAs + S.XTs - m * g * sp.sin(S.thetas))
    assert dv.is_zero(dv.residual(sa["Z"]) + S.ZAs + S.ZTs + m * g * sp.cos(S.thetas))


def test_wings_level_assumption_is_the_printed_one():
    assert ac.printed_wings_level() == dv.WINGS_LEVEL


def test_every_derived_equation_is_dimensionally_consistent(d):
    for step in d.steps:
        for k, e in step.equations.items():
            assert dv.dimensionally_consistent(e), (step.name, k)
    for k, e in d.final.items():
        assert dv.dimensionally_consistent(e), k


def test_the_dimension_check_refuses_what_is_inconsistent():
    """The checker can fail: a force plus a moment, and the sine of a speed, are refused
    (sympy.physics.units 1.14 lets both through, so the package keeps its own checker)."""
    assert not dv.dimensionally_consistent(sp.Eq(S.XA, S.m * S.g + S.LA))
    assert not dv.dimensionally_consistent(sp.Eq(S.XA, S.m * S.g * sp.sin(S.U)))
    assert not dv.dimensionally_consistent(sp.Eq(S.Iyy * S.qdot, S.MA / (S.U + S.q)))
    assert dv.dimensionally_consistent(sp.Eq(S.XA, S.m * S.g * sp.sin(S.theta)))


def test_units_of_a_few_terms():
    kg, m, s = sp.symbols("kg m s", positive=True)
    assert dv.unit_of(S.Iyy * S.qdot) == kg * m**2 / s**2
    assert dv.unit_of(D["Malpha"] * S.alpha) == 1 / s**2
    assert dv.unit_of(D["Zalphadot"] * S.alphadot) == m / s**2


# ------------------------------------------------------------ step 6 -----
def test_final_equations_transcribed_by_hand(d):
    """Roskam's form of the final sets, typed independently here."""
    f, g, Us, th = d.final, S.g, S.Us, S.thetas
    want = {
        "X": S.udot
        - (
            (D["Xu"] + D["XTu"]) * S.u
            + D["Xalpha"] * S.alpha
            - g * sp.cos(th) * S.theta
            + D["Xde"] * S.de
            + D["Xih"] * S.ih
        ),
        "Z": (Us - D["Zalphadot"]) * S.alphadot
        - (
            D["Zu"] * S.u
            + D["Zalpha"] * S.alpha
            + (D["Zq"] + Us) * S.q
            - g * sp.sin(th) * S.theta
            + D["Zde"] * S.de
            + D["Zih"] * S.ih
        ),
        "M": S.qdot
        - D["Malphadot"] * S.alphadot
        - (
            (D["Mu"] + D["MTu"]) * S.u
            + (D["Malpha"] + D["MTalpha"]) * S.alpha
            + D["Mq"] * S.q
            + D["Mde"] * S.de
            + D["Mih"] * S.ih
        ),
        "Y": Us * S.betadot
        - (
            D["Ybeta"] * S.beta
            + D["Yp"] * S.p
            + (D["Yr"] - Us) * S.r
            + g * sp.cos(th) * S.phi
            + D["Yda"] * S.da
            + D["Ydr"] * S.dr
        ),
        "L": S.pdot
        - S.A1 * S.rdot
        - (D["Lbeta"] * S.beta + D["Lp"] * S.p + D["Lr"] * S.r + D["Lda"] * S.da + D["Ldr"] * S.dr),
        "N": S.rdot
        - S.B1 * S.pdot
        - ((D["Nbeta"] + D["NTbeta"]) * S.beta + D["Np"] * S.p + D["Nr"] * S.r + D["Nda"] * S.da + D["Ndr"] * S.dr),
        "theta": S.thetadot - S.q,
        "phi": S.phidot - S.p - S.r * sp.tan(th),
        "psi": S.psidot - S.r / sp.cos(th),
    }
    for k, expr in want.items():
        assert dv.is_zero(dv.residual(f[k]) - expr), k


@pytest.mark.parametrize("variant", ["cruise", "climb", "stability-axes", "as-printed"])
def test_symbolic_matrices_equal_flightdyn_linear(variant, b747, b747_printed, d):
    acft = {
        "cruise": b747,
        "climb": b747.replace(gamma=math.radians(4.0)),
        "stability-axes": b747.replace(axes="stability"),
        "as-printed": b747_printed,
    }[variant]
    lon, lat = dv.evaluate(d.longitudinal, acft), dv.evaluate(d.lateral, acft)
    A, B = fd.linear.longitudinal_matrices(acft)
    assert rel_error(lon.A, A) < 1e-12 and rel_error(lon.B, B) < 1e-12
    A, B = fd.linear.lateral_matrices(acft, heading=True)
    assert rel_error(lat.A, A) < 1e-12 and rel_error(lat.B, B) < 1e-12
    E, Ap, Bp = fd.linear.lateral_descriptor(acft, heading=True)
    assert rel_error(lat.A_prime[:3], Ap[:3]) < 1e-12  # dynamic rows; kinematic rows differ in form


@pytest.mark.parametrize("gamma_deg", [0.0, 4.0])
def test_finite_difference_jacobian_of_the_nonlinear_equations(gamma_deg, b747, d):
    """The step-1 equations (compiled from SymPy, integrated by the simulator) with Appendix B's
    derivatives as the aerodynamic model, linearised by central differences, are the derived A and B."""
    from flightdyn.nonlinear import NonlinearModel, jacobian

    acft = b747.replace(gamma=math.radians(gamma_deg))
    model = NonlinearModel(acft, aerodynamics="derivatives")
    assert model.trim.residual < 1e-6  # the data's steady state is one
    coupling = jacobian(model)["coupling"]
    assert np.max(np.abs(coupling[:4, 4:])) < 1e-8 and np.max(np.abs(coupling[4:, :4])) < 1e-8
    systems = model.linearize(heading=True)
    for name, form in (("longitudinal", d.longitudinal), ("lateral", d.lateral)):
        sys = systems[name]
        assert rel_error(sys.A, dv.evaluate(form.A, acft)) < 1e-6, name
        assert rel_error(sys.B, dv.evaluate(form.B, acft)) < 1e-6, name


# ------------------------------------------------ printed vs derived -----
def test_every_printed_equation_is_compared(comps):
    """Every equation of each step that Appendix C prints has its printed form compared with the
    derived one: the nine rates of the nonlinear set, the nine Newton-Euler equations (three forces,
    three moments, three kinematic rates) of the linearised and the wings-level sets and of the final
    longitudinal and lateral sets together, the wind-axes substitutions and the small-angle rules."""
    d = dv.derive()
    newton_euler = {"X", "Y", "Z", "L", "M", "N", "p", "q", "r"}
    names = {}
    for key in comps:
        section, name = key.split(".")
        names.setdefault(section, set()).add(name)
    rates = {k for k in d.perturbed.equations if k.endswith("dot")}
    assert names["nonlinear"] == {k.lower() for k in rates}
    assert names["linear"] == names["wings_level"] == newton_euler
    assert names["longitudinal"] | names["lateral"] == newton_euler
    assert not names["longitudinal"] & names["lateral"]
    assert names["substitution"] <= set(d.wind_axes) and len(names["substitution"]) == 3
    assert names["small_angle"] == {"sin", "cos", "tg", "sin_approx", "cos_approx", "tg_approx"}
    steps = {"nonlinear", "small_angle", "linear", "wings_level", "substitution", "longitudinal", "lateral"}
    assert set(names) == steps
    for c in comps.values():  # each compared with a derived equation of its own, not with itself
        assert isinstance(c.derived, sp.Eq) and c.derived is not c.printed


def test_the_disagreements_are_exactly_the_errata(comps):
    disagree = {k for k, c in comps.items() if not c.agree or not c.printed_consistent}
    listed = {k for e in ac.ERRATA for k in e.keys}
    assert disagree == listed
    assert [e.id for e in ac.ERRATA] == [f"E{i}" for i in range(1, len(ac.ERRATA) + 1)]


def test_suspected_but_correct(comps):
    """Equations one might expect to be wrong that the check finds right."""
    for key in (
        "nonlinear.pdot",
        "nonlinear.rdot",
        "small_angle.tg",
        "linear.q",
        "linear.r",
        "wings_level.p",
        "lateral.Y",
    ):
        assert comps[key].agree, key
    # Z_alphadot is printed, on the right: (U_s - Z_alphadot) multiplies alphadot
    printed = ac.printed_model("longitudinal")
    assert sp.simplify(printed.E[1, 1] - (S.Us - D["Zalphadot"])) == 0


def test_tg_identity_is_the_small_angle_form_not_the_linear_one():
    tg = ac.printed_equations()["small_angle.tg"].equation.rhs
    first = dv.linearise_expr(tg, 0) + dv.linearise_expr(tg, 1)
    assert dv.is_zero(first - (sp.tan(S.varphis) + S.varphi / sp.cos(S.varphis) ** 2))
    assert dv.linearise_expr(tg, 2) != 0  # not linear in the perturbation


def test_E1_kinematics_lack_steady_euler_rates(comps):
    for key, rate in (("phidot", S.phidots), ("thetadot", S.thetadots), ("psidot", S.psidots)):
        assert sp.expand(comps[f"nonlinear.{key}"].difference + rate) == 0


def test_E2_linear_x_force_lacks_Qs_w(comps):
    assert sp.expand(comps["linear.X"].difference + S.m * S.Qs * S.w) == 0


def test_E3_linear_pitch_sign_of_Rs_r(comps):
    assert sp.expand(comps["linear.M"].difference - 4 * S.Ixz * S.Rs * S.r) == 0
    # the derived term is I_xz (2 P_s p - 2 R_s r)
    lhs = sp.expand(dv.derive().linear["M"].lhs)
    assert lhs.coeff(S.r).coeff(S.Rs) == -2 * S.Ixz and lhs.coeff(S.p).coeff(S.Ps) == 2 * S.Ixz


def test_E4_roll_kinematics_steady_heading_rate(comps):
    diff = comps["linear.p"].difference
    assert dv.is_zero(diff - (S.psidot - S.psidots) * S.theta * sp.cos(S.thetas))
    printed = ac.printed_equations()["linear.p"].equation.rhs
    assert dv.linearise_expr(printed, 2) != 0  # the printed term is second order


def test_E5_z_force_total_speed(comps):
    diff = comps["longitudinal.Z"].difference
    assert sp.expand(diff.coeff(S.alphadot) - (S.VTAS - S.Us)) == 0
    # V_TAS alphadot differs from (V_TAS)_s alphadot only at second order
    total = (S.VTASs + S.dVTAS) * S.alphadot
    assert dv.linearise_expr(total, 1) == S.VTASs * S.alphadot


def test_E6_pitch_equation_units(comps):
    c = comps["longitudinal.M"]
    assert not c.printed_consistent and c.derived_consistent
    units = {str(u) for _, u in dv.term_units(c.printed)}
    assert units == {"kg*m**2/s**2", "s**(-2)"}


def test_E7_stabiliser_terms_missing(comps):
    for key, sym in (("X", D["Xih"]), ("Z", D["Zih"]), ("M", D["Mih"])):
        assert S.ih not in ac.printed_equations()[f"longitudinal.{key}"].equation.free_symbols
        assert sp.expand(comps[f"longitudinal.{key}"].difference).coeff(S.ih) == sym
    assert all(e != 0 for e in dv.derive().longitudinal.B[:3, 1])


def test_E8_side_velocity_total_speed(comps):
    assert sp.expand(comps["substitution.v"].difference - (S.VTASs - S.VTAS) * S.beta) == 0
    assert dv.derive().wind_axes["v"].rhs == S.VTASs * S.beta


def test_E9_roll_equation_units(comps):
    c = comps["lateral.L"]
    assert not c.printed_consistent and c.derived_consistent
    assert {str(u) for _, u in dv.term_units(c.printed)} == {"kg*m**2/s**2", "s**(-2)"}


def test_E10_yaw_equation_units(comps):
    c = comps["lateral.N"]
    assert not c.printed_consistent and c.derived_consistent
    assert {str(u) for _, u in dv.term_units(c.printed)} == {"kg*m**2/s**2", "s**(-2)"}


def test_E11_thrust_yaw_term_missing(comps):
    assert D["NTbeta"] not in ac.printed_equations()["lateral.N"].equation.free_symbols
    assert sp.expand(comps["lateral.N"].difference).coeff(S.beta) == D["NTbeta"]


def test_E12_wings_level_set_decouples_without_Ws_zero(d):
    wl = d.wings_level
    params = {S.m, S.g, S.Ixx, S.Iyy, S.Izz, S.Ixz, S.Us, S.Ws, S.thetas}
    for k in ("X", "Z", "M", "q"):
        assert wl[k].free_symbols - params <= dv.LONGITUDINAL_VARIABLES, k
    for k in ("Y", "L", "N", "p", "r"):
        assert wl[k].free_symbols - params <= dv.LATERAL_VARIABLES, k
    assert S.Ws in wl["X"].free_symbols and S.Ws in wl["Y"].free_symbols


# --------------------------------------------- printed models, numbers ---
def test_printed_model_differs_only_where_the_errata_say(b747, d):
    # With the unit errors of E6 undone (M divided back), the printed
    # longitudinal A equals the derived one: the other errata do not touch A.
    pe = ac.printed_equations()
    fixed_M = sp.Eq(pe["longitudinal.M"].equation.lhs / S.Iyy, pe["longitudinal.M"].equation.rhs, evaluate=False)
    form = ac.model_with(
        "longitudinal",
        {
            "X": pe["longitudinal.X"].equation,
            "Z": pe["longitudinal.Z"].equation,
            "M": fixed_M,
            "theta": pe["longitudinal.q"].equation,
        },
    )
    assert rel_error(dv.evaluate(form.A, b747), dv.evaluate(d.longitudinal.A, b747)) < 1e-14
    assert np.all(dv.evaluate(form.B, b747)[:, 1] == 0)  # E7


def test_printed_pitch_equation_taken_literally_ruins_the_short_period(b747, d):
    printed = ac.model_with("longitudinal", {"M": ac.printed_equations()["longitudinal.M"].equation})
    ev = np.linalg.eigvals(dv.evaluate(printed.A, b747))
    good = np.linalg.eigvals(dv.evaluate(d.longitudinal.A, b747))
    # the derived short period is oscillatory at about 1.2 rad/s
    assert max(abs(good)) > 1.0 and np.max(np.abs(good.imag)) > 1.0
    # with the moments divided twice by I_yy the pitch stiffness is gone
    assert max(abs(ev.imag)) < 0.2


# ------------------------------------------------------- data errata -----
LATERAL_KEYS = ("Clbeta", "Clp", "Clr", "Cybeta", "Cyp", "Cyr", "Cnbeta", "CnTbeta", "Cnp", "Cnr")
TABLE6_FIRST_TEN = ("CD0", "CDu", "CDalpha", "CTxu", "CL0", "CLu", "CLalpha", "CLalphadot", "CLq", "Cm0")


def test_D1_table7_is_a_copy_of_table6(b747, b747_printed):
    from flightdyn.check import check

    assert [b747_printed[k] for k in LATERAL_KEYS] == [b747_printed[k] for k in TABLE6_FIRST_TEN]
    assert any(f.code == "repeated-run" and f.severity == "error" for f in check(b747_printed))
    # Roskam's published values (pp. 543-545), as in the corrected data set
    roskam = (-0.160, -0.340, 0.130, -0.90, 0.0, 0.0, 0.160, 0.0, -0.026, -0.280)
    assert tuple(b747[k] for k in LATERAL_KEYS) == roskam
    table7 = b747.replace(**{k: b747_printed[k] for k in LATERAL_KEYS})
    assert fd.lateral_modes(table7)["dutch-roll"].wn > 5 * fd.lateral_modes(b747)["dutch-roll"].wn
    assert not fd.lateral_modes(table7)["spiral"].stable


def test_D2_header_CTx0_is_CTxu(b747, b747_printed):
    assert b747_printed.CTxu == b747.CTxu == -0.055
    # read as C_Tx0 (no speed derivative of thrust), the phugoid turns unstable
    assert fd.longitudinal_modes(b747)["phugoid"].stable
    assert not fd.longitudinal_modes(b747.replace(CTxu=0.0))["phugoid"].stable


def test_D3_dynamic_pressure_is_one_percent_high(b747):
    lbf_per_ft2 = 4.4482216152605 / 0.3048**2  # Pa, exact definitions
    assert b747.qbar == pytest.approx(287.2 * lbf_per_ft2, rel=1e-12)
    # ISA troposphere written out independently: T = 288.15 - 0.0065 h
    h, V = 6096.0, 673 * 0.3048
    T = 288.15 - 0.0065 * h
    p = 101325.0 * (T / 288.15) ** (9.80665 / (0.0065 * 287.05287))
    q_isa = 0.5 * p / (287.05287 * T) * V**2
    assert 13700 < q_isa < 13760
    assert 13888 / b747.qbar - 1 > 0.009 and 13888 / q_isa - 1 > 0.01


def test_D4_inertias_are_body_axes(b747):
    # rotate the body-axis tensor to stability axes (x axis alpha1 below the body x axis):
    # C maps body components to stability ones; the body x axis is (cos a, 0, -sin a)
    a = b747.alpha
    I_b = np.array([[b747.Ixx, 0, -b747.Ixz], [0, b747.Iyy, 0], [-b747.Ixz, 0, b747.Izz]])
    C = np.array([[math.cos(a), 0, math.sin(a)], [0, 1, 0], [-math.sin(a), 0, math.cos(a)]])
    assert np.allclose(C @ [1, 0, 0], [math.cos(a), 0, -math.sin(a)])
    I_s = C @ I_b @ C.T
    assert b747.axes == "body"
    assert fd.stability_inertia(b747)["Ixz"] == pytest.approx(-I_s[0, 2], rel=1e-9)
    assert -I_s[0, 2] == pytest.approx(-0.551e6, rel=2e-3)
    assert b747.Ixz == pytest.approx(1.315e6, rel=1e-3)
    # used unrotated, the Dutch roll is less damped
    zeta = fd.lateral_modes(b747)["dutch-roll"].zeta
    assert fd.lateral_modes(b747.replace(axes="stability"))["dutch-roll"].zeta < 0.9 * zeta


def test_D5_theta_s_is_the_flight_path_angle(b747, d):
    assert b747.theta1 == b747.gamma == 0.0
    assert dv.numeric_values(b747)[S.thetas] == b747.gamma
    zeta = fd.longitudinal_modes(b747)["phugoid"].zeta
    assert fd.longitudinal_modes(b747.replace(gamma=b747.alpha))["phugoid"].zeta < 0.7 * zeta


def test_D6_aileron_sign_convention(b747, d):
    assert b747.Clda > 0 and b747.Cnda > 0  # delta_a > 0 gives a right-wing-down moment
    flipped = b747.replace(Clda=-b747.Clda, Cnda=-b747.Cnda)
    A0, A1 = dv.evaluate(d.lateral.A, b747), dv.evaluate(d.lateral.A, flipped)
    np.testing.assert_array_equal(A0, A1)
    B0, B1 = dv.evaluate(d.lateral.B, b747), dv.evaluate(d.lateral.B, flipped)
    np.testing.assert_allclose(B1[:, 0], -B0[:, 0], rtol=1e-15)
    assert B0[1, 0] > 0


def test_D7_table8_has_no_hinge_moment_derivative(b747_printed):
    # every control derivative of Table 8 is a force or moment on the airplane (C_D, C_L, C_m, C_l, C_y, C_n)
    control = list(fd.aircraft.SCHEMA["control"])
    assert len(control) == 12 and all(k[1] in "DLmlyn" and not k.startswith("Ch") for k in control)
    assert all(k in b747_printed.written for k in control)  # all twelve printed, and nothing else


def test_D8_appendix_b_needs_values_no_table_gives(b747, b747_printed):
    missing = {"Cm1", "CmT1", "CmTu", "CmTalpha"}
    assert missing <= b747_printed.defaults  # not in the printed tables: zero by default
    assert all(b747[k] == 0.0 for k in missing)  # Roskam's values are zero too
    # M_u = qbar S cbar (Cmu + 2 Cm1)/(Iyy U1) needs Cm1: with Cm1 = 0.01 it changes by 2*0.01/Cmu
    base, other = fd.dimensional_derivatives(b747)["Mu"], fd.dimensional_derivatives(b747.replace(Cm1=0.01))["Mu"]
    assert other / base - 1 == pytest.approx(2 * 0.01 / b747.Cmu, rel=1e-12)


def test_D9_one_speed_three_names(b747_printed):
    # (V_0)_e of Appendix B, (V_TAS)_s of Table 5 and U_s of Appendix C are one number: X_u uses it
    ac = b747_printed
    xu = -ac.qbar * ac.S * (ac.CDu + 2 * ac.CD1) / (ac.m * 205.13)
    assert ac.V == 205.13 and fd.dimensional_derivatives(ac)["Xu"] == pytest.approx(xu, rel=1e-12)


def test_D10_cg_is_a_fraction_of_the_mean_chord(b747, b747_printed):
    assert b747_printed.cg == b747.cg == 0.25
    # read as a fraction of cbar, the neutral point -Cmalpha/CLalpha aft of it lies on the chord
    assert 0.0 < b747.cg - b747.Cmalpha / b747.CLalpha < 1.0


def test_D11_product_of_inertia_convention():
    """I_xz = sum m x z: the convention of the tensor [[Ixx, -Ixz], [-Ixz, Izz]] and of the rotation
    to stability axes, checked on point masses rotated by hand."""
    rng = np.random.default_rng(11)
    m = rng.uniform(1, 5, 20)
    x, z = rng.normal(0, 10, 20), rng.normal(0, 3, 20)
    ixx, izz, ixz = (m * z * z).sum(), (m * x * x).sum(), (m * x * z).sum()  # y = 0 for all masses
    a = 0.3
    # stability axes, x_s alpha1 below the body x axis: along (cos a, 0, sin a) in body axes (z down),
    # z_s along (-sin a, 0, cos a)
    xs, zs = x * math.cos(a) + z * math.sin(a), -x * math.sin(a) + z * math.cos(a)
    want = ((m * zs * zs).sum(), (m * xs * xs).sum(), (m * xs * zs).sum())
    np.testing.assert_allclose(fd.derivatives.inertia_rotation(ixx, izz, ixz, a), want, rtol=1e-12)


def test_every_erratum_has_a_regression_test():
    from _ext.errata import ERRATA

    names = [n for n in globals() if n.startswith("test_")]
    for e in ERRATA:
        assert any(n.startswith(f"test_{e.id}_") for n in names), e.id


def test_a_nonlinear_system_is_refused_by_the_state_space_builder():
    u, q, de = S.u, S.q, S.de
    nonlinear = {"u": sp.Eq(S.udot, -u + q**2), "q": sp.Eq(S.qdot, -q + de)}
    with pytest.raises(ValueError, match="toy: the equations are not linear"):
        dv.descriptor_form("toy", nonlinear, [u, q], [de], ["u", "q"], ["de"])
    linear = dv.descriptor_form("toy", dict(nonlinear, u=sp.Eq(S.udot, -u + q)), [u, q], [de], ["u", "q"], ["de"])
    assert linear.A == sp.Matrix([[-1, 1], [0, -1]]) and linear.B == sp.Matrix([[0], [1]])
