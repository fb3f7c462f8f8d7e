"""The complete Geneva wheel outline: z slots, slot bottoms, locking arcs, rim and bore.

Wheel frame (as :mod:`genevakit.contour`): origin at the wheel centre, slot 0 along +x (its
mouth at +x), slot k at the polar angle 2 pi k / z; lengths in mm. One pitch of the outer
profile, traversed counter-clockwise (material on the left), is

1. the -y flank of slot 0 from its mouth corner to the slot bottom: the mirror of the +y flank
   (docs/paper.md, "One slot, two paths": the exit path's offset);
2. the slot bottom: a full half-circle of radius w = r + e/2 (default) or a flat bottom with two
   corner radii, its deepest point ``slot_bottom_extension_mm`` beyond the pin's;
3. the +y flank from the bottom to the mouth: straight (y = w) where |alpha| <= alpha_p, then the
   entry path offset by w (eq. 16), sampled to the chord tolerance; a classic design is straight
   throughout; a larger rim radius extends the flank along its mouth tangent;
4. a short land of the rim (circle of radius ``outer_radius_mm``) to where the locking arc starts;
5. the concave locking arc, centred where the crank axis sits relative to the wheel during the
   dwell (distance a, mid-pitch angle pi / z, i.e. beta0 for a standard design), of radius
   locking disc radius + running clearance;
6. a rim land to the mouth corner of slot 1;

repeated z times. The bore is a clockwise circle.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from typing import Any

import numpy as np
import shapely
from numpy.typing import NDArray
from shapely.geometry import LineString

from ..contour import flank_kernel_args, flank_points, pin_path
from ..design import GenevaDesign
from ..errors import ParameterError
from ..pin_path import nearest_flank_distance
from ..program import MotionProgram
from ..topology import ARC, CURVE, LINE, pitch_chain_points, pitch_is_simple
from ..units import MM_PER_M
from .geometry import (
    Arc,
    GeometryError,
    Line,
    Part,
    Point,
    Polyline,
    Primitive,
    Profile,
    chained,
    circle,
    distance_to,
    invariant_pair,
)
from .parameters import ResolvedParameters, round_down_mm
from .sampling import CurveFn, sample_curve


@dataclass(frozen=True)
class WheelGeometry:
    """The wheel part and the construction values it was built from. [mm, rad]

    Parameters
    ----------
    part : Part
        The wheel's outline with its bore, wheel frame. [mm]
    kind : str
        Motion program, ``"classic"`` or ``"combined"``.
    slots : int
        z, the number of slots.
    slot_half_width_mm : float
        w = r + e/2. [mm]
    outer_radius_mm : float
        Rim radius. [mm]
    lock_center_mm : tuple of float
        Centre of the locking arc between slot 0 and slot 1. [mm]
    lock_radius_mm : float
        Locking arc radius = disc radius + running clearance. [mm]
    locking_disc_radius_mm : float
        Radius of the locking disc the arcs are cut for. [mm]
    bore_diameter_mm : float
        Bore diameter (0: none). [mm]
    slot_depth_mm : float
        Radius of the deepest point of a slot. [mm]
    slot_half : tuple of Line, Arc or Polyline
        The +y half of slot 0, bottom (on the axis) to mouth corner. [mm]
    lock_arc : Arc
        The locking arc between slot 0 and slot 1. [mm, rad]
    flank_chord_error_mm : float
        Measured chord error of the sampled flank. [mm]
    entry_path_mm : numpy.ndarray
        Pin-centre path of slot 0, mouth to bottom, shape (n, 2). [mm]
    max_lock_radius_mm : float
        Lock arc radius at which it would touch the slot. [mm]
    entry_path_min_y_mm : float
        Smallest y of the entry path (< 0: it crosses the slot axis). [mm]
    """

    part: Part
    kind: str  #: motion program, "classic" or "combined"
    slots: int
    slot_half_width_mm: float  #: w = r + e/2
    outer_radius_mm: float  #: rim radius
    lock_center_mm: Point  #: centre of the locking arc between slot 0 and slot 1
    lock_radius_mm: float  #: locking arc radius = disc radius + running clearance
    locking_disc_radius_mm: float
    bore_diameter_mm: float
    slot_depth_mm: float  #: radius of the deepest point of a slot
    slot_half: tuple[Primitive, ...]  #: +y half of slot 0, bottom (on the axis) to mouth corner
    lock_arc: Arc  #: the locking arc between slot 0 and slot 1
    flank_chord_error_mm: float  #: measured chord error of the sampled flank
    entry_path_mm: NDArray[np.float64]  #: pin-centre path of slot 0, mouth to bottom, (n, 2)
    max_lock_radius_mm: float  #: lock arc radius at which it would touch the slot
    entry_path_min_y_mm: float  #: smallest y of the entry path (< 0: crosses the slot axis)

    def __repr__(self) -> str:
        return (f"WheelGeometry({self.kind}, z = {self.slots}, outer radius "
                f"{self.outer_radius_mm:.4g} mm, slot depth {self.slot_depth_mm:.4g} mm, "
                f"lock arc radius {self.lock_radius_mm:.4g} mm, bore "
                f"{self.bore_diameter_mm:.4g} mm)")

    def _repr_html_(self) -> str:
        from ..notebook import result_html

        return result_html(self)

    @property
    def pitch(self) -> float:
        """Slot pitch 2 pi / z. [rad]"""
        return 2.0 * math.pi / self.slots

    def slot_half_points(self, tol: float | None = None) -> NDArray[np.float64]:
        """Vertices of the +y half of slot 0, bottom to mouth corner.

        Parameters
        ----------
        tol : float or None, optional
            Chord tolerance; None uses the part's tolerance. [mm]

        Returns
        -------
        numpy.ndarray
            Shape (k, 2), wheel frame (slot 0 on +x). [mm]
        """
        t = self.part.tolerance if tol is None else tol
        return np.concatenate([it.points(t)[:-1] for it in self.slot_half]
                              + [np.array([self.slot_half[-1].end])])

    def slot_half_line(self) -> LineString:
        """The +y half of slot 0 as a shapely line at the part's tolerance. [mm]

        Returns
        -------
        shapely.geometry.LineString
            Bottom to mouth corner (:meth:`slot_half_points`). [mm]
        """
        return LineString(self.slot_half_points())

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready construction values (lengths in mm).

        Returns
        -------
        dict
            ``kind``, ``slots``, ``slot_half_width_mm``, ``outer_radius_mm``,
            ``lock_center_mm``, ``lock_radius_mm``, ``locking_disc_radius_mm``,
            ``max_locking_disc_radius_mm``, ``bore_diameter_mm``, ``slot_depth_mm``,
            ``flank_chord_error_mm``, ``outline_primitives``.
        """
        return {
            "kind": self.kind, "slots": self.slots,
            "slot_half_width_mm": self.slot_half_width_mm,
            "outer_radius_mm": self.outer_radius_mm,
            "lock_center_mm": list(self.lock_center_mm),
            "lock_radius_mm": self.lock_radius_mm,
            "locking_disc_radius_mm": self.locking_disc_radius_mm,
            "max_locking_disc_radius_mm": self.max_lock_radius_mm
            - (self.lock_radius_mm - self.locking_disc_radius_mm),
            "bore_diameter_mm": self.bore_diameter_mm,
            "slot_depth_mm": self.slot_depth_mm,
            "flank_chord_error_mm": self.flank_chord_error_mm,
            "outline_primitives": len(self.part.outer.items),
        }


