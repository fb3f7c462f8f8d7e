"""The outline's mass properties per primitive (Green's theorem along lines and arcs) against
closed forms of plates with holes and against shapely's polygon of the same outline.

Sources: the polar moment of a disc, pi R^4 / 2, of a w x h rectangle about its centre,
w h (w^2 + h^2) / 12, and the parallel-axis theorem; shapely's polygon at a 1e-5 mm chord
tolerance, integrated by the polygon formula (``polygon_mass_properties``): an inscribed
polygon of sagitta s cuts off a relative (4/3) s / R of a disc's area and (8/3) s / R of its
J, so it agrees to 3 s / R of the largest circle (3e-7 at 1e-5 mm on 100 mm).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from shapely.geometry import Polygon

from genevakit.cad.geometry import Line, Part, Profile, circle, invariant_pair
from genevakit.cad.massprops import part_mass_properties, polygon_mass_properties


def _rectangle_hole(cx: float, cy: float, w: float, h: float, turn: float) -> Profile:
    """A w x h rectangle centred at (cx, cy), turned by ``turn`` about its centre, clockwise
    (a hole). [mm, rad]"""
    c, s = math.cos(turn), math.sin(turn)
    corners = [(cx + c * x - s * y, cy + s * x + c * y)
               for x, y in ((-w / 2, -h / 2), (-w / 2, h / 2), (w / 2, h / 2), (w / 2, -h / 2))]
    return Profile(tuple(Line(corners[k], corners[(k + 1) % 4]) for k in range(4)))


def _invariant_sums(part: Part) -> tuple[float, float]:
    """[A, J] by the rotation-invariant forms of each primitive (what the wheel sums)."""
    a = j = 0.0
    for prof in part.profiles():
        for it in prof.items:
            da, dj = invariant_pair(it)
            a += da
            j += dj
    return a, j


@pytest.mark.parametrize("n, radius, hole, pitch_radius", [(1, 100.0, 10.0, 0.0),
                                                           (4, 100.0, 10.0, 50.0),
                                                           (7, 150.0, 12.5, 95.0),
                                                           (12, 300.0, 20.0, 240.0)])
def test_disc_with_round_holes(n: int, radius: float, hole: float, pitch_radius: float) -> None:
    holes = tuple(Profile((circle((pitch_radius * math.cos(2 * math.pi * k / n + 0.3),
                                   pitch_radius * math.sin(2 * math.pi * k / n + 0.3)),
                                  hole, clockwise=True),)) for k in range(n))
    part = Part("plate", Profile((circle((0.0, 0.0), radius),)), holes)
    area = math.pi * (radius**2 - n * hole**2)
    polar = math.pi * radius**4 / 2 - n * (math.pi * hole**4 / 2
                                           + math.pi * hole**2 * pitch_radius**2)
    a, j = _invariant_sums(part)
    assert a == pytest.approx(area, rel=1e-13)
    assert j == pytest.approx(polar, rel=1e-13)
    mp = part_mass_properties(part, 1.0, 1.0)  # J [kg m^2] = 1e-15 J [mm^4] at 1 mm, 1 kg/m^3
    assert mp.area_m2 * 1e6 == pytest.approx(area, rel=1e-13)
    assert mp.polar_moment_kg_m2 * 1e15 == pytest.approx(polar, rel=1e-13)
    fine = polygon_mass_properties(part.polygon(1e-5), 1.0, 1.0)
    assert fine.polar_moment_kg_m2 * 1e15 == pytest.approx(polar, rel=3e-5 / radius)


@pytest.mark.parametrize("holes", [[(0.0, 0.0, 40.0, 20.0, 0.0)],
                                   [(50.0, 10.0, 30.0, 12.0, 0.4), (-40.0, -35.0, 15.0, 25.0, 1.1),
                                    (-10.0, 60.0, 22.0, 8.0, -0.7)]])
def test_disc_minus_rectangles(holes: list[tuple[float, ...]]) -> None:
    radius = 100.0
    part = Part("plate", Profile((circle((0.0, 0.0), radius),)),
                tuple(_rectangle_hole(*h) for h in holes))
    area = math.pi * radius**2 - sum(w * h for _, _, w, h, _ in holes)
    polar = math.pi * radius**4 / 2 - sum(w * h * (w * w + h * h) / 12 + w * h * (x * x + y * y)
                                          for x, y, w, h, _ in holes)
    a, j = _invariant_sums(part)
    assert a == pytest.approx(area, rel=1e-13)
    assert j == pytest.approx(polar, rel=1e-13)
    mp = part_mass_properties(part, 1.0, 1.0)
    assert mp.polar_moment_kg_m2 * 1e15 == pytest.approx(polar, rel=1e-13)
    # shapely's own polygon of the outline (rectangles exact, the disc at 1e-5 mm chords)
    disc = Polygon(part.outer.points(1e-5))
    poly = Polygon(disc.exterior.coords,
                   [np.asarray(p.points(1.0)) for p in part.holes])
    assert poly.is_valid and poly.area == pytest.approx(area, rel=1.5e-5 / radius)
    fine = polygon_mass_properties(poly, 1.0, 1.0)
    assert fine.polar_moment_kg_m2 * 1e15 == pytest.approx(polar, rel=3e-5 / radius)


@pytest.mark.parametrize("kind", ["classic", "combined"])
def test_the_wheels_j_against_shapely_polygons_of_its_outline(kind: str) -> None:
    # the J the dynamics uses (one pitch, exact primitives, the flank by quadrature) against
    # shapely's polygon of the whole drawn wheel at ever finer chords: each chord of sagitta
    # s moves (2/3) s times its length of area (the concave locking arcs' and the bore's add
    # material, the rim's remove it), a relative ~2e-5 of J at s = 1e-3 mm here; the
    # difference shrinks in proportion to s (within 0.05 s / mm), and shapely's own area
    # agrees likewise
    import dataclasses

    from genevakit import Geneva
    from genevakit.cad.wheel import build_wheel, wheel_integrals

    g = Geneva.from_file(Path(__file__).resolve().parents[1] / "examples"
                         / "paper_packinghouse.toml")
    prog = g.program(kind)
    prm = g.cad_parameters.resolve(prog.design)
    area, polar = wheel_integrals(prog.design, prog, prm)
    errors = []
    for tol in (1e-2, 1e-3, 1e-4):
        part = build_wheel(prog.design, prog, dataclasses.replace(prm, chord_tolerance_mm=tol)).part
        poly = part.polygon()
        assert poly.is_valid
        fine = polygon_mass_properties(poly, 1.0, 1.0)
        error = abs(fine.polar_moment_kg_m2 * 1e15 / polar - 1.0)
        assert error < 0.05 * tol
        assert poly.area == pytest.approx(area, rel=0.05 * tol)
        errors.append(error)
    assert errors[2] < errors[1] / 5.0 < errors[0] / 25.0
