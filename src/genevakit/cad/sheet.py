"""Drawing sheets: title block, frame and dimensions. [mm]

A sheet is the drawing's extents grown by a margin, with a frame around it and, below the
drawing at the lower right, a title block (design name, part, material, thickness, scale,
units, date, genevakit version): the title block lies outside the drawing's extents, so it
never covers the geometry. The dimensions of each sheet (:func:`wheel_dimensions`,
:func:`driver_dimensions`, :func:`assembly_dimensions`) are described once here, by their
measurement points taken from the model, and drawn as DIMENSION entities in the DXF
(:mod:`~genevakit.cad.dxf_export`); the SVGs are the DXF sheets rendered by ezdxf
(:mod:`~genevakit.cad.svg_export`).
"""

from __future__ import annotations

import datetime
import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import TypedDict

from .._metadata import package_version
from ..material import STEEL_DENSITY_KG_M3
from .model import CadModel

Point = tuple[float, float]
Box = tuple[float, float, float, float]  #: (x0, y0, x1, y1) [mm]


def default_material(model: CadModel) -> str:
    """The material the sizing assumes when a design has no ``[materials]`` table.

    Parameters
    ----------
    model : CadModel
        The model (its density, ``[cad] density_kg_m3``).

    Returns
    -------
    str
        E.g. ``"steel, case-hardened, 7850 kg/m³"`` (the ``[cad]`` density).
    """
    dens = model.resolved.density_kg_m3
    if dens == STEEL_DENSITY_KG_M3:
        return f"steel, case-hardened, {dens:g} kg/m\u00b3"
    return f"density {dens:g} kg/m\u00b3"


class SheetLabels(TypedDict):
    """What a title block says about the design (keyword arguments of the DXF and SVG
    writers).

    Attributes
    ----------
    design : str
        The design's name.
    material : str
        The material line.
    """

    design: str
    material: str


def material_label(materials: Mapping[str, object] | None, model: CadModel) -> str:
    """The title block's material: the ``[materials]`` table's wheel values if the design has
    one, else :func:`default_material`.

    Parameters
    ----------
    materials : Mapping or None
        The design's ``[materials]`` table (keys with units in their names) or None.
    model : CadModel
        The model (its density).

    Returns
    -------
    str
        The material line of the title block.
    """
    base = default_material(model)
    if not materials:
        return base
    parts = []
    for key, unit in (("wheel_youngs_modulus_GPa", "GPa"), ("wheel_hardness_HV", "HV")):
        if key in materials:
            parts.append(f"{materials[key]} {unit}")
    return f"{base}, [materials]" + (f": {', '.join(parts)}" if parts else "")


@dataclass(frozen=True)
class SheetInfo:
    """What a title block says.

    Parameters
    ----------
    design : str
        Design name (the design file's stem, or ``"unnamed"``).
    part : str
        The sheet's part, e.g. ``"wheel"``.
    material : str
        Material line.
    thickness_mm : float
        Plate thickness. [mm]
    scale : str
        Drawing scale, e.g. ``"1:1"``.
    units : str
        Drawing units, ``"mm"``.
    date : str
        Date of writing, ISO format (UTC).
    version : str
        genevakit version.
    """

    design: str
    part: str
    material: str
    thickness_mm: float
    scale: str = "1:1"
    units: str = "mm"
    date: str = ""
    version: str = ""

    def rows(self) -> list[tuple[str, str]]:
        """The title block's rows, top to bottom: (label, value).

        Returns
        -------
        list of (str, str)
            Design, part, material, thickness, scale, units, date, genevakit version.
        """
        return [("design", self.design), ("part", self.part), ("material", self.material),
                ("thickness", f"{self.thickness_mm:g} mm"), ("scale", self.scale),
                ("units", self.units), ("date", self.date), ("genevakit", self.version)]


