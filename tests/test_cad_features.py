"""Manufacturability: slits and whiskers (opening / closing), the relief without folds, one
check report for slot and drawing checks, no coincident entities on the DXF CAM layers."""

from __future__ import annotations

import dataclasses
import functools
import math
from pathlib import Path

import ezdxf
import numpy as np
import pytest
import shapely
from shapely.geometry import Polygon, box

from genevakit import checks as slot_checks
from genevakit.cad import driver as driver_mod
from genevakit.cad import dxf_export
from genevakit.cad.checks import feature_checks
from genevakit.cad.features import narrow_features, overlay_pieces, pieces
from genevakit.cad.model import CadModel, build_model
from genevakit.cad.parameters import CadParameters
from genevakit.design_file import load_design_file
from genevakit.errors import ParameterError
from genevakit.program import make_program
from test_cad_wheel import COARSE

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = sorted(p for p in (ROOT / "examples").glob("*.toml")  # design files, not studies
                  if not p.name.startswith("study_"))
CAM_LAYERS = ("WHEEL", "DRIVER", "CRANK", "PIN")


@functools.cache
def example_model(path: Path, kind: str) -> CadModel:
    return build_model(load_design_file(path).design, kind, COARSE)


def turns_deg(poly: Polygon) -> np.ndarray:
    """Turning angle at every vertex of the exterior ring (degenerate edges dropped). [deg]"""
    p = np.asarray(poly.exterior.coords)[:-1]
    d = np.diff(np.vstack([p, p[:1]]), axis=0)
    d = d[np.hypot(d[:, 0], d[:, 1]) > 1e-9]
    ang = np.arctan2(d[:, 1], d[:, 0])
    return np.degrees((np.roll(ang, -1) - ang + np.pi) % (2 * np.pi) - np.pi)


# --- the check on constructed outlines ---------------------------------------------------------
SQUARE = box(0.0, 0.0, 20.0, 20.0)


@pytest.mark.parametrize("width", [0.5, 0.9, 0.05])
def test_constructed_slit_and_whisker_fail(width: float) -> None:
    slit = SQUARE.difference(box(5.0, 15.0, 5.0 + width, 20.1))  # 5 mm deep
    whisker = SQUARE.union(box(10.0, 20.0, 10.0 + width, 25.0))  # 5 mm long
    for poly, kind in ((slit, "slit"), (whisker, "whisker")):
        rep = narrow_features(poly, 1.0)
        assert not rep.passed and rep.worst is not None and rep.worst.kind == kind
        # the cutter's envelope dips into the mouth by r - sqrt(r^2 - w^2/4), r = d/2
        dip = 0.5 - math.sqrt(0.25 - 0.25 * width ** 2)
        assert rep.depth_mm == pytest.approx(5.0 - dip, abs=0.03)  # buffers: chords
        assert rep.worst.width_mm == pytest.approx(width, rel=0.02)
        x = 5.0 + 0.5 * width if kind == "slit" else 10.0 + 0.5 * width
        assert rep.worst.x_mm == pytest.approx(x, abs=1e-6)
    # wider than the cutter: a slot and a tab, not features
    assert narrow_features(SQUARE.difference(box(5.0, 15.0, 6.2, 20.1)), 1.0).passed
    assert narrow_features(SQUARE.union(box(10.0, 20.0, 11.2, 25.0)), 1.0).passed


def test_the_issues_fold_shape_fails() -> None:
    # a slit 0..0.46 mm wide under a whisker 0..0.38 mm wide, 12.7 mm long, as in the relief
    # tips: a Z-shaped fold that keeps the ring simple
    x = np.linspace(0.0, 12.7, 50)
    a = -0.46 * x / 12.7  # slit floor
    c = 0.38 * (1.0 - x / 12.7)  # whisker top
    ring = np.concatenate([[[-5.0, -5.0], [20.0, -5.0], [20.0, 1.0], [12.7, 1.0]],
                           np.column_stack([x, c])[::-1][1:], np.column_stack([x, 0 * x])[1:],
                           np.column_stack([x, a])[::-1], [[-5.0, 1.0]]])
    poly = Polygon(ring)
    assert poly.is_valid  # "closed and simple" passes it
    rep = narrow_features(poly, 1.0)
    assert not rep.passed and rep.depth_mm > 10.0


def test_corners_are_not_features_closed_form() -> None:
    # depth of a corner of angle phi: d/2 (1/sin(phi/2) - 1), cutter d = 1 mm
    r = 0.5
    ell = SQUARE.difference(box(10.0, 10.0, 21.0, 21.0))  # one 90 deg inner corner
    rep = narrow_features(ell, 1.0)
    assert rep.passed and rep.inner_corners == 1
    assert rep.inner_corner_deviation_mm == pytest.approx(r * (math.sqrt(2) - 1), abs=1e-3)
    for phi_deg, ok in ((60.0, True), (45.0, True), (30.0, False)):
        phi = math.radians(phi_deg)
        tip = Polygon([(0.0, 0.0), (20.0, 20 * math.tan(phi / 2)), (20.0, -20 * math.tan(phi / 2))])
        rep = narrow_features(tip, 1.0)
        assert rep.depth_mm == pytest.approx(r * (1 / math.sin(phi / 2) - 1), rel=2e-3)
        assert rep.passed is ok
        t = math.tan(phi / 2)
        v = SQUARE.difference(Polygon([(10.0, 15.0), (10.0 - 10 * t, 25.0),
                                       (10.0 + 10 * t, 25.0)]))  # V notch of angle phi
        rep = narrow_features(v, 1.0)
        assert rep.depth_mm == pytest.approx(r * (1 / math.sin(phi / 2) - 1), rel=2e-3)
        assert rep.passed is ok


