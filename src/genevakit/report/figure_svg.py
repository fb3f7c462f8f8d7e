"""Static SVG of a report figure: the Plotly figure dict of :mod:`.figures` drawn by Matplotlib.

The report shows its figures as inline SVG (no plotly.js to compile: the page opens in well
under a second and prints to A4 at any width, a ``viewBox`` scales it); the same figure dicts
drive the interactive Plotly figures of ``genevakit report --interactive`` and the live
designer. The subset of Plotly drawn here is what :mod:`.figures` uses: ``scatter`` traces
(lines and/or markers, ``None`` as a gap), axes placed by ``domain`` and shared through
``anchor``, ``scaleanchor`` (equal scales), ``shapes`` (lines and circles, in data or
``"y domain"`` coordinates) and a horizontal legend on top. :func:`supported` says whether a
figure lies inside that subset; one that does not is left to Plotly.

Sizes: a figure is drawn ``WIDTH_PX`` wide and its layout's height tall, in CSS pixels
(Matplotlib at 100 dpi: 1 px = 0.72 pt); Plotly's line widths and font sizes are pixels too.
"""

from __future__ import annotations

import io
import math
import re
from collections.abc import Mapping
from typing import Any

import numpy as np

#: The width a static figure is drawn at [CSS px]; the page scales it to its column.
WIDTH_PX = 900
#: Matplotlib's resolution here: 100 dots per inch, so 1 CSS px = 1/100 in = 0.72 pt.
DPI = 100
PT_PER_PX = 72.0 / DPI
#: Plotly's dash names -> Matplotlib's line styles.
DASHES = {"solid": "-", "dash": "--", "dot": ":", "dashdot": "-.", "longdash": "--",
          "longdashdot": "-."}
#: Plotly's default trace colours, in order (a trace without a colour takes the next).
PLOTLY_COLORS = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2",
                 "#7f7f7f", "#bcbd22", "#17becf"]
LEGEND_ROW_PX = 20  # the height of one row of the legend above the plots [px]


def supported(fig: Mapping[str, Any]) -> bool:
    """Whether :func:`figure_svg` can draw ``fig``: every trace a ``scatter`` of lines and/or
    markers (no fills, no error bars), every shape a line or a circle.

    Parameters
    ----------
    fig : Mapping
        A Plotly figure dict (``{"data": [...], "layout": {...}}``).

    Returns
    -------
    bool
        True if the static drawing shows everything the figure holds.
    """
    for t in fig.get("data", []):
        if t.get("type", "scatter") != "scatter" or "x" not in t or "y" not in t:
            return False
        if t.get("fill") not in (None, "none") or "error_y" in t or "error_x" in t:
            return False
        if not set(str(t.get("mode", "lines")).split("+")) <= {"lines", "markers", "none"}:
            return False
    return all(s.get("type") in ("line", "circle")
               for s in fig.get("layout", {}).get("shapes", []))


def _axis_name(ref: str, letter: str) -> str:
    """A trace's axis reference ("x", "x2", "y3") as its layout key ("xaxis", "xaxis2")."""
    n = ref[1:] if ref and ref[0] == letter else ""
    return f"{letter}axis{n if n not in ('', '1') else ''}"


def _title(ax_layout: Mapping[str, Any]) -> str:
    t = ax_layout.get("title", "")
    return str(t.get("text", "") if isinstance(t, Mapping) else t)


def _plain(text: str) -> str:
    """Plotly's title markup (``<br>``, ``<b>``) as plain text (Matplotlib would escape it)."""
    return re.sub(r"<[^>]+>", "", re.sub(r"<br\s*/?>", "\n", text)).replace("$", r"\$")


