"""One design evaluation of a study as one flat record, through the design's Geneva.

:func:`evaluate` takes the design-file mapping of the base design and the changes of one
evaluation (dotted keys such as ``"dynamics.wheel_inertia_kg_m2"`` or
``"synthesis.entry_order"``, applied by :func:`genevakit.design_file.apply_changes`), builds
its :class:`genevakit.Geneva` once and returns a flat record:

- ``status`` ("ok" or "error"), ``error`` (the messages of a failing design, "" if ok) and
  ``passed``: the design's verdict, every evaluated slot's (:meth:`genevakit.Geneva.verdict`
  with its dynamics when they were computed);
- per slot kind ``k`` ("classic", "combined"): ``k_status``, ``k_error`` and the columns of
  :mod:`genevakit.record` prefixed with ``k_`` (the kinematic peaks ``k_eps2_max_rad_s2``,
  every check's value, margin and pass, ``k_checks_passed``, the Table 2 metrics
  ``k_eps_a_deg_s2``, ..., and ``k_passed``, the slot's verdict).

A design that cannot be built, synthesised, checked or simulated is a record with
``status = "error"`` and NaN metrics, never an exception: the columns are the same for every
record (:func:`record_columns`), so chunks of records stack into one table.
"""

from __future__ import annotations

import functools
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import fields
from typing import Any

import numpy as np

from .. import record
from ..record import PARTS

KINDS = ("classic", "combined")
#: What an evaluation computes: kinematic peaks, the slot checks, the dynamics.
COMPUTE = PARTS

#: Integer-valued keys (a sweep or an optimisation over them stays on integers).
INTEGER_KEYS = ("slots", "synthesis.entry_order", "synthesis.junction_order")


def check_columns(kind: str) -> list[tuple[str, str]]:
    """(check name, column stem ``k_<check>``) of the checks of one slot kind.

    Parameters
    ----------
    kind : {"classic", "combined"}
        The slot kind.

    Returns
    -------
    list of tuple of (str, str)
        The check's name and its column stem, e.g. ``("pressure_angle",
        "combined_pressure_angle")``.
    """
    return [(name, f"{kind}_{name}") for name, _, _ in record.check_columns(kind)]


def record_columns(kinds: Sequence[str], compute: Sequence[str]) -> dict[str, Any]:
    """The record of a failed evaluation: every column with its missing value.

    Parameters
    ----------
    kinds : sequence of {"classic", "combined"}
        The slots evaluated.
    compute : sequence of {"kinematics", "checks", "dynamics"}
        What is computed for each slot.

    Returns
    -------
    dict
        Column name -> missing value (``"error"``, ``""``, False, NaN), in record order.
    """
    return dict(_record_columns(tuple(kinds), tuple(compute)))


@functools.lru_cache(maxsize=16)
def _record_columns(kinds: tuple[str, ...], compute: tuple[str, ...]) -> dict[str, Any]:
    """:func:`record_columns` made once per (kinds, compute); the caller copies it (its values
    are immutable: text, flags, NaN)."""
    rec: dict[str, Any] = {"status": "error", "error": "", "passed": False}
    for k in kinds:
        rec[f"{k}_status"] = "error"
        rec[f"{k}_error"] = ""
        rec.update({f"{k}_{c}": v for c, v in record.missing(k, compute).items()})
    return rec


def metric_names(kinds: Sequence[str], compute: Sequence[str]) -> list[str]:
    """Numeric result columns of a record (for limits, objectives, statistics).

    Parameters
    ----------
    kinds : sequence of {"classic", "combined"}
        The slots evaluated.
    compute : sequence of {"kinematics", "checks", "dynamics"}
        What is computed for each slot.

    Returns
    -------
    list of str
        The names of the float columns of :func:`record_columns`.
    """
    return [k for k, v in record_columns(kinds, compute).items()
            if isinstance(v, float) and not isinstance(v, bool)]


# --------------------------------------------------------------------------- keys and values

