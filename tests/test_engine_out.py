"""One engine out: the asymmetric-thrust trim, the minimum control speed, and their command line.

The equations are checked by putting the solution back into the three balances written here
from the data; the minimum control speed against the hand formula N_T = qbar S b Cndr dr_max at
the bank that zeroes the sideslip; the rule's 5 deg of bank against a plain scan of banks.
"""

import json
import math

import numpy as np
import pytest

import flightdyn as fd
from flightdyn import equilibrium as eq
from flightdyn.cli import main

APPROACH = "b747-200-approach"
IN = 0.0254


@pytest.fixture(scope="module")
def ac():
    return fd.load(APPROACH)


def _yaw_moment_by_hand(ac, T, V):
    # engine 1 (left outboard, 839 in out) failed: the right outboard's thrust is unbalanced, and the dead
    # engine's windmilling drag (scaled with the dynamic pressure) pulls the left wing back: both yaw left
    drag = ac.propulsion["windmill_drag"] * (V / ac.V) ** 2
    return -839 * IN * (T + drag)


def _residuals(ac, t):
    qbar = ac.qbar * (t.speed / ac.V) ** 2
    W = ac.m * ac.g
    Y = qbar * ac.S * (ac.Cybeta * t.beta + ac.Cyda * t.da + ac.Cydr * t.dr) + W * math.sin(t.phi)
    L = qbar * ac.S * ac.b * (ac.Clbeta * t.beta + ac.Clda * t.da + ac.Cldr * t.dr)
    N = qbar * ac.S * ac.b * ((ac.Cnbeta + ac.CnTbeta) * t.beta + ac.Cnda * t.da + ac.Cndr * t.dr)
    N += _yaw_moment_by_hand(ac, ac.propulsion["thrust_max"], t.speed)
    return Y / W, L / (qbar * ac.S * ac.b), N / (qbar * ac.S * ac.b)


@pytest.mark.parametrize("bank_deg", [0.0, 2.5, 5.0])
@pytest.mark.parametrize("speed", [67.3608, 80.0])
def test_the_trim_balances_side_force_rolling_and_yawing_moments(ac, bank_deg, speed):
    t = eq.engine_out(ac, 1, bank=math.radians(bank_deg), speed=speed)
    assert t.yawing_moment == pytest.approx(_yaw_moment_by_hand(ac, ac.propulsion["thrust_max"], speed))
    assert np.allclose(_residuals(ac, t), 0.0, atol=1e-12)
    assert t.thrust_live == pytest.approx(3 * ac.propulsion["thrust_max"])
    assert t.dr < 0  # trailing edge right: Cndr < 0, so a nose-right moment against the nose-left thrust


def test_the_failed_engine_and_its_mirror_need_opposite_controls(ac):
    left, right = eq.engine_out(ac, 1, bank=0.0), eq.engine_out(ac, 4, bank=0.0)
    assert (right.beta, right.da, right.dr) == pytest.approx((-left.beta, -left.da, -left.dr))
    assert eq.critical_engine(ac) == 1
    inboard = eq.engine_out(ac, 2, bank=0.0)
    assert abs(inboard.dr) < abs(left.dr)  # an inboard engine's arm is shorter


def test_the_hand_estimate_is_the_minimum_control_speed_at_zero_sideslip(ac):
    """With beta = 0 and, as in these data, Cldr = 0, the rudder alone holds the yaw:
    qbar S b |Cndr| dr_max = |N_T|, and the bank balances the rudder's side force."""
    assert ac.Cldr == 0.0
    rho = 2 * ac.qbar / ac.V**2
    T, D1 = ac.propulsion["thrust_max"], ac.propulsion["windmill_drag"]
    # N_T = y1 (T + D1 (V/V1)^2) = 0.5 rho V^2 S b |Cndr| dr_max: solve for V
    k = 0.5 * rho * ac.S * ac.b * abs(ac.Cndr) * ac.dr_max - 839 * IN * D1 / ac.V**2
    V = math.sqrt(839 * IN * T / k)
    qbar = 0.5 * rho * V**2
    phi = math.asin(ac.Cydr * ac.dr_max * qbar * ac.S / (ac.m * ac.g))  # dr = -dr_max pushes left: bank right
    t = eq.engine_out(ac, 1, bank=phi, speed=V)
    assert t.beta == pytest.approx(0.0, abs=1e-12) and t.da == pytest.approx(0.0, abs=1e-12)
    assert abs(t.dr) == pytest.approx(ac.dr_max, rel=1e-12)
    m = eq.vmca(ac, bank=phi)
    assert m.vmca == pytest.approx(V, rel=1e-9) and m.limiting == "rudder"
    assert eq.zero_sideslip_bank(ac, speed=V) == pytest.approx(phi, rel=1e-9)


