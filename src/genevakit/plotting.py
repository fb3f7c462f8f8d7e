"""Plots of a design (Matplotlib, no screen needed): motion curves and slot contours.

Kept apart from the computing modules; every function returns a Figure in the one style of
:mod:`genevakit.plot_style`, and :func:`genevakit.io.save_figure` writes it atomically.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from . import plot_style as ps
from .contour import SlotContours, slot_contours
from .program import MotionProgram
from .units import MM_PER_M

#: Largest lateral offset of a slot's paths and flanks read as none: a straight slot. Far
#: below any machining tolerance; a straight slot's offsets are round-off (about 1e-14 mm).
NO_FLARE_MM = 1e-6


def new_figure(**kwargs: Any) -> Any:
    """A Matplotlib Figure outside pyplot (:func:`genevakit.plot_style.new_figure`).

    No backend is chosen or switched (a notebook's stays as it is), and
    :func:`genevakit.io.save_figure` renders it by file type.

    Parameters
    ----------
    **kwargs
        Passed to :class:`matplotlib.figure.Figure` (e.g. ``figsize`` in inches, ``layout``);
        the style's dpi and constrained layout unless given.

    Returns
    -------
    matplotlib.figure.Figure
        The new, empty figure.
    """
    size = kwargs.pop("figsize", ps.FIGSIZE)
    return ps.new_figure(*size, **kwargs)


def _program_law(program: MotionProgram, law: str | None) -> str:
    return "classic" if program.kind == "classic" else (law or program.kind)


def motion_figure(programs: list[MotionProgram], n: int = 2001, *, name: str | None = None,
                  law: str | None = None) -> Any:
    """beta, omega2, eps2 and jerk vs crank angle, one line per program (classic vs combined).

    Parameters
    ----------
    programs : list of MotionProgram
        The programs to draw, all of the same design (the first one's design titles the
        figure and marks the junctions).
    n : int, optional
        Samples over the engagement per program. Default 2001.
    name : str or None, optional
        The design's name for the title (e.g. its file's stem). Default None.
    law : str or None, optional
        The combined slot's law, for the title and its colour. Default None.

    Returns
    -------
    matplotlib.figure.Figure
        Four stacked axes: beta [deg], omega2 [rad/s], eps2 [rad/s²] and jerk [rad/s³]
        vs crank angle alpha [deg].
    """
    fig = ps.new_figure(8.0, 10.0)
    axes = fig.subplots(4, 1, sharex=True)
    rows = [("beta", ps.axis_label("wheel angle beta", "deg"), np.degrees),
            ("omega2", ps.axis_label("wheel speed omega2", "rad/s"), None),
            ("eps2", ps.axis_label("wheel acceleration eps2", "rad/s^2"), None),
            ("jerk", ps.axis_label("wheel jerk", "rad/s^3"), None)]
    d = programs[0].design
    laws = [_program_law(p, law) for p in programs]
    for prog, lw_name, colour in zip(programs, laws, ps.series_colours(laws), strict=True):
        st = prog.sample(n)
        x = np.degrees(st.alpha)
        label = prog.kind if prog.kind == "classic" or law is None else f"{prog.kind} ({lw_name})"
        for ax, (attr, _label, conv) in zip(axes, rows, strict=True):
            y = getattr(st, attr)
            ax.plot(x, conv(y) if conv else y, color=colour, lw=1.4, label=label,
                    ls="--" if prog.kind == "classic" else "-")
    for ax, (_attr, label, _conv) in zip(axes, rows, strict=True):
        ax.set_ylabel(label)
        ps.style_axes(ax)
        for s in (-1, 1):
            ax.axvline(s * d.junction_angle_deg, color=ps.REFERENCE_COLOUR, lw=0.8, ls=":")
    for s in (-1, 1):
        axes[0].annotate("-alpha_p" if s < 0 else "+alpha_p", (s * d.junction_angle_deg, 1.0),
                         xycoords=("data", "axes fraction"), xytext=(0, 3),
                         textcoords="offset points", ha="center", va="bottom",
                         fontsize=ps.SMALL_PT, color=ps.REFERENCE_COLOUR)
    axes[-1].set_xlabel(ps.axis_label("crank angle alpha", "deg"))
    ps.legend(fig, where="below", ncols=len(programs) + 1,
              handles=[*axes[0].get_legend_handles_labels()[0],
                       _line(color=ps.REFERENCE_COLOUR, lw=0.8, ls=":")],
              labels=[*axes[0].get_legend_handles_labels()[1], "junctions +-alpha_p"])
    ps.suptitle(fig, ps.title(f"motion, z = {d.slots}, a = {d.center_distance_mm:g} mm, "
                              f"b = {d.crank_radius_mm:.3f} mm, n1 = {d.crank_speed_rpm:g} rpm",
                              name, law))
    return fig


def _line(**kwargs: Any) -> Any:
    from matplotlib.lines import Line2D

    return Line2D([], [], **kwargs)


def contour_figure(program: MotionProgram, n: int = 721,
                   contours: SlotContours | None = None, *, name: str | None = None,
                   law: str | None = None) -> Any:
    """The slot: theoretical (pin-centre) paths and practical flanks (the paper's Fig. 1-2).

    Left: to scale, with the pin drawn at entry, junction and slot bottom. Right: the lateral
    offset of the paths and flanks from the slot axis vs distance from the wheel centre, with
    the lateral scale exaggerated to show the flare of the mouth, beside the band of the
    pin's play +-e/2. A straight slot (offsets below :data:`NO_FLARE_MM`) has no flare: its
    panel says so and keeps the scale of the play, so that round-off is not drawn as data.
    ``contours``: the program's contours if already computed (else ``n`` samples).

    Parameters
    ----------
    program : MotionProgram
        The motion program (classic or combined) whose slot is drawn.
    n : int, optional
        Samples of the contours when ``contours`` is None. Default 721.
    contours : SlotContours or None, optional
        The program's contours if already computed. Default None: computed here.
    name : str or None, optional
        The design's name for the title (e.g. its file's stem). Default None.
    law : str or None, optional
        The combined slot's law, for the title and its colour. Default None.

    Returns
    -------
    matplotlib.figure.Figure
        Two axes: the slot to scale [mm] and the lateral offsets vs distance from the wheel
        centre [mm].
    """
    from matplotlib.patches import Circle

    d = program.design
    sc = slot_contours(program, n) if contours is None else contours
    slot_law = _program_law(program, law)
    hue = ps.law_colour(slot_law)
    entry_kw = {"color": "0.15", "lw": 1.1, "ls": "--"}
    exit_kw = {"color": "0.5", "lw": 1.1, "ls": "-."}
    fig = ps.new_figure(12.0, 6.0)
    ax, ax2 = fig.subplots(1, 2, gridspec_kw={"width_ratios": [1.0, 1.3]})
    ax.plot(*(sc.flank_pos * MM_PER_M), color=hue, lw=1.6, label="flanks (practical contour)")
    ax.plot(*(sc.flank_neg * MM_PER_M), color=hue, lw=1.6)
    ax.plot(*(sc.entry_path * MM_PER_M), label="entry path (pin centre)", **entry_kw)
    ax.plot(*(sc.exit_path * MM_PER_M), label="exit path (pin centre)", **exit_kw)
    for i in (0, sc.junction_index, len(sc.alpha) - 1):
        c = sc.entry_path[:, i] * MM_PER_M
        ax.add_patch(Circle(tuple(c), d.pin_radius_mm, fill=False, color="0.3", lw=0.8,
                            label="pin at entry, junction, slot bottom" if i == 0 else None))
    rim = np.linspace(-1.5 * d.beta0, 1.5 * d.beta0, 200)
    ax.plot(d.outer_radius_mm * np.cos(rim), d.outer_radius_mm * np.sin(rim), color="0.7",
            lw=1.0, label="outer radius")
    ax.set_aspect("equal")
    ax.set_xlabel(ps.axis_label("x along the slot axis", "mm"))
    ax.set_ylabel(ps.axis_label("y", "mm"))
    ax.set_title(f"to scale (pin r = {d.pin_radius_mm:g} mm)")
    ps.style_axes(ax)

    half = sc.offset * MM_PER_M
    rho_path = np.hypot(*sc.entry_path) * MM_PER_M
    rho_flank = np.hypot(*sc.flank_pos) * MM_PER_M
    pos = sc.flank_pos[1] * MM_PER_M - half
    neg = -(sc.flank_neg[1] * MM_PER_M) - half
    ent, ext = sc.entry_path[1] * MM_PER_M, sc.exit_path[1] * MM_PER_M
    play = 0.5 * d.clearance_mm
    ax2.axhspan(-play, play, color="0.88", lw=0, zorder=0,
                label=f"pin play +-e/2 = +-{play:g} mm")
    ax2.plot(rho_flank, pos, color=hue, lw=1.6, label="flanks (practical contour)")
    ax2.plot(rho_flank, neg, color=ps.lighten(hue, 0.35), lw=1.6, ls=":",
             label="-y flank, mirrored")
    ax2.plot(rho_path, ent, label="entry path (pin centre)", **entry_kw)
    ax2.plot(rho_path, ext, label="exit path (pin centre)", **exit_kw)
    junction = np.hypot(*sc.entry_path[:, sc.junction_index]) * MM_PER_M
    ax2.axvline(junction, color=ps.REFERENCE_COLOUR, ls=":", lw=0.8)
    ax2.annotate("junction", (junction, 1.0), xycoords=("data", "axes fraction"),
                 textcoords="offset points", xytext=(4, -4), ha="left", va="top",
                 fontsize=ps.SMALL_PT, color=ps.REFERENCE_COLOUR)
    flare = float(np.max(np.abs(np.concatenate([pos, neg, ent, ext]))))
    if flare < NO_FLARE_MM:
        span = max(2.0 * play, 0.01)
        ax2.set_ylim(-span, span)
        ax2.text(0.5, 0.72, f"no flare: straight slot\n(largest lateral offset {flare:.1g} mm)",
                 transform=ax2.transAxes, ha="center", va="center", fontsize=ps.TEXT_PT,
                 color="0.2", bbox={"boxstyle": "round", "fc": "white", "ec": "0.7"})
        ax2.set_title("flare of the mouth: none")
    else:
        ax2.set_title("flare of the mouth (lateral scale exaggerated)")
    ax2.set_xlabel(ps.axis_label("distance from the wheel centre", "mm"))
    ax2.set_ylabel(ps.axis_label("lateral offset (flanks: beyond r + e/2)", "mm"))
    ps.style_axes(ax2)
    ps.legend(fig, where="below", ncols=4)
    ps.suptitle(fig, ps.title(f"{program.kind} slot", name,
                              law if program.kind != "classic" else None))
    return fig
