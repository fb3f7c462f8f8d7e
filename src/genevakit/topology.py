r"""The outline's topology guard in one compiled pass: the vertices of a chain of lines, arcs
and a sampled curve, and whether that polyline is simple.

The wheel's mass properties come from the exact primitives (:mod:`genevakit.cad.geometry`,
:func:`genevakit.cad.wheel.wheel_integrals`); what they need from a polyline is only the
guarantee that the outline does not cross itself. :func:`pitch_is_simple` samples one pitch
of the wheel (its +y slot half, mirrored for the -y half, then the rim and locking arcs) as
:meth:`genevakit.cad.geometry.Arc.points` does, and tests the polyline for a
self-intersection as shapely's ``LineString.is_simple`` (GEOS) does: no two segments meet
except consecutive ones at their shared vertex, the last meeting the first where the line is
closed; consecutive repeated vertices are dropped first, and two consecutive segments that
fold back onto each other overlap.

The test is a sweep over the segments in the order of their smallest x: each is compared
only with the segments whose x range begins inside its own, bounding boxes first, then the
sign of the orientation determinants

.. math:: o(p, q, r) = (q_x - p_x)(r_y - p_y) - (q_y - p_y)(r_x - p_x),

two segments meeting when each one's end points are not strictly on one side of the other
(a zero determinant with the point inside the segment's box: a touch). The determinants are
plain floating point, not the adaptive exact arithmetic of GEOS: a verdict can differ only for
segments that touch to within rounding.

A chain is given as rows of six numbers per primitive (a float array, the kernels' type):
``[0, x0, y0, x1, y1, 0]`` a line [mm], ``[1, cx, cy, R, t0, sweep]`` an arc [mm, rad],
``[2, i0, i1, 0, 0, 0]`` the vertices i0 to i1 - 1 of the sampled curve passed beside the
rows [mm].
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from ._kernels import A2, F, njit  # the AOT module or numba's JIT: see _kernels

#: Row codes of a chain's primitives.
LINE, ARC, CURVE = 0.0, 1.0, 2.0


@njit(cache=True)
def _arc_segments(radius: float, sweep: float, tol: float) -> int:
    """Number of chords of an arc whose sagitta stays below ``tol``
    (:meth:`genevakit.cad.geometry.Arc.segments_for`)."""
    if tol >= radius:
        return max(1, math.ceil(abs(sweep) / (0.5 * math.pi)))
    step = 2.0 * math.acos(1.0 - tol / radius)
    return max(1, math.ceil(abs(sweep) / step - 1e-12))


@njit(cache=True)
def _count(rows: NDArray[np.float64], tol: float) -> int:
    """Vertices of the rows' primitives, each without its end point."""
    n = 0
    for k in range(rows.shape[0]):
        code = rows[k, 0]
        if code == LINE:
            n += 1
        elif code == ARC:
            n += _arc_segments(rows[k, 3], rows[k, 5], tol)
        else:
            n += int(rows[k, 2]) - int(rows[k, 1]) - 1
    return n


@njit(cache=True)
def _emit(rows: NDArray[np.float64], curve: NDArray[np.float64], tol: float,
          out: NDArray[np.float64], at: int, skip_first: bool, with_end: bool) -> int:
    """Write the vertices of the rows' primitives into ``out`` from index ``at`` (each
    primitive without its end point; the first vertex left out when ``skip_first``, the
    last primitive's end point added when ``with_end``). Returns the next free index."""
    first = True
    for k in range(rows.shape[0]):
        code = rows[k, 0]
        if code == LINE:
            if not (first and skip_first):
                out[at, 0], out[at, 1] = rows[k, 1], rows[k, 2]
                at += 1
            first = False
        elif code == ARC:
            cx, cy, r, t0, sweep = rows[k, 1], rows[k, 2], rows[k, 3], rows[k, 4], rows[k, 5]
            n = _arc_segments(r, sweep, tol)
            step = 1.0 / n
            for j in range(n):
                if first and skip_first:
                    first = False
                    continue
                first = False
                t = t0 + sweep * (j * step)
                out[at, 0] = cx + r * math.cos(t)
                out[at, 1] = cy + r * math.sin(t)
                at += 1
        else:
            for j in range(int(rows[k, 1]), int(rows[k, 2]) - 1):
                if first and skip_first:
                    first = False
                    continue
                first = False
                out[at, 0], out[at, 1] = curve[j, 0], curve[j, 1]
                at += 1
    if with_end:
        k = rows.shape[0] - 1
        code = rows[k, 0]
        if code == LINE:
            out[at, 0], out[at, 1] = rows[k, 3], rows[k, 4]
        elif code == ARC:
            t = rows[k, 4] + rows[k, 5]
            out[at, 0] = rows[k, 1] + rows[k, 3] * math.cos(t)
            out[at, 1] = rows[k, 2] + rows[k, 3] * math.sin(t)
        else:
            j = int(rows[k, 2]) - 1
            out[at, 0], out[at, 1] = curve[j, 0], curve[j, 1]
        at += 1
    return at


