"""Static assets of the report and the live designer: plotly.js (from the Plotly package),
``mechanism.js`` (the SVG animation), ``report.js`` (the report's figures and animation) and
``report.css``; all read from installed packages, so
the report and the app need no network."""

from __future__ import annotations

import functools
from importlib import resources

from ..extras import require


@functools.cache
def plotly_js() -> str:
    """The plotly.js bundle that the Python ``plotly`` package ships (minified, ~4.6 MB).

    Raises
    ------
    MissingExtraError
        When Plotly (the ``web`` extra) is not installed.
    """
    require("web", "the HTML report and the live designer", ("plotly",))
    files = resources.files("plotly")
    return (files / "package_data" / "plotly.min.js").read_text(encoding="utf-8")


@functools.cache
def static_text(name: str) -> str:
    """A file of ``genevakit/report/static`` (``mechanism.js``, ``report.js``, ``report.css``)."""
    return (resources.files("genevakit.report") / "static" / name).read_text(encoding="utf-8")
