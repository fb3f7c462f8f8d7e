"""Workshop drawings: DXF dimensions, title blocks, sheets that do not overlap."""

from __future__ import annotations

import datetime
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Any

import ezdxf
import pytest
import svgelements
from ezdxf import bbox

from genevakit.cad import dxf_export, sheet, svg_export
from genevakit.cad.geometry import Arc
from genevakit.cad.model import CadModel
from test_cad_wheel import paper_model

CAM = ("WHEEL", "DRIVER", "CRANK", "PIN")
DRAWING = (*CAM, "CENTER", "CONSTRUCTION", "DIMENSIONS")
NS = {"s": "http://www.w3.org/2000/svg"}
DATE = "2026-01-02"
WRITERS = {"wheel": dxf_export.write_wheel_dxf, "driver": dxf_export.write_driver_dxf,
           "assembly": dxf_export.write_assembly_dxf}


@pytest.fixture(scope="module")
def model() -> CadModel:
    return paper_model("combined")


@pytest.fixture(scope="module")
def sheets(model: CadModel, tmp_path_factory: pytest.TempPathFactory) -> Path:
    """Every DXF with and without its sheet, and the SVGs."""
    out = tmp_path_factory.mktemp("sheets")
    for name, write in WRITERS.items():
        write(model, out / f"{name}.dxf", design="paper", material="C45, [materials]",
              date=DATE)
        write(model, out / f"{name}_cam.dxf", sheet=False)
    svg_export.write_svgs(model, out, design="paper", material="C45, [materials]", date=DATE)
    return out


def expected(model: CadModel) -> dict[str, dict[str, list[float]]]:
    """Each sheet's dimension values from the model: ezdxf's measurement kind -> values. [mm]"""
    w, dr, d = model.wheel, model.driver, model.design
    return {
        "wheel": {"radius": sorted([w.outer_radius_mm, w.lock_radius_mm]),
                  "diameter": [w.bore_diameter_mm],
                  "linear": sorted([2.0 * w.slot_half_width_mm,  # 2 r + e
                                    w.outer_radius_mm - w.slot_depth_mm])},
        "driver": {"radius": [dr.locking_disc_radius_mm],
                   "diameter": sorted([2.0 * d.pin_radius_mm, dr.bore_diameter_mm]),
                   "linear": [dr.crank_radius_mm]},
        "assembly": {"radius": [], "diameter": [], "linear": [d.center_distance_mm]},
    }


def measured(path: Path) -> dict[str, list[float]]:
    """The DIMENSION entities of a DXF read back: kind -> ezdxf's measurements (defpoints)."""
    doc = ezdxf.readfile(str(path))
    kinds = {0: "linear", 1: "linear", 3: "diameter", 4: "radius"}
    out: dict[str, list[float]] = {"radius": [], "diameter": [], "linear": []}
    for dim in doc.modelspace().query("DIMENSION"):
        assert dim.dxf.layer == "DIMENSIONS"
        out[kinds[dim.dimtype]].append(float(dim.get_measurement()))
    return {k: sorted(v) for k, v in out.items()}


@pytest.mark.parametrize("name", list(WRITERS))
def test_dimensions_measure_the_model(model: CadModel, sheets: Path, name: str) -> None:
    got = measured(sheets / f"{name}.dxf")
    want = expected(model)[name]
    for kind in want:
        assert got[kind] == pytest.approx(want[kind], abs=1e-6), kind
    assert measured(sheets / f"{name}_cam.dxf") == {"radius": [], "diameter": [], "linear": []}


def test_paper_values(model: CadModel) -> None:
    # the paper's example: a = 300 mm, b = 92 mm, r = 12 mm, e = 0.1 mm
    values = {d.name: d.value_mm for d in
              sheet.wheel_dimensions(model) + sheet.driver_dimensions(model)
              + sheet.assembly_dimensions(model)}
    assert values["slot width"] == pytest.approx(24.1, abs=1e-9)
    assert values["pin diameter"] == pytest.approx(24.0, abs=1e-9)
    assert values["crank radius"] == pytest.approx(92.0, abs=1e-9)
    assert values["centre distance"] == pytest.approx(300.0, abs=1e-9)
    assert values["bore"] in (model.wheel.bore_diameter_mm, model.driver.bore_diameter_mm)


