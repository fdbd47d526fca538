"""The ``flightdyn`` command line.

``flightdyn SUBCOMMAND AIRCRAFT [--json]``, AIRCRAFT a bundled data set (``flightdyn list``) or a
TOML file.  Output is a table, or one JSON document with ``--json``.  Bad data, an unreadable or
unwritable file, or a request the data cannot meet: one line on stderr, exit 2; ``check`` exits 1
when it finds errors.
"""

from __future__ import annotations

import argparse
import errno
import json
import math
import os
import stat
import sys
import warnings
from pathlib import Path

from .aircraft import DataError, bundled, bundled_path, load

__all__ = ["main", "UsageError"]

EXIT_OK, EXIT_FINDINGS, EXIT_DATA = 0, 1, 2


class UsageError(Exception):
    """A request the command line cannot carry out: printed as one line, exit status 2."""


def _number(text, error, ok=lambda x: True):
    """``float(text)`` if it is finite and ``ok``; else raise :class:`UsageError` with ``error``."""
    try:
        x = float(text)
    except ValueError:
        x = math.nan
    if not (math.isfinite(x) and ok(x)):
        raise UsageError(error)
    return x


def _fmt(x, spec=".4g"):
    return "-" if x is None else format(x, spec)


def _eigen_text(m: dict) -> str:
    """The eigenvalue column: a complex pair as re ± im i, a split pair as both real roots."""
    if m.get("kind") == "real-pair":
        return ", ".join(f"{re:.5f}" for re, _ in m["eigenvalues"])
    re, im = m["eigenvalue"]
    return f"{re:.5f} ± {im:.5f}i" if im else f"{re:.5f}"


def _mode_lines(doc: dict) -> list[str]:
    lines = [
        f"{'mode':<14}{'eigenvalue 1/s':>26}{'wn rad/s':>10}{'zeta':>9}{'period s':>10}"
        f"{'t_half s':>10}{'t_double s':>11}{'tau s':>9}"
    ]
    widths = {"wn": 10, "zeta": 9, "period": 10, "t_half": 10, "t_double": 11, "tau": 9}
    for group in ("longitudinal", "lateral"):
        for name, m in doc[group].items():
            if m is None:
                continue
            lines.append(f"{name:<14}{_eigen_text(m):>26}" + "".join(f"{_fmt(m[k]):>{w}}" for k, w in widths.items()))
            if m.get("kind") == "real-pair":
                lines.append(f"{'':<14}{'(split into two real roots; figures of the less stable one)':>26}")
    return lines


def _augmentation(ac, args):
    """``(modes, description)`` with the ``--yaw-damper`` loop, ``(None, None)`` without; raises :class:`UsageError`."""
    if args.yaw_damper is None:
        if args.washout is not None or args.actuator is not None:
            raise UsageError("--washout and --actuator need --yaw-damper")
        return None, None
    from . import augmentation as au

    designed, text = args.yaw_damper == _DESIGN, args.yaw_damper
    if not designed:
        gain = _number(text, f"--yaw-damper: K must be a number (rad of rudder per rad/s of yaw rate), not '{text}'")

    def tau(value, option, default):
        error = f"{option}: TAU must be a time constant in s, 0 or more, not '{value}'"
        return default if value is None else _number(value, error, lambda x: x >= 0)

    washout = tau(args.washout, "--washout", au.WASHOUT_TAU)
    actuator = tau(args.actuator, "--actuator", au.RUDDER_ACTUATOR_TAU)
    if designed:
        try:
            gain = au.design_yaw_damper(ac, washout=washout, actuator=actuator).gain
        except au.DesignError as exc:
            raise UsageError(f"--yaw-damper: no gain designed for {ac.name}: {exc}") from None
    loop = au.yaw_damper(ac, gain, washout, actuator)
    info = {"yaw_damper": {"gain": gain, "washout": washout, "actuator": actuator, "designed": designed}}
    found = au.augmented_modes(ac, lateral=loop)
    merged = {name: list(m.merged) for name, m in found["lateral"].items() if m is not None and m.merged}
    if merged:  # roots the loop joined into one pair
        info["yaw_damper"]["merged"] = merged
    return found, info