def sheet_info(model: CadModel, part: str, design: str | None = None,
               material: str | None = None, date: str | None = None) -> SheetInfo:
    """A :class:`SheetInfo` for one sheet of ``model``, defaults filled in.

    Parameters
    ----------
    model : CadModel
        The model (its thickness and density).
    part : str
        The sheet's part name.
    design : str or None, optional
        Design name (default None: ``"unnamed"``).
    material : str or None, optional
        Material line (default None: :func:`default_material`).
    date : str or None, optional
        Date (default None: today's UTC date, ISO format).

    Returns
    -------
    SheetInfo
        The title block's content (scale 1:1, units mm).
    """
    return SheetInfo(
        design=design or "unnamed", part=part,
        material=material or default_material(model),
        thickness_mm=model.resolved.thickness_mm,
        date=date or datetime.datetime.now(datetime.UTC).date().isoformat(),
        version=package_version())


@dataclass(frozen=True)
class Layout:
    """Where a sheet's frame, title block and text go. [mm]

    Parameters
    ----------
    sheet : tuple of float
        The whole sheet (x0, y0, x1, y1): the frame grown by half the margin. [mm]
    frame : tuple of float
        The frame (x0, y0, x1, y1). [mm]
    title : tuple of float
        The title block's rectangle (x0, y0, x1, y1), below the drawing. [mm]
    text_height_mm : float
        Text height of the title block and the dimensions. [mm]
    row_height_mm : float
        Height of one title block row. [mm]
    label_width_mm : float
        Width of the label column. [mm]
    """

    sheet: Box
    frame: Box
    title: Box
    text_height_mm: float
    row_height_mm: float
    label_width_mm: float


def text_height(extent_mm: float) -> float:
    """Text height of a sheet whose drawing spans ``extent_mm``: 2.5 mm, larger on a large
    drawing (1/120 of it, as it would be printed scaled down).

    Parameters
    ----------
    extent_mm : float
        The drawing's larger extent. [mm]

    Returns
    -------
    float
        The text height. [mm]
    """
    return max(2.5, round(extent_mm / 120.0, 1))


def layout(drawing: Box, info: SheetInfo, margin_mm: float = 5.0,
           height_mm: float | None = None) -> Layout:
    """Frame and title block of a sheet around the drawing's extents ``drawing``.

    The frame is the extents grown by half of ``margin_mm`` and extended downwards by the
    title block, which sits in the frame's lower right corner, entirely below the drawing;
    the sheet is the frame grown by another half margin. The sheet is as wide as the drawing
    plus two margins unless the title block is wider.

    Parameters
    ----------
    drawing : tuple of float
        Extents of everything drawn (x0, y0, x1, y1), y up. [mm]
    info : SheetInfo
        The title block's content (its longest line sets the width).
    margin_mm : float, optional
        Gap between the drawing and the sheet's edge (default 5). [mm]
    height_mm : float or None, optional
        Text height (default None: :func:`text_height` of the drawing). [mm]

    Returns
    -------
    Layout
        Sheet, frame, title block and text sizes.
    """
    x0, y0, x1, y1 = drawing
    h = text_height(max(x1 - x0, y1 - y0)) if height_mm is None else height_mm
    half = 0.5 * margin_mm
    rows = info.rows()
    row = 1.8 * h
    lab = 0.7 * h * max(len(k) for k, _ in rows) + 1.5 * h
    val = 0.7 * h * max(len(v) for _, v in rows) + 1.5 * h
    tw, th = lab + val, row * len(rows)
    fx1 = x1 + half
    fx0 = min(x0 - half, fx1 - tw)
    ty1 = y0 - half
    ty0 = ty1 - th
    frame = (fx0, ty0, fx1, y1 + half)
    return Layout(sheet=(fx0 - half, ty0 - half, fx1 + half, y1 + margin_mm), frame=frame,
                  title=(fx1 - tw, ty0, fx1, ty1), text_height_mm=h, row_height_mm=row,
                  label_width_mm=lab)