def change_keys() -> dict[str, str]:
    """Every key a study may change, with where it goes ("design", "synthesis", ...).

    Returns
    -------
    dict of str to str
        Key (top-level, or dotted such as ``"dynamics.wheel_inertia_kg_m2"``) -> its table:
        ``"design"``, ``"synthesis"``, ``"dynamics"`` or ``"cad"``.
    """
    from ..cad.parameters import CadParameters
    from ..design_file import OPTIONAL_KEYS, REQUIRED_KEYS
    from ..dynamics.parameters import DynamicsParameters

    keys = {k: "design" for k in REQUIRED_KEYS + OPTIONAL_KEYS}
    keys.update({f"synthesis.{k}": "synthesis" for k in ("entry_order", "junction_order")})
    keys.update({f"dynamics.{f.name}": "dynamics" for f in fields(DynamicsParameters)})
    keys.update({f"cad.{f.name}": "cad" for f in fields(CadParameters)})
    return keys


def base_value(base: Mapping[str, Any], key: str) -> Any:
    """The value of ``key`` in the base design, its default if the file does not set it
    (e.g. ``crank_radius_mm`` = a sin(pi/z), a solid-disc or outline J for
    ``dynamics.wheel_inertia_kg_m2``).

    Parameters
    ----------
    base : mapping
        A parsed design file (top-level keys in mm/deg/rpm and optional tables).
    key : str
        A key of :func:`change_keys`, top-level or dotted.

    Returns
    -------
    Any
        The value in the unit of the design file's key (the key's suffix says it: mm, deg,
        rpm, kg_m2, ...).

    Raises
    ------
    KeyError
        If ``key`` names no known table.
    """
    from ..geneva import Geneva

    g = Geneva(**base)
    if "." not in key:
        return getattr(g.design, key)
    section, name = key.split(".", 1)
    if section == "synthesis":
        return getattr(g.synthesis_options, name)
    if section == "dynamics":
        params = g.dynamics_parameters
        if name == "wheel_inertia_kg_m2" and params.wheel_inertia_kg_m2 is None:
            return g.wheel_inertia("combined").value_kg_m2
        return getattr(params, name)
    if section == "cad":
        value = getattr(g.cad_parameters, name)
        if value is None:  # a design-dependent default: the value the drawing uses
            value = getattr(g.cad_parameters.resolve(g.design), name, None)
        return value
    raise KeyError(key)


def design_mapping(base: Mapping[str, Any], changes: Mapping[str, Any]) -> dict[str, Any]:
    """The design-file mapping of one evaluation, validated (raises GenevaError if bad).

    Parameters
    ----------
    base : mapping
        A parsed design file (top-level keys in mm/deg/rpm and optional tables).
    changes : mapping
        Dotted keys -> values, applied as :meth:`genevakit.Geneva.replace` does.

    Returns
    -------
    dict
        The design-file mapping of the changed design.

    Raises
    ------
    GenevaError
        If the changed design is not valid.
    """
    from ..geneva import Geneva

    return Geneva(**base).replace(**changes).to_dict()


# --------------------------------------------------------------------------- evaluation

def _error_text(exc: BaseException) -> str:
    from ..errors import GenevaError

    text = str(exc) or exc.__class__.__name__
    return text if isinstance(exc, GenevaError) else f"{exc.__class__.__name__}: {text}"