def _title(doc: Any) -> tuple[tuple[float, float, float, float],
                              tuple[float, float, float, float], list[str]]:
    """(frame, title block, title texts) of a DXF sheet."""
    rects = []
    for e in doc.modelspace().query('LWPOLYLINE[layer=="TITLE"]'):
        pts = list(e.get_points("xy"))
        xs, ys = [p[0] for p in pts], [p[1] for p in pts]
        rects.append((min(xs), min(ys), max(xs), max(ys)))
    rects.sort(key=lambda r: (r[2] - r[0]) * (r[3] - r[1]))
    texts = [e.dxf.text for e in doc.modelspace().query('TEXT[layer=="TITLE"]')]
    return rects[-1], rects[0], texts


@pytest.mark.parametrize("name", list(WRITERS))
def test_dxf_title_block(model: CadModel, sheets: Path, name: str) -> None:
    doc = ezdxf.readfile(str(sheets / f"{name}.dxf"))
    auditor = doc.audit()
    assert not auditor.has_errors and not auditor.has_fixes
    frame, title, texts = _title(doc)
    for text in ("paper", name, "C45, [materials]", "20 mm", "1:1", "mm", DATE,
                 sheet.package_version(), "material", "thickness", "scale", "units", "date"):
        assert text in texts
    # the title block lies inside the frame and off everything drawn, on every sheet
    msp = doc.modelspace()
    drawn = bbox.extents(e for e in msp if e.dxf.layer in DRAWING)
    box = (drawn.extmin.x, drawn.extmin.y, drawn.extmax.x, drawn.extmax.y)
    assert not sheet.boxes_overlap(title, box)
    geometry = bbox.extents(e for e in msp if e.dxf.layer in CAM)
    assert not sheet.boxes_overlap(title, (geometry.extmin.x, geometry.extmin.y,
                                           geometry.extmax.x, geometry.extmax.y))
    assert frame[0] < box[0] and frame[1] < title[1] + 1e-9 and box[2] < frame[2] \
        and box[3] < frame[3]
    assert frame[0] <= title[0] and title[2] <= frame[2] + 1e-9


@pytest.mark.parametrize("name", list(WRITERS))
def test_cam_layers_unchanged(model: CadModel, sheets: Path, name: str) -> None:
    tol = model.resolved.chord_tolerance_mm
    full = dxf_export.entity_counts(sheets / f"{name}.dxf")
    cam = dxf_export.entity_counts(sheets / f"{name}_cam.dxf")
    assert {k: v for k, v in full.items() if k[0] not in ("DIMENSIONS", "TITLE")} == cam
    assert ("DIMENSIONS", "DIMENSION") in full and ("TITLE", "TEXT") in full
    for layer in CAM:
        if not any(k[0] == layer for k in cam):
            continue
        a = dxf_export.read_outlines(sheets / f"{name}.dxf", layer, tol)
        b = dxf_export.read_outlines(sheets / f"{name}_cam.dxf", layer, tol)
        assert len(a) == len(b) and all(p.equals_exact(q, 0.0) for p, q in zip(a, b, strict=True))


