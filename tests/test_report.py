"""The HTML report: content, self-containment, the extra-section hook, the CLI, and its
rendering in a real browser with the network off.

Reference values come from elsewhere: the CLI's own commands (``genevakit compare`` for
Table 2), the paper notes (the printed coefficients violate the boundary conditions; the
classic slot's acceleration jump at entry of 3.19 rad/s^2), and closed forms (the combined
wheel dwells at -+beta0 with zero acceleration at entry and exit).
"""

from __future__ import annotations

import json
import math
import re
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from genevakit import Geneva
from genevakit.cli import main
from genevakit.report import ReportSection, build, figures, report_html
from webtools import browser_context, screenshot

EXAMPLE = Path(__file__).resolve().parent.parent / "examples" / "paper_packinghouse.toml"


@pytest.fixture(scope="module")
def report_file(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("report") / "report.html"
    assert main(["report", str(EXAMPLE), "--out", str(out)]) == 0
    return out


@pytest.fixture(scope="module")
def report_text(report_file: Path) -> str:
    return report_file.read_text(encoding="utf-8")


def test_self_contained(report_text: str, report_file: Path) -> None:
    from genevakit.report.assets import plotly_js

    assert not re.search(r"""<(script|link|img|iframe)[^>]+(src|href)=["']?(https?:)?//""",
                         report_text, re.I)
    assert "<script src" not in report_text and "<link " not in report_text
    # static figures by default: no plotly.js, a file of well under a megabyte
    assert plotly_js()[:200] not in report_text and len(report_text.encode()) < 1_500_000
    assert report_text.count('<div class="plot-static"><svg') == 3
    assert not [p for p in report_file.parent.iterdir() if p.name != "report.html"]  # atomic


def test_sections_and_checks(report_text: str) -> None:
    for sid in ("inputs", "synthesis", "checks", "motion", "slot", "dynamics", "cad"):
        assert f'<section id="{sid}">' in report_text
    # the classic slot's acceleration jump at entry fails (the paper's "flexible impact")
    assert re.search(r'<tr class="fail"><td>entry_acceleration</td>', report_text)
    # the combined design passes everything: its header, the verdict, says so
    assert re.search(r'<p class="verdict"><span class="pass">PASS</span> design PASSES '
                     r"\(combined slot, solved law; slot checks, drawing checks, dynamics\)",
                     report_text)
    # the paper's printed coefficients violate the boundary conditions (docs/paper.md)
    # (labelled as a reference, so the FAIL does not read as the design failing)
    assert re.search(r"given law: the printed coefficients, e.g. the paper’s \(reference, not "
                     r"this design\): polynomial[^<]*<span class=\"fail\">FAIL</span>",
                     report_text)
    assert re.search(r"solved law \(the design’s\): polynomial[^<]*<span class=\"pass\">"
                     r"PASS</span>", report_text)
    assert "Table 2 [deg/s²]" in report_text and "interference, pin to wheel" in report_text
    assert report_text.count("<svg") >= 3  # wheel, driver, assembly drawings


def test_table2_matches_genevakit_compare(tmp_path: Path) -> None:
    assert main(["compare", str(EXAMPLE), "--out", str(tmp_path), "--no-plots"]) == 0
    ref = json.loads((tmp_path / "paper_packinghouse_compare.json").read_text())
    ev = Geneva.from_file(EXAMPLE)
    rows = build.dynamics_data(ev)["table2"]
    for row, key in zip(rows, ("eps_a", "eps_b", "eps_c", "eps_d"), strict=True):
        for kind in ("classic", "combined"):
            assert row[kind] == pytest.approx(ref["table2_deg_s2"][kind][key], rel=1e-9)


def test_motion_figure_closed_forms() -> None:
    ev = Geneva.from_file(EXAMPLE)
    kin = build.kinematics(ev, animation=False)
    traces = kin["figures"]["motion"]["data"]

    def trace(kind: str, axis: str) -> dict[str, Any]:
        return next(t for t in traces if t["name"] == kind and t["yaxis"] == axis)

    beta = trace("combined", "y")
    assert beta["x"][0] == pytest.approx(-72.0) and beta["x"][-1] == pytest.approx(72.0)
    assert beta["y"][0] == pytest.approx(-18.0, abs=1e-4)  # dwell angle -beta0
    assert beta["y"][-1] == pytest.approx(18.0, abs=1e-4)
    eps_comb, eps_cl = trace("combined", "y3")["y"], trace("classic", "y3")["y"]
    assert abs(eps_comb[0]) < 1e-4 and abs(eps_comb[-1]) < 1e-4
    assert abs(eps_cl[0]) == pytest.approx(3.19, abs=0.005)  # docs/paper.md: the classic jump
    # the junctions are plotted exactly
    assert -12.0 in beta["x"] and 12.0 in beta["x"]


@given(arrays(np.float64, st.integers(1, 50),
              elements=st.floats(-1e9, 1e9, allow_nan=False)))
def test_rounded_keeps_six_digits(x: np.ndarray) -> None:
    r = np.array(figures.rounded(x), dtype=float)
    scale = np.abs(x).max()
    assert np.all(np.abs(r - x) <= 0.5e-5 * scale + 1e-300)


def test_rounded_gaps() -> None:
    assert figures.rounded([1.0, math.nan, math.inf]) == [1.0, None, None]


def test_extra_sections_hook() -> None:
    df = Geneva.from_file(EXAMPLE)
    fig = {"data": [{"type": "scatter", "x": [1, 2], "y": [3, 4]}], "layout": {}}
    text = report_html(df, dynamics=False, cad=False, extra_sections=[
        ReportSection("Sizing <results>", table=[{"slots": 10, "J_kg_m2": 0.78},
                                                {"slots": 12, "J_kg_m2": 0.91}],
                      figure=fig, note="from the sizing tool")])
    assert "<h2>Sizing &lt;results&gt;</h2>" in text
    assert "<th>J_kg_m2</th>" in text and '<div class="plot" id="extra-0">' in text
    assert '<div class="plot" id="extra-0"><div class="plot-static"><svg' in text
    # a figure the static renderer cannot draw (a bar chart) goes to Plotly, inlined
    bars = {"data": [{"type": "bar", "x": ["a", "b"], "y": [3, 4]}], "layout": {}}
    text = report_html(df, dynamics=False, cad=False, sizing=False,
                       extra_sections=[ReportSection("Bars", figure=bars)])
    assert '<div class="plot" id="extra-0"></div>' in text and '"extra-0":{"data"' in text
    assert '<script id="gk-plotly">' in text
    assert "not run" in text and "CAD not built" in text


def test_report_cli_errors(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["report", str(tmp_path / "missing.toml"), "--out",
                 str(tmp_path / "r.html")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "cannot read design file" in err[0]
    assert not (tmp_path / "r.html").exists()


def test_cad_failure_is_a_message_not_a_crash(tmp_path: Path) -> None:
    bad = tmp_path / "z12.toml"  # b = 92 mm on 12 slots, e = 0.3 mm: the flanks cross
    bad.write_text("slots = 12\ncenter_distance_mm = 300.0\npin_radius_mm = 12.0\n"
                   "clearance_mm = 0.3\njunction_angle_deg = 12.0\ncrank_speed_rpm = 30.0\n"
                   "crank_radius_mm = 92.0\n")
    out = tmp_path / "r.html"
    # the report is written; the verdict fails: the wheel cannot be drawn
    assert main(["report", str(bad), "--out", str(out), "--no-dynamics"]) == 1
    text = out.read_text(encoding="utf-8")
    assert re.search(r'<section id="cad"><h2>Wheel and driver</h2><p class="error">the wheel '
                     r"outline is not simple", text)
    assert re.search(r'<p class="verdict"><span class="fail">FAIL</span> design FAILS .*'
                     r"drawing \(drawing checks\)", text)


def test_report_renders_offline(report_file: Path, tmp_path: Path,
                                tmp_path_factory: pytest.TempPathFactory) -> None:
    requests: list[str] = []
    with browser_context(tmp_path_factory.mktemp("chromium-report"), offline=True) as ctx:
        pg = ctx.new_page()
        errors: list[str] = []
        pg.on("pageerror", lambda e: errors.append(str(e)))
        pg.on("request", lambda r: requests.append(r.url))
        pg.route(re.compile(r"^(?!file:|data:).*"), lambda route: route.abort())
        pg.goto(report_file.as_uri())
        ids = pg.evaluate("Array.from(document.querySelectorAll('.plot')).map(d => d.id)")
        assert {"fig-motion", "fig-slot", "fig-dynamics"} <= set(ids)
        for i in ids:  # the static figures, drawn at the page's width
            box = pg.locator(f"#{i} .plot-static svg").bounding_box()
            assert box is not None and box["width"] > 600 and box["height"] > 250, i
            assert pg.locator(f"#{i} .plot-static svg path").count() >= 4, i  # drawn traces
        assert pg.locator("button.gk-live").count() == 0
        assert pg.locator(".drawings svg").count() == 3
        assert pg.locator("#anim svg path").count() >= 2
        assert pg.locator("td.res.fail").count() >= 3  # the classic slot's jumps at entry
        assert pg.locator("#checks td.res.fail").count() == pg.locator(
            "#checks td.res.fail span.fail").count()
        assert [u for u in requests if not u.startswith(("file:", "data:"))] == []
        assert not errors, errors
        screenshot(pg, "report.png", tmp_path, full_page=True)
        pdf = tmp_path / "report.pdf"
        pg.emulate_media(media="print")
        pg.pdf(path=str(pdf), format="A4")  # printing works with the print CSS
        assert pdf.read_bytes()[:5] == b"%PDF-" and pdf.stat().st_size > 50_000


def test_interactive_figures_offline(tmp_path: Path) -> None:
    # --interactive: plotly.js inlined as text, compiled when a figure's button is clicked
    out = tmp_path / "r.html"
    assert main(["report", str(EXAMPLE), "--out", str(out), "--no-cad", "--no-sizing",
                 "--interactive"]) == 0
    text = out.read_text(encoding="utf-8")
    assert '<script type="text/plain" id="gk-plotly">' in text
    requests: list[str] = []
    with browser_context(tmp_path / "chromium", offline=True) as ctx:
        pg = ctx.new_page()
        errors: list[str] = []
        pg.on("pageerror", lambda e: errors.append(str(e)))
        pg.on("request", lambda r: requests.append(r.url))
        pg.goto(out.as_uri())
        assert pg.evaluate("typeof window.Plotly") == "undefined"  # not compiled on load
        assert pg.locator("button.gk-live").count() == 3
        pg.locator("#fig-slot button.gk-live").click()
        pg.wait_for_function("document.querySelector('#fig-slot .plot-live .main-svg')",
                             timeout=60000)
        assert pg.locator("#fig-slot path.js-line").count() >= 2  # Plotly drew the traces
        assert not pg.locator("#fig-slot .plot-static").is_visible()
        assert pg.locator("#fig-motion .plot-static").is_visible()  # the others stay static
        pg.emulate_media(media="print")  # printed, the static drawing again
        assert pg.locator("#fig-slot .plot-static").is_visible()
        assert not pg.locator("#fig-slot .plot-live").is_visible()
        assert [u for u in requests if not u.startswith(("file:", "data:"))] == []
        assert not errors, errors


def test_report_progress_on_a_terminal_only(tmp_path: Path) -> None:
    """``genevakit report`` shows the one progress bar on a terminal, ending at 100 %, and
    prints nothing on stderr when piped."""
    import os
    import subprocess
    import sys

    from ttytools import last_line, run_with_tty_stderr

    src = Path(__file__).parents[1] / "examples" / "paper_standard.toml"
    args = ["report", str(src), "--out"]  # with the drawings: longer than the bar's delay
    rc, out, tty = run_with_tty_stderr([*args, str(tmp_path / "a.html")])
    assert rc == 0, out + tty
    assert "report:" in tty and "100%" in last_line(tty), tty
    piped = subprocess.run([sys.executable, "-m", "genevakit.cli", *args,
                            str(tmp_path / "b.html")], capture_output=True, text=True,
                           env={**os.environ, "MPLBACKEND": "Agg"})
    assert piped.returncode == 0 and piped.stderr == "", piped.stderr