def _augmentation_text(info) -> str:
    yd = info["yaw_damper"]
    washout = f"washout {yd['washout']:g} s" if yd["washout"] else "no washout"
    actuator = f"rudder actuator {yd['actuator']:g} s" if yd["actuator"] else "ideal rudder actuator"
    how = " (designed for this airplane)" if yd.get("designed") else ""
    text = f"with a yaw damper: K = {yd['gain']:.4g} rad/(rad/s){how}, {washout}, {actuator}"
    for name, others in yd.get("merged", {}).items():
        text += f"\nthe loop has joined the {name} and {' and '.join(others)} roots into one pair, listed as {name}"
    return text


def _modes(ac, args):
    from .modes import modes_json

    found, info = _augmentation(ac, args)
    doc = modes_json(ac, found)
    if info is not None:
        doc["augmentation"] = info
    if args.json:
        return doc
    head = [doc["aircraft"]] + ([_augmentation_text(info)] if info is not None else [])
    return "\n".join(head + [""] + _mode_lines(doc))


def _derivatives(ac, args):
    from .derivatives import UNITS, dimensional_derivatives

    d = dimensional_derivatives(ac)
    if args.json:
        return {"aircraft": ac.name, "derivatives": {k: {"value": v, "unit": UNITS[k]} for k, v in d.items()}}
    lines = [ac.name, "", f"{'derivative':<12}{'value':>14}  unit"]
    lines += [f"{k:<12}{v:>14.6g}  {UNITS[k]}" for k, v in d.items()]
    return "\n".join(lines)


def _matrices(ac, args):
    from . import linear as li

    lateral_states = li.LATERAL_STATES[: 5 if args.heading else 4]
    sets = {
        "longitudinal": (li.longitudinal_matrices(ac), li.LONGITUDINAL_STATES, li.LONGITUDINAL_INPUTS),
        "lateral": (li.lateral_matrices(ac, heading=args.heading), lateral_states, li.LATERAL_INPUTS),
    }
    if args.json:
        out = {"aircraft": ac.name}
        for name, ((A, B), states, inputs) in sets.items():
            units = {s: li.STATE_UNITS[s] for s in (*states, *inputs)}
            out[name] = dict(states=list(states), inputs=list(inputs), units=units, A=A.tolist(), B=B.tolist())
        return out
    lines = [ac.name]
    for name, ((A, B), states, inputs) in sets.items():
        lines += ["", f"{name}: xdot = A x + B u"]
        for label, M, columns in (("A", A, states), ("B", B, inputs)):
            lines += ([""] if label == "B" else []) + [f"{label:<8}" + "".join(f"{s:>12}" for s in columns)]
            lines += [f"{s:<8}" + "".join(f"{x:>12.5g}" for x in row) for s, row in zip(states, M)]
    return "\n".join(lines)


def _check(ac, args):
    from .check import check

    findings = check(ac)
    n_err = sum(f.severity == "error" for f in findings)
    n_warn = len(findings) - n_err
    if args.json:
        doc = {"aircraft": ac.name, "errors": n_err, "warnings": n_warn, "findings": [f.as_dict() for f in findings]}
    else:
        doc = "\n".join([ac.name, "", *map(str, findings), f"{n_err} error(s), {n_warn} warning(s)"])
    return doc, (EXIT_FINDINGS if n_err else EXIT_OK)


#: Printed after ``animate``, with FILE.rrd replaced by the first file written.
WATCH_HINT = (
    "To watch: `rerun FILE.rrd` opens rerun's desktop viewer (installed with the requirements); "
    'in a notebook, `flightdyn.viz.show("FILE.rrd")` shows it inline, offline. (rerun\'s browser '
    "viewer, `rerun --serve-web`, does not show a recording without internet access.)"
)