class SvgSheet:
    """An SVG sheet read back, its viewBox mapped to the DXF's mm through the SVG's own size.

    The page is the DXF's drawing limits: its upper left corner is the viewBox origin, and the
    width and height attributes (mm) over the viewBox's give the scale.
    """

    def __init__(self, path: Path, limits: tuple[float, float, float, float]) -> None:
        self.root = ET.parse(path).getroot()
        self.width_mm = float(self.root.get("width", "").removesuffix("mm"))
        self.height_mm = float(self.root.get("height", "").removesuffix("mm"))
        self.view_box = [float(v) for v in self.root.get("viewBox", "").split()]
        self.x0, self.y1 = limits[0], limits[3]
        self.sx = self.width_mm / self.view_box[2]
        self.sy = self.height_mm / self.view_box[3]

    def layers(self) -> dict[str, ET.Element]:
        return {g.get("class", "").removeprefix("layer "): g
                for g in self.root.findall("s:g", NS) if g.get("class", "").startswith("layer ")}

    def box(self, paths: list[ET.Element]) -> tuple[float, float, float, float]:
        """The paths' bounding box in the DXF frame (mm, y up), curves exact (svgelements)."""
        boxes = [svgelements.Path(p.get("d", "")).bbox() for p in paths]
        u0, v0 = min(b[0] for b in boxes), min(b[1] for b in boxes)
        u1, v1 = max(b[2] for b in boxes), max(b[3] for b in boxes)
        vx, vy = self.view_box[:2]
        return (self.x0 + (u0 - vx) * self.sx, self.y1 - (v1 - vy) * self.sy,
                self.x0 + (u1 - vx) * self.sx, self.y1 - (v0 - vy) * self.sy)

    def tolerance(self, radius_mm: float = 0.0) -> float:
        """Rendering tolerance [mm] of a drawing whose largest arc has ``radius_mm``: ezdxf
        draws arcs as cubic Bezier curves of at most 90 degrees (radial error at most 2.73e-4
        of the radius, the quarter-circle bound) and rounds to integer viewBox units."""
        return 2.8e-4 * radius_mm + 2.0 * max(self.sx, self.sy)


def _paths(el: ET.Element, filled: bool | None = None) -> list[ET.Element]:
    out = list(el.iter(f"{{{NS['s']}}}path"))
    if filled is not None:
        out = [p for p in out if (p.get("fill", "none") != "none") == filled]
    return out


def _limits(doc: Any) -> tuple[float, float, float, float]:
    """The modelspace's drawing limits (x0, y0, x1, y1) read back. [mm]"""
    lim = doc.modelspace().dxf_layout.dxf
    return (lim.limmin[0], lim.limmin[1], lim.limmax[0], lim.limmax[1])


def _svg(sheets: Path, name: str) -> tuple[Any, SvgSheet]:
    doc = ezdxf.readfile(str(sheets / f"{name}.dxf"))
    return doc, SvgSheet(sheets / f"{name}.svg", _limits(doc))


def _cam_parts(model: CadModel, name: str) -> dict[str, list[Any]]:
    """The model's parts on each CAM layer of a sheet, placed as the sheet draws them."""
    dr = model.driver
    if name == "wheel":
        return {"WHEEL": [model.wheel.part]}
    if name == "driver":
        at = dxf_export.driver_layout(model)
        return {"DRIVER": [dr.disc.transformed(0.0, at["locking_disc"])],
                "CRANK": [dr.crank.transformed(0.0, at["crank"])],
                "PIN": [dr.pin.transformed(0.0, at["pin"])]}
    placed = model.placed(-model.design.alpha0)
    return {"WHEEL": [placed["wheel"]], "DRIVER": [placed["locking_disc"]],
            "CRANK": [placed["crank"]], "PIN": [placed["pin"]]}


