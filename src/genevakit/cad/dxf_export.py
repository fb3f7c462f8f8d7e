"""DXF drawings of the wheel and the driver (ezdxf), in millimetres.

Layers: WHEEL, DRIVER (the locking disc, in the wheel's plane), CRANK (the crank plate, in its
own plane), PIN, CENTER (centre lines, linetype CENTER) and CONSTRUCTION (pin-centre paths,
locking circle, crank circle; linetype DASHED). The first four are the CAM layers:
``wheel.dxf`` and ``driver.dxf`` hold every part once, apart from the others (the driver's
parts side by side, :func:`driver_layout`), so that no two entities on them coincide;
``assembly.dxf`` shows the parts in place, overlapping as mounted (the crank plate's bore and
hub behind the disc, the pin in its hole): a drawing to check the fit, not a CAM file.
Lines are LINE entities, arcs true ARC (or CIRCLE) entities, and the sampled curves (the curved
flank sections, the relief) LWPOLYLINE entities whose chords deviate less than the chord
tolerance (1 micrometre by default) from the exact curve. $INSUNITS = 4 (mm),
$MEASUREMENT = 1 (metric). The layers' lineweights follow ISO 128: 0.5 mm for the outlines,
0.25 mm for centre, construction and dimension lines, 0.35 mm for the title block. Files are
written atomically.

Each file is a sheet (:mod:`genevakit.cad.sheet`, unless ``sheet=False``): DIMENSION entities
(ezdxf's linear, aligned, radius and diameter dimensions, measured from defpoints taken from
the model) on the layer DIMENSIONS, and a frame and a title block (design, part, material,
thickness, scale 1:1, units mm, date, genevakit version) below the drawing on the layer TITLE;
the modelspace's drawing limits are the sheet. Neither touches the CAM layers: switch
DIMENSIONS and TITLE off for cutting. The documents themselves (:func:`wheel_document`,
:func:`driver_document`, :func:`assembly_document`) are what :mod:`~genevakit.cad.svg_export`
renders.

:func:`read_outlines` reads the closed outlines of a layer back (used by the tests and handy
for checking a drawing after it went through another CAD program).
"""

from __future__ import annotations

import math
import os
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray
from shapely.geometry import Polygon

from ..errors import OutputError
from ..io import atomic_path
from .geometry import Arc, Line, Part, Polyline, Profile
from .model import CadModel
from .sheet import (
    Dimension,
    SheetInfo,
    assembly_dimensions,
    driver_dimensions,
    layout,
    sheet_info,
    wheel_dimensions,
)

# lineweights in 1/100 mm (ISO 128: outlines thick, centre, construction and dimension lines
# thin)
LAYERS: dict[str, dict[str, Any]] = {
    "WHEEL": {"color": 5, "lineweight": 50},
    "DRIVER": {"color": 3, "lineweight": 50},
    "CRANK": {"color": 4, "lineweight": 50},
    "PIN": {"color": 1, "lineweight": 50},
    "CENTER": {"color": 8, "linetype": "CENTER", "lineweight": 25},
    "CONSTRUCTION": {"color": 9, "linetype": "DASHED", "lineweight": 25},
    "DIMENSIONS": {"color": 6, "lineweight": 25},
    "TITLE": {"color": 7, "lineweight": 35},
}


def _new_doc() -> Any:
    import ezdxf
    from ezdxf import units

    doc = ezdxf.new("R2010", setup=True)
    doc.units = units.MM
    doc.header["$MEASUREMENT"] = 1
    doc.header["$LUNITS"] = 2
    for name, attrs in LAYERS.items():
        doc.layers.add(name, **attrs)
    return doc


