"""The report's static figures (Plotly figure dicts drawn as SVG by Matplotlib), read back
from the SVG: a line passes through its data under one affine map per axis, a gap (None)
breaks it, equal scales (``scaleanchor``) keep a circle round, every legend group has one
entry, and a figure outside the drawn subset is refused rather than drawn wrong."""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from genevakit.report.figure_svg import figure_svg, supported

SVG = "{http://www.w3.org/2000/svg}"


def paths_of(svg: str, color: str) -> list[list[list[tuple[float, float]]]]:
    """Every path stroked in ``color``, as its subpaths of (x, y) points (SVG units)."""
    out = []
    for p in ET.fromstring(svg).iter(f"{SVG}path"):
        if f"stroke: {color}" not in p.get("style", ""):
            continue
        subs: list[list[tuple[float, float]]] = []
        for cmd, args in re.findall(r"([MLCZz])([^MLCZz]*)", p.get("d", "")):
            nums = [float(v) for v in args.split()]
            pts = list(zip(nums[0::2], nums[1::2], strict=True))
            if cmd == "M":
                subs.append(pts)
            elif cmd in "LC":
                subs[-1].extend(pts)
        out.append(subs)
    return out


def fig(data: list[dict], **layout: object) -> dict:
    return {"data": data, "layout": {"height": 400, **layout}}


def test_a_line_passes_through_its_data() -> None:
    x, y = [0.0, 1.0, 2.0, 5.0], [0.0, 1.0, 4.0, -2.0]
    svg = figure_svg(fig([{"type": "scatter", "mode": "lines", "x": x, "y": y,
                           "line": {"color": "#123456"}}]))
    (subs,) = paths_of(svg, "#123456")
    (pts,) = subs
    px, py = np.array(pts).T
    # one affine map per axis (SVG y points down)
    for data, drawn in ((x, px), (y, py)):
        a, b = np.polyfit(data, drawn, 1)
        assert np.allclose(a * np.array(data) + b, drawn, atol=0.02)
    assert np.polyfit(y, py, 1)[0] < 0


def test_a_gap_breaks_the_line() -> None:
    svg = figure_svg(fig([{"type": "scatter", "mode": "lines", "x": [0, 1, 2, 3, 4],
                           "y": [0, 1, None, 3, 4], "line": {"color": "#654321"}}]))
    (subs,) = paths_of(svg, "#654321")
    assert [len(s) for s in subs] == [2, 2]


def test_equal_scales_keep_a_circle_round() -> None:
    # a wide x range and a narrow y range: without equal scales the circle is an ellipse
    data = [{"type": "scatter", "mode": "lines", "x": [0, 100], "y": [0, 5],
             "line": {"color": "#000001"}}]
    circle = {"type": "circle", "xref": "x", "yref": "y", "x0": 40, "x1": 60, "y0": -10,
              "y1": 10, "line": {"color": "#aa0000"}}
    for anchored in (True, False):
        yaxis = {"scaleanchor": "x", "scaleratio": 1} if anchored else {}
        svg = figure_svg(fig(data, shapes=[circle], yaxis=yaxis))
        ((pts,),) = paths_of(svg, "#aa0000")
        w, h = np.ptp(np.array(pts), axis=0)
        assert (abs(w / h - 1.0) < 0.01) == anchored, (w, h)


def test_legend_one_entry_per_group_and_text_as_text() -> None:
    data = [{"type": "scatter", "x": [0, 1], "y": [0, 1], "name": "classic",
             "legendgroup": "classic", "line": {"color": "#d62728"}},
            {"type": "scatter", "x": [0, 1], "y": [1, 0], "name": "classic",
             "legendgroup": "classic", "showlegend": False, "yaxis": "y2",
             "line": {"color": "#d62728"}},
            {"type": "scatter", "x": [0, 1], "y": [2, 3], "name": "combined",
             "line": {"color": "#1f77b4"}}]
    svg = figure_svg(fig(data, xaxis={"title": {"text": "crank angle α [deg]"}},
                         yaxis={"domain": [0.55, 1.0]}, yaxis2={"domain": [0.0, 0.45]}))
    texts = [t.text or "" for t in ET.fromstring(svg).iter(f"{SVG}text")]
    assert texts.count("classic") == 1 and texts.count("combined") == 1
    assert "crank angle α [deg]" in texts  # text stays text: selectable, found in a PDF
    assert 'viewBox="' in svg.split(">", 1)[0] and ' width="' not in svg.split(">", 1)[0]


@pytest.mark.parametrize("trace", [
    {"type": "bar", "x": [1], "y": [2]},
    {"type": "scatter", "x": [1], "y": [2], "fill": "tozeroy"},
    {"type": "scatter", "x": [1], "y": [2], "mode": "text"},
    {"type": "scatter", "x": [1], "y": [2], "error_y": {"array": [1]}},
])
def test_outside_the_subset_is_refused(trace: dict) -> None:
    assert not supported({"data": [trace], "layout": {}})
    with pytest.raises(ValueError, match="expected a figure of scatter traces"):
        figure_svg({"data": [trace], "layout": {}})
