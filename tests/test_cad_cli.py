"""``genevakit cad`` in-process: files, exit codes, [cad] section, error messages."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from genevakit.cli import main
from ttytools import last_line, run_with_tty_stderr

ROOT = Path(__file__).resolve().parents[1]
PAPER = ROOT / "examples" / "paper_packinghouse.toml"
#: coarser tolerances keep the command quick here; the defaults are tested in test_cad_checks
FAST = "\n[cad]\nchord_tolerance_mm = 0.005\ninterference_resolution_mm = 0.02\n"


def design_file(tmp_path: Path, extra: str = FAST) -> Path:
    p = tmp_path / "design.toml"
    p.write_text(PAPER.read_text() + extra)
    return p


def test_cad_writes_everything(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "out"
    rc = main(["cad", str(design_file(tmp_path)), "--out", str(out), "--frames", "3"])
    text = capsys.readouterr().out
    assert rc == 0, text
    assert "all checks passed" in text and "interference, pin to wheel" in text
    names = {p.name for p in out.iterdir() if not p.name.startswith(".")}
    assert {"wheel.dxf", "driver.dxf", "assembly.dxf", "wheel.svg", "driver.svg",
            "assembly.svg", "index.gif", "checks.json"} == names
    summary = json.loads((out / "checks.json").read_text())
    assert summary["checks"]["passed"] is True
    assert summary["model"]["parameters"]["chord_tolerance_mm"] == 0.005
    assert summary["wheel_mass_properties"]["polar_moment_kg_m2"] > 0
    assert "index.gif" in summary["files"]


def test_cad_failing_check_exit_1(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    # the printed b = 92 mm with a straight slot: the pin strikes the flank at entry
    out = tmp_path / "out"
    rc = main(["cad", str(design_file(tmp_path)), "--out", str(out), "--design", "classic",
               "--no-animation"])
    text = capsys.readouterr().out
    assert rc == 1
    assert "FAIL" in text and "SOME CHECKS FAILED" in text
    assert not (out / "index.gif").exists() and (out / "wheel.dxf").exists()
    assert json.loads((out / "checks.json").read_text())["checks"]["passed"] is False


@pytest.mark.parametrize("extra, message", [
    ("\n[cad]\nthikness_mm = 3\n", "cad.thikness_mm"),
    ("\n[cad]\nthickness_mm = -3\n", "cad.thickness_mm"),
    ("\n[cad]\nlocking_disc_radius_mm = 200.0\n", "locking_disc_radius_mm"),
])
def test_cad_bad_parameters_exit_2(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                   extra: str, message: str) -> None:
    rc = main(["cad", str(design_file(tmp_path, extra)), "--out", str(tmp_path / "o")])
    err = capsys.readouterr().err
    assert rc == 2
    assert message in err and err.count("\n") == 1  # one line


def test_cad_missing_file_and_bad_option(tmp_path: Path,
                                         capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["cad", str(tmp_path / "nope.toml")]) == 2
    assert "cannot read" in capsys.readouterr().err
    assert main(["cad", str(PAPER), "--design", "curved"]) == 2
    assert main(["cad", str(PAPER), "--frames", "1", "--out", str(tmp_path)]) == 2


def test_cad_help(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["cad", "--help"]) == 0
    assert "--no-animation" in capsys.readouterr().out


def test_cad_step_without_kernel(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    pytest.importorskip("genevakit.cad.step_export")
    from genevakit.cad.step_export import kernel_available

    if kernel_available():
        pytest.skip("a CAD kernel is installed; tested in test_cad_step")
    rc = main(["cad", str(design_file(tmp_path)), "--out", str(tmp_path / "o"), "--step"])
    assert rc == 2
    assert "cadquery-ocp" in capsys.readouterr().err



def test_cad_progress_on_a_terminal_only(tmp_path: Path) -> None:
    import os
    import subprocess
    import sys

    f = design_file(tmp_path)
    args = ["cad", str(f), "--frames", "3", "--stl", "--out"]
    rc, out, tty = run_with_tty_stderr([*args, str(tmp_path / "a")])
    assert rc == 0, out + tty
    # every phase named on the terminal, in the order it ran
    names = ["outline", "checks", "locking play", "DXF", "SVG", "GIF", "STL", "checks.json"]
    at = [tty.find(f", {n}]") for n in names]
    assert -1 not in at and at == sorted(at), tty
    # the final line stays: all 8 phases done, a full bar
    last = last_line(tty)
    assert "100%" in last and "8/8" in last and ", done]" in last, last
    # piped: nothing at all on stderr
    piped = subprocess.run([sys.executable, "-m", "genevakit.cli", *args, str(tmp_path / "b")],
                           capture_output=True, text=True,
                           env={**os.environ, "MPLBACKEND": "Agg"})
    assert piped.returncode == 0 and piped.stderr == ""
    assert "%|" not in piped.stdout and piped.stdout.splitlines()[-1] == out.splitlines()[-1]