def boxes_overlap(a: Box, b: Box) -> bool:
    """Whether two rectangles (x0, y0, x1, y1) share interior points.

    Parameters
    ----------
    a, b : tuple of float
        The rectangles. [mm]

    Returns
    -------
    bool
        True if their interiors intersect.
    """
    return a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]


@dataclass(frozen=True)
class Dimension:
    """One dimension of a sheet, by its measurement points. [mm]

    Parameters
    ----------
    name : str
        What it measures, e.g. ``"outer radius"``.
    kind : str
        ``"linear"`` (p1, p2 along ``angle``), ``"aligned"`` (p1 to p2), ``"radius"``
        (centre p1, point p2 on the circle) or ``"diameter"`` (p1, p2 opposite points).
    p1 : tuple of float
        First point. [mm]
    p2 : tuple of float
        Second point. [mm]
    value_mm : float
        The model's value (what the dimension must measure). [mm]
    offset_mm : float
        Distance of the dimension line from p1-p2, to the left of p1 -> p2 (linear and
        aligned). [mm]
    """

    name: str
    kind: str
    p1: Point
    p2: Point
    value_mm: float
    offset_mm: float = 0.0

    @property
    def angle_deg(self) -> float:
        """Direction p1 -> p2. [deg]"""
        return math.degrees(math.atan2(self.p2[1] - self.p1[1], self.p2[0] - self.p1[0]))

    @property
    def line(self) -> tuple[Point, Point]:
        """The dimension line's ends: p1-p2 shifted by ``offset_mm`` to its left. [mm]"""
        t = math.radians(self.angle_deg)
        nx, ny = -math.sin(t) * self.offset_mm, math.cos(t) * self.offset_mm
        return ((self.p1[0] + nx, self.p1[1] + ny), (self.p2[0] + nx, self.p2[1] + ny))


def _polar(c: Point, r: float, t: float) -> Point:
    return (c[0] + r * math.cos(t), c[1] + r * math.sin(t))


def _rim_angle(model: CadModel) -> float:
    """Mid angle of a rim land of the wheel (an arc about the axis of the outer radius)."""
    from .geometry import Arc

    w = model.wheel
    for it in w.part.outer.items:
        if isinstance(it, Arc) and math.hypot(*it.center) < 1e-9 \
                and abs(it.radius - w.outer_radius_mm) < 1e-9:
            return it.start_angle + 0.5 * it.sweep
    return 0.5 * w.pitch


def wheel_dimensions(model: CadModel) -> list[Dimension]:
    """The wheel sheet's dimensions (wheel at the origin, slot 0 along +x): outer radius,
    bore diameter, slot width 2 r + e (across slot 1), slot depth (outer radius to the slot
    bottom along slot 0's axis), locking arc radius.

    Parameters
    ----------
    model : CadModel
        The model.

    Returns
    -------
    list of Dimension
        The dimensions, values from the model. [mm]
    """
    w = model.wheel
    rim = w.outer_radius_mm
    h = text_height(2.0 * rim)
    out = [Dimension("outer radius", "radius", (0.0, 0.0),
                     _polar((0.0, 0.0), rim, _rim_angle(model)), rim)]
    if w.bore_diameter_mm > 0.0:
        rb = 0.5 * w.bore_diameter_mm
        t = math.pi + 0.5 * w.pitch  # mid-pitch, opposite the locking arc dimensioned below
        out.append(Dimension("bore", "diameter", _polar((0.0, 0.0), rb, t + math.pi),
                             _polar((0.0, 0.0), rb, t), w.bore_diameter_mm))
    half = w.slot_half_width_mm
    th = w.pitch  # slot 1's axis
    x = 0.5 * (w.slot_depth_mm + half + rim)  # along the slot's straight part
    ax, ay = math.cos(th), math.sin(th)
    nx, ny = -ay, ax
    # from the +n side to the -n side: the text reads left to right (slot 1 at 0 < pitch < pi)
    out.append(Dimension("slot width", "aligned", (x * ax + half * nx, x * ay + half * ny),
                         (x * ax - half * nx, x * ay - half * ny), 2.0 * half))
    out.append(Dimension("slot depth", "linear", (w.slot_depth_mm, 0.0), (rim, 0.0),
                         rim - w.slot_depth_mm, offset_mm=-(half + 2.0 * h)))
    lc = w.lock_center_mm
    t = math.atan2(-lc[1], -lc[0])
    out.append(Dimension("locking arc radius", "radius", (lc[0], lc[1]),
                         _polar((lc[0], lc[1]), w.lock_radius_mm, t), w.lock_radius_mm))
    return out


