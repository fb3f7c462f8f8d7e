"""The report printed to A4 (``genevakit report --pdf``): read back with poppler's tools.

The PDF's pages are rendered to images with ``pdftoppm`` and their text extracted with
``pdftotext`` (Debian's poppler-utils; ``make test`` installs it). Nothing is clipped when
every page's outer band, inside the 12 mm margin, is white: content wider than the page's
186 mm runs into the right margin (or off the sheet), which the check sees. Each figure is
whole on one page when the text at its top (the legend) and at its bottom (the x-axis
title) are on the same page. The same is checked in the browser: with print media at the
A4 content width, no element reaches past it.
"""

from __future__ import annotations

import math
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from genevakit.cli import main
from genevakit.report.pdf import write_pdf
from webtools import browser_context

EXAMPLE = Path(__file__).resolve().parent.parent / "examples" / "paper_packinghouse.toml"
DPI = 50
MARGIN_MM = 12.0  # report.css: @page { margin: 12mm }
BAND_MM = 9.0     # the outer band checked blank: inside the margin, 3 mm from the content
CONTENT_PX = round((210.0 - 2 * MARGIN_MM) / 25.4 * 96)  # A4 content width in CSS px (703)
PAGE_PX = (297.0 - 2 * MARGIN_MM) / 25.4 * 96  # A4 content height in CSS px

#: Per figure: a text at its top and one at its bottom (legend entry, x-axis title).
FIGURE_ENDS = {"motion": ("combined", "crank angle α [deg] (dotted: junctions ±α_p)"),
               "slot": ("outer radius", "distance from the wheel centre [mm]"),
               "dynamics": ("combined nominal", "normal contact force [N]")}


def poppler(tool: str) -> str:
    path = shutil.which(tool)
    if not path:
        pytest.fail(f"the print tests need {tool} (poppler-utils): `make test` installs it "
                    "(apt-get install -y poppler-utils)")
    return path


def pages(pdf: Path, out: Path) -> list[np.ndarray]:
    """Every page as a grey-level image at DPI."""
    subprocess.run([poppler("pdftoppm"), "-r", str(DPI), "-gray", "-png", str(pdf),
                    str(out / "page")], check=True, timeout=120)
    return [np.asarray(Image.open(p).convert("L"))
            for p in sorted(out.glob("page-*.png"), key=lambda p: int(p.stem.split("-")[1]))]


def clipped(images: list[np.ndarray]) -> list[str]:
    """The pages whose outer band is not white, with the sides where ink lies."""
    band = round(BAND_MM / 25.4 * DPI)
    bad = []
    for i, im in enumerate(images, 1):
        sides = {"left": im[:, :band], "right": im[:, -band:], "top": im[:band],
                 "bottom": im[-band:]}
        ink = [side for side, px in sides.items() if (px < 235).any()]
        if ink:
            bad.append(f"page {i}: {', '.join(ink)}")
    return bad


def whole_on_a_page(texts: list[str], top: str, bottom: str) -> bool:
    """Whether one page holds both ends of a figure."""
    return any(top in t and bottom in t for t in texts)


def too_wide(ctx: object, html: Path) -> list[str]:
    """The elements reaching past the A4 content width with print media at that width."""
    pg = ctx.new_page()  # type: ignore[attr-defined]
    pg.set_viewport_size({"width": CONTENT_PX, "height": 1000})
    pg.emulate_media(media="print")
    pg.goto(html.as_uri())
    return list(pg.evaluate("""w => Array.from(document.querySelectorAll(
        'section, table, figure, svg, h2, p, ul'))
        .filter(e => e.getBoundingClientRect().right > w + 0.5)
        .map(e => e.tagName + '#' + (e.closest('section') ? e.closest('section').id : ''))""",
                            CONTENT_PX))


def page_texts(pdf: Path) -> list[str]:
    out = subprocess.run([poppler("pdftotext"), "-layout", str(pdf), "-"], check=True,
                         capture_output=True, text=True, timeout=60).stdout
    return [re.sub(r"\s+", " ", p) for p in out.split("\f")]


@pytest.fixture(scope="module")
def printed(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path]:
    out = tmp_path_factory.mktemp("print")
    html, pdf = out / "report.html", out / "report.pdf"
    assert main(["report", str(EXAMPLE), "--out", str(html), "--pdf"]) == 0
    assert sorted(p.name for p in out.iterdir()) == ["report.html", "report.pdf"]  # atomic
    return html, pdf


def test_pdf_pages_inside_the_paper(printed: tuple[Path, Path], tmp_path: Path) -> None:
    _, pdf = printed
    assert pdf.read_bytes()[:5] == b"%PDF-"
    images = pages(pdf, tmp_path)
    # A4 portrait at DPI: 210 x 297 mm (pdftoppm rounds a pixel up or down)
    for im in images:
        assert np.allclose(im.shape, (297 / 25.4 * DPI, 210 / 25.4 * DPI), atol=1.0)
    assert clipped(images) == []
    band = round(BAND_MM / 25.4 * DPI)
    for im in images:  # every page has content
        assert (im[band:-band, band:-band] < 200).sum() > 100


