"""The self-contained HTML report of a design (``genevakit report``).

- :mod:`.build` -- collects the content of a :class:`genevakit.Geneva` (:class:`ReportData`,
  extra :class:`ReportSection`)
- :mod:`.figures` -- Plotly figure dicts (shared with the live designer)
- :mod:`.html` -- renders one HTML file (Jinja2 templates) with styles, scripts and drawings
  inlined
- :mod:`.figure_svg` -- the figures as static SVG (Matplotlib)
- :mod:`.pdf` -- the HTML printed to an A4 PDF by headless Chromium
- :mod:`.assets` -- plotly.js, the scripts and the CSS, from installed packages
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from .build import Progress, ReportData, ReportSection, build_report

if TYPE_CHECKING:
    from ..geneva import Geneva

__all__ = ["ReportData", "ReportSection", "build_report", "report_html", "write_report"]


def report_html(g: Geneva, *, source: str = "", dynamics: bool = True, cad: bool = True,
                sizing: bool = True, extra_sections: Sequence[ReportSection] = (),
                progress: Progress | None = None, interactive: bool = False) -> str:
    """The report of a :class:`genevakit.Geneva` as an HTML string (what it has computed
    already is not computed again).

    Parameters
    ----------
    g : ~genevakit.Geneva
        The design (its cached results are reused).
    source : str, optional
        Where the design came from (e.g. the design file's path), shown in the header
        (default "": none).
    dynamics : bool, optional
        Simulate both slots and add the dynamics section (default True).
    cad : bool, optional
        Build the drawings and add the CAD section (default True).
    sizing : bool, optional
        Size the drive and add the sizing section: torque, motor, Hertz stress, pin,
        bearings, wear, with the checks' margins (default True).
    extra_sections : sequence of ReportSection, optional
        More sections at the end of the report (default none).
    progress : callable or None, optional
        Called as ``progress(fraction, message)`` with the fraction done in [0, 1] and what
        is being computed (default None: not reported).
    interactive : bool, optional
        Also inline plotly.js (about 4.6 MB) so that a click turns each figure into a Plotly
        figure with zoom and hover (default False: static SVG figures, a small file that
        opens at once).

    Returns
    -------
    str
        The self-contained HTML document.
    """
    from .html import render

    kw: dict[str, Any] = {} if progress is None else {"progress": progress}
    return render(build_report(g, source=source, dynamics=dynamics, cad=cad, sizing=sizing,
                               extra_sections=extra_sections, **kw), interactive=interactive)


def write_report(g: Geneva, path: str | os.PathLike[str], **kwargs: Any) -> Path:
    """Write the report atomically to ``path`` (see :func:`report_html` for the options).

    Parameters
    ----------
    g : ~genevakit.Geneva
        The design (its cached results are reused).
    path : str or os.PathLike
        The HTML file to write (replaced if it exists).
    **kwargs : Any
        The keyword options of :func:`report_html` (``source``, ``dynamics``, ``cad``,
        ``sizing``, ``extra_sections``, ``progress``, ``interactive``).

    Returns
    -------
    pathlib.Path
        The path written.
    """
    from ..io import write_text

    return write_text(path, report_html(g, **kwargs))
