"""One door: the design's law everywhere, one verdict, one pipeline.

Every consumer -- the files of ``design``, the drawings, the dynamics, the sizing, the brake,
the engagement study, the report, the live designer and the studies -- reaches the design
through its :class:`genevakit.Geneva`, so the combined slot is the law the file chooses and
every pass/fail is the one verdict.
"""

from __future__ import annotations

import csv
import math
import tomllib
import warnings
from pathlib import Path
from typing import Any

import ezdxf
import numpy as np
import pytest
import shapely

from genevakit import Geneva
from genevakit.cli import main
from genevakit.contour import pin_path
from genevakit.errors import DesignError, GenevaWarning, ParameterError

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"
OPTIMAL = EXAMPLES / "paper_optimal.toml"
PACKINGHOUSE = EXAMPLES / "paper_packinghouse.toml"


@pytest.fixture(scope="module")
def optimal() -> Geneva:
    return Geneva.from_file(OPTIMAL)


def _peak_ratio(motion_csv: Path) -> float:
    """Largest |combined eps2| over largest |classic eps2| sampled from motion.csv."""
    with open(motion_csv, newline="") as fh:
        rows = list(csv.DictReader(fh))
    comb = max(abs(float(r["combined_wheel_accel_deg_s2"])) for r in rows)
    classic = max(abs(float(r["classic_wheel_accel_deg_s2"])) for r in rows)
    return comb / classic


# --------------------------------------------------------------------------- the chosen law