def _flank_fn(program: MotionProgram) -> CurveFn:
    """The +y flank (the pin path's offset by r + e/2, or a compensated entry's) in mm."""
    def fn(alpha: NDArray[np.float64]) -> NDArray[np.float64]:
        return flank_points(program, alpha).T * MM_PER_M
    return fn


def _merge_arcs(items: list[Primitive]) -> list[Primitive]:
    """Join consecutive arcs of one circle (the two quarter circles of a round slot bottom)."""
    out: list[Primitive] = []
    for it in items:
        prev = out[-1] if out else None
        if (isinstance(it, Arc) and isinstance(prev, Arc)
                and math.dist(it.center, prev.center) < 1e-9 and abs(it.radius - prev.radius)
                < 1e-9 and math.dist(prev.end, it.start) < 1e-9
                and math.copysign(1.0, it.sweep) == math.copysign(1.0, prev.sweep)):
            out[-1] = Arc(prev.center, prev.radius, prev.start_angle, prev.sweep + it.sweep)
        else:
            out.append(it)
    return out


def _merge_lines(items: list[Primitive]) -> list[Primitive]:
    """Join consecutive collinear lines (a classic flank is one straight line)."""
    out: list[Primitive] = []
    for it in items:
        prev = out[-1] if out else None
        if isinstance(it, Line) and isinstance(prev, Line) and math.dist(prev.end, it.start) < 1e-9:
            ux, uy = prev.end[0] - prev.start[0], prev.end[1] - prev.start[1]
            vx, vy = it.end[0] - it.start[0], it.end[1] - it.start[1]
            cross = ux * vy - uy * vx
            if abs(cross) <= 1e-12 * math.hypot(ux, uy) * math.hypot(vx, vy) \
                    and ux * vx + uy * vy > 0:
                out[-1] = Line(prev.start, it.end)
                continue
        out.append(it)
    return out


