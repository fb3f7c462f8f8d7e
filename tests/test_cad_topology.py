"""The outline's compiled topology guard (genevakit.topology) against shapely.

- ``polyline_is_simple`` gives shapely's (GEOS's) ``LineString.is_simple`` verdict on random
  polylines of both kinds (simple and crossing), on closed ones and on the special cases a
  sweep can get wrong: touching at a vertex, folding back, repeated vertices, a closed ring
  that touches itself, collinear overlaps;
- the vertices of one pitch (``pitch_chain_points``) are those of its primitives sampled one by
  one by the geometry classes (``Arc.points``; the -y half as the mirrored, reversed
  primitives), and the wheel's verdict is shapely's on them, for a simple outline and for one
  whose flanks cross.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from shapely.geometry import LineString

from genevakit import Geneva
from genevakit.cad.geometry import Polyline
from genevakit.cad.wheel import _pitch
from genevakit.topology import polyline_is_simple

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "paper_packinghouse.toml"


def _shapely(points: np.ndarray) -> bool:
    return bool(LineString(points).is_simple)


@pytest.mark.parametrize("seed", range(6))
def test_random_polylines_as_shapely(seed: int) -> None:
    # random walks: short ones are mostly simple, long ones mostly cross; both kinds occur,
    # and the verdict is GEOS's for each (random coordinates: no touches to within rounding)
    rng = np.random.default_rng(seed)
    verdicts = []
    for n in (3, 4, 5, 8, 12, 20, 40, 80, 200):
        for _ in range(25):
            steps = rng.normal(size=(n, 2)) * rng.uniform(0.1, 3.0, size=(n, 1))
            steps[:, 0] += rng.uniform(-1.0, 3.0)  # a drift: long simple walks too
            pts = np.ascontiguousarray(np.cumsum(steps, axis=0))
            want = _shapely(pts)
            assert bool(polyline_is_simple(pts)) == want, (seed, n, pts.tolist())
            verdicts.append(want)
    assert any(verdicts) and not all(verdicts)


@pytest.mark.parametrize("seed", range(3))
def test_random_closed_polylines_as_shapely(seed: int) -> None:
    # closed walks (first vertex repeated at the end): rings, simple or not
    rng = np.random.default_rng(100 + seed)
    verdicts = []
    for n in (3, 4, 6, 10, 30):
        for _ in range(40):
            t = np.sort(rng.uniform(0.0, 2.0 * np.pi, n))
            r = rng.uniform(0.2, 1.0, n) if rng.uniform() < 0.5 else rng.uniform(0.9, 1.0, n)
            pts = np.column_stack([r * np.cos(t), r * np.sin(t)])
            if rng.uniform() < 0.4:  # shuffled: mostly crossing
                pts = pts[rng.permutation(n)]
            pts = np.ascontiguousarray(np.vstack([pts, pts[:1]]))
            want = _shapely(pts)
            assert bool(polyline_is_simple(pts)) == want, (seed, n, pts.tolist())
            verdicts.append(want)
    assert any(verdicts) and not all(verdicts)


@pytest.mark.parametrize("points", [
    [(0, 0), (1, 0)],  # one segment
    [(0, 0), (1, 0), (1, 1), (0, 1)],  # an open square
    [(0, 0), (1, 0), (1, 1), (0, 1), (0, 0)],  # a closed square: a ring
    [(0, 0), (1, 1), (1, 0), (0, 1)],  # a Z that crosses itself
    [(0, 0), (1, 1), (1, 0), (0, 1), (0, 0)],  # a bow tie
    [(0, 0), (2, 0), (1, 0)],  # folds back onto itself
    [(0, 0), (2, 0), (3, 0)],  # collinear, straight on
    [(0, 0), (1, 0), (1, 0), (2, 1)],  # a repeated vertex
    [(0, 0), (2, 0), (2, 1), (1, 0)],  # ends on its own first segment (a touch)
    [(1, 0), (2, 0), (2, 1), (0, 1), (1, 0)],  # closed, but through an earlier vertex
    [(0, 0), (2, 0), (2, 2), (1, 2), (1, 0), (1, -1)],  # passes through a vertex
    [(0, 0), (3, 0), (3, 1), (1, 1), (1, 0), (2, 0)],  # a collinear overlap, not consecutive
    [(0, 0), (1, 0), (0, 0)],  # there and back
    [(0, 0), (1, 0), (1, 1), (0, 1), (0, 0), (0, -1)],  # closes a loop, then goes on
])
def test_special_cases_as_shapely(points: list[tuple[float, float]]) -> None:
    pts = np.ascontiguousarray(np.array(points, dtype=float))
    assert bool(polyline_is_simple(pts)) == _shapely(pts), points


def _sampled_one_by_one(pitch, tol: float) -> np.ndarray:
    """The pitch's vertices from its primitives, each sampled by its own class: the -y half
    as the mirrored and reversed primitives, then the +y half, then the arcs."""
    lower = [it.mirrored_y().reversed() for it in pitch.half[::-1]]
    chain = [*lower, *pitch.half, pitch.rims[0], pitch.lock_arc, pitch.rims[1]]
    pts = [(it.array if isinstance(it, Polyline) else it.points(tol))[:-1] for it in chain]
    return np.concatenate([*pts, np.array([chain[-1].end])])


@pytest.mark.parametrize("kind", ["classic", "combined"])
@pytest.mark.parametrize("changes", [{}, {"entry_gap_mm": 0.0}, {"cad.outer_radius_mm": 300.0},
                                     {"cad.outer_radius_mm": 280.0},
                                     {"cad.slot_bottom_radius_mm": 4.0}],
                         ids=["default", "compensated", "larger rim", "trimmed rim",
                              "flat bottom"])
def test_pitch_vertices_and_verdict(kind: str, changes: dict) -> None:
    g = Geneva.from_file(EXAMPLE)
    g = g.replace(**changes) if changes else g
    prog = g.program(kind)
    prm = g.cad_parameters.resolve(prog.design)
    for flank_tol in (0.0, None):  # the Lobatto points of the integrals, the drawing's chords
        pitch = _pitch(prog.design, prog, prm, flank_tol)
        for tol in (0.01, 0.001):
            got = pitch.chain_points(tol)
            want = _sampled_one_by_one(pitch, tol)
            # the mirrored arcs are sampled from the other end: equal to rounding
            assert got.shape == want.shape
            assert np.allclose(got, want, rtol=0.0, atol=1e-9)
            assert pitch.is_simple(tol) == _shapely(want) is True


def test_crossing_flanks_are_caught_as_shapely() -> None:
    # b = 92 mm on 12 slots, e = 0.3 mm: the flanks cross (the report's failing example)
    g = Geneva(slots=12, center_distance_mm=300.0, pin_radius_mm=12.0, clearance_mm=0.3,
               junction_angle_deg=12.0, crank_speed_rpm=30.0, crank_radius_mm=92.0)
    prog = g.program("combined")
    prm = g.cad_parameters.resolve(prog.design)
    pitch = _pitch(prog.design, prog, prm, 0.0)
    pts = pitch.chain_points(0.01)
    assert _shapely(pts) is False
    assert pitch.is_simple(0.01) is False
