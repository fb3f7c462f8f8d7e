"""Figures of the sizing: crank torque, contact pressure and wear along the flank, bearing
loads (polar). Each function returns a matplotlib Figure; nothing here selects a backend.

Colours and lines follow :mod:`genevakit.plot_style`: one hue per slot law (classic red, the
combined slot its law's hue); the dynamic loads (with clearance) dark and thin on top, the
kinetostatic ones (the motion program, rigid) light and wide beneath.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .. import plot_style as ps
from .result import SizingResult

#: Index cycles the wear figure accumulates. [-]
WEAR_CYCLES = 1e6


def _dwell(ks: Any) -> float:
    return ks.locking.friction_torque_N_m if ks.locking is not None else 0.0


def _model(ls: Any) -> str:
    return ls.load.source if ls.load.source in ps.MODEL_STYLES else "dynamic"


def _cases(ks: Any) -> list[Any]:
    return [ls for ls in (ks.kinetostatic, ks.dynamic) if ls is not None]


def torque_figure(result: SizingResult, *, name: str | None = None,
                  law: str | None = None) -> Any:
    """Crank torque vs crank angle over a whole revolution (dwell: locking friction).

    Parameters
    ----------
    result : ~genevakit.sizing.result.SizingResult
        The sizing (:meth:`genevakit.Geneva.size`).
    name : str or None, optional
        The design's name for the title (e.g. its file's stem). Default None.
    law : str or None, optional
        The combined slot's law, for the title and the legend. Default None.

    Returns
    -------
    matplotlib.figure.Figure
        Crank torque [N m] over the crank angle [deg], every kind and load case.
    """
    fig = ps.new_figure(9.0, 4.6)
    ax = fig.add_subplot()
    for kind, ks in result.kinds.items():
        hue = ps.law_colour(ps.slot_law(kind, law))
        for ls in _cases(ks):
            al = np.degrees(ls.load.alpha)
            ax.plot(al, ls.load.crank_torque, label=f"{ps.slot_label(kind, law)}, "
                    f"{ls.load.source}", **ps.model_style(hue, _model(ls)))
    a0 = np.degrees(result.design.alpha0)
    dw = _dwell(result.primary)
    ax.plot([a0, 180.0], [dw, dw], ":", color=ps.REFERENCE_COLOUR, lw=1.2,
            label="dwell: locking friction")
    ax.plot([-180.0, -a0], [dw, dw], ":", color=ps.REFERENCE_COLOUR, lw=1.2)
    ax.set_xlim(-180, 180)
    ax.set_xlabel(ps.axis_label("crank angle alpha", "deg"))
    ax.set_ylabel(ps.axis_label("crank torque T1", "N m"))
    ps.style_axes(ax)
    ps.legend(ax)
    ps.suptitle(fig, ps.title("crank torque over a revolution", name, law))
    return fig


def pressure_figure(result: SizingResult, *, name: str | None = None,
                    law: str | None = None) -> Any:
    """Hertz peak pressure vs position along the flank (from the mouth).

    Parameters
    ----------
    result : ~genevakit.sizing.result.SizingResult
        The sizing (:meth:`genevakit.Geneva.size`).
    name : str or None, optional
        The design's name for the title (e.g. its file's stem). Default None.
    law : str or None, optional
        The combined slot's law, for the title and the legend. Default None.

    Returns
    -------
    matplotlib.figure.Figure
        Peak pressure [MPa, log scale] over the flank position [mm], with the allowable.
    """
    fig = ps.new_figure(9.0, 4.6)
    ax = fig.add_subplot()
    for kind, ks in result.kinds.items():
        hue = ps.law_colour(ps.slot_law(kind, law))
        for ls in _cases(ks):
            on = ls.load.flank != 0.0
            ax.plot(ls.load.flank_position[on] * 1e3, ls.contact.peak_pressure_Pa[on] * 1e-6,
                    label=f"{ps.slot_label(kind, law)}, {ls.load.source}",
                    **ps.model_style(hue, _model(ls), markers=True))
    allow = result.primary.inputs.materials.allowable_contact_pressure_MPa
    ax.axhline(allow, color="k", lw=1.0, ls=":", label=f"allowable {allow:g} MPa")
    ax.set_xlabel(ps.axis_label("position along the flank from the mouth", "mm"))
    ax.set_ylabel(ps.axis_label("Hertz peak pressure p0", "MPa"))
    ax.set_yscale("log")
    ps.style_axes(ax)
    ps.legend(ax)
    ps.suptitle(fig, ps.title("contact pressure along the flank", name, law))
    return fig


def wear_figure(result: SizingResult, *, name: str | None = None,
                law: str | None = None) -> Any:
    """Archard wear depth along both flanks after :data:`WEAR_CYCLES` index cycles.

    Parameters
    ----------
    result : ~genevakit.sizing.result.SizingResult
        The sizing (:meth:`genevakit.Geneva.size`).
    name : str or None, optional
        The design's name for the title (e.g. its file's stem). Default None.
    law : str or None, optional
        The combined slot's law, for the title and the legend. Default None.

    Returns
    -------
    matplotlib.figure.Figure
        Wear depth [µm] over the flank position [mm], of the dynamic loads where they were
        sized, else the kinetostatic ones; the slot by hue, the flank by line (+y solid, -y
        dashed).
    """
    fig = ps.new_figure(9.0, 4.6)
    ax = fig.add_subplot()
    for kind, ks in result.kinds.items():
        hue = ps.law_colour(ps.slot_law(kind, law))
        ls = ks.dynamic if ks.dynamic is not None else ks.kinetostatic
        w = ls.wear
        scale = WEAR_CYCLES / w.slots * 1e6  # per engagement -> after the cycles, in um
        label = f"{ps.slot_label(kind, law)} ({ls.load.source})"
        ax.plot(w.position * 1e3, w.depth_pos * scale, "-", color=hue, lw=1.2,
                label=f"{label}, +y flank")
        ax.plot(w.position * 1e3, w.depth_neg * scale, "--", color=ps.lighten(hue, 0.3),
                lw=1.2, label=f"{label}, -y flank")
    ax.set_xlabel(ps.axis_label("position along the flank from the mouth", "mm"))
    ax.set_ylabel(ps.axis_label(f"wear depth after {WEAR_CYCLES:.0e} index cycles", "um")
                  .replace("1e+06", "10⁶"))
    ps.style_axes(ax)
    ps.legend(ax)
    ps.suptitle(fig, ps.title("wear along the flanks", name, law))
    return fig


def bearing_figure(result: SizingResult, *, name: str | None = None,
                   law: str | None = None) -> Any:
    """Polar plot of the wheel and crank bearing loads over the index (fixed frame).

    Parameters
    ----------
    result : ~genevakit.sizing.result.SizingResult
        The sizing (:meth:`genevakit.Geneva.size`).
    name : str or None, optional
        The design's name for the title (e.g. its file's stem). Default None.
    law : str or None, optional
        The combined slot's law, for the title and the colour. Default None.

    Returns
    -------
    matplotlib.figure.Figure
        Two polar plots of the primary kind's bearing loads [N] (direction in the fixed
        frame [deg]), the legend below them.
    """
    fig = ps.new_figure(10.0, 5.6)
    ks = result.primary
    hue = ps.law_colour(ps.slot_law(ks.kind, law))
    for j, shaft in enumerate(("wheel", "crank")):
        ax = fig.add_subplot(1, 2, j + 1, projection="polar")
        for ls in _cases(ks):
            vec = ls.wheel_bearing if j == 0 else ls.crank_bearing
            model = _model(ls)
            ax.plot(np.arctan2(vec[1], vec[0]), np.hypot(vec[0], vec[1]),
                    label=f"{ps.slot_label(ks.kind, law)}, {ls.load.source}",
                    **ps.model_style(hue, model, markers=model == "dynamic"))
        ax.set_title(f"{shaft} shaft: bearing load [N] by direction [deg]")
        ps.style_axes(ax)
    ps.legend(fig, where="below", ncols=2)
    ps.suptitle(fig, ps.title("bearing loads over the index", name, law))
    return fig
