"""The one look of genevakit's Matplotlib figures: size, text, units, titles, colours, legends.

Every figure of the package is made here (:func:`new_figure`, outside pyplot: no backend is
chosen or switched) and dressed by these helpers, so that all of them read alike:

- **Size and text.** :data:`DPI` is the resolution the figures are saved at; no text is smaller
  than :data:`SMALL_PT` (8 pt, 13 px at 120 dpi). Sizes are given to each artist, not through
  the global ``rcParams`` (a notebook's settings stay as they are).
- **Units.** An axis label is ``"quantity [unit]"`` (:func:`axis_label`), with the powers as
  superscripts (``deg/s²``, ``kg m²``) as in the HTML report; ``^2`` appears nowhere.
  :func:`quantity_label` reads the label of a key or column from its name's unit suffix
  (``clearance_mm`` -> ``"clearance e [mm]"``, ``combined_eps_a_deg_s2`` ->
  ``"combined eps_a [deg/s²]"``).
- **Titles** name the design and its law when the caller gives them (:func:`title`).
- **Colours.** Each slot law has one hue (:data:`LAW_COLOURS`: classic red, the septic blue,
  given coefficients green, optimal purple, clearance-compensated orange). The models are told
  apart by lightness and line width, not by dash alone (:func:`model_style`): the dynamic
  result (with clearance) dark and thin on top, the kinetostatic one (the motion program,
  rigid, no clearance) light and wide beneath it.
- **Legends** sit outside the axes (:func:`legend`), so they cover neither data nor labels.
- **Text on colour maps** is black or white, whichever contrasts more with the cell
  (:func:`text_colour`, WCAG 2 relative luminance; the better of the two is always >= 4.58:1).
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from typing import Any

from .number_format import unit_text

#: Resolution the figures are saved at. [dots per inch]
DPI = 120
#: Body text: axis labels, tick labels. [pt]
TEXT_PT = 9.0
#: The smallest text of any figure: legends, annotations, numbers in cells. [pt]
SMALL_PT = 8.0
#: Axes titles. [pt]
TITLE_PT = 10.0
#: Figure titles (the design's name). [pt]
SUPTITLE_PT = 11.0
#: Default figure size, width and height. [in]
FIGSIZE = (8.0, 4.5)
#: Grid line opacity. [-]
GRID_ALPHA = 0.3
#: Neutral colour of reference lines (junctions, dwell, limits).
REFERENCE_COLOUR = "0.45"

#: One hue per slot law (and per slot whose law is implied). The combined slot without a
#: named law is the septic (the default law).
LAW_COLOURS: dict[str, str] = {
    "classic": "#d62728",
    "solved": "#1f77b4",
    "septic": "#1f77b4",
    "combined": "#1f77b4",
    "given": "#2ca02c",
    "optimal": "#9467bd",
    "optimised": "#9467bd",
    "compensated": "#ff7f0e",
}
#: Hues for series that are not a law (or a second series of the same law), in order.
SPARE_COLOURS = ("#8c564b", "#e377c2", "#17becf", "#bcbd22", "#7f7f7f", "#000000")

#: How each model is drawn: lightness (0 the hue itself, > 0 towards white), line width,
#: marker size and z order. Dynamic on top, thin and dark; kinetostatic beneath, wide, light.
MODEL_STYLES: dict[str, dict[str, float]] = {
    "dynamic": {"lighten": 0.0, "lw": 1.0, "ms": 2.2, "zorder": 3.0},
    "kinetostatic": {"lighten": 0.55, "lw": 2.8, "ms": 4.5, "zorder": 2.0},
}

# unit suffixes of genevakit's key and column names, longest first
_SUFFIXES: tuple[tuple[str, str], ...] = (
    ("_N_s_per_m", "N s/m"), ("_N_per_m_n", "N/m^n"), ("_N_m_s", "N m s/rad"),
    ("_kg_m2", "kg m^2"),
    ("_kg_m3", "kg/m^3"), ("_deg_s2", "deg/s^2"), ("_rad_s2", "rad/s^2"),
    ("_rad_s3", "rad/s^3"), ("_deg_s", "deg/s"), ("_rad_s", "rad/s"), ("_mm_s", "mm/s"),
    ("_m_s", "m/s"), ("_N_m", "N m"), ("_per_min", "1/min"), ("_MPa", "MPa"),
    ("_GPa", "GPa"), ("_HV", "HV"), ("_rpm", "rpm"), ("_deg", "deg"), ("_mm", "mm"),
    ("_um", "um"), ("_N", "N"), ("_J", "J"), ("_W", "W"), ("_m", "m"), ("_s", "s"),
)

# names whose unit is not a suffix
_UNITS_BY_NAME = {"jerk_limit": "x classic"}

# words of the design's own keys (the symbols of the paper, as the design-file reference)
_WORDS = {
    "slots": "slots z", "center_distance": "centre distance a", "pin_radius": "pin radius r",
    "clearance": "clearance e", "junction_angle": "junction angle alpha_p",
    "crank_speed": "crank speed n1", "crank_radius": "crank radius b",
    "alpha0": "half engagement angle alpha0", "beta0": "half index angle beta0",
    "entry_gap": "entry gap",
}

_SYMBOL = re.compile(r"(?<![A-Za-z0-9])(eps_[a-d]|alpha_p)(?![A-Za-z0-9])")


def axis_label(quantity: str, unit: str) -> str:
    """The one form of an axis label: ``"quantity [unit]"``.

    Parameters
    ----------
    quantity : str
        What the axis shows, e.g. ``"wheel acceleration eps2"``.
    unit : str
        Its unit (:func:`unit_text` converts it), e.g. ``"deg/s^2"``; ``"-"`` for a pure
        number.

    Returns
    -------
    str
        E.g. ``"wheel acceleration eps2 [deg/s²]"``.
    """
    return f"{quantity} [{unit_text(unit)}]"


def split_unit(name: str) -> tuple[str, str]:
    """A key's or column's name split into its quantity and the unit its suffix names.

    Parameters
    ----------
    name : str
        A design key or metric column, e.g. ``"clearance_mm"``,
        ``"combined_eps_a_deg_s2"``, ``"dynamics.brake_torque_N_m"``.

    Returns
    -------
    tuple of (str, str)
        The name without the suffix and the unit as genevakit writes it (``"mm"``,
        ``"deg/s^2"``); ``"-"`` when the name carries no unit (a pure number).
    """
    if name in _UNITS_BY_NAME:
        return name, _UNITS_BY_NAME[name]
    for suffix, unit in _SUFFIXES:
        if name.endswith(suffix) and len(name) > len(suffix):
            return name[: -len(suffix)], unit
    return name, "-"


def quantity_label(name: str) -> str:
    """The axis label of a key or column, from its name: words, symbol and unit.

    Parameters
    ----------
    name : str
        A design key (``"junction_angle_deg"``, a table's ``"dynamics.brake_torque_N_m"``) or
        a metric column (``"combined_eps_a_deg_s2"``, ``"ratio_eps_a"``).

    Returns
    -------
    str
        E.g. ``"junction angle alpha_p [deg]"``, ``"dynamics: brake torque [N m]"``,
        ``"combined eps_a [deg/s²]"``.
    """
    table, _, key = name.rpartition(".")
    stem, unit = split_unit(key)
    words = _WORDS.get(stem)
    if words is None:
        kept = _SYMBOL.sub(lambda m: m.group(0).replace("_", "\0"), stem)
        words = kept.replace("_", " ").replace("\0", "_")
    return axis_label(f"{table}: {words}" if table else words, unit)


def title(subject: str, name: str | None = None, law: str | None = None) -> str:
    """A figure's title: the design's name and law (when given), then what it shows.

    Parameters
    ----------
    subject : str
        What the figure shows, e.g. ``"wheel acceleration with clearance"``.
    name : str or None, optional
        The design's name (e.g. its file's stem). Default None: not shown.
    law : str or None, optional
        The combined slot's law (``"solved"``, ``"given"``, ``"optimal"``). Default None.

    Returns
    -------
    str
        ``"NAME, LAW law: subject"``, or ``subject`` alone.
    """
    head = ", ".join(p for p in (name, f"{law} law" if law else None) if p)
    return f"{head}: {subject}" if head else subject


def new_figure(width_in: float = FIGSIZE[0], height_in: float = FIGSIZE[1], *,
               layout: Any = "constrained", **kwargs: Any) -> Any:
    """A Matplotlib Figure outside pyplot, at :data:`DPI`, constrained layout.

    No backend is chosen or switched (a notebook's stays as it is);
    :func:`genevakit.io.save_figure` renders it by file type.

    Parameters
    ----------
    width_in, height_in : float, optional
        Size. Default :data:`FIGSIZE`. [in]
    layout : {"constrained", "compressed", "tight"} or None, optional
        Matplotlib's layout engine. Default ``"constrained"`` (it makes room for the legends
        outside the axes).
    **kwargs
        Passed to :class:`matplotlib.figure.Figure`.

    Returns
    -------
    matplotlib.figure.Figure
        The new, empty figure.
    """
    from matplotlib.figure import Figure

    return Figure(figsize=(width_in, height_in), dpi=kwargs.pop("dpi", DPI), layout=layout,
                  **kwargs)


def style_axes(ax: Any, *, grid: bool = True) -> Any:
    """Tick labels at :data:`TEXT_PT`, a light grid, the labels' sizes set.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The axes.
    grid : bool, optional
        Draw the grid (default True).

    Returns
    -------
    matplotlib.axes.Axes
        ``ax``.
    """
    ax.tick_params(labelsize=TEXT_PT)
    ax.xaxis.label.set_fontsize(TEXT_PT)
    ax.yaxis.label.set_fontsize(TEXT_PT)
    ax.title.set_fontsize(TITLE_PT)
    if grid:
        ax.grid(True, alpha=GRID_ALPHA)
    return ax


def suptitle(fig: Any, text: str) -> Any:
    """The figure's title at :data:`SUPTITLE_PT`.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure.
    text : str
        The title (:func:`title`).

    Returns
    -------
    matplotlib.text.Text
        The title's artist.
    """
    return fig.suptitle(text, fontsize=SUPTITLE_PT)


def _rgb(colour: Any) -> tuple[float, float, float]:
    from matplotlib.colors import to_rgb

    r, g, b = to_rgb(colour)
    return float(r), float(g), float(b)


def lighten(colour: Any, amount: float) -> tuple[float, float, float]:
    """A colour mixed towards white.

    Parameters
    ----------
    colour : Matplotlib colour
        The hue.
    amount : float
        0 the colour itself, 1 white. [-]

    Returns
    -------
    tuple of float
        RGB in [0, 1].
    """
    r, g, b = _rgb(colour)
    return (r + (1 - r) * amount, g + (1 - g) * amount, b + (1 - b) * amount)


def law_colour(law: str) -> str:
    """The hue of a slot law (or slot), grey for an unknown one.

    Parameters
    ----------
    law : str
        ``"classic"``, ``"solved"`` / ``"septic"``, ``"given"``, ``"optimal"``,
        ``"compensated"``, or ``"combined"`` (the septic's hue).

    Returns
    -------
    str
        The colour as hex.
    """
    return LAW_COLOURS.get(law, SPARE_COLOURS[-2])


def slot_law(kind: str, law: str | None = None) -> str:
    """The law that colours a slot's series: ``"classic"``, else the combined slot's law.

    Parameters
    ----------
    kind : str
        The slot: ``"classic"``, ``"combined"`` (or another name, e.g. ``"compensated"``).
    law : str or None, optional
        The combined slot's law. Default None: the slot's own name stands for it.

    Returns
    -------
    str
        A key of :data:`LAW_COLOURS` (or the name given).
    """
    return "classic" if kind == "classic" else (law or kind)


def slot_label(kind: str, law: str | None = None) -> str:
    """A slot as legends name it: ``"classic"``, ``"combined (solved law)"``.

    Parameters
    ----------
    kind : str
        The slot.
    law : str or None, optional
        The combined slot's law. Default None: not named.

    Returns
    -------
    str
        The label.
    """
    return kind if kind == "classic" or not law or law == kind else f"{kind} ({law} law)"


def series_colours(laws: Sequence[str]) -> list[str]:
    """One hue per series: its law's, or a spare hue where two series would share one.

    Parameters
    ----------
    laws : sequence of str
        The law (or slot) of each series, in drawing order.

    Returns
    -------
    list of str
        Distinct hex colours, the law's own wherever it is free.
    """
    out: list[str] = []
    spare = iter(SPARE_COLOURS)
    for law in laws:
        c = LAW_COLOURS.get(law)
        while c is None or c in out:
            c = next(spare)
        out.append(c)
    return out


def model_style(colour: Any, model: str, *, markers: bool = False) -> dict[str, Any]:
    """Keyword arguments of :meth:`~matplotlib.axes.Axes.plot` for one model of a law.

    Parameters
    ----------
    colour : Matplotlib colour
        The law's hue (:func:`law_colour`, :func:`series_colours`).
    model : {"dynamic", "kinetostatic"}
        The dynamic result (with clearance) or the kinetostatic one (the motion program:
        rigid, no clearance).
    markers : bool, optional
        Markers only, no line (scattered samples). Default False.

    Returns
    -------
    dict
        ``color``, ``lw`` (or ``ls="none"``, ``marker``, ``ms``) and ``zorder``.
    """
    s = MODEL_STYLES[model]
    kw: dict[str, Any] = {"color": lighten(colour, s["lighten"]), "zorder": s["zorder"]}
    if markers:
        kw.update(ls="none", marker="o", ms=s["ms"], mew=0)
    else:
        kw.update(lw=s["lw"], solid_capstyle="butt")
    return kw


def legend(target: Any, *, where: str = "right", ncols: int = 1,
           handles: Sequence[Any] | None = None, labels: Sequence[str] | None = None,
           title: str | None = None) -> Any:
    """A legend outside the axes, at :data:`SMALL_PT`: it covers no data and no label.

    Parameters
    ----------
    target : matplotlib.axes.Axes or matplotlib.figure.Figure
        Axes: the legend to the right of them (constrained layout makes room). Figure: one
        legend for all its axes (each label once), outside below or to the right.
    where : {"right", "below"}, optional
        Where, for a figure (an axes' legend is always to its right). Default "right".
    ncols : int, optional
        Columns of entries. Default 1.
    handles, labels : sequence, optional
        The entries. Default: the labelled artists of the axes (of all axes of a figure).
    title : str or None, optional
        The legend's title. Default None.

    Returns
    -------
    matplotlib.legend.Legend or None
        The legend; None if there is nothing to show.
    """
    from matplotlib.figure import Figure

    if handles is None or labels is None:
        axes = target.axes if isinstance(target, Figure) else [target]
        seen: dict[str, Any] = {}
        for ax in axes:
            for h, lab in zip(*ax.get_legend_handles_labels(), strict=True):
                seen.setdefault(lab, h)
        labels, handles = list(seen), list(seen.values())
    if not labels:
        return None
    kw: dict[str, Any] = {"fontsize": SMALL_PT, "ncols": ncols, "title": title,
                          "title_fontsize": SMALL_PT, "frameon": False}
    if isinstance(target, Figure):
        kw["loc"] = "outside lower center" if where == "below" else "outside right center"
        return target.legend(handles, labels, **kw)
    return target.legend(handles, labels, loc="upper left", bbox_to_anchor=(1.02, 1.0),
                         borderaxespad=0.0, **kw)


def relative_luminance(colour: Any) -> float:
    """WCAG 2 relative luminance of a colour (sRGB linearised, weighted).

    Parameters
    ----------
    colour : Matplotlib colour
        The colour.

    Returns
    -------
    float
        0 for black to 1 for white. [-]
    """
    def lin(c: float) -> float:
        return c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4

    r, g, b = (lin(c) for c in _rgb(colour))
    return 0.2126 * r + 0.7152 * g + 0.0722 * b


def contrast_ratio(a: Any, b: Any) -> float:
    """WCAG 2 contrast ratio of two colours.

    Parameters
    ----------
    a, b : Matplotlib colour
        The colours (text and background).

    Returns
    -------
    float
        1 (equal) to 21 (black on white). [-]
    """
    la, lb = sorted((relative_luminance(a), relative_luminance(b)), reverse=True)
    return (la + 0.05) / (lb + 0.05)


def text_colour(background: Any) -> str:
    """Black or white, whichever contrasts more with ``background``.

    Parameters
    ----------
    background : Matplotlib colour
        The cell's colour.

    Returns
    -------
    str
        ``"black"`` or ``"white"``.
    """
    return ("black" if contrast_ratio("black", background) >= contrast_ratio("white", background)
            else "white")


def annotate_cells(ax: Any, image: Any, values: Any, fmt: Any, *,
                   max_cells: int = 120) -> int:
    """Write each cell's value on a colour map, black or white by the cell's colour.

    The numbers are :data:`SMALL_PT`; they are left out when there are more than
    ``max_cells`` cells (they would not fit at a readable size).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The axes of the map.
    image : matplotlib.image.AxesImage
        The map (its colour map and norm colour the cells).
    values : numpy.ndarray
        The 2-D values, row j at y = j, column i at x = i; NaN cells stay empty.
    fmt : callable
        ``fmt(value) -> str``.
    max_cells : int, optional
        Most cells that get a number. Default 120.

    Returns
    -------
    int
        The number of cells written.
    """
    import numpy as np

    z = np.asarray(values, dtype=float)
    if z.size > max_cells:
        return 0
    n = 0
    for (j, i), v in np.ndenumerate(z):
        if np.isfinite(v):
            cell = image.cmap(image.norm(v))
            ax.text(i, j, fmt(v), ha="center", va="center", fontsize=SMALL_PT,
                    color=text_colour(cell))
            n += 1
    return n