def add_profile(msp: Any, profile: Profile, layer: str) -> int:
    """Add a profile's primitives as LINE / ARC / CIRCLE / LWPOLYLINE; returns the count.

    Parameters
    ----------
    msp : ezdxf modelspace
        Where the entities go (drawing units mm).
    profile : Profile
        The closed loop. [mm]
    layer : str
        DXF layer name.

    Returns
    -------
    int
        Number of entities added (one per primitive).
    """
    n = 0
    for it in profile.items:
        attribs = {"layer": layer}
        if isinstance(it, Line):
            msp.add_line(it.start, it.end, dxfattribs=attribs)
        elif isinstance(it, Arc):
            if abs(abs(it.sweep) - 2.0 * math.pi) < 1e-12:
                msp.add_circle(it.center, it.radius, dxfattribs=attribs)
            else:
                a0, a1 = (it.start_angle, it.end_angle) if it.sweep > 0 else \
                    (it.end_angle, it.start_angle)
                msp.add_arc(it.center, it.radius, math.degrees(a0), math.degrees(a1),
                            dxfattribs=attribs)
        elif isinstance(it, Polyline):
            msp.add_lwpolyline(it.vertices, format="xy", dxfattribs=attribs)
        n += 1
    return n


def add_part(msp: Any, part: Part, layer: str) -> int:
    """Add every profile of ``part`` (outer, then holes) to the modelspace on ``layer``.

    Parameters
    ----------
    msp : ezdxf modelspace
        Where the entities go (drawing units mm).
    part : Part
        The part. [mm]
    layer : str
        DXF layer name.

    Returns
    -------
    int
        Number of entities added.
    """
    return sum(add_profile(msp, p, layer) for p in part.profiles())


def _cross(msp: Any, center: Sequence[float], size: float) -> None:
    x, y = center
    msp.add_line((x - size, y), (x + size, y), dxfattribs={"layer": "CENTER"})
    msp.add_line((x, y - size), (x, y + size), dxfattribs={"layer": "CENTER"})


def add_dimensions(msp: Any, dims: Sequence[Dimension], height_mm: float) -> list[Any]:
    """Add ``dims`` as rendered DIMENSION entities on the layer DIMENSIONS.

    Parameters
    ----------
    msp : ezdxf modelspace
        Where the entities go (drawing units mm).
    dims : sequence of Dimension
        The dimensions (:mod:`genevakit.cad.sheet`). [mm]
    height_mm : float
        Text and arrow height. [mm]

    Returns
    -------
    list
        The ezdxf DIMENSION entities, in the order of ``dims``.
    """
    attribs = {"layer": "DIMENSIONS"}
    # dimlfac 1: the EZDXF styles scale metres to centimetres; the drawing is in mm
    style = {"dimlfac": 1.0, "dimtxt": height_mm, "dimasz": height_mm, "dimdec": 2,
             "dimexo": 0.5 * height_mm, "dimexe": 0.5 * height_mm, "dimgap": 0.3 * height_mm}
    out = []
    for d in dims:
        if d.kind == "linear":
            dim = msp.add_linear_dim(base=d.line[0], p1=d.p1, p2=d.p2, angle=d.angle_deg,
                                     override=style, dxfattribs=attribs)
        elif d.kind == "aligned":
            dim = msp.add_aligned_dim(p1=d.p1, p2=d.p2, distance=d.offset_mm,
                                      override=style, dxfattribs=attribs)
        elif d.kind == "radius":
            dim = msp.add_radius_dim(center=d.p1, mpoint=d.p2, override=style,
                                     dxfattribs=attribs)
        elif d.kind == "diameter":
            dim = msp.add_diameter_dim_2p(d.p1, d.p2, override=style, dxfattribs=attribs)
        else:  # pragma: no cover - the sheet module makes only these
            raise ValueError(f"unknown dimension kind {d.kind!r}")
        dim.render()
        out.append(dim.dimension)
    return out