def _input_file(name_or_path: str):
    """The data file that AIRCRAFT names (a path, or a bundled set's file), or None."""
    path = Path(name_or_path)
    if path.exists():
        return path
    candidate = bundled_path(name_or_path)
    return candidate if candidate.exists() else None


def _check_output(path, force: bool, data_file) -> None:
    """Raise :class:`UsageError` if ``path`` is a broken link, the data file, not a regular file, exists
    without ``force``, or cannot be written."""
    try:
        info = path.stat()
    except FileNotFoundError:
        info = None
    if path.is_symlink() and info is None:
        raise UsageError(f"animate: {path} is a broken symbolic link; give another output file")
    if info is not None:
        if data_file is not None and os.path.samefile(path, data_file):
            raise UsageError(f"animate: {path} is the data file being read; give another output file")
        if stat.S_ISDIR(info.st_mode):
            raise UsageError(f"animate: {path} is a folder; --mode writes one .rrd file (give its path)")
        if not stat.S_ISREG(info.st_mode):
            raise UsageError(
                f"animate: {path} is not a regular file (a device, FIFO or socket); animate writes only "
                "regular files, --force or not"
            )
        if not force:
            raise UsageError(f"animate: {path} exists; add --force to replace it")
    folder = path.parent
    while not folder.exists() and folder != folder.parent:
        folder = folder.parent
    if not folder.is_dir():
        raise UsageError(f"animate: cannot write {path}: {folder} is a file, not a folder")
    if not os.access(folder, os.W_OK | os.X_OK):
        raise UsageError(f"animate: cannot write {path}: permission denied in {folder}")


def _animate(ac, args):
    try:
        from . import recordings, viz
    except ImportError as exc:  # rerun-sdk missing
        raise UsageError(f"animate needs rerun-sdk ({exc})") from None
    if args.all == bool(args.mode):
        raise UsageError("animate: give exactly one of --mode NAME or --all")
    out = Path(args.output)
    data_file = _input_file(args.aircraft)
    if args.all:
        if out.exists() and not out.is_dir():
            raise UsageError(
                f"animate: {out} exists and is not a folder; --all writes one file per "
                "recording into the folder given by -o"
            )
        targets = [(name, out / f"{name}.rrd") for name in recordings.NAMES]
    else:
        if args.mode not in recordings.RECORDINGS:
            raise UsageError(f"animate: unknown mode '{args.mode}': expected one of {', '.join(recordings.NAMES)}")
        targets = [(args.mode, out)]
    for _, path in targets:  # every target checked before the first is written
        _check_output(path, args.force, data_file)
    if args.all:
        out.mkdir(parents=True, exist_ok=True)
    written = []
    for name, path in targets:
        try:
            viz.save(ac, name, path)
        except ValueError as exc:  # e.g. a mode this aircraft does not have
            raise UsageError(f"animate: {exc}") from None
        except RuntimeError as exc:  # rerun's own errors
            raise UsageError(f"animate: cannot write {path}: {str(exc).splitlines()[0]}") from None
        rec = recordings.RECORDINGS[name]
        shown = {"title": rec.title, "kind": rec.kind, "mode": rec.mode or None, "duration": rec.duration}
        written.append(
            {"file": str(path), "recording": name, **shown, "speedup": rec.speedup, "bytes": path.stat().st_size}
        )
    if args.json:
        return {"aircraft": ac.name, "recordings": written}
    lines = [f"{w['file']}  {w['bytes'] / 1024:.0f} KiB  ({w['title']}, {w['duration']:g} s)" for w in written]
    return "\n".join(lines + ["", WATCH_HINT.replace("FILE.rrd", str(written[0]["file"]))])


