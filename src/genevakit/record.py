"""One slot of a design as one flat record: the columns of :meth:`genevakit.Geneva.metrics`
and of every row of a study (there prefixed with the slot, ``combined_eps_a_deg_s2``).

Units are in the names. The columns, for a slot of ``kind``:

- the kinematic peaks of :class:`genevakit.summary.MotionPeaks` (``eps2_max_rad_s2``, ...);
- every slot check (:func:`genevakit.checks.check_names`, compensated entries' included):
  ``<check>_<unit>`` (its value), ``<check>_margin_<unit>`` (how far inside its limit, >= 0:
  it passes) and ``<check>_passed``, then ``checks_passed`` and ``failed_checks``; a check a
  design does not have (a compensated entry's, on a plain slot) is NaN and passes;
- of a simulated index motion: every scalar of :class:`genevakit.dynamics.metrics.DynamicsMetrics`
  (Table 2 ``eps_a_deg_s2``, impact speeds, forces, energies),
  ``peak_abs_accel_deg_s2`` (largest |eps2| at the solver's steps), ``wheel_inertia_kg_m2``,
  ``dynamics_notes``;
- ``passed``: the slot's verdict (:mod:`genevakit.verdict`) from what was computed.

:func:`missing` gives the same columns with their missing values (NaN, False, ""), so that
records of designs that could not be evaluated stack with the others into one table.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import fields
from functools import cache
from typing import TYPE_CHECKING

import numpy as np

from .checks import CHECK_UNITS, CheckReport, check_names
from .peaks import MotionPeaks

if TYPE_CHECKING:
    from .dynamics.result import DynamicsResult

#: A flat record: column -> number, flag or text.
Record = dict[str, float | int | bool | str]

#: What a record holds: kinematic peaks, the slot checks, the dynamics.
PARTS = ("kinematics", "checks", "dynamics")
#: DynamicsMetrics fields that are settings or lists, not results.
_METRIC_SETTINGS = ("window_deg", "settle_fraction", "impacts")


def unit_suffix(unit: str) -> str:
    """A unit as a column-name suffix: "rad/rad^2" -> "rad_per_rad2", "" -> "1".

    Parameters
    ----------
    unit : str
        A unit as the checks write it (e.g. "mm", "deg", "rad/s^2"; "" for a ratio).

    Returns
    -------
    str
        The suffix: "/" becomes "_per_", "^" is dropped, spaces become "_"; "1" for "".
    """
    return unit.replace("/", "_per_").replace("^", "").replace(" ", "_") or "1"


@cache
def peak_fields() -> tuple[str, ...]:
    """The columns of the kinematic peaks."""
    return tuple(f.name for f in fields(MotionPeaks) if f.name != "kind")


@cache
def dynamics_fields() -> tuple[str, ...]:
    """The scalar columns of :class:`~genevakit.dynamics.metrics.DynamicsMetrics`."""
    from .dynamics.metrics import DynamicsMetrics

    return tuple(f.name for f in fields(DynamicsMetrics) if f.name not in _METRIC_SETTINGS)


def check_columns(kind: str) -> list[tuple[str, str, str]]:
    """(check name, value column ``<check>_<unit>``, margin column ``<check>_margin_<unit>``)
    of every check a ``kind`` slot may have.

    Parameters
    ----------
    kind : str
        The slot's kind, "classic" or "combined" (a compensated entry's checks included).

    Returns
    -------
    list of tuple of str
        One ``(name, value_column, margin_column)`` per check, in the checks' order.
    """
    return list(_check_columns(kind))


@cache
def _check_columns(kind: str) -> tuple[tuple[str, str, str], ...]:
    """:func:`check_columns` made once per kind (the checks' names and units are fixed)."""
    out = []
    for name in check_names(kind, compensated=True):
        unit = unit_suffix(CHECK_UNITS[name])
        out.append((name, f"{name}_{unit}", f"{name}_margin_{unit}"))
    return tuple(out)


def missing(kind: str, parts: Sequence[str] = PARTS) -> Record:
    """The record of a slot that could not be evaluated: every column, its missing value.

    Parameters
    ----------
    kind : str
        The slot's kind, "classic" or "combined".
    parts : sequence of str, optional
        Which columns to hold, among :data:`PARTS` ("kinematics", "checks", "dynamics").
        Default: all of them.

    Returns
    -------
    dict
        Column to missing value: NaN for numbers, False for flags (``passed`` included),
        "" for text.
    """
    rec: Record = {}
    if "kinematics" in parts:
        rec.update({f: math.nan for f in peak_fields()})
    if "checks" in parts:
        for name, value, margin in check_columns(kind):
            rec[value] = rec[margin] = math.nan
            rec[f"{name}_passed"] = False
        rec["checks_passed"] = False
        rec["failed_checks"] = ""
    if "dynamics" in parts:
        rec.update({f: math.nan for f in dynamics_fields()})
        rec["peak_abs_accel_deg_s2"] = math.nan
        rec["wheel_inertia_kg_m2"] = math.nan
        rec["dynamics_notes"] = ""
    rec["passed"] = False
    return rec


def record(kind: str, peaks: MotionPeaks | None, checks: CheckReport | None,
           result: DynamicsResult | None = None, passed: bool | None = None) -> Record:
    """The record of one slot from its peaks, its slot checks and its simulated index motion
    (:class:`~genevakit.dynamics.result.DynamicsResult`), each None when not computed;
    ``passed``: its verdict (default: its checks pass).

    Parameters
    ----------
    kind : str
        The slot's kind, "classic" or "combined" (which check columns it has).
    peaks : MotionPeaks or None
        The kinematic peaks (SI units, in the column names), None if not computed.
    checks : CheckReport or None
        The slot checks, None if not computed.
    result : DynamicsResult or None, optional
        The simulated index motion, default None (not simulated).
    passed : bool or None, optional
        The slot's verdict. Default None: whether ``checks`` pass (False without checks).

    Returns
    -------
    dict
        Column to number, flag or text (the columns of the module's description).
    """
    rec: Record = {}
    if peaks is not None:
        rec.update({f: float(getattr(peaks, f)) for f in peak_fields()})
    if checks is not None:
        have = {c.name: c for c in checks.checks}
        for name, value, margin in _check_columns(kind):
            c = have.get(name)
            rec[value] = math.nan if c is None else float(c.value)
            rec[margin] = math.nan if c is None else float(c.margin)
            rec[f"{name}_passed"] = True if c is None else bool(c.passed)
        rec["checks_passed"] = checks.passed
        rec["failed_checks"] = ",".join(c.name for c in checks.checks if not c.passed)
    if result is not None:
        m = result.metrics
        rec.update({f: float(getattr(m, f)) for f in dynamics_fields()})
        rec["peak_abs_accel_deg_s2"] = float(np.degrees(np.max(np.abs(result.eps2))))
        rec["wheel_inertia_kg_m2"] = float(result.setup["wheel_inertia_kg_m2"])
        rec["dynamics_notes"] = "; ".join(result.notes)
    rec["passed"] = bool(checks.passed if passed is None and checks is not None else passed)
    return rec