def add_sheet(msp: Any, info: SheetInfo, dims: Sequence[Dimension] = (),
              margin_mm: float = 5.0) -> tuple[float, float, float, float]:
    """Dimension the drawing in ``msp`` and put a frame and a title block around it.

    The dimensions go on the layer DIMENSIONS; the frame and the title block (below the
    drawing's extents, dimensions included, at the lower right) on the layer TITLE. The
    modelspace's drawing limits (LIMMIN, LIMMAX) become the sheet (the frame and a margin).

    Parameters
    ----------
    msp : ezdxf modelspace
        The drawing (drawing units mm).
    info : SheetInfo
        The title block's content.
    dims : sequence of Dimension, optional
        The dimensions to add (default none). [mm]
    margin_mm : float, optional
        Gap between the drawing and the frame (default 5). [mm]

    Returns
    -------
    tuple of float
        The title block's rectangle (x0, y0, x1, y1). [mm]
    """
    from ezdxf import bbox
    from ezdxf.enums import TextEntityAlignment

    cache = bbox.Cache()  # the second extents reuses the first's boxes (flattened outlines)
    ext = bbox.extents(msp, cache=cache)
    drawing = (ext.extmin.x, ext.extmin.y, ext.extmax.x, ext.extmax.y)
    h = layout(drawing, info, margin_mm).text_height_mm
    if dims:
        add_dimensions(msp, dims, h)
        ext = bbox.extents(msp, cache=cache)
        drawing = (ext.extmin.x, ext.extmin.y, ext.extmax.x, ext.extmax.y)
    lay = layout(drawing, info, margin_mm, h)
    # the drawing limits: the sheet, as printed, grown to whole tenths of a mm (the size of
    # the SVG's page, which ezdxf's drawing add-on rounds to 0.1 mm)
    sx0, sy0, sx1, sy1 = lay.sheet
    msp.reset_limits((math.floor(10.0 * sx0) / 10.0, math.floor(10.0 * sy0) / 10.0),
                     (math.ceil(10.0 * sx1) / 10.0, math.ceil(10.0 * sy1) / 10.0))
    attribs = {"layer": "TITLE"}
    fx0, fy0, fx1, fy1 = lay.frame
    msp.add_lwpolyline([(fx0, fy0), (fx1, fy0), (fx1, fy1), (fx0, fy1)], close=True,
                       dxfattribs=attribs)
    tx0, ty0, tx1, ty1 = lay.title
    msp.add_lwpolyline([(tx0, ty0), (tx1, ty0), (tx1, ty1), (tx0, ty1)], close=True,
                       dxfattribs=attribs)
    xs = tx0 + lay.label_width_mm
    msp.add_line((xs, ty0), (xs, ty1), dxfattribs=attribs)
    for k, (label, value) in enumerate(info.rows()):
        y = ty1 - (k + 0.5) * lay.row_height_mm
        if k:
            yl = ty1 - k * lay.row_height_mm
            msp.add_line((tx0, yl), (tx1, yl), dxfattribs=attribs)
        for x, text in ((tx0, label), (xs, value)):
            msp.add_text(text, height=lay.text_height_mm, dxfattribs=attribs).set_placement(
                (x + 0.5 * lay.text_height_mm, y), align=TextEntityAlignment.MIDDLE_LEFT)
    return lay.title


def _save(doc: Any, path: str | os.PathLike[str]) -> Path:
    auditor = doc.audit()
    if auditor.has_errors:
        raise OutputError(f"DXF audit failed for {str(path)!r}: "
                          f"{[str(e.message) for e in auditor.errors][:3]}")
    with atomic_path(path) as tmp:
        doc.saveas(tmp)
    return Path(path)


