"""SVG drawings of the wheel, the driver and the assembly: the DXF sheets, rendered by ezdxf.

Each SVG is the DXF document of the same name (:func:`~genevakit.cad.dxf_export.wheel_document`,
:func:`~genevakit.cad.dxf_export.driver_document`,
:func:`~genevakit.cad.dxf_export.assembly_document`) drawn by ezdxf's drawing add-on (its
``Frontend`` and SVG backend), so there is one drawing: the SVG shows what the DXF holds, the
outlines, the centre and construction lines, the DIMENSION entities with their arrows and text,
the frame and the title block.

The page is the DXF modelspace's drawing limits (LIMMIN, LIMMAX: the sheet) at 1:1; its width
and height are given in mm, so a viewer or printer at 100 % shows the parts at their true size.
The viewBox is ezdxf's: integer units, ``viewBox`` width / ``width`` of them per mm.

The SVG backend is ezdxf's with three changes: one group per DXF layer (``<g class="layer
WHEEL">``, an Inkscape layer of that name, so DIMENSIONS and TITLE can be switched off before
cutting, as in the DXF); colours and widths as presentation attributes on each path instead of
ezdxf's style classes (several sheets inlined in one HTML page would restyle each other); and
each text and each dimension a group (class ``text`` or ``dimension``) whose ``<title>`` is its
text. Text is drawn as glyph outlines (ezdxf's rendering: the same in every viewer and
printer). The DXF layer colours (ACI, meant for a dark CAD screen: cyan, green, white) are
replaced by darker ones readable on white (:data:`LAYER_COLORS`); the line widths are the
layers' lineweights (outlines 0.5 mm, thin lines 0.25 mm) grown with the text on a large sheet.

:func:`profile_path` and :func:`part_path` give SVG path data of the model's outlines (exact
arcs), for the animation of the report and the live designer.
"""

from __future__ import annotations

import math
import os
import xml.etree.ElementTree as ET
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from ..io import write_text
from .geometry import Arc, Line, Part, Polyline, Profile
from .model import CadModel

#: Stroke and text colour of each DXF layer in the SVG (on white). [#rrggbb]
LAYER_COLORS = {
    "WHEEL": "#0b3d91",
    "DRIVER": "#1b6e1b",
    "CRANK": "#00616b",
    "PIN": "#9b1c1c",
    "CENTER": "#5a5a5a",
    "CONSTRUCTION": "#8a8a8a",
    "DIMENSIONS": "#a0148c",
    "TITLE": "#000000",
}
MARGIN_MM = 5.0  #: margin around a drawing without a sheet (``sheet=False``) [mm]
_INKSCAPE = "http://www.inkscape.org/namespaces/inkscape"


def _f(v: float) -> str:
    return f"{v:.6f}".rstrip("0").rstrip(".") if abs(v) > 5e-7 else "0"


def profile_path(profile: Profile) -> str:
    """SVG path data of a closed profile (mm, y up).

    Parameters
    ----------
    profile : Profile
        The closed loop. [mm]

    Returns
    -------
    str
        Path data: a move-to, line-to for lines and polylines, elliptical-arc commands for
        arcs (a full circle in two halves), and ``Z``.
    """
    items = profile.items
    x0, y0 = items[0].start
    out = [f"M {_f(x0)} {_f(y0)}"]
    for it in items:
        if isinstance(it, Line):
            out.append(f"L {_f(it.end[0])} {_f(it.end[1])}")
        elif isinstance(it, Arc):
            pieces = 2 if abs(it.sweep) > math.pi else 1  # SVG cannot draw a full circle
            for k in range(pieces):
                a1 = it.start_angle + it.sweep * (k + 1) / pieces
                x, y = it.at(a1)
                large = 1 if abs(it.sweep) / pieces > math.pi else 0
                sweep = 1 if it.sweep > 0 else 0
                out.append(f"A {_f(it.radius)} {_f(it.radius)} 0 {large} {sweep} {_f(x)} {_f(y)}")
        elif isinstance(it, Polyline):
            out.append("L " + " ".join(f"{_f(x)} {_f(y)}" for x, y in it.vertices[1:]))
    out.append("Z")
    return " ".join(out)


def part_path(part: Part) -> str:
    """SVG path data of every profile of ``part`` (outer, then holes), in mm.

    Parameters
    ----------
    part : Part
        The part. [mm]

    Returns
    -------
    str
        The ``d`` attribute of one ``<path>`` (drawn with the even-odd fill rule).
    """
    return " ".join(profile_path(p) for p in part.profiles())