def _mirror_chain(items: list[Primitive]) -> list[Primitive]:
    """The chain mirrored about the x axis and traversed backwards."""
    return [it.mirrored_y().reversed() for it in items[::-1]]


@dataclass(frozen=True)
class _FlankSamples:
    """The exact curved flank fn(-s) at increasing parameters s = -alpha: the drawing's
    samples, or :func:`wheel_integrals`' Chebyshev-Lobatto points. [rad, mm]"""

    s: NDArray[np.float64]  #: (n,)
    points: NDArray[np.float64]  #: (n, 2); the polyline's vertices but its first (the junction)
    lobatto: bool  #: at the FLANK_NODES Chebyshev-Lobatto points of [s[0], s[-1]]


def _sample_flank(program: MotionProgram, s0: float, s1: float,
                  tol: float) -> tuple[_FlankSamples, float]:
    """The flank from s0 to s1: to the chord tolerance ``tol`` (the drawing), or at the
    FLANK_NODES Chebyshev-Lobatto points (tol = 0: wheel_integrals). Returns the samples and
    the chord error (NaN: not measured)."""
    fn = _flank_fn(program)
    if tol > 0.0:
        sv, pts, err = sample_curve(lambda s: fn(-s), s0, s1, tol)
        return _FlankSamples(np.asarray(sv, dtype=float), pts, False), err
    x = _lobatto(FLANK_NODES)[0]
    sv = 0.5 * (s0 + s1) + 0.5 * (s1 - s0) * x
    sv[0], sv[-1] = s0, s1
    return _FlankSamples(sv, fn(-sv), True), math.nan


def _flank_half(design: GenevaDesign, program: MotionProgram, prm: ResolvedParameters,
                tol: float) -> tuple[list[Primitive], float, float, _FlankSamples | None]:
    """+y half of slot 0 without the mouth extension: bottom centre -> mouth (alpha0).

    Returns (primitives, rim radius, flank chord error, the curved flank's samples or None).
    A curved flank is the Polyline labelled "flank", sampled from s = alpha_p to s = alpha0
    of fn(-s) (:func:`_flank_fn`, :func:`_sample_flank`).
    """
    a, b = design.center_distance_mm, float(design.crank_radius_mm)
    r, e = design.pin_radius_mm, design.clearance_mm
    w = r + 0.5 * e
    a0, ap = design.alpha0, design.alpha_p
    depth = (a - b) - w - prm.slot_bottom_extension_mm  # deepest point of the slot
    if depth <= 0.0:
        raise ParameterError("slot_bottom_extension_mm", prm.slot_bottom_extension_mm,
                             f"a value below a - b - (r + e/2) = {(a - b) - w:.4g} mm "
                             f"(the slot would reach the wheel centre)")
    rb = prm.slot_bottom_radius_mm
    items: list[Primitive] = []
    if w - rb > 1e-12:
        items.append(Line((depth, 0.0), (depth, w - rb)))
        items.append(Arc((depth + rb, w - rb), rb, math.pi, -0.5 * math.pi))
    else:
        items.append(Arc((depth + w, 0.0), w, math.pi, -0.5 * math.pi))
    # the flank from the junction (alpha = -alpha_p) out to the mouth (alpha = -alpha0)
    samples, err = _sample_flank(program, ap, a0, tol)
    p = samples.points
    straight = bool((np.abs(p[:, 1] - w) <= 1e-9 * a).all())
    junction = (float(p[0, 0]), w)
    items.append(Line((depth + rb, w), junction))
    rim = math.hypot(float(p[-1, 0]), float(p[-1, 1]))
    if straight:
        items.append(Line(junction, (float(p[-1, 0]), w)))
        return _merge_lines(list(chained(items))), rim, 0.0, None
    vertices = p.copy()
    vertices[0] = junction
    items.append(Polyline.from_array(vertices, err, "flank"))
    return _merge_lines(list(chained(items))), rim, err, samples