def _handling(ac, args):
    from .handling import aircraft_class, assess, assess_modes, n_alpha

    if args.klass is not None:
        try:
            klass = aircraft_class(args.klass)
        except ValueError as exc:
            raise UsageError(f"handling: --class: {exc}") from None
        where = "--class"
    else:
        klass = aircraft_class(ac.aircraft_class)
        where = "the data" if ac.aircraft_class else "assumed: the data name no class"
    modes, info = _augmentation(ac, args)
    if modes is None:
        found = assess(ac, category=args.category, klass=klass)
    else:
        found = assess_modes(modes, n_alpha(ac), args.category, klass)
    if args.json:
        doc = {
            "aircraft": ac.name,
            "class": klass,
            "class_from": where,
            "category": args.category,
            "specification": "MIL-F-8785C",
            "assessments": [a.as_dict() for a in found],
        }
        if info is not None:
            doc["augmentation"] = info
        return doc
    lines = [
        f"{ac.name}: MIL-F-8785C, Class {klass} ({where}), Category {args.category}",
        *([_augmentation_text(info)] if info is not None else []),
        "",
        f"{'mode':<13}{'figure':<20}{'value':>10}  {'unit':<22}{'level':>6}  {'clause':<22}limits (Level 1 / 2 / 3)",
    ]
    for a in found:
        level = {4: "fails", "unrated": "-"}.get(a.level, str(a.level))
        if a.value is None or a.value != a.value:
            value = "-"
        else:
            value = "never" if a.value == float("inf") else f"{a.value:.4g}"
        limits = " / ".join(a.levels.get(k, "-") for k in (1, 2, 3))
        lines.append(f"{a.mode:<13}{a.quantity:<20}{value:>10}  {a.unit:<22}{level:>6}  {a.clause:<22}{limits}")
        if a.note:
            lines.append(f"{'':<13}{a.note}")
    return "\n".join(lines)


def _angle_deg(text, option):
    error = f"{option} must be an angle in degrees between -90 and 90, not '{text}'"
    return math.radians(_number(text, error, lambda x: abs(x) < 90))


def _engine_out(ac, args, speed):
    from .equilibrium import PropulsionError, engine_out

    bank = 0.0 if args.bank is None else _angle_deg(args.bank, "trim: --bank")
    try:
        n = int(args.engine_out)
    except ValueError:
        raise UsageError(
            f"trim: --engine-out must be an engine number (1: the leftmost), not '{args.engine_out}'"
        ) from None
    try:
        t = engine_out(ac, n, bank=bank, speed=speed)
    except (PropulsionError, ValueError) as exc:
        raise UsageError(f"trim: {exc}") from None
    if not t.feasible:
        print(f"flightdyn: error: trim: engine {n} out at {t.speed:.2f} m/s: {t.reason}", file=sys.stderr)
    if args.json:
        return t.as_dict(), (EXIT_OK if t.feasible else EXIT_DATA)
    if not t.feasible:
        return None, EXIT_DATA
    deg = math.degrees
    lines = [
        f"{ac.name}: engine {n} out, the others at maximum thrust ({t.thrust_live:.0f} N together), "
        f"steady straight flight at {t.speed:.2f} m/s",
        "",
        f"{'bank phi':<14}{t.phi:>12.6f} rad  ({deg(t.phi):.2f} deg, positive right wing down)",
        f"{'sideslip beta':<14}{t.beta:>12.6f} rad  ({deg(t.beta):.2f} deg)",
        f"{'aileron da':<14}{t.da:>12.6f} rad  ({deg(t.da):.2f} deg)",
        f"{'rudder dr':<14}{t.dr:>12.6f} rad  ({deg(t.dr):.2f} deg)",
        f"{'yawing moment':<14}{t.yawing_moment:>12.0f} N m  (of the thrust; the failed engine {t.arm:.2f} m "
        "from the plane of symmetry)",
    ]
    return "\n".join(lines)


