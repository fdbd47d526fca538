"""Rerun recordings: read back with rerun's reader and compared with an independent solution.

The expected motions are computed here from the state matrices with
``scipy.linalg.expm`` (modes) and ``scipy.signal.lsim`` (control responses),
from initial conditions and inputs rebuilt from the stated rules, not with
python-control as :mod:`flightdyn.viz` does.
"""

from __future__ import annotations

import math
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import rerun as rr  # a pinned requirement: missing it is a failure, not a skip
from scipy.linalg import expm  # noqa: E402
from scipy.signal import lsim  # noqa: E402
from scipy.spatial.transform import Rotation  # noqa: E402

import flightdyn as fd  # noqa: E402
from flightdyn import recordings, viz  # noqa: E402
from flightdyn.airframe import FUSELAGE_LENGTH, airframe  # noqa: E402
from flightdyn.cli import main  # noqa: E402
from flightdyn.linear import lateral_matrices, longitudinal_matrices  # noqa: E402

from conftest import tool  # noqa: E402
from rrd import read_entity  # noqa: E402

LONGITUDINAL = ("short-period", "phugoid", "elevator-step")
REFERENCE = {"short-period": 3, "phugoid": 3, "dutch-roll": 0, "roll": 3, "spiral": 3}  # index of theta/beta/phi
MAX_BYTES = 1_000_000


@pytest.fixture(scope="module")
def ac():
    return fd.load("b747-200-cruise")


@pytest.fixture(scope="module")
def rrd_dir(tmp_path_factory, ac):
    out = tmp_path_factory.mktemp("rrd")
    assert main(["animate", "b747-200-cruise", "--all", "-o", str(out)]) == 0
    return out


def logged_euler(path: Path):
    """Times and (psi, theta, phi) from the logged attitude quaternions."""
    t, quat = read_entity(path, viz.AIRCRAFT_ENTITY, "Transform3D:quaternion")
    assert np.allclose(np.linalg.norm(quat, axis=1), 1.0, atol=1e-6)
    return t, Rotation.from_quat(quat).as_euler("ZYX")


def expected_mode(ac, name, t):
    """expm solution from k Re(v), v normalised to the reference state, peak attitude 10 deg."""
    if name in LONGITUDINAL:
        A, _ = longitudinal_matrices(ac)
        att = [3]
    else:
        A, _ = lateral_matrices(ac, heading=True)
        att = [3, 4]
    n4 = 4
    vals, vecs = np.linalg.eig(A[:n4, :n4])
    lam = pick_eigenvalue(name, vals, vecs)
    v = vecs[:, lam] / vecs[REFERENCE[name], lam]
    x0 = np.zeros(A.shape[0])
    x0[:n4] = v.real
    x = np.array([expm(A * tk) @ x0 for tk in t])
    k = math.radians(10.0) / np.max(np.abs(x[:, att]))
    return k * x, k * x0


def pick_eigenvalue(name, vals, vecs):
    """Index of the mode's eigenvalue, chosen from the eigenvalues' own character."""
    if name == "short-period":
        return int(np.argmax(np.where(vals.imag > 0, np.abs(vals), -1)))
    if name == "phugoid":
        return int(np.argmax(np.where(vals.imag > 0, -np.abs(vals), -np.inf)))
    if name == "dutch-roll":
        return int(np.argmax(np.where(vals.imag > 0, 1.0, -1.0)))
    real = np.where(np.abs(vals.imag) < 1e-12, np.abs(vals.real), np.nan)
    return int(np.nanargmax(real) if name == "roll" else np.nanargmin(real))


def stated_input(name, t):
    """The control inputs as the chapter states them, rad."""
    d = np.radians
    if name == "elevator-step":
        return 0, np.where(t >= 1.0, d(-1.0), 0.0)
    if name == "aileron-pulse":
        return 0, np.where((t >= 1.0) & (t < 3.0), d(10.0), 0.0)
    return 1, np.where((t >= 1.0) & (t < 3.0), d(3.0), 0.0) - np.where((t >= 3.0) & (t < 5.0), d(3.0), 0.0)