def _to_rim(half: list[Primitive], rim: float, program: MotionProgram, design: GenevaDesign,
            tol: float, samples: _FlankSamples | None
            ) -> tuple[list[Primitive], _FlankSamples | None]:
    """Extend (tangent line) or trim (exact re-sampling) the flank so it ends on the rim.

    Returns the primitives and the curved flank's samples (re-sampled up to where a trimmed
    flank meets the rim).
    """
    last = half[-1]
    end = np.asarray(last.end)
    r_end = float(np.hypot(*end))
    if abs(rim - r_end) <= 1e-9 * rim:
        return half, samples
    if rim > r_end:
        if isinstance(last, Polyline):  # the exact tangent at the mouth, not the last chord's
            fn = _flank_fn(program)
            h = 1e-6 * design.alpha0
            u = (fn(np.array([-(design.alpha0 + h)])) - fn(np.array([-(design.alpha0 - h)])))[0]
        else:
            u = end - np.asarray(last.start)
        u /= np.hypot(*u)
        # |end + s u| = rim
        bq = float(end @ u)
        s = -bq + math.sqrt(bq * bq - (r_end * r_end - rim * rim))
        corner = end + s * u
        return [*half, Line((float(end[0]), float(end[1])),
                            (float(corner[0]), float(corner[1])))], samples
    # trim: find alpha where the flank crosses the rim, sample anew up to there
    fn = _flank_fn(program)
    lo, hi = design.alpha_p, design.alpha0
    if float(np.hypot(*fn(np.array([-lo]))[0])) >= rim:
        raise ParameterError("outer_radius_mm", rim,
                             "a rim radius beyond the junction of the flank (alpha = alpha_p)")
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if float(np.hypot(*fn(np.array([-mid]))[0])) < rim:
            lo = mid
        else:
            hi = mid
    out = list(half[:-1])
    if isinstance(last, Polyline):
        samples, err = _sample_flank(program, design.alpha_p, lo, tol)
        vertices = samples.points.copy()
        vertices[0] = last.start
        out.append(Polyline.from_array(vertices, err, "flank"))
    else:  # straight flank: shorten the line
        x = math.sqrt(rim * rim - last.end[1] ** 2)
        out.append(Line(last.start, (x, last.end[1])))
    return out, samples


@dataclass(frozen=True)
class _Pitch:
    """One pitch of the wheel's outline and the values it was built from. [mm, rad]"""

    half: tuple[Primitive, ...]  #: +y half of slot 0, bottom to mouth corner
    rims: tuple[Arc, Arc]  #: the rim lands before and after the locking arc
    rim: float
    center: NDArray[np.float64]  #: locking arc centre
    lock_r: float
    disc_r: float
    lock_arc: Arc
    d_slot: float
    depth: float
    bore: float
    flank_err: float
    flank_samples: _FlankSamples | None  #: the curved flank's exact points, None: straight

    @property
    def flank_range(self) -> tuple[float, float] | None:
        """s = -alpha from the junction to the end of the curved flank (None: straight)."""
        fs = self.flank_samples
        return None if fs is None else (float(fs.s[0]), float(fs.s[-1]))

    @functools.cached_property
    def unit(self) -> tuple[Primitive, ...]:
        """The counter-clockwise chain from the mouth of slot 0 to that of slot 1: the -y half
        (mirrored), the +y half, rim, locking arc, rim; degenerate primitives dropped, the
        bottom's quarter circles and collinear lines joined."""
        unit = [*_mirror_chain(list(self.half)), *self.half, self.rims[0], self.lock_arc,
                self.rims[1]]
        return tuple(_merge_lines(_merge_arcs(list(chained(unit)))))

    def chain_rows(self) -> tuple[NDArray[np.float64], NDArray[np.float64],
                                  NDArray[np.float64]]:
        """The chain of :attr:`unit` as :mod:`genevakit.topology` takes it: the rows of
        the +y half, the vertices of its polylines, the rows of the rim and locking arcs."""
        return _rows(self.half), _curve(self.half), _rows(
            (self.rims[0], self.lock_arc, self.rims[1]))

    def chain_points(self, tol: float) -> NDArray[np.float64]:
        """The vertices of :attr:`unit` (arcs at the chord tolerance ``tol``, polylines as
        sampled), without building it: the +y half's points mirrored and reversed, the half's,
        the arcs' (:func:`genevakit.topology.pitch_chain_points`). (k, 2) [mm]"""
        return pitch_chain_points(*self.chain_rows(), tol)

    def is_simple(self, tol: float) -> bool:
        """Whether :meth:`chain_points` at ``tol`` does not cross itself, in one compiled pass
        (:func:`genevakit.topology.pitch_is_simple`)."""
        return bool(pitch_is_simple(*self.chain_rows(), tol))


