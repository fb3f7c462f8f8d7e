"""The optimised law's figures of ``genevakit design`` (everything they show is computed in
:mod:`genevakit.optimal.report`)."""

from __future__ import annotations

from pathlib import Path
from typing import Any


def save_optimal_figures(rep: Any, out: Path, name: str | None = None) -> list[Path]:
    """optimal_motion.png (eps2 and jerk of the three laws), optimal_tradeoff.png (objective
    vs junction angle, when the junction angle was optimised) of an
    :class:`~genevakit.optimal.report.OptimalReport`.

    Parameters
    ----------
    rep : OptimalReport
        The report of the optimised law.
    out : pathlib.Path
        The directory the figures are written into.
    name : str or None, optional
        The design's name for the titles. Default None.

    Returns
    -------
    list of pathlib.Path
        The files written.
    """
    from ..io import save_figure
    from ..optimal.plots import comparison_figure, tradeoff_figure

    files = [save_figure(comparison_figure(rep, name=name), out / "optimal_motion.png", dpi=120)]
    if rep.curve is not None:
        best = rep.design.junction_angle_deg
        files.append(save_figure(tradeoff_figure(rep.curve, best, name=name),
                                 out / "optimal_tradeoff.png", dpi=120))
    return files