def _vmc(ac, args):
    from .equilibrium import PropulsionError, vmca

    bank = None if args.bank is None else _angle_deg(args.bank, "vmc: --bank")
    try:
        m = vmca(ac, bank=bank)
    except (PropulsionError, ValueError) as exc:
        raise UsageError(f"vmc: {exc}") from None
    if args.json:
        return m.as_dict()
    how = "the most favourable bank up to 5 deg" if bank is None else "the bank given"
    lines = [
        f"{ac.name}: minimum control speed in the air, engine {m.engine} failed, the others at {m.thrust:.0f} N each",
        "",
        f"{'vmca':<10}{m.vmca:>10.2f} m/s  ({m.vmca / 0.514444:.1f} kt true airspeed at the data's altitude)",
        f"{'bank':<10}{math.degrees(m.bank):>10.2f} deg  ({how})",
        f"{'limiting':<10}{m.limiting:>10}  (at their limit: {', '.join(m.at_limit)})",
        f"{'rudder':<10}{math.degrees(m.trim.dr):>10.2f} deg",
        f"{'aileron':<10}{math.degrees(m.trim.da):>10.2f} deg",
        f"{'sideslip':<10}{math.degrees(m.trim.beta):>10.2f} deg",
        f"{'arm':<10}{m.arm:>10.2f} m  (the failed engine from the plane of symmetry)",
    ]
    return "\n".join(lines)


def _trim(ac, args):
    from .equilibrium import TrimLimitError, trim

    speed = None
    if args.speed is not None:
        error = f"trim: --speed must be a positive true airspeed in m/s, not '{args.speed}'"
        speed = _number(args.speed, error, lambda x: x > 0)
    if args.engine_out is not None:
        if args.surface is not None:
            raise UsageError("trim: --surface is for the longitudinal trim, not with --engine-out")
        return _engine_out(ac, args, speed)
    if args.bank is not None:
        raise UsageError("trim: --bank needs --engine-out")
    try:
        t = trim(ac, speed=speed, surface=args.surface)
    except (TrimLimitError, ValueError) as exc:
        raise UsageError(f"trim: {exc}") from None
    doc = t.as_dict()
    if args.json:
        return doc
    at = "the data's speed" if speed is None else "the given speed"
    name = {"ih": "stabiliser ih", "de": "elevator de"}[t.surface]
    lines = [
        f"{ac.name}: steady level flight at {t.speed:.2f} m/s ({at}), trimmed with the {name}",
        "",
        f"{'alpha':<8}{doc['alpha']:>12.6f} rad  ({math.degrees(doc['alpha']):.3f} deg)",
        f"{t.surface:<8}{doc[t.surface]:>12.6f} rad  ({math.degrees(doc[t.surface]):.3f} deg)",
        f"{'CL':<8}{doc['CL']:>12.6f}",
        f"{'CTx':<8}{doc['CTx']:>12.6f}",
        f"{'thrust':<8}{doc['thrust']:>12.1f} N",
    ]
    return "\n".join(lines)


