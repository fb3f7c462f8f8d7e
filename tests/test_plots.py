"""Every figure genevakit saves reads alike: the design's name in the title, each axis label
with its unit in one notation (superscript powers, never "^2"), no text under 8 pt, legend
entries that look different when they mean different things, legends that cover neither data
nor text, and numbers on colour maps legible against their cell (WCAG contrast >= 4.5).

The figures are those the commands save: the commands run in-process on the paper's example
with :func:`genevakit.io.save_figure` wrapped to keep each figure, which is then drawn on an
Agg canvas so that Matplotlib reports where every artist landed."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.colors import to_rgba
from matplotlib.lines import Line2D
from matplotlib.patches import Patch
from matplotlib.projections.polar import PolarAxes
from matplotlib.text import Text

import genevakit.io
from genevakit import design_keys
from genevakit.cli import main

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"
DESIGN = EXAMPLES / "paper_packinghouse.toml"
OPTIMAL = EXAMPLES / "paper_optimal.toml"

#: The smallest text a figure may carry at its saved resolution. [pt]
MIN_PT = 8.0
#: WCAG 2 AA contrast for normal text. [-]
MIN_CONTRAST = 4.5
#: A label's unit: "[...]" at its end.
UNIT = re.compile(r"\[([^\[\]]+)\]$")


@pytest.fixture(scope="module")
def saved(tmp_path_factory):
    """(file name, design name, figure) of every figure the commands save."""
    out = tmp_path_factory.mktemp("plots")
    study = out / "sweep.toml"
    study.write_text(f'design = "{DESIGN.as_posix()}"\n[study]\nkind = "sweep"\n'
                     'kinds = ["classic", "combined"]\n[study.grid]\n'
                     'clearance_mm = [0.05, 0.1]\njunction_angle_deg = [8.0, 12.0, 16.0]\n')
    tolerances = out / "mc.toml"
    tolerances.write_text(f'design = "{DESIGN.as_posix()}"\n[study]\nkind = "montecarlo"\n'
                          'kinds = ["combined"]\nsamples = 8\nseed = 1\n'
                          'limits = ["eps_a_deg_s2 <= 1000"]\n[study.tolerances]\n'
                          'clearance_mm = { range = [0.05, 0.15] }\n'
                          'center_distance_mm = { uniform = 0.05 }\n')
    figures: list[tuple[str, str, object]] = []
    original = genevakit.io.save_figure

    def keep(fig, path, **kwargs):
        figures.append((Path(path).name, current[0], fig))
        return original(fig, path, **kwargs)

    current = [""]
    runs = [("paper_packinghouse", ["design", str(DESIGN), "--out", str(out / "d")]),
            ("paper_optimal", ["design", str(OPTIMAL), "--out", str(out / "o")]),
            ("paper_packinghouse", ["compare", str(DESIGN), "--out", str(out / "c")]),
            ("paper_packinghouse", ["simulate", str(DESIGN), "--out", str(out / "s")]),
            ("paper_packinghouse", ["size", str(DESIGN), "--out", str(out / "z")]),
            ("paper_packinghouse", ["engagement", str(DESIGN), "--clearances", "0.05,0.1",
                                    "--out", str(out / "e")]),
            ("paper_packinghouse", ["study", str(study), "--out", str(out / "t"),
                                    "--no-progress"]),
            ("paper_packinghouse", ["study", str(tolerances), "--out", str(out / "m"),
                                    "--no-progress"])]
    mp = pytest.MonkeyPatch()
    mp.setattr(genevakit.io, "save_figure", keep)
    try:
        for name, argv in runs:
            current[0] = name
            assert main(argv) in (0, 1), argv
    finally:
        mp.undo()
    for _file, _name, fig in figures:
        FigureCanvasAgg(fig).draw()
    names = {f for f, _n, _fig in figures}
    assert {"motion.png", "contour_classic.png", "contour_combined.png",
            "optimal_motion.png", "paper_packinghouse_compare.png",
            "paper_packinghouse_combined_accel.png", "paper_packinghouse_combined_force.png",
            "sizing_torque.png", "sizing_pressure.png", "sizing_wear.png",
            "sizing_bearings.png", "paper_packinghouse_engagement.png", "sweep_lines.png",
            "sweep_heatmap.png", "mc_histograms.png", "mc_sensitivity.png"} <= names, names
    return figures


def _by_name(saved, file):
    return next(fig for f, _n, fig in saved if f == file)


def _ids(saved):
    return [f for f, _n, _fig in saved]


def _drawn_tick_labels(fig):
    """The tick labels inside their axis' view (the others are kept by Matplotlib, not drawn)."""
    drawn, every = [], set()
    for ax in fig.findobj(Axes):
        for axis in (ax.xaxis, ax.yaxis):
            lo, hi = sorted(axis.get_view_interval())
            pad = 1e-9 * max(abs(lo), abs(hi), 1.0)
            for tick in axis.get_major_ticks() + axis.get_minor_ticks():
                for label in (tick.label1, tick.label2):
                    every.add(id(label))
                    if (label.get_visible() and label.get_text().strip()
                            and lo - pad <= tick.get_loc() <= hi + pad):
                        drawn.append(label)
    return drawn, every