@njit(cache=True, export=(A2, A2, A2, F))
def pitch_chain_points(half: NDArray[np.float64], curve: NDArray[np.float64],
                       arcs: NDArray[np.float64], tol: float) -> NDArray[np.float64]:
    """Vertices of one pitch of the wheel: the +y slot half mirrored in the x axis and run
    backwards, the half, then the arcs without their first points (the module's Notes:
    the row format). [mm]

    Parameters
    ----------
    half : numpy.ndarray
        Rows of the +y half of slot 0, bottom (on the axis) to mouth corner, shape (k, 6).
    curve : numpy.ndarray
        Vertices of the sampled flank the half's curve rows index, shape (m, 2). [mm]
    arcs : numpy.ndarray
        Rows of the rim and locking arcs that follow the mouth corner, shape (j, 6).
    tol : float
        Chord tolerance of the arcs (largest sagitta), > 0. [mm]

    Returns
    -------
    numpy.ndarray
        The vertices in order, shape (n, 2). [mm]
    """
    nh = _count(half, tol) + 1
    na = _count(arcs, tol)
    h = np.empty((nh, 2))
    _emit(half, curve, tol, h, 0, False, True)
    out = np.empty((2 * nh - 1 + na, 2))
    for i in range(nh - 1):
        out[i, 0], out[i, 1] = h[nh - 1 - i, 0], -h[nh - 1 - i, 1]
    out[nh - 1:2 * nh - 1] = h
    # each arc without its first point (the previous primitive's end), with its end point
    at = 2 * nh - 1
    one = np.empty((1, arcs.shape[1]))
    for k in range(arcs.shape[0]):
        one[0] = arcs[k]
        at = _emit(one, curve, tol, out, at, True, True)
    return out[:at]


@njit(cache=True)
def _orient(px: float, py: float, qx: float, qy: float, rx: float, ry: float) -> float:
    return (qx - px) * (ry - py) - (qy - py) * (rx - px)


@njit(cache=True)
def _inside(px: float, py: float, qx: float, qy: float, rx: float, ry: float) -> bool:
    """r inside the bounding box of the segment p q (r collinear with it: on the segment)."""
    return min(px, qx) <= rx <= max(px, qx) and min(py, qy) <= ry <= max(py, qy)


@njit(cache=True)
def _meet(p: NDArray[np.float64], i: int, j: int) -> bool:
    """Segments p[i] p[i+1] and p[j] p[j+1] share a point."""
    ax, ay, bx, by = p[i, 0], p[i, 1], p[i + 1, 0], p[i + 1, 1]
    cx, cy, dx, dy = p[j, 0], p[j, 1], p[j + 1, 0], p[j + 1, 1]
    d1 = _orient(cx, cy, dx, dy, ax, ay)
    d2 = _orient(cx, cy, dx, dy, bx, by)
    d3 = _orient(ax, ay, bx, by, cx, cy)
    d4 = _orient(ax, ay, bx, by, dx, dy)
    if ((d1 > 0.0 > d2) or (d1 < 0.0 < d2)) and ((d3 > 0.0 > d4) or (d3 < 0.0 < d4)):
        return True
    return ((d1 == 0.0 and _inside(cx, cy, dx, dy, ax, ay))
            or (d2 == 0.0 and _inside(cx, cy, dx, dy, bx, by))
            or (d3 == 0.0 and _inside(ax, ay, bx, by, cx, cy))
            or (d4 == 0.0 and _inside(ax, ay, bx, by, dx, dy)))


