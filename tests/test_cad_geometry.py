"""Primitives, adaptive sampling and mass properties against closed forms."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from shapely.geometry import Point

from genevakit.cad.geometry import Arc, Line, Part, Profile, circle
from genevakit.cad.massprops import from_integrals, part_mass_properties, polygon_mass_properties
from genevakit.cad.sampling import chord_errors, sample_curve
from genevakit.errors import ParameterError

# Green's theorem on exact arcs is accurate to rounding: relative 1e-12 leaves room for the
# sums over a few dozen Gauss-Legendre pieces.
RTOL_EXACT = 1e-12


def disc(r: float, center: tuple[float, float] = (0.0, 0.0)) -> Part:
    return Part("disc", Profile((circle(center, r),)))


def ring(r_out: float, r_in: float) -> Part:
    return Part("ring", Profile((circle((0.0, 0.0), r_out),)),
                (Profile((circle((0.0, 0.0), r_in, clockwise=True),)),))


def test_disc_closed_forms() -> None:
    r, t, rho = 50.0, 10.0, 7850.0  # mm, mm, kg/m^3
    mp = part_mass_properties(disc(r), t, rho)
    area = math.pi * (r * 1e-3) ** 2
    mass = rho * area * t * 1e-3
    assert mp.area_m2 == pytest.approx(area, rel=RTOL_EXACT)
    assert mp.mass_kg == pytest.approx(mass, rel=RTOL_EXACT)
    assert mp.polar_moment_kg_m2 == pytest.approx(0.5 * mass * (r * 1e-3) ** 2, rel=RTOL_EXACT)
    assert np.hypot(*mp.centroid_m) < 1e-15


def test_ring_closed_forms() -> None:
    r1, r2 = 80.0, 30.0
    mp = part_mass_properties(ring(r1, r2), 20.0, 2700.0)
    mass = 2700.0 * math.pi * (r1**2 - r2**2) * 1e-6 * 20e-3
    assert mp.mass_kg == pytest.approx(mass, rel=RTOL_EXACT)
    j = 0.5 * mass * (r1**2 + r2**2) * 1e-6
    assert mp.polar_moment_kg_m2 == pytest.approx(j, rel=RTOL_EXACT)


def test_offset_disc_parallel_axis() -> None:
    r, cx, cy = 10.0, 30.0, -40.0
    mp = part_mass_properties(disc(r, (cx, cy)), 5.0, 1000.0)
    assert mp.centroid_m == pytest.approx((cx * 1e-3, cy * 1e-3), rel=1e-12)
    jg = 0.5 * mp.mass_kg * (r * 1e-3) ** 2
    assert mp.polar_moment_centroid_kg_m2 == pytest.approx(jg, rel=1e-10)
    assert mp.polar_moment_kg_m2 == pytest.approx(jg + mp.mass_kg * 2.5e-3, rel=1e-10)


def test_polygon_formula_matches_exact_within_chord_error() -> None:
    # an inscribed polygon loses at most perimeter * chord error of area
    part = ring(80.0, 30.0)
    tol = 1e-3
    poly = part.polygon(tol)
    exact = part_mass_properties(part, 1.0, 1.0)
    approx = polygon_mass_properties(poly, 1.0, 1.0)
    per = 2 * math.pi * 110.0
    assert abs(exact.area_m2 - approx.area_m2) * 1e6 <= per * tol
    assert poly.area == pytest.approx(approx.area_m2 * 1e6, rel=1e-12)


def test_mixed_profile_square_with_round_end() -> None:
    # a 20 x 10 rectangle closed by a half circle of radius 5 on its right side (a "D")
    items = (Line((0.0, -5.0), (20.0, -5.0)), Arc((20.0, 0.0), 5.0, -math.pi / 2, math.pi),
             Line((20.0, 5.0), (0.0, 5.0)), Line((0.0, 5.0), (0.0, -5.0)))
    p = Profile(items)
    assert p.closure_error() < 1e-12
    a, sx, sy, ixx, iyy = p.integrals()
    assert a == pytest.approx(200.0 + 12.5 * math.pi, rel=RTOL_EXACT)
    assert sy == pytest.approx(0.0, abs=1e-9)
    # first moment: rectangle 200 * 10 + half disc 12.5 pi * (20 + 4 r / (3 pi))
    assert sx == pytest.approx(2000.0 + 12.5 * math.pi * 20.0 + 12.5 * 4 * 5 / 3, rel=1e-12)


def test_mass_properties_reject_nonsense() -> None:
    with pytest.raises(ParameterError):
        from_integrals([-1.0, 0, 0, 0, 0], 1.0, 1.0)
    with pytest.raises(ParameterError):
        from_integrals([1.0, 0, 0, 0, 0], 0.0, 1.0)


def test_arc_sampling_sagitta_below_tolerance() -> None:
    arc = Arc((1.0, 2.0), 80.0, 0.3, -2.0)
    for tol in (1e-3, 1e-4):
        p = arc.points(tol)
        mid = 0.5 * (p[:-1] + p[1:])
        sagitta = 80.0 - np.hypot(mid[:, 0] - 1.0, mid[:, 1] - 2.0)
        assert sagitta.max() <= tol
        assert np.allclose(np.hypot(p[:, 0] - 1.0, p[:, 1] - 2.0), 80.0, rtol=0, atol=1e-12)


def test_sample_curve_chord_error_remeasured() -> None:
    # an ellipse quarter: curvature varies; re-measure with 63 probes per chord
    def fn(t: np.ndarray) -> np.ndarray:
        return np.column_stack([100.0 * np.cos(t), 30.0 * np.sin(t)])

    tol = 1e-3
    t, p, err = sample_curve(fn, 0.0, math.pi / 2, tol)
    assert err <= 0.5 * tol
    assert chord_errors(fn, t, p, probes=63).max() <= tol


def test_polygon_of_disc_contains_its_centre() -> None:
    assert disc(3.0).polygon().contains(Point(0.0, 0.0))


def test_invariant_integrals_closed_forms() -> None:
    """The rotation-invariant [A, J] of arcs and chords in closed form, against a full offset
    circle (A = pi R^2, J = pi R^4 / 2 + pi R^2 |c|^2, parallel axis), against Gauss-Legendre
    quadrature of the 1-forms on arbitrary arcs, and the z-fold sum of a rotated chain."""
    from genevakit.cad.geometry import invariant_integrals

    r, c = 7.0, (3.0, -5.0)
    a, j = invariant_integrals(circle(c, r))
    assert a == pytest.approx(math.pi * r * r, rel=RTOL_EXACT)
    assert j == pytest.approx(0.5 * math.pi * r**4 + math.pi * r * r * (c[0]**2 + c[1]**2),
                              rel=RTOL_EXACT)
    x, w = np.polynomial.legendre.leggauss(60)
    rng = np.random.default_rng(7)
    for _ in range(20):
        cx, cy, rr = rng.uniform(-50, 50), rng.uniform(-50, 50), rng.uniform(0.5, 40)
        t0, sweep = rng.uniform(-4, 4), rng.uniform(-2 * math.pi, 2 * math.pi)
        t = t0 + 0.5 * sweep * (x + 1.0)
        px, py = cx + rr * np.cos(t), cy + rr * np.sin(t)
        form = (px * rr * np.cos(t) + py * rr * np.sin(t)) * 0.5 * sweep * w
        ref = [0.5 * form.sum(), 0.25 * ((px * px + py * py) * form).sum()]
        got = invariant_integrals(Arc((cx, cy), rr, t0, sweep))
        scale = [abs(form).sum(), (abs(form) * (px * px + py * py)).sum()]
        assert abs(got[0] - ref[0]) <= 1e-13 * scale[0]
        assert abs(got[1] - ref[1]) <= 1e-13 * scale[1]
    # a square of side s centred at the origin as four rotated copies of one edge
    s = 4.0
    edge = Line((s / 2, -s / 2), (s / 2, s / 2))
    a1, j1 = 4 * invariant_integrals(edge)
    assert a1 == pytest.approx(s * s, rel=RTOL_EXACT)
    assert j1 == pytest.approx(s**4 / 6.0, rel=RTOL_EXACT)


@settings(deadline=None, max_examples=60)
@given(cx=st.floats(-50, 50), cy=st.floats(-50, 50), r=st.floats(0.5, 80),
       start=st.floats(-7, 7), sweep=st.floats(-6.28, 6.28).filter(lambda s: abs(s) > 1e-3),
       px=st.floats(-150, 150), py=st.floats(-150, 150))
def test_distance_to_an_arc_and_a_line(cx, cy, r, start, sweep, px, py):
    # geometry.distance_to, exact, against shapely's distance to the primitive (the arc
    # sampled to a sagitta of 0.1 micrometre: the chords are off the arc by that at most)
    import shapely
    from shapely.geometry import LineString

    from genevakit.cad.geometry import Arc, Line, Polyline, distance_to

    arc = Arc((cx, cy), r, start, sweep)
    line = Line(arc.start, arc.end)
    poly = Polyline.from_array(arc.points(0.05))
    for item, tol in ((arc, 1e-4), (line, 1.0), (poly, 1.0)):
        pts = item.points(tol) if item is not arc else arc.points(1e-7)
        ref = float(shapely.distance(shapely.Point(px, py), LineString(pts)))
        got = distance_to(item, (px, py))
        assert abs(got - ref) <= (1.1e-7 if item is arc else 1e-9)


@settings(deadline=None, max_examples=80)
@given(cx=st.floats(1.0, 200.0), cy=st.floats(-60.0, 60.0), r=st.floats(0.5, 40.0),
       start=st.floats(-7, 7), sweep=st.floats(-6.28, 6.28).filter(lambda s: abs(s) > 1e-3))
def test_largest_polar_angle_of_an_arc_against_dense_samples(cx, cy, r, start, sweep):
    # the slot-merging check's exact largest polar angle (ends, or where the ray from the
    # origin touches the circle) against 200001 points of the arc: never below the samples'
    # maximum, above it by no more than the samples' spacing can hide
    from genevakit.cad.wheel import _max_polar_angle

    if math.hypot(cx, cy) <= r + 0.1:  # the slot's primitives keep the origin outside
        return
    arc = Arc((cx, cy), r, start, sweep)
    t = start + sweep * np.linspace(0.0, 1.0, 200001)
    ref = float(np.arctan2(cy + r * np.sin(t), cx + r * np.cos(t)).max())
    got = _max_polar_angle(arc)
    assert ref - 1e-12 <= got <= ref + (abs(sweep) / 200000) ** 2 * r / math.hypot(cx, cy)


def test_polyline_vertices_equality_and_a_read_only_copy() -> None:
    from genevakit.cad.geometry import Polyline

    p = np.array([[0.0, 0.0], [1.0, 0.5], [2.0, 2.0]])
    a = Polyline.from_array(p, 1e-4, "flank")
    p[1, 1] = 9.0  # the polyline keeps its own copy
    assert a.vertices == ((0.0, 0.0), (1.0, 0.5), (2.0, 2.0))
    assert a.start == (0.0, 0.0) and a.end == (2.0, 2.0)
    assert all(type(v) is float for xy in a.vertices for v in xy)
    with pytest.raises(ValueError):
        a.array[0, 0] = 1.0
    b = Polyline.from_array(a.vertices, 1e-4, "flank")
    assert a == b and hash(a) == hash(b) and len({a, b}) == 1
    assert a != Polyline.from_array(a.vertices, 1e-4, "other")
    assert a.reversed().reversed() == a and a.mirrored_y().mirrored_y() == a
    from genevakit.cad.geometry import GeometryError

    with pytest.raises(GeometryError, match="shape"):
        Polyline.from_array(np.zeros((1, 2)))

