"""DXF, SVG and GIF export: files read back (entities, layers, units, geometry, chord error)."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path

import ezdxf
import numpy as np
import pytest
import shapely
from ezdxf import bbox
from PIL import Image

from genevakit.cad import dxf_export, svg_export
from genevakit.cad.animation import contact_point, write_index_gif
from genevakit.cad.geometry import Polyline
from genevakit.contour import pin_path
from test_cad_wheel import paper_model


@pytest.fixture(scope="module")
def dxf_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("dxf")
    for kind in ("classic", "combined"):
        m = paper_model(kind)
        dxf_export.write_wheel_dxf(m, out / f"wheel_{kind}.dxf")
        dxf_export.write_driver_dxf(m, out / f"driver_{kind}.dxf")
        dxf_export.write_assembly_dxf(m, out / f"assembly_{kind}.dxf")
    return out


@pytest.mark.parametrize("name", ["wheel", "driver", "assembly"])
def test_dxf_audit_units_layers(dxf_dir: Path, name: str) -> None:
    doc = ezdxf.readfile(str(dxf_dir / f"{name}_combined.dxf"))
    auditor = doc.audit()
    assert not auditor.has_errors and not auditor.has_fixes
    assert doc.header["$INSUNITS"] == 4  # millimetres
    assert doc.header["$MEASUREMENT"] == 1
    assert {"WHEEL", "DRIVER", "CRANK", "PIN", "CENTER", "CONSTRUCTION"} <= \
        {layer.dxf.name for layer in doc.layers}
    assert doc.layers.get("CENTER").dxf.linetype == "CENTER"


def test_dxf_entities(dxf_dir: Path) -> None:
    z = 10
    comb = dxf_export.entity_counts(dxf_dir / "wheel_combined.dxf")
    # per slot: bottom ARC, 2 rim-land ARCs, locking ARC; 2 flank LINEs, 2 flank LWPOLYLINEs
    assert comb[("WHEEL", "ARC")] == 4 * z
    assert comb[("WHEEL", "LINE")] == 2 * z
    assert comb[("WHEEL", "LWPOLYLINE")] == 2 * z
    assert comb[("WHEEL", "CIRCLE")] == 1  # bore
    classic = dxf_export.entity_counts(dxf_dir / "wheel_classic.dxf")
    assert ("WHEEL", "LWPOLYLINE") not in classic  # straight flanks are lines
    assert classic[("WHEEL", "LINE")] == 2 * z
    drv = dxf_export.entity_counts(dxf_dir / "driver_combined.dxf")
    assert drv[("PIN", "CIRCLE")] == 1
    assert drv[("DRIVER", "ARC")] >= 1 and drv[("DRIVER", "LWPOLYLINE")] >= 1
    assert drv[("DRIVER", "CIRCLE")] == 1  # the bore


@pytest.mark.parametrize("kind", ["classic", "combined"])
def test_dxf_reads_back_same_geometry(dxf_dir: Path, kind: str) -> None:
    m = paper_model(kind)
    tol = m.resolved.chord_tolerance_mm
    [wheel] = dxf_export.read_outlines(dxf_dir / f"wheel_{kind}.dxf", "WHEEL", tol)
    ref = m.wheel.part.polygon()
    assert wheel.is_valid and len(wheel.interiors) == 1
    # re-sampled arcs differ from the model's polygon by at most the chord error
    assert wheel.symmetric_difference(ref).area <= 2 * tol * ref.length
    assert wheel.area == pytest.approx(ref.area, abs=2 * tol * ref.length)
    [disc] = dxf_export.read_outlines(dxf_dir / f"driver_{kind}.dxf", "DRIVER", tol)
    assert disc.symmetric_difference(m.driver.disc.polygon()).area <= 2 * tol * disc.length
    # in the assembly the wheel is placed at the entry position: same shape, turned by -beta0
    [placed] = dxf_export.read_outlines(dxf_dir / f"assembly_{kind}.dxf", "WHEEL", tol)
    assert placed.area == pytest.approx(wheel.area, rel=1e-9)


def test_dxf_polylines_exact_and_chord_error(dxf_dir: Path) -> None:
    m = paper_model("combined")
    d = m.design
    doc = ezdxf.readfile(str(dxf_dir / "wheel_combined.dxf"))
    lines = [np.array(list(e.get_points("xy")))
             for e in doc.modelspace().query('LWPOLYLINE[layer=="WHEEL"]')]
    model_lines = [np.asarray(it.vertices) for it in m.wheel.part.outer.items
                   if isinstance(it, Polyline)]
    assert len(lines) == len(model_lines)
    for a, b in zip(lines, model_lines, strict=True):
        assert np.array_equal(a, b)  # coordinates survive the file exactly
    # slot 0's +y flank: its chords stay within 1 micrometre of the exact offset curve
    flank = next(p for p in lines if np.all(p[:, 1] > 0) and np.all(p[:, 0] > 0)
                 and np.all(np.abs(np.arctan2(p[:, 1], p[:, 0])) < math.pi / d.slots))
    alpha = np.linspace(-d.alpha0, -d.alpha_p, 200001)
    exact = pin_path(m.program, alpha).offset(d.r + 0.5 * d.e).T * 1e3  # (n, 2) mm
    poly = shapely.LineString(flank)
    dev = shapely.distance(shapely.points(exact), poly)
    assert dev.max() < 1e-3
    # and the vertices lie on the curve (to the dense reference's own chord error)
    curve = shapely.LineString(exact)
    assert shapely.distance(shapely.points(flank), curve).max() < 1e-6


def test_dxf_write_to_unwritable_place(tmp_path: Path) -> None:
    from genevakit.errors import OutputError

    blocker = tmp_path / "file"
    blocker.write_text("x")
    with pytest.raises(OutputError):
        dxf_export.write_wheel_dxf(paper_model("combined"), blocker / "sub" / "wheel.dxf")


def test_svg_to_scale(tmp_path: Path) -> None:
    m = paper_model("combined")
    paths = svg_export.write_svgs(m, tmp_path)
    assert [p.name for p in paths] == ["wheel.svg", "driver.svg", "assembly.svg"]
    assert all(ET.parse(p).getroot().get("width", "").endswith("mm") for p in paths)
    # without a sheet: the bare DXF drawing (read back by ezdxf) and a 5 mm margin, 1:1 in mm
    # (ezdxf sizes the page to 0.1 mm)
    ns = {"s": "http://www.w3.org/2000/svg"}
    for name, write in (("wheel", dxf_export.write_wheel_dxf),
                        ("driver", dxf_export.write_driver_dxf)):
        ext = bbox.extents(ezdxf.readfile(str(write(m, tmp_path / f"{name}.dxf",
                                                           sheet=False))).modelspace())
        root = ET.fromstring(svg_export.model_svgs(m, sheet=False)[name])
        width = float(root.get("width", "").removesuffix("mm"))
        height = float(root.get("height", "").removesuffix("mm"))
        assert width == pytest.approx(ext.size.x + 10.0, abs=0.2)
        assert height == pytest.approx(ext.size.y + 10.0, abs=0.2)
        vb = [float(v) for v in root.get("viewBox", "").split()]
        assert vb[2] / vb[3] == pytest.approx(width / height, rel=1e-5)
        layers = {g.get("class") for g in root.findall("s:g", ns)}
        cam = {"wheel": {"WHEEL"}, "driver": {"DRIVER", "CRANK", "PIN"}}[name]
        assert layers == {f"layer {n}" for n in (*cam, "CENTER", "CONSTRUCTION")}
        assert root.find(".//s:g[@class='dimension']", ns) is None


def test_gif_animation(tmp_path: Path) -> None:
    m = paper_model("combined")
    out = write_index_gif(m, tmp_path / "index.gif", frames=4, dpi=40)
    with Image.open(out) as im:
        assert im.format == "GIF" and im.n_frames == 4
    assert not list(tmp_path.glob(".*tmp*"))  # the temporary file was renamed
    # contact side: driving (+y) flank before the line of centres, braking (-y) after
    a0 = m.design.alpha0
    before = contact_point(m, -0.5 * a0)
    after = contact_point(m, 0.5 * a0)
    assert before is not None and "driving" in before[1]
    assert after is not None and "braking" in after[1]
    assert contact_point(m, a0 + 0.1) is None