def _turbulence(ac, args):
    from . import augmentation as au
    from . import turbulence as tb
    from .linear import STATE_UNITS

    def number(text, option, what, positive=False):
        error = f"turbulence: {option} must be {what}, not '{text}'"
        return _number(text, error, lambda x: x > 0 if positive else x >= 0)

    height = None if args.height is None else number(args.height, "--height", "a height above ground in m", True)
    leveller = (
        0.0 if args.wings_leveller is None else number(args.wings_leveller, "--wings-leveller", "a gain, 0 or more")
    )
    gains = dict.fromkeys(("yaw_damper", "pitch_damper"))
    for key, option, design in (
        ("yaw_damper", "--yaw-damper", au.design_yaw_damper),
        ("pitch_damper", "--pitch-damper", au.design_pitch_damper),
    ):
        text = getattr(args, key)
        if text == _DESIGN:
            try:
                gains[key] = design(ac).gain
            except au.DesignError as exc:
                raise UsageError(
                    f"turbulence: {option}: no gain designed for {ac.name}: {exc}; give the gain K ({option} K)"
                ) from None
        elif text is not None:
            gains[key] = number(text, option, "a gain K, a number 0 or more")
    try:
        dr = tb.dryden(ac, args.intensity, height)
    except ValueError as exc:
        raise UsageError(f"turbulence: {exc}") from None
    closed = {key: False if gain is None else gain for key, gain in gains.items()}
    try:
        sys_ = tb.turbulence_model(ac, turbulence=dr, **closed, wings_leveller=leveller)
    except tb.TurbulenceError as exc:
        raise UsageError(f"turbulence: {exc}") from None
    lon_names = [*tb.LONGITUDINAL_STATES, "nz_cg", "nz_pilot", "nz_aft"]
    lat_names = [n for n in tb.OUTPUTS if n not in lon_names]
    rms, unstable = {}, {}
    for group, names in (("longitudinal", lon_names), ("lateral", lat_names)):
        part = tb.select_outputs(sys_, names)
        try:
            found = tb.rms(part)
        except tb.TurbulenceError as exc:
            found = dict.fromkeys(names)
            unstable[group] = str(exc)
        rms.update(found)
    doc = {
        "aircraft": ac.name,
        **{k: getattr(dr, k) for k in ("intensity", "height", "regime", "speed", "scale_lengths", "sigmas", "sigma_p")},
        **gains,
        "wings_leveller": leveller,
        "rms": {name: rms[name] for name in tb.OUTPUTS},
        "method": "lyapunov",
    }
    if unstable:
        doc["unstable"] = unstable
    if args.json:
        return doc
    loops = [
        f"{label} K = {gains[key]:.4g}"
        for key, label in (("yaw_damper", "yaw damper"), ("pitch_damper", "pitch damper"))
        if gains[key] is not None
    ]
    if leveller:
        loops.append(f"wings held level, K = {leveller:.4g} rad/rad")
    lines = [
        f"{ac.name}: {dr.intensity} turbulence (MIL-F-8785C Dryden, {dr.regime}, {dr.height:.0f} m above ground)",
        "loops: " + (", ".join(loops) if loops else "none (controls fixed)"),
        f"scale lengths L_u {dr.L_u:.1f} m, L_v {dr.L_v:.1f} m, L_w {dr.L_w:.1f} m; "
        f"sigma_u {dr.sigma_u:.3f} m/s, sigma_v {dr.sigma_v:.3f} m/s, sigma_w {dr.sigma_w:.3f} m/s",
        "",
        f"{'output':<10}{'RMS':>12}  unit",
    ]
    lines += [f"{name:<10}{_fmt(rms[name]):>12}  {STATE_UNITS.get(name, 'g')}" for name in tb.OUTPUTS]
    lines += [f"{group}: no steady RMS: {text}" for group, text in unstable.items()]
    return "\n".join(lines)


def _list(args):
    sets = []
    for name in bundled():
        try:
            ac = load(name)
        except DataError as exc:  # pragma: no cover - a broken bundled file is a bug
            raise UsageError(str(exc)) from None
        shown = {k: getattr(ac, k) for k in ("h", "mach", "V", "qbar", "description", "source")}
        sets.append({"name": name, "aircraft": ac.name, **shown, "file": str(bundled_path(name))})
    if args.json:
        return {"datasets": sets}
    lines = [f"{'name':<28}{'h m':>8}{'Mach':>7}{'V m/s':>8}  aircraft"]
    lines += [f"{s['name']:<28}{s['h']:>8.0f}{s['mach']:>7.3f}{s['V']:>8.1f}  {s['aircraft']}" for s in sets]
    return "\n".join(lines)


#: ``--yaw-damper`` given without K: a gain designed for the airplane given.
_DESIGN = "design"


