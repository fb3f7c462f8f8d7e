"""Figures of the optimised law (Matplotlib figures outside pyplot, in the style of
:mod:`genevakit.plot_style`; :func:`genevakit.io.save_figure` writes them)."""

from __future__ import annotations

from typing import Any

import numpy as np

from .. import plot_style as ps


def comparison_figure(report: Any, n: int = 2001, *, name: str | None = None) -> Any:
    """Wheel acceleration and jerk vs crank angle: classic, septic and optimised.

    Parameters
    ----------
    report : OptimalReport
        The comparison (:func:`.report.compare_laws`); its LP bound is drawn if present.
    n : int, optional
        Samples of each motion program (default 2001).
    name : str or None, optional
        The design's name for the title (e.g. its file's stem). Default None.

    Returns
    -------
    matplotlib.figure.Figure
        Two panels: eps2 [rad/s²] and jerk [rad/s³] vs crank angle [deg], one hue per law.
    """
    d = report.columns[0].design
    o = report.options
    labels = [c.label for c in report.columns]
    styles = dict(zip(labels, ("--", ":", "-"), strict=False))
    fig = ps.new_figure(8.0, 7.5)
    axes = fig.subplots(2, 1, sharex=True)
    for c, colour in zip(report.columns, ps.series_colours(labels), strict=True):
        st = c.program.sample(n)
        x = np.degrees(st.alpha)
        for ax, y in zip(axes, (st.eps2, st.jerk), strict=True):
            ax.plot(x, y, ls=styles.get(c.label, "-"), color=colour, lw=1.4, label=c.label)
    if report.bound is not None:
        for s in (-1, 1):
            axes[0].axhline(s * report.bound.eps2_lower_rad_s2, color=ps.REFERENCE_COLOUR,
                            lw=0.8, ls="-.", label="LP lower bound of the peak" if s > 0 else None)
    axes[0].set_ylabel(ps.axis_label("wheel acceleration eps2", "rad/s^2"))
    axes[1].set_ylabel(ps.axis_label("wheel jerk", "rad/s^3"))
    axes[1].set_xlabel(ps.axis_label("crank angle alpha", "deg"))
    for ax in axes:
        ps.style_axes(ax)
    ps.legend(fig, where="below", ncols=4)
    ps.suptitle(fig, ps.title(f"z = {d.slots}: classic, septic and optimised ({o.label})",
                              name, "optimal"))
    return fig


def tradeoff_figure(curve: Any, best_deg: float | None = None, *,
                    name: str | None = None) -> Any:
    """The objective (classic = 1) vs the junction angle: optimised, septic, LP bound.

    Parameters
    ----------
    curve : TradeoffCurve
        The trade-off curve (:func:`.junction.tradeoff_curve`).
    best_deg : float or None, optional
        The best junction angle, marked by a vertical line (default None: none). [deg]
    name : str or None, optional
        The design's name for the title (e.g. its file's stem). Default None.

    Returns
    -------
    matplotlib.figure.Figure
        The normalised objectives vs the junction angle [deg].
    """
    fig = ps.new_figure(8.0, 4.6)
    ax = fig.subplots()
    x = curve.junction_angle_deg
    ax.plot(x, curve.optimised, "o-", color=ps.law_colour("optimal"), label="optimised")
    ax.plot(x, curve.septic, "s:", color=ps.law_colour("solved"), label="septic (paper)")
    if np.isfinite(curve.bound).any():
        ax.plot(x, curve.bound, "-.", color="0.3", label="LP lower bound")
    ax.axhline(1.0, color=ps.law_colour("classic"), lw=0.8, ls="--", label="classic")
    if best_deg is not None:
        ax.axvline(best_deg, color=ps.REFERENCE_COLOUR, lw=0.8,
                   label=f"best alpha_p = {best_deg:.2f} deg")
    ax.set_xlabel(ps.axis_label("junction angle alpha_p", "deg"))
    ax.set_ylabel(ps.axis_label(f"{curve.label} / classic", "-"))
    ps.style_axes(ax)
    ps.legend(ax)
    ps.suptitle(fig, ps.title("optimised law vs the junction angle", name, "optimal"))
    return fig