@pytest.mark.parametrize("name", list(WRITERS))
def test_svg_is_the_dxf_sheet_at_full_size(model: CadModel, sheets: Path, name: str) -> None:
    doc, svg = _svg(sheets, name)
    x0, y0, x1, y1 = _limits(doc)
    # the page is the DXF's sheet (its limits) in mm; the viewBox has the page's proportions
    assert svg.root.get("width", "").endswith("mm") and svg.root.get("height", "").endswith("mm")
    assert svg.width_mm == pytest.approx(x1 - x0, abs=1e-3)
    assert svg.height_mm == pytest.approx(y1 - y0, abs=1e-3)
    assert svg.view_box[:2] == [0.0, 0.0]
    assert svg.sx == pytest.approx(svg.sy, rel=2e-6)  # integer viewBox: 1 unit in 1e6
    frame, title, _ = _title(doc)
    assert x0 < frame[0] and frame[2] < x1 and y0 < frame[1] and frame[3] < y1
    layers = svg.layers()
    assert set(layers) == {e.dxf.layer for e in doc.modelspace()}
    # the frame, read back from the DXF, is where the SVG draws it (everything on TITLE lies
    # inside the frame)
    assert svg.box(_paths(layers["TITLE"])) == pytest.approx(frame, abs=svg.tolerance())
    # each CAM layer's outline spans the model's parts: 1:1, in place (the parts' polygons
    # sampled to 1e-4 mm)
    for layer, parts in _cam_parts(model, name).items():
        bounds = [p.polygon(1e-4).bounds for p in parts]
        want = (min(b[0] for b in bounds), min(b[1] for b in bounds),
                max(b[2] for b in bounds), max(b[3] for b in bounds))
        radius = max(it.radius for p in parts for prof in p.profiles() for it in prof.items
                     if isinstance(it, Arc))
        tol = svg.tolerance(radius) + 1e-4
        assert svg.box(_paths(layers[layer])) == pytest.approx(want, abs=tol), layer
        assert not sheet.boxes_overlap(title, want)


@pytest.mark.parametrize("name", list(WRITERS))
def test_svg_dimension_texts(sheets: Path, name: str) -> None:
    doc, svg = _svg(sheets, name)
    dims = svg.layers()["DIMENSIONS"].findall("s:g[@class='dimension']", NS)
    entities = list(doc.modelspace().query("DIMENSION"))
    assert len(dims) == len(entities) >= 1
    # the text each DIMENSION shows in the DXF (its measurement to dimdec = 2 decimals) is the
    # text of one dimension group of the SVG
    shown = sorted(float((d.findtext("s:title", "", NS)).lstrip("R\u00d8")) for d in dims)
    measured = sorted(float(e.get_measurement()) for e in entities)
    assert shown == pytest.approx(measured, abs=0.005 + 1e-9)
    # and its glyphs are drawn where the DXF's dimension text is (the MTEXT of the
    # dimension's block, read back by ezdxf)
    texts = [t for e in entities for t in e.get_geometry_block().query("MTEXT")]
    boxes = [svg.box(_paths(d, filled=True)) for d in dims]
    for t in texts:
        x, y = t.dxf.insert.x, t.dxf.insert.y
        h = t.dxf.char_height
        assert any(b[0] - h <= x <= b[2] + h and b[1] - h <= y <= b[3] + h for b in boxes), \
            t.plain_text()


@pytest.mark.parametrize("name", list(WRITERS))
def test_svg_title_block(model: CadModel, sheets: Path, name: str) -> None:
    doc, svg = _svg(sheets, name)
    _, title, texts = _title(doc)
    groups = svg.layers()["TITLE"].findall("s:g[@class='text']", NS)
    assert sorted(g.findtext("s:title", "", NS) for g in groups) == sorted(texts)
    for text in ("paper", name, "C45, [materials]", "20 mm", "1:1", "mm", DATE,
                 sheet.package_version()):
        assert text in texts
    tol = svg.tolerance()
    for g in groups:  # drawn (glyph outlines), inside the title block
        box = svg.box(_paths(g, filled=True))
        assert title[0] - tol <= box[0] < box[2] <= title[2] + tol
        assert title[1] - tol <= box[1] < box[3] <= title[3] + tol


def _luminance(color: str) -> float:
    """WCAG 2 relative luminance of #rrggbb."""
    def lin(c: float) -> float:
        return c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4

    r, g, b = (lin(int(color[i:i + 2], 16) / 255.0) for i in (1, 3, 5))
    return 0.2126 * r + 0.7152 * g + 0.0722 * b