def test_at_the_minimum_control_speed_the_limiting_control_is_at_its_limit(ac):
    for bank in (None, 0.0):
        m = eq.vmca(ac, bank=bank)
        t = eq.engine_out(ac, 1, bank=m.bank, speed=m.vmca)
        limit = {"rudder": ac.dr_max, "aileron": ac.da_max}[m.limiting]
        used = {"rudder": abs(t.dr), "aileron": abs(t.da)}[m.limiting]
        assert used == pytest.approx(limit, rel=1e-9)
        assert t.feasible or used - limit < 1e-9
        below = eq.engine_out(ac, 1, bank=m.bank, speed=0.99 * m.vmca)
        assert not below.feasible and m.limiting in below.reason
        assert eq.engine_out(ac, 1, bank=m.bank, speed=1.01 * m.vmca).feasible


def test_the_five_degrees_of_bank_against_a_scan(ac):
    free = eq.vmca(ac)
    level = eq.vmca(ac, bank=0.0)
    assert 0 < free.bank <= eq.VMCA_BANK_MAX + 1e-12  # towards the live engines (right wing down)
    assert free.vmca < level.vmca
    scan = [eq.vmca(ac, bank=b).vmca for b in np.radians(np.linspace(0.0, 5.0, 101))]
    assert free.vmca <= min(scan) + 1e-6
    # inside 5 deg, the best bank is where rudder and aileron run out together
    assert set(free.at_limit) == {"rudder", "aileron"}


def test_the_minimum_control_speed_scales_with_the_square_root_of_the_thrust(ac):
    # at a fixed bank with zero windmilling drag the whole balance scales with qbar / T
    data = dict(ac.propulsion, windmill_drag=0.0)
    import dataclasses
    import types

    a = dataclasses.replace(ac, propulsion=types.MappingProxyType(data))
    b = dataclasses.replace(ac, propulsion=types.MappingProxyType(dict(data, thrust_max=2 * data["thrust_max"])))
    v1, v2 = eq.vmca(a, bank=0.0).vmca, eq.vmca(b, bank=0.0).vmca
    assert v2 / v1 == pytest.approx(math.sqrt(2), rel=1e-3)  # exactly so without the bank's weight term


def test_without_propulsion_data_a_clear_error():
    ces = fd.load("cessna-182-cruise")
    with pytest.raises(eq.PropulsionError, match=r"\[propulsion\]"):
        eq.vmca(ces)
    with pytest.raises(ValueError, match="engine must be"):
        eq.engine_out(fd.load(APPROACH), 5)


@pytest.mark.parametrize("fn", [eq.engine_out, eq.zero_sideslip_bank])
@pytest.mark.parametrize(
    "speed, thrust, words",
    [
        (0.0, None, "speed must be"),
        (-5.0, None, "speed must be"),
        (math.nan, None, "speed must be"),
        (None, -1.0, "thrust must be"),
        (None, math.inf, "thrust must be"),
    ],
)
def test_a_bad_speed_or_thrust_is_named_by_both_balances(fn, speed, thrust, words):
    # zero_sideslip_bank divided by a zero dynamic pressure before it checked its speed
    with pytest.raises(ValueError, match=words):
        fn(fd.load(APPROACH), speed=speed, thrust=thrust)


def _toml(edit):
    text = fd.aircraft.bundled_path(APPROACH).read_text()
    return edit(text)


@pytest.mark.parametrize(
    "edit, field",
    [
        (lambda s: "\n".join(x for x in s.splitlines() if not x.startswith("thrust_max")), "propulsion.thrust_max"),
        (lambda s: s.replace('"-839 in", "-477 in"', '"-477 in", "-839 in"'), "propulsion.engine_y"),
        (lambda s: s.replace('"-35 in", "296 in", "296 in", "-35 in"', '"-35 in", "296 in"'), "propulsion.engine_x"),
        (lambda s: s.replace('value = "40630 lbf"', 'value = "-5 lbf"'), "propulsion.thrust_max"),
        (lambda s: s.replace("windmill_drag =", "windmil_drag ="), "propulsion.windmil_drag"),
    ],
)
def test_bad_propulsion_data_are_refused_naming_the_field(edit, field):
    with pytest.raises(fd.DataError, match=field.replace(".", r"\.")):
        fd.loads(_toml(edit))


# --------------------------------------------------------------------------
# The nonlinear model's thrust asymmetry
# --------------------------------------------------------------------------
def test_an_added_yawing_moment_gives_the_yaw_acceleration_of_the_inertias(ac):
    from flightdyn import nonlinear as nl
    from flightdyn.derivatives import stability_inertia

    model = nl.NonlinearModel(ac)
    x0 = model.trim.state
    N = -2.0e6
    f0 = np.asarray(model.rhs(0.0, x0))
    f1 = np.asarray(model.rhs(0.0, x0, controls=lambda t: {"N": N}))
    inertia = stability_inertia(ac.replace(alpha=model.trim.alpha))
    Ixx, Izz, Ixz = inertia["Ixx"], inertia["Izz"], inertia["Ixz"]
    det = Ixx * Izz - Ixz**2
    assert f1[5] - f0[5] == pytest.approx(N * Ixx / det, rel=1e-9)  # r'
    assert f1[3] - f0[3] == pytest.approx(N * Ixz / det, rel=1e-9)  # p', through the product of inertia


