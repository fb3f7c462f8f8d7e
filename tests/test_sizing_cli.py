"""``genevakit size``: files, keys, exit codes; the design-file tables of the sizing."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from genevakit.cli import main
from genevakit.design_file import parse_design
from genevakit.errors import ParameterError

PAPER = Path(__file__).resolve().parents[1] / "examples" / "paper_packinghouse.toml"
ISSUE_KEYS = ("peak_crank_torque_N_m", "rms_crank_torque_N_m", "peak_input_power_W",
              "mean_input_power_W", "energy_per_index_J", "peak_hertz_pressure_MPa",
              "peak_hertz_pressure_dynamic_MPa", "pin_bending_stress_MPa",
              "peak_wheel_bearing_load_N", "peak_crank_bearing_load_N",
              "wear_depth_per_million_cycles_um")


def _with_tables(tmp_path: Path, extra: str) -> Path:
    f = tmp_path / "d.toml"
    f.write_text(PAPER.read_text() + "\n" + extra)
    return f


def test_size_writes_json_and_plots(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    f = _with_tables(tmp_path, "[sizing]\nholding_torque_N_m = 20.0\n"
                               "[drive]\ngear_ratio = 20.0\nefficiency = 0.9\n"
                               "motor_inertia_kg_m2 = 1e-4\nrated_torque_N_m = 1.0\n"
                               "peak_torque_N_m = 3.0\nrated_speed_rpm = 3000.0\n")
    out = tmp_path / "out"
    assert main(["size", str(f), "--out", str(out)]) == 0
    data = json.loads((out / "sizing.json").read_text())
    for k in ISSUE_KEYS:
        assert isinstance(data[k], float), k
        assert isinstance(data["classic_" + k], float), k
    assert data["motor_speed_rpm"] == pytest.approx(600.0)
    assert data["locking_arc_force_N"] > 0
    names = {c["name"] for c in data["checks"]}
    assert {"contact_pressure", "pin_bending_dynamic", "locking_arc_pressure",
            "motor_peak_torque", "inertia_ratio"} <= names
    for name in ("torque", "pressure", "wear", "bearings"):
        assert (out / f"sizing_{name}.png").read_bytes()[:4] == b"\x89PNG"
    text = capsys.readouterr().out
    assert "PASS  contact_pressure" in text


def test_failing_check_exits_1(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    f = _with_tables(tmp_path, "[materials]\nallowable_contact_pressure_MPa = 10.0\n"
                               "[sizing]\ndynamic = false\n")
    assert main(["size", str(f)]) == 1
    assert "FAIL  contact_pressure" in capsys.readouterr().out


@pytest.mark.parametrize(("table", "message"), [
    ("[materials]\nyoungs_modulus = 1.0\n", "materials.youngs_modulus"),
    ("[drive]\nefficiency = 1.5\n", "drive.efficiency"),
    ("[sizing]\nroller_bearing = \"needle\"\n", "sizing.roller_bearing"),
])
def test_bad_tables_exit_2(tmp_path: Path, capsys: pytest.CaptureFixture[str], table: str,
                           message: str) -> None:
    f = _with_tables(tmp_path, table)
    assert main(["size", str(f)]) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1
    assert main(["design", str(f)]) == 2  # the design file itself is rejected


def test_tables_are_validated_on_parse() -> None:
    base = {"slots": 6, "center_distance_mm": 100.0, "pin_radius_mm": 5.0,
            "clearance_mm": 0.1, "junction_angle_deg": 10.0, "crank_speed_rpm": 20.0}
    df = parse_design({**base, "materials": {"wheel_hardness_HV": 600.0}})
    assert df.section("materials") == {"wheel_hardness_HV": 600.0}
    with pytest.raises(ParameterError, match="expected a number"):
        parse_design({**base, "sizing": {"life_cycles": "many"}})


def test_requirements_cli(tmp_path: Path) -> None:
    req = tmp_path / "req.toml"
    req.write_text("slots = 6\ncenter_distance_mm = 150.0\ncycle_rate_per_min = 40.0\n"
                   "load_inertia_kg_m2 = 0.2\n")
    out = tmp_path / "o"
    assert main(["size", str(req), "--requirements", "--out", str(out), "--no-plots"]) in (0, 1)
    assert (out / "design.toml").exists() and (out / "sizing.json").exists()
    assert main(["design", str(out / "design.toml")]) == 0


def test_api_with_a_roller_pin() -> None:
    """Geneva(...).size() with a roller pin: no friction, an ISO 281 life."""
    from genevakit import Geneva
    from genevakit.design_file import load_design
    from genevakit.errors import DesignError

    design = load_design(PAPER)
    r = Geneva.from_design(design, dynamics={"roller_pin": True},
                           sizing={"roller_load_rating_N": 5e3, "life_cycles": 1e7}
                           ).size(("combined",))
    d = r.to_dict()
    assert d["roller_l10_index_cycles"] > 0 and d["roller_l10_dynamic_index_cycles"] > 0
    assert d["roller_equivalent_load_dynamic_N"] <= d["peak_normal_force_dynamic_N"]
    ks = r.primary
    assert not ks.kinetostatic.load.friction_force.any()
    assert {c.name for c in ks.checks} >= {"roller_life", "roller_life_dynamic"}
    with pytest.raises(DesignError, match="a known key"):
        Geneva.from_design(design, dynamcs={"roller_pin": True})


DRIVE = ("[sizing]\nholding_torque_N_m = 20.0\n[drive]\ngear_ratio = 20.0\nefficiency = 0.9\n"
         "motor_inertia_kg_m2 = 1e-4\nrated_torque_N_m = 1.0\npeak_torque_N_m = 3.0\n"
         "rated_speed_rpm = 3000.0\n")
CHECK_LINE = re.compile(r"^  (PASS|FAIL)  (\S+)\s+(\S+) (.+?)  limit (<=|>=) (\S+) (.+?)\s+"
                        r"margin (\S+) (.+?)\s+(\S+) % used  (.*)$")


def _parse_table(text: str) -> tuple[dict[str, list[tuple[str, str, list[str]]]],
                                     dict[str, list[re.Match[str]]]]:
    """The size table read back by its columns: concern -> figure rows (quantity, unit,
    values) and concern -> check lines (regex matches)."""
    lines = text.splitlines()
    head = next(i for i, x in enumerate(lines) if x.startswith("concern / quantity"))
    ucol = lines[head].index("unit")
    figures: dict[str, list[tuple[str, str, list[str]]]] = {}
    checks: dict[str, list[re.Match[str]]] = {}
    concern = ""
    for line in lines[head + 1:]:
        if line.startswith("sizing checks"):
            break
        if not line.startswith(" "):
            concern = line
            figures[concern], checks[concern] = [], []
        elif (m := CHECK_LINE.match(line)) is not None:
            checks[concern].append(m)
        else:
            figures[concern].append((line[:ucol].strip(), line[ucol:ucol + 8].strip(),
                                     line[ucol + 8:].split()))
    return figures, checks


def test_size_table_by_concern_with_units_limits_and_margins(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    f = _with_tables(tmp_path, DRIVE)
    assert main(["size", str(f), "--json"]) == 0
    data = json.loads(capsys.readouterr().out)  # stdout is the JSON document alone
    assert main(["size", str(f)]) == 0
    text = capsys.readouterr().out
    figures, checks = _parse_table(text)
    assert list(figures) == ["inputs", "crank torque", "motor", "contact (Hertz)", "pin",
                             "bearings", "wear"]
    units = {"kg m²", "mm", "GPa", "N m", "W", "J", "rpm", "N", "MPa", "µm", "h", ""}
    for concern, rows in figures.items():
        for label, unit, values in rows:
            assert "_" not in label and unit in units, (concern, label, unit)
            assert len(values) in (2, 4), (label, values)  # combined (and classic) columns
    by_label = {label: (unit, values) for rows in figures.values() for label, unit, values in rows}

    def number(s: str) -> float:
        return float(s.replace("e", "E"))

    # the figures are the JSON's to 4 significant figures, in the row's unit
    unit, v = by_label["peak Hertz pressure pin/flank"]
    assert unit == "MPa"
    assert number(v[0]) == pytest.approx(data["peak_hertz_pressure_MPa"], rel=5e-4)
    assert number(v[3]) == pytest.approx(data["classic_peak_hertz_pressure_dynamic_MPa"],
                                         rel=5e-4)
    unit, v = by_label["peak crank torque"]
    assert unit == "N m" and number(v[1]) == pytest.approx(
        data["peak_crank_torque_dynamic_N_m"], rel=5e-4)
    # every check once, under its concern, in the unit of that concern's figures, with
    # margin = limit - value (<=) or value - limit (>=) and used = value / limit
    shown = {m.group(2): (concern, m) for concern, ms in checks.items() for m in ms}
    assert set(shown) == {c["name"] for c in data["checks"]}
    expect = {"contact_pressure": ("contact (Hertz)", "MPa", 1.0),
              "pin_bending": ("pin", "MPa", 1.0), "pin_shear": ("pin", "MPa", 1.0),
              "wear": ("wear", "µm", 1e3), "motor_peak_torque": ("motor", "N m", 1.0)}
    for c in data["checks"]:
        concern, m = shown[c["name"]]
        value, vunit, rel, limit, lunit, margin, munit = (
            m.group(3), m.group(4), m.group(5), m.group(6), m.group(7), m.group(8), m.group(9))
        assert vunit.strip() == lunit.strip() == munit.strip()
        assert m.group(1) == ("PASS" if c["passed"] else "FAIL") and rel == c["relation"]
        base = c["name"].removesuffix("_dynamic")
        if base in expect:
            want_concern, want_unit, factor = expect[base]
            assert concern == want_concern and vunit.strip() == want_unit
            assert any(u == want_unit for _, u, _ in figures[concern])  # one unit per quantity
            assert number(value) == pytest.approx(c["value"] * factor, rel=5e-4)
        gap = number(limit) - number(value) if rel == "<=" else number(value) - number(limit)
        assert number(margin) == pytest.approx(gap, rel=2e-3, abs=2e-3 * number(limit))
        assert number(m.group(10)) == pytest.approx(100 * number(value) / number(limit),
                                                    rel=5e-3)
    assert "sizing checks (combined slot): PASS" in text
    # the JSON: every flat figure key, the checks with their margins, the verdict
    assert data["verdict"]["passed"] is True and "peak_motor_torque_N_m" in data
    assert all("margin" in c and "used" in c for c in data["checks"])


def test_size_json_is_sizing_json(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    f = _with_tables(tmp_path, "[sizing]\ndynamic = false\n")
    out = tmp_path / "o"
    assert main(["size", str(f), "--out", str(out), "--no-plots", "--json"]) == 0
    printed = json.loads(capsys.readouterr().out)
    assert printed == json.loads((out / "sizing.json").read_text())