def _texts(msp: Any) -> dict[str, tuple[str, str]]:
    """Handle of each TEXT, MTEXT and DIMENSION entity -> (group class, its text as shown)."""
    out: dict[str, tuple[str, str]] = {}
    for e in msp.query("TEXT MTEXT"):
        out[e.dxf.handle] = ("text", e.plain_text())
    for dim in msp.query("DIMENSION"):
        block = dim.get_geometry_block()
        shown = [t.plain_text() for t in block.query("MTEXT")] if block is not None else []
        out[dim.dxf.handle] = ("dimension", " ".join(shown))
    return out


def _backend(texts: Mapping[str, tuple[str, str]], owners: Mapping[str, str]) -> Any:
    """ezdxf's SVG backend with a group per layer (``owners``: handle of each top-level entity
    -> its layer), presentation attributes and text groups (``texts``: :func:`_texts`)."""
    from ezdxf.addons.drawing import layout, svg

    class LayerGroups(svg.SVGRenderBackend):
        def __init__(self, page: layout.Page, settings: layout.Settings) -> None:
            super().__init__(page, settings)
            self.root.set("xmlns:inkscape", _INKSCAPE)
            self.root.remove(self.entities)  # the layers go under the root (Inkscape layers)
            self.layers: dict[str, ET.Element] = {}
            self.items: dict[str, ET.Element] = {}

        def color(self, properties: Any) -> str:
            layer = owners.get(properties.handle, properties.layer)
            return LAYER_COLORS.get(layer) or self.resolve_color(properties.color)[0]

        def parent(self, properties: Any) -> ET.Element:
            # the top-level entity's layer (a DIMENSION's block content is on layer 0, which
            # in a block stands for the layer of the entity using the block)
            layer = owners.get(properties.handle, properties.layer)
            group = self.layers.get(layer)
            if group is None:
                group = self.layers[layer] = ET.SubElement(self.root, "g", {
                    "class": f"layer {layer}", "inkscape:groupmode": "layer",
                    "inkscape:label": layer, "stroke-linecap": "round",
                    "stroke-linejoin": "round", "fill-rule": "evenodd"})
            if properties.handle not in texts:
                return group
            item = self.items.get(properties.handle)
            if item is None:
                kind, text = texts[properties.handle]
                item = self.items[properties.handle] = ET.SubElement(group, "g", {"class": kind})
                ET.SubElement(item, "title").text = text
            return item

        def add_strokes(self, d: str, properties: Any) -> None:
            if d:
                ET.SubElement(self.parent(properties), "path", {
                    "d": d, "fill": "none", "stroke": self.color(properties),
                    "stroke-width": str(self.resolve_stroke_width(properties.lineweight))})

        def add_filling(self, d: str, properties: Any) -> None:
            if d:
                ET.SubElement(self.parent(properties), "path", {
                    "d": d, "fill": self.color(properties)})

    class Backend(svg.SVGBackend):
        @staticmethod
        def make_backend(page: layout.Page, settings: layout.Settings) -> LayerGroups:
            return LayerGroups(page, settings)

    return Backend()


def sheet_box(doc: Any) -> tuple[float, float, float, float]:
    """The part of a DXF document an SVG shows: its drawing limits if it is a sheet (it has a
    title block), else its extents grown by :data:`MARGIN_MM` (and to whole tenths of a mm).

    Parameters
    ----------
    doc : ezdxf.document.Drawing
        The document (drawing units mm).

    Returns
    -------
    tuple of float
        (x0, y0, x1, y1). [mm]
    """
    from ezdxf import bbox

    msp = doc.modelspace()
    if len(msp.query('*[layer=="TITLE"]')):
        lim = msp.dxf_layout.dxf
        return (lim.limmin[0], lim.limmin[1], lim.limmax[0], lim.limmax[1])
    ext = bbox.extents(msp)
    # whole tenths of a mm, as a sheet's limits (ezdxf's drawing add-on rounds the page so)
    return (math.floor(10.0 * (ext.extmin.x - MARGIN_MM)) / 10.0,
            math.floor(10.0 * (ext.extmin.y - MARGIN_MM)) / 10.0,
            math.ceil(10.0 * (ext.extmax.x + MARGIN_MM)) / 10.0,
            math.ceil(10.0 * (ext.extmax.y + MARGIN_MM)) / 10.0)