def _texts(fig):
    """Every text drawn: tick labels in view, titles, axis labels, annotations, legends."""
    ticks, every_tick = _drawn_tick_labels(fig)
    others = [t for t in fig.findobj(Text) if id(t) not in every_tick
              and t.get_visible() and t.get_text().strip()]
    return ticks + others


def _legends(fig):
    out = list(fig.legends)
    out += [ax.get_legend() for ax in fig.axes if ax.get_legend() is not None]
    return out


def _overlap(a, b):
    return a.x0 < b.x1 and b.x0 < a.x1 and a.y0 < b.y1 and b.y0 < a.y1


def test_every_saved_figure_has_the_design_name_in_its_title(saved):
    for file, name, fig in saved:
        titles = [fig._suptitle.get_text()] if fig._suptitle is not None else []
        titles += [ax.get_title() for ax in fig.axes]
        assert any(name in t for t in titles), (file, titles)


def _shown_ticks(axis):
    lo, hi = sorted(axis.get_view_interval())
    pad = 1e-9 * max(abs(lo), abs(hi), 1.0)
    return [t.label1.get_text() for t in axis.get_major_ticks()
            if t.label1.get_visible() and t.label1.get_text().strip()
            and lo - pad <= t.get_loc() <= hi + pad]


def test_axis_labels_carry_a_unit_in_the_one_notation(saved):
    for file, _name, fig in saved:
        for ax in fig.axes:
            if not ax.get_visible():
                continue
            for axis, label in ((ax.xaxis, ax.get_xlabel()), (ax.yaxis, ax.get_ylabel())):
                if not label:
                    shown = _shown_ticks(axis)
                    # an axis without a label shows no numbers (a shared axis), names
                    # categories, or belongs to a colour bar's other side or a polar plot
                    assert (not shown or any(re.search(r"[a-zA-Z_]", t) for t in shown)
                            or hasattr(ax, "_colorbar") or isinstance(ax, PolarAxes)), (
                        file, ax.get_title(), shown[:3])
                    continue
                m = UNIT.search(label)
                assert m, (file, label)
                assert "^" not in m.group(1) and "$" not in m.group(1), (file, label)
        for ax in fig.axes:
            if isinstance(ax, PolarAxes):
                assert re.search(r"\[N\]", ax.get_title()), (file, ax.get_title())


def test_no_power_is_written_with_a_caret_and_no_mathtext(saved):
    # a log axis' ticks are Matplotlib's own mathtext (10^{-1} drawn as a superscript)
    log_tick = re.compile(r"^\$\\mathdefault\{[^$]*\}\$$")
    for file, _name, fig in saved:
        for t in _texts(fig):
            text = t.get_text()
            if log_tick.match(text):
                continue
            assert "^" not in text and "$" not in text, (file, text)