def _disc_rim_angle(model: CadModel) -> float:
    """An angle at which the locking disc's rim is whole (away from the relief)."""
    import shapely

    dr = model.driver
    rl = dr.locking_disc_radius_mm
    boundary = dr.disc.polygon(0.01).exterior
    for deg in (135.0, 180.0, 225.0, 90.0, 270.0, 45.0, 315.0, 0.0):
        p = shapely.Point(_polar((0.0, 0.0), rl, math.radians(deg)))
        if boundary.distance(p) < 0.05:
            return math.radians(deg)
    return math.pi


def driver_dimensions(model: CadModel,
                      at: Mapping[str, Point] | None = None) -> list[Dimension]:
    """The driver sheet's dimensions: pin diameter, locking disc radius, bore diameter and
    the crank radius b (pin centre to driver axis, on the crank plate).

    Parameters
    ----------
    model : CadModel
        The model.
    at : Mapping or None, optional
        Offsets of the parts' axes, keys ``locking_disc``, ``crank``, ``pin`` (default None:
        all at the origin, the parts as mounted). [mm]

    Returns
    -------
    list of Dimension
        The dimensions, values from the model. [mm]
    """
    dr = model.driver
    at = at or {"locking_disc": (0.0, 0.0), "crank": (0.0, 0.0), "pin": (0.0, 0.0)}
    b, r, rl = dr.crank_radius_mm, model.design.pin_radius_mm, dr.locking_disc_radius_mm
    h = text_height(2.0 * rl)
    d0 = at["locking_disc"]
    c = at["crank"]
    pc = (at["pin"][0] + b, at["pin"][1])
    t = math.radians(45.0)
    out = [Dimension("pin diameter", "diameter", _polar(pc, r, t + math.pi), _polar(pc, r, t),
                     2.0 * r),
           Dimension("locking disc radius", "radius", d0, _polar(d0, rl, _disc_rim_angle(model)),
                     rl)]
    if dr.bore_diameter_mm > 0.0:
        rb = 0.5 * dr.bore_diameter_mm
        out.append(Dimension("bore", "diameter", _polar(d0, rb, -t + math.pi),
                             _polar(d0, rb, -t), dr.bore_diameter_mm))
    arm = 0.5 * model.resolved.crank_arm_width_mm
    out.append(Dimension("crank radius", "linear", c, (c[0] + b, c[1]), b,
                         offset_mm=-(arm + 2.0 * h)))
    return out


def assembly_dimensions(model: CadModel) -> list[Dimension]:
    """The assembly sheet's dimension: the centre distance a, below the parts.

    Parameters
    ----------
    model : CadModel
        The model.

    Returns
    -------
    list of Dimension
        The centre distance (wheel axis at the origin, crank axis at (a, 0)). [mm]
    """
    a = model.design.center_distance_mm
    rim = model.wheel.outer_radius_mm
    h = text_height(2.0 * rim + a)
    return [Dimension("centre distance", "linear", (0.0, 0.0), (a, 0.0), a,
                      offset_mm=-(1.1 * rim + 2.0 * h))]