def figure_svg(fig: Mapping[str, Any], width_px: int = WIDTH_PX) -> str:
    """The figure as an SVG element, ``width_px`` by its layout's height, text as text.

    Parameters
    ----------
    fig : Mapping
        A Plotly figure dict inside the subset of :func:`supported`.
    width_px : int, optional
        The drawing's width [CSS px] (default :data:`WIDTH_PX`); the page scales it.

    Returns
    -------
    str
        An ``<svg>`` element with a ``viewBox`` (no XML declaration), to inline in HTML.

    Raises
    ------
    ValueError
        If the figure is outside the supported subset.
    """
    from matplotlib import rc_context
    from matplotlib.figure import Figure
    from matplotlib.lines import Line2D
    from matplotlib.patches import Ellipse
    from matplotlib.transforms import blended_transform_factory

    if not supported(fig):
        raise ValueError("expected a figure of scatter traces and line/circle shapes, got "
                         + ", ".join(sorted({str(t.get("type", "scatter"))
                                             for t in fig.get("data", [])})))
    lay = fig.get("layout", {})
    traces = list(fig.get("data", []))
    height_px = int(lay.get("height") or 450)
    font_px = float(lay.get("font", {}).get("size", 12))
    marg = {"l": 70, "r": 20, "t": 50, "b": 50, **lay.get("margin", {})}
    legend = [t for t in traces if t.get("showlegend", True) and t.get("name")]
    seen: set[str] = set()
    entries = []
    for t in legend:  # one entry per legend group, as Plotly shows it
        g = str(t.get("legendgroup") or t["name"])
        if g not in seen:
            seen.add(g)
            entries.append(t)
    per_row = max(1, int((width_px - marg["l"] - marg["r"]) // 170))
    rows = math.ceil(len(entries) / per_row) if entries else 0
    top = max(float(marg["t"]), rows * LEGEND_ROW_PX + 8.0)
    rc: dict[str, Any] = {"font.size": font_px * PT_PER_PX, "font.family": "sans-serif",
          "font.sans-serif": ["DejaVu Sans", "Arial", "Helvetica"],
          "svg.fonttype": "none", "svg.hashsalt": "genevakit", "axes.linewidth": 0.6,
          "xtick.major.width": 0.6, "ytick.major.width": 0.6,
          "axes.edgecolor": "#888", "axes.titlesize": font_px * PT_PER_PX,
          "axes.labelsize": font_px * PT_PER_PX,
          "xtick.labelsize": (font_px - 1) * PT_PER_PX,
          "ytick.labelsize": (font_px - 1) * PT_PER_PX}
    with rc_context(rc):  # type: ignore[arg-type]
        f = Figure(figsize=(width_px / DPI, height_px / DPI), dpi=DPI)
        left, right = marg["l"] / width_px, 1.0 - marg["r"] / width_px
        bottom, upper = marg["b"] / height_px, 1.0 - top / height_px
        pairs: dict[tuple[str, str], Any] = {}
        for t in traces:
            pairs.setdefault((_axis_name(str(t.get("xaxis", "x")), "x"),
                              _axis_name(str(t.get("yaxis", "y")), "y")), None)
        shared: dict[str, Any] = {}
        # the lowest plot of a shared x axis carries its ticks and title
        lowest: dict[str, tuple[float, str]] = {}
        for xk, yk in pairs:
            y0 = float(lay.get(yk, {}).get("domain", [0.0, 1.0])[0])
            if xk not in lowest or y0 < lowest[xk][0]:
                lowest[xk] = (y0, yk)
        for xk, yk in sorted(pairs, key=lambda p: -float(
                lay.get(p[1], {}).get("domain", [0.0, 1.0])[1])):
            xl, yl = lay.get(xk, {}), lay.get(yk, {})
            xd, yd = xl.get("domain", [0.0, 1.0]), yl.get("domain", [0.0, 1.0])
            rect = (left + xd[0] * (right - left), bottom + yd[0] * (upper - bottom),
                    (xd[1] - xd[0]) * (right - left), (yd[1] - yd[0]) * (upper - bottom))
            ax: Any = f.add_axes(rect, sharex=shared.get(xk))
            shared.setdefault(xk, ax)
            pairs[(xk, yk)] = ax
            ax.set_ylabel(_plain(_title(yl)))
            if lowest[xk][1] == yk:
                ax.set_xlabel(_plain(_title(xl)))
            else:
                ax.tick_params(labelbottom=False)
            ax.grid(True, color="#e5e5e5", linewidth=0.6)
            ax.set_axisbelow(True)
            ax.margins(x=0.0, y=0.05)
            for side in ("top", "right"):
                ax.spines[side].set_visible(False)
            if yl.get("scaleanchor"):
                ax.set_aspect(float(yl.get("scaleratio", 1.0)), adjustable="datalim")
        handles = {}
        for i, t in enumerate(traces):
            ax = pairs[(_axis_name(str(t.get("xaxis", "x")), "x"),
                        _axis_name(str(t.get("yaxis", "y")), "y"))]
            line = t.get("line", {})
            color = line.get("color") or t.get("marker", {}).get("color") or PLOTLY_COLORS[
                i % len(PLOTLY_COLORS)]
            x = np.array([np.nan if v is None else v for v in t["x"]], dtype=float)
            y = np.array([np.nan if v is None else v for v in t["y"]], dtype=float)
            mode = str(t.get("mode", "lines" if len(x) > 20 else "lines+markers"))
            style = DASHES.get(str(line.get("dash", "solid")), "-") if "lines" in mode else "none"
            (h,) = ax.plot(x, y, color=color, linestyle=style,
                           linewidth=float(line.get("width", 2.0)) * PT_PER_PX,
                           marker="o" if "markers" in mode else None,
                           markersize=float(t.get("marker", {}).get("size", 6)) * PT_PER_PX)
            g = str(t.get("legendgroup") or t.get("name") or "")
            if any(e is t for e in entries):
                handles[g] = (h, _plain(str(t["name"])))
        for s in lay.get("shapes", []):
            xref, yref = str(s.get("xref", "x")), str(s.get("yref", "y"))
            domain = yref.endswith(" domain")
            yk = _axis_name(yref.removesuffix(" domain"), "y")
            xk = _axis_name(xref, "x")
            ax = pairs.get((xk, yk)) or next((a for (px, py), a in pairs.items()
                                              if py == yk or px == xk), None)
            if ax is None:
                continue
            ln = s.get("line", {})
            kw = {"color": ln.get("color", "#444"),
                  "linewidth": float(ln.get("width", 2.0)) * PT_PER_PX,
                  "linestyle": DASHES.get(str(ln.get("dash", "solid")), "-")}
            x0, x1 = float(s["x0"]), float(s["x1"])
            y0, y1 = float(s["y0"]), float(s["y1"])
            if s["type"] == "line":
                tr = blended_transform_factory(ax.transData, ax.transAxes) if domain \
                    else ax.transData
                ax.add_line(Line2D([x0, x1], [y0, y1], transform=tr, **kw))
            else:
                ax.add_patch(Ellipse(((x0 + x1) / 2, (y0 + y1) / 2), abs(x1 - x0),
                                     abs(y1 - y0), fill=False, **kw))
                ax.update_datalim([(x0, y0), (x1, y1)])
                ax.autoscale_view()
        if handles:
            f.legend([h for h, _ in handles.values()], [n for _, n in handles.values()],
                     loc="upper right", bbox_to_anchor=(right, 1.0 - 2.0 / height_px),
                     ncol=min(per_row, len(handles)), frameon=False,
                     handlelength=2.6, columnspacing=1.4, borderaxespad=0.0)
        buf = io.StringIO()
        f.savefig(buf, format="svg", metadata={"Date": None, "Creator": None})
    svg = buf.getvalue()
    svg = svg[svg.index("<svg"):]
    # scale to the page's column: drop the fixed size, keep the viewBox
    return re.sub(r'<svg([^>]*?) width="[^"]*" height="[^"]*"', r"<svg\1", svg, count=1)