def _rows(items: tuple[Primitive, ...]) -> NDArray[np.float64]:
    """A chain's primitives as :mod:`genevakit.topology`'s rows (the polylines' vertices
    in the order of :func:`_curve`)."""
    rows = []
    at = 0
    for it in items:
        if isinstance(it, Arc):
            rows.append((ARC, it.center[0], it.center[1], it.radius, it.start_angle, it.sweep))
        elif isinstance(it, Line):
            rows.append((LINE, it.start[0], it.start[1], it.end[0], it.end[1], 0.0))
        else:
            n = it.array.shape[0]
            rows.append((CURVE, at, at + n, 0.0, 0.0, 0.0))
            at += n
    return np.array(rows, dtype=float)


def _curve(items: tuple[Primitive, ...]) -> NDArray[np.float64]:
    """The vertices of a chain's polylines, one after the other, (m, 2) [mm]: a new,
    writeable array (the AOT kernels take no read-only one)."""
    arrays = [it.array for it in items if isinstance(it, Polyline)]
    if not arrays:
        return np.zeros((1, 2))
    return np.concatenate(arrays) if len(arrays) > 1 else np.array(arrays[0])


def _pitch(design: GenevaDesign, program: MotionProgram, prm: ResolvedParameters,
           tol: float | None = None) -> _Pitch:
    """One pitch of the outline, validated: the chain of primitives the wheel repeats z times.

    ``tol``: the flank's chord tolerance (default: the drawing's; 0: evenly spaced points for
    :func:`wheel_integrals`); the locking arc's default radius is set from the exact distance
    to the flank, whatever the sampling.
    """
    z = design.slots
    a = design.center_distance_mm
    tol = prm.chord_tolerance_mm if tol is None else tol
    half, rim_default, flank_err, samples = _flank_half(design, program, prm, tol)
    rim = rim_default if prm.outer_radius_mm is None else prm.outer_radius_mm
    half, samples = _to_rim(half, rim, program, design, tol, samples)
    flank_err = max([it.chord_error for it in half if isinstance(it, Polyline)], default=0.0)
    corner = np.asarray(half[-1].end)
    polar = max(_max_polar_angle(it) for it in half)
    if polar >= math.pi / z:
        raise ParameterError(
            "slot_bottom_extension_mm", prm.slot_bottom_extension_mm,
            f"a shallower slot: neighbouring slots merge (slot edge at "
            f"{math.degrees(polar):.3f} deg from its axis, half pitch {180.0 / z:.3f} deg)")
    # locking arc between slot 0 and slot 1
    half_pitch = math.pi / z
    center = np.array([a * math.cos(half_pitch), a * math.sin(half_pitch)])
    # the slot's distance from the lock centre: its lines and arcs and the curved flank
    # exactly, so that the locking arc does not depend on how finely anything was sampled
    d_slot = min(distance_to(it, (float(center[0]), float(center[1]))) for it in half
                 if not (isinstance(it, Polyline) and it.label == "flank"))
    if samples is not None:
        d_slot = min(d_slot, _nearest_on_flank(program, samples, center))
    run = prm.running_clearance_mm
    if prm.locking_disc_radius_mm is None:
        lock_r = d_slot - 2.0 * prm.min_wall_mm
        disc_r = lock_r - run
        if disc_r <= 0.0:
            raise GeometryError(
                f"no room for a locking disc: the slot comes within {d_slot:.4g} mm of the "
                f"crank axis, less than 2 min_wall_mm + running clearance "
                f"({2 * prm.min_wall_mm + run:.4g} mm); give a smaller min_wall_mm or pin")
    else:
        disc_r = prm.locking_disc_radius_mm
        lock_r = disc_r + run
        if lock_r >= d_slot:
            raise ParameterError(
                "locking_disc_radius_mm", disc_r,
                f"a radius below {d_slot - run:.4f} mm (the locking arc would cut the slot)")
    if lock_r <= a - rim:
        raise ParameterError(
            "locking_disc_radius_mm", disc_r,
            f"a radius above {a - rim - run:.4f} mm (the locking arc must reach the wheel rim at "
            f"{rim:.4f} mm)")
    cos_phi = (a * a + rim * rim - lock_r * lock_r) / (2.0 * a * rim)
    phi = math.acos(max(-1.0, min(1.0, cos_phi)))
    p1_ang = half_pitch - phi
    corner_ang = math.atan2(corner[1], corner[0])
    if p1_ang <= corner_ang:
        raise ParameterError("locking_disc_radius_mm", disc_r,
                             "a radius at which the locking arc meets the rim beyond the slot "
                             "mouth corner")
    cx, cy = float(center[0]), float(center[1])
    th1 = math.atan2(rim * math.sin(p1_ang) - cy, rim * math.cos(p1_ang) - cx)
    th2 = math.atan2(rim * math.sin(half_pitch + phi) - cy, rim * math.cos(half_pitch + phi) - cx)
    sweep = (th2 - th1 + math.pi) % (2.0 * math.pi) - math.pi
    lock_arc = Arc((cx, cy), lock_r, th1, sweep)
    pitch = 2.0 * math.pi / z
    corner1_ang = pitch - corner_ang  # -y mouth corner of slot 1
    rims = (Arc((0.0, 0.0), rim, corner_ang, p1_ang - corner_ang),
            Arc((0.0, 0.0), rim, half_pitch + phi, corner1_ang - (half_pitch + phi)))
    depth = half[0].start[0]
    if prm.bore_diameter_mm is None:
        bore = round_down_mm(0.5 * depth)
    else:
        bore = prm.bore_diameter_mm
    hub = min(depth, a - lock_r)
    if 0.5 * bore >= hub:
        raise ParameterError("bore_diameter_mm", bore,
                             f"a diameter below {2 * hub:.4g} mm (the bore would cut the slots)")
    return _Pitch(tuple(half), rims, rim, center, lock_r, disc_r, lock_arc, d_slot,
                  depth, bore, flank_err, samples)


