"""The command line, in-process: exit codes, messages, files."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from genevakit import __version__
from genevakit.cli import COMMANDS, main

ROOT = Path(__file__).resolve().parents[1]
PAPER = str(ROOT / "examples" / "paper_packinghouse.toml")
OPTIMAL = str(ROOT / "examples" / "paper_optimal.toml")


def test_version(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["--version"]) == 0
    assert __version__ in capsys.readouterr().out


@pytest.mark.parametrize("argv", [["--help"]] + [[c, "--help"] for c in COMMANDS])
def test_help(argv: list[str], capsys: pytest.CaptureFixture[str]) -> None:
    assert main(argv) == 0
    assert "usage" in capsys.readouterr().out


def test_design_writes_outputs(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "out"
    assert main(["design", PAPER, "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert "boundary conditions VIOLATED" in text  # the paper's printed coefficients
    assert "all boundary conditions hold" in text  # ours
    names = {p.name for p in out.iterdir()}
    assert {"summary.json", "contour_combined.csv", "contour_classic.csv", "motion.csv",
            "motion.png", "contour_combined.png", "contour_classic.png"} <= names
    summary = json.loads((out / "summary.json").read_text())
    assert summary["passed"] is True
    assert summary["synthesis"]["max_residual"] <= 1e-10
    assert summary["peaks"]["combined"]["eps2_entry_rad_s2"] == 0.0
    header = (out / "contour_combined.csv").read_text().splitlines()[0]
    assert "flank_pos_x_mm" in header and "entry_path_y_mm" in header
    assert (out / "motion.png").read_bytes()[:4] == b"\x89PNG"
    # motion.csv: one angular unit family, the unit in each column's name; read back by pandas
    import numpy as np
    import pandas as pd

    motion = pd.read_csv(out / "motion.csv")
    assert not [c for c in motion.columns if "_rad" in c]
    for kind in ("classic", "combined"):
        assert {f"{kind}_wheel_{q}" for q in ("angle_deg", "speed_deg_s", "accel_deg_s2",
                                              "jerk_deg_s3")} <= set(motion.columns)
        # each is the time derivative of the one before, in the same family (a rad/s column
        # would be 57.3 times smaller than the slope of deg over s)
        for a, b in (("angle_deg", "speed_deg_s"), ("speed_deg_s", "accel_deg_s2")):
            slope = np.gradient(motion[f"{kind}_wheel_{a}"], motion["time_s"])
            col = motion[f"{kind}_wheel_{b}"]
            assert np.max(np.abs(slope - col)) < 2e-2 * col.abs().max(), (kind, b)


def test_design_progress_on_a_terminal_only(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                            capsys: pytest.CaptureFixture[str]) -> None:
    import io
    import sys

    from genevakit.commands import design

    class Terminal(io.StringIO):
        def isatty(self) -> bool:
            return True

    assert main(["design", OPTIMAL, "--out", str(tmp_path / "a")]) == 0
    assert capsys.readouterr().err == ""  # not a terminal: no bar
    term = Terminal()
    monkeypatch.setattr(design, "PROGRESS_DELAY_S", 0.0)  # shown from the start
    monkeypatch.setattr(sys, "stderr", term)
    assert main(["design", OPTIMAL, "--out", str(tmp_path / "b")]) == 0
    shown = term.getvalue()
    names = ["summary.json", "contour CSV", "motion.csv", "motion.png", "contour PNG",
             "optimal PNG"]
    at = [shown.find(f", {n}]") for n in names]
    assert -1 not in at and at == sorted(at), shown
    last = [x for x in shown.replace("\n", "\r").split("\r") if x.strip()][-1]
    assert "6/6" in last and ", done]" in last


def test_failing_design_exits_1(tmp_path: Path) -> None:
    f = tmp_path / "z3.toml"
    f.write_text("slots = 3\ncenter_distance_mm = 100\npin_radius_mm = 5\nclearance_mm = 0.05\n"
                 "junction_angle_deg = 0\ncrank_speed_rpm = 60\n")
    assert main(["design", str(f), "--no-plots"]) == 1


@pytest.mark.parametrize("content, fragment", [
    (None, "cannot read design file"),
    ("slots = 2\ncenter_distance_mm = 100\npin_radius_mm = 5\nclearance_mm = 0.05\n"
     "junction_angle_deg = 0\ncrank_speed_rpm = 60\n", "slots: got 2, expected an integer >= 3"),
    ("slots = [\n", "not valid TOML"),
])
def test_bad_input_one_line_exit_2(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                   content: str | None, fragment: str) -> None:
    f = tmp_path / "bad.toml"
    if content is not None:
        f.write_text(content)
    out = tmp_path / "out"
    assert main(["design", str(f), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert fragment in err and "Traceback" not in err
    assert len(err.strip().splitlines()) == 1
    assert not out.exists()  # nothing written on bad input


def test_unknown_command_and_option(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["frobnicate"]) == 2
    assert main(["design"]) == 2  # missing FILE
    assert main([]) == 2


def test_out_is_a_file(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    f = tmp_path / "taken"
    f.write_text("")
    assert main(["design", PAPER, "--out", str(f), "--no-plots"]) == 2
    assert "not a directory" in capsys.readouterr().err


def test_laws_table(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["laws"]) == 0
    text = capsys.readouterr().out
    for fragment in ("1.875", "6.283", "inf"):
        assert fragment in text


def test_design_prints_the_peaks_in_degrees_like_its_files(tmp_path: Path,
                                                           capsys: pytest.CaptureFixture[str]
                                                           ) -> None:
    """The printed peaks use the degree units of motion.csv and Table 2 (deg/s, deg/s²,
    deg/s³): each equals summary.json's SI value x 180/pi to the 4 figures shown; no "-0" and
    no "^" in the printed text."""
    import math
    import re

    assert main(["design", PAPER, "--out", str(tmp_path), "--no-plots"]) == 0
    text = capsys.readouterr().out
    peaks = json.loads((tmp_path / "summary.json").read_text())["peaks"]
    keys = {"omega2 max": "omega2_max_rad_s", "eps2 max": "eps2_max_rad_s2",
            "jerk max": "jerk_max_rad_s3", "eps2 at entry": "eps2_entry_rad_s2"}
    for label, key in keys.items():
        m = re.search(rf"^  {label} \[(deg/s[²³]?)\]\s+(\S+)\s+(\S+)\s+\S+$", text, re.M)
        assert m, label
        for kind, shown in zip(("classic", "combined"), m.group(2, 3), strict=True):
            assert float(shown) == pytest.approx(math.degrees(peaks[kind][key]), rel=6e-4,
                                                 abs=1e-9), (label, kind)
    assert " -0 " not in text and "^" not in text.split("peaks", 1)[1].split("checks", 1)[0]