def _yaw_damper_options(sp) -> None:
    """``--yaw-damper [K] [--washout TAU] [--actuator TAU]`` (flightdyn.augmentation.yaw_damper)."""
    sp.add_argument(
        "--yaw-damper",
        nargs="?",
        const=_DESIGN,
        metavar="K",
        help="close a yaw damper: yaw rate through a washout to the rudder, dr = K tau s/(1 + tau s) r, "
        "through a first-order rudder actuator. K in rad of rudder per rad/s of yaw rate; positive K damps "
        "the Dutch roll (a yaw rate to the right commands positive dr, trailing edge left, which yaws the "
        "nose left: Cndr < 0). Without K: designed for this airplane, the smallest K that "
        "gives a Dutch-roll damping ratio of 0.3 with the roll and spiral modes still Level 1 of MIL-F-8785C in "
        "Category B (flightdyn.augmentation.design_yaw_damper); the gain is printed",
    )
    sp.add_argument(
        "--washout", metavar="TAU", help="washout time constant of the yaw damper, s; 0: no washout (default: 3 s)"
    )
    sp.add_argument(
        "--actuator", metavar="TAU", help="rudder actuator time constant, s; 0: an ideal actuator (default: 0.1 s)"
    )


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="flightdyn",
        description="Small-perturbation flight dynamics of an aircraft "
        "data set. AIRCRAFT is a bundled name (" + ", ".join(bundled()) + ") or the path of a TOML data file.",
    )
    from . import __version__
    from . import recordings as rec

    p.add_argument("--version", action="version", version=f"flightdyn {__version__}")
    sub = p.add_subparsers(dest="command", required=True, metavar="SUBCOMMAND")

    def add(name, helptext, func, aircraft=True):
        sp = sub.add_parser(name, help=helptext, description=helptext)
        if aircraft:
            sp.add_argument("aircraft", metavar="AIRCRAFT", help="bundled data-set name or path to a TOML file")
        sp.add_argument("--json", action="store_true", help="print one JSON document instead of a table")
        sp.set_defaults(func=func, needs_aircraft=aircraft)
        return sp

    add("list", "the bundled data sets: name, flight condition and source", _list, aircraft=False)
    _yaw_damper_options(add("modes", "eigenvalues and figures of the natural modes", _modes))
    add("derivatives", "dimensional stability and control derivatives, SI units", _derivatives)
    add("matrices", "state-space matrices A and B with state and input names", _matrices).add_argument(
        "--heading", action="store_true", help="include the heading psi as a fifth lateral state"
    )
    add("check", "warnings and errors for suspicious data (exit 1 if there are errors)", _check)
    tr = add("trim", "steady level flight at a speed: alpha, the trimming surface, CL, CTx and thrust (SI, rad)", _trim)
    tr.add_argument(
        "--speed", metavar="V", help="true airspeed, m/s, at the data's altitude and weight (default: the data's)"
    )
    tr.add_argument(
        "--surface",
        choices=("ih", "de"),
        help="the surface that trims: ih the stabiliser, de the elevator (default: the stabiliser if the data "
        "give one, Cmih non-zero, as the 747's; else the elevator)",
    )
    tr.add_argument(
        "--engine-out",
        metavar="N",
        help="the lateral trim with engine N failed (1: the leftmost) and the others at maximum thrust: "
        "sideslip, aileron, rudder at the bank given; exit 2 with the reason when a control runs out",
    )
    tr.add_argument("--bank", metavar="DEG", help="with --engine-out: the bank, deg, positive right wing down")
    vm = add(
        "vmc",
        "minimum control speed in the air (14 CFR 25.149) with the critical engine failed: speed, limiting "
        "control, bank",
        _vmc,
    )
    vm.add_argument(
        "--bank",
        metavar="DEG",
        help="the bank towards the live engines, deg (default: the most favourable up to the rule's 5 deg)",
    )
    hq = add(
        "handling",
        "MIL-F-8785C flying-qualities levels in the airplane's class: every clause, its limits and the level",
        _handling,
    )
    hq.add_argument(
        "--class",
        dest="klass",
        metavar="CLASS",
        help="the airplane class of MIL-F-8785C: I (small, light), II (medium; II-L land-based, II-C carrier), "
        "III (large, heavy), IV (high manoeuvrability); default: the data's [aircraft] class, else III",
    )
    hq.add_argument(
        "--category",
        choices=("A", "B", "C"),
        default="B",
        help="flight-phase category: A rapid manoeuvring, B cruise (default), C approach and landing",
    )
    _yaw_damper_options(hq)
    tu = add(
        "turbulence",
        "RMS response to Dryden turbulence (MIL-F-8785C): every state and the accelerations at the centre of "
        "gravity, the pilot's seat and the last row (steady-state covariance, Lyapunov equation)",
        _turbulence,
    )
    tu.add_argument(
        "--intensity", choices=("light", "moderate", "severe"), default="moderate", help="default: moderate"
    )
    tu.add_argument(
        "--height",
        metavar="H",
        help="height above ground, m (default: the data's altitude; 500 ft for a sea-level data set)",
    )
    for option, what in (
        ("--yaw-damper", "yaw damper (yaw rate to rudder through a washout)"),
        ("--pitch-damper", "pitch damper (pitch rate to elevator)"),
    ):
        tu.add_argument(
            option,
            nargs="?",
            const=_DESIGN,
            metavar="K",
            help=f"close the {what}; without K the gain is designed for this airplane (flightdyn.augmentation)",
        )
    tu.add_argument(
        "--wings-leveller",
        metavar="K",
        help="hold the wings level, da = -K phi (rad/rad): needed where the spiral diverges (default: none)",
    )
    an = add(
        "animate", "rerun recordings of the airplane's modes and responses (open them with `rerun FILE.rrd`)", _animate
    )
    an.add_argument(
        "--mode",
        help=f"a recording: a mode ({', '.join(rec.MODE_RECORDINGS)}) or a control response "
        f"({', '.join(rec.RESPONSES)}); `--all` writes every one",
    )
    an.add_argument("--all", action="store_true", help="every recording, into the folder given by -o")
    an.add_argument("-o", "--output", required=True, help="output .rrd file (or folder with --all)")
    an.add_argument(
        "--force",
        action="store_true",
        help="replace existing .rrd files (never the data file, a folder or a device); without it an existing "
        "output is an error",
    )
    return p