def _max_polar_angle(item: Primitive) -> float:
    """Largest polar angle atan2(y, x) on a primitive of the slot (in the half plane x > 0):
    at an end of a line (the angle is monotone along it); at an end of an arc or where the
    ray from the origin touches its circle (the angle's rate x y' - y x' = R^2 + R c . (cos
    t, sin t) vanishes); at the vertices of a polyline (as drawn). [rad]"""
    if isinstance(item, Polyline):
        p = item.array
        return float(np.arctan2(p[:, 1], p[:, 0]).max())
    ends = (item.start, item.end)
    best = max(math.atan2(y, x) for x, y in ends)
    if isinstance(item, Arc):
        cx, cy = item.center
        rc = math.hypot(cx, cy)
        if item.radius < rc:  # the origin is outside the circle: two tangent points
            base = math.atan2(cy, cx)
            turn = math.acos(-item.radius / rc)
            lo, hi = sorted((item.start_angle, item.end_angle))
            for t in (base + turn, base - turn):
                t = lo + (t - lo) % (2.0 * math.pi)  # the turn of t at or after lo
                if t <= hi:
                    x, y = item.at(t)
                    best = max(best, math.atan2(y, x))
    return best


def _nearest_on_flank(program: MotionProgram, samples: _FlankSamples,
                      point: NDArray[np.float64]) -> float:
    """Smallest distance from ``point`` to the exact curved flank fn(-s), s over the samples'
    range (:func:`genevakit.pin_path.nearest_flank_distance`: the nearest sample bracketed by
    its neighbours, golden sections to round-off, both ends). Exact for a point 1 mm or more
    from the flank (the locking arc's centre is a wall thickness away); nearer, where the
    distance has a sharp minimum, an upper bound. [mm]"""
    dist = nearest_flank_distance(samples.s, np.ascontiguousarray(samples.points.T) / MM_PER_M,
                                  float(point[0]) / MM_PER_M, float(point[1]) / MM_PER_M,
                                  *flank_kernel_args(program))
    return dist * MM_PER_M


