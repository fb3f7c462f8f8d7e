"""Figures of the clearance dynamics (Matplotlib; computing stays in the other modules).

- :func:`plot_acceleration`: wheel acceleration eps2 vs crank angle, the paper's Fig. 3 /
  Fig. 4, with the motion program's eps2 and the metric windows;
- :func:`plot_contact_force`: normal and friction force vs crank angle, flank in contact;
- :func:`plot_comparison`: classic vs combined overlaid (acceleration and contact force).

The x axis is the crank angle alpha [deg], as in the report, with the time since pin entry
[s] on the top axis (alpha = omega1 t - alpha0). Colours and lines follow
:mod:`genevakit.plot_style`: one hue per slot law; the result with clearance dark and thin,
the motion program (rigid, no clearance) light and wide beneath it. Each function returns the
figure; save it with :func:`genevakit.io.save_figure` (atomic, closes it).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np

from .. import plot_style as ps
from ..units import MM_PER_M
from .result import DynamicsResult


def _time_axis(ax: Any, res: DynamicsResult) -> None:
    """The time since pin entry [s] on the top axis of a crank-angle axis [deg]."""
    a0, w1 = math.degrees(res.design.alpha0), math.degrees(res.design.omega1)
    top = ax.secondary_xaxis("top", functions=(lambda deg: (deg + a0) / w1,
                                               lambda t: t * w1 - a0))
    top.set_xlabel(ps.axis_label("time since pin entry", "s"), fontsize=ps.TEXT_PT)
    top.tick_params(labelsize=ps.TEXT_PT)


def _windows(ax: Any, res: DynamicsResult) -> None:
    """Shade the metric windows: entry (eps_a) and reversal (eps_c)."""
    mt = res.metrics
    spans = [(mt.first_contact_deg, mt.entry_settled_deg, "eps_a"),
             (mt.flank_switch_deg, mt.reversal_settled_deg, "eps_c")]
    for start, end, label in spans:
        if math.isfinite(start) and math.isfinite(end):
            ax.axvspan(start, end, color="0.85", alpha=0.5, lw=0, zorder=0)
            ax.annotate(label, (start, 0.02), xycoords=("data", "axes fraction"),
                        xytext=(2, 0), textcoords="offset points", fontsize=ps.SMALL_PT,
                        color="0.3")


def _events(ax: Any, res: DynamicsResult) -> None:
    mt = res.metrics
    for name, deg in (("first contact", mt.first_contact_deg),
                      ("flank switch", mt.flank_switch_deg),
                      ("last contact", mt.last_contact_deg)):
        if math.isfinite(deg):
            ax.axvline(deg, color=ps.REFERENCE_COLOUR, lw=0.8, ls=":")
            ax.annotate(name, (deg, 0.98), xycoords=("data", "axes fraction"),
                        fontsize=ps.SMALL_PT, rotation=90, va="top", ha="right",
                        color="0.35")


def plot_acceleration(res: DynamicsResult, *, nominal: bool = True, name: str | None = None,
                      law: str | None = None) -> Any:
    """eps2 [deg/s²] vs crank angle [deg] (Fig. 3: classic, Fig. 4: combined).

    Parameters
    ----------
    res : DynamicsResult
        A simulated index motion.
    nominal : bool, optional
        Also draw the motion program's acceleration (default True).
    name : str or None, optional
        The design's name for the title (e.g. its file's stem). Default None.
    law : str or None, optional
        The combined slot's law, for the title, the legend and its colour. Default None.

    Returns
    -------
    matplotlib.figure.Figure
        The acceleration with the contact events and the impact windows marked.
    """
    fig = ps.new_figure(9.0, 4.6)
    ax = fig.subplots()
    colour = ps.law_colour(ps.slot_law(res.kind, law))
    x = np.degrees(res.alpha)
    ax.plot(x, np.degrees(res.eps2), label=f"{ps.slot_label(res.kind, law)}, e = "
            f"{res.design.clearance_mm:g} mm", **ps.model_style(colour, "dynamic"))
    if nominal:
        ax.plot(x, np.degrees(res.eps2_nominal), label="motion program (no clearance)",
                **ps.model_style(colour, "kinetostatic"))
    _events(ax, res)
    _windows(ax, res)
    mt = res.metrics
    ax.set_title(f"eps_a {mt.eps_a_deg_s2:.0f}, eps_b {mt.eps_b_deg_s2:.0f}, eps_c "
                 f"{mt.eps_c_deg_s2:.0f}, eps_d {mt.eps_d_deg_s2:.0f} "
                 f"{ps.unit_text('deg/s^2')} (shaded: impact windows)")
    ax.set_xlabel(ps.axis_label("crank angle alpha", "deg"))
    ax.set_ylabel(ps.axis_label("wheel acceleration eps2", "deg/s^2"))
    ps.style_axes(ax)
    _time_axis(ax, res)
    ps.legend(fig, where="below", ncols=2)
    ps.suptitle(fig, ps.title(f"wheel acceleration with clearance, {res.kind} slot", name,
                              law if res.kind != "classic" else None))
    return fig


def plot_contact_force(res: DynamicsResult, *, name: str | None = None,
                       law: str | None = None) -> Any:
    """Normal and friction force [N] and the penetration [mm] vs crank angle [deg].

    The forces in the slot law's hue (friction lighter and dashed), the penetration grey.

    Parameters
    ----------
    res : DynamicsResult
        A simulated index motion.
    name : str or None, optional
        The design's name for the title (e.g. its file's stem). Default None.
    law : str or None, optional
        The combined slot's law, for the title and the colour. Default None.

    Returns
    -------
    matplotlib.figure.Figure
        Two plots: the forces [N], and the penetration [mm] (< 0: the gap).
    """
    fig = ps.new_figure(9.0, 6.8)
    ax, ax2 = fig.subplots(2, 1, sharex=True)
    x = np.degrees(res.alpha)
    hue = ps.law_colour(ps.slot_law(res.kind, law))
    ax.plot(x, res.normal_force, color=hue, lw=1.0, label="normal force")
    ax.plot(x, res.friction_force, color=ps.lighten(hue, 0.45), lw=1.4, ls="--",
            label="friction force on the pin (along t)")
    _events(ax, res)
    ax.set_ylabel(ps.axis_label("force", "N"))
    ax.set_title(f"peak normal force {res.metrics.peak_contact_force_N:.4g} N")
    ps.style_axes(ax)
    _time_axis(ax, res)
    ax2.plot(x, res.penetration * MM_PER_M, color="0.3", lw=1.0,
             label="penetration (< 0: the gap)")
    ax2.axhline(0.0, color="k", lw=0.5)
    ax2.set_ylabel(ps.axis_label("penetration", "mm"))
    ax2.set_xlabel(ps.axis_label("crank angle alpha", "deg"))
    ps.style_axes(ax2)
    ps.legend(fig, where="below", ncols=3)
    ps.suptitle(fig, ps.title(f"contact forces, {res.kind} slot", name,
                              law if res.kind != "classic" else None))
    return fig


def plot_comparison(results: Mapping[str, DynamicsResult], *, name: str | None = None,
                    law: str | None = None) -> Any:
    """Overlay of several results (e.g. classic vs combined): eps2 and normal force.

    Parameters
    ----------
    results : mapping of str to DynamicsResult
        Label (a slot kind, a law's name, or any) to its simulated index motion.
    name : str or None, optional
        The design's name for the title (e.g. its file's stem). Default None.
    law : str or None, optional
        The law of the ``"combined"`` entry, for the title, the legend and its colour.
        Default None.

    Returns
    -------
    matplotlib.figure.Figure
        Two plots over the crank angle [deg] (time [s] on top): eps2 [deg/s²] with the
        motion programs light and wide beneath, and the normal force [N].
    """
    fig = ps.new_figure(9.0, 7.0)
    ax, ax2 = fig.subplots(2, 1, sharex=True)
    laws = [ps.slot_law(label, law) if label in ("classic", "combined") else label
            for label in results]
    colours = ps.series_colours(laws)
    for (label, res), colour in zip(results.items(), colours, strict=True):
        text = ps.slot_label(label, law) if label in ("classic", "combined") else label
        x = np.degrees(res.alpha)
        ax.plot(x, np.degrees(res.eps2_nominal), label=f"{text}, motion program",
                **ps.model_style(colour, "kinetostatic"))
        ax.plot(x, np.degrees(res.eps2), label=f"{text}, with clearance",
                **ps.model_style(colour, "dynamic"))
        ax2.plot(x, res.normal_force, label=f"{text}, with clearance",
                 **ps.model_style(colour, "dynamic"))
    first = next(iter(results.values()))
    ax.set_ylabel(ps.axis_label("wheel acceleration eps2", "deg/s^2"))
    ps.style_axes(ax)
    _time_axis(ax, first)
    ax2.set_ylabel(ps.axis_label("normal force", "N"))
    ax2.set_xlabel(ps.axis_label("crank angle alpha", "deg"))
    ps.style_axes(ax2)
    ps.legend(fig, where="below", ncols=2)
    e = first.design.clearance_mm
    ps.suptitle(fig, ps.title(f"{' vs '.join(results)} with clearance e = {e:g} mm", name,
                              law))
    return fig