@pytest.mark.parametrize("name", list(WRITERS))
def test_svg_readable_on_white(sheets: Path, name: str) -> None:
    _, svg = _svg(sheets, name)
    bg = svg.root.find("s:rect", NS)
    assert bg is not None and bg.get("fill") == "#ffffff"
    for layer, group in svg.layers().items():
        for p in _paths(group):
            color = p.get("stroke") if p.get("fill", "none") == "none" else p.get("fill")
            assert color is not None and color.startswith("#")
            # WCAG contrast against white at least 3:1 (graphics and large text)
            assert 1.05 / (_luminance(color) + 0.05) >= 3.0, (layer, color)
            if p.get("stroke"):  # no hairlines: at least 0.25 mm, as printed
                assert float(p.get("stroke-width", "0")) * svg.sx >= 0.25 - 1e-3, layer


def test_svgs_inline_in_one_page(model: CadModel) -> None:
    # the report and the live designer put the three sheets in one HTML page: no ids, no
    # style sheets (class rules would apply to every sheet on the page)
    for name, text in svg_export.model_svgs(model).items():
        root = ET.fromstring(text)
        assert root.find(".//s:style", NS) is None, name
        assert not [el for el in root.iter() if el.get("id")], name
        assert all(p.get("stroke") or p.get("fill") for p in _paths(root)), name


def test_defaults(model: CadModel, tmp_path: Path) -> None:
    info = sheet.sheet_info(model, "wheel")
    assert info.design == "unnamed" and info.scale == "1:1" and info.units == "mm"
    assert info.material == sheet.default_material(model) and "steel" in info.material
    assert info.date == datetime.datetime.now(datetime.UTC).date().isoformat()
    assert sheet.material_label(None, model) == info.material
    assert "207 GPa" in sheet.material_label({"wheel_youngs_modulus_GPa": 207}, model)
    doc = ezdxf.readfile(str(dxf_export.write_wheel_dxf(model, tmp_path / "w.dxf")))
    assert "unnamed" in _title(doc)[2]


def test_layout_wide_title_block() -> None:
    info = sheet.SheetInfo("a design with a long name " * 3, "pin", "steel", 5.0)
    lay = sheet.layout((0.0, 0.0, 10.0, 10.0), info)
    assert not sheet.boxes_overlap(lay.title, (0.0, 0.0, 10.0, 10.0))
    assert lay.frame[0] <= lay.title[0] and lay.sheet[0] < lay.frame[0]
    assert lay.title[3] < 0.0 and lay.sheet[1] < lay.title[1]


def test_cli_names_the_design(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from genevakit.cli import main
    from test_cad_cli import design_file

    src = design_file(tmp_path)
    named = src.rename(tmp_path / "my_indexer.toml")
    named.write_text(named.read_text() + "\n[materials]\nwheel_hardness_HV = 650\n")
    out = tmp_path / "out"
    assert main(["cad", str(named), "--out", str(out), "--no-animation"]) == 0
    capsys.readouterr()
    _, _, texts = _title(ezdxf.readfile(str(out / "driver.dxf")))
    assert "my_indexer" in texts
    assert any("650 HV" in t for t in texts)
    assert "my_indexer" in (out / "assembly.svg").read_text()


def test_every_door_titles_the_drawings_alike(tmp_path):
    # the CLI, the report and the live designer take the title block's labels from one place
    from genevakit import Geneva
    from genevakit.report.build import cad_data
    from genevakit.web.tasks import dxf_files

    path = Path(__file__).resolve().parents[1] / "examples" / "paper_standard.toml"
    g = Geneva.from_file(path)
    labels = g.drawing_sheet()
    assert labels["design"] == "paper_standard"
    assert Geneva(**g.to_dict()).drawing_sheet()["design"] == "unnamed"
    svgs = cad_data(g, kind="combined", checks=False)["svgs"]
    assert all("paper_standard" in text for text in svgs.values())
    dxfs = dxf_files(g)
    assert all(b"paper_standard" in data for data in dxfs.values())