@functools.lru_cache(maxsize=4)
def _lobatto(nodes: int) -> tuple[NDArray[np.float64], ...]:
    """Chebyshev-Lobatto points x_j = -cos(pi j / (nodes - 1)) on [-1, 1] (increasing, both
    ends), the matrix that takes samples there to the derivative of their Chebyshev
    interpolant at the same points, and the Clenshaw-Curtis weights (the interpolant's
    integral: int T_k = 2 / (1 - k^2), k even). Read-only."""
    from numpy.polynomial import chebyshev as cheb

    n = nodes - 1
    x = -np.cos(np.pi * np.arange(nodes) / n)
    x[0], x[-1] = -1.0, 1.0
    to_coeffs = np.linalg.inv(cheb.chebvander(x, n))
    der = np.stack([cheb.chebder(np.eye(nodes)[k]) for k in range(nodes)])  # (nodes, n)
    slope = cheb.chebvander(x, n - 1) @ der.T @ to_coeffs
    k = np.arange(nodes)
    moments = np.where(k % 2 == 0, 2.0 / (1.0 - np.where(k == 1, 0, k) ** 2), 0.0)
    weights = moments @ to_coeffs
    out = (x, np.ascontiguousarray(slope), weights)
    for arr in out:
        arr.flags.writeable = False
    return out


#: Chebyshev-Lobatto points of the curved flank in :func:`wheel_integrals`: its outline's
#: topology check (chords of at most ~1.3 deg of crank on the paper's example), the
#: bracket of the nearest point and the spectral quadrature of the exact flank all take
#: them; the integrals are converged to round-off (1e-14) at half as many (tested).
FLANK_NODES = 65
#: The chord tolerance of the arcs in the outline :func:`wheel_integrals` checks for its
#: topology [mm]; the integrals themselves are exact.
TOPOLOGY_ARC_TOLERANCE_MM = 0.01


def _flank_invariants_at(points: NDArray[np.float64]) -> tuple[float, float]:
    """[A, J] contribution of the exact curved flank from its values at Chebyshev-Lobatto
    points, (nodes, 2) [mm], by the rotation-invariant forms of
    :func:`genevakit.cad.geometry.invariant_pair`: x and y differentiated as their Chebyshev
    interpolant, the forms integrated by Clenshaw-Curtis. [mm^2, mm^4]"""
    _, slope, w = _lobatto(points.shape[0])
    px, py = points[:, 0], points[:, 1]
    d = slope @ points
    form = px * d[:, 1] - py * d[:, 0]  # x dy - y dx, in the variable x (its scale cancels)
    return float(0.5 * (w @ form)), float(0.25 * (w @ ((px * px + py * py) * form)))


def _flank_invariants(program: MotionProgram, s0: float, s1: float,
                      nodes: int = FLANK_NODES) -> tuple[float, float]:
    """:func:`_flank_invariants_at` of the flank fn(-s), s from s0 to s1, sampled at
    ``nodes`` Chebyshev-Lobatto points (the convergence test). [mm^2, mm^4]"""
    x = _lobatto(nodes)[0]
    return _flank_invariants_at(_flank_fn(program)(-(0.5 * (s0 + s1) + 0.5 * (s1 - s0) * x)))


def _bore(bore: float) -> tuple[Profile, ...]:
    return (Profile((circle((0.0, 0.0), 0.5 * bore, clockwise=True),)),) if bore > 0 else ()