def test_every_figure_whole_on_a_page(printed: tuple[Path, Path]) -> None:
    texts = page_texts(printed[1])
    for name, (top, bottom) in FIGURE_ENDS.items():
        assert whole_on_a_page(texts, top, bottom), name
    for part in ("wheel", "driver", "assembly"):
        assert any(f"{part} (combined), to scale, mm" in t for t in texts), part
    headings = ("Summary", "Inputs and derived parameters", "Checks",
                "Motion: classic vs combined", "Slot and the flare of the mouth",
                "Sizing: torque, motor, contact stress, pin, bearings, wear", "Wheel and driver")
    for h in headings:
        page = next(i for i, t in enumerate(texts) if h in t)
        # a heading is never the last line of its page
        assert not texts[page].rstrip().endswith(h), h


def test_page_count_matches_the_printed_length(printed: tuple[Path, Path],
                                               tmp_path: Path) -> None:
    html, pdf = printed
    info = subprocess.run([poppler("pdfinfo"), str(pdf)], check=True, capture_output=True,
                          text=True, timeout=60).stdout
    n = int(re.search(r"Pages:\s+(\d+)", info).group(1))
    assert "A4" in info
    with browser_context(tmp_path / "chromium", offline=True) as ctx:
        pg = ctx.new_page()
        pg.set_viewport_size({"width": CONTENT_PX, "height": 1000})
        pg.emulate_media(media="print")
        pg.goto(html.as_uri())
        height = pg.evaluate("document.documentElement.scrollHeight")
        # figures and rows kept whole leave some white at page ends, never a page's worth
        # for each break: at most one page more than the content's length
        lower = math.ceil(height / PAGE_PX)
        assert lower <= n <= lower + 1, (n, height / PAGE_PX)


def test_print_layout_fits_the_a4_width(printed: tuple[Path, Path], tmp_path: Path) -> None:
    with browser_context(tmp_path / "chromium", offline=True) as ctx:
        assert too_wide(ctx, printed[0]) == []
        pg = ctx.pages[-1]
        assert pg.evaluate("document.documentElement.scrollWidth") <= CONTENT_PX
        assert pg.locator(".plot-static svg").count() == 3


@pytest.mark.parametrize("example", ["paper_standard.toml", "paper_optimal.toml"])
def test_other_designs_fit_the_a4_width(example: str, tmp_path: Path) -> None:
    # the optimal law has 16 coefficients: its table is split into rows that fit
    from genevakit import Geneva
    from genevakit.report import write_report

    html = write_report(Geneva.from_file(EXAMPLE.parent / example), tmp_path / "r.html",
                        dynamics=False, sizing=False)
    with browser_context(tmp_path / "chromium", offline=True) as ctx:
        assert too_wide(ctx, html) == []


def test_the_checks_see_a_figure_cut_at_the_edge(tmp_path: Path) -> None:
    # a figure drawn as wide as the screen's report column (1130 px) in a box that hides
    # its overflow, as Plotly's container does: printed, its right part (here the legend's
    # "outer radius") is cut off at the 703 px of A4's content
    page = tmp_path / "wide.html"
    page.write_text("<!DOCTYPE html><html><head><style>@page { size: A4; margin: 12mm; }"
                    "</style></head><body><div style='width: 100%; overflow: hidden'>"
                    "<svg width='1130' height='300'><rect x='0' y='30' width='1130' "
                    "height='270' fill='#1f77b4'/><text x='1000' y='20'>outer radius</text>"
                    "</svg></div><p>distance from the wheel centre [mm]</p></body></html>",
                    encoding="utf-8")
    pdf = write_pdf(page, tmp_path / "wide.pdf")
    texts = page_texts(pdf)
    assert any("distance from the wheel centre [mm]" in t for t in texts)
    assert not whole_on_a_page(texts, *FIGURE_ENDS["slot"])
    with browser_context(tmp_path / "chromium", offline=True) as ctx:
        assert too_wide(ctx, page) == ["svg#"]


def test_pdf_without_chromium_is_one_line_and_writes_nothing(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
        capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.delenv("GENEVAKIT_CHROMIUM", raising=False)
    monkeypatch.setenv("PATH", str(tmp_path / "empty"))
    out = tmp_path / "r"
    assert main(["report", str(EXAMPLE), "--out", str(out / "r.html"), "--pdf"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "Chromium" in err[0] and "GENEVAKIT_CHROMIUM" in err[0]
    assert not out.exists()
    monkeypatch.setenv("GENEVAKIT_CHROMIUM", str(tmp_path / "no-such-browser"))
    assert main(["report", str(EXAMPLE), "--out", str(out / "r.html"), "--pdf"]) == 2
    assert "not an executable file" in capsys.readouterr().err
    assert not out.exists()