def _wheel_entities(msp: Any, model: CadModel, angle: float = 0.0) -> None:
    w = model.wheel
    part = w.part.transformed(angle)
    add_part(msp, part, "WHEEL")
    size = 1.08 * w.outer_radius_mm
    _cross(msp, (0.0, 0.0), size)
    for k in range(w.slots):
        th = angle + k * w.pitch
        c, s = math.cos(th), math.sin(th)
        r0, r1 = w.slot_depth_mm - 0.1 * w.slot_half_width_mm, size
        if k:
            msp.add_line((r0 * c, r0 * s), (r1 * c, r1 * s), dxfattribs={"layer": "CENTER"})
    path = w.entry_path_mm
    rot = np.array([[math.cos(angle), -math.sin(angle)], [math.sin(angle), math.cos(angle)]])
    for sign in (1.0, -1.0):
        p = (path * np.array([1.0, sign])) @ rot.T
        msp.add_lwpolyline(p.tolist(), format="xy", dxfattribs={"layer": "CONSTRUCTION"})
    lc = np.asarray(w.lock_center_mm) @ rot.T
    msp.add_circle(tuple(lc), w.lock_radius_mm, dxfattribs={"layer": "CONSTRUCTION"})


def _driver_entities(msp: Any, model: CadModel, angle: float = 0.0,
                     offset: tuple[float, float] = (0.0, 0.0)) -> None:
    dr = model.driver
    add_part(msp, dr.disc.transformed(angle, offset), "DRIVER")
    add_part(msp, dr.crank.transformed(angle, offset), "CRANK")
    add_part(msp, dr.pin.transformed(angle, offset), "PIN")
    ox, oy = offset
    c, s = math.cos(angle), math.sin(angle)
    b = dr.crank_radius_mm
    pin = (ox + b * c, oy + b * s)
    _cross(msp, offset, 1.1 * dr.locking_disc_radius_mm)
    _cross(msp, pin, 1.5 * model.design.pin_radius_mm)
    msp.add_line(offset, pin, dxfattribs={"layer": "CENTER"})
    msp.add_circle(offset, b, dxfattribs={"layer": "CONSTRUCTION"})
    msp.add_circle(offset, dr.locking_disc_radius_mm, dxfattribs={"layer": "CONSTRUCTION"})


def wheel_document(model: CadModel, *, design: str | None = None,
                   material: str | None = None, date: str | None = None,
                   sheet: bool = True) -> Any:
    """The wheel's drawing as an ezdxf document (what :func:`write_wheel_dxf` writes).

    Parameters
    ----------
    model : CadModel
        The model.
    design : str or None, optional
        Design name for the title block (default None: ``"unnamed"``).
    material : str or None, optional
        Material line for the title block (default None: the sizing's default material).
    date : str or None, optional
        Date for the title block (default None: today, UTC).
    sheet : bool, optional
        Add the dimensions, frame and title block (default True).

    Returns
    -------
    ezdxf.document.Drawing
        The document (drawing units mm).
    """
    doc = _new_doc()
    _wheel_entities(doc.modelspace(), model)
    if sheet:
        add_sheet(doc.modelspace(), sheet_info(model, "wheel", design, material, date),
                  wheel_dimensions(model))
    return doc


def write_wheel_dxf(model: CadModel, path: str | os.PathLike[str], *,
                    design: str | None = None, material: str | None = None,
                    date: str | None = None, sheet: bool = True) -> Path:
    """The wheel alone, centred at the origin, slot 0 along +x; dimensioned: outer radius,
    bore, slot width and depth, locking arc radius.

    Parameters
    ----------
    model : CadModel
        The model.
    path : str or os.PathLike
        The DXF file to write.
    design : str or None, optional
        Design name for the title block (default None: ``"unnamed"``).
    material : str or None, optional
        Material line for the title block (default None: the sizing's default material).
    date : str or None, optional
        Date for the title block (default None: today, UTC).
    sheet : bool, optional
        Add the dimensions, frame and title block (default True).

    Returns
    -------
    pathlib.Path
        ``path``.

    Raises
    ------
    OutputError
        If the drawing fails ezdxf's audit or cannot be written.
    """
    return _save(wheel_document(model, design=design, material=material, date=date,
                                sheet=sheet), path)


