"""Notebook display of the results: a small HTML table for ``_repr_html_``.

Every result a :class:`~genevakit.Geneva` method returns renders in Jupyter as a one-line
``repr`` (at most :data:`REPR_LIMIT` characters) and, through ``_repr_html_``, as a small
table: its ``to_frame()`` (the first rows of a series) or its scalar fields.
"""

from __future__ import annotations

import dataclasses
import html
import numbers
from collections.abc import Mapping
from typing import Any

from .number_format import fmt_number

REPR_LIMIT = 300  #: the longest one-line repr of a result [characters]
HTML_ROWS = 12  #: rows of a series shown by ``_repr_html_`` (first and last halves)


def scalar_fields(obj: Any) -> dict[str, object]:
    """The scalar (number, string, bool) fields of a dataclass, in order.

    Parameters
    ----------
    obj : dataclass instance
        The result.

    Returns
    -------
    dict of str to object
        Its fields whose values are numbers, strings or bools (units in the names).
    """
    out: dict[str, object] = {}
    for f in dataclasses.fields(obj):
        if f.name.startswith("_"):
            continue
        v = getattr(obj, f.name)
        if isinstance(v, (numbers.Number, str)):
            out[f.name] = v
    return out


def compact_repr(obj: Any) -> str:
    """A one-line repr of a parameter dataclass: only the fields that differ from the defaults.

    A parameter object with dozens of fields reads, in a notebook, as the few that were set
    (``DynamicsParameters(wheel_inertia_kg_m2=1.0)``); all defaults read as ``Name()``. Numbers
    are shown with 6 significant digits; the line is cut at :data:`REPR_LIMIT` characters.

    Parameters
    ----------
    obj : dataclass instance
        The parameters.

    Returns
    -------
    str
        ``Name(field=value, ...)``, at most :data:`REPR_LIMIT` characters.
    """
    parts = []
    for f in dataclasses.fields(obj):
        if not f.repr or f.name.startswith("_"):
            continue
        v = getattr(obj, f.name)
        if f.default is not dataclasses.MISSING:
            default = f.default
        elif f.default_factory is not dataclasses.MISSING:
            default = f.default_factory()
        else:
            default = dataclasses.MISSING
        try:
            same = bool(v == default)
        except (TypeError, ValueError):  # arrays compare element-wise
            same = False
        if same:
            continue
        shown = f"{v:.6g}" if isinstance(v, float) else repr(v)
        parts.append(f"{f.name}={shown}")
    text = f"{type(obj).__name__}({', '.join(parts)})"
    return text if len(text) <= REPR_LIMIT else text[:REPR_LIMIT - 4] + "...)"


def html_table(rows: Mapping[str, object], caption: str) -> str:
    """An HTML table of name / value rows, with a caption.

    Parameters
    ----------
    rows : Mapping of str to object
        The rows (numbers with 5 significant digits, round-off shown as 0).
    caption : str
        The table's caption (escaped).

    Returns
    -------
    str
        ``<table>`` HTML.
    """
    def cell(v: object) -> str:
        if isinstance(v, numbers.Real) and not isinstance(v, bool):
            return html.escape(fmt_number(float(v), digits=5))  # no "-0", no 1e-13 noise
        return html.escape(str(v))

    body = "".join(f"<tr><th style='text-align:left'>{html.escape(str(k))}</th>"
                   f"<td>{cell(v)}</td></tr>" for k, v in rows.items())
    return f"<table><caption>{html.escape(caption)}</caption>{body}</table>"


def result_html(obj: Any, max_rows: int | None = HTML_ROWS) -> str:
    """A result's ``_repr_html_``: its ``to_frame()`` if it has one, else its scalar fields.

    Parameters
    ----------
    obj : object
        The result (a dataclass, or an object with ``to_frame()``).
    max_rows : int or None, optional
        Rows of ``to_frame()`` shown (default :data:`HTML_ROWS`; None: all).

    Returns
    -------
    str
        ``<table>`` HTML, captioned by the result's repr; a series shows its first and last
        ``max_rows`` // 2 rows.
    """
    if hasattr(obj, "to_frame"):
        frame = obj.to_frame().to_html(max_rows=max_rows, float_format="{:.5g}".format)
        return f"<p>{html.escape(repr(obj))}</p>{frame}"
    rows: Mapping[str, object]
    if hasattr(obj, "to_dict"):
        rows = {k: v for k, v in obj.to_dict().items() if isinstance(v, (numbers.Number, str))}
    else:
        rows = scalar_fields(obj)
    return html_table(rows, repr(obj))
