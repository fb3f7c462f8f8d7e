"""``genevakit simulate`` and ``genevakit compare`` in-process; files only in tmp_path."""

from __future__ import annotations

import csv
import json
import os
import shutil
from pathlib import Path

import numpy as np
import pytest

from genevakit.cli import main
from genevakit.dynamics.problem import EXIT_OVERRUN_DEG

EXAMPLES = os.path.join(os.path.dirname(__file__), os.pardir, "examples")
PAPER = os.path.join(EXAMPLES, "paper_packinghouse.toml")
STANDARD = os.path.join(EXAMPLES, "paper_standard.toml")
REQUIRED = ["time_s", "crank_angle_deg", "wheel_angle_deg", "wheel_speed_deg_s",
            "wheel_accel_deg_s2", "flank", "penetration_mm", "normal_force_N",
            "friction_force_N", "slip_speed_m_s"]


def test_simulate_writes_csv_json_plots(tmp_path, capsys):
    # the classic slot's verdict fails (its acceleration jumps at entry): exit 1, files written
    assert main(["simulate", STANDARD, "--design", "classic", "--out", str(tmp_path)]) == 1
    captured = capsys.readouterr()
    out = captured.out
    assert out.count("J = ") == 1 and "wheel's outline" in out
    assert "design FAILS (classic slot; slot checks, dynamics): entry_acceleration" \
        in captured.err
    csv_path = tmp_path / "paper_standard_classic_dynamics.csv"
    with open(csv_path, newline="") as fh:
        rows = list(csv.reader(fh))
    header = rows[0]
    assert header[:len(REQUIRED)] == REQUIRED
    data = np.array(rows[1:], dtype=float)
    assert data.shape[0] > 100
    col = {n: data[:, i] for i, n in enumerate(header)}
    assert col["crank_angle_deg"][0] == pytest.approx(-72.0)
    # the run goes on past the mouth while the pin rolls over the mouth corner
    assert 72.0 < col["crank_angle_deg"][-1] <= 72.0 + EXIT_OVERRUN_DEG
    assert np.all(np.diff(col["time_s"]) > 0)
    assert set(np.unique(col["flank"])) <= {-1.0, 0.0, 1.0}
    metrics = json.loads((tmp_path / "paper_standard_classic_metrics.json").read_text())
    assert {"eps_a_deg_s2", "eps_b_deg_s2", "eps_c_deg_s2", "eps_d_deg_s2"} <= set(
        metrics["metrics"])
    assert metrics["setup"]["wheel_inertia_origin"].startswith("default")
    for name in ("accel", "force"):
        png = tmp_path / f"paper_standard_classic_{name}.png"
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_compare_prints_table2(tmp_path, capsys):
    assert main(["compare", PAPER, "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "Table 2 [deg/s²]" in out
    for row in ("eps_a (entry)", "eps_b (exit)", "eps_c (reversal)", "eps_d"):
        assert row in out
    data = json.loads((tmp_path / "paper_packinghouse_compare.json").read_text())
    assert set(data["table2_deg_s2"]) == {"classic", "combined"}
    assert (tmp_path / "paper_packinghouse_compare.png").stat().st_size > 1000


def test_dynamics_section_is_validated(tmp_path, capsys):
    bad = tmp_path / "bad.toml"
    bad.write_text(Path(STANDARD).read_text() + "\n[dynamics]\nstifness_N_per_m_n = 1e11\n")
    assert main(["simulate", str(bad), "--out", str(tmp_path), "--no-plots"]) == 2
    err = capsys.readouterr().err
    assert "dynamics.stifness_N_per_m_n" in err and err.count("\n") == 1


def test_dynamics_section_is_used(tmp_path, capsys):
    f = tmp_path / "given_j.toml"
    f.write_text(Path(STANDARD).read_text()
                 + "\n[dynamics]\nwheel_inertia_kg_m2 = 2.5\nmu_static = 0.2\n")
    assert main(["simulate", str(f), "--out", str(tmp_path), "--no-plots"]) == 0
    out = capsys.readouterr().out
    assert "J = 2.5 kg m^2" in out and "given" in out


def test_soft_contact_warns_on_stderr(tmp_path, capsys):
    f = tmp_path / "soft.toml"
    f.write_text(Path(STANDARD).read_text() + "\n[dynamics]\nstiffness_N_per_m_n = 1e9\n")
    assert main(["simulate", str(f), "--out", str(tmp_path), "--no-plots"]) == 0
    assert "warning: static penetration" in capsys.readouterr().err


def test_given_paper_coefficients_are_rejected(tmp_path, capsys):
    assert main(["compare", PAPER, "--law", "given", "--out", str(tmp_path),
                 "--no-plots"]) == 2
    # refused before any run: the given law misses its boundary conditions
    assert "satisfy their boundary conditions" in capsys.readouterr().err


def test_missing_file_and_bad_choice(tmp_path, capsys):
    assert main(["simulate", str(tmp_path / "none.toml"), "--out", str(tmp_path)]) == 2
    assert main(["simulate", STANDARD, "--design", "straight"]) == 2


def test_not_converging_exits_2(tmp_path, capsys):
    f = tmp_path / "tight.toml"
    f.write_text(Path(STANDARD).read_text() + "\n[dynamics]\nmax_steps = 20\n")
    assert main(["simulate", str(f), "--out", str(tmp_path), "--no-plots"]) == 2
    assert "max_steps" in capsys.readouterr().err


def test_ctrl_c_is_clean(tmp_path, capsys, monkeypatch):
    from genevakit import progress

    def interrupt(self, fraction):
        raise KeyboardInterrupt

    monkeypatch.setattr(progress.Progress, "__call__", interrupt)
    shutil.copy(STANDARD, tmp_path / "d.toml")
    assert main(["simulate", str(tmp_path / "d.toml"), "--out", str(tmp_path / "o")]) == 130
    assert "interrupted" in capsys.readouterr().err
    assert not any((tmp_path / "o").glob("*.csv"))  # nothing half-written


def _angular_units(columns: list[str]) -> set[str]:
    """The angular units of column names: the ending after the quantity (deg, deg_s, rad_s2...)."""
    import re

    return {m.group(1) for c in columns if (m := re.search(r"_((?:deg|rad)(?:_s\d?)?)$", c))}


def test_dynamics_csv_in_degrees_throughout(tmp_path, capsys):
    import pandas as pd

    assert main(["simulate", STANDARD, "--out", str(tmp_path), "--no-plots"]) == 0
    out = capsys.readouterr().out
    assert "rad/s" not in out and "residual speed" in out  # the printout in degrees too
    df = pd.read_csv(tmp_path / "paper_standard_combined_dynamics.csv")
    assert _angular_units(list(df.columns)) == {"deg", "deg_s", "deg_s2", "deg_s3"}
    # the speed is the angle's derivative in the same family: deg/s of deg over s (a column
    # in rad/s would be 57.3 times smaller)
    slope = np.gradient(df["wheel_angle_deg"], df["time_s"])
    peak = df["wheel_speed_deg_s"].abs().max()
    assert np.max(np.abs(slope - df["wheel_speed_deg_s"])) < 1e-2 * peak
    # the metrics file describes exactly the CSV's columns
    metrics = json.loads((tmp_path / "paper_standard_combined_metrics.json").read_text())
    assert list(metrics["columns"]) == list(df.columns)


def test_compare_one_unit_per_quantity(tmp_path, capsys):
    optimal = os.path.join(EXAMPLES, "paper_optimal.toml")  # three columns: two tables
    assert main(["compare", optimal, "--out", str(tmp_path), "--no-plots"]) == 0
    out = capsys.readouterr().out
    speeds = [line for line in out.splitlines() if line.startswith("entry impact speed")]
    assert len(speeds) == 2 and all("mm/s" in line for line in speeds)
    # the same number in both tables (the combined column), so the same unit
    first = float(speeds[0].split()[4])
    second = float(speeds[1].split()[5])
    assert first == pytest.approx(second, rel=1e-3)
    assert " m/s" not in out and "rad/s" not in out  # deg/s, mm/s throughout


def test_simulate_states_the_inertia_once(tmp_path, capsys):
    f = tmp_path / "load.toml"
    f.write_text(Path(STANDARD).read_text() + "\n[dynamics]\nload_inertia_kg_m2 = 0.5\n")
    assert main(["simulate", str(f), "--out", str(tmp_path), "--no-plots"]) == 0
    out = capsys.readouterr().out
    assert out.count("J = ") == 1 and out.count("0.5 kg m²") == 1
    assert main(["simulate", STANDARD, "--out", str(tmp_path / "b"), "--no-plots"]) == 0
    out = capsys.readouterr().out
    assert out.count("J = ") == 1 and "load" not in out  # no load: no second inertia