def document_svg(doc: Any, title: str = "") -> str:
    """A DXF document's modelspace as SVG, at 1:1 in mm (its :func:`sheet_box`).

    Parameters
    ----------
    doc : ezdxf.document.Drawing
        The document (drawing units mm).
    title : str, optional
        The SVG's ``<title>`` (default ``""``: none).

    Returns
    -------
    str
        The SVG text: width and height in mm, one group per layer.
    """
    from ezdxf.addons.drawing import Frontend, RenderContext, config, layout
    from ezdxf.math import BoundingBox2d

    msp = doc.modelspace()
    x0, y0, x1, y1 = sheet_box(doc)
    ctx = RenderContext(doc)
    heights = [e.dxf.height for e in msp.query('TEXT[layer=="TITLE"]')]
    cfg = config.Configuration(background_policy=config.BackgroundPolicy.WHITE,
                               lineweight_scaling=max(1.0, max(heights, default=2.5) / 2.5))
    backend = _backend(_texts(msp), {e.dxf.handle: e.dxf.layer for e in msp})
    Frontend(ctx, backend, config=cfg).draw_layout(msp)
    page = layout.Page(x1 - x0, y1 - y0, layout.Units.mm, margins=layout.Margins.all(0))
    root = backend.get_xml_root_element(
        page, settings=layout.Settings(fit_page=False, scale=1.0),
        render_box=BoundingBox2d([(x0, y0), (x1, y1)]))
    for defs in root.findall("defs"):
        if not len(defs):
            root.remove(defs)
    if title:
        caption = ET.Element("title")
        caption.text = title
        root.insert(0, caption)
    return ET.tostring(root, encoding="unicode", xml_declaration=True)


def model_svgs(model: CadModel, alpha: float | None = None, *, design: str | None = None,
               material: str | None = None, date: str | None = None,
               sheet: bool = True) -> dict[str, str]:
    """SVG documents of the wheel, the driver and the assembly at crank angle ``alpha``
    [rad] (default -alpha0, the pin entering): name -> text. Each is its DXF sheet
    (:mod:`~genevakit.cad.dxf_export`) rendered by ezdxf, with its frame, title block and
    main dimensions (unless ``sheet=False``).

    Parameters
    ----------
    model : CadModel
        The model.
    alpha : float or None, optional
        Crank angle of the assembly (default None: -alpha0). [rad]
    design : str or None, optional
        Design name for the title blocks (default None: ``"unnamed"``).
    material : str or None, optional
        Material line for the title blocks (default None: the sizing's default material).
    date : str or None, optional
        Date for the title blocks (default None: today, UTC).
    sheet : bool, optional
        Draw the dimensions, frames and title blocks (default True).

    Returns
    -------
    dict of str to str
        ``wheel``, ``driver`` and ``assembly`` to their SVG text.
    """
    from . import dxf_export

    kw: dict[str, Any] = {"design": design, "material": material, "date": date,
                          "sheet": sheet}
    al = -model.design.alpha0 if alpha is None else alpha
    kind = model.kind
    return {
        "wheel": document_svg(dxf_export.wheel_document(model, **kw),
                              f"Geneva wheel ({kind})"),
        "driver": document_svg(dxf_export.driver_document(model, **kw),
                               f"Geneva driver ({kind})"),
        "assembly": document_svg(
            dxf_export.assembly_document(model, al, **kw),
            f"Geneva assembly ({kind}), crank angle {math.degrees(al):.2f} deg"),
    }


def write_svgs(model: CadModel, out_dir: str | os.PathLike[str],
               alpha: float | None = None, *, design: str | None = None,
               material: str | None = None, date: str | None = None) -> list[Path]:
    """wheel.svg, driver.svg and assembly.svg (at crank angle alpha, default -alpha0): the DXF
    sheets (frame, title block, main dimensions) rendered by ezdxf, at 1:1 in mm.

    Parameters
    ----------
    model : CadModel
        The model.
    out_dir : str or os.PathLike
        The output folder (created if missing).
    alpha : float or None, optional
        Crank angle of the assembly (default None: -alpha0). [rad]
    design : str or None, optional
        Design name for the title blocks (default None: ``"unnamed"``).
    material : str or None, optional
        Material line for the title blocks (default None: the sizing's default material).
    date : str or None, optional
        Date for the title blocks (default None: today, UTC).

    Returns
    -------
    list of pathlib.Path
        The files written.
    """
    d = Path(out_dir)
    texts = model_svgs(model, alpha, design=design, material=material, date=date)
    return [write_text(d / f"{name}.svg", text) for name, text in texts.items()]
