"""Numbers as genevakit prints them: a unit, sensible significant figures, no round-off noise.

One function, :func:`fmt_number`, formats the numbers people read (the report, the command
line's tables, the notebook tables): 4 significant figures by default, plain notation from
1e-4 to 1e9 (scientific outside), NaN and None as "—", inf as "∞". A value within a
tolerance of zero prints as "0" and the tolerance ("0 (tol 1e-9)"), one below :data:`ZERO`
(round-off, e.g. 1.96e-13 or -8.7e-14 of a quantity that is exactly 0) as "0": never "-0" or
1e-13 noise. :func:`check_value` applies it to a check (its limit gives the tolerance or the
scale).
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping
from typing import Any

#: Significant figures of a number by default.
DIGITS = 4
#: Magnitude below which a number with no scale of its own is round-off and prints as 0
#: (in the report's units: mm, deg, rad/s², N ...). [its unit]
ZERO = 1e-12
#: Of a check's limit: relative size below which a value is round-off and prints as 0. [-]
ZERO_RELATIVE = 1e-9
#: A check's limit of at most this magnitude (and not 0) is a tolerance of zero: a value
#: within it prints as "0 (tol limit)". [the check's unit]
TOLERANCE_LIMIT = 1e-5
#: The text of a missing or undefined number (None, NaN).
MISSING = "—"


_SUPERSCRIPTS = {"^2": "²", "^3": "³", "^-1": "⁻¹", "^n": "ⁿ"}


def unit_text(unit: str) -> str:
    """A unit as genevakit prints it (figures, tables): powers as superscripts, micrometres as µm.

    Parameters
    ----------
    unit : str
        The unit as genevakit writes it in names and docstrings, e.g. ``"deg/s^2"``,
        ``"kg m^2"``, ``"um"``; ``""`` or ``"-"`` for a pure number.

    Returns
    -------
    str
        ``"deg/s²"``, ``"kg m²"``, ``"µm"``; ``"-"`` for a pure number.
    """
    text = unit.strip() or "-"
    for power, sup in _SUPERSCRIPTS.items():
        text = text.replace(power, sup)
    return re.sub(r"\bum\b", "µm", text)


def short(x: float, digits: int = DIGITS) -> str:
    """``x`` to ``digits`` significant figures, without padding: ``1e-9``, ``0.3142``, ``12346``.

    Parameters
    ----------
    x : float
        A finite number.
    digits : int, optional
        Significant figures (default :data:`DIGITS`).

    Returns
    -------
    str
        Plain notation from 1e-4 up to 1e9 (integers of more than ``digits`` figures rounded
        to the unit), scientific outside it with a short exponent (``1.962e-13``); never
        "-0".
    """
    a = abs(x)
    if a == 0.0:
        return "0"
    if a < 1e-4 or a >= 1e9:
        mant, exp = f"{x:.{digits - 1}e}".split("e")
        if "." in mant:
            mant = mant.rstrip("0").rstrip(".")
        s = f"{mant}e{int(exp)}"
    elif a >= 10 ** (digits - 1):
        s = f"{x:.0f}"
    else:
        s = f"{x:.{digits}g}"
    return "0" if s in ("-0", "0") else s


def fmt_number(v: Any, unit: str = "", *, digits: int = DIGITS, tol: float | None = None,
               zero: float = ZERO) -> str:
    """A number as the report prints it, with its unit (plain text, not escaped).

    Parameters
    ----------
    v : Any
        The value: a float or an int, a bool ("yes"/"no"), None or NaN (:data:`MISSING`),
        inf ("∞", "−∞"); the strings ``"inf"``/``"-inf"``/``"nan"`` (JSON's) as the numbers;
        any other value as its ``str``.
    unit : str, optional
        Its unit, appended after a space (default "": none).
    digits : int, optional
        Significant figures (default :data:`DIGITS`).
    tol : float or None, optional
        A tolerance of zero: a value of at most this magnitude prints as "0 (tol ...)"
        (default None: none). [the value's unit]
    zero : float, optional
        Magnitude below which the value is round-off and prints as "0" (default
        :data:`ZERO`). [the value's unit]

    Returns
    -------
    str
        E.g. ``"12.35 mm"``, ``"0 (tol 1e-9) mm"``, ``"—"``; never ``"-0"``.
    """
    if isinstance(v, str):
        v = {"inf": math.inf, "-inf": -math.inf, "nan": math.nan}.get(v, v)
        if isinstance(v, str):
            return v
    if v is None:
        return MISSING
    if isinstance(v, bool):
        return "yes" if v else "no"
    if not isinstance(v, int | float):
        try:
            v = float(v)
        except (TypeError, ValueError):
            return str(v)
    suffix = f" {unit}" if unit else ""
    if isinstance(v, int):
        return f"{v}{suffix}"
    if math.isnan(v):
        return MISSING
    if math.isinf(v):
        return ("∞" if v > 0 else "−∞") + suffix
    if tol is not None and tol > 0 and abs(v) <= tol:
        return f"0 (tol {short(tol, digits)}){suffix}"
    if abs(v) < zero:
        return f"0{suffix}"
    return short(v, digits) + suffix


def check_tolerance(limit: Any) -> float | None:
    """The tolerance of zero a check's limit stands for, if it is one.

    Parameters
    ----------
    limit : Any
        The check's limit (a number; anything else has none).

    Returns
    -------
    float or None
        ``|limit|`` when it is not 0 and at most :data:`TOLERANCE_LIMIT` (e.g. a round-off
        or chord tolerance of 1e-6 mm), else None. [the check's unit]
    """
    if isinstance(limit, bool) or not isinstance(limit, int | float):
        return None
    a = abs(float(limit))
    return a if 0.0 < a <= TOLERANCE_LIMIT else None


def check_zero(limit: Any) -> float:
    """Magnitude below which a check's value is round-off: :data:`ZERO_RELATIVE` of its limit
    (of 1 for a limit below 1).

    Parameters
    ----------
    limit : Any
        The check's limit (a number; anything else is taken as 1).

    Returns
    -------
    float
        The round-off threshold. [the check's unit]
    """
    if isinstance(limit, bool) or not isinstance(limit, int | float) or not math.isfinite(limit):
        return ZERO_RELATIVE
    return ZERO_RELATIVE * max(abs(float(limit)), 1.0)


def check_value(c: Mapping[str, Any], *, unit: bool = False, digits: int = DIGITS) -> str:
    """A check's value as the report prints it: 0 within the tolerance its limit stands for
    (:func:`check_tolerance`) or below round-off (:func:`check_zero`).

    Parameters
    ----------
    c : Mapping
        The check as a dict (``value``, ``limit``, ``unit``).
    unit : bool, optional
        Append the check's unit (default False).
    digits : int, optional
        Significant figures (default :data:`DIGITS`).

    Returns
    -------
    str
        The value's text, e.g. ``"0 (tol 1e-6)"`` for a closed outline's 1.3e-13 mm gap.
    """
    limit = c.get("limit")
    return fmt_number(c.get("value"), str(c.get("unit", "")) if unit else "", digits=digits,
                      tol=check_tolerance(limit), zero=check_zero(limit))


def check_limit(c: Mapping[str, Any], *, unit: bool = False, digits: int = DIGITS) -> str:
    """A check's limit with its relation, e.g. ``"<= 1e-6"`` or ``">= 0.05 mm"``.

    Parameters
    ----------
    c : Mapping
        The check as a dict (``relation``, ``limit``, ``unit``).
    unit : bool, optional
        Append the check's unit (default False).
    digits : int, optional
        Significant figures (default :data:`DIGITS`).

    Returns
    -------
    str
        The relation and the limit.
    """
    lim = fmt_number(c.get("limit"), str(c.get("unit", "")) if unit else "", digits=digits,
                     zero=0.0)
    return f"{c.get('relation', '')} {lim}".strip()