def driver_layout(model: CadModel) -> dict[str, tuple[float, float]]:
    """Where driver.dxf places each driver part (offset of its own axis, mm): the locking disc
    at the origin, the crank plate beside it along +x, the pin beside the crank plate, each
    apart by a tenth of the disc radius (at least 5 mm), so that no two parts share an edge.

    Parameters
    ----------
    model : CadModel
        The model.

    Returns
    -------
    dict of str to tuple of float
        ``locking_disc``, ``crank`` and ``pin`` to the (x, y) offset of the part's axis. [mm]
    """
    dr = model.driver
    rl, b = dr.locking_disc_radius_mm, dr.crank_radius_mm
    hub = model.resolved.crank_hub_radius_mm or rl
    boss = 0.5 * model.resolved.crank_arm_width_mm
    r = model.design.pin_radius_mm
    gap = max(5.0, 0.1 * rl)
    x_crank = rl + gap + hub
    return {"locking_disc": (0.0, 0.0), "crank": (x_crank, 0.0),
            "pin": (x_crank + b + boss + gap + r - b, 0.0)}


def driver_document(model: CadModel, *, design: str | None = None,
                    material: str | None = None, date: str | None = None,
                    sheet: bool = True) -> Any:
    """The driver's drawing as an ezdxf document (what :func:`write_driver_dxf` writes).

    Parameters
    ----------
    model : CadModel
        The model.
    design : str or None, optional
        Design name for the title block (default None: ``"unnamed"``).
    material : str or None, optional
        Material line for the title block (default None: the sizing's default material).
    date : str or None, optional
        Date for the title block (default None: today, UTC).
    sheet : bool, optional
        Add the dimensions, frame and title block (default True).

    Returns
    -------
    ezdxf.document.Drawing
        The document (drawing units mm).
    """
    doc = _new_doc()
    msp = doc.modelspace()
    dr = model.driver
    at = driver_layout(model)
    add_part(msp, dr.disc.transformed(0.0, at["locking_disc"]), "DRIVER")
    add_part(msp, dr.crank.transformed(0.0, at["crank"]), "CRANK")
    add_part(msp, dr.pin.transformed(0.0, at["pin"]), "PIN")
    rl, b, r = dr.locking_disc_radius_mm, dr.crank_radius_mm, model.design.pin_radius_mm
    _cross(msp, at["locking_disc"], 1.1 * rl)
    msp.add_circle(at["locking_disc"], rl, dxfattribs={"layer": "CONSTRUCTION"})
    xc, yc = at["crank"]
    _cross(msp, (xc, yc), 0.5 * rl)
    _cross(msp, (xc + b, yc), 1.5 * r)
    msp.add_line((xc, yc), (xc + b, yc), dxfattribs={"layer": "CENTER"})
    msp.add_circle((xc, yc), b, dxfattribs={"layer": "CONSTRUCTION"})
    xp, yp = at["pin"]
    _cross(msp, (xp + b, yp), 1.5 * r)
    if sheet:
        add_sheet(msp, sheet_info(model, "driver", design, material, date),
                  driver_dimensions(model, at))
    return doc


def write_driver_dxf(model: CadModel, path: str | os.PathLike[str], *,
                     design: str | None = None, material: str | None = None,
                     date: str | None = None, sheet: bool = True) -> Path:
    """The driver's parts as they are cut, each once and apart from the others (CAM layers
    DRIVER, CRANK, PIN share no entity): the locking disc with its crank axis at the origin,
    the crank plate beside it along +x (its axis at ``driver_layout(model)["crank"]``, pin hole
    on +x), the pin beside that. The assembly drawing shows them in place. Dimensioned: pin
    diameter, locking disc radius, bore, crank radius b.

    Parameters
    ----------
    model : CadModel
        The model.
    path : str or os.PathLike
        The DXF file to write.
    design : str or None, optional
        Design name for the title block (default None: ``"unnamed"``).
    material : str or None, optional
        Material line for the title block (default None: the sizing's default material).
    date : str or None, optional
        Date for the title block (default None: today, UTC).
    sheet : bool, optional
        Add the dimensions, frame and title block (default True).

    Returns
    -------
    pathlib.Path
        ``path``.

    Raises
    ------
    OutputError
        If the drawing fails ezdxf's audit or cannot be written.
    """
    return _save(driver_document(model, design=design, material=material, date=date,
                                 sheet=sheet), path)