def expected_response(ac, name, t):
    A, B = longitudinal_matrices(ac) if name in LONGITUDINAL else lateral_matrices(ac, heading=True)
    k, u = stated_input(name, t)
    _, _, x = lsim((A, B[:, [k]], np.eye(A.shape[0]), np.zeros((A.shape[0], 1))), u, t)
    return x


def model_euler(name, x, theta1):
    """(psi, theta1 + theta, phi) from the state history."""
    zero = np.zeros(len(x))
    if name in LONGITUDINAL:
        return np.column_stack([zero, theta1 + x[:, 3], zero])
    return np.column_stack([x[:, 4], theta1 + zero, x[:, 3]])


@pytest.mark.parametrize("name", recordings.MODE_RECORDINGS)
def test_mode_attitude_is_the_linear_response(ac, rrd_dir, name):
    t, euler = logged_euler(rrd_dir / f"{name}.rrd")
    x, x0 = expected_mode(ac, name, t)
    np.testing.assert_allclose(euler, model_euler(name, x, ac.theta1), atol=2e-6)
    peak = np.max(np.abs(euler - [0, ac.theta1, 0]))
    assert peak == pytest.approx(math.radians(recordings.PEAK_ATTITUDE_DEG), rel=1e-5)


@pytest.mark.parametrize("name", recordings.RESPONSES)
def test_control_response_attitude_is_the_linear_response(ac, rrd_dir, name):
    t, euler = logged_euler(rrd_dir / f"{name}.rrd")
    x = expected_response(ac, name, t)
    np.testing.assert_allclose(euler, model_euler(name, x, ac.theta1), atol=2e-6)
    assert np.max(np.abs(euler)) > math.radians(3.0)  # a visible motion


@pytest.mark.parametrize("name", ["dutch-roll", "elevator-step"])
def test_plotted_states_match_the_model_in_degrees(ac, rrd_dir, name):
    path = rrd_dir / f"{name}.rrd"
    state, col = ("beta", 0) if name == "dutch-roll" else ("alpha", 1)
    t, values = read_entity(path, f"states/flow/{state}", "Scalars:scalars")
    x = expected_mode(ac, name, t)[0] if name in recordings.MODE_RECORDINGS else expected_response(ac, name, t)
    np.testing.assert_allclose(values, np.degrees(x[:, col]), atol=1e-6)


def test_heading_is_integrated_not_constant(ac, rrd_dir):
    # In the spiral the heading keeps turning after the bank has nearly gone: psi = integral of r.
    t, euler = logged_euler(rrd_dir / "spiral.rrd")
    _, r = read_entity(rrd_dir / "spiral.rrd", "states/rates/r", "Scalars:scalars")
    integral = np.concatenate([[0.0], np.cumsum(0.5 * (r[1:] + r[:-1]) * np.diff(t))])
    np.testing.assert_allclose(np.degrees(euler[:, 0]), integral, atol=0.05)
    assert abs(euler[-1, 0]) > 5 * abs(euler[-1, 2])


@pytest.mark.parametrize("name", recordings.NAMES)
def test_recording_has_time_span_speed_and_blueprint(rrd_dir, name):
    path = rrd_dir / f"{name}.rrd"
    assert path.stat().st_size <= MAX_BYTES
    reader = rr.chunk.RrdReader(path)
    assert len(reader.recordings()) == 1 and len(reader.blueprints()) == 1
    t, _ = read_entity(path, viz.AIRCRAFT_ENTITY, "Transform3D:quaternion")
    m = recordings.motion(fd.load(), name)
    assert t[0] == 0 and t[-1] == pytest.approx(m.t[-1])
    # sampled so that the played animation runs at VIEWER_RATE frames per second
    assert np.diff(t).mean() == pytest.approx(m.speedup / recordings.VIEWER_RATE, rel=1e-9)
    speeds = []
    for chunk in reader.stream(store=reader.blueprints()[0]):
        batch = chunk.to_record_batch()
        if chunk.entity_path == "/time_panel" and "TimePanelBlueprint:playback_speed" in batch.schema.names:
            speeds += batch.column("TimePanelBlueprint:playback_speed").to_pylist()
    assert speeds == [[m.speedup]]