@njit(cache=True)
def _fold(p: NDArray[np.float64], s: int, a: int, b: int) -> bool:
    """Consecutive segments s a and s b (sharing the vertex p[s]) overlap: collinear, on the
    same side of p[s]."""
    ux, uy = p[a, 0] - p[s, 0], p[a, 1] - p[s, 1]
    vx, vy = p[b, 0] - p[s, 0], p[b, 1] - p[s, 1]
    return ux * vy - uy * vx == 0.0 and ux * vx + uy * vy > 0.0


@njit(cache=True, export=(A2,))
def polyline_is_simple(points: NDArray[np.float64]) -> bool:
    """Whether the polyline through ``points`` does not cross or touch itself (GEOS's
    ``is_simple`` of a line string: the module's Notes).

    Parameters
    ----------
    points : numpy.ndarray
        The vertices in order, shape (n, 2) (consecutive repeats are dropped). [any length]

    Returns
    -------
    bool
        True if no two segments meet but consecutive ones at their shared vertex (and, for
        a closed polyline, the last and the first at the closing vertex).
    """
    n0 = points.shape[0]
    p = np.empty((max(n0, 1), 2))
    m = 0
    for i in range(n0):
        if m == 0 or points[i, 0] != p[m - 1, 0] or points[i, 1] != p[m - 1, 1]:
            p[m, 0], p[m, 1] = points[i, 0], points[i, 1]
            m += 1
    ns = m - 1
    if ns < 2:
        return True
    closed = p[0, 0] == p[m - 1, 0] and p[0, 1] == p[m - 1, 1]
    xlo = np.empty(ns)
    xhi = np.empty(ns)
    ylo = np.empty(ns)
    yhi = np.empty(ns)
    for i in range(ns):
        xlo[i] = min(p[i, 0], p[i + 1, 0])
        xhi[i] = max(p[i, 0], p[i + 1, 0])
        ylo[i] = min(p[i, 1], p[i + 1, 1])
        yhi[i] = max(p[i, 1], p[i + 1, 1])
    order = np.argsort(xlo, kind="mergesort")
    for a in range(ns):
        i = order[a]
        for b in range(a + 1, ns):
            j = order[b]
            if xlo[j] > xhi[i]:
                break
            if ylo[j] > yhi[i] or ylo[i] > yhi[j]:
                continue
            lo, hi = min(i, j), max(i, j)
            if hi == lo + 1:  # consecutive: they meet at p[hi]; more only if folded
                if _fold(p, hi, lo, hi + 1):
                    return False
                continue
            if closed and lo == 0 and hi == ns - 1:  # the last and the first, at p[0]
                if _fold(p, 0, 1, ns - 1):
                    return False
                continue
            if _meet(p, lo, hi):
                return False
    return True


@njit(cache=True, export=(A2, A2, A2, F))
def pitch_is_simple(half: NDArray[np.float64], curve: NDArray[np.float64],
                    arcs: NDArray[np.float64], tol: float) -> bool:
    """:func:`polyline_is_simple` of :func:`pitch_chain_points`, in one call.

    Parameters
    ----------
    half : numpy.ndarray
        Rows of the +y half of slot 0, shape (k, 6) (:func:`pitch_chain_points`).
    curve : numpy.ndarray
        Vertices of the sampled flank, shape (m, 2). [mm]
    arcs : numpy.ndarray
        Rows of the rim and locking arcs, shape (j, 6).
    tol : float
        Chord tolerance of the arcs, > 0. [mm]

    Returns
    -------
    bool
        True if one pitch of the outline does not cross itself.
    """
    return polyline_is_simple(pitch_chain_points(half, curve, arcs, tol))