def test_the_engine_failure_recording_without_and_with_the_rudder(ac):
    from _ext import recordings as rec  # the book's comparison

    run = rec.engine_failure(ac, 30.0)
    fixed, flown = run["histories"]["controls fixed"], run["histories"]["pilot's rudder"]
    assert abs(math.degrees(fixed[6, -1])) > 20 and abs(math.degrees(fixed[8, -1])) > 60  # rolls and turns away
    assert run["trim"].beta == pytest.approx(0.0, abs=1e-12)  # the pilot flies to the trim without sideslip
    # open-loop controls: the bank returns towards the trim's at the pace of the spiral mode (tau 23 s)
    assert math.degrees(flown[6, -1]) == pytest.approx(math.degrees(run["trim"].phi), abs=2.0)
    assert abs(math.degrees(flown[8, -1])) < abs(math.degrees(fixed[8, -1])) / 3


# --------------------------------------------------------------------------
# The command line
# --------------------------------------------------------------------------
def _run(capsys, *args):
    status = main(list(args))
    out = capsys.readouterr()
    return status, out.out, out.err


def test_cli_vmc_json_and_the_trim_there(capsys):
    status, out, _ = _run(capsys, "vmc", APPROACH, "--json")
    doc = json.loads(out)
    assert status == 0
    assert {"vmca", "limiting", "bank", "thrust", "arm"} <= set(doc)
    assert doc["limiting"] in ("rudder", "aileron", "bank")
    assert doc["arm"] == pytest.approx(839 * IN) and doc["thrust"] == pytest.approx(40630 * 4.4482216152605, rel=1e-9)
    bank, speed = repr(math.degrees(doc["bank"])), repr(doc["vmca"] * (1 + 1e-12))
    status, out, err = _run(capsys, "trim", APPROACH, "--engine-out", "1", "--bank", bank, "--speed", speed, "--json")
    t = json.loads(out)
    assert status == 0 and t["feasible"] and {"beta", "phi", "da", "dr", "thrust_live", "feasible", "reason"} <= set(t)
    data = fd.load(APPROACH)
    key, limit = {"rudder": ("dr", data.dr_max), "aileron": ("da", data.da_max)}[doc["limiting"]]
    assert abs(t[key]) == pytest.approx(limit, rel=1e-9)  # the limiting control at its limit


def test_cli_trim_engine_out_below_the_minimum_exits_2_with_the_reason(capsys):
    status, out, err = _run(capsys, "trim", APPROACH, "--engine-out", "1", "--speed", "50")
    assert status == 2 and out == ""
    line = err.strip().splitlines()[-1]
    assert line.startswith("flightdyn: error: ") and "rudder would need" in line
    status, out, err = _run(capsys, "trim", APPROACH, "--engine-out", "1", "--speed", "50", "--json")
    assert status == 2 and json.loads(out)["feasible"] is False and json.loads(out)["reason"]


@pytest.mark.parametrize(
    "args, words",
    [
        (("vmc", "cessna-182-cruise"), "[propulsion]"),
        (("vmc", APPROACH, "--bank", "x"), "--bank"),
        (("trim", APPROACH, "--engine-out", "9"), "engine must be"),
        (("trim", APPROACH, "--engine-out", "one"), "--engine-out"),
        (("trim", APPROACH, "--bank", "3"), "--bank needs --engine-out"),
        (("trim", APPROACH, "--engine-out", "1", "--surface", "de"), "--surface"),
    ],
)
def test_cli_engine_out_bad_requests_get_one_line(capsys, args, words):
    status, _out, err = _run(capsys, *args)
    assert status == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("flightdyn: error: ") and words in lines[0], err


@pytest.mark.parametrize(
    "edit, code",
    [
        (lambda s: s.replace('"477 in", "839 in"]', '"477 in", "900 in"]'), "engines-asymmetric"),
        (lambda s: s.replace('value = "40630 lbf"', 'value = "406 lbf"'), "thrust-weight"),
        (lambda s: s.replace('value = "3.7 kN"', 'value = "300 kN"'), "windmill-drag"),
    ],
)
def test_check_warns_about_unusual_propulsion_data(edit, code):
    from flightdyn.check import check

    assert not [f for f in check(fd.load(APPROACH)) if f.code == code]
    found = [f for f in check(fd.loads(_toml(edit))) if f.code == code]
    assert len(found) == 1 and found[0].severity == "warning" and found[0].fields[0].startswith("propulsion.")