@pytest.mark.slow
def test_rerun_cli_verifies_every_file(rrd_dir):
    exe = shutil.which("rerun", path=os.pathsep.join([str(Path(sys.executable).parent), os.environ["PATH"]]))
    assert exe, "the rerun CLI (from rerun-sdk) is not on PATH"
    files = sorted(str(p) for p in rrd_dir.glob("*.rrd"))
    assert len(files) == len(recordings.NAMES)
    run = subprocess.run([exe, "rrd", "verify", *files], capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    assert f"{len(files)} files verified without error" in run.stdout + run.stderr


def test_drawing_is_to_the_data_scale(ac):
    d = airframe(ac)
    span = np.ptp(d["mesh"]["positions"][:, 1])
    assert span == pytest.approx(ac.b, abs=0.02 * ac.b)  # the slabs' edges add a little
    caps = d["capsules"]
    fuselage = caps["lengths"][0] + 2 * caps["radii"][0]
    assert fuselage == pytest.approx(FUSELAGE_LENGTH)
    assert len(caps["lengths"]) == 6  # fuselage, upper deck, four engines
    np.testing.assert_allclose(np.abs(d["tips"][1:, 1]), ac.b / 2)


def test_mode_starts_on_the_real_eigenvector(ac):
    m = recordings.motion(ac, "dutch-roll")
    mode = fd.lateral_modes(ac)["dutch-roll"]
    for s in ("beta", "p", "r", "phi"):
        assert m.x0[s] == pytest.approx(m.scale * mode.shape[s].real)
    assert m.x0["psi"] == 0.0


def test_cli_single_file_and_errors(tmp_path, capsys):
    out = tmp_path / "roll.rrd"
    assert main(["animate", "b747-200-cruise", "--mode", "roll", "-o", str(out)]) == 0
    assert out.stat().st_size > 0 and "roll.rrd" in capsys.readouterr().out
    assert main(["animate", "b747-200-cruise", "--mode", "loop", "-o", str(out)]) == 2
    assert "unknown mode 'loop'" in capsys.readouterr().err
    assert main(["animate", "b747-200-cruise", "-o", str(out)]) == 2
    assert "exactly one" in capsys.readouterr().err


@pytest.mark.parametrize("name", ["phugoid", "short-period", "spiral", "dutch-roll"])
def test_airplane_is_drawn_at_its_magnified_offset_from_the_steady_path(ac, rrd_dir, name):
    # The offsets are integrated here from the expm solution with the level-flight kinematics
    # dx = u, dh = U1 (theta - alpha), dy = U1 (psi + beta) (theta1 = 0 in the bundled data).
    from scipy.integrate import cumulative_trapezoid

    from flightdyn import recordings

    assert ac.theta1 == 0.0
    path = rrd_dir / f"{name}.rrd"
    t, drawn = read_entity(path, viz.AIRCRAFT_ENTITY, "Transform3D:translation")
    _, twin = read_entity(path, "world/steady", "Transform3D:translation")
    np.testing.assert_allclose(twin, 0.0, atol=1e-9)  # the twin flies the steady path, the frame's origin
    x, _ = expected_mode(ac, name, t)
    U = ac.V
    if name in LONGITUDINAL:
        along = cumulative_trapezoid(x[:, 0], t, initial=0.0)
        down = -cumulative_trapezoid(U * (x[:, 3] - x[:, 1]), t, initial=0.0)
        true = np.column_stack([along, np.zeros_like(t), down])
    else:
        side = cumulative_trapezoid(U * (x[:, 4] + x[:, 0]), t, initial=0.0)
        true = np.column_stack([np.zeros_like(t), side, np.zeros_like(t)])
    k = recordings.scene(ac, name).magnified
    # the stated rule: a round factor (1, 2 or 5 times a power of ten) that draws the largest offset
    # at about one airplane length
    mantissa = k / 10 ** math.floor(math.log10(k))
    assert mantissa == pytest.approx(1) or mantissa == pytest.approx(2) or mantissa == pytest.approx(5)
    assert 0.2 * FUSELAGE_LENGTH < k * np.max(np.abs(true)) <= FUSELAGE_LENGTH * 1.0001
    scale = np.max(np.abs(k * true))
    np.testing.assert_allclose(drawn, k * true, atol=2e-3 * scale)
    # and the factor is stated where the reader sees it
    text = recordings.scene(ac, name).description
    assert f"×{k:g}" in text


def test_still_shows_the_chosen_moment_and_is_written(ac, tmp_path):
    from flightdyn import recordings

    sc = recordings.scene(ac, "dutch-roll")
    assert sc.still_time == recordings.RECORDINGS["dutch-roll"].still_time is not None
    assert sc.t[sc.frame_of_largest_excursion()] == pytest.approx(sc.still_time, abs=0.05)
    # without a stated time, the still is where the attitude and the distance travelled are both large:
    # for the phugoid, between a quarter and three quarters of its first period
    ph = recordings.scene(ac, "phugoid")
    period = fd.longitudinal_modes(ac)["phugoid"].period
    assert 0.25 * period < ph.t[ph.frame_of_largest_excursion()] < 0.75 * period
    out = tool("recordings").still(ph, tmp_path / "phugoid.png")
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and out.stat().st_size > 20_000


def test_show_names_a_missing_rrd_file_before_loading_the_viewer(tmp_path):
    with pytest.raises(FileNotFoundError, match="no recording at"):
        viz.show(tmp_path / "nothing.rrd")


@pytest.mark.slow
def test_show_plays_an_rrd_file(ac, rrd_dir, monkeypatch, tmp_path):
    """The viewer widget is sent the file's recording: what it receives, read back with rerun's own
    reader, holds the airplane's attitude as the file does.  (Loading the inline widget takes
    seconds: it reads rerun's 23 MB viewer.)"""
    import time

    if "rerun_notebook" not in sys.modules:  # as viz.show would set it: the viewer inlined, offline
        monkeypatch.setenv("RERUN_NOTEBOOK_ASSET", "inline")
    import rerun_notebook

    sent: list[bytes] = []
    monkeypatch.setattr(rerun_notebook.Viewer, "send_rrd", lambda self, data: sent.append(bytes(data)))
    viz.show(rrd_dir / "roll.rrd")  # outside a notebook the widget is only built and displayed as text
    t_file, q_file = read_entity(rrd_dir / "roll.rrd", viz.AIRCRAFT_ENTITY, "Transform3D:quaternion")

    def received():
        """Every message sent so far, each an RRD stream of its own, read back and merged."""
        times, quats = [], []
        for i, blob in enumerate(list(sent)):
            part = tmp_path / f"sent-{i}.rrd"
            part.write_bytes(blob)
            try:
                t, q = read_entity(part, viz.AIRCRAFT_ENTITY, "Transform3D:quaternion")
            except (RuntimeError, ValueError):  # a message without the recording's store (the blueprint's)
                continue
            times += list(t)
            quats += list(q)
        order = np.argsort(times, kind="stable")
        return np.asarray(times)[order], np.asarray(quats)[order]

    for _ in range(100):  # the stream is flushed to the widget from a background thread
        time.sleep(0.1)
        if len(received()[0]) >= len(t_file):
            break
    t_sent, q_sent = received()
    np.testing.assert_array_equal(t_sent, t_file)
    np.testing.assert_allclose(q_sent, q_file, rtol=0, atol=0)


def test_the_mode_summary_prints_the_figures_of_the_state_matrix_s_roots(ac):
    # independent of the mode namer: the short period is the faster complex pair of the longitudinal A
    lam = np.linalg.eigvals(longitudinal_matrices(ac)[0])
    top = max((z for z in lam if z.imag > 0), key=abs)
    wn, zeta = abs(top), -top.real / abs(top)
    expected = f"ωn {wn:.3g} rad/s, ζ {zeta:.3g}, T {2 * math.pi / top.imag:.3g} s, t½ {math.log(2) / -top.real:.3g} s"
    assert recordings.mode_summary(recordings.find_mode(ac, "short-period")) == expected