def _os_error(exc: OSError) -> str:
    where = f" {exc.filename}" if getattr(exc, "filename", None) else ""
    if exc.errno == errno.ENOSPC:
        return f"cannot write{where}: the disk is full"
    if exc.errno in (errno.EACCES, errno.EPERM, errno.EROFS):
        return f"cannot write{where}: permission denied"
    if exc.errno == errno.EEXIST:
        return f"cannot create{where}: a file of that name exists"
    if exc.errno == errno.ENOTDIR:
        return f"cannot write{where}: a part of the path is a file, not a folder"
    return f"cannot write{where}: {exc.strerror or exc}"


def main(argv: list[str] | None = None) -> int:
    """Run the command line on ``argv`` (default ``sys.argv[1:]``); return the exit status (0, 1 or 2).

    argparse's own usage errors (and ``--help``) raise ``SystemExit`` instead.
    """
    args = _parser().parse_args(argv)
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            result = args.func(load(args.aircraft), args) if args.needs_aircraft else args.func(args)
        for w in caught:  # one line each, without Python's source line
            if not issubclass(w.category, DeprecationWarning):
                print(f"flightdyn: warning: {w.message}", file=sys.stderr)
    except (DataError, UsageError) as exc:
        print(f"flightdyn: error: {exc}", file=sys.stderr)
        return EXIT_DATA
    except OSError as exc:
        print(f"flightdyn: error: {_os_error(exc)}", file=sys.stderr)
        return EXIT_DATA
    status = EXIT_OK
    if isinstance(result, tuple):
        result, status = result
    if result is not None:
        text = json.dumps(result, indent=2, allow_nan=False) if isinstance(result, (dict, list)) else result
        try:
            print(text)
            sys.stdout.flush()
        except BrokenPipeError:  # `flightdyn modes ... | head -1`: the reader has gone, end quietly
            devnull = os.open(os.devnull, os.O_WRONLY)
            os.dup2(devnull, sys.stdout.fileno())
    return status


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
