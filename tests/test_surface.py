"""The surface added since the first reliability round (size, study, engagement, report,
serve, the optimal synthesis, the compensated entry), probed: no crash on a valid or plausible
design, bounded work, one clear line and exit 2 for bad input, nothing overwritten.

Each test fails on the code before its fix.
"""

from __future__ import annotations

import math
import subprocess
import sys
import time
import warnings
from pathlib import Path

import numpy as np
import pytest

from genevakit import Geneva
from genevakit.cli import main
from genevakit.errors import ParameterError
from genevakit.sizing.result import kind_figures

ROOT = Path(__file__).resolve().parents[1]
STANDARD = (ROOT / "examples" / "paper_standard.toml").read_text()
PAPER = ROOT / "examples" / "paper_packinghouse.toml"
BIN = Path(sys.executable).parent


def _one_line(capsys: pytest.CaptureFixture[str]) -> str:
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1, err
    assert "Traceback" not in err[0]
    return err[0]


# --------------------------------------------------------------------------- crashes

def test_a_short_compensated_section_fails_its_checks_instead_of_crashing(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """alpha0 - alpha_p = 0.1 deg with a compensated entry: the flank's generating path bends
    tighter than the offset (the foot-point Newton met a zero derivative, a ZeroDivisionError
    in the compiled kernels); now the slot fails its checks and its run is judged."""
    j = tmp_path / "j.toml"
    j.write_text(STANDARD.replace("junction_angle_deg = 12.0", "junction_angle_deg = 71.9"))
    j0 = tmp_path / "j0.toml"
    j0.write_text(j.read_text() + "entry_gap_mm = 0.0\n")
    assert main(["design", str(j)]) == 0
    assert main(["design", str(j0)]) == 1  # the compensated slot fails its checks
    assert "contact_motion" in capsys.readouterr().out
    assert main(["simulate", str(j0), "--out", str(tmp_path / "s"), "--no-plots"]) == 1
    assert "design FAILS" in capsys.readouterr().err
    g = Geneva.from_file(j)  # the engagement study's compensated variant of it
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        res = g.replace(entry_gap_mm=0.0).simulate("combined", warn=False)
    assert math.isfinite(res.metrics.peak_contact_force_N)


def test_a_fast_compensated_five_slot_design_is_judged() -> None:
    g = Geneva(slots=5, center_distance_mm=67.64, pin_radius_mm=1.872, clearance_mm=0.8193,
               junction_angle_deg=52.2, crank_speed_rpm=254.9, entry_gap_mm=0.0)
    v = g.verdict()  # the contact_angles kernel divided by zero inside the checks
    assert not v.passed and "contact_motion" in [f.name for f in v.failures]


@pytest.mark.parametrize("bad, match", [
    ({"slots": "8"}, "slots: got '8', expected an integer >= 3"),
    ({"materials": 5}, "materials: got 5, expected a table"),
    ({"sizing": "x"}, "sizing: got 'x', expected a table"),
    ({"slots": True}, "slots: got True"),
])
def test_requirements_of_the_wrong_type(bad: dict[str, object], match: str,
                                        tmp_path: Path,
                                        capsys: pytest.CaptureFixture[str]) -> None:
    from genevakit.requirements import design_from_requirements

    req = {"slots": 8, "center_distance_mm": 200.0, "index_time_s": 0.4, **bad}
    with pytest.raises(ParameterError, match=match):
        design_from_requirements(req)
    f = tmp_path / "req.toml"
    import tomli_w

    f.write_text(tomli_w.dumps(req))
    assert main(["size", str(f), "--requirements", "--out", str(tmp_path / "o")]) == 2
    assert match.split(":")[0] in _one_line(capsys)
    assert not (tmp_path / "o").exists()


# --------------------------------------------------------------------------- bounded work

@pytest.mark.parametrize("table, match", [
    ("[sizing]\ncrank_angle_step_deg = 1e-9", "sizing.crank_angle_step_deg: got 1e-09"),
    ("[sizing]\nlife_cycles = 1e300", "sizing.life_cycles: got 1e+300"),
    ("[sizing]\nallowable_wear_mm = -1.0", "sizing.allowable_wear_mm: got -1"),
])
def test_sizing_limits(table: str, match: str, tmp_path: Path,
                       capsys: pytest.CaptureFixture[str]) -> None:
    f = tmp_path / "d.toml"
    f.write_text(STANDARD + "\n" + table + "\n")
    t0 = time.perf_counter()
    assert main(["size", str(f), "--out", str(tmp_path / "o")]) == 2
    assert time.perf_counter() - t0 < 10.0
    assert match in _one_line(capsys)
    assert not (tmp_path / "o").exists()


def _check(ks: object, name: str) -> object:
    return next(c for c in ks.checks if c.name == name)  # type: ignore[attr-defined]


def test_a_long_life_fails_on_wear(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    # 1e10 cycles wear the dry flank far deeper than half the clearance; a short life does not
    g = Geneva.from_file(ROOT / "examples" / "paper_standard.toml")
    g = g.replace(**{"sizing.dynamic": False})
    long = g.replace(**{"sizing.life_cycles": 1e10})
    res = long.size(("combined",)).kinds["combined"]
    wear = _check(res, "wear")
    depth_mm = kind_figures(res)["wear_depth_after_life_um"] * 1e-3
    assert not wear.passed and wear.value == pytest.approx(depth_mm, rel=1e-12)
    assert wear.limit == pytest.approx(0.05)  # e/2
    # Archard: the depth grows in proportion to the cycles
    short = g.replace(**{"sizing.life_cycles": 1e5}).size(("combined",))
    assert _check(short.kinds["combined"], "wear").value == pytest.approx(
        depth_mm * 1e-5, rel=1e-9)
    assert _check(short.kinds["combined"], "wear").passed
    # a given allowance replaces the default
    lax = long.replace(**{"sizing.allowable_wear_mm": 2.0 * depth_mm})
    assert _check(lax.size(("combined",)).kinds["combined"], "wear").passed
    f = tmp_path / "d.toml"
    f.write_text(STANDARD + "\n[sizing]\nlife_cycles = 1e10\n")
    assert main(["size", str(f)]) == 1
    assert "FAIL  wear " in capsys.readouterr().out


def test_a_huge_rim_is_refused_at_once(tmp_path: Path,
                                       capsys: pytest.CaptureFixture[str]) -> None:
    f = tmp_path / "d.toml"
    f.write_text(STANDARD + "\n[cad]\nouter_radius_mm = 1e4\n")
    t0 = time.perf_counter()
    assert main(["cad", str(f), "--out", str(tmp_path / "o")]) == 2
    assert time.perf_counter() - t0 < 10.0  # was 6 min and 2.7 GB
    assert "outer_radius_mm: got 10000" in _one_line(capsys)
    assert not (tmp_path / "o").exists()


# --------------------------------------------------------------------------- nothing overwritten

def test_report_never_overwrites_its_input(tmp_path: Path,
                                           capsys: pytest.CaptureFixture[str]) -> None:
    d = tmp_path / "d.toml"
    d.write_text(STANDARD)
    for out in (d, tmp_path / "." / "d.toml"):
        assert main(["report", str(d), "--out", str(out)]) == 2
        assert "is the command's input" in _one_line(capsys)
        assert d.read_text() == STANDARD


@pytest.mark.parametrize("out, match", [
    ("", "--out: got '', expected a file name"),
    ("{tmp}", "is a directory, not a file"),
    ("{tmp}/d.toml/r.html", "which is a file, not a directory"),
    ("{tmp}/d.toml/deeper/r.html", "which is a file, not a directory"),
])
def test_report_output_errors_are_one_line(out: str, match: str, tmp_path: Path,
                                           capsys: pytest.CaptureFixture[str]) -> None:
    d = tmp_path / "d.toml"
    d.write_text(STANDARD)
    before = sorted(p.name for p in tmp_path.iterdir())
    assert main(["report", str(d), "--out", out.format(tmp=tmp_path)]) == 2
    assert match in _one_line(capsys)
    assert sorted(p.name for p in tmp_path.iterdir()) == before  # nothing left behind
    assert d.read_text() == STANDARD


def test_an_output_set_never_replaces_or_removes_its_input(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "o"
    out.mkdir()
    # a requirements file named like the design it derives, in the output directory
    req = out / "design.toml"
    text = 'slots = 8\ncenter_distance_mm = 200.0\nindex_time_s = 0.4\npin_radius_mm = 5.0\n'
    req.write_text(text)
    assert main(["size", str(req), "--requirements", "--out", str(out)]) == 2
    assert "is the command's input" in _one_line(capsys)
    assert req.read_text() == text
    # a set that wrote design.toml before, run again on that design.toml, would remove it
    other = tmp_path / "req.toml"
    other.write_text(text)
    assert main(["size", str(other), "--requirements", "--out", str(out), "--no-plots"]) == 0
    derived = (out / "design.toml").read_text()
    capsys.readouterr()
    assert main(["size", str(out / "design.toml"), "--out", str(out), "--no-plots"]) == 2
    assert "is the command's input" in _one_line(capsys)
    assert (out / "design.toml").read_text() == derived


# --------------------------------------------------------------------------- the answers

def test_sizing_reads_the_dynamic_peak_where_simulate_does() -> None:
    # the largest normal force falls between solver steps: sizing refines it as the Table 2
    # metrics do (it read the steps: 60.60 N against 61.15 N on this design)
    g = Geneva.from_file(PAPER).replace(**{"dynamics.wheel_inertia_kg_m2": 1.0})
    run = g.simulate("combined", warn=False)
    figures = kind_figures(g.size(("combined",)).kinds["combined"])
    assert figures["peak_normal_force_dynamic_N"] == pytest.approx(
        run.metrics.peak_contact_force_N, rel=1e-9)
    assert figures["peak_normal_force_dynamic_N"] > float(run.normal_force.max())


def test_sizing_keys_follow_one_rule() -> None:
    # unsuffixed: kinetostatic; "_dynamic": the dynamic run; "_envelope": the larger of
    # kinetostatic, dynamic and dwell
    g = Geneva.from_file(PAPER)
    kin = kind_figures(g.replace(**{"sizing.dynamic": False}).size(("combined",))
                       .kinds["combined"])
    both = kind_figures(g.size(("combined",)).kinds["combined"])
    for key, value in kin.items():
        if "_envelope_" not in key:
            assert both[key] == pytest.approx(value, rel=1e-12), key
    for name in ("wheel", "crank"):
        assert both[f"peak_{name}_bearing_load_envelope_N"] == max(
            both[f"peak_{name}_bearing_load_N"], both[f"peak_{name}_bearing_load_dynamic_N"],
            both.get("locking_arc_force_N", 0.0))
    assert both["wear_depth_after_life_dynamic_um"] != both["wear_depth_after_life_um"]


def test_the_drawn_inertia_is_the_drawn_wheels(tmp_path: Path) -> None:
    # a file that gives J: the "drawn" rows still use the outline's J, not the given one
    from genevakit.engagement import engagement_study

    g = Geneva.from_file(ROOT / "examples" / "paper_standard.toml").replace(
        **{"dynamics.wheel_inertia_kg_m2": 3.0})
    study = engagement_study(g, (0.1,))
    drawn = study.clearance[study.clearance.inertia == "drawn"]
    outline = Geneva.from_file(ROOT / "examples" / "paper_standard.toml")
    for kind in ("classic", "combined"):
        j = drawn[drawn.slot == kind].wheel_inertia_kg_m2.to_numpy()
        assert j == pytest.approx(outline.mass_properties(kind).polar_moment_kg_m2, rel=1e-12)
        assert not np.any(j == 3.0)


# --------------------------------------------------------------------------- small

def test_a_bare_genevakit_is_one_line_on_stderr(capsys: pytest.CaptureFixture[str]) -> None:
    assert main([]) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    assert "a command is needed" in _one_line_of(captured.err)


def _one_line_of(err: str) -> str:
    lines = err.strip().splitlines()
    assert len(lines) == 1, lines
    return lines[0]


def test_progress_goes_only_to_a_terminal() -> None:
    import io

    from genevakit.progress import Progress

    class Tty(io.StringIO):
        def isatty(self) -> bool:
            return True

    for stream, shown in ((io.StringIO(), False), (Tty(), True)):
        p = Progress("run", delay=0.0, every=0.0, stream=stream)
        p(0.5)
        p(1.0)
        assert bool(stream.getvalue()) is shown


def test_a_late_rejection_is_still_one_line(tmp_path: Path) -> None:
    # progress lines no longer precede the error when stderr is a pipe
    f = tmp_path / "d.toml"
    f.write_text(STANDARD + "\n[dynamics]\nwheel_inertia_kg_m2 = 1.0\ntolerance = 1.0\n")
    p = subprocess.run([str(BIN / "genevakit"), "report", str(f), "--out",
                        str(tmp_path / "r.html")], capture_output=True, text=True, timeout=300)
    assert p.returncode == 2
    assert len(p.stderr.strip().splitlines()) == 1, p.stderr


def test_a_closed_pipe_ends_quietly(tmp_path: Path) -> None:
    p = subprocess.Popen([str(BIN / "genevakit"), "size", str(ROOT / "examples"
                                                               / "paper_standard.toml")],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    assert p.stdout is not None and p.stderr is not None
    p.stdout.readline()
    p.stdout.close()  # as `| head -1` does
    err = p.stderr.read().decode()
    p.wait(timeout=120)
    assert "Traceback" not in err and "BrokenPipe" not in err, err


def test_sigterm_after_the_study_is_written_exits_0(tmp_path: Path,
                                                   monkeypatch: pytest.MonkeyPatch) -> None:
    import os
    import signal

    from genevakit.study.runner import StudyResult

    f = tmp_path / "s.toml"
    f.write_text(f'design = "{PAPER.as_posix()}"\n[study]\nkind = "sweep"\n'
                 'compute = ["kinematics"]\n[study.grid]\njunction_angle_deg = [8.0, 12.0]\n')
    original = StudyResult.format
    calls = []

    def format_then_terminated(self: StudyResult) -> str:
        calls.append(1)
        if len(calls) == 2:  # the command's print, after run_study wrote summary.txt
            os.kill(os.getpid(), signal.SIGTERM)
        return original(self)

    monkeypatch.setattr(StudyResult, "format", format_then_terminated)
    previous = signal.getsignal(signal.SIGTERM)
    try:
        assert main(["study", str(f), "--out", str(tmp_path / "o"), "--no-plots",
                     "--no-progress"]) == 0
    finally:
        signal.signal(signal.SIGTERM, previous)
    assert len(calls) == 2 and (tmp_path / "o" / "results.parquet").exists()


def test_a_crossing_exactly_at_the_bracket_end_is_found() -> None:
    # found by the thorough property campaign: the vibration's node search met g = 0 at the
    # end of its bracket and divided by it (ZeroDivisionError in the compiled root search)
    g = Geneva(slots=33, center_distance_mm=10.0, pin_radius_mm=0.6048308807967375,
               clearance_mm=0.30241544039836876, junction_angle_deg=0.0, crank_speed_rpm=49.0,
               synthesis={"entry_order": 1, "junction_order": 0}, entry_gap_mm=0.0,
               dynamics={"wheel_inertia_model": "disc", "tolerance": 1e-4})
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        m = g.simulate("combined").metrics
    assert math.isfinite(m.eps_a_deg_s2) and len(m.impacts) > 1


def test_a_wheel_that_does_not_arrive_is_no_index_motion() -> None:
    # found by the thorough property campaign: a 3-slot wheel, e = 0, 400 rpm, whose pin
    # rattles off the flank and lets go at 21.6 deg (the mouth at 30): the wheel coasted to
    # 3.1 deg short of its place and the run passed every rule
    g = Geneva(slots=3, center_distance_mm=410.0, pin_radius_mm=40.1822061949649,
               clearance_mm=0.0, junction_angle_deg=19.6875, crank_speed_rpm=400.0,
               crank_radius_mm=348.13544649787724,
               synthesis={"entry_order": 2, "junction_order": 2},
               dynamics={"wheel_inertia_model": "disc", "tolerance": 1e-4})
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        res = g.simulate("combined")
    assert abs(math.degrees(res.beta[-1] - g.design.beta0)) > 3.0
    v = g.verdict(dynamics=True)
    assert not v.passed and any("the wheel ends -3.12 deg off its place" in f.message
                                for f in v.failures)