def test_no_text_is_smaller_than_8_pt(saved):
    for file, _name, fig in saved:
        small = [(t.get_text(), t.get_fontsize()) for t in _texts(fig)
                 if t.get_fontsize() < MIN_PT]
        assert not small, (file, small[:5])


def _look(handle):
    if isinstance(handle, Line2D):
        colour = tuple(np.round(to_rgba(handle.get_color(), handle.get_alpha()), 3))
        style = handle.get_linestyle()
        marker = handle.get_marker() if handle.get_marker() not in ("None", None, "") else None
        return colour, style, marker, round(float(handle.get_linewidth()), 1)
    if isinstance(handle, Patch):
        return (tuple(np.round(handle.get_facecolor(), 3)),
                tuple(np.round(handle.get_edgecolor(), 3)), "patch", None)
    return (id(handle), None, None, None)


def test_legend_entries_that_mean_different_things_look_different(saved):
    """Two entries differ in colour, or else in at least two of dash, marker and width (never
    by dash alone: the sizing's dynamic and kinetostatic curves were told apart so)."""
    for file, _name, fig in saved:
        for leg in _legends(fig):
            entries = list(zip(leg.legend_handles, [t.get_text() for t in leg.get_texts()],
                               strict=True))
            for i, (h1, l1) in enumerate(entries):
                for h2, l2 in entries[i + 1:]:
                    if l1 == l2:
                        continue
                    a, b = _look(h1), _look(h2)
                    if a[0] != b[0]:
                        continue
                    differ = sum(x != y for x, y in zip(a[1:], b[1:], strict=True))
                    assert differ >= 2, (file, l1, l2, a, b)


def test_legends_cover_no_data_and_no_text(saved):
    for file, _name, fig in saved:
        renderer = fig.canvas.get_renderer()
        frame = fig.bbox
        for leg in _legends(fig):
            box = leg.get_window_extent(renderer)
            assert (box.x0 >= frame.x0 - 1 and box.x1 <= frame.x1 + 1
                    and box.y0 >= frame.y0 - 1 and box.y1 <= frame.y1 + 1), (file, box)
            own = {id(t) for t in leg.get_texts()} | {id(leg.get_title())}
            for ax in fig.axes:
                if ax.get_visible():
                    assert not _overlap(box, ax.get_window_extent(renderer)), (
                        file, "legend over the axes", ax.get_title())
            for t in _texts(fig):
                if id(t) in own:
                    continue
                assert not _overlap(box, t.get_window_extent(renderer)), (file, t.get_text())


def _luminance(rgb):
    # WCAG 2.x relative luminance (sRGB channel linearisation, Rec. 709 weights)
    def lin(c):
        return c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4

    r, g, b = (lin(c) for c in to_rgba(rgb)[:3])
    return 0.2126 * r + 0.7152 * g + 0.0722 * b


def _contrast(a, b):
    hi, lo = sorted((_luminance(a), _luminance(b)), reverse=True)
    return (hi + 0.05) / (lo + 0.05)


def test_colour_map_numbers_are_legible_against_their_cell(saved):
    maps = [(file, ax) for file, _name, fig in saved for ax in fig.axes if ax.images]
    assert {file for file, _ax in maps} >= {"sweep_heatmap.png", "mc_sensitivity.png"}
    for file, ax in maps:
        im = ax.images[0]
        z = np.asarray(im.get_array(), dtype=float)
        if file == "sweep_heatmap.png":
            assert len(ax.texts) == np.isfinite(z).sum()  # 6 cells: each has its number
        faint = []
        for t in ax.texts:
            i, j = (int(round(v)) for v in t.get_position())
            cell = im.cmap(im.norm(z[j, i]))
            if _contrast(t.get_color(), cell) < MIN_CONTRAST:
                faint.append((t.get_text(), t.get_color(), cell))
        assert not faint, (file, faint)
        assert min(t.get_fontsize() for t in ax.texts) >= MIN_PT