def assembly_document(model: CadModel, alpha: float | None = None, *,
                      design: str | None = None, material: str | None = None,
                      date: str | None = None, sheet: bool = True) -> Any:
    """The assembly's drawing as an ezdxf document (what :func:`write_assembly_dxf` writes).

    Parameters
    ----------
    model : CadModel
        The model.
    alpha : float or None, optional
        Crank angle (default None: -alpha0). [rad]
    design : str or None, optional
        Design name for the title block (default None: ``"unnamed"``).
    material : str or None, optional
        Material line for the title block (default None: the sizing's default material).
    date : str or None, optional
        Date for the title block (default None: today, UTC).
    sheet : bool, optional
        Add the dimensions, frame and title block (default True).

    Returns
    -------
    ezdxf.document.Drawing
        The document (drawing units mm).
    """
    from .model import wheel_angle

    al = -model.design.alpha0 if alpha is None else alpha
    doc = _new_doc()
    msp = doc.modelspace()
    _wheel_entities(msp, model, wheel_angle(model, al))
    a = model.design.center_distance_mm
    _driver_entities(msp, model, math.pi - al, (a, 0.0))
    msp.add_line((0.0, 0.0), (a, 0.0), dxfattribs={"layer": "CENTER"})
    if sheet:
        add_sheet(msp, sheet_info(model, "assembly", design, material, date),
                  assembly_dimensions(model))
    return doc


def write_assembly_dxf(model: CadModel, path: str | os.PathLike[str],
                       alpha: float | None = None, *, design: str | None = None,
                       material: str | None = None, date: str | None = None,
                       sheet: bool = True) -> Path:
    """Wheel and driver in place at crank angle alpha [rad] (default -alpha0: pin entering),
    on a sheet of their own (the file) with the centre distance dimensioned.

    Parameters
    ----------
    model : CadModel
        The model.
    path : str or os.PathLike
        The DXF file to write.
    alpha : float or None, optional
        Crank angle (default None: -alpha0). [rad]
    design : str or None, optional
        Design name for the title block (default None: ``"unnamed"``).
    material : str or None, optional
        Material line for the title block (default None: the sizing's default material).
    date : str or None, optional
        Date for the title block (default None: today, UTC).
    sheet : bool, optional
        Add the dimensions, frame and title block (default True).

    Returns
    -------
    pathlib.Path
        ``path``.

    Raises
    ------
    OutputError
        If the drawing fails ezdxf's audit or cannot be written.
    """
    return _save(assembly_document(model, alpha, design=design, material=material,
                                   date=date, sheet=sheet), path)


# --- reading back -----------------------------------------------------------------------------
def _entity_points(e: Any, tol: float) -> NDArray[np.float64] | None:
    kind = e.dxftype()
    if kind == "LINE":
        return np.array([[e.dxf.start.x, e.dxf.start.y], [e.dxf.end.x, e.dxf.end.y]])
    if kind == "ARC":
        a0 = math.radians(e.dxf.start_angle)
        a1 = math.radians(e.dxf.end_angle)
        sweep = (a1 - a0) % (2.0 * math.pi) or 2.0 * math.pi
        arc = Arc((e.dxf.center.x, e.dxf.center.y), e.dxf.radius, a0, sweep)
        return arc.points(tol)
    if kind == "CIRCLE":
        arc = Arc((e.dxf.center.x, e.dxf.center.y), e.dxf.radius, 0.0, 2.0 * math.pi)
        return arc.points(tol)
    if kind == "LWPOLYLINE":
        return np.array([(p[0], p[1]) for p in e.get_points("xy")])
    return None