def evaluate(base: Mapping[str, Any], changes: Mapping[str, Any],
             kinds: Iterable[str] = KINDS, compute: Iterable[str] = COMPUTE) -> dict[str, Any]:
    """Evaluate one design: the base design-file mapping with ``changes`` applied.

    Parameters
    ----------
    base : mapping
        A parsed design file (top-level keys in mm/deg/rpm and optional tables).
    changes : mapping
        Dotted keys -> values, e.g. ``{"clearance_mm": 0.05, "synthesis.entry_order": 3}``.
    kinds : iterable of {"classic", "combined"}
        The slots to evaluate.
    compute : iterable of {"kinematics", "checks", "dynamics"}
        What to compute for each slot.

    Returns
    -------
    dict
        The changes (inputs) followed by the record described in the module docstring.
    """
    kinds = tuple(kinds)
    compute = tuple(compute)
    rec: dict[str, Any] = {k: (v.item() if isinstance(v, np.generic) else v)
                           for k, v in changes.items()}
    rec.update(record_columns(kinds, compute))
    from ..design_file import apply_changes
    from ..geneva import Geneva

    try:
        g = Geneva(**apply_changes(base, changes))
    except Exception as exc:  # a bad design is a row
        msg = _error_text(exc)
        rec["error"] = msg
        for k in kinds:
            rec[f"{k}_error"] = msg
        return rec
    errors = []
    passed = True
    for k in kinds:
        try:
            rec.update({f"{k}_{c}": v for c, v in _evaluate_kind(g, k, compute).items()})
            rec[f"{k}_status"] = "ok"
            passed = passed and rec[f"{k}_passed"]
        except Exception as exc:
            msg = _error_text(exc)
            rec[f"{k}_error"] = msg
            errors.append(f"{k}: {msg}")
    rec["status"] = "error" if errors else "ok"
    rec["error"] = "; ".join(errors)
    rec["passed"] = bool(not errors and passed)
    return rec


def _evaluate_kind(g: Any, kind: str, compute: Sequence[str]) -> dict[str, Any]:
    """The record of one slot kind of a :class:`genevakit.Geneva` (:mod:`genevakit.record`;
    whatever the kinds share is computed once on it)."""
    dynamics = "dynamics" in compute
    return record.record(
        kind, g.peaks(kind) if "kinematics" in compute else None,
        g.checks(kind) if "checks" in compute else None,
        g.simulate(kind, warn=False) if dynamics else None,
        passed=g.verdict(kind, dynamics=dynamics).passed)


def motion(base: Mapping[str, Any], changes: Mapping[str, Any], kind: str = "combined",
           dynamics: bool = True) -> dict[str, np.ndarray]:
    """The motion of one design for plots: nominal eps2 vs crank angle and, with
    ``dynamics``, the simulated eps2 (deg, deg/s^2).

    Parameters
    ----------
    base : mapping
        A parsed design file (top-level keys in mm/deg/rpm and optional tables).
    changes : mapping
        Dotted keys -> values applied to ``base``.
    kind : {"classic", "combined"}, optional
        The slot; default ``"combined"``.
    dynamics : bool, optional
        Also simulate the motion with clearance (default True).

    Returns
    -------
    dict of str to numpy.ndarray
        ``crank_angle_deg``, ``eps2_deg_s2`` and ``beta_deg`` of the nominal motion (721
        samples), and with ``dynamics`` ``sim_crank_angle_deg`` and ``sim_eps2_deg_s2``.
    """
    from ..geneva import Geneva

    g = Geneva(**design_mapping(base, changes))
    st = g.program(kind).sample(721)
    out = {"crank_angle_deg": np.degrees(st.alpha), "eps2_deg_s2": np.degrees(st.eps2),
           "beta_deg": np.degrees(st.beta)}
    if dynamics:
        res = g.simulate(kind, warn=False)
        out["sim_crank_angle_deg"] = np.degrees(res.alpha)
        out["sim_eps2_deg_s2"] = np.degrees(res.eps2)
    return out


def warm_up() -> None:
    """Import the modules and load the compiled dynamics kernels (numba cache) of this
    process, so that the first evaluation of a worker does not carry seconds of start-up."""
    from ..geneva import Geneva

    g = Geneva(slots=6, center_distance_mm=100.0, pin_radius_mm=5.0, clearance_mm=0.1,
               junction_angle_deg=10.0, crank_speed_rpm=30.0)
    for kind in KINDS:  # the path, distance and dynamics kernels, the wheel's outline
        g.checks(kind)
        g.simulate(kind, warn=False)
