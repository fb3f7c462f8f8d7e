"""The designer's state: the design-file keys in a URL query, their controls and valid ranges.

The URL query holds design-file keys (``slots=10&center_distance_mm=300&...``; sections
dotted: ``synthesis.entry_order=3``, ``dynamics.contact_model=hunt_crossley``) on top of a base
design (the file given to ``genevakit serve``, or the paper's example), applied by the
pipeline's one rule (:func:`genevakit.design_file.apply_changes`). A value is read like a
TOML value (integer, float, true/false, else the string), so a bad value reaches the core's
validation and gets the CLI's message. An empty value removes the key (its default applies:
alpha0, beta0 and b follow z and a unless the base file gives them).
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable, Iterable, Mapping
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from ..design_file import apply_changes
from ..geneva import Geneva

#: The paper's design example (examples/paper_packinghouse.toml without the printed
#: coefficients): the base design of ``genevakit serve`` without a FILE.
DEFAULT_DESIGN: dict[str, Any] = {
    "slots": 10, "center_distance_mm": 300.0, "pin_radius_mm": 12.0, "clearance_mm": 0.1,
    "junction_angle_deg": 12.0, "crank_speed_rpm": 30.0, "crank_radius_mm": 92.0,
    # alpha0 = 72 deg and beta0 = 18 deg are the defaults for z = 10: left out, they follow z
    "synthesis": {"entry_order": 2, "junction_order": 4},
}

SECTIONS = ("synthesis", "dynamics", "cad")


@dataclass(frozen=True)
class Control:
    """One control of the page: a design-file key, its unit and how to step it.

    Parameters
    ----------
    key : str
        The design-file key, dotted for a table (``"synthesis.entry_order"``).
    label : str
        The control's label on the page.
    unit : str
        The key's unit as the design file takes it (``"mm"``, ``"deg"``, ``"rpm"``), or "".
    kind : {"int", "float"}
        The type of its values.
    step : float
        The slider's step, in ``unit``.
    optional : bool, optional
        Whether the control may be left empty, for the design's default (default False).
    default_text : str, optional
        The default in words, shown when it is empty (e.g. ``"a sin(π/z)"``; default "").
    """

    key: str
    label: str
    unit: str
    kind: str  #: "int" or "float"
    step: float
    optional: bool = False  #: empty = the design's default
    default_text: str = ""


CONTROLS = (
    Control("slots", "number of slots z", "", "int", 1),
    Control("center_distance_mm", "centre distance a", "mm", "float", 0.5),
    Control("pin_radius_mm", "pin radius r", "mm", "float", 0.1),
    Control("clearance_mm", "clearance e (slot width − 2r)", "mm", "float", 0.01),
    Control("junction_angle_deg", "junction angle α_p", "deg", "float", 0.1),
    Control("crank_speed_rpm", "crank speed n1", "rpm", "float", 1),
    Control("crank_radius_mm", "crank radius b", "mm", "float", 0.05, True, "a sin(π/z)"),
    Control("alpha0_deg", "half engagement angle α0", "deg", "float", 0.1, True, "90 − 180/z"),
    Control("beta0_deg", "half index angle β0", "deg", "float", 0.1, True, "180/z"),
    Control("synthesis.entry_order", "entry order (derivatives held 0)", "", "int", 1),
    Control("synthesis.junction_order", "junction order (derivatives matched)", "", "int", 1),
)


def parse_value(text: str) -> Any:
    """A query value read like a TOML scalar: int, float, true/false, else the string.

    Parameters
    ----------
    text : str
        The value in the URL query.

    Returns
    -------
    int, float, bool or str
        The value, the string stripped of surrounding white space if nothing else.
    """
    s = text.strip()
    for conv in (int, float):
        try:
            return conv(s)
        except ValueError:
            pass
    if s in ("true", "false"):
        return s == "true"
    return s


def apply_query(base: Mapping[str, Any], items: Iterable[tuple[str, str]]) -> dict[str, Any]:
    """``base`` (a design-file mapping) with the query's keys set (dotted: in a table); an
    empty value removes the key.

    Parameters
    ----------
    base : mapping
        The base design-file mapping (top-level keys in mm/deg/rpm and optional tables).
    items : iterable of tuple of (str, str)
        The query's (key, value text) pairs, values read by :func:`parse_value`.

    Returns
    -------
    dict
        The changed design-file mapping (not yet validated as a design).
    """
    return apply_changes(base, {key: None if text.strip() == "" else parse_value(text)
                                for key, text in items})


def to_query(data: Mapping[str, Any]) -> list[tuple[str, str]]:
    """A design-file mapping as query items (the inverse of :func:`apply_query`; nested
    tables such as the synthesis coefficients as JSON).

    Parameters
    ----------
    data : mapping
        A design-file mapping.

    Returns
    -------
    list of tuple of (str, str)
        (key, value text) pairs, a table's keys dotted.
    """
    out = []
    for k, v in data.items():
        if isinstance(v, Mapping):
            out += [(f"{k}.{kk}", _text(vv)) for kk, vv in v.items()]
        else:
            out.append((k, _text(v)))
    return out


def _text(v: Any) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, Mapping | list):
        return json.dumps(v)
    return str(v)


def toml_text(data: Mapping[str, Any], header: str = "") -> str:
    """A design-file mapping as TOML text (:func:`genevakit.design_file.design_toml`), after
    a comment header.

    Parameters
    ----------
    data : mapping
        A design-file mapping.
    header : str, optional
        Lines written as ``#`` comments before the design (default none).

    Returns
    -------
    str
        The TOML text.
    """
    from ..design_file import design_toml

    return "".join(f"# {line}\n" for line in header.splitlines()) + design_toml(data)


def order_limits() -> dict[str, tuple[int, int]]:
    """Allowed entry and junction orders of the synthesis (inclusive), as
    :mod:`genevakit.design_keys` describes them.

    Returns
    -------
    dict of str to tuple of (int, int)
        ``entry_order`` and ``junction_order`` -> (lowest, highest).
    """
    from ..design_keys import section

    syn = section("design", "synthesis")
    out = {}
    for name in ("entry_order", "junction_order"):
        k = syn.key(name)
        if k.low is None or k.high is None:  # the reference describes both ends
            raise LookupError(f"design_keys describes no range of synthesis.{name}")
        out[name] = (int(k.low.at({})[0]), int(k.high.at({})[0]))
    return out


#: Relative width to which a range's end is found where another key's limit binds it. [-]
END_RTOL = 1e-10


def ranges(g: Geneva) -> dict[str, dict[str, Any]]:
    """The valid range of each control given the other values of a valid design: ``min``,
    ``max`` (None: unbounded) and whether each end is included.

    The ends are the key's own limits as :mod:`genevakit.design_keys` describes them (the
    validation's named constants, and its dependent limits evaluated for this design). Where
    such an end is not valid with the other inputs as they are (another key's limit binds
    first: a small centre distance merges the slots when the crank radius follows it), the
    end is where the validation itself starts refusing, found by bisection between the
    design's value and the described limit to :data:`END_RTOL` (and reported as included:
    the last value found valid). The number of slots is an integer: the counts next to the
    design's are tried one by one, down and up, until the validation refuses one.

    Parameters
    ----------
    g : Geneva
        A valid design.

    Returns
    -------
    dict of str to dict
        Control key -> ``min``, ``max``, ``min_inclusive``, ``max_inclusive``, in the key's
        design-file unit (mm, deg, rpm; slots and orders as integers).
    """
    from ..design_keys import section
    from ..errors import DesignError

    d = g.file_design
    table = d.input_dict()
    top = section("design", "")

    def valid(key: str, value: float) -> bool:
        """Whether the design with ``key`` set to ``value`` passes the validation (the
        other inputs as given; defaults such as b = a sin(pi/z) follow)."""
        try:
            d.replace(**{key: value})
        except DesignError:
            return False
        return True

    def end(key: str, current: float,
            limit: tuple[float, bool] | None) -> tuple[float | None, bool]:
        """The end of ``key``'s range towards ``limit`` (value, closed; None: unbounded)."""
        if limit is None:
            return None, False
        lim, closed = limit
        probe = lim if closed else float(np.nextafter(lim, current))
        if probe == current or valid(key, probe):
            return lim, closed  # the described limit binds
        ok, bad = current, probe  # ok valid, bad refused: bisect
        while abs(bad - ok) > END_RTOL * max(abs(ok), abs(bad), 1e-300):
            mid = 0.5 * (ok + bad)
            if mid in (ok, bad):
                break
            if valid(key, mid):
                ok = mid
            else:
                bad = mid
        return ok, True

    out: dict[str, dict[str, Any]] = {}
    for c in CONTROLS:
        if c.key.startswith("synthesis."):
            continue
        k = top.key(c.key)
        lows = k.low.at(table, d) if k.low is not None else None
        highs = k.high.at(table, d) if k.high is not None else None
        if c.kind == "int":
            out[c.key] = _integer_range(c.key, d.slots, lows, highs, valid)
            continue
        current = float(table[c.key])
        lo, lo_in = end(c.key, current, lows)
        hi, hi_in = end(c.key, current, highs)
        out[c.key] = {"min": lo, "max": hi, "min_inclusive": lo_in, "max_inclusive": hi_in}
    for name, (lo_i, hi_i) in order_limits().items():
        out[f"synthesis.{name}"] = {"min": lo_i, "max": hi_i, "min_inclusive": True,
                                    "max_inclusive": True}
    return out