def _chain(pieces: list[NDArray[np.float64]], eps: float) -> list[NDArray[np.float64]]:
    """Chain open pieces end to end into closed rings (pieces may be reversed)."""
    rings: list[NDArray[np.float64]] = []
    todo = list(pieces)
    while todo:
        cur = todo.pop(0)
        while np.hypot(*(cur[0] - cur[-1])) > eps:
            for i, p in enumerate(todo):
                if np.hypot(*(p[0] - cur[-1])) <= eps:
                    cur = np.concatenate([cur, p[1:]])
                    todo.pop(i)
                    break
                if np.hypot(*(p[-1] - cur[-1])) <= eps:
                    cur = np.concatenate([cur, p[::-1][1:]])
                    todo.pop(i)
                    break
            else:
                raise OutputError("DXF outline is not closed: a piece has no continuation at "
                                  f"({cur[-1][0]:.6f}, {cur[-1][1]:.6f})")
        rings.append(cur)
    return rings


def read_outlines(path: str | os.PathLike[str], layer: str, tol: float = 0.001,
                  eps: float = 1e-6) -> list[Polygon]:
    """The closed outlines of ``layer`` in a DXF file as shapely polygons (holes nested).

    Parameters
    ----------
    path : str or os.PathLike
        The DXF file.
    layer : str
        DXF layer name.
    tol : float, optional
        Chord tolerance the arcs and circles are sampled at (default 0.001). [mm]
    eps : float, optional
        Largest gap between the ends of two entities that are chained (default 1e-6). [mm]

    Returns
    -------
    list of shapely.geometry.Polygon
        The outlines, largest first, each ring inside an outline (and not inside one of
        its holes) as a hole of it. [mm]

    Raises
    ------
    OutputError
        If the layer's entities do not chain into closed rings.
    """
    import ezdxf

    doc = ezdxf.readfile(str(path))
    pieces = []
    for e in doc.modelspace().query(f'*[layer=="{layer}"]'):
        p = _entity_points(e, tol)
        if p is not None:
            pieces.append(p)
    rings = [Polygon(r) for r in _chain(pieces, eps)]
    rings.sort(key=lambda p: p.area, reverse=True)
    polys: list[tuple[Polygon, list[Polygon]]] = []
    for ring in rings:
        for outer, holes in polys:
            if outer.contains(ring.representative_point()) and not any(
                    h.contains(ring.representative_point()) for h in holes):
                holes.append(ring)
                break
        else:
            polys.append((ring, []))
    return [Polygon(o.exterior.coords, [h.exterior.coords for h in hs]) for o, hs in polys]


def entity_counts(path: str | os.PathLike[str]) -> dict[tuple[str, str], int]:
    """(layer, entity type) -> count of a DXF file's modelspace.

    Parameters
    ----------
    path : str or os.PathLike
        The DXF file.

    Returns
    -------
    dict of (str, str) to int
        (layer, DXF entity type, e.g. ``"LINE"``) to the number of such entities.
    """
    import ezdxf

    doc = ezdxf.readfile(str(path))
    out: dict[tuple[str, str], int] = {}
    for e in doc.modelspace():
        key = (e.dxf.layer, e.dxftype())
        out[key] = out.get(key, 0) + 1
    return out


def write_all(model: CadModel, out_dir: str | os.PathLike[str], *,
              design: str | None = None, material: str | None = None) -> Iterable[Path]:
    """wheel.dxf, driver.dxf and assembly.dxf in ``out_dir``.

    Parameters
    ----------
    model : CadModel
        The model.
    out_dir : str or os.PathLike
        The output folder (created if missing).
    design : str or None, optional
        Design name for the title blocks (default None: ``"unnamed"``).
    material : str or None, optional
        Material line for the title blocks (default None: the sizing's default material).

    Returns
    -------
    list of pathlib.Path
        The three files written.
    """
    d = Path(out_dir)
    kw: dict[str, Any] = {"design": design, "material": material}
    return [write_wheel_dxf(model, d / "wheel.dxf", **kw),
            write_driver_dxf(model, d / "driver.dxf", **kw),
            write_assembly_dxf(model, d / "assembly.dxf", **kw)]