def wheel_integrals(design: GenevaDesign, program: MotionProgram,
                    prm: ResolvedParameters) -> NDArray[np.float64]:
    """[A, J] of the wheel's region (area, polar moment of area about the axis) without
    drawing the whole wheel: z times one pitch by the rotation-invariant forms
    (:func:`genevakit.cad.geometry.invariant_pair`), minus the bore. [mm^2, mm^4]

    The outline of :func:`build_wheel`, with its curved flanks integrated exactly (spectral
    quadrature of the curve) rather than along the drawing's chords, which cut off up to the
    chord tolerance: the drawn part's values differ from these by that (about 1e-6
    relative at 1 micrometre, tested). The curved flank is sampled once, at FLANK_NODES
    Chebyshev-Lobatto points: they make the outline whose topology is checked, bracket the
    locking arc's nearest flank point and carry the flank's spectral quadrature. The
    centroid is on the axis by the z-fold symmetry.

    Parameters
    ----------
    design : GenevaDesign
        The design.
    program : MotionProgram
        The motion program the slots are cut for.
    prm : ResolvedParameters
        The CAD parameters.

    Returns
    -------
    numpy.ndarray
        [A, J]: area [mm^2] and polar moment of area about the wheel axis [mm^4].

    Raises
    ------
    GeometryError
        If one pitch of the outline crosses itself.
    ParameterError
        If a CAD parameter does not fit the design.
    """
    pitch = _pitch(design, program, prm, 0.0)  # the flank at its Lobatto points
    tol = max(prm.chord_tolerance_mm, TOPOLOGY_ARC_TOLERANCE_MM)  # arcs, for the topology
    if not pitch.is_simple(tol):  # the other pitches repeat it
        drawn = _pitch(design, program, prm)  # at the drawing's tolerance before giving up
        if not drawn.is_simple(prm.chord_tolerance_mm):
            raise GeometryError("the wheel outline is not simple: one pitch of it crosses "
                                "itself")
    # lines and arcs exactly, the -y half (mirrored and reversed: the same values) as the +y
    # half; the sampled flank by the exact curve's quadrature instead of its chords
    area = polar = 0.0
    for it in pitch.half:
        if not (isinstance(it, Polyline) and it.label == "flank"):
            da, dj = invariant_pair(it)
            area += 2.0 * da
            polar += 2.0 * dj
    samples = pitch.flank_samples
    if samples is not None:  # its Lobatto points (tol = 0) carry the quadrature
        fa, fj = (_flank_invariants_at(samples.points) if samples.lobatto
                  else _flank_invariants(program, samples.s[0], samples.s[-1]))
        area += 2.0 * fa
        polar += 2.0 * fj
    for it in (pitch.rims[0], pitch.lock_arc, pitch.rims[1]):
        da, dj = invariant_pair(it)
        area += da
        polar += dj
    area *= design.slots
    polar *= design.slots
    for hole in _bore(pitch.bore):
        for it in hole.items:
            da, dj = invariant_pair(it)
            area += da
            polar += dj
    return np.array([area, polar])


def build_wheel(design: GenevaDesign, program: MotionProgram,
                prm: ResolvedParameters) -> WheelGeometry:
    """The wheel part for a design and its motion program (classic or combined).

    Parameters
    ----------
    design : GenevaDesign
        The design.
    program : MotionProgram
        The motion program the slots are cut for.
    prm : ResolvedParameters
        The CAD parameters (the locking disc radius and bore defaulted here if None).

    Returns
    -------
    WheelGeometry
        The wheel part and its construction values.

    Raises
    ------
    GeometryError
        If the outline is not simple (e.g. the entry path crosses the slot axis).
    ParameterError
        If a CAD parameter does not fit the design.
    """
    z = design.slots
    w = design.pin_radius_mm + 0.5 * design.clearance_mm
    tol = prm.chord_tolerance_mm
    pp = _pitch(design, program, prm)
    pitch = 2.0 * math.pi / z
    items: list[Primitive] = []
    for k in range(z):
        items.extend(it.transformed(k * pitch) for it in pp.unit)
    part = Part("wheel", Profile(tuple(items)), _bore(pp.bore), tol)
    with np.errstate(invalid="ignore", divide="ignore"):
        path = pin_path(program, np.linspace(-design.alpha0, 0.0, 2001)).xy[0].T * MM_PER_M
    min_y = float(path[:, 1].min())
    poly = part.polygon()
    if not poly.is_valid:
        hint = (f"; the pin-centre entry path crosses the slot axis (down to y = {min_y:.4g} mm)"
                f", so the two flanks cross: docs/paper.md, 'One slot, two paths' - choose a "
                f"larger junction angle" if min_y < 0.0 else "")
        raise GeometryError(f"the wheel outline is not simple: "
                            f"{shapely.is_valid_reason(poly)}{hint}")
    center = pp.center
    return WheelGeometry(
        part=part, kind=program.kind, slots=z, slot_half_width_mm=w, outer_radius_mm=pp.rim,
        lock_center_mm=(float(center[0]), float(center[1])), lock_radius_mm=pp.lock_r,
        locking_disc_radius_mm=pp.disc_r, bore_diameter_mm=pp.bore, slot_depth_mm=pp.depth,
        slot_half=pp.half, lock_arc=pp.lock_arc, flank_chord_error_mm=pp.flank_err,
        entry_path_mm=np.asarray(path[::10]), max_lock_radius_mm=pp.d_slot,
        entry_path_min_y_mm=min_y)