def _integer_range(key: str, current: int, low: tuple[float, bool] | None,
                   high: tuple[float, bool] | None,
                   valid: Callable[[str, float], bool]) -> dict[str, Any]:
    """The integer values of ``key`` around ``current`` that the validation admits with the
    other inputs as given: each value tried from ``current`` down and up until the first
    refused one, within the described limits (the constraints of the slots, e.g. merging at
    the bottom or the pin's speed with b following z, depend on it through sin(pi/z))."""
    lo = math.ceil(low[0] if low[1] else low[0] + 0.5) if low is not None else current
    hi = math.floor(high[0] if high[1] else high[0] - 0.5) if high is not None else current
    first = current
    while first - 1 >= lo and valid(key, first - 1):
        first -= 1
    last = current
    while last + 1 <= hi and valid(key, last + 1):
        last += 1
    return {"min": first, "max": last, "min_inclusive": True, "max_inclusive": True}


def slider_bounds(g: Geneva) -> dict[str, tuple[float, float]]:
    """Fixed slider ends around the base design (wide enough to reach invalid values, so
    that the page can show what the core says about them).

    Parameters
    ----------
    g : Geneva
        The base design.

    Returns
    -------
    dict of str to tuple of (float, float)
        Control key -> (low end, high end) of its slider, in the key's design-file unit.
    """
    d = g.file_design
    a = d.center_distance_mm
    orders = order_limits()
    return {
        "slots": (3, 24),
        "center_distance_mm": (round(0.25 * a, 1), round(3.0 * a, 1)),
        "pin_radius_mm": (0.1, round(max(3.0 * d.pin_radius_mm, 1.0), 1)),
        "clearance_mm": (0.0, round(max(20.0 * d.clearance_mm, 1.0), 2)),
        "junction_angle_deg": (0.0, float(d.alpha0_deg)),
        "crank_speed_rpm": (1.0, max(300.0, 3.0 * d.crank_speed_rpm)),
        "crank_radius_mm": (round(0.2 * a, 1), round(a, 1)),
        "alpha0_deg": (1.0, 89.0),
        "beta0_deg": (1.0, 89.0),
        "synthesis.entry_order": orders["entry_order"],
        "synthesis.junction_order": orders["junction_order"],
    }


def schema(g: Geneva) -> dict[str, Any]:
    """Controls, the base design's values (query text) and slider ends, for the page.

    Parameters
    ----------
    g : Geneva
        The base design.

    Returns
    -------
    dict
        ``controls`` (each :class:`Control` as a dict, with its ``value`` as query text and
        its ``slider`` ends) and ``base_query`` (the base design as query items), JSON-ready.
    """
    base = dict(to_query(g.to_dict()))
    sliders = slider_bounds(g)
    return {
        "controls": [dict(asdict(c), value=base.get(c.key, ""), slider=sliders[c.key])
                     for c in CONTROLS],
        "base_query": base,
    }