def test_the_files_of_design_follow_the_optimised_law(optimal: Geneva, tmp_path: Path) -> None:
    assert main(["design", str(OPTIMAL), "--out", str(tmp_path), "--no-plots"]) == 0
    report = optimal.optimal
    assert report is not None
    classic, septic, opt = (c.peaks["peak_accel"] for c in report.columns)
    # the sampled peak of motion.csv is the optimised law's exact one (not the septic's)
    assert _peak_ratio(tmp_path / "motion.csv") == pytest.approx(opt / classic, rel=1e-4)
    assert opt / classic < 0.95 < 1.1 < septic / classic
    # the contour file is the optimised slot's, and it is not the septic's
    with open(tmp_path / "contour_combined.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    y = np.array([float(r["flank_pos_y_mm"]) for r in rows])
    # (to the file's 10 significant digits)
    assert np.allclose(y, optimal.contours("combined").flank_pos[1] * 1e3, rtol=1e-8, atol=0)
    septic_y = optimal.contours("combined", law="septic").flank_pos[1] * 1e3
    assert np.abs(y - septic_y).max() > 0.01
    import json

    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["law"] == "optimal"
    assert summary["peaks"]["combined"]["eps2_max_rad_s2"] == pytest.approx(
        opt * optimal.design.omega1**2, rel=1e-9)


def test_the_drawn_wheel_is_the_optimised_slot(optimal: Geneva, tmp_path: Path) -> None:
    assert main(["cad", str(OPTIMAL), "--out", str(tmp_path), "--no-animation"]) == 0
    doc = ezdxf.readfile(str(tmp_path / "wheel.dxf"))
    d = optimal.design
    lines = [np.array(list(e.get_points("xy")))
             for e in doc.modelspace().query('LWPOLYLINE[layer=="WHEEL"]')]
    flank = next(p for p in lines if np.all(p[:, 1] > 0) and np.all(p[:, 0] > 0)
                 and np.all(np.abs(np.arctan2(p[:, 1], p[:, 0])) < math.pi / d.slots))
    poly = shapely.LineString(flank)
    alpha = np.linspace(-d.alpha0, -d.alpha_p, 20001)

    def deviation(law: str | None) -> float:
        exact = pin_path(optimal.program("combined", law), alpha).offset(
            d.r + 0.5 * d.e).T * 1e3
        return float(shapely.distance(shapely.points(exact), poly).max())

    assert deviation(None) < 1e-3  # the drawing's chord tolerance, 1 um
    assert deviation("septic") > 0.01


def test_every_consumer_gets_the_law(optimal: Geneva) -> None:
    from genevakit.engagement import SLOTS
    from genevakit.report import build
    from genevakit.study.evaluate import evaluate

    law = optimal.law
    assert law.source.startswith("optimised") and optimal.law_name == "optimal"
    program = optimal.program("combined")
    assert program.law is law
    assert optimal.cad("combined").program is program
    assert optimal.sizing_inputs("combined").program is program
    peak = optimal.peaks("combined").eps2_max_rad_s2
    septic = optimal.peaks("combined", "septic").eps2_max_rad_s2
    res = optimal.simulate("combined", warn=False)
    assert res.metrics.nominal_peak_accel_deg_s2 == pytest.approx(np.degrees(peak), rel=1e-3)
    assert abs(np.degrees(septic) - res.metrics.nominal_peak_accel_deg_s2) > 10.0
    # the brake of the optimised slot's deceleration
    from genevakit.dynamics.anti_backlash import kinematic_brake

    ab = optimal.replace(**{"dynamics.wheel_inertia_kg_m2": 1.0}).anti_backlash("combined")
    kin = kinematic_brake(program, optimal.dynamics_parameters, 1.0)
    assert ab.kinematic.torque_N_m == pytest.approx(kin.torque_N_m, rel=1e-9)
    # the engagement study's Genevas and a study's rows keep the file's law
    assert SLOTS["combined"][0] == "combined"
    assert optimal.replace(clearance_mm=0.05).program("combined").law.source == law.source
    row = evaluate(tomllib.loads(OPTIMAL.read_text()), {}, ("combined",),
                   ("kinematics", "checks"))
    assert row["combined_eps2_max_rad_s2"] == pytest.approx(peak, rel=1e-12)
    # the report and the live designer
    kin_data = build.kinematics(optimal, animation=False)
    assert kin_data["law"] == "optimal"
    assert kin_data["peaks"]["combined"]["eps2_max_rad_s2"] == pytest.approx(peak)


def test_law_names_and_choices() -> None:
    base = tomllib.loads(PACKINGHOUSE.read_text())
    g = Geneva(**base)
    assert g.law_name == "solved"  # the coefficients are only checked
    assert g.program("combined", "septic") is g.program("combined", "solved")
    assert g.program("combined", "given").law.source == "given"
    with pytest.raises(ParameterError, match="law: got 'bogus'"):
        g.program("combined", "bogus")
    # a law's name in place of the kind: the combined slot of that law
    assert g.contours("septic") is g.contours("combined", law="solved")
    assert g.checks("given") is g.checks("combined", "given")
    with pytest.raises(ParameterError, match="kind: got 'bogus'"):
        g.contours("bogus")
    given = Geneva(**{**base, "synthesis": {**base["synthesis"], "law": "given"}})
    assert given.law_name == "given" and given.law.source == "given"
    assert not given.verdict().passed  # the paper's printed coefficients miss the junction
    with pytest.raises(ParameterError, match="satisfy their boundary conditions"):
        given.simulate("combined")  # refused before the run: the slot would jump
    no_coefficients = {k: v for k, v in base["synthesis"].items() if k != "coefficients"}
    with pytest.raises(DesignError, match="synthesis.law"):
        Geneva(**{**base, "synthesis": {**no_coefficients, "law": "given"}})
    with pytest.raises(DesignError, match="synthesis.law"):
        Geneva(**{**base, "synthesis": {**no_coefficients, "law": "optimal"}})
    with pytest.raises(DesignError, match="synthesis.law"):
        Geneva(**{**base, "synthesis": {**no_coefficients, "law": "cubic"}})


def test_an_optimised_junction_angle_is_the_design_s() -> None:
    g = Geneva.from_file(OPTIMAL).replace(**{"synthesis.junction_angle": "optimal",
                                             "synthesis.junction_range_deg": [4.0, 20.0]})
    found = g.optimal_synthesis
    assert found is not None and found.junction is not None
    assert g.design.junction_angle_deg == pytest.approx(found.junction.junction_angle_deg)
    assert g.design.junction_angle_deg != g.file_design.junction_angle_deg == 12.0
    assert g.program("combined").design is g.design
    # the septic stays at the file's junction angle, for comparison
    assert g.program("combined", "septic").design.junction_angle_deg == 12.0


# --------------------------------------------------------------------------- one verdict

@pytest.fixture(scope="module")
def z8(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("z8") / "z8.toml"
    path.write_text(PACKINGHOUSE.read_text().replace("slots = 10", "slots = 8"))
    return path


def test_a_wheel_that_cannot_index_fails(z8: Path, tmp_path: Path,
                                         capsys: pytest.CaptureFixture[str]) -> None:
    """alpha0 = 72, beta0 = 18 on 8 slots: the wheel turns 36 deg per index on a 45 deg pitch.
    Every door says FAIL and why, with both values."""
    g = Geneva.from_file(z8)
    check = g.checks("combined")["index_pitch"]
    assert not check.passed
    assert check.details["index_angle_deg"] == pytest.approx(36.0)
    assert check.details["pitch_deg"] == pytest.approx(45.0)
    assert not g.verdict().passed and "index_pitch" in g.verdict().headline()
    assert main(["design", str(z8)]) == 1
    out = capsys.readouterr().out
    assert "index_pitch" in out and "pitch_deg = 45" in out and "index_angle_deg = 36" in out
    assert main(["cad", str(z8), "--out", str(tmp_path / "cad"), "--no-animation"]) == 1
    assert main(["report", str(z8), "--out", str(tmp_path / "r.html"), "--no-dynamics"]) == 1
    assert "design FAILS" in (tmp_path / "r.html").read_text(encoding="utf-8")


def test_index_pitch_is_round_off_tolerant() -> None:
    base = dict(slots=7, center_distance_mm=200.0, pin_radius_mm=8.0, clearance_mm=0.1,
                junction_angle_deg=10.0, crank_speed_rpm=30.0)
    assert Geneva(**base).checks()["index_pitch"].passed  # beta0 follows z
    assert Geneva(**base, beta0_deg=180.0 / 7).checks()["index_pitch"].passed
    assert not Geneva(**base, beta0_deg=25.714).checks()["index_pitch"].passed


def test_the_verdict_judges_what_was_computed(tmp_path: Path) -> None:
    g = Geneva.from_file(PACKINGHOUSE)
    assert g.verdict().sources == ("slot",)
    v = g.verdict(drawing=True, dynamics=True, sizing=True)
    assert v.sources == ("slot", "drawing", "dynamics", "sizing")
    assert v.passed and {f.source for f in v.findings} == set(v.sources)
    assert not g.verdict("classic").passed  # the classic slot's acceleration jumps at entry
    assert "entry_acceleration" in [f.name for f in g.verdict("classic").failures]
    # a drawing that cannot be made fails the verdict, saying why
    bad = Geneva(slots=12, center_distance_mm=300.0, pin_radius_mm=12.0, clearance_mm=0.3,
                 junction_angle_deg=12.0, crank_speed_rpm=30.0, crank_radius_mm=92.0)
    drawn = bad.verdict(drawing=True)
    assert not drawn.passed
    assert [f.message for f in drawn.failures if f.source == "drawing"][0].startswith(
        "the wheel and driver could not be drawn")
    # a run that is not a valid index motion fails it (the dynamics' trust rules)
    deep = g.replace(**{"dynamics.wheel_inertia_kg_m2": 300.0, "crank_speed_rpm": 120.0})
    assert deep.simulate(warn=False).metrics.max_penetration_mm > 0.1 * 12.0
    assert not deep.verdict(dynamics=True).passed
    assert "sank" in deep.verdict(dynamics=True).failures[0].message
    # a load that keeps the pin on its driving flank is a result (no reversal), not a failure
    held = g.replace(**{"dynamics.resisting_torque_N_m": 500.0,
                        "dynamics.wheel_inertia_kg_m2": 1.0})
    assert not math.isfinite(held.simulate(warn=False).metrics.flank_switch_deg)
    assert held.verdict(dynamics=True).passed
    assert main(["simulate", str(PACKINGHOUSE), "--out", str(tmp_path), "--no-plots"]) == 0


def test_the_study_pass_column_is_the_verdict() -> None:
    from genevakit.study.evaluate import evaluate

    base = tomllib.loads(PACKINGHOUSE.read_text())
    row = evaluate(base, {"slots": 8}, ("combined",), ("kinematics", "checks"))
    assert row["status"] == "ok" and not row["passed"] and not row["combined_passed"]
    assert not row["combined_index_pitch_passed"]
    ok = evaluate(base, {}, ("combined",), ("kinematics", "checks"))
    assert ok["passed"] and ok["combined_passed"]


def test_the_web_badge_is_the_verdict(z8: Path) -> None:
    import json

    from genevakit.web.app import DesignEntry, Designer

    designer = Designer(str(z8))
    key = json.dumps(designer.base.to_dict(), sort_keys=True)
    ans, _ = designer.answer(DesignEntry(designer.base), key)
    assert ans["kin"]["passed"] is False
    assert "index_pitch" in ans["kin"]["verdict"]["headline"]


def test_the_live_designer_makes_the_objective_s_law() -> None:
    import json

    from genevakit.web import state
    from genevakit.web.app import DesignEntry, Designer

    designer = Designer()
    data = state.apply_query(designer.base.to_dict(),
                             [("synthesis.objective", "peak_acceleration")])
    g = Geneva(**data)
    ans, _ = designer.answer(DesignEntry(g), json.dumps(data, sort_keys=True))
    assert ans["kin"]["law"] == "optimal"
    assert ans["kin"]["peaks"]["combined"]["eps2_max_rad_s2"] == pytest.approx(
        g.peaks("combined").eps2_max_rad_s2)
    assert g.peaks("combined").eps2_max_rad_s2 < g.peaks("combined", "septic").eps2_max_rad_s2


def test_defaults_follow_z_unless_the_file_gives_them() -> None:
    from genevakit.web import state

    g = Geneva(**state.DEFAULT_DESIGN)  # the live designer's own base leaves them out
    changed = Geneva(**state.apply_query(g.to_dict(), [("slots", "8")]))
    assert changed.design.beta0_deg == pytest.approx(22.5)
    assert changed.design.alpha0_deg == pytest.approx(67.5)
    assert changed.checks()["index_pitch"].passed
    given = Geneva.from_file(PACKINGHOUSE)  # the paper's file gives alpha0 and beta0
    kept = Geneva(**state.apply_query(given.to_dict(), [("slots", "8")]))
    assert kept.design.beta0_deg == 18.0 and not kept.verdict().passed


# --------------------------------------------------------------------------- one formula

def test_one_rule_for_dotted_key_changes() -> None:
    from genevakit.design_file import apply_changes
    from genevakit.web import state

    base = Geneva.from_file(PACKINGHOUSE).to_dict()
    query = [("clearance_mm", "0.2"), ("synthesis.entry_order", "3"), ("crank_radius_mm", ""),
             ("dynamics.wheel_inertia_kg_m2", "1.5")]
    changes = {"clearance_mm": 0.2, "synthesis.entry_order": 3, "crank_radius_mm": None,
               "dynamics.wheel_inertia_kg_m2": 1.5}
    expected = apply_changes(base, changes)
    assert state.apply_query(base, query) == expected
    assert Geneva(**base).replace(**changes).to_dict() == expected
    assert "crank_radius_mm" not in expected and expected["synthesis"]["entry_order"] == 3


def test_one_record_for_the_pipeline_and_the_studies() -> None:
    from genevakit.study.evaluate import evaluate

    base = tomllib.loads(PACKINGHOUSE.read_text())
    g = Geneva(**base)
    rec = g.metrics("combined").to_dict()
    row = evaluate(base, {}, ("combined",))
    prefixed = {k.removeprefix("combined_"): v for k, v in row.items()
                if k.startswith("combined_") and k not in ("combined_status", "combined_error")}
    assert set(prefixed) == set(rec) - {"kind"}
    for key, value in prefixed.items():
        if isinstance(value, float) and math.isnan(value):
            assert math.isnan(rec[key]), key  # type: ignore[arg-type]
        else:
            assert rec[key] == value, key


def test_the_pin_distance_is_eq_15() -> None:
    g = Geneva.from_file(PACKINGHOUSE)
    d = g.design
    for alpha in (-d.alpha0, -d.alpha_p, 0.0, 0.3):
        # the law of cosines in the triangle wheel centre, crank centre, pin
        assert d.pin_distance(alpha) == pytest.approx(
            math.hypot(d.a - d.b * math.cos(alpha), d.b * math.sin(alpha)), rel=1e-15)
    assert d.entry_radius_mm == pytest.approx(d.pin_distance(d.alpha0) * 1e3, rel=1e-15)


def test_the_pin_in_the_wheel_frame_is_the_contour_s_path() -> None:
    from genevakit.pin_path import pin_in_wheel_frame

    g = Geneva.from_file(PACKINGHOUSE)
    program = g.program("combined")
    d = program.design
    alpha = np.linspace(-d.alpha0, d.alpha0, 401)
    p = pin_in_wheel_frame(d.a, d.b, alpha, program.derivatives(alpha)[0])
    assert np.allclose(p, pin_path(program, alpha).xy[0], rtol=0, atol=1e-12 * d.a)


def test_motion_bounds_bound_a_dense_sampling() -> None:
    from genevakit.peaks import motion_bounds

    for g in (Geneva.from_file(PACKINGHOUSE), Geneva.from_file(OPTIMAL)):
        for kind in ("classic", "combined"):
            program = g.program(kind)
            d = program.design
            der = program.derivatives(np.linspace(-d.alpha0, d.alpha0, 200001))
            b = motion_bounds(program)
            top1, top2 = np.abs(der[1]).max(), np.abs(der[2]).max()
            assert top1 <= b.speed_ratio <= top1 * (1 + 2e-6)
            assert top2 <= b.accel_ratio <= top2 * (1 + 2e-6)


# ----------------------------------------------------------------- a typed, bounded pipeline

def test_no_any_in_the_public_signatures() -> None:
    import inspect

    for name, member in inspect.getmembers(Geneva):
        if name.startswith("_") and name != "__init__":
            continue
        fn = member.fget if isinstance(member, property) else member
        for key, ann in getattr(fn, "__annotations__", {}).items():
            assert "Any" not in str(ann), (name, key, ann)


def test_the_run_cache_is_bounded_and_clearable() -> None:
    from genevakit.geneva import RUN_CACHE_SIZE

    g = Geneva.from_file(PACKINGHOUSE).replace(**{"dynamics.wheel_inertia_kg_m2": 1.0,
                                                  "dynamics.tolerance": 1e-3})
    first = g.simulate("classic", warn=False)
    assert g.simulate("classic", warn=False) is first
    for i in range(RUN_CACHE_SIZE):
        g.simulate("classic", warn=False, brake_torque_N_m=0.1 * (i + 1))
    assert g.simulate("classic", warn=False) is not first  # the oldest went
    again = g.simulate("classic", warn=False)
    g.clear_cache()
    assert g.simulate("classic", warn=False) is not again


def test_warnings_come_again_from_the_cache() -> None:
    # the paper's printed K = 1e8 N/m lets the pin sink deeper than the clearance
    g = Geneva.from_file(PACKINGHOUSE).replace(**{"dynamics.stiffness_N_per_m_n": 1e8,
                                                  "dynamics.tolerance": 1e-3})
    for _ in range(2):
        with pytest.warns(GenevaWarning, match="static penetration"):
            g.simulate("classic")
    with warnings.catch_warnings():
        warnings.simplefilter("error", GenevaWarning)
        g.simulate("classic", warn=False)


def test_writing_never_touches_the_umask(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    import os

    from genevakit.io import write_text

    def forbidden(*args: Any) -> Any:
        raise AssertionError("the process-wide umask must not change")

    monkeypatch.setattr(os, "umask", forbidden)
    path = write_text(tmp_path / "a.txt", "x")
    assert path.read_text() == "x"
    assert not [p for p in tmp_path.iterdir() if p.name != "a.txt"]