def test_thin_part_and_small_hole() -> None:
    strip = box(0.0, 0.0, 30.0, 0.6)  # thinner than the cutter everywhere: removed entirely
    rep = narrow_features(strip, 1.0)
    assert not rep.passed and rep.unreachable == 1 and rep.depth_mm >= 30.0
    hole = SQUARE.difference(shapely.Point(10.0, 10.0).buffer(0.3))  # the closing fills it
    rep = narrow_features(hole, 1.0)
    assert not rep.passed and rep.unreachable == 1
    assert rep.depth_mm == pytest.approx(math.pi * 0.3, rel=0.01)  # half its perimeter
    assert narrow_features(SQUARE.difference(shapely.Point(10.0, 10.0).buffer(0.6)), 1.0).passed


@pytest.mark.parametrize("part", ["wheel", "disc"])
def test_fast_pieces_match_the_overlay(part: str) -> None:
    m = example_model(EXAMPLES[0], "combined")
    poly = (m.wheel.part if part == "wheel" else m.driver.disc).polygon()
    from genevakit.cad.features import closing, opening
    whiskers, slits = overlay_pieces(poly, 1.0)
    fast_w = pieces(poly, opening(poly, 1.0), 1.0)
    fast_s = pieces(poly, closing(poly, 1.0), 1.0)
    for ref, fast in ((whiskers, fast_w), (slits, fast_s)):
        big = sorted(g.area for g in ref if g.area > 1e-4)
        got = sorted(Polygon(r).area for r, _ in fast if Polygon(r).area > 1e-4)
        assert len(got) == len(big)
        # the fast pieces end their bridges where the reference outline comes within EPS_MM
        # of the part's, the overlay where they cross: slivers of ~0.016 mm^2 differ by a few
        # 1e-3 of their area
        assert np.allclose(got, big, rtol=5e-3, atol=1e-7)


# --- the relief ------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def folded_driver() -> CadModel:
    """The paper's combined driver as drawn before the fix (no thin material removed)."""
    mp = pytest.MonkeyPatch()
    mp.setattr(driver_mod, "_without_whiskers", lambda disc, cutter_mm: disc)
    try:
        return build_model(load_design_file(EXAMPLES[0]).design, "combined", COARSE)
    finally:
        mp.undo()


def test_relief_fold_before_the_fix_fails_the_check(folded_driver: CadModel) -> None:
    poly = folded_driver.driver.disc.polygon()
    assert poly.is_valid
    assert np.abs(turns_deg(poly)).max() > 170.0  # the outline reverses at the relief tips
    rep = narrow_features(poly, 1.0)
    assert not rep.passed and rep.worst is not None
    assert 11.5 <= rep.depth_mm <= 14.0  # ~12.7 mm long
    assert 0.3 <= rep.worst.width_mm <= 0.5
    r = math.hypot(rep.worst.x_mm, rep.worst.y_mm)
    th = abs(math.degrees(math.atan2(rep.worst.y_mm, rep.worst.x_mm)))
    assert 72.5 <= r <= 74.0 and 48.0 <= th <= 62.0
    check = {c.name: c for c in feature_checks(folded_driver)}
    assert not check["locking_disc: no slit or whisker below 1 mm"].passed


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.stem)
@pytest.mark.parametrize("kind", ["classic", "combined"])
def test_example_outlines_have_no_narrow_features(path: Path, kind: str) -> None:
    m = example_model(path, kind)
    for c in feature_checks(m):
        assert c.passed, c
    disc = m.driver.disc.polygon()
    assert disc.is_valid and np.abs(turns_deg(disc)).max() < 120.0  # no fold at the tips
    # the fixed disc lies inside the folded one's disc circle and only lost material
    assert disc.area < math.pi * m.driver.locking_disc_radius_mm ** 2


def test_larger_cutter_reaches_the_relief() -> None:
    d = load_design_file(EXAMPLES[0]).design
    m = build_model(d, "combined", dataclasses.replace(COARSE, min_feature_mm=3.0))
    rep = narrow_features(m.driver.disc.polygon(), 3.0)
    assert rep.passed
    c = {x.name: x for x in feature_checks(m)}["locking_disc: no slit or whisker below 3 mm"]
    assert c.passed and c.limit == 3.0