def test_heat_map_axes_are_the_keys_words_and_units_of_the_design_file_reference(saved):
    fig = _by_name(saved, "sweep_heatmap.png")
    top = design_keys.section("design", "")
    ax = next(ax for ax in fig.axes if ax.images)
    for label, key in ((ax.get_xlabel(), "junction_angle_deg"), (ax.get_ylabel(), "clearance_mm")):
        assert key not in label
        assert UNIT.search(label).group(1) == top.key(key).unit, label


def test_every_design_key_unit_is_read_from_its_name_as_the_reference_gives_it():
    """The labels of swept keys come from the names (the study's figures sit below the key
    reference in the layers); the reference's unit of every numeric key is what they read."""
    from genevakit.plot_style import split_unit

    for file in ("design", "requirements"):
        for sec in design_keys.SECTIONS:
            if sec.file != file:
                continue
            for k in sec.keys:
                if k.type in ("number", "integer"):
                    assert split_unit(k.name)[1] == (k.unit or "-"), (sec.name, k.name)


def test_the_straight_slot_says_it_has_no_flare_on_the_scale_of_the_pin_play(saved):
    classic = _by_name(saved, "contour_classic.png")
    flare = classic.axes[1]
    assert any("no flare" in t.get_text() for t in flare.texts)
    lo, hi = flare.get_ylim()
    clearance = 0.1  # paper_packinghouse.toml: clearance_mm
    assert hi - lo >= clearance  # the band +-e/2 shows, not round-off on +-0.04 mm
    combined = _by_name(saved, "contour_combined.png")
    assert not any("no flare" in t.get_text() for t in combined.axes[1].texts)
    assert combined.axes[1].get_ylim()[1] > 1.0  # the flare of the mouth, about 1.2 mm


def test_compare_is_drawn_against_the_crank_angle_as_the_report(saved):
    fig = _by_name(saved, "paper_packinghouse_compare.png")
    bottom = fig.axes[1]
    assert bottom.get_xlabel() == "crank angle alpha [deg]"
    lo, hi = bottom.get_xlim()
    assert lo < -60 and hi > 60  # alpha0 = 72 deg


def test_sizing_torque_tells_the_models_apart_by_colour(saved):
    fig = _by_name(saved, "sizing_torque.png")
    lines = {ln.get_label(): ln for ln in fig.axes[0].get_lines()
             if not ln.get_label().startswith("_")}
    for kind in ("combined", "classic"):
        dyn, kin = lines[f"{kind}, dynamic"], lines[f"{kind}, kinetostatic"]
        assert to_rgba(dyn.get_color()) != to_rgba(kin.get_color())
    assert to_rgba(lines["combined, dynamic"].get_color()) != to_rgba(
        lines["classic, dynamic"].get_color())


def test_a_large_heat_map_drops_its_cell_numbers_but_keeps_its_colour_bar():
    """Beyond MAX_CELL_NUMBERS cells the numbers would not fit at 8 pt: none are written."""
    import pandas as pd

    from genevakit.study.plots import MAX_CELL_NUMBERS, sweep_heatmaps
    from genevakit.study.spec import StudySpec

    e = np.linspace(0.01, 0.2, 12)
    ap = np.linspace(4.0, 20.0, 12)
    assert e.size * ap.size > MAX_CELL_NUMBERS
    grid = np.array([(x, y) for x in e for y in ap])
    df = pd.DataFrame({"clearance_mm": grid[:, 0], "junction_angle_deg": grid[:, 1],
                       "combined_eps_a_deg_s2": 1000 * grid[:, 0] + grid[:, 1]})
    spec = StudySpec(kind="sweep", base={}, kinds=("combined",),
                     grid=(("clearance_mm", tuple(e)), ("junction_angle_deg", tuple(ap))))
    fig = sweep_heatmaps(spec, df)
    FigureCanvasAgg(fig).draw()
    ax = next(ax for ax in fig.axes if ax.images)
    assert not ax.texts
    bar = next(ax for ax in fig.axes if hasattr(ax, "_colorbar"))
    assert UNIT.search(bar.get_ylabel()).group(1) == "deg/s²"