def test_min_feature_parameter_validated() -> None:
    assert CadParameters().min_feature_mm == 1.0
    assert CadParameters.from_section({"min_feature_mm": 2}).min_feature_mm == 2.0
    for bad in (0.0, -1.0, 0.01, 60.0, float("nan"), "1", True):
        with pytest.raises(ParameterError, match="min_feature_mm"):
            CadParameters(min_feature_mm=bad)  # type: ignore[arg-type]
    with pytest.raises(ParameterError, match="cad.min_feature_mm"):
        CadParameters.from_section({"min_feature_mm": 0})


# --- one check report ------------------------------------------------------------------------
def test_cad_checks_return_the_slot_report_type() -> None:
    from genevakit.cad.checks import run_checks

    m = example_model(EXAMPLES[0], "combined")
    rep = run_checks(m)
    assert type(rep) is slot_checks.CheckReport
    assert rep.title == "combined contour: wheel and driver" and rep.kind == "combined"
    assert set(rep.traces) == {"pin", "disc", "pin_slot"}
    assert "traces" not in repr(rep) and len(repr(rep)) < 20_000
    text = rep.format()
    assert text.splitlines()[0] == "checks (combined contour: wheel and driver)"
    assert rep.table() == text and "all checks passed" in text
    d = rep.to_dict()
    assert set(d["traces"]) == {"pin", "disc"} and d["traces"]["pin"]["samples"] > 100
    assert rep.get("interference, pin to wheel") is rep["interference, pin to wheel"]
    assert rep.results == rep.checks
    # the slot checks: same type, default title, no traces
    slot = slot_checks.run_checks(make_program(m.design, "combined"))
    assert slot.traces == {} and "traces" not in slot.to_dict()
    assert slot.format().splitlines()[0] == "checks (combined slot)"
    bad = dataclasses.replace(slot, checks=(*slot.checks, slot_checks.check(
        "demo", 2.0, "mm", 1.0, "<=", "a failing check", details={"x_mm": 1.5})))
    out = bad.format()
    assert "FAIL  demo" in out and "at x_mm = 1.5" in out and "SOME CHECKS FAILED" in out


# --- DXF: no coincident entities on the CAM layers ------------------------------------------
def coincident_entities(path: Path, tol: float = 1e-5, min_overlap_mm: float = 0.5
                        ) -> list[tuple[str, str, float]]:
    """Pairs of entities on the CAM layers that share a stretch longer than min_overlap_mm
    (read back with ezdxf, arcs sampled within tol / 5; touching end points and tangent
    neighbours, which stay within tol for sqrt(2 R tol) < 0.1 mm, do not count)."""
    doc = ezdxf.readfile(str(path))
    names, lines = [], []
    for e in doc.modelspace():
        if e.dxf.layer in CAM_LAYERS:
            pts = dxf_export._entity_points(e, 0.2 * tol)
            if pts is not None:
                names.append(f"{e.dxf.layer}:{e.dxftype()}")
                lines.append(shapely.LineString(pts))
    arr = np.asarray(lines, dtype=object)
    pairs = shapely.STRtree(arr).query(arr, predicate="dwithin", distance=tol)
    out = []
    for i, j in pairs.T:
        if i < j:
            overlap = arr[i].intersection(arr[j].buffer(tol, quad_segs=1)).length
            if overlap > min_overlap_mm:
                out.append((names[i], names[j], float(overlap)))
    return out


def test_coincidence_detector_sees_a_duplicate(tmp_path: Path) -> None:
    doc = ezdxf.new()
    msp = doc.modelspace()
    msp.add_circle((0, 0), 5.0, dxfattribs={"layer": "DRIVER"})
    msp.add_arc((0, 0), 5.0, 10.0, 40.0, dxfattribs={"layer": "CRANK"})
    msp.add_line((5, 0), (9, 0), dxfattribs={"layer": "WHEEL"})  # touches the circle only
    doc.saveas(tmp_path / "dup.dxf")
    found = coincident_entities(tmp_path / "dup.dxf")
    assert len(found) == 1 and found[0][2] == pytest.approx(5.0 * math.radians(30), rel=1e-3)


@pytest.mark.parametrize("kind", ["classic", "combined"])
def test_cam_files_have_no_coincident_entities(tmp_path: Path, kind: str) -> None:
    m = example_model(EXAMPLES[0], kind)
    wheel = dxf_export.write_wheel_dxf(m, tmp_path / "wheel.dxf")
    driver = dxf_export.write_driver_dxf(m, tmp_path / "driver.dxf")
    assert coincident_entities(wheel) == []
    assert coincident_entities(driver) == []
    # every driver part is still there, once, where driver_layout says
    at = dxf_export.driver_layout(m)
    [crank] = dxf_export.read_outlines(driver, "CRANK", 1e-3)
    ref = m.driver.crank.transformed(0.0, at["crank"]).polygon()
    assert crank.symmetric_difference(ref).area <= 2 * m.resolved.chord_tolerance_mm * crank.length
    [pin] = dxf_export.read_outlines(driver, "PIN", 1e-3)
    assert pin.centroid.x == pytest.approx(at["pin"][0] + m.driver.crank_radius_mm, abs=1e-6)
